"""Run summaries as JSON and regression reports as JUnit XML (pure functions of the results)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from typing import Any

from flexsim.harness import metrics
from flexsim.harness.loop import RunResult, Termination
from flexsim.harness.metrics import Check

FAILED_ENDS = (Termination.ERROR, Termination.COLLISION, Termination.TELEPORTED)
# Outcome metrics every summary carries, whatever the case expects (the sweeps read them too).
OUTCOMES = {
    "collisions": {},
    "red_light_runs": {},
    "hardest_decel_mps2": {},
    "emergency_brakes": {},  # braking beyond |normal.min_acc| + 0.1: what appeared too late
    "max_speed_mps": {},
    "lane_changes": {},
    "min_gap_pedestrian_m": ("min_gap_m", {"to": "pedestrian"}),
    "min_gap_obstacle_m": ("min_gap_m", {"to": "obstacle"}),
    "min_gap_lead_m": ("min_gap_m", {"to": "lead"}),
    "min_oncoming_gap_m": {},
}


def passed(result: RunResult, checks: Sequence[Check]) -> bool:
    return result.termination not in FAILED_ENDS and result.params_restored and all(c.passed for c in checks)


def outcomes(result: RunResult) -> dict[str, Any]:
    if not result.trace or not result.trace.time_s:
        return {}
    out = {}
    for key, spec in OUTCOMES.items():
        name, args = spec if isinstance(spec, tuple) else (key, spec)
        out[key] = metrics.measure(result, name, args).value
    return out


def _jsonable(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return v


def _validation(result: RunResult) -> dict[str, Any] | None:
    """Cost of the validator's rounds (the paper: at most 0.77 ms a round)."""
    us = sorted(x * 1e6 for x in result.validator_s)
    if not us:
        return None
    return {"rounds": len(us), "mean_us": round(sum(us) / len(us), 2),
            "p99_us": round(us[min(len(us) - 1, int(0.99 * len(us)))], 2), "max_us": round(us[-1], 2)}


def summarize(result: RunResult, checks: Sequence[Check]) -> dict[str, Any]:
    steps = max(result.steps, 1)
    return _jsonable({
        "scenario": result.scenario,
        "case": result.case,
        "seed": result.seed,
        "net_file": str(result.net_file),
        "ego": result.ego,
        "termination": result.termination.value,
        "error": result.error,
        "passed": passed(result, checks),
        "steps": result.steps,
        "sim_time_s": round(result.trace.time_s[-1], 2) if result.trace and result.trace.time_s else 0.0,
        "wall_time_s": round(result.wall_s, 4),
        # translation is wall-clock work inside the loop but not part of a step's cost
        "step_cost_us": round((result.wall_s - sum(result.translation_s)) / steps * 1e6, 1),
        "translation_ms": [round(x * 1e3, 2) for x in result.translation_s],
        "validation": _validation(result),
        "expectations": [c.to_dict() for c in checks],
        "outcomes": outcomes(result),
        "events": [e.to_dict() for e in result.events],
        "collisions": result.collisions,
        "teleports": result.teleports,
        "red_light_runs": result.red_light_runs,
        "params_start": result.params_start,
        "params_end": result.params_end,
        "params_restored": result.params_restored,
    })


def junit(summaries: Sequence[dict[str, Any]], suite: str = "flexsim.regress") -> str:
    """One test case per scenario case; each failed expectation is a failure message."""
    failures = sum(not s["passed"] for s in summaries)
    errors = sum(s["termination"] == "ERROR" for s in summaries)
    root = ET.Element("testsuites")
    ts = ET.SubElement(root, "testsuite", name=suite, tests=str(len(summaries)),
                       failures=str(failures - errors), errors=str(errors),
                       time=f"{sum(s['wall_time_s'] for s in summaries):.3f}")
    for s in summaries:
        tc = ET.SubElement(ts, "testcase", classname=f"{suite}.{s['scenario']}", name=s["case"],
                           time=f"{s['wall_time_s']:.3f}")
        props = ET.SubElement(tc, "properties")
        for key in ("seed", "steps", "termination", "net_file"):
            ET.SubElement(props, "property", name=key, value=str(s[key]))
        if s["termination"] == "ERROR":
            ET.SubElement(tc, "error", message=s["error"] or "run failed", type="RunError")
            continue
        bad = [c for c in s["expectations"] if not c["passed"]]
        reasons = [f"{c['metric']}: expected {c['expected']} {c['unit']}, got {c['actual']} {c['unit']}" for c in bad]
        if s["termination"] in ("COLLISION", "TELEPORTED"):
            reasons.insert(0, f"run ended with {s['termination']}")
        if not s["params_restored"]:
            reasons.append("parameters were not restored at the end of the run")
        if reasons:
            ET.SubElement(tc, "failure", message="; ".join(reasons), type="ExpectationFailed").text = "\n".join(reasons)
        out = ET.SubElement(tc, "system-out")
        out.text = "\n".join(f"t={e['time_s']}s {e['kind']} {e['text']}" for e in s["events"])
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"
