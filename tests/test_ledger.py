"""The override ledger, pure: backup, apply, supersede, roll back on simulation time."""

from __future__ import annotations

from flexsim.core import autoir
from flexsim.core.catalog import ParameterSet
from flexsim.core.ledger import Ledger


def action(param, value, timer=10.0, mode="set"):
    return autoir.action(param, value, mode=mode, timer=timer)


def test_apply_backs_up_and_rolls_back_when_the_timer_ends():
    led = Ledger()
    led, ev = led.apply(action("stop_margin", 3.0, timer=5), now_s=2.0)
    assert led.effective["stop_margin"] == 3.0
    assert [e.kind for e in ev] == ["applied"] and ev[0].data == {
        "old": 1.0,
        "new": 3.0,
        "backup": 1.0,
        "until_s": 7.0,
    }
    led2, ev = led.expire(6.9)
    assert ev == [] and led2.effective["stop_margin"] == 3.0
    led3, ev = led.expire(7.0)
    assert [e.kind for e in ev] == ["rolled_back"] and led3.effective["stop_margin"] == 1.0


def test_newer_override_supersedes_and_restores_to_the_value_before_the_first():
    led = Ledger(ParameterSet({"max_vel": 10.0}))
    led, _ = led.apply(action("max_vel", 8.0, timer=10), 0.0)
    led, ev = led.apply(action("max_vel", 5.0, timer=3), 4.0)
    assert [e.kind for e in ev] == ["superseded", "applied"]
    assert led.effective["max_vel"] == 5.0 and led.active["max_vel"].backup == 10.0
    led, ev = led.expire(7.0)  # the newer timer decides
    assert led.effective["max_vel"] == 10.0 and ev[0].data["new"] == 10.0


def test_add_mode_is_relative_to_the_effective_value_and_clamped():
    led = Ledger()
    led, _ = led.apply(action("max_vel", -5.0, mode="add"), 0.0)
    assert abs(led.effective["max_vel"] - 8.89) < 1e-9
    led, _ = led.apply(action("max_vel", -20.0, mode="add"), 1.0)
    assert led.effective["max_vel"] == 0.0


def test_restore_all_and_release():
    led = Ledger()
    led, _ = led.apply(action("use_flag", False), 0.0)
    led, _ = led.apply(action("lane_change.request", "LEFT"), 0.0)
    led, ev = led.release("lane_change.request", 1.0, "lane change done")
    assert ev[0].data["why"] == "lane change done" and "lane_change.request" not in led.active
    led, ev = led.restore_all(2.0)
    assert led.effective == ParameterSet() and [e.param for e in ev] == ["use_flag"]
