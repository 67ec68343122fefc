"""Scenario manifests: ``scenarios/<name>/scenario.yaml`` plus the plain SUMO XML beside it.

Scenarios are data, found by reading manifests, never by importing code. A manifest names the
network sources, the routes, the ego, a seed and a duration, and its cases; a case is optional
instructions (an AutoIR file and a submission time) plus expectations checked on the run.
Misspelt keys are errors, not silently ignored settings.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, model_validator

from flexsim.core import autoir, catalog, limits, resources
from flexsim.core import load as loading
from flexsim.core.catalog import Value
from flexsim.core.errors import ProblemsError, UserError
from flexsim.core.load import Strict
from flexsim.core.submission import Spoken, Submission
from flexsim.harness import metrics
from flexsim.harness.metrics import Expectation


def scenarios_dir() -> Path:
    env = os.environ.get("FLEXSIM_SCENARIOS")
    return Path(env) if env else resources.data("scenarios")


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
    sumo: SumoInputs | None = None  # a network built by others (None: plain XML sources)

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
        name = f"{self.name}-{variant}" if variant else self.name
        if self.sumo is not None:
            return self.sumo.net_path(opts, name)
        return network.build(self.sources, opts, name=name)

    def run_inputs(self) -> RunInputs:
        """What SUMO is started with besides the network: routes, additional files, a .sumocfg."""
        if self.sumo is None:
            return RunInputs(routes=self.routes)
        s = self.sumo
        routes, additional = s.routes, s.additional
        if s.sumocfg is not None:
            # the configuration's own files, then the manifest's (given on the command line,
            # they would replace the configuration's instead of adding to them)
            found = sumocfg_inputs(s.sumocfg)
            if routes:
                routes = (*found.get("route-files", []), *routes)
            if additional:
                additional = (*found.get("additional-files", []), *additional)
        return RunInputs(routes=routes, additional=additional, config=s.sumocfg, ego_route=s.ego)


@dataclass(frozen=True)
class RunInputs:
    routes: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    config: Path | None = None
    ego_route: Any = None  # EgoSpec: flexsim adds the ego


# --- the manifest's schema -------------------------------------------------------------------

# netconvert options a manifest may pass (flag: what its value must look like). Anything else
# (--output-file, --configuration-file, --plain-output-prefix, ...) could write or read files
# outside the scenario folder, so it is refused.
NETCONVERT_OPTIONS: dict[str, str] = {
    "--opposites.guess": "bool",
    "--lefthand": "bool",
    "--no-turnarounds": "bool",
    "--no-internal-links": "bool",
    "--roundabouts.guess": "bool",
    "--tls.guess": "bool",
    "--sidewalks.guess": "bool",
    "--crossings.guess": "bool",
    "--walkingareas": "bool",
    "--junctions.join": "bool",
    "--geometry.remove": "bool",
    "--ramps.guess": "bool",
    "--default.speed": "number",
    "--default.lanewidth": "number",
    "--default.lanenumber": "number",
    "--junctions.corner-detail": "number",
    "--tls.default-type": "word",
    # for maps imported from OpenStreetMap
    "--tls.guess-signals": "bool",
    "--tls.join": "bool",
    "--edges.join": "bool",
    "--osm.sidewalks": "bool",
    "--osm.crossings": "bool",
    "--osm.turn-lanes": "bool",
    "--keep-edges.by-vclass": "words",
    "--remove-edges.by-vclass": "words",
    "--remove-edges.isolated": "bool",
    "--keep-edges.components": "number",
}
_VALUE = {
    "bool": re.compile(r"^(true|false)$"),
    "number": re.compile(r"^[0-9]+(\.[0-9]+)?$"),
    "word": re.compile(r"^[A-Za-z_]+$"),
    "words": re.compile(r"^[A-Za-z_]+(,[A-Za-z_]+)*$"),
}

Seconds = Annotated[
    float,
    Field(
        gt=0,
        le=limits.MAX_RUN_S,
        description=f"a number of seconds, more than 0 and at most {limits.MAX_RUN_S:g}",
    ),
]
Time = Annotated[
    float,
    Field(
        ge=0,
        le=limits.MAX_RUN_S,
        description=f"a simulation time: 0 to {limits.MAX_RUN_S:g} seconds",
    ),
]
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
    sources: list[str] = Field(
        default_factory=list, description="netconvert source files inside the scenario folder"
    )
    net: str | None = Field(
        None,
        description="a SUMO network built by others: FILE.net.xml[.gz] "
        "(inside the folder, or ${SUMO_HOME}/... of the installed SUMO)",
    )
    patches: list[str] = Field(
        default_factory=list,
        description="netconvert patch files (.con.xml, .tll.xml, ...) applied to net",
    )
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


class EgoDoc(Strict):
    """An ego flexsim adds to a network built by others, routed by SUMO."""

    id: str = "ego"
    from_: str = Field(alias="from", description="the edge it starts on")
    to: str = Field(description="the edge it drives to")
    depart: Time = 0.0
    type: str = "DEFAULT_VEHTYPE"
    lane: int | str = Field("best", description="a lane index, or best, free, first, random")


class ScenarioDoc(Strict):
    """``scenarios/<name>/scenario.yaml``."""

    name: str | None = None
    description: str = ""
    network: NetworkDoc = NetworkDoc()
    routes: list[str] = Field(
        default_factory=list, description="SUMO route files inside the scenario folder"
    )
    sumocfg: str | None = Field(
        None, description="a SUMO configuration (.sumocfg) instead of network sources"
    )
    additional: list[str] = Field(
        default_factory=list, description="SUMO additional files (with sumocfg or network.net)"
    )
    ego: str | EgoDoc = Field(
        "ego", description="a vehicle id of the scenario's own demand, or one flexsim adds"
    )
    seed: int = Field(
        42, ge=0, le=limits.MAX_SEED, description=f"a whole number from 0 to {limits.MAX_SEED}"
    )
    duration_s: Seconds = 60.0
    cases: dict[str, CaseDoc | None] = Field(min_length=1)
    sweep: SweepBlockDoc | None = Field(
        None, description="knobs a sweep may vary (flexsim.sweep.spec)"
    )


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


def _inside(
    folder: Path,
    name: str,
    doc: loading.Document,
    at: loading.Path_,
    what: str,
    problems: list[str],
) -> Path:
    """``folder / name``, which must stay inside the scenario folder."""
    p = folder / name
    try:
        p.resolve().relative_to(folder.resolve())
    except ValueError:
        problems.append(
            f"{doc.where(at)}: {what} {name!r} is outside the scenario folder; "
            f"give a file name inside {folder}"
        )
    return p


def _options(
    opts: list[str], doc: loading.Document, at: loading.Path_, problems: list[str]
) -> None:
    i = 0
    while i < len(opts):
        flag = opts[i]
        kind = NETCONVERT_OPTIONS.get(flag)
        if kind is None:
            problems.append(
                f"{doc.where((*at, i))}: netconvert option {loading.show(flag)} is not allowed"
                f"{catalog.suggest(flag, NETCONVERT_OPTIONS)}; allowed: {', '.join(NETCONVERT_OPTIONS)}"
            )
            return
        value = opts[i + 1] if i + 1 < len(opts) else None
        if value is None or not _VALUE[kind].match(value):
            problems.append(
                f"{doc.where((*at, min(i + 1, len(opts) - 1)))}: netconvert option {flag} "
                f"needs a {kind} value after it, got {loading.show(value)}"
            )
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
    sources = tuple(
        _inside(folder, s, doc, ("network", "sources", i), "network source", problems)
        for i, s in enumerate(m.network.sources)
    )
    sumo_inputs = None
    if m.sumocfg is not None or m.network.net is not None or m.additional:
        # a scenario as SUMO users keep it: its files are resolved (and ${SUMO_HOME} expanded) here
        try:
            sumo_inputs = _sumo_inputs(doc.data, doc.data.get("network") or {}, folder, path)
        except UserError as exc:
            problems.append(str(exc))
        routes: tuple[Path, ...] = ()
    else:
        routes = tuple(
            _inside(folder, r, doc, ("routes", i), "routes file", problems)
            for i, r in enumerate(m.routes)
        )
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
                # a problem inside the AutoIR file keeps that file's own position; one about the
                # file as a whole (missing, unreadable) is placed at the manifest's `autoir` field
                inside = re.compile(re.escape(str(file)) + r":\d+:\d+: ")
                problems += [
                    p
                    if inside.match(p)
                    else f"{doc.where((*at, 'autoir'))}: {where}: instruction {i + 1}: {p}"
                    for p in exc.problems
                ]
                continue
            subs.append(Submission(float(ins.at), program, f"{cname}: {ins.autoir}"))
        duration = c.duration_s if c.duration_s is not None else m.duration_s
        for i, ins in enumerate(c.instructions):  # reported, never silently dropped by the loop
            for p in limits.late_instructions([(ins.at, f"instruction {i + 1}")], duration):
                problems.append(f"{doc.where((*at_case, 'instructions', i, 'at'))}: {where}: {p}")
        expects = []
        for i, e in enumerate(c.expect):
            expectation = Expectation(
                e.metric, dict(e.args), e.equals, e.min, e.max, e.approx, e.tol, e.why
            )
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
            problems.append(
                f"{doc.where((*at_case, 'network'))}: {where}: network variant {c.network!r} "
                f"is not one of the manifest's{catalog.suggest(c.network, m.network.variants)}; "
                f"variants: {', '.join(m.network.variants) or 'none'}"
            )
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
        routes=() if sumo_inputs is not None else routes,
        ego=_ego_id(doc.data.get("ego", "ego"), f"{path}: ego"),
        seed=m.seed,
        duration_s=float(m.duration_s),
        cases=cases,
        data={"sweep": doc.data["sweep"]} if m.sweep is not None else {},
        sumo=sumo_inputs
        if sumo_inputs is None
        else replace(sumo_inputs, ego=_ego_spec(doc.data.get("ego", "ego"), f"{path}: ego")),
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
        raise UserError(
            f"no scenario {name!r}{catalog.suggest(name, all_)}; scenarios: {', '.join(all_)}"
        )
    return all_[name]


# --- networks and demand built by others ---------------------------------------------------------
# A manifest may instead name a SUMO scenario as SUMO users keep it: ``sumocfg: FILE.sumocfg``, or
# ``network: {net: FILE.net.xml[.gz]}`` with ``routes:`` and ``additional:``; ``network:`` may add
# ``patches:`` (``.con.xml``/``.tll.xml``... applied by netconvert, e.g. a zebra crossing) and
# ``options:`` (netconvert options, e.g. ``--opposites.guess``): the patched network is then a build
# product in the cache like any other. Paths are relative to the manifest; ``${SUMO_HOME}``
# names the installed eclipse-sumo wheel (its OSM-derived example networks). The ego is a vehicle of
# the scenario's own demand (``ego: ID``) or one flexsim adds, routed by SUMO
# (``ego: {id: ego, from: EDGE, to: EDGE, depart: S}``).


@dataclass(frozen=True)
class EgoSpec:
    """The ego as a vehicle flexsim adds (routed by SUMO from ``from_edge`` to ``to_edge``)."""

    id: str
    from_edge: str
    to_edge: str
    depart_s: float = 0.0
    type: str = "DEFAULT_VEHTYPE"
    depart_lane: str = "best"  # SUMO's departLane: best, free, first, or a lane index


@dataclass(frozen=True)
class SumoInputs:
    """A scenario as SUMO users keep it: a .sumocfg, or a .net.xml with routes and additional files."""

    sumocfg: Path | None = None
    net: Path | None = None
    patches: tuple[Path, ...] = ()
    routes: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    ego: EgoSpec | None = None  # None: the ego is a vehicle of the demand (Scenario.ego)

    def base_net(self) -> Path:
        if self.net is not None:
            return self.net
        assert self.sumocfg is not None
        return sumocfg_inputs(self.sumocfg)["net-file"][0]

    def net_path(self, options: tuple[str, ...], name: str) -> Path:
        from flexsim.sim import network

        if not options and not self.patches:
            return self.base_net()
        return network.patch(self.base_net(), self.patches, options, name=name)


def expand(value: str, folder: Path) -> Path:
    """A manifest path: relative to the manifest's folder, ``${SUMO_HOME}`` the installed wheel."""
    from flexsim.sim.network import sumo_home

    raw = str(value)
    text = raw.replace("${SUMO_HOME}", str(sumo_home())).replace("$SUMO_HOME", str(sumo_home()))
    out = (folder / text).resolve()
    if text == raw and not out.is_relative_to(folder.resolve()):
        # only the installed SUMO's own data may lie outside the scenario folder
        raise UserError(
            f"{folder / 'scenario.yaml'}: {raw!r} is outside the scenario folder; "
            "keep the files beside the manifest, or name SUMO's own as ${SUMO_HOME}/..."
        )
    return out


