"""What the planner sees of the world at one step: the status plus what it needs to act.

Built by perception (``flexsim.sim.perception``) from the simulator; read by the planner, which
never sees the simulator itself.
"""

from __future__ import annotations

from flexsim.core.frozen import frozen
from flexsim.core.status import VehicleStatus


@frozen
class Percept:
    status: VehicleStatus
    edge: str
    sumo_lane_index: int
    rank_to_index: tuple[int, ...]
    speed_limit_mps: float
    on_opposite: bool  # driving on the opposite-direction lane (overtaking)
    x: float  # ego front bumper, network coordinates (m)
    y: float
    angle_deg: float
    lane_id: str
    # lane ranks a preference may choose without leaving the route (lanes that end, turn off or
    # split away before long are not among them); default: every lane
    route_ranks: tuple[int, ...] | None = None
