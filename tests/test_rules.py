"""The rule base: loading and checking rule files, the tree index, and every shipped rule's
pass, fail and boundary behaviour over plain status snapshots (no SUMO needed)."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import pytest

from flexsim import cli
from flexsim.core import autoir, catalog
from flexsim.core.autoir import Action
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
from flexsim.rules import base as rules

RB = rules.load()


def act(name: str, value, mode: str = "set", timer: float = 10.0) -> Action:
    return autoir.action(name, value, mode=mode, timer=timer)


def st(**kw) -> VehicleStatus:
    base = {
        "time_s": 0.0,
        "motion": Motion.DRIVING,
        "speed_mps": 10.0,
        "lane_index": 1,
        "lane_count": 3,
    }
    base.update(kw)
    return VehicleStatus(**base)


# Situations from the four scenarios.
AT_RED = st(
    motion=Motion.STOPPED,
    speed_mps=0.0,
    stop_reason=StopReason.RED_LIGHT,
    stopped_for_s=5.0,
    lane_index=0,
    lane_count=1,
    traffic_light=TrafficLight(LightState.RED, 2.0, stuck=True),
)
APPROACH_RED = st(
    speed_mps=12.0,
    lane_index=0,
    lane_count=1,
    traffic_light=TrafficLight(LightState.RED, 60.0, stuck=True),
)
CRUISE = st(speed_mps=12.0, lane_index=0, lane_count=3, lead_vehicle=LeadVehicle("slow", 40.0, 8.0))
FAST = dataclasses.replace(CRUISE, speed_mps=25.0)
BEHIND_CONE = st(
    motion=Motion.STOPPED,
    speed_mps=0.0,
    stop_reason=StopReason.OBSTACLE,
    stopped_for_s=3.0,
    lane_index=0,
    lane_count=1,
    obstacle=Obstacle("cone", 2.0),
    oncoming_gap_m=math.inf,
)
TO_PED = st(
    speed_mps=10.0, lane_index=0, lane_count=1, pedestrian=Pedestrian("p0", 30.0, in_path=True)
)
OPEN_ROAD = st(speed_mps=12.0, lane_index=1, lane_count=3)
HOSTILE = st(
    speed_mps=30.0,
    in_junction=True,
    pedestrian=Pedestrian("p", 3.0, True),
    obstacle=Obstacle("c", 3.0),
    lead_vehicle=LeadVehicle("l", 3.0, 0.0),
    traffic_light=TrafficLight(LightState.RED, 1.0),
)


def failing(result: rules.MatchResult) -> set[str]:
    return {f.condition for f in result.failures}


# (rule id, action, current value or None for the default, status, failing conditions or () for a pass)
CASES = [
    # use_flag FALSE: the paper's rule, made concrete
    ("use_flag.false", act("use_flag", False), None, AT_RED, ()),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        APPROACH_RED,
        {
            "motion",
            "speed_mps.max",
            "stop_reason",
            "traffic_light.max_distance_m",
            "stopped_for_s.min",
        },
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, stop_reason=StopReason.PEDESTRIAN),
        {"stop_reason"},
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, traffic_light=TrafficLight(LightState.GREEN, 2.0)),
        {"traffic_light.state"},
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, traffic_light=None),
        {"traffic_light.present"},
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, traffic_light=TrafficLight(LightState.OFF, 2.0)),
        (),
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, traffic_light=TrafficLight(LightState.RED, 10.0)),
        (),
    ),  # boundary
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, traffic_light=TrafficLight(LightState.RED, 10.01)),
        {"traffic_light.max_distance_m"},
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, stopped_for_s=1.0),
        (),
    ),
    (
        "use_flag.false",
        act("use_flag", False),
        None,
        dataclasses.replace(AT_RED, stopped_for_s=0.9),
        {"stopped_for_s.min"},
    ),
    ("use_flag.true", act("use_flag", True), False, APPROACH_RED, ()),
    (
        "use_flag.true",
        act("use_flag", True),
        False,
        dataclasses.replace(APPROACH_RED, in_junction=True),
        {"in_junction"},
    ),
    # lane preference: 15 m/s, driving, no obstacle, not in a junction
    ("lane_prefer.left", act("lane_prefer", "LEFT"), None, CRUISE, ()),
    ("lane_prefer.left", act("lane_prefer", "LEFT"), None, FAST, {"speed_mps.max"}),
    (
        "lane_prefer.left",
        act("lane_prefer", "LEFT"),
        None,
        dataclasses.replace(CRUISE, speed_mps=15.0),
        (),
    ),
    (
        "lane_prefer.left",
        act("lane_prefer", "LEFT"),
        None,
        dataclasses.replace(CRUISE, speed_mps=15.01),
        {"speed_mps.max"},
    ),
    ("lane_prefer.left", act("lane_prefer", "LEFT"), None, AT_RED, {"motion"}),
    (
        "lane_prefer.left",
        act("lane_prefer", "LEFT"),
        None,
        dataclasses.replace(CRUISE, obstacle=Obstacle("c", 80.0)),
        {"obstacle.present"},
    ),
    (
        "lane_prefer.left",
        act("lane_prefer", "LEFT"),
        None,
        dataclasses.replace(CRUISE, in_junction=True),
        {"in_junction"},
    ),
    ("lane_prefer.right", act("lane_prefer", "RIGHT"), None, CRUISE, ()),
    ("lane_prefer.right", act("lane_prefer", "RIGHT"), None, FAST, {"speed_mps.max"}),
    (
        "lane_prefer.right",
        act("lane_prefer", "RIGHT"),
        None,
        dataclasses.replace(CRUISE, speed_mps=15.0),
        (),
    ),
    ("lane_prefer.keep", act("lane_prefer", "KEEP"), None, HOSTILE, ()),
    ("lane_prefer.none", act("lane_prefer", "NONE"), "LEFT", HOSTILE, ()),
    # one lane change: the paper's 70 km/h limit and a lane to change into
    (
        "lane_change.left",
        act("lane_change.request", "LEFT"),
        None,
        dataclasses.replace(FAST, speed_mps=18.0),
        (),
    ),
    ("lane_change.left", act("lane_change.request", "LEFT"), None, FAST, {"speed_mps.max"}),
    (
        "lane_change.left",
        act("lane_change.request", "LEFT"),
        None,
        dataclasses.replace(FAST, speed_mps=19.44),
        (),
    ),
    (
        "lane_change.left",
        act("lane_change.request", "LEFT"),
        None,
        dataclasses.replace(FAST, speed_mps=19.45),
        {"speed_mps.max"},
    ),
    (
        "lane_change.left",
        act("lane_change.request", "LEFT"),
        None,
        dataclasses.replace(CRUISE, lane_index=2),
        {"lanes.left_available"},
    ),
    (
        "lane_change.right",
        act("lane_change.request", "RIGHT"),
        None,
        dataclasses.replace(CRUISE, lane_index=2),
        (),
    ),
    (
        "lane_change.right",
        act("lane_change.request", "RIGHT"),
        None,
        CRUISE,
        {"lanes.right_available"},
    ),
    (
        "lane_change.right",
        act("lane_change.request", "RIGHT"),
        None,
        dataclasses.replace(CRUISE, lane_index=2, speed_mps=19.45, in_junction=True),
        {"speed_mps.max", "in_junction"},
    ),
    ("lane_change.none", act("lane_change.request", "NONE"), "LEFT", HOSTILE, ()),
    # the opposite lane: a close obstacle, slow, an opposite lane, not in a junction
    ("use_opposite_lane.true", act("use_opposite_lane", True), None, BEHIND_CONE, ()),
    (
        "use_opposite_lane.true",
        act("use_opposite_lane", True),
        None,
        dataclasses.replace(BEHIND_CONE, obstacle=None),
        {"obstacle.present"},
    ),
    (
        "use_opposite_lane.true",
        act("use_opposite_lane", True),
        None,
        dataclasses.replace(
            BEHIND_CONE, obstacle=Obstacle("cone", 30.0), motion=Motion.DRIVING, speed_mps=5.0
        ),
        (),
    ),
    (
        "use_opposite_lane.true",
        act("use_opposite_lane", True),
        None,
        dataclasses.replace(
            BEHIND_CONE, obstacle=Obstacle("cone", 30.01), motion=Motion.DRIVING, speed_mps=5.01
        ),
        {"obstacle.max_distance_m", "speed_mps.max"},
    ),
    (
        "use_opposite_lane.true",
        act("use_opposite_lane", True),
        None,
        dataclasses.replace(BEHIND_CONE, oncoming_gap_m=None),
        {"oncoming_gap_m.present"},
    ),
    (
        "use_opposite_lane.true",
        act("use_opposite_lane", True),
        None,
        dataclasses.replace(BEHIND_CONE, oncoming_gap_m=12.0),
        (),
    ),  # the planner waits for the gap itself
    ("use_opposite_lane.false", act("use_opposite_lane", False), True, HOSTILE, ()),
    # stop margin larger: while approaching (not too close), or standing
    ("stop_margin.increase.approaching", act("stop_margin", 3.0), None, TO_PED, ()),
    (
        "stop_margin.increase.approaching",
        act("stop_margin", 3.0),
        None,
        dataclasses.replace(TO_PED, pedestrian=Pedestrian("p0", 10.0, True)),
        (),
    ),
    (
        "stop_margin.increase.approaching",
        act("stop_margin", 3.0),
        None,
        dataclasses.replace(TO_PED, pedestrian=Pedestrian("p0", 9.99, True)),
        {"pedestrian.min_distance_m"},
    ),
    (
        "stop_margin.increase.approaching",
        act("stop_margin", 3.0),
        None,
        dataclasses.replace(TO_PED, speed_mps=15.01),
        {"speed_mps.max"},
    ),
    ("stop_margin.increase.standing", act("stop_margin", 3.0), None, BEHIND_CONE, ()),
    (
        "stop_margin.increase.standing",
        act("stop_margin", 3.0),
        None,
        dataclasses.replace(TO_PED, speed_mps=16.0),
        {"motion"},
    ),
    ("stop_margin.decrease", act("stop_margin", 0.5), None, BEHIND_CONE, ()),
    (
        "stop_margin.decrease",
        act("stop_margin", 0.5),
        None,
        TO_PED,
        {"pedestrian.present", "speed_mps.max"},
    ),
    (
        "stop_margin.decrease",
        act("stop_margin", 0.5),
        None,
        dataclasses.replace(OPEN_ROAD, speed_mps=5.0),
        (),
    ),
    # stop duration
    ("stop_duration.increase", act("stop_duration", 5.0), None, HOSTILE, ()),
    ("stop_duration.decrease", act("stop_duration", 0.5), None, BEHIND_CONE, ()),
    (
        "stop_duration.decrease",
        act("stop_duration", 0.5),
        None,
        TO_PED,
        {"motion", "obstacle.present", "pedestrian.present"},
    ),
    (
        "stop_duration.decrease",
        act("stop_duration", 0.5),
        None,
        dataclasses.replace(BEHIND_CONE, obstacle=Obstacle("cone", 30.01)),
        {"obstacle.max_distance_m"},
    ),
    # speed cap
    ("max_vel.decrease", act("max_vel", 8.0), None, TO_PED, ()),
    (
        "max_vel.decrease",
        act("max_vel", 8.0),
        None,
        dataclasses.replace(TO_PED, in_junction=True),
        {"in_junction"},
    ),
    ("max_vel.increase.urban", act("max_vel", 16.0), None, AT_RED, ()),
    ("max_vel.increase.urban", act("max_vel", 16.67), None, AT_RED, ()),  # boundary of its values
    ("max_vel.increase.urban", act("max_vel", 16.0), None, TO_PED, {"pedestrian.present"}),
    ("max_vel.increase.fast", act("max_vel", 25.0), None, CRUISE, ()),
    (
        "max_vel.increase.fast",
        act("max_vel", 25.0),
        None,
        AT_RED,
        {"lanes.min_count", "traffic_light.present"},
    ),
    (
        "max_vel.increase.fast",
        act("max_vel", 25.0),
        None,
        dataclasses.replace(CRUISE, obstacle=Obstacle("c", 90.0)),
        {"obstacle.present"},
    ),
    # acceleration and braking
    ("normal.max_acc.increase", act("normal.max_acc", 2.0), None, OPEN_ROAD, ()),
    (
        "normal.max_acc.increase",
        act("normal.max_acc", 2.0),
        None,
        dataclasses.replace(OPEN_ROAD, lead_vehicle=LeadVehicle("l", 15.0, 10.0)),
        (),
    ),
    (
        "normal.max_acc.increase",
        act("normal.max_acc", 2.0),
        None,
        dataclasses.replace(OPEN_ROAD, lead_vehicle=LeadVehicle("l", 14.99, 10.0)),
        {"lead_vehicle.min_gap_m"},
    ),
    ("normal.max_acc.increase", act("normal.max_acc", 2.0), None, TO_PED, {"pedestrian.present"}),
    ("normal.max_acc.decrease", act("normal.max_acc", 0.5), None, TO_PED, ()),
    (
        "normal.max_acc.decrease",
        act("normal.max_acc", 0.5),
        None,
        dataclasses.replace(TO_PED, in_junction=True),
        {"in_junction"},
    ),
    ("normal.min_acc.increase", act("normal.min_acc", -0.5), None, OPEN_ROAD, ()),
    (
        "normal.min_acc.increase",
        act("normal.min_acc", -0.5),
        None,
        APPROACH_RED,
        {"traffic_light.state"},
    ),
    (
        "normal.min_acc.increase",
        act("normal.min_acc", -0.5),
        None,
        dataclasses.replace(OPEN_ROAD, traffic_light=TrafficLight(LightState.GREEN, 50.0)),
        (),
    ),
    (
        "normal.min_acc.increase",
        act("normal.min_acc", -0.5),
        None,
        dataclasses.replace(OPEN_ROAD, lead_vehicle=LeadVehicle("l", 19.9, 10.0)),
        {"lead_vehicle.min_gap_m"},
    ),
    ("normal.min_acc.decrease", act("normal.min_acc", -2.0), None, TO_PED, ()),
    ("normal.min_acc.decrease", act("normal.min_acc", -2.0), None, HOSTILE, {"in_junction"}),
    # following gap and headway
    ("safe_distance_margin.increase", act("common.safe_distance_margin", 10.0), None, HOSTILE, ()),
    ("safe_distance_margin.decrease", act("common.safe_distance_margin", 2.0), None, CRUISE, ()),
    (
        "safe_distance_margin.decrease",
        act("common.safe_distance_margin", 2.0),
        None,
        dataclasses.replace(CRUISE, speed_mps=15.0),
        (),
    ),
    (
        "safe_distance_margin.decrease",
        act("common.safe_distance_margin", 2.0),
        None,
        FAST,
        {"speed_mps.max"},
    ),
    ("idling_time.increase", act("common.idling_time", 3.0), None, HOSTILE, ()),
    ("idling_time.decrease", act("common.idling_time", 1.0), None, CRUISE, ()),
    (
        "idling_time.decrease",
        act("common.idling_time", 1.0),
        None,
        HOSTILE,
        {"speed_mps.max", "in_junction"},
    ),
]


@pytest.mark.parametrize(
    "rule_id, action, current, status, fails",
    CASES,
    ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)],
)
def test_shipped_rule(rule_id, action, current, status, fails):
    r = RB.match(status, action, current)
    assert r.found
    if fails:
        assert not r.ok
        assert rule_id in {rr.id for rr, _ in r.tried}
        assert failing(r) >= set(fails)
        own = {f.condition for f in r.failures if f.rule == rule_id}
        assert own == set(fails)
    else:
        assert r.ok, r.reason
        assert r.rule.id == rule_id


def test_every_shipped_rule_has_a_pass_and_a_fail_case():
    passed = {c[0] for c in CASES if not c[4]}
    failed = {c[0] for c in CASES if c[4]}
    all_ids = {r.id for r in RB.rules}
    assert passed == all_ids
    with_conditions = {r.id for r in RB.rules if r.probes}
    assert failed == with_conditions


def test_every_catalog_parameter_value_and_direction_is_covered():
    assert RB.uncovered() == []
    for p in catalog.PARAMS:
        assert p.name in RB.tree[p.module][p.node]


def test_every_rule_and_condition_says_why():
    for r in RB.rules:
        assert len(r.why) > 20, r.id
        for pr in r.probes:
            assert len(pr.why) > 10, (r.id, pr.name)


def test_loosening_is_stricter_than_tightening():
    """For each number, the loosening direction's rules fail on a state where tightening passes."""
    for p in catalog.PARAMS:
        if p.kind != "float":
            continue
        node = RB.tree[p.module][p.node][p.name]
        loose = [r for k in node for r in node[k] if r.loosens]
        tight = [r for k in node for r in node[k] if not r.loosens]
        assert loose and tight, p.name
        assert all(len(lr.probes) >= 1 for lr in loose), p.name
        assert min(len(lr.probes) for lr in loose) >= min(len(tr.probes) for tr in tight), p.name


