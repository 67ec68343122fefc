"""Events: everything that happens to an instruction, stamped with simulation time.

One flat record type so that the summary, the regression table and the Rerun text log all show
the same thing. ``kind`` is one of :data:`KINDS`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

KINDS = (
    "received",  # a program arrived (from a file, a case or a sentence)
    "refused",  # no rule governs an action, or it is invalid: it will never run
    "blocked",  # validation failed this step (reason says which condition)
    "applied",  # the override took effect: old -> new
    "superseded",  # a newer override of the same parameter replaced an active one
    "rolled_back",  # the timer ended: the backed-up value is back
    "suspended",  # a watched loosening rule stopped holding: the backup is in effect for now
    "resumed",  # the watched rule holds again within the timer: the override's value is back
    "expired",  # the validation window ended before the action could be activated
    "failed",  # the run stopped on an error (the reason); the rollback follows
    "restored",  # end of run: every parameter is back to its pre-run value
    "translated",  # a sentence became a program (or no program, with the reason)
    "yielded",  # an active override gives way to the route (a lane that leaves it ahead)
)


@dataclass(frozen=True)
class Event:
    time_s: float
    kind: str
    param: str | None = None
    text: str = ""
    data: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:  # a programming error, not user input
            raise ValueError(f"event kind {self.kind!r} is not one of {KINDS}")

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"time_s": round(self.time_s, 3), "kind": self.kind}
        if self.param is not None:
            d["param"] = self.param
        d["text"] = self.text
        if self.data:
            d["data"] = self.data
        return d

    def line(self) -> str:
        return f"t={self.time_s:7.2f}s  {self.kind:<11} {self.text}"
