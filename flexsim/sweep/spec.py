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
from typing import Annotated, Any, ClassVar

from pydantic import Field

from flexsim.core import autoir, catalog, limits
from flexsim.core import conditions as vocabulary
from flexsim.core import load as loading
from flexsim.core.errors import ProblemsError, UserError
from flexsim.core.load import Strict
from flexsim.harness.metrics import Expectation

MAX_POINTS = 20_000
BUILTIN_KNOBS = ("at_s", "value", "seed")
KNOB_FIELDS = ("route", "param", "unit", "min", "max", "description")
ROUTE_FIELDS = ("element", "id", "attr", "file")
BOUNDS = ("auto", "min", "max", "both")
# Rule conditions a sweep axis can bound: (lower-bound field, upper-bound field, observation),
# from the one condition vocabulary.
CONDITIONS: Mapping[str, tuple[str | None, str | None, str]] = vocabulary.BOUNDED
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
    conditions: tuple[
        str, ...
    ] = ()  # rule conditions this axis bounds (none: the rule cannot see it)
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
        return [
            dict(zip(names, combo, strict=True))
            for combo in itertools.product(*(a.values for a in self.axes))
        ]

    def fingerprint(self) -> str:
        """A hash of everything that decides a point's result (resume refuses a changed sweep)."""
        data = {
            "scenario": self.scenario,
            "case": self.case,
            "program": self.program,
            "at_s": self.at_s,
            "duration_s": self.duration_s,
            "seed": self.seed,
            "baseline": self.baseline,
            "knobs": {a.name: a.knob.__dict__ for a in self.axes},
        }
        return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[
            :16
        ]

    def grid_text(self) -> str:
        parts = []
        for a in self.axes:
            v = a.values
            step = _regular_step(v)
            if step is not None and len(v) > 2:
                parts.append(
                    f"{a.name} {v[0]:g}..{v[-1]:g} step {step:g} {a.knob.unit}".rstrip(" -")
                )
            else:
                parts.append(
                    f"{a.name} {{{', '.join(f'{x:g}' for x in v)}}} {a.knob.unit}".rstrip(" -")
                )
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
        "at_s": Knob(
            "at_s", "at_s", "s", 0.0, None, "when the program is submitted (simulation time)"
        ),
        "value": Knob("value", "value", "-", None, None, "the program's configAction"),
        "seed": Knob("seed", "seed", "-", 0, None, "SUMO's random seed"),
    }
    for name, spec in (block.get("knobs") or {}).items():
        w = f"{where}: knob {name!r}"
        if name in BUILTIN_KNOBS:
            raise UserError(
                f"{w}: {name!r} is a built-in knob; built-ins are {', '.join(BUILTIN_KNOBS)}"
            )
        if not isinstance(spec, Mapping):
            raise UserError(f"{w}: must be a mapping with 'route' or 'param', got {spec!r}")
        for k in spec:
            if k not in KNOB_FIELDS:
                raise UserError(
                    f"{w}: unknown field {k!r}{catalog.suggest(k, KNOB_FIELDS)}; allowed: {', '.join(KNOB_FIELDS)}"
                )
        low = _number(w, "min", spec["min"]) if "min" in spec else None
        high = _number(w, "max", spec["max"]) if "max" in spec else None
        common = {
            "unit": str(spec.get("unit", "-")),
            "low": low,
            "high": high,
            "description": str(spec.get("description", "")),
        }
        if ("route" in spec) == ("param" in spec):
            raise UserError(
                f"{w}: give exactly one of 'route' (an XML attribute) or 'param' (an ego parameter)"
            )
        if "route" in spec:
            r = spec["route"]
            if (
                not isinstance(r, Mapping)
                or any(k not in ROUTE_FIELDS for k in r)
                or not all(k in r for k in ROUTE_FIELDS[:3])
            ):
                raise UserError(
                    f"{w}: field 'route': {r!r} must be a mapping with element, id (one or a list), attr (and optionally file)"
                )
            ids = tuple(str(i) for i in r["id"]) if isinstance(r["id"], list) else (str(r["id"]),)
            knobs[name] = Knob(
                name,
                "route",
                element=str(r["element"]),
                ids=ids,
                attr=str(r["attr"]),
                file=str(r.get("file", "")),
                **common,
            )
        else:
            p = spec["param"]
            if p not in catalog.BY_NAME:
                raise UserError(
                    f"{w}: field 'param': {p!r} is not a catalog parameter{catalog.suggest(str(p), catalog.BY_NAME)}"
                )
            cp = catalog.BY_NAME[p]
            if cp.kind != "float":
                raise UserError(
                    f"{w}: field 'param': {p} is {cp.kind}; only numeric parameters can be swept"
                )
            common["low"] = cp.low if low is None else low
            common["high"] = cp.high if high is None else high
            common["unit"] = cp.unit if common["unit"] == "-" else common["unit"]
            knobs[name] = Knob(name, "param", param=str(p), **common)
    return knobs


