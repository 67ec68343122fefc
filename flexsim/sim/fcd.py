"""SUMO's floating car data (FCD) as the recording's view of the whole network.

A recording (``--rrd``) shows every vehicle and person of the network, but the ego perceives
only what is around it: so the whole network is not read through perception every step, SUMO
writes it (``--fcd-output``, in C++, during the run) and it is read here once, after the run,
straight into columns (:class:`~flexsim.sim.trace.RoadUsers`), aligned with the trace's steps.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from flexsim.sim.perception import OBSTACLE_TYPE_PREFIX
from flexsim.sim.trace import RoadUsers

# only what the recording draws: a smaller file for SUMO to write and for us to read
ATTRIBUTES = "x,y,angle,speed,type"
# SUMO's default types, for a type the run never reported (a run that failed before its end)
DEFAULT_SIZE = {"vehicle": (5.0, 1.8), "person": (0.215, 0.478)}


def options(path: Path, begin_s: float | None = None) -> list[str]:
    """SUMO options writing the FCD the recording needs into ``path`` (from ``begin_s`` on, when
    known: a run's warm-up before the ego enters is not recorded)."""
    out = ["--fcd-output", str(path), "--fcd-output.geo", "false"]
    out += ["--fcd-output.attributes", ATTRIBUTES]
    if begin_s is not None and begin_s > 0:
        out += ["--device.fcd.begin", f"{begin_s:g}"]
    return out


def _ms(t: float) -> int:
    return round(t * 1000.0)


def read(
    path: Path,
    time_s: Sequence[float],
    ego: str,
    sizes: Mapping[str, tuple[float, float]],
) -> RoadUsers:
    """The road users of an FCD file at the trace's steps (``time_s``; other timesteps are
    skipped), the ego left out. ``sizes``: vehicle type id -> (length, width), persons included."""
    step_of = {_ms(t): i for i, t in enumerate(time_s)}
    codes: dict[str, int] = {}
    kinds: list[str] = []
    lengths: list[float] = []
    widths: list[float] = []
    step: list[int] = []
    code: list[int] = []
    cols: tuple[list[float], ...] = ([], [], [], [])
    x, y, a, v = cols
    current: int | None = None
    for event, el in ET.iterparse(path, events=("start", "end")):
        tag = el.tag
        if event == "start":
            if tag == "timestep":
                current = step_of.get(_ms(float(el.get("time", "nan"))))
            continue
        if tag == "timestep":
            el.clear()  # the file can be large: keep one timestep in memory
            continue
        if current is None or tag not in ("vehicle", "person"):
            continue
        uid = el.get("id", "")
        if tag == "vehicle" and uid == ego:
            continue
        c = codes.get(uid)
        if c is None:
            c = codes[uid] = len(kinds)
            vtype = el.get("type", "")
            kind = (
                "person"
                if tag == "person"
                else "obstacle"
                if vtype.startswith(OBSTACLE_TYPE_PREFIX)
                else "vehicle"
            )
            length, width = (
                sizes.get(vtype) or DEFAULT_SIZE["person" if tag == "person" else "vehicle"]
            )
            kinds.append(kind)
            lengths.append(length)
            widths.append(width)
        step.append(current)
        code.append(c)
        x.append(float(el.get("x", "nan")))
        y.append(float(el.get("y", "nan")))
        a.append(float(el.get("angle", "0")))
        v.append(float(el.get("speed", "0")))
    f64 = np.float64
    return RoadUsers(
        ids=tuple(codes),
        kinds=tuple(kinds),
        length_m=np.asarray(lengths, f64),
        width_m=np.asarray(widths, f64),
        step=np.asarray(step, np.int64),
        code=np.asarray(code, np.int64),
        x=np.asarray(x, f64),
        y=np.asarray(y, f64),
        angle_deg=np.asarray(a, f64),
        speed_mps=np.asarray(v, f64),
    )
