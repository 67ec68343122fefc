"""Shared fixtures. Simulation tests run real SUMO through libsumo (one simulation at a time per
process, which pytest's sequential runs respect)."""

from __future__ import annotations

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
