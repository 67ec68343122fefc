"""The rule base: which vehicle states allow which parameter changes (the paper's rule base).

A rule has a *search index* (module, node, param, and the value for booleans and enums or the
direction of the change for numbers) and *conditions* over one :class:`VehicleStatus` snapshot,
plus the longest timer it allows. Rules live in ``rules/*.yaml`` (data, not code), one file per
parameter family; :func:`load` reads and validates every file against the catalog, collecting
every problem with the file, the rule, the field, the bad value and what is allowed.

Rules are indexed as a tree ``module -> node -> param -> key -> rules`` so that finding the rules
for an action is four dictionary look-ups, not a scan. Several rules under one key are
alternatives: the action is allowed when any one of them holds (a union of boxes, which is also
what a rule-generation sweep produces).

Matching (:meth:`RuleBase.match`) is pure code over the snapshot: no simulator, no clock, no I/O.
Conditions are compiled at load time into small predicates; the text of a failure (expected vs
actual) is only formatted when somebody reads it.

Condition semantics (all bounds inclusive):

- ``motion: {is: driving|stopped}``; ``stop_reason: {in: [...]}`` also requires stopped;
- ``speed_mps`` / ``stopped_for_s``: ``{min, max}``;
- ``traffic_light`` / ``obstacle`` / ``pedestrian`` / ``lead_vehicle``: ``present: true|false``
  requires or forbids the perception; every other field (distance bounds, light state, ``stuck``,
  ``in_path``) constrains it *when it is perceived* and passes when it is not, so
  ``pedestrian: {min_distance_m: 10}`` reads "no pedestrian nearer than 10 m";
- ``oncoming_gap_m: {present: true}`` an opposite-direction lane exists; ``min``: the nearest
  oncoming vehicle is at least that far (no oncoming vehicle counts as infinitely far);
- ``in_junction: {is: bool}``; ``lanes: {min_count, left_available, right_available}``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

import yaml

from flexsim.core import catalog
from flexsim.core.autoir import MAX_TIMER_S, Action
from flexsim.core.catalog import Value
from flexsim.core.errors import ProblemsError
from flexsim.core.status import LightState, Motion, StopReason, VehicleStatus
from flexsim.rules import watch as watch_mod
from flexsim.rules.watch import Watch

DEFAULT_DIR = Path(__file__).resolve().parents[2] / "rules"
STOPPED_SPEED_MPS = 0.1  # perception calls the ego stopped below this speed (../shared/notes/sumo.md)
DIRECTIONS = ("increase", "decrease")
RULE_FIELDS = ("id", "module", "node", "param", "value", "direction", "values", "loosens",
               "max_timer_s", "why", "when", "watch")
FILE_FIELDS = ("family", "description", "rules")


class RuleError(ProblemsError, ValueError):
    """A rule file (or directory) that cannot be used; ``problems`` lists every reason."""

    what = "rule base"


# --- compiled conditions -----------------------------------------------------------------------


@dataclass(frozen=True)
class Probe:
    """One atomic condition: ``test(status)`` is the fast path, the rest explains a failure."""

    name: str  # e.g. "speed_mps.max"
    test: Callable[[VehicleStatus], bool] = field(repr=False, compare=False)
    expected: str
    actual: Callable[[VehicleStatus], str] = field(repr=False, compare=False)
    why: str


@dataclass(frozen=True)
class Failure:
    """A failed condition, self-describing: which rule, what was expected, what was seen, why."""

    rule: str
    condition: str
    expected: str
    actual: str
    why: str

    def text(self) -> str:
        return f"{self.condition}: expected {self.expected}, actual {self.actual}"

    def to_dict(self) -> dict[str, str]:
        return {"rule": self.rule, "condition": self.condition, "expected": self.expected,
                "actual": self.actual, "why": self.why}


@dataclass(frozen=True)
class Rule:
    id: str
    module: str
    node: str
    param: str
    key: tuple[str, Value]  # ("value", v) for bool/enum, ("direction", "increase"|"decrease")
    loosens: bool  # does this change loosen a safety limit? (documentation, and ties: see match)
    max_timer_s: float
    why: str
    conditions: tuple[tuple[str, dict[str, Any]], ...]  # as written, for printing
    probes: tuple[Probe, ...] = field(repr=False)
    values: tuple[float, float] | None = None  # numbers only: the targets this rule governs
    file: str = ""
    watch: Watch | None = None  # loosening rules: what must keep holding while active (watch.py)

    def failing(self, status: VehicleStatus) -> tuple[Probe, ...]:
        """The probes that fail on ``status``; empty when the rule holds."""
        return tuple(p for p in self.probes if not p.test(status))

    def holds(self, status: VehicleStatus) -> bool:
        for p in self.probes:
            if not p.test(status):
                return False
        return True

    def governs(self, target: Value) -> bool:
        if self.values is None:
            return True
        return self.values[0] <= float(target) <= self.values[1]  # type: ignore[arg-type]

    @property
    def index_text(self) -> str:
        kind, v = self.key
        p = catalog.get(self.param)
        if kind == "value":
            return f"= {p.format(v)}"
        rng = f" within {p.format(self.values[0])}..{p.format(self.values[1])}" if self.values else ""
        return f"{v}{rng}"


class MatchResult(NamedTuple):
    """The outcome of matching one action against the status: allowed or not, and why not.

    An immutable tuple rather than a frozen dataclass: it is built on every match of every step,
    and a tuple is four times cheaper to build. Failure texts are formatted only when read.
    """

    ok: bool
    action: Action
    key: tuple[str, Value] | None  # the index key looked up
    target: Value | None  # the value the action would set now
    rule: Rule | None  # the rule that held (ok), else the first alternative tried (or None)
    tried: tuple[tuple[Rule, tuple[Probe, ...]], ...] = ()  # every alternative and its failures
    status: VehicleStatus | None = None

    def __bool__(self) -> bool:  # a non-empty tuple is always true; a result is true when it holds
        return self.ok

    @property
    def found(self) -> bool:
        """A rule governs this action (whether or not its conditions hold)."""
        return bool(self.tried) or self.rule is not None

    @property
    def failures(self) -> tuple[Failure, ...]:
        if self.ok:
            return ()
        if not self.found:
            p = self.action.param
            return (Failure("-", "rule", f"a rule for {p.name} {self._key_text()}", "none",
                            "an action no rule governs is never executed"),)
        s = self.status
        return tuple(Failure(r.id, pr.name, pr.expected, pr.actual(s), pr.why)  # type: ignore[arg-type]
                     for r, probes in self.tried for pr in probes)

    @property
    def signature(self) -> tuple[tuple[str, str], ...]:
        """Which conditions fail (not their values): the validator logs a block when this changes."""
        if self.ok:
            return ()
        if not self.found:
            return (("-", "rule"),)
        return tuple((r.id, pr.name) for r, probes in self.tried for pr in probes)

    @property
    def reason(self) -> str:
        if self.ok:
            return f"rule {self.rule.id} holds" if self.rule else "ok"  # type: ignore[union-attr]
        if not self.found:
            return self.failures[0].text()
        parts = []
        for r, probes in self.tried:
            s = self.status
            parts.append(f"rule {r.id}: " + "; ".join(
                f"{pr.name}: expected {pr.expected}, actual {pr.actual(s)}" for pr in probes))  # type: ignore[arg-type]
        return " | or ".join(parts)

    def _key_text(self) -> str:
        if self.key is None:
            return ""
        kind, v = self.key
        return f"= {self.action.param.format(v)}" if kind == "value" else str(v)


# --- the rule base ---------------------------------------------------------------------------


@dataclass(frozen=True)
class RuleBase:
    rules: tuple[Rule, ...]
    tree: Mapping[str, Mapping[str, Mapping[str, Mapping[tuple[str, Value], tuple[Rule, ...]]]]]
    files: tuple[str, ...] = ()
    directory: str = ""

    def key_for(self, action: Action, current: Value) -> tuple[tuple[str, Value], Value]:
        """The index key of ``action`` given the parameter's current effective value, and its target.

        Numbers are indexed by the direction of the change relative to the current value. An
        unchanged value (a renewal) is judged as the deviation it keeps from the catalog default;
        an unchanged default (a no-op) is judged by the direction that does not loosen anything.
        """
        p = action.param
        target = action.target(current)
        if p.kind != "float":
            return ("value", target), target
        t, c, d = float(target), float(current), float(p.default)  # type: ignore[arg-type]
        if t != c:
            return ("direction", "increase" if t > c else "decrease"), target
        if t != d:
            return ("direction", "increase" if t > d else "decrease"), target
        node = self._param_node(action)
        for direction in DIRECTIONS:
            rules = node.get(("direction", direction), ())
            if rules and not any(r.loosens for r in rules):
                return ("direction", direction), target
        return ("direction", "decrease"), target

    def _param_node(self, action: Action) -> Mapping[tuple[str, Value], tuple[Rule, ...]]:
        try:
            return self.tree[action.moduleSelect][action.nodeSelect][action.paramSelect]
        except KeyError:
            return {}

    def lookup(self, action: Action, current: Value) -> tuple[tuple[str, Value], Value, tuple[Rule, ...]]:
        """(key, target, rules) governing ``action`` now: a walk down the tree, then the target filter."""
        key, target = self.key_for(action, current)
        rules = self._param_node(action).get(key, ())
        if len(rules) > 1 or (rules and rules[0].values is not None):
            rules = tuple(r for r in rules if r.governs(target))
        return key, target, rules

    def may_govern(self, action: Action) -> bool:
        """Could any rule ever govern this action? False means it is refused outright.

        For booleans and enums the value decides; for numbers the direction depends on the value in
        effect when it is matched, so any rule of the parameter whose targets include it counts.
        """
        node = self._param_node(action)
        if action.param.kind != "float":
            return bool(node.get(("value", action.configAction)))
        if action.configMode == "add":
            return bool(node)
        return any(r.governs(action.configAction) for rules in node.values() for r in rules)

    def describe_index(self, action: Action) -> str:
        """What rules exist for the action's parameter (for a refusal message)."""
        node = self._param_node(action)
        if not node:
            return f"no rule for {action.param.path} at all"
        return f"rules exist for {action.paramSelect}: " + ", ".join(
            rules[0].index_text for rules in node.values())

    def match(self, status: VehicleStatus, action: Action, current: Value | None = None) -> MatchResult:
        """Does ``status`` allow ``action`` now? ``current`` is the parameter's effective value
        (default: the catalog default)."""
        if current is None:
            current = action.param.default
        key, target, rules = self.lookup(action, current)
        if not rules:
            return MatchResult(False, action, key, target, None, (), status)
        tried = []
        for r in rules:
            for p in r.probes:
                if not p.test(status):
                    break
            else:
                return MatchResult(True, action, key, target, r, (), status)
            tried.append((r, r.failing(status)))
        return MatchResult(False, action, key, target, rules[0], tuple(tried), status)

    def uncovered(self) -> list[str]:
        """Catalog parameters (and their values or directions) that no rule governs."""
        missing = []
        for p in catalog.PARAMS:
            node = self.tree.get(p.module, {}).get(p.node, {}).get(p.name, {})
            if p.kind == "float":
                keys = [("direction", d) for d in DIRECTIONS]
            elif p.kind == "bool":
                keys = [("value", True), ("value", False)]
            else:
                keys = [("value", c) for c in p.choices]
            for k in keys:
                rules = node.get(k, ())
                if not rules:
                    missing.append(f"{p.path} {k[1] if k[0] == 'direction' else '= ' + p.format(k[1])}")
                elif p.kind == "float" and any(r.values for r in rules):
                    lo, hi = (p.low, p.high)
                    spans = sorted(r.values or (lo, hi) for r in rules)
                    reach = lo
                    for a, b in spans:
                        if a > reach + 1e-9:
                            break
                        reach = max(reach, b)
                    if reach < hi - 1e-9:  # type: ignore[operator]
                        missing.append(f"{p.path} {k[1]} to values above {p.format(reach)}")
        return missing

    def markdown_table(self) -> str:
        """The rules as a Markdown table (README, ``flexsim rules --markdown``)."""
        rows = ["| action | rule | loosens | conditions (all must hold) | max timer | why |",
                "|---|---|---|---|---|---|"]
        for r in self.rules:
            groups: dict[str, list[str]] = {}
            for pr in r.probes:
                groups.setdefault(pr.name.split(".", 1)[0], []).append(pr.expected)
            conds = "; ".join(f"{c}: {', '.join(e)}" for c, e in groups.items()) or "none"
            why = " ".join(r.why.split()).replace("|", "/")
            rows.append(f"| `{r.param}` {r.index_text} | `{r.id}` | {'yes' if r.loosens else 'no'} | "
                        f"{conds} | {r.max_timer_s:g} s | {why} |")
        return "\n".join(rows)

    def tree_text(self) -> str:
        """The tree as indented text (``flexsim rules``)."""
        out = []
        for module, nodes in self.tree.items():
            out.append(module)
            for node, params in nodes.items():
                out.append(f"  {node}")
                for param, keys in params.items():
                    out.append(f"    {param}")
                    for rules in keys.values():
                        for r in rules:
                            flag = "loosens" if r.loosens else "tightens"
                            out.append(f"      {r.index_text}  [{r.id}]  {flag}, timer <= {r.max_timer_s:g} s"
                                       f"  ({_short(r.file)})")
                            out.append(f"          why: {r.why}")
                            if not r.probes:
                                out.append("          (no conditions)")
                            groups: dict[str, list[Probe]] = {}
                            for pr in r.probes:
                                groups.setdefault(pr.name.split(".", 1)[0], []).append(pr)
                            for cname, prs in groups.items():
                                out.append(f"          {cname}: " + "; ".join(pr.expected for pr in prs))
                                out.append(f"              ({prs[0].why})")
                            if r.watch is not None:
                                out.append(f"          {r.watch.describe()}")
        return "\n".join(out)


