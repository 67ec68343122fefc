"""The simulated world as the step loop sees it: the one place the loop's libsumo calls live.

The loop (``flexsim.harness.loop``) asks the world for a percept, hands it a command and tells it
to advance; what SUMO reports as it advances (collisions, teleports) comes back as plain data.
"""

from __future__ import annotations

from pathlib import Path
from types import ModuleType
from typing import Any

from flexsim.ads.percept import Percept
from flexsim.ads.planner import Command
from flexsim.core.errors import UserError
from flexsim.core.frozen import frozen
from flexsim.sim import perception
from flexsim.sim.actuate import actuate, hand_over_pedestrians
from flexsim.sim.trace import Actor

ENTRY_STEPS = 50  # the ego enters the network during the first step(s)
ENTRY_WAIT_S = 120.0  # an ego flexsim adds may wait this long for a gap to enter (a busy road)
EGO_ROUTE_ID = "flexsim_ego_route"


@frozen
class Advance:
    """What happened while SUMO advanced one step (made every step: tuples, not lists)."""

    time_s: float
    collisions: tuple[dict[str, Any], ...] = ()
    teleports: tuple[dict[str, Any], ...] = ()


class World:
    """The running simulation around one ego, reached only through these methods."""

    def __init__(
        self,
        traci: ModuleType,
        ego: str,
        net_file: Path,
        *,
        ego_route: Any = None,
        wait_until_s: float | None = None,
        record_network: bool = False,
    ) -> None:
        """``ego_route`` (a :class:`flexsim.harness.scenario.EgoSpec`-like object with
        ``from_edge``, ``to_edge``, ``depart_s``, ``type``): the ego is added and routed by SUMO;
        otherwise it is a vehicle of the demand, waited for until ``wait_until_s`` (default: the
        first few steps). ``record_network``: a recording of the whole network is made (every light's
        state each step, the road users' sizes; their positions come from SUMO's FCD output)."""
        self.traci, self.ego = traci, ego
        self.road = perception.read_road(traci, net_file)
        # times are counted from the simulation's begin (a .sumocfg may begin at 15:00:00)
        self.begin_s = begin = traci.simulation.getTime()
        if ego_route is not None:
            self._add_ego(ego_route, begin)
            wait_until_s = ego_route.depart_s + ENTRY_WAIT_S
        limit = begin + (
            wait_until_s if wait_until_s is not None else ENTRY_STEPS * traci.simulation.getDeltaT()
        )
        while True:
            traci.simulationStep()
            if ego in traci.simulation.getDepartedIDList():
                break
            if traci.simulation.getTime() >= limit - 1e-9:
                raise UserError(
                    f"the ego {ego!r} never entered the network (waited until t={limit - begin:g}s): "
                    + (
                        "the start of its route stayed blocked"
                        if ego_route is not None
                        else "no vehicle of the demand has this id, or it departs later; give --ego an id "
                        "of the scenario's demand, or --ego-from/--ego-to"
                    )
                )
        hand_over_pedestrians(traci, ego)
        self.sensors = perception.Sensors(traci, ego, self.road)
        self.ego_length_m = traci.vehicle.getLength(ego)
        self.ego_width_m = traci.vehicle.getWidth(ego)
        self.record_network = record_network
        self._tls = tuple(traci.trafficlight.getIDList()) if record_network else ()
        self._now = traci.simulation.getTime()
        self.type_sizes: dict[str, tuple[float, float]] = {}
        if record_network:
            self.read_type_sizes()

    def read_type_sizes(self) -> dict[str, tuple[float, float]]:
        """Length and width of every vehicle and person type SUMO knows (FCD names the type
        only); read at the start and again at the end, for types loaded during the run."""
        vt = self.traci.vehicletype
        for t in vt.getIDList():
            if t not in self.type_sizes:
                self.type_sizes[t] = (vt.getLength(t), vt.getWidth(t))
        return self.type_sizes

    def _add_ego(self, spec: Any, begin_s: float) -> None:
        """Route the ego with SUMO's router from edge to edge and insert it at its time."""
        t = self.traci
        try:
            found = t.simulation.findRoute(spec.from_edge, spec.to_edge, vType=spec.type)
        except t.TraCIException as exc:
            raise UserError(f"ego route {spec.from_edge} -> {spec.to_edge}: {exc}") from None
        if not found.edges:
            raise UserError(
                f"ego route {spec.from_edge} -> {spec.to_edge}: no route for a {spec.type} "
                "between these edges (one-way streets, or lanes that forbid cars)"
            )
        t.route.add(EGO_ROUTE_ID, found.edges)
        try:
            t.vehicle.add(
                self.ego,
                EGO_ROUTE_ID,
                typeID=spec.type,
                depart=f"{begin_s + spec.depart_s:g}",
                departLane=getattr(spec, "depart_lane", "best"),
                departSpeed="max",
            )
        except t.TraCIException as exc:
            raise UserError(f"cannot add the ego {self.ego!r}: {exc}") from None

    def time_s(self) -> float:
        return self._now  # SUMO's time moves only in advance()

    def ego_present(self) -> bool:
        # the ego's subscription empties when it leaves (no getIDList of the whole network)
        return bool(self.sensors.ego_state())

    def perceive(
        self, now_s: float, stopped_since: float | None
    ) -> tuple[Percept, tuple[Actor, ...]]:
        return perception.perceive(self.sensors, now_s, stopped_since)

    def light_states(self) -> dict[str, str]:
        """Traffic lights' SUMO state strings, by id (for the recording): every light of the
        network when recording it (a handful of calls: lights are few), else the light ahead."""
        get = self.traci.trafficlight.getRedYellowGreenState
        if self.record_network:
            return {t: get(t) for t in self._tls}
        tls = self.sensors.light_id
        return {tls: get(tls)} if tls else {}

    def act(self, cmd: Command, prev: Command | None, percept: Percept) -> None:
        actuate(self.traci, self.ego, cmd, prev, percept)

    def advance(self) -> Advance:
        # plain getters: each costs ~0.1 us, where a simulation subscription's results cost
        # ~1.5 us to read
        sim = self.traci.simulation
        self.traci.simulationStep()
        self._now = now = sim.getTime()
        self.sensors.stepped()
        # the lists are empty nearly every step: no generator built for them then
        found = sim.getCollisions()
        collisions = (
            tuple(
                {
                    "time_s": now,
                    "collider": c.collider,
                    "victim": c.victim,
                    # libsumo names it type, traci (the GUI's connection) collisionType
                    "type": getattr(c, "type", None) or getattr(c, "collisionType", ""),
                    "lane": c.lane,
                    "pos": c.pos,
                    "speed_collider": c.colliderSpeed,
                    "speed_victim": c.victimSpeed,
                }
                for c in found
            )
            if found
            else ()
        )
        jumped = sim.getStartingTeleportIDList()
        teleports = tuple({"time_s": now, "vehicle": v} for v in jumped) if jumped else ()
        return Advance(now, collisions, teleports)
