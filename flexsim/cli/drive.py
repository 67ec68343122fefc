"""``flexsim drive``: a person at a terminal talks to the car while the scenario runs.

The simulation runs at a chosen speed (real time by default); every line typed is said at the
simulation time it arrives, translated, validated and executed like any instruction. A line
``@SECONDS text`` is said at that simulation time instead, so a script (or a test) can drive a
session through standard input. At the end of input the scenario runs on to its end.

On a terminal the run is a live panel (rich Live): the clock, speed, motion state and why, what is
ahead with distances, every active override with its time left, every pending instruction with
its validation window, the line being typed; the latest events below it. Piped, it prints one
line per event. Either way the outcomes follow at the end. Ctrl-C stops the run at the next step:
parameters are restored and ``--summary`` / ``--rrd`` are still written (exit 130).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import queue
import re
import signal
import sys
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, TextIO

from rich.console import Console, Group
from rich.live import Live
from rich.markup import escape
from rich.panel import Panel
from rich.table import Table
from rich.text import Text

from flexsim.cli.run import _out, check_outputs, make_validator, outcomes_table, speech_from
from flexsim.core import catalog, limits
from flexsim.core.errors import UserError
from flexsim.core.events import Event
from flexsim.core.status import Motion, VehicleStatus
from flexsim.core.submission import Submission
from flexsim.harness import scenario, summary
from flexsim.harness.loop import run as run_case
from flexsim.translate.speech import said, said_all

SCHEDULED = re.compile(r"^@\s*(\d+(?:\.\d+)?)\s*s?\s+(.+)$")
STYLE = {
    "translated": "bold cyan",
    "applied": "bold green",
    "rolled_back": "yellow",
    "blocked": "magenta",
    "expired": "red",
    "refused": "red",
    "restored": "dim",
    "superseded": "yellow",
    "failed": "bold red",
}
EVENT_ROWS = 6  # events kept under the panel


class Typist:
    """Lines from a stream, read on a thread so the simulation never waits for a person.

    On a terminal the keys are read one by one with echo off (the panel shows the line being
    typed, so the live display and the typing never overwrite each other)."""

    def __init__(self, stream: TextIO, keys: bool = False) -> None:
        self.lines: queue.Queue[str] = queue.Queue()
        self.done = threading.Event()
        self.typing = ""
        threading.Thread(
            target=self._keys if keys else self._read, args=(stream,), daemon=True
        ).start()

    def _read(self, stream: TextIO) -> None:
        for line in stream:
            if line.strip():
                self.lines.put(line.strip())
        self.done.set()

    def _keys(self, stream: TextIO) -> None:
        fd = stream.fileno()
        while True:
            try:
                ch = os.read(fd, 1).decode("utf-8", "replace")
            except OSError:
                break
            if ch in ("", "\x04"):  # end of input / Ctrl-D
                break
            if ch in ("\r", "\n"):
                if self.typing.strip():
                    self.lines.put(self.typing.strip())
                self.typing = ""
            elif ch in ("\x7f", "\b"):
                self.typing = self.typing[:-1]
            elif ch == "\x15":  # Ctrl-U
                self.typing = ""
            elif ch.isprintable():
                self.typing += ch
        self.done.set()

    def take(self) -> list[str]:
        out = []
        while True:
            try:
                out.append(self.lines.get_nowait())
            except queue.Empty:
                return out


@dataclass
class Board:
    """What the panel shows, folded from the step snapshots and the events (pure bookkeeping)."""

    title: str
    speed: float
    status: VehicleStatus | None = None
    prev_speed: float = 0.0
    overrides: dict[str, dict[str, Any]] = field(default_factory=dict)  # param -> value, until
    pending: dict[str, dict[str, Any]] = field(default_factory=dict)  # param -> action, window, why
    events: list[Event] = field(default_factory=list)

    def see(self, s: VehicleStatus) -> None:
        self.prev_speed = self.status.speed_mps if self.status else s.speed_mps
        self.status = s

    def hear(self, e: Event) -> None:
        self.events.append(e)
        p = e.param
        if e.kind == "received" and p and "action" in e.data:
            self.pending[p] = {
                "what": _action_text(e.data["action"]),
                "until": e.data.get("window_until_s"),
                "source": e.data.get("source") or "",
                "why": "validating",
            }
        elif e.kind == "blocked" and p in self.pending:
            self.pending[p]["why"] = e.text.split(": ", 1)[-1]
        elif e.kind in ("expired", "refused") and p:
            self.pending.pop(p, None)
        elif e.kind == "applied" and p:
            self.pending.pop(p, None)
            self.overrides[p] = {
                "value": e.data.get("new"),
                "until": e.data.get("until_s"),
                "backup": e.data.get("backup"),
            }
        elif e.kind == "rolled_back" and p:
            self.overrides.pop(p, None)

    # --- rendering ------------------------------------------------------------------------------

    def render(self, typing: str = "", typing_open: bool = True) -> Group:
        s = self.status
        t = Table.grid(padding=(0, 1))
        t.add_column(style="bold", no_wrap=True)
        t.add_column()
        if s is None:
            t.add_row("", "starting SUMO ...")
        else:
            t.add_row(
                "time",
                f"{s.time_s:6.1f} s   at {self.speed:g}x" if self.speed else f"{s.time_s:6.1f} s",
            )
            t.add_row("speed", f"{s.speed_mps:5.2f} m/s  ({s.speed_mps * 3.6:3.0f} km/h)")
            t.add_row("motion", self._motion(s))
            t.add_row(
                "lane",
                f"index {s.lane_index} of {s.lane_count} lanes (0 = rightmost)"
                + ("  [yellow]in a junction[/]" if s.in_junction else ""),
            )
            ahead = self._ahead(s)
            t.add_row("ahead", ahead[0] if ahead else "[dim]nothing perceived[/]")
            for line in ahead[1:]:
                t.add_row("", line)
            now = s.time_s
            if self.overrides:
                for i, (p, o) in enumerate(sorted(self.overrides.items())):
                    left = "" if o["until"] is None else f"{max(0.0, o['until'] - now):5.1f} s left"
                    t.add_row(
                        "override" if i == 0 else "",
                        f"[green]{escape(p)} = {escape(_fmt(p, o['value']))}[/]  {left}"
                        f"  [dim](back to {escape(_fmt(p, o['backup']))})[/]",
                    )
            else:
                t.add_row("override", "[dim]none: the native ADS[/]")
            for i, (p, w) in enumerate(sorted(self.pending.items())):
                left = (
                    "" if w["until"] is None else f"window {max(0.0, w['until'] - now):4.1f} s left"
                )
                t.add_row("pending" if i == 0 else "", f"[magenta]{escape(w['what'])}[/]  {left}")
                t.add_row("", f"[dim]{escape(w['why'])}[/]")
        prompt = (
            Text.assemble(("say> ", "bold"), (typing, ""), ("_", "blink"))
            if typing_open
            else Text("input closed; running to the end (Ctrl-C stops)", style="dim")
        )
        panel = Panel(
            Group(t, prompt),
            title=f"[bold]flexsim drive[/] {escape(self.title)}",
            subtitle="Enter: say it  @S text: say it at S  Ctrl-C: stop",
            expand=True,
        )
        ev = Table(show_header=True, header_style="bold", expand=True, box=None, pad_edge=False)
        ev.add_column("t \\[s]", justify="right", width=6, no_wrap=True)
        ev.add_column("event", width=11, no_wrap=True)
        ev.add_column("what", ratio=1)
        for e in [e for e in self.events if e.kind != "received"][-EVENT_ROWS:]:
            ev.add_row(f"{e.time_s:.1f}", f"[{STYLE.get(e.kind, '')}]{e.kind}[/]", escape(e.text))
        return Group(panel, ev)

    def _motion(self, s: VehicleStatus) -> str:
        if s.motion is Motion.STOPPED:
            why = s.stop_reason.value.replace("_", " ") if s.stop_reason else "no reason perceived"
            return f"[red]stopped[/] {s.stopped_for_s:4.1f} s, for: {why}"
        dv = s.speed_mps - self.prev_speed
        trend = "braking" if dv < -0.02 else "accelerating" if dv > 0.02 else "steady"
        near = self._nearest(s)
        return f"[green]driving[/], {trend}" + (f" ({near})" if near and trend == "braking" else "")

    @staticmethod
    def _nearest(s: VehicleStatus) -> str:
        things = []
        if s.pedestrian is not None:
            things.append((s.pedestrian.distance_m, "pedestrian"))
        if s.obstacle is not None:
            things.append((s.obstacle.distance_m, "obstacle"))
        if s.traffic_light is not None and s.traffic_light.state.value in ("red", "yellow"):
            things.append((s.traffic_light.distance_m, f"{s.traffic_light.state.value} light"))
        if s.lead_vehicle is not None:
            things.append((s.lead_vehicle.gap_m, "vehicle ahead"))
        return f"for the {min(things)[1]}" if things else ""

    @staticmethod
    def _ahead(s: VehicleStatus) -> list[str]:
        out = []
        if s.traffic_light is not None:
            tl = s.traffic_light
            colour = {"red": "red", "yellow": "yellow", "green": "green"}.get(tl.state.value, "dim")
            out.append(
                f"light [{colour}]{tl.state.value}[/] at {tl.distance_m:6.1f} m"
                + ("  [yellow](stuck: no switch scheduled)[/]" if tl.stuck else "")
            )
        if s.obstacle is not None:
            out.append(f"obstacle {escape(s.obstacle.id)} at {s.obstacle.distance_m:6.1f} m")
        if s.pedestrian is not None:
            where = "in the path" if s.pedestrian.in_path else "about to cross"
            out.append(
                f"pedestrian {escape(s.pedestrian.id)} at {s.pedestrian.distance_m:6.1f} m, {where}"
            )
        if s.lead_vehicle is not None:
            lv = s.lead_vehicle
            out.append(
                f"vehicle {escape(lv.id)} {lv.gap_m:6.1f} m ahead at {lv.speed_mps:4.1f} m/s"
            )
        if s.oncoming_gap_m is not None:
            gap = (
                "none coming"
                if s.oncoming_gap_m == float("inf")
                else f"{s.oncoming_gap_m:6.1f} m away"
            )
            out.append(f"oncoming lane: {gap}")
        return out


def _fmt(param: str, value: Any) -> str:
    try:
        return catalog.get(param).format(value)
    except (KeyError, TypeError, ValueError):
        return str(value)


def _action_text(a: dict[str, Any]) -> str:
    p = a.get("paramSelect", "?")
    verb = "add" if a.get("configMode") == "add" else "set"
    return f"{verb} {p} = {_fmt(p, a.get('configAction'))} for {a.get('timer', 0):g} s"


class Session:
    """The per-step hook: paces the run, turns lines into submissions, stops on Ctrl-C."""

    def __init__(
        self,
        typist: Typist,
        speed: float,
        console: Console,
        board: Board,
        live: Live | None,
        stop: threading.Event | None = None,
    ) -> None:
        self.typist, self.speed, self.console, self.board, self.live = (
            typist,
            speed,
            console,
            board,
            live,
        )
        self.start = time.monotonic()
        self.later: list[Submission] = []
        self.stop = stop or threading.Event()
        self._drawn = 0.0

    def __call__(self, status: VehicleStatus) -> list[Submission]:
        if self.stop.is_set():
            raise KeyboardInterrupt  # at a step boundary: the loop restores and reports
        now = status.time_s
        self.board.see(status)
        if self.speed > 0:  # keep simulated time at `speed` x wall time
            while (lag := self.start + now / self.speed - time.monotonic()) > 0:
                self._draw()
                if self.stop.wait(min(lag, 0.05)):
                    raise KeyboardInterrupt
        elif not self.typist.done.is_set() and not self.later and self.live is None:
            # as fast as possible, but a piped script is read before the simulation runs past it
            self.typist.done.wait(timeout=2.0)
        self._draw()
        due = []
        for line in self.typist.take():
            m = SCHEDULED.match(line)
            if m:
                self.later.append(said(float(m.group(1)), m.group(2), "typed"))
            else:
                due.append(said(now, line, "typed"))
        ready = [s for s in self.later if s.at_s <= now + 1e-9]
        self.later = [s for s in self.later if s.at_s > now + 1e-9]
        return due + ready

    def _draw(self, force: bool = False) -> None:
        if self.live is None:
            return
        t = time.monotonic()
        if force or t - self._drawn >= 0.1:  # 10 frames a second is plenty, and cheap
            self._drawn = t
            self.live.update(
                self.board.render(self.typist.typing, not self.typist.done.is_set()), refresh=True
            )

    def show(self, e: Event) -> None:
        self.board.hear(e)
        if self.live is not None:
            self._draw(force=True)
            return
        if e.kind == "received":
            return
        style = STYLE.get(e.kind, "")
        self.console.print(
            f"[dim]t={e.time_s:6.1f}s[/] [{style}]{e.kind:<11}[/] {escape(e.text)}", highlight=False
        )


@contextlib.contextmanager
def _keys_mode(stream: TextIO, on: bool) -> Iterator[None]:
    """Echo and line editing off while the panel reads keys; always put back (Ctrl-C included)."""
    if not on:
        yield
        return
    import termios
    import tty

    fd = stream.fileno()
    saved = termios.tcgetattr(fd)
    try:
        tty.setcbreak(fd)  # keys one by one, no echo; Ctrl-C still sends SIGINT
        yield
    finally:
        termios.tcsetattr(fd, termios.TCSADRAIN, saved)


@contextlib.contextmanager
def _ctrl_c(stop: threading.Event) -> Iterator[None]:
    """The first Ctrl-C asks the run to stop at the next step; a second one stops at once."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, frame):
        if stop.is_set():
            raise KeyboardInterrupt
        stop.set()

    old = signal.signal(signal.SIGINT, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def drive(args: argparse.Namespace, stdin: TextIO | None = None) -> int:
    if args.speed < 0:
        raise UserError(
            f"--speed {args.speed:g}: 1 is real time, 10 ten times faster, 0 as fast as possible"
        )
    if args.duration is not None and limits.duration_problem(args.duration, "--duration"):
        raise UserError(limits.duration_problem(args.duration, "--duration"))
    sc = scenario.get(args.scenario)
    case = sc.case(args.case)
    check_outputs(args)
    console = Console(highlight=False)
    stdin = stdin or sys.stdin
    speech = speech_from(args)
    speech.load()  # before the clock starts
    tty_in = _isatty(stdin)
    panel = console.is_terminal and tty_in
    if tty_in and not panel:
        console.print(
            f"[bold]flexsim drive[/] {sc.name}/{case.name} at {args.speed:g}x. Type what you would say to the "
            "car and press Enter (@SECONDS TEXT to say it later, Ctrl-D to stop typing, Ctrl-C to stop)."
        )
    board = Board(f"{sc.name}/{case.name}", args.speed)
    live = (
        Live(board.render(), console=console, auto_refresh=False, transient=False)
        if panel
        else None
    )
    stop = threading.Event()
    with _keys_mode(stdin, panel), _ctrl_c(stop), live or contextlib.nullcontext():
        typist = Typist(stdin, keys=panel)  # reads keys only once echo is off
        session = Session(typist, args.speed, console, board, live, stop)
        result = run_case(
            sc,
            case,
            submissions=said_all(case.spoken, f"{case.name}: said"),
            duration_s=args.duration,
            on_step=session,
            speech=speech,
            on_event=session.show,
            validator=make_validator(args, case),
            record_all=bool(args.rrd),
        )
        if live is not None:
            live.update(board.render(typist.typing, False), refresh=True)
    typed = sum(
        1 for e in result.events if e.kind == "translated" and e.data.get("source") == "typed"
    )
    data = summary.summarize(result, [], scenario=sc, instructions=typed)
    if args.summary:
        _out(args.summary).write_text(json.dumps(data, indent=2) + "\n")
    if args.rrd:
        from flexsim.record import write as record

        record.save_rrd(result.trace, _out(args.rrd), net_file=result.net_file)
    console.print(outcomes_table(data))
    for note in data["no_effect"]:
        console.print(f"[yellow]note[/] t={note['time_s']:.1f} s: {escape(note['text'])}")
    ok = data["passed"]
    end = result.trace.time_s[-1] if result.trace and result.trace.time_s else 0.0
    console.print(
        f"[bold {'green' if ok else 'red'}]{data['verdict']}[/] {escape(data['label'])}: "
        f"{result.termination.value} at t={end:.1f}s, "
        f"{_n(result.events, 'translated', 'sentence')}, "
        f"{_n(result.events, 'applied', 'override')} applied"
        + (f"; error: {escape(result.error)}" if result.error else "")
        + ("; parameters restored" if result.params_restored else "; PARAMETERS NOT RESTORED")
    )
    written = [f for f in (args.summary, args.rrd) if f]
    if written:
        console.print(f"[dim]wrote {', '.join(written)}[/]")
    if result.termination.value == "INTERRUPTED":
        return 130
    return 0 if ok else 1


def _n(events: list[Event], kind: str, noun: str) -> str:
    n = sum(1 for e in events if e.kind == kind)
    return f"{n} {noun}{'' if n == 1 else 's'}"


def _isatty(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False
