"""What a translation returns, whichever backend made it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from flexsim.core import autoir


@dataclass(frozen=True)
class Result:
    """A translated sentence: relevant or not, the program (empty when none), and why.

    ``program`` has always passed :func:`flexsim.core.autoir.from_data`; a backend that cannot produce a
    valid program returns an empty one with a ``reason``.
    """

    text: str
    relevant: bool
    program: autoir.Program = ()
    reason: str | None = None
    why: tuple[str, ...] = ()  # the trace a person reads: retrieved entries, scores, values
    timings_ms: dict[str, float] = field(default_factory=dict)  # per stage
    supported: bool = True  # False: a driving request the catalog cannot express

    def to_json(self) -> dict[str, Any]:
        """The batch interface's object (../shared/spec/autoir.md)."""
        return {
            "text": self.text,
            "relevant": self.relevant,
            "program": autoir.to_jsonable(self.program),
            "reason": self.reason,
        }
