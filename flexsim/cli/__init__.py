"""The command line: argparse and rich live here and nowhere else (``flexsim --help``)."""

from flexsim.cli.main import main

__all__ = ["main"]
