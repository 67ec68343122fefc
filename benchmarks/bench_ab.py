"""The loop's step cost before and after a change, measured in one run: the toy roads' loop and
bare stepping (bench_step's cases and functions) in processes of a git revision's code and of the
working tree, alternately, round after round; the best CPU time of each, the bare stepping's best
of both. On a shared machine the load moves between rounds; alternating gives both sides the same
chances, and the best of many runs is the figure that noise inflates least.

    .venv/bin/python benchmarks/bench_ab.py [REV] [--rounds 6] [--repeat 3]

REV (default HEAD) is checked out with ``git archive`` into a temporary folder, never into the
working tree. Read the last column: after / before, per road.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from rich.console import Console
from rich.table import Table

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def worker(repeat: int) -> int:
    """In this process's flexsim (PYTHONPATH): best CPU seconds a step, loop and bare, per road."""
    sys.path.insert(0, str(HERE))
    import bench_step

    from flexsim.harness import loop, scenario
    from flexsim.rules import base as rules
    from flexsim.rules.validator import Validator

    rb = rules.load()
    out = {}
    for name, cname in bench_step.CASES:
        sc = scenario.get(name)
        case = sc.case(cname)
        loop.run(sc, case, validator=Validator(rb))  # warm-up: network build, imports
        loops, bares = [], []
        for _ in range(repeat):
            r = loop.run(sc, case, validator=Validator(rb))
            loops.append(r.cpu_s / r.steps)
            _, cpu, _ = bench_step.bare(sc, case, r.steps)
            bares.append(cpu / r.steps)
        out[name] = (min(loops), min(bares))
    print(json.dumps(out))
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rev", nargs="?", default="HEAD", help="the code before (default HEAD)")
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--repeat", type=int, default=3, help="runs of each road per process")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        return worker(args.repeat)
    err = Console(stderr=True)
    with tempfile.TemporaryDirectory(prefix="flexsim-ab-") as tmp:
        archive = subprocess.run(
            ["git", "-C", str(ROOT), "archive", args.rev], capture_output=True, check=False
        )
        if archive.returncode != 0:
            err.print(f"bench_ab: git archive {args.rev}: {archive.stderr.decode().strip()}")
            return 2
        subprocess.run(["tar", "-x", "-C", tmp], input=archive.stdout, check=True)
        trees = {"before": Path(tmp), "after": ROOT}
        runs: dict[str, list[dict]] = {"before": [], "after": []}
        for i in range(args.rounds):
            for side, tree in trees.items():
                err.print(f"round {i + 1}/{args.rounds}: {side}")
                env = dict(os.environ, PYTHONPATH=str(tree))
                cmd = [sys.executable, str(HERE / "bench_ab.py"), "--worker"]
                cmd += ["--repeat", str(args.repeat)]
                done = subprocess.run(
                    cmd, env=env, cwd=tree, capture_output=True, text=True, check=False
                )
                if done.returncode != 0:
                    err.print(f"bench_ab: the {side} worker failed:\n{done.stderr[-2000:]}")
                    return 1
                runs[side].append(json.loads(done.stdout.strip().splitlines()[-1]))
    title = f"loop step cost, {args.rev} (before) vs the working tree (after)"
    table = Table(title=title)
    for col in ("road", "bare us", "before us", "before", "after us", "after", "ratio"):
        table.add_column(col, justify="right")
    for road in runs["after"][0]:
        bare = min(r[road][1] for side in runs.values() for r in side)
        b = min(r[road][0] for r in runs["before"])
        a = min(r[road][0] for r in runs["after"])
        table.add_row(
            road,
            f"{bare * 1e6:.1f}",
            f"{b * 1e6:.1f}",
            f"{b / bare:.2f}x",
            f"{a * 1e6:.1f}",
            f"{a / bare:.2f}x",
            f"{a / b:.3f}",
        )
    table.caption = (
        f"ratio: after / before. CPU time a step, best of {args.rounds * args.repeat} runs a side "
        f"({args.rounds} alternating rounds); bare: plain simulationStep, best of both sides. "
        f"Load (1 min) {os.getloadavg()[0]:.2f} at the end."
    )
    Console().print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
