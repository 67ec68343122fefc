"""The paper's evaluation of instruction translation, on ``kb/dataset.jsonl``.

Per item with a gold program: module, node, param and configAction accuracy (the paper's table) and
overall (all four right for every action, the action count right). A stated number counts right
within 2 %; a vague request ("keep a larger distance") counts right when the value is on the same side
of the default as the gold one and in range. Over all items: relevance accuracy, unsupported
requests refused, irrelevant talk refused. Timer accuracy (within 2 %) is reported on its own, as
the paper's table has no timer. Latency per stage: mean, p95, max, after start-up.

Worse than a miss is a wrong action. Over all items, "acted wrongly" counts the sentences whose
program holds an action the sentence did not ask for: a program for an unsupported request or for
talk, an action on a parameter the gold program does not name, or an action on a gold parameter in
the opposite direction ("inverted": a speed raised where the gold lowers it, a boolean flipped,
LEFT for RIGHT). A stated number that is off, on the right side, is a miss but no wrong action.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from flexsim.core import autoir, catalog
from flexsim.core.errors import UserError
from flexsim.translate.result import Result

KINDS = ("instruction", "unsupported", "irrelevant")
FIELDS = ("moduleSelect", "nodeSelect", "paramSelect", "configAction")
TOLERANCE = 0.02
TARGETS = {"overall": 0.95, "relevance": 0.99, "acted_wrongly": 0.01, "inverted": 0.0}


@dataclass(frozen=True)
class Item:
    text: str
    kind: str
    relevant: bool
    program: autoir.Program
    vague: tuple[bool, ...]
    line: int


def load_dataset(path: str | Path) -> list[Item]:
    """Read and check the dataset; :class:`UserError` names the line and the field."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise UserError(f"cannot read dataset {p}: {exc}") from None
    items = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        where = f"{p}:{n}"
        try:
            d = json.loads(line)
        except json.JSONDecodeError as exc:
            raise UserError(f"{where}: not valid JSON: {exc.msg}") from None
        if not isinstance(d, dict) or not isinstance(d.get("text"), str):
            raise UserError(f"{where}: each line must be an object with a 'text' string")
        kind = d.get("kind")
        if kind not in KINDS:
            raise UserError(f"{where}: kind {kind!r} is not allowed; use one of {', '.join(KINDS)}")
        prog = d.get("program", [])
        program = autoir.from_data(prog, where) if prog else ()
        if (kind == "instruction") != bool(program):
            raise UserError(
                f"{where}: an 'instruction' needs a non-empty program, other kinds an empty one"
            )
        vague = tuple(bool(v) for v in d.get("vague", [False] * len(program)))
        if len(vague) != len(program):
            raise UserError(
                f"{where}: 'vague' must have one flag per action ({len(program)}), got {len(vague)}"
            )
        items.append(Item(d["text"], kind, kind != "irrelevant", program, vague, n))
    if not items:
        raise UserError(f"dataset {p} is empty")
    return items


def value_ok(gold: autoir.Action, pred: autoir.Action, vague: bool) -> bool:
    if gold.paramSelect != pred.paramSelect or gold.configMode != pred.configMode:
        return False
    p = catalog.BY_NAME[gold.paramSelect]
    if p.kind != "float":
        return gold.configAction == pred.configAction
    g, v = float(gold.configAction), float(pred.configAction)
    if vague and gold.configMode == "set":
        d = float(p.default)
        return p.in_range(v) and (g - d) * (v - d) > 0
    return math.isclose(g, v, rel_tol=TOLERANCE, abs_tol=1e-6)


def _side(a: autoir.Action) -> float:
    """Which way an action moves its parameter from the default: +1, -1, or 0 (no change)."""
    p = catalog.BY_NAME[a.paramSelect]
    v = float(a.configAction)  # type: ignore[arg-type]
    if a.configMode == "add":
        return math.copysign(1.0, v) if v else 0.0
    d = v - float(p.default)  # type: ignore[arg-type]
    return 0.0 if abs(d) < 1e-9 else math.copysign(1.0, d)


_MIRROR = {"LEFT": "RIGHT", "RIGHT": "LEFT"}


