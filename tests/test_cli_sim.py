"""The simulation CLI as a user meets it: exit codes, clear errors, summary JSON, JUnit."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pytest

from flexsim.cli.main import main


def test_run_writes_a_summary_with_what_ci_needs(tmp_path, capsys):
    out = tmp_path / "s.json"
    assert (
        main(["run", "pedestrian", "--case", "larger_margin", "--summary", str(out), "--quiet"])
        == 0
    )
    s = json.loads(out.read_text())
    for key in (
        "scenario",
        "case",
        "seed",
        "net_file",
        "ego",
        "steps",
        "wall_time_s",
        "expectations",
        "events",
        "collisions",
        "teleports",
        "red_light_runs",
        "params_start",
        "params_end",
        "params_restored",
    ):
        assert key in s, key
    assert s["net_file"].endswith(".net.xml") and s["ego"] == "ego" and s["params_restored"] is True
    gap = next(e for e in s["expectations"] if e["metric"].startswith("stop_gap_m"))
    assert gap["passed"] and gap["unit"] == "m" and abs(gap["actual"] - 3.0) <= 0.3
    kinds = [e["kind"] for e in s["events"]]
    assert kinds.index("received") < kinds.index("applied") < kinds.index("rolled_back")
    assert "PASS pedestrian/larger_margin" in capsys.readouterr().out


def test_run_with_a_user_program_and_sumo_outputs(tmp_path):
    prog = tmp_path / "p.yaml"
    prog.write_text(
        "moduleSelect: planning\nnodeSelect: behavior_velocity_planner_node\n"
        "paramSelect: stop_margin\nconfigAction: 2.0\ntimer: 30\n"
    )
    fcd, coll, summ = tmp_path / "fcd.xml", tmp_path / "coll.xml", tmp_path / "s.json"
    assert (
        main(
            [
                "run",
                "pedestrian",
                "--autoir",
                str(prog),
                "--at",
                "5",
                "--duration",
                "40",
                "--fcd",
                str(fcd),
                "--collisions",
                str(coll),
                "--summary",
                str(summ),
                "--quiet",
            ]
        )
        == 0
    )
    s = json.loads(summ.read_text())
    assert s["expectations"] == [] and s["outcomes"]["collisions"] == 0
    applied = next(e for e in s["events"] if e["kind"] == "applied")
    assert applied["time_s"] == 5.0 and applied["data"]["new"] == 2.0
    root = ET.parse(fcd).getroot()
    ids = {v.get("id") for ts in root.iter("timestep") for v in ts}
    assert {"ego", "ped"} <= ids  # vehicles and persons
    assert ET.parse(coll).getroot().tag == "collisions"


@pytest.mark.parametrize(
    "argv, message",
    [
        (["run", "nowhere"], "no scenario 'nowhere'"),
        (["run", "cone", "--case", "nativ"], "has no case 'nativ' (did you mean 'native'?)"),
        (["run", "cone", "--autoir", "/no/such.yaml"], "file not found: /no/such.yaml"),
        (
            ["run", "cone", "--param", "stop_margin=99"],
            "out of range: must be a number from 0.5 to 10 m",
        ),
        (["run", "cone", "--param", "stop_margin"], "write NAME=VALUE"),
        (["run", "cone", "--duration", "-1"], "--duration -1: must be more than 0"),
        (["run", "cone", "--window", "0"], "the validation window must be more than 0"),
        (["regress", "--scenario", "coen"], "no scenario 'coen' (did you mean 'cone'?)"),
    ],
)
def test_bad_input_exits_2_with_a_clear_message_and_no_traceback(capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_bad_autoir_file_exits_2_naming_the_field(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "moduleSelect: planning\nnodeSelect: mission_planner\nparamSelect: lane_prefer\nconfigAction: UP\n"
    )
    assert main(["run", "left_lane", "--autoir", str(bad)]) == 2
    assert (
        "configAction 'UP' for lane_prefer: must be one of NONE, LEFT, RIGHT, KEEP"
        in capsys.readouterr().err
    )
    assert main(["check", str(bad)]) == 2


def test_argparse_usage_errors_exit_2(capsys):
    assert main(["run"]) == 2  # neither a scenario nor --sumocfg
    assert "name a scenario" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["run", "cone", "--at", "soon"])
    assert exc.value.code == 2
    with pytest.raises(SystemExit) as exc:
        main(["run", "cone", "--at", "3"])
    assert (
        exc.value.code == 2
        and "--at 3 must follow the --say or --autoir it times" in capsys.readouterr().err
    )


def test_regress_writes_junit_and_json_and_exits_0(tmp_path, capsys):
    junit, js = tmp_path / "j.xml", tmp_path / "r.json"
    assert (
        main(["regress", "--scenario", "pedestrian", "--junit", str(junit), "--json", str(js)]) == 0
    )
    suite = ET.parse(junit).getroot().find("testsuite")
    assert (
        suite.get("failures") == "0"
        and int(suite.get("tests")) == len(json.loads(js.read_text())) >= 3
    )
    assert "passed, 0 failed" in capsys.readouterr().out


def test_a_failing_expectation_makes_regress_exit_1(tmp_path, monkeypatch, capsys):
    import shutil

    from flexsim.harness import scenario

    root = tmp_path / "scenarios"
    shutil.copytree(scenario.scenarios_dir() / "pedestrian", root / "pedestrian")
    manifest = root / "pedestrian" / "scenario.yaml"
    manifest.write_text(
        manifest.read_text().replace("approx: 3.0, tol: 0.3", "approx: 6.0, tol: 0.3")
    )
    monkeypatch.setenv("FLEXSIM_SCENARIOS", str(root))
    junit = tmp_path / "j.xml"
    assert main(["regress", "--junit", str(junit)]) == 1
    failure = ET.parse(junit).getroot().find(".//testcase[@name='larger_margin']/failure")
    assert failure is not None and "expected 6 ± 0.3 m" in failure.get("message")


def test_run_refuses_a_program_that_no_rule_governs(tmp_path):
    import shutil

    from flexsim.rules import base as rules

    rules_dir = tmp_path / "rules"
    rules_dir.mkdir()
    shutil.copy(rules.DEFAULT_DIR / "traffic_light.yaml", rules_dir)
    prog = tmp_path / "margin.yaml"
    prog.write_text(
        "moduleSelect: planning\nnodeSelect: behavior_velocity_planner_node\n"
        "paramSelect: stop_margin\nconfigAction: 3.0\n"
    )
    out = tmp_path / "s.json"
    assert (
        main(
            [
                "run",
                "pedestrian",
                "--rules",
                str(rules_dir),
                "--autoir",
                str(prog),
                "--at",
                "5",
                "--summary",
                str(out),
                "--quiet",
            ]
        )
        == 0
    )
    s = json.loads(out.read_text())
    refused = [e for e in s["events"] if e["kind"] == "refused"]
    assert refused and refused[0]["param"] == "stop_margin" and "rule" in refused[0]["text"]
    assert not any(e["kind"] == "applied" for e in s["events"])
    assert s["outcomes"]["min_gap_pedestrian_m"] < 1.5  # the default margin stayed


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["run", "cone", "--no-validate", "--window", "3"],
            "drop --rules/--window, or --no-validate",
        ),
        (["run", "cone", "--summary", "/"], "is a folder; give a file name"),
        (["run", "cone", "--param", "lane_change.request=LEFT"], "is a one-shot request"),
        (["drive", "cone", "--duration", "0"], "--duration 0: must be more than 0 seconds"),
    ],
)
def test_contradictions_and_bad_outputs_are_refused_before_the_run(capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


@pytest.mark.parametrize(
    "case_yaml, message",
    [
        ("params: {stop_margn: 2}", "unknown parameter 'stop_margn' (did you mean 'stop_margin'"),
        ("params: {stop_margin: 20}", "out of range"),
        (
            "expect: [{metric: stop_gap, args: {to: obstacle}, approx: 1}]",
            "unknown metric 'stop_gap' (did you mean 'stop_gap_m'",
        ),
        (
            "expect: [{metric: stop_gap_m, args: {too: obstacle}, approx: 1}]",
            "metric stop_gap_m has no argument 'too'",
        ),
        ("expect: [{metric: stop_gap_m, approx: 1}]", "metric stop_gap_m needs args: to"),
        ("expect: [{metric: collisions, max: zero}]", "max 'zero' must be a number"),
        ("duration_s: abc", "duration_s 'abc' must be a number"),
        ("validate: 'no'", "validate 'no' must be true or false"),
        (
            "instructions: [{say: hi, autoir: x.yaml}]",
            "needs either an 'autoir' file or a 'say' sentence",
        ),
    ],
)
def test_a_bad_manifest_is_refused_at_load_naming_the_case(
    tmp_path, monkeypatch, capsys, case_yaml, message
):
    import shutil

    from flexsim.harness import scenario

    root = tmp_path / "scenarios"
    shutil.copytree(scenario.scenarios_dir() / "cone", root / "cone")
    manifest = root / "cone" / "scenario.yaml"
    text = manifest.read_text()
    manifest.write_text(text.replace("cases:\n", f"cases:\n  broken:\n    {case_yaml}\n", 1))
    monkeypatch.setenv("FLEXSIM_SCENARIOS", str(root))
    assert main(["scenarios"]) == 2
    err = capsys.readouterr().err
    assert message in err and "case broken" in err and "Traceback" not in err
