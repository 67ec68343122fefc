"""``flexsim sweep FILE``: run a rule-base generation sweep, derive the rule, write results and plot."""

from __future__ import annotations

import argparse
import os
import threading
from pathlib import Path

EXIT_OK, EXIT_FAILED = 0, 1


def add_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "file",
        metavar="FILE",
        help="sweep file (YAML), e.g. sweeps/broken_light.yaml, "
        "or the name of a shipped sweep (broken_light, cone, left_lane, pedestrian)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=max(1, _cpus()),
        metavar="N",
        help="parallel simulations (one libsumo per process; default: the CPU count)",
    )
    p.add_argument(
        "--executor",
        choices=("local", "ray"),
        default="local",
        help="local process pool (default) or Ray",
    )
    p.add_argument(
        "--ray-address",
        metavar="ADDR",
        help="Ray cluster to connect to (ray.init(address=ADDR)); default: start a local Ray",
    )
    p.add_argument("--out", metavar="DIR", help="output folder (default: out/sweeps/<name>)")
    p.add_argument(
        "--plot",
        metavar="FILE.png",
        help="where to write the plot (default: DIR/plot.png; the shipped figures are viz/sweeps/<name>.png)",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="keep the points an interrupted run of this sweep already wrote to DIR and run the rest",
    )
    p.add_argument(
        "--max-points",
        type=int,
        metavar="N",
        help="run at most N new points, then stop (resume later with --resume)",
    )
    p.add_argument(
        "--rules",
        metavar="DIR",
        help="rule directory holding the rule to regenerate (default: rules/)",
    )
    p.add_argument(
        "--apply",
        action="store_true",
        help="write the derived rule into the rule directory, replacing the hand-written one",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _cpus() -> int:
    import os

    return (
        len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    )


def _sweep_file(name: str) -> Path:
    """A path as given, or a shipped sweep by name (an installed flexsim has no sweeps/ folder)."""
    from flexsim.core import resources

    path = Path(name)
    shipped = resources.data("sweeps", f"{name}.yaml")
    if not path.is_file() and path.name == name and not path.suffix and shipped.is_file():
        return shipped
    return path


def run(args: argparse.Namespace) -> int:
    from flexsim.sweep import execute

    if args.executor == "local":
        execute.start_pool()  # first: the workers' imports overlap everything up to the points
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )
    from rich.table import Table

    from flexsim.cli.outputs import writable
    from flexsim.core.errors import UserError
    from flexsim.sweep import report, spec

    sweep = spec.load(_sweep_file(args.file))
    # outputs belong to the user's working directory, never to the installed package
    out = Path(args.out) if args.out else Path("out") / "sweeps" / sweep.name
    writable(out, "--out" if args.out else "", folder=True)  # before any point runs
    if args.plot:
        writable(args.plot, "--plot")
    # the committed figures under viz/ change only when asked to (--plot viz/sweeps/<name>.png)
    plot_path = Path(args.plot) if args.plot else out / "plot.png"
    rules_dir = Path(args.rules) if args.rules else None
    if args.max_points is not None and args.max_points < 0:
        raise UserError(f"--max-points {args.max_points}: must be 0 or more")
    console = Console(stderr=True)
    total = len(sweep.points())
    console.print(
        f"sweep {sweep.name}: {sweep.scenario}, {sweep.grid_text()}, "
        f"{args.workers} worker(s), executor {args.executor}"
    )
    columns = (
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[rate]}"),
        TextColumn("left"),
        TimeRemainingColumn(),
        TextColumn("elapsed"),
        TimeElapsedColumn(),
        TextColumn("{task.fields[last]}"),
    )
    import time

    with Progress(*columns, console=console, disable=args.quiet, transient=False) as bar:
        task = bar.add_task("points", total=total, rate="", last="")
        t0 = time.perf_counter()
        first: list[int] = []

        def progress(done: int, n: int, row: dict) -> None:
            if not first:
                first.append(done - 1)
            rate = (done - first[0]) / max(time.perf_counter() - t0, 1e-9)
            bar.update(
                task, completed=done, rate=f"{rate:.1f} pt/s", last=f"last: {row['outcome']}"
            )

        done0 = 0
        if args.resume:
            p = out / execute.POINTS_FILE
            with (
                p.open(encoding="utf-8", errors="replace") if p.exists() else open(os.devnull) as fh
            ):
                done0 = max(0, sum(1 for line in fh if line.endswith("\n")) - 1)
        bar.update(task, completed=min(done0, total))
        # the results' imports while the points run (this process waits for its workers then)
        preload = threading.Thread(target=report.preload, name="flexsim-preload", daemon=True)
        preload.start()
        try:
            ex = execute.execute(
                sweep,
                out,
                workers=args.workers,
                executor=args.executor,
                ray_address=args.ray_address,
                resume=args.resume,
                max_points=args.max_points,
                progress=progress,
            )
        finally:
            preload.join()  # never left importing while the interpreter exits
    an = report.analyse(sweep, ex.rows, rules_dir)
    files = report.write(
        sweep,
        ex.rows,
        an,
        out,
        plot_path=plot_path,
        rules_dir=rules_dir,
        extra={
            "ran": ex.ran,
            "resumed": ex.resumed,
            "wall_s": round(ex.wall_s, 3),
            "workers": args.workers,
            "executor": args.executor,
            "complete": ex.complete,
        },
    )

    t = Table(
        title=f"sweep {sweep.name}: {len(ex.rows)}/{total} points ({ex.ran} run now, {ex.resumed} resumed) "
        f"in {ex.wall_s:.1f} s"
    )
    t.add_column("outcome")
    t.add_column("points", justify="right")
    for k, v in an.counts.items():
        t.add_row(k, str(v))
    Console().print(t)
    if an.region is not None:
        rt = Table(title=f"largest safe region ({an.region.size} points; values in the axis' unit)")
        for col in ("axis (unit)", "from", "to", "margin below", "margin above", "rule condition"):
            rt.add_column(col)
        for k, a in enumerate(sweep.axes):
            lo, hi = an.region.lo[k], an.region.hi[k]
            mb, ma = an.region.face_margins[k]
            rt.add_row(
                a.label,
                f"{a.values[lo]:g}",
                f"{a.values[hi]:g}",
                "-" if mb is None else f"{mb:g}",
                "-" if ma is None else f"{ma:g}",
                ", ".join(a.conditions) or "(none: must hold over all)",
            )
        Console().print(rt)
    if an.bounds:
        bt = Table(title="derived bounds (observed when the program is submitted)")
        for col in (
            "condition (unit)",
            "min",
            "max",
            "observed in region",
            "margin min",
            "margin max",
        ):
            bt.add_column(col)
        from flexsim.sweep.plot import CONDITION_UNITS

        for b in an.bounds:
            f = lambda v: "-" if v is None else f"{v:g}"
            obs = "-" if b.observed is None else f"{b.observed[0]:g} .. {b.observed[1]:g}"
            bt.add_row(
                f"{b.condition} ({CONDITION_UNITS.get(b.condition, '-')})",
                f(b.min),
                f(b.max),
                obs,
                f(b.margin_min),
                f(b.margin_max),
            )
        Console().print(bt)
    for n in an.notes:
        print(f"note: {n}")
    for k, v in files.items():
        print(f"{k}: {v}")
    if args.apply:
        if an.rule is None:
            print("--apply: no rule derived, nothing written")
            return EXIT_FAILED
        print(f"applied: {report.apply(an)} ({an.rule['id']})")
    if not ex.complete:
        print(f"incomplete: {total - len(ex.rows)} points not run yet; continue with --resume")
        return EXIT_OK
    return EXIT_OK if an.rule is not None or sweep.rule_id is None else EXIT_FAILED
