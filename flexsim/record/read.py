"""Reading a recording back without a viewer (``flexsim replay --check`` and the tests).

pyarrow only, through ``rerun.chunk.RrdReader``: the chunks, the entities, the sim_time range.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from flexsim.record.write import ACTORS, EGO, EVENTS, PARAMS, TIMELINE, RecordingError, _rerun


@dataclass(frozen=True)
class RrdSummary:
    path: Path
    application_id: str
    recording_id: str
    entities: tuple[str, ...]  # entity paths of the recording (properties excluded)
    static_entities: tuple[str, ...]  # entities with static data only (the map)
    chunks: int
    time_range_s: tuple[float, float] | None  # on sim_time
    time_points: int  # distinct sim_time values (steps, plus events after the last step)
    ego_rows: int  # rows of world/ego: the number of steps recorded
    events: int  # rows of validator/events
    has_blueprint: bool

    def lines(self) -> list[str]:
        t = (
            f"{self.time_range_s[0]:.2f} .. {self.time_range_s[1]:.2f} s"
            if self.time_range_s
            else "none"
        )
        actors = sum(1 for e in self.entities if e.startswith(f"/{ACTORS}/"))
        params = sum(1 for e in self.entities if e.startswith(f"/{PARAMS}/"))
        return [
            f"{self.path}: application {self.application_id}, recording {self.recording_id}",
            (
                f"  entities: {len(self.entities)} ({actors} actors, {params} parameters, "
                f"{len(self.static_entities)} static)"
            ),
            (
                f"  {TIMELINE}: {t}, {self.time_points} time points, {self.ego_rows} steps, "
                f"{self.events} events"
            ),
            f"  chunks: {self.chunks}; default layout stored: {'yes' if self.has_blueprint else 'no'}",
        ]


def read_chunks(path: str | Path) -> list[Any]:
    """Every chunk of the (first) recording store of an ``.rrd`` file."""
    _rerun()
    from rerun.chunk import RrdReader

    return list(RrdReader(str(path)).stream().to_chunks())


def summarize(path: str | Path) -> RrdSummary:
    """Entities, sim_time range, chunk count of an ``.rrd`` file (pyarrow only, no viewer)."""
    _rerun()
    from rerun.chunk import RrdReader

    reader = RrdReader(str(path))
    recs = reader.recordings()
    if not recs:
        raise RecordingError(f"{path}: no recording in this file")
    chunks = list(reader.stream(store=recs[0]).to_chunks())
    entities: dict[str, None] = {}
    temporal: set[str] = set()
    times: set[int] = set()
    rows = {f"/{EGO}": 0, f"/{EVENTS}": 0}
    for ch in chunks:
        if ch.entity_path.startswith("/__"):
            continue
        entities[ch.entity_path] = None
        if not ch.is_static:
            temporal.add(ch.entity_path)
            if ch.entity_path in rows:
                rows[ch.entity_path] += ch.num_rows
        if TIMELINE in ch.timeline_names:
            col = ch.to_record_batch().column(TIMELINE)
            times.update(col.cast("int64").to_pylist())
    rng = (min(times) / 1e9, max(times) / 1e9) if times else None
    return RrdSummary(
        path=Path(path),
        application_id=recs[0].application_id,
        recording_id=recs[0].recording_id,
        entities=tuple(sorted(entities)),
        static_entities=tuple(sorted(e for e in entities if e not in temporal)),
        chunks=len(chunks),
        time_range_s=rng,
        time_points=len(times),
        ego_rows=rows[f"/{EGO}"],
        events=rows[f"/{EVENTS}"],
        has_blueprint=bool(reader.blueprints()),
    )
