"""The mapping from flexsim's catalog to a real Autoware.Universe (``map.yaml``), checked.

Which node and parameter (or plugin, or RTC module) each catalog parameter is on the vehicle, per
Autoware version, and how a change takes effect (``live``, ``reload``, ``restart``, ``request``).
Package data, read once; a wrong edit of ``map.yaml`` is a RuntimeError (a defect of the package,
not of the user's input).
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cache
from importlib import resources
from typing import Any, Literal

from flexsim.core import catalog
from flexsim.core import load as loading

Kind = Literal["live", "reload", "restart", "request"]
VERSIONS = ("0.39", "head")
DEFAULT_VERSION = "0.39"

KIND_MEANING: Mapping[str, str] = {
    "live": "takes effect at once: the node's parameter callback re-reads it",
    "reload": "`ros2 param set` alone changes nothing; the module plugin is unloaded and loaded "
    "again so that it reads the new value",
    "restart": "read at start-up only: `ros2 param set` says it succeeded and nothing changes; "
    "an operator edits the parameter file and relaunches",
    "request": "not a parameter: applied by a service call or an RTC approval",
}

_TOP_KEYS = {"versions", "nodes", "plugin_services", "rtc_modules", "params"}
_PARAM_KEYS = {
    "mechanism",
    "kind",
    "node",
    "param",
    "type",
    "plugin",
    "values",
    "exact",
    "approximate",
    "notes",
    "real_default",
    "versions",
}
_VALUE_KEYS = {"do", "value", "rtc", "approximate", "notes"}
_LIST_KEYS = {"exact", "approximate", "notes"}


@cache
def mapping() -> dict[str, Any]:
    """The mapping file, checked: unknown keys, a catalog parameter without an entry, an entry
    without a node or kind for some version are errors (of the package, so RuntimeError)."""
    text = resources.files("flexsim.autoware").joinpath("map.yaml").read_text(encoding="utf-8")
    try:  # the one reader: duplicate keys and non-finite numbers refused, positioned
        data = loading.parse(text, "autoware_map.yaml").data
    except loading.LoadError as exc:
        raise RuntimeError(str(exc)) from None
    _check_keys(data, _TOP_KEYS, "autoware_map.yaml")
    if tuple(data["versions"]) != VERSIONS:
        raise RuntimeError(
            f"autoware_map.yaml: versions must be {VERSIONS}, got {tuple(data['versions'])}"
        )
    missing = set(catalog.BY_NAME) - set(data["params"])
    extra = set(data["params"]) - set(catalog.BY_NAME)
    if missing or extra:
        raise RuntimeError(
            f"autoware_map.yaml: params missing {sorted(missing)}, unknown {sorted(extra)}"
        )
    for name, entry in data["params"].items():
        _check_keys(entry, _PARAM_KEYS, f"params.{name}")
        for value, spec in (entry.get("values") or {}).items():
            _check_keys(spec, _VALUE_KEYS, f"params.{name}.values.{value}")
        for version in VERSIONS:
            e = resolved(data, name, version)
            for key in ("mechanism", "kind"):
                if key not in e:
                    raise RuntimeError(
                        f"autoware_map.yaml: params.{name} has no {key} for {version}"
                    )
            if e["mechanism"] in ("param", "plugin") and e.get("node") not in data["nodes"]:
                raise RuntimeError(
                    f"autoware_map.yaml: params.{name} names no known node for {version}"
                )
    return data


def _check_keys(d: Any, allowed: set[str], where: str) -> None:
    if not isinstance(d, Mapping):
        raise TypeError(f"{where}: must be a mapping, got {type(d).__name__}")
    bad = set(d) - allowed - set(VERSIONS)
    if bad:
        raise RuntimeError(f"{where}: unknown keys {sorted(bad)}; allowed {sorted(allowed)}")


def resolved(data: Mapping[str, Any], name: str, version: str) -> dict[str, Any]:
    """The entry of ``name`` for ``version``: version keys replace scalars and extend lists."""
    entry = dict(data["params"][name])
    over = (entry.pop("versions", None) or {}).get(version, {})
    _check_keys(over, _PARAM_KEYS - {"versions"}, f"params.{name}.versions.{version}")
    for key, value in over.items():
        entry[key] = list(entry.get(key) or []) + list(value) if key in _LIST_KEYS else value
    return entry


def node_path(name: str) -> str:
    return mapping()["nodes"][name]


def _real(e: Mapping[str, Any]) -> str:
    if e["mechanism"] == "param":
        return f"`{node_path(e['node']).rsplit('/', 1)[-1]}` `{e['param']}`"
    if e["mechanism"] == "plugin":
        return f"unload/load `{e['plugin'].rsplit('::', 1)[-1]}` in `{e['node']}`"
    return "RTC: " + "; ".join(
        f"{v}: {s['do'].replace('_', ' ')}"
        + (f" `{'`, `'.join(s['rtc'])}`" if s.get("rtc") else "")
        for v, s in e["values"].items()
    )


def _approx_parts(e: Mapping[str, Any]) -> list[str]:
    items = list(e.get("approximate") or [])
    items += [x for s in (e.get("values") or {}).values() for x in (s.get("approximate") or [])]
    return list(dict.fromkeys(x.split(":", 1)[0] for x in items))


def markdown_table() -> str:
    """Catalog name -> real node/parameter or mechanism, how it takes effect and what of the
    mapping is approximate, for 0.39 with head's differences (the README's table)."""
    rows = [
        "| catalog | real Autoware 0.39 | head, where different | takes effect | mapping | approximate parts |",
        "|---|---|---|---|---|---|",
    ]
    for p in catalog.PARAMS:
        old, new = (resolved(mapping(), p.name, v) for v in VERSIONS)
        real_old, real_new = _real(old), _real(new)
        kind = old["kind"] if old["kind"] == new["kind"] else f"{old['kind']} (head: {new['kind']})"
        parts = _approx_parts(old) + [x for x in _approx_parts(new) if x not in _approx_parts(old)]
        rows.append(
            f"| `{p.node}/{p.name}` | {real_old} | {real_new if real_new != real_old else '-'} | "
            f"{kind} | {'approximate' if parts else 'exact'} | {'; '.join(parts) or '-'} |"
        )
    return "\n".join(rows)
