"""The committed figures under viz/ are current: each was drawn from the inputs it records.

viz/make.py records, per figure, a SHA-256 over the files it is drawn from (the drawing code, the
scenario, the sweep file); a change to any of them without regenerating the figure fails here.
Pixels are not compared (viewer, fonts and GPU differ between machines)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _make():
    spec = importlib.util.spec_from_file_location("viz_make", ROOT / "viz" / "make.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_every_figure_is_recorded_and_current():
    make = _make()
    recorded = json.loads((ROOT / "viz" / "figures.json").read_text())
    assert set(recorded) == set(make.FIGURES)
    assert make.stale() == [], "regenerate with: .venv/bin/python viz/make.py --stale"


def test_a_changed_input_makes_its_figure_stale(tmp_path, monkeypatch):
    make = _make()
    (tmp_path / "viz").mkdir()
    (tmp_path / "code.py").write_text("draw()\n")
    (tmp_path / "viz" / "f.png").write_bytes(b"png")
    monkeypatch.setattr(make, "ROOT", tmp_path)
    monkeypatch.setattr(make, "VIZ", tmp_path / "viz")
    monkeypatch.setattr(make, "MANIFEST", tmp_path / "viz" / "figures.json")
    monkeypatch.setattr(make, "FIGURES", {"f.png": ["code.py"]})
    (tmp_path / "viz" / "figures.json").write_text(
        json.dumps({"f.png": {"sha256": make.digest(["code.py"])}})
    )
    assert make.stale() == []
    (tmp_path / "code.py").write_text("draw(better)\n")
    assert make.stale() == ["f.png"]
