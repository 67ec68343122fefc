"""The ``flexsim`` command line: a thin layer that parses arguments and calls the library.

Exit codes, for CI: 0 ok, 1 a check failed (an expectation, a rule check, a target), 2 bad usage
or bad input (a clear one-line message, never a traceback for a user's mistake).

Each command is a row of ``COMMANDS``: its help line, the function adding its arguments and the
function running it (``args -> int``), named as ``module:function`` and imported only when used,
so that ``flexsim --help`` stays instant.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import math
import sys
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import NamedTuple

from flexsim.core import limits
from flexsim.core.errors import UserError

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse exits 2 too; one line, and where to look
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


# --- commands --------------------------------------------------------------------------------


def _scenarios_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print the list as JSON")


def _seconds(text: str) -> float:
    """A finite number of seconds (``nan`` compares false with everything: a run that never ends)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number of seconds")
    return value


def _time(text: str) -> float:
    """A simulation time: 0 to a day of seconds."""
    value = _seconds(text)
    if limits.time_problem(value):
        raise argparse.ArgumentTypeError(limits.time_problem(value, "time"))
    return value


def _seed(text: str) -> int:
    try:
        value = int(text, 10) if len(text) <= 20 else None
    except ValueError:
        value = None
    if value is None:
        raise argparse.ArgumentTypeError(
            f"{text[:40]!r} is not a whole number from 0 to {limits.MAX_SEED}"
        )
    if limits.seed_problem(value):
        raise argparse.ArgumentTypeError(limits.seed_problem(value, "seed"))
    return value


class _Instruction(argparse.Action):
    """--say / --autoir append an instruction; --at sets the time of the one before it."""

    def __call__(self, parser, namespace, value, option_string=None):
        items = getattr(namespace, "instructions", None) or []
        if self.dest == "at":
            if not items or items[-1]["at"] is not None:
                parser.error(f"--at {value:g} must follow the --say or --autoir it times")
            items[-1]["at"] = value
        else:
            items.append({"kind": self.dest, "value": value, "at": None})
        namespace.instructions = items


def _scenario_args(p: argparse.ArgumentParser, own: bool = False) -> None:
    """What every command that runs one scenario shares (run, drive); ``own``: or a .sumocfg."""
    if own:
        p.add_argument(
            "scenario", nargs="?", help="scenario name (see `flexsim scenarios`); or give --sumocfg"
        )
    else:
        p.add_argument("scenario", help="scenario name (see `flexsim scenarios`)")
    p.add_argument("--case", help="case of the scenario (default: its first case)")
    p.add_argument("--duration", metavar="SECONDS", type=_seconds, help="simulated time to run")
    p.add_argument(
        "--rules", metavar="DIR", help="rule base directory (default: the shipped rules/)"
    )
    p.add_argument(
        "--window",
        metavar="SECONDS",
        type=_seconds,
        help="validation window: how long a program may wait for its rule to hold (default 10)",
    )
    p.add_argument("--summary", metavar="FILE.json", help="write the run summary as JSON")
    p.add_argument("--rrd", metavar="FILE.rrd", help="record the run for the Rerun viewer")
    from flexsim.cli.translate import add_backend_args

    add_backend_args(p)  # how spoken sentences are translated


def _own_scenario_args(p: argparse.ArgumentParser) -> None:
    """A SUMO scenario built by others, and its ego."""
    g = p.add_argument_group("your own SUMO scenario")
    g.add_argument(
        "--sumocfg",
        metavar="FILE.sumocfg",
        help="run this SUMO configuration (network, routes, additional files) instead of a named scenario",
    )
    g.add_argument(
        "--ego", metavar="VEHICLE_ID", help="the ego: a vehicle of the scenario's own demand"
    )
    g.add_argument(
        "--ego-from", metavar="EDGE", help="the ego: a car flexsim adds on this edge ..."
    )
    g.add_argument("--ego-to", metavar="EDGE", help="... routed by SUMO to this edge")
    g.add_argument(
        "--ego-depart", metavar="SECONDS", type=float, help="when the added ego departs (default 0)"
    )
    g.add_argument(
        "--ssm",
        metavar="FILE.xml",
        help="SUMO's SSM device for the ego: TTC, DRAC, PET per conflict",
    )
    g.add_argument("--tripinfo", metavar="FILE.xml", help="SUMO's trip info for the ego")
    g.add_argument(
        "--gui",
        action="store_true",
        help="watch the run in sumo-gui: the ego tracked and highlighted, each event shown (needs a display)",
    )
    g.add_argument(
        "--screenshot",
        metavar="FILE.png",
        help="with --gui: save the GUI's view at the end of the run",
    )


