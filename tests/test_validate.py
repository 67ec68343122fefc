"""The runtime validator (the paper's Algorithm 1) over plain snapshots and the real ledger."""

from __future__ import annotations

import dataclasses
import math

import pytest

from flexsim.core import autoir, catalog
from flexsim.core.autoir import Action
from flexsim.core.ledger import Ledger
from flexsim.core.status import (
    LightState,
    Motion,
    Obstacle,
    Pedestrian,
    StopReason,
    TrafficLight,
    VehicleStatus,
)
from flexsim.rules import base as rules
from flexsim.rules.validator import Validator

RB = rules.load()


def act(name: str, value, mode: str = "set", timer: float = 10.0) -> Action:
    return autoir.action(name, value, mode=mode, timer=timer)


def cruise(t: float, speed: float = 12.0, **kw) -> VehicleStatus:
    return VehicleStatus(
        time_s=t, motion=Motion.DRIVING, speed_mps=speed, lane_index=0, lane_count=3, **kw
    )


def at_red(t: float) -> VehicleStatus:
    return VehicleStatus(
        time_s=t,
        motion=Motion.STOPPED,
        speed_mps=0.0,
        stop_reason=StopReason.RED_LIGHT,
        stopped_for_s=5.0,
        traffic_light=TrafficLight(LightState.RED, 1.0, stuck=True),
    )


def kinds(events) -> list[str]:
    return [e.kind for e in events]


def run(v: Validator, ledger: Ledger, statuses):
    """Step through ``statuses``; returns the final validator, ledger and every event."""
    events = []
    for s in statuses:
        v, ledger, evs = v.step(s, ledger)
        events += evs
    return v, ledger, events


def test_submit_makes_actions_pending_and_is_immutable():
    v0 = Validator(RB)
    v1, evs = v0.submit((act("lane_prefer", "LEFT"),), 2.0, source="case keep_left")
    assert kinds(evs) == ["received"]
    assert evs[0].time_s == 2.0 and evs[0].data["window_until_s"] == 12.0
    assert "case keep_left" in evs[0].text
    assert v0.pending == ()
    assert [p.action.configAction for p in v1.pending] == ["LEFT"]


def test_a_match_activates_through_the_ledger_with_the_rule_named():
    v, _ = Validator(RB).submit(act("lane_prefer", "LEFT"), 0.0, source="s")
    v, ledger, evs = v.step(cruise(0.1), Ledger())
    assert kinds(evs) == ["applied"]
    assert evs[0].data["rule"] == "lane_prefer.left" and evs[0].data["source"] == "s"
    assert "[rule lane_prefer.left]" in evs[0].text
    assert ledger.effective["lane_prefer"] == "LEFT"
    assert ledger.active["lane_prefer"].until_s == pytest.approx(10.1)
    assert v.pending == ()


def test_unsafe_state_blocks_until_it_becomes_safe():
    """The `unsafe` case: lane_prefer LEFT at 25 m/s is held back, applied once at 15 m/s."""
    v, _ = Validator(RB).submit(act("lane_prefer", "LEFT"), 0.0)
    statuses = [cruise(round(0.1 * i, 1), 25.0 - i) for i in range(12)]  # 25, 24, ... 14 m/s
    v, ledger, evs = run(v, Ledger(), statuses)
    assert kinds(evs) == ["blocked", "applied"]  # one block (same reason every step), then applied
    blocked, applied = evs
    assert blocked.time_s == 0.0
    (f,) = blocked.data["failures"]
    assert (f["condition"], f["expected"], f["actual"]) == (
        "speed_mps.max",
        "at most 15 m/s",
        "25.00 m/s",
    )
    assert applied.time_s == pytest.approx(1.0)  # the first step at <= 15 m/s
    assert ledger.effective["lane_prefer"] == "LEFT"