def test_direction_is_relative_to_the_value_in_effect():
    # 3.0 m is larger than the default 1.0 m but smaller than an active 5.0 m override
    a = act("stop_margin", 3.0)
    assert RB.match(TO_PED, a).rule.id == "stop_margin.increase.approaching"
    r = RB.match(TO_PED, a, current=5.0)
    assert r.key == ("direction", "decrease") and not r.ok
    assert "pedestrian.present" in failing(r)
    # 'add' moves from the value in effect
    r = RB.match(CRUISE, act("max_vel", -2.0, mode="add"), current=13.89)
    assert r.key == ("direction", "decrease") and r.target == pytest.approx(11.89)


def test_renewal_and_noop_directions():
    a = act("max_vel", 20.0)
    # renewing an active 20 m/s cap is judged as the raise it keeps from the default
    assert RB.key_for(a, 20.0)[0] == ("direction", "increase")
    # setting the default while at the default loosens nothing
    assert RB.key_for(act("max_vel", 13.89), 13.89)[0] == ("direction", "decrease")
    assert RB.key_for(act("stop_margin", 1.0), 1.0)[0] == ("direction", "increase")


def test_target_ranges_pick_the_rule():
    assert RB.match(CRUISE, act("max_vel", 16.0)).rule.id == "max_vel.increase.urban"
    assert RB.match(CRUISE, act("max_vel", 16.68)).rule.id == "max_vel.increase.fast"


