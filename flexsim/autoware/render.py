"""Render an :class:`~flexsim.autoware.export.Export`: readable text, JSON, or a bash script.

The script is the part that touches a vehicle, so it is written defensively: free text (the
program's file name, descriptions) only appears in comments with every control character escaped;
values come quoted for the shell; every ``ros2`` call of apply and restore is bounded by a timeout;
the final restore is retried, and a restore that still fails (or is interrupted) prints, loudly,
the exact commands that restore the value by hand, and the script exits 3.
"""

from __future__ import annotations

import json
import re
import shlex
from collections.abc import Sequence

from flexsim.autoware.export import Command, Export, ros_value
from flexsim.autoware.mapping import KIND_MEANING, mapping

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
            f"flexsim autoware: {printable(ex.source)} -> Autoware.Universe {ex.version} "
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


_V = r"((?:PREV|NEW|LOOP)_\d+)"
_VAR = re.compile(rf'"\$\{{{_V}(?::-)?\}}"|"\${_V}"|\$\{{{_V}(?::-)?\}}|\${_V}')
RETRIES = 3
EXIT_NOT_RESTORED = 3


def printable(text: str) -> str:
    """Free text made safe for one line: control characters (a newline above all) escaped."""
    return "".join(
        ch if ch.isprintable() else ch.encode("unicode_escape").decode("ascii") for ch in str(text)
    )


def _comment(text: str) -> str:
    return "# " + printable(text)


def _words(text: str) -> str:
    """``text`` as shell words that print it literally, except ``$PREV_n``/``$NEW_n``, which
    expand (a value read on the vehicle): no other ``$``, backquote or quote is ever live."""
    out = []
    pos = 0
    for m in _VAR.finditer(text):
        if m.start() > pos:
            out.append(shlex.quote(text[pos : m.start()]))
        out.append(f'"${{{next(g for g in m.groups() if g)}}}"')
        pos = m.end()
    if pos < len(text):
        out.append(shlex.quote(text[pos:]))
    return "".join(out) or "''"


def _show(cmd: Command) -> str:
    """A line printing, on stderr, the command a person types to do ``cmd`` by hand, with every
    value read on the vehicle expanded and quoted for a shell (``printf %q``)."""
    if cmd.operator:
        return f"printf '  %s\\n' {_words(cmd.text)} >&2"
    fmt, args = [], []
    pos = 0
    for m in _VAR.finditer(cmd.text):
        if m.start() > pos:
            fmt.append("%s")
            args.append(shlex.quote(cmd.text[pos : m.start()]))
        fmt.append("%q")
        args.append(f'"${{{next(g for g in m.groups() if g)}:-}}"')
        pos = m.end()
    if pos < len(cmd.text):
        fmt.append("%s")
        args.append(shlex.quote(cmd.text[pos:]))
    return f"printf '  {''.join(fmt)}\\n' {' '.join(args)} >&2"


def _bounded(cmd: Command) -> str:
    """A shell line whose ``ros2`` call cannot hang the script (a restore must come back)."""
    if cmd.operator:
        return "operator " + _words(cmd.text)
    if cmd.text.startswith("ros2 "):
        return "_ros2_bounded " + cmd.text[len("ros2 ") :]
    return cmd.text