def sumocfg_inputs(cfg: Path) -> dict[str, list[Path]]:
    """The input files a .sumocfg names (net-file, route-files, additional-files), resolved."""
    import xml.etree.ElementTree as ET

    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError) as exc:
        raise UserError(f"{cfg}: cannot read the SUMO configuration: {exc}") from None
    found: dict[str, list[Path]] = {}
    for key in ("net-file", "route-files", "additional-files"):
        el = root.find(f"input/{key}")
        if el is None:
            el = root.find(f".//{key}")
        if el is not None and el.get("value"):
            found[key] = [
                (cfg.parent / v.strip()).resolve()
                for v in el.get("value", "").split(",")
                if v.strip()
            ]
    if "net-file" not in found:
        raise UserError(f"{cfg}: no <net-file value=...> in <input>: a run needs the network")
    for key, paths in found.items():
        for p in paths:
            if not p.is_file():
                raise UserError(f"{cfg}: {key} {p}: file not found")
    return found


def _paths(value: Any, folder: Path, where: str) -> tuple[Path, ...]:
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not all(isinstance(x, str) for x in items):
        raise UserError(f"{where}: {value!r} must be a file name or a list of file names")
    out = tuple(expand(x, folder) for x in items)
    for p in out:
        if not p.is_file():
            raise UserError(f"{where}: {p}: file not found")
    return out


