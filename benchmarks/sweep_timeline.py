"""Where the wall time of ``flexsim sweep`` goes: bench_sweep's 36-point sweep run once per
configuration through the CLI (``python -m flexsim sweep ... --quiet``) with a tracer, printing a
timeline from the command's start: the interpreter up, the command's own imports, the pool (or
Ray) started, each worker up and warm, each worker's first and last point, the results and the
plot written, the exit; then per worker its points' wall and CPU time (``process_time``: a point
whose wall time grows while its CPU time does not waited for a CPU).

The tracer is a ``sitecustomize`` module put on ``PYTHONPATH`` (so every interpreter of the
command loads it: the parent, the pool's workers, Ray's workers), which wraps a few flexsim
functions as they are imported and appends one line per event to a file; it adds ~1 ms per
process. Nothing of flexsim is changed.

    .venv/bin/python benchmarks/sweep_timeline.py [local:1 local:2 ray:2 ...] [--repeat N]
        [--quiet] [--wait-idle 0.9]
"""

from __future__ import annotations

import argparse
import ast
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_sweep  # the same sweep and the same idle measure

ROOT = Path(__file__).resolve().parents[1]

TRACER = r"""
import os, sys, time
_F = os.environ.get("FLEXSIM_TIMELINE")
if _F:
    def ev(name, **kw):
        with open(_F, "a") as f:
            f.write(repr((time.time(), os.getpid(), name, kw)) + "\n")
    ev("interpreter up", argv=" ".join(sys.argv[:2])[-60:])
    import atexit
    atexit.register(lambda: ev("atexit"))
    import functools, importlib.abc

    def wrap(mod, attr, label=None, log_args=None):
        f = getattr(mod, attr)
        @functools.wraps(f)
        def w(*a, **k):
            extra = log_args(a, k) if log_args else {}
            c0 = time.process_time()
            ev((label or attr) + ">", **extra)
            try:
                return f(*a, **k)
            finally:
                ev((label or attr) + "<", cpu=round(time.process_time() - c0, 4), **extra)
        setattr(mod, attr, w)

    def p_point(m):
        wrap(m, "warm")
        wrap(m, "run_point", "point", lambda a, k: {"i": a[1]})
    def p_exec(m):
        wrap(m, "execute")
        for n in ("_local", "_ray"):
            if hasattr(m, n):
                f = getattr(m, n)
                def gen(*a, _f=f, _n=n, **k):
                    ev(_n + ">")
                    yield from _f(*a, **k)
                    ev(_n + "<")
                setattr(m, n, gen)
    def p_report(m):
        for n in ("analyse", "write", "preload"):
            wrap(m, n)
    PATCH = {
        "flexsim.sweep.point": p_point,
        "flexsim.sweep.execute": p_exec,
        "flexsim.sweep.report": p_report,
        "flexsim.sweep.plot": lambda m: wrap(m, "plot"),
        "flexsim.cli.sweep": lambda m: wrap(m, "run", "cli sweep.run"),
        "flexsim.cli.main": lambda m: wrap(m, "main", "cli main"),
        "flexsim.sweep.preload": None,
        "libsumo": None,
        "matplotlib.pyplot": None,
        "ray": None,
    }

    class Hook(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path, target=None):
            if name not in PATCH:
                return None
            for f in sys.meta_path:
                if f is self or not hasattr(f, "find_spec"):
                    continue
                spec = f.find_spec(name, path, target)
                if spec is not None:
                    break
            else:
                return None
            orig = spec.loader.exec_module
            def exec_module(module, orig=orig):
                c0 = time.process_time()
                ev("import " + name + ">")
                orig(module)
                if PATCH[name]:
                    PATCH[name](module)
                ev("import " + name + "<", cpu=round(time.process_time() - c0, 4))
            spec.loader.exec_module = exec_module
            return spec
    sys.meta_path.insert(0, Hook())
"""

SHOWN = (
    "interpreter up",
    "cli main>",
    "cli sweep.run>",
    "execute>",
    "_local>",
    "_ray>",
    "warm>",
    "warm<",
    "_local<",
    "_ray<",
    "execute<",
    "preload>",
    "preload<",
    "write>",
    "plot>",
    "plot<",
    "write<",
    "cli main<",
    "atexit",
    "import flexsim.sweep.preload>",
    "import flexsim.sweep.preload<",
    "import libsumo>",
    "import libsumo<",
    "import matplotlib.pyplot>",
    "import matplotlib.pyplot<",
    "import ray>",
    "import ray<",
)


