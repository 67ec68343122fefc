"""Scenario manifests: ``scenarios/<name>/scenario.yaml`` plus the plain SUMO XML beside it.

Scenarios are data, found by reading manifests, never by importing code. A manifest names the
network sources, the routes, the ego, a seed and a duration, and its cases; a case is optional
instructions (an AutoIR file and a submission time) plus expectations checked on the run.
Misspelt keys are errors, not silently ignored settings.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, model_validator

from flexsim.core import autoir, catalog, limits
from flexsim.core import load as loading
from flexsim.core.catalog import Value
from flexsim.core.errors import ProblemsError, UserError
from flexsim.core.load import Strict
from flexsim.core.submission import Spoken, Submission
from flexsim.harness import metrics
from flexsim.harness.metrics import Expectation


def scenarios_dir() -> Path:
    env = os.environ.get("FLEXSIM_SCENARIOS")
    return Path(env) if env else Path(__file__).resolve().parents[2] / "scenarios"


@dataclass(frozen=True)
class Case:
    name: str
    description: str
    submissions: tuple[Submission, ...] = ()
    spoken: tuple[Spoken, ...] = ()
    expect: tuple[Expectation, ...] = ()
    duration_s: float | None = None
    variant: str | None = None  # network variant (e.g. left-hand traffic)
    params: dict[str, Value] = field(default_factory=dict)  # the ADS configured so from the start
    validate: bool = True  # False: overrides bypass the rule base (sweeps, planner tests)
    data: dict[str, Any] = field(default_factory=dict)  # other keys later issues add


@dataclass(frozen=True)
class Scenario:
    name: str
    folder: Path
    description: str
    sources: tuple[Path, ...]
    net_options: tuple[str, ...]
    variants: dict[str, tuple[str, ...]]
    routes: tuple[Path, ...]
    ego: str
    seed: int
    duration_s: float
    cases: dict[str, Case]
    data: dict[str, Any] = field(default_factory=dict)

    def case(self, name: str | None) -> Case:
        if name is None:
            return next(iter(self.cases.values()))
        if name not in self.cases:
            raise UserError(
                f"scenario {self.name!r} has no case {name!r}{catalog.suggest(name, self.cases)}; "
                f"its cases are {', '.join(self.cases)}"
            )
        return self.cases[name]

    def net(self, variant: str | None = None) -> Path:
        from flexsim.sim import network
        if variant is not None and variant not in self.variants:
            raise UserError(
                f"scenario {self.name!r} has no network variant {variant!r}; "
                f"variants: {', '.join(self.variants) or 'none'}"
            )
        opts = self.net_options + (self.variants.get(variant, ()) if variant else ())
        return network.build(self.sources, opts, name=f"{self.name}-{variant}" if variant else self.name)


# --- the manifest's schema -------------------------------------------------------------------

# netconvert options a manifest may pass (flag: what its value must look like). Anything else
# (--output-file, --configuration-file, --plain-output-prefix, ...) could write or read files
# outside the scenario folder, so it is refused.
NETCONVERT_OPTIONS: dict[str, str] = {
    "--opposites.guess": "bool", "--lefthand": "bool", "--no-turnarounds": "bool",
    "--no-internal-links": "bool", "--roundabouts.guess": "bool", "--tls.guess": "bool",
    "--sidewalks.guess": "bool", "--crossings.guess": "bool", "--walkingareas": "bool",
    "--junctions.join": "bool", "--geometry.remove": "bool", "--ramps.guess": "bool",
    "--default.speed": "number", "--default.lanewidth": "number", "--default.lanenumber": "number",
    "--junctions.corner-detail": "number", "--tls.default-type": "word",
    # for maps imported from OpenStreetMap
    "--tls.guess-signals": "bool", "--tls.join": "bool", "--edges.join": "bool",
    "--osm.sidewalks": "bool", "--osm.crossings": "bool", "--osm.turn-lanes": "bool",
    "--keep-edges.by-vclass": "words", "--remove-edges.by-vclass": "words",
    "--remove-edges.isolated": "bool", "--keep-edges.components": "number",
}
_VALUE = {"bool": re.compile(r"^(true|false)$"), "number": re.compile(r"^[0-9]+(\.[0-9]+)?$"),
          "word": re.compile(r"^[A-Za-z_]+$"), "words": re.compile(r"^[A-Za-z_]+(,[A-Za-z_]+)*$")}

Seconds = Annotated[float, Field(gt=0, le=limits.MAX_RUN_S,
                                 description=f"a number of seconds, more than 0 and at most {limits.MAX_RUN_S:g}")]
Time = Annotated[float, Field(ge=0, le=limits.MAX_RUN_S,
                              description=f"a simulation time: 0 to {limits.MAX_RUN_S:g} seconds")]
Number = Annotated[float, Field(description="a number")]


class InstructionDoc(Strict):
    """An instruction of a case: an AutoIR file (beside the manifest) or a sentence, at a time."""

    autoir: str | None = Field(None, description="an AutoIR file name, inside the scenario folder")
    say: str | None = Field(None, description="a sentence, as a passenger says it")
    at: Time = 0.0

    @model_validator(mode="after")
    def _one_kind(self) -> InstructionDoc:
        if (self.autoir is None) == (self.say is None):
            raise ValueError("needs either an 'autoir' file or a 'say' sentence")
        return self


class ExpectDoc(Strict):
    """An expectation checked on the run: a metric (with args) compared with equals/min/max/approx."""

    metric: str = Field(description="a metric name (flexsim.harness.metrics)")
    args: dict[str, str | bool | float] = Field(default_factory=dict)
    equals: bool | float | str | None = None
    min: Number | None = None
    max: Number | None = None
    approx: Number | None = None
    tol: Number | None = None
    why: str = ""


class CaseDoc(Strict):
    description: str = ""
    instructions: list[InstructionDoc] = Field(default_factory=list)
    expect: list[ExpectDoc] = Field(default_factory=list)
    duration_s: Seconds | None = None
    network: str | None = Field(None, description="a network variant of the scenario")
    params: dict[str, bool | str | float] = Field(default_factory=dict)
    validate_: bool = Field(True, alias="validate", description="true or false")


class NetworkDoc(Strict):
    sources: list[str] = Field(default_factory=list, description="netconvert source files inside the scenario folder")
    options: list[str] = Field(default_factory=list)
    variants: dict[str, list[str]] = Field(default_factory=dict)


class RouteKnobDoc(Strict):
    """An attribute of a route or flow element, rewritten in a copy of the routes file."""

    element: str = Field(description="the XML element, e.g. flow")
    id: str | list[str] = Field(description="the element's id, or a list of ids")
    attr: str = Field(description="the attribute rewritten, e.g. vehsPerHour")
    file: str | None = Field(None, description="which routes file (default: the first)")


class KnobDoc(Strict):
    """A knob a sweep may vary: an XML attribute (``route``) or an ego parameter (``param``)."""

    route: RouteKnobDoc | None = None
    param: str | None = Field(None, description="a numeric catalog parameter")
    unit: str | None = None
    min: Number | None = None
    max: Number | None = None
    description: str = ""


class SweepBlockDoc(Strict):
    knobs: dict[str, KnobDoc] = Field(default_factory=dict)


class ScenarioDoc(Strict):
    """``scenarios/<name>/scenario.yaml``."""

    name: str | None = None
    description: str = ""
    network: NetworkDoc = NetworkDoc()
    routes: list[str] = Field(default_factory=list, description="SUMO route files inside the scenario folder")
    ego: str = "ego"
    seed: int = Field(42, ge=0, le=limits.MAX_SEED, description=f"a whole number from 0 to {limits.MAX_SEED}")
    duration_s: Seconds = 60.0
    cases: dict[str, CaseDoc | None] = Field(min_length=1)
    sweep: SweepBlockDoc | None = Field(None, description="knobs a sweep may vary (flexsim.sweep.spec)")


class ManifestError(ProblemsError, UserError):
    what = "scenario manifest"


def _label(path: loading.Path_) -> tuple[str, str]:
    """``case native: expectation 2: `` + the field, as people read a manifest."""
    if len(path) >= 2 and path[0] == "cases":
        ctx = f"case {path[1]}: "
        rest = path[2:]
        if len(rest) >= 2 and rest[0] in ("instructions", "expect") and isinstance(rest[1], int):
            noun = "instruction" if rest[0] == "instructions" else "expectation"
            return f"{ctx}{noun} {rest[1] + 1}: ", loading.dotted(rest[2:])
        return ctx, loading.dotted(rest)
    return loading.plain_label(path)


def _inside(folder: Path, name: str, doc: loading.Document, at: loading.Path_, what: str,
            problems: list[str]) -> Path:
    """``folder / name``, which must stay inside the scenario folder."""
    p = folder / name
    try:
        p.resolve().relative_to(folder.resolve())
    except ValueError:
        problems.append(f"{doc.where(at)}: {what} {name!r} is outside the scenario folder; "
                        f"give a file name inside {folder}")
    return p


def _options(opts: list[str], doc: loading.Document, at: loading.Path_, problems: list[str]) -> None:
    i = 0
    while i < len(opts):
        flag = opts[i]
        kind = NETCONVERT_OPTIONS.get(flag)
        if kind is None:
            problems.append(f"{doc.where((*at, i))}: netconvert option {loading.show(flag)} is not allowed"
                            f"{catalog.suggest(flag, NETCONVERT_OPTIONS)}; allowed: {', '.join(NETCONVERT_OPTIONS)}")
            return
        value = opts[i + 1] if i + 1 < len(opts) else None
        if value is None or not _VALUE[kind].match(value):
            problems.append(f"{doc.where((*at, min(i + 1, len(opts) - 1)))}: netconvert option {flag} "
                            f"needs a {kind} value after it, got {loading.show(value)}")
            return
        i += 2


def load(folder: Path) -> Scenario:
    """Read and check ``folder/scenario.yaml``: every problem listed, positioned; nothing partial."""
    path = folder / "scenario.yaml"
    try:
        doc = loading.read(path, "manifest")
        m = loading.check(doc, ScenarioDoc, _label)
    except loading.LoadError as exc:
        raise ManifestError(exc.problems, str(path)) from None
    assert isinstance(m, ScenarioDoc)
    problems: list[str] = []
    _options(m.network.options, doc, ("network", "options"), problems)
    for vname, vopts in m.network.variants.items():
        _options(vopts, doc, ("network", "variants", vname), problems)
    sources = tuple(_inside(folder, s, doc, ("network", "sources", i), "network source", problems)
                    for i, s in enumerate(m.network.sources))
    routes = tuple(_inside(folder, r, doc, ("routes", i), "routes file", problems)
                   for i, r in enumerate(m.routes))
    cases = {}
    for cname, c in m.cases.items():
        c = c or CaseDoc()
        where = f"case {cname}"
        at_case = ("cases", cname)
        subs, spoken = [], []
        for i, ins in enumerate(c.instructions):
            at = (*at_case, "instructions", i)
            if ins.say is not None:
                spoken.append(Spoken(float(ins.at), ins.say))
                continue
            assert ins.autoir is not None
            file = _inside(folder, ins.autoir, doc, (*at, "autoir"), "AutoIR file", problems)
            try:
                program = autoir.load(file)
            except autoir.AutoIRError as exc:
                problems += [f"{doc.where((*at, 'autoir'))}: {where}: instruction {i + 1}: {p}"
                             if not p.startswith(str(file)) else p for p in exc.problems]
                continue
            subs.append(Submission(float(ins.at), program, f"{cname}: {ins.autoir}"))
        duration = c.duration_s if c.duration_s is not None else m.duration_s
        for i, ins in enumerate(c.instructions):  # reported, never silently dropped by the loop
            for p in limits.late_instructions([(ins.at, f"instruction {i + 1}")], duration):
                problems.append(f"{doc.where((*at_case, 'instructions', i, 'at'))}: {where}: {p}")
        expects = []
        for i, e in enumerate(c.expect):
            expectation = Expectation(e.metric, dict(e.args), e.equals, e.min, e.max, e.approx, e.tol, e.why)
            try:
                metrics.validate(expectation, f"{where}: expectation {i + 1}")
            except UserError as exc:
                problems.append(f"{doc.where((*at_case, 'expect', i, 'metric'))}: {exc}")
                continue
            expects.append(expectation)
        params = {}
        for pname, value in c.params.items():
            try:
                params[pname] = autoir.parse_start_value(pname, value, f"{where}: params")
            except UserError as exc:
                problems.append(f"{doc.where((*at_case, 'params', pname), key=True)}: {exc}")
        if c.network is not None and c.network not in m.network.variants:
            problems.append(f"{doc.where((*at_case, 'network'))}: {where}: network variant {c.network!r} "
                            f"is not one of the manifest's{catalog.suggest(c.network, m.network.variants)}; "
                            f"variants: {', '.join(m.network.variants) or 'none'}")
        cases[cname] = Case(
            name=cname,
            description=c.description,
            submissions=tuple(subs),
            spoken=tuple(spoken),
            expect=tuple(expects),
            duration_s=c.duration_s,
            variant=c.network,
            params=params,
            validate=c.validate_,
        )
    if problems:
        raise ManifestError(problems, str(path))
    return Scenario(
        name=m.name or folder.name,
        folder=folder,
        description=m.description,
        sources=sources,
        net_options=tuple(m.network.options),
        variants={k: tuple(v) for k, v in m.network.variants.items()},
        routes=routes,
        ego=m.ego,
        seed=m.seed,
        duration_s=float(m.duration_s),
        cases=cases,
        data={"sweep": doc.data["sweep"]} if m.sweep is not None else {},
    )


def discover(root: Path | None = None) -> dict[str, Scenario]:
    """Every scenario under ``root`` (default ``scenarios/``), by name, in name order."""
    root = root or scenarios_dir()
    found = {}
    problems: list[str] = []
    for manifest in sorted(root.glob("*/scenario.yaml")):  # every problem of every manifest
        try:
            s = load(manifest.parent)
        except ManifestError as exc:
            problems += exc.problems
            continue
        found[s.name] = s
    if problems:
        raise ManifestError(problems)
    return found


def get(name: str, root: Path | None = None) -> Scenario:
    all_ = discover(root)
    if name not in all_:
        raise UserError(f"no scenario {name!r}{catalog.suggest(name, all_)}; scenarios: {', '.join(all_)}")
    return all_[name]