def _run_args(p: argparse.ArgumentParser) -> None:
    _scenario_args(p, own=True)
    _own_scenario_args(p)
    p.set_defaults(instructions=[])
    p.add_argument(
        "--say",
        metavar="TEXT",
        dest="say",
        action=_Instruction,
        help='a sentence the passenger says, e.g. "Keep a larger distance from him"; '
        "translated, validated and executed like any program; repeatable, each with its own --at",
    )
    p.add_argument(
        "--autoir",
        metavar="FILE",
        dest="autoir",
        action=_Instruction,
        help="AutoIR program (YAML/JSON) to submit; repeatable, each with its own --at",
    )
    p.add_argument(
        "--at",
        metavar="SECONDS",
        dest="at",
        type=_time,
        action=_Instruction,
        help="simulation time of the --say or --autoir just before it (default 0)",
    )
    p.add_argument(
        "--seed", type=_seed, help="SUMO random seed, 0 to 2147483647 (default: the scenario's)"
    )
    p.add_argument(
        "--param",
        metavar="NAME=VALUE",
        action="append",
        default=[],
        help="start the ADS with this parameter value (repeatable), e.g. stop_margin=2.5",
    )
    p.add_argument(
        "--no-validate",
        action="store_true",
        help="apply programs at their time without the rule base (for exploring the planner)",
    )
    p.add_argument(
        "--fcd", metavar="FILE.xml", help="SUMO floating car data (vehicles and persons)"
    )
    p.add_argument("--collisions", metavar="FILE.xml", help="SUMO collision output")
    p.add_argument("--quiet", action="store_true", help="print only the verdict line")


def _drive_args(p: argparse.ArgumentParser) -> None:
    _scenario_args(p)
    p.add_argument(
        "--speed",
        type=_seconds,
        default=1.0,
        help="simulated seconds per wall-clock second: 1 real time (default), 10 faster, 0 as fast as possible",
    )


def _paper_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", metavar="FILE.json", help="write the tables as JSON")
    p.add_argument(
        "--experiments",
        metavar="FILE.yaml",
        help="experiment file (default: experiments/paper.yaml)",
    )
    from flexsim.cli.translate import add_backend_args

    add_backend_args(p)


def _regress_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--junit", metavar="FILE.xml", help="write a JUnit XML report")
    p.add_argument("--json", metavar="FILE.json", help="write every run summary as one JSON file")
    p.add_argument(
        "--scenario", action="append", default=[], help="only these scenarios (repeatable)"
    )


def _catalog_args(p: argparse.ArgumentParser) -> None:
    out = p.add_mutually_exclusive_group()
    out.add_argument("--markdown", action="store_true", help="print as a Markdown table")
    out.add_argument("--json", action="store_true", help="print the catalog as JSON")


def _catalog(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from flexsim.core import catalog

    if args.markdown:
        print(catalog.markdown_table())
        return EXIT_OK
    if args.json:
        import json

        print(
            json.dumps(
                [
                    {
                        "module": p.module,
                        "node": p.node,
                        "param": p.name,
                        "type": p.kind,
                        "default": p.default,
                        "unit": p.unit,
                        "low": p.low,
                        "high": p.high,
                        "choices": list(p.choices),
                        "effect": p.effect,
                    }
                    for p in catalog.PARAMS
                ],
                indent=2,
            )
        )
        return EXIT_OK
    # Narrow by design (a CI log is 80 columns): the module/node path heads its group, so the
    # parameter names, which a user types, are never cut.
    t = Table(title="flexsim parameter catalog")
    width = max(len(p.name) for p in catalog.PARAMS) + 2
    t.add_column("parameter", min_width=width)  # wide enough for every name; a node path wraps
    t.add_column("type", no_wrap=True)
    t.add_column("default", no_wrap=True, justify="right")
    t.add_column("range or choices", min_width=14)
    node = None
    for p in catalog.PARAMS:
        if (p.module, p.node) != node:
            node = (p.module, p.node)
            t.add_row(f"[bold]{p.module} / {p.node}[/]", "", "", "")
        rng = (
            f"{p.low:g} .. {p.high:g} {'' if p.unit == '-' else p.unit}"
            if p.kind == "float"
            else " ".join(p.choices)
            if p.kind == "enum"
            else "TRUE FALSE"
        )
        t.add_row(f"  {p.name}", p.kind, p.format(p.default), rng)
    Console().print(t)
    return EXIT_OK


def _check_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="+", metavar="FILE", help="AutoIR program files to validate")