def test_blocked_is_logged_again_only_when_the_reason_changes():
    v, _ = Validator(RB).submit(act("use_flag", False), 0.0)
    approach = [
        VehicleStatus(
            time_s=0.1 * i,
            motion=Motion.DRIVING,
            speed_mps=10.0,
            traffic_light=TrafficLight(LightState.RED, 50.0 - i),
        )
        for i in range(5)
    ]
    braked = [
        VehicleStatus(
            time_s=1.0 + 0.1 * i,
            motion=Motion.STOPPED,
            speed_mps=0.0,
            stop_reason=StopReason.RED_LIGHT,
            stopped_for_s=0.1 * i,
            traffic_light=TrafficLight(LightState.RED, 1.0),
        )
        for i in range(5)
    ]
    v, ledger, evs = run(v, Ledger(), approach + braked)
    assert kinds(evs) == ["blocked", "blocked"]
    assert {f["condition"] for f in evs[0].data["failures"]} == {
        "motion",
        "speed_mps.max",
        "stop_reason",
        "traffic_light.max_distance_m",
        "stopped_for_s.min",
    }
    assert [f["condition"] for f in evs[1].data["failures"]] == ["stopped_for_s.min"]
    assert evs[1].time_s == pytest.approx(1.0)
    # 1 s after stopping the rule holds
    v, ledger, evs = v.step(dataclasses.replace(braked[-1], time_s=2.0, stopped_for_s=1.0), ledger)
    assert kinds(evs) == ["applied"] and ledger.effective["use_flag"] is False


def test_expires_unactivated_when_the_window_ends():
    v, _ = Validator(RB, window_s=10.0).submit(act("lane_prefer", "LEFT"), 5.0)
    steps = [cruise(5.0 + 0.5 * i, 25.0) for i in range(22)]  # 5.0 .. 15.5 s, always too fast
    v, ledger, evs = run(v, Ledger(), steps)
    assert kinds(evs) == ["blocked", "expired"]
    exp = evs[1]
    assert exp.time_s == pytest.approx(15.5)  # the first step after 5 + 10 s
    assert "never activated" in exp.text and "speed_mps.max" in exp.data["last_reason"]
    assert exp.data["last_reason"].startswith("at t=15.5s: rule lane_prefer.left")
    assert v.pending == () and ledger.active == {}


def test_window_is_closed_a_match_at_its_last_instant_still_activates():
    v, _ = Validator(RB, window_s=10.0).submit(act("lane_prefer", "LEFT"), 5.0)
    _, ledger, evs = v.step(cruise(15.0), Ledger())
    assert kinds(evs) == ["applied"]
    _, ledger, evs = v.step(cruise(15.000001), Ledger())
    assert kinds(evs) == ["expired"] and ledger.active == {}  # expiry wins over a late match
    assert "its rule only held after the window" in evs[0].data["last_reason"]


def test_window_is_configurable():
    v, _ = Validator(RB, window_s=2.0).submit(act("lane_prefer", "LEFT"), 0.0)
    _, _, evs = run(v, Ledger(), [cruise(1.0, 25.0), cruise(2.5, 14.0)])
    assert kinds(evs) == ["blocked", "expired"]
    with pytest.raises(ValueError, match="more than 0 s"):
        Validator(RB, window_s=0)


def test_no_rule_means_refused_never_pending():
    rb = rules.build([r for r in RB.rules if r.id != "lane_prefer.right"])
    v, evs = Validator(rb).submit(
        (act("lane_prefer", "RIGHT"), act("lane_prefer", "KEEP")), 0.0, source="f.yaml"
    )
    assert kinds(evs) == ["received", "refused", "received"]
    refused = evs[1]
    assert refused.param == "lane_prefer" and refused.data["reason"] == "no rule"
    assert "no rule governs it" in refused.text and "= LEFT" in refused.text
    assert [p.action.configAction for p in v.pending] == ["KEEP"]


def test_no_direction_rule_at_match_time_blocks_with_that_reason():
    rb = rules.build([r for r in RB.rules if r.id != "max_vel.decrease"])
    v, evs = Validator(rb).submit(act("max_vel", 8.0), 0.0)
    assert kinds(evs) == ["received"]  # an increase from a lower value would have a rule
    v, _ledger, evs = v.step(cruise(0.1), Ledger())
    assert kinds(evs) == ["blocked"]
    assert evs[0].data["failures"][0]["condition"] == "rule"


def test_a_newer_instruction_supersedes_a_pending_one():
    v, _ = Validator(RB).submit(act("lane_prefer", "LEFT"), 0.0, source="first")
    v, evs = v.submit(act("lane_prefer", "RIGHT"), 1.0, source="second")
    assert kinds(evs) == ["received", "superseded"]
    assert evs[1].data == {"pending": True, "old_source": "first", "old_submitted_s": 0.0}
    assert [(p.action.configAction, p.source) for p in v.pending] == [("RIGHT", "second")]
    # its window is its own: from 1.0 s
    assert v.pending[0].deadline_s == 11.0