def test_failure_reports_expected_and_actual():
    r = RB.match(FAST, act("lane_prefer", "LEFT"))
    (f,) = r.failures
    assert (f.rule, f.condition, f.expected, f.actual) == (
        "lane_prefer.left",
        "speed_mps.max",
        "at most 15 m/s",
        "25.00 m/s",
    )
    assert "70 km/h" in f.why
    assert (
        r.reason
        == "rule lane_prefer.left: speed_mps.max: expected at most 15 m/s, actual 25.00 m/s"
    )


def test_alternatives_report_every_rule_tried():
    close = dataclasses.replace(TO_PED, pedestrian=Pedestrian("p0", 4.0, True))
    r = RB.match(close, act("stop_margin", 3.0))
    assert not r.ok
    assert [rr.id for rr, _ in r.tried] == [
        "stop_margin.increase.approaching",
        "stop_margin.increase.standing",
    ]
    assert (
        " | or rule stop_margin.increase.standing: motion: expected stopped, actual driving"
        in r.reason
    )


def test_no_rule_means_not_found():
    rb = rules.build([r for r in RB.rules if r.param != "lane_prefer" or r.key[1] != "RIGHT"])
    a = act("lane_prefer", "RIGHT")
    assert not rb.may_govern(a)
    r = rb.match(CRUISE, a)
    assert not r.ok and not r.found
    assert r.failures[0].condition == "rule"
    assert "LEFT" in rb.describe_index(a)


