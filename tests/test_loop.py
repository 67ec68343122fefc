"""The step loop's guarantees: parameters always restored (also after a failure half way), one
simulation per process, networks rebuilt only when their sources change, refusals as events."""

from __future__ import annotations

import shutil

import pytest

from flexsim.core import autoir
from flexsim.core.submission import Submission
from flexsim.harness import loop, scenario
from flexsim.rules import base as rules
from flexsim.rules.validator import Validator
from flexsim.sim import network, session


def program(param, value, timer=60.0):
    return (autoir.action(param, value, timer=timer),)


def test_a_run_that_fails_half_way_restores_every_parameter(scenarios):
    sc = scenarios["cone"]

    def explode(status):
        if status.time_s >= 20.0:
            raise RuntimeError("sensor feed lost")
        return []

    r = loop.run(
        sc,
        sc.case("native"),
        on_step=explode,
        params={"max_vel": 12.0},
        submissions=[Submission(5.0, program("stop_margin", 4.0), "test")],
        validator=None,
    )
    assert r.termination is loop.Termination.ERROR and "sensor feed lost" in r.error
    assert r.trace.time_s[-1] < 20.0
    assert any(e.kind == "applied" and e.param == "stop_margin" for e in r.events)
    rolled = [e for e in r.events if e.kind == "rolled_back" and e.param == "stop_margin"]
    assert (
        rolled and rolled[0].data["why"] == "end of run" and rolled[0].time_s == pytest.approx(20.0)
    )
    assert r.params_end == r.params_start and r.params_start["max_vel"] == 12.0
    # the simulation was closed: the next run starts normally
    again = loop.run(sc, sc.case("native"), duration_s=2.0)
    assert again.termination is loop.Termination.TIME_LIMIT


def test_only_one_libsumo_simulation_per_process(scenarios):
    sc = scenarios["cone"]
    first, second = (
        session.Session(sc.net(), sc.routes, seed=1),
        session.Session(sc.net(), sc.routes, seed=1),
    )
    with first, pytest.raises(RuntimeError, match="already running"), second:
        pass


def test_network_is_cached_and_rebuilt_when_a_source_changes(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXSIM_CACHE", str(tmp_path / "cache"))
    src = tmp_path / "src"
    shutil.copytree(scenario.scenarios_dir() / "cone", src)
    sources = [src / "net.nod.xml", src / "net.edg.xml"]
    first = network.build(sources, name="cone")
    mtime = first.stat().st_mtime_ns
    assert network.build(sources, name="cone") == first and first.stat().st_mtime_ns == mtime
    (src / "net.edg.xml").write_text(
        (src / "net.edg.xml").read_text().replace('speed="13.89"', 'speed="11.11"')
    )
    second = network.build(sources, name="cone")
    assert second != first and 'speed="11.11"' in second.read_text()
    assert network.build(sources, ("--lefthand", "true"), name="cone") not in (first, second)


def test_a_program_without_a_rule_is_refused_and_never_applied(scenarios, tmp_path):
    # a rule base that governs only the traffic light: a stop_margin program has no rule
    shutil.copy(rules.DEFAULT_DIR / "traffic_light.yaml", tmp_path / "traffic_light.yaml")
    validator = Validator(rules.load(tmp_path))
    sc = scenarios["pedestrian"]
    r = loop.run(
        sc,
        sc.case("native"),
        validator=validator,
        submissions=[Submission(3.0, program("stop_margin", 3.0), "test")],
    )
    refused = [e for e in r.events if e.kind == "refused"]
    assert refused and refused[0].param == "stop_margin" and refused[0].time_s == pytest.approx(3.0)
    assert not any(e.kind == "applied" for e in r.events)
    assert all(p["stop_margin"] == 1.0 for p in r.trace.params)


def test_events_are_in_time_order_and_the_trace_columns_align(run_case):
    r = run_case("cone", "wait_then_opposite")
    times = [e.time_s for e in r.events]
    assert times == sorted(times)
    n = len(r.trace)
    assert n == r.steps and all(
        len(col) == n
        for col in (
            r.trace.ego_x,
            r.trace.ego_y,
            r.trace.status,
            r.trace.params,
            r.trace.actors,
            r.trace.lights,
            r.trace.ego_lane,
            r.trace.constraints,
            r.trace.ego_on_opposite,
        )
    )


def test_a_submission_after_the_end_is_reported_as_never_submitted(scenarios):
    sc = scenarios["pedestrian"]
    r = loop.run(
        sc, sc.case("native"), submissions=[Submission(500.0, program("stop_margin", 3.0), "late")]
    )
    late = [e for e in r.events if e.kind == "expired" and e.data.get("source") == "late"]
    assert late and "never submitted: the run ended" in late[0].text


def test_lane_change_request_with_no_lane_on_that_side_waits_and_is_not_done(scenarios):
    sc = scenarios["cone"]  # one lane each way
    r = loop.run(
        sc,
        sc.case("native"),
        duration_s=30,
        validator=None,
        submissions=[Submission(5.0, program("lane_change.request", "LEFT", timer=10), "test")],
    )
    ends = [e for e in r.events if e.kind == "rolled_back" and e.param == "lane_change.request"]
    assert [e.data["why"] for e in ends] == ["timer ended"] and ends[0].time_s == pytest.approx(
        15.0
    )
    assert not any(r.trace.ego_on_opposite)


def test_a_failed_run_says_so_then_restores_last(scenarios):
    sc = scenarios["cone"]

    def explode(status):
        if status.time_s >= 3.0:
            raise RuntimeError("sensor feed lost")
        return []

    r = loop.run(sc, sc.case("native"), on_step=explode)
    kinds = [e.kind for e in r.events]
    assert kinds[-2:] == ["failed", "restored"] and r.params_restored


def test_a_smaller_stop_margin_applied_before_the_pedestrian_appears_is_suspended(scenarios):
    # issue 12: stop_margin 0.5 at 0 s was applied (no one in sight), kept its 60 s cap and the
    # ego stopped 0.515 m from the pedestrian; the rule is now watched for the whole override
    sc = scenarios["pedestrian"]
    r = loop.run(
        sc, sc.case("native"), submissions=[Submission(0.0, program("stop_margin", 0.5, 30.0), "t")]
    )
    kinds = [e.kind for e in r.events if e.param == "stop_margin"]
    assert kinds[:3] == ["received", "applied", "suspended"]
    from flexsim.harness import metrics

    assert metrics.min_gap_m(r, "pedestrian").value >= 0.9
    assert r.params_end == r.params_start
