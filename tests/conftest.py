"""Shared fixtures. Simulation tests run real SUMO through libsumo (one simulation at a time per
process, which pytest's sequential runs respect)."""

from __future__ import annotations

import os
import select
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pytest

from flexsim.harness import loop, scenario
from flexsim.translate import build
from flexsim.translate.speech import default_speech


@pytest.fixture(scope="session")
def scenarios():
    return scenario.discover()


@pytest.fixture(scope="session")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One index cache for the session's translators: the index is built once, then read back."""
    return tmp_path_factory.mktemp("flexsim-cache")


@pytest.fixture(scope="session")
def translator(cache: Path):
    """The offline translator as `flexsim translate` builds it, its index in the session's cache."""
    mp = pytest.MonkeyPatch()
    mp.setenv("FLEXSIM_CACHE", str(cache))
    yield build()
    mp.undo()


@pytest.fixture(scope="session")
def speech():
    """One offline translator for the session, built on first use (the loop takes it from us)."""
    return default_speech()


@pytest.fixture(scope="session")
def run_case(scenarios, speech):
    """Run a scenario case once per test session and cache the result by its arguments."""
    cache: dict = {}
    shared = speech

    def _run(name: str, case: str | None = None, **kw):
        key = (name, case, tuple(sorted((k, repr(v)) for k, v in kw.items())))
        if key not in cache:
            sc = scenarios[name]
            cache[key] = loop.run(sc, sc.case(case), **{"speech": shared, **kw})
        return cache[key]

    return _run


# A stand-in for the `ros2` command line, first on PATH, for the generated Autoware scripts (not
# for any part the tests claim: the script is what is tested). It logs every call to $ROS2_LOG,
# answers `param get` with 4.17, and fails or hangs where the test asks (FAIL_GET, FAIL_SET,
# FAIL_VALUE, HANG_VALUE).
FAKE_ROS2 = r"""#!/usr/bin/env bash
echo "$*" >> "$ROS2_LOG"
case "$1 $2" in
  "param get")
    [ -n "${FAIL_GET:-}" ] && { echo "Parameter not set."; exit 0; }
    case "$4" in
      launch_modules) echo "String values are: ['autoware::behavior_velocity_planner::TrafficLightModulePlugin']";;
      *) echo "Double value is: 4.17";;
    esac;;
  "param set")
    [ "$4" = "${FAIL_SET:-}" ] && { echo "Setting parameter failed"; exit 1; }
    [ "$5" = "${FAIL_VALUE:-}" ] && { echo "Setting parameter failed"; exit 1; }
    [ "$5" = "${HANG_VALUE:-}" ] && exec sleep 600
    echo "Set parameter successful";;
  "service type")
    case "$3" in
      */unload_plugin) echo "autoware_behavior_velocity_planner/srv/UnloadPlugin";;
      */load_plugin) echo "autoware_behavior_velocity_planner/srv/LoadPlugin";;
    esac;;
  "service call") echo "response: ok";;
  "topic echo")
    printf 'statuses:\n- uuid:\n    uuid:\n'; for i in $(seq 1 16); do echo "    - $i"; done
    printf '  safe: true\n---\n';;
esac
"""


@dataclass(frozen=True)
class FakeRos2:
    bindir: Path
    log: Path
    script: str = FAKE_ROS2  # the fake's text, for a test that installs a variant of it

    def install(self, text: str = FAKE_ROS2) -> None:
        self.bindir.mkdir(exist_ok=True)
        fake = self.bindir / "ros2"
        fake.write_text(text)
        fake.chmod(0o755)

    def prepare(self, **env_extra: str) -> dict[str, str]:
        """An empty call log, and the environment that runs the fake in place of `ros2`."""
        self.log.write_text("")
        return {
            **os.environ,
            "PATH": f"{self.bindir}:{os.environ['PATH']}",
            "ROS2_LOG": str(self.log),
            **env_extra,
        }

    def calls(self) -> list[str]:
        """The argument lines of every call, in order."""
        return self.log.read_text().splitlines()


@pytest.fixture
def fake_ros2(tmp_path: Path) -> FakeRos2:
    """A fake `ros2` in tmp_path/bin logging to tmp_path/ros2.log (see FAKE_ROS2)."""
    fake = FakeRos2(tmp_path / "bin", tmp_path / "ros2.log")
    fake.install()
    return fake


@pytest.fixture(scope="module")
def display():
    """An X display for sumo-gui: a private Xvfb (it picks a free display number itself, so
    parallel runs never share one), else the session's own DISPLAY, else the test is skipped."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        if os.environ.get("DISPLAY"):
            yield os.environ["DISPLAY"]
            return
        pytest.skip("no display for sumo-gui: neither Xvfb (Debian package xvfb) nor DISPLAY")
    r, w = os.pipe()
    # -displayfd: Xvfb chooses the first free number and writes it once it accepts connections
    proc = subprocess.Popen(
        [xvfb, "-displayfd", str(w), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
        pass_fds=(w,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(w)
    try:
        ready, _, _ = select.select([r], [], [], 30)
        number = os.read(r, 32).decode().strip() if ready else ""
        if not number:
            pytest.fail("Xvfb did not report a display within 30 s")
        yield f":{number}"
    finally:
        os.close(r)
        proc.terminate()  # lets Xvfb remove its socket and lock
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
