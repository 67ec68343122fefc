"""What a translation returns, whichever backend made it."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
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
        """The batch interface's object (docs/autoir.md)."""
        return {
            "text": self.text,
            "relevant": self.relevant,
            "program": autoir.to_jsonable(self.program),
            "reason": self.reason,
        }


def read_lines(stream: Iterable[bytes] | Iterable[str]) -> Iterator[tuple[str, Result | None]]:
    """The batch interface's input, one instruction a line: ``(text, refusal)`` per line.

    A line that is not UTF-8 is not guessed at: its answer is a refusal that names the line and
    the first bad byte (its ``text`` shows the bad bytes as U+FFFD), and the batch goes on, one
    output line per input line.
    """
    for n, line in enumerate(stream, 1):
        if isinstance(line, str):
            yield line.rstrip("\r\n"), None
            continue
        raw = line.rstrip(b"\r\n")
        try:
            yield raw.decode("utf-8"), None
        except UnicodeDecodeError as exc:
            shown = raw.decode("utf-8", "replace")
            why = (
                f"refused: input line {n} is not UTF-8 text (byte 0x{raw[exc.start]:02x} at "
                f"offset {exc.start}); send UTF-8"
            )
            yield shown, Result(shown, False, (), why, supported=False)
