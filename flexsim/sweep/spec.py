"""Sweep files and scenario knobs: what a sweep varies, over which grid, judged by which thresholds.

A sweep file (``sweeps/*.yaml``) names a scenario and case, the AutoIR program to inject, the
axes to vary and the thresholds that make a point safe. An axis varies a *knob*: either one the
scenario's manifest exposes in its ``sweep: knobs:`` block (an attribute of a route or flow
element, rewritten in a temporary copy of the routes file, or an ego parameter the run starts
with), or a built-in one every scenario has (``at_s``: when the program is submitted, ``value``:
the program's configAction, ``seed``). Every mistake names the file, the field, the bad value and
what is allowed.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from flexsim.core import autoir, catalog
from flexsim.core.errors import UserError
from flexsim.harness.metrics import Expectation

MAX_POINTS = 20_000
BUILTIN_KNOBS = ("at_s", "value", "seed")
KNOB_FIELDS = ("route", "param", "unit", "min", "max", "description")
ROUTE_FIELDS = ("element", "id", "attr", "file")
SWEEP_FIELDS = ("name", "description", "scenario", "case", "program", "at_s", "duration_s", "seed",
                "axes", "safe", "goal", "rule", "baseline")
AXIS_FIELDS = ("values", "start", "stop", "step", "condition", "bound")
SAFE_FIELDS = ("max_collisions", "min_ttc_vehicle_s", "min_ttc_person_s", "max_decel_mps2",
               "decel_window_s", "max_red_light_runs", "min_gap_pedestrian_m", "min_oncoming_gap_m",
               "require_goal")
GOAL_FIELDS = ("metric", "args", "equals", "min", "max")
RULE_OUT_FIELDS = ("id", "file")
BOUNDS = ("auto", "min", "max", "both")
# Rule conditions a sweep axis can bound, with the rule-file fields for its lower and upper bound
# and the observation (taken from the ego's status when the program is submitted) that it bounds.
CONDITIONS: Mapping[str, tuple[str | None, str | None, str]] = {
    "speed_mps": ("min", "max", "speed_mps"),
    "stopped_for_s": ("min", "max", "stopped_for_s"),
    "obstacle": ("min_distance_m", "max_distance_m", "obstacle_m"),
    "pedestrian": ("min_distance_m", "max_distance_m", "pedestrian_m"),
    "traffic_light": ("min_distance_m", "max_distance_m", "traffic_light_m"),
    "lead_vehicle": ("min_gap_m", "max_gap_m", "lead_gap_m"),
    "oncoming_gap_m": ("min", None, "oncoming_gap_m"),
}
# SUMO's surrogate safety measures give TTC 3 s; 3 m/s^2 is SSM's DRAC threshold and a usual
# comfort limit, measured over half a second so that a single 0.1 s step of reaction is not a stop.
SAFE_DEFAULTS: dict[str, Any] = {
    "max_collisions": 0,
    "min_ttc_vehicle_s": 3.0,
    "min_ttc_person_s": 3.0,
    "max_decel_mps2": 3.0,
    "decel_window_s": 0.5,
    "max_red_light_runs": None,
    "min_gap_pedestrian_m": None,
    "min_oncoming_gap_m": None,
    "require_goal": False,  # an instruction that misses its goal harmlessly is still safe
}


@dataclass(frozen=True)
class Knob:
    name: str
    kind: str  # "route", "param", "at_s", "value", "seed"
    unit: str = "-"
    low: float | None = None
    high: float | None = None
    description: str = ""
    element: str = ""  # route knobs: the XML element(s) by id, and the attribute rewritten
    ids: tuple[str, ...] = ()
    attr: str = ""
    file: str = ""  # which routes file (default: the first)
    param: str = ""  # param knobs


@dataclass(frozen=True)
class Axis:
    name: str  # the knob's name
    knob: Knob
    values: tuple[float, ...]
    conditions: tuple[str, ...] = ()  # rule conditions this axis bounds (none: the rule cannot see it)
    bound: str = "auto"

    @property
    def condition(self) -> str | None:
        return self.conditions[0] if self.conditions else None

    @property
    def label(self) -> str:
        return f"{self.name} ({self.knob.unit})" if self.knob.unit not in ("", "-") else self.name


# A sweep's goal is a scenario expectation: the same metrics, the same comparison.
Goal = Expectation


@dataclass(frozen=True)
class Sweep:
    name: str
    path: Path
    description: str
    scenario: str
    case: str | None
    program: tuple[dict[str, Any], ...]  # the program as data (the value knob rewrites it)
    at_s: float | None
    duration_s: float | None
    seed: int | None
    axes: tuple[Axis, ...]
    safe: dict[str, Any]
    goal: Goal | None
    rule_id: str | None
    rule_file: str | None
    knobs: dict[str, Knob] = field(default_factory=dict)
    baseline: bool = False  # judge each point against the same point without the instruction

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(a.values) for a in self.axes)

    def points(self) -> list[dict[str, float]]:
        """Every grid point, in row-major order of the axes."""
        names = [a.name for a in self.axes]
        return [dict(zip(names, combo, strict=True)) for combo in itertools.product(*(a.values for a in self.axes))]

    def fingerprint(self) -> str:
        """A hash of everything that decides a point's result (resume refuses a changed sweep)."""
        data = {
            "scenario": self.scenario, "case": self.case, "program": self.program, "at_s": self.at_s,
            "duration_s": self.duration_s, "seed": self.seed, "baseline": self.baseline,
            "knobs": {a.name: a.knob.__dict__ for a in self.axes},
        }
        return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]

    def grid_text(self) -> str:
        parts = []
        for a in self.axes:
            v = a.values
            step = _regular_step(v)
            if step is not None and len(v) > 2:
                parts.append(f"{a.name} {v[0]:g}..{v[-1]:g} step {step:g} {a.knob.unit}".rstrip(" -"))
            else:
                parts.append(f"{a.name} {{{', '.join(f'{x:g}' for x in v)}}} {a.knob.unit}".rstrip(" -"))
        return " x ".join(parts) + f" ({math.prod(self.shape)} points)"