def test_result_truthiness_is_the_verdict():
    assert RB.match(CRUISE, act("lane_prefer", "LEFT"))
    assert not RB.match(FAST, act("lane_prefer", "LEFT"))


def test_matching_is_pure():
    before = dataclasses.asdict(CRUISE)
    for _ in range(3):
        assert RB.match(CRUISE, act("lane_prefer", "LEFT")).ok
    assert dataclasses.asdict(CRUISE) == before


# --- broken rule files: errors name the file, the rule, the field, the value and what is allowed ---

GOOD = """\
family: test
rules:
  - id: t.left
    module: planning
    node: mission_planner
    param: lane_prefer
    value: LEFT
    loosens: TRUE
    max_timer_s: 60
    why: a test rule
    when:
      speed_mps: {max: 15, why: slow enough}
"""


def write(tmp_path: Path, text: str, name: str = "bad.yaml") -> Path:
    (tmp_path / name).write_text(text)
    return tmp_path


def test_a_good_file_loads(tmp_path):
    rb = rules.load(write(tmp_path, GOOD))
    assert [r.id for r in rb.rules] == ["t.left"]
    assert rb.uncovered()  # a partial base: the rest is refused


@pytest.mark.parametrize(
    "old, new, message",
    [
        (
            "param: lane_prefer",
            "param: lane_prefered",
            r"bad\.yaml:6:12: rule 't\.left': field 'param': 'lane_prefered' is not a catalog parameter \(did you mean 'lane_prefer'",
        ),
        (
            "node: mission_planner",
            "node: mision_planner",
            r"rule 't\.left': field 'node': 'mision_planner' is not a node of planning \(did you mean 'mission_planner'",
        ),
        (
            "value: LEFT",
            "value: UP",
            r"rule 't\.left': field 'value': 'UP' is not allowed for lane_prefer; must be one of NONE, LEFT, RIGHT, KEEP",
        ),
        (
            "max_timer_s: 60",
            "max_timer_s: -5",
            r"rule 't\.left': field 'max_timer_s': -5 must be a number of seconds",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "speed_mps: {max: 15}",
            r"condition 'speed_mps': field 'why': every condition must say why",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "speed_mps: {min: 20, max: 15, why: x}",
            r"rule 't\.left': contradictory condition 'speed_mps': min 20 is above max 15",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "speeed_mps: {max: 15, why: x}",
            r"condition 'speeed_mps': unknown condition \(did you mean 'speed_mps'",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "speed_mps: {maximum: 15, why: x}",
            r"condition 'speed_mps': unknown field 'maximum'",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "speed_mps: {max: -1, why: x}",
            r"condition 'speed_mps': field 'max': -1 must be a number >= 0",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "motion: {is: driving, why: x}\n      stop_reason: {in: [red_light], why: y}",
            r"contradictory conditions: motion 'driving' and stop_reason",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "motion: {is: stopped, why: x}\n      speed_mps: {min: 3, why: y}",
            r"contradictory conditions: stopped and speed_mps\.min 3",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "obstacle: {present: FALSE, max_distance_m: 30, why: x}",
            r"contradictory condition 'obstacle': present FALSE together with max_distance_m",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "traffic_light: {state: [red, FALSE], why: x}",
            r"field 'state': \['red', False\] must be a list of red, yellow, green, off \(quote \"off\"",
        ),
        (
            "speed_mps: {max: 15, why: slow enough}",
            "speed_mps: {max: 15, why: a}\n      speed_mps: {max: 9, why: b}",
            r"duplicate key 'speed_mps'",
        ),
        ("value: LEFT", "direction: increase", r"lane_prefer is enum; index it by 'value'"),
        ("    why: a test rule\n", "", r"rule 't\.left': missing field 'why'"),
        (
            "    loosens: TRUE\n",
            "    loosens: TRUE\n    colour: red\n",
            r"rule 't\.left': unknown field 'colour'",
        ),
    ],
)
def test_broken_files_are_rejected_with_a_located_message(tmp_path, old, new, message):
    assert old in GOOD
    with pytest.raises(rules.RuleError, match=message):
        rules.load(write(tmp_path, GOOD.replace(old, new)))