def _check(args: argparse.Namespace) -> int:
    from flexsim.core import autoir

    problems: list[str] = []
    for f in args.files:  # every problem of every file, then exit 2 if there was any
        try:
            program = autoir.load(f)
        except autoir.AutoIRError as exc:
            problems += exc.problems
            continue
        for a in program:
            print(f"{f}: ok: {a.describe()}")
    if problems:
        raise autoir.AutoIRError(problems)
    return EXIT_OK


def _init_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "dir",
        metavar="DIR",
        help="folder to copy the shipped scenarios, rules, kb, "
        "experiments and sweeps into (created if needed)",
    )


def _init(args: argparse.Namespace) -> int:
    from flexsim.core import resources

    for target in resources.copy_out(args.dir):
        n = sum(1 for f in target.rglob("*") if f.is_file())
        print(f"{target}: {n} file{'' if n == 1 else 's'}")
    print(f"use them with: export FLEXSIM_DATA={Path(args.dir).resolve()}")
    return EXIT_OK


# outputs, written by hand; the inputs' schemas are generated from their models (cli/schemas.py)
OUTPUT_SCHEMAS = {"summary": "run-summary", "regress": "regress"}


def _schema_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "which",
        nargs="?",
        metavar="NAME",
        help="summary (run/drive --summary), regress (regress --json), or an input format: "
        "autoir, scenario, rules, sweep, experiments, kb-entries, kb-chatter, vocabulary; "
        "none: list them",
    )
    g = p.add_mutually_exclusive_group()
    g.add_argument(
        "--write",
        action="store_true",
        help="regenerate the input formats' schema files from their models",
    )
    g.add_argument(
        "--check",
        action="store_true",
        help="exit 1 when an input format's schema file is missing or stale",
    )


def _schema(args: argparse.Namespace) -> int:
    from flexsim.cli import schemas

    if args.check:
        old = schemas.stale()
        for name in old:
            print(
                f"{schemas.SCHEMA_DIR / name}: stale; run `flexsim schema --write` to regenerate",
                file=sys.stderr,
            )
        if not old:
            print(f"{len(schemas.models())} input schemas in {schemas.SCHEMA_DIR} are current")
        return EXIT_FAILED if old else EXIT_OK
    if args.write:
        for path in schemas.write():
            print(f"wrote {path}")
        return EXIT_OK
    names = {**OUTPUT_SCHEMAS, **{n: n for n in schemas.models()}}
    if args.which is None:
        for n, f in names.items():
            print(f"{n:<12} {schemas.SCHEMA_DIR / (f + '.schema.json')}")
        return EXIT_OK
    if args.which not in names:
        raise UserError(f"no schema {args.which!r}; schemas: {', '.join(names)}")
    print((schemas.SCHEMA_DIR / f"{names[args.which]}.schema.json").read_text(), end="")
    return EXIT_OK


def _replay_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE.rrd", help="a recording made with `flexsim run --rrd`")
    p.add_argument(
        "--check",
        action="store_true",
        help="no viewer: verify the file (rerun rrd verify) and print a short summary",
    )


def _replay(args: argparse.Namespace) -> int:
    from flexsim.record import recording as record

    if not args.check:
        return record.open_viewer(args.file)
    ok, message = record.verify(args.file)
    print(f"verify: {'ok' if ok else 'FAILED'}: {message}")
    if not ok:
        return EXIT_FAILED
    try:
        lines = record.summarize(args.file).lines()
    except Exception as exc:  # noqa: BLE001 - a file rerun accepts but we cannot read: say so
        print(
            f"flexsim replay: error: {args.file}: not a flexsim recording: {exc}", file=sys.stderr
        )
        return EXIT_FAILED
    for line in lines:
        print(line)
    return EXIT_OK


