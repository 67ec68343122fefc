"""The evaluation: dataset checks, scoring rules, and the offline targets on the project's dataset."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from flexsim import cli
from flexsim.core import autoir
from flexsim.translate import build, evaluate, kb

DATASET = kb.kb_dir() / "dataset.jsonl"


@pytest.fixture(scope="module")
def items() -> list[evaluate.Item]:
    return evaluate.load_dataset(DATASET)


@pytest.fixture(scope="module")
def ours(cache: Path, items):
    mp = pytest.MonkeyPatch()
    mp.setenv("FLEXSIM_CACHE", str(cache))
    t = build(kb="ours")
    yield evaluate.evaluate(items, t.translate)
    mp.undo()


def test_dataset_has_the_sizes_the_issue_asks_for(items) -> None:
    kinds = [i.kind for i in items]
    assert kinds.count("instruction") >= 170
    assert kinds.count("irrelevant") >= 30
    assert kinds.count("unsupported") >= 15
    assert any(len(i.program) == 2 for i in items)
    assert any(i.program and i.program[0].timer != autoir.DEFAULT_TIMER_S for i in items)


def _grams(text: str) -> set[str]:
    t = re.sub(r"[^a-z0-9 ]", "", text.lower())
    return {t[i : i + 4] for i in range(len(t) - 3)}


def test_dataset_is_worded_independently_of_the_knowledge_base(items) -> None:
    k = kb.load()
    kb_texts = (
        [p for e in k.entries.values() for p in e.phrasings]
        + [e.scenario for e in k.entries.values()]
        + list(k.chatter)
    )
    kb_grams = [_grams(t) for t in kb_texts]
    for item in items:
        g = _grams(item.text)
        closest = max(len(g & h) / len(g | h) for h in kb_grams)
        assert closest < 0.55, (
            f"dataset line {item.line} repeats a knowledge base text: {item.text!r}"
        )


@pytest.mark.parametrize(
    "line, message",
    [
        (
            '{"text": "x", "kind": "chat"}',
            r"kind 'chat' is not allowed; use one of instruction, unsupported, irrelevant",
        ),
        (
            '{"text": "x", "kind": "instruction", "program": []}',
            r"an 'instruction' needs a non-empty program",
        ),
        (
            (
                '{"text": "x", "kind": "instruction", "program": [{"moduleSelect": "planning", "nodeSelect": "velocity_smoother", '
                '"paramSelect": "max_vel", "configAction": 50}]}'
            ),
            r"configAction 50 for max_vel: out of range",
        ),
        ("not json", r":1: not valid JSON"),
    ],
)
def test_a_bad_dataset_line_is_named(tmp_path: Path, line: str, message: str) -> None:
    f = tmp_path / "d.jsonl"
    f.write_text(line + "\n")
    with pytest.raises(Exception, match=message):
        evaluate.load_dataset(f)


def _act(param: str, value, mode: str = "set") -> autoir.Action:
    from flexsim.core import catalog

    p = catalog.BY_NAME[param]
    return autoir.Action(p.module, p.node, p.name, value, mode)


def test_vague_values_count_on_the_right_side_of_the_default_and_stated_ones_within_2_percent() -> (
    None
):
    gold = _act("common.safe_distance_margin", 8.0)
    assert evaluate.value_ok(gold, _act("common.safe_distance_margin", 12.0), vague=True)
    assert not evaluate.value_ok(gold, _act("common.safe_distance_margin", 3.0), vague=True)
    assert not evaluate.value_ok(
        gold, _act("common.safe_distance_margin", 4.0), vague=True
    )  # the default is not a change
    assert evaluate.value_ok(gold, _act("common.safe_distance_margin", 8.15), vague=False)
    assert not evaluate.value_ok(gold, _act("common.safe_distance_margin", 8.3), vague=False)
    assert not evaluate.value_ok(
        _act("max_vel", -2.0, "add"), _act("max_vel", -2.0), vague=False
    )  # mode counts


def test_offline_meets_the_targets_on_the_project_dataset(ours) -> None:
    assert ours.rate("overall") >= 0.95, ours.failures[:5]
    assert ours.relevance >= 0.99, ours.failures[:5]
    assert ours.invalid_programs == 0
    assert ours.unsupported_given_program == 0
    assert ours.missed_targets() == []


def test_the_manual_baseline_is_much_worse(cache: Path, items, ours, monkeypatch) -> None:
    monkeypatch.setenv("FLEXSIM_CACHE", str(cache))
    manual = evaluate.evaluate(items, build(kb="manual").translate)
    assert manual.rate("overall") <= ours.rate("overall") - 0.4
    assert manual.rate("moduleSelect") > manual.rate(
        "paramSelect"
    )  # coarse choices survive, fine ones do not
    assert manual.invalid_programs == 0  # worse, but never invalid


def _wide(out: str) -> list[str]:
    return [line for line in out.splitlines() if len(line) > 80]


def test_cli_eval_prints_the_table_and_writes_json(
    cache: Path, monkeypatch, capsys, tmp_path: Path
) -> None:
    monkeypatch.setenv("FLEXSIM_CACHE", str(cache))
    monkeypatch.setenv("COLUMNS", "80")  # a CI log: every table and line fits
    small = tmp_path / "small.jsonl"
    lines = DATASET.read_text().splitlines()
    small.write_text("\n".join(lines[:5] + lines[-3:]) + "\n")
    out_json = tmp_path / "scores.json"
    # --no-targets: this test is about what is printed; a timing target is no test's business
    args = ["eval", "--dataset", str(small), "--json", str(out_json), "--no-targets"]
    assert cli.main(args) == 0
    out = capsys.readouterr().out
    for col in (
        "moduleSelect",
        "nodeSelect",
        "paramSelect",
        "configAction",
        "overall",
        "relevance accuracy",
        "acted wrongly",
        "inverted",
        "per parameter",
        "p95",
    ):
        assert col in out
    assert not _wide(out), _wide(out)
    for name, ours, paper, manual in (("paramSelect", "100.0%", "93.5%", "50%"),):
        assert re.search(rf"│ {name} +│ +{ours} │ +{paper} │ +{manual} │", out), out
    scores = json.loads(out_json.read_text())
    assert scores["items"] == 8 and scores["accuracy"]["overall"] == 1.0
    assert scores["acted_wrongly"] == [0, 8] and scores["inverted"] == [0, 8]
    assert set(scores["per_param"]["(no program)"]) == {
        "items",
        "right",
        "acted_wrongly",
        "inverted",
    }


def test_cli_eval_exits_1_when_a_target_is_missed(
    cache: Path, monkeypatch, capsys, tmp_path: Path
) -> None:
    monkeypatch.setenv("FLEXSIM_CACHE", str(cache))
    monkeypatch.setenv("COLUMNS", "80")
    wrong = tmp_path / "wrong.jsonl"  # gold that says the opposite of what the sentence asks
    wrong.write_text(
        json.dumps(
            {
                "text": "Brake more gently.",
                "kind": "instruction",
                "vague": [True],
                "program": [
                    {
                        "moduleSelect": "planning",
                        "nodeSelect": "velocity_smoother",
                        "paramSelect": "normal.min_acc",
                        "configAction": -2.0,
                    }
                ],
            }
        )
        + "\n"
    )
    assert cli.main(["eval", "--dataset", str(wrong)]) == 1
    out = capsys.readouterr().out
    assert "targets missed: overall 0.0% < 95%" in out
    assert "miss line 1 (instruction):" in out and '     gold [{"moduleSelect"' in out
    assert not _wide(out), _wide(out)  # the miss, its sentence and programs wrapped too
