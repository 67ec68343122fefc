"""Running a sweep's points: a local process pool or Ray, with results kept as they arrive.

libsumo is one simulation per process, so parallel points are parallel processes: a pool of
workers forked from a fork server (``forkserver``: a clean single-threaded process, started before
the command imports or reads anything else, that has imported libsumo and the loop once:
:mod:`flexsim.sweep.preload`; so no worker inherits a simulator or threads, and none pays the
imports), or Ray actors, one per CPU, each warmed once and running one point at a time. Every
finished point is appended to ``points.jsonl`` in the output folder at once (one whole JSON line
per write, flushed and fsync-ed), so an interrupted sweep loses at most the points that were
running; ``resume`` cuts a partial last line off (a kill while writing), reads the file back and
runs only the points it lacks; an empty file is a fresh start. A file written by a different
sweep definition is refused rather than mixed in.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import threading
import time
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from flexsim.core import resources
from flexsim.core.errors import UserError

if TYPE_CHECKING:  # this module stays light: start_pool() runs before the command's imports
    from flexsim.sweep.spec import Sweep

EXECUTORS = ("local", "ray")
POINTS_FILE = "points.jsonl"
_RAY_STOPPING: threading.Thread | None = None  # a Ray this module started, being shut down

Progress = Callable[[int, int, dict[str, Any]], None]  # (done, total, row)


@dataclass
class Execution:
    rows: list[dict[str, Any]]  # every point's row, in grid order (those run and those resumed)
    ran: int  # points run by this call
    resumed: int  # points read back from an earlier, interrupted run
    wall_s: float
    complete: bool  # every grid point has a row


def _recover(path: Path) -> None:
    """Cut a partial last line (a run killed while writing it) off the file, so that the next
    row starts on a line of its own instead of being glued to half a row."""
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    if end < len(data):
        with path.open("r+b") as f:
            f.truncate(end)
            f.flush()
            os.fsync(f.fileno())


def _read_points(path: Path, sweep: Sweep) -> dict[int, dict[str, Any]]:
    _recover(path)
    rows: dict[int, dict[str, Any]] = {}
    with path.open(encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    if not lines:  # empty (or only a partial header): nothing to resume, the header is written anew
        return rows
    try:
        header = json.loads(lines[0])
    except json.JSONDecodeError:
        header = {}
    if not isinstance(header, dict) or header.get("fingerprint") != sweep.fingerprint():
        fp = header.get("fingerprint") if isinstance(header, dict) else None
        raise UserError(
            f"{path}: written by another sweep definition (fingerprint {fp!r}, "
            f"this sweep {sweep.fingerprint()!r}); run without --resume to start afresh, or use another --out"
        )
    n = len(sweep.points())
    for line in lines[1:]:
        try:
            row = json.loads(line)
            i = int(row["index"])
        except (
            json.JSONDecodeError,
            KeyError,
            TypeError,
            ValueError,
        ):  # damaged: run that point again
            continue
        if 0 <= i < n:
            rows[i] = row
    return rows


def _append(f: Any, record: dict[str, Any]) -> None:
    """One whole line per write, on disk before the next point is counted as done."""
    f.write(json.dumps(record) + "\n")
    f.flush()
    os.fsync(f.fileno())


def _context() -> Any:
    """The pool's start method: a fork server preloaded with what a point needs (spawn where
    there is no forkserver: each worker imports for itself)."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["flexsim.sweep.preload"])  # before the server starts, or no effect
    return ctx


def start_pool() -> None:
    """Start the local pool's fork server now, so that its imports (~1 s) overlap the command's
    own imports and reading of the sweep instead of following them; the workers are forked
    from it when the points start. Started once per process; a no-op without forkserver."""
    if _context().get_start_method() == "forkserver":
        from multiprocessing import forkserver

        forkserver.ensure_running()


def pool(scenario: str, workers: int, root: str | None) -> ProcessPoolExecutor:
    """The local pool: each worker pays its start-up (the scenario and its network read) once,
    in the initializer, which also hands it this process's environment as it is now."""
    from flexsim.sweep.point import warm

    return ProcessPoolExecutor(
        max_workers=workers,
        mp_context=_context(),
        initializer=warm,
        initargs=(scenario, root, dict(os.environ)),
    )


def _local(
    sweep: Sweep, todo: list[tuple[int, dict]], workers: int, root: str | None
) -> Iterable[dict]:
    from flexsim.sweep.point import run_point

    with pool(sweep.scenario, workers, root) as pool_:
        # keep a bounded number of points in flight so that stopping early wastes little
        queue = list(todo)
        running = set()
        try:
            while queue or running:
                while queue and len(running) < 2 * workers:
                    i, p = queue.pop(0)
                    running.add(pool_.submit(run_point, sweep, i, p, root))
                done, running = wait(running, return_when=FIRST_COMPLETED)
                for f in done:
                    yield f.result()
        finally:
            for f in running:
                f.cancel()


def _reachable(address: str, timeout_s: float = 5.0) -> None:
    """Fail fast on an address nobody listens at (Ray itself retries for minutes)."""
    import socket

    if address in ("auto", "local"):
        return
    hostport = address.split("://", 1)[-1].rsplit("/", 1)[0]
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit():
        raise UserError(f"--ray-address {address!r}: expected HOST:PORT, ray://HOST:PORT or auto")
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise UserError(
            f"--ray-address {address!r}: nothing answers at {host}:{port} ({exc}); "
            "start the cluster (ray start --head) or leave --ray-address out for a local Ray"
        ) from None


