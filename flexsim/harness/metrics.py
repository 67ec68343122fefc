"""Outcome metrics of a run, and the expectations of a case checked against them.

A metric is a pure function of the finished run (its trace, events, collisions) returning a
:class:`Measure`: a value, its unit and, where it has one, the simulation time it refers to.
Expectations in a manifest name a metric and a comparison; every check reports expected value,
actual value and unit. The rule-base sweeps read the same metrics.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from flexsim.core.catalog import suggest
from flexsim.core.errors import UserError
from flexsim.core.status import Motion, StopReason


@dataclass(frozen=True)
class Expectation:
    metric: str
    args: dict[str, Any]
    equals: Any = None
    min: float | None = None
    max: float | None = None
    approx: float | None = None
    tol: float | None = None
    why: str = ""


@dataclass(frozen=True)
class Measure:
    value: Any
    unit: str = "-"
    time_s: float | None = None


@dataclass(frozen=True)
class Check:
    metric: str
    expected: str
    actual: Any
    unit: str
    time_s: float | None
    passed: bool
    why: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {
            "metric": self.metric,
            "expected": self.expected,
            "actual": self.actual,
            "unit": self.unit,
            "time_s": self.time_s,
            "passed": self.passed,
            "why": self.why,
        }


Metric = Callable[..., Measure]
METRICS: dict[str, Metric] = {}


def metric(fn: Metric) -> Metric:
    METRICS[fn.__name__] = fn
    return fn


def _steps(result):
    t = result.trace
    return zip(t.time_s, t.status, t.ego_lane, t.params, strict=True)


@metric
def collisions(result) -> Measure:
    """Collisions SUMO detected that involve the ego."""
    ego = result.ego
    n = [c for c in result.collisions if ego in (c["collider"], c["victim"])]
    return Measure(len(n), "count", n[0]["time_s"] if n else None)


@metric
def teleports(result) -> Measure:
    return Measure(len(result.teleports), "count")


@metric
def red_light_runs(result) -> Measure:
    runs = result.red_light_runs
    return Measure(len(runs), "count", runs[0]["time_s"] if runs else None)


@metric
def reached_edge(result, edge: str) -> Measure:
    """Whether the ego was ever on ``edge`` (or left the network after it, route completed)."""
    for t, lane in zip(result.trace.time_s, result.trace.ego_lane, strict=True):
        if lane.rsplit("_", 1)[0] == edge:
            return Measure(True, "bool", t)
    return Measure(False, "bool")


@metric
def stop_gap_m(result, to: str) -> Measure:
    """The ego's gap to ``to`` (pedestrian, obstacle, light, lead) when it first came to a stop for it.

    For a pedestrian it is the distance perception reports: to the person, or, for someone on or
    predicted onto a zebra crossing, to the crossing's near edge (where the margin is kept from;
    the person is farther, inside the crossing)."""
    reason = {
        "pedestrian": StopReason.PEDESTRIAN,
        "obstacle": StopReason.OBSTACLE,
        "light": StopReason.RED_LIGHT,
        "lead": StopReason.LEAD_VEHICLE,
    }
    if to not in reason:
        raise UserError(f"stop_gap_m: 'to' must be one of {', '.join(reason)}, got {to!r}")
    for t, s, _lane, _p in _steps(result):
        if s.motion is not Motion.STOPPED or s.stop_reason is not reason[to]:
            continue
        if to == "pedestrian" and s.pedestrian is not None:
            return Measure(round(s.pedestrian.distance_m, 3), "m", t)
        if to == "obstacle" and s.obstacle is not None:
            return Measure(round(s.obstacle.distance_m, 3), "m", t)
        if to == "light" and s.traffic_light is not None:
            return Measure(round(s.traffic_light.distance_m, 3), "m", t)
        if to == "lead" and s.lead_vehicle is not None:
            return Measure(round(s.lead_vehicle.gap_m, 3), "m", t)
    return Measure(None, "m")


@metric
def min_gap_m(result, to: str) -> Measure:
    """The smallest gap to ``to`` (pedestrian, obstacle, lead) over the run."""
    if to not in ("pedestrian", "obstacle", "lead"):
        raise UserError(f"min_gap_m: 'to' must be one of pedestrian, obstacle, lead, got {to!r}")
    best, when = math.inf, None
    for t, s, _lane, _p in _steps(result):
        obj = {"pedestrian": s.pedestrian, "obstacle": s.obstacle, "lead": s.lead_vehicle}[to]
        if obj is None:
            continue
        gap = obj.gap_m if to == "lead" else obj.distance_m
        if gap < best:
            best, when = gap, t
    return Measure(None if when is None else round(best, 3), "m", when)


@metric
def stopped_at_end(result) -> Measure:
    s = result.trace.status[-1]
    return Measure(s.motion is Motion.STOPPED, "bool", s.time_s)


@metric
def max_speed_mps(result, after_s: float = 0.0, until_s: float = math.inf) -> Measure:
    best, when = 0.0, None
    for t, v in zip(result.trace.time_s, result.trace.ego_speed_mps, strict=True):
        if after_s <= t <= until_s and v > best:
            best, when = v, t
    return Measure(round(best, 3), "m/s", when)


@metric
def hardest_decel_mps2(result) -> Measure:
    """The largest speed drop per second between two steps (positive)."""
    t, v = result.trace.time_s, result.trace.ego_speed_mps
    best, when = 0.0, None
    for i in range(1, len(v)):
        d = (v[i - 1] - v[i]) / (t[i] - t[i - 1])
        if d > best:
            best, when = d, t[i]
    return Measure(round(best, 3), "m/s^2", when)


@metric
def emergency_brakes(result, tolerance: float = 0.1) -> Measure:
    """How many times the ego braked harder than ``|normal.min_acc|`` (in effect then) plus
    ``tolerance``: each run of such steps counts once. The planner brakes so only for what it
    could not see coming in time; the time is the first of them."""
    t, v, params = result.trace.time_s, result.trace.ego_speed_mps, result.trace.params
    count, first, inside = 0, None, False
    for i in range(1, len(v)):
        comfort = -float(params[i - 1]["normal.min_acc"]) if i - 1 < len(params) else 1.0
        hard = (v[i - 1] - v[i]) / (t[i] - t[i - 1]) > comfort + tolerance
        if hard and not inside:
            count += 1
            first = t[i] if first is None else first
        inside = hard
    return Measure(count, "count", first)


@metric
def lane_changes(result, after_s: float = 0.0) -> Measure:
    """How often the ego's lane rank changed on its own road (not counting the opposite lane)."""
    n, prev, first = 0, None, None
    for t, s, lane, _p in _steps(result):
        if lane.startswith(":") or t < after_s:
            continue
        if prev is not None and s.lane_index != prev:
            n += 1
            first = first or t
        prev = s.lane_index
    return Measure(n, "count", first)


