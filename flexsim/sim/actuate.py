"""Actuation: hand the planner's command to SUMO (the only libsumo writes of the step loop)."""

from __future__ import annotations

from types import ModuleType

from flexsim.ads.planner import Command
from flexsim.sim.perception import Percept

LANE_REQUEST_S = 1.0  # renewed every step while wanted, so it lapses within a second once not


def hand_over_pedestrians(traci: ModuleType, ego: str) -> None:
    """Make the planner, not SUMO's junction model, responsible for yielding to pedestrians.

    SUMO holds a vehicle at the edge of a crossing while anyone is on it, farther from the
    person than a small ``stop_margin``; the planner yields stop_margin short of them instead. A
    planner failure still shows: SUMO detects and reports pedestrian collisions.
    """
    walkers = [t for t in traci.vehicletype.getIDList() if traci.vehicletype.getVehicleClass(t) == "pedestrian"]
    if walkers:
        traci.vehicle.setParameter(ego, "junctionModel.ignoreTypes", " ".join(walkers))


def actuate(traci: ModuleType, ego: str, cmd: Command, prev: Command | None, p: Percept) -> None:
    v = traci.vehicle
    if prev is None or cmd.speed_mode != prev.speed_mode:
        v.setSpeedMode(ego, cmd.speed_mode)
    if prev is None or cmd.lane_change_mode != prev.lane_change_mode:
        v.setLaneChangeMode(ego, cmd.lane_change_mode)
    if prev is None or cmd.allow_opposite != prev.allow_opposite:
        # SUMO's own overtaking through the opposite lane checks the oncoming gap once more
        v.setParameter(ego, "laneChangeModel.lcOpposite", "1" if cmd.allow_opposite else "0")
    v.setSpeed(ego, cmd.speed_mps)
    if cmd.target_rank is not None and cmd.target_rank < len(p.rank_to_index):
        target = p.rank_to_index[cmd.target_rank]
        if target != p.sumo_lane_index:
            v.changeLane(ego, target, LANE_REQUEST_S)
