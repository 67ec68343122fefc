"""The Autoware export under faults and hostile input (issue 12): the generated script run against
a fake ``ros2`` on PATH that fails, hangs, or is interrupted, with program file names and values
chosen to break it; every script is also checked by shellcheck.

What must hold: no text of the user's ever becomes a command; every value applied is restored, or
the script says loudly, with the exact command, what is not, and exits 3.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_autoware import PARAM_SET, VS, act, every_action

from flexsim import cli
from flexsim.autoware import export as autoware
from flexsim.autoware import mapping, render
from flexsim.core import catalog


def examples(n: int) -> int:
    """Examples per property: ``FLEXSIM_FUZZ_SCALE=10`` runs ten times as many (a longer campaign)."""
    return n * int(os.environ.get("FLEXSIM_FUZZ_SCALE", "1"))


needs_bash = pytest.mark.skipif(
    shutil.which("bash") is None or shutil.which("timeout") is None, reason="needs bash and timeout"
)
needs_shellcheck = pytest.mark.skipif(shutil.which("shellcheck") is None, reason="needs shellcheck")


def setup(fake_ros2, tmp_path: Path, script_text: str, **env_extra: str) -> tuple[Path, dict, Path]:
    script = tmp_path / "apply.sh"
    script.write_text(script_text)
    return script, fake_ros2.prepare(**{"FLEXSIM_ROS2_TIMEOUT": "1", **env_extra}), fake_ros2.log


def run(fake_ros2, tmp_path: Path, script_text: str, **env_extra: str):
    script, env, _ = setup(fake_ros2, tmp_path, script_text, **env_extra)
    r = subprocess.run(
        ["bash", str(script)],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
        stdin=subprocess.DEVNULL,
        cwd=tmp_path,
        check=False,
    )
    return r, fake_ros2.calls()


def shellcheck(text: str, tmp_path: Path) -> str:
    f = tmp_path / "check.sh"
    f.write_text(text)
    r = subprocess.run(
        ["shellcheck", "-s", "bash", str(f)], capture_output=True, text=True, check=False
    )
    return r.stdout + r.stderr if r.returncode else ""


# --- shellcheck --------------------------------------------------------------------------------


@needs_shellcheck
@pytest.mark.parametrize("version", mapping.VERSIONS)
def test_every_generated_script_is_shellcheck_clean(version, tmp_path):
    actions = every_action()
    for a in actions:
        assert shellcheck(render.render_sh(autoware.export((a,), version)), tmp_path) == "", a
    one_per_param = list({a.paramSelect: a for a in actions}.values())
    whole = render.render_sh(autoware.export(tuple(one_per_param), version, source="all.yaml"))
    assert shellcheck(whole, tmp_path) == ""


# --- hostile names and values ------------------------------------------------------------------


@needs_bash
def test_a_file_name_with_a_newline_never_becomes_a_command(fake_ros2, tmp_path):
    # the reported case: 'prog\ntouch INJECTED\n#.yaml' created the file when the script ran
    name = "prog\ntouch INJECTED\n#.yaml"
    text = render.render_sh(autoware.export((act("max_vel", 5.0, timer=0.1),), source=name))
    assert "\ntouch INJECTED" not in text and "prog\\ntouch INJECTED\\n#.yaml" in text
    r, _ = run(fake_ros2, tmp_path, text)
    assert r.returncode == 0, r.stderr
    assert not (tmp_path / "INJECTED").exists()


def test_the_cli_refuses_a_current_value_outside_the_catalog_range(tmp_path, capsys):
    f = tmp_path / "p.yaml"
    f.write_text(
        "moduleSelect: planning\nnodeSelect: velocity_smoother\nparamSelect: max_vel\n"
        "configAction: -1.0\nconfigMode: add\ntimer: 5\n"
    )
    for bad in ("max_vel=99", "max_vel=-1", "max_vel=1e308", "normal.min_acc=3"):
        assert cli.main(["autoware", str(f), "--format", "sh", "--current", bad]) == 2
        err = capsys.readouterr().err
        assert "outside the catalog range" in err and len(err.strip().splitlines()) == 1
    with pytest.raises(Exception, match="outside the catalog range"):
        autoware.export((act("max_vel", -1.0, "add"),), current={"max_vel": 99.0})


NAMES = st.text(
    alphabet=st.characters(codec="utf-8", exclude_characters="\x00"), min_size=1, max_size=40
)


LIVE = [n for n, v in PARAM_SET.items() if v["0.39"][2] == "live"]  # set and restored by ros2 alone


@needs_bash
@settings(
    max_examples=examples(25),
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(name=NAMES, data=st.data(), timer=st.floats(min_value=0.05, max_value=0.3))
def test_property_any_file_name_and_value_apply_and_restore_exactly(
    fake_ros2, tmp_path, name, data, timer
):
    param = data.draw(st.sampled_from(LIVE), label="param")
    p = catalog.BY_NAME[param]
    value = data.draw(st.floats(min_value=float(p.low), max_value=float(p.high)), label="value")
    for f in tmp_path.iterdir():
        if f.is_file():
            f.unlink()
    text = render.render_sh(autoware.export((act(param, value, timer=timer),), source=name))
    r, log = run(fake_ros2, tmp_path, text)
    assert r.returncode == 0, r.stderr
    node, real, _ = PARAM_SET[param]["0.39"]
    sets = [line for line in log if line.startswith("param set")]
    assert sets == [
        f"param set {node} {real} {autoware.ros_value(value)}",
        f"param set {node} {real} 4.17",
    ]
    assert sorted(f.name for f in tmp_path.iterdir()) == [
        "apply.sh",
        "bin",
        "ros2.log",
    ]  # nothing made


@settings(max_examples=examples(100), deadline=None)
@given(
    param=st.sampled_from(sorted(catalog.BY_NAME)),
    raw=st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.text(max_size=30)),
)
def test_property_current_values_are_in_range_or_refused_in_one_line(param, raw):
    from flexsim.cli.autoware import parse_current
    from flexsim.core.errors import UserError

    p = catalog.BY_NAME[param]
    try:
        got = parse_current([f"{param}={raw}"])
    except UserError as exc:
        assert "\n" not in str(exc) and len(str(exc)) < 300
        return
    assert p.kind == "float" and float(p.low) <= got[param] <= float(p.high)


# --- a restore that fails, hangs or is interrupted ---------------------------------------------


def _not_restored(r, value: str = "4.17") -> None:
    assert r.returncode == 3, (r.returncode, r.stderr)
    assert "STEP 1 (max_vel) IS NOT RESTORED" in r.stderr
    assert (
        f"  ros2 param set {VS} max_vel {value}\n" in r.stderr
    )  # the exact command, value as read
    assert "NOT EVERYTHING WAS RESTORED (exit 3)" in r.stderr


@needs_bash
def test_a_final_restore_that_fails_is_retried_then_reported_loudly_with_exit_3(
    fake_ros2, tmp_path
):
    r, log = run(
        fake_ros2,
        tmp_path,
        render.render_sh(autoware.export((act("max_vel", 5.0, timer=0.1),))),
        FAIL_VALUE="4.17",
    )
    _not_restored(r)
    assert [line for line in log if line.startswith("param set")].count(
        f"param set {VS} max_vel 4.17"
    ) == 3
    assert "attempt 1 of 3" in r.stderr and "every step restored" not in r.stderr


@needs_bash
def test_a_final_restore_that_hangs_times_out_and_is_reported(fake_ros2, tmp_path):
    t0 = time.monotonic()
    r, _ = run(
        fake_ros2,
        tmp_path,
        render.render_sh(autoware.export((act("max_vel", 5.0, timer=0.1),))),
        HANG_VALUE="4.17",
    )
    _not_restored(r)
    assert time.monotonic() - t0 < 60  # bounded by FLEXSIM_ROS2_TIMEOUT x retries, not by ros2


@needs_bash
def test_a_restore_that_fails_once_is_retried_and_succeeds(fake_ros2, tmp_path):
    # the fake fails the first restore only (a flaky link): the retry restores, exit 0
    flaky = fake_ros2.script.replace(
        '[ "$5" = "${FAIL_VALUE:-}" ]',
        '[ "$5" = "${FAIL_VALUE:-}" ] && [ ! -e "$ROS2_LOG.once" ] && touch "$ROS2_LOG.once"',
    )
    script, env, _log = setup(
        fake_ros2,
        tmp_path,
        render.render_sh(autoware.export((act("max_vel", 5.0, timer=0.1),))),
        FAIL_VALUE="4.17",
    )
    fake_ros2.install(flaky)
    r = subprocess.run(
        ["bash", str(script)],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
        stdin=subprocess.DEVNULL,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    assert "attempt 1 of 3" in r.stderr and "every step restored" in r.stderr


def _start(fake_ros2, tmp_path: Path, text: str, **env_extra: str):
    script, env, log = setup(fake_ros2, tmp_path, text, **env_extra)
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        # the script is to meet Ctrl-C as from a terminal. A test run started in the background
        # of a script inherits SIGINT ignored, its children too, and bash cannot trap a signal
        # ignored on entry (the script then holds its full timer and exits 0: seen in a
        # fresh-clone CI run); handled here, it is at its default after the child's exec
        signal.signal(signal.SIGINT, signal.default_int_handler)
    p = subprocess.Popen(
        ["bash", str(script)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        stdin=subprocess.DEVNULL,
        start_new_session=True,
    )
    return p, log


def _wait_for(log: Path, needle: str, count: int = 1, timeout: float = 30.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if log.read_text().count(needle) >= count:
            time.sleep(0.2)
            return
        time.sleep(0.05)
    raise AssertionError(f"{needle!r} not seen {count}x in {log.read_text()!r}")


def _wait_for_sleep(group: int, timeout: float = 30.0) -> None:
    """Until a `sleep` of the process group runs: the script is in its hold, the moment the test
    means to interrupt (the read-back is logged before the fake `ros2` has exited)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                head, _, rest = stat.read_text().rpartition(")")
            except OSError:
                continue  # the process ended while we looked
            if head.endswith("(sleep") and int(rest.split()[2]) == group:
                return
        time.sleep(0.05)
    raise AssertionError(f"no sleep of process group {group} within {timeout} s")


