"""VehicleStatus: what the ego knows about itself and its surroundings at one instant.

The paper's rules are written over three things: the motion state (and why the vehicle is
stopped), the speed, and the perceptions. Perception (``flexsim.sim.perception``) builds one
immutable snapshot per simulation step; the rule base and the validator read only this, so they
are pure code that never touches the simulator.
"""

from __future__ import annotations

import math
from dataclasses import asdict
from enum import Enum
from typing import Any

from flexsim.core.frozen import frozen


class Motion(str, Enum):
    DRIVING = "driving"
    STOPPED = "stopped"


class StopReason(str, Enum):
    """Why a stopped ego is stopped: the first applicable cause, nearest first."""

    RED_LIGHT = "red_light"
    OBSTACLE = "obstacle"
    PEDESTRIAN = "pedestrian"
    LEAD_VEHICLE = "lead_vehicle"
    OTHER = "other"


class LightState(str, Enum):
    RED = "red"
    YELLOW = "yellow"
    GREEN = "green"
    OFF = "off"


@frozen
class TrafficLight:
    """The next traffic light on the ego's route."""

    state: LightState
    distance_m: float  # to its stop line
    stuck: bool = False  # no switch scheduled for a long time (a malfunction)


@frozen
class Obstacle:
    """A static obstacle (a cone, a parked vehicle) ahead in the ego's lane."""

    id: str
    distance_m: float  # bumper to the obstacle's rear


@frozen
class Pedestrian:
    """A person in the ego's path, or about to enter it."""

    id: str
    distance_m: float  # ego front bumper to the person, along the path
    in_path: bool  # already on the ego's lane (False: about to step onto it)


@frozen
class LeadVehicle:
    id: str
    gap_m: float
    speed_mps: float


@frozen
class VehicleStatus:
    """One immutable snapshot; ``None`` perceptions mean "not perceived"."""

    time_s: float
    motion: Motion
    speed_mps: float
    stop_reason: StopReason | None = None  # set only when motion is STOPPED
    stopped_for_s: float = 0.0  # how long the ego has been standing still
    lane_index: int = 0  # 0 = rightmost lane relative to the travel direction
    lane_count: int = 1
    traffic_light: TrafficLight | None = None
    obstacle: Obstacle | None = None
    pedestrian: Pedestrian | None = None
    lead_vehicle: LeadVehicle | None = None
    # Distance to the nearest oncoming vehicle on the opposite-direction lane, over the stretch
    # the ego would use to bypass; math.inf when none is coming, None when there is no such lane.
    oncoming_gap_m: float | None = None
    in_junction: bool = False

    @property
    def is_leftmost(self) -> bool:
        return self.lane_index == self.lane_count - 1

    @property
    def is_rightmost(self) -> bool:
        return self.lane_index == 0

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (enums as their values, infinity as None)."""

        def clean(v: Any) -> Any:
            if isinstance(v, Enum):
                return v.value
            if isinstance(v, float) and math.isinf(v):
                return None
            if isinstance(v, dict):
                return {k: clean(x) for k, x in v.items()}
            return v

        return clean(asdict(self))
