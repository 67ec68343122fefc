"""Export a validated AutoIR program to a real Autoware.Universe: the commands it takes.

Pure: :func:`export` turns a program into :class:`Step` records (check, read, apply, verify,
restore, each a list of shell lines or operator instructions) from the mapping in
``autoware_map.yaml``; :func:`render_text`, :func:`render_json` and :func:`render_sh` format them.
Nothing here talks to ROS. Every shell line is self-contained, so the text output can be copied
into a shell on the vehicle; ``PREV_<n>`` holds the live value read before step ``n`` applies.

Kinds, per step: ``live`` (the node re-reads the parameter at once), ``reload`` (``ros2 param
set`` is accepted but changes nothing until the module plugin is unloaded and loaded again),
``restart`` (read at start-up only: an operator edits the parameter file and relaunches),
``request`` (not a parameter: a service call or RTC approval).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any, Literal

from flexsim.core import catalog
from flexsim.core import load as loading
from flexsim.core.autoir import Action, Program
from flexsim.core.catalog import Value
from flexsim.core.errors import UserError

Kind = Literal["live", "reload", "restart", "request"]
VERSIONS = ("0.39", "head")
DEFAULT_VERSION = "0.39"

KIND_MEANING: Mapping[str, str] = {
    "live": "takes effect at once: the node's parameter callback re-reads it",
    "reload": "`ros2 param set` alone changes nothing; the module plugin is unloaded and loaded "
    "again so that it reads the new value",
    "restart": "read at start-up only: `ros2 param set` says it succeeded and nothing changes; "
    "an operator edits the parameter file and relaunches",
    "request": "not a parameter: applied by a service call or an RTC approval",
}

RTC_STATUS = "/planning/cooperate_status/"
RTC_COMMANDS = "/planning/cooperate_commands/"
RTC_AUTO_MODE = "/planning/enable_auto_mode/"
RTC_SRV = "tier4_rtc_msgs/srv/CooperateCommands"
AUTO_MODE_SRV = "tier4_rtc_msgs/srv/AutoMode"
ACTIVATE = 1
# Prints one JSON list per status the RTC module reports safe: the UUID to approve.
_SAFE_UUIDS = (
    'python3 -c \'import sys,json,yaml; d=yaml.safe_load(sys.stdin.read().split("---")[0]) or {}; '
    '[print(json.dumps(list(s["uuid"]["uuid"]),separators=(",",":"))) '
    'for s in (d.get("statuses") or []) if s.get("safe")]\''
)


@dataclass(frozen=True)
class Command:
    """One line of a step: a shell command, or an instruction for the operator."""

    text: str
    operator: bool = False

    def to_json(self) -> dict[str, str]:
        return {"operator" if self.operator else "run": self.text}


@dataclass(frozen=True)
class Step:
    """What applying one AutoIR action to a real Autoware takes."""

    number: int
    action: Action
    kind: Kind
    target: str  # the real node and parameter, or the mechanism
    value: str  # what is sent, as ros2 reads it
    exact: tuple[str, ...]
    approximate: tuple[str, ...]
    check: tuple[Command, ...] = ()  # must hold before anything is applied
    read: tuple[Command, ...] = ()  # reads the previous value into PREV_<n>
    apply: tuple[Command, ...] = ()
    verify: tuple[Command, ...] = ()
    restore: tuple[Command, ...] = ()
    notes: tuple[str, ...] = ()
    real_default: float | None = None

    @property
    def fidelity(self) -> str:
        return "approximate" if self.approximate else "exact"

    def to_json(self) -> dict[str, Any]:
        return {
            "step": self.number,
            "action": self.action.to_dict(),
            "catalog": self.action.param.path,
            "kind": self.kind,
            "kind_meaning": KIND_MEANING[self.kind],
            "target": self.target,
            "value": self.value,
            "fidelity": self.fidelity,
            "exact": list(self.exact),
            "approximate": list(self.approximate),
            "real_default": self.real_default,
            **{
                k: [c.to_json() for c in getattr(self, k)]
                for k in ("check", "read", "apply", "verify", "restore")
            },
            "timer_s": self.action.timer,
            "notes": list(self.notes),
        }


@dataclass(frozen=True)
class Export:
    version: str
    source: str
    steps: tuple[Step, ...]
    warnings: tuple[str, ...] = field(default=())


# --- the mapping -----------------------------------------------------------------------------

_TOP_KEYS = {"versions", "nodes", "plugin_services", "rtc_modules", "params"}
_PARAM_KEYS = {
    "mechanism",
    "kind",
    "node",
    "param",
    "type",
    "plugin",
    "values",
    "exact",
    "approximate",
    "notes",
    "real_default",
    "versions",
}
_VALUE_KEYS = {"do", "value", "rtc", "approximate", "notes"}
_LIST_KEYS = {"exact", "approximate", "notes"}


@cache
def mapping() -> dict[str, Any]:
    """The mapping file, checked: unknown keys, a catalog parameter without an entry, an entry
    without a node or kind for some version are errors (of the package, so RuntimeError)."""
    text = resources.files("flexsim.autoware").joinpath("map.yaml").read_text(encoding="utf-8")
    try:  # the one reader: duplicate keys and non-finite numbers refused, positioned
        data = loading.parse(text, "autoware_map.yaml").data
    except loading.LoadError as exc:
        raise RuntimeError(str(exc)) from None
    _check_keys(data, _TOP_KEYS, "autoware_map.yaml")
    if tuple(data["versions"]) != VERSIONS:
        raise RuntimeError(
            f"autoware_map.yaml: versions must be {VERSIONS}, got {tuple(data['versions'])}"
        )
    missing = set(catalog.BY_NAME) - set(data["params"])
    extra = set(data["params"]) - set(catalog.BY_NAME)
    if missing or extra:
        raise RuntimeError(
            f"autoware_map.yaml: params missing {sorted(missing)}, unknown {sorted(extra)}"
        )
    for name, entry in data["params"].items():
        _check_keys(entry, _PARAM_KEYS, f"params.{name}")
        for value, spec in (entry.get("values") or {}).items():
            _check_keys(spec, _VALUE_KEYS, f"params.{name}.values.{value}")
        for version in VERSIONS:
            e = resolved(data, name, version)
            for key in ("mechanism", "kind"):
                if key not in e:
                    raise RuntimeError(
                        f"autoware_map.yaml: params.{name} has no {key} for {version}"
                    )
            if e["mechanism"] in ("param", "plugin") and e.get("node") not in data["nodes"]:
                raise RuntimeError(
                    f"autoware_map.yaml: params.{name} names no known node for {version}"
                )
    return data


def _check_keys(d: Any, allowed: set[str], where: str) -> None:
    if not isinstance(d, Mapping):
        raise TypeError(f"{where}: must be a mapping, got {type(d).__name__}")
    bad = set(d) - allowed - set(VERSIONS)
    if bad:
        raise RuntimeError(f"{where}: unknown keys {sorted(bad)}; allowed {sorted(allowed)}")


def resolved(data: Mapping[str, Any], name: str, version: str) -> dict[str, Any]:
    """The entry of ``name`` for ``version``: version keys replace scalars and extend lists."""
    entry = dict(data["params"][name])
    over = (entry.pop("versions", None) or {}).get(version, {})
    _check_keys(over, _PARAM_KEYS - {"versions"}, f"params.{name}.versions.{version}")
    for key, value in over.items():
        entry[key] = list(entry.get(key) or []) + list(value) if key in _LIST_KEYS else value
    return entry


def node_path(name: str) -> str:
    return mapping()["nodes"][name]


# --- values as ros2 reads them ---------------------------------------------------------------


def ros_value(value: Value | float, type_: str = "") -> str:
    """A value as ``ros2 param set`` and ``ros2 service call`` read it (YAML).

    Booleans are ``true``/``false``; doubles always carry a decimal point and never an exponent,
    since ``3`` is an integer to ros2 (and rejected for a double parameter) and ``1e-05`` is a
    string to YAML 1.1.
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if type_ == "string" or isinstance(value, str):
        return str(value)
    v = float(value)
    if not math.isfinite(v):
        raise UserError(f"cannot send {v} to ros2: not a finite number")
    text = f"{v:.6f}".rstrip("0")
    text = text + "0" if text.endswith(".") else text
    return "0.0" if text in ("-0.0", "") else text


