"""Scenario manifests: ``scenarios/<name>/scenario.yaml`` plus the plain SUMO XML beside it.

Scenarios are data, found by reading manifests, never by importing code. A manifest names the
network sources, the routes, the ego, a seed and a duration, and its cases; a case is optional
instructions (an AutoIR file and a submission time) plus expectations checked on the run.
Misspelt keys are errors, not silently ignored settings.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from flexsim.core import autoir, catalog, resources
from flexsim.core.catalog import Value
from flexsim.core.errors import UserError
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


SCENARIO_KEYS = {"name", "description", "network", "routes", "ego", "seed", "duration_s", "cases", "sweep"}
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
    sources = tuple(folder / s for s in net.get("sources", []))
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
        routes=tuple(folder / r for r in data.get("routes", [])),
        ego=data.get("ego", "ego"),
        seed=_number(data, "seed", 42, int, path),
        duration_s=_number(data, "duration_s", 60.0, float, path),
        cases=cases,
        data={k: v for k, v in data.items() if k == "sweep"},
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
