"""Text that came from a user (or from a file a user wrote), shown through rich.

rich reads ``[...]`` as markup: a sentence such as ``"slow down [/] please"`` raised MarkupError
and ``[bold red]`` vanished from the display. Everything not written by flexsim itself goes
through :func:`plain` before it is printed or put in a table cell.
"""

from __future__ import annotations

from typing import Any

from rich.markup import escape


def plain(value: Any) -> str:
    """``value`` as text that rich shows exactly as it is."""
    return escape(str(value))
