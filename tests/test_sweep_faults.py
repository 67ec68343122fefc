"""Sweep results under kills (issue 12): a kill at any byte of ``points.jsonl`` leaves a file that
``--resume`` reads, and after it every grid point is in the file exactly once.

Fault injection two ways: the finished file cut at a random byte (hypothesis picks it; a kill
while writing leaves exactly such a prefix), and a real sweep process killed with SIGKILL at a
random moment.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from flexsim import cli
from flexsim.sweep import execute, spec

ROOT = Path(__file__).resolve().parents[1]


def examples(n: int) -> int:
    """Examples per property: ``FLEXSIM_FUZZ_SCALE=10`` runs ten times as many (a longer campaign)."""
    return n * int(os.environ.get("FLEXSIM_FUZZ_SCALE", "1"))


def sweep_file(folder: Path) -> Path:
    # four short points: what is measured here is the file, not the outcome
    data = {
        "name": "kill",
        "scenario": "broken_light",
        "case": "native",
        "program": str(ROOT / "scenarios/broken_light/ignore_light.yaml"),
        "duration_s": 4,
        "axes": {"at_s": {"values": [1, 2]}, "cross_vph": {"values": [0, 400]}},
        "goal": {"metric": "reached_edge", "args": {"edge": "JE"}, "equals": True},
    }
    p = folder / "kill.yaml"
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def indices(path: Path) -> list[int]:
    lines = path.read_text().splitlines()
    assert json.loads(lines[0])["fingerprint"]  # the header survives
    return sorted(json.loads(x)["index"] for x in lines[1:])  # every line parses


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """One complete run of the sweep: its points.jsonl is the reference."""
    d = tmp_path_factory.mktemp("sweep")
    sweep = spec.load(sweep_file(d))
    ex = execute.execute(sweep, d / "out")
    assert ex.complete
    return sweep, (d / "out" / execute.POINTS_FILE).read_bytes()


@settings(
    max_examples=examples(5),
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(cut=st.floats(min_value=0.0, max_value=1.0))
def test_property_a_file_cut_at_any_byte_resumes_to_every_point_exactly_once(
    finished, tmp_path, cut
):
    sweep, data = finished
    out = tmp_path / f"out-{cut!r}"
    out.mkdir()
    path = out / execute.POINTS_FILE
    path.write_bytes(data[: round(cut * len(data))])
    ex = execute.execute(sweep, out, resume=True)
    assert ex.complete and sorted(r["index"] for r in ex.rows) == [0, 1, 2, 3]
    assert indices(path) == [0, 1, 2, 3]  # exactly once each, no glued or partial line
    assert ex.ran + ex.resumed == 4


def test_an_empty_points_file_does_not_make_resume_refuse(finished, tmp_path):
    sweep, _ = finished
    (tmp_path / execute.POINTS_FILE).write_text("")
    ex = execute.execute(sweep, tmp_path, resume=True, max_points=1)
    assert ex.ran == 1
    ex = execute.execute(sweep, tmp_path, resume=True)  # the header was written: resume works on
    assert (
        ex.complete and ex.resumed == 1 and indices(tmp_path / execute.POINTS_FILE) == [0, 1, 2, 3]
    )


def test_the_reported_glued_line_case(finished, tmp_path):
    # a kill mid-line, then a resumed run appended its next row to that half line: 36/36 shown
    # with 35 unique points. Now the half line is cut off before anything is appended.
    sweep, data = finished
    lines = data.decode().splitlines(keepends=True)
    (tmp_path / execute.POINTS_FILE).write_text("".join(lines[:3]) + lines[3][:20])
    ex = execute.execute(sweep, tmp_path, resume=True)
    assert (ex.ran, ex.resumed) == (2, 2) and indices(tmp_path / execute.POINTS_FILE) == [
        0,
        1,
        2,
        3,
    ]


@pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs SIGKILL")
@settings(
    max_examples=examples(2),
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(after=st.floats(min_value=0.5, max_value=6.0))
def test_property_a_sweep_killed_at_a_random_moment_resumes_exactly_once(tmp_path, after):
    d = tmp_path / f"k{after!r}"
    d.mkdir()
    f, out = sweep_file(d), d / "out"
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
    }
    p = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "flexsim.cli.main",
            "sweep",
            str(f),
            "--out",
            str(out),
            "--plot",
            str(d / "p.png"),
            "--quiet",
        ],
        env=env,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    time.sleep(after)
    os.killpg(p.pid, signal.SIGKILL)  # the sweep and its workers, at whatever byte they were
    p.wait()
    rc = cli.main(
        ["sweep", str(f), "--out", str(out), "--plot", str(d / "p.png"), "--quiet", "--resume"]
    )
    assert rc in (0, 1)
    assert indices(out / execute.POINTS_FILE) == [0, 1, 2, 3]
    shutil.rmtree(d)
