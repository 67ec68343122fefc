"""The ``flexsim`` command line: a thin layer that parses arguments and calls the library.

Exit codes, for CI: 0 ok, 1 a check failed (an expectation, a rule check, a target), 2 bad usage
or bad input (a clear one-line message, never a traceback for a user's mistake).

Each command is a pair ``_<name>_args(parser)`` / ``_<name>(args) -> int``; heavy imports happen
inside the command so that ``flexsim --help`` stays instant.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from flexsim.core.errors import UserError

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse exits 2 too; one line, and where to look
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


# --- commands --------------------------------------------------------------------------------


def _scenarios_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print the list as JSON")


def _scenarios(args: argparse.Namespace) -> int:
    from flexsim.cli import run as commands
    return commands.scenarios(args)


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
        p.add_argument("scenario", nargs="?", help="scenario name (see `flexsim scenarios`); or give --sumocfg")
    else:
        p.add_argument("scenario", help="scenario name (see `flexsim scenarios`)")
    p.add_argument("--case", help="case of the scenario (default: its first case)")
    p.add_argument("--duration", metavar="SECONDS", type=float, help="simulated time to run")
    p.add_argument("--rules", metavar="DIR", help="rule base directory (default: the shipped rules/)")
    p.add_argument("--window", metavar="SECONDS", type=float,
                   help="validation window: how long a program may wait for its rule to hold (default 10)")
    p.add_argument("--summary", metavar="FILE.json", help="write the run summary as JSON")
    p.add_argument("--rrd", metavar="FILE.rrd", help="record the run for the Rerun viewer")
    from flexsim.cli.translate import add_backend_args
    add_backend_args(p)  # how spoken sentences are translated


def _own_scenario_args(p: argparse.ArgumentParser) -> None:
    """A SUMO scenario built by others, and its ego."""
    g = p.add_argument_group("your own SUMO scenario")
    g.add_argument("--sumocfg", metavar="FILE.sumocfg",
                   help="run this SUMO configuration (network, routes, additional files) instead of a named scenario")
    g.add_argument("--ego", metavar="VEHICLE_ID", help="the ego: a vehicle of the scenario's own demand")
    g.add_argument("--ego-from", metavar="EDGE", help="the ego: a car flexsim adds on this edge ...")
    g.add_argument("--ego-to", metavar="EDGE", help="... routed by SUMO to this edge")
    g.add_argument("--ego-depart", metavar="SECONDS", type=float, help="when the added ego departs (default 0)")
    g.add_argument("--ssm", metavar="FILE.xml", help="SUMO's SSM device for the ego: TTC, DRAC, PET per conflict")
    g.add_argument("--tripinfo", metavar="FILE.xml", help="SUMO's trip info for the ego")
    g.add_argument("--gui", action="store_true",
                   help="watch the run in sumo-gui: the ego tracked and highlighted, each event shown (needs a display)")
    g.add_argument("--screenshot", metavar="FILE.png", help="with --gui: save the GUI's view at the end of the run")


def _run_args(p: argparse.ArgumentParser) -> None:
    _scenario_args(p, own=True)
    _own_scenario_args(p)
    p.set_defaults(instructions=[])
    p.add_argument("--say", metavar="TEXT", dest="say", action=_Instruction,
                   help='a sentence the passenger says, e.g. "Keep a larger distance from him"; '
                   "translated, validated and executed like any program; repeatable, each with its own --at")
    p.add_argument("--autoir", metavar="FILE", dest="autoir", action=_Instruction,
                   help="AutoIR program (YAML/JSON) to submit; repeatable, each with its own --at")
    p.add_argument("--at", metavar="SECONDS", dest="at", type=float, action=_Instruction,
                   help="simulation time of the --say or --autoir just before it (default 0)")
    p.add_argument("--seed", type=int, help="SUMO random seed (default: the scenario's)")
    p.add_argument("--param", metavar="NAME=VALUE", action="append", default=[],
                   help="start the ADS with this parameter value (repeatable), e.g. stop_margin=2.5")
    p.add_argument("--no-validate", action="store_true",
                   help="apply programs at their time without the rule base (for exploring the planner)")
    p.add_argument("--fcd", metavar="FILE.xml", help="SUMO floating car data (vehicles and persons)")
    p.add_argument("--collisions", metavar="FILE.xml", help="SUMO collision output")
    p.add_argument("--quiet", action="store_true", help="print only the verdict line")


def _run(args: argparse.Namespace) -> int:
    from flexsim.cli import run as commands
    return commands.run(args)


def _drive_args(p: argparse.ArgumentParser) -> None:
    _scenario_args(p)
    p.add_argument("--speed", type=float, default=1.0,
                   help="simulated seconds per wall-clock second: 1 real time (default), 10 faster, 0 as fast as possible")


def _drive(args: argparse.Namespace) -> int:
    from flexsim.cli import drive
    return drive.drive(args)


def _paper_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", metavar="FILE.json", help="write the tables as JSON")
    p.add_argument("--experiments", metavar="FILE.yaml", help="experiment file (default: experiments/paper.yaml)")
    from flexsim.cli.translate import add_backend_args
    add_backend_args(p)


def _paper(args: argparse.Namespace) -> int:
    from flexsim.cli import paper

    return paper.main(args)


def _regress_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--junit", metavar="FILE.xml", help="write a JUnit XML report")
    p.add_argument("--json", metavar="FILE.json", help="write every run summary as one JSON file")
    p.add_argument("--scenario", action="append", default=[], help="only these scenarios (repeatable)")


def _regress(args: argparse.Namespace) -> int:
    from flexsim.cli import run as commands
    return commands.regress(args)


def _catalog_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--markdown", action="store_true", help="print as a Markdown table")


def _catalog(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from flexsim.core import catalog
    if args.markdown:
        print(catalog.markdown_table())
        return EXIT_OK
    t = Table(title="flexsim parameter catalog")
    for col in ("module", "node", "param", "type", "default", "unit", "range"):
        t.add_column(col)
    for p in catalog.PARAMS:
        kind = "enum " + "|".join(p.choices) if p.kind == "enum" else p.kind
        rng = f"{p.low:g} .. {p.high:g}" if p.kind == "float" else "-"
        t.add_row(p.module, p.node, p.name, kind, p.format(p.default), p.unit, rng)
    Console().print(t)
    return EXIT_OK


def _check_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="+", metavar="FILE", help="AutoIR program files to validate")


def _check(args: argparse.Namespace) -> int:
    from flexsim.core import autoir
    for f in args.files:
        program = autoir.load(f)  # AutoIRError is a UserError: exit 2 with the reasons
        for a in program:
            print(f"{f}: ok: {a.describe()}")
    return EXIT_OK


def _autoware_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("program", metavar="PROGRAM", help="AutoIR program file (YAML/JSON)")
    p.add_argument("--format", choices=("text", "json", "sh"), default="text",
                   help="text (default), json, or sh: a bash script that applies, holds for the "
                   "timer and restores (also on Ctrl-C or an error)")
    p.add_argument("--autoware-version", choices=("0.39", "head"), default="0.39",
                   help="Autoware.Universe release whose node and parameter names to use")
    p.add_argument("--current", metavar="PARAM=VALUE", action="append", default=[],
                   help="live value (catalog units) to resolve an `add` action against; without "
                   "it the export reads the value on the vehicle (repeatable)")


def _autoware(args: argparse.Namespace) -> int:
    from flexsim.autoware import export as autoware
    from flexsim.core import autoir
    current = autoware.parse_current(args.current)
    program = autoir.load(args.program)  # AutoIRError is a UserError: exit 2 with the reasons
    ex = autoware.export(program, args.autoware_version, current, source=args.program)
    render = {"text": autoware.render_text, "json": autoware.render_json, "sh": autoware.render_sh}
    print(render[args.format](ex), end="" if args.format == "sh" else "\n")
    return EXIT_OK


def _sweep_args(p: argparse.ArgumentParser) -> None:
    from flexsim.cli import sweep as commands
    commands.add_args(p)


def _sweep(args: argparse.Namespace) -> int:
    from flexsim.cli import sweep as commands
    return commands.run(args)


def _replay_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE.rrd", help="a recording made with `flexsim run --rrd`")
    p.add_argument("--check", action="store_true",
                   help="no viewer: verify the file (rerun rrd verify) and print a short summary")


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
        print(f"flexsim replay: error: {args.file}: not a flexsim recording: {exc}", file=sys.stderr)
        return EXIT_FAILED
    for line in lines:
        print(line)
    return EXIT_OK


def _rules_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--check", action="store_true",
                   help="validate every rule file against the catalog and report coverage "
                   "(exit 2 naming the file and rule at fault, 1 when a parameter has no rule)")
    p.add_argument("--dir", metavar="DIR", help="rule directory (default: the repository's rules/)")
    p.add_argument("--markdown", action="store_true", help="print the rules as a Markdown table")


def _rules(args: argparse.Namespace) -> int:
    from flexsim.rules import base as rules
    rb = rules.load(args.dir)  # RuleError is a UserError: exit 2 with every problem
    if not args.check:
        print(rb.markdown_table() if args.markdown else rb.tree_text())
        return EXIT_OK
    missing = rb.uncovered()
    print(f"{rb.directory}: {len(rb.rules)} rules in {len(rb.files)} files, all valid")
    for m in missing:
        print(f"not covered (actions on it are refused): {m}", file=sys.stderr)
    return EXIT_FAILED if missing else EXIT_OK


def _translate_args(p: argparse.ArgumentParser) -> None:
    from flexsim.cli import translate as commands
    commands.translate_args(p)


def _translate(args: argparse.Namespace) -> int:
    from flexsim.cli import translate as commands
    return commands.translate(args)


def _eval_args(p: argparse.ArgumentParser) -> None:
    from flexsim.cli import translate as commands
    commands.eval_args(p)


def _eval(args: argparse.Namespace) -> int:
    from flexsim.cli import translate as commands
    return commands.evaluate(args)


COMMANDS: dict[str, tuple[str, Callable[[argparse.ArgumentParser], None], Callable[[argparse.Namespace], int]]] = {
    "scenarios": ("list the scenarios and their cases", _scenarios_args, _scenarios),
    "run": ("run one scenario case headless in SUMO", _run_args, _run),
    "regress": ("run every scenario case and check its expectations", _regress_args, _regress),
    "paper": ("reproduce the paper's experiment tables on SUMO, beside the paper's claims", _paper_args, _paper),
    "drive": ("talk to the car: type instructions while a scenario runs", _drive_args, _drive),
    "catalog": ("print the Autoware-named parameter catalog", _catalog_args, _catalog),
    "check": ("validate AutoIR program files against the catalog", _check_args, _check),
    "translate": ("translate a sentence (or --jsonl lines) into AutoIR", _translate_args, _translate),
    "eval": ("measure instruction translation on the AutoIR dataset (the paper's table)", _eval_args, _eval),
    "autoware": ("print what applying a program to a real Autoware takes, and how to restore it",
                 _autoware_args, _autoware),
    "rules": ("print the rule base as a tree, or --check it", _rules_args, _rules),
    "replay": ("open a recording in the Rerun viewer, or --check it headless", _replay_args, _replay),
    "sweep": ("run a rule-base generation sweep: grid -> runs -> outcomes -> derived rule and plot",
              _sweep_args, _sweep),
}


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="flexsim",
        description="Human-instructed, dynamically reconfigurable autonomous driving on SUMO: "
        "translate what a passenger says into AutoIR, validate it against a rule base, apply it "
        "to a running ego planner and roll it back when its timer ends.",
        epilog="Exit codes: 0 ok, 1 a check failed, 2 bad usage or input.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, (help_text, add_args, _) in COMMANDS.items():
        add_args(sub.add_parser(name, help=help_text, description=help_text[0].upper() + help_text[1:] + "."))
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not args.command:
        parser.print_help()
        return EXIT_USAGE
    try:
        return COMMANDS[args.command][2](args)
    except UserError as exc:
        print(f"flexsim {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("flexsim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
