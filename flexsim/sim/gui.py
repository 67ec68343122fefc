"""Watching a run in sumo-gui: the same loop, SUMO's own GUI (the wheel's ``sumo-gui``) as a
child process driven through TraCI's socket, the ego tracked and highlighted, each event shown
beside it.

Why a child process and not libsumo's in-process GUI: with libsumo the GUI's event loop runs on a
thread of this process, and ``libsumo.close()`` stops it (``FXApp::stop``) and then joins it. The
stop only takes effect when that thread wakes from its ``select()``; when no X event comes after
the last frame (always so under Xvfb), the join waits forever. Measured: 1 hang in 6 to 9 runs of
the shipped GUI case, the main thread in ``pthread_join`` below ``libsumo.close``, the GUI thread
in ``select`` without timeout. A child process can be waited for with a bound and killed, and
sumo-gui's own TraCI server shuts down on its own main thread.

Every TraCI call has a deadline (:data:`CALL_TIMEOUT_S`), and so has the child's exit after the
run (:data:`QUIT_TIMEOUT_S`): a GUI that stops answering ends the run with one line saying so,
and the child is killed, never left behind.
"""

from __future__ import annotations

import contextlib
import io
import os
import socket
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from flexsim.core.errors import UserError

VIEW = "View #0"
ZOOM = 1200.0
EVENT_POI = "flexsim_event"
# POI types as on-screen text (the event's words), no delay between steps
VIEW_SETTINGS = """<viewsettings><scheme name="flexsim"><pois poiType_show="1" poiType_size="60.00"
poiType_color="black" poiType_constantSize="1" poi_exaggeration="3.00"/></scheme><delay value="0"/></viewsettings>
"""
# One TraCI answer takes milliseconds (a step with a frame drawn by software OpenGL on a loaded
# machine: under a second); a minute without one is a GUI that will not answer any more.
CALL_TIMEOUT_S = 60.0
# sumo-gui loads the network before it listens; the city network takes a few seconds
CONNECT_TIMEOUT_S = 120.0
# after TraCI's close, sumo-gui writes its outputs (SSM, FCD, tripinfo) and quits (--quit-on-end)
QUIT_TIMEOUT_S = 60.0


class GuiError(RuntimeError):
    """sumo-gui stopped answering, did not quit or failed; the child is gone."""


