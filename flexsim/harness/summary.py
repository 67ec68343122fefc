"""Run summaries as JSON and regression reports as JUnit XML (pure functions of the results)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from typing import Any

from flexsim.core import provenance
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


SCHEMA_VERSION = 1  # bump with any incompatible change to the summary (data/schemas/)
SCHEMA_ID = "urn:flexsim:schema:run-summary:1"  # flexsim/data/schemas/run-summary.schema.json
# Metrics the scenario's cases judge that make sense for any run of it (not tied to one
# instruction's parameter, event or time window): shown beside OUTCOMES for a run that is explored.
_PER_CASE = ("event_time_s", "event_count", "param_at_end")
_PER_CASE_ARGS = ("param", "after_s", "until_s", "at_s")


def scenario_outcomes(scenario: Any) -> dict[str, tuple[str, dict[str, Any]]]:
    """``name -> (metric, args)`` for the outcomes that matter for this scenario."""
    out: dict[str, tuple[str, dict[str, Any]]] = {}
    for case in scenario.cases.values():
        for e in case.expect:
            if e.metric in _PER_CASE or any(k in e.args for k in _PER_CASE_ARGS):
                continue
            name = e.metric + (f"({','.join(str(v) for v in e.args.values())})" if e.args else "")
            if name not in OUTCOMES:
                out.setdefault(name, (e.metric, dict(e.args)))
    return out


def verdict(data: dict[str, Any]) -> str:
    """PASS / FAIL when expectations were judged; DONE (no checks) / FAILED when nothing was;
    STOPPED when the user ended the run (Ctrl-C) before it was over."""
    if data["termination"] == "INTERRUPTED":
        return "STOPPED"
    if data["expectations"]:
        return "PASS" if data["passed"] else "FAIL"
    return "DONE (no checks)" if data["passed"] else "FAILED"


def label(scenario: str, case: str, instructions: int = 0, params: int = 0) -> str:
    """``cone/native + 1 instruction``: the case name says when the user added to it."""
    text = f"{scenario}/{case}"
    if instructions:
        text += f" + {instructions} instruction{'s' if instructions != 1 else ''}"
    if params:
        text += f" + {params} parameter{'s' if params != 1 else ''}"
    return text


def passed(result: RunResult, checks: Sequence[Check]) -> bool:
    return (
        result.termination not in FAILED_ENDS
        and result.params_restored
        and all(c.passed for c in checks)
    )


def outcome_measures(
    result: RunResult, extra: dict[str, tuple[str, dict[str, Any]]] | None = None
) -> dict[str, metrics.Measure]:
    if not result.trace or not result.trace.time_s:
        return {}
    out = {}
    specs = {k: (v if isinstance(v, tuple) else (k, v)) for k, v in OUTCOMES.items()}
    for key, (name, args) in {**specs, **(extra or {})}.items():
        out[key] = metrics.measure(result, name, args)
    return out


def outcomes(
    result: RunResult, extra: dict[str, tuple[str, dict[str, Any]]] | None = None
) -> dict[str, Any]:
    return {k: m.value for k, m in outcome_measures(result, extra).items()}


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
    return {
        "rounds": len(us),
        "mean_us": round(sum(us) / len(us), 2),
        "p99_us": round(us[min(len(us) - 1, int(0.99 * len(us)))], 2),
        "max_us": round(us[-1], 2),
    }


def summarize(
    result: RunResult,
    checks: Sequence[Check],
    *,
    scenario: Any = None,
    instructions: int = 0,
    params: int = 0,
) -> dict[str, Any]:
    """The run summary (data/schemas/run-summary.schema.json). ``scenario`` adds the outcomes
    its cases judge; ``instructions``/``params`` count what the user added to the case."""
    from flexsim.harness import effect

    steps = max(result.steps, 1)
    measures = outcome_measures(
        result, scenario_outcomes(scenario) if scenario is not None else None
    )
    data = _jsonable(
        {
            "schema": SCHEMA_ID,
            "schema_version": SCHEMA_VERSION,
            "provenance": provenance.provenance(),
            "scenario": result.scenario,
            "case": result.case,
            "label": label(result.scenario, result.case, instructions, params),
            "added_instructions": instructions,
            "added_params": params,
            "seed": result.seed,
            "net_file": str(result.net_file),
            "ego": result.ego,
            "termination": result.termination.value,
            "error": result.error,
            "passed": passed(result, checks),
            "verdict": "",
            "steps": result.steps,
            "sim_time_s": round(result.trace.time_s[-1], 2)
            if result.trace and result.trace.time_s
            else 0.0,
            "wall_time_s": round(result.wall_s, 4),
            # translation is wall-clock work inside the loop but not part of a step's cost
            "step_cost_us": round((result.wall_s - sum(result.translation_s)) / steps * 1e6, 1),
            "translation_ms": [round(x * 1e3, 2) for x in result.translation_s],
            "validation": _validation(result),
            "expectations": [c.to_dict() for c in checks],
            "outcomes": {k: m.value for k, m in measures.items()},
            "outcome_units": {k: m.unit for k, m in measures.items()},
            "no_effect": effect.no_effect(result),
            "events": [e.to_dict() for e in result.events],
            "collisions": result.collisions,
            "teleports": result.teleports,
            "red_light_runs": result.red_light_runs,
            # SUMO's own safety measures for the ego (--ssm), and its trip (--tripinfo)
            "ssm": getattr(result, "ssm", None),
            "tripinfo": getattr(result, "tripinfo", None),
            "params_start": result.params_start,
            "params_end": result.params_end,
            "params_restored": result.params_restored,
        }
    )
    data["verdict"] = verdict(data)
    return data


def junit(summaries: Sequence[dict[str, Any]], suite: str = "flexsim.regress") -> str:
    """One test case per scenario case; each failed expectation is a failure message."""
    failures = sum(not s["passed"] for s in summaries)
    errors = sum(s["termination"] == "ERROR" for s in summaries)
    root = ET.Element("testsuites")
    ts = ET.SubElement(
        root,
        "testsuite",
        name=suite,
        tests=str(len(summaries)),
        failures=str(failures - errors),
        errors=str(errors),
        time=f"{sum(s['wall_time_s'] for s in summaries):.3f}",
    )
    for s in summaries:
        tc = ET.SubElement(
            ts,
            "testcase",
            classname=f"{suite}.{s['scenario']}",
            name=s["case"],
            time=f"{s['wall_time_s']:.3f}",
        )
        props = ET.SubElement(tc, "properties")
        for key in ("seed", "steps", "termination", "net_file"):
            ET.SubElement(props, "property", name=key, value=str(s[key]))
        if s["termination"] == "ERROR":
            ET.SubElement(tc, "error", message=s["error"] or "run failed", type="RunError")
            continue
        bad = [c for c in s["expectations"] if not c["passed"]]
        reasons = [
            f"{c['metric']}: expected {c['expected']} {c['unit']}, got {c['actual']} {c['unit']}"
            for c in bad
        ]
        if s["termination"] in ("COLLISION", "TELEPORTED"):
            reasons.insert(0, f"run ended with {s['termination']}")
        if not s["params_restored"]:
            reasons.append("parameters were not restored at the end of the run")
        if reasons:
            ET.SubElement(
                tc, "failure", message="; ".join(reasons), type="ExpectationFailed"
            ).text = "\n".join(reasons)
        out = ET.SubElement(tc, "system-out")
        out.text = "\n".join(f"t={e['time_s']}s {e['kind']} {e['text']}" for e in s["events"])
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"
