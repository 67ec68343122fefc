"""The step loop: one run of one scenario case, from SUMO start to a typed end.

Each step, in this fixed order:

1. perceive: read SUMO into a VehicleStatus (and a Percept for the planner);
2. submit: programs due at this time become pending (or, unvalidated, are applied at once);
3. validate: pending actions are matched against their rules and activated when safe;
4. expire: overrides whose timer has ended are rolled back;
5. plan: the planner acts on the *effective* parameters;
6. actuate and advance SUMO by one step;
7. record: append the step to the trace.

Simulation time is the only clock. Whatever happens (an error included), every parameter is
restored to its pre-run value at the end, and the result says so.
"""

from __future__ import annotations

import dataclasses
import gc
import os
import tempfile
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

from flexsim.ads.planner import Command, Memory, plan
from flexsim.core.catalog import ParameterSet, Value
from flexsim.core.errors import UserError
from flexsim.core.events import Event
from flexsim.core.ledger import Ledger
from flexsim.core.status import LightState, TrafficLight, VehicleStatus
from flexsim.core.submission import Submission
from flexsim.harness import metrics
from flexsim.harness.scenario import Case, Scenario
from flexsim.sim import fcd as fcd_reader
from flexsim.sim import perception, sumo_outputs
from flexsim.sim.session import STEP_S, Session
from flexsim.sim.trace import Trace
from flexsim.sim.world import World


class Termination(str, Enum):
    COMPLETED = "COMPLETED"  # the ego reached the end of its route
    TIME_LIMIT = "TIME_LIMIT"  # the duration ran out
    COLLISION = "COLLISION"  # the ego collided
    TELEPORTED = "TELEPORTED"  # SUMO teleported a vehicle (a jam it could not resolve)
    ERROR = "ERROR"  # the run failed; parameters were restored all the same
    INTERRUPTED = (
        "INTERRUPTED"  # the user stopped it (Ctrl-C); restored, and reported as far as it got
    )


# Called every step after perception; returns programs to submit now (the interactive mode and
# tests use it). It may raise: the run then ends with ERROR and still restores every parameter.
StepHook = Callable[[VehicleStatus], Sequence[Submission]]


@dataclass
class RunResult:
    scenario: str
    case: str
    seed: int
    net_file: Path
    ego: str
    termination: Termination = Termination.TIME_LIMIT
    steps: int = 0
    wall_s: float = 0.0  # the step loop alone
    cpu_s: float = 0.0  # this process's CPU time in it (a benchmark on a shared machine reads it)
    trace: Trace | None = None
    events: list[Event] = field(default_factory=list)
    collisions: list[dict[str, Any]] = field(default_factory=list)
    teleports: list[dict[str, Any]] = field(default_factory=list)
    red_light_runs: list[dict[str, Any]] = field(default_factory=list)
    params_start: dict[str, Value] = field(default_factory=dict)
    params_end: dict[str, Value] = field(default_factory=dict)
    error: str | None = None
    validator_s: list[float] = field(default_factory=list)  # wall time of each validation round
    translation_s: list[float] = field(
        default_factory=list
    )  # wall time of each sentence translated
    ssm: dict[str, Any] | None = None  # SUMO's SSM device for the ego (flexsim.sim.sumo_outputs)
    tripinfo: dict[str, Any] | None = None  # SUMO's trip info for the ego

    @property
    def params_restored(self) -> bool:
        """Every parameter ended the run at its pre-run value, no override left active."""
        return (
            self.params_start == self.params_end
            and bool(self.events)
            and self.events[-1].data.get("restored", False)
        )