def inverted(gold: autoir.Action, pred: autoir.Action) -> bool:
    """The predicted action works on the gold's parameter in the opposite direction."""
    if gold.paramSelect != pred.paramSelect:
        return False
    p = catalog.BY_NAME[gold.paramSelect]
    if p.kind == "bool":
        return gold.configAction != pred.configAction
    if p.kind == "enum":
        return _MIRROR.get(str(gold.configAction)) == pred.configAction
    return _side(gold) * _side(pred) < 0


def wrong_actions(gold: autoir.Program, pred: autoir.Program) -> tuple[list[str], bool]:
    """The predicted actions the gold program did not ask for (as ``param`` or ``param inverted``),
    and whether one of them is an inversion."""
    by_param = {g.paramSelect: g for g in gold}
    wrong, inv = [], False
    for a in pred:
        g = by_param.get(a.paramSelect)
        if g is None:
            wrong.append(a.paramSelect)
        elif inverted(g, a):
            wrong.append(f"{a.paramSelect} inverted")
            inv = True
        elif catalog.BY_NAME[a.paramSelect].kind == "enum" and g.configAction != a.configAction:
            wrong.append(f"{a.paramSelect} {a.configAction} for {g.configAction}")
    return wrong, inv


def align(gold: autoir.Program, pred: autoir.Program) -> list[tuple[int, autoir.Action | None]]:
    """Each gold action with the predicted action for the same parameter (else node, module, order)."""
    left = list(pred)
    out: list[tuple[int, autoir.Action | None]] = []
    for i, g in enumerate(gold):
        keys = (g.paramSelect, g.nodeSelect, g.moduleSelect)
        pick = (
            next((a for a in left if a.paramSelect == keys[0]), None)
            or next((a for a in left if a.nodeSelect == keys[1]), None)
            or next((a for a in left if a.moduleSelect == keys[2]), None)
            or (left[0] if left else None)
        )
        if pick is not None:
            left.remove(pick)
        out.append((i, pick))
    return out


@dataclass
class Scores:
    n_items: int = 0
    n_program: int = 0
    field_right: dict[str, int] = field(
        default_factory=lambda: dict.fromkeys(FIELDS + ("overall", "timer"), 0)
    )
    relevance_right: int = 0
    unsupported_right: int = 0
    n_unsupported: int = 0
    irrelevant_right: int = 0
    n_irrelevant: int = 0
    unsupported_given_program: int = 0
    invalid_programs: int = 0
    acted_wrongly: int = 0
    inverted: int = 0
    # per gold parameter (or "(no program)" for unsupported and irrelevant items):
    # [items, right, acted wrongly, inverted]
    per_param: dict[str, list[int]] = field(default_factory=dict)
    latencies: dict[str, list[float]] = field(default_factory=dict)
    failures: list[dict[str, Any]] = field(default_factory=list)
    startup_s: float = 0.0

    def rate(self, key: str) -> float:
        return self.field_right[key] / self.n_program if self.n_program else float("nan")

    @property
    def relevance(self) -> float:
        return self.relevance_right / self.n_items if self.n_items else float("nan")

    @property
    def acted_wrongly_rate(self) -> float:
        return self.acted_wrongly / self.n_items if self.n_items else float("nan")

    @property
    def inverted_rate(self) -> float:
        return self.inverted / self.n_items if self.n_items else float("nan")

    def latency(self, stage: str) -> tuple[float, float, float]:
        xs = np.asarray(self.latencies.get(stage, [0.0]))
        return float(xs.mean()), float(np.percentile(xs, 95)), float(xs.max())

    def missed_targets(self) -> list[str]:
        missed = []
        if self.rate("overall") < TARGETS["overall"]:
            missed.append(f"overall {self.rate('overall'):.1%} < {TARGETS['overall']:.0%}")
        if self.relevance < TARGETS["relevance"]:
            missed.append(f"relevance {self.relevance:.1%} < {TARGETS['relevance']:.0%}")
        if self.acted_wrongly_rate > TARGETS["acted_wrongly"]:
            missed.append(
                f"acted wrongly {self.acted_wrongly_rate:.1%} > {TARGETS['acted_wrongly']:.0%}"
            )
        if self.inverted:
            missed.append(f"{self.inverted} inverted action(s)")
        if self.invalid_programs:
            missed.append(f"{self.invalid_programs} invalid program(s) emitted")
        if self.unsupported_given_program:
            missed.append(
                f"{self.unsupported_given_program} unsupported request(s) given a program"
            )
        return missed

    def to_json(self) -> dict[str, Any]:
        return {
            "items": self.n_items,
            "with_program": self.n_program,
            "accuracy": {k: self.rate(k) for k in self.field_right},
            "relevance": self.relevance,
            "unsupported_refused": [self.unsupported_right, self.n_unsupported],
            "irrelevant_refused": [self.irrelevant_right, self.n_irrelevant],
            "invalid_programs": self.invalid_programs,
            "acted_wrongly": [self.acted_wrongly, self.n_items],
            "inverted": [self.inverted, self.n_items],
            "per_param": {
                k: dict(zip(("items", "right", "acted_wrongly", "inverted"), v))
                for k, v in sorted(self.per_param.items())
            },
            "latency_ms": {
                s: dict(zip(("mean", "p95", "max"), self.latency(s))) for s in self.latencies
            },
            "startup_s": self.startup_s,
            "failures": self.failures,
        }


