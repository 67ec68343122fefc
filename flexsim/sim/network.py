"""Build SUMO networks with netconvert from the plain XML kept in each scenario folder.

The ``.net.xml`` is a build product: it is never committed, it lives in a cache keyed by a hash
of its sources, the netconvert options and the SUMO version, and it is rebuilt when any of them
changes. Writes are atomic (temp file + rename) so that parallel sweep workers can share the
cache without reading a half-written network.
"""

from __future__ import annotations

import functools
import hashlib
import math
import os
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from flexsim.core import progress, resources
from flexsim.core.errors import UserError

# What each plain-XML file is for netconvert, by its suffix in the scenario folder.
SOURCE_OPTIONS = {
    ".nod.xml": "--node-files",
    ".edg.xml": "--edge-files",
    ".con.xml": "--connection-files",
    ".tll.xml": "--tllogic-files",
    ".typ.xml": "--type-files",
}
BASE_OPTIONS = ("--no-turnarounds", "true", "--offset.disable-normalization", "true")


def sumo_home() -> Path:
    import sumo  # the eclipse-sumo wheel carries the binaries and data

    return Path(sumo.SUMO_HOME)


def sumo_version() -> str:
    from importlib.metadata import version

    return version("eclipse-sumo")


def cache_dir() -> Path:
    return resources.cache_dir() / "nets"


def build(sources: Sequence[Path], options: Sequence[str] = (), name: str = "net") -> Path:
    """The path of a ``.net.xml`` built from ``sources``; built only when not cached."""
    args: list[str] = []
    digest = hashlib.sha256(sumo_version().encode())
    for src in sorted(sources):
        flag = next((f for s, f in SOURCE_OPTIONS.items() if src.name.endswith(s)), None)
        if flag is None:
            raise UserError(
                f"{src}: not a netconvert source; network files end in {', '.join(SOURCE_OPTIONS)}"
            )
        if not src.is_file():
            raise UserError(f"{src}: network source file not found")
        args += [flag, str(src)]
        digest.update(src.name.encode() + b"\0" + src.read_bytes())
    for opt in (*BASE_OPTIONS, *options):
        digest.update(opt.encode() + b"\0")
    out = cache_dir() / f"{name}-{digest.hexdigest()[:16]}.net.xml"
    if out.is_file():
        return out
    return _netconvert(args, (*BASE_OPTIONS, *options), out, name)


def patch(
    net: Path, patches: Sequence[Path] = (), options: Sequence[str] = (), name: str = "net"
) -> Path:
    """A network built by others, with plain-XML patches (``.con.xml``, ``.tll.xml``, ...) and
    netconvert options applied: cached like any build, keyed by the inputs' contents."""
    args: list[str] = ["--sumo-net-file", str(net)]
    digest = hashlib.sha256(sumo_version().encode())
    digest.update(net.name.encode() + b"\0" + net.read_bytes())
    for src in patches:
        flag = next((f for s, f in SOURCE_OPTIONS.items() if src.name.endswith(s)), None)
        if flag is None or flag in ("--node-files", "--edge-files"):
            raise UserError(
                f"{src}: not a network patch; patches end in .con.xml, .tll.xml or .typ.xml"
            )
        args += [flag, str(src)]
        digest.update(src.name.encode() + b"\0" + src.read_bytes())
    for opt in options:
        digest.update(opt.encode() + b"\0")
    out = cache_dir() / f"{name}-{digest.hexdigest()[:16]}.net.xml"
    if out.is_file():
        return out
    return _netconvert(args, tuple(options), out, name)


def _netconvert(args: Sequence[str], options: Sequence[str], out: Path, name: str) -> Path:
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.stem, suffix=".net.xml", dir=out.parent)
    os.close(fd)
    env = {**os.environ, "SUMO_HOME": str(sumo_home())}
    cmd = [str(sumo_home() / "bin" / "netconvert"), *args, *options, "-o", tmp]
    with progress.building(
        f"building the {name} network with netconvert (once; cached in {out.parent})"
    ):
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    if proc.returncode != 0:
        Path(tmp).unlink(missing_ok=True)
        raise UserError(f"netconvert failed for {name}:\n{proc.stderr.strip()}")
    os.replace(tmp, out)
    return out


@functools.lru_cache(maxsize=8)
def lane_speeds(net_file: str) -> dict[str, float]:
    """Every lane's speed limit (m/s), internal lanes included, read from the network file."""
    import sumolib

    net = sumolib.net.readNet(net_file, withInternal=True)
    return {
        lane.getID(): lane.getSpeed()
        for edge in net.getEdges(withInternal=True)
        for lane in edge.getLanes()
    }


def stop_lines(net_file: str | Path) -> dict[str, list[tuple[int, np.ndarray]]]:
    """Per traffic light: (link index, the stop line as a 2x2 segment) from the network.

    A link's stop line is across the end of its incoming lane, as wide as that lane."""
    import sumolib

    net = sumolib.net.readNet(str(net_file), withInternal=False)
    out: dict[str, list[tuple[int, np.ndarray]]] = {}
    for tls in net.getTrafficLights():
        lines = []
        for k, conns in sorted(tls.getLinks().items()):
            lane = conns[0][0]
            shape = lane.getShape()
            if len(shape) < 2:
                continue
            (x0, y0), (x1, y1) = shape[-2], shape[-1]
            d = math.hypot(x1 - x0, y1 - y0) or 1.0
            nx, ny = -(y1 - y0) / d, (x1 - x0) / d  # left normal
            h = lane.getWidth() / 2.0
            lines.append((k, np.asarray([[x1 + nx * h, y1 + ny * h], [x1 - nx * h, y1 - ny * h]])))
        out[tls.getID()] = lines
    return out