# --- sweep files ---------------------------------------------------------------------------------


Number = Annotated[float, Field(description="a finite number")]


class AxisDoc(Strict):
    """One axis: ``values: [..]`` or ``start``/``stop``/``step``; optionally the rule condition it bounds."""

    values: list[Number] | None = None
    start: Number | None = None
    stop: Number | None = None
    step: Number | None = None
    condition: str | list[str] | None = Field(
        None, description="a condition a sweep can bound: " + ", ".join(vocabulary.BOUNDED)
    )
    bound: str = Field("auto", description="one of " + ", ".join(BOUNDS))


class SafeDoc(Strict):
    """The thresholds that make a point safe (defaults: ``SAFE_DEFAULTS``)."""

    noun: ClassVar[str] = "threshold"

    max_collisions: Number | None = 0
    min_ttc_vehicle_s: Number | None = 3.0
    min_ttc_person_s: Number | None = 3.0
    max_decel_mps2: Number | None = 3.0
    decel_window_s: Number | None = 0.5
    max_red_light_runs: Number | None = None
    min_gap_pedestrian_m: Number | None = None
    min_oncoming_gap_m: Number | None = None
    require_goal: bool = Field(False, description="true or false")


class GoalDoc(Strict):
    metric: str = Field(description="a metric name (flexsim.harness.metrics)")
    args: dict[str, str | bool | float] = Field(default_factory=dict)
    equals: bool | float | str | None = None
    min: Number | None = None
    max: Number | None = None


class RuleOutDoc(Strict):
    id: str = Field(description="the id of the rule the sweep regenerates")
    file: str | None = None


class SweepDoc(Strict):
    """``sweeps/<name>.yaml``."""

    name: str | None = None
    description: str = ""
    scenario: str = Field(description="a scenario name")
    case: str | None = None
    program: autoir.ProgramRef = Field(
        description="an AutoIR file (beside the sweep file) or the program itself"
    )
    at_s: (
        Annotated[
            float, Field(ge=0, le=limits.MAX_RUN_S, description="a simulation time in seconds")
        ]
        | None
    ) = None
    duration_s: (
        Annotated[
            float,
            Field(gt=0, le=limits.MAX_RUN_S, description="a number of seconds, at most a day"),
        ]
        | None
    ) = None
    seed: (
        Annotated[
            int,
            Field(
                ge=0, le=limits.MAX_SEED, description=f"a whole number from 0 to {limits.MAX_SEED}"
            ),
        ]
        | None
    ) = None
    axes: dict[str, AxisDoc] = Field(min_length=1, description="knob name -> its values")
    safe: SafeDoc | None = None
    goal: GoalDoc | None = None
    rule: RuleOutDoc | None = None
    baseline: bool = Field(False, description="true or false")


class SweepError(ProblemsError, UserError):
    what = "sweep file"


def _values(spec: AxisDoc) -> tuple[tuple[float, ...], str, str]:
    """(values, field, problem): the axis' grid, or the field at fault and why."""
    has_values = spec.values is not None
    has_range = any(v is not None for v in (spec.start, spec.stop, spec.step))
    if has_values == has_range:
        return (), "", "give either 'values: [..]' or 'start', 'stop' and 'step'"
    if spec.values is not None:
        out = tuple(float(v) for v in spec.values)
        if not out:
            return (), "values", "field 'values': [] must be a non-empty list of numbers"
        if len(set(out)) != len(out) or list(out) != sorted(out):
            return (
                (),
                "values",
                f"field 'values': [{', '.join(f'{v:g}' for v in out)}] must be strictly increasing",
            )
        return out, "", ""
    for k in ("start", "stop", "step"):
        if getattr(spec, k) is None:
            return (), "", f"missing field {k!r} (a range needs start, stop and step)"
    start, stop, step = float(spec.start), float(spec.stop), float(spec.step)  # type: ignore[arg-type]
    if step <= 0:
        return (), "step", f"field 'step': {spec.step:g} is not allowed; it must be more than 0"
    if stop < start:
        return (), "stop", f"field 'stop': {spec.stop:g} is below start {spec.start:g}"
    n = math.floor((stop - start) / step + 1e-9) + 1
    if n > MAX_POINTS:
        return (), "", f"{n} values on one axis; at most {MAX_POINTS}"
    return tuple(round(start + i * step, 9) for i in range(n)), "", ""


