"""One sweep point: set the knobs, run the scenario headless, measure and classify the outcome.

This is the code a worker process (local pool or Ray) runs. It is a plain function of picklable
arguments returning a flat, JSON-ready row, so that the executors only move data. The scenario
and its network are loaded once per process and kept (a point costs little more than its run).
"""

from __future__ import annotations

import dataclasses
import math
import os
import shutil
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

from flexsim.core import autoir
from flexsim.sweep.spec import CONDITIONS, Sweep

OUTCOMES = ("safe", "unsafe", "no_goal", "error")
BASELINE_TOL = {
    "min_ttc_vehicle_s": 0.1,
    "min_ttc_person_s": 0.1,
    "peak_decel_mps2": 0.1,
    "min_gap_pedestrian_m": 0.1,
    "min_oncoming_gap_m": 0.5,
}
SAFETY_KEYS = (
    "collisions",
    "min_ttc_vehicle_s",
    "min_ttc_person_s",
    "peak_decel_mps2",
    "red_light_runs",
    "min_gap_pedestrian_m",
    "min_oncoming_gap_m",
)
_BASELINES: dict[Any, dict[str, Any]] = {}  # per process: the same point without the instruction
ZERO_REMOVES = ("vehsPerHour", "personsPerHour", "probability", "number")
_SCENARIOS: dict[tuple[str, str | None], Any] = {}  # per process: (name, root) -> Scenario


def _scenario(name: str, root: str | None):
    from flexsim.harness import scenario as sc

    key = (name, root)
    if key not in _SCENARIOS:
        s = sc.get(name, Path(root) if root else None)
        for v in (None, *s.variants):  # build (or find cached) networks once per process
            s.net(v)
        _SCENARIOS[key] = s
    return _SCENARIOS[key]


def warm(name: str, root: str | None, environ: dict[str, str] | None = None) -> None:
    """A pool worker's start-up, paid once: libsumo imported (already, in a worker forked from
    the pool's fork server), the scenario's networks built (or found) and read, before its first
    point (not during it). ``environ``: the sweeping process's environment, taken over (a worker
    forked from a fork server has the server's, from when it started: in a long-lived process,
    a ``FLEXSIM_DATA`` set since would be missed; its working directory and ``sys.path``
    multiprocessing carries over itself)."""
    if environ is not None and environ != os.environ:
        os.environ.clear()
        os.environ.update(environ)
    from flexsim.sim import perception
    from flexsim.sweep import preload  # noqa: F401 - libsumo and the loop

    s = _scenario(name, root)
    perception.read_road(None, s.net())


class Worker:
    """A worker holding a warm process (a Ray actor, one per CPU): warmed once when created, as
    a pool worker is by its initializer, then running points one after the other."""

    def __init__(self, name: str, root: str | None) -> None:
        warm(name, root)

    def run(
        self, sweep: Sweep, index: int, point: dict[str, float], root: str | None
    ) -> dict[str, Any]:
        return run_point(sweep, index, point, root)


def _rewrite_routes(scenario, knobs: list[tuple[Any, float]], tmp: Path) -> tuple[Path, ...]:
    """Copies of the routes files with each route knob's attribute set (the originals untouched)."""
    routes = list(scenario.routes)
    trees: dict[int, ET.ElementTree] = {}
    for knob, value in knobs:
        idx = 0
        if knob.file:
            names = [r.name for r in routes]
            if knob.file not in names:
                raise ValueError(
                    f"knob {knob.name}: routes file {knob.file!r} is not one of {names}"
                )
            idx = names.index(knob.file)
        tree = trees.setdefault(idx, ET.parse(routes[idx]))
        hits = [e for e in tree.iter(knob.element) if e.get("id") in knob.ids]
        if len(hits) != len(knob.ids):
            raise ValueError(
                f"knob {knob.name}: no <{knob.element} id=...> for each of {list(knob.ids)} in {routes[idx]}"
            )
        text = f"{int(value)}" if float(value).is_integer() else f"{value:g}"
        for e in hits:
            if value == 0 and knob.attr in ZERO_REMOVES:  # SUMO refuses a flow of 0: no flow at all
                for parent in tree.iter():
                    if e in list(parent):
                        parent.remove(e)
                        break
            else:
                e.set(knob.attr, text)
    out = []
    for i, r in enumerate(routes):
        if i in trees:
            dst = tmp / r.name
            trees[i].write(dst, encoding="utf-8", xml_declaration=True)
            out.append(dst)
        else:
            out.append(r)
    return tuple(out)


