"""A second opinion on relevance: a hashed n-gram model of "is this said to the car about driving?"

The translator's own reading (cues, speech acts, clauses) decides. This model, trained on every
labelled sentence in the knowledge base's datasets (``kb/*.jsonl``: ~11 000 distinct sentences by
some forty writers), is a second, independent signal, consulted only where the two can disagree:

- the reading makes a program of a sentence the model is nearly sure is talk ("there was a crash on
  the news this morning, something about someone tailgating"): two opinions disagree, nothing is
  done, and the reason says so;
- the reading calls a sentence talk that the model is nearly sure is a request to the car ("no more
  hard breaking ok"): it is a request not understood, so relevant with no program; the model
  never makes an action.

Measured before adoption, leave-one-writer-out on the first-sight outputs of rounds 34-37 and 41
(1 423 sentences; the model trained without the round it judged): relevance fixed on 16 sentences
and lost on none (the upward gate at 0.98); 2 wrong programs dropped and no right one (the downward
gate at 0.05). Alone the model is as good as the reading at relevance (97.0 %): the two err on
different sentences, which is what makes a second opinion worth its ~0.1 ms.

The gates were measured again on the first-sight outputs of rounds 34-59 (7 400 sentences, 52
sets, each judged by a model trained without its round: ``benchmarks/second_opinion_gates.py``),
with the exemptions below applied (complaints, a light's fault told, a clause that acts read as a
request on its own): dropping a program below
p = 0.3 drops 15 wrong programs and no right one (0.05 dropped 3; 0.4 loses two right ones);
calling a mention not understood talk below 0.1 fixes 11 and loses none (0.2 loses one);
calling talk a request not understood above 0.95 fixes 31 and makes 2 irrelevant sentences
"not understood" (0.98: 20 and none), which does nothing either way. Measured leave-one-round-out,
the gates do not drift as sets are folded in: the in-sample p of a folded sentence is not what
an unseen one reads.

Features: words, word pairs, the first two words (a request opens with its verb, talk with its
subject) and character 4-grams (typos, inflections), hashed into 2^18 weights; logistic
regression fitted by full-batch Adam, deterministic. The weights are derived data: trained once
per set of datasets and cached like the FAISS index, keyed by a fingerprint of the texts and labels
and of this recipe, read back with ``allow_pickle=False`` and rebuilt when damaged.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import os
import re
import tempfile
import zlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from flexsim.core import progress, resources

DIM = 1 << 18
CHARS = 4
ITERATIONS = 400
L2 = 1e-6
STEP = 0.05
RECIPE = f"ngram-logreg/v1/dim{DIM}/chars{CHARS}/it{ITERATIONS}/l2{L2}/step{STEP}"
# fewer labelled sentences, or one class only, and there is no second opinion worth the name
MIN_TRAINING = 1000
# how sure the model must be to overrule: measured on first-sight outputs, leave-one-round-out
# (module docstring): to drop a program, to call a mention talk, to call talk a request
SURE_TALK = 0.3
SURE_MENTION = 0.1
SURE_REQUEST = 0.95
# a clause that acts and reads as a request on its own vetoes the drop (a short clause reads
# nearer 0.5 than its sentence: fewer words, less evidence either way)
SURE_CLAUSE = 0.9

_WORD = re.compile(r"[a-z0-9']+")


def features(text: str) -> np.ndarray:
    """The hashed feature indices of a sentence (sorted, unique)."""
    words = _WORD.findall(text.lower())
    names = ["bias", *words]
    names += [f"{a} {b}" for a, b in itertools.pairwise(words)]
    names += [f"^{w}" for w in words[:2]] + ["^" + " ".join(words[:2])]
    padded = f" {' '.join(words)} "
    names += ["c" + padded[i : i + CHARS] for i in range(len(padded) - CHARS + 1)]
    return np.unique(np.fromiter((zlib.crc32(n.encode()) % DIM for n in names), dtype=np.int64))


def train(texts: Sequence[str], labels: Sequence[bool]) -> np.ndarray:
    """Logistic-regression weights over :func:`features` (float32, ``DIM`` long)."""
    feats = [features(t) for t in texts]
    rows = np.concatenate([np.full(len(f), i) for i, f in enumerate(feats)])
    cols = np.concatenate(feats)
    # each sentence weighs the same whatever its length
    scale = np.array([1 / math.sqrt(len(f)) for f in feats])[rows]
    y = np.asarray(labels, dtype=np.float64)
    n = len(feats)
    w, m, v = np.zeros(DIM), np.zeros(DIM), np.zeros(DIM)
    b1, b2 = 0.9, 0.999
    for t in range(1, ITERATIONS + 1):
        z = np.bincount(rows, weights=w[cols] * scale, minlength=n)
        p = 1 / (1 + np.exp(-np.clip(z, -30, 30)))
        g = np.bincount(cols, weights=(p - y)[rows] * scale, minlength=DIM) / n + L2 * w
        m = b1 * m + (1 - b1) * g
        v = b2 * v + (1 - b2) * g * g
        w -= STEP * (m / (1 - b1**t)) / (np.sqrt(v / (1 - b2**t)) + 1e-8)
    return w.astype(np.float32)


class SecondOpinion:
    """The trained model: :meth:`p_request` is its probability that a sentence is about driving."""

    def __init__(self, weights: np.ndarray, n_trained: int) -> None:
        self.weights = weights
        self.n_trained = n_trained

    def p_request(self, text: str) -> float:
        f = features(text)
        z = float(self.weights[f].sum()) / math.sqrt(len(f))
        return 1 / (1 + math.exp(-max(-30.0, min(30.0, z))))


def training_set(root: Path) -> tuple[list[str], list[bool]]:
    """Every labelled sentence of the knowledge base's datasets (``root/*.jsonl``), once each."""
    from flexsim.translate.evaluate import load_dataset

    seen: dict[str, bool] = {}
    for path in sorted(root.glob("*.jsonl")):
        for item in load_dataset(path):
            seen.setdefault(item.text, item.relevant)
    return list(seen), list(seen.values())


