from __future__ import annotations

import json

import pytest

from flexsim.core import autoir
from flexsim.core.autoir import AutoIRError

PAPER = """moduleSelect: planning
nodeSelect: behavior_path_planner
paramSelect: use_opposite_lane
configAction: TRUE
timer: 10
"""


def test_paper_form_parses_and_round_trips_through_yaml_and_json():
    program = autoir.parse_text(PAPER)
    (a,) = program
    assert (a.paramSelect, a.configAction, a.configMode, a.timer) == (
        "use_opposite_lane",
        True,
        "set",
        10.0,
    )
    assert autoir.parse_text(autoir.dump_yaml(program)) == program
    assert "configAction: TRUE" in autoir.dump_yaml(program)
    assert autoir.parse_text(autoir.dump_json(program)) == program


def test_list_of_actions_with_defaults_and_case_insensitive_enums():
    program = autoir.parse_text(
        json.dumps(
            [
                {
                    "moduleSelect": "planning",
                    "nodeSelect": "mission_planner",
                    "paramSelect": "lane_prefer",
                    "configAction": "left",
                },
                {
                    "moduleSelect": "planning",
                    "nodeSelect": "velocity_smoother",
                    "paramSelect": "max_vel",
                    "configAction": -2.5,
                    "configMode": "add",
                    "timer": 120,
                },
            ]
        )
    )
    assert program[0].configAction == "LEFT" and program[0].timer == autoir.DEFAULT_TIMER_S
    assert program[1].configMode == "add" and program[1].target(5.0) == 2.5
    assert program[1].target(1.0) == 0.0  # clamped to the catalog range


@pytest.mark.parametrize(
    "change, message",
    [
        (
            {"paramSelect": "stop_margn"},
            r"paramSelect 'stop_margn' is not a catalog parameter \(did you mean 'stop_margin'",
        ),
        (
            {"moduleSelect": "planing"},
            r"moduleSelect 'planing' is not a module \(did you mean 'planning'\?\)",
        ),
        (
            {"nodeSelect": "velocity_smoother"},
            r"'stop_margin' belongs to planning/behavior_velocity_planner_node",
        ),
        (
            {"configAction": 12.0},
            r"configAction 12.0 for stop_margin: out of range: must be a number from 0.5 to 10 m",
        ),
        ({"configAction": "far"}, r"configAction 'far' for stop_margin: must be a number"),
        ({"configAction": True}, r"configAction True for stop_margin: must be a number"),
        ({"timer": 0}, r"timer 0 must be more than 0"),
        ({"timer": "long"}, r"timer 'long' must be a number of seconds"),
        ({"configMode": "mul"}, r"configMode 'mul' is not allowed; use 'set' or 'add'"),
        ({"timr": 3}, r"unknown field 'timr' \(did you mean 'timer'\?\)"),
    ],
)
def test_bad_actions_name_the_field_the_value_and_what_is_allowed(change, message):
    action = {
        "moduleSelect": "planning",
        "nodeSelect": "behavior_velocity_planner_node",
        "paramSelect": "stop_margin",
        "configAction": 3.0,
        **change,
    }
    with pytest.raises(AutoIRError, match=message):
        autoir.from_data(action)


def test_one_bad_action_rejects_the_whole_file(tmp_path):
    f = tmp_path / "two.yaml"
    f.write_text(
        "- {moduleSelect: planning, nodeSelect: behavior_path_planner, paramSelect: use_opposite_lane, configAction: TRUE}\n"
        "- {moduleSelect: planning, nodeSelect: mission_planner, paramSelect: lane_prefer, configAction: UP}\n"
    )
    with pytest.raises(
        AutoIRError,
        match=r"action 2: configAction 'UP' for lane_prefer: must be one of NONE, LEFT, RIGHT, KEEP",
    ) as exc:
        autoir.load(f)
    assert str(f) in str(exc.value) and "action 1" not in str(exc.value)


def test_bool_forms_and_bad_files(tmp_path):
    assert autoir.parse_text(PAPER.replace("TRUE", "false"))[0].configAction is False
    with pytest.raises(AutoIRError, match="must be TRUE or FALSE"):
        autoir.parse_text(PAPER.replace("TRUE", "maybe"))
    with pytest.raises(AutoIRError, match="file not found"):
        autoir.load(tmp_path / "missing.yaml")
    with pytest.raises(AutoIRError, match="not valid YAML or JSON at line"):
        autoir.parse_text("moduleSelect: [planning\n")
    with pytest.raises(AutoIRError, match="the program is empty"):
        autoir.parse_text("")
