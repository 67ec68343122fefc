"""Scenario manifests: ``scenarios/<name>/scenario.yaml`` plus the plain SUMO XML beside it.

Scenarios are data, found by reading manifests, never by importing code. A manifest names the
network sources, the routes, the ego, a seed and a duration, and its cases; a case is optional
instructions (an AutoIR file and a submission time) plus expectations checked on the run.
Misspelt keys are errors, not silently ignored settings.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from flexsim.core import autoir, catalog
from flexsim.core.catalog import Value
from flexsim.core.errors import UserError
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


SCENARIO_KEYS = {"name", "description", "network", "routes", "ego", "seed", "duration_s", "cases", "sweep",
                 "sumocfg", "additional"}
CASE_KEYS = {"description", "instructions", "expect", "duration_s", "network", "params", "validate"}
EXPECT_KEYS = {"metric", "equals", "min", "max", "approx", "tol", "why"}


def _check_keys(where: str, data: dict, allowed: set[str]) -> None:
    for key in data:
        if key not in allowed:
            raise UserError(f"{where}: unknown key {key!r}{catalog.suggest(key, allowed)}; allowed: {', '.join(sorted(allowed))}")


def load(folder: Path) -> Scenario:
    path = folder / "scenario.yaml"
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise UserError(f"{path}: cannot read the manifest: {exc}") from None
    if not isinstance(data, dict):
        raise UserError(f"{path}: a manifest is a mapping")
    _check_keys(str(path), data, SCENARIO_KEYS)
    name = data.get("name", folder.name)
    net = data.get("network") or {}
    if not isinstance(net, dict):
        raise UserError(f"{path}: network {net!r} must be a mapping (sources: [...] or net: FILE.net.xml)")
    _check_keys(f"{path}: network", net, NETWORK_KEYS)
    sources = tuple(folder / s for s in net.get("sources", []))
    sumo_inputs = _sumo_inputs(data, net, folder, path)
    ego_value = data.get("ego", "ego")
    variants = {k: tuple(str(x) for x in v) for k, v in (net.get("variants") or {}).items()}
    cases = {}
    for cname, cdata in (data.get("cases") or {}).items():
        where = f"{path}: case {cname}"
        cdata = cdata or {}
        _check_keys(where, cdata, CASE_KEYS)
        subs, spoken = [], []
        for i, ins in enumerate(cdata.get("instructions") or []):
            if not isinstance(ins, dict) or ("autoir" in ins) == ("say" in ins):
                raise UserError(f"{where}: instruction {i + 1} needs either an 'autoir' file or a 'say' sentence")
            _check_keys(f"{where}: instruction {i + 1}", ins, {"autoir", "say", "at"})
            at = ins.get("at", 0.0)
            if isinstance(at, bool) or not isinstance(at, int | float) or at < 0:
                raise UserError(f"{where}: instruction {i + 1}: 'at' {at!r} must be a simulation time, 0 or more seconds")
            if "say" in ins:
                spoken.append(Spoken(float(at), str(ins["say"])))
                continue
            program = autoir.load(folder / ins["autoir"])
            subs.append(Submission(float(at), program, f"{cname}: {ins['autoir']}"))
        expects = []
        for i, e in enumerate(cdata.get("expect") or []):
            _check_keys(f"{where}: expectation {i + 1}", e, EXPECT_KEYS | {"args"})
            e = dict(e)
            metric = e.pop("metric", None)
            if metric is None:
                raise UserError(f"{where}: expectation {i + 1} needs a 'metric'")
            args = e.pop("args", {}) or {}
            for key in ("min", "max", "approx", "tol"):
                if key in e and (isinstance(e[key], bool) or not isinstance(e[key], int | float)):
                    raise UserError(f"{where}: expectation {i + 1}: {key} {e[key]!r} must be a number")
            expectation = Expectation(metric, args, **e)
            metrics.validate(expectation, f"{where}: expectation {i + 1}")
            expects.append(expectation)
        params = {pname: autoir.parse_start_value(pname, value, f"{where}: params")
                  for pname, value in (cdata.get("params") or {}).items()}
        duration = cdata.get("duration_s")
        if duration is not None and (isinstance(duration, bool) or not isinstance(duration, int | float) or duration <= 0):
            raise UserError(f"{where}: duration_s {duration!r} must be a number of seconds, more than 0")
        validate = cdata.get("validate", True)
        if not isinstance(validate, bool):
            raise UserError(f"{where}: validate {validate!r} must be true or false")
        cases[cname] = Case(
            name=cname,
            description=cdata.get("description", ""),
            submissions=tuple(subs),
            spoken=tuple(spoken),
            expect=tuple(expects),
            duration_s=duration,
            variant=cdata.get("network"),
            params=params,
            validate=validate,
        )
    if not cases:
        raise UserError(f"{path}: a scenario needs at least one case")
    return Scenario(
        name=name,
        folder=folder,
        description=data.get("description", ""),
        sources=sources,
        net_options=tuple(str(o) for o in net.get("options", [])),
        variants=variants,
        routes=() if sumo_inputs is not None else tuple(folder / r for r in data.get("routes", [])),
        ego=_ego_id(ego_value, f"{path}: ego"),
        seed=_number(data, "seed", 42, int, path),
        duration_s=_number(data, "duration_s", 60.0, float, path),
        cases=cases,
        data={k: v for k, v in data.items() if k == "sweep"},
        sumo=sumo_inputs if sumo_inputs is None else replace(sumo_inputs, ego=_ego_spec(ego_value, f"{path}: ego")),
    )


def _number(data: dict, key: str, default, kind, path: Path):
    value = data.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int | float) or value < 0:
        raise UserError(f"{path}: {key} {value!r} must be a number, 0 or more")
    return kind(value)


def discover(root: Path | None = None) -> dict[str, Scenario]:
    """Every scenario under ``root`` (default ``scenarios/``), by name, in name order."""
    root = root or scenarios_dir()
    found = {}
    for manifest in sorted(root.glob("*/scenario.yaml")):
        s = load(manifest.parent)
        found[s.name] = s
    return found


def get(name: str, root: Path | None = None) -> Scenario:
    all_ = discover(root)
    if name not in all_:
        raise UserError(f"no scenario {name!r}{catalog.suggest(name, all_)}; scenarios: {', '.join(all_)}")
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

NETWORK_KEYS = {"sources", "options", "variants", "net", "patches"}
EGO_KEYS = {"id", "from", "to", "depart", "type", "lane"}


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
    text = str(value).replace("${SUMO_HOME}", str(sumo_home())).replace("$SUMO_HOME", str(sumo_home()))
    return (folder / text).resolve()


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
            found[key] = [(cfg.parent / v.strip()).resolve() for v in el.get("value", "").split(",") if v.strip()]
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
        return SumoInputs(sumocfg=cfg_path, routes=extra_routes,
                          additional=_paths(data.get("additional", []), folder, f"{path}: additional"),
                          patches=_paths(net.get("patches", []), folder, f"{path}: network: patches"))
    (net_path,) = _paths(net_file, folder, f"{path}: network: net")
    if not (net_path.name.endswith(".net.xml") or net_path.name.endswith(".net.xml.gz")):
        raise UserError(f"{path}: network: net {net_file!r} must be a SUMO network, FILE.net.xml or FILE.net.xml.gz")
    return SumoInputs(net=net_path, patches=_paths(net.get("patches", []), folder, f"{path}: network: patches"),
                      routes=_paths(data.get("routes", []), folder, f"{path}: routes"),
                      additional=_paths(data.get("additional", []), folder, f"{path}: additional"))


def _ego_id(value: Any, where: str) -> str:
    if isinstance(value, str) and value:
        return value
    if isinstance(value, dict):
        return str(value.get("id", "ego"))
    raise UserError(f"{where}: {value!r} must be a vehicle id or a mapping {{id, from, to, depart}}")


def _ego_spec(value: Any, where: str) -> EgoSpec | None:
    if not isinstance(value, dict):
        return None
    _check_keys(where, value, EGO_KEYS)
    for key in ("from", "to"):
        if not isinstance(value.get(key), str) or not value.get(key):
            raise UserError(f"{where}: {key} {value.get(key)!r} must be an edge id of the network")
    depart = value.get("depart", 0.0)
    if isinstance(depart, bool) or not isinstance(depart, int | float) or depart < 0:
        raise UserError(f"{where}: depart {depart!r} must be a simulation time, 0 or more seconds")
    lane = value.get("lane", "best")
    if isinstance(lane, bool) or not (isinstance(lane, int) and lane >= 0 or lane in ("best", "free", "first", "random")):
        raise UserError(f"{where}: lane {lane!r} must be a lane index (0 or more) or best, free, first, random")
    return EgoSpec(str(value.get("id", "ego")), value["from"], value["to"], float(depart),
                   str(value.get("type", "DEFAULT_VEHTYPE")), str(lane))


def from_sumocfg(cfg: Path, *, ego: str | None = None, ego_from: str | None = None,
                 ego_to: str | None = None, ego_depart: float | None = None,
                 duration_s: float | None = None) -> Scenario:
    """A scenario made on the spot from a user's .sumocfg (``flexsim run --sumocfg``): one case, no
    expectations; the ego is a vehicle of its demand or one routed from an edge to an edge."""
    cfg = Path(cfg).resolve()
    if not cfg.is_file():
        raise UserError(f"--sumocfg {cfg}: file not found")
    sumocfg_inputs(cfg)
    inputs = SumoInputs(sumocfg=cfg)
    sc = Scenario(name=cfg.stem, folder=cfg.parent, description=f"SUMO configuration {cfg}", sources=(),
                  net_options=(), variants={}, routes=(), ego=ego or "ego", seed=42,
                  duration_s=duration_s or DEFAULT_OWN_DURATION_S,
                  cases={"run": Case("run", "the configuration as it is, the ego driving through it")},
                  sumo=inputs)
    return with_ego(sc, ego=ego, ego_from=ego_from, ego_to=ego_to, ego_depart=ego_depart)


DEFAULT_OWN_DURATION_S = 3600.0  # a user's scenario runs until the ego arrives, at most this long


def with_ego(sc: Scenario, *, ego: str | None = None, ego_from: str | None = None, ego_to: str | None = None,
             ego_depart: float | None = None) -> Scenario:
    """The scenario with the ego the command line names (``--ego`` or ``--ego-from/--ego-to``)."""
    if ego_from is None and ego_to is None:
        if ego_depart is not None:
            raise UserError("--ego-depart needs --ego-from and --ego-to (an ego flexsim adds)")
        if ego is None:
            return sc
        return replace(sc, ego=ego, sumo=replace(sc.sumo, ego=None) if sc.sumo else None)
    if ego_from is None or ego_to is None:
        raise UserError("--ego-from and --ego-to go together: the edge the ego starts on and the edge it drives to")
    if sc.sumo is None:
        raise UserError(f"scenario {sc.name!r} has its own ego; --ego-from/--ego-to are for networks built by others")
    spec = EgoSpec(ego or "ego", ego_from, ego_to, ego_depart or 0.0)
    return replace(sc, ego=spec.id, sumo=replace(sc.sumo, ego=spec))
