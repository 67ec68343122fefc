"""Perception: read libsumo once per step and build the ego's immutable view of the world.

Two products: the :class:`~flexsim.core.status.VehicleStatus` that the rule base reads (the paper's
motion state, speed and perceptions) and a :class:`Percept` that adds what the planner needs to
act (lane ranks, SUMO lane indices, the lane's speed limit). Only ``flexsim.sim`` calls
libsumo; in the step loop, this module reads and ``actuate.py`` writes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

from flexsim.ads.percept import Percept
from flexsim.core.status import (
    LeadVehicle,
    LightState,
    Motion,
    Obstacle,
    Pedestrian,
    StopReason,
    TrafficLight,
    VehicleStatus,
)
from flexsim.sim.trace import Actor, Lane

OBSTACLE_TYPE_PREFIX = "obstacle"  # vTypes whose id starts so are static obstacles (a cone)
STOPPED_BELOW_MPS = 0.1
LOOKAHEAD_M = 120.0  # vehicles, obstacles and people
LIGHT_LOOKAHEAD_M = 250.0  # traffic lights are seen from farther away
STUCK_AFTER_S = 300.0  # a light that will not switch for this long is malfunctioning
PERSON_RADIUS_M = 0.25  # gaps to a person are measured to the edge of their body
PEDESTRIAN_APPROACH_M = (
    8.0  # lateral distance within which a person walking towards the path counts
)
# ... if they reach the path this soon: a walker beside the road, walking along it, drifts
# towards it by centimetres a second and would count forever (a hard stop for no one)
PEDESTRIAN_REACH_S = 6.0
LIGHT_STATES = {
    "r": LightState.RED,
    "R": LightState.RED,
    "u": LightState.RED,
    "y": LightState.YELLOW,
    "Y": LightState.YELLOW,
    "g": LightState.GREEN,
    "G": LightState.GREEN,
    "s": LightState.GREEN,
    "o": LightState.OFF,
    "O": LightState.OFF,
}


@dataclass(frozen=True)
class Road:
    """Static facts about the network, read once per run."""

    lanes: tuple[Lane, ...]
    # edge id -> SUMO lane indices ordered from the rightmost to the leftmost lane relative to
    # the travel direction (index 0 is the outermost lane: rightmost in right-hand networks,
    # leftmost in left-hand ones, so ranks come from the geometry, never from numLanes - 1)
    ranks: dict[str, tuple[int, ...]]
    opposite: dict[str, str]  # edge id -> the edge running the other way beside it
    crossings: tuple[Lane, ...] = ()  # zebra crossings, for predicting who is about to cross


_ROADS: dict[
    tuple[str, int, float], Road
] = {}  # per process: a network is read once (a city: seconds)


def read_road(traci: ModuleType | None, net_file: Path) -> Road:
    """The network's static facts; cached per process by the file's path, size and time."""
    st = Path(net_file).stat()
    key = (str(net_file), st.st_size, st.st_mtime)
    if key not in _ROADS:
        _ROADS.clear()  # one network at a time is what a process works on
        _ROADS[key] = _read_road(net_file)
    return _ROADS[key]


def _read_road(net_file: Path) -> Road:
    import sumolib

    net = sumolib.net.readNet(str(net_file), withInternal=True, withPedestrianConnections=True)
    lanes: list[Lane] = []
    ranks: dict[str, tuple[int, ...]] = {}
    for edge in net.getEdges(withInternal=True):
        func = edge.getFunction()
        kind = {"internal": "internal", "crossing": "crossing", "walkingarea": "walkingarea"}.get(
            func, "road"
        )
        for lane in edge.getLanes():
            if kind == "road" and lane.allows("pedestrian") and not lane.allows("passenger"):
                lane_kind = "sidewalk"
            else:
                lane_kind = kind
            lanes.append(Lane(lane.getID(), tuple(lane.getShape()), lane.getWidth(), lane_kind))
        if func == "":
            drivable = [ln for ln in edge.getLanes() if ln.allows("passenger")]
            if drivable:
                ranks[edge.getID()] = _rank_lanes(drivable)
    opposite = _opposites(net_file)
    return Road(tuple(lanes), ranks, opposite, tuple(ln for ln in lanes if ln.kind == "crossing"))


def _opposites(net_file: Path) -> dict[str, str]:
    """Edge -> opposite-direction edge, from the ``<neigh>`` elements netconvert writes."""
    import gzip
    import xml.etree.ElementTree as ET

    found = {}
    opener = gzip.open if str(net_file).endswith(".gz") else open
    with opener(net_file, "rb") as f:
        root = ET.parse(f).getroot()
    for edge in root.iter("edge"):
        for lane in edge.iter("lane"):
            for neigh in lane.iter("neigh"):
                found[edge.get("id")] = neigh.get("lane").rsplit("_", 1)[0]
    return found


def _rank_lanes(lanes: list) -> tuple[int, ...]:
    """SUMO indices from the rightmost to the leftmost lane, by lateral offset from the lane shapes."""
    (x0, y0), (x1, y1) = lanes[0].getShape()[0], lanes[0].getShape()[1]
    dx, dy = x1 - x0, y1 - y0
    norm = math.hypot(dx, dy) or 1.0

    def left_offset(lane) -> float:  # > 0: to the left of the travel direction (y points up)
        px, py = lane.getShape()[0]
        return (dx * (py - y0) - dy * (px - x0)) / norm

    return tuple(ln.getIndex() for ln in sorted(lanes, key=left_offset))


_tuple_new = tuple.__new__


def _heading(angle_deg: float) -> tuple[float, float]:
    a = math.radians(angle_deg)  # SUMO: 0 = north, clockwise
    return math.sin(a), math.cos(a)


CONTEXT_RADIUS_M = 150.0  # vehicles and people the ego perceives: a circle SUMO filters for us
ROUTE_KEEP_M = 150.0  # a lane that leaves the route sooner than this is not one to prefer


class Sensors:
    """The ego's sensors: what perception reads from libsumo, the edge of the pure core.

    Bounded (the default): one context subscription around the ego, for vehicles and for people,
    so SUMO itself returns only the road users within :data:`CONTEXT_RADIUS_M` and a step costs
    the same in a village and in a city (a recording of the whole network comes from SUMO's FCD
    output, :mod:`flexsim.sim.fcd`, not from here). (Subscribing each road user and keeping the
    circle here was measured on the four toy roads too: no cheaper on any, 20% dearer on the one
    with 25 vehicles, as SUMO then converts every vehicle's values for Python each step.) What
    never changes (type, size) is read once per road user; the route, its best lanes and the
    lanes' limits once per edge. Each step's values come from the subscriptions, read once
    (:meth:`ego_state`, :meth:`read`).
    """

    def __init__(self, traci: ModuleType, ego: str, road: Road) -> None:
        tc = traci.constants
        self.traci, self.ego, self.road = traci, ego, road
        self.tc = tc
        self._vars = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED)
        # The ego's position, angle and speed come from its own entry in the context results
        # (SUMO computes them there anyway), its edge and lane index from the lane's id: each
        # variable subscribed twice or derivable costs SUMO a value made and freed every step
        # and the binding a conversion (5 of 8 ego variables fewer: ~1.5-3 us a step)
        self._ego_vars = (
            tc.VAR_LANE_ID,
            tc.VAR_LANEPOSITION,
            tc.VAR_LEADER,  # with LOOKAHEAD_M: what getLeader(ego, LOOKAHEAD_M) answers
        )
        # VAR_LANE_ID only for people: context results of both domains come back in one dict
        self._pvars = (*self._vars, tc.VAR_LANE_ID)
        self._static: dict[str, tuple[str, float, float]] = {}
        self._limits: dict[str, float] = {}
        self._edge = ""
        self._me: dict | None = None  # this step's ego values, once read
        self.route: tuple[str, ...] = ()
        # SUMO lane index -> (on the route's best lanes, metres it keeps the route from its start)
        self._usable: dict[int, tuple[bool, float]] = {}
        # per edge, cleared on entering the next: route_ranks' and lane()'s answers
        self._rank_info: dict[tuple[int, ...], tuple] = {}
        self._lanes: dict[str, tuple[str, int, bool, tuple[int, ...], int, bool, float]] = {}
        self._crossings: dict[tuple[int, int], tuple[Lane, ...]] = {}
        v = traci.vehicle
        self.ego_width = v.getWidth(ego)
        self.ego_min_gap = v.getMinGap(ego)
        v.subscribe(ego, self._ego_vars, parameters={tc.VAR_LEADER: LOOKAHEAD_M})
        v.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, CONTEXT_RADIUS_M, self._vars)
        # people: SUMO's search for them sorts each edge's walkers every step (~2 us on a toy
        # road), so it starts with the first person; SUMO answers a subscription at once, so
        # the step a person appears in reads the same as with it subscribed all along
        self._people = False
        if traci.person.getIDCount():
            self._watch_people()
        self._lane_var = tc.VAR_LANE_ID
        self.light_id: str | None = None  # the light ahead, if any (its state goes in the trace)
        # a network without traffic lights has none ahead, ever (TraCI adds programs to existing
        # lights only): no getNextTLS a step for an answer known to be empty
        self.has_lights = traci.trafficlight.getIDCount() > 0

    def _kind(self, vid: str) -> tuple[str, float, float]:
        known = self._static.get(vid)
        if known is None:
            v = self.traci.vehicle
            kind = "obstacle" if v.getTypeID(vid).startswith(OBSTACLE_TYPE_PREFIX) else "vehicle"
            known = self._static[vid] = (kind, v.getLength(vid), v.getWidth(vid))
        return known

    def _watch_people(self) -> None:
        tc = self.tc
        self.traci.vehicle.subscribeContext(
            self.ego, tc.CMD_GET_PERSON_VARIABLE, CONTEXT_RADIUS_M, self._pvars
        )
        self._people = True

    def stepped(self) -> None:
        """SUMO advanced a step: last step's values are stale; people are watched from the
        first one on."""
        self._me = None
        # (an ego that has just left the network takes no subscription)
        if not self._people and self.traci.person.getIDCount() and self.ego_state():
            self._watch_people()

    def ego_state(self) -> dict:
        """The ego's own subscribed values; empty once it has left the network."""
        if self._me is None:
            self._me = self.traci.vehicle.getSubscriptionResults(self.ego)
        return self._me

    def read(self) -> tuple[dict, dict, dict]:
        """The ego's values, then the vehicles and the people around it (id -> values)."""
        t = self.traci
        me = self.ego_state()
        around = t.vehicle.getContextSubscriptionResults(self.ego)
        if not self._people:  # no people subscribed: every result is a vehicle's
            return me, around, {}
        lane = self._lane_var
        vehicles, persons = {}, {}
        for k, x in around.items():  # one pass, each in its domain's dict in SUMO's order
            if lane in x:
                persons[k] = x
            else:
                vehicles[k] = x
        return me, vehicles, persons

    def crossings_near(self, x: float, y: float) -> tuple[Lane, ...]:
        """The crossings the ego's path may meet from (x, y): a superset of those within the
        lookahead (a city has hundreds, each tested against the path every step someone is
        near), in the network's order; known once per grid cell the ego drives through."""
        crossings = self.road.crossings
        if len(crossings) <= CROSSINGS_SCANNED:
            return crossings
        cell = (math.floor(x / CROSSING_CELL_M), math.floor(y / CROSSING_CELL_M))
        known = self._crossings.get(cell)
        if known is None:
            known = self._crossings[cell] = _crossings_near_cell(cell, crossings)
        return known

    def own(self, vehicles: dict) -> dict:
        """The ego's position, angle and speed: its entry in the context results (it is within
        its own circle), else (never seen; a safety net) the getters that entry is made of."""
        known = vehicles.get(self.ego)
        if known is None:
            v, tc, ego = self.traci.vehicle, self.tc, self.ego
            known = {
                tc.VAR_POSITION: v.getPosition(ego),
                tc.VAR_ANGLE: v.getAngle(ego),
                tc.VAR_SPEED: v.getSpeed(ego),
            }
        return known

    def lane(self, lane_id: str) -> tuple[str, int, bool, tuple[int, ...], int, bool, float]:
        """Everything the lane the ego is on says, once per lane while on its edge (one lookup a
        step): its edge and SUMO index, the :meth:`lane_facts` (after :meth:`on_edge`: a lane
        known here is on the edge last entered, as entering another clears them) and its limit.

        Edge and index are what SUMO's getRoadID and getLaneIndex answer: a lane's id is its
        edge's and its index (``edge_2``, ``:J0_0_1``); off the road, "" and SUMO's invalid index.
        """
        known = self._lanes.get(lane_id)
        if known is None:
            if lane_id:
                edge, idx = lane_id.rsplit("_", 1)
                sumo_idx = int(idx)
            else:
                edge, sumo_idx = "", self.tc.INVALID_INT_VALUE
            self.on_edge(edge)
            on_opposite, _own_edge, ranks, rank, beside = self.lane_facts(edge, sumo_idx)
            known = (edge, sumo_idx, on_opposite, ranks, rank, beside, self.limit(lane_id))
            self._lanes[lane_id] = known
        return known

    def limit(self, lane_id: str) -> float:
        known = self._limits.get(lane_id)
        if known is None:
            known = self._limits[lane_id] = self.traci.lane.getMaxSpeed(lane_id)
        return known

    def on_edge(self, edge: str) -> None:
        """Entering an edge: read the route (rerouting may change it) and which lanes keep it."""
        if edge == self._edge:
            return
        self._edge = edge
        v = self.traci.vehicle
        self.route = tuple(v.getRoute(self.ego))
        self._usable = {}
        self._rank_info = {}
        self._lanes = {}
        if edge.startswith(":"):
            return
        for lane_id, length, _occ, offset, continues, _next in v.getBestLanes(self.ego):
            if not lane_id.startswith(edge + "_"):
                continue
            # a lane SUMO's router counts as on the route (no change needed for it: offset 0), and
            # how far from the lane's start it keeps the route without a change
            self._usable[int(lane_id.rsplit("_", 1)[1])] = (
                offset == 0,
                math.inf if continues else length,
            )

    def route_ranks(self, ranks: tuple[int, ...], lane_pos: float) -> tuple[int, ...]:
        """Ranks of the lanes a preference may choose without stranding the ego off its route."""
        known = self._rank_info.get(ranks)
        if known is None:  # what does not move with the ego along the edge, once per edge
            known = self._rank_info[ranks] = self._rank_facts(ranks)
        keeps, otherwise = known
        if not keeps:  # also where every best lane keeps the route to its end (the usual case)
            return otherwise
        # SUMO's strategic lane changes (which a preference never overrides) take the ego back to
        # the best lanes ahead of a turn; so those lanes, when they keep the route long enough
        ok = tuple(r for r, keep in keeps if keep - lane_pos >= ROUTE_KEEP_M)
        return ok or otherwise

    def _rank_facts(
        self, ranks: tuple[int, ...]
    ) -> tuple[tuple[tuple[int, float], ...], tuple[int, ...]]:
        """The best lanes' (rank, metres they keep the route), and the ranks to take when none
        keeps it far enough ahead: the best lanes, else the longest."""
        if not self._usable:
            return (), tuple(range(len(ranks)))
        none = (False, 0.0)
        keeps = tuple(
            (r, self._usable.get(idx, none)[1])
            for r, idx in enumerate(ranks)
            if self._usable.get(idx, none)[0]
        )
        if keeps:
            if all(keep == math.inf for _, keep in keeps):  # the answer whatever the position
                return (), tuple(r for r, _ in keeps)
            return keeps, tuple(r for r, _ in keeps)
        best = max(self._usable.get(idx, none)[1] for idx in ranks)  # none is best: the longest
        return (), tuple(r for r, idx in enumerate(ranks) if self._usable.get(idx, none)[1] >= best)

    def lane_facts(self, edge: str, sumo_idx: int) -> tuple[bool, str, tuple[int, ...], int, bool]:
        """What the lane the ego is on means for it: on the opposite-direction edge
        (overtaking), the edge it drives along, that edge's lane ranks, the ego's rank, and
        whether an opposite-direction lane runs beside it."""
        road, route = self.road, self.route
        # Overtaking through the opposite lane, SUMO puts the ego on the other direction's edge.
        on_opposite = (
            not edge.startswith(":") and edge not in route and road.opposite.get(edge) in route
        )
        own_edge = road.opposite[edge] if on_opposite else edge
        ranks = road.ranks.get(own_edge) or (sumo_idx,)
        rank = ranks.index(sumo_idx) if sumo_idx in ranks else len(ranks) - 1
        beside = bool(road.opposite.get(own_edge)) or on_opposite
        return on_opposite, own_edge, ranks, rank, beside


def perceive(
    sensors: Sensors, now_s: float, stopped_since: float | None
) -> tuple[Percept, tuple[Actor, ...]]:
    """One snapshot of the ego's state and surroundings, and the road users around it."""
    traci, ego, tc = sensors.traci, sensors.ego, sensors.tc
    v = traci.vehicle
    me, vehicles, persons = sensors.read()
    own = sensors.own(vehicles)
    speed = own[tc.VAR_SPEED]
    x, y = own[tc.VAR_POSITION]
    angle = own[tc.VAR_ANGLE]
    hx, hy = _heading(angle)
    lane_id = me[tc.VAR_LANE_ID]
    edge, sumo_idx, on_opposite, ranks, lane_rank, beside, limit = sensors.lane(lane_id)
    ego_width = sensors.ego_width

    keeps_route = (
        sensors.route_ranks(ranks, me[tc.VAR_LANEPOSITION])
        if not on_opposite
        else tuple(range(len(ranks)))
    )

    # traffic light: the ego's own link of the next light on its route (SUMO resolves it from
    # the lane it is on; the index changes with the lane at junctions with many links)
    light = None
    sensors.light_id = None
    tls = v.getNextTLS(ego) if sensors.has_lights else ()
    if tls:
        tls_id, _link, dist, state = tls[0]
        if dist <= LIGHT_LOOKAHEAD_M:
            stuck = traci.trafficlight.getNextSwitch(tls_id) - now_s > STUCK_AFTER_S
            light = TrafficLight(LIGHT_STATES.get(state, LightState.OFF), max(0.0, dist), stuck)
            sensors.light_id = tls_id

    # leader in the ego lane: a static obstacle or a lead vehicle. getLeader measures from the
    # ego's front plus its minGap, so add minGap back for the bumper-to-bumper gap.
    obstacle = lead = None
    leader = me[tc.VAR_LEADER]  # ("", -1.0): none within the lookahead
    if leader and leader[0]:
        lid, dist = leader
        gap = dist + sensors.ego_min_gap
        if gap <= LOOKAHEAD_M:
            other = vehicles.get(lid)
            o_angle = other[tc.VAR_ANGLE] if other else v.getAngle(lid)
            o_speed = other[tc.VAR_SPEED] if other else v.getSpeed(lid)
            if sensors._kind(lid)[0] == "obstacle":
                obstacle = Obstacle(lid, gap)
            elif abs(((o_angle - angle + 180.0) % 360.0) - 180.0) < 90.0:  # not oncoming
                lead = LeadVehicle(lid, gap, o_speed)

    actors: list[Actor] = []
    oncoming_gap: float | None = math.inf if beside else None
    # one Actor per road user per step: built as the tuple it is (tuple.__new__, a C call; the
    # NamedTuple's own __new__ is Python code around the same call), the constants as locals
    pos_var, angle_var, speed_var = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED
    static = sensors._static
    for vid, vals in vehicles.items():
        if vid == ego:
            continue
        ox, oy = vals[pos_var]
        oa = vals[angle_var]
        kind, length, width = static.get(vid) or sensors._kind(vid)
        actors.append(_tuple_new(Actor, (vid, kind, ox, oy, oa, length, width, vals[speed_var])))
        if oncoming_gap is not None and kind == "vehicle":
            rx, ry = ox - x, oy - y
            along = rx * hx + ry * hy
            lateral = hx * ry - hy * rx  # > 0: left of the ego
            opposite_dir = abs(((oa - angle + 180.0) % 360.0) - 180.0) > 150.0
            if opposite_dir and along > -2.0 and -1.0 < lateral < 6.0:
                oncoming_gap = min(oncoming_gap, max(0.0, along))

    # pedestrians: getLeader never returns persons, so project every person into the ego frame
    pedestrian = None
    half_w = ego_width / 2 + 0.5
    ahead = crossings_ahead((x, y), (hx, hy), sensors.crossings_near(x, y)) if persons else ()
    for pid, vals in persons.items():
        px, py = vals[pos_var]
        pa = vals[angle_var]
        pspeed = vals[speed_var]
        actors.append(_tuple_new(Actor, (pid, "person", px, py, pa, 0.5, 0.5, pspeed)))
        rx, ry = px - x, py - y
        along = rx * hx + ry * hy
        if not 0.0 < along < LOOKAHEAD_M:
            continue
        lateral = hx * ry - hy * rx
        phx, phy = _heading(pa)
        lat_vel = (hx * phy - hy * phx) * pspeed
        in_path = abs(lateral) < half_w
        walking_in = (
            abs(lateral) < PEDESTRIAN_APPROACH_M
            and lateral * lat_vel < 0
            and abs(lateral) - half_w <= PEDESTRIAN_REACH_S * abs(lat_vel)
            and vals[tc.VAR_LANE_ID].startswith(":")  # on a crossing or walking area
        )
        # on a crossing the path crosses, or about to walk onto it (predicted): the margin is kept
        # from the crossing's near edge, the nearest place they may walk
        crossing = predict_crossing(
            (px, py), (phx * pspeed, phy * pspeed), speed, ahead, committed=in_path or walking_in
        )
        if in_path or walking_in:
            gap = max(0.0, along - PERSON_RADIUS_M)
            if crossing is not None:
                gap = min(gap, crossing)
        elif crossing is not None:
            gap = crossing
        else:
            continue
        if pedestrian is None or gap < pedestrian.distance_m:
            pedestrian = Pedestrian(pid, gap, in_path)

    motion = Motion.STOPPED if speed < STOPPED_BELOW_MPS else Motion.DRIVING
    reason = None
    if motion is Motion.STOPPED:
        reason = _stop_reason(light, obstacle, pedestrian, lead)
    status = VehicleStatus(
        time_s=now_s,
        motion=motion,
        speed_mps=speed,
        stop_reason=reason,
        stopped_for_s=0.0
        if stopped_since is None or motion is Motion.DRIVING
        else now_s - stopped_since,
        lane_index=lane_rank,
        lane_count=len(ranks),
        traffic_light=light,
        obstacle=obstacle,
        pedestrian=pedestrian,
        lead_vehicle=lead,
        oncoming_gap_m=oncoming_gap,
        in_junction=edge.startswith(":"),
    )
    percept = Percept(
        status=status,
        edge=edge,
        sumo_lane_index=sumo_idx,
        rank_to_index=ranks,
        speed_limit_mps=limit,
        on_opposite=on_opposite,
        x=x,
        y=y,
        angle_deg=angle,
        lane_id=lane_id,
        route_ranks=keeps_route,
    )
    return percept, tuple(actors)


# --- pedestrian prediction ------------------------------------------------------------------------

PREDICT_ATTENTION_M = 12.0  # a person this close to a crossing's end, walking towards it, may cross
PREDICT_MIN_SPEED_MPS = 0.3  # slower than this is standing: not predicted to go anywhere
PREDICT_HEADING_COS = 0.7  # within ~45 degrees of the way onto the crossing (or across it)
PASS_FIRST_MARGIN_S = 3.0
WAITING_AT_CURB_M = 2.0  # standing this close to a crossing's end: waiting to cross
NEAR_END_M = 3.0  # this close to its end, a person turning onto the crossing still counts  # the ego goes first only if clear of the crossing this long before them
EGO_LENGTH_M = 4.5


Ahead = tuple[
    tuple[Lane, float, tuple[float, float]], ...
]  # crossing, distance, where the path meets it


CROSSINGS_SCANNED = 8  # up to this many crossings in the network: all are tested every step
CROSSING_CELL_M = 25.0  # else those near the ego's grid cell of this size


def _crossings_near_cell(cell: tuple[int, int], crossings: tuple[Lane, ...]) -> tuple[Lane, ...]:
    """Every crossing :func:`crossings_ahead` may find from a point in ``cell``: a hit counts
    within ``LOOKAHEAD_M + width / 2`` of the ego, so a crossing farther than that (plus half
    the cell's diagonal, plus a metre against rounding) from the cell's centre never does."""
    cx, cy = (cell[0] + 0.5) * CROSSING_CELL_M, (cell[1] + 0.5) * CROSSING_CELL_M
    reach = LOOKAHEAD_M + CROSSING_CELL_M * math.sqrt(0.5) + 1.0
    return tuple(
        c
        for c in crossings
        if _distance_to_segment(cx, cy, c.shape[0], c.shape[-1]) <= reach + c.width_m / 2
    )


def crossings_ahead(
    ego: tuple[float, float], heading: tuple[float, float], crossings: tuple[Lane, ...]
) -> Ahead:
    """The crossings the ego's path (straight ahead, within the lookahead) goes over: once a step."""
    x, y = ego
    hx, hy = heading
    out = []
    for c in crossings:
        hit = _ray_hits_segment(x, y, hx, hy, c.shape[0], c.shape[-1])
        if hit is not None and -c.width_m / 2 < hit[0] - c.width_m / 2 < LOOKAHEAD_M:
            out.append((c, hit[0], hit[1]))
    return tuple(out)


def predict_crossing(
    person: tuple[float, float],
    velocity: tuple[float, float],
    ego_speed: float,
    ahead: Ahead,
    committed: bool = False,
) -> float | None:
    """How far ahead of the ego's front the crossing is that this person is on or about to walk
    onto (its near edge, where the ego's margin is kept from), or None.

    The planner used to see a person only once they were on the crossing, 31 m ahead at 8.33 m/s,
    where a stop within ``normal.min_acc`` needs 36 m: every pedestrian run braked at the
    emergency cap. As Autoware predicts crosswalk users (map_based_prediction: a person near a
    crosswalk and heading for it will cross it) and its crosswalk module yields to them (stopping
    before the crosswalk, or the preferred distance before the person), a person on a crossing
    that the ego's path crosses, or within ``PREDICT_ATTENTION_M`` of its end and walking towards
    it, is predicted to walk into the path; they count, at the crossing's near edge (the nearest
    place they may walk), unless the ego will be clear of the crossing ``PASS_FIRST_MARGIN_S``
    before they even reach it. From position and velocity only, never from the simulator's route.
    ``committed``: perception already counts them (in the path, or walking into it); only where
    the margin is kept from is asked, so heading and timing are not judged again.
    """
    px, py = person
    vx, vy = velocity
    walk = math.hypot(vx, vy)
    standing = walk < PREDICT_MIN_SPEED_MPS  # SUMO's walkers also pause a step between lanes
    best: float | None = None
    for c, along, (cx, cy) in ahead:
        a, b = c.shape[0], c.shape[-1]
        near_edge = along - c.width_m / 2
        on_it = _distance_to_segment(px, py, a, b) <= c.width_m / 2 + 0.5
        end = min((a, b), key=lambda e: math.hypot(e[0] - px, e[1] - py))
        if not on_it and math.hypot(end[0] - px, end[1] - py) > PREDICT_ATTENTION_M:
            continue
        if committed or (
            standing and (on_it or math.hypot(end[0] - px, end[1] - py) <= WAITING_AT_CURB_M)
        ):
            best = (
                near_edge if best is None else min(best, near_edge)
            )  # on it, or waiting at its end
            continue
        if standing:
            continue
        if on_it:  # on it (or on the walking area at its end): not walking away from the path
            tx, ty, reach_s, need = cx - px, cy - py, 0.0, 0.0
        else:  # near the end they walk towards, not yet on it
            tx, ty = end[0] - px, end[1] - py
            reach_s = math.hypot(tx, ty) / walk
            # far off, heading for it; at its very end, anything but walking away
            need = PREDICT_HEADING_COS if math.hypot(tx, ty) > NEAR_END_M else 0.0
        dist = math.hypot(tx, ty)
        if dist > 1e-6 and (tx * vx + ty * vy) / (dist * walk) < need:
            continue  # walking away from it, or along past it
        clear_s = (max(0.0, along) + c.width_m / 2 + EGO_LENGTH_M) / max(ego_speed, 0.1)
        if clear_s + PASS_FIRST_MARGIN_S < reach_s:
            continue  # the ego is well past before they reach the crossing: it goes first
        if best is None or near_edge < best:
            best = near_edge
    return None if best is None else max(0.0, best)


def _ray_hits_segment(
    x: float, y: float, hx: float, hy: float, a: tuple[float, float], b: tuple[float, float]
) -> tuple[float, tuple[float, float]] | None:
    """Where the ray from (x, y) along (hx, hy) crosses segment a-b: (distance, point), or None."""
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    den = hx * dy - hy * dx
    if abs(den) < 1e-9:
        return None
    t = ((ax - x) * dy - (ay - y) * dx) / den  # along the ray
    u = ((ax - x) * hy - (ay - y) * hx) / den  # along the segment
    if t < 0 or not 0.0 <= u <= 1.0:
        return None
    return t, (x + t * hx, y + t * hy)


def _distance_to_segment(
    px: float, py: float, a: tuple[float, float], b: tuple[float, float]
) -> float:
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    n = dx * dx + dy * dy
    u = 0.0 if n == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / n))
    return math.hypot(px - ax - u * dx, py - ay - u * dy)


def _stop_reason(light, obstacle, pedestrian, lead) -> StopReason:
    """The nearest cause that explains standing still."""
    causes = []
    if (
        light is not None
        and light.state in (LightState.RED, LightState.YELLOW)
        and light.distance_m < 10
    ):
        causes.append((light.distance_m, StopReason.RED_LIGHT))
    if obstacle is not None and obstacle.distance_m < 15:
        causes.append((obstacle.distance_m, StopReason.OBSTACLE))
    if pedestrian is not None and pedestrian.distance_m < 15:
        causes.append((pedestrian.distance_m, StopReason.PEDESTRIAN))
    if lead is not None and lead.gap_m < 15:
        causes.append((lead.gap_m, StopReason.LEAD_VEHICLE))
    return min(causes, key=lambda c: c[0])[1] if causes else StopReason.OTHER