# --- building steps --------------------------------------------------------------------------


@dataclass(frozen=True)
class _Ctx:
    n: int
    action: Action
    entry: Mapping[str, Any]
    version: str
    current: Value | None

    @property
    def prev(self) -> str:
        return f"PREV_{self.n}"


def _plugin_call(node: str, verb: str, plugin: str, version: str) -> Command:
    srv = _plugin_services(node, version)[verb]
    return Command(
        f"ros2 service call {node_path(node)}/service/{verb}_plugin {srv} "
        f"\"{{plugin_name: '{plugin}'}}\""
    )


def _plugin_services(node: str, version: str) -> Mapping[str, str]:
    services = mapping()["plugin_services"].get(node, {})
    if version not in services:
        raise RuntimeError(f"autoware_map.yaml: {node} has no plugin services for {version}")
    return services[version]


def _plugin_check(node: str, version: str) -> tuple[Command, ...]:
    out = []
    for verb, srv in _plugin_services(node, version).items():
        svc = f"{node_path(node)}/service/{verb}_plugin"
        out.append(
            Command(
                f'test "$(ros2 service type {svc})" = "{srv}" || '
                f'{{ echo "flexsim: {svc} is not {srv}: this Autoware is not {version}; '
                f'adapt the service calls" >&2; false; }}'
            )
        )
    return tuple(out)


