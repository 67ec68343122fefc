"""Spoken instructions in the loop: a sentence said at a simulation time becomes a submission.

A sentence is translated when it is said, inside the step loop, with the vehicle's status at
that moment as context for translators that use it ("keep a larger distance from him" means a
pedestrian when one is in front). Translation is wall-clock work; simulated time does not wait for
it, and its latency is reported. The submission carries what was said and what the translator
made of it, so the run's events and recording tell the whole story: ``translated`` ->
``received`` -> ``blocked`` / ``applied`` -> ``rolled_back``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

from flexsim.core.submission import Spoken, Submission

TranslatorFactory = Callable[[], object]  # () -> an object with .translate(text) -> Result


class Speech:
    """Translates sentences into submissions; builds the translator only when first needed."""

    def __init__(self, factory: TranslatorFactory) -> None:
        self._factory = factory
        self._translator = None

    @property
    def translator(self):
        if self._translator is None:
            self._translator = self._factory()
        return self._translator

    def load(self) -> Speech:
        """Build the translator now (its index load is start-up work, not a sentence's latency)."""
        _ = self.translator
        return self

    def translate(self, sub: Submission, status: object = None) -> Submission:
        """The submission of a sentence said now, with its program (empty: nothing to do)."""
        t = self.translator
        try:
            result = t.translate(sub.said, context=status)
        except TypeError:  # a translator that takes no situation
            result = t.translate(sub.said)
        return replace(sub, program=result.program, translation=result)


def said(at_s: float, text: str, source: str = "said") -> Submission:
    """A sentence to be said at ``at_s``; the step loop translates it then."""
    return Submission(at_s, (), source, said=text)


def said_all(spoken: Sequence[Spoken], source: str = "said") -> list[Submission]:
    return [said(s.at_s, s.text, source) for s in spoken]


def default_speech() -> Speech:
    """The offline translator over the project's knowledge base (no network, no download)."""
    from flexsim.translate import build

    return Speech(lambda: build("offline"))