def test_a_new_instruction_on_an_active_override_is_validated_against_the_value_in_effect():
    ped = Pedestrian("p0", 30.0, in_path=True)
    v, _ = Validator(RB).submit(act("stop_margin", 5.0, timer=30), 0.0)
    v, ledger, evs = v.step(cruise(0.1, 8.0, pedestrian=ped), Ledger())
    assert kinds(evs) == ["applied"] and ledger.effective["stop_margin"] == 5.0
    # 3 m is above the default but below the 5 m in effect: a *loosening*, and a pedestrian is there
    v, _ = v.submit(act("stop_margin", 3.0, timer=30), 1.0)
    v, ledger, evs = v.step(cruise(1.1, 8.0, pedestrian=ped), ledger)
    assert kinds(evs) == ["blocked"] and evs[0].data["rule"] == "stop_margin.decrease"
    assert ledger.effective["stop_margin"] == 5.0
    stopped = VehicleStatus(
        time_s=2.0, motion=Motion.STOPPED, speed_mps=0.0, stop_reason=StopReason.OTHER
    )
    v, ledger, evs = v.step(stopped, ledger)
    assert kinds(evs) == ["superseded", "applied"]  # the ledger replaces the active override
    assert ledger.effective["stop_margin"] == 3.0
    assert (
        ledger.active["stop_margin"].backup == 1.0
    )  # rollback still goes to the pre-override value
    ledger, evs = ledger.expire(32.0)
    assert kinds(evs) == ["rolled_back"] and ledger.effective["stop_margin"] == 1.0


def test_the_rule_caps_the_timer():
    v, _ = Validator(RB).submit(act("use_flag", False, timer=600), 0.0)
    v, ledger, evs = v.step(at_red(0.5), Ledger())
    (applied,) = evs
    assert applied.data["timer_requested_s"] == 600 and applied.data["timer_cap_s"] == 60
    assert "timer capped from 600 s to 60 s" in applied.text
    assert ledger.active["use_flag"].until_s == pytest.approx(60.5)
    ledger, evs = ledger.expire(60.4)
    assert evs == []
    ledger, evs = ledger.expire(60.5)
    assert kinds(evs) == ["rolled_back"] and ledger.effective["use_flag"] is True


def test_a_timer_under_the_cap_is_kept():
    v, _ = Validator(RB).submit(act("use_flag", False, timer=20), 0.0)
    _, ledger, evs = v.step(at_red(0.5), Ledger())
    assert "timer_cap_s" not in evs[0].data and ledger.active["use_flag"].until_s == pytest.approx(
        20.5
    )


def test_several_pending_actions_are_validated_independently_in_submission_order():
    program = (act("lane_prefer", "LEFT"), act("max_vel", 8.0), act("common.idling_time", 3.0))
    v, evs = Validator(RB).submit(program, 0.0)
    assert kinds(evs) == ["received"] * 3
    v, ledger, evs = v.step(cruise(0.1, 25.0), Ledger())
    assert [(e.kind, e.param) for e in evs] == [
        ("blocked", "lane_prefer"),
        ("applied", "max_vel"),
        ("applied", "common.idling_time"),
    ]
    assert [p.param for p in v.pending] == ["lane_prefer"]
    v, ledger, evs = v.step(cruise(3.0, 8.0), ledger)
    assert [(e.kind, e.param) for e in evs] == [("applied", "lane_prefer")]
    assert ledger.effective["max_vel"] == 8.0 and ledger.effective["lane_prefer"] == "LEFT"


def test_step_with_nothing_pending_changes_nothing():
    v = Validator(RB)
    ledger = Ledger()
    v2, ledger2, evs = v.step(cruise(1.0), ledger)
    assert v2 is v and ledger2 is ledger and evs == []


