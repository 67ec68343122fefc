"""What a user lives with: verdicts that say what happened, summaries that validate against the
published schema, an override that changes nothing reported as such, data found when installed."""

from __future__ import annotations

import json
import subprocess
import sys

import jsonschema
import pytest
import referencing

from flexsim.cli.main import main
from flexsim.core import resources


def _validator(name: str) -> jsonschema.Draft202012Validator:
    schemas = {
        n: json.loads(resources.shipped("schemas", f"{n}.schema.json").read_text())
        for n in ("run-summary", "regress")
    }
    registry = referencing.Registry().with_resources(
        (s["$id"], referencing.Resource.from_contents(s)) for s in schemas.values()
    )
    jsonschema.Draft202012Validator.check_schema(schemas[name])
    return jsonschema.Draft202012Validator(schemas[name], registry=registry)


def test_a_run_with_an_added_instruction_is_done_not_passed_and_its_summary_validates(
    tmp_path, capsys
):
    out = tmp_path / "s.json"
    assert (
        main(
            [
                "run",
                "cone",
                "--say",
                "you may use the opposite lane",
                "--at",
                "25",
                "--summary",
                str(out),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "DONE (no checks) cone/native + 1 instruction" in text
    assert "PASS" not in text
    s = json.loads(out.read_text())
    _validator("run-summary").validate(s)
    assert s["verdict"] == "DONE (no checks)" and s["label"] == "cone/native + 1 instruction"
    # the outcomes that matter for the cone scenario, measured in this run
    assert (
        s["outcomes"]["passed_obstacle"] is True and s["outcome_units"]["passed_obstacle"] == "bool"
    )
    assert "passed_obstacle" in text and "stop_gap_m(obstacle)" in text
    prov = s["provenance"]
    assert prov["sumo"] == "1.28.0" and prov["rerun"] == "0.41.0" and prov["flexsim"]
    assert "--say" in prov["command"]


def test_a_case_as_written_still_passes_and_its_reached_edge_is_shown(tmp_path, capsys):
    out = tmp_path / "s.json"
    assert main(["run", "pedestrian", "--summary", str(out), "--quiet"]) == 0
    assert "PASS pedestrian/native:" in capsys.readouterr().out
    s = json.loads(out.read_text())
    _validator("run-summary").validate(s)
    assert s["outcomes"]["reached_edge(JE)"] is True


def test_slow_down_to_the_street_limit_is_reported_as_changing_nothing(tmp_path, capsys):
    out = tmp_path / "s.json"
    prog = tmp_path / "p.yaml"
    prog.write_text(
        "moduleSelect: planning\nnodeSelect: velocity_smoother\nparamSelect: max_vel\n"
        "configAction: 8.33\ntimer: 20\n"
    )
    assert (
        main(["run", "pedestrian", "--autoir", str(prog), "--at", "3", "--summary", str(out)]) == 0
    )
    s = json.loads(out.read_text())
    assert any(e["kind"] == "applied" and e["param"] == "max_vel" for e in s["events"])
    (note,) = s["no_effect"]
    assert note["param"] == "max_vel" and note["time_s"] == 3.0
    assert "changes nothing in effect" in note["text"] and "8.33 m/s" in note["text"]
    assert "changes nothing in effect" in capsys.readouterr().out


def test_a_slower_cap_than_the_street_is_not_flagged(tmp_path):
    out = tmp_path / "s.json"
    prog = tmp_path / "p.yaml"
    prog.write_text(
        "moduleSelect: planning\nnodeSelect: velocity_smoother\nparamSelect: max_vel\n"
        "configAction: 4.0\ntimer: 20\n"
    )
    assert (
        main(
            [
                "run",
                "pedestrian",
                "--autoir",
                str(prog),
                "--at",
                "3",
                "--summary",
                str(out),
                "--quiet",
            ]
        )
        == 0
    )
    s = json.loads(out.read_text())
    assert (
        s["no_effect"] == [] and s["outcomes"]["max_speed_mps"] > 4.0
    )  # before t=3 it drove faster


def test_regress_json_validates_against_the_regress_schema(tmp_path):
    out = tmp_path / "r.json"
    assert main(["regress", "--scenario", "pedestrian", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    _validator("regress").validate(data)
    assert {d["verdict"] for d in data} == {"PASS"}


def test_a_summary_missing_its_provenance_does_not_validate(tmp_path):
    out = tmp_path / "s.json"
    # cut short, the case's expectations fail: a FAIL summary is still a valid summary
    assert main(["run", "pedestrian", "--duration", "5", "--summary", str(out), "--quiet"]) == 1
    s = json.loads(out.read_text())
    _validator("run-summary").validate(s)
    assert s["verdict"] == "FAIL"
    del s["provenance"]["commit"]
    with pytest.raises(jsonschema.ValidationError, match="commit"):
        _validator("run-summary").validate(s)


def test_init_copies_the_shipped_data_and_flexsim_data_uses_it(tmp_path, monkeypatch, capsys):
    assert main(["init", str(tmp_path / "mine")]) == 0
    assert (tmp_path / "mine" / "scenarios" / "cone" / "scenario.yaml").is_file()
    assert (tmp_path / "mine" / "rules" / "speed.yaml").is_file()
    assert "export FLEXSIM_DATA=" in capsys.readouterr().out
    assert main(["init", str(tmp_path / "mine")]) == 2  # never overwrites
    assert "already exists" in capsys.readouterr().err
    manifest = tmp_path / "mine" / "scenarios" / "cone" / "scenario.yaml"
    manifest.write_text(manifest.read_text().replace("description:", "description: MINE", 1))
    monkeypatch.setenv("FLEXSIM_DATA", str(tmp_path / "mine"))
    assert main(["scenarios", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["cone"]["description"].startswith("MINE")


def test_outside_a_checkout_caches_go_to_the_user_cache(monkeypatch, tmp_path):
    monkeypatch.delenv("FLEXSIM_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setattr(resources, "checkout", lambda: None)
    assert resources.cache_dir() == tmp_path / "flexsim"


HEAVY = ("libsumo", "traci", "faiss", "rerun", "langchain_core", "matplotlib")


@pytest.mark.parametrize("argv", [["--help"], ["run", "--help"], ["translate", "--help"]])
def test_help_imports_no_simulator_index_or_viewer(argv):
    """The command table resolves a command's modules only when it runs: help stays instant."""
    code = (
        "import sys\n"
        "from flexsim.cli.main import main\n"
        "try:\n"
        "    main(sys.argv[1:])\n"
        "except SystemExit as exc:\n"
        "    assert exc.code == 0, exc.code\n"
        f"print(sorted({{m.split('.')[0] for m in sys.modules}} & {set(HEAVY)!r}))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code, *argv], capture_output=True, text=True, check=True
    )
    assert "usage: flexsim" in done.stdout
    assert done.stdout.splitlines()[-1] == "[]", done.stdout.splitlines()[-1]


@pytest.mark.parametrize("argv", [["catalog"], ["scenarios"], ["rules"]])
def test_listings_fit_80_columns_and_never_cut_a_name(argv, monkeypatch, capsys):
    from flexsim.core import catalog
    from flexsim.harness import scenario

    monkeypatch.setenv("COLUMNS", "80")
    assert main(argv) == 0
    out = capsys.readouterr().out
    wide = [line for line in out.splitlines() if len(line) > 80]
    assert not wide, wide[:3]
    assert "…" not in out
    if argv == ["catalog"]:
        for p in catalog.PARAMS:
            assert f" {p.name} " in out, p.name
    if argv == ["scenarios"]:
        found = scenario.discover().values()
        for s in found:
            for c in s.cases:
                assert f" {c} " in out, c
        rows = len(found) * 4 + sum(len(s.cases) for s in found) * 4
        assert len(out.splitlines()) < rows  # was ~8 lines per case at 80 columns


@pytest.mark.parametrize(
    "argv", [["catalog", "--json"], ["scenarios", "--json"], ["rules", "--json"]]
)
def test_every_listing_has_json(argv, capsys):
    assert main(argv) == 0
    assert json.loads(capsys.readouterr().out)


def test_regress_table_fits_80_columns_with_whole_case_names(monkeypatch, capsys):
    monkeypatch.setenv("COLUMNS", "80")
    assert main(["regress", "--scenario", "left_lane", "--scenario", "broken_light"]) == 0
    out = capsys.readouterr().out
    assert max(len(line) for line in out.splitlines()) <= 80
    for name in ("broken_light/ignore_light", "left_lane/keep_left_lefthand", "wall [s]"):
        assert name in out, name


def test_no_readme_link_leaves_the_repository():
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    for doc in (root / "README.md", root / "viz" / "README.md"):
        for target in re.findall(r"\]\(([^)#]+)\)", doc.read_text()):
            if target.startswith(("http://", "https://")):
                continue
            p = (doc.parent / target).resolve()
            assert p.is_relative_to(root) and p.exists(), f"{doc.name}: {target}"


def test_first_run_builds_say_what_they_are_doing(tmp_path, monkeypatch, capsys):
    """An empty cache: the network build and the index build are announced on stderr, then done."""
    monkeypatch.setenv("FLEXSIM_CACHE", str(tmp_path / "cache"))
    assert main(["run", "pedestrian", "--duration", "2", "--quiet"]) in (0, 1)
    err = capsys.readouterr().err
    assert "building the pedestrian network with netconvert" in err and "done in" in err
    assert (tmp_path / "cache" / "nets").is_dir()
    assert main(["translate", "slow down please"]) == 0
    err = capsys.readouterr().err
    assert "building the ours knowledge-base index" in err and "done in" in err
    assert main(["translate", "slow down please"]) == 0  # cached now: silent
    assert "building" not in capsys.readouterr().err


def test_the_wheel_carries_every_data_file(tmp_path):
    """What an installed flexsim reads must be inside the wheel (the smoke test installs it)."""
    import subprocess
    import sys
    import zipfile
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(tmp_path), str(root)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    (whl,) = tmp_path.glob("flexsim-*.whl")
    names = set(zipfile.ZipFile(whl).namelist())
    pkg = root / "flexsim"
    wanted = [f for f in (pkg / "data").rglob("*") if f.is_file() and "__pycache__" not in f.parts]
    wanted += [*(pkg / "translate" / "prompts").glob("*.txt"), pkg / "autoware" / "map.yaml"]
    missing = [str(f.relative_to(root)) for f in wanted if str(f.relative_to(root)) not in names]
    assert not missing, missing
    assert any(n.endswith("licenses/LICENSE") for n in names)


def test_an_empty_scenario_folder_is_an_error_not_an_empty_table(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("FLEXSIM_DATA", str(tmp_path))
    assert main(["scenarios"]) == 2
    assert "no scenarios found" in capsys.readouterr().err
