"""The simulation commands of the CLI: ``scenarios``, ``run`` and ``regress``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from rich.console import Console
from rich.live import Live
from rich.markup import escape
from rich.table import Table

from flexsim.cli.outputs import writable
from flexsim.cli.text import plain
from flexsim.core import autoir, catalog, limits
from flexsim.core.errors import UserError
from flexsim.core.submission import Submission
from flexsim.harness import metrics, scenario, summary
from flexsim.harness.loop import RunResult
from flexsim.harness.loop import run as run_case
from flexsim.harness.scenario import Case, Scenario
from flexsim.translate.speech import Speech, default_speech, said, said_all


def console() -> Console:
    """A console made at each use: its width follows $COLUMNS and the terminal as they are now
    (one made at import kept the width of whoever imported this module first)."""
    return Console()


def scenarios(args: argparse.Namespace) -> int:
    found = scenario.discover()
    if not found:  # an empty listing with exit 0 would hide a wrong folder
        raise UserError(
            f"{scenario.scenarios_dir()}: no scenarios found (a scenario is a folder "
            "with a scenario.yaml; `flexsim init DIR` copies the shipped ones)"
        )
    if args.json:
        print(
            json.dumps(
                {
                    n: {
                        "description": s.description.strip(),
                        "cases": {c.name: c.description for c in s.cases.values()},
                        "expectations": {c.name: len(c.expect) for c in s.cases.values()},
                    }
                    for n, s in found.items()
                },
                indent=2,
            )
        )
        return 0
    # Narrow by design (80 columns): names never cut, the description takes what is left, the
    # instructions follow it; one grid per scenario under its own description.
    for s in found.values():
        head = Table.grid(padding=(0, 2))
        head.add_column(no_wrap=True)
        head.add_column(ratio=1)
        head.add_row(
            f"[bold]{escape(s.name)}[/]", f"[dim]{escape(' '.join(s.description.split()))}[/]"
        )
        console().print(head)
        t = Table.grid(padding=(0, 2))
        t.add_column(no_wrap=True)
        t.add_column(no_wrap=True, justify="right")
        t.add_column(ratio=1)
        for c in s.cases.values():
            ins = ", ".join(
                [
                    *(
                        f"{sub.source.split(': ', 1)[-1]} at {sub.at_s:g} s"
                        for sub in c.submissions
                    ),
                    *(f'"{sp.text}" at {sp.at_s:g} s' for sp in c.spoken),
                ]
            )
            n = len(c.expect)
            t.add_row(
                f"  {escape(c.name)}",
                f"{n} check{'' if n == 1 else 's'}",
                escape(c.description) + (f" [cyan]({escape(ins)})[/]" if ins else ""),
            )
        console().print(t)
        console().print()
    return 0


def parse_params(items: list[str]) -> dict[str, catalog.Value]:
    """``NAME=VALUE`` pairs, each checked against the catalog like an AutoIR action."""
    out: dict[str, catalog.Value] = {}
    for item in items:
        name, sep, raw = item.partition("=")
        if not sep:
            raise UserError(f"--param {item!r}: write NAME=VALUE, for example stop_margin=2.5")
        out[name] = autoir.parse_start_value(name, raw, f"--param {item}")
    return out


def speech_from(args: argparse.Namespace) -> Speech:
    """Sentences are translated with the backend the user chose (default: offline)."""
    if not hasattr(args, "backend"):
        return default_speech()
    from flexsim.cli.translate import build_translator

    return Speech(lambda: build_translator(args))


def submissions_from(args: argparse.Namespace) -> list[Submission]:
    """The --autoir files and --say sentences of the command line, in their order, with their times."""
    subs = []
    for item in getattr(args, "instructions", []):
        at = 0.0 if item["at"] is None else item["at"]
        if at < 0:
            raise UserError(
                f"--at {at:g}: a submission time is a simulation time, 0 or more seconds"
            )
        if item["kind"] == "autoir":
            subs.append(Submission(at, autoir.load(item["value"]), f"--autoir {item['value']}"))
        else:
            if not item["value"].strip():
                raise UserError(
                    '--say needs a sentence, e.g. --say "keep a larger distance from him"'
                )
            subs.append(said(at, item["value"], "--say"))
    return subs


def execute(
    sc: Scenario,
    case: Case,
    args: argparse.Namespace,
    subs: list[Submission],
    speech: Speech | None = None,
) -> tuple[RunResult, list[metrics.Check]]:
    """Run a case as the CLI does: its spoken lines translated, validation on, expectations checked."""
    speech = speech or default_speech()
    duration = getattr(args, "duration", None)
    spoken = said_all(case.spoken, f"{case.name}: said")
    if duration is not None and limits.duration_problem(duration, "--duration"):
        raise UserError(limits.duration_problem(duration, "--duration"))
    run_s = duration or case.duration_s or sc.duration_s
    late = limits.late_instructions(
        [(s.at_s, s.source) for s in [*case.submissions, *spoken, *subs]], run_s
    )
    if late:  # the loop would never reach them: say so rather than drop them
        raise UserError("; ".join(late))
    result = run_case(
        sc,
        case,
        submissions=[*spoken, *subs],
        duration_s=duration,
        seed=getattr(args, "seed", None),
        params=parse_params(getattr(args, "param", []) or []),
        validator=make_validator(args, case),
        fcd=_out(getattr(args, "fcd", None)),
        collision_file=_out(getattr(args, "collisions", None)),
        ssm_file=_out(getattr(args, "ssm", None)),
        tripinfo_file=_out(getattr(args, "tripinfo", None)),
        record_all=bool(getattr(args, "rrd", None)),
        gui=_gui(args),
        speech=speech,
    )
    # A case's expectations describe the case as written; with extra programs or other parameter
    # values the user is exploring, so the outcomes are shown instead of judged.
    exploring = bool(subs or getattr(args, "param", None))
    checks = [] if exploring else [metrics.check(result, e) for e in case.expect]
    return result, checks


def _gui(args: argparse.Namespace):
    shot = getattr(args, "screenshot", None)
    if not getattr(args, "gui", False):
        if shot:
            raise UserError("--screenshot is the GUI's view: add --gui")
        return None
    from flexsim.sim import gui

    if not gui.available():
        raise UserError(
            "--gui needs a display: set DISPLAY (or run under xvfb-run); without --gui the run is headless"
        )
    return gui.Gui(screenshot=_out(shot))


def make_validator(args: argparse.Namespace, case: Case):
    """The rule-base validator for this run, or None when programs go straight to the planner.

    Every program is validated unless the case says ``validate: false`` or the user asks for
    ``--no-validate`` (the rule-generation sweeps inject programs unvalidated on purpose).
    """
    window, rules_dir = getattr(args, "window", None), getattr(args, "rules", None)
    if getattr(args, "no_validate", False):
        if window is not None or rules_dir is not None:
            raise UserError(
                "--no-validate applies programs without the rule base: drop --rules/--window, or --no-validate"
            )
        return None
    if not case.validate:
        return None
    if window is None and rules_dir is None:
        return "auto"
    from flexsim.rules import base as rules
    from flexsim.rules.validator import DEFAULT_WINDOW_S, Validator

    if window is not None and window <= 0:
        raise UserError(f"--window {window:g}: the validation window must be more than 0 seconds")
    return Validator(
        rules.load(Path(rules_dir) if rules_dir else None), window_s=window or DEFAULT_WINDOW_S
    )


def _out(path: str | None, flag: str = "") -> Path | None:
    """An output file's path, its folder created and proved writable (cli/outputs.py)."""
    return writable(path, flag)


