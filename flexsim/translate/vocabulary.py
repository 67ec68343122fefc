"""The translator's word knowledge, read from ``kb/vocabulary.yaml``: direction words and the
marks of a complaint, each word with its sense, inflections derived rather than listed.

Pure data and pure functions: :func:`load` reads (through :mod:`flexsim.core.load`, checked
against :class:`VocabularyDoc`) and compiles once; :class:`Vocabulary` answers.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import ClassVar

from pydantic import Field

from flexsim.core.load import Strict
from flexsim.translate.kb import KBFileError, kb_dir, read, regex_error


class DirectionDoc(Strict):
    """Direction words by sense, each a lemma (its inflections are derived)."""

    noun: ClassVar[str] = "sense"

    up: list[str] | None = Field(
        None, description="a list of words that say more of the quantity named"
    )
    down: list[str] | None = Field(None, description="a list of words that say less of it")


SENSES = tuple(DirectionDoc.model_fields)  # ("up", "down")


class VocabularyDoc(Strict):
    """``kb/vocabulary.yaml``: the translator's direction words and the marks of a complaint."""

    direction: DirectionDoc | None = None
    complaint: list[str] | None = Field(
        None, description="a list of regular expressions that make a describing clause a complaint"
    )
    elsewhere: list[str] | None = Field(
        None,
        description="a list of regular expressions that place a clause somewhere else than this "
        "ride (it neither asks nor complains)",
    )
    habitual: list[str] | None = Field(
        None,
        description="a list of regular expressions that make a clause about what always happens",
    )
    spelling: dict[str, str] | None = Field(
        None,
        description="a mapping of a variant spelling (dialect, text-speak, a common typo) to the "
        "standard word it is read as",
    )
    mixed_in: dict[str, str] | None = Field(
        None,
        description="a mapping of a word or phrase of another language that speakers mix into "
        "English (code-switching: 'frena más suave') to the English it is read as",
    )
    spelling_before: dict[str, dict[str, str]] | None = Field(
        None,
        description="a mapping of a variant spelling that stands for two words to the word it is "
        "read as and the regular expression the word after it must match for that reading",
    )
    left_hand_traffic: list[str] | None = Field(
        None,
        description="a list of regular expressions that mark the speaker as from a country that "
        "drives on the left, where the slow lane is the leftmost and the fast lane the rightmost",
    )
    words_of_their_own: list[str] | None = Field(
        None,
        description="a list of words that look like an inflection of a direction word but are "
        "words of their own (a bumper is no more bump), so they say no direction",
    )
    concepts: list[str] | None = Field(
        None,
        description="a list of words that name the catalog's concepts; each with two neighbouring "
        "letters swapped or one letter left out (a typing slip) is read as the word",
    )
    not_slips: list[str] | None = Field(
        None,
        description="a list of words of their own that a concept's typing slip would spell "
        '("farther" without its r is "father"): never read as the concept',
    )


_VOWELS = "aeiou"


def inflections(lemma: str) -> set[str]:
    """The forms of an English verb or adjective people say: enlarge -> enlarges, enlarged,
    enlarging, enlarger; big -> bigger, biggest; cut -> cuts, cutting. A multi-word lemma
    ("bump up") is inflected on its first word."""
    head, _, rest = lemma.partition(" ")
    tail = f" {rest}" if rest else ""
    w = head
    forms = {w, w + "s", w + "es"}
    stem = w.removesuffix("e")
    if w.endswith("y") and len(w) > 2 and w[-2] not in _VOWELS:
        forms |= {w[:-1] + "ies", w[:-1] + "ied", w[:-1] + "ier", w[:-1] + "iest", w + "ing"}
    else:
        forms |= {stem + "ed", stem + "ing", stem + "er", stem + "est", w + "d", w + "r", w + "st"}
    # one vowel then one consonant at the end of a short word doubles it: big -> bigger, cut -> cutting
    if (
        len(w) <= 4
        and len(w) >= 3
        and w[-1] not in _VOWELS + "wxy"
        and w[-2] in _VOWELS
        and w[-3] not in _VOWELS
    ):
        d = w + w[-1]
        forms |= {d + "ed", d + "ing", d + "er", d + "est"}
    if rest:  # "bumping up" but also "bump it up", "bump the gap up" (not an intensifier there:
        # "back right off the car in front" is the gap's own "back off", more room)
        return {f + tail for f in forms} | {
            f"{f} (?!(?:right|well|way|straight|just) )(?:\\w+ ){{1,3}}{rest}" for f in forms
        }
    return forms


