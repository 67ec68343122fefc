"""flexsim.record.recording: a trace recorded to .rrd and read back with rerun.chunk.RrdReader."""

from __future__ import annotations

import math
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

from flexsim.cli.main import main
from flexsim.core import catalog
from flexsim.core.catalog import ParameterSet
from flexsim.core.events import Event
from flexsim.core.status import (
    LightState,
    Motion,
    Pedestrian,
    StopReason,
    TrafficLight,
    VehicleStatus,
)
from flexsim.record import recording as record
from flexsim.sim.trace import Actor, Lane, Trace

DT = 0.1
STEPS = 300
ODD_ID = "flow.3#1"  # a SUMO-style id that needs escaping in an entity path


def t_of(i: int) -> float:
    return round(i * DT, 3)


def synthetic_trace(steps: int = STEPS) -> Trace:
    """A few hundred steps: actors coming and going, light changes, overrides, events."""
    tr = Trace(
        scenario="synthetic",
        case="demo",
        ego_id="ego",
        lanes=(
            Lane("E0_0", ((0.0, -1.6), (200.0, -1.6)), 3.2),
            Lane("E0_1", ((0.0, 1.6), (200.0, 1.6)), 3.2),
            Lane(":J1_0_0", ((100.0, -1.6), (104.0, -1.6)), 3.2, "internal"),
            Lane(":J1_c0_0", ((102.0, -8.0), (102.0, 8.0)), 4.0, "crossing"),
        ),
    )
    base = ParameterSet()
    for i in range(steps):
        t = t_of(i)
        tr.time_s.append(t)
        tr.ego_x.append(i * 0.5)
        tr.ego_y.append(-1.6)
        tr.ego_angle_deg.append(90.0)
        speed = 0.0 if 150 <= i < 180 else 5.0
        tr.ego_speed_mps.append(speed)
        tr.ego_lane.append("E0_0")
        stopped = 150 <= i < 180
        tr.status.append(
            VehicleStatus(
                time_s=t,
                motion=Motion.STOPPED if stopped else Motion.DRIVING,
                speed_mps=speed,
                stop_reason=StopReason.RED_LIGHT if stopped else None,
                lane_count=2,
                traffic_light=TrafficLight(
                    LightState.RED if i < 200 else LightState.GREEN,
                    max(100.0 - i * 0.5, 0.0),
                    stuck=i < 100,
                ),
                pedestrian=Pedestrian("ped_1", 20.0, True) if 50 <= i < 150 else None,
                oncoming_gap_m=math.inf if i < 100 else (None if i >= 250 else 40.0),
            )
        )
        changes: dict[str, object] = {}
        if 120 <= i < 220:
            changes["max_vel"] = 8.0
        if i >= 60:
            changes["use_flag"] = False
        if i >= 80:
            changes["lane_prefer"] = "LEFT"
        tr.params.append(base.with_(changes) if changes else base)
        actors = [
            Actor("veh_a", "vehicle", 50.0 + i * 0.4, 1.6, 90.0, 5.0, 1.8, 4.0),
            Actor("cone_1", "obstacle", 150.0, -1.6, 90.0, 0.5, 0.5, 0.0),
        ]
        if 50 <= i < 150:
            actors.append(
                Actor("ped_1", "person", 102.0, -5.0 + (i - 50) * 0.05, 0.0, 0.5, 0.6, 1.0)
            )
        if 100 <= i < 200 or 250 <= i < 280:  # leaves, then comes back
            actors.append(
                Actor(ODD_ID, "vehicle", 200.0 - (i - 100) * 0.8, 1.6, 270.0, 4.5, 1.8, 8.0)
            )
        tr.actors.append(tuple(actors))
        tr.lights.append({"J1": "rrGG" if i < 100 else ("GGrr" if i < 200 else "yyrr")})
    tr.events.extend(
        [
            Event(0.0, "received", "max_vel", "program from test.yaml"),
            Event(5.0, "blocked", "use_flag", "light not stuck yet"),
            Event(12.0, "applied", "max_vel", "max_vel: 13.89 m/s -> 8 m/s for 10 s"),
            Event(22.0, "rolled_back", "max_vel", "max_vel: 8 m/s -> 13.89 m/s (timer ended)"),
        ]
    )
    return tr


# --- reading back -----------------------------------------------------------------------------


