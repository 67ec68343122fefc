"""Every scenario case runs on real SUMO and meets its expectations; the behaviour each case
stands for is also asserted here straight from the simulation trace, not only via the manifest."""

from __future__ import annotations

import pytest

from flexsim.core.status import Motion, StopReason
from flexsim.harness import metrics, scenario


def all_cases():
    return [(s.name, c) for s in scenario.discover().values() for c in s.cases]


@pytest.mark.parametrize("name, case", all_cases())
def test_case_meets_its_expectations_and_restores_parameters(run_case, scenarios, name, case):
    result = run_case(name, case)
    assert result.error is None
    assert result.teleports == []
    checks = [metrics.check(result, e) for e in scenarios[name].case(case).expect]
    assert checks, "a case without expectations checks nothing"
    failed = [c for c in checks if not c.passed]
    assert not failed, failed
    assert result.params_restored and result.events[-1].kind == "restored"


def test_broken_light_native_waits_at_the_stop_line_until_the_end(run_case):
    r = run_case("broken_light", "native")
    assert r.termination.value == "TIME_LIMIT" and r.trace.time_s[-1] > 89
    last = r.trace.status[-1]
    assert last.motion is Motion.STOPPED and last.stop_reason is StopReason.RED_LIGHT
    assert last.traffic_light.state.value == "red" and last.traffic_light.stuck
    assert all(not lane.startswith(":J") for lane in r.trace.ego_lane)


def test_broken_light_ignored_crosses_on_red_after_the_override_only(run_case):
    r = run_case("broken_light", "ignore_light")
    applied = next(e for e in r.events if e.kind == "applied")
    entered = next(t for t, lane in zip(r.trace.time_s, r.trace.ego_lane) if lane.startswith(":J"))
    assert entered > applied.time_s
    assert r.red_light_runs and r.collisions == []
    rolled = next(e for e in r.events if e.kind == "rolled_back")
    assert rolled.time_s == pytest.approx(applied.time_s + 20.0, abs=0.11)  # the program's timer


def test_cone_opposite_lane_bypasses_through_the_opposite_lane_and_returns(run_case):
    r = run_case("cone", "opposite_lane")
    on_opp = [t for t, o in zip(r.trace.time_s, r.trace.ego_on_opposite) if o]
    assert on_opp, "never used the opposite lane"
    assert r.trace.ego_lane[-1].startswith("AB_")  # back in its own lane
    cone_x = 300.0
    assert max(r.trace.ego_x) > cone_x + 20


def test_cone_native_never_leaves_its_lane(run_case):
    r = run_case("cone", "native")
    assert not any(r.trace.ego_on_opposite) and max(r.trace.ego_x) < 300.0


def test_pedestrian_cases_stop_at_the_margin_and_then_go_on(run_case):
    for case, margin in (("native", 1.0), ("larger_margin", 3.0)):
        r = run_case("pedestrian", case)
        gap = metrics.measure(r, "stop_gap_m", {"to": "pedestrian"}).value
        assert gap == pytest.approx(margin, abs=0.3), case
        assert metrics.measure(r, "min_gap_m", {"to": "pedestrian"}).value >= margin - 0.3
        assert r.collisions == []


def test_left_lane_lefthand_variant_resolves_leftmost_to_index_0(run_case):
    r = run_case("left_lane", "keep_left_lefthand")
    window = [lane for t, lane in zip(r.trace.time_s, r.trace.ego_lane) if 5 <= t <= 60]
    assert window and all(lane == "AB_0" for lane in window)
    r = run_case("left_lane", "keep_left")
    window = [lane for t, lane in zip(r.trace.time_s, r.trace.ego_lane) if 5 <= t <= 60]
    assert window and all(lane == "AB_2" for lane in window)
