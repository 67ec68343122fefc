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
    return "\n".join(f"{a.paramSelect} = {a.param.format(a.configAction)}" for a in program) or "(none)"


def report(out: dict[str, Any], console: Console) -> tuple[bool, dict[str, Any]]:
    rows, natives = out["rows"], out["natives"]
    ok = True
    sim = Table(title="Simulation results (paper Table 2), on SUMO", show_lines=True)
    for col in ("experiment", "#", "user instruction", "translated AutoIR", "as paper", "matched rule",
                "flexsim handles (paper)", "native ADS handles (paper)"):
        sim.add_column(col)
    real = Table(title="Real-vehicle experiments (paper Table 3), in simulation", show_lines=True)
    for col in ("case", "user instruction", "translated AutoIR", "as paper", "matched rule", "measured",
                "executed (paper)"):
        real.add_column(col)
    js_rows = []
    for i, row in enumerate(rows):
        e = row.experiment
        measured = "; ".join(f"{g.metric.split('(')[0]} {g.actual} {g.unit}" for g in row.goals if g.unit not in ("count",))
        if e.table == "simulation":
            native_ok = natives[e.name][0]
            agree = row.handled == e.paper["flexsim"] and native_ok == e.paper["native"]
            n = 1 + sum(1 for r in rows[:i] if r.experiment is e)
            sim.add_row(plain(e.name), str(n), plain(row.sentence), plain(_program_text(row.program)), _yes(row.autoir_as_paper),
                        row.rule or "-", f"{_yes(row.handled)} ({_yes(e.paper['flexsim'])})",
                        f"{_yes(native_ok)} ({_yes(e.paper['native'])})",
                        style=None if agree else "red")
        else:
            agree = row.handled == e.paper["executed"]
            real.add_row(plain(e.name), plain(row.sentence), plain(_program_text(row.program)), _yes(row.autoir_as_paper), row.rule or "-",
                         measured, f"{_yes(row.handled)} ({_yes(e.paper['executed'])})", style=None if agree else "red")
        ok &= agree
        js_rows.append({"table": e.table, "experiment": e.name, "sentence": row.sentence,
                        "program": autoir.to_jsonable(row.program), "as_paper": row.autoir_as_paper, "rule": row.rule,
                        "handled": row.handled, "paper": e.paper, "agrees": agree,
                        "native_handles": natives[e.name][0] if e.table == "simulation" else None,
                        "goals": [g.to_dict() for g in row.goals], "translation_ms": row.translation_ms,
                        "activation_after_s": row.activation_after_s})
    console.print(sim)
    console.print(real)

    rounds = [x * 1e3 for row in rows for x in row.result.validator_s]
    rounds.sort()
    lat = Table(title="Latency")
    for col in ("what", "mean", "p99 / p95", "max", "paper"):
        lat.add_column(col)
    p99 = rounds[min(len(rounds) - 1, int(0.99 * len(rounds)))] if rounds else 0.0
    lat.add_row("rule matching per round [ms]", f"{statistics.mean(rounds):.4f}" if rounds else "-",
                f"{p99:.4f}", f"{rounds[-1]:.4f}" if rounds else "-", f"<= {PAPER_RULE_MS} ms")
    tms = sorted(r.translation_ms for r in rows if r.translation_ms is not None)
    if tms:
        lat.add_row("translation per sentence [ms]", f"{statistics.mean(tms):.1f}",
                    f"{tms[min(len(tms) - 1, int(0.95 * len(tms)))]:.1f}", f"{tms[-1]:.1f}", "1.5-2.5 s (relevance) + translation")
    waits = sorted(r.activation_after_s for r in rows if r.activation_after_s is not None)
    if waits:
        lat.add_row("sentence -> activation, simulated [s]", f"{statistics.mean(waits):.2f}",
                    f"{waits[min(len(waits) - 1, int(0.95 * len(waits)))]:.2f}", f"{waits[-1]:.2f}",
                    "waits until its rule holds")
    console.print(lat)
    return ok, {"rows": js_rows, "rule_matching_ms": {"rounds": len(rounds), "max": rounds[-1] if rounds else None,
                                                        "p99": p99, "paper_max": PAPER_RULE_MS},
                "matches_paper": ok}


def main(args: argparse.Namespace) -> int:
    experiments = load(Path(args.experiments) if args.experiments else EXPERIMENTS)
    console = Console(width=max(Console().width, 150))  # the tables are wide; wrap less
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
