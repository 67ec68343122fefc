"""Rule conditions: each ``when:`` entry of a rule compiled into small predicates over a snapshot.

The vocabulary (which conditions exist, their fields) is :mod:`flexsim.core.conditions`. Semantics,
all bounds inclusive:

- ``motion: {is: driving|stopped}``; ``stop_reason: {in: [...]}`` also requires stopped;
- ``speed_mps`` / ``stopped_for_s``: ``{min, max}``;
- ``traffic_light`` / ``obstacle`` / ``pedestrian`` / ``lead_vehicle``: ``present: true|false``
  requires or forbids the perception; every other field (distance bounds, light state, ``stuck``,
  ``in_path``) constrains it *when it is perceived* and passes when it is not, so
  ``pedestrian: {min_distance_m: 10}`` reads "no pedestrian nearer than 10 m";
- ``oncoming_gap_m: {present: true}`` an opposite-direction lane exists; ``min``: the nearest
  oncoming vehicle is at least that far (no oncoming vehicle counts as infinitely far);
- ``in_junction: {is: bool}``; ``lanes: {min_count, left_available, right_available}``.

:func:`contradictions` refuses conditions that no status can satisfy together.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Any

from flexsim.core import catalog
from flexsim.core import conditions as vocabulary
from flexsim.core.status import LightState, Motion, StopReason, VehicleStatus
from flexsim.rules.model import Probe

STOPPED_SPEED_MPS = (
    0.1  # perception calls the ego stopped below this speed (flexsim.sim.perception)
)
CONDITION_FIELDS = vocabulary.FIELDS


_PERCEPTIONS = {
    # name: (status attribute, distance attribute, noun, extra fields)
    "traffic_light": ("traffic_light", "distance_m", "a traffic light", ("state", "stuck")),
    "obstacle": ("obstacle", "distance_m", "an obstacle", ()),
    "pedestrian": ("pedestrian", "distance_m", "a pedestrian", ("in_path",)),
    "lead_vehicle": ("lead_vehicle", "gap_m", "a lead vehicle", ()),
}
_UNITS = {"speed_mps": "m/s", "stopped_for_s": "s"}


def _num(v: float, unit: str) -> str:
    return f"{v:g} {unit}"


def _is_number(v: Any) -> bool:
    return not isinstance(v, bool) and isinstance(v, int | float) and math.isfinite(v)


def compile_condition(cname: Any, spec: Any, label: str) -> tuple[list[Probe], list[str]]:
    if cname not in CONDITION_FIELDS:
        return [], [
            (
                f"{label}: unknown condition{catalog.suggest(cname, CONDITION_FIELDS)}; conditions are "
                f"{', '.join(CONDITION_FIELDS)}"
            )
        ]
    allowed = CONDITION_FIELDS[cname]
    if not isinstance(spec, Mapping):
        return [], [f"{label}: must be a mapping of {', '.join(allowed)} plus 'why', got {spec!r}"]
    errs = [
        f"{label}: unknown field {k!r}{catalog.suggest(k, allowed)}; allowed: {', '.join(allowed)}, why"
        for k in spec
        if k not in allowed and k != "why"
    ]
    why = spec.get("why")
    if not isinstance(why, str) or not why.strip():
        errs.append(f"{label}: field 'why': every condition must say why it is there, got {why!r}")
    fields = {k: v for k, v in spec.items() if k != "why"}
    if not fields and not errs:
        errs.append(f"{label}: no field given; allowed: {', '.join(allowed)}")
    if errs:
        return [], errs
    why = why.strip()
    try:
        return _COMPILERS[cname](cname, fields, why, label), []
    except _SpecError as exc:
        return [], [str(exc)]


class _SpecError(Exception):
    pass


def _want_bool(label: str, k: str, v: Any) -> bool:
    if not isinstance(v, bool):
        raise _SpecError(f"{label}: field {k!r}: {v!r} must be TRUE or FALSE")
    return v


def _want_bound(label: str, k: str, v: Any) -> float:
    if not _is_number(v) or v < 0:
        raise _SpecError(f"{label}: field {k!r}: {v!r} must be a number >= 0")
    return float(v)


def _motion(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    allowed = [m.value for m in Motion]
    want = f.get("is")
    if want not in allowed:
        raise _SpecError(
            f"{label}: field 'is': {want!r} is not allowed; use {' or '.join(allowed)}"
        )
    m = Motion(want)
    return [Probe("motion", lambda s: s.motion is m, want, lambda s: s.motion.value, why)]


def _stop_reason(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    allowed = [r.value for r in StopReason]
    raw = f.get("in")
    raw = [raw] if isinstance(raw, str) else raw
    if not isinstance(raw, list) or not raw or any(r not in allowed for r in raw):
        raise _SpecError(
            f"{label}: field 'in': {f.get('in')!r} must be a list of {', '.join(allowed)}"
        )
    reasons = frozenset(StopReason(r) for r in raw)
    stopped = Motion.STOPPED

    def actual(s: VehicleStatus) -> str:
        if s.motion is not stopped:
            return s.motion.value
        return f"stopped for {s.stop_reason.value if s.stop_reason else 'no reason'}"

    return [
        Probe(
            "stop_reason",
            lambda s: s.motion is stopped and s.stop_reason in reasons,
            "stopped for " + " or ".join(sorted(r.value for r in reasons)),
            actual,
            why,
        )
    ]


def _range(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    unit = _UNITS[cname]
    probes = []
    lo = _want_bound(label, "min", f["min"]) if "min" in f else None
    hi = _want_bound(label, "max", f["max"]) if "max" in f else None

    def actual(s: VehicleStatus) -> str:
        return f"{getattr(s, cname):.2f} {unit}"

    if lo is not None:
        probes.append(
            Probe(
                f"{cname}.min",
                lambda s: getattr(s, cname) >= lo,
                f"at least {_num(lo, unit)}",
                actual,
                why,
            )
        )
    if hi is not None:
        probes.append(
            Probe(
                f"{cname}.max",
                lambda s: getattr(s, cname) <= hi,
                f"at most {_num(hi, unit)}",
                actual,
                why,
            )
        )
    return probes


def _perception(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    attr, dist_attr, noun, _ = _PERCEPTIONS[cname]
    dist_key = "gap_m" if dist_attr == "gap_m" else "distance_m"
    probes = []

    def none_or(fmt: Callable[[Any], str]) -> Callable[[VehicleStatus], str]:
        def actual(s: VehicleStatus) -> str:
            o = getattr(s, attr)
            return "none perceived" if o is None else fmt(o)

        return actual

    dist_text = none_or(lambda o: f"{getattr(o, dist_attr):.2f} m away")
    # the other fields constrain a perceived one; say "none, or" only when absence is allowed
    opt = "" if f.get("present") is True else "none, or "
    if "present" in f:
        want = _want_bool(label, "present", f["present"])
        if want:
            probes.append(
                Probe(
                    f"{cname}.present",
                    lambda s: getattr(s, attr) is not None,
                    f"{noun} perceived",
                    dist_text,
                    why,
                )
            )
        else:
            probes.append(
                Probe(
                    f"{cname}.present",
                    lambda s: getattr(s, attr) is None,
                    f"no {noun.split(' ', 1)[1]} perceived",
                    dist_text,
                    why,
                )
            )
    if "state" in f:
        allowed = [x.value for x in LightState]
        raw = f["state"]
        raw = [raw] if isinstance(raw, str) else raw
        if not isinstance(raw, list) or not raw or any(x not in allowed for x in raw):
            hint = (
                ' (quote "off": YAML reads a bare off as FALSE)'
                if isinstance(raw, list) and False in raw
                else ""
            )
            raise _SpecError(
                f"{label}: field 'state': {f['state']!r} must be a list of {', '.join(allowed)}{hint}"
            )
        states = frozenset(LightState(x) for x in raw)
        probes.append(
            Probe(
                f"{cname}.state",
                lambda s: s.traffic_light is None or s.traffic_light.state in states,
                opt + "a light that is " + " or ".join(sorted(x.value for x in states)),
                none_or(lambda o: o.state.value),
                why,
            )
        )
    for flag in ("stuck", "in_path"):
        if flag in f:
            want = _want_bool(label, flag, f[flag])
            probes.append(
                Probe(
                    f"{cname}.{flag}",
                    (
                        lambda s, w=want, fl=flag: (
                            getattr(s, attr) is None or getattr(getattr(s, attr), fl) is w
                        )
                    ),
                    f"{opt}{flag} = {'TRUE' if want else 'FALSE'}",
                    none_or(lambda o, fl=flag: f"{fl} = {'TRUE' if getattr(o, fl) else 'FALSE'}"),
                    why,
                )
            )
    lo_k, hi_k = f"min_{dist_key}", f"max_{dist_key}"
    if lo_k in f:
        lo = _want_bound(label, lo_k, f[lo_k])
        probes.append(
            Probe(
                f"{cname}.{lo_k}",
                lambda s: getattr(s, attr) is None or getattr(getattr(s, attr), dist_attr) >= lo,
                f"{opt}at least {lo:g} m away",
                dist_text,
                why,
            )
        )
    if hi_k in f:
        hi = _want_bound(label, hi_k, f[hi_k])
        probes.append(
            Probe(
                f"{cname}.{hi_k}",
                lambda s: getattr(s, attr) is None or getattr(getattr(s, attr), dist_attr) <= hi,
                f"{opt}at most {hi:g} m away",
                dist_text,
                why,
            )
        )
    return probes


def _oncoming(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    probes = []

    def actual(s: VehicleStatus) -> str:
        g = s.oncoming_gap_m
        if g is None:
            return "no opposite lane"
        return "no oncoming vehicle" if math.isinf(g) else f"{g:.2f} m"

    if "present" in f:
        want = _want_bool(label, "present", f["present"])
        probes.append(
            Probe(
                "oncoming_gap_m.present",
                lambda s: (s.oncoming_gap_m is not None) is want,
                "an opposite-direction lane" if want else "no opposite-direction lane",
                actual,
                why,
            )
        )
    if "min" in f:
        lo = _want_bound(label, "min", f["min"])
        probes.append(
            Probe(
                "oncoming_gap_m.min",
                lambda s: s.oncoming_gap_m is not None and s.oncoming_gap_m >= lo,
                f"an opposite lane with no oncoming vehicle within {lo:g} m",
                actual,
                why,
            )
        )
    return probes


def _flag(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    want = _want_bool(label, "is", f.get("is"))
    return [
        Probe(
            cname,
            lambda s: getattr(s, cname) is want,
            "TRUE" if want else "FALSE",
            lambda s: "TRUE" if getattr(s, cname) else "FALSE",
            why,
        )
    ]


def _lanes(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    probes = []

    def actual(s: VehicleStatus) -> str:
        return f"lane {s.lane_index} of {s.lane_count} (0 = rightmost)"

    if "min_count" in f:
        n = f["min_count"]
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise _SpecError(f"{label}: field 'min_count': {n!r} must be a whole number >= 1")
        probes.append(
            Probe(
                "lanes.min_count", lambda s: s.lane_count >= n, f"at least {n} lanes", actual, why
            )
        )
    if "left_available" in f:
        want = _want_bool(label, "left_available", f["left_available"])
        probes.append(
            Probe(
                "lanes.left_available",
                lambda s: (s.lane_index < s.lane_count - 1) is want,
                "a lane to the left" if want else "no lane to the left",
                actual,
                why,
            )
        )
    if "right_available" in f:
        want = _want_bool(label, "right_available", f["right_available"])
        probes.append(
            Probe(
                "lanes.right_available",
                lambda s: (s.lane_index > 0) is want,
                "a lane to the right" if want else "no lane to the right",
                actual,
                why,
            )
        )
    return probes


_COMPILERS: Mapping[str, Callable[[str, dict, str, str], list[Probe]]] = MappingProxyType(
    {
        "motion": _motion,
        "stop_reason": _stop_reason,
        "speed_mps": _range,
        "stopped_for_s": _range,
        "traffic_light": _perception,
        "obstacle": _perception,
        "pedestrian": _perception,
        "lead_vehicle": _perception,
        "oncoming_gap_m": _oncoming,
        "in_junction": _flag,
        "lanes": _lanes,
    }
)


def contradictions(when: Mapping[str, Any], label: str) -> list[str]:
    """Conditions that no status can satisfy together (each alone is well-formed)."""
    errs = []

    def spec(name: str) -> Mapping[str, Any]:
        s = when.get(name)
        return s if isinstance(s, Mapping) else {}

    motion = spec("motion").get("is")
    for name, c in vocabulary.CONDITIONS.items():  # a lower bound above the upper one
        lo_k, hi_k = c.low, c.high
        if lo_k is None or hi_k is None:
            continue
        s = spec(name)
        lo, hi = s.get(lo_k), s.get(hi_k)
        if _is_number(lo) and _is_number(hi) and lo > hi:
            errs.append(
                f"{label}: contradictory condition {name!r}: {lo_k} {lo!r} is above {hi_k} {hi!r}"
            )
    for name in _PERCEPTIONS:
        s = spec(name)
        if s.get("present") is False:
            extra = [k for k in s if k not in ("present", "why")]
            if extra:
                errs.append(
                    f"{label}: contradictory condition {name!r}: present FALSE together with "
                    f"{', '.join(extra)} (which constrain a perceived one)"
                )
    if "stop_reason" in when and motion == Motion.DRIVING.value:
        errs.append(
            f"{label}: contradictory conditions: motion 'driving' and stop_reason (only a stopped "
            f"vehicle has a stop reason)"
        )
    if (
        motion == Motion.DRIVING.value
        and _is_number(spec("stopped_for_s").get("min"))
        and spec("stopped_for_s")["min"] > 0
    ):
        errs.append(
            f"{label}: contradictory conditions: motion 'driving' and stopped_for_s.min "
            f"{spec('stopped_for_s')['min']!r} (a driving vehicle has stood still for 0 s)"
        )
    # motion comes from the speed (stopped below STOPPED_SPEED_MPS); stood still for a while means
    # stopped now; a stop reason names a perception that must be there
    lo, hi = spec("speed_mps").get("min"), spec("speed_mps").get("max")
    stood = spec("stopped_for_s").get("min")
    stopped_too = (
        motion == Motion.STOPPED.value or "stop_reason" in when or (_is_number(stood) and stood > 0)
    )
    if stopped_too and _is_number(lo) and lo >= STOPPED_SPEED_MPS:
        why = (
            f"stopped_for_s.min {stood!r} (a vehicle that has stood still is stopped)"
            if motion != Motion.STOPPED.value and "stop_reason" not in when
            else "stopped"
        )
        errs.append(
            f"{label}: contradictory conditions: {why} and speed_mps.min {lo!r} (a stopped "
            f"vehicle is below {STOPPED_SPEED_MPS:g} m/s)"
        )
    if motion == Motion.DRIVING.value and _is_number(hi) and hi < STOPPED_SPEED_MPS:
        errs.append(
            f"{label}: contradictory conditions: motion 'driving' and speed_mps.max {hi!r} (a "
            f"driving vehicle is at {STOPPED_SPEED_MPS:g} m/s or faster)"
        )
    reasons = spec("stop_reason").get("in")
    reasons = [reasons] if isinstance(reasons, str) else reasons
    if isinstance(reasons, list) and reasons and all(isinstance(r, str) for r in reasons):
        needs = {
            "red_light": "traffic_light",
            "obstacle": "obstacle",
            "pedestrian": "pedestrian",
            "lead_vehicle": "lead_vehicle",
        }
        absent = [r for r in reasons if r in needs and spec(needs[r]).get("present") is False]
        if len(absent) == len(reasons):
            errs.append(
                f"{label}: contradictory conditions: stop_reason {reasons!r} and "
                + ", ".join(f"{needs[r]}.present FALSE" for r in absent)
                + " (a stop for it needs it perceived)"
            )
        states = spec("traffic_light").get("state")
        states = [states] if isinstance(states, str) else states
        if (
            reasons == ["red_light"]
            and isinstance(states, list)
            and states
            and not {"red", "yellow"} & set(states)
        ):
            errs.append(
                f"{label}: contradictory conditions: stop_reason ['red_light'] and "
                f"traffic_light.state {states!r} (a stop for a red light sees red or yellow)"
            )
    lanes = spec("lanes")
    n = lanes.get("min_count")
    if (
        lanes.get("left_available") is False
        and lanes.get("right_available") is False
        and isinstance(n, int)
        and n >= 2
    ):
        errs.append(
            f"{label}: contradictory condition 'lanes': at least {n} lanes but no lane to either "
            f"side"
        )
    onc = spec("oncoming_gap_m")
    if onc.get("present") is False and "min" in onc:
        errs.append(
            f"{label}: contradictory condition 'oncoming_gap_m': present FALSE (no opposite lane) "
            f"together with a minimum gap on it"
        )
    return errs
