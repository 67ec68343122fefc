"""Hostile input at run time, the CLI side (issue 12): user text is never rich markup, and output
paths that cannot be written fail before the run, with one line and exit 2."""

from __future__ import annotations

import io
import json
import time

import pytest

from flexsim import cli

MARKUP = "slow down [/] please [bold red]now"


def test_rich_markup_in_a_sentence_is_shown_as_typed_in_run(capsys, monkeypatch):
    # it raised MarkupError ("[/]") and "[bold red]" vanished from the events table
    monkeypatch.setenv("COLUMNS", "250")  # one table row per event: the text is not wrapped
    rc = cli.main(["run", "pedestrian", "--say", MARKUP, "--at", "3", "--duration", "6"])
    out = capsys.readouterr().out
    assert rc == 0 and f'"{MARKUP}"' in out


def test_rich_markup_in_a_typed_line_keeps_the_drive_summary(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr("sys.stdin", io.StringIO(MARKUP + "\n"))
    summary = tmp_path / "d.json"
    rc = cli.main(
        ["drive", "pedestrian", "--speed", "0", "--duration", "6", "--summary", str(summary)]
    )
    out = capsys.readouterr().out
    assert rc == 0 and "[bold red]now" in out
    data = json.loads(summary.read_text())
    assert any(MARKUP in e["text"] for e in data["events"] if e["kind"] == "translated")


@pytest.mark.parametrize(
    "argv",
    [
        ["run", "pedestrian", "--summary", "/proc/x.json"],
        ["run", "pedestrian", "--rrd", "/proc/x.rrd"],
        ["run", "pedestrian", "--fcd", "/proc/nope/fcd.xml"],
        ["regress", "--junit", "/proc/j.xml"],
        ["regress", "--json", "/proc/j.json"],
        ["eval", "--json", "/proc/e.json"],
        ["sweep", "sweeps/pedestrian.yaml", "--out", "/proc/sweep"],
    ],
)
def test_an_output_path_that_cannot_be_written_fails_before_the_run(argv, capsys):
    t0 = time.perf_counter()
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "/proc/" in err and "Traceback" not in err
    assert time.perf_counter() - t0 < 20  # refused up front: no regression or evaluation ran


def test_an_output_path_that_is_a_folder_or_read_only_is_refused(tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    (ro / "s.json").write_text("{}")
    (ro / "s.json").chmod(0o444)
    import os

    for argv in (
        ["run", "pedestrian", "--summary", str(tmp_path)],
        *([["run", "pedestrian", "--summary", str(ro / "s.json")]] if os.geteuid() != 0 else []),
    ):
        assert cli.main(argv) == 2
        assert len(capsys.readouterr().err.strip().splitlines()) == 1
