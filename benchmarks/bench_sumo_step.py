"""What makes SUMO's own step dearer inside the loop than bare stepping, factor by factor.

The loop's libsumo calls are recorded once per toy road (every call of one ``loop.run``, in
order), then replayed in the same process, round after round, each time with a layer more of
what the loop asks of SUMO, and only ``simulationStep`` is timed (CPU time, best of --repeat):

- bare: the same network and routes, SUMO driving the ego (no call of the loop's);
- writes: the loop's writes (setSpeed every step, changeLane renewals, the speed and lane-change
  modes, lcOpposite, the pedestrians handed over); from here on the ego drives as in the loop;
- subs: the ego's subscription and the context subscriptions (vehicles, people once any walk);
  "-leader", "-context", "-people": the same without the ego's leader, without the vehicle
  context, without the people context (each alone, against subs);
- reads: every call of the loop (the subscriptions' results read, the next light...): nothing
  changes in SUMO, the step pays for what happens between steps;
- loop: the loop itself (perception, rules, planner, trace between the steps), its steps timed.

Replays issue the recorded calls (a read's answer is ignored), so each layer from "writes" on
simulates exactly what the loop simulates. Ratios to bare are what to read (a shared machine).

    .venv/bin/python benchmarks/bench_sumo_step.py [--repeat 10] [ROAD ...]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

from rich.console import Console
from rich.table import Table

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_step

from flexsim.harness import loop, scenario
from flexsim.rules import base as rules
from flexsim.rules.validator import Validator
from flexsim.sim.session import import_libsumo

DOMAINS = ("vehicle", "simulation", "lane", "trafficlight", "person", "vehicletype", "route")
SUBSCRIBE = ("subscribe", "subscribeContext")
Call = tuple[str, str, tuple, dict]  # domain ("" for the module), function, args, kwargs


def _kind(name: str) -> str:
    if name in SUBSCRIBE:
        return "sub"
    if name.startswith("set") or name in ("changeLane", "add"):
        return "write"
    return "read"


def record(sc, case, rb) -> list[Call]:
    """Every libsumo call of one loop run, in order (start and close included)."""
    traci = import_libsumo()
    log: list[Call] = []
    saved: list[tuple[object, str, Callable]] = []

    def spy(owner, name: str, domain: str) -> None:
        f = getattr(owner, name)

        def logged(*a, **k):
            log.append((domain, name, a, k))
            return f(*a, **k)

        saved.append((owner, name, f))
        setattr(owner, name, logged)

    for d in DOMAINS:
        cls = getattr(traci, d)
        for name in dir(cls):
            if not name.startswith("_") and callable(getattr(cls, name)):
                spy(cls, name, d)
    for name in ("start", "simulationStep", "close"):
        spy(traci, name, "")
    try:
        loop.run(sc, case, validator=Validator(rb))
    finally:
        for owner, name, f in reversed(saved):
            setattr(owner, name, f)
    return log


def replay(log: list[Call], keep: Callable[[Call], Call | None]) -> float:
    """CPU seconds a step of SUMO's own simulationStep, over the loop's steps (those after the
    ego's subscription, or where it would have been), issuing the calls ``keep`` lets through."""
    traci = import_libsumo()
    step, clock = traci.simulationStep, time.process_time
    total, steps, looping = 0.0, 0, False
    for call in log:
        d, name, a, k = call
        if d == "":
            if name == "start":
                traci.start(*a, **k)
            elif name == "simulationStep":
                if looping:
                    c = clock()
                    step()
                    total += clock() - c
                    steps += 1
                else:
                    step()
            continue
        if name in SUBSCRIBE:
            looping = True
        kept = keep(call)
        if kept is not None:
            _, _, a, k = kept
            try:
                getattr(getattr(traci, d), name)(*a, **k)
            except traci.TraCIException:  # a write the ego's other trajectory refuses (bare)
                pass
    traci.close()
    return total / max(steps, 1)


def in_loop(sc, case, rb) -> float:
    """CPU seconds a step of simulationStep inside the loop."""
    traci = import_libsumo()
    step, clock, times = traci.simulationStep, time.process_time, []

    def timed(*a):
        c = clock()
        step(*a)
        times.append(clock() - c)

    traci.simulationStep = timed
    try:
        r = loop.run(sc, case, validator=Validator(rb))
    finally:
        traci.simulationStep = step
    return sum(times[-r.steps :]) / r.steps


def layers(tc) -> dict[str, Callable[[Call], Call | None]]:
    def only(*kinds: str, drop: Callable[[Call], bool] = lambda c: False):
        return lambda c: c if _kind(c[1]) in kinds and not drop(c) else None

    def no_leader(c: Call) -> Call | None:
        d, name, a, _ = c
        if name == "subscribe" and d == "vehicle":
            return d, name, (a[0], tuple(v for v in a[1] if v != tc.VAR_LEADER)), {}
        return c if _kind(name) in ("write", "sub") else None

    def context(domain: int) -> Callable[[Call], bool]:
        return lambda c: c[1] == "subscribeContext" and c[2][1] == domain

    return {
        "bare": only(),
        "writes": only("write"),
        "subs": only("write", "sub"),
        "-leader": no_leader,
        "-context": only("write", "sub", drop=context(tc.CMD_GET_VEHICLE_VARIABLE)),
        "-people": only("write", "sub", drop=context(tc.CMD_GET_PERSON_VARIABLE)),
        "reads": only("write", "sub", "read"),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("roads", nargs="*", help="toy roads (default: bench_step's four)")
    ap.add_argument("--repeat", type=int, default=10)
    args = ap.parse_args(argv)
    tc = import_libsumo().constants
    rb = rules.load()
    cases = [c for c in bench_step.CASES if not args.roads or c[0] in args.roads]
    labels = [*layers(tc), "loop"]
    table = Table(title=f"SUMO's simulationStep, CPU time a step (best of {args.repeat})")
    for col in ("road", "bare us", *labels[1:], "loop us"):
        table.add_column(col, justify="right")
    load0 = os.getloadavg()[0]
    for name, cname in cases:
        sc = scenario.get(name)
        case = sc.case(cname)
        loop.run(sc, case, validator=Validator(rb))  # warm-up: network build, imports
        log = record(sc, case, rb)
        best = dict.fromkeys(labels, float("inf"))
        for _ in range(args.repeat):
            for label, keep in layers(tc).items():
                best[label] = min(best[label], replay(log, keep))
            best["loop"] = min(best["loop"], in_loop(sc, case, rb))
        bare = best["bare"]
        ratios = (f"{best[x] / bare:.2f}x" for x in labels[1:])
        table.add_row(name, f"{bare * 1e6:.1f}", *ratios, f"{best['loop'] * 1e6:.1f}")
    table.caption = (
        "/ bare. Layers add up left to right (bare, writes, subs, reads, loop); "
        "-leader/-context/-people: subs without that one. "
        f"Load (1 min) {load0:.2f} before, {os.getloadavg()[0]:.2f} after."
    )
    Console(width=110).print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
