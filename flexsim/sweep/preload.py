"""Everything a sweep point runs, imported: libsumo, the loop, perception and the point itself.

The local pool's fork server imports this module once (``multiprocessing``'s forkserver preload)
and forks every worker from that state, so a worker starts with ~1 s of imports already done
(libsumo 0.4 s, numpy, pydantic and the loop's modules), paid once per sweep instead of once per
worker, and begun while the command still reads its input. A pool worker or a Ray worker started
otherwise imports it in its warm-up (:func:`flexsim.sweep.point.warm`).
"""

from __future__ import annotations

import gc

from flexsim.harness import loop  # noqa: F401 - imports the loop and everything it needs
from flexsim.sim import perception, session  # noqa: F401
from flexsim.sweep import point  # noqa: F401

session.import_libsumo()
# the fork server's objects live until it exits: frozen, its exit skips walking them (its exit
# ends the command for a caller reading the command's output, whose pipes it holds), and the
# workers forked from it start with them out of the collector's way too
gc.freeze()