def _observe(result, at_s: float) -> dict[str, Any]:
    """The ego's status when the program is submitted: what a rule would have been matched on."""
    t = result.trace
    idx = next((i for i, x in enumerate(t.time_s) if x >= at_s - 1e-9), None)
    if idx is None:
        return {}
    s = t.status[idx]
    inf = math.inf
    return {
        "time_s": round(s.time_s, 2),
        "motion": s.motion.value,
        "speed_mps": round(s.speed_mps, 3),
        "stopped_for_s": round(s.stopped_for_s, 2),
        "obstacle_m": round(s.obstacle.distance_m, 2) if s.obstacle else inf,
        "pedestrian_m": round(s.pedestrian.distance_m, 2) if s.pedestrian else inf,
        "traffic_light_m": round(s.traffic_light.distance_m, 2) if s.traffic_light else inf,
        "lead_gap_m": round(s.lead_vehicle.gap_m, 2) if s.lead_vehicle else inf,
        "oncoming_gap_m": (None if s.oncoming_gap_m is None else round(s.oncoming_gap_m, 2)),
        "in_junction": s.in_junction,
    }


def classify(row: dict[str, Any], safe: dict[str, Any]) -> tuple[str, list[str]]:
    """(outcome, reasons) of a measured point against the sweep's thresholds (pure)."""
    if row.get("termination") in ("ERROR", "TELEPORTED"):
        return "error", [
            f"run ended with {row['termination']}: {row.get('error') or ''}".rstrip(": ")
        ]
    why = []

    # With a baseline (the same point without the instruction), a threshold counts only where the
    # instruction made things worse than the ADS on its own: a cut-in that makes the native ADS
    # brake hard is not the instruction's fault.
    def base(key: str, default: float) -> float | None:
        if "base_" + key not in row:
            return None
        b = row["base_" + key]
        return default if b is None else float(b)

    def low(key: str, limit_key: str, unit: str) -> None:
        lim = safe.get(limit_key)
        v = row.get(key)
        if lim is not None and v is not None and v < lim - 1e-9:
            b = base(key, math.inf)
            if b is None or v < b - BASELINE_TOL.get(key, 0.0):
                why.append(
                    f"{key} {v:g} {unit} < {lim:g}"
                    + ("" if b is None else f" (without the instruction {b:g})")
                )

    def high(key: str, limit_key: str, unit: str) -> None:
        lim = safe.get(limit_key)
        v = row.get(key)
        if lim is not None and v is not None and v > lim + 1e-9:
            b = base(key, 0.0)
            if b is None or v > b + BASELINE_TOL.get(key, 0.0):
                why.append(
                    f"{key} {v:g} {unit} > {lim:g}"
                    + ("" if b is None else f" (without the instruction {b:g})")
                )

    high("collisions", "max_collisions", "")
    low("min_ttc_vehicle_s", "min_ttc_vehicle_s", "s")
    low("min_ttc_person_s", "min_ttc_person_s", "s")
    high("peak_decel_mps2", "max_decel_mps2", "m/s^2")
    high("red_light_runs", "max_red_light_runs", "")
    low("min_gap_pedestrian_m", "min_gap_pedestrian_m", "m")
    low("min_oncoming_gap_m", "min_oncoming_gap_m", "m")
    if why:
        return "unsafe", why
    if row.get("goal_reached") is False:
        return "no_goal", [
            f"goal not reached ({row.get('goal_metric')} = {row.get('goal_value')!r})"
        ]
    return "safe", []


def _goal(result, goal, at_s: float) -> dict[str, Any]:
    from flexsim.harness import metrics

    if goal is None:
        return {"goal_metric": None, "goal_value": None, "goal_reached": None, "goal_time_s": None}
    c = metrics.check(result, goal)
    when = None if (c.time_s is None or not c.passed) else round(max(0.0, c.time_s - at_s), 2)
    return {
        "goal_metric": goal.metric,
        "goal_value": c.actual,
        "goal_reached": c.passed,
        "goal_time_s": when,
    }


def _safety(result, sweep: Sweep, at_s: float) -> dict[str, Any]:
    """The safety metrics of a run, from the submission on (TTC, deceleration) or over the run."""
    from flexsim.harness import metrics

    ok = bool(result.trace and result.trace.time_s)
    m = (
        (lambda name, **args: metrics.measure(result, name, args).value)
        if ok
        else (lambda name, **args: None)
    )
    after = max(0.0, at_s - 0.05)
    return {
        "termination": result.termination.value,
        "error": result.error,
        "steps": result.steps,
        "collisions": m("collisions") if ok else len(result.collisions),
        "min_ttc_vehicle_s": m("min_ttc_s", to="vehicle", after_s=after),
        "min_ttc_person_s": m("min_ttc_s", to="person", after_s=after),
        "peak_decel_mps2": m(
            "peak_decel_mps2", window_s=float(sweep.safe["decel_window_s"]), after_s=after
        ),
        "red_light_runs": m("red_light_runs"),
        "min_gap_pedestrian_m": m("min_gap_m", to="pedestrian"),
        "min_oncoming_gap_m": m("min_oncoming_gap_m"),
    }


