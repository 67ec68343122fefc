"""What reaches the validator: a program submitted at a simulation time, and a sentence said then.

Cases, the command line, a person at the console and the step hook all submit through these two
types; the step loop translates a spoken one when its time comes (the translator is the caller's).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from flexsim.core.autoir import Program


@dataclass(frozen=True)
class Submission:
    """A program submitted at a simulation time (from a case, the CLI or a person).

    A spoken instruction carries what was said and what the translator made of it
    (``translation``, a :class:`flexsim.translate.Result`); its program may be empty (irrelevant
    talk, or a request the catalog cannot express), and then nothing is submitted.
    """

    at_s: float
    program: Program
    source: str
    said: str | None = None
    translation: Any = None


@dataclass(frozen=True)
class Spoken:
    """A sentence a case says at a simulation time; translated when the run starts."""

    at_s: float
    text: str
