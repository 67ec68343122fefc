"""Output files named on the command line, checked before any work starts.

A summary, recording, JUnit or JSON file that cannot be written used to fail with a traceback
after the whole run; :func:`writable` creates the folder and proves that a file can be created
there (a probe file, removed at once), so the mistake costs one line and exit 2, up front.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from flexsim.core.errors import UserError


def writable(
    path: str | os.PathLike[str] | None, flag: str = "", folder: bool = False
) -> Path | None:
    """``path`` as a Path that can be written (a file, or with ``folder`` a directory to write
    into); a UserError naming the flag and the reason otherwise. ``None`` passes through."""
    if path is None:
        return None
    p = Path(path)
    what = f"{flag} {path}" if flag else str(path)
    if folder:
        if p.exists() and not p.is_dir():
            raise UserError(f"{what}: is a file; give a folder for the results")
        target_dir = p
    else:
        if p.is_dir():
            raise UserError(f"{what}: is a folder; give a file name, e.g. {p / 'out.json'}")
        target_dir = p.parent
    try:
        target_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(
            f"{what}: cannot create the folder {target_dir}: {exc.strerror or exc}"
        ) from None
    if not folder and p.exists():
        if not os.access(p, os.W_OK):
            raise UserError(f"{what}: exists and cannot be written (permission denied)")
        return p
    try:  # the only sure test is to create a file there
        fd, probe = tempfile.mkstemp(prefix=".flexsim-probe-", dir=target_dir)
    except OSError as exc:
        raise UserError(f"{what}: cannot write in {target_dir}: {exc.strerror or exc}") from None
    os.close(fd)
    os.unlink(probe)
    return p
