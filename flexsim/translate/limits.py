"""What the translator agrees to read: bounds that keep hostile or broken input from costing time.

A passenger's instruction is a sentence or two (the longest in the project's datasets is under 120
characters). Text far longer than that is not an instruction; reading it would only cost time (the
embedding is about 1 ms a token, some cue patterns are quadratic in the length of one word), so it
is refused with a reason before any work. Control characters are read as spaces.
"""

from __future__ import annotations

import re

MAX_TEXT_CHARS = 1000
# the embedding sees at most this many of its own tokens: one 600-character "word" is 600 tokens
MAX_QUERY_TOKENS = 48
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f\u200b-\u200f\u2028\u2029\ufeff]")


def refusal(text: str) -> str | None:
    """Why ``text`` is not read at all, or None when it may be translated."""
    if len(text) > MAX_TEXT_CHARS:
        return (
            f"refused: the text is {len(text)} characters long; an instruction is read up to "
            f"{MAX_TEXT_CHARS} characters (say it in a sentence or two)"
        )
    return None


def clean(text: str) -> str:
    """Control and zero-width characters (and an unpaired surrogate) become spaces."""
    text = _CONTROL.sub(" ", text)
    return text.encode("utf-8", "replace").decode("utf-8") if _has_surrogate(text) else text


def _has_surrogate(text: str) -> bool:
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return True
    return False


def bound_query(text: str, count_tokens, max_tokens: int = MAX_QUERY_TOKENS) -> str:
    """The longest prefix of ``text`` (whole words, then characters) within ``max_tokens``."""
    if count_tokens(text) <= max_tokens:
        return text
    words = text.split()
    while len(words) > 1 and count_tokens(" ".join(words)) > max_tokens:
        words = words[: max(1, len(words) * 3 // 4)]
    out = " ".join(words)
    while len(out) > 1 and count_tokens(out) > max_tokens:
        out = out[: len(out) * 3 // 4]
    return out