def once(
    tracer: Path, executor: str, workers: int, quiet: bool, wait_idle: float
) -> dict[str, float]:
    tmp = Path(tempfile.mkdtemp(prefix="flexsim-timeline-"))
    sweep = tmp / "bench36.yaml"
    sweep.write_text(yaml.safe_dump(bench_sweep.SWEEP), encoding="utf-8")
    log = tmp / "timeline.txt"
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), str(tracer), os.environ.get("PYTHONPATH", "")]),
        "FLEXSIM_TIMELINE": str(log),
    }
    cmd = [sys.executable, "-m", "flexsim", "sweep", str(sweep), "--out", str(tmp / "out")]
    cmd += ["--quiet", "--workers", str(workers), "--executor", executor]
    free = bench_sweep.quiet(wait_idle, 60.0) if wait_idle else bench_sweep.idle()
    load = os.getloadavg()[0]
    t0 = time.time()
    done = subprocess.run(
        cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, cwd=tmp
    )
    wall = time.time() - t0
    if done.returncode:
        sys.exit(f"{' '.join(cmd)} failed:\n{done.stderr.decode()[-2000:]}")
    events = [ast.literal_eval(line) for line in log.read_text().splitlines()]
    parent = events[0][1]
    names: dict[int, str] = {}
    for _, pid, _, _ in events:
        names.setdefault(pid, "parent" if pid == parent else f"p{len(names)}")
    points: dict[str, list[tuple[float, float, float]]] = {}  # who -> (start, end, cpu)
    starts: dict[tuple[int, int], float] = {}
    for t, pid, name, kw in events:
        if name == "point>":
            starts[(pid, kw["i"])] = t
        elif name == "point<":
            points.setdefault(names[pid], []).append((starts[(pid, kw["i"])], t, kw["cpu"]))
    print(
        f"== {executor} x{workers}: {wall:.2f} s the command "
        f"(load {load:.2f}, CPU idle before {free:.0%})"
    )
    if not quiet:
        for t, pid, name, kw in events:
            if name in SHOWN:
                extra = f" cpu {kw['cpu']:.2f} s" if "cpu" in kw else ""
                argv = f" ({kw['argv']})" if "argv" in kw and pid != parent else ""
                print(f"  {t - t0:6.2f} {names[pid]:6s} {name}{extra}{argv}")
    first, last = [], []
    for who, pts in points.items():
        walls = [e - s for s, e, _ in pts]
        cpus = [c for _, _, c in pts]
        first.append(pts[0][0] - t0)
        last.append(pts[-1][1] - t0)
        print(
            f"  {who}: {len(pts)} points from {pts[0][0] - t0:.2f} to {pts[-1][1] - t0:.2f} s; "
            f"a point {statistics.median(walls):.3f} s wall, "
            f"{statistics.median(cpus):.3f} s CPU (medians); first {walls[0]:.3f} s"
        )
    every = [p for pts in points.values() for p in pts]
    print(
        f"  all points: {sum(e - s for s, e, _ in every):.2f} s wall, "
        f"{sum(c for _, _, c in every):.2f} s CPU in all"
    )
    return {
        "wall": wall,
        "first point": min(first),
        "points": max(last) - min(first),
        "after": wall - max(last),
        "points CPU": sum(c for _, _, c in every),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*", default=["local:1", "local:2"], help="EXECUTOR:WORKERS")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--quiet", action="store_true", help="only the per-worker lines and summary")
    ap.add_argument(
        "--wait-idle", type=float, default=0.0, metavar="FRACTION", help="as bench_sweep"
    )
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tracer:
        (Path(tracer) / "sitecustomize.py").write_text(TRACER, encoding="utf-8")
        got: dict[str, list[dict[str, float]]] = {}
        for _ in range(args.repeat):
            for run in args.runs:
                executor, _, workers = run.partition(":")
                got.setdefault(run, []).append(
                    once(Path(tracer), executor, int(workers or 1), args.quiet, args.wait_idle)
                )
    for run, rs in got.items():
        print(
            f"{run}: "
            + ", ".join(
                f"{k} {min(r[k] for r in rs):.2f}-{max(r[k] for r in rs):.2f} s" for k in rs[0]
            )
            + " (first point: from the command's start; after: from the last point to the exit)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
