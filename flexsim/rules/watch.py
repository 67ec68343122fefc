"""What a loosening rule keeps watching while its override is active (beyond the paper).

The paper's Algorithm 1 checks a rule until the instruction activates, and never again: a
``stop_margin`` 0.5 applied while no pedestrian is in sight then stays in force when one steps
out. A loosening rule therefore also says which of its conditions must *keep* holding for the
whole override, and what happens when one stops holding::

    watch:
      conditions: [pedestrian]   # names from the rule's `when`; default: every one of them
      on_fail: suspend           # suspend (the backup is in effect; resumes when the watched
                                 # conditions hold again before the timer ends) or roll_back
      why: a person in the path needs the full margin, whatever the passenger said before

A loosening rule without ``watch`` watches all its conditions and suspends. ``conditions: []``
watches nothing, and must say why (e.g. ``use_flag`` FALSE: the rule asks for a standstill at
the red, which stops holding the moment the ego sets off; obeying the red again in the middle of
the junction would be the harm). A tightening rule may not have a ``watch``: a more cautious
value is never taken back early.

Kept in its own module so the rule-file schema grows by one field, parsed here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from flexsim.core.status import VehicleStatus
    from flexsim.rules.model import Probe

ON_FAIL = ("suspend", "roll_back")
WATCH_FIELDS = ("conditions", "on_fail", "why")


@dataclass(frozen=True)
class Watch:
    conditions: tuple[str, ...]
    on_fail: str  # one of ON_FAIL
    why: str
    probes: tuple[Probe, ...] = field(repr=False, default=())

    def describe(self) -> str:
        """One line for ``flexsim rules``: what keeps being checked while the override is active."""
        if not self.conditions:
            return f"while active: nothing watched ({self.why})"
        then = "suspended until it holds again" if self.on_fail == "suspend" else "rolled back"
        return f"while active: {', '.join(self.conditions)} watched; when it fails, {then}"

    def failing(self, status: VehicleStatus) -> tuple[Probe, ...]:
        return tuple(p for p in self.probes if not p.test(status))

    def holds(self, status: VehicleStatus) -> bool:
        for p in self.probes:
            if not p.test(status):
                return False
        return True


def parse(
    raw: Any,
    *,
    present: bool,
    loosens: Any,
    when: Sequence[str],
    probes: Sequence[Probe],
    label: str,
) -> tuple[Watch | None, list[str]]:
    """The rule's watch from its ``watch`` field (``present`` says whether the field was given)."""
    label = f"{label}: field 'watch'"
    if loosens is not True:
        if present:
            return None, [
                (
                    f"{label}: only a loosening rule (loosens: TRUE) is watched; a tightening "
                    f"override is never suspended"
                )
            ]
        return None, []
    if not present:
        return Watch(
            tuple(when), "suspend", "every condition of the rule", _select(probes, when)
        ), []
    if not isinstance(raw, Mapping):
        return None, [f"{label}: must be a mapping of {', '.join(WATCH_FIELDS)}, got {raw!r}"]
    errs = [
        f"{label}: unknown field {k!r}; allowed: {', '.join(WATCH_FIELDS)}"
        for k in raw
        if k not in WATCH_FIELDS
    ]
    conds = raw.get("conditions", list(when))
    if not isinstance(conds, list) or not all(isinstance(c, str) for c in conds):
        errs.append(
            f"{label}: 'conditions' must be a list of condition names from 'when' "
            f"({', '.join(when) or 'none'}), got {conds!r}"
        )
        conds = []
    for c in conds:
        if c not in when:
            errs.append(
                f"{label}: condition {c!r} is not in the rule's 'when' "
                f"({', '.join(when) or 'none'})"
            )
    on_fail = raw.get("on_fail", "suspend")
    if on_fail not in ON_FAIL:
        errs.append(f"{label}: 'on_fail' {on_fail!r} is not allowed; use {' or '.join(ON_FAIL)}")
    why = raw.get("why")
    if not isinstance(why, str) or not why.strip():
        errs.append(
            f"{label}: 'why' must say why these conditions are (or are not) watched, got {why!r}"
        )
    if errs:
        return None, errs
    return Watch(tuple(conds), on_fail, why.strip(), _select(probes, conds)), []


def _select(probes: Sequence[Probe], conditions: Sequence[str]) -> tuple[Probe, ...]:
    names = set(conditions)
    return tuple(p for p in probes if p.name.split(".", 1)[0] in names)
