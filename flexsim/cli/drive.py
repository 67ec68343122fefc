"""``flexsim drive``: a person at a terminal talks to the car while the scenario runs.

The simulation runs at a chosen speed (real time by default); every line typed is said at the
simulation time it arrives, translated, validated and executed like any instruction, and what
happens to it is printed as it happens. A line ``@SECONDS text`` is said at that simulation time
instead, so a script (or a test) can drive a session through standard input. At the end of input
the scenario runs on to its end; Ctrl-C stops it (parameters are restored either way).
"""

from __future__ import annotations

import argparse
import queue
import re
import sys
import threading
import time
from typing import TextIO

from rich.console import Console

from flexsim.cli.run import _out, check_outputs, make_validator, speech_from
from flexsim.core.errors import UserError
from flexsim.core.events import Event
from flexsim.core.status import VehicleStatus
from flexsim.core.submission import Submission
from flexsim.harness import scenario, summary
from flexsim.harness.loop import run as run_case
from flexsim.translate.speech import said, said_all

SCHEDULED = re.compile(r"^@\s*(\d+(?:\.\d+)?)\s*s?\s+(.+)$")
STYLE = {"translated": "bold cyan", "applied": "bold green", "rolled_back": "yellow", "blocked": "magenta",
         "expired": "red", "refused": "red", "restored": "dim"}


class Typist:
    """Lines from a stream, read on a thread so the simulation never waits for a person."""

    def __init__(self, stream: TextIO) -> None:
        self.lines: queue.Queue[str] = queue.Queue()
        self.done = threading.Event()
        threading.Thread(target=self._read, args=(stream,), daemon=True).start()

    def _read(self, stream: TextIO) -> None:
        for line in stream:
            if line.strip():
                self.lines.put(line.strip())
        self.done.set()

    def take(self) -> list[str]:
        out = []
        while True:
            try:
                out.append(self.lines.get_nowait())
            except queue.Empty:
                return out


class Session:
    """The per-step hook: paces the run against the wall clock and turns lines into submissions."""

    def __init__(self, typist: Typist, speed: float, console: Console) -> None:
        self.typist, self.speed, self.console = typist, speed, console
        self.start = time.monotonic()
        self.later: list[Submission] = []

    def __call__(self, status: VehicleStatus) -> list[Submission]:
        now = status.time_s
        if self.speed > 0:  # keep simulated time at `speed` x wall time
            lag = self.start + now / self.speed - time.monotonic()
            if lag > 0:
                time.sleep(lag)
        elif not self.typist.done.is_set() and not self.later:
            # as fast as possible, but a piped script is read before the simulation runs past it
            self.typist.done.wait(timeout=2.0)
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

    def show(self, e: Event) -> None:
        if e.kind == "received":
            return
        style = STYLE.get(e.kind, "")
        self.console.print(f"[dim]t={e.time_s:6.1f}s[/] [{style}]{e.kind:<11}[/] {e.text}", highlight=False)


def drive(args: argparse.Namespace, stdin: TextIO | None = None) -> int:
    if args.speed < 0:
        raise UserError(f"--speed {args.speed:g}: 1 is real time, 10 ten times faster, 0 as fast as possible")
    if args.duration is not None and args.duration <= 0:
        raise UserError(f"--duration {args.duration:g}: must be more than 0 seconds")
    sc = scenario.get(args.scenario)
    case = sc.case(args.case)
    check_outputs(args)
    console = Console(highlight=False)
    stdin = stdin or sys.stdin
    speech = speech_from(args)
    speech.load()  # before the clock starts
    if stdin.isatty():
        console.print(f"[bold]flexsim drive[/] {sc.name}/{case.name} at {args.speed:g}x. Type what you would say to the "
                      "car and press Enter (@SECONDS TEXT to say it later, Ctrl-D to stop typing, Ctrl-C to stop).")
    session = Session(Typist(stdin), args.speed, console)
    result = run_case(sc, case, submissions=said_all(case.spoken, f"{case.name}: said"), duration_s=args.duration,
                      on_step=session, speech=speech, on_event=session.show,
                      validator=make_validator(args, case), record_all=bool(args.rrd))
    data = summary.summarize(result, [])
    if args.summary:
        import json

        _out(args.summary).write_text(json.dumps(data, indent=2) + "\n")
    if args.rrd:
        from flexsim.record import recording as record
        record.save_rrd(result.trace, _out(args.rrd))
    ok = data["passed"]
    console.print(f"[bold {'green' if ok else 'red'}]{'done' if ok else 'FAILED'}[/] {sc.name}/{case.name}: "
                  f"{result.termination.value} at t={result.trace.time_s[-1] if result.trace.time_s else 0:.1f}s, "
                  f"{len([e for e in result.events if e.kind == 'translated'])} sentences, "
                  f"{len([e for e in result.events if e.kind == 'applied'])} overrides applied"
                  + (f"; error: {result.error}" if result.error else ""))
    return 0 if ok else 1
