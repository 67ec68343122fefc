"""Where flexsim's shipped data, its caches and its outputs live: one answer for every module.

The scenarios, rules, knowledge base, experiments and sweeps travel inside the package
(``flexsim/data/``, package data of the wheel), so an installed flexsim works from any folder; a
checkout sees the same files through the root symlinks (``scenarios -> flexsim/data/scenarios``).
``importlib.resources`` finds them in both cases; for a plain install it returns a real path.

``$FLEXSIM_DATA`` points at a folder of the same layout (what ``flexsim init DIR`` writes), so a
user edits their own copy without touching site-packages; the per-kind variables
(``$FLEXSIM_SCENARIOS``, ``$FLEXSIM_KB``) still win over it for the one kind they name.

Caches (built networks, the FAISS index) go to ``$FLEXSIM_CACHE``, else the checkout's ``.cache/``
(gitignored) when running from one, else the user's cache directory
(``$XDG_CACHE_HOME/flexsim``, by default ``~/.cache/flexsim``): site-packages may be read-only.
"""

from __future__ import annotations

import os
from importlib.resources import files
from pathlib import Path

KINDS = ("scenarios", "rules", "kb", "experiments", "sweeps")


def shipped(*parts: str) -> Path:
    """A path inside the package's own ``data/`` (never the user's copy)."""
    return Path(str(files("flexsim").joinpath("data", *parts)))


def data(*parts: str) -> Path:
    """A path inside the data folder in use: ``$FLEXSIM_DATA`` or the shipped one."""
    root = os.environ.get("FLEXSIM_DATA")
    return Path(root).joinpath(*parts) if root else shipped(*parts)


def checkout() -> Path | None:
    """The repository root when flexsim is imported from a source checkout, else None."""
    root = Path(__file__).resolve().parents[2]
    return root if (root / "pyproject.toml").is_file() and (root / "flexsim").is_dir() else None


def cache_dir() -> Path:
    """The root of flexsim's caches (created by the writer that needs it)."""
    env = os.environ.get("FLEXSIM_CACHE")
    if env:
        return Path(env)
    repo = checkout()
    if repo is not None:
        return repo / ".cache"
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "flexsim"


def display(path: Path | str) -> str:
    """A path as a user would type it: relative to the working directory or the data folder."""
    p = Path(path).resolve()
    for base in (Path.cwd(), data().resolve(), shipped().resolve()):
        try:
            return str(p.relative_to(base))
        except ValueError:
            continue
    return str(path)


def copy_out(dest: Path | str, kinds: tuple[str, ...] = KINDS) -> list[Path]:
    """Copy the shipped data folders into ``dest`` for editing; never overwrites a file.

    Raises ``UserError`` naming every folder that already exists, before copying anything (no
    partial copy)."""
    import shutil

    from flexsim.core.errors import UserError

    dest = Path(dest)
    targets = [dest / k for k in kinds]
    taken = [str(t) for t in targets if t.exists()]
    if taken:
        raise UserError(
            f"{', '.join(taken)}: already exists; init copies into a folder that "
            "does not hold these yet (nothing was copied)"
        )
    if dest.exists() and not dest.is_dir():
        raise UserError(f"{dest}: not a directory")
    dest.mkdir(parents=True, exist_ok=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for kind, target in zip(kinds, targets):
        shutil.copytree(shipped(kind), target, ignore=ignore)
    return targets
