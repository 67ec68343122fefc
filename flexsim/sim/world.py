"""The simulated world as the step loop sees it: the one place the loop's libsumo calls live.

The loop (``flexsim.harness.loop``) asks the world for a percept, hands it a command and tells it
to advance; what SUMO reports as it advances (collisions, teleports) comes back as plain data.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

from flexsim.ads.percept import Percept
from flexsim.ads.planner import Command
from flexsim.sim import perception
from flexsim.sim.actuate import actuate, hand_over_pedestrians
from flexsim.sim.trace import Actor

ENTRY_STEPS = 50  # the ego enters the network during the first step(s)


@dataclass(frozen=True)
class Advance:
    """What happened while SUMO advanced one step."""

    time_s: float
    collisions: list[dict[str, Any]] = field(default_factory=list)
    teleports: list[dict[str, Any]] = field(default_factory=list)


class World:
    """The running simulation around one ego, reached only through these methods."""

    def __init__(self, traci: ModuleType, ego: str, net_file: Path) -> None:
        self.traci, self.ego = traci, ego
        self.road = perception.read_road(traci, net_file)
        for _ in range(ENTRY_STEPS):
            traci.simulationStep()
            if self.ego_present():
                break
        else:
            raise RuntimeError(f"the ego {ego!r} never entered the network")
        hand_over_pedestrians(traci, ego)
        self.sensors = perception.Sensors(traci, ego, self.road)
        self.ego_length_m = traci.vehicle.getLength(ego)
        self.ego_width_m = traci.vehicle.getWidth(ego)
        self._tls = tuple(traci.trafficlight.getIDList())

    def time_s(self) -> float:
        return self.traci.simulation.getTime()

    def ego_present(self) -> bool:
        return self.ego in self.traci.vehicle.getIDList()

    def perceive(self, now_s: float, stopped_since: float | None) -> tuple[Percept, tuple[Actor, ...]]:
        return perception.perceive(self.sensors, now_s, stopped_since)

    def light_states(self) -> dict[str, str]:
        """Every traffic light's SUMO state string, by id (for the recording)."""
        get = self.traci.trafficlight.getRedYellowGreenState
        return {t: get(t) for t in self._tls}

    def act(self, cmd: Command, prev: Command | None, percept: Percept) -> None:
        actuate(self.traci, self.ego, cmd, prev, percept)

    def advance(self) -> Advance:
        sim = self.traci.simulation
        self.traci.simulationStep()
        now = sim.getTime()
        collisions = [
            {"time_s": now, "collider": c.collider, "victim": c.victim, "type": c.type,
             "lane": c.lane, "pos": c.pos, "speed_collider": c.colliderSpeed,
             "speed_victim": c.victimSpeed}
            for c in sim.getCollisions()
        ]
        teleports = [{"time_s": now, "vehicle": v} for v in sim.getStartingTeleportIDList()]
        return Advance(now, collisions, teleports)