def _regular_step(v: tuple[float, ...]) -> float | None:
    if len(v) < 2:
        return None
    steps = [round(b - a, 9) for a, b in itertools.pairwise(v)]
    return steps[0] if all(abs(s - steps[0]) < 1e-9 for s in steps) else None


# --- the manifests' knobs ------------------------------------------------------------------------


def _number(where: str, key: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise UserError(f"{where}: field {key!r}: {v!r} is not allowed; it must be a finite number")
    return float(v)


def knobs_of(scenario) -> dict[str, Knob]:
    """The knobs a scenario exposes (its manifest's ``sweep: knobs:``) plus the built-in ones."""
    where = f"{scenario.folder / 'scenario.yaml'}: sweep"
    block = scenario.data.get("sweep") or {}
    if not isinstance(block, Mapping):
        raise UserError(f"{where}: must be a mapping with 'knobs', got {block!r}")
    for k in block:
        if k != "knobs":
            raise UserError(f"{where}: unknown field {k!r}; allowed: knobs")
    knobs: dict[str, Knob] = {
        "at_s": Knob("at_s", "at_s", "s", 0.0, None, "when the program is submitted (simulation time)"),
        "value": Knob("value", "value", "-", None, None, "the program's configAction"),
        "seed": Knob("seed", "seed", "-", 0, None, "SUMO's random seed"),
    }
    for name, spec in (block.get("knobs") or {}).items():
        w = f"{where}: knob {name!r}"
        if name in BUILTIN_KNOBS:
            raise UserError(f"{w}: {name!r} is a built-in knob; built-ins are {', '.join(BUILTIN_KNOBS)}")
        if not isinstance(spec, Mapping):
            raise UserError(f"{w}: must be a mapping with 'route' or 'param', got {spec!r}")
        for k in spec:
            if k not in KNOB_FIELDS:
                raise UserError(f"{w}: unknown field {k!r}{catalog.suggest(k, KNOB_FIELDS)}; allowed: {', '.join(KNOB_FIELDS)}")
        low = _number(w, "min", spec["min"]) if "min" in spec else None
        high = _number(w, "max", spec["max"]) if "max" in spec else None
        common = {"unit": str(spec.get("unit", "-")), "low": low, "high": high,
                  "description": str(spec.get("description", ""))}
        if ("route" in spec) == ("param" in spec):
            raise UserError(f"{w}: give exactly one of 'route' (an XML attribute) or 'param' (an ego parameter)")
        if "route" in spec:
            r = spec["route"]
            if not isinstance(r, Mapping) or any(k not in ROUTE_FIELDS for k in r) or not all(k in r for k in ROUTE_FIELDS[:3]):
                raise UserError(f"{w}: field 'route': {r!r} must be a mapping with element, id (one or a list), attr (and optionally file)")
            ids = tuple(str(i) for i in r["id"]) if isinstance(r["id"], list) else (str(r["id"]),)
            knobs[name] = Knob(name, "route", element=str(r["element"]), ids=ids, attr=str(r["attr"]),
                               file=str(r.get("file", "")), **common)
        else:
            p = spec["param"]
            if p not in catalog.BY_NAME:
                raise UserError(f"{w}: field 'param': {p!r} is not a catalog parameter{catalog.suggest(str(p), catalog.BY_NAME)}")
            cp = catalog.BY_NAME[p]
            if cp.kind != "float":
                raise UserError(f"{w}: field 'param': {p} is {cp.kind}; only numeric parameters can be swept")
            common["low"] = cp.low if low is None else low
            common["high"] = cp.high if high is None else high
            common["unit"] = cp.unit if common["unit"] == "-" else common["unit"]
            knobs[name] = Knob(name, "param", param=str(p), **common)
    return knobs


# --- sweep files ---------------------------------------------------------------------------------


def _axis_values(where: str, spec: Mapping[str, Any]) -> tuple[float, ...]:
    has_values = "values" in spec
    has_range = any(k in spec for k in ("start", "stop", "step"))
    if has_values == has_range:
        raise UserError(f"{where}: give either 'values: [..]' or 'start', 'stop' and 'step'")
    if has_values:
        vals = spec["values"]
        if not isinstance(vals, list) or not vals:
            raise UserError(f"{where}: field 'values': {vals!r} must be a non-empty list of numbers")
        out = tuple(_number(where, "values", v) for v in vals)
        if len(set(out)) != len(out) or list(out) != sorted(out):
            raise UserError(f"{where}: field 'values': {list(vals)!r} must be strictly increasing")
        return out
    for k in ("start", "stop", "step"):
        if k not in spec:
            raise UserError(f"{where}: missing field {k!r} (a range needs start, stop and step)")
    start, stop, step = (_number(where, k, spec[k]) for k in ("start", "stop", "step"))
    if step <= 0:
        raise UserError(f"{where}: field 'step': {spec['step']!r} is not allowed; it must be more than 0")
    if stop < start:
        raise UserError(f"{where}: field 'stop': {spec['stop']!r} is below start {spec['start']!r}")
    n = math.floor((stop - start) / step + 1e-9) + 1
    if n > MAX_POINTS:
        raise UserError(f"{where}: {n} values on one axis; at most {MAX_POINTS}")
    return tuple(round(start + i * step, 9) for i in range(n))


def _read(path: Path) -> dict[str, Any]:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UserError(f"{path}: sweep file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"{path}: cannot read the sweep file: {exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise UserError(f"{path}: not valid YAML{at}: {getattr(exc, 'problem', exc)}") from None
    if not isinstance(data, dict):
        raise UserError(f"{path}: a sweep file is a mapping (scenario, program, axes, ...), got {type(data).__name__}")
    return data


def load(path: str | Path, scenarios_root: Path | None = None) -> Sweep:
    """Read and check a sweep file against its scenario's knobs and the catalog."""
    from flexsim.harness import scenario as sc
    path = Path(path)
    data = _read(path)
    w = str(path)
    for k in data:
        if k not in SWEEP_FIELDS:
            raise UserError(f"{w}: unknown field {k!r}{catalog.suggest(str(k), SWEEP_FIELDS)}; allowed: {', '.join(SWEEP_FIELDS)}")
    for k in ("scenario", "program", "axes"):
        if k not in data:
            raise UserError(f"{w}: missing field {k!r}")
    try:
        scenario = sc.get(str(data["scenario"]), scenarios_root)
    except UserError as exc:
        raise UserError(f"{w}: field 'scenario': {exc}") from None
    case = data.get("case")
    if case is not None:
        try:
            scenario.case(str(case))
        except UserError as exc:
            raise UserError(f"{w}: field 'case': {exc}") from None
    knobs = knobs_of(scenario)

    prog = data["program"]
    if isinstance(prog, str):
        ppath = (path.parent / prog) if not Path(prog).is_absolute() else Path(prog)
        try:
            program = autoir.load(ppath)
        except UserError as exc:
            raise UserError(f"{w}: field 'program': {exc}") from None
    else:
        try:
            program = autoir.from_data(prog, f"{w}: field 'program'")
        except UserError as exc:
            raise UserError(str(exc)) from None
    program_data = tuple(a.to_dict() for a in program)

    axes_data = data["axes"]
    if not isinstance(axes_data, Mapping) or not axes_data:
        raise UserError(f"{w}: field 'axes': must be a mapping of knob name -> values, got {axes_data!r}; "
                        f"knobs of {scenario.name}: {', '.join(knobs)}")
    axes = []
    for name, spec in axes_data.items():
        aw = f"{w}: axis {name!r}"
        if name not in knobs:
            raise UserError(f"{aw}: {name!r} is not a knob of scenario {scenario.name}{catalog.suggest(str(name), knobs)}; "
                            f"its knobs are {', '.join(knobs)}")
        if not isinstance(spec, Mapping):
            raise UserError(f"{aw}: must be a mapping with 'values' or 'start'/'stop'/'step', got {spec!r}")
        for k in spec:
            if k not in AXIS_FIELDS:
                raise UserError(f"{aw}: unknown field {k!r}{catalog.suggest(str(k), AXIS_FIELDS)}; allowed: {', '.join(AXIS_FIELDS)}")
        values = _axis_values(aw, spec)
        knob = knobs[name]
        if name == "value":
            if len(program) != 1 or program[0].param.kind != "float":
                raise UserError(f"{aw}: the 'value' knob needs a program of one numeric action, got "
                                f"{'; '.join(a.describe() for a in program)}")
            p = program[0].param
            bad = [v for v in values if not p.in_range(v)]
            if bad:
                raise UserError(f"{aw}: field 'values': {bad[0]:g} is out of range for {p.name}; must be {p.allowed()}")
            knob = Knob("value", "value", p.unit, p.low, p.high, f"the program's {p.name}")
        for v in values:
            if (knob.low is not None and v < knob.low - 1e-9) or (knob.high is not None and v > knob.high + 1e-9):
                lo = "-inf" if knob.low is None else f"{knob.low:g}"
                hi = "inf" if knob.high is None else f"{knob.high:g}"
                raise UserError(f"{aw}: value {v:g} is out of the knob's range; allowed: {lo} .. {hi} {knob.unit}")
            if knob.kind == "seed" and v != int(v):
                raise UserError(f"{aw}: seed {v!r} is not allowed; seeds are whole numbers")
        raw = spec.get("condition")
        conds_ = tuple(raw) if isinstance(raw, list) else (() if raw is None else (raw,))
        for cond in conds_:
            if cond not in CONDITIONS:
                raise UserError(f"{aw}: field 'condition': {cond!r} is not a condition a sweep can bound"
                                f"{catalog.suggest(str(cond), CONDITIONS)}; allowed: {', '.join(CONDITIONS)}")
        cond = conds_[0] if conds_ else None
        bound = spec.get("bound", "auto")
        if bound not in BOUNDS:
            raise UserError(f"{aw}: field 'bound': {bound!r} is not allowed; use one of {', '.join(BOUNDS)}")
        if cond is None and "bound" in spec:
            raise UserError(f"{aw}: field 'bound' needs a 'condition'")
        for c in conds_:
            lo_f, hi_f, _ = CONDITIONS[c]
            if (bound == "min" and lo_f is None) or (bound == "max" and hi_f is None):
                raise UserError(f"{aw}: field 'bound': {c} has no {bound} bound in the rule format")
        axes.append(Axis(str(name), knob, values, conds_, bound))
    npoints = math.prod(len(a.values) for a in axes)
    if npoints > MAX_POINTS:
        raise UserError(f"{w}: field 'axes': {npoints} points; at most {MAX_POINTS}")
    names = [a.name for a in axes]
    conds = [c for a in axes for c in a.conditions]
    if len(set(conds)) != len(conds):
        raise UserError(f"{w}: field 'axes': two axes bound the same condition ({', '.join(conds)})")

    at_s = data.get("at_s")
    if at_s is not None:
        at_s = _number(w, "at_s", at_s)
    elif "at_s" not in names:
        base = scenario.case(case)
        if base.submissions:
            at_s = base.submissions[0].at_s
        else:
            raise UserError(f"{w}: field 'at_s' is missing: say when the program is submitted "
                            f"(seconds), or sweep it as an axis 'at_s'")
    duration = _number(w, "duration_s", data["duration_s"]) if "duration_s" in data else None
    if duration is not None and duration <= 0:
        raise UserError(f"{w}: field 'duration_s': {duration:g} must be more than 0")
    seed = data.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
        raise UserError(f"{w}: field 'seed': {seed!r} must be a whole number")

    safe = dict(SAFE_DEFAULTS)
    sdata = data.get("safe") or {}
    if not isinstance(sdata, Mapping):
        raise UserError(f"{w}: field 'safe': must be a mapping of thresholds, got {sdata!r}")
    for k, v in sdata.items():
        if k not in SAFE_FIELDS:
            raise UserError(f"{w}: field 'safe': unknown threshold {k!r}{catalog.suggest(str(k), SAFE_FIELDS)}; "
                            f"allowed: {', '.join(SAFE_FIELDS)}")
        if k == "require_goal":
            if not isinstance(v, bool):
                raise UserError(f"{w}: field 'safe.require_goal': {v!r} must be true or false")
        elif v is not None:
            v = _number(f"{w}: field 'safe'", k, v)
        safe[k] = v
    if safe["decel_window_s"] is None or safe["decel_window_s"] < 0.1:
        raise UserError(f"{w}: field 'safe.decel_window_s': must be at least one step (0.1 s)")

    goal = None
    if data.get("goal") is not None:
        g = data["goal"]
        from flexsim.harness import metrics
        if not isinstance(g, Mapping) or "metric" not in g:
            raise UserError(f"{w}: field 'goal': must be a mapping with 'metric' and equals/min/max, got {g!r}")
        for k in g:
            if k not in GOAL_FIELDS:
                raise UserError(f"{w}: field 'goal': unknown field {k!r}; allowed: {', '.join(GOAL_FIELDS)}")
        goal = Goal(str(g["metric"]), dict(g.get("args") or {}), g.get("equals"), g.get("min"), g.get("max"))
        metrics.validate(goal, f"{w}: field 'goal'")  # the metric exists and takes these args
        if not any(k in g for k in ("equals", "min", "max")):
            raise UserError(f"{w}: field 'goal': give 'equals', 'min' or 'max' for {g['metric']}")

    baseline = data.get("baseline", False)
    if not isinstance(baseline, bool):
        raise UserError(f"{w}: field 'baseline': {baseline!r} must be true or false")
    rule_id = rule_file = None
    if data.get("rule") is not None:
        r = data["rule"]
        if not isinstance(r, Mapping) or "id" not in r:
            raise UserError(f"{w}: field 'rule': must be a mapping with 'id' (the rule it regenerates), got {r!r}")
        for k in r:
            if k not in RULE_OUT_FIELDS:
                raise UserError(f"{w}: field 'rule': unknown field {k!r}; allowed: {', '.join(RULE_OUT_FIELDS)}")
        rule_id, rule_file = str(r["id"]), (str(r["file"]) if r.get("file") else None)
        if not conds:
            raise UserError(f"{w}: field 'rule': no axis has a 'condition', so there is nothing to derive; "
                            f"give an axis 'condition: <{'|'.join(CONDITIONS)}>'")

    return Sweep(
        name=str(data.get("name", path.stem)), path=path, description=str(data.get("description", "")),
        scenario=scenario.name, case=None if case is None else str(case), program=program_data, at_s=at_s,
        duration_s=duration, seed=seed, axes=tuple(axes), safe=safe, goal=goal,
        rule_id=rule_id, rule_file=rule_file, knobs=knobs, baseline=baseline,
    )