class Recording:
    """The chunks of one .rrd, grouped by entity path, with rows sorted by sim_time."""

    def __init__(self, path: Path) -> None:
        self.by_entity: dict[str, list] = defaultdict(list)
        for ch in record.read_chunks(path):
            self.by_entity[ch.entity_path].append(ch)

    def entities(self) -> set[str]:
        return set(self.by_entity)

    def rows(self, entity: str, component: str) -> list[tuple[float, list]]:
        """(sim_time in s, the component's instances) for each temporal row of ``entity``."""
        out = []
        for ch in self.by_entity["/" + entity]:
            if ch.is_static:
                continue
            rb = ch.to_record_batch()
            if component not in rb.schema.names:  # e.g. a Clear
                continue
            times = rb.column(record.TIMELINE).cast("int64").to_pylist()
            for t, v in zip(times, rb.column(component).to_pylist(), strict=True):
                out.append((round(t / 1e9, 6), v))
        return sorted(out, key=lambda r: r[0])

    def static(self, entity: str, component: str) -> list:
        for ch in self.by_entity["/" + entity]:
            if ch.is_static:
                d = ch.to_record_batch().to_pydict()
                if component in d:
                    return d[component][0]
        raise KeyError(f"no static {component} on {entity}")


@pytest.fixture(scope="module")
def trace() -> Trace:
    return synthetic_trace()


@pytest.fixture(scope="module")
def rrd(tmp_path_factory, trace) -> Path:
    return record.save_rrd(trace, tmp_path_factory.mktemp("rrd") / "run.rrd")


@pytest.fixture(scope="module")
def rec(rrd) -> Recording:
    return Recording(rrd)


# --- content ----------------------------------------------------------------------------------


def test_entity_paths(rec):
    want = {
        "/world/map/road",
        "/world/map/internal",
        "/world/map/crossing",
        "/world/ego",
        "/world/actors/veh_a",
        "/world/actors/cone_1",
        "/world/actors/ped_1",
        "/world/actors/flow.3\\#1",
        "/traffic_lights/J1",
        "/ads/ego/speed_mps",
        "/perception/motion",
        "/perception/stop_reason",
        "/perception/traffic_light",
        "/perception/lane_index",
        "/validator/events",
    }
    want |= {f"/perception/distance/{f}" for f in record.DISTANCE_FIELDS}
    want |= {f"/ads/params/{p.name}" for p in catalog.PARAMS}
    assert want <= rec.entities(), sorted(want - rec.entities())


def test_one_time_point_per_step(rec, trace):
    for entity, comp in [
        ("world/ego", "LineStrips2D:strips"),
        ("ads/ego/speed_mps", "Scalars:scalars"),
        ("ads/params/max_vel", "Scalars:scalars"),
    ]:
        rows = rec.rows(entity, comp)
        assert [t for t, _ in rows] == pytest.approx(trace.time_s), entity
    assert [
        v[0] for _, v in rec.rows("ads/ego/speed_mps", "Scalars:scalars")
    ] == trace.ego_speed_mps


def test_map_is_static_once(rec, trace):
    for kind, n in [("road", 2), ("internal", 1), ("crossing", 1)]:
        chunks = rec.by_entity[f"/world/map/{kind}"]
        assert len(chunks) == 1 and chunks[0].is_static and not chunks[0].timeline_names
        strips = rec.static(f"world/map/{kind}", "LineStrips2D:strips")
        assert len(strips) == n
    assert rec.static("world/map/road", "LineStrips2D:strips")[0] == [
        [0.0, -1.6],
        [200.0, -1.6],
    ] or np.allclose(
        rec.static("world/map/road", "LineStrips2D:strips")[0], [[0.0, -1.6], [200.0, -1.6]]
    )
    assert rec.static("world/map/road", "LineStrips2D:labels") == ["E0_0", "E0_1"]


def test_float_parameter_changes_at_the_right_time(rec):
    values = dict(rec.rows("ads/params/max_vel", "Scalars:scalars"))
    assert values[t_of(119)] == [pytest.approx(13.89)]
    assert values[t_of(120)] == [pytest.approx(8.0)]
    assert values[t_of(219)] == [pytest.approx(8.0)]
    assert values[t_of(220)] == [pytest.approx(13.89)]
    # untouched parameters are recorded too, at their defaults
    margin = rec.rows("ads/params/stop_margin", "Scalars:scalars")
    assert len(margin) == STEPS and {v[0] for _, v in margin} == {1.0}