def _short(path: str) -> str:
    """A rule file's path relative to the working directory when it is inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd()))
    except ValueError:
        return path


# --- loading ---------------------------------------------------------------------------------


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate mapping keys (PyYAML silently keeps the last one)."""


def _construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r} (first at line {seen[key] + 1})", key_node.start_mark)
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def load(directory: str | Path | None = None) -> RuleBase:
    """Read and validate every ``*.yaml`` rule file of ``directory`` (default: the repo's rules/)."""
    d = Path(directory) if directory is not None else DEFAULT_DIR
    if not d.is_dir():
        raise RuleError([f"{d}: not a directory of rule files"])
    files = sorted(d.glob("*.yaml")) + sorted(d.glob("*.yml"))
    if not files:
        raise RuleError([f"{d}: no rule files (*.yaml) found"])
    problems: list[str] = []
    rules: list[Rule] = []
    for f in files:
        try:
            text = f.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            problems.append(f"{f}: cannot read: {exc}")
            continue
        rs, errs = parse_file(text, str(f))
        rules += rs
        problems += errs
    problems += _cross_checks(rules)
    if problems:
        raise RuleError(problems)
    return build(rules, [str(f) for f in files], str(d))


def build(rules: Iterable[Rule], files: Iterable[str] = (), directory: str = "") -> RuleBase:
    tree: dict[str, dict[str, dict[str, dict[tuple[str, Value], tuple[Rule, ...]]]]] = {}
    order = {p.name: i for i, p in enumerate(catalog.PARAMS)}
    rules = sorted(rules, key=lambda r: order[r.param])  # the tree reads in catalog order
    for r in rules:
        keys = tree.setdefault(r.module, {}).setdefault(r.node, {}).setdefault(r.param, {})
        keys[r.key] = keys.get(r.key, ()) + (r,)
    frozen = MappingProxyType({
        m: MappingProxyType({n: MappingProxyType({p: MappingProxyType(k) for p, k in ps.items()})
                             for n, ps in ns.items()})
        for m, ns in tree.items()
    })
    return RuleBase(tuple(rules), frozen, tuple(files), directory)


