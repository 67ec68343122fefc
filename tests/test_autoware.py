"""`flexsim autoware`: AutoIR -> the commands a real Autoware.Universe takes, and their undo.

The expected node paths and parameter names below are written out by hand from
the Autoware sources, not read from autoware_map.yaml, so a wrong
edit of the mapping fails here. The generated shell script is run against a fake `ros2`.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from flexsim import cli
from flexsim.autoware import export as autoware
from flexsim.autoware import mapping, render
from flexsim.cli.autoware import parse_current
from flexsim.core import catalog
from flexsim.core.autoir import Action, from_data
from flexsim.core.errors import UserError

BVP = "/planning/scenario_planning/lane_driving/behavior_planning/behavior_velocity_planner"
BPP = "/planning/scenario_planning/lane_driving/behavior_planning/behavior_path_planner"
OCP = "/planning/scenario_planning/lane_driving/motion_planning/obstacle_cruise_planner"
MVP = "/planning/scenario_planning/lane_driving/motion_planning/motion_velocity_planner"
VS = "/planning/scenario_planning/velocity_smoother"

# catalog name -> (version -> (real node path, real parameter, kind)) for `ros2 param set` ones
PARAM_SET = {
    "stop_margin": {
        v: (BVP, "crosswalk.stop_position.stop_distance_from_object_preferred", "reload")
        for v in ("0.39", "head")
    },
    "stop_duration": {
        "0.39": (BVP, "stop_line.stop_duration_sec", "reload"),
        "head": (BVP, "stop_line.required_stop_duration_sec", "reload"),
    },
    "max_vel": {v: (VS, "max_vel", "live") for v in ("0.39", "head")},
    "normal.max_acc": {v: (VS, "normal.max_acc", "live") for v in ("0.39", "head")},
    "normal.min_acc": {v: (VS, "normal.min_acc", "live") for v in ("0.39", "head")},
    "common.safe_distance_margin": {
        "0.39": (OCP, "common.safe_distance_margin", "live"),
        "head": (MVP, "obstacle_cruise.cruise_planning.safe_distance_margin", "reload"),
    },
    "common.idling_time": {
        "0.39": (OCP, "common.idling_time", "live"),
        "head": (MVP, "obstacle_cruise.cruise_planning.idling_time", "reload"),
    },
    "use_opposite_lane": {v: (BPP, "avoidance.use_lane_type", "restart") for v in ("0.39", "head")},
}
PLUGIN = {
    "stop_margin": "autoware::behavior_velocity_planner::CrosswalkModulePlugin",
    "stop_duration": "autoware::behavior_velocity_planner::StopLineModulePlugin",
    "common.safe_distance_margin": "autoware::motion_velocity_planner::ObstacleCruiseModule",
    "common.idling_time": "autoware::motion_velocity_planner::ObstacleCruiseModule",
}
TRAFFIC_LIGHT_PLUGIN = "autoware::behavior_velocity_planner::TrafficLightModulePlugin"


def act(name: str, value, mode: str = "set", timer: float = 10.0) -> Action:
    p = catalog.BY_NAME[name]
    return from_data(
        {
            "moduleSelect": p.module,
            "nodeSelect": p.node,
            "paramSelect": name,
            "configAction": value,
            "configMode": mode,
            "timer": timer,
        }
    )[0]


def step(name: str, value, version: str = "0.39", mode: str = "set", current=None, timer=10.0):
    return autoware.export((act(name, value, mode, timer),), version, current).steps[0]


def texts(cmds) -> list[str]:
    return [c.text for c in cmds]


def every_action() -> list[Action]:
    out = []
    for p in catalog.PARAMS:
        if p.kind == "bool":
            out += [act(p.name, True), act(p.name, False)]
        elif p.kind == "enum":
            out += [act(p.name, c) for c in p.choices]
        else:
            out += [act(p.name, p.default), act(p.name, 0.1, "add")]
    return out


# --- the mapping -----------------------------------------------------------------------------


def test_every_catalog_parameter_has_a_mapping_for_every_version():
    data = mapping.mapping()
    assert set(data["params"]) == set(catalog.BY_NAME)
    assert set(PARAM_SET) | {"use_flag", "lane_prefer", "lane_change.request"} == set(
        catalog.BY_NAME
    )


@pytest.mark.parametrize("version", mapping.VERSIONS)
@pytest.mark.parametrize("name", sorted(PARAM_SET))
def test_param_set_names_the_real_node_path_and_parameter(name, version):
    node, param, kind = PARAM_SET[name][version]
    p = catalog.BY_NAME[name]
    value = True if p.kind == "bool" else p.default
    s = step(name, value, version)
    assert s.kind == kind
    assert s.target.startswith(f"{node} {param} ")
    assert f"ros2 param get {node} {param} " in s.read[0].text  # the previous value is read live
    assert texts(s.verify) == [f"ros2 param get {node} {param}"]
    if kind == "restart":  # `ros2 param set` would be a no-op: an operator relaunches instead
        assert all(c.operator for c in s.apply + s.restore)
        assert "relaunch" in s.apply[0].text and "$PREV_1" in s.restore[0].text
        return
    assert s.apply[0].text.startswith(f"ros2 param set {node} {param} ")
    assert s.restore[0].text == f'ros2 param set {node} {param} "$PREV_1"'
    if kind == "reload":  # set, then unload and load the plugin that read it, both ways
        for seq in (s.apply, s.restore):
            assert "/service/unload_plugin" in seq[1].text and "/service/load_plugin" in seq[2].text
            assert all(f"plugin_name: '{PLUGIN[name]}'" in c.text for c in seq[1:])
            assert seq[1].text.startswith(f"ros2 service call {node}/service/unload_plugin ")
        assert len(s.check) == 2 and all("ros2 service type" in c.text for c in s.check)
    else:
        assert len(s.apply) == 1 and len(s.restore) == 1


def test_service_types_follow_the_version():
    old = step("stop_margin", 2.0, "0.39")
    new = step("stop_margin", 2.0, "head")
    assert "autoware_behavior_velocity_planner/srv/UnloadPlugin" in old.apply[1].text
    assert "autoware_internal_planning_msgs/srv/UnloadPlugin" in new.apply[1].text
    assert "autoware_internal_planning_msgs/srv/LoadPlugin" in new.apply[2].text


def test_every_step_says_what_is_exact_and_what_is_approximate():
    for version in mapping.VERSIONS:
        for a in every_action():
            s = autoware.export((a,), version).steps[0]
            assert s.exact, a
            assert s.fidelity == ("approximate" if s.approximate else "exact")
            assert s.notes[0] == mapping.KIND_MEANING[s.kind]
    assert step("max_vel", 5.0).fidelity == "exact"
    assert step("use_flag", False).fidelity == "approximate"
    assert any(
        "no traffic_light_classifier_node/use_flag" in x
        for x in step("use_flag", False).approximate
    )


def test_not_live_parameters_say_that_a_set_alone_changes_nothing():
    for name in ("stop_margin", "stop_duration", "use_opposite_lane"):
        notes = " ".join(step(name, True if name == "use_opposite_lane" else 2.0).notes)
        assert "nothing" in notes and ("unload" in notes or "relaunch" in notes)


# --- values ----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "value, text",
    [
        (True, "true"),
        (False, "false"),
        (3, "3.0"),
        (3.0, "3.0"),
        (13.889, "13.889"),
        (-0.5, "-0.5"),
        (0, "0.0"),
        (-0.0, "0.0"),
        (0.000001, "0.000001"),
        (1 / 3, "0.333333"),
        ("opposite_direction_lane", "opposite_direction_lane"),
    ],
)
def test_values_are_formatted_as_ros2_reads_them(value, text):
    assert autoware.ros_value(value) == text


def test_a_whole_number_is_sent_as_a_double():
    s = step("stop_margin", 3)  # `3` would be an integer to ros2 and rejected for a double
    assert s.apply[0].text.endswith(" 3.0")


def test_bool_maps_to_the_real_string_values():
    assert step("use_opposite_lane", True).value == "opposite_direction_lane"
    off = step("use_opposite_lane", False)
    assert off.value == "same_direction_lane"
    assert any(x.startswith("FALSE -> same_direction_lane") for x in off.approximate)


def test_add_is_resolved_against_a_given_current_value_and_clamped():
    s = step("max_vel", -2.5, mode="add", current={"max_vel": 4.17})
    assert s.apply[0].text == f"ros2 param set {VS} max_vel 1.67"
    low = step("max_vel", -2.5, mode="add", current={"max_vel": 1.0})
    assert low.apply[0].text == f"ros2 param set {VS} max_vel 0.0"  # the catalog's lower bound
    assert low.restore[0].text == f'ros2 param set {VS} max_vel "$PREV_1"'  # the live value


def test_add_without_a_current_value_is_a_read_modify_write(tmp_path):
    s = step("max_vel", -2.5, mode="add")
    assert s.apply[0].text == f'ros2 param set {VS} max_vel "$NEW_1"'
    awk = s.read[1].text
    assert awk.startswith("NEW_1=$(awk")
    for prev, new in (("4.17", "1.670000"), ("1.0", "0.000000"), ("40.0", "33.400000")):
        out = subprocess.run(
            ["bash", "-c", f'PREV_1={prev}; {awk}; printf %s "$NEW_1"'],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        assert out == new


# --- enums and switches ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "value, rtc, module",
    [
        ("LEFT", "external_request_lane_change_left", 15),
        ("RIGHT", "external_request_lane_change_right", 16),
    ],
)
def test_lane_prefer_side_keeps_approving_the_external_lane_change_request(value, rtc, module):
    s = step("lane_prefer", value, timer=30)
    assert s.kind == "request" and s.fidelity == "approximate"
    assert any("preferred primitive" in x for x in s.approximate)
    (line,) = texts(s.apply)
    assert f"/planning/cooperate_status/{rtc} " in line
    assert (
        f"ros2 service call /planning/cooperate_commands/{rtc} tier4_rtc_msgs/srv/CooperateCommands"
        in line
    )
    assert f"module: {{type: {module}}}, command: {{type: 1}}" in line
    assert "SECONDS + 30" in line and "break" not in line
    assert texts(s.restore) == ['kill "${LOOP_1:-}" 2>/dev/null || true']


def test_lane_change_request_approves_once():
    s = step("lane_change.request", "LEFT")
    assert "break" in s.apply[0].text and "module: {type: 15}" in s.apply[0].text
    assert step("lane_change.request", "NONE").apply == ()


def test_lane_prefer_keep_puts_lane_changes_under_operator_approval_and_back():
    s = step("lane_prefer", "KEEP")
    assert texts(s.apply) == [
        f"ros2 service call /planning/enable_auto_mode/{n} tier4_rtc_msgs/srv/AutoMode '{{enable: false}}'"
        for n in ("lane_change_left", "lane_change_right")
    ]
    assert all("{enable: true}" in c for c in texts(s.restore))
    assert any(x.startswith("KEEP:") for x in s.approximate)


def test_lane_prefer_none_sends_nothing():
    s = step("lane_prefer", "NONE")
    assert s.apply == () and s.restore == ()
    assert any("nothing to send" in n for n in s.notes)


def test_ignoring_traffic_lights_unloads_the_module_and_restore_loads_it_if_it_ran():
    s = step("use_flag", False)
    assert s.kind == "request"
    assert texts(s.read) == [f"PREV_1=$(ros2 param get {BVP} launch_modules)"]
    (apply,) = texts(s.apply)
    assert apply == (
        f"ros2 service call {BVP}/service/unload_plugin "
        f"autoware_behavior_velocity_planner/srv/UnloadPlugin \"{{plugin_name: '{TRAFFIC_LIGHT_PLUGIN}'}}\""
    )
    (restore,) = texts(s.restore)
    assert restore.startswith(
        f'case "$PREV_1" in *{TRAFFIC_LIGHT_PLUGIN}*) ros2 service call {BVP}/service/load_plugin'
    )
    assert "/service/load_plugin" in step("use_flag", True).apply[0].text


def test_the_uuid_filter_approves_only_statuses_the_module_reports_safe():
    line = step("lane_change.request", "LEFT").apply[0].text
    code = re.search(r"python3 -c '(.*?)' \|", line).group(1)
    echo = (
        "stamp:\n  sec: 1\n  nanosec: 0\nstatuses:\n"
        "- uuid:\n    uuid:\n" + "".join(f"    - {i}\n" for i in range(16)) + "  safe: false\n"
        "- uuid:\n    uuid:\n"
        + "".join(f"    - {i + 100}\n" for i in range(16))
        + "  safe: true\n---\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], input=echo, capture_output=True, text=True, check=True
    ).stdout
    assert out.splitlines() == [json.dumps(list(range(100, 116)), separators=(",", ":"))]


def test_a_parameter_named_twice_is_refused():
    with pytest.raises(UserError, match="action 2 changes max_vel again"):
        autoware.export((act("max_vel", 5.0), act("max_vel", 6.0)))


def test_current_values_are_checked():
    assert parse_current(["max_vel=4.17"]) == {"max_vel": 4.17}
    for bad, match in (
        ("max_vel", "PARAM=VALUE"),
        ("max_vell=3", "max_vel"),
        ("max_vel=fast", "not a number"),
        ("use_flag=1", "numeric"),
    ):
        with pytest.raises(UserError, match=match):
            parse_current([bad])


# --- the shell script ------------------------------------------------------------------------


def test_operator_texts_are_safe_inside_double_quotes():
    for version in mapping.VERSIONS:
        for a in every_action():
            s = autoware.export((a,), version).steps[0]
            for c in s.apply + s.restore:
                if c.operator:
                    assert "`" not in c.text and '"' not in c.text


@pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash")
@pytest.mark.parametrize("version", mapping.VERSIONS)
def test_every_generated_script_is_valid_bash(version, tmp_path):
    for a in every_action():
        script = tmp_path / "s.sh"
        script.write_text(render.render_sh(autoware.export((a,), version)))
        r = subprocess.run(["bash", "-n", str(script)], capture_output=True, text=True, check=False)
        assert r.returncode == 0, (a, r.stderr)


def run_script(fake_ros2, tmp_path: Path, program, env_extra=None, version="0.39"):
    script = tmp_path / "apply.sh"
    script.write_text(render.render_sh(autoware.export(program, version)))
    r = subprocess.run(
        ["bash", str(script)],
        capture_output=True,
        text=True,
        env=fake_ros2.prepare(**(env_extra or {})),
        timeout=60,
        stdin=subprocess.DEVNULL,
        check=False,
    )
    return r, fake_ros2.calls()


CROSSWALK = "crosswalk.stop_position.stop_distance_from_object_preferred"


@pytest.mark.skipif(
    shutil.which("bash") is None or shutil.which("timeout") is None, reason="needs bash"
)
def test_script_applies_holds_and_restores_the_live_values(fake_ros2, tmp_path):
    program = (
        act("max_vel", -2.5, "add", timer=0.3),
        act("use_flag", False, timer=0.2),
        act("stop_margin", 3.0, timer=0.2),
        act("lane_change.request", "LEFT", timer=1.0),
    )
    r, log = run_script(fake_ros2, tmp_path, program)
    assert r.returncode == 0, r.stderr
    assert "every step restored" in r.stderr
    sets = [line for line in log if line.startswith("param set")]
    # apply (read-modify-write on the live 4.17), then restore to the live value, not a default
    assert sets == [
        f"param set {VS} max_vel 1.670000",
        f"param set {BVP} {CROSSWALK} 3.0",
        f"param set {BVP} {CROSSWALK} 4.17",
        f"param set {VS} max_vel 4.17",
    ]
    i_unload = log.index(
        f"service call {BVP}/service/unload_plugin autoware_behavior_velocity_planner/srv/"
        f"UnloadPlugin {{plugin_name: '{TRAFFIC_LIGHT_PLUGIN}'}}"
    )
    i_load = log.index(
        f"service call {BVP}/service/load_plugin autoware_behavior_velocity_planner/srv/"
        f"LoadPlugin {{plugin_name: '{TRAFFIC_LIGHT_PLUGIN}'}}"
    )
    assert i_unload < i_load
    approvals = [
        line for line in log if "cooperate_commands/external_request_lane_change_left" in line
    ]
    assert len(approvals) == 1  # once, then the loop stops
    assert (
        "uuid: {uuid: [1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16]}, module: {type: 15}" in approvals[0]
    )
    # every previous value was read before anything was changed
    first_change = next(
        i for i, line in enumerate(log) if line.startswith(("param set", "service call"))
    )
    assert sum(line.startswith("param get") for line in log[:first_change]) == 3


@pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash")
def test_script_restores_what_was_applied_when_a_later_step_fails(fake_ros2, tmp_path):
    program = (
        act("max_vel", 5.0, timer=5),
        act("use_flag", False, timer=5),
        act("stop_margin", 3.0, timer=5),
    )
    r, log = run_script(fake_ros2, tmp_path, program, {"FAIL_SET": CROSSWALK})
    assert r.returncode != 0
    assert log.index(f"param set {VS} max_vel 5.0") < log.index(f"param set {VS} max_vel 4.17")
    assert any(line.startswith(f"service call {BVP}/service/load_plugin") for line in log)
    assert "restoring step 1 (max_vel)" in r.stderr and "restoring step 2 (use_flag)" in r.stderr


@pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash")
def test_script_changes_nothing_when_a_previous_value_cannot_be_read(fake_ros2, tmp_path):
    r, log = run_script(fake_ros2, tmp_path, (act("max_vel", 5.0, timer=0.1),), {"FAIL_GET": "1"})
    assert r.returncode == 1
    assert "could not read" in r.stderr
    assert not [line for line in log if line.startswith("param set")]


@pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash")
def test_script_stops_before_changing_anything_on_another_autoware(fake_ros2, tmp_path):
    r, log = run_script(fake_ros2, tmp_path, (act("stop_margin", 3.0, timer=0.1),), version="head")
    assert r.returncode != 0
    assert "this Autoware is not head" in r.stderr
    assert not [line for line in log if line.startswith(("param set", "service call"))]


# --- the command line ------------------------------------------------------------------------


def write(tmp_path: Path, text: str) -> str:
    f = tmp_path / "p.yaml"
    f.write_text(text)
    return str(f)


PROGRAM = """\
moduleSelect: planning
nodeSelect: velocity_smoother
paramSelect: max_vel
configAction: 8.0
timer: 20
"""


def test_cli_text(tmp_path, capsys):
    assert cli.main(["autoware", write(tmp_path, PROGRAM)]) == 0
    out = capsys.readouterr().out
    assert f"ros2 param set {VS} max_vel 8.0" in out
    assert f'ros2 param set {VS} max_vel "$PREV_1"' in out
    assert "live" in out and "exact" in out and "sleep 20.0" in out


def test_cli_json(tmp_path, capsys):
    assert (
        cli.main(
            ["autoware", write(tmp_path, PROGRAM), "--format", "json", "--autoware-version", "head"]
        )
        == 0
    )
    data = json.loads(capsys.readouterr().out)
    assert data["autoware_version"] == "head"
    (s,) = data["steps"]
    assert s["kind"] == "live" and s["fidelity"] == "exact" and s["timer_s"] == 20.0
    assert s["apply"] == [{"run": f"ros2 param set {VS} max_vel 8.0"}]


def test_cli_sh_with_current(tmp_path, capsys):
    prog = PROGRAM.replace("configAction: 8.0", "configAction: -1.0\nconfigMode: add")
    assert (
        cli.main(["autoware", write(tmp_path, prog), "--format", "sh", "--current", "max_vel=4.17"])
        == 0
    )
    out = capsys.readouterr().out
    assert out.startswith("#!/usr/bin/env bash\n")
    assert f"_ros2_bounded param set {VS} max_vel 3.17\n" in out and "sleep 20.0\n" in out
    assert "trap cleanup EXIT" in out


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "moduleSelect: planning\nnodeSelect: velocity_smoother\nparamSelect: max_vel\nconfigAction: 99\n",
            "out of range",
        ),
        (
            "moduleSelect: planning\nnodeSelect: velocity_smoother\nparamSelect: max_speed\nconfigAction: 9\n",
            "paramSelect 'max_speed' is not a catalog parameter",
        ),
        ("moduleSelect: [planning\n", "not valid YAML"),
    ],
)
def test_cli_bad_program_exits_2_with_the_autoir_message(tmp_path, capsys, text, message):
    assert cli.main(["autoware", write(tmp_path, text)]) == 2
    err = capsys.readouterr()
    assert err.out == ""
    assert (
        "flexsim autoware: error:" in err.err and "invalid AutoIR" in err.err and message in err.err
    )
    assert "Traceback" not in err.err


def test_cli_missing_file_and_bad_current_exit_2(tmp_path, capsys):
    assert cli.main(["autoware", str(tmp_path / "nope.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err
    assert cli.main(["autoware", write(tmp_path, PROGRAM), "--current", "max_vel=fast"]) == 2
    assert "not a number" in capsys.readouterr().err


def test_readme_table_is_the_generated_one():
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    assert mapping.markdown_table() in readme