def test_bool_and_enum_parameters_are_state_lanes(rec):
    assert rec.rows("ads/params/use_flag", "StateChange:state") == [
        (0.0, ["TRUE"]),
        (t_of(60), ["FALSE"]),
    ]
    assert rec.rows("ads/params/lane_prefer", "StateChange:state") == [
        (0.0, ["NONE"]),
        (t_of(80), ["LEFT"]),
    ]
    assert rec.rows("ads/params/lane_change.request", "StateChange:state") == [(0.0, ["NONE"])]
    assert set(rec.static("ads/params/lane_prefer", "StateConfiguration:values")) == {
        "NONE",
        "LEFT",
        "RIGHT",
        "KEEP",
    }


def test_actor_present_in_some_steps_appears_and_vanishes(rec):
    rows = rec.rows("world/actors/flow.3\\#1", "LineStrips2D:strips")
    present = [t for t, v in rows if v]
    empty = [t for t, v in rows if not v]
    assert present == pytest.approx([t_of(i) for i in [*range(100, 200), *range(250, 280)]])
    assert empty == pytest.approx([t_of(200), t_of(280)])  # one empty row each time it leaves
    ped = rec.rows("world/actors/ped_1", "Points2D:positions")
    assert ped[0][0] == t_of(50) and ped[-1] == (t_of(150), [])
    assert np.allclose(ped[0][1], [[102.0, -5.0]])
    # an actor present throughout has exactly one row per step, none empty
    veh = rec.rows("world/actors/veh_a", "LineStrips2D:strips")
    assert len(veh) == STEPS and all(v for _, v in veh)


def test_kinds_have_distinct_colours(rec):
    def colour(entity, comp):
        return rec.rows(entity, comp)[0][1][0]

    c = {
        colour("world/actors/veh_a", "LineStrips2D:colors"),
        colour("world/actors/cone_1", "LineStrips2D:colors"),
        colour("world/actors/ped_1", "Points2D:colors"),
        colour("world/ego", "LineStrips2D:colors"),
    }
    assert len(c) == 4


def test_ego_footprint_points_along_the_heading(rec, trace):
    strip = np.asarray(rec.rows("world/ego", "LineStrips2D:strips")[10][1][0])
    x, y = trace.ego_x[10], trace.ego_y[10]
    assert strip.shape == (6, 2)
    assert np.allclose(strip[2], [x, y])  # the nose is the front bumper (heading east)
    assert np.allclose(strip[0], [x - trace.ego_length_m, y + trace.ego_width_m / 2])
    assert np.allclose(strip[0], strip[-1])  # closed


def test_map_views_look_from_north_up_frames(rec, trace):
    for frame in ("world/views/north_up", "world/views/follow/north_up"):
        assert rec.static(frame, "Transform3D:scale") == [pytest.approx([1.0, -1.0, 1.0])]
    follow = rec.rows("world/views/follow", "Transform3D:translation")
    assert len(follow) == STEPS
    assert follow[10][1] == [pytest.approx([trace.ego_x[10], trace.ego_y[10], 0.0])]


def test_footprints_geometry():
    s = record.footprints(
        np.array([10.0]), np.array([0.0]), np.array([0.0]), np.array([4.0]), np.array([2.0])
    )[0]
    assert np.allclose(s[2], [10.0, 0.0])  # heading north: nose at the position
    assert np.allclose(s[0], [9.0, -4.0]) and np.allclose(s[4], [11.0, -4.0])  # rear left/right
    r = record.footprints(
        np.array([0.0]),
        np.array([0.0]),
        np.array([180.0]),
        np.array([2.0]),
        np.array([2.0]),
        nose=False,
        front_bumper=False,
    )[0]
    assert np.allclose(r[2], [0.0, -1.0])  # centre position, heading south


def test_traffic_light_states_on_change(rec):
    assert rec.rows("traffic_lights/J1", "StateChange:state") == [
        (0.0, ["rrGG"]),
        (t_of(100), ["GGrr"]),
        (t_of(200), ["yyrr"]),
    ]


