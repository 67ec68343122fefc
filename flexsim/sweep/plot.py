"""Plots of a sweep's outcomes and its derived safe region (matplotlib, headless Agg backend).

Two panels. Left, the grid as swept: one cell per point, every axis categorical (evenly spaced,
one tick per value, whatever the numbers), the derived safe region outlined. Right, what the
rule sees: each point placed at the value the ego *observed* when the instruction came (its speed,
its distance to the pedestrian, ...), which is the quantity the derived rule bounds, with the
bound drawn across; without it a bound "speed <= 0.51 m/s" cannot be read off a grid of
submission times. The legend says what "safe" means for this sweep (its thresholds), and a cell
that is safe although its TTC is below the limit is marked: the baseline explains it.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

COLOURS = {
    "safe": "#3a9d5d",
    "no_goal": "#a8d5b5",
    "unsafe": "#d1453b",
    "error": "#555555",
    "missing": "#ffffff",
}
LABELS = {
    "safe": "safe",
    "no_goal": "safe, goal missed",
    "unsafe": "unsafe",
    "error": "error",
    "missing": "not run",
}
CONDITION_LABELS = {
    "speed_mps": "speed when the instruction came (m/s)",
    "stopped_for_s": "time stopped when the instruction came (s)",
    "obstacle": "distance to the obstacle when the instruction came (m)",
    "pedestrian": "distance to the pedestrian when the instruction came (m)",
    "traffic_light": "distance to the light when the instruction came (m)",
    "lead_vehicle": "gap to the vehicle ahead when the instruction came (m)",
    "oncoming_gap_m": "oncoming gap when the instruction came (m)",
}

CONDITION_UNITS = {
    "speed_mps": "m/s",
    "stopped_for_s": "s",
    "obstacle": "m",
    "pedestrian": "m",
    "traffic_light": "m",
    "lead_vehicle": "m",
    "oncoming_gap_m": "m",
}

CELL_LABELS = {"min_ttc_vehicle_s": "smallest TTC to a vehicle after the instruction (s)"}


def safe_text(sweep) -> str:
    """What 'safe' means in this sweep, from its thresholds."""
    s = sweep.safe
    parts = []
    if s.get("max_collisions") is not None:
        parts.append(
            "no collision" if s["max_collisions"] == 0 else f"<= {s['max_collisions']} collisions"
        )
    if s.get("min_ttc_vehicle_s") is not None:
        parts.append(f"TTC to vehicles >= {s['min_ttc_vehicle_s']:g} s")
    if s.get("min_ttc_person_s") is not None:
        parts.append(f"TTC to people >= {s['min_ttc_person_s']:g} s")
    if s.get("max_decel_mps2") is not None:
        parts.append(
            f"braking <= {s['max_decel_mps2']:g} m/s^2 over {s.get('decel_window_s', 0.5):g} s"
        )
    if s.get("min_gap_pedestrian_m") is not None:
        parts.append(f"gap to people >= {s['min_gap_pedestrian_m']:g} m")
    if s.get("min_oncoming_gap_m") is not None:
        parts.append(f"oncoming gap >= {s['min_oncoming_gap_m']:g} m")
    text = "safe: " + ", ".join(parts) + " (from the instruction on)"
    if sweep.baseline:
        text += ",\nor no worse than the same point without the instruction"
    return text


def _action_text(sweep) -> str:
    swept = next((a for a in sweep.axes if a.knob.kind == "value"), None)
    if swept is not None:
        unit = "" if swept.knob.unit in ("", "-") else f" {swept.knob.unit}"
        values = ", ".join(f"{v:g}" for v in swept.values)
        return "; ".join(f"{a['paramSelect']} set to {values}{unit}" for a in sweep.program)
    return "; ".join(f"{a['paramSelect']} = {_fmt(a['configAction'])}" for a in sweep.program)


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    return f"{v:g}" if isinstance(v, float) else str(v)


def _axis_label(sweep, a) -> str:
    return (
        a.label.replace("value", sweep.program[0]["paramSelect"], 1)
        if a.knob.kind == "value"
        else a.label
    )


def plot(
    sweep,
    rows: list[dict[str, Any]],
    region,
    out: Path,
    annotate: str | None = None,
    bounds: list[Any] | tuple[Any, ...] = (),
) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle

    from flexsim.sweep.point import observed

    classes = list(COLOURS)
    axes = sweep.axes
    by_index = {tuple(r["_idx"]): r for r in rows}
    nx = len(axes[0].values)
    ny = len(axes[1].values) if len(axes) > 1 else 1
    # axes beyond the second are folded in: a cell shows the worst outcome over them and how many
    # of its points are not safe
    worst = ("safe", "no_goal", "unsafe", "error")
    cells: dict[tuple[int, int], list[dict[str, Any]]] = {}
    for idx, r in by_index.items():
        cells.setdefault((idx[0], idx[1] if len(axes) > 1 else 0), []).append(r)
    grid = [[classes.index("missing")] * nx for _ in range(ny)]
    text = [[""] * nx for _ in range(ny)]
    lim = sweep.safe.get(annotate) if annotate else None
    excused = False
    for (i, j), rs in cells.items():
        grid[j][i] = classes.index(max((r["outcome"] for r in rs), key=worst.index))
        if len(axes) > 2:
            bad = sum(r["outcome"] in ("unsafe", "error") for r in rs)
            text[j][i] = f"{bad}/{len(rs)}" if bad else ""
        elif annotate and rs[0].get(annotate) is not None:
            v = rs[0][annotate]
            shown = "inf" if v == math.inf else f"{v:.1f}" if isinstance(v, float) else str(v)
            # below the limit yet safe: the same point without the instruction was as bad
            if (
                lim is not None
                and isinstance(v, int | float)
                and v < lim
                and rs[0]["outcome"] in ("safe", "no_goal")
            ):
                shown += "*"
                excused = True
            text[j][i] = shown
    cond_axis = next((k for k, a in enumerate(axes) if a.condition), None)
    two = cond_axis is not None
    fig, panels = plt.subplots(
        1,
        2 if two else 1,
        squeeze=False,
        figsize=(max(5.0, 0.45 * nx + 2.0) + (5.0 if two else 0.0), max(3.2, 0.45 * ny + 2.6)),
        gridspec_kw={"width_ratios": [max(1.0, nx / 8), 1.0]} if two else None,
    )
    ax = panels[0][0]
    ax.imshow(
        grid,
        origin="lower",
        cmap=ListedColormap([COLOURS[c] for c in classes]),
        vmin=-0.5,
        vmax=len(classes) - 0.5,
        aspect="auto",
    )
    for i in range(nx):
        for j in range(ny):
            if text[j][i]:
                ax.text(i, j, text[j][i], ha="center", va="center", fontsize=7, color="black")
    ax.set_xticks(
        range(nx), [f"{v:g}" for v in axes[0].values], fontsize=8, rotation=45 if nx > 10 else 0
    )
    ax.set_xlabel(_axis_label(sweep, axes[0]) + "  (one column per value)", fontsize=9)
    if len(axes) > 1:
        ax.set_yticks(range(ny), [f"{v:g}" for v in axes[1].values], fontsize=8)
        ax.set_ylabel(_axis_label(sweep, axes[1]), fontsize=9)
    else:
        ax.set_yticks([])
    if region is not None:
        x0, x1 = region.lo[0], region.hi[0]
        y0, y1 = (region.lo[1], region.hi[1]) if len(axes) > 1 else (0, 0)
        ax.add_patch(
            Rectangle(
                (x0 - 0.5, y0 - 0.5),
                x1 - x0 + 1,
                y1 - y0 + 1,
                fill=False,
                lw=2.5,
                edgecolor="black",
            )
        )
    cell_note = ""
    if len(axes) > 2:
        cell_note = "cell: unsafe points over " + ", ".join(a.name for a in axes[2:])
    elif annotate:
        what = CELL_LABELS.get(annotate, annotate)
        cell_note = f"cell: {what}" + (
            "\n* below the limit, and as low without the instruction" if excused else ""
        )
    ax.set_title("Outcome per grid point" + (f"\n{cell_note}" if cell_note else ""), fontsize=9)

    if two:
        bx = panels[0][1]
        a = axes[cond_axis]
        other = next((k for k in range(len(axes)) if k != cond_axis), None)
        xs, ys, cs, far = [], [], [], []
        for r in rows:
            v = observed(r, a.condition)
            if v is None:
                continue
            y = r["_idx"][other] if other is not None else 0
            if not math.isfinite(v):
                far.append((y, r["outcome"]))
                continue
            xs.append(v)
            ys.append(y + (0.12 * ((r["_idx"][2] % 5) - 2) if len(axes) > 2 else 0.0))
            cs.append(COLOURS[r["outcome"]])
        bx.scatter(xs, ys, c=cs, s=28, edgecolors="black", linewidths=0.3, zorder=3)
        if far and xs:
            right = max(xs) * 1.08 + 1
            bx.scatter(
                [right] * len(far),
                [y for y, _ in far],
                c=[COLOURS[o] for _, o in far],
                marker=">",
                s=28,
                edgecolors="black",
                linewidths=0.3,
                zorder=3,
            )
            bx.annotate("not perceived", (right, -0.45), fontsize=7, ha="center")
        for b in bounds:
            if b.condition != a.condition:
                continue
            for val, side in ((b.min, ">="), (b.max, "<=")):
                if val is not None:
                    bx.axvline(val, color="black", lw=1.8, ls="--", zorder=2)
                    unit = CONDITION_UNITS.get(a.condition, "")
                    bx.annotate(
                        f"derived rule: {side} {val:g} {unit}",
                        (val, (ny - 1) + 0.35 if other is not None else 0.35),
                        fontsize=8,
                        ha="left",
                        xytext=(4, 0),
                        textcoords="offset points",
                    )
        bx.set_xlabel(CONDITION_LABELS.get(a.condition, a.condition), fontsize=9)
        if other is not None:
            bx.set_yticks(
                range(len(axes[other].values)), [f"{v:g}" for v in axes[other].values], fontsize=8
            )
            bx.set_ylabel(_axis_label(sweep, axes[other]), fontsize=9)
            bx.set_ylim(-0.6, len(axes[other].values) - 0.4)
        else:
            bx.set_yticks([])
        bx.grid(axis="x", alpha=0.3)
        bx.set_title("What the rule sees: the bounded quantity", fontsize=9)

    present = sorted({c for row in grid for c in row} | {classes.index(r["outcome"]) for r in rows})
    handles = [
        Patch(
            color=COLOURS[classes[c]],
            label=safe_text(sweep) if classes[c] == "safe" else LABELS[classes[c]],
        )
        for c in present
    ]
    if region is not None:
        handles.append(
            Patch(fill=False, edgecolor="black", lw=2, label="derived safe region (grid)")
        )
    if two and any(
        b.condition == axes[cond_axis].condition and (b.min is not None or b.max is not None)
        for b in bounds
    ):
        handles.append(Line2D([], [], color="black", ls="--", label="derived rule bound"))
    fig.legend(
        handles=handles, fontsize=7.5, loc="lower center", ncol=min(3, len(handles)), frameon=False
    )
    fig.suptitle(
        f"Sweep {sweep.name}: {_action_text(sweep)}, scenario {sweep.scenario}"
        + (f"/{sweep.case}" if sweep.case else ""),
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0.12 if sweep.baseline else 0.09, 1, 1))
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
