"""Immutable records the step loop builds every step, at the cost of filling a dict.

A ``@dataclass(frozen=True)`` sets each field in ``__init__`` through ``object.__setattr__``
(it must get past its own ``__setattr__``, which refuses every write); with a dozen fields that is
several microseconds, and the loop builds a status, a percept, a light, a command... per step,
against a SUMO step of 10-30 us on a small road. :func:`frozen` makes the same frozen dataclass
(equality, hash, repr, ``dataclasses.replace``/``asdict``, writes refused) with an ``__init__``
that writes the instance's ``__dict__`` directly, which the frozen ``__setattr__`` never sees.
"""

from __future__ import annotations

import dataclasses
from typing import TypeVar

T = TypeVar("T")


def frozen(cls: type[T]) -> type[T]:
    """``@frozen`` instead of ``@dataclass(frozen=True)``: the same class, built faster."""
    cls = dataclasses.dataclass(frozen=True)(cls)
    fields = [f for f in dataclasses.fields(cls) if f.init]
    if any(f.default_factory is not dataclasses.MISSING for f in fields) or hasattr(
        cls, "__post_init__"
    ):
        return cls  # not needed by the loop's records; keep dataclass's own __init__ for these
    params, defaults = [], {}
    for f in fields:
        if f.default is dataclasses.MISSING:
            params.append(f.name)
        else:
            defaults[f"_d_{f.name}"] = f.default
            params.append(f"{f.name}=_d_{f.name}")
    d = "_frozen_dict_"  # the local holding __dict__: no field may be called so
    if any(f.name == d for f in fields):
        return cls
    body = "".join(f"    {d}[{f.name!r}] = {f.name}\n" for f in fields)
    src = f"def __init__(self, {', '.join(params)}):\n    {d} = self.__dict__\n{body}"
    namespace: dict = {}
    exec(src, dict(defaults), namespace)  # noqa: S102 - source built from the field names only
    init = namespace["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    init.__doc__ = cls.__init__.__doc__
    cls.__init__ = init  # type: ignore[misc]
    return cls