def _wrapped(text: str) -> str:
    """Long tree lines wrapped to the terminal, continuing under their own indentation."""
    import shutil
    import textwrap

    width = shutil.get_terminal_size((100, 24)).columns
    out = []
    for line in text.splitlines():
        lead = len(line) - len(line.lstrip())
        out += textwrap.wrap(
            line.strip(),
            width=width,
            initial_indent=" " * lead,
            subsequent_indent=" " * (lead + 4),
            break_on_hyphens=False,
        ) or [""]
    return "\n".join(out)


def _rules_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--check",
        action="store_true",
        help="validate every rule file against the catalog and report coverage "
        "(exit 2 naming the file and rule at fault, 1 when a parameter has no rule)",
    )
    p.add_argument("--dir", metavar="DIR", help="rule directory (default: the repository's rules/)")
    p.add_argument("--markdown", action="store_true", help="print the rules as a Markdown table")
    p.add_argument("--json", action="store_true", help="print the rules as JSON")


def _rules(args: argparse.Namespace) -> int:
    from flexsim.rules import base as rules

    rb = rules.load(args.dir)  # RuleError is a UserError: exit 2 with every problem
    if args.json and not args.check:
        import json

        print(
            json.dumps(
                [
                    {
                        "id": r.id,
                        "module": r.module,
                        "node": r.node,
                        "param": r.param,
                        "action": r.index_text,
                        "loosens": r.loosens,
                        "max_timer_s": r.max_timer_s,
                        "why": " ".join(r.why.split()),
                        "conditions": [
                            {"probe": pr.name, "expected": pr.expected} for pr in r.probes
                        ],
                        "file": r.file,
                    }
                    for r in rb.rules
                ],
                indent=2,
                default=str,
            )
        )
        return EXIT_OK
    if not args.check:
        print(rb.markdown_table() if args.markdown else _wrapped(rb.tree_text()))
        return EXIT_OK
    missing = rb.uncovered()
    from flexsim.core import resources

    print(
        f"{resources.display(rb.directory)}: {len(rb.rules)} rules in {len(rb.files)} files, all valid"
    )
    for m in missing:
        print(f"not covered (actions on it are refused): {m}", file=sys.stderr)
    return EXIT_FAILED if missing else EXIT_OK


# --- the table ---------------------------------------------------------------------------------


class Command(NamedTuple):
    """One command: its help line and where its two functions live, as ``module:function``.

    Resolved with importlib only when used, so that the modules of a command not run (the
    simulator behind ``run``, FAISS behind ``translate``, Rerun behind ``replay``) are never
    imported: ``flexsim --help`` loads only what the argument functions need. The argument
    functions of the simulation commands stay in this module for that reason.
    """

    help: str
    args: str  # adds the command's arguments to its parser
    run: str  # runs it: parsed arguments -> exit code


_HERE = __name__  # this module's own functions (``__main__`` under ``python -m``)