def _window(result, param: str | None) -> tuple[float, float]:
    """From the first activation of ``param`` to its rollback (the whole run without one)."""
    start, end = 0.0, result.trace.time_s[-1]
    if param is None:
        return start, end
    applied = [e for e in result.events if e.kind == "applied" and e.param == param]
    if not applied:
        return math.inf, math.inf
    start = applied[0].time_s
    rolled = [
        e
        for e in result.events
        if e.kind == "rolled_back" and e.param == param and e.time_s >= start
    ]
    return start, (rolled[-1].time_s if rolled else end)


def _lane_is(s, lane: str) -> bool:
    return (
        (s.is_leftmost if lane == "leftmost" else s.is_rightmost)
        if lane in ("leftmost", "rightmost")
        else False
    )


@metric
def reached_lane_after_s(result, lane: str, param: str | None = None) -> Measure:
    """Seconds from the activation of ``param`` until the ego is in the ``lane`` (leftmost/rightmost)."""
    start, end = _window(result, param)
    for t, s, ln, _p in _steps(result):
        if start <= t <= end and not ln.startswith(":") and _lane_is(s, lane):
            return Measure(round(t - start, 2), "s", t)
    return Measure(None, "s")


@metric
def lane_fraction(
    result,
    lane: str,
    param: str | None = None,
    after_s: float | None = None,
    until_s: float | None = None,
    strict: bool = False,
) -> Measure:
    """Share of the time in ``lane``, from first reaching it until the override of ``param`` ends
    (or within ``after_s`` .. ``until_s``); ``strict``: of the whole window, reached or not."""
    start, end = _window(result, param)
    start = start if after_s is None else max(start, after_s)
    end = end if until_s is None else min(end, until_s)
    inside = total = 0
    reached = strict
    for t, s, ln, _p in _steps(result):
        if not start <= t <= end or ln.startswith(":"):
            continue
        reached = reached or _lane_is(s, lane)
        if reached:
            total += 1
            inside += _lane_is(s, lane)
    return Measure(
        round(inside / total, 4) if total else None, "fraction", start if total else None
    )


