"""A finished (or partial) sweep's analysis and the files it leaves behind.

``out/`` gets ``results.csv`` and ``results.parquet`` (one row per point), ``derived.yaml`` (the
derived rule in the ``rules/`` format), ``rules/`` (the shipped rule base with the derived rule
swapped in, loadable with ``flexsim rules --check --dir``) and ``summary.json``; the plot goes to
``<out>/plot.png`` unless told otherwise.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from flexsim.core import resources
from flexsim.rules import base as rulebase
from flexsim.sweep import derive, ruleout
from flexsim.sweep.derive import Bound, Region
from flexsim.sweep.point import observed
from flexsim.sweep.spec import Sweep


@dataclass
class Analysis:
    counts: dict[str, int]
    region: Region | None
    bounds: list[Bound] = field(default_factory=list)
    admitted_unsafe: list[int] = field(
        default_factory=list
    )  # grid indices the rule lets through, not safe
    rule: dict[str, Any] | None = None
    hand_rule: dict[str, Any] | None = None
    rule_file: Path | None = None
    notes: list[str] = field(default_factory=list)


def grid_index(sweep: Sweep, row: dict[str, Any]) -> tuple[int, ...]:
    idx = []
    for a in sweep.axes:
        v = float(row[a.name])
        idx.append(min(range(len(a.values)), key=lambda i: abs(a.values[i] - v)))
    return tuple(idx)


def acceptable(sweep: Sweep, row: dict[str, Any]) -> bool:
    return row["outcome"] == "safe" or (
        row["outcome"] == "no_goal" and not sweep.safe["require_goal"]
    )


def analyse(sweep: Sweep, rows: list[dict[str, Any]], rules_dir: Path | None = None) -> Analysis:
    counts = {k: 0 for k in ("safe", "no_goal", "unsafe", "error")}
    for r in rows:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    notes = []
    safe = np.zeros(sweep.shape, dtype=bool)  # a point not run is not known safe
    for r in rows:
        r["_idx"] = grid_index(sweep, r)
        safe[r["_idx"]] = acceptable(sweep, r)
    full = [k for k, a in enumerate(sweep.axes) if a.condition is None]
    values = [a.values for a in sweep.axes]
    region = derive.largest_safe_region(safe, values, full)
    if region is None:
        notes.append(
            "no region of the grid is safe over every value of the axes a rule cannot observe "
            f"({', '.join(sweep.axes[k].name for k in full) or 'none'}): no rule derived"
        )
        return Analysis(counts, None, notes=notes)
    if len(rows) < math.prod(sweep.shape):
        notes.append(
            f"{math.prod(sweep.shape) - len(rows)} points were not run: they count as not safe"
        )
    # an axis may bound several conditions (when the instruction comes decides speed and distance)
    targets = [
        derive.Target(k, a.name, c, a.bound) for k, a in enumerate(sweep.axes) for c in a.conditions
    ]
    bounds = derive.bounds(
        rows, region, targets, lambda r: r["_idx"], observed, lambda r: acceptable(sweep, r)
    )
    for b in bounds:
        notes += [f"{b.condition}: {n}" for n in b.notes]
    adm = derive.admitted(
        rows, [b for b in bounds if b.min is not None or b.max is not None], observed
    )
    bad = [int(r["index"]) for r in adm if not acceptable(sweep, r)]
    if bad:
        notes.append(
            f"the derived bounds admit {len(bad)} grid point(s) that are not safe (indices {bad[:10]}): "
            "what the ego observes does not separate them from the safe ones"
        )
    an = Analysis(counts, region, bounds, bad, notes=notes)
    if sweep.rule_id:
        rdir = rules_dir or rulebase.DEFAULT_DIR
        rfile, hand = ruleout.find_rule(rdir, sweep.rule_id, sweep.rule_file)
        rel = _rel(sweep.path)
        an.rule = ruleout.derive_rule(hand, sweep, bounds, rel)
        an.hand_rule, an.rule_file = hand, rfile
    return an


def _rel(p: Path) -> str:
    return resources.display(p)


def _table_rows(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    out = []
    for r in rows:
        d = {k: v for k, v in r.items() if not k.startswith("_")}
        d["goal_value"] = None if d.get("goal_value") is None else str(d["goal_value"])
        for k, v in d.items():
            if isinstance(v, bool) and k not in ("goal_reached", "obs_in_junction"):
                d[k] = int(v)
        out.append(d)
    return out


def preload() -> None:
    """Import what :func:`write` needs (pyarrow, matplotlib: 1-2 s) ahead of it. ``flexsim
    sweep`` calls this in a thread while the points run, when its process only waits for the
    workers: otherwise the imports came after the last point, a serial step of every sweep."""
    import matplotlib
    import pyarrow.parquet  # noqa: F401

    matplotlib.use("Agg")  # headless, as flexsim.sweep.plot draws
    import matplotlib.pyplot


def write(
    sweep: Sweep,
    rows: list[dict[str, Any]],
    an: Analysis,
    out: Path,
    *,
    plot_path: Path | None,
    rules_dir: Path | None = None,
    extra: dict[str, Any] | None = None,
) -> dict[str, Path]:
    import csv

    import pyarrow as pa
    import pyarrow.parquet as pq

    files: dict[str, Path] = {}
    out.mkdir(parents=True, exist_ok=True)
    table = _table_rows(rows)
    cols: list[str] = []
    for r in table:
        cols += [k for k in r if k not in cols]
    with (out / "results.csv").open("w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(table)
    files["csv"] = out / "results.csv"
    arrays = {}
    for c in cols:
        vals = [r.get(c) for r in table]
        kinds = {type(v) for v in vals if v is not None}
        if kinds <= {int, float} and float in kinds:
            vals = [None if v is None else float(v) for v in vals]
        elif len(kinds) > 1:
            vals = [None if v is None else str(v) for v in vals]
        arrays[c] = pa.array(vals)
    pq.write_table(pa.table(arrays), out / "results.parquet")
    files["parquet"] = out / "results.parquet"
    if an.rule is not None and an.rule_file is not None:
        family = f"derived_{sweep.name}"
        (out / "derived.yaml").write_text(
            ruleout.render_file(sweep, [an.rule], family), encoding="utf-8"
        )
        files["rule"] = out / "derived.yaml"
        files["rules_dir"] = ruleout.swap_into(
            rules_dir or rulebase.DEFAULT_DIR, out / "rules", an.rule_file, an.rule
        ).parent
    if plot_path is not None and len(sweep.axes) <= 3 and rows:
        from flexsim.sweep import plot

        annotate = (
            "min_ttc_vehicle_s"
            if any(r.get("min_ttc_vehicle_s") is not None for r in rows)
            else None
        )
        files["plot"] = plot.plot(sweep, rows, an.region, plot_path, annotate, an.bounds)
    summary = {
        "sweep": sweep.name,
        "file": str(sweep.path),
        "scenario": sweep.scenario,
        "grid": sweep.grid_text(),
        "points": len(rows),
        "counts": an.counts,
        "region": None
        if an.region is None
        else {
            a.name: {
                "from": a.values[an.region.lo[k]],
                "to": a.values[an.region.hi[k]],
                "margin_below": an.region.face_margins[k][0],
                "margin_above": an.region.face_margins[k][1],
            }
            for k, a in enumerate(sweep.axes)
        },
        "region_points": None if an.region is None else an.region.size,
        "bounds": [asdict(b) for b in an.bounds],
        "admitted_not_safe": an.admitted_unsafe,
        "rule": an.rule,
        "hand_written_rule": an.hand_rule,
        "notes": an.notes,
        "files": {k: str(v) for k, v in files.items()},
        **(extra or {}),
    }
    (out / "summary.json").write_text(
        json.dumps(summary, indent=2, default=str) + "\n", encoding="utf-8"
    )
    files["summary"] = out / "summary.json"
    return files


def apply(an: Analysis) -> Path:
    """Swap the derived rule into the shipped rule file (its comments and other rules untouched)."""
    assert an.rule is not None and an.rule_file is not None
    text = an.rule_file.read_text(encoding="utf-8")
    new = ruleout.replace_in_text(text, an.rule["id"], ruleout.render_rule(an.rule))
    _, errs = rulebase.parse_file(new, str(an.rule_file))
    if errs:
        raise rulebase.RuleError(errs)
    an.rule_file.write_text(new, encoding="utf-8")
    return an.rule_file