def test_rollback_after_a_run_that_fails_half_way():
    """The step loop's contract: whatever happens, restore_all and finish leave nothing behind."""
    v, _ = Validator(RB).submit((act("use_flag", False, timer=30), act("lane_prefer", "LEFT")), 0.0)
    ledger = Ledger()
    events = []
    with pytest.raises(RuntimeError, match="simulated crash"):
        try:
            for i in range(1, 100):
                v, ledger, evs = v.step(at_red(0.1 * i), ledger)
                events += evs
                if i == 5:
                    raise RuntimeError("simulated crash")
        finally:
            ledger, evs = ledger.restore_all(0.5, why="run failed")
            events += evs
            v, evs = v.finish(0.5, why="run failed")
            events += evs
    assert [(e.kind, e.param) for e in events] == [
        ("applied", "use_flag"),
        ("blocked", "lane_prefer"),
        ("rolled_back", "use_flag"),
        ("expired", "lane_prefer"),
    ]
    assert ledger.effective == catalog.DEFAULTS and v.pending == ()
    assert "run failed" in events[-1].text


def test_add_mode_is_resolved_against_the_value_in_effect():
    v, _ = Validator(RB).submit(act("max_vel", -5.0, mode="add"), 0.0)
    v, ledger, evs = v.step(cruise(0.1, pedestrian=Pedestrian("p", 20.0, True)), Ledger())
    assert kinds(evs) == ["applied"] and evs[0].data["rule"] == "max_vel.decrease"
    assert ledger.effective["max_vel"] == pytest.approx(8.89)


def test_default_validator_reads_the_repository_rules():
    v = Validator.default(window_s=5.0)
    assert v.window_s == 5.0 and len(v.rulebase.rules) == len(RB.rules)


def test_use_opposite_lane_with_no_obstacle_is_held_back():
    """The cone `unsafe` case: TRUE with nothing ahead is blocked, then applied behind the cone."""
    v, _ = Validator(RB).submit(act("use_opposite_lane", True), 0.0)
    free = cruise(0.1, 10.0, oncoming_gap_m=math.inf)
    behind = VehicleStatus(
        time_s=4.0,
        motion=Motion.STOPPED,
        speed_mps=0.0,
        stop_reason=StopReason.OBSTACLE,
        obstacle=Obstacle("cone", 1.0),
        oncoming_gap_m=80.0,
    )
    v, _ledger, evs = run(v, Ledger(), [free, behind])
    assert kinds(evs) == ["blocked", "applied"]
    assert {f["condition"] for f in evs[0].data["failures"]} == {
        "obstacle.present",
        "speed_mps.max",
    }


# --- rules watched for the whole override (issue 12) -------------------------------------------


def ped_near(t: float, dist: float = 8.0, speed: float = 3.0) -> VehicleStatus:
    return VehicleStatus(
        time_s=t,
        motion=Motion.DRIVING,
        speed_mps=speed,
        lane_index=0,
        lane_count=1,
        pedestrian=Pedestrian("p", dist, True),
    )


def creeping(t: float, speed: float = 3.0) -> VehicleStatus:
    return VehicleStatus(
        time_s=t, motion=Motion.DRIVING, speed_mps=speed, lane_index=0, lane_count=1
    )


def test_a_loosening_override_is_suspended_when_its_rule_stops_holding_and_resumes():
    v, _ = Validator(RB).submit((act("stop_margin", 0.5, timer=30.0),), 0.0)
    ledger = Ledger()
    v, ledger, evs = v.step(creeping(0.1), ledger)
    assert kinds(evs) == ["applied"] and ledger.effective["stop_margin"] == 0.5
    v, ledger, evs = v.step(ped_near(5.0), ledger)
    assert kinds(evs) == ["suspended"]
    assert ledger.effective["stop_margin"] == 1.0  # the backup is what the planner obeys
    assert evs[0].data["rule"] == "stop_margin.decrease"
    assert any(f["condition"] == "pedestrian.present" for f in evs[0].data["failures"])
    v, ledger, evs = v.step(ped_near(5.1), ledger)
    assert evs == [] and ledger.effective["stop_margin"] == 1.0  # one event per change
    v, ledger, evs = v.step(creeping(12.0), ledger)
    assert kinds(evs) == ["resumed"] and ledger.effective["stop_margin"] == 0.5
    # the timer kept running while suspended: it ends at 30.1 s as it would have
    ledger, evs = ledger.expire(30.1)
    assert kinds(evs) == ["rolled_back"] and ledger.effective["stop_margin"] == 1.0