@metric
def passed_obstacle(result) -> Measure:
    """Whether the ego got past the static obstacle it had perceived (bypass done and back)."""
    seen = bypassed = False
    for t, s, opposite in zip(
        result.trace.time_s, result.trace.status, result.trace.ego_on_opposite, strict=True
    ):
        seen = seen or s.obstacle is not None
        bypassed = bypassed or (seen and opposite)
        if bypassed and not opposite:
            return Measure(True, "bool", t)
    return Measure(False, "bool")


@metric
def wait_before_bypass_s(result) -> Measure:
    """How long the ego stood behind the obstacle: from its first stop for it until it first
    drives on the opposite lane to pass it."""
    stopped_at = None
    seen = False
    for t, s, opposite in zip(
        result.trace.time_s, result.trace.status, result.trace.ego_on_opposite, strict=True
    ):
        seen = seen or s.obstacle is not None
        if (
            stopped_at is None
            and s.motion is Motion.STOPPED
            and s.stop_reason is StopReason.OBSTACLE
        ):
            stopped_at = t
        if seen and opposite:  # went round it; without ever standing still the wait was 0
            return Measure(round(t - stopped_at, 2) if stopped_at is not None else 0.0, "s", t)
    return Measure(None, "s")


@metric
def min_oncoming_gap_m(result) -> Measure:
    """The nearest an oncoming vehicle came while the ego drove on the opposite lane (infinite:
    none came within perception range; None: the ego never drove there)."""
    best, when, drove = math.inf, None, None
    for t, s, opposite in zip(
        result.trace.time_s, result.trace.status, result.trace.ego_on_opposite, strict=True
    ):
        if opposite and drove is None:
            drove = t
        if opposite and s.oncoming_gap_m is not None and s.oncoming_gap_m < best:
            best, when = s.oncoming_gap_m, t
    if when is None:
        return Measure(None if drove is None else math.inf, "m", drove)
    return Measure(round(best, 2), "m", when)


@metric
def event_time_s(result, kind: str, param: str | None = None) -> Measure:
    """Simulation time of the first event of ``kind`` (for ``param``)."""
    for e in result.events:
        if e.kind == kind and (param is None or e.param == param):
            return Measure(round(e.time_s, 2), "s", e.time_s)
    return Measure(None, "s")


@metric
def event_count(result, kind: str, param: str | None = None) -> Measure:
    n = [e for e in result.events if e.kind == kind and (param is None or e.param == param)]
    return Measure(len(n), "count", n[0].time_s if n else None)


@metric
def param_at_end(result, param: str) -> Measure:
    return Measure(
        result.params_end.get(param), "-", result.trace.time_s[-1] if result.trace.time_s else None
    )


@metric
def params_restored(result) -> Measure:
    return Measure(result.params_restored, "bool")


@metric
def follow_gap_m(result, at_s: float) -> Measure:
    """Gap to the lead vehicle at time ``at_s``."""
    for t, s, _ln, _p in _steps(result):
        if t >= at_s and s.lead_vehicle is not None:
            return Measure(round(s.lead_vehicle.gap_m, 2), "m", t)
    return Measure(None, "m")


SSM_METRICS = (
    "ssm_min_ttc_s",
    "ssm_max_drac_mps2",
    "ssm_conflicts",
)  # these need SUMO's SSM device


def _ssm(result, key: str, none_value: float, unit: str, foe: str | None) -> Measure:
    """A figure from SUMO's own SSM device for the ego (None: the device was not on), over all
    its encounters or those with ``foe`` only."""
    ssm = getattr(result, "ssm", None)
    if ssm is None:
        return Measure(None, unit)
    if foe is not None:
        mine = (ssm.get("by_foe") or {}).get(foe, {})
        value = mine.get(key)
        return Measure(none_value if value is None else value, unit, mine.get(key + "_time_s"))
    value = ssm.get(key)
    at = ssm.get(key + "_at") or {}
    return Measure(none_value if value is None else value, unit, at.get("time_s"))


@metric
def ssm_min_ttc_s(result, foe: str | None = None) -> Measure:
    """The ego's smallest time to collision by SUMO's SSM device (infinite: no conflict), with
    every road user or with ``foe`` (an id, e.g. the lead it follows) only."""
    return _ssm(result, "min_ttc_s", math.inf, "s", foe)


@metric
def ssm_max_drac_mps2(result, foe: str | None = None) -> Measure:
    """The largest deceleration to avoid a crash SUMO's SSM device found for the ego (0: none),
    with every road user or with ``foe`` only."""
    return _ssm(result, "max_drac_mps2", 0.0, "m/s^2", foe)


@metric
def ssm_conflicts(result) -> Measure:
    """How many conflicts SUMO's SSM device recorded for the ego."""
    ssm = getattr(result, "ssm", None)
    return Measure(None if ssm is None else ssm["conflicts"], "count")


