"""Plots of a sweep's outcomes and its derived safe region (matplotlib, headless Agg backend)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

COLOURS = {"safe": "#3a9d5d", "no_goal": "#a8d5b5", "unsafe": "#d1453b", "error": "#555555", "missing": "#ffffff"}
LABELS = {"safe": "safe", "no_goal": "safe, goal missed", "unsafe": "unsafe", "error": "error", "missing": "not run"}


def plot(sweep, rows: list[dict[str, Any]], region, out: Path, annotate: str | None = None) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch, Rectangle

    classes = list(COLOURS)
    axes = sweep.axes
    by_index = {tuple(r["_idx"]): r for r in rows}
    if len(axes) == 1:
        nx, ny = len(axes[0].values), 1
    else:
        nx, ny = len(axes[0].values), len(axes[1].values)
    # axes beyond the second are folded in: a cell shows the worst outcome over them and how many
    # of its points are not safe
    worst = ("safe", "no_goal", "unsafe", "error")
    cells: dict[tuple[int, int], list[dict[str, Any]]] = {}
    for idx, r in by_index.items():
        cells.setdefault((idx[0], idx[1] if len(axes) > 1 else 0), []).append(r)
    grid = [[classes.index("missing")] * nx for _ in range(ny)]
    text = [[""] * nx for _ in range(ny)]
    for (i, j), rs in cells.items():
        grid[j][i] = classes.index(max((r["outcome"] for r in rs), key=worst.index))
        if len(axes) > 2:
            bad = sum(r["outcome"] in ("unsafe", "error") for r in rs)
            text[j][i] = f"{bad}/{len(rs)}" if bad else ""
        elif annotate and rs[0].get(annotate) is not None:
            v = rs[0][annotate]
            text[j][i] = f"{v:.1f}" if isinstance(v, float) and v != float("inf") else ("inf" if v == float("inf") else str(v))
    if len(axes) > 2:
        annotate = "unsafe points over " + ", ".join(a.name for a in axes[2:])
    fig, ax = plt.subplots(figsize=(max(5.0, 0.55 * nx + 2.5), max(2.4, 0.5 * ny + 1.8)))
    ax.imshow(grid, origin="lower", cmap=ListedColormap([COLOURS[c] for c in classes]), vmin=-0.5,
              vmax=len(classes) - 0.5, aspect="auto")
    for i in range(nx):
        for j in range(ny):
            if text[j][i]:
                ax.text(i, j, text[j][i], ha="center", va="center", fontsize=7, color="black")
    ax.set_xticks(range(nx), [f"{v:g}" for v in axes[0].values], fontsize=8, rotation=45 if nx > 12 else 0)
    def label(a) -> str:
        return a.label.replace("value", sweep.program[0]["paramSelect"], 1) if a.knob.kind == "value" else a.label

    ax.set_xlabel(label(axes[0]))
    if len(axes) > 1:
        ax.set_yticks(range(ny), [f"{v:g}" for v in axes[1].values], fontsize=8)
        ax.set_ylabel(label(axes[1]))
    else:
        ax.set_yticks([])
    if region is not None:
        x0, x1 = region.lo[0], region.hi[0]
        y0, y1 = (region.lo[1], region.hi[1]) if len(axes) > 1 else (0, 0)
        ax.add_patch(Rectangle((x0 - 0.5, y0 - 0.5), x1 - x0 + 1, y1 - y0 + 1, fill=False, lw=2.5,
                               edgecolor="black", label="derived safe region"))
    swept = any(a.knob.kind == "value" for a in axes)
    title = f"{sweep.name}: {sweep.scenario}, " + "; ".join(
        f"{a['paramSelect']} = {'(swept)' if swept else a['configAction']}" for a in sweep.program)
    ax.set_title(title + (f"\n(cells: {annotate})" if annotate else ""), fontsize=9)
    present = sorted({c for row in grid for c in row})
    handles = [Patch(color=COLOURS[classes[c]], label=LABELS[classes[c]]) for c in present]
    if region is not None:
        handles.append(Patch(fill=False, edgecolor="black", lw=2, label="derived safe region"))
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
