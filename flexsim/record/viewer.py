"""Opening a recording: the ``rerun`` command of this environment, ``rrd verify``, the viewer.

The native viewer needs a display; without one the user is told what works instead (``--check``,
or the web viewer bound to this machine only). The viewer's own server listens on 127.0.0.1.
"""

from __future__ import annotations

from pathlib import Path

from flexsim.record.write import RecordingError


def rerun_executable() -> str:
    """The ``rerun`` CLI of this environment (next to the Python running us, else on PATH)."""
    import shutil
    import sys

    beside = Path(sys.executable).parent / "rerun"
    if beside.exists():
        return str(beside)
    found = shutil.which("rerun")
    if not found:
        raise RecordingError(
            "the `rerun` command is not installed (pip install 'rerun-sdk==0.41.0')"
        )
    return found


def _existing(path: str | Path) -> Path:
    p = Path(path)
    if not p.is_file():
        raise RecordingError(
            f"no such recording: {str(p)!r} (record one with `flexsim run ... --rrd FILE.rrd`)"
        )
    return p


def verify(path: str | Path) -> tuple[bool, str]:
    """``rerun rrd verify FILE``: (ok, the tool's last message line)."""
    import subprocess

    p = _existing(path)
    proc = subprocess.run(
        [rerun_executable(), "rrd", "verify", str(p)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    text = (proc.stdout + "\n" + proc.stderr).strip().splitlines()
    # skip the first-run analytics banner; keep the verdict or the error
    useful = [ln.strip() for ln in text if "verified" in ln or "rror" in ln]
    message = useful[-1] if useful else (text[-1].strip() if text else "")
    # a file that is no recording at all "verifies" as zero files: that is a failure too
    return proc.returncode == 0 and " 0 files verified" not in f" {message}", message


def open_viewer(path: str | Path) -> int:
    """Open the native Rerun viewer on a recording; returns when the viewer is closed."""
    import subprocess

    p = _existing(path)
    return subprocess.call([rerun_executable(), str(p)])
