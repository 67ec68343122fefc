"""Cost of one step of the flexsim loop against bare libsumo stepping of the same network and
routes, measured in one run per scenario (timings on a shared machine are noisy: read the ratio).

    .venv/bin/python benchmarks/bench_step.py [--repeat 3]

Prints, per scenario case: bare libsumo us/step, the loop's us/step (perception, validation,
planning, actuation, trace), the same plus writing the Rerun recording, and the ratios.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from flexsim.harness import loop, scenario
from flexsim.record import recording as record
from flexsim.rules import base as rules
from flexsim.rules.validator import Validator
from flexsim.sim.session import Session

CASES = [("broken_light", "ignore_light"), ("cone", "opposite_lane"), ("left_lane", "keep_left"),
         ("pedestrian", "larger_margin")]


def bare(sc, case, steps: int) -> float:
    """Seconds for ``steps`` plain simulationStep calls on the same net and routes."""
    with Session(sc.net(case.variant), sc.routes, seed=sc.seed) as traci:
        t0 = time.perf_counter()
        for _ in range(steps):
            traci.simulationStep()
        return time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    table = Table(title=f"flexsim step cost (median of {args.repeat} runs)")
    for col in ("scenario/case", "steps", "bare us/step", "loop us/step", "loop+rrd us/step", "loop / bare", "loop+rrd / bare"):
        table.add_column(col, justify="right")
    rb = rules.load()
    with tempfile.TemporaryDirectory() as tmp:
        for name, cname in CASES:
            sc = scenario.get(name)
            case = sc.case(cname)
            loop.run(sc, case, validator=Validator(rb))  # warm-up: network build, imports
            b, lp, rec = [], [], []
            for _ in range(args.repeat):
                r = loop.run(sc, case, validator=Validator(rb))
                lp.append(r.wall_s / r.steps)
                t0 = time.perf_counter()
                record.save_rrd(r.trace, Path(tmp) / "run.rrd")
                rec.append((r.wall_s + time.perf_counter() - t0) / r.steps)
                b.append(bare(sc, case, r.steps) / r.steps)
            mb, ml, mr = (statistics.median(x) * 1e6 for x in (b, lp, rec))
            table.add_row(f"{name}/{cname}", str(r.steps), f"{mb:.1f}", f"{ml:.1f}", f"{mr:.1f}",
                          f"{ml / mb:.2f}x", f"{mr / mb:.2f}x")
    Console().print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
