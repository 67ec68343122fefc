"""From classified grid points to rule conditions (pure: no simulator, no files).

1. :func:`largest_safe_region`: the largest axis-aligned box of grid points that holds only safe
   points (counted in points; ties go to the box farthest from any point that is not safe), with
   the margin each face keeps from the nearest not-safe point beyond it. Axes the rule cannot
   observe (a traffic density, a seed) must be spanned whole: a rule cannot tell their values
   apart, so it has to be safe over all of them.
2. :func:`bounds`: the box in grid space becomes bounds on rule conditions, read from what the ego
   *observed* when the program was submitted (its speed, the distance to the obstacle, ...) over
   the points inside the box, on the sides where not-safe points lie beyond (or where the sweep
   file asks for a bound). The margin is the gap between a bound and the nearest not-safe
   observation on its side.
3. :func:`admitted`: which grid points the derived bounds would let through; a not-safe point
   among them means the observation does not separate safe from unsafe (reported, never hidden).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

MAX_BOXES = 3_000_000


@dataclass(frozen=True)
class Region:
    lo: tuple[int, ...]  # inclusive grid indices per axis
    hi: tuple[int, ...]
    size: int  # grid points inside
    # per axis: (margin below lo, margin above hi) in axis units to the nearest not-safe point
    # beyond that face within the box's span on the other axes; None: nothing beyond (grid edge
    # or safe all the way)
    face_margins: tuple[tuple[float | None, float | None], ...]
    nearest: tuple[int, ...] | None  # grid index of the nearest not-safe point (None: all safe)
    nearest_steps: float | None  # its distance to the box, in grid steps (Euclidean)

    def contains(self, idx: Sequence[int]) -> bool:
        return all(a <= i <= b for i, a, b in zip(idx, self.lo, self.hi, strict=True))

    def span(self, values: Sequence[Sequence[float]]) -> list[tuple[float, float]]:
        return [(v[a], v[b]) for v, a, b in zip(values, self.lo, self.hi, strict=True)]


def _prefix(bad: np.ndarray) -> np.ndarray:
    p = bad.astype(np.int64)
    for ax in range(p.ndim):
        p = p.cumsum(axis=ax)
    return np.pad(p, [(1, 0)] * p.ndim)


def _count(prefix: np.ndarray, lo: Sequence[int], hi: Sequence[int]) -> int:
    """Number of bad points in the box, by inclusion-exclusion over the prefix sums."""
    total = 0
    for corner in itertools.product((0, 1), repeat=len(lo)):
        idx = tuple(h + 1 if c else l for c, l, h in zip(corner, lo, hi, strict=True))
        sign = (-1) ** (len(lo) - sum(corner))
        total += sign * int(prefix[idx])
    return total


def _distance_steps(idx: Sequence[int], lo: Sequence[int], hi: Sequence[int]) -> float:
    return math.sqrt(sum(max(a - i, 0, i - b) ** 2 for i, a, b in zip(idx, lo, hi, strict=True)))


def largest_safe_region(
    safe: np.ndarray, values: Sequence[Sequence[float]] | None = None, full_axes: Sequence[int] = ()
) -> Region | None:
    """The largest all-safe axis-aligned box of the boolean grid ``safe`` (None: no safe box)."""
    safe = np.asarray(safe, dtype=bool)
    shape = safe.shape
    values = values or [list(range(n)) for n in shape]
    intervals = []
    for ax, n in enumerate(shape):
        if ax in full_axes:
            intervals.append([(0, n - 1)])
        else:
            intervals.append([(a, b) for a in range(n) for b in range(a, n)])
    if math.prod(len(i) for i in intervals) > MAX_BOXES:
        raise ValueError(
            f"grid {shape} has too many boxes for the exact search (at most {MAX_BOXES})"
        )
    prefix = _prefix(~safe)
    bad_idx = [tuple(int(x) for x in i) for i in np.argwhere(~safe)]
    best: list[tuple[tuple[int, ...], tuple[int, ...]]] = []
    best_size = 0
    for combo in itertools.product(*intervals):
        size = math.prod(b - a + 1 for a, b in combo)
        if size < best_size:
            continue
        lo = tuple(a for a, _ in combo)
        hi = tuple(b for _, b in combo)
        if _count(prefix, lo, hi):
            continue
        if size > best_size:
            best, best_size = [(lo, hi)], size
        else:
            best.append((lo, hi))
    if not best:
        return None

    def clearance(box):
        if not bad_idx:
            return math.inf
        return min(_distance_steps(i, *box) for i in bad_idx)

    lo, hi = max(best, key=lambda b: (clearance(b), [-x for x in b[0]]))
    margins = []
    for ax in range(len(shape)):
        below = above = None
        for i in bad_idx:
            if not all(lo[k] <= i[k] <= hi[k] for k in range(len(shape)) if k != ax):
                continue
            if i[ax] > hi[ax]:
                d = float(values[ax][i[ax]]) - float(values[ax][hi[ax]])
                above = d if above is None else min(above, d)
            elif i[ax] < lo[ax]:
                d = float(values[ax][lo[ax]]) - float(values[ax][i[ax]])
                below = d if below is None else min(below, d)
        margins.append((below, above))
    nearest = min(bad_idx, key=lambda i: _distance_steps(i, lo, hi)) if bad_idx else None
    return Region(
        lo,
        hi,
        best_size,
        tuple(margins),
        nearest,
        None if nearest is None else round(_distance_steps(nearest, lo, hi), 3),
    )


# --- from grid space to rule conditions -----------------------------------------------------------


@dataclass(frozen=True)
class Bound:
    axis: str
    condition: str
    min: float | None  # the derived bounds, in the condition's unit (observed at submission)
    max: float | None
    observed: tuple[float, float] | None  # what the ego saw over the safe region
    margin_min: float | None  # from the min bound down to the nearest not-safe observation below it
    margin_max: float | None
    notes: tuple[str, ...] = field(default_factory=tuple)


def _round_down(v: float) -> float:
    return math.floor(v * 100 + 1e-6) / 100


def _round_up(v: float) -> float:
    return math.ceil(v * 100 - 1e-6) / 100


@dataclass(frozen=True)
class Target:
    """One condition an axis bounds: grid axis ``k`` named ``name``; ``bound``: auto|min|max|both."""

    k: int
    name: str
    condition: str
    bound: str = "auto"


def bounds(
    rows: Sequence[dict[str, Any]],
    region: Region,
    targets: Sequence[Target],
    index_of,
    observe,
    acceptable=lambda r: r["outcome"] == "safe",
) -> list[Bound]:
    """Bounds on each target's rule condition from the observations of the points in ``region``.

    ``rows`` are the point results, ``index_of(row)`` its grid index, ``observe(row, condition)``
    what the ego saw at submission (``inf``: not perceived, None: no observation).
    """
    out = []
    for ax in targets:
        k = ax.k
        inside, below, above = [], [], []
        for r in rows:
            idx = index_of(r)
            v = observe(r, ax.condition)
            if v is None or not math.isfinite(v):
                continue
            others = all(region.lo[j] <= idx[j] <= region.hi[j] for j in range(len(idx)) if j != k)
            if region.contains(idx):
                inside.append(v)
            elif others and not acceptable(r):
                (above if idx[k] > region.hi[k] else below).append(v)
        notes = []
        if not inside:
            out.append(
                Bound(
                    ax.name,
                    ax.condition,
                    None,
                    None,
                    None,
                    None,
                    None,
                    (f"{ax.condition} was never observed inside the safe region: no bound",),
                )
            )
            continue
        o_lo, o_hi = min(inside), max(inside)
        # which side of the observed range do the not-safe points beyond each face lie on?
        low_bad, high_bad = [], []
        for group in (below, above):
            for v in group:
                if v > o_hi:
                    high_bad.append(v)
                elif v < o_lo:
                    low_bad.append(v)
                else:
                    notes.append(
                        f"a not-safe point observed {ax.condition} = {v:g}, inside the safe range "
                        f"{o_lo:g}..{o_hi:g}: the condition does not separate them there"
                    )
        want_min = ax.bound in ("min", "both") or (ax.bound == "auto" and low_bad)
        want_max = ax.bound in ("max", "both") or (ax.bound == "auto" and high_bad)
        bmin = _round_up(o_lo) if want_min else None
        bmax = _round_down(o_hi) if want_max else None
        m_min = round(bmin - max(low_bad), 3) if (want_min and low_bad) else None
        m_max = round(min(high_bad) - bmax, 3) if (want_max and high_bad) else None
        if want_min and not low_bad:
            notes.append(f"min {bmin:g}: the lowest value tested, nothing unsafe seen below it")
        if want_max and not high_bad:
            notes.append(f"max {bmax:g}: the highest value tested, nothing unsafe seen above it")
        if not want_min and not want_max:
            notes.append(
                f"nothing unsafe on either side of {o_lo:g}..{o_hi:g}: no evidence for a bound, "
                "the rule keeps its own"
            )
        out.append(
            Bound(
                ax.name,
                ax.condition,
                bmin,
                bmax,
                (o_lo, o_hi),
                m_min,
                m_max,
                tuple(dict.fromkeys(notes)),
            )
        )
    return out


def admitted(
    rows: Sequence[dict[str, Any]], derived: Sequence[Bound], observe
) -> list[dict[str, Any]]:
    """The rows whose observations satisfy every derived bound (not perceived passes, as in rules)."""
    out = []
    for r in rows:
        ok = True
        for b in derived:
            v = observe(r, b.condition)
            if v is None:
                ok = False
                break
            if not math.isfinite(v):
                if b.condition in ("speed_mps", "stopped_for_s"):
                    ok = False
                    break
                continue  # a perception that is absent passes its distance bounds
            if (b.min is not None and v < b.min - 1e-9) or (b.max is not None and v > b.max + 1e-9):
                ok = False
                break
        if ok:
            out.append(r)
    return out