def _param_step(c: _Ctx) -> dict[str, Any]:
    e, a, p = c.entry, c.action, c.action.param
    node, name, type_ = node_path(e["node"]), e["param"], e["type"]
    spec = _value_spec(c)
    read = [
        Command(f"{c.prev}=$(ros2 param get {node} {name} | sed -nE 's/^[A-Za-z ]+ value is: //p')")
    ]
    if a.configMode == "add" and c.current is None:
        # read-modify-write: the live value plus the change, clamped to the catalog range
        var = f"NEW_{c.n}"
        read.append(
            Command(
                f'{var}=$(awk -v cur="${c.prev}" \'BEGIN {{ v = cur + ({ros_value(a.configAction)}); '
                f"if (v < {ros_value(p.low)}) v = {ros_value(p.low)}; if (v > {ros_value(p.high)}) v = {ros_value(p.high)}; "
                f'printf "%.6f", v }}\')'
            )
        )
        value, shown = (
            f'"${var}"',
            f"${var} = ${c.prev} + {ros_value(a.configAction)}, clamped to {p.low:g}..{p.high:g}",
        )
    else:
        target = a.target(c.current) if a.configMode == "add" else a.configAction
        sent = spec.get("value", target)
        value = shown = ros_value(sent, type_)
    set_line = Command(f"ros2 param set {node} {name} {value}")
    back = Command(f'ros2 param set {node} {name} "${c.prev}"')
    apply, restore, check = [set_line], [back], []
    kind = e["kind"]
    if kind == "reload":
        check += _plugin_check(e["node"], c.version)
        for seq in (apply, restore):
            seq += [
                _plugin_call(e["node"], "unload", e["plugin"], c.version),
                _plugin_call(e["node"], "load", e["plugin"], c.version),
            ]
    elif kind == "restart":
        apply = [
            Command(
                f"Stop the vehicle. Set {name}: {shown} in the parameter file that autoware_launch "
                f"loads for {node} (find it: grep -rn '{name.split('.')[-1]}' "
                "$(ros2 pkg prefix autoware_launch)/share/autoware_launch/config) and relaunch "
                "Autoware (ros2 param set would be accepted and change nothing)",
                operator=True,
            )
        ]
        restore = [
            Command(
                f"Stop the vehicle. Set {name} back to ${c.prev} in that file and relaunch "
                "Autoware",
                operator=True,
            )
        ]
    return {
        "target": f"{node} {name} ({type_})",
        "value": shown,
        "check": check,
        "read": read,
        "apply": apply,
        "verify": [Command(f"ros2 param get {node} {name}")],
        "restore": restore,
    }


