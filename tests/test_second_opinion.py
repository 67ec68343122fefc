"""The second opinion on relevance: trained from the knowledge base's datasets, cached like the
index (never trusted when damaged), absent when the datasets are too few, and good on a writer it
never saw."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from flexsim.translate import evaluate, kb, second_opinion

SETS = (
    "heldout30.jsonl",
    "heldout31.jsonl",
    "heldout32.jsonl",
    "heldout33.jsonl",
    "heldout34.jsonl",
    "heldout35.jsonl",
)


@pytest.fixture()
def small_kb(tmp_path: Path) -> Path:
    root = tmp_path / "kb"
    root.mkdir()
    for name in SETS:
        shutil.copy(kb.kb_dir() / name, root / name)
    return root


def test_trained_once_cached_and_read_back(small_kb: Path, tmp_path: Path, monkeypatch) -> None:
    cache = tmp_path / "cache"
    first = second_opinion.load(small_kb, cache)
    assert first is not None and first.n_trained >= second_opinion.MIN_TRAINING
    (cached,) = cache.glob("*.npy")

    def no_training(*_a, **_k):
        raise AssertionError("trained again although the cache holds the weights")

    monkeypatch.setattr(second_opinion, "train", no_training)
    again = second_opinion.load(small_kb, cache)
    assert np.array_equal(again.weights, first.weights)
    assert cached.exists()


@pytest.mark.parametrize(
    "damage",
    [
        lambda p: p.write_bytes(b"\x93NUMPY garbage"),
        lambda p: np.save(p, np.ones(7, dtype=np.float32), allow_pickle=False),
        lambda p: np.save(p, np.full(second_opinion.DIM, np.nan, dtype=np.float32)),
    ],
)
def test_a_damaged_cache_is_rebuilt_not_trusted(small_kb: Path, tmp_path: Path, damage) -> None:
    cache = tmp_path / "cache"
    good = second_opinion.load(small_kb, cache)
    (cached,) = cache.glob("*.npy")
    damage(cached)
    rebuilt = second_opinion.load(small_kb, cache)
    # the recipe is deterministic: the same datasets give the same weights
    assert np.array_equal(rebuilt.weights, good.weights)


def test_too_few_or_one_sided_datasets_give_no_second_opinion(tmp_path: Path) -> None:
    root = tmp_path / "kb"
    root.mkdir()
    shutil.copy(kb.kb_dir() / "passenger30.jsonl", root / "passenger30.jsonl")
    assert second_opinion.load(root, tmp_path / "cache") is None  # ~70 sentences
    lines = (kb.kb_dir() / "heldout30.jsonl").read_text(encoding="utf-8").splitlines()
    talk = [ln for ln in lines if '"relevant": false' in ln]
    (root / "passenger30.jsonl").write_text("\n".join(talk * 40) + "\n", encoding="utf-8")
    assert second_opinion.load(root, tmp_path / "cache") is None  # one class only


def test_it_judges_a_writer_it_never_saw(tmp_path: Path) -> None:
    root = tmp_path / "kb"
    root.mkdir()
    for path in kb.kb_dir().glob("*.jsonl"):
        if path.name not in ("heldout41.jsonl", "passenger41.jsonl"):
            shutil.copy(path, root / path.name)
    model = second_opinion.load(root, tmp_path / "cache")
    items = evaluate.load_dataset(kb.kb_dir() / "heldout41.jsonl")
    right = sum((model.p_request(it.text) > 0.5) == it.relevant for it in items)
    # measured 207/212 (97.6 %), as good as the reading itself on this writer's first sight
    assert right / len(items) >= 0.93