COMMANDS: dict[str, Command] = {
    "scenarios": Command(
        "list the scenarios and their cases",
        f"{_HERE}:_scenarios_args",
        "flexsim.cli.run:scenarios",
    ),
    "run": Command(
        "run one scenario case headless in SUMO", f"{_HERE}:_run_args", "flexsim.cli.run:run"
    ),
    "regress": Command(
        "run every scenario case and check its expectations",
        f"{_HERE}:_regress_args",
        "flexsim.cli.run:regress",
    ),
    "paper": Command(
        "reproduce the paper's experiment tables on SUMO, beside the paper's claims",
        f"{_HERE}:_paper_args",
        "flexsim.cli.paper:main",
    ),
    "drive": Command(
        "talk to the car: type instructions while a scenario runs",
        f"{_HERE}:_drive_args",
        "flexsim.cli.drive:drive",
    ),
    "catalog": Command(
        "print the Autoware-named parameter catalog", f"{_HERE}:_catalog_args", f"{_HERE}:_catalog"
    ),
    "check": Command(
        "validate AutoIR program files against the catalog",
        f"{_HERE}:_check_args",
        f"{_HERE}:_check",
    ),
    "translate": Command(
        "translate a sentence (or --jsonl lines) into AutoIR",
        "flexsim.cli.translate:translate_args",
        "flexsim.cli.translate:translate",
    ),
    "eval": Command(
        "measure instruction translation on the AutoIR dataset (the paper's table)",
        "flexsim.cli.translate:eval_args",
        "flexsim.cli.translate:evaluate",
    ),
    "autoware": Command(
        "print what applying a program to a real Autoware takes, and how to restore it",
        "flexsim.cli.autoware:add_args",
        "flexsim.cli.autoware:run",
    ),
    "rules": Command(
        "print the rule base as a tree, or --check it", f"{_HERE}:_rules_args", f"{_HERE}:_rules"
    ),
    "init": Command(
        "copy the shipped scenarios, rules, knowledge base and sweeps into DIR for editing",
        f"{_HERE}:_init_args",
        f"{_HERE}:_init",
    ),
    "schema": Command(
        "print a JSON Schema (the run summary, regress, every input format), or --write/--check them",
        f"{_HERE}:_schema_args",
        f"{_HERE}:_schema",
    ),
    "replay": Command(
        "open a recording in the Rerun viewer, or --check it headless",
        f"{_HERE}:_replay_args",
        f"{_HERE}:_replay",
    ),
    "sweep": Command(
        "run a rule-base generation sweep: grid -> runs -> outcomes -> derived rule and plot",
        "flexsim.cli.sweep:add_args",
        "flexsim.cli.sweep:run",
    ),
}


def _resolve(ref: str) -> Callable:
    """``module:function`` -> the function, importing its module now (and only now)."""
    module, _, name = ref.partition(":")
    return getattr(importlib.import_module(module), name)


def build_parser(only: str | None = "") -> argparse.ArgumentParser:
    """The parser of every command; with ``only``, the arguments of that command alone (the
    others are listed, with their help line, but their argument functions are not imported):
    building them all imported ``flexsim.cli.translate`` and what it needs, 0.2-0.3 s of every
    command's start."""
    parser = _Parser(
        prog="flexsim",
        description="Human-instructed, dynamically reconfigurable autonomous driving on SUMO: "
        "translate what a passenger says into AutoIR, validate it against a rule base, apply it "
        "to a running ego planner and roll it back when its timer ends.",
        epilog="Exit codes: 0 ok, 1 a check failed, 2 bad usage or input.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, command in COMMANDS.items():
        p = sub.add_parser(
            name, help=command.help, description=command.help[0].upper() + command.help[1:] + "."
        )
        if only == "" or name == only:
            _resolve(command.args)(p)
    return parser


@contextlib.contextmanager
def _announce(what: str) -> Iterator[None]:
    """First-run builds on stderr: a spinner on a terminal, a start and an end line in a log."""
    import time

    t0 = time.perf_counter()
    if sys.stderr.isatty():
        from rich.console import Console

        with Console(stderr=True).status(what + " ..."):
            yield
    else:
        print(f"flexsim: {what} ...", file=sys.stderr, flush=True)
        yield
    print(
        f"flexsim: {what.split(' (')[0]}: done in {time.perf_counter() - t0:.1f} s",
        file=sys.stderr,
        flush=True,
    )


def main(argv: Sequence[str] | None = None) -> int:
    """The command; ``argv`` None: this process is the ``flexsim`` program, ending after it."""
    try:
        return _main(argv)
    finally:
        if argv is None:
            # the interpreter's last collections walk every object left (matplotlib, pyarrow,
            # numpy, rich: 0.15-0.45 s of a sweep command's exit, measured); frozen, they are
            # skipped, and the objects are still released (files were closed by then)
            import gc

            gc.freeze()


def _main(argv: Sequence[str] | None) -> int:
    from flexsim.core import progress, provenance

    progress.set_reporter(_announce)
    argv = sys.argv[1:] if argv is None else list(argv)
    provenance.set_command(["flexsim", *argv])
    # the command is the first word that is not an option (there are no options before it)
    parser = build_parser(next((a for a in argv if not a.startswith("-")), None))
    args = parser.parse_args(argv)
    if not args.command:
        parser.print_help()
        return EXIT_USAGE
    try:
        return _resolve(COMMANDS[args.command].run)(args)
    except UserError as exc:
        print(f"flexsim {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("flexsim: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `flexsim rules | head`: the reader left; not an error of ours
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
