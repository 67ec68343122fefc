"""The one libsumo simulation of this process (or, with the GUI, the one sumo-gui child).

libsumo holds one simulation per process, and a second ``start`` silently replaces the first.
This wrapper makes that explicit: starting while a session is open is an error, and ``close``
always runs (a context manager), so a run that fails half way leaves no simulation behind.
With ``gui`` the simulation is sumo-gui in a child process reached through ``traci`` (same API;
see :mod:`flexsim.sim.gui` for why not libsumo's in-process GUI), closed with a bounded wait.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from flexsim.sim.network import sumo_home

STEP_S = 0.1

# Options that make failures visible: no silent teleports of a waiting
# ego, collisions at junctions and with pedestrians detected and reported rather than "resolved".
SAFETY_OPTIONS = (
    "--time-to-teleport",
    "-1",
    "--collision.action",
    "warn",
    "--collision.check-junctions",
    "true",
    "--intermodal-collision.action",
    "warn",
    "--collision.mingap-factor",
    "0",
)

_open = False


def import_libsumo() -> ModuleType:
    os.environ.setdefault("SUMO_HOME", str(sumo_home()))
    with warnings.catch_warnings():
        # libsumo warns that its arrow build differs from the installed pyarrow (used by Rerun);
        # flexsim uses no arrow API of libsumo's.
        warnings.simplefilter("ignore")
        import libsumo
    return libsumo


class Session:
    """``with Session(net, routes, seed=42) as traci: ...`` -> the libsumo module, started."""

    def __init__(
        self,
        net: Path,
        routes: Sequence[Path],
        *,
        seed: int,
        additional: Sequence[Path] = (),
        extra: Sequence[str] = (),
        step_s: float = STEP_S,
        config: Path | None = None,
        gui: Any = None,
    ) -> None:
        """``gui``: a :class:`flexsim.sim.gui.Gui`, which runs the wheel's sumo-gui as a child
        process and hands back the ``traci`` module connected to it (same API as libsumo)."""
        self.gui = gui
        binary = str(sumo_home() / "bin" / "sumo-gui") if gui is not None else "sumo"
        # a user's .sumocfg keeps its own options (begin, end, routing...); ours come after it on
        # the command line and win: step length, seed, no silent teleports, collision checks
        self.cmd = [binary, *(["-c", str(config)] if config else []), "-n", str(net)]
        if routes:
            self.cmd += ["-r", ",".join(str(r) for r in routes)]
        self.cmd += [
            "--step-length",
            str(step_s),
            "--seed",
            str(seed),
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--duration-log.disable",
            "true",
            *SAFETY_OPTIONS,
            *extra,
        ]
        if additional:
            self.cmd += ["-a", ",".join(str(a) for a in additional)]
        if gui is not None:
            self.cmd += gui.options()
        self.traci: ModuleType | None = None

    def __enter__(self) -> ModuleType:
        global _open
        if _open:
            raise RuntimeError("a libsumo simulation is already running in this process")
        if self.gui is not None:
            traci = self.gui.start(self.cmd)
        else:
            traci = import_libsumo()
            traci.start(self.cmd)
        _open = True
        self.traci = traci
        return traci

    def __exit__(self, exc_type: type[BaseException] | None, *exc: object) -> None:
        global _open
        if self.traci is None:
            return
        try:
            if self.gui is None:
                self.traci.close()
                return
            from flexsim.sim.gui import GuiError

            try:
                self.gui.close()  # bounded: a GUI that hangs is killed, and says so
            except GuiError:
                if exc_type is KeyboardInterrupt:  # the user stopped it: that is the story
                    return
                raise
        finally:
            _open = False
            self.traci = None