def fingerprint(texts: Sequence[str], labels: Sequence[bool]) -> str:
    h = hashlib.sha256(RECIPE.encode())
    for t, rel in zip(texts, labels, strict=True):
        h.update(f"{int(rel)}\t{t}\n".encode())
    return h.hexdigest()[:16]


def cache_dir() -> Path:
    return resources.cache_dir() / "flexsim-second-opinion"


def load(root: Path, cache: Path | None = None) -> SecondOpinion | None:
    """The model for the datasets under ``root``: cached, else trained (~6 s, once) and cached;
    None when the datasets are too few to train one."""
    texts, labels = training_set(root)
    if len(texts) < MIN_TRAINING or all(labels) or not any(labels):
        return None
    path = (cache or cache_dir()) / f"{fingerprint(texts, labels)}.npy"
    weights = _read(path)
    if weights is None:
        with progress.building(
            f"training the second opinion on relevance ({len(texts)} sentences, once; cached in "
            f"{path.parent})"
        ):
            weights = train(texts, labels)
        _write(path, weights)
    return SecondOpinion(weights, len(texts))


def _read(path: Path) -> np.ndarray | None:
    """The cached weights, or None when missing, damaged or of the wrong shape: rebuilt, never
    trusted."""
    try:
        arr = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError):
        return None
    if arr.dtype != np.float32 or arr.shape != (DIM,) or not np.isfinite(arr).all():
        return None
    return arr


def _write(path: Path, weights: np.ndarray) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=path.stem + ".", suffix=".npy", dir=path.parent)
    except OSError:
        return  # a read-only cache costs the next start-up the training again, nothing else
    try:
        with os.fdopen(fd, "wb") as f:
            np.save(f, weights, allow_pickle=False)
        os.replace(tmp, path)  # atomic: a concurrent reader sees the old file or the new
    except OSError:
        Path(tmp).unlink(missing_ok=True)  # a full disk leaves no half-written file behind
