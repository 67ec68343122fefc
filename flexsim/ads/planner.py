"""The ego planner: pure code from (percept, effective parameters, planner memory) to a command.

Every catalog parameter acts here and nowhere else:

- speed: capped by ``max_vel`` and the lane limit; raised by at most ``normal.max_acc``, lowered
  by at most ``normal.min_acc`` unless a stop needs harder braking (safety before comfort);
- following: target gap = ``common.safe_distance_margin`` + speed x ``common.idling_time``;
- stops: ``stop_margin`` before a pedestrian in (or walking into) the path or a static obstacle,
  at the stop line of a red light while ``use_flag`` is TRUE (FALSE: the light is ignored, SUMO
  still yields to vehicles and pedestrians with right of way);
- bypass: with ``use_opposite_lane`` TRUE, after ``stop_duration`` s stopped behind an obstacle,
  and only while the oncoming gap is safe;
- lanes: ``lane_prefer`` LEFT/RIGHT/KEEP/NONE and ``lane_change.request`` (one change, then done).
"""

from __future__ import annotations

import math
from dataclasses import replace

from flexsim.ads.percept import Percept
from flexsim.core.catalog import ParameterSet
from flexsim.core.frozen import frozen
from flexsim.core.status import LightState

EMERGENCY_DECEL = 4.5  # m/s^2: the hardest the planner brakes for a stop it did not see coming
STOP_LINE_GAP_M = 1.0  # where the ego front stops before a red light's stop line
BYPASS_ONCOMING_GAP_M = 80.0  # oncoming vehicle at least this far: ~5.8 s at 50 km/h
STOP_TOLERANCE_M = 0.05  # closer than this to a stop point counts as there


@frozen
class Memory:
    """What the planner remembers between steps."""

    request_target: int | None = None  # lane rank a lane_change.request is heading for


@frozen
class Command:
    """What the ego does next, in driving terms (the simulator edge turns it into its own modes)."""

    # the speed for the next step; None: the simulator's overtaking model drives the manoeuvre
    # on the opposite lane (within the ego type's limits)
    speed_mps: float | None
    obey_lights: bool  # False: red lights are passed (still yielding to road users with priority)
    free_lane_changes: bool  # False: no discretionary lane changes (requested ones still happen)
    target_rank: int | None  # lane (rank from the right) to move to; None: no request
    allow_opposite: bool  # an overtake through the opposite lane may start now
    request_done: bool = False  # lane_change.request fulfilled: the param goes back to NONE
    constraint: str = "cruise"  # what limits the speed (for the recording and debugging)
    note: str | None = None  # an override giving way to the route, said once when it starts


_STOP_FOR = (LightState.RED, LightState.YELLOW)


def _knobs(params: ParameterSet) -> tuple:
    """The values the planner reads, converted once per parameter set: a set is immutable and
    the same object step after step until an override changes it (the loop's ledger)."""
    global _last_knobs
    last = _last_knobs
    if last is not None and last[0] is params:
        return last[1]
    knobs = (
        -float(params["normal.min_acc"]),  # comfortable deceleration, positive
        float(params["stop_margin"]),
        float(params["max_vel"]),
        bool(params["use_flag"]),
        float(params["normal.max_acc"]),
        str(params["lane_prefer"]),
        str(params["lane_change.request"]),
        params["use_opposite_lane"],
        params["stop_duration"],
        params["common.safe_distance_margin"],
        params["common.idling_time"],
    )
    if isinstance(params, ParameterSet):  # a plain mapping may change under the same identity
        _last_knobs = (params, knobs)
    return knobs


_last_knobs: tuple[ParameterSet, tuple] | None = None


