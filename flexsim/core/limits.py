"""The documented bounds of every time, duration and seed an input may give.

A number outside them is a mistake, not a setting: a run longer than a day of simulated time
never ends in a test, NaN compares false with everything (``--duration nan`` ran forever,
``--at nan`` dropped its instruction), and SUMO's ``--seed`` is a 32-bit integer.
"""

from __future__ import annotations

import math

MAX_RUN_S = 86_400.0  # a day of simulated time
MAX_SEED = 2**31 - 1  # SUMO reads --seed as a C int


def duration_problem(value: float, what: str = "duration") -> str:
    """Why ``value`` is not a run duration (more than 0, at most a day), or ``""``."""
    if not math.isfinite(value) or not 0 < value <= MAX_RUN_S:
        return f"{what} {value:g}: must be more than 0 seconds and at most {MAX_RUN_S:g} (a day)"
    return ""


def time_problem(value: float, what: str = "time") -> str:
    """Why ``value`` is not a simulation time (0 or more, at most a day), or ``""``."""
    if not math.isfinite(value) or not 0 <= value <= MAX_RUN_S:
        return f"{what} {value:g}: must be a simulation time from 0 to {MAX_RUN_S:g} seconds"
    return ""


def seed_problem(value: int, what: str = "seed") -> str:
    if not 0 <= value <= MAX_SEED:
        return f"{what} {value}: must be a whole number from 0 to {MAX_SEED}"
    return ""


def late_instructions(times: list[tuple[float, str]], duration_s: float) -> list[str]:
    """Instructions timed at or after the end of the run: reported, never silently dropped."""
    return [
        f"{label} at {t:g} s comes after the run ends at {duration_s:g} s; give an earlier time "
        f"or a longer duration"
        for t, label in times
        if t >= duration_s
    ]
