"""Shared fixtures. Simulation tests run real SUMO through libsumo (one simulation at a time per
process, which pytest's sequential runs respect)."""

from __future__ import annotations

import os
import select
import shutil
import subprocess

import pytest

from flexsim.harness import loop, scenario
from flexsim.translate.speech import default_speech


@pytest.fixture(scope="session")
def scenarios():
    return scenario.discover()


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