def test_a_suspended_override_that_never_holds_again_is_rolled_back_at_its_timer():
    v, _ = Validator(RB).submit((act("stop_margin", 0.5, timer=10.0),), 0.0)
    ledger = Ledger()
    v, ledger, _ = v.step(creeping(0.1), ledger)
    v, ledger, evs = v.step(ped_near(1.0), ledger)
    assert kinds(evs) == ["suspended"]
    ledger, evs = ledger.expire(10.1)
    assert kinds(evs) == ["rolled_back"] and evs[0].data["was_suspended"]
    v, ledger, evs = v.step(creeping(10.2), ledger)
    assert evs == [] and v.watching == ()


def test_tightening_overrides_are_never_watched():
    v, _ = Validator(RB).submit((act("stop_margin", 3.0, timer=30.0),), 0.0)
    ledger = Ledger()
    v, ledger, evs = v.step(creeping(0.1), ledger)
    assert kinds(evs) == ["applied"] and v.watching == ()
    # a pedestrian close by, at speed: the rule for a larger margin would not hold now
    v, ledger, evs = v.step(ped_near(2.0, speed=14.0), ledger)
    assert evs == [] and ledger.effective["stop_margin"] == 3.0


def test_a_tightening_override_ends_the_watch_of_the_loosening_one_it_supersedes():
    v, _ = Validator(RB).submit((act("stop_margin", 0.5, timer=30.0),), 0.0)
    ledger = Ledger()
    v, ledger, _ = v.step(creeping(0.1), ledger)
    v, _ = v.submit((act("stop_margin", 3.0, timer=30.0),), 1.0)
    v, ledger, evs = v.step(creeping(1.0), ledger)
    assert "applied" in kinds(evs) and v.watching == ()
    v, ledger, evs = v.step(ped_near(2.0), ledger)
    assert evs == [] and ledger.effective["stop_margin"] == 3.0


RULE = """
family: t
rules:
  - id: stop_margin.decrease
    module: planning
    node: behavior_velocity_planner_node
    param: stop_margin
    direction: decrease
    loosens: {loosens}
    max_timer_s: 60
    why: test
    when:
      pedestrian: {{present: FALSE, why: test}}
      speed_mps: {{max: 5.0, why: test}}
{watch}
"""


def test_on_fail_roll_back_ends_the_override_for_good():
    watch = "    watch: {conditions: [pedestrian], on_fail: roll_back, why: test}"
    rs, problems = rules.parse_file(RULE.format(loosens="TRUE", watch=watch), "t.yaml")
    assert problems == []
    v, _ = Validator(rules.build(rs)).submit((act("stop_margin", 0.5, timer=30.0),), 0.0)
    ledger = Ledger()
    v, ledger, _ = v.step(creeping(0.1), ledger)
    v, ledger, evs = v.step(creeping(1.0, speed=8.0), ledger)  # speed is not watched here
    assert evs == []
    v, ledger, evs = v.step(ped_near(2.0), ledger)
    assert kinds(evs) == ["rolled_back"] and not ledger.active and v.watching == ()
    v, ledger, evs = v.step(creeping(3.0), ledger)
    assert evs == [] and ledger.effective["stop_margin"] == 1.0


@pytest.mark.parametrize(
    "loosens, watch, needle",
    [
        ("FALSE", "    watch: {conditions: [], why: x}", "tightening override is never suspended"),
        ("TRUE", "    watch: {conditions: [lanes], why: x}", "'lanes' is not in the rule's 'when'"),
        (
            "TRUE",
            "    watch: {conditions: [pedestrian], on_fail: ignore, why: x}",
            "'on_fail' 'ignore'",
        ),
        ("TRUE", "    watch: {conditions: [pedestrian]}", "'why' must say why"),
    ],
)
def test_a_bad_watch_field_is_one_clear_problem(loosens, watch, needle):
    _, problems = rules.parse_file(RULE.format(loosens=loosens, watch=watch), "t.yaml")
    assert len(problems) == 1 and needle in problems[0] and "t.yaml" in problems[0]


def test_every_shipped_loosening_rule_is_watched_or_says_why_not():
    for r in RB.rules:
        assert (r.watch is not None) is r.loosens, r.id
        if r.watch is not None and not r.watch.probes:
            assert len(r.watch.why) > 40, r.id
