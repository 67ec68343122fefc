"""Trace: what a run leaves behind, step by step, as columns.

The step loop appends one row per step; the recorder (``flexsim.record.recording``) sends these columns to
Rerun in one go and the outcome metrics read them. Nothing here touches SUMO or Rerun.
``actors`` is what the ego perceived (bounded); ``road_users``, only for a recording, every road
user of the network as SUMO wrote it (its FCD output, read after the run by
:mod:`flexsim.sim.fcd`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from flexsim.core.catalog import ParameterSet
from flexsim.core.events import Event
from flexsim.core.status import VehicleStatus


@dataclass(frozen=True)
class Lane:
    id: str
    shape: tuple[tuple[float, float], ...]  # polyline in network coordinates (m)
    width_m: float
    kind: str = "road"  # "road", "internal" (inside a junction), "crossing", "walkingarea"


class Actor(NamedTuple):
    """Any road user but the ego at one step: a vehicle, a person, or a static obstacle.

    A NamedTuple rather than a frozen dataclass: the loop makes one per road user per step, and
    a tuple is built several times faster."""

    id: str
    kind: str  # "vehicle", "person", "obstacle"
    x: float
    y: float
    angle_deg: float  # SUMO heading: 0 = north, clockwise
    length_m: float
    width_m: float
    speed_mps: float


@dataclass(frozen=True)
class RoadUsers:
    """Every road user of the network but the ego, one row per road user per step it was on the
    network, as columns (numpy arrays; never one object per row)."""

    ids: tuple[str, ...]  # by code
    kinds: tuple[str, ...]  # by code: "vehicle", "obstacle", "person"
    length_m: np.ndarray  # by code
    width_m: np.ndarray  # by code
    step: np.ndarray  # per row: the trace step (index into Trace.time_s), increasing
    code: np.ndarray  # per row: index into ids
    x: np.ndarray
    y: np.ndarray
    angle_deg: np.ndarray
    speed_mps: np.ndarray

    def __len__(self) -> int:
        return len(self.step)


@dataclass
class Trace:
    scenario: str
    case: str
    ego_id: str
    lanes: tuple[Lane, ...] = ()
    # one entry per step, all the same length
    time_s: list[float] = field(default_factory=list)
    ego_x: list[float] = field(default_factory=list)
    ego_y: list[float] = field(default_factory=list)
    ego_angle_deg: list[float] = field(default_factory=list)
    ego_speed_mps: list[float] = field(default_factory=list)
    ego_lane: list[str] = field(default_factory=list)
    status: list[VehicleStatus] = field(default_factory=list)
    params: list[ParameterSet] = field(default_factory=list)  # effective values
    actors: list[tuple[Actor, ...]] = field(default_factory=list)
    lights: list[dict[str, str]] = field(default_factory=list)  # tls id -> SUMO state string
    events: list[Event] = field(default_factory=list)  # in time order
    ego_on_opposite: list[bool] = field(default_factory=list)  # overtaking on the opposite lane
    constraints: list[str] = field(default_factory=list)  # what limited the ego's speed
    ego_length_m: float = 4.5
    ego_width_m: float = 1.8
    road_users: RoadUsers | None = None  # the whole network, for a recording (run --rrd)
    record_note: str | None = None  # what the recording could not show, for its event log

    def __len__(self) -> int:
        return len(self.time_s)

    def append_step(
        self,
        time_s: float,
        percept: Any,
        params: ParameterSet,
        actors: tuple[Actor, ...],
        lights: dict[str, str],
        constraint: str,
    ) -> None:
        """One row: what the planner saw (``percept``, a :class:`flexsim.ads.percept.Percept`),
        the parameters it acted on and what limited its speed."""
        self.time_s.append(time_s)
        self.ego_x.append(percept.x)
        self.ego_y.append(percept.y)
        self.ego_angle_deg.append(percept.angle_deg)
        self.ego_speed_mps.append(percept.status.speed_mps)
        self.ego_lane.append(percept.lane_id)
        self.status.append(percept.status)
        self.params.append(params)
        self.actors.append(actors)
        self.lights.append(lights)
        self.constraints.append(constraint)
        self.ego_on_opposite.append(percept.on_opposite)
