"""Where the second opinion's gates should sit, measured on first-sight outputs, leave-one-round-out.

    .venv/bin/python benchmarks/second_opinion_gates.py EVAL.json [EVAL.json ...]

Each EVAL.json is what `flexsim eval --dataset kb/<set>.jsonl --no-targets --failures 0 --json`
wrote for a set at first sight, named after its set (`heldout58.firstsight.json`). For each round
(the number in the set's name) the n-gram model is trained on every other kb sentence, so that it
judges the round's sentences as it would judge unseen ones; a sentence folded into kb reads far
surer in-sample, which is why gates chosen on in-sample p drift. Printed per gate: what each
candidate threshold would have dropped or changed, right against wrong (counts, no asserts). The
exemptions of ``OfflineTranslator._second_opinion`` apply: complaints, a light's fault told, and
a clause that acts reading as a request on its own (its clauses as today's translator splits them,
judged by the same model without the round).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from flexsim.translate import build, offline, second_opinion
from flexsim.translate.evaluate import load_dataset

KB = REPO / "flexsim" / "data" / "kb"


def _round(name: str) -> str:
    m = re.search(r"(\d+)$", name)
    return m.group(1) if m else name


def rows(evals: list[Path]) -> list[dict]:
    """One row per sentence: what the first-sight output did, and p from a model without its round."""
    sets = {p.name.split(".")[0]: p for p in evals}
    every = sorted(KB.glob("*.jsonl"))
    reading = build()  # the offline backend: its clauses are what the veto reads
    out = []
    for rnd in sorted({_round(s) for s in sets}, key=lambda r: (len(r), r)):
        held = [s for s in sets if _round(s) == rnd]
        held_texts = {it.text for s in held for it in load_dataset(KB / f"{s}.jsonl")}
        seen: dict[str, bool] = {}
        for path in every:
            if path.stem in held:
                continue
            for it in load_dataset(path):
                if it.text not in held_texts:
                    seen.setdefault(it.text, it.relevant)
        model = second_opinion.SecondOpinion(
            second_opinion.train(list(seen), list(seen.values())), len(seen)
        )
        for s in held:
            fails = {f["line"]: f for f in json.loads(sets[s].read_text())["failures"]}
            for line, it in enumerate(load_dataset(KB / f"{s}.jsonl"), 1):
                f = fails.get(line)
                p = model.p_request(it.text)
                acting = 0.0
                if p < 0.5:  # only where a gate below could drop it: the clauses that act
                    reading.translate(it.text)
                    acting = max((model.p_request(c) for c in reading._acting), default=0.0)
                out.append(
                    {
                        "text": it.text,
                        "gold_relevant": it.relevant,
                        "relevant": f["got"]["relevant"] if f else it.relevant,
                        "program": bool(f["got"]["program"]) if f else it.kind == "instruction",
                        "failed": f is not None,
                        "wrong": bool(f and f.get("wrong")),
                        "p": p,
                        "acting": acting,
                    }
                )
        print(f"round {rnd}: {len(held)} sets judged", file=sys.stderr)
    return out


def _exempt(row: dict) -> bool:
    t = row["text"].lower()
    return bool(
        offline._COMPLAINT.search(t)
        or offline._FAULT_NOW.search(t)
        or row["acting"] > second_opinion.SURE_CLAUSE
    )


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("evals", nargs="+", type=Path)
    r = rows(ap.parse_args().evals)
    print(f"{len(r)} sentences")
    print("drop a program below p (SURE_TALK): dropped, of them wrong / right")
    for t in (0.05, 0.1, 0.2, 0.3, 0.35, 0.4):
        d = [x for x in r if x["program"] and x["p"] < t and not _exempt(x)]
        wrong, right = sum(x["wrong"] for x in d), sum(not x["failed"] for x in d)
        print(f"  {t:<5} {len(d):4d}  wrong {wrong:3d}  right {right:3d}")
    print("a mention not understood is talk below p (SURE_MENTION): fixed / broken")
    for t in (0.05, 0.1, 0.2, 0.3):
        d = [x for x in r if x["relevant"] and not x["program"] and x["p"] < t]
        fixed = sum(not x["gold_relevant"] for x in d)
        print(f"  {t:<5} {len(d):4d}  fixed {fixed:3d}  broken {len(d) - fixed:3d}")
    print("talk is a request not understood above p (SURE_REQUEST): fixed / broken")
    for t in (0.9, 0.95, 0.97, 0.98, 0.99):
        d = [x for x in r if not x["relevant"] and x["p"] > t]
        fixed = sum(x["gold_relevant"] for x in d)
        print(f"  {t:<5} {len(d):4d}  fixed {fixed:3d}  broken {len(d) - fixed:3d}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