def test_perception(rec):
    assert rec.rows("perception/motion", "StateChange:state") == [
        (0.0, ["driving"]),
        (t_of(150), ["stopped"]),
        (t_of(180), ["driving"]),
    ]
    assert rec.rows("perception/stop_reason", "StateChange:state") == [
        (0.0, []),
        (t_of(150), ["red_light"]),
        (t_of(180), []),
    ]
    assert rec.rows("perception/traffic_light", "StateChange:state") == [
        (0.0, ["red (stuck)"]),
        (t_of(100), ["red"]),
        (t_of(200), ["green"]),
    ]
    ped = dict(rec.rows("perception/distance/pedestrian_m", "Scalars:scalars"))
    assert len(ped) == STEPS
    assert ped[t_of(49)] == [] and ped[t_of(50)] == [20.0] and ped[t_of(150)] == []
    gap = dict(rec.rows("perception/distance/oncoming_gap_m", "Scalars:scalars"))
    assert gap[t_of(0)] == [] and gap[t_of(100)] == [40.0] and gap[t_of(250)] == []
    tl = dict(rec.rows("perception/distance/traffic_light_m", "Scalars:scalars"))
    assert tl[t_of(10)] == [95.0]


def test_events_text_log(rec, trace):
    rows = rec.rows("validator/events", "TextLog:text")
    assert [t for t, _ in rows] == [0.0, 5.0, 12.0, 22.0]
    texts = [v[0] for _, v in rows]
    assert "applied: max_vel: 13.89 m/s -> 8 m/s for 10 s" in texts
    levels = dict(rec.rows("validator/events", "TextLog:level"))
    assert levels[5.0] == ["WARN"] and levels[12.0] == ["INFO"]


def test_no_wall_clock_timeline(rec):
    for chunks in rec.by_entity.values():
        for ch in chunks:
            assert set(ch.timeline_names) <= {record.TIMELINE}, ch.entity_path


def test_blueprint_stored_and_file_verifies(rrd):
    from rerun.chunk import RrdReader

    bps = RrdReader(str(rrd)).blueprints()
    assert bps and bps[0].application_id == "flexsim"
    ok, msg = record.verify(rrd)
    assert ok, msg


def test_summary(rrd):
    s = record.summarize(rrd)
    assert s.time_points == STEPS and s.ego_rows == STEPS and s.events == 4
    assert set(s.static_entities) == {
        "/world/views/north_up",
        "/world/views/follow/north_up",
        "/world/map/road",
        "/world/map/internal",
        "/world/map/crossing",
    }
    assert s.time_range_s == pytest.approx((0.0, t_of(STEPS - 1)))
    assert "/world/ego" in s.entities and "/world/map/road" in s.static_entities
    assert s.has_blueprint and s.chunks >= len(s.entities)


def test_one_chunk_per_entity_not_row_by_row(rec):
    # columns, not rows: every temporal entity arrives in a single chunk
    for entity, chunks in rec.by_entity.items():
        temporal = [c for c in chunks if not c.is_static]
        assert len(temporal) <= 1, (entity, len(temporal))


def test_empty_trace_records_the_map_only(tmp_path):
    tr = synthetic_trace(0)
    tr.lanes = synthetic_trace(1).lanes
    r = Recording(record.save_rrd(tr, tmp_path / "empty.rrd"))
    assert "/world/map/road" in r.entities() and "/world/ego" not in r.entities()


def test_ragged_trace_records_the_complete_steps_and_says_so(tmp_path):
    tr = synthetic_trace(5)
    tr.lights.pop()  # a run that failed half way through appending its last step
    tr.actors.pop()
    r = Recording(record.save_rrd(tr, tmp_path / "ragged.rrd"))
    assert len(r.rows("world/ego", "LineStrips2D:strips")) == 4
    notes = [v[0] for _, v in r.rows("validator/events", "TextLog:text") if "ragged" in v[0]]
    assert notes and "4 complete steps" in notes[0] and "'time_s': 5" in notes[0]