def render_sh(ex: Export) -> str:
    """A bash script: read every previous value, check, apply, sleep for each timer, restore.

    An exit at any point (error, Ctrl-C) restores whatever was applied, from the values read.
    Every restore is tried up to three times; one that still fails, or is interrupted by a second
    Ctrl-C, prints the commands that restore it by hand and makes the script exit 3.
    """
    out = [
        "#!/usr/bin/env bash",
        "# operator texts show $(...) for the operator to type; quoted, they never run here:",
        "# shellcheck disable=SC2016",
        _comment(f"flexsim autoware: {ex.source} -> Autoware.Universe {ex.version}"),
        _comment(
            f"({mapping()['versions'][ex.version]}). Generated; review before running on a vehicle."
        ),
        *(_comment(f"note: {w}") for w in ex.warnings),
        "# exit status: 0 applied, held and restored; 1 a check or a step failed (what was applied",
        (
            f"# is restored); 130 interrupted (restored); {EXIT_NOT_RESTORED} SOMETHING IS NOT RESTORED: "
            "the commands to do it by hand are printed."
        ),
        "# FLEXSIM_ROS2_TIMEOUT (seconds, default 10) bounds every ros2 call of apply and restore.",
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
        '_ros2_bounded() { timeout --foreground "${FLEXSIM_ROS2_TIMEOUT:-10}" ros2 "$@"; }',
        "flexsim_failed=0",
        "flexsim_interrupted=0",
    ]
    for s in ex.steps:
        out.append(f"pending_{s.number}=0")
    out.append("")
    for s in ex.steps:
        out.append(f"restore_{s.number}() {{  # {printable(s.action.paramSelect)}")
        body = [_bounded(c) for c in s.restore] or [":"]
        out.append("  " + " &&\n    ".join(body))
        out.append("}")
        out.append(f"manual_{s.number}() {{")
        out += [f"  {_show(c)}" for c in s.manual] or ["  :"]
        out.append("}")
    name_of = {s.number: shlex.quote(s.action.paramSelect) for s in ex.steps}
    out += [
        "# restore step N, retried; when it still fails, say loudly how to restore it by hand",
        "restore_step() {",
        "  local n=$1 name=$2 try",
        f"  for try in {' '.join(str(i) for i in range(1, RETRIES + 1))}; do",
        '    if "restore_$n"; then printf -v "pending_$n" %s 0; return 0; fi',
        '    [ "$flexsim_interrupted" = 1 ] && break',
        f'    echo "flexsim: restoring step $n ($name) failed (attempt $try of {RETRIES})" >&2',
        f'    [ "$try" -lt {RETRIES} ] && sleep 1',
        "  done",
        '  printf -v "pending_$n" %s 2',
        "  flexsim_failed=1",
        "  {",
        '    echo "flexsim: !!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!"',
        '    echo "flexsim: STEP $n ($name) IS NOT RESTORED: the override is still in effect."',
        '    echo "flexsim: restore it by hand, now:"',
        "  } >&2",
        '  "manual_$n"',
        '  echo "flexsim: !!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!" >&2',
        "  return 1",
        "}",
        "cleanup() {",
        "  local status=$?",
        "  trap 'flexsim_interrupted=1' INT TERM  # a Ctrl-C now ends the restore being tried, loudly",
    ]
    for s in ex.steps:
        out.append(
            f'  if [ "$pending_{s.number}" = 1 ]; then echo "flexsim: restoring step {s.number} '
            f'({printable(s.action.paramSelect)})" >&2; restore_step {s.number} {name_of[s.number]} || true; fi'
        )
    out += [
        '  if [ "$flexsim_failed" = 1 ]; then',
        f'    echo "flexsim: NOT EVERYTHING WAS RESTORED (exit {EXIT_NOT_RESTORED}): run the commands above" >&2',
        f"    exit {EXIT_NOT_RESTORED}",
        "  fi",
        '  exit "$status"',
        "}",
        "trap cleanup EXIT",
        "trap 'exit 130' INT TERM",
        "",
        "# 1. check and read every previous value before changing anything",
    ]
    for s in ex.steps:
        out.append(
            _comment(
                f"step {s.number}: {s.action.describe()} -> {s.target} [{s.kind}, {s.fidelity}]"
            )
        )
        for c in s.check + s.read:
            out.append(_sh(c))
            if c.text.startswith(f"PREV_{s.number}="):
                out.append(f'require PREV_{s.number} "the current value for step {s.number}"')
    out += ["", "# 2. apply"]
    for s in ex.steps:
        out.append(_comment(f"step {s.number}: {s.value}"))
        out.append(f"pending_{s.number}=1")
        out += [_bounded(c) for c in s.apply]
        out += [
            f'{_sh(c)} || echo "flexsim: no read-back for step {s.number}" >&2' for c in s.verify
        ]
    out += [
        "",
        "# 3. hold for each timer, then restore (retried; the pending flag clears only on success)",
    ]
    elapsed = 0.0
    for s in sorted(ex.steps, key=lambda s: (s.action.timer, s.number)):
        wait = s.action.timer - elapsed
        if wait > 0:
            out.append(f"sleep {ros_value(wait)}")
        elapsed = s.action.timer
        out.append(f"restore_step {s.number} {name_of[s.number]} || true")
        out += [f"{_sh(c)} || true" for c in s.verify if not c.operator]
    out += [
        f'[ "$flexsim_failed" = 1 ] && exit {EXIT_NOT_RESTORED}',
        'echo "flexsim: done, every step restored" >&2',
    ]
    return "\n".join(out) + "\n"


def _sh(cmd: Command) -> str:
    if cmd.operator:
        return "operator " + _words(cmd.text)
    return _bounded(cmd).replace("$(ros2 ", "$(_ros2_bounded ")
