"""Rule-base sweeps: the derivation on grids whose safe region is known (pure), sweep-file errors,
and tiny real sweeps end to end through the CLI (local pool, resume, Ray)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from flexsim import cli
from flexsim.harness import metrics
from flexsim.rules import base as rulebase
from flexsim.sim.trace import Actor, Trace
from flexsim.sweep import derive, ruleout, spec
from flexsim.sweep.point import classify

ROOT = Path(__file__).resolve().parents[1]


# --- the derivation, on synthetic grids --------------------------------------------------------


def grid(text: str) -> np.ndarray:
    """Rows of '.' (safe) and 'x' (not safe); row r is axis-1 index r, column c axis-0 index c."""
    rows = [ln.strip() for ln in text.strip().splitlines()]
    return np.array([[ch == "." for ch in row] for row in rows]).T  # [axis0, axis1]


def test_largest_safe_region_on_a_known_grid():
    safe = grid("""
        ..x..
        ....x
        .....
        x....
    """)
    r = derive.largest_safe_region(safe)
    # the largest all-safe box: columns 1..3 x rows 1..3 (9 points)
    assert (r.lo, r.hi, r.size) == ((1, 1), (3, 3), 9)
    assert r.contains((2, 2)) and not r.contains((0, 0))
    assert all(safe[i, j] for i in range(r.lo[0], r.hi[0] + 1) for j in range(r.lo[1], r.hi[1] + 1))


def test_margins_are_in_axis_units_to_the_nearest_unsafe_point_beyond_each_face():
    safe = grid("""
        ...x
        ...x
        ....
    """)
    values = [(0.0, 2.0, 4.0, 6.0), (10.0, 20.0, 30.0)]
    r = derive.largest_safe_region(safe, values)
    assert (r.lo, r.hi) == ((0, 0), (2, 2))
    (below0, above0), (below1, above1) = r.face_margins
    assert above0 == pytest.approx(2.0)  # the x column at 6 lies 2 beyond the face at 4
    assert below0 is None and below1 is None and above1 is None  # grid edges
    assert r.nearest in ((3, 0), (3, 1)) and r.nearest_steps == pytest.approx(1.0)


def test_an_unobservable_axis_must_be_spanned_whole():
    safe = grid("""
        ...x.
        .....
    """)
    # axis 1 (rows) cannot be seen by a rule: the box must hold for both rows
    r = derive.largest_safe_region(safe, full_axes=[1])
    assert (r.lo, r.hi) == ((0, 0), (2, 1))
    assert derive.largest_safe_region(grid("x.\n.x"), full_axes=[1]) is None
    assert derive.largest_safe_region(np.zeros((3, 3), bool)) is None


def test_all_safe_is_the_whole_grid_and_ties_go_to_the_clearest_box():
    r = derive.largest_safe_region(np.ones((4, 3), bool))
    assert (r.lo, r.hi, r.nearest) == ((0, 0), (3, 2), None)
    # two 1-point boxes at the ends of a 1-D grid: the one farther from the x points wins
    r = derive.largest_safe_region(np.array([True, False, False, True, True, False]))
    assert (r.lo, r.hi) == ((3,), (4,))


class _Ax:
    def __init__(self, name, condition, bound="auto"):
        self.name, self.condition, self.bound = name, condition, bound


def test_bounds_read_the_observation_and_keep_a_margin():
    # one axis: submission time; the ego slows down as it comes later: speed = 10 - t
    rows = [
        {"index": i, "t": t, "obs_speed_mps": 10.0 - t, "outcome": "safe" if t >= 7 else "unsafe"}
        for i, t in enumerate(range(11))
    ]
    safe = np.array([r["outcome"] == "safe" for r in rows])
    region = derive.largest_safe_region(safe, [tuple(range(11))])
    assert (region.lo, region.hi) == ((7,), (10,))
    idx = {r["index"]: (r["index"],) for r in rows}
    from flexsim.sweep.point import observed

    (b,) = derive.bounds(
        rows, region, [derive.Target(0, "t", "speed_mps")], lambda r: idx[r["index"]], observed
    )
    assert (b.min, b.max) == (None, 3.0) and b.margin_max == pytest.approx(1.0)
    assert derive.admitted(rows, [b], observed) == rows[7:]
    # bound "both" also states the lowest value seen (nothing unsafe below it: said in a note)
    (b2,) = derive.bounds(
        rows,
        region,
        [derive.Target(0, "t", "speed_mps", "both")],
        lambda r: idx[r["index"]],
        observed,
    )
    assert (b2.min, b2.max) == (0.0, 3.0) and any("lowest value tested" in n for n in b2.notes)


def test_classify_against_thresholds():
    safe = dict(spec.SAFE_DEFAULTS)
    ok = {
        "termination": "COMPLETED",
        "collisions": 0,
        "min_ttc_vehicle_s": 4.0,
        "peak_decel_mps2": 1.0,
        "goal_reached": True,
    }
    assert classify(ok, safe) == ("safe", [])
    assert classify({**ok, "min_ttc_vehicle_s": 2.5}, safe)[0] == "unsafe"
    assert classify({**ok, "collisions": 1}, safe)[0] == "unsafe"
    assert classify({**ok, "peak_decel_mps2": 3.5}, {**safe, "max_decel_mps2": 4.0})[0] == "safe"
    assert classify({**ok, "goal_reached": False}, safe)[0] == "no_goal"
    assert classify({**ok, "termination": "ERROR", "error": "boom"}, safe)[0] == "error"
    # with a baseline, only what the instruction makes worse than the ADS on its own counts
    hard = {**ok, "peak_decel_mps2": 4.5}
    assert classify({**hard, "base_peak_decel_mps2": 4.5}, safe)[0] == "safe"
    assert classify({**hard, "base_peak_decel_mps2": 1.0}, safe)[0] == "unsafe"
    assert (
        classify({**ok, "min_ttc_vehicle_s": 2.0, "base_min_ttc_vehicle_s": None}, safe)[0]
        == "unsafe"
    )


def test_ttc_head_on_and_passing_in_the_next_lane():
    def trace(other_y: float) -> Trace:
        t = Trace("s", "c", "ego")
        t.time_s, t.ego_x, t.ego_y, t.ego_angle_deg, t.ego_speed_mps = (
            [0.0],
            [0.0],
            [0.0],
            [90.0],
            [10.0],
        )
        t.actors = [(Actor("v", "vehicle", 100.0, other_y, 270.0, 4.5, 1.8, 10.0),)]
        return t

    class R:
        pass

    r = R()
    r.trace = trace(0.0)  # head-on in the same lane, fronts 100 m apart, closing at 20 m/s
    ((_, ttc),) = metrics.ttc_series(r, "vehicle")
    reach = 2 * math.hypot(0.75, 0.9)  # the front disks' radii
    assert ttc == pytest.approx(
        (100.0 + 2 * 0.75 - reach) / 20.0, abs=1e-6
    )  # disk centres 0.75 m behind the fronts
    r.trace = trace(3.2)  # the same car in the opposite lane: no conflict
    assert metrics.ttc_series(r, "vehicle")[0][1] == math.inf


# --- rule writing ---------------------------------------------------------------------------------


def test_replacing_one_rule_keeps_the_rest_of_the_file():
    path = rulebase.DEFAULT_DIR / "traffic_light.yaml"
    text = path.read_text()
    _, raw = ruleout.find_rule(rulebase.DEFAULT_DIR, "use_flag.false")
    new = ruleout.replace_in_text(text, "use_flag.false", ruleout.render_rule(raw))
    rules, errs = rulebase.parse_file(new, str(path))
    assert not errs and [r.id for r in rules] == ["use_flag.false", "use_flag.true"]
    assert new.splitlines()[:8] == text.splitlines()[:8]  # the header comments are untouched


# --- sweep files: errors name the file, the field, the bad value and what is allowed ---------------


def _sweep_file(tmp_path: Path, **overrides) -> Path:
    data = {
        "name": "tiny",
        "scenario": "broken_light",
        "case": "native",
        "program": str(ROOT / "scenarios/broken_light/ignore_light.yaml"),
        "duration_s": 45,
        "axes": {
            "at_s": {"values": [24, 33], "condition": "speed_mps"},
            "cross_vph": {"values": [0, 400]},
        },
        "goal": {"metric": "reached_edge", "args": {"edge": "JE"}, "equals": True},
        "rule": {"id": "use_flag.false"},
    }
    data.update(overrides)
    data = {k: v for k, v in data.items() if v is not None}
    p = tmp_path / "tiny.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"scenario": "brokenlight"}, r"field 'scenario'.*'brokenlight'.*broken_light"),
        (
            {"axes": {"speed": {"values": [1, 2]}}},
            r"axis 'speed'.*not a knob.*at_s, value, seed, cross_vph",
        ),
        (
            {"axes": {"at_s": {"start": 5, "stop": 1, "step": 1}}},
            r"axis 'at_s'.*'stop': 1 is below start 5",
        ),
        ({"axes": {"at_s": {"values": [3, 1]}}}, r"axis 'at_s'.*strictly increasing"),
        (
            {"axes": {"cross_vph": {"values": [0, 5000]}}},
            r"axis 'cross_vph'.*5000.*allowed: 0 .. 3600 veh/h",
        ),
        (
            {"axes": {"at_s": {"values": [1], "condition": "speed"}}},
            r"field 'condition': 'speed'.*allowed: speed_mps",
        ),
        ({"safe": {"min_ttc": 2}}, r"field 'safe': unknown threshold 'min_ttc'.*min_ttc_vehicle_s"),
        ({"colour": "red"}, r"unknown field 'colour'"),
        ({"axes": {"value": {"values": [1, 2]}}}, r"axis 'value'.*one numeric action"),
    ],
)
def test_bad_sweep_files_exit_2_with_a_located_message(tmp_path, capsys, overrides, message):
    p = _sweep_file(tmp_path, **overrides)
    assert cli.main(["sweep", str(p), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert str(p) in err
    import re

    assert re.search(message, err), err


def test_a_manifest_knob_rewrites_a_copy_of_the_routes(tmp_path):
    from flexsim.harness import scenario as sc
    from flexsim.sweep import point

    s = sc.get("broken_light")
    knobs = spec.knobs_of(s)
    before = s.routes[0].read_text()
    out = point._rewrite_routes(s, [(knobs["cross_vph"], 900.0)], tmp_path)
    text = out[0].read_text()
    assert text.count('vehsPerHour="900"') == 2 and out[0] != s.routes[0]
    out = point._rewrite_routes(s, [(knobs["cross_vph"], 0.0)], tmp_path)
    assert "cross_ns" not in out[0].read_text()  # a flow of 0 is no flow (SUMO refuses rate 0)
    assert s.routes[0].read_text() == before  # the original is untouched


# --- tiny real sweeps end to end ------------------------------------------------------------------


def _run(tmp_path: Path, *extra: str, sweep: Path | None = None) -> tuple[int, dict]:
    p = sweep or _sweep_file(tmp_path)
    out = tmp_path / "out"
    rc = cli.main(
        [
            "sweep",
            str(p),
            "--out",
            str(out),
            "--plot",
            str(tmp_path / "plot.png"),
            "--quiet",
            *extra,
        ]
    )
    summary = (
        json.loads((out / "summary.json").read_text()) if (out / "summary.json").exists() else {}
    )
    return rc, summary


def test_a_tiny_sweep_end_to_end_through_the_cli(tmp_path, capsys):
    rc, s = _run(tmp_path, "--workers", "2")
    assert rc == 0, capsys.readouterr()
    out = tmp_path / "out"
    # use_flag FALSE while still approaching at 7 m/s into 400 veh/h of cross traffic is unsafe;
    # at the stop line (33 s) it is safe at both densities; with no cross traffic it is safe
    rows = {
        (r["at_s"], r["cross_vph"]): r
        for r in json.loads(json.dumps(s))
        and [json.loads(x) for x in (out / "points.jsonl").read_text().splitlines()[1:]]
    }
    assert rows[(24.0, 400.0)]["outcome"] == "unsafe" and rows[(33.0, 400.0)]["outcome"] in (
        "safe",
        "no_goal",
    )
    assert rows[(24.0, 0.0)]["outcome"] == "safe"
    assert s["region"]["at_s"] == {
        "from": 33.0,
        "to": 33.0,
        "margin_below": 9.0,
        "margin_above": None,
    }
    assert s["region"]["cross_vph"]["from"] == 0.0 and s["region"]["cross_vph"]["to"] == 400.0
    (b,) = s["bounds"]
    assert b["condition"] == "speed_mps" and b["max"] < 0.1 and b["margin_max"] > 5
    for f in ("results.csv", "results.parquet", "derived.yaml", "summary.json"):
        assert (out / f).stat().st_size > 0
    import pyarrow.parquet as pq

    assert pq.read_table(out / "results.parquet").num_rows == 4
    assert (tmp_path / "plot.png").read_bytes()[:4] == b"\x89PNG"
    derived = yaml.safe_load((out / "derived.yaml").read_text())["rules"][0]
    assert derived["id"] == "use_flag.false" and "derived by" in derived["when"]["speed_mps"]["why"]
    assert derived["why"].startswith("The passenger judges a light broken")  # the rule's why kept
    assert cli.main(["rules", "--check", "--dir", str(out / "rules")]) == 0


def test_an_interrupted_sweep_resumes_with_only_the_missing_points(tmp_path):
    rc, s = _run(tmp_path, "--workers", "1", "--max-points", "3")
    assert rc == 0 and s["ran"] == 3 and s["complete"] is False
    rc, s = _run(tmp_path, "--workers", "1", "--resume")
    assert rc == 0 and (s["ran"], s["resumed"], s["complete"]) == (1, 3, True)
    lines = (tmp_path / "out" / "points.jsonl").read_text().splitlines()[1:]
    assert sorted(json.loads(x)["index"] for x in lines) == [0, 1, 2, 3]
    # a run killed while writing leaves half a line: it is ignored and that point run again
    p = tmp_path / "out" / "points.jsonl"
    p.write_text("\n".join(p.read_text().splitlines()[:-1]) + '\n{"index": 3, "outc')
    rc, s = _run(tmp_path, "--resume")
    assert (s["ran"], s["resumed"]) == (1, 3)
    # a changed sweep is refused, not mixed in
    changed = _sweep_file(tmp_path, duration_s=50)
    rc, _ = _run(tmp_path, "--resume", sweep=changed)
    assert rc == 2


def test_pool_workers_see_the_environment_set_after_the_fork_server_started(tmp_path, monkeypatch):
    # the workers are forked from a fork server that lives as long as this process and has the
    # environment it started with; a scenario found only through FLEXSIM_SCENARIOS set since
    # must still reach them, and behave as the shipped one it copies
    import shutil

    from flexsim.core import resources
    from flexsim.sweep import execute

    execute.start_pool()  # started now (a no-op if an earlier test did), before the change
    scenarios = tmp_path / "scenarios"
    shutil.copytree(resources.data("scenarios", "broken_light"), scenarios / "light_copy")
    manifest = scenarios / "light_copy" / "scenario.yaml"
    manifest.write_text(manifest.read_text().replace("name: broken_light", "name: light_copy"))
    monkeypatch.setenv("FLEXSIM_SCENARIOS", str(scenarios))
    sweep = spec.load(
        _sweep_file(
            tmp_path,
            scenario="light_copy",
            rule=None,
            axes={"at_s": {"values": [24]}, "cross_vph": {"values": [0, 400]}},
        )
    )
    ex = execute.execute(sweep, tmp_path / "out", workers=2)
    assert ex.complete
    outcome = {r["cross_vph"]: r["outcome"] for r in ex.rows}
    assert outcome[0.0] == "safe" and outcome[400.0] == "unsafe"  # as the shipped scenario's


def test_the_same_sweep_on_ray(tmp_path):
    pytest.importorskip(
        "ray", reason="Ray is the optional extra 'ray' (pip install 'flexsim[ray]')"
    )
    rc, s = _run(tmp_path, "--executor", "ray", "--workers", "2")
    assert rc == 0 and s["executor"] == "ray" and s["complete"]
    ray_rows = [
        json.loads(x) for x in (tmp_path / "out" / "points.jsonl").read_text().splitlines()[1:]
    ]
    assert {(r["at_s"], r["cross_vph"]): r["outcome"] for r in ray_rows}[(24.0, 400.0)] == "unsafe"
    assert s["bounds"][0]["max"] < 0.1


def test_flexsim_sweep_help_runs_without_importing_libsumo():
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; from flexsim import cli; cli.main(['sweep', '--help'])",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "--executor" in r.stdout and "--resume" in r.stdout


def test_an_unreachable_ray_address_is_a_usage_error(tmp_path, capsys):
    pytest.importorskip(
        "ray", reason="Ray is the optional extra 'ray' (pip install 'flexsim[ray]')"
    )
    rc, _ = _run(tmp_path, "--executor", "ray", "--ray-address", "127.0.0.1:1")
    assert rc == 2 and "nothing answers at 127.0.0.1:1" in capsys.readouterr().err


def test_the_plot_folds_a_third_axis_into_the_worst_outcome(tmp_path):
    from flexsim.sweep import plot, report

    p = _sweep_file(
        tmp_path,
        axes={
            "at_s": {"values": [24, 33], "condition": "speed_mps"},
            "cross_vph": {"values": [0, 400]},
            "seed": {"values": [1, 2]},
        },
    )
    sw = spec.load(p)
    rows = [
        {
            "index": i,
            **pt,
            "outcome": "unsafe" if (pt["at_s"], pt["seed"]) == (24, 2) else "safe",
            "obs_speed_mps": 7.0 if pt["at_s"] == 24 else 0.0,
        }
        for i, pt in enumerate(sw.points())
    ]
    an = report.analyse(sw, rows)
    assert (an.region.lo, an.region.hi) == ((1, 0, 0), (1, 1, 1))  # at 33 s, every density and seed
    out = plot.plot(sw, rows, an.region, tmp_path / "p.png")
    assert out.read_bytes()[:4] == b"\x89PNG"