def _plugin_step(c: _Ctx) -> dict[str, Any]:
    e = c.entry
    node, plugin = e["node"], e["plugin"]
    spec = _value_spec(c)
    verify = [Command("timeout 5 ros2 topic echo --once /api/planning/velocity_factors")]
    out: dict[str, Any] = {
        "target": f"{node_path(node)} plugin {plugin}",
        "check": _plugin_check(node, c.version),
        "verify": verify,
    }
    if spec["do"] == "unload":
        load = _plugin_call(node, "load", plugin, c.version).text
        out.update(
            value=f"unload {plugin}",
            read=[Command(f"{c.prev}=$(ros2 param get {node_path(node)} launch_modules)")],
            apply=[_plugin_call(node, "unload", plugin, c.version)],
            restore=[
                Command(
                    f'case "${c.prev}" in *{plugin}*) {load};; '
                    f'*) echo "flexsim: {plugin} was not in launch_modules; left unloaded" >&2;; esac'
                )
            ],
        )
    else:
        out.update(
            value=f"load {plugin}",
            apply=[_plugin_call(node, "load", plugin, c.version)],
            notes=[
                (
                    "TRUE is Autoware's normal state: the plugin is loaded again if it "
                    "was unloaded; nothing to restore"
                )
            ],
        )
    return out


def _approve_line(c: _Ctx, rtc: str, once: bool) -> Command:
    module = mapping()["rtc_modules"][rtc]
    req = f'"{{commands: [{{uuid: {{uuid: $u}}, module: {{type: {module}}}, command: {{type: {ACTIVATE}}}}}]}}"'
    stop = " break;" if once else ""
    return Command(
        f'( set +e; end=$((SECONDS + {math.ceil(c.action.timer)})); while [ "$SECONDS" -lt "$end" ]; do '
        f"u=$(timeout 5 ros2 topic echo --once {RTC_STATUS}{rtc} | {_SAFE_UUIDS} | head -n 1); "
        f'if [ -n "$u" ]; then ros2 service call {RTC_COMMANDS}{rtc} {RTC_SRV} {req};{stop} fi; '
        f"sleep 1; done ) & LOOP_{c.n}=$!"
    )


def _rtc_step(c: _Ctx) -> dict[str, Any]:
    spec = _value_spec(c)
    do, names = spec["do"], list(spec.get("rtc") or [])
    out: dict[str, Any] = {
        "target": ", ".join(RTC_COMMANDS + n for n in names) or "nothing to send"
    }
    if do in ("approve_once", "approve_loop"):
        once = do == "approve_once"
        out.update(
            value=("approve one " if once else "keep approving ")
            + " / ".join(names)
            + " while safe, for the timer",
            apply=[_approve_line(c, n, once) for n in names],
            verify=[Command(f"timeout 5 ros2 topic echo --once {RTC_STATUS}{n}") for n in names],
            restore=[Command(f'kill "${{LOOP_{c.n}:-}}" 2>/dev/null || true')],
        )
    elif do == "manual_mode":
        out.update(
            value="operator approval for " + " / ".join(names),
            apply=[
                Command(f"ros2 service call {RTC_AUTO_MODE}{n} {AUTO_MODE_SRV} '{{enable: false}}'")
                for n in names
            ],
            verify=[Command(f"timeout 5 ros2 topic echo --once {RTC_STATUS}{n}") for n in names],
            restore=[
                Command(f"ros2 service call {RTC_AUTO_MODE}{n} {AUTO_MODE_SRV} '{{enable: true}}'")
                for n in names
            ],
        )
    else:
        out.update(
            value="nothing",
            notes=[
                (
                    f"{c.action.param.format(c.action.configAction)} is Autoware's normal behaviour: "
                    "nothing to send, nothing to restore"
                )
            ],
        )
    return out