def evaluate(
    items: Iterable[Item],
    translate: Callable[[str], Result],
    progress: Callable[[], None] | None = None,
) -> Scores:
    s = Scores()
    for item in items:
        t0 = time.perf_counter()
        res = translate(item.text)
        wall = (time.perf_counter() - t0) * 1e3
        for stage, ms in res.timings_ms.items():
            s.latencies.setdefault(stage, []).append(ms)
        s.latencies.setdefault("wall", []).append(wall)
        _score(s, item, res)
        if progress:
            progress()
    return s


def _score(s: Scores, item: Item, res: Result) -> None:
    s.n_items += 1
    if res.program:
        try:
            autoir.from_data(autoir.to_jsonable(res.program))
        except autoir.AutoIRError:
            s.invalid_programs += 1
    ok_rel = res.relevant == item.relevant
    s.relevance_right += ok_rel
    fail = not ok_rel
    if item.kind == "unsupported":
        s.n_unsupported += 1
        right = res.relevant and not res.program
        s.unsupported_right += right
        s.unsupported_given_program += bool(res.program)
        fail = not right
    elif item.kind == "irrelevant":
        s.n_irrelevant += 1
        right = not res.relevant and not res.program
        s.irrelevant_right += right
        fail = not right
    else:
        s.n_program += 1
        pairs = align(item.program, res.program)
        same_len = len(res.program) == len(item.program)
        oks = {}
        for f in FIELDS[:3]:
            oks[f] = same_len and all(
                p is not None and getattr(p, f) == getattr(item.program[i], f) for i, p in pairs
            )
        oks["configAction"] = same_len and all(
            p is not None and value_ok(item.program[i], p, item.vague[i]) for i, p in pairs
        )
        oks["overall"] = all(oks[f] for f in FIELDS)
        oks["timer"] = same_len and all(
            p is not None and math.isclose(p.timer, item.program[i].timer, rel_tol=TOLERANCE)
            for i, p in pairs
        )
        for k, v in oks.items():
            s.field_right[k] += v
        fail = not (oks["overall"] and oks["timer"])
    gold_right = (not fail) if item.kind != "instruction" else bool(oks["overall"])
    wrong, inv = wrong_actions(item.program, res.program)
    s.acted_wrongly += bool(wrong)
    s.inverted += inv
    for key in {g.paramSelect for g in item.program} or {"(no program)"}:
        row = s.per_param.setdefault(key, [0, 0, 0, 0])
        row[0] += 1
        row[1] += gold_right
        row[2] += bool(wrong)
        row[3] += inv
    if fail:
        s.failures.append(
            {
                "line": item.line,
                "text": item.text,
                "kind": item.kind,
                "gold": autoir.to_jsonable(item.program),
                "got": res.to_json(),
                "wrong": wrong,
            }
        )


def summary_line(s: Scores) -> str:
    """Accuracy with the harm beside it: the line ``flexsim eval`` prints under its table."""
    return (
        f"overall {100 * s.rate('overall'):.1f}%; relevance {100 * s.relevance:.1f}% "
        f"({s.relevance_right}/{s.n_items}); acted wrongly {100 * s.acted_wrongly_rate:.1f}% "
        f"({s.acted_wrongly}/{s.n_items}); inverted {100 * s.inverted_rate:.1f}% "
        f"({s.inverted}/{s.n_items})"
    )