def _alternation(words: set[str]) -> str:
    return "|".join(
        sorted((w if "(?:" in w else re.escape(w) for w in words), key=len, reverse=True)
    )


# the ride itself is there: "while we're in my neighbourhood", "when we get to town"
_RIDE_IS_THERE = re.compile(
    r"\b(while|when|whenever|once|as long as|until|till|as soon as) (we'?re|we are|we get|we go|"
    r"we drive|we're driving|we are driving|we pass|we reach)( (through|into|to|past|near|back))? ?$"
)


_LANE_BY_SPEED = re.compile(r"\b(slow|fast|passing|overtaking) lane\b")
_SIDE_SAID = re.compile(r"\b(slow|fast|passing|overtaking) lane (on|to) the (left|right)\b")


@dataclass(frozen=True)
class Vocabulary:
    direction: dict[str, re.Pattern[str]]  # sense -> every form of every word of that sense
    complaint: re.Pattern[str] | None
    path: Path
    spelling: dict[str, str] = None  # type: ignore[assignment]  # variant -> standard word
    _respell: re.Pattern[str] | None = None
    _elsewhere: re.Pattern[str] | None = None
    _habitual: re.Pattern[str] | None = None
    # (variant before the word its reading depends on, that reading): "ur scaring" -> "you're"
    _respell_before: tuple[tuple[re.Pattern[str], str], ...] = ()
    _left_hand: re.Pattern[str] | None = None

    def sided(self, text: str, said: str = "") -> str:
        """``text`` with a lane named by its speed given its side: on the right by default (the
        catalog's lanes are counted in the travel direction), on the left where the words mark a
        speaker from a country that drives on the left ("stay in the slow lane on the
        motorway"), in ``said`` (the words before respelling: "wee") or ``text``. A lane whose
        side is said ("the slow lane on the right") keeps it."""
        if not (self._left_hand and _LANE_BY_SPEED.search(text)) or _SIDE_SAID.search(text):
            return text
        if not self._left_hand.search(f"{said} {text}"):
            return text
        return _LANE_BY_SPEED.sub(
            lambda m: "leftmost lane" if m[1] == "slow" else "rightmost lane", text
        )

    def elsewhere(self, text: str) -> str | None:
        """The words that place a clause somewhere else than this ride, or None; a place the
        ride is in is no elsewhere ("cap your speed while we're in my neighbourhood")."""
        for m in self._elsewhere.finditer(text) if self._elsewhere else ():
            if not _RIDE_IS_THERE.search(text, 0, m.start()):
                return m.group(0)
        return None

    def habitual(self, text: str) -> str | None:
        """The words that make a clause about what always happens, or None."""
        m = self._habitual.search(text) if self._habitual else None
        return m.group(0) if m else None

    def respell(self, text: str) -> str:
        """``text`` with every known variant spelling replaced by its standard word."""
        for rx, word in self._respell_before:
            text = rx.sub(word, text)
        if self._respell is None:
            return text
        return self._respell.sub(lambda m: self.spelling[m.group(0)], text)

    def directions(self, text: str) -> list[tuple[int, int, str, str]]:
        """``(start, end, sense, word)`` of each direction word in ``text``."""
        found = []
        for sense, rx in self.direction.items():
            found += [(m.start(), m.end(), sense, m.group(0)) for m in rx.finditer(text)]
        # the longer phrase is the word: "drop back" (up) hides its "drop" (down)
        return sorted(longest_first(found))

    def complains(self, text: str) -> str | None:
        """The words that make a describing clause a complaint, or None."""
        m = self.complaint.search(text) if self.complaint else None
        return m.group(0) if m else None


def longest_first(
    spans: list[tuple], weight: Callable[[tuple], float] | None = None
) -> list[tuple]:
    """The ``(start, end, ...)`` spans that do not overlap, the longest taken first, then the
    heavier by ``weight``, then the earlier: "pick up speed" hides its "speed"."""
    key = weight or (lambda _span: 0.0)
    out: list[tuple] = []
    for span in sorted(spans, key=lambda m: (m[0] - m[1], -key(m), m[0])):
        if not any(span[0] < e and s < span[1] for s, e, *_ in out):
            out.append(span)
    return out


