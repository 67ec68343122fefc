"""`flexsim autoware PROGRAM`: the command line of the Autoware export (parsing lives here)."""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

from flexsim.autoware.mapping import DEFAULT_VERSION, VERSIONS
from flexsim.core import catalog
from flexsim.core.errors import UserError

FORMATS = ("text", "json", "sh")


def add_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("program", metavar="PROGRAM", help="AutoIR program file (YAML/JSON)")
    p.add_argument(
        "--format",
        choices=FORMATS,
        default="text",
        help="text (default), json, or sh: a bash script that applies, holds for the "
        "timer and restores (also on Ctrl-C or an error); it exits 3, loudly, when a "
        "value could not be restored",
    )
    p.add_argument(
        "--autoware-version",
        choices=VERSIONS,
        default=DEFAULT_VERSION,
        help="Autoware.Universe release whose node and parameter names to use",
    )
    p.add_argument(
        "--current",
        metavar="PARAM=VALUE",
        action="append",
        default=[],
        help="live value (catalog units, within the catalog range) to resolve an `add` "
        "action against; without it the export reads the value on the vehicle "
        "(repeatable)",
    )


def parse_current(items: Sequence[str]) -> dict[str, float]:
    """``["max_vel=4.17", ...]`` -> ``{"max_vel": 4.17}``; a UserError naming the bad item."""
    from flexsim.autoware.export import check_current
    from flexsim.core.load import show

    out: dict[str, float] = {}
    for item in items:
        name, sep, raw = item.partition("=")
        name = name.strip()
        shown = show(item)  # repr, shortened: escapes of hostile text stay bounded
        if not sep:
            raise UserError(f"--current {shown}: write PARAM=VALUE, e.g. max_vel=4.17")
        param = catalog.BY_NAME.get(name)
        if param is None:
            raise UserError(
                f"--current {shown}: {show(name)} is not a catalog parameter"
                f"{catalog.suggest(name, catalog.BY_NAME)}"
            )
        if param.kind != "float":
            raise UserError(
                f"--current {shown}: only numeric parameters take `add`; {name} is {param.kind}"
            )
        try:
            value = float(raw)
        except ValueError:
            raise UserError(
                f"--current {shown}: {show(raw)} is not a number ({param.allowed()})"
            ) from None
        if not math.isfinite(value):
            raise UserError(
                f"--current {shown}: {show(raw)} is not a finite number ({param.allowed()})"
            )
        check_current(name, value, what="--current")
        out[name] = value
    return out


def run(args: argparse.Namespace) -> int:
    from flexsim.autoware import export as autoware
    from flexsim.autoware import render
    from flexsim.core import autoir

    current = parse_current(args.current)
    program = autoir.load(args.program)  # AutoIRError is a UserError: exit 2 with the reasons
    ex = autoware.export(program, args.autoware_version, current, source=args.program)
    out = {"text": render.render_text, "json": render.render_json, "sh": render.render_sh}[
        args.format
    ](ex)
    print(out, end="" if args.format == "sh" else "\n")
    return 0
