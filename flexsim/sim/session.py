"""The one libsumo simulation of this process.

libsumo holds one simulation per process, and a second ``start`` silently replaces the first.
This wrapper makes that explicit: starting while a session is open is an error, and ``close``
always runs (a context manager), so a run that fails half way leaves no simulation behind.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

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
        gui: bool = False,
    ) -> None:
        # libsumo runs sumo-gui in this process when cmd[0] names it
        binary = str(sumo_home() / "bin" / "sumo-gui") if gui else "sumo"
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
        self.traci: ModuleType | None = None

    def __enter__(self) -> ModuleType:
        global _open
        if _open:
            raise RuntimeError("a libsumo simulation is already running in this process")
        traci = import_libsumo()
        traci.start(self.cmd)
        _open = True
        self.traci = traci
        return traci

    def __exit__(self, *exc: object) -> None:
        global _open
        if self.traci is not None:
            try:
                self.traci.close()
            finally:
                _open = False
                self.traci = None