_BUILDERS: Mapping[str, Callable[[_Ctx], dict[str, Any]]] = {
    "param": _param_step,
    "plugin": _plugin_step,
    "rtc": _rtc_step,
}


def _value_spec(c: _Ctx) -> Mapping[str, Any]:
    values = c.entry.get("values")
    if not values:
        return {}
    key = c.action.param.format(c.action.configAction)
    if key not in values:
        raise RuntimeError(f"autoware_map.yaml: {c.action.paramSelect} has no mapping for {key}")
    return values[key]


def parse_current(items: Sequence[str]) -> dict[str, float]:
    """``["max_vel=4.17", ...]`` -> ``{"max_vel": 4.17}``; a UserError naming the bad item."""
    out: dict[str, float] = {}
    for item in items:
        name, sep, raw = item.partition("=")
        name = name.strip()
        if not sep:
            raise UserError(f"--current {item!r}: write PARAM=VALUE, e.g. max_vel=4.17")
        param = catalog.BY_NAME.get(name)
        if param is None:
            raise UserError(
                f"--current {item!r}: {name!r} is not a catalog parameter"
                f"{catalog.suggest(name, catalog.BY_NAME)}"
            )
        if param.kind != "float":
            raise UserError(
                f"--current {item!r}: only numeric parameters take `add`; {name} is {param.kind}"
            )
        try:
            value = float(raw)
        except ValueError:
            raise UserError(
                f"--current {item!r}: {raw!r} is not a number ({param.allowed()})"
            ) from None
        if not math.isfinite(value):
            raise UserError(f"--current {item!r}: {raw!r} is not a finite number")
        out[name] = value
    return out


def export(
    program: Program,
    version: str = DEFAULT_VERSION,
    current: Mapping[str, Value] | None = None,
    source: str = "<program>",
) -> Export:
    """The steps that apply ``program`` to a real Autoware of ``version``.

    ``current`` gives live values (catalog units) to resolve ``add`` actions against; without one,
    an ``add`` becomes a read-modify-write on the vehicle. A parameter named twice is refused:
    the flexsim ledger lets the later supersede the earlier, which a shell script cannot mirror
    safely.
    """
    if version not in VERSIONS:
        raise UserError(f"unknown Autoware version {version!r}; use one of {', '.join(VERSIONS)}")
    current = dict(current or {})
    for name in current:
        catalog.get(name)
    seen: dict[str, int] = {}
    steps = []
    for n, action in enumerate(program, 1):
        name = action.paramSelect
        if name in seen:
            raise UserError(
                f"{source}: action {n} changes {name} again (action {seen[name]}); export one "
                f"action per parameter"
            )
        seen[name] = n
        entry = resolved(mapping(), name, version)
        ctx = _Ctx(n, action, entry, version, current.get(name))
        built = _BUILDERS[entry["mechanism"]](ctx)
        spec = _value_spec(ctx)
        steps.append(
            Step(
                number=n,
                action=action,
                kind=entry["kind"],
                target=built["target"],
                value=built["value"],
                exact=tuple(entry.get("exact") or ()),
                approximate=tuple(entry.get("approximate") or ())
                + tuple(spec.get("approximate") or ()),
                check=tuple(built.get("check", ())),
                read=tuple(built.get("read", ())),
                apply=tuple(built.get("apply", ())),
                verify=tuple(built.get("verify", ())),
                restore=tuple(built.get("restore", ())),
                notes=(KIND_MEANING[entry["kind"]],)
                + tuple(entry.get("notes") or ())
                + tuple(spec.get("notes") or ())
                + tuple(built.get("notes", ())),
                real_default=entry.get("real_default"),
            )
        )
    warnings = [
        (
            "validated against the flexsim catalog only: the rule base's activation conditions "
            "(vehicle stopped, obstacle detected, ...) are not checked on the vehicle; the operator does"
        ),
    ]
    if any(s.kind == "restart" for s in steps):
        warnings.append(
            "a restart step needs the vehicle stopped and Autoware relaunched: it "
            "cannot be a timed override while driving"
        )
        if len(steps) > 1:
            warnings.append(
                "the relaunch of a restart step also resets what the other steps "
                "set; their restore then sets the values read before the run"
            )
    return Export(version, source, tuple(steps), tuple(warnings))