@needs_bash
def test_ctrl_c_during_the_hold_restores_and_exits_130(fake_ros2, tmp_path):
    p, log = _start(
        fake_ros2, tmp_path, render.render_sh(autoware.export((act("max_vel", 5.0, timer=30),)))
    )
    _wait_for(log, f"param get {VS} max_vel", 2)  # applied and read back
    _wait_for_sleep(p.pid)  # now holding
    os.killpg(p.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole foreground group
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert f"param set {VS} max_vel 4.17" in log.read_text()


@needs_bash
def test_ctrl_c_during_the_final_restore_retries_then_a_second_one_reports_it(fake_ros2, tmp_path):
    p, log = _start(
        fake_ros2,
        tmp_path,
        render.render_sh(autoware.export((act("max_vel", 5.0, timer=0.1),))),
        HANG_VALUE="4.17",
        FLEXSIM_ROS2_TIMEOUT="30",
    )
    needle = f"param set {VS} max_vel 4.17"
    _wait_for(log, needle, 1)
    os.killpg(p.pid, signal.SIGINT)  # the first Ctrl-C: the restore is tried again on the way out
    _wait_for(log, needle, 2)
    os.killpg(p.pid, signal.SIGINT)  # the second: it is given up, loudly
    out, err = p.communicate(timeout=60)
    _not_restored(subprocess.CompletedProcess(p.args, p.returncode, out, err))