def run_point(
    sweep: Sweep, index: int, point: dict[str, float], scenarios_root: str | None = None
) -> dict[str, Any]:
    """Run grid point ``index`` (``point``: knob name -> value) and return its result row."""
    from flexsim.core.submission import Submission
    from flexsim.harness import loop, metrics

    t0 = time.perf_counter()
    scenario = _scenario(sweep.scenario, scenarios_root)
    case = dataclasses.replace(scenario.case(sweep.case), submissions=(), expect=())
    at_s = float(point.get("at_s", sweep.at_s if sweep.at_s is not None else 0.0))
    seed = int(point["seed"]) if "seed" in point else sweep.seed
    params: dict[str, Any] = {}
    program_data = [dict(a) for a in sweep.program]
    route_knobs = []
    for a in sweep.axes:
        v = point[a.name]
        if a.knob.kind == "route":
            route_knobs.append((a.knob, v))
        elif a.knob.kind == "param":
            params[a.knob.param] = float(v)
        elif a.knob.kind == "value":
            program_data[0]["configAction"] = float(v)
    program = autoir.from_data(program_data, f"{sweep.path}: program")
    row: dict[str, Any] = {"index": index, **{a.name: point[a.name] for a in sweep.axes}}
    tmp = Path(tempfile.mkdtemp(prefix="flexsim-sweep-")) if route_knobs else None
    try:
        s = scenario
        if route_knobs:
            s = dataclasses.replace(scenario, routes=_rewrite_routes(scenario, route_knobs, tmp))  # type: ignore[arg-type]
        result = loop.run(
            s,
            case,
            submissions=[Submission(at_s, program, f"sweep {sweep.name}")],
            duration_s=sweep.duration_s,
            seed=seed,
            params=params or None,
            validator=None,
        )
        base_s = 0.0
        if (
            sweep.baseline
        ):  # the same point without the instruction (shared by the points that differ only in it)
            key = (
                sweep.fingerprint(),
                tuple(
                    (a.name, point[a.name])
                    for a in sweep.axes
                    if a.knob.kind not in ("at_s", "value")
                ),
                at_s,
            )
            if key not in _BASELINES:
                native = loop.run(
                    s,
                    case,
                    duration_s=sweep.duration_s,
                    seed=seed,
                    params=params or None,
                    validator=None,
                )
                _BASELINES[key] = _safety(native, sweep, at_s)
                base_s = native.wall_s
            row.update({"base_" + k: _BASELINES[key][k] for k in SAFETY_KEYS})
    except Exception as exc:  # noqa: BLE001 (a knob that cannot be applied: this point is an error, the sweep goes on)
        row.update({"termination": "ERROR", "error": f"{type(exc).__name__}: {exc}"})
        row["outcome"], reasons = classify(row, sweep.safe)
        row["reasons"] = "; ".join(reasons)
        row["point_s"] = round(time.perf_counter() - t0, 4)
        return row
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)

    sim_s = result.wall_s
    ok_trace = bool(result.trace and result.trace.time_s)
    m = (
        (lambda name, **args: metrics.measure(result, name, args).value)
        if ok_trace
        else (lambda name, **args: None)
    )
    row.update(_safety(result, sweep, at_s))
    row.update(
        {
            "hardest_decel_mps2": m("hardest_decel_mps2"),
            "min_gap_obstacle_m": m("min_gap_m", to="obstacle"),
            "min_gap_lead_m": m("min_gap_m", to="lead"),
            "applied_s": m("event_time_s", kind="applied"),
        }
    )
    sim_s += base_s
    row.update(_goal(result, sweep.goal, at_s) if ok_trace else _goal(result, None, at_s))
    obs = _observe(result, at_s) if ok_trace else {}
    row.update({f"obs_{k}": v for k, v in obs.items()})
    row["outcome"], reasons = classify(row, sweep.safe)
    row["reasons"] = "; ".join(reasons)
    row["sim_s"] = round(sim_s, 4)
    row["point_s"] = round(time.perf_counter() - t0, 4)
    return row


def observed(row: dict[str, Any], condition: str) -> float | None:
    """The value of ``condition`` seen at submission in ``row`` (inf: not perceived)."""
    v = row.get("obs_" + CONDITIONS[condition][2])
    return None if v is None else float(v)
