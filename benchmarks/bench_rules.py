"""Cost of rule matching and of the validator's work per step, against the paper's 0.77 ms.

    .venv/bin/python benchmarks/bench_rules.py [--n 20000]

Prints median and p99 of one ``RuleBase.match`` (microseconds) for a passing and a failing
match of each of the paper's rules, and the validator's ``step`` with three pending actions that
stay blocked (the worst steady case: every pending action is matched each step) and with none
pending (the common case). Pure Python over snapshots: no SUMO involved.
"""

from __future__ import annotations

import argparse
import statistics
import time

from flexsim.core import autoir
from flexsim.core.autoir import Action
from flexsim.core.ledger import Ledger
from flexsim.core.status import (
    LightState,
    Motion,
    Obstacle,
    Pedestrian,
    StopReason,
    TrafficLight,
    VehicleStatus,
)
from flexsim.rules import base as rules
from flexsim.rules.validator import Validator

PAPER_MS = 0.77
TARGET_P99_US = 20.0


def act(name: str, value) -> Action:
    return autoir.action(name, value)


AT_RED = VehicleStatus(
    0.0,
    Motion.STOPPED,
    0.0,
    StopReason.RED_LIGHT,
    5.0,
    traffic_light=TrafficLight(LightState.RED, 1.0, True),
)
CRUISE = VehicleStatus(0.0, Motion.DRIVING, 12.0, lane_index=0, lane_count=3)
FAST = VehicleStatus(0.0, Motion.DRIVING, 25.0, lane_index=0, lane_count=3)
CONE = VehicleStatus(
    0.0,
    Motion.STOPPED,
    0.0,
    StopReason.OBSTACLE,
    3.0,
    obstacle=Obstacle("c", 1.0),
    oncoming_gap_m=float("inf"),
)
PED = VehicleStatus(0.0, Motion.DRIVING, 8.0, pedestrian=Pedestrian("p", 30.0, True))

CASES = [
    ("use_flag FALSE, stopped at red (pass)", act("use_flag", False), AT_RED),
    ("use_flag FALSE, cruising (fail)", act("use_flag", False), CRUISE),
    ("lane_prefer LEFT, 12 m/s (pass)", act("lane_prefer", "LEFT"), CRUISE),
    ("lane_prefer LEFT, 25 m/s (fail)", act("lane_prefer", "LEFT"), FAST),
    ("use_opposite_lane TRUE, behind cone (pass)", act("use_opposite_lane", True), CONE),
    ("use_opposite_lane TRUE, no obstacle (fail)", act("use_opposite_lane", True), CRUISE),
    ("stop_margin 3.0, approaching (pass)", act("stop_margin", 3.0), PED),
    ("stop_duration 5.0, behind cone (pass)", act("stop_duration", 5.0), CONE),
]


def percentile(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, round(q * (len(xs) - 1)))]


def time_calls(fn, n: int) -> list[float]:
    """Microseconds per call, one timing per call (so p99 shows the outliers)."""
    clock = time.perf_counter_ns
    for _ in range(min(n, 1000)):  # warm up
        fn()
    out = []
    for _ in range(n):
        t0 = clock()
        fn()
        out.append((clock() - t0) / 1000.0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=20000, help="timed calls per case")
    args = ap.parse_args()
    rb = rules.load()
    print(f"rule base: {len(rb.rules)} rules, {len(rb.files)} files; {args.n} calls per case")
    print(f"{'one match':<46} {'median us':>10} {'p99 us':>10}")
    worst_p99 = 0.0
    for label, action, status in CASES:
        xs = time_calls(lambda s=status, a=action: rb.match(s, a, None), args.n)
        p99 = percentile(xs, 0.99)
        worst_p99 = max(worst_p99, p99)
        print(f"{label:<46} {statistics.median(xs):>10.2f} {p99:>10.2f}")

    # the validator's work per step
    v, _ = Validator(rb).submit(
        (act("lane_prefer", "LEFT"), act("use_flag", False), act("use_opposite_lane", True)), 0.0
    )
    ledger = Ledger()
    v, ledger, _ = v.step(
        FAST, ledger
    )  # first step logs the blocks; later ones are the steady state
    blocked = time_calls(lambda: v.step(FAST, ledger), args.n)
    idle = Validator(rb)
    none = time_calls(lambda: idle.step(FAST, ledger), args.n)
    print(
        f"{'validator step, 3 pending, all blocked':<46} {statistics.median(blocked):>10.2f} "
        f"{percentile(blocked, 0.99):>10.2f}"
    )
    print(
        f"{'validator step, nothing pending':<46} {statistics.median(none):>10.2f} "
        f"{percentile(none, 0.99):>10.2f}"
    )
    # watched overrides (issue 12): a loosening override matched every step while it is active
    creep = VehicleStatus(0.0, Motion.DRIVING, 3.0)
    w, _ = Validator(rb).submit(
        (act("stop_margin", 0.5), act("normal.max_acc", 1.5), act("common.idling_time", 1.0)), 0.0
    )
    wledger = Ledger()
    w, wledger, _ = w.step(creep, wledger)
    assert len(w.watching) == 3 and not w.pending, (w.watching, w.pending)
    watched = time_calls(lambda: w.step(creep, wledger), args.n)
    print(
        f"{'validator step, 3 watched overrides, holding':<46} {statistics.median(watched):>10.2f} "
        f"{percentile(watched, 0.99):>10.2f}"
    )
    print(
        f"watching costs {statistics.median(watched) / statistics.median(none):.1f}x an idle step; its p99 "
        f"{percentile(watched, 0.99):.2f} us is {percentile(watched, 0.99) / TARGET_P99_US:.2f} of the "
        f"{TARGET_P99_US:g} us budget per match"
    )
    print(
        f"worst p99 of one match: {worst_p99:.2f} us (target < {TARGET_P99_US:g} us: "
        f"{'met' if worst_p99 < TARGET_P99_US else 'NOT met'}); the paper's worst round: "
        f"{PAPER_MS * 1000:.0f} us, {PAPER_MS * 1000 / worst_p99:.0f}x slower"
    )


if __name__ == "__main__":
    main()
