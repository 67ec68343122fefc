"""Cost of one step of the flexsim loop against bare libsumo stepping of the same network and
routes, measured in one run per configuration (timings on a shared machine are noisy: read the
ratio). Recording off (the loop perceives what is around the ego, as a run without --rrd does).
Each figure is the best of --repeat runs, in this process's CPU time (another job on the other
core slows the wall clock, not the work; the wall-clock ratio is printed beside it), and the
machine's load is printed with the table.

    .venv/bin/python benchmarks/bench_step.py [--repeat 3] [--city-vph 12000] [--no-toy] [--no-city]
    .venv/bin/python benchmarks/bench_step.py --record [--city-vph 6000] [--city-steps 600]

Toy roads: the four shipped scenarios. City: Berlin-Adlershof (OSM, from the eclipse-sumo wheel)
with random trips at --city-vph; both the bare stepping and the loop (an ego added at --warm-s)
are measured over the same steps after --warm-s, with several hundred vehicles running.

--record: the cost of a recorded city run (``--rrd``: every road user of the network recorded),
beside the same run unrecorded and bare stepping, in one run: the step loop per step, the whole
run (SUMO start to results, everything the recording adds during and after the loop) and
writing the .rrd.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from flexsim.harness import loop, scenario
from flexsim.rules import base as rules
from flexsim.rules.validator import Validator
from flexsim.sim.network import sumo_home
from flexsim.sim.session import Session
from flexsim.sim.world import World

CASES = [
    ("broken_light", "ignore_light"),
    ("cone", "opposite_lane"),
    ("left_lane", "keep_left"),
    ("pedestrian", "larger_margin"),
]


def _session(sc, case, inputs) -> Session:
    """The same SUMO session the loop runs for ``case``: its net, routes, seed and files."""
    return Session(
        sc.net(case.variant),
        inputs.routes,
        seed=sc.seed,
        config=inputs.config,
        additional=inputs.additional,
    )


def bare(sc, case, steps: int, from_s: float = 0.0) -> tuple[float, float, int]:
    """Wall and CPU seconds for ``steps`` plain simulationStep calls on the same net and routes
    (after stepping to ``from_s`` unmeasured); vehicles at the end."""
    inputs = sc.run_inputs()
    with _session(sc, case, inputs) as traci:
        while traci.simulation.getTime() < from_s - 1e-9:
            traci.simulationStep()
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(steps):
            traci.simulationStep()
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        return wall, cpu, traci.vehicle.getIDCount()


def reads(sc, case, steps: int, wait_s: float | None = None) -> tuple[float, float]:
    """Wall and CPU seconds a step of the loop's libsumo calls alone (the ego's and its
    surroundings' subscriptions read, the next light, a speed written, the step with its
    collisions): the floor under the loop, no Python perception, rules, planner or trace."""
    inputs = sc.run_inputs()
    with _session(sc, case, inputs) as traci:
        world = World(
            traci, sc.ego, sc.net(case.variant), ego_route=inputs.ego_route, wait_until_s=wait_s
        )
        done = 0
        t0, c0 = time.perf_counter(), time.process_time()
        while done < steps and world.ego_present():
            world.sensors.read()
            traci.vehicle.getNextTLS(sc.ego)
            traci.vehicle.setSpeed(sc.ego, -1.0)
            world.advance()
            done += 1
        return (time.perf_counter() - t0) / done, (time.process_time() - c0) / done


def city(tmp: Path, vph: float, warm_s: float):
    """Adlershof with dense random traffic; the ego departs at ``warm_s``."""
    sc = scenario.get("adlershof")
    net = sc.net()
    trips = tmp / "city.trips.xml"
    env = {
        k: v for k, v in os.environ.items() if k != "SUMO_HOME"
    }  # randomTrips finds proj.db itself
    subprocess.run(
        [
            sys.executable,
            str(sumo_home() / "tools" / "randomTrips.py"),
            "-n",
            str(net),
            "-b",
            "0",
            "-e",
            str(warm_s + 300),
            "--insertion-rate",
            str(vph),
            "--fringe-factor",
            "10",
            "--min-distance",
            "300",
            "--validate",
            "--vehicle-class",
            "passenger",
            "--vclass",
            "passenger",
            "--seed",
            "42",
            "--prefix",
            "c",
            "-o",
            str(trips),
            "-r",  # --validate writes routes too: into the temporary folder, not the working one
            str(tmp / "city.rou.xml"),
        ],
        check=True,
        capture_output=True,
        env=env,
    )
    types = sc.folder / "types.rou.xml"
    spec = dataclasses.replace(sc.sumo.ego, depart_s=warm_s)
    return dataclasses.replace(
        sc, sumo=dataclasses.replace(sc.sumo, routes=(types, trips), ego=spec)
    )


def recorded(args, rb) -> Table:
    """A recorded city run against the same run unrecorded and bare stepping (medians).

    CPU time of this process (libsumo runs in it), not wall time: on a shared machine the wall
    clock varies by a third between identical runs, the CPU time much less. The step loop is
    timed from its first to its last step (``on_step``); "after" is from the last step to the
    end of ``loop.run`` (SUMO closing and writing its outputs, then reading the FCD back)."""
    from flexsim.record import recording as record

    title = f"recorded city run, {args.city_vph:g}/h, CPU time (median of {args.repeat} runs)"
    table = Table(title=title)
    for col in ("", "us/step", "/ bare", "after s", "rrd s", "actors", "MB"):
        table.add_column(col, justify="right")
    with tempfile.TemporaryDirectory() as tmp:
        Console(stderr=True).print(
            f"building the city: {args.city_vph:g} trips/h, warming up to {args.warm_s:g} s ..."
        )
        sc = city(Path(tmp), args.city_vph, args.warm_s)
        case = sc.case("native")
        duration = args.warm_s + args.city_steps * 0.1 + 0.15
        rows: dict[str, list[tuple[float, float, float, int, float]]] = {
            "bare": [],
            "loop": [],
            "loop --rrd": [],
        }
        for _ in range(args.repeat):
            for label, everyone in (("loop", False), ("loop --rrd", True)):
                stamps: list[float] = []

                def stamp(_status, stamps=stamps):
                    stamps.append(time.process_time())
                    return ()

                r = loop.run(
                    sc,
                    case,
                    validator=Validator(rb),
                    duration_s=duration,
                    record_all=everyone,
                    on_step=stamp,
                )
                after = time.process_time() - stamps[-1]
                assert r.error is None, r.error
                per_step = (stamps[-1] - stamps[0]) / (len(stamps) - 1)
                rrd_s, actors, mb = 0.0, 0, 0.0
                if everyone:
                    out = Path(tmp) / "city.rrd"
                    c0 = time.process_time()
                    record.save_rrd(r.trace, out, net_file=r.net_file)
                    rrd_s = time.process_time() - c0
                    mb = out.stat().st_size / 1e6
                    actors = sum(
                        1 for e in record.summarize(out).entities if e.startswith("/world/actors/")
                    )
                rows[label].append((per_step, after, rrd_s, actors, mb))
            inputs = sc.run_inputs()
            with Session(sc.net(), inputs.routes, seed=sc.seed) as traci:
                while traci.simulation.getTime() < r.trace.time_s[0] - 1e-9:
                    traci.simulationStep()
                c0 = time.process_time()
                for _ in range(r.steps):
                    traci.simulationStep()
                secs, vehicles = time.process_time() - c0, traci.vehicle.getIDCount()
            rows["bare"].append((secs / r.steps, 0.0, 0.0, 0, 0.0))
            table.caption = f"{r.steps} steps, {vehicles} vehicles running at the end"
        med = {k: [statistics.median(x[i] for x in v) for i in range(5)] for k, v in rows.items()}
        b = med["bare"][0]
        for label, (us, after, rrd_s, actors, mb) in med.items():
            table.add_row(
                label,
                f"{us * 1e6:.0f}",
                f"{us / b:.2f}x",
                f"{after:.2f}" if after else "",
                f"{rrd_s:.2f}" if rrd_s else "",
                str(int(actors)) if actors else "",
                f"{mb:.1f}" if mb else "",
            )
    return table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument(
        "--city-vph", type=float, default=12000.0, help="random trips per hour on the city network"
    )
    ap.add_argument(
        "--warm-s", type=float, default=300.0, help="simulated seconds before measuring the city"
    )
    ap.add_argument("--city-steps", type=int, default=300)
    ap.add_argument("--no-toy", action="store_true")
    ap.add_argument("--no-city", action="store_true")
    ap.add_argument(
        "--city-reads", action="store_true", help="the reads-only floor on the city too (slow)"
    )
    ap.add_argument("--record", action="store_true", help="only: the cost of a recorded city run")
    args = ap.parse_args(argv)
    table = Table(title=f"flexsim step cost, recording off (best of {args.repeat} runs)")
    cols = ("road", "steps", "vehicles", "bare us", "reads", "loop us", "loop", "wall")
    for col in cols:
        table.add_column(col, justify="right")
    rb = rules.load()
    if args.record:
        Console().print(recorded(args, rb))
        return 0

    def row(label: str, steps: int, n: int, loops: list, bares: list, floor: list) -> None:
        # loops/bares/floor: (wall, cpu) seconds a step, one pair per run
        lc, bc = min(c for _, c in loops), min(c for _, c in bares)
        lw, bw = min(w for w, _ in loops), min(w for w, _ in bares)
        rc = min(c for _, c in floor)
        table.add_row(
            label,
            str(steps),
            str(n),
            f"{bc * 1e6:.1f}",
            "-" if math.isnan(rc) else f"{rc / bc:.2f}x",
            f"{lc * 1e6:.1f}",
            f"{lc / bc:.2f}x",
            f"{lw / bw:.2f}x",
        )

    load0 = os.getloadavg()[0]
    if not args.no_toy:
        for name, cname in CASES:
            sc = scenario.get(name)
            case = sc.case(cname)
            loop.run(sc, case, validator=Validator(rb))  # warm-up: network build, imports
            b, lp, rd = [], [], []
            for _ in range(args.repeat):
                r = loop.run(sc, case, validator=Validator(rb))
                lp.append((r.wall_s / r.steps, r.cpu_s / r.steps))
                wall, cpu, n = bare(sc, case, r.steps)
                b.append((wall / r.steps, cpu / r.steps))
                rd.append(reads(sc, case, r.steps))
            row(name, r.steps, n, lp, b, rd)
    if not args.no_city:
        with tempfile.TemporaryDirectory() as tmp:
            Console(stderr=True).print(
                f"building the city: {args.city_vph:g} trips/h, warming up to {args.warm_s:g} s ..."
            )
            sc = city(Path(tmp), args.city_vph, args.warm_s)
            case = sc.case("native")
            b, lp, rd = [], [], []
            duration = args.warm_s + args.city_steps * 0.1 + 0.15
            for _ in range(args.repeat):
                # the loop's world steps SUMO bare until the ego departs; wall_s is the loop alone
                r = loop.run(sc, case, validator=Validator(rb), duration_s=duration)
                assert r.error is None, r.error
                lp.append((r.wall_s / r.steps, r.cpu_s / r.steps))
                wall, cpu, n = bare(sc, case, r.steps, from_s=r.trace.time_s[0])
                b.append((wall / r.steps, cpu / r.steps))
                if args.city_reads:
                    rd.append(reads(sc, case, r.steps, wait_s=duration))
            row(f"city {args.city_vph:g}/h", r.steps, n, lp, b, rd or [(math.nan,) * 2])
    table.caption = (
        f"cases: {', '.join(f'{n}/{c}' for n, c in CASES)}; city: Berlin-Adlershof. "
        f"us: CPU time a step; reads: the loop's libsumo calls alone / bare; loop: loop / bare; "
        f"wall: loop / bare by the clock. "
        f"Load (1 min) {load0:.2f} before, {os.getloadavg()[0]:.2f} after."
    )
    Console().print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