def load(path: str | Path, scenarios_root: Path | None = None) -> Sweep:
    """Read and check a sweep file against its scenario's knobs and the catalog; every problem
    is listed, each with its file, line and column."""
    from flexsim.harness import metrics
    from flexsim.harness import scenario as sc

    path = Path(path)
    try:
        doc = loading.read(path, "sweep file")
        m = loading.check(doc, SweepDoc)
    except loading.LoadError as exc:
        raise SweepError(exc.problems, str(path)) from None
    assert isinstance(m, SweepDoc)
    problems: list[str] = []

    def bad(at: loading.Path_, msg: str, *, key: bool = False) -> None:
        problems.append(f"{doc.where(at, key=key)}: {msg}")

    try:
        scenario = sc.get(m.scenario, scenarios_root)
    except UserError as exc:
        bad(("scenario",), f"field 'scenario': {exc}")
        raise SweepError(problems, str(path)) from None
    case = m.case
    if case is not None:
        try:
            scenario.case(case)
        except UserError as exc:
            bad(("case",), f"field 'case': {exc}")
    try:
        knobs = knobs_of(scenario)
    except UserError as exc:
        bad(("scenario",), f"field 'scenario': {exc}")
        raise SweepError(problems, str(path)) from None

    program: autoir.Program = ()
    if isinstance(m.program, str):
        ppath = Path(m.program) if Path(m.program).is_absolute() else path.parent / m.program
        try:
            program = autoir.load(ppath)
        except UserError as exc:
            bad(("program",), f"field 'program': {exc}")
    else:
        try:
            program = autoir.from_document(doc, ("program",))
        except autoir.AutoIRError as exc:
            problems += [
                f"{p.split(': ', 1)[0]}: field 'program': {p.split(': ', 1)[1]}"
                for p in exc.problems
            ]
    program_data = tuple(a.to_dict() for a in program)

    axes = []
    for name, spec in m.axes.items():
        at = ("axes", name)
        aw = f"axis {name!r}"
        if name not in knobs:
            bad(
                at,
                f"{aw}: {name!r} is not a knob of scenario {scenario.name}"
                f"{catalog.suggest(str(name), knobs)}; its knobs are {', '.join(knobs)}",
                key=True,
            )
            continue
        values, vfield, why = _values(spec)
        if why:
            bad((*at, vfield) if vfield else at, f"{aw}: {why}")
            continue
        knob = knobs[name]
        if name == "value":
            if len(program) != 1 or program[0].param.kind != "float":
                bad(
                    at,
                    f"{aw}: the 'value' knob needs a program of one numeric action, got "
                    f"{'; '.join(a.describe() for a in program) or 'none'}",
                    key=True,
                )
                continue
            p = program[0].param
            out = [v for v in values if not p.in_range(v)]
            if out:
                bad(
                    (*at, "values"),
                    f"{aw}: field 'values': {out[0]:g} is out of range for {p.name}; "
                    f"must be {p.allowed()}",
                )
                continue
            knob = Knob("value", "value", p.unit, p.low, p.high, f"the program's {p.name}")
        for v in values:
            if (knob.low is not None and v < knob.low - 1e-9) or (
                knob.high is not None and v > knob.high + 1e-9
            ):
                lo = "-inf" if knob.low is None else f"{knob.low:g}"
                hi = "inf" if knob.high is None else f"{knob.high:g}"
                bad(
                    at,
                    f"{aw}: value {v:g} is out of the knob's range; allowed: {lo} .. {hi} {knob.unit}",
                )
                break
            if knob.kind == "seed" and (v != int(v) or not 0 <= v <= limits.MAX_SEED):
                bad(
                    at,
                    f"{aw}: seed {v!r} is not allowed; seeds are whole numbers from 0 to {limits.MAX_SEED}",
                )
                break
            if knob.kind == "at_s" and v > limits.MAX_RUN_S:
                bad(at, f"{aw}: at_s {v:g} is after a day of simulated time")
                break
        raw = spec.condition
        conds_ = tuple(raw) if isinstance(raw, list) else (() if raw is None else (raw,))
        unknown = [c for c in conds_ if c not in CONDITIONS]
        for cond in unknown:
            bad(
                (*at, "condition"),
                f"{aw}: field 'condition': {cond!r} is not a condition a sweep can bound"
                f"{catalog.suggest(str(cond), CONDITIONS)}; allowed: {', '.join(CONDITIONS)}",
            )
        if spec.bound not in BOUNDS:
            bad(
                (*at, "bound"),
                f"{aw}: field 'bound': {spec.bound!r} is not allowed; use one of {', '.join(BOUNDS)}",
            )
        elif not conds_ and "bound" in spec.model_fields_set:
            bad((*at, "bound"), f"{aw}: field 'bound' needs a 'condition'")
        for c in conds_:
            if c in unknown:
                continue
            lo_f, hi_f, _ = CONDITIONS[c]
            if (spec.bound == "min" and lo_f is None) or (spec.bound == "max" and hi_f is None):
                bad(
                    (*at, "bound"),
                    f"{aw}: field 'bound': {c} has no {spec.bound} bound in the rule format",
                )
        axes.append(Axis(str(name), knob, values, conds_, spec.bound))
    npoints = math.prod(len(a.values) for a in axes)
    if npoints > MAX_POINTS:
        bad(("axes",), f"field 'axes': {npoints} points; at most {MAX_POINTS}")
    names = list(m.axes)  # as written: an axis with a problem still says what it varies
    conds = [
        c
        for a in m.axes.values()
        for c in ([a.condition] if isinstance(a.condition, str) else (a.condition or []))
    ]
    if len(set(conds)) != len(conds):
        bad(("axes",), f"field 'axes': two axes bound the same condition ({', '.join(conds)})")

    try:
        base_case = scenario.case(case)
    except UserError:
        base_case = None
    at_s = m.at_s
    if at_s is None and "at_s" not in names and base_case is not None:
        if base_case.submissions:
            at_s = base_case.submissions[0].at_s
        else:
            bad(
                (),
                "field 'at_s' is missing: say when the program is submitted (seconds), or sweep it "
                "as an axis 'at_s'",
            )
    duration = m.duration_s
    run_s = duration or (base_case.duration_s if base_case else None) or scenario.duration_s
    latest = max([at_s or 0.0] + [max(a.values) for a in axes if a.name == "at_s"])
    if latest >= run_s:  # an instruction after the end would silently never be submitted
        bad(
            ("at_s",) if m.at_s is not None else ("axes", "at_s"),
            f"the program is submitted at {latest:g} s, after the run ends at {run_s:g} s; give an "
            f"earlier time or a longer duration_s",
        )

    safe = dict(SAFE_DEFAULTS)
    if m.safe is not None:
        for k in m.safe.model_fields_set:
            v = getattr(m.safe, k)
            safe[k] = v if k == "require_goal" or v is None else float(v)
    if safe["decel_window_s"] is None or safe["decel_window_s"] < 0.1:
        bad(
            ("safe", "decel_window_s"),
            "field 'safe.decel_window_s': must be at least one step (0.1 s)",
        )

    goal = None
    if m.goal is not None:
        g = m.goal
        goal = Goal(g.metric, dict(g.args), g.equals, g.min, g.max)
        try:
            metrics.validate(goal, "field 'goal'")  # the metric exists and takes these args
        except UserError as exc:
            bad(("goal", "metric"), str(exc))
        if not ({"equals", "min", "max"} & g.model_fields_set):
            bad(("goal",), f"field 'goal': give 'equals', 'min' or 'max' for {g.metric}")

    rule_id = rule_file = None
    if m.rule is not None:
        rule_id, rule_file = m.rule.id, (m.rule.file or None)
        if not conds:
            bad(
                ("rule",),
                f"field 'rule': no axis has a 'condition', so there is nothing to derive; "
                f"give an axis 'condition: <{'|'.join(CONDITIONS)}>'",
            )
    if problems:
        raise SweepError(problems, str(path))
    seed = m.seed
    baseline = m.baseline

    return Sweep(
        name=m.name or path.stem,
        path=path,
        description=m.description,
        scenario=scenario.name,
        case=None if case is None else str(case),
        program=program_data,
        at_s=at_s,
        duration_s=duration,
        seed=seed,
        axes=tuple(axes),
        safe=safe,
        goal=goal,
        rule_id=rule_id,
        rule_file=rule_file,
        knobs=knobs,
        baseline=baseline,
    )
