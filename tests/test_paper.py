"""flexsim paper: the paper's experiment tables reproduced on SUMO match its yes/no columns."""

from __future__ import annotations

import json

from flexsim.cli.main import main


def test_paper_tables_match_the_papers_yes_no_columns(tmp_path, capsys):
    out = tmp_path / "paper.json"
    assert main(["paper", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    rows = data["rows"]
    assert len(rows) == 9 and all(r["agrees"] for r in rows)
    sim = [r for r in rows if r["table"] == "simulation"]
    assert len(sim) == 6 and all(r["handled"] and r["native_handles"] is False for r in sim)
    # every instructed row reached its goal through a rule of the rule base
    assert all(r["rule"] for r in rows)
    ped = next(r for r in rows if r["experiment"] == "Pedestrian")
    gap = next(g for g in ped["goals"] if g["metric"].startswith("stop_gap_m"))
    assert 2.0 <= gap["actual"] <= 4.0  # the paper: "about three meters"
    rm = data["rule_matching_ms"]
    assert rm["rounds"] > 1000 and rm["max"] is not None
    assert "MATCHES THE PAPER" in capsys.readouterr().out


def test_a_bad_experiments_file_exits_2_naming_what_is_wrong(tmp_path, capsys):
    import yaml

    from flexsim.harness.paper import EXPERIMENTS

    data = yaml.safe_load(EXPERIMENTS.read_text())
    data["simulation"][0]["at"] = "soon"
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(data))
    assert main(["paper", "--experiments", str(bad)]) == 2
    assert "simulation experiment 1: at 'soon' must be a simulation time" in capsys.readouterr().err
    bad.write_text("foo: 1\n")
    assert main(["paper", "--experiments", str(bad)]) == 2
    assert "a mapping with the tables simulation, real_vehicle" in capsys.readouterr().err
