"""The override ledger: back up, apply, and roll back parameter overrides on simulation time.

Pure and immutable: every operation returns a new ledger and the events it caused, so the step
loop decides what to do with them (log, record, summarise). Semantics, documented in the README:

- applying an action backs up the parameter's value *from before its first override* and makes
  the new value effective at once; its timer starts then;
- a newer override of an already overridden parameter supersedes the older one (new value, new
  timer), and its rollback still returns to the value from before the first override;
- :meth:`expire` rolls back every override whose timer has ended; :meth:`restore_all` rolls back
  everything (end of run, also after an error);
- :meth:`suspend` puts the backup back in effect while the override stays on the books (its
  timer keeps running); :meth:`resume` makes its value effective again. The validator decides
  when (a loosening rule that stops holding, ``rules/watch.py``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType

from flexsim.core import catalog
from flexsim.core.autoir import Action
from flexsim.core.catalog import ParameterSet, Value
from flexsim.core.events import Event


@dataclass(frozen=True)
class Override:
    action: Action
    value: Value  # the value in effect (``add`` already resolved)
    backup: Value  # the value from before the first override of this parameter
    since_s: float
    until_s: float
    suspended: bool = False  # the backup is in effect until it resumes (or its timer ends)

    @property
    def in_effect(self) -> Value:
        return self.backup if self.suspended else self.value


@dataclass(frozen=True)
class Ledger:
    baseline: ParameterSet = field(default_factory=ParameterSet)
    active: Mapping[str, Override] = field(default_factory=lambda: MappingProxyType({}))

    @cached_property  # a ledger is immutable: derive once, read every step
    def effective(self) -> ParameterSet:
        """The baseline with every active override on top: what the planner obeys."""
        if not self.active:
            return self.baseline
        return self.baseline.with_({name: o.in_effect for name, o in self.active.items()})

    def apply(self, action: Action, now_s: float) -> tuple[Ledger, list[Event]]:
        name = action.paramSelect
        param = catalog.get(name)
        current = self.effective[name]
        new = action.target(current)
        previous = self.active.get(name)
        backup = previous.backup if previous else current
        override = Override(action, new, backup, now_s, now_s + action.timer)
        events: list[Event] = []
        if previous:
            events.append(
                Event(
                    now_s,
                    "superseded",
                    name,
                    f"{name}: override {param.format(previous.value)} (until t={previous.until_s:g}s) "
                    f"replaced by a newer one",
                    {"old_until_s": previous.until_s},
                )
            )
        events.append(
            Event(
                now_s,
                "applied",
                name,
                f"{name}: {param.format(current)} -> {param.format(new)} for {action.timer:g} s "
                f"(until t={override.until_s:g}s; backup {param.format(backup)})",
                {"old": current, "new": new, "backup": backup, "until_s": override.until_s},
            )
        )
        return self._with({**self.active, name: override}), events

    def expire(self, now_s: float) -> tuple[Ledger, list[Event]]:
        """Roll back every override whose timer has ended by ``now_s``."""
        if not self.active:  # the usual step: nothing overridden, nothing to look at
            return self, []
        done = [n for n, o in self.active.items() if now_s >= o.until_s - 1e-9]
        if not done:
            return self, []
        return self._rollback(done, now_s, "timer ended")

    def release(self, name: str, now_s: float, why: str) -> tuple[Ledger, list[Event]]:
        """Roll back one override early (a one-shot request that has been carried out)."""
        if name not in self.active:
            return self, []
        return self._rollback([name], now_s, why)

    def suspend(
        self, name: str, now_s: float, why: str, data: dict | None = None
    ) -> tuple[Ledger, list[Event]]:
        """The backup in effect again; the override keeps its timer and may resume."""
        o = self.active.get(name)
        if o is None or o.suspended:
            return self, []
        p = catalog.get(name)
        ev = Event(
            now_s,
            "suspended",
            name,
            f"{name}: {p.format(o.value)} suspended, {p.format(o.backup)} in effect ({why}); "
            f"may resume until t={o.until_s:g}s",
            {"old": o.value, "new": o.backup, "why": why, "until_s": o.until_s, **(data or {})},
        )
        return self._with({**self.active, name: dataclasses.replace(o, suspended=True)}), [ev]

    def resume(
        self, name: str, now_s: float, why: str, data: dict | None = None
    ) -> tuple[Ledger, list[Event]]:
        o = self.active.get(name)
        if o is None or not o.suspended or now_s >= o.until_s - 1e-9:
            return self, []
        p = catalog.get(name)
        ev = Event(
            now_s,
            "resumed",
            name,
            f"{name}: {p.format(o.backup)} -> {p.format(o.value)} again ({why}; until t={o.until_s:g}s)",
            {"old": o.backup, "new": o.value, "why": why, "until_s": o.until_s, **(data or {})},
        )
        return self._with({**self.active, name: dataclasses.replace(o, suspended=False)}), [ev]

    def restore_all(self, now_s: float, why: str = "end of run") -> tuple[Ledger, list[Event]]:
        return self._rollback(list(self.active), now_s, why)

    def _rollback(self, names: list[str], now_s: float, why: str) -> tuple[Ledger, list[Event]]:
        events = []
        for n in names:
            o = self.active[n]
            p = catalog.get(n)
            note = ", it was suspended" if o.suspended else ""
            events.append(
                Event(
                    now_s,
                    "rolled_back",
                    n,
                    f"{n}: {p.format(o.value)} -> {p.format(o.backup)} ({why}{note})",
                    {"old": o.value, "new": o.backup, "why": why, "was_suspended": o.suspended},
                )
            )
        rest = {n: o for n, o in self.active.items() if n not in names}
        return self._with(rest), events

    def _with(self, active: dict[str, Override]) -> Ledger:
        return Ledger(self.baseline, MappingProxyType(active))
