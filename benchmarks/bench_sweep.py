"""Sweep throughput through the CLI: the same 36-point sweep run by ``flexsim sweep`` with 1 and
2 local workers and on a local Ray with 2 CPUs, in one run; prints each wall time (the whole
command: interpreter start, imports, workers' start, points, results and plot) and the speed-ups.
Aim (issue 11): 2 workers >= 1.8x faster than 1, and Ray the same.

The machine's load (1-minute average) and how idle its CPUs were in the second before are printed
with each command: on this shared 2-core machine a second worker only helps while nothing else
runs, and where the kernel shares the CPU per session (``/proc/sys/kernel/sched_autogroup_enabled``
is 1 here) a busy session of someone else's leaves the sweep's whole session (its workers
together) about one core, however many workers it has.

    .venv/bin/python benchmarks/bench_sweep.py [--no-ray] [--repeat N] [--wait-idle 0.9]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SWEEP = {  # the shipped broken_light sweep (flexsim/data/sweeps/), on a 6 x 6 grid
    "name": "bench36",
    "scenario": "broken_light",
    "case": "native",
    "program": str(ROOT / "flexsim/data/scenarios/broken_light/ignore_light.yaml"),
    "duration_s": 80,
    "axes": {
        "at_s": {"values": [20, 24, 28, 30, 32, 36], "condition": "speed_mps"},
        "cross_vph": {"values": [0, 200, 400, 600, 800, 1000]},
    },
    "goal": {"metric": "reached_edge", "args": {"edge": "JE"}, "equals": True},
}
RUNS = (("local", 1), ("local", 2), ("ray", 2))


def idle(seconds: float = 1.0) -> float:
    """Fraction of the machine's CPU time spent idle over the next ``seconds`` (Linux)."""

    def snap() -> tuple[int, int]:
        with open("/proc/stat", encoding="ascii") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        return v[3] + v[4], sum(v)  # idle + iowait, all

    try:
        i0, t0 = snap()
        time.sleep(seconds)
        i1, t1 = snap()
    except OSError:
        return float("nan")
    return (i1 - i0) / max(1, t1 - t0)


def quiet(wanted: float, patience_s: float) -> float:
    """Wait (at most ``patience_s``) for a second in which the CPUs were at least ``wanted``
    idle; the idle fraction of the last second measured."""
    end = time.monotonic() + patience_s
    free = idle()
    while free < wanted and time.monotonic() < end:
        free = idle()
    return free


def cli(sweep: Path, out: Path, executor: str, workers: int) -> tuple[float, float]:
    """Wall seconds of one ``flexsim sweep`` command, and the points' own share (the
    executor's wall time, from the summary it writes)."""
    cmd = [sys.executable, "-m", "flexsim", "sweep", str(sweep), "--out", str(out), "--quiet"]
    cmd += ["--workers", str(workers), "--executor", executor]
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    t0 = time.perf_counter()
    done = subprocess.run(
        cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, cwd=out.parent
    )
    wall = time.perf_counter() - t0
    if done.returncode:
        sys.exit(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr.decode()[-2000:]}")
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert summary["points"] == 36 and summary["complete"], summary
    return wall, summary["wall_s"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-ray", action="store_true", help="local workers only")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each command (median)")
    ap.add_argument(
        "--wait-idle",
        type=float,
        default=0.0,
        metavar="FRACTION",
        help="before each command, wait (up to a minute) for a second with the CPUs at least "
        "this idle (e.g. 0.9: another session's work on a shared machine changes the ratios)",
    )
    args = ap.parse_args(argv)
    no_ray = args.no_ray or importlib.util.find_spec("ray") is None
    if no_ray and not args.no_ray:
        print("Ray is not installed: local workers only (pip install 'flexsim[ray]')")
    runs = [r for r in RUNS if not (no_ray and r[0] == "ray")]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench36.yaml"
        path.write_text(yaml.safe_dump(SWEEP), encoding="utf-8")
        walls: dict[tuple[str, int], tuple[float, float]] = {}
        for executor, workers in runs:
            got = []
            for k in range(args.repeat):
                free = quiet(args.wait_idle, 60.0) if args.wait_idle else idle()
                load = os.getloadavg()[0]
                wall, points = cli(path, Path(tmp) / f"{executor}{workers}-{k}", executor, workers)
                got.append((wall, points))
                print(
                    f"{executor:5s} x{workers}: {wall:6.2f} s the command; {points:6.2f} s of it "
                    f"starting the workers and running the points (load {load:.2f}, "
                    f"CPU idle before {free:.0%})",
                    flush=True,
                )
            walls[(executor, workers)] = (
                statistics.median(w for w, _ in got),
                statistics.median(p for _, p in got),
            )
        base, base_points = walls[("local", 1)]
        for (executor, workers), (wall, points) in walls.items():
            if (executor, workers) != ("local", 1):
                print(
                    f"speed-up {executor} x{workers} vs local x1: {base / wall:.2f}x the command "
                    f"(aim >= 1.8x); {base_points / points:.2f}x the workers and points"
                )
        print(f"load after: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