def plan(p: Percept, params: ParameterSet, mem: Memory, step_s: float) -> tuple[Command, Memory]:
    """The command for the next ``step_s`` seconds, and what to remember for the step after."""
    s = p.status
    v = s.speed_mps
    (
        comfort_decel,
        margin,
        max_vel,
        use_flag,
        accel,
        prefer,
        request,
        use_opposite,
        stop_duration,
        sdm,
        headway,
    ) = _knobs(params)

    targets: list[tuple[float, str]] = [(min(max_vel, p.speed_limit_mps), "max_vel")]
    stops: list[tuple[float, str]] = []  # distances to stop points

    light = s.traffic_light
    if light and use_flag and light.state in _STOP_FOR:
        d = light.distance_m - STOP_LINE_GAP_M
        # a yellow we cannot stop for comfortably is passed, as a driver would
        if light.state is LightState.RED or v * v / (2 * comfort_decel) < d:
            stops.append((d, "red light"))
    if s.pedestrian is not None:
        stops.append((s.pedestrian.distance_m - margin, f"pedestrian {s.pedestrian.id}"))
    if s.obstacle is not None and not p.on_opposite:
        stops.append((s.obstacle.distance_m - margin, f"obstacle {s.obstacle.id}"))
    if s.lead_vehicle is not None:
        lv = s.lead_vehicle
        sdm = float(sdm)
        headway = float(headway)
        follow = (lv.gap_m - sdm) / headway
        safe = math.sqrt(max(0.0, lv.speed_mps**2 + 2 * comfort_decel * max(0.0, lv.gap_m - sdm)))
        targets.append((max(0.0, min(follow, safe)), f"following {lv.id}"))

    need: dict[str, float] = {}  # per stop: the constant deceleration that ends exactly there
    for d, why in stops:
        if d <= STOP_TOLERANCE_M:
            # there (the last bit of speed goes gently), or past it: a stop point that moved
            # closer than the ego can honour (a person stepping nearer) is braked for at once
            targets.append((0.0, f"hold: {why}"))
            need[f"hold: {why}"] = comfort_decel if d > -STOP_TOLERANCE_M else EMERGENCY_DECEL
        else:
            # the speed that, driven for one step and then braked at the comfortable rate, ends
            # exactly at d: v*dt + v^2/(2b) = d (SUMO moves a step at the speed set for it)
            b = comfort_decel
            targets.append((b * (math.sqrt(step_s**2 + 2 * d / b) - step_s), f"stop: {why}"))
            need[f"stop: {why}"] = v * v / (2 * d)

    best = targets[0]  # the first of the lowest, as min() picks it (no key function to call)
    for t in targets:
        if t[0] < best[0]:
            best = t
    target, constraint = best
    if target >= v:
        speed = min(target, v + accel * step_s)
    elif constraint in need:
        # a stop seen too late for the comfortable profile: brake at the constant rate that still
        # ends there (just above normal.min_acc for a stop seen a little late, not a jump to the
        # profile in one step), up to the emergency limit for what truly appears late
        decel = min(max(comfort_decel, need[constraint]), max(comfort_decel, EMERGENCY_DECEL))
        speed = max(target, v - decel * step_s)
    elif constraint.startswith("following"):
        # a leader: brake as hard as needed, up to the emergency limit
        speed = max(target, v - max(comfort_decel, EMERGENCY_DECEL) * step_s)
    else:
        speed = max(target, v - comfort_decel * step_s)

    # lanes
    rank, count = s.lane_index, s.lane_count
    free_changes = prefer == "NONE"
    target_rank: int | None = None
    request_done = False
    if request in ("LEFT", "RIGHT") and not p.on_opposite and not s.in_junction:
        goal = mem.request_target
        if goal is None:
            goal = rank + (1 if request == "LEFT" else -1)
        if rank == goal:
            request_done, goal = True, None  # the one change is done
        elif 0 <= goal < count:
            target_rank = goal
            free_changes = False
        # no lane on that side: the request waits (a road may widen) until its timer ends
        mem = replace(mem, request_target=goal)
    elif request == "NONE" and mem.request_target is not None:
        mem = replace(mem, request_target=None)
    # a preference never strands the ego off its route: on a lane that ends, turns off or splits
    # away ahead, the nearest lane that keeps the route is taken instead, and the command says so
    usable = p.route_ranks if p.route_ranks else tuple(range(count))
    note = None
    if (
        target_rank is None
        and not s.in_junction
        and not p.on_opposite
        and prefer in ("LEFT", "RIGHT")
    ):
        want = count - 1 if prefer == "LEFT" else 0
        goal = max(usable) if prefer == "LEFT" else min(usable)
        if goal != want:
            note = (
                f"lane_prefer {prefer} yields to the route: the {prefer.lower()}most lane leaves it "
                f"ahead, so lane {goal + 1} of {count} from the right"
            )
        if rank != goal:
            target_rank = goal
    elif target_rank is not None and target_rank not in usable:
        note = f"lane_change.request {request} waits: that lane leaves the route ahead"
        target_rank = None

    # bypass through the opposite lane
    allow_opposite = False
    if p.on_opposite:
        allow_opposite = True  # finish what was started; back in its lane it is off again
    elif (
        use_opposite
        and s.obstacle is not None
        and s.stopped_for_s >= float(stop_duration)
        and s.oncoming_gap_m is not None
        and s.oncoming_gap_m >= BYPASS_ONCOMING_GAP_M
    ):
        allow_opposite = True

    # on the opposite lane, the simulator's overtaking model drives the manoeuvre (SUMO aborts an
    # overtake whose speed it does not control)
    next_speed = None if p.on_opposite else max(0.0, speed)
    cmd = Command(
        next_speed,
        use_flag,
        free_changes,
        target_rank,
        allow_opposite,
        request_done,
        constraint,
        note,
    )
    return cmd, mem
