"""The planner keeps its margins under every parameter value in the catalog's range (issue 12).

The stop profile is simulated with the pure planner where that is faithful: SUMO moves the ego a
step at the speed set for it (Euler, step 0.1 s) within the ego type's limits (accel 3.0, decel
4.5 m/s^2), so the simulation below does exactly that. A few real SUMO runs check the same where
perception and SUMO's own models take part.
"""

from __future__ import annotations

import itertools
import types

import pytest

from flexsim.ads.percept import Percept
from flexsim.ads.planner import EMERGENCY_DECEL, Memory, plan
from flexsim.core import catalog
from flexsim.core.catalog import ParameterSet
from flexsim.core.status import Motion, Obstacle, Pedestrian, VehicleStatus
from flexsim.harness import metrics

DT = 0.1
VTYPE_ACCEL, VTYPE_DECEL = 3.0, 4.5  # the ego vType of every scenario (routes.rou.xml)


def grid(name: str, n: int = 4) -> list[float]:
    p = catalog.BY_NAME[name]
    lo, hi = float(p.low), float(p.high)
    if name == "max_vel":
        lo = 1.0  # 0 m/s never reaches a stop point
    return [round(lo + (hi - lo) * k / (n - 1), 3) for k in range(n)]


def drive_to_stop(
    params: dict, distance_m: float, v0: float = 0.0, person: bool = False, limit: float = 40.0
) -> tuple[float, float]:
    """(gap left when stopped, hardest deceleration) approaching a stop point ``distance_m`` away
    that is perceived from the start."""
    ps = ParameterSet().with_(params)
    x, v, mem, hardest = 0.0, v0, Memory(), 0.0
    for k in range(100_000):
        gap = distance_m - x
        thing = (
            {"pedestrian": Pedestrian("p", gap, True)}
            if person
            else {"obstacle": Obstacle("c", gap)}
        )
        s = VehicleStatus(
            time_s=k * DT,
            motion=Motion.STOPPED if v < 0.1 else Motion.DRIVING,
            speed_mps=v,
            lane_index=0,
            lane_count=1,
            **thing,
        )
        cmd, mem = plan(Percept(s, "e", 0, (0,), limit, False, 0.0, 0.0, 90.0, "e_0"), ps, mem, DT)
        u = min(cmd.speed_mps, v + VTYPE_ACCEL * DT)
        u = max(u, v - VTYPE_DECEL * DT, 0.0)
        hardest = max(hardest, (v - u) / DT)
        v = u
        x += v * DT
        if v == 0.0 and k > 0:
            return distance_m - x, hardest
    raise AssertionError("never stopped")


COMBOS = list(
    itertools.product(
        grid("normal.max_acc"), grid("normal.min_acc"), grid("max_vel"), grid("stop_margin")
    )
)


def test_the_grid_spans_the_catalog_ranges():
    assert len(COMBOS) == 4**4
    assert {c[0] for c in COMBOS} >= {0.3, 3.0} and {c[1] for c in COMBOS} >= {-3.0, -0.3}
    assert {c[3] for c in COMBOS} >= {0.5, 10.0} and max(c[2] for c in COMBOS) == 33.4


@pytest.mark.parametrize("person", [False, True], ids=["obstacle", "pedestrian"])
def test_stops_at_stop_margin_for_every_combination_on_the_grid(person):
    worst = []
    for max_acc, min_acc, max_vel, margin in COMBOS:
        # far enough to reach max_vel and still brake comfortably: the planned case
        d = max_vel**2 / (2 * max_acc) + max_vel**2 / (2 * -min_acc) + margin + 20.0
        params = {
            "normal.max_acc": max_acc,
            "normal.min_acc": min_acc,
            "max_vel": max_vel,
            "stop_margin": margin,
        }
        gap, hardest = drive_to_stop(params, d, person=person)
        worst.append((abs(gap - margin), params))
        assert abs(gap - margin) <= 0.1, (params, gap)
        assert hardest <= -min_acc + 0.1, (params, hardest)  # a planned stop is a comfortable one
    assert max(w for w, _ in worst) < 0.05