def check_outputs(args: argparse.Namespace) -> None:
    """Refuse bad output paths before a run starts, not after it has run."""
    for flag in (
        "summary",
        "rrd",
        "fcd",
        "collisions",
        "ssm",
        "tripinfo",
        "screenshot",
        "json",
        "junit",
    ):
        _out(getattr(args, flag, None), "--" + flag)


def resolve(args: argparse.Namespace) -> Scenario:
    """The scenario a run names: a shipped one by name, or the user's own .sumocfg; with --ego or
    --ego-from/--ego-to choosing its ego."""
    cfg = getattr(args, "sumocfg", None)
    if cfg and args.scenario:
        raise UserError(
            f"give a scenario name or --sumocfg, not both ({args.scenario!r} and --sumocfg {cfg})"
        )
    if not cfg and not args.scenario:
        raise UserError("name a scenario (see `flexsim scenarios`) or give --sumocfg FILE.sumocfg")
    ego = {
        "ego": getattr(args, "ego", None),
        "ego_from": getattr(args, "ego_from", None),
        "ego_to": getattr(args, "ego_to", None),
        "ego_depart": getattr(args, "ego_depart", None),
    }
    if ego["ego_depart"] is not None and ego["ego_depart"] < 0:
        raise UserError(
            f"--ego-depart {ego['ego_depart']:g}: a departure time is 0 or more seconds"
        )
    if cfg:
        return scenario.from_sumocfg(Path(cfg), **ego)
    return scenario.with_ego(scenario.get(args.scenario), **ego)


