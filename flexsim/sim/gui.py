"""Watching a run in sumo-gui: the same loop, SUMO's own GUI in this process (libsumo starts it
when the binary is sumo-gui), the ego tracked and highlighted, each event shown beside it.

Without a display sumo-gui exits the whole process (no exception to catch), so ``available``
is asked first and the CLI refuses with one line instead.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from types import ModuleType
from typing import Any

VIEW = "View #0"
ZOOM = 1200.0
EVENT_POI = "flexsim_event"
# POI types as on-screen text (the event's words), no delay between steps
VIEW_SETTINGS = """<viewsettings><scheme name="flexsim"><pois poiType_show="1" poiType_size="60.00"
poiType_color="black" poiType_constantSize="1" poi_exaggeration="3.00"/></scheme><delay value="0"/></viewsettings>
"""


def available() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class Gui:
    """``loop.run(..., gui=Gui())``; ``screenshot`` names a PNG written at the end of the run."""

    def __init__(self, screenshot: Path | None = None, window: str = "1000,800") -> None:
        self.screenshot, self.window = screenshot, window
        self.traci: ModuleType | None = None
        self._seen = 0
        self._shown = False
        fd, name = tempfile.mkstemp(prefix="flexsim-view-", suffix=".xml")
        os.close(fd)
        self._view = Path(name)
        self._view.write_text(VIEW_SETTINGS)

    def options(self) -> list[str]:
        return ["-g", str(self._view), "--start", "--quit-on-end", "--window-size", self.window]

    def attach(self, traci: ModuleType, ego: str) -> None:
        self.traci, self.ego = traci, ego
        traci.gui.trackVehicle(VIEW, ego)
        traci.gui.setZoom(VIEW, ZOOM)
        traci.vehicle.highlight(ego, (255, 0, 0, 255), 6.0)

    def step(self, now: float, percept: Any, events: list) -> None:
        """Show the newest event's text beside the ego, moving with it until the next event."""
        t = self.traci
        if t is None:
            return
        new = events[self._seen :]
        self._seen = len(events)
        if new:
            e = new[-1]
            text = f"t={e.time_s:.1f}s {e.kind}: {e.text}"[:140]
            if EVENT_POI in t.poi.getIDList():
                t.poi.remove(EVENT_POI)
            t.poi.add(
                EVENT_POI,
                percept.x + 6,
                percept.y + 6,
                (255, 255, 0, 255),
                poiType=text,
                layer=100,
                width=4,
                height=4,
            )
            self._shown = True
        elif self._shown:
            t.poi.setPosition(EVENT_POI, percept.x + 6, percept.y + 6)

    def detach(self) -> None:
        """Take the screenshot (written at the next step, so one more step is made)."""
        t = self.traci
        if t is not None and self.screenshot is not None:
            try:
                t.gui.screenshot(VIEW, str(self.screenshot))
                t.simulationStep()
            except Exception:  # noqa: BLE001, S110 - the run is over; a missing picture is reported by its absence
                pass
        self.traci = None
        self._view.unlink(missing_ok=True)
