"""``flexsim drive`` on a real pseudo-terminal: the live panel, typing into it, Ctrl-C.

The process runs as a user would start it (``python -m flexsim drive``) with a pty as its
terminal (80 columns); keys are written to the pty's master side, so Ctrl-C is the terminal's
own SIGINT, not a signal the test sends."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ANSI = re.compile(rb"\x1b\[[0-9;?]*[A-Za-z]")


def _own_terminal() -> None:
    """In the child: a new session whose controlling terminal is the pty (so ^C is SIGINT)."""
    os.setsid()
    fcntl.ioctl(0, termios.TIOCSCTTY, 0)


class Terminal:
    def __init__(self, argv: list[str], cwd: Path) -> None:
        self.master, self.slave = pty.openpty()
        fcntl.ioctl(self.slave, termios.TIOCSWINSZ, struct.pack("HHHH", 45, 80, 0, 0))
        env = {**os.environ, "PYTHONPATH": str(ROOT), "TERM": "xterm-256color"}
        env.pop("COLUMNS", None)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "flexsim", *argv],
            stdin=self.slave,
            stdout=self.slave,
            stderr=self.slave,
            env=env,
            cwd=cwd,
            preexec_fn=_own_terminal,  # noqa: PLW1509 - no threads yet
        )
        self.out = b""

    def read_until(self, pattern: bytes, timeout: float) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if pattern in ANSI.sub(b"", self.out):
                return True
            r, _, _ = select.select([self.master], [], [], 0.1)
            if r:
                try:
                    self.out += os.read(self.master, 65536)
                except OSError:
                    break
        return pattern in ANSI.sub(b"", self.out)

    def wait(self, timeout: float) -> int | None:
        """The exit code, reading on meanwhile (a full pty buffer would block the process)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end and self.proc.poll() is None:
            self.read_until(b"\0never\0", 0.2)
        self.read_until(b"\0never\0", 0.5)
        return self.proc.poll()

    def type(self, keys: bytes) -> None:
        os.write(self.master, keys)

    def text(self) -> str:
        return ANSI.sub(b"", self.out).decode("utf-8", "replace")


def test_drive_shows_the_car_takes_a_typed_line_and_ctrl_c_still_writes_everything(tmp_path):
    from flexsim.record import recording as record

    summ, rrd = tmp_path / "d.json", tmp_path / "d.rrd"
    term = Terminal(
        ["drive", "cone", "--speed", "2", "--summary", str(summ), "--rrd", str(rrd)], tmp_path
    )
    try:
        assert term.read_until(b"say>", 90), term.text()[-2000:]
        assert term.read_until(b"oncoming lane", 30), term.text()[-2000:]
        term.type(b"you may use the opposite lane")
        assert term.read_until(b"say> you may use the opposite lane", 10)
        term.type(b"\r")
        # validated while driving: pending with its window, and the reason it is held back
        assert term.read_until(b"pending", 30), term.text()[-3000:]
        assert term.read_until(b"window", 5)
        assert term.read_until(b"stopped", 60), term.text()[-3000:]  # at the cone
        term.type(b"\x03")  # Ctrl-C, through the terminal's line discipline
        assert term.wait(60) == 130, term.text()[-3000:]
    finally:
        if term.proc.poll() is None:
            term.proc.kill()
    text = term.text()
    for seen in (
        "time",
        "speed",
        "m/s",
        "km/h",
        "motion",
        "ahead",
        "obstacle",
        "override",
        "translated",
        "outcomes",
        "passed_obstacle",
        "STOPPED",
        "parameters restored",
    ):
        assert seen in text, seen
    assert "Traceback" not in text
    s = json.loads(summ.read_text())
    assert s["termination"] == "INTERRUPTED" and s["verdict"] == "STOPPED"
    assert s["params_restored"] is True and s["label"] == "cone/native + 1 instruction"
    assert any(e["kind"] == "translated" and e["data"]["source"] == "typed" for e in s["events"])
    ok, message = record.verify(rrd)
    assert ok, message
    # the terminal is handed back as it was: echo and line editing on again
    lflag = termios.tcgetattr(term.slave)[3]
    assert lflag & termios.ECHO and lflag & termios.ICANON
