"""The ego on a real city network built by others (Berlin-Adlershof from OpenStreetMap, shipped
in the eclipse-sumo wheel): behaviour measured in the simulation with values the shipped cases
do not use, a user's own .sumocfg through the CLI, SUMO's SSM device, and sumo-gui under Xvfb."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from flexsim.core import autoir
from flexsim.core.submission import Submission
from flexsim.harness import loop, metrics, scenario
from flexsim.sim import perception
from flexsim.sim.network import sumo_home

FOKR = sumo_home() / "tools" / "game" / "fokr_bs_demo.sumocfg"
CLI = [
    sys.executable,
    "-c",
    "import sys; from flexsim.cli.main import main; sys.exit(main(sys.argv[1:]))",
]


def program(param: str, value, timer: float = 120.0):
    return (autoir.action(param, value, timer=timer),)


def test_zebra_stop_margin_from_the_start_is_kept_to_a_real_walker(run_case):
    r = run_case("adlershof_zebra", "native", params={"stop_margin": 2.0})
    gap = metrics.measure(r, "stop_gap_m", {"to": "pedestrian"}).value
    assert gap == pytest.approx(2.0, abs=0.3)
    # the walker was on the real crossing (an internal ":..._c" lane) when the ego stopped for them
    stop = next(s for s in r.trace.status if s.speed_mps < 0.1 and s.pedestrian is not None)
    assert stop.pedestrian.id == "ped"
    assert r.collisions == [] or all(
        "ego" not in (c["collider"], c["victim"]) for c in r.collisions
    )
    assert metrics.measure(r, "reached_edge", {"edge": "143308542#16"}).value  # then drove on


def test_following_a_real_lead_keeps_margin_plus_speed_times_headway(run_case):
    r = run_case(
        "adlershof_follow",
        "native",
        params={
            "lane_prefer": "KEEP",
            "common.safe_distance_margin": 5.0,
            "common.idling_time": 2.5,
        },
    )
    gap = metrics.measure(r, "follow_gap_m", {"at_s": 45}).value
    i = next(i for i, t in enumerate(r.trace.time_s) if t >= 45)
    v = r.trace.status[i].lead_vehicle.speed_mps
    assert v == pytest.approx(8.0, abs=0.2) and r.trace.status[i].lead_vehicle.id == "lead"
    assert gap == pytest.approx(5.0 + 2.5 * v, abs=1.5)
    assert metrics.measure(r, "stop_gap_m", {"to": "lead"}).value == pytest.approx(5.0, abs=0.5)


def test_stuck_red_at_a_real_junction_holds_until_use_flag_false_later(run_case):
    prog = autoir.load(scenario.scenarios_dir() / "broken_light" / "ignore_light.yaml")
    r = run_case(
        "adlershof_light", "native", submissions=[Submission(75.0, prog, "test")], duration_s=100
    )
    applied = next(e for e in r.events if e.kind == "applied")
    assert applied.time_s == pytest.approx(75.0, abs=0.2)
    entered = next(
        t
        for t, ln in zip(r.trace.time_s, r.trace.ego_lane, strict=True)
        if ln.startswith((":GS_", ":cluster_1560223815"))
    )
    assert entered > applied.time_s
    waited = [s for t, s in zip(r.trace.time_s, r.trace.status, strict=True) if 50 < t < 75]
    assert waited and all(s.speed_mps < 0.1 and s.traffic_light.stuck for s in waited)
    assert r.red_light_runs and metrics.measure(r, "collisions", {}).value == 0


def test_blocked_real_two_way_street_waits_stop_duration_before_the_bypass(run_case):
    subs = [
        Submission(30.0, program("stop_duration", 12.0), "wait"),
        Submission(31.0, program("use_opposite_lane", True, 40.0), "bypass"),
    ]
    r = run_case("adlershof_street", "native", submissions=subs)
    wait = metrics.measure(r, "wait_before_bypass_s", {}).value
    assert wait is not None and wait >= 12.0
    assert metrics.measure(r, "passed_obstacle", {}).value
    on = [ln for ln, o in zip(r.trace.ego_lane, r.trace.ego_on_opposite, strict=True) if o]
    assert on and all(ln.startswith("-135777010#5") for ln in on if not ln.startswith(":"))


def test_lane_preference_yields_to_the_route_and_takes_the_lane_where_it_can(run_case):
    r = run_case("adlershof", "keep_left")
    native = run_case("adlershof", "native")
    yielded = [e for e in r.events if e.kind == "yielded"]
    assert yielded and "yields to the route" in yielded[0].text
    # where the route allows it the ego is in the leftmost lane; SUMO alone keeps right there
    left = metrics.measure(r, "lane_fraction", {"lane": "leftmost", "after_s": 150}).value
    alone = metrics.measure(
        native, "lane_fraction", {"lane": "leftmost", "after_s": 150, "strict": True}
    ).value
    assert left >= 0.9 and (alone is None or alone < 0.5)
    assert r.trace.ego_lane[-1].startswith("40191607#1")  # its route's last edge: never stranded


def test_speed_follows_the_real_per_edge_limits(run_case):
    r = run_case("adlershof", "native")
    assert max(r.trace.ego_speed_mps) <= 13.89 + 0.01
    # inside junctions the limit is the internal lane's own (lower on turns)
    turns = [
        v
        for ln, v in zip(r.trace.ego_lane, r.trace.ego_speed_mps, strict=True)
        if ln.startswith(":cluster_101333380")
    ]
    assert turns and max(turns) < 13.89


def test_perception_is_bounded_around_the_ego(run_case):
    r = run_case("adlershof", "native")
    worst = 0.0
    for x, y, actors in zip(r.trace.ego_x, r.trace.ego_y, r.trace.actors, strict=True):
        for a in actors:
            worst = max(worst, math.hypot(a.x - x, a.y - y))
    assert 0 < worst <= perception.CONTEXT_RADIUS_M + 5.0  # positions are read a step apart


def test_ssm_from_sumo_is_worse_with_a_tighter_gap(tmp_path):
    sc = scenario.get("adlershof_follow")
    figures = {}
    for margin, headway in ((2.0, 0.8), (8.0, 3.0)):
        out = tmp_path / f"ssm-{margin}.xml"
        r = loop.run(
            sc,
            sc.case("native"),
            ssm_file=out,
            duration_s=75,
            params={
                "lane_prefer": "KEEP",
                "common.safe_distance_margin": margin,
                "common.idling_time": headway,
            },
        )
        assert out.is_file() and r.ssm is not None and r.ssm["conflicts"] >= 1
        figures[margin] = r.ssm
    tight, loose = figures[2.0], figures[8.0]
    assert tight["min_ttc_s"] is not None and tight["min_ttc_s"] > 0
    assert tight["min_ttc_s"] < (loose["min_ttc_s"] or math.inf)
    assert metrics.measure(r, "ssm_min_ttc_s", {}).value == (loose["min_ttc_s"] or math.inf)
    # to the lead alone (not a car closing in from behind at the light): the gap decides it
    to_lead = {
        m: f["by_foe"].get("lead", {}).get("min_ttc_s", math.inf) for m, f in figures.items()
    }
    assert to_lead[2.0] < 3.0 < to_lead[8.0]
    assert metrics.measure(r, "ssm_min_ttc_s", {"foe": "lead"}).value == to_lead[8.0]


def test_the_follow_case_judges_sumos_ttc_to_the_lead_and_fails_without_its_instruction():
    sc = scenario.get("adlershof_follow")
    case = sc.case("farther")
    (ttc,) = [e for e in case.expect if e.metric == "ssm_min_ttc_s"]
    assert ttc.args == {"foe": "lead"}
    # no ssm_file: the case's expectation turns SUMO's device on by itself (as in regress)
    r = loop.run(sc, case)
    assert r.ssm is not None and r.ssm["by_foe"]["lead"]["min_ttc_s"] is not None
    ok = metrics.check(r, ttc)
    assert ok.passed and ok.actual >= ttc.min + 0.3  # with a margin, not by a hair
    # the same case with its instruction removed: the gap stays 4 m + 2 s and the check fails
    bare = loop.run(sc, dataclasses.replace(case, submissions=()))
    assert not [e for e in bare.trace.events if e.kind == "applied"]
    failed = metrics.check(bare, ttc)
    assert not failed.passed and failed.actual <= ttc.min - 0.3


def test_run_a_users_sumocfg_with_a_spoken_instruction(tmp_path):
    summary, ssm, trip = tmp_path / "s.json", tmp_path / "ssm.xml", tmp_path / "trip.xml"
    cmd = [
        *CLI,
        "run",
        "--sumocfg",
        str(FOKR),
        "--ego-from",
        "1",
        "--ego-to",
        "-3",
        "--duration",
        "60",
        "--say",
        "keep a larger distance from the car in front",
        "--at",
        "10",
        "--summary",
        str(summary),
        "--ssm",
        str(ssm),
        "--tripinfo",
        str(trip),
        "--quiet",
    ]
    p = subprocess.run(cmd, check=False, capture_output=True, text=True, env=_env(), timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    d = json.loads(summary.read_text())
    applied = [e for e in d["events"] if e["kind"] == "applied"]
    # the configuration begins at 15:00:00; the instruction's time counts from there
    assert applied and applied[0]["time_s"] == pytest.approx(54010.0, abs=0.2)
    assert d["ego"] == "ego" and d["tripinfo"]["routeLength"] > 0 and d["params_restored"]


@pytest.mark.parametrize(
    "args, words",
    [
        (["--ego-from", "nowhere", "--ego-to", "-3"], "Unknown from edge 'nowhere'"),
        (["--ego", "no_such_vehicle", "--duration", "3"], "never entered the network"),
        (["--ego-from", "1"], "--ego-from and --ego-to go together"),
    ],
)
def test_bad_ego_is_one_line_and_exit_2(args, words):
    cmd = [*CLI, "run", "--sumocfg", str(FOKR), *args, "--quiet"]
    p = subprocess.run(cmd, check=False, capture_output=True, text=True, env=_env(), timeout=600)
    assert p.returncode == 2 and words in p.stderr and "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1


def _env() -> dict:
    root = str(Path(__file__).resolve().parents[1])
    return {**os.environ, "PYTHONPATH": os.pathsep.join([root, os.environ.get("PYTHONPATH", "")])}


GUI_RUN_S = 240  # the CLI's whole GUI run; measured 15-20 s on two shared cores


def _run_bounded(cmd: list[str], env: dict, timeout: float) -> subprocess.CompletedProcess:
    """Run ``cmd`` in its own process group with a deadline; whatever happens, nothing of it
    (the CLI, its sumo-gui child) outlives this call."""
    p = subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        start_new_session=True,
    )
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, 9)
        p.communicate()
        pytest.fail(f"the GUI run did not end within {timeout} s: killed it")
    try:
        os.killpg(p.pid, 0)  # a member of the group is still alive: a process left behind
    except ProcessLookupError:
        left = False
    else:
        os.killpg(p.pid, 9)
        left = True
    assert not left, "the GUI run left a process behind (sumo-gui?)"
    return subprocess.CompletedProcess(cmd, p.returncode, out, err)


def test_gui_tracks_and_highlights_the_ego_and_shows_the_events(tmp_path, display):
    shot, summary = tmp_path / "gui.png", tmp_path / "s.json"
    cmd = [
        *CLI,
        "run",
        "adlershof_zebra",
        "--case",
        "larger_margin",
        "--gui",
        "--duration",
        "15",
        "--screenshot",
        str(shot),
        "--summary",
        str(summary),
        "--quiet",
    ]
    p = _run_bounded(cmd, {**_env(), "DISPLAY": display}, GUI_RUN_S)
    assert p.returncode == 0, p.stdout + p.stderr
    import numpy as np
    from PIL import Image

    img = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    h, w, _ = img.shape
    centre = img[h // 2 - 60 : h // 2 + 60, w // 2 - 60 : w // 2 + 60]
    r, g, b = centre[..., 0], centre[..., 1], centre[..., 2]
    red = int(((r > 200) & (g < 60) & (b < 60)).sum())  # the ego's highlight ring
    yellow = int(((r > 200) & (g > 200) & (b < 60)).sum())  # the event marker
    dark = int((img.max(axis=2) < 40).sum())
    assert (
        red > 20 and yellow > 20 and dark > 1000
    )  # tracked (centred), highlighted, event shown, a map drawn
    d = json.loads(summary.read_text())
    assert d["steps"] > 100 and any(e["kind"] == "applied" for e in d["events"])


def test_a_gui_that_stops_answering_ends_the_run_with_one_line_and_no_process_left(
    display, monkeypatch, scenarios
):
    from flexsim.harness.loop import Termination
    from flexsim.sim import gui

    monkeypatch.setenv("DISPLAY", display)
    g = gui.Gui(call_timeout_s=3.0)
    frozen = []

    def freeze(status):
        if status.time_s >= 4.0 and not frozen:  # the GUI hangs in the middle of the run
            os.kill(g.pid, signal.SIGSTOP)
            frozen.append(g.pid)
        return ()

    sc = scenarios["adlershof_zebra"]
    r = loop.run(sc, sc.case("larger_margin"), duration_s=15, gui=g, on_step=freeze)
    assert frozen and r.termination == Termination.ERROR
    assert "did not answer a TraCI call within 3 s: stopped it" in r.error
    with pytest.raises(ProcessLookupError):  # killed and reaped: nothing left behind
        os.kill(frozen[0], 0)
    assert r.steps < 100  # it ended where the GUI froze (4 s of 15), not at the time limit


def test_gui_on_a_display_that_does_not_open_is_one_line_and_exit_2():
    cmd = [*CLI, "run", "adlershof_zebra", "--gui", "--duration", "5", "--quiet"]
    p = _run_bounded(cmd, {**_env(), "DISPLAY": ":9876"}, GUI_RUN_S)
    assert p.returncode == 2 and "sumo-gui did not start" in p.stderr, p.stderr
    assert "unable to open display" in p.stderr and "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1


def test_a_walker_alongside_the_ego_on_a_walking_area_is_no_reason_to_stop_hard():
    """The 2.4 km arterial (Rudower Chaussee, 46039050#0 -> 40191607#1) among the scenario's 200
    walkers. At t=193 s walker pw14 walks beside the ego on a junction's walking area, 3.9 m to
    its right and parallel to it, drifting towards its path by 2 cm/s: that counted as walking
    into the path, and the ego (at 3.3 m/s) braked to a stop "0.25 m" from them, the run's
    smallest pedestrian gap, with nobody anywhere near its path. Someone who would need over a
    minute to reach the path is not walking into it; the ego still stops for pw14 at the crossing
    just before, where they stand at its end."""
    sc = scenario.get("adlershof")
    ego = dataclasses.replace(sc.sumo.ego, from_edge="46039050#0", to_edge="40191607#1")
    sc = dataclasses.replace(sc, sumo=dataclasses.replace(sc.sumo, ego=ego))
    r = loop.run(sc, sc.case("native"), duration_s=200)
    assert (
        r.error is None
        and r.collisions == []
        or all("ego" not in (c["collider"], c["victim"]) for c in r.collisions)
    )
    tr = r.trace
    stops = [
        (t, c)
        for t, c in zip(tr.time_s, tr.constraints, strict=True)
        if c.endswith("pedestrian pw14")
    ]
    assert stops and all(t < 190.0 for t, _ in stops), stops[-3:]  # the crossing, not beside
    while_beside = [v for t, v in zip(tr.time_s, tr.ego_speed_mps, strict=True) if 192 <= t <= 196]
    assert min(while_beside) > 0.5  # it kept going (it slows behind a car there, no stop)
    assert metrics.measure(r, "min_gap_m", {"to": "pedestrian"}).value >= 0.9  # stop margin 1 m
