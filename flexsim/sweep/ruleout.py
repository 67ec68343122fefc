"""Derived bounds -> a rule in the ``rules/`` format, and the rule swapped into a rule directory.

A sweep regenerates one rule named by id: the derived rule is the hand-written one with the
swept conditions' bounds replaced (every other condition, the index, the timer and every ``why``
kept); each replaced condition's ``why`` gains the derivation (sweep file, grid, margin). The rule
is written as its own rule file and, swapped into a copy of the rule directory, checked with the
same loader as ``flexsim rules --check``.
"""

from __future__ import annotations

import re
import shutil
import textwrap
from pathlib import Path
from typing import Any

import yaml

from flexsim.core import load as loading
from flexsim.core.errors import UserError
from flexsim.rules import base as rulebase
from flexsim.sweep.derive import Bound
from flexsim.sweep.spec import CONDITIONS, Sweep

DERIVED_TAG = " [derived by "
_ORDER = (
    "id",
    "module",
    "node",
    "param",
    "value",
    "direction",
    "values",
    "loosens",
    "max_timer_s",
    "why",
    "when",
)


def find_rule(
    rules_dir: Path, rule_id: str, file: str | None = None
) -> tuple[Path, dict[str, Any]]:
    """(rule file, raw rule mapping) of ``rule_id`` in ``rules_dir``."""
    files = [rules_dir / file] if file else sorted(rules_dir.glob("*.yaml"))
    for f in files:
        if not f.exists():
            raise UserError(f"rule file {f} does not exist")
        data = loading.read(f, "rule file").data or {}  # duplicates refused here too
        for item in (data.get("rules") if isinstance(data, dict) else None) or []:
            if isinstance(item, dict) and item.get("id") == rule_id:
                return f, item
    raise UserError(
        f"no rule {rule_id!r} in {rules_dir}; the sweep's 'rule: id' must name a shipped rule"
    )


def _strip_derivation(why: str) -> str:
    i = why.find(DERIVED_TAG)
    return why[:i].rstrip() if i >= 0 else why


def _num(v: float) -> float:
    return round(float(v), 3)


UNITS = {"speed_mps": "m/s", "stopped_for_s": "s"}


def derivation_text(sweep: Sweep, b: Bound, rel: str) -> str:
    u = UNITS.get(b.condition, "m")
    parts = []
    if b.max is not None:
        m = (
            f", the nearest unsafe point at {b.max + b.margin_max:g} {u} (margin {b.margin_max:g} {u})"
            if b.margin_max is not None
            else " (the highest value tested)"
        )
        parts.append(f"safe up to {b.max:g} {u}{m}")
    if b.min is not None:
        m = (
            f", the nearest unsafe point at {b.min - b.margin_min:g} {u} (margin {b.margin_min:g} {u})"
            if b.margin_min is not None
            else " (the lowest value tested)"
        )
        parts.append(f"safe from {b.min:g} {u}{m}")
    return f"{DERIVED_TAG}{rel}, grid {sweep.grid_text()}; {'; '.join(parts)}]"


def derive_rule(
    rule: dict[str, Any], sweep: Sweep, derived: list[Bound], rel: str
) -> dict[str, Any]:
    """The hand-written ``rule`` with the swept conditions' bounds replaced by ``derived``."""
    new = {k: rule[k] for k in _ORDER if k in rule}
    when = {k: dict(v) for k, v in (rule.get("when") or {}).items()}
    for b in derived:
        if b.min is None and b.max is None:
            continue
        lo_f, hi_f, _ = CONDITIONS[b.condition]
        spec = when.get(b.condition, {})
        why = _strip_derivation(str(spec.get("why", f"derived from sweep {sweep.name}")))
        kept = {k: v for k, v in spec.items() if k not in (lo_f, hi_f, "why")}
        if b.min is not None and lo_f:
            kept[lo_f] = _num(b.min)
        if b.max is not None and hi_f:
            kept[hi_f] = _num(b.max)
        if (
            b.condition in ("obstacle", "pedestrian", "traffic_light", "lead_vehicle")
            and "present" not in kept
        ):
            pass  # a distance bound constrains the perception when it is there (rules.py semantics)
        kept["why"] = why + derivation_text(sweep, b, rel)
        when[b.condition] = kept
    if when:
        new["when"] = when
    return new


