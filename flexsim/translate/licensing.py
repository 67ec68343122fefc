"""The licensing gate: an action leaves a translator only when the sentence's own words license it.

The offline translator builds its programs from licensed parts (a request, a named concept, a
known direction). A chat model's answer is checked here against the same reading of the sentence
before AutoIR validation: an action on a parameter the sentence does not name, or one whose
direction (or value, for booleans and choices) contradicts what the words say, is dropped with
the reason. Where the words name the concept but say no direction the offline reader knows
("enlarge" before it was in the vocabulary), the model's reading is the one that resolves it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from flexsim.core import autoir, catalog


@dataclass(frozen=True)
class Reading:
    """What the sentence's words license: the parameters it names in a clause that asks, and the
    offline translator's action for each where it understood one."""

    named: frozenset[str]
    actions: dict[str, autoir.Action]
    talk: str | None  # why the sentence asks for nothing, when it does not


def side(a: autoir.Action) -> float:
    """+1 / -1 / 0: which way the action moves its parameter from the default."""
    p = catalog.BY_NAME[a.paramSelect]
    if p.kind != "float":
        return 0.0
    v = float(a.configAction)  # type: ignore[arg-type]
    if a.configMode == "add":
        return math.copysign(1.0, v) if v else 0.0
    d = v - float(p.default)  # type: ignore[arg-type]
    return 0.0 if abs(d) < 1e-9 else math.copysign(1.0, d)


def gate(program: autoir.Program, reading: Reading) -> tuple[autoir.Program, list[str]]:
    """The actions the reading licenses, and a reason for each one dropped."""
    kept, dropped = [], []
    for a in program:
        mine = reading.actions.get(a.paramSelect)
        if reading.talk:
            dropped.append(
                f"dropped {a.paramSelect}: the sentence asks for nothing ({reading.talk})"
            )
        elif a.paramSelect not in reading.named:
            dropped.append(
                f"dropped {a.paramSelect} = {a.configAction}: the sentence does not name it"
            )
        elif mine is not None and catalog.BY_NAME[a.paramSelect].kind != "float":
            if mine.configAction != a.configAction:
                dropped.append(
                    f"dropped {a.paramSelect} = {a.configAction}: the sentence says "
                    f"{mine.configAction}"
                )
            else:
                kept.append(a)
        elif mine is not None and side(mine) * side(a) < 0:
            said = "lower" if side(mine) < 0 else "higher"
            dropped.append(
                f"dropped {a.paramSelect} = {a.configAction} ({a.configMode}): it goes the other "
                f"way; the sentence says {said}"
            )
        elif mine is not None and side(mine) and not side(a):
            dropped.append(
                f"dropped {a.paramSelect} = {a.configAction}: no change, the sentence asks for one"
            )
        else:
            kept.append(a)
    return tuple(kept), dropped
