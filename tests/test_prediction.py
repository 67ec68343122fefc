"""Pedestrian prediction (sim/perception.py predict_crossing), pure geometry: who is about to
walk into the ego's path over a zebra crossing, from position and velocity alone."""

from __future__ import annotations

import pytest

from flexsim.sim.perception import crossings_ahead, predict_crossing
from flexsim.sim.trace import Lane

# the pedestrian scenario's crossing: x = 0, from y = -3.2 to 3.2, 3 m wide; the ego drives east
# in the lane at y = -1.6
CROSSING = Lane(":J_c0_0", ((0.0, -3.2), (0.0, 3.2)), 3.0, "crossing")
EAST = (1.0, 0.0)


def ahead(ego_x: float):
    return crossings_ahead((ego_x, -1.6), EAST, (CROSSING,))


def test_the_path_meets_the_crossing_where_it_crosses_the_lane():
    ((c, along, point),) = ahead(-86.0)
    assert c is CROSSING and along == pytest.approx(86.0) and point == pytest.approx((0.0, -1.6))
    assert ahead(5.0) == ()  # behind the ego


def test_a_walker_heading_for_the_crossing_is_predicted_at_its_near_edge_from_far_away():
    # the scenario at 9.6 s: the walker 10 m east of the crossing on the north sidewalk, walking west
    assert predict_crossing((9.56, 4.8), (-0.9, 0.0), 8.33, ahead(-105.0)) == pytest.approx(103.5)


@pytest.mark.parametrize(
    "person, velocity, why",
    [
        ((9.56, 4.8), (0.9, 0.0), "walking away from it"),
        ((30.0, 4.8), (-0.9, 0.0), "too far from its end"),
        ((9.56, 4.8), (0.0, 0.0), "standing, not at the curb"),
        ((0.0, -5.0), (0.0, -1.0), "past it, walking away on the far side"),
    ],
)
def test_who_is_not_predicted(person, velocity, why):
    assert predict_crossing(person, velocity, 8.33, ahead(-40.0)) is None, why


def test_someone_waiting_at_the_curb_or_on_the_crossing_counts():
    assert predict_crossing((0.5, 4.5), (0.0, 0.0), 8.33, ahead(-40.0)) == pytest.approx(38.5)
    assert predict_crossing((0.2, 2.0), (0.0, -1.0), 8.33, ahead(-40.0)) == pytest.approx(38.5)


def test_the_ego_goes_first_only_when_clear_well_before_they_arrive():
    # 11 m from the curb at 0.9 m/s (12 s); the ego 20 m away at 8.33 m/s is clear in about 3 s
    assert predict_crossing((11.0, 4.8), (-0.9, 0.0), 8.33, ahead(-20.0)) is None
    # at a crawl it would not be clear in time: it yields
    assert predict_crossing((11.0, 4.8), (-0.9, 0.0), 1.0, ahead(-20.0)) == pytest.approx(18.5)


def test_a_person_perception_already_counts_is_kept_at_the_crossing_edge():
    assert predict_crossing(
        (-0.54, -1.1), (0.0, -0.9), 0.0, ahead(-2.9), committed=True
    ) == pytest.approx(1.4)