def _sumo_inputs(data: dict, net: dict, folder: Path, path: Path) -> SumoInputs | None:
    cfg, net_file = data.get("sumocfg"), net.get("net")
    if cfg is None and net_file is None:
        if "additional" in data:
            raise UserError(f"{path}: additional: needs sumocfg: or network: {{net: ...}}")
        return None
    if cfg is not None and net_file is not None:
        raise UserError(f"{path}: give sumocfg: or network: {{net: ...}}, not both")
    if net.get("sources"):
        raise UserError(f"{path}: network: net and sources exclude each other")
    if cfg is not None:
        (cfg_path,) = _paths(cfg, folder, f"{path}: sumocfg")
        sumocfg_inputs(cfg_path)  # fails early on a configuration without a network
        extra_routes = _paths(data.get("routes", []), folder, f"{path}: routes")
        return SumoInputs(
            sumocfg=cfg_path,
            routes=extra_routes,
            additional=_paths(data.get("additional", []), folder, f"{path}: additional"),
            patches=_paths(net.get("patches", []), folder, f"{path}: network: patches"),
        )
    (net_path,) = _paths(net_file, folder, f"{path}: network: net")
    if not (net_path.name.endswith(".net.xml") or net_path.name.endswith(".net.xml.gz")):
        raise UserError(
            f"{path}: network: net {net_file!r} must be a SUMO network, FILE.net.xml or FILE.net.xml.gz"
        )
    return SumoInputs(
        net=net_path,
        patches=_paths(net.get("patches", []), folder, f"{path}: network: patches"),
        routes=_paths(data.get("routes", []), folder, f"{path}: routes"),
        additional=_paths(data.get("additional", []), folder, f"{path}: additional"),
    )


