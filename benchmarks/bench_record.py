"""Cost of recording a run: flexsim.record.recording.save_rrd for N steps x M actors, and row by row.

    .venv/bin/python benchmarks/bench_record.py [--steps 600 6000] [--actors 10 50] [--repeat 3]

Prints, for each size, the best wall time of save_rrd (the whole thing: building the columns
from the Trace, sending, writing the file) and the file size; then, for the smallest size, the
ratio to the row-by-row reference logger (``record.save_rrd_rows``, which writes only the per-step
part: ego, speed, actors, float parameters, so the ratio understates what columns save).
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

from flexsim.core.catalog import ParameterSet
from flexsim.core.events import Event
from flexsim.core.status import LightState, Motion, StopReason, TrafficLight, VehicleStatus
from flexsim.record import recording as record
from flexsim.sim.trace import Actor, Lane, Trace


def make_trace(steps: int, actors: int, dt: float = 0.1) -> Trace:
    """A straight two-lane road; actor k is present in steps [k*7 % steps, ...) for 80% of the run."""
    lanes = tuple(
        Lane(f"E{e}_{j}", ((e * 100.0, j * 3.2), (e * 100.0 + 100.0, j * 3.2)), 3.2)
        for e in range(10)
        for j in range(2)
    )
    tr = Trace(scenario="bench", case=f"{steps}x{actors}", ego_id="ego", lanes=lanes)
    base = ParameterSet()
    slow = base.with_({"max_vel": 8.0, "use_flag": False})
    span = max(1, int(0.8 * steps))
    starts = [(k * 7919) % steps for k in range(actors)]
    for i in range(steps):
        t = i * dt
        tr.time_s.append(t)
        tr.ego_x.append(i * 0.5)
        tr.ego_y.append(0.0)
        tr.ego_angle_deg.append(90.0)
        tr.ego_speed_mps.append(5.0)
        tr.ego_lane.append("E0_0")
        stopped = (i // 100) % 4 == 3
        tr.status.append(
            VehicleStatus(
                time_s=t,
                motion=Motion.STOPPED if stopped else Motion.DRIVING,
                speed_mps=5.0,
                stop_reason=StopReason.RED_LIGHT if stopped else None,
                traffic_light=TrafficLight(LightState.RED if stopped else LightState.GREEN, 50.0),
                oncoming_gap_m=math.inf,
            )
        )
        tr.params.append(slow if (i // 200) % 2 else base)
        tr.actors.append(
            tuple(
                Actor(
                    f"veh_{k}",
                    "person" if k % 10 == 9 else "vehicle",
                    10.0 + k + i * 0.3,
                    3.2 * (k % 2),
                    90.0,
                    4.5,
                    1.8,
                    3.0,
                )
                for k in range(actors)
                if 0 <= (i - starts[k]) % steps < span
            )
        )
        tr.lights.append({"J0": "rrGG" if (i // 300) % 2 else "GGrr"})
        if i % 100 == 0:
            tr.events.append(Event(t, "applied", "max_vel", f"step {i}"))
    return tr


def best(fn, repeat: int) -> float:
    out = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out = min(out, time.perf_counter() - t0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, nargs="+", default=[600, 6000])
    ap.add_argument("--actors", type=int, nargs="+", default=[10, 50])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bench.rrd"
        print(f"{'steps':>6} {'actors':>6} {'save_rrd s':>11} {'us/step':>8} {'MB':>6}")
        for n in args.steps:
            for m in args.actors:
                tr = make_trace(n, m)
                s = best(lambda tr=tr: record.save_rrd(tr, out), args.repeat)
                print(
                    f"{n:>6} {m:>6} {s:>11.3f} {1e6 * s / n:>8.1f} {out.stat().st_size / 1e6:>6.2f}"
                )
        n, m = min(args.steps), min(args.actors)
        tr = make_trace(n, m)
        cols = best(lambda: record.save_rrd(tr, out), args.repeat)
        rows = best(lambda: record.save_rrd_rows(tr, out), 1)
        print(
            f"row by row ({n} steps x {m} actors, per-step part only): {rows:.3f} s; "
            f"columns (everything): {cols:.3f} s; ratio {rows / cols:.1f}x"
        )


if __name__ == "__main__":
    main()