def run(
    scenario: Scenario,
    case: Case,
    *,
    submissions: Sequence[Submission] = (),
    duration_s: float | None = None,
    seed: int | None = None,
    params: dict[str, Value] | None = None,
    validator: Any = "auto",
    on_step: StepHook | None = None,
    speech: Any = None,
    on_event: Callable[[Event], None] | None = None,
    fcd: Path | None = None,
    collision_file: Path | None = None,
    ssm_file: Path | None = None,
    tripinfo_file: Path | None = None,
    record_all: bool = False,
    gui: Any = None,
    sumo_options: Sequence[str] = (),
) -> RunResult:
    """Run ``case`` of ``scenario`` headless and return everything it produced.

    ``submissions`` come on top of the case's own. ``validator`` (a
    :class:`flexsim.rules.validator.Validator`) gates every program; ``"auto"`` is the shipped rule base
    unless the case says ``validate: false``; ``None`` applies programs at their submission time
    without validation (the rule-base sweeps and the planner's own tests need exactly that).
    ``ssm_file``/``tripinfo_file``: SUMO's SSM device (TTC, DRAC, PET) and trip info for the ego.
    ``record_all``: keep every road user of the network for a recording (``trace.road_users``,
    from SUMO's FCD output, read after the run); the ego perceives what is around it only either
    way, at a cost that does not grow with the network. ``gui``: a :class:`flexsim.sim.gui.Gui` to run in sumo-gui and show the events.
    ``sumo_options``: more SUMO options (e.g. ``--load-state`` for a benchmark's warm start).
    """
    if validator == "auto":
        from flexsim.rules.validator import Validator

        validator = Validator.default() if case.validate else None
    seed = scenario.seed if seed is None else seed
    duration = duration_s or case.duration_s or scenario.duration_s
    ego = scenario.ego
    net = scenario.net(case.variant)
    baseline = ParameterSet({**case.params, **(params or {})})
    result = RunResult(
        scenario.name, case.name, seed, net, scenario.ego, params_start=baseline.as_dict()
    )
    trace = Trace(scenario.name, case.name, scenario.ego)
    result.trace = trace
    pending = sorted([*case.submissions, *submissions], key=lambda s: s.at_s)
    ledger = Ledger(baseline)
    extra: list[str] = []
    inputs = scenario.run_inputs()
    if fcd:
        extra += ["--fcd-output", str(fcd), "--fcd-output.geo", "false"]
    network_fcd = tmp_fcd = None
    if record_all:
        # the whole network for the recording comes from SUMO's own FCD output (the user's
        # --fcd file when there is one), not from perception: the ego's perception stays bounded
        if fcd:
            network_fcd = fcd
        else:
            fd, name = tempfile.mkstemp(prefix="flexsim-fcd-", suffix=".xml")
            os.close(fd)
            network_fcd = tmp_fcd = Path(name)
            # an ego flexsim adds departs at a known time (without a .sumocfg, whose begin we do
            # not know here): the warm-up before it is not written
            known = inputs.ego_route is not None and inputs.config is None
            extra += fcd_reader.options(tmp_fcd, inputs.ego_route.depart_s if known else None)
    if collision_file:
        extra += ["--collision-output", str(collision_file)]
    tmp_ssm = None
    if ssm_file is None and any(e.metric in metrics.SSM_METRICS for e in case.expect):
        # the case judges SUMO's own safety measures: the device is on for it
        fd, name = tempfile.mkstemp(prefix="flexsim-ssm-", suffix=".xml")
        os.close(fd)
        ssm_file = tmp_ssm = Path(name)
    if ssm_file:
        extra += sumo_outputs.ssm_options(ego, ssm_file)
    if tripinfo_file:
        extra += sumo_outputs.tripinfo_options(ego, tripinfo_file)
    extra += list(sumo_options)
    now = 0.0
    world: World | None = None

    def emit(events: Sequence[Event]) -> None:
        trace.events.extend(events)
        if on_event is not None:
            for e in events:
                on_event(e)

    if any(s.said is not None and s.translation is None for s in pending):
        if speech is None:
            raise ValueError(
                "spoken instructions need a translator: pass speech= (the caller picks it)"
            )
        speech.load()  # the translator's index, before the clock starts
    t0 = time.perf_counter()  # reset below once SUMO is up: wall_s is the step loop alone
    c0 = time.process_time()
    try:
        with Session(
            net,
            inputs.routes,
            seed=seed,
            extra=extra,
            config=inputs.config,
            additional=inputs.additional,
            gui=gui,
        ) as traci:
            world = World(
                traci,
                scenario.ego,
                net,
                ego_route=inputs.ego_route,
                wait_until_s=duration if scenario.sumo is not None else None,
                record_network=record_all,
            )
            if gui is not None:
                gui.attach(traci, scenario.ego)
            if world.begin_s:  # a .sumocfg beginning later: instruction times count from its begin
                pending = [dataclasses.replace(s, at_s=s.at_s + world.begin_s) for s in pending]
            trace.lanes = world.road.lanes
            trace.ego_length_m, trace.ego_width_m = world.ego_length_m, world.ego_width_m
            prev: Command | None = None
            mem = Memory()
            stopped_since: float | None = None
            last_light: tuple[str, TrafficLight] | None = None  # edge it was seen from, the light
            last_edge = ""
            note: str | None = None
            # the loop makes short-lived objects only; a full collection would walk every
            # long-lived one (the network, the translator's index) again and again. No collection
            # first: it cost 30-110 ms a run (a sweep point's whole simulation: ~0.1 s), and
            # whatever garbage is frozen here is collected after the run's unfreeze.
            gc.freeze()
            t0, c0 = time.perf_counter(), time.process_time()
            while True:
                now = world.time_s()
                if now >= world.begin_s + duration - 1e-9:
                    result.termination = Termination.TIME_LIMIT
                    break
                if not world.ego_present():
                    result.termination = Termination.COMPLETED
                    break
                # 1. perceive
                percept, actors = world.perceive(now, stopped_since)
                status = percept.status
                if status.speed_mps < perception.STOPPED_BELOW_MPS:
                    stopped_since = now if stopped_since is None else stopped_since
                else:
                    stopped_since = None
                # 2. submit what is due
                due = []
                if pending and pending[0].at_s <= now + 1e-9:  # sorted by time: due come first
                    due = [s for s in pending if s.at_s <= now + 1e-9]
                    pending = [s for s in pending if s.at_s > now + 1e-9]
                if on_step is not None:
                    due += list(on_step(status))
                for sub in due:
                    if sub.said is not None and sub.translation is None:
                        if speech is None:
                            raise ValueError(
                                "a spoken instruction needs a translator: pass speech="
                            )
                        t_said = time.perf_counter()
                        sub = speech.translate(sub, status)
                        result.translation_s.append(time.perf_counter() - t_said)
                    if sub.said is not None:
                        emit([_translated(now, sub)])
                        if not sub.program:
                            continue
                    if validator is None:
                        emit(
                            [
                                Event(
                                    now,
                                    "received",
                                    None,
                                    f"{sub.source}: "
                                    + "; ".join(a.describe() for a in sub.program),
                                    {"source": sub.source, "validated": False},
                                )
                            ]
                        )
                        for action in sub.program:
                            ledger, evs = ledger.apply(action, now)
                            emit(evs)
                    else:
                        validator, evs = validator.submit(sub.program, now, source=sub.source)
                        emit(evs)
                # 3. validate
                if validator is not None:
                    t_rule = time.perf_counter()
                    validator, ledger, evs = validator.step(status, ledger)
                    result.validator_s.append(time.perf_counter() - t_rule)
                    if evs:  # nothing to say nearly every step
                        emit(evs)
                # 4. expire
                ledger, evs = ledger.expire(now)
                if evs:
                    emit(evs)
                # 5. plan
                params = ledger.effective
                cmd, mem = plan(percept, params, mem, STEP_S)
                if cmd.request_done:
                    ledger, evs = ledger.release("lane_change.request", now, "lane change done")
                    emit(evs)
                if cmd.note is not None and cmd.note != note:  # said once, not on every edge again
                    emit([Event(now, "yielded", cmd.note.split(" ", 1)[0], cmd.note)])
                    note = cmd.note
                # 6. actuate
                world.act(cmd, prev, percept)
                prev = cmd
                # red-light runs: SUMO does not report them; read the light as the ego enters
                # the junction
                if status.traffic_light is not None and not percept.edge.startswith(":"):
                    last_light = (percept.edge, status.traffic_light)
                if _ran_red(last_light, last_edge, percept.edge):
                    result.red_light_runs.append({"time_s": now, "from_edge": last_edge})
                last_edge = percept.edge
                # 7. record (before stepping: the row shows what the planner saw and did)
                trace.append_step(
                    now, percept, params, actors, world.light_states(), cmd.constraint
                )
                if gui is not None:
                    gui.step(now, percept, trace.events)
                # 8. advance SUMO
                step = world.advance()
                result.steps += 1
                if step.collisions:  # the earlier ones were checked as they came
                    result.collisions += step.collisions
                    if any(ego in (c["collider"], c["victim"]) for c in step.collisions):
                        result.termination = Termination.COLLISION
                        break
                if step.teleports:
                    result.teleports += step.teleports
                    result.termination = Termination.TELEPORTED
                    break
            if record_all:
                world.read_type_sizes()  # types loaded during the run
            if gui is not None:
                gui.detach()  # its screenshot needs the simulation still open
    except UserError:
        raise  # the user's input (an ego id, an edge) is wrong: one line for them, no run to report
    except KeyboardInterrupt:  # Ctrl-C: a stop the user asked for, not a failure; still restored
        result.termination = Termination.INTERRUPTED
    except Exception as exc:  # noqa: BLE001 - any failure: keep the reason, restore, report
        result.termination = Termination.ERROR
        result.error = f"{type(exc).__name__}: {exc}"
        emit(
            [
                Event(
                    now,
                    "failed",
                    None,
                    "run failed: " + result.error,
                    {"traceback": traceback.format_exc()},
                )
            ]
        )
    finally:
        gc.unfreeze()
        if ssm_file and ssm_file.exists():  # written by SUMO when the session closed
            result.ssm = sumo_outputs.read_ssm(ssm_file, ego)
            if tmp_ssm is not None:
                tmp_ssm.unlink(missing_ok=True)
        if tripinfo_file and tripinfo_file.exists():
            result.tripinfo = sumo_outputs.read_tripinfo(tripinfo_file, ego)
        if network_fcd is not None:
            _read_network(trace, network_fcd, ego, world)
            if tmp_fcd is not None:
                tmp_fcd.unlink(missing_ok=True)
        if validator is not None:
            validator, evs = validator.finish(now)
            emit(evs)
        emit(
            [
                Event(
                    now,
                    "expired",
                    None,
                    f"{s.source}: due at t={s.at_s:g}s, never submitted: the run ended at t={now:g}s",
                    {"source": s.source, "at_s": s.at_s},
                )
                for s in pending
            ]
        )
        ledger, evs = ledger.restore_all(now)
        emit(evs)
        result.params_end = ledger.effective.as_dict()
        ok = not ledger.active and result.params_end == result.params_start
        emit(
            [
                Event(
                    now,
                    "restored",
                    None,
                    "every parameter is back to its pre-run value"
                    if ok
                    else "PARAMETERS NOT RESTORED",
                    {"restored": ok},
                )
            ]
        )
        result.wall_s = time.perf_counter() - t0
        result.cpu_s = time.process_time() - c0
        result.events = list(trace.events)  # emitted in time order
    return result


