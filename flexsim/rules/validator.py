"""Runtime instruction validation: the paper's Algorithm 1, driven by simulation time.

A submitted program's actions become *pending*. Every step, each pending action is matched
against its rule over the current :class:`VehicleStatus`; on a match it is activated through the
override ledger (backup, apply, timer starts, the timer capped by the rule's ``max_timer_s``), and
if its validation window ends first it expires unactivated. Every decision is an :class:`Event`
with the simulation time and the reason (which condition failed, expected vs actual).

The :class:`Validator` is immutable: ``submit`` and ``step`` return a new validator and the events
they caused, so the step loop owns the state and nothing is mutated behind its back.

Semantics (documented in the README):

- **Several pending actions** (from one program or several) are validated independently, in
  submission order, each with its own window; one may activate while another is still blocked.
  A program is therefore not atomic once it is valid AutoIR: "keep left and slow down" may slow
  down at once and move left later, or never.
- **A new instruction on a parameter with a pending one** replaces the pending one (a
  ``superseded`` event with ``data.pending = True``): the passenger's latest word counts, and two
  pending values of one parameter would race.
- **A new instruction on an already overridden parameter** is validated like any other, against
  the rule for its change relative to the value *in effect* (the override); when it activates, the
  ledger supersedes the active override and its rollback still returns to the pre-override value.
- **No rule** for an action: ``refused`` at submission, never pending. A number's direction depends
  on the value in effect when it is matched; if at some step no rule governs that direction, the
  action is ``blocked`` with that reason and may still activate later in its window.
- **Window**: closed interval ``[submitted, submitted + window_s]``; a match at exactly the end
  still activates, the first step after it expires the action.
- **Blocked events** are emitted when the set of failing conditions changes (not every step), so a
  log shows each distinct reason once with the values seen at that moment.

- **Watched overrides** (beyond the paper, whose Algorithm 1 stops at activation): an override
  activated by a loosening rule keeps being matched against its rule's ``watch`` conditions
  (``rules/watch.py``; default all of them) every step until its timer ends. When they stop
  holding it is ``suspended`` (the backup is in effect, the timer keeps running) and ``resumed``
  when they hold again before the timer ends, or rolled back for good (``on_fail: roll_back``).
  Tightening overrides are never watched. A newer override of the parameter ends the watch of
  the older one (the newer one's rule decides).

Rolling back overrides whose timers ended is the ledger's job (``Ledger.expire``), called by the
step loop in its apply/expire phase; the validator activates, suspends and resumes.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Iterable
from dataclasses import dataclass

from flexsim.core.autoir import Action, Program
from flexsim.core.events import Event
from flexsim.core.ledger import Ledger
from flexsim.core.status import VehicleStatus
from flexsim.rules import base as rules_mod
from flexsim.rules.base import MatchResult, Rule, RuleBase

DEFAULT_WINDOW_S = 10.0  # the paper's instruction lifetime
_EPS = 1e-9


@functools.cache
def _shipped_rules() -> RuleBase:
    return rules_mod.load()


@dataclass(frozen=True)
class Pending:
    """An action waiting for its rule to hold."""

    action: Action
    source: str
    submitted_s: float
    deadline_s: float
    seq: int  # submission order, across programs
    blocked: tuple[tuple[str, str], ...] | None = None  # failing conditions last reported
    reason: str = ""  # the last failure, for the 'expired' event

    @property
    def param(self) -> str:
        return self.action.paramSelect


@dataclass(frozen=True)
class Watched:
    """An active override of a loosening rule, watched until its timer ends."""

    param: str
    rule: Rule
    since_s: float  # the override's start: a different one in the ledger means superseded
    source: str = ""


@dataclass(frozen=True)
class Validator:
    rulebase: RuleBase
    window_s: float = DEFAULT_WINDOW_S
    pending: tuple[Pending, ...] = ()
    next_seq: int = 0
    watching: tuple[Watched, ...] = ()

    def __post_init__(self) -> None:
        if not self.window_s > 0:
            raise ValueError(f"validation window must be more than 0 s, got {self.window_s!r}")

    @classmethod
    def default(cls, window_s: float = DEFAULT_WINDOW_S) -> Validator:
        """A validator over the repository's rules/ (read once per process: every run of a
        regression or of ``flexsim paper`` would otherwise parse the same files again, ~25 ms)."""
        return cls(_shipped_rules(), window_s)

    # --- submission ----------------------------------------------------------------------

    def submit(
        self, program: Program | Action | Iterable[Action], now_s: float, source: str = ""
    ) -> tuple[Validator, list[Event]]:
        """Make each action of ``program`` pending (or refuse it); returns the new validator."""
        actions = (program,) if isinstance(program, Action) else tuple(program)
        pending = list(self.pending)
        seq = self.next_seq
        events: list[Event] = []
        where = f"{source}: " if source else ""
        for a in actions:
            name = a.paramSelect
            deadline = now_s + self.window_s
            events.append(
                Event(
                    now_s,
                    "received",
                    name,
                    f"{where}{a.describe()} (validating until t={deadline:g}s)",
                    {"source": source, "action": a.to_dict(), "window_until_s": deadline},
                )
            )
            if not self.rulebase.may_govern(a):
                events.append(
                    Event(
                        now_s,
                        "refused",
                        name,
                        f"{where}{a.describe()}: no rule governs it, so it is never executed "
                        f"({self.rulebase.describe_index(a)})",
                        {"source": source, "reason": "no rule"},
                    )
                )
                continue
            for old in [p for p in pending if p.param == name]:
                pending.remove(old)
                events.append(
                    Event(
                        now_s,
                        "superseded",
                        name,
                        f"pending {old.action.describe()} (from {old.source or 'an earlier instruction'},"
                        f" t={old.submitted_s:g}s) replaced by a newer instruction before activation",
                        {
                            "pending": True,
                            "old_source": old.source,
                            "old_submitted_s": old.submitted_s,
                        },
                    )
                )
            pending.append(Pending(a, source, now_s, deadline, seq))
            seq += 1
        return dataclasses.replace(self, pending=tuple(pending), next_seq=seq), events

    # --- one step ------------------------------------------------------------------------

    def step(self, status: VehicleStatus, ledger: Ledger) -> tuple[Validator, Ledger, list[Event]]:
        """Watch the active loosening overrides, then validate every pending action against
        ``status`` (its ``time_s`` is now)."""
        if not self.pending and not self.watching:
            return self, ledger, []
        now = status.time_s
        events: list[Event] = []
        watching = self.watching
        if watching:
            watching, ledger, events = self._watch(status, ledger)
        if not self.pending:
            v = self if watching is self.watching else dataclasses.replace(self, watching=watching)
            return v, ledger, events
        keep: list[Pending] = []
        effective = ledger.effective
        changed = watching is not self.watching
        for p in self.pending:
            name = p.param
            result = self.rulebase.match(status, p.action, effective[name])
            if now > p.deadline_s + _EPS:  # the window is over, whatever the state says now
                reason = result.reason if not result.ok else "its rule only held after the window"
                events.append(
                    self._expired(dataclasses.replace(p, reason=f"at t={now:g}s: {reason}"), now)
                )
                changed = True
                continue
            if result.ok:
                ledger, evs = self._activate(p, result, ledger, now)
                events += evs
                effective = ledger.effective
                watching = tuple(w for w in watching if w.param != name)
                rule = result.rule
                if rule is not None and rule.watch is not None and rule.watch.probes:
                    watching += (Watched(name, rule, ledger.active[name].since_s, p.source),)
                changed = True
                continue
            sig = result.signature
            if sig != p.blocked:
                reason = result.reason
                events.append(
                    Event(
                        now,
                        "blocked",
                        name,
                        f"{name}: {reason}",
                        {
                            "source": p.source,
                            "rule": result.rule.id if result.rule else None,
                            "failures": [f.to_dict() for f in result.failures],
                            "until_s": p.deadline_s,
                        },
                    )
                )
                p = dataclasses.replace(p, blocked=sig, reason=reason)
                changed = True
            keep.append(p)
        v = dataclasses.replace(self, pending=tuple(keep), watching=watching) if changed else self
        return v, ledger, events

    def _watch(
        self, status: VehicleStatus, ledger: Ledger
    ) -> tuple[tuple[Watched, ...], Ledger, list[Event]]:
        now = status.time_s
        keep: list[Watched] = []
        events: list[Event] = []
        changed = False
        for w in self.watching:
            o = ledger.active.get(w.param)
            if o is None or o.since_s != w.since_s or now >= o.until_s - 1e-9:
                changed = (
                    True  # rolled back, superseded, or its timer ends now (the ledger expires it)
                )
                continue
            watch = w.rule.watch
            assert watch is not None
            failing = watch.failing(status) if not watch.holds(status) else ()
            if failing and not o.suspended:
                reason = "; ".join(
                    f"{f.name}: expected {f.expected}, actual {f.actual(status)}" for f in failing
                )
                data = {
                    "rule": w.rule.id,
                    "source": w.source,
                    "failures": [
                        {
                            "condition": f.name,
                            "expected": f.expected,
                            "actual": f.actual(status),
                            "why": f.why,
                        }
                        for f in failing
                    ],
                }
                if watch.on_fail == "roll_back":
                    ledger, evs = ledger.release(
                        w.param, now, f"rule {w.rule.id} stopped holding: {reason}"
                    )
                    events += evs
                    changed = True
                    continue
                ledger, evs = ledger.suspend(
                    w.param, now, f"rule {w.rule.id} stopped holding: {reason}", data
                )
                events += evs
            elif not failing and o.suspended:
                ledger, evs = ledger.resume(
                    w.param,
                    now,
                    f"rule {w.rule.id} holds again",
                    {"rule": w.rule.id, "source": w.source},
                )
                events += evs
            keep.append(w)
        return (tuple(keep) if changed else self.watching), ledger, events

    def finish(self, now_s: float, why: str = "the run ended") -> tuple[Validator, list[Event]]:
        """Expire every pending action (end of run): each one gets an 'expired' event."""
        events = [self._expired(p, now_s, why) for p in self.pending]
        return dataclasses.replace(self, pending=(), watching=()), events

    # --- helpers ---------------------------------------------------------------------------

    def _activate(
        self, p: Pending, result: MatchResult, ledger: Ledger, now: float
    ) -> tuple[Ledger, list[Event]]:
        rule = result.rule
        assert rule is not None
        action = p.action
        capped = action.timer > rule.max_timer_s
        if capped:
            action = dataclasses.replace(action, timer=rule.max_timer_s)
        ledger, evs = ledger.apply(action, now)
        extra = {
            "rule": rule.id,
            "source": p.source,
            "submitted_s": p.submitted_s,
            "waited_s": round(now - p.submitted_s, 6),
        }
        note = f" [rule {rule.id}"
        if capped:
            extra["timer_requested_s"] = p.action.timer
            extra["timer_cap_s"] = rule.max_timer_s
            note += f"; timer capped from {p.action.timer:g} s to {rule.max_timer_s:g} s"
        note += "]"
        out = []
        for e in evs:
            if e.kind == "applied":
                e = dataclasses.replace(e, text=e.text + note, data={**e.data, **extra})
            out.append(e)
        return ledger, out

    @staticmethod
    def _expired(p: Pending, now: float, why: str | None = None) -> Event:
        why = why or f"validation window of {p.deadline_s - p.submitted_s:g} s ended"
        last = f"; last reason: {p.reason}" if p.reason else ""
        return Event(
            now,
            "expired",
            p.param,
            f"{p.action.describe()} never activated: {why}{last}",
            {
                "source": p.source,
                "submitted_s": p.submitted_s,
                "until_s": p.deadline_s,
                "last_reason": p.reason,
            },
        )