# --- rendering -------------------------------------------------------------------------------


def _lines(label: str, cmds: Sequence[Command]) -> list[str]:
    out = []
    for i, cmd in enumerate(cmds):
        head = f"    {label:<9}" if i == 0 else " " * 13
        out.append(head + ("OPERATOR: " if cmd.operator else "") + cmd.text)
    return out


def render_text(ex: Export) -> str:
    out = [
        (
            f"flexsim autoware: {ex.source} -> Autoware.Universe {ex.version} "
            f"({mapping()['versions'][ex.version]})"
        ),
        *(f"note: {w}" for w in ex.warnings),
        "PREV_<n> holds the live value read before step n; restore uses it.",
    ]
    for s in ex.steps:
        default = (
            f" (autoware_launch default {ros_value(s.real_default)})"
            if s.real_default is not None
            else ""
        )
        out += [
            "",
            f"[{s.number}] {s.action.describe()}",
            f"    real:    {s.target}{default}",
            f"    sends:   {s.value}",
            f"    kind:    {s.kind}: {KIND_MEANING[s.kind]}",
            f"    mapping: {s.fidelity}",
            *(f"      exact:  {x}" for x in s.exact),
            *(f"      approx: {x}" for x in s.approximate),
        ]
        out += _lines("check:", s.check) + _lines("read:", s.read) + _lines("apply:", s.apply)
        out += _lines("verify:", s.verify)
        out.append(f"    hold:    sleep {ros_value(s.action.timer)}   # the timer")
        out += _lines("restore:", s.restore) or ["    restore: nothing"]
        out += [f"    note:    {x}" for x in s.notes[1:]]
    return "\n".join(out)


def render_json(ex: Export) -> str:
    return json.dumps(
        {
            "autoware_version": ex.version,
            "autoware": mapping()["versions"][ex.version],
            "source": ex.source,
            "warnings": list(ex.warnings),
            "steps": [s.to_json() for s in ex.steps],
        },
        indent=2,
    )


def _sh(cmd: Command) -> str:
    if cmd.operator:
        # double quotes keep $PREV_n live; operator texts hold no backquotes (checked in tests)
        return "operator " + json.dumps(cmd.text)
    return cmd.text