def _ego_id(value: Any, where: str) -> str:
    if isinstance(value, str) and value:
        return value
    if isinstance(value, dict):
        return str(value.get("id", "ego"))
    raise UserError(
        f"{where}: {value!r} must be a vehicle id or a mapping {{id, from, to, depart}}"
    )


def _ego_spec(value: Any, where: str) -> EgoSpec | None:
    if not isinstance(value, dict):
        return None
    for key in ("from", "to"):
        if not isinstance(value.get(key), str) or not value.get(key):
            raise UserError(f"{where}: {key} {value.get(key)!r} must be an edge id of the network")
    depart = value.get("depart", 0.0)
    if isinstance(depart, bool) or not isinstance(depart, int | float) or depart < 0:
        raise UserError(f"{where}: depart {depart!r} must be a simulation time, 0 or more seconds")
    lane = value.get("lane", "best")
    if isinstance(lane, bool) or not (
        isinstance(lane, int) and lane >= 0 or lane in ("best", "free", "first", "random")
    ):
        raise UserError(
            f"{where}: lane {lane!r} must be a lane index (0 or more) or best, free, first, random"
        )
    return EgoSpec(
        str(value.get("id", "ego")),
        value["from"],
        value["to"],
        float(depart),
        str(value.get("type", "DEFAULT_VEHTYPE")),
        str(lane),
    )


