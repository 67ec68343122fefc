"""Overrides that changed nothing in effect: applied, yet the ego drove under the same limits.

"Slow down please" on a 30 km/h street can become ``max_vel`` 8.33 m/s, which is the street's own
limit: the ledger reports it applied, and it is, but the planner's cap (``min(max_vel, lane
limit)``, ads/planner.py) is the same before and after. A user should be told so rather than
believe the car obeyed. Pure function of a finished run; the lane limits come from the network.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from flexsim.core import catalog
from flexsim.sim.network import lane_speeds

EPS = 1e-6


def no_effect(result: Any) -> list[dict[str, Any]]:
    """One note per ``applied`` event whose override changed nothing the planner acts on."""
    notes: list[dict[str, Any]] = []
    trace = result.trace
    speeds: dict[str, float] | None = None
    for e in result.events:
        if e.kind != "applied" or e.param is None or "new" not in e.data:
            continue
        old, new = e.data.get("old"), e.data["new"]
        fmt = catalog.get(e.param).format
        if old == new:
            notes.append(
                {
                    "time_s": e.time_s,
                    "param": e.param,
                    "text": f"{e.param} {fmt(new)} changes nothing in effect: "
                    f"it is already the value in effect",
                }
            )
            continue
        if e.param != "max_vel" or trace is None or not trace.time_s:
            continue
        until = e.data.get("until_s", float("inf"))
        if speeds is None:
            try:
                speeds = lane_speeds(str(Path(result.net_file)))
            except Exception:  # noqa: BLE001 - no network to read: say nothing rather than guess
                speeds = {}
        limits = {
            speeds[lane]
            for t, lane in zip(trace.time_s, trace.ego_lane, strict=True)
            if e.time_s - EPS <= t < until and lane in speeds and not lane.startswith(":")
        }
        if limits and all(abs(min(float(old), lim) - min(float(new), lim)) < EPS for lim in limits):
            lim = max(limits)
            notes.append(
                {
                    "time_s": e.time_s,
                    "param": e.param,
                    "text": f"max_vel {fmt(old)} -> {fmt(new)} changes nothing in effect: "
                    f"the street's own limit is {lim:.2f} m/s "
                    f"({lim * 3.6:.0f} km/h) while it holds",
                }
            )
    return notes
