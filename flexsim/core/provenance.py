"""What produced an output: flexsim, SUMO, Rerun and Python versions, the command line, the commit.

Every run summary carries this block, so a figure or a CI artefact can be traced back to what made
it. The command line is the one the CLI was given (``set_command``), else ``sys.argv``.
"""

from __future__ import annotations

import functools
import sys
from typing import Any

_command: list[str] | None = None


def set_command(argv: list[str]) -> None:
    global _command
    _command = list(argv)


@functools.cache
def provenance_static() -> dict[str, Any]:
    """Versions of what produced a summary, and the commit when run from a git checkout."""
    from importlib.metadata import PackageNotFoundError, version

    def ver(name: str) -> str | None:
        try:
            return version(name)
        except PackageNotFoundError:
            return None

    from flexsim.core import resources

    commit = None
    repo = resources.checkout()
    if repo is not None and (repo / ".git").exists():
        import subprocess

        try:
            proc = subprocess.run(
                ["git", "-C", str(repo), "rev-parse", "HEAD"],
                capture_output=True,
                text=True,
                timeout=5,
                check=False,
            )
            commit = proc.stdout.strip() or None
            if (
                commit
                and subprocess.run(
                    ["git", "-C", str(repo), "diff", "--quiet", "HEAD"],
                    capture_output=True,
                    timeout=5,
                    check=False,
                ).returncode
            ):
                commit += "+dirty"
        except (OSError, subprocess.SubprocessError):
            commit = None
    import platform

    return {
        "flexsim": ver("flexsim"),
        "sumo": ver("eclipse-sumo"),
        "rerun": ver("rerun-sdk"),
        "python": platform.python_version(),
        "commit": commit,
    }


def provenance() -> dict[str, Any]:
    return {**provenance_static(), "command": list(_command or sys.argv)}