def from_sumocfg(
    cfg: Path,
    *,
    ego: str | None = None,
    ego_from: str | None = None,
    ego_to: str | None = None,
    ego_depart: float | None = None,
    duration_s: float | None = None,
) -> Scenario:
    """A scenario made on the spot from a user's .sumocfg (``flexsim run --sumocfg``): one case, no
    expectations; the ego is a vehicle of its demand or one routed from an edge to an edge."""
    cfg = Path(cfg).resolve()
    if not cfg.is_file():
        raise UserError(f"--sumocfg {cfg}: file not found")
    sumocfg_inputs(cfg)
    inputs = SumoInputs(sumocfg=cfg)
    sc = Scenario(
        name=cfg.stem,
        folder=cfg.parent,
        description=f"SUMO configuration {cfg}",
        sources=(),
        net_options=(),
        variants={},
        routes=(),
        ego=ego or "ego",
        seed=42,
        duration_s=duration_s or DEFAULT_OWN_DURATION_S,
        cases={"run": Case("run", "the configuration as it is, the ego driving through it")},
        sumo=inputs,
    )
    return with_ego(sc, ego=ego, ego_from=ego_from, ego_to=ego_to, ego_depart=ego_depart)


DEFAULT_OWN_DURATION_S = 3600.0  # a user's scenario runs until the ego arrives, at most this long


def with_ego(
    sc: Scenario,
    *,
    ego: str | None = None,
    ego_from: str | None = None,
    ego_to: str | None = None,
    ego_depart: float | None = None,
) -> Scenario:
    """The scenario with the ego the command line names (``--ego`` or ``--ego-from/--ego-to``)."""
    if ego_from is None and ego_to is None:
        if ego_depart is not None:
            raise UserError("--ego-depart needs --ego-from and --ego-to (an ego flexsim adds)")
        if ego is None:
            return sc
        return replace(sc, ego=ego, sumo=replace(sc.sumo, ego=None) if sc.sumo else None)
    if ego_from is None or ego_to is None:
        raise UserError(
            "--ego-from and --ego-to go together: the edge the ego starts on and the edge it drives to"
        )
    if sc.sumo is None:
        raise UserError(
            f"scenario {sc.name!r} has its own ego; --ego-from/--ego-to are for networks built by others"
        )
    spec = EgoSpec(ego or "ego", ego_from, ego_to, ego_depart or 0.0)
    return replace(sc, ego=spec.id, sumo=replace(sc.sumo, ego=spec))