def test_importing_record_does_not_import_rerun():
    code = (
        "import sys, flexsim.record.recording, flexsim.cli.main; assert 'rerun' not in sys.modules"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


# --- the CLI ----------------------------------------------------------------------------------


def test_replay_check(rrd, capsys):
    assert main(["replay", str(rrd), "--check"]) == 0
    out = capsys.readouterr().out
    assert (
        "verify: ok" in out and f"{STEPS} steps" in out and "4 actors" in out and "4 events" in out
    )


def test_replay_check_truncated_file_fails(rrd, tmp_path, capsys):
    cut = tmp_path / "cut.rrd"
    data = rrd.read_bytes()
    cut.write_bytes(data[: len(data) // 2])
    assert main(["replay", str(cut), "--check"]) == 1
    assert "FAILED" in capsys.readouterr().out


def test_replay_missing_file_is_usage_error(tmp_path, capsys):
    assert main(["replay", str(tmp_path / "nope.rrd"), "--check"]) == 2
    assert "no such recording" in capsys.readouterr().err


def test_columns_equal_row_by_row_logging(rec, trace, tmp_path):
    rows = Recording(record.save_rrd_rows(trace, tmp_path / "rows.rrd"))
    for entity, comp in [
        ("world/ego", "LineStrips2D:strips"),
        ("ads/ego/speed_mps", "Scalars:scalars"),
        ("ads/params/max_vel", "Scalars:scalars"),
        ("world/actors/veh_a", "LineStrips2D:strips"),
        ("world/actors/ped_1", "Points2D:positions"),
        ("world/actors/ped_1", "Points2D:labels"),
    ]:
        a = [
            (t, v) for t, v in rec.rows(entity, comp) if v
        ]  # columns: empty row when an actor leaves
        b = rows.rows(entity, comp)  # rows: a Clear instead
        assert [t for t, _ in a] == [t for t, _ in b], entity
        for (_, va), (_, vb) in zip(a, b, strict=True):
            assert va == vb if comp.endswith("labels") else np.allclose(va, vb), entity


def test_actor_that_changes_kind_changes_colour(tmp_path):
    tr = synthetic_trace(4)
    tr.actors = [
        (Actor("v", "vehicle" if i < 2 else "obstacle", 0.0, 0.0, 0.0, 4.0, 2.0, 0.0),)
        for i in range(4)
    ]
    r = Recording(record.save_rrd(tr, tmp_path / "k.rrd"))
    colours = [tuple(v) for _, v in r.rows("world/actors/v", "LineStrips2D:colors")]
    assert colours[0] == colours[1] != colours[2] == colours[3]


def test_planner_constraint_and_opposite_lane(tmp_path):
    tr = synthetic_trace(10)
    tr.constraints = ["cruise"] * 5 + ["stop: red light"] * 5
    tr.ego_on_opposite = [False] * 8 + [True] * 2
    r = Recording(record.save_rrd(tr, tmp_path / "c.rrd"))
    assert r.rows("ads/ego/constraint", "StateChange:state") == [
        (0.0, ["cruise"]),
        (t_of(5), ["stop: red light"]),
    ]
    assert r.rows("ads/ego/on_opposite", "StateChange:state") == [
        (0.0, ["own lane"]),
        (t_of(8), ["opposite lane"]),
    ]


# --- a real run -------------------------------------------------------------------------------


def test_real_run_recorded_and_read_back(tmp_path):
    from flexsim.harness import loop, scenario

    s = scenario.get("broken_light")
    result = loop.run(s, s.case("ignore_light"), duration_s=45)
    tr = result.trace
    path = record.save_rrd(tr, tmp_path / "broken_light.rrd")
    r = Recording(path)
    ents = r.entities()
    assert {
        "/world/ego",
        "/world/map/road",
        "/ads/ego/speed_mps",
        "/validator/events",
        "/perception/traffic_light",
        "/ads/params/use_flag",
    } <= ents
    assert {f"/traffic_lights/{t}" for t in tr.lights[0]} <= ents
    actor_ids = {a.id for step in tr.actors for a in step}
    assert actor_ids and {"/" + record.actor_path(a) for a in actor_ids} <= ents
    assert len(r.rows("world/ego", "LineStrips2D:strips")) == len(tr) == result.steps
    road = [ln for ln in tr.lanes if ln.kind == "road"]
    assert len(r.static("world/map/road", "LineStrips2D:strips")) == len(road)
    # use_flag FALSE from the case's instruction at 35 s, at the step the trace has it
    first_false = next(t for t, p in zip(tr.time_s, tr.params, strict=True) if not p["use_flag"])
    assert first_false == pytest.approx(35.0, abs=0.15)
    states = r.rows("ads/params/use_flag", "StateChange:state")
    assert states[:2] == [(round(tr.time_s[0], 6), ["TRUE"]), (round(first_false, 6), ["FALSE"])]
    texts = [v[0] for _, v in r.rows("validator/events", "TextLog:text")]
    assert any(t.startswith("applied: use_flag") for t in texts)
    ok, msg = record.verify(path)
    assert ok, msg


def test_default_layout_names_its_views(rrd):
    from rerun.chunk import RrdReader

    reader = RrdReader(str(rrd))
    chunks = reader.stream(store=reader.blueprints()[0]).to_chunks()
    text = " ".join(ch.format(width=100_000) for ch in chunks)
    for view in (
        "Around the ego",
        "Whole run",
        "Ego speed and max_vel",
        "Perception and planner",
        "Traffic lights (per link)",
        "Discrete parameters",
        "Perceived distances (m)",
        "Events",
    ):
        assert view in text, view


def test_replay_check_fails_on_a_file_that_is_no_recording(tmp_path, capsys):
    from flexsim.cli.main import main

    junk = tmp_path / "junk.rrd"
    junk.write_text("not a recording\n")
    assert main(["replay", str(junk), "--check"]) == 1
    out = capsys.readouterr()
    assert "FAILED" in out.out and "Traceback" not in out.err


def _layout_text(path) -> str:
    from rerun.chunk import RrdReader

    reader = RrdReader(str(path))
    chunks = reader.stream(store=reader.blueprints()[0]).to_chunks()
    return " ".join(ch.format(width=100_000) for ch in chunks)


def test_the_changed_parameter_gets_its_own_plot_in_its_unit(tmp_path):
    """The pedestrian demo changes stop_margin: a plot in metres shows it, nothing in s or m/s^2."""
    from flexsim.harness import loop, scenario

    s = scenario.get("pedestrian")
    result = loop.run(s, s.case("larger_margin"))
    path = record.save_rrd(result.trace, tmp_path / "p.rrd", net_file=result.net_file)
    text = _layout_text(path)
    assert "Parameters changed: stop_margin (m)" in text
    assert "(s)" not in text.replace("(m/s)", "") and "(m/s^2)" not in text
    r = Recording(path)
    lanes = r.rows("perception/lane_index", "StateChange:state")
    assert lanes[0][1] == ["lane index 0 of 1 (rightmost)"]
    # the pedestrian has a screen-sized marker for the whole-run view, where it is where SUMO put it
    ped = next(a for step in result.trace.actors for a in step if a.kind == "person")
    marks = r.rows(f"world/markers/{ped.id}", "Points2D:positions")
    assert marks and any(v for _, v in marks)


def test_light_states_drawn_at_their_stop_lines(tmp_path):
    from flexsim.harness import loop, scenario

    s = scenario.get("broken_light")
    result = loop.run(s, s.case("native"), duration_s=20)
    path = record.save_rrd(result.trace, tmp_path / "b.rrd", net_file=result.net_file)
    r = Recording(path)
    tls = next(iter(result.trace.lights[0]))
    rows = r.rows(f"world/lights/{tls}", "LineStrips2D:strips")
    colors = r.rows(f"world/lights/{tls}", "LineStrips2D:colors")
    assert rows and len(rows) == len(colors)
    lines = record.stop_lines(result.net_file)[tls]
    # the ego's approach (link from the west, WJ_0) is stuck red at its stop line, all the run
    west = next(i for i, (k, _) in enumerate(lines) if k == 2)
    red = np.asarray(record.SUMO_LINK_COLORS["r"], np.uint8)
    for (_, strips), (_, cols) in zip(rows, colors, strict=True):
        assert len(strips) == len(lines)
        c = np.asarray(cols[west], np.uint32)
        assert [(int(c) >> sh) & 255 for sh in (24, 16, 8)] == list(red)
    seg = np.asarray(lines[west][1])
    ego_y = result.trace.ego_y[0]
    assert abs(seg[:, 1].mean() - ego_y) < 2.0  # across the ego's lane
    assert abs(abs(seg[0, 1] - seg[1, 1]) - 3.2) < 0.1  # as wide as the lane


def test_long_events_continue_on_the_next_row_whole(tmp_path, trace):
    import dataclasses

    long = (
        "x" * 40
        + " "
        + "because the rule use_opposite_lane.true needs speed_mps.max at most 5 m/s " * 3
    )
    tr = dataclasses.replace(trace, events=[Event(1.0, "blocked", "stop_margin", long)])
    r = Recording(record.save_rrd(tr, tmp_path / "e.rrd"))
    rows = r.rows("validator/events", "TextLog:text")
    assert len(rows) > 1 and all(t == 1.0 for t, _ in rows)
    assert all(len(v[0]) <= record.EVENT_WRAP for _, v in rows)
    joined = " ".join(v[0].strip() for _, v in rows)
    assert joined == f"blocked: {long}".strip()


def test_replay_without_a_display_says_what_works_instead(rrd, monkeypatch, capsys):
    for k in ("DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET"):
        monkeypatch.delenv(k, raising=False)
    assert main(["replay", str(rrd)]) == 2
    err = capsys.readouterr().err
    assert "no display" in err and "--check" in err and "rerun --web-viewer --bind 127.0.0.1" in err
    assert "winit" not in err and "Traceback" not in err


def test_the_viewer_listens_on_this_machine_only(rrd, tmp_path):
    """Under Xvfb (when installed): the native viewer's server is bound to 127.0.0.1."""
    import os
    import shutil
    import signal
    import time

    if not shutil.which("Xvfb") or not shutil.which("ss"):
        pytest.skip("Xvfb or ss not installed (apt-get install xvfb iproute2)")
    if (
        ":9876"
        in subprocess.run(["ss", "-ltnH"], capture_output=True, text=True, check=False).stdout
    ):
        pytest.skip("port 9876 is taken by another viewer")
    display = ":93"
    xvfb = subprocess.Popen(
        ["Xvfb", display, "-screen", "0", "800x600x24"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    viewer = None
    try:
        time.sleep(1.0)
        env = {**os.environ, "DISPLAY": display}
        code = "import sys; from flexsim.record import viewer; sys.exit(viewer.open_viewer(sys.argv[1]))"
        cmd = [sys.executable, "-c", code, str(rrd)]
        viewer = subprocess.Popen(
            cmd,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            start_new_session=True,
        )
        listening = ""
        for _ in range(40):
            time.sleep(0.5)
            listening = subprocess.run(
                ["ss", "-ltnH"], capture_output=True, text=True, check=False
            ).stdout
            if ":9876" in listening:
                break
        lines = [ln for ln in listening.splitlines() if ":9876" in ln]
        if not lines:
            pytest.skip("the viewer did not start under Xvfb on this machine")
        assert all("127.0.0.1:9876" in ln for ln in lines), lines
    finally:
        if viewer is not None:
            os.killpg(viewer.pid, signal.SIGTERM)
            viewer.wait(timeout=10)
        xvfb.terminate()
        xvfb.wait(timeout=10)


def test_a_city_recording_holds_every_road_user_while_perception_stays_bounded(tmp_path):
    from flexsim.harness import loop, scenario
    from flexsim.sim import perception

    s = scenario.get("adlershof")  # Berlin-Adlershof with its background cars and walkers
    r = loop.run(s, s.case("native"), duration_s=25, record_all=True)
    assert r.error is None, r.error
    tr = r.trace
    radius = perception.CONTEXT_RADIUS_M
    # the ego perceived what is around it only, --rrd or not
    perceived = {a.id for step in tr.actors for a in step}
    worst = max(
        math.hypot(a.x - x, a.y - y)
        for x, y, acts in zip(tr.ego_x, tr.ego_y, tr.actors, strict=True)
        for a in acts
    )
    assert worst <= radius + 5.0  # positions are read a step apart
    plain = loop.run(s, s.case("native"), duration_s=25)  # the same run, not recorded
    assert plain.trace.status == tr.status  # the ego saw and did the same
    path = record.save_rrd(tr, tmp_path / "city.rrd", net_file=r.net_file)
    rec = Recording(path)
    ego = {t: p[0] for t, p in rec.rows("world/markers/ego", "Points2D:positions")}
    far: dict[str, float] = {}  # recorded actor -> farthest it was from the ego
    kinds: dict[str, str] = {}
    for ent in sorted(e for e in rec.entities() if e.startswith("/world/actors/")):
        name = ent[1:]
        person = rec.rows(name, "Points2D:positions")
        rows = person or [(t, [s[0] for s in v]) for t, v in rec.rows(name, "LineStrips2D:strips")]
        kinds[name] = "person" if person else "vehicle"
        for t, pts in rows:
            if pts and t in ego:
                d = math.hypot(pts[0][0] - ego[t][0], pts[0][1] - ego[t][1])
                far[name] = max(far.get(name, 0.0), d)
    beyond = {n for n, d in far.items() if d > radius + 50.0}
    assert {kinds[n] for n in beyond} == {"vehicle", "person"}  # cars and walkers far away
    # some of them were never perceived at all: they come from SUMO's FCD, not from perception
    unseen = {n for n in beyond if n.removeprefix("world/actors/") not in perceived}
    assert len(unseen) > 10
    assert len(far) > 3 * len(perceived)
