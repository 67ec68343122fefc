"""Hostile and broken input to the translator: bounded time, one answer a line, nothing outside the
catalog, a damaged index cache rebuilt whatever the damage."""

from __future__ import annotations

import io
import json
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from flexsim import cli
from flexsim.core import autoir, catalog
from flexsim.translate import kb, limits
from flexsim.translate.result import read_lines
from flexsim.translate.retrieval import Retriever

# A hang detector, not a benchmark: the translator answers in tens of milliseconds; a pathological
# pattern took 12 s on 10 KB and never finished on 1 MB before the bounds.
HANG_S = 5.0


def _timed(translator, text: str):
    t0 = time.perf_counter()
    r = translator.translate(text)
    return r, time.perf_counter() - t0


# --- length ----------------------------------------------------------------------------------


@pytest.mark.parametrize("size", [limits.MAX_TEXT_CHARS + 1, 10_000, 1_000_000])
def test_a_text_longer_than_the_limit_is_refused_with_a_reason_at_once(translator, size) -> None:
    r, took = _timed(translator, ("slow down and keep left, " * (size // 25 + 1))[:size])
    assert r.program == () and not r.relevant
    assert r.reason.startswith("refused: the text is") and str(limits.MAX_TEXT_CHARS) in r.reason
    assert took < HANG_S


@pytest.mark.parametrize("unit", ["a", "1", "a-", "\u00e9", "!"])
def test_one_enormous_word_under_the_limit_is_answered_in_bounded_time(translator, unit) -> None:
    """The embedding is bounded by the model's own tokens, not by words: 1000 characters of one
    'word' are ~1000 tokens."""
    r, took = _timed(translator, (unit * limits.MAX_TEXT_CHARS)[: limits.MAX_TEXT_CHARS])
    assert took < HANG_S
    assert r.program == ()


def test_the_query_is_bounded_by_the_models_tokens(translator) -> None:
    count = translator.retriever.embeddings.token_count
    q = limits.bound_query("\u00e9" * 900, count)
    assert count(q) <= limits.MAX_QUERY_TOKENS
    short = "slow down please"
    assert limits.bound_query(short, count) == short


# --- numbers that are no instruction ---------------------------------------------------------


@pytest.mark.parametrize(
    "text, why",
    [
        ("wait one million seconds behind the cone", r"1e\+06 s is outside"),
        ("slow down to thirty thousand km/h", r"30000 km/h .* outside max_vel's range"),
        ("slow down to 30,000 km/h", r"30000 km/h .* outside max_vel's range"),
        ("keep left for -3 minutes", r"not understood: 'for -3 minutes' is -180 s"),
        ("keep left for 0 seconds", r"not understood: 'for 0 seconds' is 0 s"),
        ("keep left for 5000 hours", r"at most 3600 s"),
    ],
)
def test_an_impossible_number_is_refused_never_shrunk_to_a_plausible_one(
    translator, text: str, why: str
) -> None:
    r = translator.translate(text)
    assert r.program == (), r.program
    assert r.reason and __import__("re").search(why, r.reason), r.reason


def test_large_number_words_read_as_large_numbers() -> None:
    from flexsim.translate import values

    assert values.normalize("thirty thousand") == "30000"
    assert values.normalize("a million seconds") == "1000000 seconds"
    assert values.normalize("1,500 feet") == "1500 feet"
    assert values.normalize("2,5 seconds") == "2,5 seconds"  # a decimal comma stays a decimal


# --- the batch interface ---------------------------------------------------------------------


def test_bytes_that_are_not_utf8_are_refused_per_line_and_the_batch_goes_on() -> None:
    lines = list(read_lines(io.BytesIO(b"slow down\n\xff\xfe keep left\nplay jazz\r\n")))
    assert [t for t, _ in lines] == ["slow down", "\ufffd\ufffd keep left", "play jazz"]
    assert lines[0][1] is None and lines[2][1] is None
    refused = lines[1][1]
    assert refused.program == () and "input line 2 is not UTF-8 text (byte 0xff" in refused.reason


def test_cli_jsonl_answers_every_line_of_a_hostile_batch(cache, monkeypatch, capsys) -> None:
    monkeypatch.setenv("FLEXSIM_CACHE", str(cache))
    raw = b"\n".join(
        [
            b"slow down",
            b"\xc3\x28 invalid continuation",
            b"x" * 20_000,
            b"\x00\x01\x02 keep left",
            b"\xed\xa0\x80 surrogate bytes",
            b"turn left at the junction",
        ]
    )

    class Stdin:
        buffer = io.BytesIO(raw + b"\n")

    monkeypatch.setattr("sys.stdin", Stdin())
    assert cli.main(["translate", "--jsonl"]) == 0
    out = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(out) == 6
    assert out[0]["program"][0]["paramSelect"] == "max_vel"
    assert out[1]["program"] == [] and "not UTF-8" in out[1]["reason"]
    assert out[2]["program"] == [] and out[2]["reason"].startswith("refused: the text is 20000")
    assert out[3]["program"][0]["configAction"] == "LEFT"  # control characters read as spaces
    assert out[4]["program"] == [] and "not UTF-8" in out[4]["reason"]
    assert out[5]["relevant"] and out[5]["program"] == []


# --- the index cache: any damage means a rebuild ---------------------------------------------


def _copy_kb(tmp_path: Path) -> Path:
    root = tmp_path / "kb"
    shutil.copytree(kb.kb_dir() / "entries", root / "entries")
    shutil.copy(kb.kb_dir() / "chatter.yaml", root / "chatter.yaml")
    return root


def _docstore(path: Path, change) -> None:
    f = path / "docstore.json"
    data = json.loads(f.read_text())
    f.write_text(json.dumps(change(data)))


def _drop_text(d):
    del d["docs"][0]["text"]
    return d


def _swap_texts(d):
    d["docs"][0]["text"], d["docs"][1]["text"] = d["docs"][1]["text"], d["docs"][0]["text"]
    return d


DAMAGE = {
    "index is garbage": lambda p: (p / "index.faiss").write_bytes(b"\x80\x04not an index"),
    "index is truncated": lambda p: (p / "index.faiss").write_bytes(
        (p / "index.faiss").read_bytes()[:1000]
    ),
    "index is missing": lambda p: (p / "index.faiss").unlink(),
    "docstore is not JSON": lambda p: (p / "docstore.json").write_text("{oops"),
    "docstore is a list": lambda p: (p / "docstore.json").write_text("[1, 2, 3]"),
    "docstore docs are a string": lambda p: _docstore(p, lambda d: {**d, "docs": "x"}),
    "docstore doc without text": lambda p: _docstore(p, _drop_text),
    "docstore one doc short": lambda p: _docstore(p, lambda d: {**d, "docs": d["docs"][:-1]}),
    "docstore texts swapped": lambda p: _docstore(p, _swap_texts),
    "docstore of another fingerprint": lambda p: _docstore(p, lambda d: {**d, "fingerprint": "0"}),
    "docstore is not UTF-8": lambda p: (p / "docstore.json").write_bytes(b"\xff\xfe\x00"),
    "chatter.npy truncated": lambda p: (p / "chatter.npy").write_bytes(
        (p / "chatter.npy").read_bytes()[:200]
    ),
    "chatter.npy missing": lambda p: (p / "chatter.npy").unlink(),
    "chatter.npy wrong shape": lambda p: np.save(
        p / "chatter.npy", np.zeros((3, 7), dtype=np.float32)
    ),
    "chatter.npy wrong dtype": lambda p: np.save(
        p / "chatter.npy", np.load(p / "chatter.npy").astype(np.float64)
    ),
    "chatter.npy has NaN": lambda p: np.save(
        p / "chatter.npy", np.full(np.load(p / "chatter.npy").shape, np.nan, dtype=np.float32)
    ),
    "chatter.npy is a pickle": lambda p: (p / "chatter.npy").write_bytes(
        b"\x93NUMPY\x01\x00v\x00{'descr': '|O', 'fortran_order': False, 'shape': (1,), }"
        + b" " * 50
        + b"\n"
        + b"\x80\x04N."
    ),
}


@pytest.fixture(scope="module")
def clean_cache(tmp_path_factory, translator) -> tuple[Path, Path]:
    """One good index, built once; each damage test works on a copy."""
    tmp = tmp_path_factory.mktemp("damage")
    root = _copy_kb(tmp)
    good = tmp / "good"
    Retriever(kb.load(root=root), translator.retriever.embeddings, good)
    return root, good


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_any_damage_to_the_index_cache_means_a_rebuild(
    damage: str, clean_cache, translator, tmp_path: Path
) -> None:
    root, good = clean_cache
    cache = tmp_path / "cache"
    shutil.copytree(good, cache)
    k = kb.load(root=root)
    (path,) = list(cache.iterdir())
    DAMAGE[damage](path)
    r = Retriever(k, translator.retriever.embeddings, cache)
    assert r.built, damage
    hits = r.search(r.embed("keep a bigger distance to the car ahead"), 3)
    assert hits[0].meta["family"] == "common.safe_distance_margin"
    assert r.chatter_score(r.embed("play some jazz")) > 0.8  # the anchors are back too
    again = Retriever(k, translator.retriever.embeddings, cache)
    assert not again.built  # and the rebuilt cache is trusted next time


# --- a property: any text, one answer, bounded time, nothing outside the catalog -------------

ADVERSARIAL = st.sampled_from(
    [
        "slow down",
        "don't",
        "not",
        "never",
        "keep left",
        "right",
        "faster",
        "-3",
        "1e308",
        "nan",
        "inf",
        "0",
        "999999999999 km/h",
        "for -1 hours",
        "for",
        "km/h",
        "mph",
        "feet",
        "and then",
        ",",
        ";",
        "?",
        "!",
        '"',
        "'",
        "the light",
        "gap",
        "wait",
        "seconds",
        "\u00e9",
        "\u202e",
        "\x00",
        "\ud800",
        "\n",
        "a" * 200,
        "https://example.org/?q=slow+down",
        "<script>",
        "${x}",
        "%s%n",
        "(((",
        "\\",
    ]
)
TEXTS = st.one_of(
    st.text(max_size=300),
    st.lists(ADVERSARIAL, max_size=40).map(" ".join),
    st.lists(st.one_of(ADVERSARIAL, st.text(max_size=8)), max_size=30).map("".join),
)


@settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(text=TEXTS)
def test_any_text_gets_one_valid_answer_in_bounded_time(translator, text: str) -> None:
    r, took = _timed(translator, text)
    assert took < HANG_S, (text, took)
    assert isinstance(r.relevant, bool)
    assert r.program == () or r.relevant
    if not r.program:
        assert r.reason  # no program always says why
    for a in r.program:  # every action is of the catalog, in range, as validation says
        p = catalog.BY_NAME[a.paramSelect]
        assert (a.moduleSelect, a.nodeSelect) == (p.module, p.node)
        assert 0 < a.timer <= autoir.MAX_TIMER_S
    autoir.from_data(autoir.to_jsonable(r.program)) if r.program else None
    json.dumps(r.to_json())  # the batch line can always be written


@settings(max_examples=60, deadline=None)
@given(lines=st.lists(st.binary(max_size=60), min_size=1, max_size=8))
def test_any_bytes_give_one_answer_per_line(lines: list[bytes]) -> None:
    raw = b"\n".join(line.replace(b"\n", b" ").replace(b"\r", b" ") for line in lines) + b"\n"
    got = list(read_lines(io.BytesIO(raw)))
    assert len(got) == len(lines)
    for text, refused in got:
        assert isinstance(text, str)
        assert refused is None or (refused.program == () and "not UTF-8" in refused.reason)