def render_sh(ex: Export) -> str:
    """A bash script: read every previous value, check, apply, sleep for each timer, restore.

    An exit at any point (error, Ctrl-C) restores whatever was applied, from the values read.
    """
    out = [
        "#!/usr/bin/env bash",
        f"# flexsim autoware: {ex.source} -> Autoware.Universe {ex.version}",
        f"# ({mapping()['versions'][ex.version]}). Generated; review before running on a vehicle.",
        *(f"# note: {w}" for w in ex.warnings),
        "set -euo pipefail",
        (
            'command -v ros2 >/dev/null || { echo "flexsim: ros2 not found: source the Autoware '
            'workspace first" >&2; exit 2; }'
        ),
        (
            "operator() { printf 'OPERATOR: %s\\n' \"$*\" >&2; read -r -p 'Enter when done "
            "(Ctrl-C restores and stops) ' _ </dev/tty; }"
        ),
        (
            'require() { [ -n "${!1:-}" ] || { echo "flexsim: could not read $2; is Autoware '
            f'{ex.version} running?" >&2; exit 1; }}; }}'
        ),
    ]
    for s in ex.steps:
        out.append(f"pending_{s.number}=0")
    out.append("")
    for s in ex.steps:
        out.append(f"restore_{s.number}() {{  # {s.action.paramSelect}")
        out += [f"  {_sh(c)}" for c in s.restore] or ["  :"]
        out.append("}")
    out.append("cleanup() {")
    for s in ex.steps:
        out.append(
            f'  if [ "$pending_{s.number}" = 1 ]; then pending_{s.number}=0; echo "flexsim: restoring '
            f'step {s.number} ({s.action.paramSelect})" >&2; restore_{s.number} || echo "flexsim: '
            f'restoring step {s.number} failed: restore it by hand" >&2; fi'
        )
    out += ["}", "trap cleanup EXIT", "trap 'exit 130' INT TERM", ""]
    out.append("# 1. check and read every previous value before changing anything")
    for s in ex.steps:
        out.append(
            f"# step {s.number}: {s.action.describe()} -> {s.target} [{s.kind}, {s.fidelity}]"
        )
        for c in s.check + s.read:
            out.append(_sh(c))
            if c.text.startswith(f"PREV_{s.number}="):
                out.append(f'require PREV_{s.number} "the current value for step {s.number}"')
    out += ["", "# 2. apply"]
    for s in ex.steps:
        out.append(f"# step {s.number}: {s.value}")
        out.append(f"pending_{s.number}=1")
        out += [_sh(c) for c in s.apply]
        out += [
            f'{c.text} || echo "flexsim: no read-back for step {s.number}" >&2' for c in s.verify
        ]
    out += ["", "# 3. hold for each timer, then restore"]
    elapsed = 0.0
    for s in sorted(ex.steps, key=lambda s: (s.action.timer, s.number)):
        wait = s.action.timer - elapsed
        if wait > 0:
            out.append(f"sleep {ros_value(wait)}")
        elapsed = s.action.timer
        out.append(f"pending_{s.number}=0; restore_{s.number}")
        out += [f"{c.text} || true" for c in s.verify if not c.operator]
    out.append('echo "flexsim: done, every step restored" >&2')
    return "\n".join(out) + "\n"


def _real(e: Mapping[str, Any]) -> str:
    if e["mechanism"] == "param":
        return f"`{node_path(e['node']).rsplit('/', 1)[-1]}` `{e['param']}`"
    if e["mechanism"] == "plugin":
        return f"unload/load `{e['plugin'].rsplit('::', 1)[-1]}` in `{e['node']}`"
    return "RTC: " + "; ".join(
        f"{v}: {s['do'].replace('_', ' ')}"
        + (f" `{'`, `'.join(s['rtc'])}`" if s.get("rtc") else "")
        for v, s in e["values"].items()
    )


def _approx_parts(e: Mapping[str, Any]) -> list[str]:
    items = list(e.get("approximate") or [])
    items += [x for s in (e.get("values") or {}).values() for x in (s.get("approximate") or [])]
    return list(dict.fromkeys(x.split(":", 1)[0] for x in items))


def markdown_table() -> str:
    """Catalog name -> real node/parameter or mechanism, how it takes effect and what of the
    mapping is approximate, for 0.39 with head's differences (the README's table)."""
    rows = [
        "| catalog | real Autoware 0.39 | head, where different | takes effect | mapping | approximate parts |",
        "|---|---|---|---|---|---|",
    ]
    for p in catalog.PARAMS:
        old, new = (resolved(mapping(), p.name, v) for v in VERSIONS)
        real_old, real_new = _real(old), _real(new)
        kind = old["kind"] if old["kind"] == new["kind"] else f"{old['kind']} (head: {new['kind']})"
        parts = _approx_parts(old) + [x for x in _approx_parts(new) if x not in _approx_parts(old)]
        rows.append(
            f"| `{p.node}/{p.name}` | {real_old} | {real_new if real_new != real_old else '-'} | "
            f"{kind} | {'approximate' if parts else 'exact'} | {'; '.join(parts) or '-'} |"
        )
    return "\n".join(rows)