def _cross_checks(rules: list[Rule]) -> list[str]:
    problems = []
    seen: dict[str, Rule] = {}
    for r in rules:
        if r.id in seen:
            problems.append(f"{r.file}: rule {r.id!r}: id already used in {seen[r.id].file}; ids must be unique")
        else:
            seen[r.id] = r
    return problems


def parse_file(text: str, source: str) -> tuple[list[Rule], list[str]]:
    """Parse one rule file's text: (rules, problems). Nothing is kept from a file with problems."""
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        return [], [f"{source}: not valid YAML{where}: {getattr(exc, 'problem', exc)}"]
    if not isinstance(data, Mapping):
        return [], [f"{source}: a rule file is a mapping with 'family' and 'rules', got {type(data).__name__}"]
    problems = [f"{source}: unknown field {k!r}{catalog.suggest(k, FILE_FIELDS)}; fields are "
                f"{', '.join(FILE_FIELDS)}" for k in data if k not in FILE_FIELDS]
    items = data.get("rules")
    if not isinstance(items, list) or not items:
        problems.append(f"{source}: 'rules' must be a non-empty list of rules, got {items!r}")
        return [], problems
    rules = []
    for i, item in enumerate(items):
        rule, errs = _rule(item, source, i)
        problems += errs
        if rule is not None:
            rules.append(rule)
    return ([] if problems else rules), problems