def swaps(word: str) -> set[str]:
    """``word`` with two neighbouring letters swapped ("lights" -> "lihgts", "ligths"): the
    typing slip a reader corrects without noticing. Short words are left alone (a swap of a
    four-letter word is too often another word)."""
    if len(word) < 5:
        return set()
    out = {word[:i] + word[i + 1] + word[i] + word[i + 2 :] for i in range(len(word) - 1)}
    return out - {word}


def drops(word: str) -> set[str]:
    """``word`` with one letter left out ("fastr", "distnce", "accelerat"): the other slip of a
    hurried typist. Only words of six letters or more, never the first letter (a dropped first
    letter makes another word too often: "slower" -> "lower"), nor a plural's last "s" (that is
    the singular)."""
    if len(word) < 6:
        return set()
    out = {word[:i] + word[i + 1 :] for i in range(1, len(word))}
    return out - {word, word.removesuffix("s")}


@lru_cache(maxsize=4)
def load(root: Path | None = None) -> Vocabulary:
    path = (root or kb_dir()) / "vocabulary.yaml"
    if not path.exists():  # a knowledge base of entries only shares the project's vocabulary
        path = kb_dir() / "vocabulary.yaml"
    doc = read(path, VocabularyDoc, "vocabulary")
    data = doc.data
    direction = {}
    own = {str(w).lower() for w in data.get("words_of_their_own") or []}
    for sense, words in (data.get("direction") or {}).items():  # one of SENSES: checked
        forms = set().union(*(inflections(str(w).lower()) for w in words or [])) - own
        direction[sense] = re.compile(rf"\b(?:{_alternation(forms)})\b")
    complaint = _patterns(doc, "complaint", "a complaint pattern", r"\b")
    spelling = {str(v).lower(): w.lower() for v, w in (data.get("spelling") or {}).items()}
    # words of another language are read as their English, like a variant spelling; a spelling
    # of the same text wins (it is this project's English)
    for v, w in (data.get("mixed_in") or {}).items():
        spelling.setdefault(str(v).lower(), str(w).lower())
    concepts = {str(w).lower() for w in data.get("concepts") or []}
    words = concepts | set(data.get("not_slips") or [])
    for word in sorted(concepts):
        for slip in (swaps(word) | drops(word)) - words:
            spelling.setdefault(slip, word)
    respell = (
        re.compile(r"(?<![\w'-])(?:" + _alternation(set(spelling)) + r")(?![\w'-])")
        if spelling
        else None
    )
    before = []
    for variant, readings in (data.get("spelling_before") or {}).items():
        for word, nxt in readings.items():
            if err := regex_error(nxt):
                at = doc.where(("spelling_before", variant, word))
                raise KBFileError([f"{at}: {nxt!r} is not a valid regular expression: {err}"])
            rx = rf"(?<![\w'-]){re.escape(str(variant).lower())}(?= (?:{nxt})(?![\w'-]))"
            before.append((re.compile(rx), str(word).lower()))
    return Vocabulary(
        direction,
        complaint,
        path,
        spelling,
        respell,
        _patterns(doc, "elsewhere", "an elsewhere pattern"),
        _patterns(doc, "habitual", "a habitual pattern"),
        tuple(before),
        _patterns(doc, "left_hand_traffic", "a left-hand traffic pattern"),
    )


def _patterns(doc, key: str, what: str, end: str = "") -> re.Pattern[str] | None:
    """One regular expression for the list of patterns under ``key``, or None; a bad pattern is
    named with its position and its own error."""
    raw = doc.data.get(key)
    if not raw:
        return None
    try:
        return re.compile(r"\b(?:" + "|".join(f"(?:{c})" for c in raw) + r")" + end)
    except re.error as exc:
        bad = [(j, e) for j, c in enumerate(raw) if (e := regex_error(c))]
        at, why = (key,), exc
        if bad:
            at, why = (key, bad[0][0]), bad[0][1]
            what = f"{key} pattern {raw[bad[0][0]]!r}"
        raise KBFileError(
            [f"{doc.where(at)}: {what} is not a valid regular expression: {why}"]
        ) from None