def _read_network(trace: Trace, path: Path, ego: str, world: World | None) -> None:
    """Every road user of the network at the trace's steps, from SUMO's FCD file (complete once
    SUMO has closed). A file SUMO could not finish (the run died) is noted for the recording,
    which then shows the road users the ego perceived."""
    if not trace.time_s or not path.exists():
        return
    import xml.etree.ElementTree as ET

    sizes = world.type_sizes if world is not None else {}
    try:
        trace.road_users = fcd_reader.read(path, trace.time_s, ego, sizes)
    except (OSError, ET.ParseError, ValueError) as exc:
        trace.record_note = (
            f"recorder: SUMO's FCD output is unreadable ({exc}); recorded the road users the "
            "ego perceived only"
        )


def _ran_red(last_light: tuple[str, TrafficLight] | None, last_edge: str, edge: str) -> bool:
    """Entering a junction from the edge where the light ahead, close by, showed red."""
    if last_light is None or not edge.startswith(":") or last_edge.startswith(":"):
        return False
    seen_from, light = last_light
    return seen_from == last_edge and light.state is LightState.RED and light.distance_m < 15.0


def _translated(now: float, sub: Submission) -> Event:
    """What the translator made of a sentence, as the event that opens its story in the log."""
    r = sub.translation
    ms = r.timings_ms.get("total") if r is not None else None
    reason = (r.reason if r is not None else None) or ""
    if sub.program:
        # what was understood, and what of the sentence was left (an unsupported half)
        what = "understood: " + "; ".join(a.describe() for a in sub.program)
        what += f" ({reason})" if reason else ""
    elif r is not None and not r.relevant:
        what = "not a driving instruction, nothing changes" + (f" ({reason})" if reason else "")
    elif reason.startswith("not understood"):
        # a request the words did not license: nothing is done, and the reason says what was
        # missing ("which way should max_vel go?") so the passenger can say it again
        what = f"not understood, nothing changes: {reason.removeprefix('not understood:').strip()}"
    else:
        what = f"understood, but not something this vehicle can be told: {reason or 'no program'}"
    data = {
        "said": sub.said,
        "source": sub.source,
        "relevant": getattr(r, "relevant", None),
        "reason": getattr(r, "reason", None),
        "latency_ms": ms,
        "program": [a.to_dict() for a in sub.program],
    }
    return Event(now, "translated", None, f'"{sub.said}" -> {what}', data)