def _rule(item: Any, source: str, i: int) -> tuple[Rule | None, list[str]]:
    if not isinstance(item, Mapping):
        return None, [f"{source}: rule {i + 1}: must be a mapping, got {type(item).__name__} {item!r}"]
    rid = item.get("id")
    label = f"{source}: rule {rid!r}" if isinstance(rid, str) and rid else f"{source}: rule {i + 1}"
    errs = [f"{label}: unknown field {k!r}{catalog.suggest(k, RULE_FIELDS)}; fields are {', '.join(RULE_FIELDS)}"
            for k in item if k not in RULE_FIELDS]
    for k in ("id", "module", "node", "param", "loosens", "max_timer_s", "why"):
        if k not in item:
            errs.append(f"{label}: missing field {k!r}")
    if errs:
        return None, errs
    if not isinstance(rid, str) or not rid.strip():
        errs.append(f"{label}: field 'id': {rid!r} must be a non-empty string")

    module, node, name = item["module"], item["node"], item["param"]
    param = catalog.BY_NAME.get(name) if isinstance(name, str) else None
    if module not in catalog.MODULES:
        errs.append(f"{label}: field 'module': {module!r} is not a module{catalog.suggest(module, catalog.MODULES)}; "
                    f"modules are {', '.join(catalog.MODULES)}")
    elif node not in catalog.MODULES[module]:
        errs.append(f"{label}: field 'node': {node!r} is not a node of {module}"
                    f"{catalog.suggest(node, catalog.MODULES[module])}; its nodes are {', '.join(catalog.MODULES[module])}")
    if param is None:
        errs.append(f"{label}: field 'param': {name!r} is not a catalog parameter{catalog.suggest(name, catalog.BY_NAME)}")
    elif not errs and (param.module, param.node) != (module, node):
        errs.append(f"{label}: field 'param': {name!r} belongs to {param.module}/{param.node}, not {module}/{node}")
    if errs:
        return None, errs
    assert param is not None

    key: tuple[str, Value] | None = None
    values: tuple[float, float] | None = None
    if param.kind == "float":
        if "value" in item:
            errs.append(f"{label}: field 'value': {name} is a number; index it by 'direction' "
                        f"({' or '.join(DIRECTIONS)}), optionally with 'values: {{min, max}}'")
        direction = item.get("direction")
        if direction not in DIRECTIONS:
            errs.append(f"{label}: field 'direction': {direction!r} is not allowed; use {' or '.join(DIRECTIONS)}")
        else:
            key = ("direction", direction)
        if "values" in item:
            values, verrs = _target_range(item["values"], param, f"{label}: field 'values'")
            errs += verrs
    else:
        if "direction" in item or "values" in item:
            errs.append(f"{label}: {name} is {param.kind}; index it by 'value' ({param.allowed()}), "
                        f"not by 'direction'/'values'")
        if "value" not in item:
            errs.append(f"{label}: missing field 'value' ({param.allowed()})")
        else:
            v, ok = _index_value(param, item["value"])
            if not ok:
                errs.append(f"{label}: field 'value': {item['value']!r} is not allowed for {name}; "
                            f"must be {param.allowed()}")
            else:
                key = ("value", v)

    loosens = item["loosens"]
    if not isinstance(loosens, bool):
        errs.append(f"{label}: field 'loosens': {loosens!r} must be TRUE or FALSE")
    timer = item["max_timer_s"]
    if isinstance(timer, bool) or not isinstance(timer, int | float) or not math.isfinite(timer) \
            or not 0 < timer <= MAX_TIMER_S:
        errs.append(f"{label}: field 'max_timer_s': {timer!r} must be a number of seconds, more than 0 "
                    f"and at most {MAX_TIMER_S:g}")
    why = item["why"]
    if not isinstance(why, str) or not why.strip():
        errs.append(f"{label}: field 'why': {why!r} must say why the rule exists")

    when = item.get("when", {})
    if when is None:
        when = {}
    probes: list[Probe] = []
    conditions: list[tuple[str, dict[str, Any]]] = []
    if not isinstance(when, Mapping):
        errs.append(f"{label}: field 'when': must be a mapping of condition -> spec, got {type(when).__name__}")
    else:
        for cname, spec in when.items():
            ps, cerrs = _condition(cname, spec, f"{label}: condition {cname!r}")
            errs += cerrs
            probes += ps
            if isinstance(spec, Mapping):
                conditions.append((cname, dict(spec)))
        errs += _contradictions(when, label)
    watch, werrs = watch_mod.parse(item.get("watch"), present="watch" in item, loosens=loosens,
                                   when=[c for c, _ in conditions], probes=probes, label=label)
    errs += werrs
    if errs:
        return None, errs
    return Rule(rid, module, node, name, key, loosens, float(timer), why.strip(),  # type: ignore[arg-type]
                tuple(conditions), tuple(probes), values, source, watch), []


