"""Sweep throughput: the same 100-point sweep with 1 and with 2 local workers (and Ray if present).

Prints wall time, points per second, the speed-up, and what a point costs beyond its simulation
(the run's own loop time, ``sim_s``, against the worker's whole time for the point, ``point_s``).
Aim (issue 6): 2 workers >= 1.6x faster than 1 on this 2-core machine.

    .venv/bin/python benchmarks/bench_sweep.py [--ray]
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SWEEP = {
    "name": "bench",
    "scenario": "broken_light",
    "case": "native",
    "program": str(ROOT / "scenarios/broken_light/ignore_light.yaml"),
    "duration_s": 60,
    "axes": {
        "at_s": {"start": 20, "stop": 38, "step": 2, "condition": "speed_mps"},  # 10 values
        "cross_vph": {"start": 0, "stop": 900, "step": 100},
    },  # 10 values
    "goal": {"metric": "reached_edge", "args": {"edge": "JE"}, "equals": True},
}


def main() -> None:
    from flexsim.sweep import execute, spec

    use_ray = "--ray" in sys.argv
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.yaml"
        path.write_text(yaml.safe_dump(SWEEP))
        sweep = spec.load(path)
        n = len(sweep.points())
        runs = [("local", 1), ("local", 2)] + ([("ray", 2)] if use_ray else [])
        walls = {}
        for executor, workers in runs:
            t0 = time.perf_counter()
            ex = execute.execute(
                sweep, Path(tmp) / f"{executor}{workers}", workers=workers, executor=executor
            )
            wall = time.perf_counter() - t0  # includes starting the workers
            walls[(executor, workers)] = wall
            sim = sum(r.get("sim_s", 0.0) for r in ex.rows)
            point = sum(r["point_s"] for r in ex.rows)
            print(
                f"{executor:5s} {workers} worker(s): {n} points in {wall:6.2f} s  ({n / wall:5.1f} points/s); "
                f"per point {point / n * 1e3:6.1f} ms of which the simulation loop {sim / n * 1e3:6.1f} ms "
                f"({point / sim:4.2f}x)"
            )
        base = walls[("local", 1)]
        for key, wall in walls.items():
            if key != ("local", 1):
                print(f"speed-up {key[0]} x{key[1]} vs local x1: {base / wall:.2f}x (aim >= 1.6x)")


if __name__ == "__main__":
    main()