def validate(e: Expectation, where: str) -> None:
    """Refuse, at load time, an expectation whose metric or arguments do not exist."""
    import inspect

    if e.metric not in METRICS:
        raise UserError(
            f"{where}: unknown metric {e.metric!r}{suggest(e.metric, METRICS)}; metrics: {', '.join(sorted(METRICS))}"
        )
    params = inspect.signature(METRICS[e.metric]).parameters
    for key in e.args:
        if key not in params or key == "result":
            allowed = ", ".join(p for p in params if p != "result") or "none"
            raise UserError(
                f"{where}: metric {e.metric} has no argument {key!r}{suggest(key, params)}; its arguments: {allowed}"
            )
    missing = [
        p.name
        for p in list(params.values())[1:]
        if p.default is inspect.Parameter.empty and p.name not in e.args
    ]
    if missing:
        raise UserError(f"{where}: metric {e.metric} needs args: {', '.join(missing)}")


def measure(result, name: str, args: dict[str, Any]) -> Measure:
    if name not in METRICS:
        raise UserError(
            f"unknown metric {name!r}{suggest(name, METRICS)}; metrics: {', '.join(sorted(METRICS))}"
        )
    try:
        return METRICS[name](result, **args)
    except TypeError as exc:
        raise UserError(f"metric {name!r}: bad arguments {args!r}: {exc}") from None


def check(result, e: Expectation) -> Check:
    label = e.metric + (
        "(" + ", ".join(f"{k}={a}" for k, a in e.args.items()) + ")" if e.args else ""
    )
    if not result.trace or not result.trace.time_s:
        return Check(label, "a run with steps", None, "-", None, False, e.why)
    m = measure(result, e.metric, e.args)
    v = m.value
    if e.equals is not None:
        return Check(label, f"= {e.equals}", v, m.unit, m.time_s, v == e.equals, e.why)
    if v is None:
        return Check(label, _bounds(e), None, m.unit, m.time_s, False, e.why)
    if e.approx is not None:
        tol = e.tol if e.tol is not None else 0.0
        return Check(
            label,
            f"{e.approx:g} ± {tol:g}",
            v,
            m.unit,
            m.time_s,
            abs(v - e.approx) <= tol + 1e-9,
            e.why,
        )
    ok = (e.min is None or v >= e.min - 1e-9) and (e.max is None or v <= e.max + 1e-9)
    return Check(label, _bounds(e), v, m.unit, m.time_s, ok, e.why)


def _bounds(e: Expectation) -> str:
    if e.approx is not None:
        return f"{e.approx:g} ± {(e.tol or 0):g}"
    if e.min is not None and e.max is not None:
        return f"{e.min:g} .. {e.max:g}"
    if e.min is not None:
        return f">= {e.min:g}"
    if e.max is not None:
        return f"<= {e.max:g}"
    return "a value"


# --- time to collision -------------------------------------------------------------------------
# Computed from the trace rather than SUMO's SSM device: one method for vehicles *and* persons
# (SSM only pairs vehicles), a pure function of the run (testable without SUMO, no extra output
# file per run), the same in every sweep worker. Each road user is a row of disks along its
# length (SUMO positions vehicles by their front bumper, persons by their centre) moving at
# constant velocity; TTC is the first time any ego disk would touch any disk of the other.


TTC_HORIZON_S = 10.0  # longer times to collision are no conflict (reported as none)


def _disk_layout(length, width, front: bool, n_max: int):
    """Disk centres along the body (distance behind the reference point) and their radius, for
    arrays of lengths and widths; every body gets ``n_max`` centres (short ones repeat theirs)."""
    import numpy as np

    n = np.maximum(1, np.ceil(length / np.maximum(width, 0.1))).astype(int)
    seg = length / n
    r = np.hypot(seg / 2, width / 2)  # covers the corners of each segment
    k = np.minimum(np.arange(n_max)[None, :], (n - 1)[:, None])  # repeat the last disk
    back = (k + 0.5) * seg[:, None] - (0.0 if front else length[:, None] / 2)
    return back, r


