"""Long one-off work (a first-run network or index build) announced to whoever is listening.

The library only says what it is building; the command line decides how to show it (a spinner
on a terminal, one line in a CI log), so a library user and the tests see nothing by default.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager

Reporter = Callable[[str], AbstractContextManager[object]]
_reporter: Reporter | None = None


def set_reporter(reporter: Reporter | None) -> None:
    global _reporter
    _reporter = reporter


@contextlib.contextmanager
def building(what: str) -> Iterator[None]:
    """Wrap a build that happens once and is cached: ``what`` says what and why it takes time."""
    if _reporter is None:
        yield
        return
    with _reporter(what):
        yield
