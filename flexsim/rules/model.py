"""The rule base as data: rules indexed by the action they govern, matched against a snapshot.

A rule has a *search index* (module, node, param, and the value for booleans and enums or the
direction of the change for numbers) and *conditions* over one :class:`VehicleStatus` snapshot
(compiled into :class:`Probe` predicates by :mod:`flexsim.rules.conditions`), plus the longest
timer it allows. Rules are indexed as a tree ``module -> node -> param -> key -> rules`` so that
finding the rules for an action is four dictionary look-ups, not a scan. Several rules under one
key are alternatives: the action is allowed when any one of them holds (a union of boxes, which
is also what a rule-generation sweep produces).

Matching (:meth:`RuleBase.match`) is pure code over the snapshot: no simulator, no clock, no I/O.
The text of a failure (expected vs actual) is only formatted when somebody reads it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, NamedTuple

from flexsim.core import catalog
from flexsim.core.autoir import Action
from flexsim.core.catalog import Value
from flexsim.core.errors import ProblemsError
from flexsim.core.status import VehicleStatus
from flexsim.rules.watch import Watch

DIRECTIONS = ("increase", "decrease")


class RuleError(ProblemsError, ValueError):
    """A rule file (or directory) that cannot be used; ``problems`` lists every reason."""

    what = "rule base"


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
        return {
            "rule": self.rule,
            "condition": self.condition,
            "expected": self.expected,
            "actual": self.actual,
            "why": self.why,
        }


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
    at: str = field(default="", compare=False)  # file:line:column of the rule, for messages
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
        rng = (
            f" within {p.format(self.values[0])}..{p.format(self.values[1])}" if self.values else ""
        )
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
            return (
                Failure(
                    "-",
                    "rule",
                    f"a rule for {p.name} {self._key_text()}",
                    "none",
                    "an action no rule governs is never executed",
                ),
            )
        s = self.status
        return tuple(
            Failure(r.id, pr.name, pr.expected, pr.actual(s), pr.why)  # type: ignore[arg-type]
            for r, probes in self.tried
            for pr in probes
        )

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
            parts.append(
                f"rule {r.id}: "
                + "; ".join(
                    f"{pr.name}: expected {pr.expected}, actual {pr.actual(s)}" for pr in probes
                )
            )  # type: ignore[arg-type]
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

    def lookup(
        self, action: Action, current: Value
    ) -> tuple[tuple[str, Value], Value, tuple[Rule, ...]]:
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
            rules[0].index_text for rules in node.values()
        )

    def match(
        self, status: VehicleStatus, action: Action, current: Value | None = None
    ) -> MatchResult:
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
                    missing.append(
                        f"{p.path} {k[1] if k[0] == 'direction' else '= ' + p.format(k[1])}"
                    )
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
        from flexsim.rules import render

        return render.markdown_table(self)

    def tree_text(self) -> str:
        """The tree as indented text (``flexsim rules``)."""
        from flexsim.rules import render

        return render.tree_text(self)


def build(rules: Iterable[Rule], files: Iterable[str] = (), directory: str = "") -> RuleBase:
    tree: dict[str, dict[str, dict[str, dict[tuple[str, Value], tuple[Rule, ...]]]]] = {}
    order = {p.name: i for i, p in enumerate(catalog.PARAMS)}
    rules = sorted(rules, key=lambda r: order[r.param])  # the tree reads in catalog order
    for r in rules:
        keys = tree.setdefault(r.module, {}).setdefault(r.node, {}).setdefault(r.param, {})
        keys[r.key] = keys.get(r.key, ()) + (r,)
    frozen = MappingProxyType(
        {
            m: MappingProxyType(
                {
                    n: MappingProxyType({p: MappingProxyType(k) for p, k in ps.items()})
                    for n, ps in ns.items()
                }
            )
            for m, ns in tree.items()
        }
    )
    return RuleBase(tuple(rules), frozen, tuple(files), directory)