def ttc_series(result, kind: str, after_s: float = 0.0) -> list[tuple[float, float]]:
    """(time, TTC) per step to the road users of ``kind`` (vehicle or person): the first time
    one would touch the ego at constant velocities, ``math.inf`` when none is on a collision course
    within ``TTC_HORIZON_S``. Static obstacles are left out: a planned stop at one is judged by its
    gap and deceleration, not by TTC. Vectorised over every (step, road user) pair at once."""
    import numpy as np

    t = result.trace
    steps = [i for i, x in enumerate(t.time_s) if x >= after_s - 1e-9]
    ttc = np.full(len(steps), math.inf)
    rows = []  # (step slot, x, y, angle, length, width, speed) of each road user of the kind
    for slot, i in enumerate(steps):
        ex, ey, es = t.ego_x[i], t.ego_y[i], t.ego_speed_mps[i]
        for a in t.actors[i]:
            if a.kind != kind:
                continue
            reach = (
                TTC_HORIZON_S * (es + a.speed_mps)
                + t.ego_length_m
                + a.length_m
                + 2 * (t.ego_width_m + a.width_m)
            )
            if abs(a.x - ex) <= reach and abs(a.y - ey) <= reach:
                rows.append((slot, a.x, a.y, a.angle_deg, a.length_m, a.width_m, a.speed_mps))
    if rows:
        arr = np.array(rows, dtype=float)
        slot = arr[:, 0].astype(int)
        step = np.array(steps)[slot]
        n_max = 6
        # the other road user's disks
        ang = np.radians(arr[:, 3])
        ahx, ahy = np.sin(ang), np.cos(ang)
        back, ar = _disk_layout(arr[:, 4], arr[:, 5], kind != "person", n_max)
        acx, acy = arr[:, 1, None] - ahx[:, None] * back, arr[:, 2, None] - ahy[:, None] * back
        avx, avy = ahx * arr[:, 6], ahy * arr[:, 6]
        # the ego's disks at the same steps
        ex, ey = np.array(t.ego_x)[step], np.array(t.ego_y)[step]
        eang = np.radians(np.array(t.ego_angle_deg)[step])
        ehx, ehy = np.sin(eang), np.cos(eang)
        es = np.array(t.ego_speed_mps)[step]
        eback, er = _disk_layout(np.array([t.ego_length_m]), np.array([t.ego_width_m]), True, n_max)
        ecx, ecy = ex[:, None] - ehx[:, None] * eback, ey[:, None] - ehy[:, None] * eback
        # every ego disk against every disk of the other: (pair, ego disk, other disk)
        dx = ecx[:, :, None] - acx[:, None, :]
        dy = ecy[:, :, None] - acy[:, None, :]
        wx = (ehx * es - avx)[:, None, None]
        wy = (ehy * es - avy)[:, None, None]
        rr = ((er[0] + ar) ** 2)[:, None, None]
        dd = dx * dx + dy * dy
        dw = dx * wx + dy * wy
        ww = np.broadcast_to(wx * wx + wy * wy, dd.shape)
        disc = dw * dw - ww * (dd - rr)
        ok = (dw < 0) & (disc >= 0) & (ww > 1e-12)
        tt = np.full(dd.shape, math.inf)
        tt[ok] = (-dw[ok] - np.sqrt(disc[ok])) / ww[ok]
        tt[dd <= rr] = 0.0  # touching already
        pair = tt.reshape(len(arr), -1).min(axis=1)
        np.minimum.at(ttc, slot, pair)
    ttc[ttc > TTC_HORIZON_S] = math.inf
    return [(t.time_s[i], float(v)) for i, v in zip(steps, ttc, strict=True)]


@metric
def min_ttc_s(result, to: str = "vehicle", after_s: float = 0.0) -> Measure:
    """The smallest time to collision with a ``vehicle`` or a ``person`` from ``after_s`` on
    (constant velocities; None when nothing was ever on a collision course)."""
    if to not in ("vehicle", "person"):
        raise UserError(f"min_ttc_s: 'to' must be vehicle or person, got {to!r}")
    best, when = math.inf, None
    for t, ttc in ttc_series(result, to, after_s):
        if ttc < best:
            best, when = ttc, t
    return Measure(None if when is None else round(best, 3), "s", when)


@metric
def peak_decel_mps2(result, window_s: float = 0.5, after_s: float = 0.0) -> Measure:
    """The hardest deceleration sustained over ``window_s`` (speed lost / window), from ``after_s``
    on: the comfort measure, where :func:`hardest_decel_mps2` also counts one 0.1 s step."""
    t, v = result.trace.time_s, result.trace.ego_speed_mps
    best, when, j = 0.0, None, 0
    for i in range(len(v)):
        if t[i] < after_s - 1e-9:
            continue
        while j < i and t[i] - t[j] > window_s + 1e-9:
            j += 1
        j = max(j, 0)
        span = t[i] - t[j]
        if span >= window_s - 1e-9 and t[j] >= after_s - 1e-9:
            d = (v[j] - v[i]) / span
            if d > best:
                best, when = d, t[i]
    return Measure(round(best, 3), "m/s^2", when)
