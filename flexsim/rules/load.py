"""Reading the rule files (``rules/*.yaml``): one file per parameter family, checked whole.

:func:`load` reads every file of a directory through :mod:`flexsim.core.load` (duplicate keys,
non-finite numbers, aliases refused), validates each against :class:`RuleFileDoc` and the
catalog, compiles the conditions, and lists every problem with its file, line and column, the
rule, the field, the bad value and what is allowed. Nothing is kept from a file with problems.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, ValidationError, WithJsonSchema

from flexsim.core import catalog, resources
from flexsim.core import conditions as vocabulary
from flexsim.core import load as loading
from flexsim.core.autoir import MAX_TIMER_S
from flexsim.core.catalog import Value
from flexsim.core.load import Strict
from flexsim.rules import watch as watch_mod
from flexsim.rules.conditions import compile_condition, contradictions
from flexsim.rules.model import DIRECTIONS, Probe, Rule, RuleBase, RuleError, build

DEFAULT_DIR = resources.data("rules")


def _when_schema() -> dict[str, Any]:
    """The JSON Schema of ``when:``, from the condition vocabulary (for editors' completion)."""
    props = {}
    for c in vocabulary.CONDITIONS.values():
        fields: dict[str, Any] = {f: {} for f in c.fields}
        fields["why"] = {"type": "string", "description": "why the condition is there"}
        props[c.name] = {
            "type": "object",
            "description": c.help,
            "properties": fields,
            "required": ["why"],
            "additionalProperties": False,
        }
    return {
        "anyOf": [
            {"type": "object", "properties": props, "additionalProperties": False},
            {"type": "null"},
        ]
    }


class RuleDoc(Strict):
    """One rule as written: its index (module, node, param and value or direction), its conditions."""

    id: str = Field(description="a unique rule id, e.g. lane_prefer.left")
    module: str = Field(description="a module name: " + " or ".join(catalog.MODULES))
    node: str = Field(description="a node name of that module")
    param: str = Field(description="a catalog parameter name")
    value: bool | str | None = Field(None, description="booleans and enums: the value it governs")
    direction: str | None = Field(None, description="numbers: increase or decrease")
    values: dict[str, Any] | None = Field(
        None, description="numbers: {min, max} of the targets it governs"
    )
    loosens: bool = Field(description="TRUE or FALSE")
    max_timer_s: float = Field(
        description=f"a number of seconds, more than 0 and at most {MAX_TIMER_S:g}"
    )
    why: str = Field(description="a sentence saying why the rule exists")
    when: Annotated[dict[str, Any] | None, WithJsonSchema(_when_schema())] = Field(
        None, description="condition -> its fields and why; all must hold"
    )
    watch: dict[str, Any] | None = Field(
        None,
        description="loosening rules: which conditions must keep holding while the override is "
        "active (conditions, on_fail: suspend|roll_back, why); see rules/watch.py",
    )


class RuleFileDoc(Strict):
    """``rules/<family>.yaml``: a family of rules for one group of parameters."""

    family: str = ""
    description: str = ""
    rules: list[RuleDoc] = Field(min_length=1, description="a non-empty list of rules")


class _FileShell(Strict):  # the file's own fields; each rule is checked on its own
    family: str = ""
    description: str = ""
    rules: list[Any] = Field(min_length=1, description="a non-empty list of rules")


def load(directory: str | Path | None = None) -> RuleBase:
    """Read and validate every ``*.yaml`` rule file of ``directory`` (default: the repo's rules/)."""
    d = Path(directory) if directory is not None else DEFAULT_DIR
    if not d.is_dir():
        raise RuleError([f"{d}: not a directory of rule files"])
    files = sorted(d.glob("*.yaml")) + sorted(d.glob("*.yml"))
    if not files:
        raise RuleError([f"{d}: no rule files (*.yaml) found"])
    problems: list[str] = []
    rules: list[Rule] = []
    for f in files:
        try:
            doc = loading.read(f, "rule file")
        except loading.LoadError as exc:
            problems += exc.problems
            continue
        rs, errs = parse_document(doc)
        rules += rs
        problems += errs
    problems += _cross_checks(rules)
    if problems:
        raise RuleError(problems)
    return build(rules, [str(f) for f in files], str(d))


def _cross_checks(rules: list[Rule]) -> list[str]:
    problems = []
    seen: dict[str, Rule] = {}
    for r in rules:
        if r.id in seen:
            problems.append(
                f"{r.at or r.file}: rule {r.id!r}: id already used in "
                f"{seen[r.id].at or seen[r.id].file}; ids must be unique"
            )
        else:
            seen[r.id] = r
    return problems


def parse_file(text: str, source: str) -> tuple[list[Rule], list[str]]:
    """Parse one rule file's text: (rules, problems). Nothing is kept from a file with problems."""
    try:
        doc = loading.parse(text, source)
    except loading.LoadError as exc:
        return [], list(exc.problems)
    return parse_document(doc)


def _labeler(doc: loading.Document) -> loading.Labeler:
    def label(path: loading.Path_) -> tuple[str, str]:
        if len(path) >= 2 and path[0] == "rules" and isinstance(path[1], int):
            rid = doc.get(("rules", path[1], "id"))
            ctx = f"rule {rid!r}: " if isinstance(rid, str) and rid else f"rule {path[1] + 1}: "
            return ctx, loading.dotted(path[2:])
        return "", loading.dotted(path)

    return label


_FIELD = re.compile(r"field '([^']+)'")
_COND = re.compile(r"condition '([^']+)'")


def _place(doc: loading.Document, base: loading.Path_, msg: str) -> str:
    """``file:line:col: msg``, at the condition and field the message names when it names one."""
    at = base
    cond = _COND.search(msg)
    if (
        cond
        and isinstance(doc.get((*base, "when")), Mapping)
        and cond.group(1) in doc.get((*base, "when"))
    ):
        at = (*base, "when", cond.group(1))
    f = _FIELD.search(msg, cond.end() if cond else 0)
    if f and isinstance(doc.get(at), Mapping) and f.group(1) in doc.get(at):
        at = (*at, f.group(1))
    return f"{doc.where(at)}: {msg}"


def parse_document(doc: loading.Document) -> tuple[list[Rule], list[str]]:
    """The rules of one read rule file, and every problem of it, positioned."""
    source, data = doc.source, doc.data
    if not isinstance(data, Mapping):
        return [], [
            (
                f"{doc.where()}: a rule file is a mapping with 'family' and 'rules', "
                f"got {type(data).__name__}"
            )
        ]
    label = _labeler(doc)
    problems: list[str] = []
    try:
        _FileShell.model_validate(data)
    except ValidationError as exc:
        problems += loading.problems_of(exc, doc, _FileShell, label)
    items = data.get("rules")
    if not isinstance(items, list):
        return [], problems
    rules = []
    for i, item in enumerate(items):
        base = ("rules", i)
        try:
            RuleDoc.model_validate(item)
        except ValidationError as exc:
            problems += loading.problems_of(exc, doc, RuleDoc, label, prefix=base)
            continue
        rule, errs = _rule(item, source, i)
        problems += [_place(doc, base, e) for e in errs]
        if rule is not None:
            rules.append(Rule(**{**rule.__dict__, "at": doc.where(base)}))
    return ([] if problems else rules), problems


def _rule(item: Any, source: str, i: int) -> tuple[Rule | None, list[str]]:
    if not isinstance(item, Mapping):
        return None, [
            f"{source}: rule {i + 1}: must be a mapping, got {type(item).__name__} {item!r}"
        ]
    rid = item.get("id")
    label = f"rule {rid!r}" if isinstance(rid, str) and rid else f"rule {i + 1}"
    errs: list[str] = []  # the shape (fields, types) is RuleDoc's; these are the catalog's checks
    if not isinstance(rid, str) or not rid.strip():
        errs.append(f"{label}: field 'id': {rid!r} must be a non-empty string")

    module, node, name = item["module"], item["node"], item["param"]
    param = catalog.BY_NAME.get(name) if isinstance(name, str) else None
    if module not in catalog.MODULES:
        errs.append(
            f"{label}: field 'module': {module!r} is not a module{catalog.suggest(module, catalog.MODULES)}; "
            f"modules are {', '.join(catalog.MODULES)}"
        )
    elif node not in catalog.MODULES[module]:
        errs.append(
            f"{label}: field 'node': {node!r} is not a node of {module}"
            f"{catalog.suggest(node, catalog.MODULES[module])}; its nodes are {', '.join(catalog.MODULES[module])}"
        )
    if param is None:
        errs.append(
            f"{label}: field 'param': {name!r} is not a catalog parameter{catalog.suggest(name, catalog.BY_NAME)}"
        )
    elif not errs and (param.module, param.node) != (module, node):
        errs.append(
            f"{label}: field 'param': {name!r} belongs to {param.module}/{param.node}, not {module}/{node}"
        )
    if errs:
        return None, errs
    assert param is not None

    key: tuple[str, Value] | None = None
    values: tuple[float, float] | None = None
    if param.kind == "float":
        if "value" in item:
            errs.append(
                f"{label}: field 'value': {name} is a number; index it by 'direction' "
                f"({' or '.join(DIRECTIONS)}), optionally with 'values: {{min, max}}'"
            )
        direction = item.get("direction")
        if direction not in DIRECTIONS:
            errs.append(
                f"{label}: field 'direction': {direction!r} is not allowed; use {' or '.join(DIRECTIONS)}"
            )
        else:
            key = ("direction", direction)
        if "values" in item:
            values, verrs = _target_range(item["values"], param, f"{label}: field 'values'")
            errs += verrs
    else:
        if "direction" in item or "values" in item:
            errs.append(
                f"{label}: {name} is {param.kind}; index it by 'value' ({param.allowed()}), "
                f"not by 'direction'/'values'"
            )
        if "value" not in item:
            errs.append(f"{label}: missing field 'value' ({param.allowed()})")
        else:
            v, ok = _index_value(param, item["value"])
            if not ok:
                errs.append(
                    f"{label}: field 'value': {item['value']!r} is not allowed for {name}; "
                    f"must be {param.allowed()}"
                )
            else:
                key = ("value", v)

    loosens = item["loosens"]
    if not isinstance(loosens, bool):
        errs.append(f"{label}: field 'loosens': {loosens!r} must be TRUE or FALSE")
    timer = item["max_timer_s"]
    if (
        isinstance(timer, bool)
        or not isinstance(timer, int | float)
        or not math.isfinite(timer)
        or not 0 < timer <= MAX_TIMER_S
    ):
        errs.append(
            f"{label}: field 'max_timer_s': {timer!r} must be a number of seconds, more than 0 "
            f"and at most {MAX_TIMER_S:g}"
        )
    why = item["why"]
    if not isinstance(why, str) or not why.strip():
        errs.append(f"{label}: field 'why': {why!r} must say why the rule exists")

    when = item.get("when", {})
    if when is None:
        when = {}
    probes: list[Probe] = []
    conditions: list[tuple[str, dict[str, Any]]] = []
    if not isinstance(when, Mapping):
        errs.append(
            f"{label}: field 'when': must be a mapping of condition -> spec, got {type(when).__name__}"
        )
    else:
        for cname, spec in when.items():
            ps, cerrs = compile_condition(cname, spec, f"{label}: condition {cname!r}")
            errs += cerrs
            probes += ps
            if isinstance(spec, Mapping):
                conditions.append((cname, dict(spec)))
        errs += contradictions(when, label)
    watch, werrs = watch_mod.parse(
        item.get("watch"),
        present="watch" in item,
        loosens=loosens,
        when=[c for c, _ in conditions],
        probes=probes,
        label=label,
    )
    errs += werrs
    if errs:
        return None, errs
    return Rule(
        rid,
        module,
        node,
        name,
        key,
        loosens,
        float(timer),
        why.strip(),  # type: ignore[arg-type]
        tuple(conditions),
        tuple(probes),
        values,
        source,
        watch=watch,
    ), []


def _index_value(param: catalog.Param, raw: Any) -> tuple[Value, bool]:
    if param.kind == "bool":
        if isinstance(raw, bool):
            return raw, True
        if isinstance(raw, str) and raw.strip().lower() in ("true", "false"):
            return raw.strip().lower() == "true", True
        return raw, False
    if isinstance(raw, str) and raw.strip().upper() in param.choices:
        return raw.strip().upper(), True
    return raw, False


def _target_range(
    spec: Any, param: catalog.Param, label: str
) -> tuple[tuple[float, float] | None, list[str]]:
    if not isinstance(spec, Mapping) or not spec or any(k not in ("min", "max") for k in spec):
        return None, [f"{label}: must be a mapping with 'min' and/or 'max', got {spec!r}"]
    errs = []
    lo, hi = spec.get("min", param.low), spec.get("max", param.high)
    for k, v in (("min", lo), ("max", hi)):
        if isinstance(v, bool) or not isinstance(v, int | float) or not param.in_range(float(v)):
            errs.append(
                f"{label}.{k}: {v!r} is out of range for {param.name}: must be {param.allowed()}"
            )
    if not errs and lo > hi:
        errs.append(f"{label}: min {lo!r} is above max {hi!r}: the rule could never govern a value")
    return (None if errs else (float(lo), float(hi))), errs
