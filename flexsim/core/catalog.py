"""The Autoware-named parameters the ego planner obeys: one source of truth.

The planner, the AutoIR parser, the rule base, the translator and the docs all read this table;
nothing else defines a parameter name, a default or a range. Names are the project's binding AutoIR
names (``flexsim catalog`` prints them) and those of real Autoware where it has them.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

Kind = Literal["bool", "enum", "float"]
Value = bool | str | float


@dataclass(frozen=True)
class Param:
    """One parameter of one node of one module, with its type and limits."""

    module: str
    node: str
    name: str
    kind: Kind
    default: Value
    unit: str = "-"
    low: float | None = None  # inclusive range for floats
    high: float | None = None
    choices: tuple[str, ...] = ()  # enum values, upper case
    effect: str = ""  # what the ego planner does with it (shown in docs and errors)
    one_shot: bool = False  # a request carried out once, then back to its default: no start value

    @property
    def path(self) -> str:
        """``module/node/name``: the full address, as in error messages and recordings."""
        return f"{self.module}/{self.node}/{self.name}"

    def allowed(self) -> str:
        """Human-readable description of the values this parameter takes."""
        if self.kind == "bool":
            return "TRUE or FALSE"
        if self.kind == "enum":
            return "one of " + ", ".join(self.choices)
        return f"a number from {self.low:g} to {self.high:g} {self.unit}"

    def in_range(self, value: float) -> bool:
        return self.low <= value <= self.high  # type: ignore[operator]

    def format(self, value: Value) -> str:
        """A value as a person reads it: TRUE/FALSE, LEFT, 3.0 m."""
        if self.kind == "bool":
            return "TRUE" if value else "FALSE"
        if self.kind == "enum":
            return str(value)
        unit = "" if self.unit == "-" else f" {self.unit}"
        return f"{float(value):g}{unit}"


PARAMS: tuple[Param, ...] = (
    Param(
        "perception",
        "traffic_light_classifier_node",
        "use_flag",
        "bool",
        True,
        effect="FALSE: traffic lights are ignored (drives through a stuck red) while still "
        "yielding to vehicles and pedestrians",
    ),
    Param(
        "planning",
        "mission_planner",
        "lane_prefer",
        "enum",
        "NONE",
        choices=("NONE", "LEFT", "RIGHT", "KEEP"),
        effect="LEFT/RIGHT: move to and cruise in the leftmost/rightmost lane (relative to the "
        "travel direction); KEEP: no discretionary lane changes; NONE: free choice",
    ),
    Param(
        "planning",
        "behavior_path_planner",
        "use_opposite_lane",
        "bool",
        False,
        effect="TRUE: a static obstacle blocking the ego lane may be bypassed through the "
        "opposite lane in a safe oncoming gap; FALSE: stop behind it and wait",
    ),
    Param(
        "planning",
        "behavior_path_planner",
        "lane_change.request",
        "enum",
        "NONE",
        choices=("NONE", "LEFT", "RIGHT"),
        effect="one lane change to that side when safe, then back to NONE",
        one_shot=True,
    ),
    Param(
        "planning",
        "behavior_velocity_planner_node",
        "stop_margin",
        "float",
        1.0,
        "m",
        0.5,
        10.0,
        effect="gap kept when stopping for a pedestrian or a static obstacle in the path",
    ),
    Param(
        "planning",
        "behavior_velocity_planner_node",
        "stop_duration",
        "float",
        2.0,
        "s",
        0.0,
        60.0,
        effect="how long the ego stays stopped behind a static obstacle before a bypass",
    ),
    Param(
        "planning",
        "velocity_smoother",
        "max_vel",
        "float",
        13.89,
        "m/s",
        0.0,
        33.4,
        effect="cap on the ego's speed (the lane's limit still applies)",
    ),
    Param(
        "planning",
        "velocity_smoother",
        "normal.max_acc",
        "float",
        1.0,
        "m/s^2",
        0.3,
        3.0,
        effect="comfortable acceleration",
    ),
    Param(
        "planning",
        "velocity_smoother",
        "normal.min_acc",
        "float",
        -1.0,
        "m/s^2",
        -3.0,
        -0.3,
        effect="comfortable deceleration (negative; gentler braking is nearer 0)",
    ),
    Param(
        "planning",
        "obstacle_cruise_planner",
        "common.safe_distance_margin",
        "float",
        4.0,
        "m",
        2.0,
        100.0,
        effect="minimum gap kept to a lead vehicle",
    ),
    Param(
        "planning",
        "obstacle_cruise_planner",
        "common.idling_time",
        "float",
        2.0,
        "s",
        0.5,
        5.0,
        effect="time headway to a lead vehicle: gap = safe_distance_margin + speed * idling_time",
    ),
)

BY_NAME: Mapping[str, Param] = MappingProxyType({p.name: p for p in PARAMS})
if len(BY_NAME) != len(PARAMS):  # the planner and the rules address parameters by name alone
    raise RuntimeError("catalog: parameter names must be unique")

MODULES: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {
        m: tuple(dict.fromkeys(p.node for p in PARAMS if p.module == m))
        for m in dict.fromkeys(p.module for p in PARAMS)
    }
)


def get(name: str) -> Param:
    """The parameter called ``name``; KeyError with the nearest names otherwise."""
    try:
        return BY_NAME[name]
    except KeyError:
        raise KeyError(f"unknown parameter {name!r}{suggest(name, BY_NAME)}") from None


def params_of(module: str, node: str) -> tuple[Param, ...]:
    return tuple(p for p in PARAMS if p.module == module and p.node == node)


def suggest(word: str, candidates: object) -> str:
    """`` (did you mean 'x'?)`` for the nearest candidates, or an empty string."""
    close = difflib.get_close_matches(str(word), list(candidates), n=3, cutoff=0.5)  # type: ignore[arg-type]
    if not close:
        return ""
    return " (did you mean " + " or ".join(repr(c) for c in close) + "?)"


class ParameterSet(Mapping[str, Value]):
    """An immutable snapshot of every catalog parameter's value, keyed by name.

    The planner reads the *effective* set each step; the override ledger derives it from the
    defaults plus the active overrides, so nothing mutates a shared dict.
    """

    __slots__ = ("_values",)

    def __init__(self, values: Mapping[str, Value] | None = None) -> None:
        merged = {p.name: p.default for p in PARAMS}
        for name, value in (values or {}).items():
            get(name)  # raises on an unknown name
            merged[name] = value
        self._values = MappingProxyType(merged)

    def __getitem__(self, name: str) -> Value:
        return self._values[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def __repr__(self) -> str:
        return f"ParameterSet({dict(self._values)!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Mapping) and dict(self.items()) == dict(other.items())

    def __hash__(self) -> int:
        return hash(tuple(sorted(self._values.items())))

    def with_(self, changes: Mapping[str, Value]) -> ParameterSet:
        """A new set with some values changed."""
        return ParameterSet({**self._values, **changes})

    def as_dict(self) -> dict[str, Value]:
        return dict(self._values)


DEFAULTS = ParameterSet()


def markdown_table() -> str:
    """The catalog as a Markdown table (for the README and ``flexsim catalog``)."""
    rows = [
        "| module | node | param | type | default | unit | range |",
        "|---|---|---|---|---|---|---|",
    ]
    for p in PARAMS:
        kind = "enum " + ", ".join(p.choices) if p.kind == "enum" else p.kind
        rng = f"{p.low:g} to {p.high:g}" if p.kind == "float" else "-"
        rows.append(
            f"| {p.module} | {p.node} | {p.name} | {kind} | {p.format(p.default)} | {p.unit} | {rng} |"
        )
    return "\n".join(rows)
