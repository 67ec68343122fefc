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


BIND = "127.0.0.1"  # the viewer's own gRPC server: this machine only (rerun's default is 0.0.0.0)


def has_display(env: dict[str, str] | None = None) -> bool:
    """Whether a native window can open (Linux needs X11 or Wayland; others always can)."""
    import os
    import sys

    env = os.environ if env is None else env
    if not sys.platform.startswith("linux"):
        return True
    return any(env.get(k) for k in ("DISPLAY", "WAYLAND_DISPLAY", "WAYLAND_SOCKET"))


def no_display_hint(path: str | Path) -> str:
    return (
        f"no display to open the viewer on ($DISPLAY and $WAYLAND_DISPLAY are unset). "
        f"Check the recording headless: flexsim replay {path} --check; or open it in a browser: "
        f"rerun --web-viewer --bind {BIND} {path} (then open the http://127.0.0.1:9090 address "
        f"it prints; from another machine forward ports 9090 and 9876 over ssh first)"
    )


def open_viewer(path: str | Path) -> int:
    """Open the native Rerun viewer on a recording; returns when the viewer is closed.

    Without a display, a clear error with what works instead (not the viewer's raw winit error)."""
    import subprocess
    import sys

    p = _existing(path)
    if not has_display():
        raise RecordingError(no_display_hint(p))
    code = subprocess.call([rerun_executable(), "--bind", BIND, str(p)])
    if code != 0:
        print(
            f"flexsim replay: the viewer exited with code {code}. If it could not open a "
            f"window: {no_display_hint(p)}",
            file=sys.stderr,
        )
    return code
