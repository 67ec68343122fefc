"""``flexsim paper``: the paper's experiment tables, reproduced on SUMO, beside the paper's claims.

The experiments are data (``experiments/paper.yaml``): a scenario case, a sentence said at a
time, behavioural goals measured in the simulation. For each sentence flexsim translates it (in
the loop, with the situation of that moment), validates it against the rule base, executes it,
and judges the run by the goals; the native ADS runs the same case with nothing said. The
verdict compares the yes/no columns with the paper's; rule-matching cost per round and the
end-to-end latency from sentence to activation are reported beside the paper's figures.
"""

from __future__ import annotations

import argparse
import json
import statistics
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from rich.console import Console
from rich.table import Table

from flexsim.core import autoir, catalog, resources
from flexsim.core.errors import UserError
from flexsim.harness import metrics, scenario
from flexsim.harness.loop import RunResult, run
from flexsim.harness.metrics import Expectation
from flexsim.translate.speech import Speech, said

EXPERIMENTS = resources.data("experiments", "paper.yaml")
PAPER_RULE_MS = 0.77  # the paper's worst rule-matching delay per round


@dataclass(frozen=True)
class Experiment:
    table: str  # "simulation" or "real_vehicle"
    name: str
    scenario: str
    case: str
    at_s: float
    goal: tuple[Expectation, ...]
    paper: dict[str, Any]
    sentences: tuple[str, ...]
    duration_s: float | None = None
    params: dict[str, Any] = field(default_factory=dict)


@dataclass
class Row:
    experiment: Experiment
    sentence: str
    program: autoir.Program
    relevant: bool
    rule: str | None
    handled: bool
    goals: list[metrics.Check]
    translation_ms: float | None
    activation_after_s: float | None  # simulated seconds from the sentence to activation
    autoir_as_paper: bool
    result: RunResult


def load(path: Path = EXPERIMENTS) -> list[Experiment]:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise UserError(f"{path}: cannot read the experiments: {exc}") from None
    if not isinstance(data, dict) or set(data) - set(TABLES) or not any(data.get(t) for t in TABLES):
        raise UserError(f"{path}: an experiments file is a mapping with the tables {', '.join(TABLES)}")
    out = []
    for table in TABLES:
        for i, e in enumerate(data.get(table) or []):
            out.append(_experiment(table, e, f"{path}: {table} experiment {i + 1}"))
    return out


TABLES = ("simulation", "real_vehicle")
KEYS = {"experiment", "scenario", "case", "at", "goal", "paper", "sentences", "duration_s", "params"}
PAPER_KEYS = {"simulation": {"autoir", "rule", "flexsim", "native"}, "real_vehicle": {"autoir", "rule", "executed"}}


def _experiment(table: str, e: Any, where: str) -> Experiment:
    if not isinstance(e, dict):
        raise UserError(f"{where}: must be a mapping")
    unknown, missing = set(e) - KEYS, (KEYS - {"duration_s", "params"}) - set(e)
    if unknown or missing:
        raise UserError(f"{where}: unknown keys {sorted(unknown)}, missing keys {sorted(missing)}; keys: {', '.join(sorted(KEYS))}")
    at = e["at"]
    if isinstance(at, bool) or not isinstance(at, int | float) or at < 0:
        raise UserError(f"{where}: at {at!r} must be a simulation time, 0 or more seconds")
    paper = e["paper"]
    if not isinstance(paper, dict) or set(paper) != PAPER_KEYS[table]:
        raise UserError(f"{where}: paper must give {', '.join(sorted(PAPER_KEYS[table]))}")
    autoir.from_data(paper["autoir"], f"{where}: paper.autoir")
    sentences = e["sentences"]
    if not isinstance(sentences, list) or not sentences or not all(isinstance(s, str) and s.strip() for s in sentences):
        raise UserError(f"{where}: sentences must be a non-empty list of sentences")
    goal = []
    for j, g in enumerate(e["goal"] or []):
        if not isinstance(g, dict) or "metric" not in g:
            raise UserError(f"{where}: goal {j + 1} needs a metric")
        g = dict(g)
        expectation = Expectation(g.pop("metric"), g.pop("args", {}) or {}, **g)
        metrics.validate(expectation, f"{where}: goal {j + 1}")
        goal.append(expectation)
    if not goal:
        raise UserError(f"{where}: an experiment needs a goal")
    sc = scenario.get(e["scenario"])
    sc.case(e["case"])
    params = {n: autoir.parse_start_value(n, v, f"{where}: params") for n, v in (e.get("params") or {}).items()}
    return Experiment(table, str(e["experiment"]), sc.name, e["case"], float(at), tuple(goal), paper,
                      tuple(sentences), e.get("duration_s"), params)