def _index_value(param: catalog.Param, raw: Any) -> tuple[Value, bool]:
    if param.kind == "bool":
        if isinstance(raw, bool):
            return raw, True
        if isinstance(raw, str) and raw.strip().lower() in ("true", "false"):
            return raw.strip().lower() == "true", True
        return raw, False
    if isinstance(raw, str) and raw.strip().upper() in param.choices:
        return raw.strip().upper(), True
    return raw, False


def _target_range(spec: Any, param: catalog.Param, label: str) -> tuple[tuple[float, float] | None, list[str]]:
    if not isinstance(spec, Mapping) or not spec or any(k not in ("min", "max") for k in spec):
        return None, [f"{label}: must be a mapping with 'min' and/or 'max', got {spec!r}"]
    errs = []
    lo, hi = spec.get("min", param.low), spec.get("max", param.high)
    for k, v in (("min", lo), ("max", hi)):
        if isinstance(v, bool) or not isinstance(v, int | float) or not param.in_range(float(v)):
            errs.append(f"{label}.{k}: {v!r} is out of range for {param.name}: must be {param.allowed()}")
    if not errs and lo > hi:
        errs.append(f"{label}: min {lo!r} is above max {hi!r}: the rule could never govern a value")
    return (None if errs else (float(lo), float(hi))), errs