# --- rendering in the style of rules/*.yaml --------------------------------------------------------


def _scalar(v: Any) -> str:
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    if isinstance(v, int | float):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, list):
        return (
            "["
            + ", ".join(
                _scalar(x)
                if not isinstance(x, str) or x.lower() not in ("off", "on", "yes", "no")
                else f'"{x}"'
                for x in v
            )
            + "]"
        )
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_scalar(x)}" for k, x in v.items()) + "}"
    s = str(v)
    dumped = yaml.safe_dump(s, width=10**6, allow_unicode=True).strip()
    if dumped.endswith("\n..."):
        dumped = dumped[:-4].rstrip()
    return dumped


def render_rule(rule: dict[str, Any], indent: str = "  ") -> str:
    lines = []
    first = True
    for k in _ORDER:
        if k not in rule:
            continue
        lead = f"{indent}- " if first else f"{indent}  "
        first = False
        v = rule[k]
        if k == "why" and len(str(v)) > 90:
            lines.append(f"{lead}why: >")
            lines += [
                f"{indent}    {line}"
                for line in textwrap.wrap(" ".join(str(v).split()), 100 - len(indent) - 4)
            ]
        elif k == "when":
            lines.append(f"{lead}when:")
            for cname, spec in v.items():
                lines.append(f"{indent}    {cname}:")
                for f, x in spec.items():
                    lines.append(f"{indent}      {f}: {_scalar(x)}")
        else:
            lines.append(f"{lead}{k}: {_scalar(v)}")
    return "\n".join(lines) + "\n"


def render_file(sweep: Sweep, rules: list[dict[str, Any]], family: str) -> str:
    head = (
        f"# Derived by `flexsim sweep {sweep.path}` ({sweep.grid_text()}).\n"
        f"# Swap it into rules/ with `flexsim sweep ... --apply`, or compare it with the shipped rule.\n"
    )
    return (
        head
        + f"family: {family}\ndescription: Rules derived by the sweep {sweep.name}.\nrules:\n"
        + "\n".join(render_rule(r) for r in rules)
    )


def replace_in_text(text: str, rule_id: str, block: str) -> str:
    """``text`` of a rule file with the rule ``rule_id`` (its ``  - id:`` block) replaced by ``block``."""
    lines = text.splitlines(keepends=True)
    pat = re.compile(r"^  - id:\s*(\S+)\s*$")
    start = next(
        (
            i
            for i, ln in enumerate(lines)
            if (m := pat.match(ln)) and m.group(1).strip("'\"") == rule_id
        ),
        None,
    )
    if start is None:
        raise UserError(f"rule {rule_id!r} not found as a '  - id: {rule_id}' line")
    end = next((i for i in range(start + 1, len(lines)) if pat.match(lines[i])), len(lines))
    while end > start + 1 and not lines[end - 1].strip():
        end -= 1
    return "".join(lines[:start]) + block + "".join(lines[end:])


def swap_into(rules_dir: Path, dest: Path, rule_file: Path, rule: dict[str, Any]) -> Path:
    """Copy ``rules_dir`` to ``dest`` with ``rule`` replacing its namesake; check the copy."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(rules_dir, dest)
    target = dest / rule_file.name
    target.write_text(
        replace_in_text(target.read_text(encoding="utf-8"), rule["id"], render_rule(rule)),
        encoding="utf-8",
    )
    rulebase.load(dest)  # raises RuleError (a UserError) naming file, rule and field
    return target
