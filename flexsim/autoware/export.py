"""Export a validated AutoIR program to a real Autoware.Universe: the commands it takes.

Pure: :func:`export` turns a program into :class:`Step` records (check, read, apply, verify,
restore, each a list of shell lines or operator instructions) from the mapping
(:mod:`flexsim.autoware.mapping`); :mod:`flexsim.autoware.render` formats them. Nothing here
talks to ROS. Every shell line is self-contained, so the text output can be copied into a shell on
the vehicle; ``PREV_<n>`` holds the live value read before step ``n`` applies.

Every value that reaches a shell line is either a number formatted here, a catalog enum, or text
from the mapping; each is passed through :func:`shlex.quote` where it is an argument. The program's
file name and other free text never reach a command (the renderer keeps them to escaped comments).

Kinds, per step: ``live`` (the node re-reads the parameter at once), ``reload`` (``ros2 param
set`` is accepted but changes nothing until the module plugin is unloaded and loaded again),
``restart`` (read at start-up only: an operator edits the parameter file and relaunches),
``request`` (not a parameter: a service call or RTC approval).
"""

from __future__ import annotations

import math
import re
import shlex
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from flexsim.autoware.mapping import (
    DEFAULT_VERSION,
    KIND_MEANING,
    VERSIONS,
    Kind,
    mapping,
    node_path,
    resolved,
)
from flexsim.core import catalog
from flexsim.core.autoir import Action, Program
from flexsim.core.catalog import Value
from flexsim.core.errors import UserError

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
    manual: tuple[Command, ...] = ()  # what a person runs to restore by hand (default: restore)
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


def _q(text: str) -> str:
    """One shell word: data never becomes syntax (a no-op for plain paths and names)."""
    return shlex.quote(str(text))


def check_current(name: str, value: Value, what: str = "current value") -> None:
    """A live value given by the user: a catalog parameter, a number, within the catalog range."""
    param = catalog.BY_NAME.get(name)
    if param is None:
        raise UserError(
            f"{what} {name!r}: not a catalog parameter{catalog.suggest(name, catalog.BY_NAME)}"
        )
    if param.kind != "float":
        raise UserError(
            f"{what} {name}={value!r}: only numeric parameters take `add`; {name} is {param.kind}"
        )
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise UserError(f"{what} {name}={value!r}: not a finite number ({param.allowed()})")
    if not param.low <= value <= param.high:
        raise UserError(f"{what} {name}={value:g}: outside the catalog range ({param.allowed()})")


def _plugin_call(node: str, verb: str, plugin: str, version: str) -> Command:
    srv = _plugin_services(node, version)[verb]
    if not re.fullmatch(r"[A-Za-z0-9_:]+", plugin) or not re.fullmatch(r"[A-Za-z0-9_/]+", srv):
        raise RuntimeError(
            f"autoware_map.yaml: plugin {plugin!r} / service {srv!r} is not a plain name"
        )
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
    node, name, type_ = _q(node_path(e["node"])), _q(e["param"]), e["type"]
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
        shown = ros_value(sent, type_)
        value = _q(shown)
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
            read=[Command(f"{c.prev}=$(ros2 param get {_q(node_path(node))} launch_modules)")],
            apply=[_plugin_call(node, "unload", plugin, c.version)],
            manual=[_plugin_call(node, "load", plugin, c.version)],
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
            manual=[
                Command(
                    f"none needed: the approval loop of step {c.n} stops at its timer "
                    "(or kill it: pgrep -f cooperate_commands)",
                    operator=True,
                )
            ],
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
    for name, value in current.items():
        check_current(name, value)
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
                manual=tuple(built.get("manual", built.get("restore", ()))),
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