# --- condition compilers -----------------------------------------------------------------------

_PERCEPTIONS = {
    # name: (status attribute, distance attribute, noun, extra fields)
    "traffic_light": ("traffic_light", "distance_m", "a traffic light", ("state", "stuck")),
    "obstacle": ("obstacle", "distance_m", "an obstacle", ()),
    "pedestrian": ("pedestrian", "distance_m", "a pedestrian", ("in_path",)),
    "lead_vehicle": ("lead_vehicle", "gap_m", "a lead vehicle", ()),
}
CONDITION_FIELDS: Mapping[str, tuple[str, ...]] = MappingProxyType({
    "motion": ("is",),
    "stop_reason": ("in",),
    "speed_mps": ("min", "max"),
    "stopped_for_s": ("min", "max"),
    "traffic_light": ("present", "state", "stuck", "min_distance_m", "max_distance_m"),
    "obstacle": ("present", "min_distance_m", "max_distance_m"),
    "pedestrian": ("present", "in_path", "min_distance_m", "max_distance_m"),
    "lead_vehicle": ("present", "min_gap_m", "max_gap_m"),
    "oncoming_gap_m": ("present", "min"),
    "in_junction": ("is",),
    "lanes": ("min_count", "left_available", "right_available"),
})
_UNITS = {"speed_mps": "m/s", "stopped_for_s": "s"}


def _num(v: float, unit: str) -> str:
    return f"{v:g} {unit}"


def _is_number(v: Any) -> bool:
    return not isinstance(v, bool) and isinstance(v, int | float) and math.isfinite(v)


def _condition(cname: Any, spec: Any, label: str) -> tuple[list[Probe], list[str]]:
    if cname not in CONDITION_FIELDS:
        return [], [(f"{label}: unknown condition{catalog.suggest(cname, CONDITION_FIELDS)}; conditions are "
                    f"{', '.join(CONDITION_FIELDS)}")]
    allowed = CONDITION_FIELDS[cname]
    if not isinstance(spec, Mapping):
        return [], [f"{label}: must be a mapping of {', '.join(allowed)} plus 'why', got {spec!r}"]
    errs = [f"{label}: unknown field {k!r}{catalog.suggest(k, allowed)}; allowed: {', '.join(allowed)}, why"
            for k in spec if k not in allowed and k != "why"]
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
        raise _SpecError(f"{label}: field 'is': {want!r} is not allowed; use {' or '.join(allowed)}")
    m = Motion(want)
    return [Probe("motion", lambda s: s.motion is m, want, lambda s: s.motion.value, why)]