def _matches_paper(program: autoir.Program, paper_autoir: dict[str, Any]) -> bool:
    """Module, node, param as the paper's; the value equal, or for a vague request on the same
    side of the default (the paper's 3.0 m and 5.0 s are one choice of "larger" and "longer")."""
    gold = autoir.from_data(paper_autoir)[0]
    for a in program:
        if (a.moduleSelect, a.nodeSelect, a.paramSelect) != (gold.moduleSelect, gold.nodeSelect, gold.paramSelect):
            continue
        if a.configAction == gold.configAction:
            return True
        p = catalog.get(a.paramSelect)
        if p.kind == "float" and a.configMode == "set":
            return (a.configAction - p.default) * (gold.configAction - p.default) > 0  # type: ignore[operator]
    return False


def run_sentence(e: Experiment, sentence: str, speech: Speech) -> Row:
    sc = scenario.get(e.scenario)
    case = sc.case(e.case)
    r = run(sc, case, submissions=[said(e.at_s, sentence, "paper")], duration_s=e.duration_s,
            params=dict(e.params), speech=speech)
    tr = next(ev for ev in r.events if ev.kind == "translated")
    program = autoir.from_data(tr.data["program"]) if tr.data["program"] else ()
    applied = [ev for ev in r.events if ev.kind == "applied"]
    goals = [metrics.check(r, g) for g in e.goal]
    handled = bool(program) and all(g.passed for g in goals) and r.error is None
    return Row(e, sentence, program, bool(tr.data["relevant"]), applied[0].data.get("rule") if applied else None,
               handled, goals, tr.data.get("latency_ms"),
               round(applied[0].time_s - e.at_s, 2) if applied else None,
               _matches_paper(program, e.paper["autoir"]), r)


def run_native(e: Experiment) -> tuple[bool, RunResult]:
    sc = scenario.get(e.scenario)
    r = run(sc, sc.case(e.case), duration_s=e.duration_s, params=dict(e.params))
    return all(metrics.check(r, g).passed for g in e.goal), r


def _yes(b: bool | None) -> str:
    return "-" if b is None else ("yes" if b else "no")


def _program_text(program: autoir.Program) -> str:
    return "\n".join(f"{a.paramSelect} = {a.param.format(a.configAction)}" for a in program) or "(none)"


def reproduce(speech: Speech, experiments: list[Experiment]) -> dict[str, Any]:
    rows: list[Row] = []
    natives: dict[str, tuple[bool, RunResult]] = {}
    for e in experiments:
        if e.table == "simulation":
            natives[e.name] = run_native(e)
        for s in e.sentences:
            rows.append(run_sentence(e, s, speech))
    return {"rows": rows, "natives": natives}


WIDE = 120  # below this (a CI log is 80 columns) each row is a block of lines, not a table row