def available() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class Gui:
    """``loop.run(..., gui=Gui())``; ``screenshot`` names a PNG written at the end of the run."""

    def __init__(
        self,
        screenshot: Path | None = None,
        window: str = "1000,800",
        *,
        call_timeout_s: float = CALL_TIMEOUT_S,
        connect_timeout_s: float = CONNECT_TIMEOUT_S,
        quit_timeout_s: float = QUIT_TIMEOUT_S,
    ) -> None:
        self.screenshot, self.window = screenshot, window
        self.call_timeout_s = call_timeout_s
        self.connect_timeout_s = connect_timeout_s
        self.quit_timeout_s = quit_timeout_s
        self.traci: ModuleType | None = None
        self.process: subprocess.Popen | None = None
        self._label = ""
        self._seen = 0
        self._shown = False
        self._view: Path | None = None
        self._log: Path | None = None

    def options(self) -> list[str]:
        """sumo-gui's own options: our view settings, start at once (no 'start' button to press),
        and quit when TraCI closes (else the window waits for a user and the child never ends)."""
        if self._view is None:
            fd, name = tempfile.mkstemp(prefix="flexsim-view-", suffix=".xml")
            os.close(fd)
            self._view = Path(name)
            self._view.write_text(VIEW_SETTINGS)
        return ["-g", str(self._view), "--start", "--quit-on-end", "--window-size", self.window]

    @property
    def pid(self) -> int | None:
        return self.process.pid if self.process is not None else None

    def start(self, cmd: Sequence[str]) -> ModuleType:
        """Start sumo-gui (``cmd[0]``) as a child listening on a free port and connect TraCI to it;
        returns the ``traci`` module, which the loop uses exactly as it uses libsumo."""
        import traci
        from sumolib.miscutils import getFreeSocketPort

        port = getFreeSocketPort()
        fd, name = tempfile.mkstemp(prefix="flexsim-sumo-gui-", suffix=".log")
        self._log = Path(name)
        with os.fdopen(fd, "w") as log:
            # its messages go to a file, not a pipe nobody reads (a full pipe would block it)
            self.process = subprocess.Popen(
                [*cmd, "--remote-port", str(port)],
                stdin=subprocess.DEVNULL,
                stdout=log,
                stderr=subprocess.STDOUT,
            )
        self._label = f"flexsim-gui-{self.process.pid}"
        retries = max(1, int(self.connect_timeout_s))  # traci retries once a second
        previous = socket.getdefaulttimeout()
        try:
            # the connection's socket is made inside traci, which has no timeout option: it
            # takes the default timeout at its creation, so every call on it is bounded. The
            # handshake may wait for sumo-gui to finish loading the network (seconds on a loaded
            # machine: a short call timeout alone failed it there), so it gets the longer of the
            # two; the calls after it get the call timeout. traci prints "Retrying in 1
            # seconds" while sumo-gui loads: not news
            socket.setdefaulttimeout(max(self.call_timeout_s, self.connect_timeout_s))
            with contextlib.redirect_stdout(io.StringIO()):
                traci.init(port, numRetries=retries, label=self._label, proc=self.process)
            sock = getattr(traci.getConnection(self._label), "_socket", None)
            if sock is not None:  # traci's own socket (no public setter); else the longer bound
                sock.settimeout(self.call_timeout_s)
        except Exception as exc:  # noqa: BLE001 - any failure to connect: one line, child gone
            self._kill()
            why = self._last_words() or exc
            self.process = None
            self._remove_files()
            # most often the display (a DISPLAY that does not open): the user's to fix, exit 2
            raise UserError(f"--gui: sumo-gui did not start: {why}") from None
        finally:
            socket.setdefaulttimeout(previous)
        self.traci = traci
        return traci

    def attach(self, traci: ModuleType, ego: str) -> None:
        self.ego = ego
        traci.gui.trackVehicle(VIEW, ego)
        traci.gui.setZoom(VIEW, ZOOM)
        traci.vehicle.highlight(ego, (255, 0, 0, 255), 6.0)

    def step(self, now: float, percept: Any, events: list) -> None:
        """Show the newest event's text beside the ego, moving with it until the next event."""
        t = self.traci
        if t is None:
            return
        new = events[self._seen :]
        self._seen = len(events)
        if new:
            e = new[-1]
            text = f"t={e.time_s:.1f}s {e.kind}: {e.text}"[:140]
            if EVENT_POI in t.poi.getIDList():
                t.poi.remove(EVENT_POI)
            t.poi.add(
                EVENT_POI,
                percept.x + 6,
                percept.y + 6,
                (255, 255, 0, 255),
                poiType=text,
                layer=100,
                width=4,
                height=4,
            )
            self._shown = True
        elif self._shown:
            t.poi.setPosition(EVENT_POI, percept.x + 6, percept.y + 6)

    def detach(self) -> None:
        """Take the screenshot (written at the next step, so one more step is made)."""
        t = self.traci
        if t is not None and self.screenshot is not None and self._answering():
            try:
                t.gui.screenshot(VIEW, str(self.screenshot))
                t.simulationStep()
            except Exception:  # noqa: BLE001, S110 - the run is over; a missing picture is reported by its absence
                pass
        self.screenshot = None  # once: the loop calls detach again when it unwinds

    def close(self) -> None:
        """Close TraCI, wait (bounded) for sumo-gui to write its outputs and quit; kill it if it
        does not. Raises :class:`GuiError` with one line when it had to kill it."""
        proc, t = self.process, self.traci
        stalled = t is not None and not self._answering()
        self.traci = None
        problem = None
        try:
            if proc is None:
                return
            if t is not None:
                try:
                    t.switch(self._label)
                    t.close(wait=False)  # waiting is done here, with a bound
                except Exception:  # noqa: BLE001 - a dead or stuck connection: the wait decides
                    stalled = stalled or proc.poll() is None
                if stalled and proc.poll() is None:
                    problem = (
                        f"sumo-gui (pid {proc.pid}) did not answer a TraCI call within "
                        f"{self.call_timeout_s:g} s: stopped it; the run ended there"
                    )
            if problem is None:
                try:
                    proc.wait(timeout=self.quit_timeout_s)
                except subprocess.TimeoutExpired:
                    problem = (
                        f"sumo-gui (pid {proc.pid}) did not quit within {self.quit_timeout_s:g} s "
                        "after the run: stopped it; its outputs (SSM, FCD, tripinfo) may be cut short"
                    )
            self._kill()
        finally:
            self.process = None
            last = self._last_words() if proc is not None and proc.returncode else ""
            self._remove_files()
        if problem is None and proc.returncode:
            problem = f"sumo-gui exited with status {proc.returncode}" + (
                f": {last}" if last else ""
            )
        if problem is not None:
            raise GuiError(problem)

    def _answering(self) -> bool:
        """Whether the connection is still up: a call that timed out or failed makes traci close
        its socket (``Connection._socket`` becomes None; traci has no public way to ask)."""
        if self.traci is None or self.process is None or self.process.poll() is not None:
            return False
        try:
            con = self.traci.getConnection(self._label)
        except Exception:  # noqa: BLE001 - no such connection any more
            return False
        return getattr(con, "_socket", True) is not None

    def _remove_files(self) -> None:
        for f in (self._view, self._log):
            if f is not None:
                f.unlink(missing_ok=True)
        self._view = self._log = None

    def _kill(self) -> None:
        proc = self.process
        if proc is not None and proc.poll() is None:
            proc.kill()  # also ends a stopped (SIGSTOP) process
            proc.wait()

    def _last_words(self) -> str:
        """sumo-gui's last message line (why it ended), for the one line the user sees."""
        try:
            lines = [x.strip() for x in self._log.read_text(errors="replace").splitlines()]
        except (OSError, AttributeError):
            return ""
        lines = [x for x in lines if x and not x.startswith("Fontconfig warning")]
        return lines[-1][:200] if lines else ""