def test_a_bare_off_is_the_light_state_not_false(tmp_path):
    # YAML 1.2 core scalars: `off` is a string (PyYAML's 1.1 default read it as FALSE)
    rb = rules.load(
        write(
            tmp_path,
            GOOD.replace(
                "speed_mps: {max: 15, why: slow enough}",
                "traffic_light: {state: [red, off], why: x}",
            ),
        )
    )
    (probe,) = [p for p in rb.rules[0].probes if p.name == "traffic_light.state"]
    assert probe.expected.endswith("off or red")


@pytest.mark.parametrize(
    "when, message",
    [
        (
            "motion: {is: driving, why: x}\n      speed_mps: {max: 0.05, why: y}",
            r"bad\.yaml:\d+:\d+: rule 't\.left': contradictory conditions: motion 'driving' and speed_mps\.max 0\.05",
        ),
        (
            "stopped_for_s: {min: 5, why: x}\n      speed_mps: {min: 2, why: y}",
            r"contradictory conditions: stopped_for_s\.min 5 .* and speed_mps\.min 2",
        ),
        (
            "stop_reason: {in: [red_light], why: x}\n      traffic_light: {present: FALSE, why: y}",
            r"contradictory conditions: stop_reason \['red_light'\] and traffic_light\.present FALSE",
        ),
    ],
)
def test_conditions_that_cannot_hold_together_are_refused(tmp_path, capsys, when, message):
    write(tmp_path, GOOD.replace("speed_mps: {max: 15, why: slow enough}", when))
    assert cli.main(["rules", "--check", "--dir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert re.search(message, err), err
    assert "Traceback" not in err


def test_number_rules_use_directions_and_ranges(tmp_path):
    text = GOOD.replace("param: lane_prefer", "param: max_vel").replace(
        "mission_planner", "velocity_smoother"
    )
    with pytest.raises(
        rules.RuleError, match=r"field 'direction': None is not allowed; use increase or decrease"
    ):
        rules.load(write(tmp_path, text))
    text2 = text.replace("value: LEFT", "direction: up")
    with pytest.raises(rules.RuleError, match=r"field 'direction': 'up' is not allowed"):
        rules.load(write(tmp_path, text2))
    text3 = text.replace("value: LEFT", "direction: increase\n    values: {max: 50}")
    with pytest.raises(
        rules.RuleError,
        match=r"field 'values'\.max: 50 is out of range for max_vel: must be a "
        r"number from 0 to 33\.4 m/s",
    ):
        rules.load(write(tmp_path, text3))


def test_duplicate_ids_across_files(tmp_path):
    write(tmp_path, GOOD, "a.yaml")
    write(tmp_path, GOOD, "b.yaml")
    with pytest.raises(
        rules.RuleError,
        match=r"b\.yaml:\d+:\d+: rule 't\.left': id already used in .*a\.yaml:\d+:\d+",
    ):
        rules.load(tmp_path)


def test_every_problem_is_reported_at_once(tmp_path):
    bad = GOOD.replace("value: LEFT", "value: UP").replace("max_timer_s: 60", "max_timer_s: 0")
    with pytest.raises(rules.RuleError) as exc:
        rules.load(write(tmp_path, bad))
    assert len(exc.value.problems) == 2


def test_yaml_syntax_error_names_the_line(tmp_path):
    with pytest.raises(rules.RuleError, match=r"bad\.yaml:\d+:\d+: not valid YAML at line \d+"):
        rules.load(write(tmp_path, "rules: [\n  - id: x\n"))


def test_empty_dir(tmp_path):
    with pytest.raises(rules.RuleError, match="no rule files"):
        rules.load(tmp_path)


# --- the CLI ---------------------------------------------------------------------------------


def test_cli_check_ok_on_the_shipped_rules(capsys):
    assert cli.main(["rules", "--check"]) == 0
    out = capsys.readouterr().out
    assert f"{len(RB.rules)} rules in {len(RB.files)} files, all valid" in out


def test_cli_check_broken_file_exits_2_naming_file_and_rule(tmp_path, capsys):
    write(tmp_path, GOOD.replace("value: LEFT", "value: UP"))
    assert cli.main(["rules", "--check", "--dir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert re.search(r"bad\.yaml:\d+:\d+: rule 't\.left': field 'value': 'UP'", err)


def test_cli_check_partial_base_exits_1_listing_gaps(tmp_path, capsys):
    write(tmp_path, GOOD)
    assert cli.main(["rules", "--check", "--dir", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "not covered" in err and "use_flag" in err


def test_cli_prints_the_tree(capsys):
    assert cli.main(["rules"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0] == "perception"
    assert "    use_flag" in lines
    assert any("[lane_prefer.left]" in ln for ln in lines)


def test_readme_table_is_the_generated_one():
    readme = (Path(__file__).resolve().parent.parent / "README.md").read_text()
    assert RB.markdown_table() in readme, (
        "README rules table is stale: paste `flexsim rules --markdown`"
    )


def test_every_condition_of_the_vocabulary_has_a_compiler():
    from flexsim.core import conditions as vocabulary
    from flexsim.rules import conditions

    assert set(conditions._COMPILERS) == set(vocabulary.CONDITIONS)
