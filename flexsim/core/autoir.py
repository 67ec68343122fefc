"""AutoIR programs: parse from YAML/JSON, validate against the catalog, dump back.

A program is a tuple of one or more :class:`Action`. Parsing is all-or-nothing: every problem
of every action is collected and reported together, and a program with one bad action is
rejected whole, so nothing of it can be applied. The file shape is :class:`ActionDoc` (published as
``schemas/autoir.schema.json``); text is read by :mod:`flexsim.core.load`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import Discriminator, Field, RootModel, Tag, ValidationError

from flexsim.core import catalog
from flexsim.core import load as loading
from flexsim.core.catalog import Value
from flexsim.core.errors import ProblemsError
from flexsim.core.load import Strict

Mode = Literal["set", "add"]
DEFAULT_TIMER_S = 10.0
MAX_TIMER_S = 3600.0  # an override longer than an hour is a configuration, not an instruction
REQUIRED = ("moduleSelect", "nodeSelect", "paramSelect", "configAction")


class AutoIRError(ProblemsError, ValueError):
    """A program that cannot be accepted; ``problems`` lists every reason, each self-contained."""

    what = "AutoIR"
    note = ", nothing applied"


@dataclass(frozen=True)
class Action:
    """Change one parameter of one node of one module, for ``timer`` seconds once activated."""

    moduleSelect: str
    nodeSelect: str
    paramSelect: str
    configAction: Value
    configMode: Mode = "set"
    timer: float = DEFAULT_TIMER_S

    @property
    def param(self) -> catalog.Param:
        return catalog.BY_NAME[self.paramSelect]

    def target(self, current: Value) -> Value:
        """The value this action sets, given the parameter's current value.

        ``add`` moves a number by ``configAction`` and clamps to the catalog range: "slow down by
        10 km/h" at 2 m/s means stop accelerating at 0, not an invalid program.
        """
        if self.configMode == "set":
            return self.configAction
        p = self.param
        return min(p.high, max(p.low, float(current) + float(self.configAction)))  # type: ignore[type-var]

    def describe(self) -> str:
        p = self.param
        verb = "add" if self.configMode == "add" else "set"
        return f"{verb} {p.path} = {p.format(self.configAction)} for {self.timer:g} s"

    def to_dict(self, *, yaml_style: bool = False) -> dict[str, Any]:
        d = asdict(self)
        if yaml_style and isinstance(self.configAction, bool):
            d["configAction"] = "TRUE" if self.configAction else "FALSE"
        return d


Program = tuple[Action, ...]


# --- parsing ---------------------------------------------------------------------------------


class ActionDoc(Strict):
    """One action as written in a file: the shape (names, types); the catalog checks follow."""

    moduleSelect: str = Field(description="a module name: " + " or ".join(catalog.MODULES))
    nodeSelect: str = Field(description="a node name of that module")
    paramSelect: str = Field(description="a catalog parameter name (flexsim catalog)")
    configAction: bool | str | float = Field(
        description="TRUE or FALSE, an enum value or a number, in the catalog's unit"
    )
    configMode: str = Field("set", description="'set' or 'add'")
    timer: float = Field(
        DEFAULT_TIMER_S, description=f"a number of seconds, more than 0 and at most {MAX_TIMER_S:g}"
    )


def _shape(v: Any) -> str | None:
    """Which form a program is written in; the shape, not trial and error, picks the checks."""
    if isinstance(v, str):
        return "file"
    if isinstance(v, Mapping) or hasattr(v, "moduleSelect"):
        return "action"
    return "actions" if isinstance(v, list) else None


_ACTION = Annotated[ActionDoc, Tag("action")]
_ACTIONS = Annotated[list[ActionDoc], Field(min_length=1), Tag("actions")]
# a program written in place: one action or a non-empty list of them
ProgramSpec = Annotated[
    _ACTION | _ACTIONS,
    Discriminator(
        _shape,
        custom_error_type="program_shape",
        custom_error_message="must be one action (a mapping) or a non-empty list of actions",
    ),
]
# a program in place, or the name of its file
ProgramRef = Annotated[
    Annotated[str, Tag("file")] | _ACTION | _ACTIONS,
    Discriminator(
        _shape,
        custom_error_type="program_shape",
        custom_error_message="must be an AutoIR file name, one action (a mapping) or a "
        "non-empty list of actions",
    ),
]


class ProgramDoc(RootModel[ProgramSpec]):
    """An AutoIR program file: one action (a mapping) or a non-empty list of them."""


def parse_text(text: str, source: str = "<string>") -> Program:
    """Parse YAML or JSON text into a validated program (JSON when ``source`` ends in .json)."""
    try:
        doc = loading.parse(text, source)
    except loading.LoadError as exc:
        raise AutoIRError(exc.problems, source) from None
    return from_document(doc)


def load(path: str | Path) -> Program:
    """Read and validate a program file (``.yaml``, ``.yml`` or ``.json``)."""
    try:
        doc = loading.read(path, "file")
    except loading.LoadError as exc:
        raise AutoIRError(exc.problems, str(path)) from None
    return from_document(doc)


def from_data(data: Any, source: str = "<data>") -> Program:
    """Validate already-decoded data: a mapping (one action) or a list of mappings."""
    return from_document(loading.Document(source, data))


def from_document(doc: loading.Document, base: loading.Path_ = ()) -> Program:
    """Validate the program at ``base`` of ``doc``; every problem positioned and listed."""
    data = doc.get(base)
    source = doc.source
    if data is None:
        raise AutoIRError(
            [
                (
                    f"{doc.where(base)}: the program is empty: give one action (a mapping) "
                    f"or a list of them"
                )
            ],
            source,
        )
    single = isinstance(data, Mapping)
    items = [data] if single else data
    if not isinstance(items, list) or not items:
        raise AutoIRError(
            [
                (
                    f"{doc.where(base)}: a program must be a mapping or a non-empty list of mappings, "
                    f"got {type(data).__name__} {loading.show(data)}"
                )
            ],
            source,
        )
    problems: list[str] = []
    actions: list[Action] = []
    for i, item in enumerate(items):
        label = f"action {i + 1}" if len(items) > 1 else "action"
        at = base if single else (*base, i)
        if not isinstance(item, Mapping):
            problems.append(
                f"{doc.where(at)}: {label}: must be a mapping of {', '.join(REQUIRED)}, "
                f"got {type(item).__name__} {loading.show(item)}"
            )
            continue
        try:
            ActionDoc.model_validate(item)
        except ValidationError as exc:
            problems += loading.problems_of(
                exc,
                doc,
                ActionDoc,
                lambda p, lb=label: (f"{lb}: ", str(p[-1]) if p else ""),
                prefix=at,
            )
            continue
        action, errs = _action(item, label)
        problems += [f"{doc.where((*at, key))}: {text}" for key, text in errs]
        if action is not None:
            actions.append(action)
    if problems:
        raise AutoIRError(problems, source)
    return tuple(actions)


def _action(item: Mapping[str, Any], label: str) -> tuple[Action | None, list[tuple[str, str]]]:
    """The catalog's checks of one well-shaped action: (action, [(field, problem)])."""
    errs: list[tuple[str, str]] = []
    module, node, name = item["moduleSelect"], item["nodeSelect"], item["paramSelect"]
    param = catalog.BY_NAME.get(name)
    if module not in catalog.MODULES:
        errs.append(
            (
                "moduleSelect",
                (
                    f"{label}: moduleSelect {module!r} is not a module{catalog.suggest(module, catalog.MODULES)}; "
                    f"modules are {', '.join(catalog.MODULES)}"
                ),
            )
        )
    elif node not in catalog.MODULES[module]:
        errs.append(
            (
                "nodeSelect",
                (
                    f"{label}: nodeSelect {node!r} is not a node of {module}{catalog.suggest(node, catalog.MODULES[module])}; "
                    f"its nodes are {', '.join(catalog.MODULES[module])}"
                ),
            )
        )
    if param is None:
        names = [p.name for p in catalog.params_of(module, node)] or list(catalog.BY_NAME)
        errs.append(
            (
                "paramSelect",
                (
                    f"{label}: paramSelect {name!r} is not a catalog parameter"
                    f"{catalog.suggest(name, catalog.BY_NAME)}; allowed here: {', '.join(names)}"
                ),
            )
        )
    elif not errs and (param.module, param.node) != (module, node):
        errs.append(
            (
                "paramSelect",
                f"{label}: paramSelect {name!r} belongs to {param.module}/{param.node}, not {module}/{node}",
            )
        )
    if errs:
        return None, errs
    assert param is not None

    mode = item.get("configMode", "set")
    if mode not in ("set", "add"):
        errs.append(
            ("configMode", f"{label}: configMode {mode!r} is not allowed; use 'set' or 'add'")
        )
    elif mode == "add" and param.kind != "float":
        errs.append(
            (
                "configMode",
                f"{label}: configMode 'add' needs a numeric parameter; {name} is {param.kind}, use 'set'",
            )
        )

    value, verr = _value(param, item["configAction"], mode)
    if verr:
        errs.append(
            (
                "configAction",
                f"{label}: configAction {loading.show(item['configAction'])} for {name}: {verr}",
            )
        )

    timer = item.get("timer", DEFAULT_TIMER_S)
    if not 0 < timer <= MAX_TIMER_S:
        errs.append(
            ("timer", f"{label}: timer {timer!r} must be more than 0 and at most {MAX_TIMER_S:g} s")
        )
    if errs:
        return None, errs
    return Action(module, node, name, value, mode, float(timer)), []


