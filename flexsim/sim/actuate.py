"""Actuation: hand the planner's command to SUMO (the only libsumo writes of the step loop)."""

from __future__ import annotations

from types import ModuleType

from flexsim.ads.percept import Percept
from flexsim.ads.planner import Command

SPEED_MODE_ALL = 31  # safe speed, accel/decel limits, right of way, brake for red
SPEED_MODE_NO_RED = 15  # the same without bit 16: passes a red, still yields (notes/sumo.md)
LC_MODE_FREE = 1621  # SUMO's default: strategic, cooperative, speed gain, keep right
LC_MODE_NONE = 514  # no discretionary changes, but the route's own (512 strands the ego at a lane
# that ends); TraCI requests still checked for safety
SUMO_DRIVES = -1.0  # setSpeed(-1): SUMO's own speed model takes over again
LANE_REQUEST_S = 1.0  # renewed every step while wanted, so it lapses within a second once not


def hand_over_pedestrians(traci: ModuleType, ego: str) -> None:
    """Make the planner, not SUMO's junction model, responsible for yielding to pedestrians.

    SUMO holds a vehicle at the edge of a crossing while anyone is on it, farther from the
    person than a small ``stop_margin``; the planner yields stop_margin short of them instead. A
    planner failure still shows: SUMO detects and reports pedestrian collisions.
    """
    walkers = [
        t
        for t in traci.vehicletype.getIDList()
        if traci.vehicletype.getVehicleClass(t) == "pedestrian"
    ]
    if walkers:
        traci.vehicle.setParameter(ego, "junctionModel.ignoreTypes", " ".join(walkers))


def actuate(traci: ModuleType, ego: str, cmd: Command, prev: Command | None, p: Percept) -> None:
    """The planner's command as SUMO modes and requests; modes only when they change."""
    v = traci.vehicle
    if prev is None or cmd.obey_lights != prev.obey_lights:
        v.setSpeedMode(ego, SPEED_MODE_ALL if cmd.obey_lights else SPEED_MODE_NO_RED)
    if prev is None or cmd.free_lane_changes != prev.free_lane_changes:
        v.setLaneChangeMode(ego, LC_MODE_FREE if cmd.free_lane_changes else LC_MODE_NONE)
    if prev is None or cmd.allow_opposite != prev.allow_opposite:
        # SUMO's own overtaking through the opposite lane checks the oncoming gap once more
        v.setParameter(ego, "laneChangeModel.lcOpposite", "1" if cmd.allow_opposite else "0")
    v.setSpeed(ego, SUMO_DRIVES if cmd.speed_mps is None else cmd.speed_mps)
    if cmd.target_rank is not None and cmd.target_rank < len(p.rank_to_index):
        target = p.rank_to_index[cmd.target_rank]
        if target != p.sumo_lane_index:
            v.changeLane(ego, target, LANE_REQUEST_S)