def _stop_reason(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    allowed = [r.value for r in StopReason]
    raw = f.get("in")
    raw = [raw] if isinstance(raw, str) else raw
    if not isinstance(raw, list) or not raw or any(r not in allowed for r in raw):
        raise _SpecError(f"{label}: field 'in': {f.get('in')!r} must be a list of {', '.join(allowed)}")
    reasons = frozenset(StopReason(r) for r in raw)
    stopped = Motion.STOPPED

    def actual(s: VehicleStatus) -> str:
        if s.motion is not stopped:
            return s.motion.value
        return f"stopped for {s.stop_reason.value if s.stop_reason else 'no reason'}"

    return [Probe("stop_reason", lambda s: s.motion is stopped and s.stop_reason in reasons,
                  "stopped for " + " or ".join(sorted(r.value for r in reasons)), actual, why)]


def _range(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    unit = _UNITS[cname]
    probes = []
    lo = _want_bound(label, "min", f["min"]) if "min" in f else None
    hi = _want_bound(label, "max", f["max"]) if "max" in f else None

    def actual(s: VehicleStatus) -> str:
        return f"{getattr(s, cname):.2f} {unit}"

    if lo is not None:
        probes.append(Probe(f"{cname}.min", lambda s: getattr(s, cname) >= lo, f"at least {_num(lo, unit)}",
                            actual, why))
    if hi is not None:
        probes.append(Probe(f"{cname}.max", lambda s: getattr(s, cname) <= hi, f"at most {_num(hi, unit)}",
                            actual, why))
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
            probes.append(Probe(f"{cname}.present", lambda s: getattr(s, attr) is not None,
                                f"{noun} perceived", dist_text, why))
        else:
            probes.append(Probe(f"{cname}.present", lambda s: getattr(s, attr) is None,
                                f"no {noun.split(' ', 1)[1]} perceived", dist_text, why))
    if "state" in f:
        allowed = [x.value for x in LightState]
        raw = f["state"]
        raw = [raw] if isinstance(raw, str) else raw
        if not isinstance(raw, list) or not raw or any(x not in allowed for x in raw):
            hint = " (quote \"off\": YAML reads a bare off as FALSE)" if isinstance(raw, list) and False in raw else ""
            raise _SpecError(f"{label}: field 'state': {f['state']!r} must be a list of {', '.join(allowed)}{hint}")
        states = frozenset(LightState(x) for x in raw)
        probes.append(Probe(f"{cname}.state", lambda s: s.traffic_light is None or s.traffic_light.state in states,
                            opt + "a light that is " + " or ".join(sorted(x.value for x in states)),
                            none_or(lambda o: o.state.value), why))
    for flag in ("stuck", "in_path"):
        if flag in f:
            want = _want_bool(label, flag, f[flag])
            probes.append(Probe(f"{cname}.{flag}",
                                (lambda s, w=want, fl=flag: getattr(s, attr) is None or getattr(getattr(s, attr), fl) is w),
                                f"{opt}{flag} = {'TRUE' if want else 'FALSE'}",
                                none_or(lambda o, fl=flag: f"{fl} = {'TRUE' if getattr(o, fl) else 'FALSE'}"), why))
    lo_k, hi_k = f"min_{dist_key}", f"max_{dist_key}"
    if lo_k in f:
        lo = _want_bound(label, lo_k, f[lo_k])
        probes.append(Probe(f"{cname}.{lo_k}",
                            lambda s: getattr(s, attr) is None or getattr(getattr(s, attr), dist_attr) >= lo,
                            f"{opt}at least {lo:g} m away", dist_text, why))
    if hi_k in f:
        hi = _want_bound(label, hi_k, f[hi_k])
        probes.append(Probe(f"{cname}.{hi_k}",
                            lambda s: getattr(s, attr) is None or getattr(getattr(s, attr), dist_attr) <= hi,
                            f"{opt}at most {hi:g} m away", dist_text, why))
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
        probes.append(Probe("oncoming_gap_m.present", lambda s: (s.oncoming_gap_m is not None) is want,
                            "an opposite-direction lane" if want else "no opposite-direction lane", actual, why))
    if "min" in f:
        lo = _want_bound(label, "min", f["min"])
        probes.append(Probe("oncoming_gap_m.min", lambda s: s.oncoming_gap_m is not None and s.oncoming_gap_m >= lo,
                            f"an opposite lane with no oncoming vehicle within {lo:g} m", actual, why))
    return probes


def _flag(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    want = _want_bool(label, "is", f.get("is"))
    return [Probe(cname, lambda s: getattr(s, cname) is want, "TRUE" if want else "FALSE",
                  lambda s: "TRUE" if getattr(s, cname) else "FALSE", why)]


def _lanes(cname: str, f: dict, why: str, label: str) -> list[Probe]:
    probes = []

    def actual(s: VehicleStatus) -> str:
        return f"lane {s.lane_index} of {s.lane_count} (0 = rightmost)"

    if "min_count" in f:
        n = f["min_count"]
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise _SpecError(f"{label}: field 'min_count': {n!r} must be a whole number >= 1")
        probes.append(Probe("lanes.min_count", lambda s: s.lane_count >= n, f"at least {n} lanes", actual, why))
    if "left_available" in f:
        want = _want_bool(label, "left_available", f["left_available"])
        probes.append(Probe("lanes.left_available", lambda s: (s.lane_index < s.lane_count - 1) is want,
                            "a lane to the left" if want else "no lane to the left", actual, why))
    if "right_available" in f:
        want = _want_bool(label, "right_available", f["right_available"])
        probes.append(Probe("lanes.right_available", lambda s: (s.lane_index > 0) is want,
                            "a lane to the right" if want else "no lane to the right", actual, why))
    return probes


_COMPILERS: Mapping[str, Callable[[str, dict, str, str], list[Probe]]] = MappingProxyType({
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
})


def _contradictions(when: Mapping[str, Any], label: str) -> list[str]:
    """Conditions that no status can satisfy together (each alone is well-formed)."""
    errs = []

    def spec(name: str) -> Mapping[str, Any]:
        s = when.get(name)
        return s if isinstance(s, Mapping) else {}

    motion = spec("motion").get("is")
    for name, (lo_k, hi_k) in {
        "speed_mps": ("min", "max"), "stopped_for_s": ("min", "max"),
        "traffic_light": ("min_distance_m", "max_distance_m"), "obstacle": ("min_distance_m", "max_distance_m"),
        "pedestrian": ("min_distance_m", "max_distance_m"), "lead_vehicle": ("min_gap_m", "max_gap_m"),
    }.items():
        s = spec(name)
        lo, hi = s.get(lo_k), s.get(hi_k)
        if _is_number(lo) and _is_number(hi) and lo > hi:
            errs.append(f"{label}: contradictory condition {name!r}: {lo_k} {lo!r} is above {hi_k} {hi!r}")
    for name in _PERCEPTIONS:
        s = spec(name)
        if s.get("present") is False:
            extra = [k for k in s if k not in ("present", "why")]
            if extra:
                errs.append(f"{label}: contradictory condition {name!r}: present FALSE together with "
                            f"{', '.join(extra)} (which constrain a perceived one)")
    if "stop_reason" in when and motion == Motion.DRIVING.value:
        errs.append(f"{label}: contradictory conditions: motion 'driving' and stop_reason (only a stopped "
                    f"vehicle has a stop reason)")
    if motion == Motion.DRIVING.value and _is_number(spec("stopped_for_s").get("min")) \
            and spec("stopped_for_s")["min"] > 0:
        errs.append(f"{label}: contradictory conditions: motion 'driving' and stopped_for_s.min "
                    f"{spec('stopped_for_s')['min']!r} (a driving vehicle has stood still for 0 s)")
    lo = spec("speed_mps").get("min")
    stopped_too = motion == Motion.STOPPED.value or "stop_reason" in when
    if stopped_too and _is_number(lo) and lo >= STOPPED_SPEED_MPS:
        errs.append(f"{label}: contradictory conditions: stopped and speed_mps.min {lo!r} (a stopped vehicle "
                    f"is below {STOPPED_SPEED_MPS:g} m/s)")
    hi = spec("speed_mps").get("max")
    if motion == Motion.DRIVING.value and _is_number(hi) and hi < 0:
        errs.append(f"{label}: contradictory conditions: driving and speed_mps.max {hi!r}")
    lanes = spec("lanes")
    n = lanes.get("min_count")
    if lanes.get("left_available") is False and lanes.get("right_available") is False \
            and isinstance(n, int) and n >= 2:
        errs.append(f"{label}: contradictory condition 'lanes': at least {n} lanes but no lane to either "
                    f"side")
    onc = spec("oncoming_gap_m")
    if onc.get("present") is False and "min" in onc:
        errs.append(f"{label}: contradictory condition 'oncoming_gap_m': present FALSE (no opposite lane) "
                    f"together with a minimum gap on it")
    return errs