_TRUE = {"true", "yes", "on"}
_FALSE = {"false", "no", "off"}


def _value(param: catalog.Param, raw: Any, mode: str) -> tuple[Value, str]:
    """The value in its catalog type, or an explanation of why it cannot be."""
    if param.kind == "bool":
        if isinstance(raw, bool):
            return raw, ""
        if isinstance(raw, str) and raw.strip().lower() in _TRUE | _FALSE:
            return raw.strip().lower() in _TRUE, ""
        return raw, f"must be {param.allowed()}"
    if param.kind == "enum":
        if isinstance(raw, str) and raw.strip().upper() in param.choices:
            return raw.strip().upper(), ""
        return raw, f"must be {param.allowed()}"
    if isinstance(raw, bool) or not isinstance(raw, int | float) or not math.isfinite(raw):
        return raw, f"must be {param.allowed()}"
    value = float(raw)
    if mode == "add":
        span = param.high - param.low  # type: ignore[operator]
        if abs(value) > span:
            return (
                raw,
                f"a change of {value:g} {param.unit} exceeds the whole range ({param.allowed()})",
            )
        return value, ""
    if not param.in_range(value):
        return raw, f"out of range: must be {param.allowed()}"
    return value, ""


def action(
    name: str,
    value: Any,
    *,
    mode: Mode = "set",
    timer: float = DEFAULT_TIMER_S,
    source: str = "<action>",
) -> Action:
    """The validated action on catalog parameter ``name`` (its module and node filled in)."""
    try:
        p = catalog.get(name)
    except KeyError as exc:
        raise AutoIRError([exc.args[0]], source) from None
    return from_data(
        {
            "moduleSelect": p.module,
            "nodeSelect": p.node,
            "paramSelect": name,
            "configAction": value,
            "configMode": mode,
            "timer": timer,
        },
        source,
    )[0]


