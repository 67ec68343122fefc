"""The recording API in one name, for callers that import ``flexsim.record.recording``.

The code lives in :mod:`flexsim.record.write` (trace -> .rrd), :mod:`flexsim.record.read` (reading
a file back) and :mod:`flexsim.record.viewer` (verify, open the viewer).
"""

from __future__ import annotations

from flexsim.record.read import RrdSummary, read_chunks, summarize  # noqa: F401
from flexsim.record.viewer import open_viewer, rerun_executable, verify  # noqa: F401
from flexsim.record.write import *
from flexsim.record.write import (  # noqa: F401 - private helpers the tests and benchmarks use
    _ACTOR_DTYPE,
    _PALETTE,
    _ActorTrack,
    _Recorder,
    _rerun,
    aligned,
    blueprint,
    event_text,
)
