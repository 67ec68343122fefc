"""The condition vocabulary: what a rule may state about one :class:`VehicleStatus` snapshot.

Declared once here; the rule compiler (``flexsim.rules.conditions``), the rule files' JSON
Schema, the sweep loader (which conditions an axis can bound) and the recorder (which distances
it logs) all read it.

Each condition has its fields (besides ``why``, which every condition must give) and, when it is
a bounded number, the fields of its lower and upper bound and the observation of the status that
a sweep reads and the recorder logs (``obstacle`` -> ``obstacle_m``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType


@dataclass(frozen=True)
class Condition:
    name: str
    fields: tuple[str, ...]
    low: str | None = None  # the field of its lower bound, for a bounded number
    high: str | None = None  # the field of its upper bound
    observation: str | None = None  # the status number it bounds, as swept and recorded
    help: str = ""


_ALL = (
    Condition("motion", ("is",), help="is: driving or stopped"),
    Condition("stop_reason", ("in",), help="in: the reasons a stopped ego may be stopped for"),
    Condition("speed_mps", ("min", "max"), "min", "max", "speed_mps", "the ego's speed, m/s"),
    Condition(
        "stopped_for_s",
        ("min", "max"),
        "min",
        "max",
        "stopped_for_s",
        "how long the ego has stood still, s",
    ),
    Condition(
        "traffic_light",
        ("present", "state", "stuck", "min_distance_m", "max_distance_m"),
        "min_distance_m",
        "max_distance_m",
        "traffic_light_m",
        "the next traffic light",
    ),
    Condition(
        "obstacle",
        ("present", "min_distance_m", "max_distance_m"),
        "min_distance_m",
        "max_distance_m",
        "obstacle_m",
        "a static obstacle ahead",
    ),
    Condition(
        "pedestrian",
        ("present", "in_path", "min_distance_m", "max_distance_m"),
        "min_distance_m",
        "max_distance_m",
        "pedestrian_m",
        "the nearest pedestrian",
    ),
    Condition(
        "lead_vehicle",
        ("present", "min_gap_m", "max_gap_m"),
        "min_gap_m",
        "max_gap_m",
        "lead_gap_m",
        "the vehicle ahead in the ego's lane",
    ),
    Condition(
        "oncoming_gap_m",
        ("present", "min"),
        "min",
        None,
        "oncoming_gap_m",
        "the gap to the nearest oncoming vehicle on the opposite lane, m",
    ),
    Condition("in_junction", ("is",), help="is: TRUE or FALSE"),
    Condition(
        "lanes",
        ("min_count", "left_available", "right_available"),
        help="the lanes of the ego's road",
    ),
)

CONDITIONS: Mapping[str, Condition] = MappingProxyType({c.name: c for c in _ALL})
FIELDS: Mapping[str, tuple[str, ...]] = MappingProxyType({c.name: c.fields for c in _ALL})
# conditions a sweep axis can bound: (lower-bound field, upper-bound field, observation)
BOUNDED: Mapping[str, tuple[str | None, str | None, str]] = MappingProxyType(
    {c.name: (c.low, c.high, c.observation) for c in _ALL if c.observation}
)
DISTANCE_OBSERVATIONS = tuple(
    c.observation for c in _ALL if c.observation and c.observation.endswith("_m")
)
