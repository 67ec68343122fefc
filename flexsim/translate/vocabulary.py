"""The translator's word knowledge, read from ``kb/vocabulary.yaml``: direction words and the
marks of a complaint, each word with its sense, inflections derived rather than listed.

Pure data and pure functions: :func:`load` reads and compiles once; :class:`Vocabulary` answers.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import yaml

from flexsim.translate.kb import KBError, kb_dir

SENSES = ("up", "down")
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
    if rest:  # "bumping up" but also "bump it up", "bump the gap up"
        return {f + tail for f in forms} | {f"{f} (?:\\w+ ){{1,3}}{rest}" for f in forms}
    return forms


def _alternation(words: set[str]) -> str:
    return "|".join(
        sorted((w if "(?:" in w else re.escape(w) for w in words), key=len, reverse=True)
    )


@dataclass(frozen=True)
class Vocabulary:
    direction: dict[str, re.Pattern[str]]  # sense -> every form of every word of that sense
    complaint: re.Pattern[str] | None
    path: Path
    spelling: dict[str, str] = None  # type: ignore[assignment]  # variant -> standard word
    _respell: re.Pattern[str] | None = None
    _elsewhere: re.Pattern[str] | None = None
    _habitual: re.Pattern[str] | None = None

    def elsewhere(self, text: str) -> str | None:
        """The words that place a clause somewhere else than this ride, or None."""
        m = self._elsewhere.search(text) if self._elsewhere else None
        return m.group(0) if m else None

    def habitual(self, text: str) -> str | None:
        """The words that make a clause about what always happens, or None."""
        m = self._habitual.search(text) if self._habitual else None
        return m.group(0) if m else None

    def respell(self, text: str) -> str:
        """``text`` with every known variant spelling replaced by its standard word."""
        if self._respell is None:
            return text
        return self._respell.sub(lambda m: self.spelling[m.group(0)], text)

    def directions(self, text: str) -> list[tuple[int, int, str, str]]:
        """``(start, end, sense, word)`` of each direction word in ``text``."""
        out = []
        for sense, rx in self.direction.items():
            out += [(m.start(), m.end(), sense, m.group(0)) for m in rx.finditer(text)]
        return sorted(out)

    def complains(self, text: str) -> str | None:
        """The words that make a describing clause a complaint, or None."""
        m = self.complaint.search(text) if self.complaint else None
        return m.group(0) if m else None


@lru_cache(maxsize=4)
def load(root: Path | None = None) -> Vocabulary:
    path = (root or kb_dir()) / "vocabulary.yaml"
    if not path.exists():  # a knowledge base of entries only shares the project's vocabulary
        path = kb_dir() / "vocabulary.yaml"
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise KBError(f"{path}: cannot read the vocabulary: {exc}") from None
    direction = {}
    for sense, words in (data.get("direction") or {}).items():
        if sense not in SENSES:
            raise KBError(f"{path}: direction sense {sense!r} is not one of {', '.join(SENSES)}")
        forms = set().union(*(inflections(str(w).lower()) for w in words or []))
        direction[sense] = re.compile(rf"\b(?:{_alternation(forms)})\b")
    complaint = None
    if data.get("complaint"):
        try:
            complaint = re.compile(
                r"\b(?:" + "|".join(f"(?:{c})" for c in data["complaint"]) + r")\b"
            )
        except re.error as exc:
            raise KBError(
                f"{path}: a complaint pattern is not a valid regular expression: {exc}"
            ) from None
    spelling = {}
    for variant, standard in (data.get("spelling") or {}).items():
        if not isinstance(standard, str) or not str(variant).strip():
            raise KBError(f"{path}: spelling {variant!r}: expected a word mapped to a word")
        spelling[str(variant).lower()] = standard.lower()
    respell = (
        re.compile(r"(?<![\w'-])(?:" + _alternation(set(spelling)) + r")(?![\w'-])")
        if spelling
        else None
    )
    return Vocabulary(
        direction,
        complaint,
        path,
        spelling,
        respell,
        _patterns(data.get("elsewhere"), path, "elsewhere"),
        _patterns(data.get("habitual"), path, "habitual"),
    )


def _patterns(raw: object, path: Path, key: str) -> re.Pattern[str] | None:
    """One regular expression for a list of patterns of the vocabulary, or None."""
    if not raw:
        return None
    try:
        return re.compile(r"\b(?:" + "|".join(f"(?:{c})" for c in raw) + r")")  # type: ignore[union-attr]
    except re.error as exc:
        raise KBError(f"{path}: a {key} pattern is not a valid regular expression: {exc}") from None