def run(args: argparse.Namespace) -> int:
    sc = resolve(args)
    case = sc.case(args.case)
    check_outputs(args)
    speech = speech_from(args)
    subs = submissions_from(args)
    result, checks = execute(sc, case, args, subs, speech)
    data = summary.summarize(
        result, checks, scenario=sc, instructions=len(subs), params=len(args.param or [])
    )
    if args.summary:
        _out(args.summary).write_text(json.dumps(data, indent=2) + "\n")
    if args.rrd:
        from flexsim.record import write as record

        record.save_rrd(result.trace, _out(args.rrd), net_file=result.net_file)
    if not args.quiet:
        _print_run(result, checks, data)
    ok = data["passed"]
    what = (
        f"{len(checks) - sum(not c.passed for c in checks)}/{len(checks)} expectations, "
        if checks
        else ""
    )
    console().print(
        f"[bold {'green' if ok else 'red'}]{data['verdict']}[/] {escape(data['label'])}: {what}"
        f"{result.termination.value}, {result.steps} steps in {result.wall_s:.2f} s"
        + (f"; error: {escape(result.error)}" if result.error else "")
    )
    if result.termination.value == "INTERRUPTED":
        return (
            130  # the shell's code for Ctrl-C; the summary and recording are written all the same
        )
    if not checks and (subs or args.param) and case.expect and not args.quiet:
        console().print(
            "[dim]the case's expectations describe it as written; with added instructions "
            "or parameters they are not judged (see the outcomes)[/]"
        )
    return 0 if ok else 1


def _print_run(result: RunResult, checks: list[metrics.Check], data: dict) -> None:
    ev = Table(title=f"events: {result.scenario}/{result.case}", show_lines=False)
    ev.add_column("t \\[s]", justify="right")
    ev.add_column("event")
    ev.add_column("what")
    for e in result.events:
        ev.add_row(f"{e.time_s:.1f}", e.kind, escape(e.text))
    console().print(ev)
    if checks:
        t = Table(title="expectations")
        for col in ("", "metric", "expected", "actual", "unit", "t \\[s]", "why"):
            t.add_column(col)
        for c in checks:
            t.add_row(
                "[green]ok[/]" if c.passed else "[red]FAIL[/]",
                plain(c.metric),
                plain(c.expected),
                plain(c.actual),
                plain(c.unit),
                "" if c.time_s is None else f"{c.time_s:.1f}",
                plain(c.why),
            )
        console().print(t)
    else:
        console().print(outcomes_table(data))
    for note in data["no_effect"]:
        console().print(f"[yellow]note[/] t={note['time_s']:.1f} s: {escape(note['text'])}")


def outcomes_table(data: dict) -> Table:
    t = Table(title="outcomes")
    t.add_column("metric")
    t.add_column("value", justify="right")
    t.add_column("unit")
    for k, v in data["outcomes"].items():
        shown = "-" if v is None else f"{v:.2f}" if isinstance(v, float) else str(v)
        t.add_row(escape(k), shown, data["outcome_units"].get(k, ""))
    return t


def regress(args: argparse.Namespace) -> int:
    found = scenario.discover()
    if args.scenario:
        missing = [n for n in args.scenario if n not in found]
        if missing:
            raise UserError(
                f"no scenario {missing[0]!r}{catalog.suggest(missing[0], found)}; scenarios: {', '.join(found)}"
            )
        found = {n: s for n, s in found.items() if n in args.scenario}
    check_outputs(args)
    # 80 columns: names are never cut (no_wrap), failures are listed whole under the table
    from rich import box

    table = Table(title="flexsim regress", box=box.SIMPLE_HEAD, padding=(0, 1), pad_edge=False)
    table.add_column("scenario/case", no_wrap=True)
    for col in ("result", "checks", "end", "steps", "wall \\[s]"):
        table.add_column(col, no_wrap=True, justify="left" if col in ("result", "end") else "right")
    failures: list[str] = []
    summaries = []
    speech = default_speech()  # one translator for every spoken case, built on first use
    with Live(table, console=console(), refresh_per_second=4, transient=False):
        for sc in found.values():
            for case in sc.cases.values():
                result, checks = execute(sc, case, argparse.Namespace(), [], speech)
                if result.termination.value == "INTERRUPTED":
                    raise KeyboardInterrupt  # Ctrl-C stops the whole regression, not one case
                data = summary.summarize(result, checks, scenario=sc)
                summaries.append(data)
                bad = [
                    f"{c.metric}: {c.expected} {c.unit}, got {c.actual}"
                    for c in checks
                    if not c.passed
                ]
                if result.error:
                    bad.insert(0, result.error)
                table.add_row(
                    f"{sc.name}/{case.name}",
                    "[green]PASS[/]" if data["passed"] else "[red]FAIL[/]",
                    f"{sum(c.passed for c in checks)}/{len(checks)}",
                    result.termination.value,
                    str(result.steps),
                    f"{result.wall_s:.2f}",
                )
                failures += [f"{sc.name}/{case.name}: {b}" for b in bad]
    n_fail = sum(not s["passed"] for s in summaries)
    if args.junit:
        _out(args.junit).write_text(summary.junit(summaries))
    if args.json:
        _out(args.json).write_text(json.dumps(summaries, indent=2) + "\n")
    wall = sum(s["wall_time_s"] for s in summaries)
    for f in failures:
        console().print(f"[red]FAIL[/] {escape(f)}")
    console().print()
    console().print(
        f"{len(summaries) - n_fail} passed, {n_fail} failed ({len(summaries)} cases, step loops {wall:.1f} s)"
    )
    return 1 if n_fail else 0