def _ray(
    sweep: Sweep, todo: list[tuple[int, dict]], workers: int, root: str | None, address: str | None
) -> Iterable[dict]:
    try:
        import ray
    except ImportError:
        raise UserError(
            "--executor ray needs Ray: pip install 'flexsim[ray]' (or pip install ray)"
        ) from None
    global _RAY_STOPPING
    if _RAY_STOPPING is not None:  # the last sweep's Ray, still stopping: finished first
        _RAY_STOPPING.join()
        _RAY_STOPPING = None
    started = False
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"ignore_reinit_error": True, "log_to_driver": False}
        if address:
            _reachable(address)
            kwargs["address"] = address
        else:
            kwargs.update(num_cpus=workers, include_dashboard=False)
        # the workers import flexsim from this checkout, or as installed (a cluster needs flexsim
        # installed on every node, and the scenario files at the same path or on a shared disk)
        repo = resources.checkout()
        paths = [
            *([str(repo)] if repo else []),
            *([os.environ["PYTHONPATH"]] if os.environ.get("PYTHONPATH") else []),
        ]
        env = {"PYTHONPATH": os.pathsep.join(paths)} if paths else {}
        inherit: dict[str, str] = {}
        if address:
            if env:
                kwargs["runtime_env"] = {"env_vars": env}
        else:
            # a local Ray's raylet, and the workers it starts, inherit this process's
            # environment, set for the start only: a runtime env made the first tasks wait ~3 s
            # more (its agent sets each worker up)
            inherit = env
        saved = {k: os.environ.get(k) for k in inherit}
        os.environ.update(inherit)
        try:
            ray.init(**kwargs)
        except Exception as exc:  # noqa: BLE001 (a wrong address: the user's input)
            raise UserError(f"--ray-address {address!r}: cannot connect to Ray: {exc}") from None
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
        started = True
    from flexsim.sweep.point import Worker

    # an actor per CPU, warmed once (imports, the network read) like a pool worker, rather than
    # a task per point whose first one in each Ray worker paid the imports (0.4-0.5 s); no more
    # actors than the cluster has CPUs, or points queued at an actor never placed would wait
    cpus = int(ray.cluster_resources().get("CPU", workers))
    actor = ray.remote(num_cpus=1, max_restarts=1, max_task_retries=1)(Worker)
    actors = [actor.remote(sweep.scenario, root) for _ in range(max(1, min(workers, cpus)))]
    sweep_ref = ray.put(sweep)
    queue = list(todo)
    running: dict[Any, Any] = {}  # a point's result ref -> the actor running it
    try:
        for a in actors * 2:  # two points each: the next one waits at the actor, not here
            if queue:
                i, p = queue.pop(0)
                running[a.run.remote(sweep_ref, i, p, root)] = a
        while running:
            (ref,), _ = ray.wait(list(running), num_returns=1)
            a = running.pop(ref)
            if queue:
                i, p = queue.pop(0)
                running[a.run.remote(sweep_ref, i, p, root)] = a
            yield ray.get(ref)
    finally:
        for a in actors:  # what they still run or hold is dropped with them
            ray.kill(a)
        if started:
            # Ray stops its processes one after the other, waiting up to a second for each
            # (1.2-1.7 s measured): in the background while the results and the plot are
            # written; a non-daemon thread, so the interpreter waits for it before exiting
            _RAY_STOPPING = threading.Thread(target=ray.shutdown, name="flexsim-ray-shutdown")
            _RAY_STOPPING.start()


def execute(
    sweep: Sweep,
    out: Path,
    *,
    workers: int = 1,
    executor: str = "local",
    ray_address: str | None = None,
    resume: bool = False,
    max_points: int | None = None,
    progress: Progress | None = None,
    scenarios_root: Path | None = None,
) -> Execution:
    """Run the sweep's missing points and return every row (grid order)."""
    if executor not in EXECUTORS:
        raise UserError(f"executor {executor!r} is not allowed; use one of {', '.join(EXECUTORS)}")
    if workers < 1:
        raise UserError(f"--workers {workers}: must be at least 1")
    from flexsim.harness import scenario as sc

    s = sc.get(
        sweep.scenario, scenarios_root
    )  # build the networks once, before the workers race to
    for v in (None, *s.variants):
        s.net(v)
    out.mkdir(parents=True, exist_ok=True)
    path = out / POINTS_FILE
    rows: dict[int, dict[str, Any]] = {}
    if resume and path.exists():
        rows = _read_points(path, sweep)
    elif path.exists():
        path.unlink()
    resumed = len(rows)
    points = sweep.points()
    todo = [(i, p) for i, p in enumerate(points) if i not in rows]
    if max_points is not None:
        todo = todo[:max_points]
    root = str(scenarios_root) if scenarios_root else None
    t0 = time.perf_counter()
    ran = 0
    new_file = not path.exists() or path.stat().st_size == 0
    with path.open("a", encoding="utf-8") as f:
        if new_file:
            _append(
                f,
                {
                    "sweep": sweep.name,
                    "file": str(sweep.path),
                    "fingerprint": sweep.fingerprint(),
                    "grid": sweep.grid_text(),
                },
            )
        if todo:
            source = (
                _local(sweep, todo, workers, root)
                if executor == "local"
                else _ray(sweep, todo, workers, root, ray_address)
            )
            for row in source:
                rows[int(row["index"])] = row
                _append(f, row)
                ran += 1
                if progress is not None:
                    progress(len(rows), len(points), row)
    ordered = [rows[i] for i in sorted(rows)]
    return Execution(ordered, ran, resumed, time.perf_counter() - t0, len(rows) == len(points))