def report(out: dict[str, Any], console: Console) -> tuple[bool, dict[str, Any]]:
    rows, natives = out["rows"], out["natives"]
    ok = True
    wide = console.width >= WIDE
    sim = Table(title="Simulation results (paper Table 2), on SUMO", show_lines=True)
    for col in ("experiment", "#", "user instruction", "translated AutoIR", "as paper", "matched rule",
                "flexsim handles (paper)", "native ADS handles (paper)"):
        sim.add_column(col, overflow="fold")  # a rule id is folded, never cut
    real = Table(title="Real-vehicle experiments (paper Table 3), in simulation", show_lines=True)
    for col in ("case", "user instruction", "translated AutoIR", "as paper", "matched rule", "measured",
                "executed (paper)"):
        real.add_column(col, overflow="fold")
    blocks: dict[str, list[str]] = {"simulation": [], "real": []}
    js_rows = []
    for i, row in enumerate(rows):
        e = row.experiment
        measured = "; ".join(f"{g.metric.split('(')[0]} {g.actual} {g.unit}" for g in row.goals if g.unit not in ("count",))
        if e.table == "simulation":
            native_ok = natives[e.name][0]
            agree = row.handled == e.paper["flexsim"] and native_ok == e.paper["native"]
            n = 1 + sum(1 for r in rows[:i] if r.experiment is e)
            sim.add_row(e.name, str(n), row.sentence, _program_text(row.program), _yes(row.autoir_as_paper),
                        row.rule or "-", f"{_yes(row.handled)} ({_yes(e.paper['flexsim'])})",
                        f"{_yes(native_ok)} ({_yes(e.paper['native'])})",
                        style=None if agree else "red")
            blocks["simulation"].append(_block(
                f"{e.name} #{n}", agree, row.sentence, row, [
                    (f"flexsim handles it: {_yes(row.handled)} (paper {_yes(e.paper['flexsim'])}); "
                     f"native ADS: {_yes(native_ok)} (paper {_yes(e.paper['native'])})")]))
        else:
            agree = row.handled == e.paper["executed"]
            real.add_row(e.name, row.sentence, _program_text(row.program), _yes(row.autoir_as_paper), row.rule or "-",
                         measured, f"{_yes(row.handled)} ({_yes(e.paper['executed'])})", style=None if agree else "red")
            blocks["real"].append(_block(e.name, agree, row.sentence, row, [
                f"measured: {measured or '-'}",
                f"executed: {_yes(row.handled)} (paper {_yes(e.paper['executed'])})"]))
        ok &= agree
        js_rows.append({"table": e.table, "experiment": e.name, "sentence": row.sentence,
                        "program": autoir.to_jsonable(row.program), "as_paper": row.autoir_as_paper, "rule": row.rule,
                        "handled": row.handled, "paper": e.paper, "agrees": agree,
                        "native_handles": natives[e.name][0] if e.table == "simulation" else None,
                        "goals": [g.to_dict() for g in row.goals], "translation_ms": row.translation_ms,
                        "activation_after_s": row.activation_after_s})
    if wide:
        console.print(sim)
        console.print(real)
    else:
        for title, key in (("Simulation results (paper Table 2), on SUMO", "simulation"),
                           ("Real-vehicle experiments (paper Table 3), in simulation", "real")):
            console.print(f"[bold]{title}[/]")
            for b in blocks[key]:
                console.print(b, highlight=False)
            console.print()

    rounds = [x * 1e3 for row in rows for x in row.result.validator_s]
    rounds.sort()
    p99 = _pct(rounds, 0.99) if rounds else 0.0
    # every number of a row in the unit of its own unit column, the paper's figure included
    lat = Table(title="Latency")
    for col in ("what", "unit", "mean", "p95", "p99", "max", "paper"):
        lat.add_column(col, justify="left" if col in ("what", "unit", "paper") else "right")

    def stats(xs: list[float], fmt: str) -> list[str]:
        return [format(statistics.mean(xs), fmt), format(_pct(xs, 0.95), fmt), format(_pct(xs, 0.99), fmt),
                format(xs[-1], fmt)] if xs else ["-"] * 4

    lat.add_row("rule matching per round", "ms", *stats(rounds, ".4f"), f"<= {PAPER_RULE_MS}")
    tms = sorted(r.translation_ms for r in rows if r.translation_ms is not None)
    if tms:
        lat.add_row("translation per sentence", "ms", *stats(tms, ".1f"),
                    "1500-2500 (relevance check alone, by an LLM)")
    waits = sorted(r.activation_after_s for r in rows if r.activation_after_s is not None)
    if waits:
        lat.add_row("said -> activated, simulated", "s", *stats(waits, ".2f"), "- (waits for its rule)")
    console.print(lat)
    return ok, {"rows": js_rows, "rule_matching_ms": {"rounds": len(rounds), "max": rounds[-1] if rounds else None,
                                                        "p99": p99, "paper_max": PAPER_RULE_MS},
                "matches_paper": ok}


def _pct(xs: list[float], q: float) -> float:
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def _block(name: str, agree: bool, sentence: str, row: Any, lines: list[str]) -> str:
    from rich.markup import escape

    mark = "[green]agrees with the paper[/]" if agree else "[red]DIFFERS FROM THE PAPER[/]"
    out = [f"[bold]{escape(name)}[/]  {mark}",
           f"  said:    {escape(sentence)}",
           f"  AutoIR:  {escape(_program_text(row.program))} ({'as' if row.autoir_as_paper else 'NOT as'} the paper)",
           f"  rule:    {escape(row.rule or '-')}"]
    return "\n".join(out + [f"  {escape(x)}" for x in lines])


def main(args: argparse.Namespace) -> int:
    from flexsim.cli.run import speech_from
    experiments = load(Path(args.experiments) if args.experiments else EXPERIMENTS)
    console = Console()  # narrow terminals get one block per row (see WIDE)
    speech = speech_from(args)
    ok, data = report(reproduce(speech, experiments), console)
    if args.json:
        p = Path(args.json)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(json.dumps(data, indent=2) + "\n")
    n = len(data["rows"])
    agree = sum(r["agrees"] for r in data["rows"])
    console.print(f"[bold {'green' if ok else 'red'}]{'MATCHES' if ok else 'DIFFERS FROM'} THE PAPER[/]: "
                  f"{agree}/{n} rows agree with the paper's yes/no columns")
    return 0 if ok else 1
