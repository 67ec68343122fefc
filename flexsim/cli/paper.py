"""``flexsim paper``: the paper's two tables reproduced on SUMO, printed beside its claims."""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from flexsim.cli.run import speech_from
from flexsim.cli.text import plain
from flexsim.core import autoir
from flexsim.harness.paper import EXPERIMENTS, PAPER_RULE_MS, load, reproduce


def _yes(b: bool | None) -> str:
    return "-" if b is None else ("yes" if b else "no")


def _program_text(program: autoir.Program) -> str:
    return (
        "\n".join(f"{a.paramSelect} = {a.param.format(a.configAction)}" for a in program)
        or "(none)"
    )


WIDE = 120  # below this (a CI log is 80 columns) each row is a block of lines, not a table row


def report(out: dict[str, Any], console: Console) -> tuple[bool, dict[str, Any]]:
    rows, natives = out["rows"], out["natives"]
    ok = True
    wide = console.width >= WIDE
    sim = Table(title="Simulation results (paper Table 2), on SUMO", show_lines=True)
    for col in (
        "experiment",
        "#",
        "user instruction",
        "translated AutoIR",
        "as paper",
        "matched rule",
        "flexsim handles (paper)",
        "native ADS handles (paper)",
    ):
        sim.add_column(col, overflow="fold")  # a rule id is folded, never cut
    real = Table(title="Real-vehicle experiments (paper Table 3), in simulation", show_lines=True)
    for col in (
        "case",
        "user instruction",
        "translated AutoIR",
        "as paper",
        "matched rule",
        "measured",
        "executed (paper)",
    ):
        real.add_column(col, overflow="fold")
    blocks: dict[str, list[str]] = {"simulation": [], "real": []}
    js_rows = []
    for i, row in enumerate(rows):
        e = row.experiment
        measured = "; ".join(
            f"{g.metric.split('(')[0]} {g.actual} {g.unit}"
            for g in row.goals
            if g.unit not in ("count",)
        )
        if e.table == "simulation":
            native_ok = natives[e.name][0]
            agree = row.handled == e.paper["flexsim"] and native_ok == e.paper["native"]
            n = 1 + sum(1 for r in rows[:i] if r.experiment is e)
            sim.add_row(
                plain(e.name),
                str(n),
                plain(row.sentence),
                plain(_program_text(row.program)),
                _yes(row.autoir_as_paper),
                row.rule or "-",
                f"{_yes(row.handled)} ({_yes(e.paper['flexsim'])})",
                f"{_yes(native_ok)} ({_yes(e.paper['native'])})",
                style=None if agree else "red",
            )
            blocks["simulation"].append(
                _block(
                    f"{e.name} #{n}",
                    agree,
                    row.sentence,
                    row,
                    [
                        (
                            f"flexsim handles it: {_yes(row.handled)} (paper {_yes(e.paper['flexsim'])}); "
                            f"native ADS: {_yes(native_ok)} (paper {_yes(e.paper['native'])})"
                        )
                    ],
                )
            )
        else:
            agree = row.handled == e.paper["executed"]
            real.add_row(
                plain(e.name),
                plain(row.sentence),
                plain(_program_text(row.program)),
                _yes(row.autoir_as_paper),
                row.rule or "-",
                measured,
                f"{_yes(row.handled)} ({_yes(e.paper['executed'])})",
                style=None if agree else "red",
            )
            blocks["real"].append(
                _block(
                    e.name,
                    agree,
                    row.sentence,
                    row,
                    [
                        f"measured: {measured or '-'}",
                        f"executed: {_yes(row.handled)} (paper {_yes(e.paper['executed'])})",
                    ],
                )
            )
        ok &= agree
        js_rows.append(
            {
                "table": e.table,
                "experiment": e.name,
                "sentence": row.sentence,
                "program": autoir.to_jsonable(row.program),
                "as_paper": row.autoir_as_paper,
                "rule": row.rule,
                "handled": row.handled,
                "paper": e.paper,
                "agrees": agree,
                "native_handles": natives[e.name][0] if e.table == "simulation" else None,
                "goals": [g.to_dict() for g in row.goals],
                "translation_ms": row.translation_ms,
                "activation_after_s": row.activation_after_s,
            }
        )
    if wide:
        console.print(sim)
        console.print(real)
    else:
        for title, key in (
            ("Simulation results (paper Table 2), on SUMO", "simulation"),
            ("Real-vehicle experiments (paper Table 3), in simulation", "real"),
        ):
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
        return (
            [
                format(statistics.mean(xs), fmt),
                format(_pct(xs, 0.95), fmt),
                format(_pct(xs, 0.99), fmt),
                format(xs[-1], fmt),
            ]
            if xs
            else ["-"] * 4
        )

    lat.add_row("rule matching per round", "ms", *stats(rounds, ".4f"), f"<= {PAPER_RULE_MS}")
    tms = sorted(r.translation_ms for r in rows if r.translation_ms is not None)
    if tms:
        lat.add_row(
            "translation per sentence",
            "ms",
            *stats(tms, ".1f"),
            "1500-2500 (relevance check alone, by an LLM)",
        )
    waits = sorted(r.activation_after_s for r in rows if r.activation_after_s is not None)
    if waits:
        lat.add_row(
            "said -> activated, simulated", "s", *stats(waits, ".2f"), "- (waits for its rule)"
        )
    console.print(lat)
    return ok, {
        "rows": js_rows,
        "rule_matching_ms": {
            "rounds": len(rounds),
            "max": rounds[-1] if rounds else None,
            "p99": p99,
            "paper_max": PAPER_RULE_MS,
        },
        "matches_paper": ok,
    }


def _pct(xs: list[float], q: float) -> float:
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def _block(name: str, agree: bool, sentence: str, row: Any, lines: list[str]) -> str:
    from rich.markup import escape

    mark = "[green]agrees with the paper[/]" if agree else "[red]DIFFERS FROM THE PAPER[/]"
    out = [
        f"[bold]{escape(name)}[/]  {mark}",
        f"  said:    {escape(sentence)}",
        f"  AutoIR:  {escape(_program_text(row.program))} ({'as' if row.autoir_as_paper else 'NOT as'} the paper)",
        f"  rule:    {escape(row.rule or '-')}",
    ]
    return "\n".join(out + [f"  {escape(x)}" for x in lines])


def main(args: argparse.Namespace) -> int:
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
    console.print(
        f"[bold {'green' if ok else 'red'}]{'MATCHES' if ok else 'DIFFERS FROM'} THE PAPER[/]: "
        f"{agree}/{n} rows agree with the paper's yes/no columns"
    )
    return 0 if ok else 1