@pytest.mark.parametrize("v0, seen_at", [(8.33, 12.0), (13.89, 25.0), (20.0, 50.0)])
@pytest.mark.parametrize("min_acc", [-0.3, -1.0, -3.0])
def test_a_stop_point_that_appears_late_is_braked_for_as_hard_as_needed_and_no_harder(
    v0, seen_at, min_acc
):
    params = {"normal.min_acc": min_acc, "max_vel": v0}
    gap, hardest = drive_to_stop(params, seen_at, v0=v0)
    need = v0**2 / (2 * (seen_at - 1.0))  # the constant deceleration that ends at the margin
    assert gap == pytest.approx(1.0, abs=0.1)
    assert hardest <= max(-min_acc, need) + 0.2  # just what it takes, not a jump to the cap
    assert hardest <= EMERGENCY_DECEL + 1e-9


def test_emergency_brakes_are_counted_once_per_episode():
    trace = types.SimpleNamespace(
        time_s=[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
        ego_speed_mps=[8.0, 7.9, 7.45, 7.0, 6.9, 6.45, 6.44],
        params=[ParameterSet()] * 7,
    )
    m = metrics.measure(types.SimpleNamespace(trace=trace), "emergency_brakes", {})
    assert (m.value, m.time_s) == (2, 0.2)


# --- real SUMO runs ----------------------------------------------------------------------------


@pytest.mark.parametrize("scenario, to", [("pedestrian", "pedestrian"), ("cone", "obstacle")])
def test_native_runs_brake_no_harder_than_normal_min_acc(run_case, scenario, to):
    # every pedestrian run braked at the 4.5 m/s^2 cap for a step when the walker was first seen
    r = run_case(scenario, "native")
    assert metrics.measure(r, "hardest_decel_mps2", {}).value <= 1.0 + 0.1
    assert metrics.measure(r, "emergency_brakes", {}).value == 0
    assert metrics.measure(r, "stop_gap_m", {"to": to}).value == pytest.approx(1.0, abs=0.1)


@pytest.mark.parametrize(
    "params",
    [
        {"normal.max_acc": 3.0},  # the reported case: it stopped 0.586 m from the pedestrian
        {"normal.max_acc": 3.0, "normal.min_acc": -3.0, "stop_margin": 0.5},
        {"normal.max_acc": 0.3, "normal.min_acc": -0.3, "stop_margin": 10.0},
        {"normal.max_acc": 3.0, "stop_margin": 3.0},
    ],
)
def test_pedestrian_runs_keep_the_margin_and_brake_comfortably_across_the_range(run_case, params):
    r = run_case("pedestrian", "native", params=params)
    margin = params.get("stop_margin", 1.0)
    gap = metrics.measure(r, "min_gap_m", {"to": "pedestrian"}).value
    assert gap >= margin - 0.1
    assert metrics.measure(r, "collisions", {}).value == 0
    stop = metrics.measure(r, "stop_gap_m", {"to": "pedestrian"}).value
    if stop is not None:  # with gentle acceleration the ego may arrive after they have crossed
        assert stop == pytest.approx(margin, abs=0.1)
    if params["normal.max_acc"] > 0.3:
        # (at 0.3 m/s^2 the ego reaches the junction as the walker leaves the crossing, and SUMO's
        # own junction model, not the planner, brakes hard once: left as SUMO's redundancy)
        assert (
            metrics.measure(r, "hardest_decel_mps2", {}).value
            <= -params.get("normal.min_acc", -1.0) + 0.1
        )


def test_an_instructed_pedestrian_run_brakes_within_normal_min_acc(run_case):
    r = run_case("pedestrian", "larger_margin")
    assert metrics.measure(r, "stop_gap_m", {"to": "pedestrian"}).value == pytest.approx(
        3.0, abs=0.1
    )
    assert metrics.measure(r, "hardest_decel_mps2", {}).value <= 1.0 + 0.1
