"""Writing a run to a Rerun recording (``.rrd``); with read.py and viewer.py the only code that calls ``rerun``.

:func:`save_rrd` turns a finished :class:`~flexsim.sim.trace.Trace` into an ``.rrd`` file in one
go, column by column (one ``send_columns`` per entity, never one ``log`` per step), with a default
layout (blueprint) stored in the file. ``rerun`` is imported inside the functions, so a run without
rerun-sdk installed still runs; only recording then fails, with a clear message.

What a recording holds (timeline ``sim_time``, a duration in seconds; no wall-clock timeline):

==================================  ===================================================  ========
entity path                         what                                                 rows
==================================  ===================================================  ========
``world/map/<kind>``                lanes by kind (road, internal, crossing, sidewalk,   static
                                    walkingarea) as strips as wide as the lane
``world/views/...``                 frames the map views look from: north up, and        static /
                                    following the ego (Transform3D)                       every step
``world/ego``                       the ego's footprint, a pentagon pointing where it    every step
                                    heads (LineStrips2D)
``world/actors/<id>``               vehicles (blue pentagons), obstacles (red            while present,
                                    rectangles), persons (orange points): the whole      then one empty row
                                    network (``Trace.road_users``, SUMO's FCD) when the
                                    run kept it, else those the ego perceived
``world/lights/<tls>``              each link's stop line, coloured by its state (needs  on change
                                    the network: ``save_rrd(..., net_file=...)``)
``world/markers/<id>``              screen-sized points for the ego, obstacles, persons  as the actor
                                    (the whole-run view, where a cone is a pixel)
``traffic_lights/<tls>``            the SUMO state string (``rrGG``) as a state lane     on change
``traffic_lights/<tls>/link_<k>``   link k's letter (r, y, G, g, ...), coloured          on change
``ads/ego/speed_mps``               ego speed (Scalars)                                  every step
``ads/ego/constraint``              what limits the ego's speed (planner), state lane    on change
``ads/ego/on_opposite``             own lane / opposite lane (bypassing), state lane     on change
``ads/params/<name>``               effective value of every catalog parameter: floats   every step /
                                    as Scalars, bools (TRUE/FALSE) and enums (LEFT, ...)  on change
                                    as state lanes (StateChange)
``perception/motion``               driving / stopped                                    on change
``perception/stop_reason``          why the ego is stopped (no row value while driving)  on change
``perception/traffic_light``        state of the next light (``red (stuck)``)            on change
``perception/lane_index``           ego lane (``lane index 1 of 3``, 0 = rightmost),      on change
                                    a state lane: a place, not a quantity
``perception/distance/<what>_m``    traffic_light, obstacle, pedestrian, lead_gap,       every step
                                    oncoming_gap (Scalars; an empty row = not perceived,
                                    which the plot shows as a gap; an infinite oncoming
                                    gap is "nobody coming" and also a gap)
``validator/events``                every event as a text log line, WARN for refused,    per event
                                    blocked and expired
==================================  ===================================================  ========

Choices: bool and enum parameters are state lanes rather than 0/1 or index plots, because a lane
labelled ``LEFT`` reads better than "1" and the viewer shows exactly when it switched; their rows
are logged at the first step and at every change (a state holds until the next one). Floats are
logged every step so the plot is a true step function. An actor that leaves gets one empty row at
the first step it is missing, which makes it vanish in the viewer; one that comes back starts
again. Positions are SUMO's: for vehicles (the ego included) and obstacles, ``x, y`` is the middle
of the front bumper and the footprint is drawn behind it along the heading; for persons it is the
centre. SUMO's y axis points north, a 2D view's points down: the two map views look from frames
that flip y (``world/views/north_up``, and ``world/views/follow/north_up`` below a frame that
follows the ego), so north is up while the logged coordinates stay SUMO's own.
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from operator import attrgetter
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from flexsim.core import catalog, conditions
from flexsim.core.errors import UserError
from flexsim.sim.network import stop_lines

if TYPE_CHECKING:
    from flexsim.sim.trace import RoadUsers, Trace
TIMELINE = "sim_time"

# Entity paths (also read by the tests and the README).
MAP = "world/map"
EGO = "world/ego"
ACTORS = "world/actors"
LIGHTS = "traffic_lights"
VIEW_NORTH_UP = "world/views/north_up"  # frames the map views look from (transforms only)
VIEW_FOLLOW = "world/views/follow"
VIEW_FOLLOW_NORTH_UP = "world/views/follow/north_up"
FOLLOW_HALF_WIDTH_M = 45.0
SPEED = "ads/ego/speed_mps"
CONSTRAINT = "ads/ego/constraint"
ON_OPPOSITE = "ads/ego/on_opposite"
PARAMS = "ads/params"
PERCEPTION = "perception"
DISTANCES = "perception/distance"
EVENTS = "validator/events"
STOP_LINES = "world/lights"  # per traffic light: its links' stop lines, coloured by state
MARKERS = "world/markers"  # screen-sized marks for the whole-run view (a cone is 0.5 m)
EVENT_WRAP = 110  # characters per text-log row: the viewer cuts a row, it does not wrap it
# Float parameters plotted per unit (one axis, one unit); max_vel goes with the ego's speed.
PLOT_UNITS = ("m", "s", "m/s^2")

# Vehicle positions are SUMO's front-bumper positions (traci.vehicle.getPosition).
POSITION_IS_FRONT_BUMPER = True

COLORS = {
    "ego": (0, 200, 83),
    "vehicle": (66, 133, 244),
    "obstacle": (229, 57, 53),
    "person": (255, 152, 0),
}
MAP_COLORS = {
    "road": (70, 70, 70),
    "internal": (90, 90, 90),
    "crossing": (200, 200, 200),
    "walkingarea": (120, 110, 100),
    "sidewalk": (110, 100, 90),
}
STATE_COLORS = {  # light states, as perception names them
    "red": (229, 57, 53),
    "yellow": (251, 192, 45),
    "green": (67, 160, 71),
    "off": (120, 120, 120),
}
STOP_REASON_COLORS = {
    "red_light": STATE_COLORS["red"],
    "obstacle": (239, 108, 0),
    "pedestrian": (142, 36, 170),
    "lead_vehicle": (66, 133, 244),
    "other": STATE_COLORS["off"],
}
# SUMO link states (one letter per link of a traffic light's state string)
SUMO_LINK_LABELS = {
    "r": "r red",
    "y": "y yellow",
    "G": "G green",
    "g": "g green (yield)",
    "s": "s stop, then go",
    "u": "u red-yellow",
    "o": "o off, blinking",
    "O": "O off",
}
SUMO_LINK_COLORS = {
    "r": STATE_COLORS["red"],
    "y": STATE_COLORS["yellow"],
    "G": STATE_COLORS["green"],
    "g": (129, 199, 132),
    "s": (239, 108, 0),
    "u": (255, 112, 67),
    "o": (158, 158, 158),
    "O": STATE_COLORS["off"],
}
WARN_KINDS = frozenset({"refused", "blocked", "expired", "failed"})
DISTANCE_FIELDS = conditions.DISTANCE_OBSERVATIONS  # the distances rules and sweeps bound


class RecordingError(UserError):
    """The recording cannot be written (rerun-sdk missing, an unwritable path)."""


def _rerun() -> Any:
    try:
        import rerun as rr
    except ImportError as exc:  # pragma: no cover - the pinned install has it
        raise RecordingError(
            "recording needs rerun-sdk 0.41.0 (pip install 'rerun-sdk==0.41.0'); "
            "run without --rrd to skip recording"
        ) from exc
    return rr


# --- pure geometry and column building (no rerun) --------------------------------------------


def footprints(
    x: np.ndarray,
    y: np.ndarray,
    angle_deg: np.ndarray,
    length_m: np.ndarray,
    width_m: np.ndarray,
    *,
    nose: bool = True,
    front_bumper: bool = POSITION_IS_FRONT_BUMPER,
) -> np.ndarray:
    """Closed outlines, shape (n, 6, 2): rear-left, front-left, nose, front-right, rear-right, rear-left.

    ``angle_deg`` is SUMO's heading (0 = north, clockwise). Without ``nose`` the third point is the
    middle of the front edge, so the outline is a plain rectangle.
    """
    a = np.radians(np.asarray(angle_deg, dtype=np.float64))
    fx, fy = np.sin(a), np.cos(a)  # forward unit vector
    lx, ly = -fy, fx  # left of forward
    length = np.asarray(length_m, dtype=np.float64)
    half_w = np.asarray(width_m, dtype=np.float64) / 2.0
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    if front_bumper:
        front, rear = 0.0, -length
    else:
        front, rear = length / 2.0, -length / 2.0
    body_front = front - (np.minimum(0.25 * length, half_w) if nose else 0.0)
    # (along, across) of each corner, broadcast over n
    along = np.stack(np.broadcast_arrays(rear, body_front, front, body_front, rear, rear), axis=1)
    zero = np.zeros_like(half_w)
    across = np.stack(np.broadcast_arrays(half_w, half_w, zero, -half_w, -half_w, half_w), axis=1)
    px = x[:, None] + along * fx[:, None] + across * lx[:, None]
    py = y[:, None] + along * fy[:, None] + across * ly[:, None]
    return np.stack([px, py], axis=2)


def actor_path(actor_id: str) -> str:
    """``world/actors/<id>``, the id escaped as Rerun needs (SUMO ids may hold ``#``, ``/``, spaces)."""
    return f"{ACTORS}/{_rerun().escape_entity_path_part(actor_id)}"


def to_ns(seconds: Sequence[float] | np.ndarray) -> np.ndarray:
    """Seconds as nanosecond durations, rounded (rerun truncates floats: 4.1 s would be 4.0999...)."""
    ns = np.rint(np.asarray(seconds, dtype=np.float64) * 1e9).astype(np.int64)
    return ns.astype("timedelta64[ns]")


def change_points(values: Sequence[Any]) -> list[int]:
    """Indices where a value differs from the previous one (index 0 always included)."""
    out = []
    prev: Any = object()
    for i, v in enumerate(values):
        if i == 0 or v != prev:
            out.append(i)
        prev = v
    return out


@dataclass
class _ActorTrack:
    """One actor's rows: the steps it is present, its state at each, and the steps it vanishes."""

    id: str
    kind: str  # at first appearance (decides points or outline)
    steps: np.ndarray  # step indices where present, increasing
    kinds: list[str]  # per present step
    rows: np.ndarray  # (len(steps), 5): x, y, angle_deg, length_m, width_m

    def index_and_lengths(self, n_steps: int) -> tuple[np.ndarray, np.ndarray]:
        """Row step indices (presence plus one empty row after each stretch) and instance counts."""
        present = self.steps
        ends = present[:-1][np.diff(present) > 1]  # last step of each stretch but the final one
        gone = np.append(ends, present[-1]) + 1
        gone = gone[gone < n_steps]
        idx = np.concatenate([present, gone])
        lengths = np.concatenate([np.ones(len(present), np.int64), np.zeros(len(gone), np.int64)])
        order = np.argsort(idx, kind="stable")
        return idx[order], lengths[order]


_ACTOR_NUMBERS = attrgetter("x", "y", "angle_deg", "length_m", "width_m")
_ACTOR_DTYPE = np.dtype([(n, np.float64) for n in ("x", "y", "a", "l", "w")])


def actor_tracks(actors_per_step: Sequence[Sequence[Any]]) -> dict[str, _ActorTrack]:
    """Regroup per-step actor tuples by actor id (first-seen order), vectorised."""
    flat = [a for step in actors_per_step for a in step]
    if not flat:
        return {}
    step = np.repeat(np.arange(len(actors_per_step)), [len(s) for s in actors_per_step])
    ids = list(map(attrgetter("id"), flat))
    kinds = list(map(attrgetter("kind"), flat))
    nums = np.fromiter(map(_ACTOR_NUMBERS, flat), dtype=_ACTOR_DTYPE, count=len(flat))
    nums = nums.view(np.float64).reshape(len(flat), 5)
    first: dict[str, int] = {}
    code = np.fromiter((first.setdefault(i, len(first)) for i in ids), np.int64, count=len(ids))
    perm = np.argsort(code, kind="stable")  # by actor, steps stay in order
    bounds = np.searchsorted(code[perm], np.arange(len(first) + 1))
    tracks: dict[str, _ActorTrack] = {}
    for aid, c in first.items():
        sel = perm[bounds[c] : bounds[c + 1]]
        k = [kinds[j] for j in sel]
        tracks[aid] = _ActorTrack(aid, k[0], step[sel], k, nums[sel])
    return tracks


def road_user_tracks(users: RoadUsers, n_steps: int) -> dict[str, _ActorTrack]:
    """The whole network's road users (SUMO's FCD, already columns) as tracks, by actor id in
    first-seen order; rows past ``n_steps`` (a trace cut short) are left out."""
    keep = users.step < n_steps
    code, step = users.code[keep], users.step[keep]
    if not len(code):
        return {}
    nums = np.stack(
        [
            users.x[keep],
            users.y[keep],
            users.angle_deg[keep],
            users.length_m[code],
            users.width_m[code],
        ],
        axis=1,
    )
    perm = np.argsort(code, kind="stable")  # by actor, steps stay in order
    bounds = np.searchsorted(code[perm], np.arange(len(users.ids) + 1))
    tracks: dict[str, _ActorTrack] = {}
    for c in np.unique(code):  # codes are given in first-seen order (flexsim.sim.fcd)
        sel = perm[bounds[c] : bounds[c + 1]]
        kind = users.kinds[c]
        tracks[users.ids[c]] = _ActorTrack(
            users.ids[c], kind, step[sel], [kind] * len(sel), nums[sel]
        )
    return tracks


def _kind_colors(kinds: list[str]) -> np.ndarray:
    """(n, 3) uint8 colours of actor kinds (an id can switch, e.g. a vehicle parked as obstacle)."""
    distinct = set(kinds)
    if len(distinct) == 1:
        color = COLORS.get(kinds[0], COLORS["vehicle"])
        return np.tile(np.asarray(color, np.uint8), (len(kinds), 1))
    return np.asarray([COLORS.get(k, COLORS["vehicle"]) for k in kinds], np.uint8)


def _finite_or_none(v: float | None) -> float | None:
    return v if v is not None and math.isfinite(v) else None


def perception_columns(status: Sequence[Any]) -> dict[str, list[float | None]]:
    """Distances per step from VehicleStatus snapshots; None = not perceived (or no one coming)."""
    cols: dict[str, list[float | None]] = {k: [] for k in DISTANCE_FIELDS}
    for s in status:
        tl, ob, pe, le = s.traffic_light, s.obstacle, s.pedestrian, s.lead_vehicle
        cols["traffic_light_m"].append(tl.distance_m if tl else None)
        cols["obstacle_m"].append(ob.distance_m if ob else None)
        cols["pedestrian_m"].append(pe.distance_m if pe else None)
        cols["lead_gap_m"].append(le.gap_m if le else None)
        cols["oncoming_gap_m"].append(_finite_or_none(s.oncoming_gap_m))
    return cols


def _light_label(tl: Any) -> str | None:
    if tl is None:
        return None
    return f"{tl.state.value} (stuck)" if tl.stuck else tl.state.value


def _param_label(p: catalog.Param, value: Any) -> str:
    return p.format(value)


# --- the recorder ----------------------------------------------------------------------------


def map_bounds(
    trace: Trace, margin_m: float = 25.0
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """x and y ranges around where the ego went (plus a margin), or None without ego rows.

    The whole-run view is a wide strip: the y range is only as tall as the path needs (at least
    1/8 of the x range, the strip's shape), so a 600 m road fills the width instead of being a
    thin line in a square."""
    if not len(trace):
        return None
    x = np.asarray(trace.ego_x, dtype=np.float64)
    y = np.asarray(trace.ego_y, dtype=np.float64)
    cx, cy = (x.min() + x.max()) / 2, (y.min() + y.max()) / 2
    half_x = (x.max() - x.min()) / 2 + margin_m
    half_y = max((y.max() - y.min()) / 2 + margin_m, half_x / 8)
    return (cx - half_x, cx + half_x), (cy - half_y, cy + half_y)


def changed_params(trace: Trace) -> list[catalog.Param]:
    """Parameters whose effective value changed during the run (the ones worth a plot)."""
    if not len(trace.params):
        return []
    first = trace.params[0]
    return [p for p in catalog.PARAMS if any(s[p.name] != first[p.name] for s in trace.params)]


def blueprint(trace: Trace | None = None) -> Any:
    """The default layout stored in every recording (the map framed on the ego's path).

    Top: the whole run as a wide strip (markers keep obstacles and people visible at any zoom;
    labels off, they would collide). Middle left: around the ego, to scale, labelled; the lights
    per link. Middle right: speed with max_vel (m/s), perception and planner states, perceived
    distances (m), one plot per unit for the numeric parameters that changed, the discrete
    parameters. Bottom, full width: the event log (long events continue on the next row)."""
    import rerun as rr
    import rerun.blueprint as rrb

    bounds = map_bounds(trace) if trace is not None else None
    # Each map view's origin is a frame that flips y (SUMO's y points north, a 2D view's down);
    # the data stay in SUMO coordinates. Views show contents in their origin's frame.
    whole = rrb.Spatial2DView(
        name="Whole run",
        origin=VIEW_NORTH_UP,
        contents=["world/**", f"- {VIEW_FOLLOW}/**"],
        background=(30, 30, 30),
        defaults=[
            rr.LineStrips2D.from_fields(show_labels=False),
            rr.Points2D.from_fields(show_labels=False),
        ],
        visual_bounds=rrb.VisualBounds2D(x_range=bounds[0], y_range=(-bounds[1][1], -bounds[1][0]))
        if bounds
        else None,
    )
    follow = rrb.Spatial2DView(
        name="Around the ego",
        origin=VIEW_FOLLOW_NORTH_UP,
        contents=["world/**", f"- {MARKERS}/**"],
        background=(30, 30, 30),
        visual_bounds=rrb.VisualBounds2D(
            x_range=(-FOLLOW_HALF_WIDTH_M, FOLLOW_HALF_WIDTH_M),
            y_range=(-FOLLOW_HALF_WIDTH_M * 0.7, FOLLOW_HALF_WIDTH_M * 0.7),
        ),
    )
    events = rrb.TextLogView(name="Events", origin=EVENTS)
    has_lights = trace is None or any(trace.lights)
    if has_lights:
        lights = rrb.StateTimelineView(name="Traffic lights (per link)", origin=LIGHTS)
        left = rrb.Vertical(follow, lights, row_shares=[4, 1])
    else:  # no empty view
        left = follow
    changed = changed_params(trace) if trace is not None else []
    plots = [
        rrb.TimeSeriesView(
            name="Ego speed and max_vel (m/s)", contents=[SPEED, f"{PARAMS}/max_vel"]
        ),
        rrb.StateTimelineView(
            name="Perception and planner",
            contents=[f"{PERCEPTION}/**", f"- {DISTANCES}/**", CONSTRAINT, ON_OPPOSITE],
        ),
        rrb.TimeSeriesView(name="Perceived distances (m)", contents=[f"{DISTANCES}/**"]),
    ]
    for unit in PLOT_UNITS:
        mine = [p for p in changed if p.kind == "float" and p.unit == unit and p.name != "max_vel"]
        if mine:  # only what changed: a flat line tells nothing, and hides the one that moved
            plots.append(
                rrb.TimeSeriesView(
                    name=f"Parameters changed: {', '.join(p.name for p in mine)} ({unit})",
                    contents=[f"{PARAMS}/{rr.escape_entity_path_part(p.name)}" for p in mine],
                )
            )
    discrete = [p for p in catalog.PARAMS if p.kind != "float"]
    plots.append(
        rrb.StateTimelineView(
            name="Discrete parameters",
            contents=[f"{PARAMS}/{rr.escape_entity_path_part(p.name)}" for p in discrete],
        )
    )
    shares = [2, 3, 2] + [2] * (len(plots) - 4) + [3]
    return rrb.Blueprint(
        rrb.Vertical(
            whole,
            rrb.Horizontal(left, rrb.Vertical(*plots, row_shares=shares), column_shares=[3, 2]),
            events,
            row_shares=[2, 7, 2],
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
    )


class _Recorder:
    """Writes one trace into one RecordingStream; every rr call of flexsim goes through here."""

    def __init__(
        self,
        rr: Any,
        trace: Trace,
        path: Path,
        application_id: str,
        stop_lines: dict[str, list[tuple[int, np.ndarray]]] | None = None,
    ) -> None:
        self.rr = rr
        self.trace = trace
        self.stop_lines = stop_lines or {}
        self.n = len(trace)
        self.times = np.asarray(trace.time_s, dtype=np.float64)
        # the whole network when the run kept it (SUMO's FCD), else what the ego perceived
        self.tracks = (
            road_user_tracks(trace.road_users, self.n)
            if trace.road_users is not None
            else actor_tracks(trace.actors)
        )
        self.rec = rr.RecordingStream(application_id, recording_id=uuid.uuid4())
        self.rec.set_log_time_enabled(False)  # content must not depend on the wall clock
        self.rec.set_log_tick_enabled(False)
        self.rec.save(path, default_blueprint=blueprint(trace))
        self.rec.send_recording_name(f"{trace.scenario}/{trace.case}")
        self.rec.send_property(
            "flexsim",
            rr.AnyValues(
                scenario=trace.scenario, case=trace.case, ego_id=trace.ego_id, steps=self.n
            ),
        )

    # helpers

    def _time(self, idx: np.ndarray | None = None) -> Any:
        t = self.times if idx is None else self.times[idx]
        return self.rr.TimeColumn(TIMELINE, duration=to_ns(t))

    def _send(self, path: str, idx: np.ndarray | None, columns: Any) -> None:
        self.rec.send_columns(path, indexes=[self._time(idx)], columns=columns)

    def _scalars(self, path: str, values: Sequence[float | None], name: str) -> None:
        """A scalar series with gaps: a None becomes an empty row."""
        rr = self.rr
        lengths = np.fromiter((v is not None for v in values), dtype=np.int64, count=len(values))
        data = np.asarray([v for v in values if v is not None], dtype=np.float64)
        self.rec.log(path, rr.SeriesLines(names=[name]), static=True)
        self._send(path, None, rr.Scalars.columns(scalars=data).partition(lengths))

    def _states(
        self,
        path: str,
        labels: Sequence[str | None],
        palette: dict[str, tuple[int, int, int]] | None = None,
        names: dict[str, str] | None = None,
    ) -> None:
        """A state lane: rows at the first step and at every change; None = no state (a gap)."""
        rr = self.rr
        idx = np.asarray(change_points(labels), dtype=np.int64)
        if len(idx) == 0:
            return
        at = [labels[i] for i in idx]
        lengths = np.asarray([s is not None for s in at], dtype=np.int64)
        if palette:
            values = list(palette)
            self.rec.log(
                path,
                rr.StateConfiguration(
                    values=values,
                    colors=[palette[v] for v in values],
                    labels=[names.get(v, v) for v in values] if names else None,
                ),
                static=True,
            )
        self._send(
            path,
            idx,
            rr.StateChange.columns(state=[s for s in at if s is not None]).partition(lengths),
        )

    # the parts of a recording

    def map(self) -> None:
        rr = self.rr
        by_kind: dict[str, list[Any]] = {}
        for lane in self.trace.lanes:
            if len(lane.shape) >= 2:
                by_kind.setdefault(lane.kind, []).append(lane)
        # SUMO's y points north, a 2D view's down: the views look from frames that flip y.
        flip = rr.Transform3D(scale=[1.0, -1.0, 1.0])
        self.rec.log(VIEW_NORTH_UP, flip, static=True)
        self.rec.log(VIEW_FOLLOW_NORTH_UP, flip, static=True)
        for order, kind in enumerate(("walkingarea", "sidewalk", "road", "internal", "crossing")):
            lanes = by_kind.pop(kind, [])
            if lanes:
                self._map_layer(kind, lanes, float(order))
        for kind, lanes in by_kind.items():  # any kind added later
            self._map_layer(kind, lanes, 5.0)

    def _map_layer(self, kind: str, lanes: list[Any], order: float) -> None:
        rr = self.rr
        self.rec.log(
            f"{MAP}/{rr.escape_entity_path_part(kind)}",
            rr.LineStrips2D(
                [np.asarray(lane.shape, dtype=np.float64) for lane in lanes],
                # a little narrower than the lane, so lane boundaries show as dark lines
                radii=[0.45 * lane.width_m for lane in lanes],
                colors=MAP_COLORS.get(kind, (100, 100, 100)),
                labels=[lane.id for lane in lanes],
                show_labels=False,
                draw_order=order,
            ),
            static=True,
        )

    def ego(self) -> None:
        rr, t = self.rr, self.trace
        n = self.n
        strips = footprints(
            np.asarray(t.ego_x),
            np.asarray(t.ego_y),
            np.asarray(t.ego_angle_deg),
            np.full(n, t.ego_length_m),
            np.full(n, t.ego_width_m),
        )
        self._send(
            EGO,
            None,
            rr.LineStrips2D.columns(
                strips=strips,
                radii=np.full(n, 0.15),
                colors=np.tile(np.asarray(COLORS["ego"], np.uint8), (n, 1)),
                labels=[t.ego_id] * n,
                draw_order=np.full(n, 40.0),
            ),
        )
        # the frame that follows the ego (translation only: north stays up)
        xyz = np.zeros((n, 3))
        xyz[:, 0], xyz[:, 1] = t.ego_x, t.ego_y
        self._send(VIEW_FOLLOW, None, rr.Transform3D.columns(translation=xyz))
        self._scalars(SPEED, t.ego_speed_mps, "ego speed [m/s]")
        if len(t.constraints) == n:
            self._states(CONSTRAINT, t.constraints)
        if len(t.ego_on_opposite) == n:
            self._states(
                ON_OPPOSITE,
                ["opposite lane" if o else "own lane" for o in t.ego_on_opposite],
                {"own lane": STATE_COLORS["green"], "opposite lane": STATE_COLORS["yellow"]},
            )

    def actors(self) -> int:
        rr = self.rr
        tracks = self.tracks
        for tr in tracks.values():
            idx, lengths = tr.index_and_lengths(self.n)
            rows = tr.rows
            k = len(rows)
            colors = _kind_colors(tr.kinds)
            labels = [tr.id] * k
            path = actor_path(tr.id)
            if tr.kind == "person":
                cols = rr.Points2D.columns(
                    positions=rows[:, :2],
                    radii=np.maximum(rows[:, 4] / 2.0, 0.5),
                    colors=colors,
                    labels=labels,
                    draw_order=np.full(k, 35.0),
                )
            else:
                strips = footprints(
                    rows[:, 0],
                    rows[:, 1],
                    rows[:, 2],
                    rows[:, 3],
                    rows[:, 4],
                    nose=tr.kind != "obstacle",
                )
                cols = rr.LineStrips2D.columns(
                    strips=strips,
                    radii=np.full(k, 0.12),
                    colors=colors,
                    labels=labels,
                    draw_order=np.full(k, 30.0),
                )
            self._send(path, idx, cols.partition(lengths))
        return len(tracks)

    def markers(self) -> None:
        """Screen-sized marks (ui points) for the ego, obstacles and persons: the whole-run view
        shows a 600 m road, where a 0.5 m cone drawn to scale is a pixel."""
        rr, t = self.rr, self.trace
        ui = {"ego": -7.0, "obstacle": -6.0, "person": -5.0}
        self._send(
            f"{MARKERS}/ego",
            None,
            rr.Points2D.columns(
                positions=np.stack([t.ego_x, t.ego_y], axis=1),
                radii=np.full(self.n, ui["ego"]),
                colors=np.tile(np.asarray(COLORS["ego"], np.uint8), (self.n, 1)),
                draw_order=np.full(self.n, 50.0),
            ),
        )
        for tr in self.tracks.values():
            if tr.kind not in ("obstacle", "person"):
                continue
            idx, lengths = tr.index_and_lengths(self.n)
            k = len(tr.rows)
            # the marker sits in the middle of the body (positions are front bumpers)
            a = np.radians(tr.rows[:, 2])
            back = tr.rows[:, 3] / 2.0 if tr.kind == "obstacle" else 0.0
            pos = np.stack(
                [tr.rows[:, 0] - back * np.sin(a), tr.rows[:, 1] - back * np.cos(a)], axis=1
            )
            path = f"{MARKERS}/{rr.escape_entity_path_part(tr.id)}"
            cols = rr.Points2D.columns(
                positions=pos,
                radii=np.full(k, ui[tr.kind]),
                colors=_kind_colors(tr.kinds),
                draw_order=np.full(k, 45.0),
            )
            self._send(path, idx, cols.partition(lengths))

    def lights(self) -> None:
        """Per tls: the whole state string (neutral colour), and one coloured lane per link;
        on the map, each link's stop line in the colour of its state (as sumo-gui draws it)."""
        tls_ids = sorted({tls for step in self.trace.lights for tls in step})
        for tls in tls_ids:
            path = f"{LIGHTS}/{self.rr.escape_entity_path_part(tls)}"
            states = [step.get(tls) for step in self.trace.lights]
            self._states(
                path, states, {s: (96, 125, 139) for s in dict.fromkeys(s for s in states if s)}
            )
            links = max((len(s) for s in states if s), default=0)
            for k in range(links):
                letters = [s[k] if s and k < len(s) else None for s in states]
                self._states(f"{path}/link_{k:02d}", letters, SUMO_LINK_COLORS, SUMO_LINK_LABELS)
            self._stop_lines(tls, states)

    def _stop_lines(self, tls: str, states: list[str | None]) -> None:
        lines = self.stop_lines.get(tls)
        if not lines:
            return
        rr = self.rr
        idx = np.asarray([i for i in change_points(states) if states[i]], dtype=np.int64)
        if not len(idx):
            return
        segs = np.stack([seg for _, seg in lines])  # (links, 2, 2)
        strips = np.concatenate([segs] * len(idx))
        colors = np.asarray(
            [
                SUMO_LINK_COLORS.get(
                    states[i][k] if k < len(states[i]) else "O", STATE_COLORS["off"]
                )
                for i in idx
                for k, _ in lines
            ],
            np.uint8,
        )
        cols = rr.LineStrips2D.columns(
            strips=strips,
            colors=colors,
            radii=np.full(len(strips), 0.5),
            draw_order=np.full(len(strips), 20.0),
        )
        self._send(
            f"{STOP_LINES}/{rr.escape_entity_path_part(tls)}",
            idx,
            cols.partition(np.full(len(idx), len(lines), np.int64)),
        )

    def params(self) -> None:
        sets = self.trace.params
        for p in catalog.PARAMS:
            path = f"{PARAMS}/{self.rr.escape_entity_path_part(p.name)}"
            values = [s[p.name] for s in sets]
            if p.kind == "float":
                unit = "" if p.unit == "-" else f" [{p.unit}]"
                self._scalars(path, [float(v) for v in values], f"{p.name}{unit}")
            else:
                choices = ("TRUE", "FALSE") if p.kind == "bool" else p.choices
                palette = dict(zip(choices, _PALETTE, strict=False))
                self._states(path, [_param_label(p, v) for v in values], palette)

    def perception(self) -> None:
        status = self.trace.status
        self._states(
            f"{PERCEPTION}/motion",
            [s.motion.value for s in status],
            {"driving": STATE_COLORS["green"], "stopped": STATE_COLORS["red"]},
        )
        self._states(
            f"{PERCEPTION}/stop_reason",
            [s.stop_reason.value if s.stop_reason is not None else None for s in status],
            STOP_REASON_COLORS,
        )
        light_palette = {}
        for st, color in STATE_COLORS.items():
            light_palette[st] = color
            light_palette[f"{st} (stuck)"] = color
        self._states(
            f"{PERCEPTION}/traffic_light",
            [_light_label(s.traffic_light) for s in status],
            light_palette,
        )
        # a lane is a place, not a quantity: a state lane, not a line on the metres axis
        self._states(
            f"{PERCEPTION}/lane_index",
            [
                f"lane index {s.lane_index} of {s.lane_count}"
                + (" (rightmost)" if s.lane_index == 0 else "")
                for s in status
            ],
        )
        for name, values in perception_columns(status).items():
            self._scalars(f"{DISTANCES}/{name}", values, name)

    def events(self, note: str | None = None) -> None:
        rr = self.rr
        evs = self.trace.events
        times = [e.time_s for e in evs]
        texts = [event_text(e) for e in evs]
        levels = ["WARN" if e.kind in WARN_KINDS else "INFO" for e in evs]
        if note:  # at the last recorded step
            times.append(self.trace.time_s[-1] if len(self.trace) else 0.0)
            texts.append(note)
            levels.append("WARN")
        times, texts, levels = wrap_rows(times, texts, levels)
        if not times:
            return
        self.rec.send_columns(
            EVENTS,
            indexes=[rr.TimeColumn(TIMELINE, duration=to_ns(times))],
            columns=rr.TextLog.columns(text=texts, level=levels),
        )

    def close(self) -> None:
        self.rec.flush()
        self.rec.disconnect()


# Distinct colours for the choices of bool and enum parameters (TRUE first, then FALSE; NONE first).
_PALETTE = (
    (67, 160, 71),
    (229, 57, 53),
    (66, 133, 244),
    (251, 192, 45),
    (142, 36, 170),
)


def wrap_rows(
    times: list[float], texts: list[str], levels: list[str], width: int = EVENT_WRAP
) -> tuple[list[float], list[str], list[str]]:
    """Long texts continued on further rows at the same time (the viewer cuts, never wraps)."""
    import textwrap

    out_t, out_x, out_l = [], [], []
    for t, x, lv in zip(times, texts, levels, strict=True):
        parts = textwrap.wrap(x, width=width, subsequent_indent="    ", break_long_words=True) or [
            x
        ]
        out_t += [t] * len(parts)
        out_x += parts
        out_l += [lv] * len(parts)
    return out_t, out_x, out_l


def event_text(e: Any) -> str:
    """The text log line of one event: ``applied: max_vel: 13.89 m/s -> 8 m/s ...``."""
    if e.text:
        return f"{e.kind}: {e.text}"
    return f"{e.kind}: {e.param}" if e.param else e.kind


_STEP_COLUMNS = (
    "time_s",
    "ego_x",
    "ego_y",
    "ego_angle_deg",
    "ego_speed_mps",
    "status",
    "params",
    "actors",
    "lights",
)
_OPTIONAL_STEP_COLUMNS = ("ego_lane", "constraints", "ego_on_opposite")  # may be left empty


def aligned(trace: Trace) -> tuple[Trace, str | None]:
    """``trace`` with every per-step column cut to the shortest one, and a note when it had to be.

    The loop appends a step's columns one after the other; a run that fails in the middle of that
    leaves them ragged. Its recording matters most, so the recorder keeps the complete steps and
    says so in the event log rather than refusing.
    """
    import dataclasses

    names = [*_STEP_COLUMNS, *(c for c in _OPTIONAL_STEP_COLUMNS if len(getattr(trace, c)))]
    lengths = {c: len(getattr(trace, c)) for c in names}
    n = min(lengths.values())
    if all(v == n for v in lengths.values()):
        return trace, None
    longer = {c: v for c, v in lengths.items() if v != n}
    cut = dataclasses.replace(trace, **{c: list(getattr(trace, c))[:n] for c in names})
    return cut, f"recorder: trace columns were ragged, recorded the {n} complete steps ({longer})"


def save_rrd(
    trace: Trace,
    path: str | Path,
    *,
    application_id: str = "flexsim",
    net_file: str | Path | None = None,
) -> Path:
    """Record ``trace`` into the ``.rrd`` file ``path`` (overwritten) and return the path.

    Everything goes out as columns at the end of the run, one ``send_columns`` per entity; the
    default layout (:func:`blueprint`) is stored in the file. With ``net_file`` (the run's
    ``.net.xml``) the traffic lights' stop lines are drawn on the map in their states' colours.
    """
    rr = _rerun()
    trace, note = aligned(trace)
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RecordingError(f"cannot create the folder of {str(path)!r}: {exc}") from exc
    lines = stop_lines(net_file) if net_file is not None and any(trace.lights) else None
    rec = _Recorder(rr, trace, path, application_id, lines)
    try:
        rec.map()
        if len(trace):
            rec.ego()
            rec.actors()
            rec.markers()
            rec.lights()
            rec.params()
            rec.perception()
        rec.events("; ".join(n for n in (note, trace.record_note) if n) or None)
    finally:
        rec.close()
    return path


def save_rrd_rows(trace: Trace, path: str | Path, *, application_id: str = "flexsim") -> Path:
    """Reference only: the per-step part of :func:`save_rrd` logged row by row (``rr.log`` per step).

    Not used by runs. It exists so that the benchmark can measure what columns save, and so that
    a test can check the columnar rows equal the obvious row-by-row ones. It writes the ego,
    its speed, the actors and the float parameters to the same entity paths.
    """
    rr = _rerun()
    trace, _ = aligned(trace)
    path = Path(path)
    rec = rr.RecordingStream(application_id, recording_id=uuid.uuid4())
    rec.set_log_time_enabled(False)
    rec.set_log_tick_enabled(False)
    rec.save(path)
    floats = [p for p in catalog.PARAMS if p.kind == "float"]
    present: set[str] = set()
    for i in range(len(trace)):
        rec.set_time(TIMELINE, duration=to_ns([trace.time_s[i]])[0])
        ego = footprints(
            np.asarray([trace.ego_x[i]]),
            np.asarray([trace.ego_y[i]]),
            np.asarray([trace.ego_angle_deg[i]]),
            np.asarray([trace.ego_length_m]),
            np.asarray([trace.ego_width_m]),
        )
        rec.log(
            EGO,
            rr.LineStrips2D(
                ego, radii=0.15, colors=COLORS["ego"], labels=[trace.ego_id], draw_order=40.0
            ),
        )
        rec.log(SPEED, rr.Scalars(trace.ego_speed_mps[i]))
        now: set[str] = set()
        for a in trace.actors[i]:
            ap = actor_path(a.id)
            now.add(ap)
            color = COLORS.get(a.kind, COLORS["vehicle"])
            if a.kind == "person":
                rec.log(
                    ap,
                    rr.Points2D(
                        [[a.x, a.y]],
                        radii=max(a.width_m / 2.0, 0.5),
                        colors=color,
                        labels=[a.id],
                        draw_order=35.0,
                    ),
                )
            else:
                strip = footprints(
                    np.asarray([a.x]),
                    np.asarray([a.y]),
                    np.asarray([a.angle_deg]),
                    np.asarray([a.length_m]),
                    np.asarray([a.width_m]),
                    nose=a.kind != "obstacle",
                )
                rec.log(
                    ap,
                    rr.LineStrips2D(
                        strip, radii=0.12, colors=color, labels=[a.id], draw_order=30.0
                    ),
                )
        for gone in sorted(present - now):
            rec.log(gone, rr.Clear(recursive=False))
        present = now
        for p in floats:
            rec.log(f"{PARAMS}/{p.name}", rr.Scalars(float(trace.params[i][p.name])))
    rec.flush()
    rec.disconnect()
    return path
