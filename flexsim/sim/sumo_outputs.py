"""SUMO's own outputs for the ego, handed through: the SSM device (TTC, DRAC, PET) and trip info.

The options equip only the ego (``explicit``), also an ego added after the start; the readers
turn SUMO's XML into the few figures a summary carries. SUMO writes the files when it closes.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

SSM_MEASURES = "TTC DRAC PET"
SSM_RANGE_M = 50.0
# An encounter is written when TTC < 6 s (SUMO's default: 3 s), DRAC > 3 m/s^2 or PET < 2 s
# (SUMO's defaults). With 3 s, a following gap that never came that close reads as "no conflict"
# whatever its TTC was; "keep more distance" is judged in the 3-6 s range, so it is measured.
SSM_THRESHOLDS = "6 3 2"


def ssm_options(ego: str, path: Path) -> list[str]:
    return [
        "--device.ssm.explicit",
        ego,
        "--device.ssm.measures",
        SSM_MEASURES,
        "--device.ssm.range",
        f"{SSM_RANGE_M:g}",
        "--device.ssm.thresholds",
        SSM_THRESHOLDS,
        "--device.ssm.file",
        str(path),
    ]


def tripinfo_options(ego: str, path: Path) -> list[str]:
    return [
        "--tripinfo-output",
        str(path),
        "--device.tripinfo.explicit",
        ego,
        "--device.tripinfo.probability",
        "0",
        "--tripinfo-output.write-unfinished",
        "true",
    ]


def _num(text: str | None) -> float | None:
    try:
        value = float(text) if text not in (None, "NA", "") else None
    except ValueError:
        return None
    return value if value is None or math.isfinite(value) else None


def read_ssm(path: Path, ego: str) -> dict[str, Any]:
    """The ego's conflicts in an SSM file: count, minimum TTC, maximum DRAC, minimum PET, each with
    its time and foe (None when SUMO found no such conflict), and the same three per foe
    (``by_foe``: a case judges the gap to its own lead, not the car closing in from behind)."""
    out: dict[str, Any] = {
        "conflicts": 0,
        "min_ttc_s": None,
        "max_drac_mps2": None,
        "min_pet_s": None,
        "by_foe": {},
    }
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return out
    best: dict[str, tuple[float, float | None, str]] = {}
    for c in root.iter("conflict"):
        if c.get("ego") != ego:
            continue
        out["conflicts"] += 1
        for tag, key, better in (
            ("minTTC", "min_ttc_s", min),
            ("maxDRAC", "max_drac_mps2", max),
            ("PET", "min_pet_s", min),
        ):
            el = c.find(tag)
            value = _num(el.get("value")) if el is not None else None
            if value is None:
                continue
            mine = out["by_foe"].setdefault(c.get("foe", ""), {})
            if mine.get(key) is None or better(value, mine[key]) == value:
                mine[key], mine[key + "_time_s"] = value, _num(el.get("time"))
            if key not in best or better(value, best[key][0]) == value and value != best[key][0]:
                best[key] = (value, _num(el.get("time")), c.get("foe", ""))
    for key, (value, t, foe) in best.items():
        out[key] = value
        out[key + "_at"] = {"time_s": t, "foe": foe}
    return out


def read_tripinfo(path: Path, ego: str) -> dict[str, Any] | None:
    """The ego's trip as SUMO reports it (duration, waiting time, time loss, route length...)."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return None
    for t in root.iter("tripinfo"):
        if t.get("id") == ego:
            keys = (
                "depart",
                "arrival",
                "duration",
                "routeLength",
                "waitingTime",
                "waitingCount",
                "timeLoss",
                "rerouteNo",
            )
            return {k: _num(t.get(k)) for k in keys if t.get(k) is not None}
    return None