def parse_start_value(name: str, raw: Any, source: str) -> Value:
    """A parameter's value for the ADS's start configuration (``--param``, a case's ``params``),
    checked like an AutoIR action's; a one-shot request has no start value."""
    p = catalog.BY_NAME.get(name)
    if p is None:
        return action(name, raw, source=source).configAction  # raises, naming the nearest names
    if p.one_shot:
        why = f"{name} is a one-shot request (one change, then back to {p.default}); submit it as an instruction"
        raise AutoIRError([why + ", it has no start value"], source)
    value = raw
    if p.kind == "float" and isinstance(raw, str):
        try:
            value = float(raw)
        except ValueError:
            pass
    return action(name, value, source=source).configAction


# --- dumping ---------------------------------------------------------------------------------


def dump_yaml(program: Program) -> str:
    """Canonical YAML: a mapping for one action, a list for several; booleans as TRUE/FALSE."""
    items = [a.to_dict() for a in program]
    text = yaml.safe_dump(items[0] if len(items) == 1 else items, sort_keys=False)
    # YAML 1.1 reads TRUE/FALSE as booleans; the paper writes them upper case.
    return text.replace(": true\n", ": TRUE\n").replace(": false\n", ": FALSE\n")


def dump_json(program: Program) -> str:
    return json.dumps([a.to_dict() for a in program])


def to_jsonable(program: Program) -> list[dict[str, Any]]:
    return [a.to_dict() for a in program]
