"""Each catalog parameter has a real, observable effect in SUMO, with values other than the
cases' own (a stop margin of 2 m and 5 m, max_vel 8 m/s, lane_prefer RIGHT, ...)."""

from __future__ import annotations

import statistics

import pytest

from flexsim.core import autoir
from flexsim.core.submission import Submission
from flexsim.harness import metrics


def program(param, value, timer=60.0):
    return (autoir.action(param, value, timer=timer),)


@pytest.mark.parametrize("margin", [2.0, 5.0])
def test_stop_margin_sets_the_gap_to_a_pedestrian(run_case, margin):
    r = run_case("pedestrian", "native", params={"stop_margin": margin})
    assert metrics.measure(r, "stop_gap_m", {"to": "pedestrian"}).value == pytest.approx(
        margin, abs=0.3
    )


@pytest.mark.parametrize("margin", [2.0, 5.0])
def test_stop_margin_sets_the_gap_to_a_static_obstacle(run_case, margin):
    r = run_case("cone", "native", params={"stop_margin": margin})
    assert metrics.measure(r, "stop_gap_m", {"to": "obstacle"}).value == pytest.approx(
        margin, abs=0.3
    )


def test_max_vel_caps_the_speed(run_case):
    r = run_case("left_lane", "native", params={"max_vel": 8.0})
    assert max(r.trace.ego_speed_mps) <= 8.0 + 0.01
    assert max(r.trace.ego_speed_mps) > 7.5  # and it does reach it
    free = run_case("left_lane", "native")
    assert max(free.trace.ego_speed_mps) > 13.0


@pytest.mark.parametrize("acc", [0.5, 2.0])
def test_max_acc_limits_the_acceleration(run_case, acc):
    r = run_case("cone", "native", params={"normal.max_acc": acc})
    t, v = r.trace.time_s, r.trace.ego_speed_mps
    accels = [(v[i] - v[i - 1]) / (t[i] - t[i - 1]) for i in range(1, len(v))]
    assert max(accels) <= acc + 0.01
    assert max(accels) >= acc - 0.05


@pytest.mark.parametrize("min_acc", [-0.5, -2.0])
def test_min_acc_sets_the_braking_for_a_planned_stop(run_case, min_acc):
    # a stop seen from afar (the red light 240 m ahead) is braked for at the comfortable rate
    r = run_case("broken_light", "native", params={"normal.min_acc": min_acc})
    hardest = metrics.measure(r, "hardest_decel_mps2", {}).value
    assert hardest == pytest.approx(-min_acc, abs=0.05)
    assert metrics.measure(r, "stop_gap_m", {"to": "light"}).value == pytest.approx(1.0, abs=0.5)


@pytest.mark.parametrize("margin, headway", [(4.0, 2.0), (10.0, 1.0)])
def test_following_gap_is_margin_plus_speed_times_idling_time(run_case, margin, headway):
    # KEEP: the ego stays behind the slow vehicle in its lane and follows it
    r = run_case(
        "left_lane",
        "native",
        params={
            "lane_prefer": "KEEP",
            "common.safe_distance_margin": margin,
            "common.idling_time": headway,
        },
    )
    errors = [
        s.lead_vehicle.gap_m - (margin + s.speed_mps * headway)
        for s in r.trace.status
        if s.time_s > 40 and s.lead_vehicle is not None
    ]
    assert len(errors) > 100
    assert abs(statistics.median(errors)) < 0.1 * (margin + 9.0 * headway)


def test_keep_makes_no_discretionary_lane_changes(run_case):
    assert metrics.measure(run_case("left_lane", "native"), "lane_changes", {}).value >= 1
    assert (
        metrics.measure(
            run_case("left_lane", "native", params={"lane_prefer": "KEEP"}), "lane_changes", {}
        ).value
        == 0
    )


@pytest.mark.parametrize("case, rightmost_lane", [("native", "AB_0"), ("native_lefthand", "AB_2")])
def test_lane_prefer_right_is_relative_to_the_travel_direction(run_case, case, rightmost_lane):
    r = run_case("left_lane", case, params={"lane_prefer": "RIGHT"})
    lanes = [lane for t, lane in zip(r.trace.time_s, r.trace.ego_lane) if t > 10]
    assert lanes and all(lane == rightmost_lane for lane in lanes)


def test_lane_change_request_changes_once_then_returns_to_none(run_case):
    r = run_case(
        "left_lane",
        "native",
        params={"lane_prefer": "KEEP"},
        submissions=[Submission(20.0, program("lane_change.request", "LEFT", timer=30), "test")],
        validator=None,
    )
    before = next(s.lane_index for s in r.trace.status if s.time_s >= 19.9)
    done = next(e for e in r.events if e.kind == "rolled_back" and e.param == "lane_change.request")
    assert done.data["why"] == "lane change done" and done.time_s < 30
    after = [s.lane_index for s in r.trace.status if s.time_s > done.time_s + 1]
    assert set(after) == {before + 1}  # exactly one change, and KEEP holds it there


def test_use_flag_false_passes_the_red_but_still_yields_to_dense_cross_traffic(tmp_path):
    # the same junction with 900 veh/h each way: passing the red, the ego must wait for a gap
    import shutil

    from flexsim.harness import loop, scenario

    folder = tmp_path / "broken_light"
    shutil.copytree(scenario.scenarios_dir() / "broken_light", folder)
    routes = folder / "routes.rou.xml"
    routes.write_text(routes.read_text().replace('vehsPerHour="250"', 'vehsPerHour="900"'))
    sc = scenario.load(folder)
    r = loop.run(sc, sc.case("native"), params={"use_flag": False}, validator=None)
    stopped_at_line = [
        s
        for s in r.trace.status
        if s.speed_mps < 0.1 and s.traffic_light is not None and s.traffic_light.distance_m < 2.0
    ]
    assert len(stopped_at_line) * 0.1 > 2.0, "never waited for the cross traffic"
    assert r.red_light_runs and r.collisions == []
    assert metrics.measure(r, "reached_edge", {"edge": "JE"}).value is True


@pytest.mark.parametrize("duration", [0.0, 6.0])
def test_stop_duration_sets_the_wait_before_a_bypass(run_case, duration):
    r = run_case("cone", "native", params={"use_opposite_lane": True, "stop_duration": duration})
    wait = metrics.measure(r, "wait_before_bypass_s", {}).value
    assert wait is not None and wait >= duration
    assert metrics.measure(r, "passed_obstacle", {}).value is True and r.collisions == []
