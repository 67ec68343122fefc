from __future__ import annotations

import pytest

from flexsim.core import catalog


def test_every_spec_parameter_is_in_the_catalog_with_its_default():
    expected = {
        "use_flag": True,
        "lane_prefer": "NONE",
        "use_opposite_lane": False,
        "lane_change.request": "NONE",
        "stop_margin": 1.0,
        "stop_duration": 2.0,
        "max_vel": 13.89,
        "normal.max_acc": 1.0,
        "normal.min_acc": -1.0,
        "common.safe_distance_margin": 4.0,
        "common.idling_time": 2.0,
    }
    assert {p.name: p.default for p in catalog.PARAMS} == expected


def test_defaults_lie_inside_their_ranges():
    for p in catalog.PARAMS:
        if p.kind == "float":
            assert p.in_range(p.default), p.name
        if p.kind == "enum":
            assert p.default in p.choices


def test_parameter_set_is_immutable_and_checks_names():
    ps = catalog.ParameterSet({"stop_margin": 3.0})
    assert ps["stop_margin"] == 3.0 and catalog.DEFAULTS["stop_margin"] == 1.0
    with pytest.raises(TypeError):
        ps["stop_margin"] = 2.0  # type: ignore[index]
    with pytest.raises(KeyError, match="did you mean 'stop_margin'"):
        catalog.ParameterSet({"stop_margn": 3.0})


def test_markdown_table_lists_every_parameter():
    table = catalog.markdown_table()
    for p in catalog.PARAMS:
        assert f"| {p.name} |" in table
