"""The house: rooms in pipeline order, arrows only downwards, the edges where they belong.

Read from the code's own imports (ast), so a new arrow the wrong way fails here, not in review.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import flexsim

PKG = Path(flexsim.__file__).parent
# Lower rooms never import higher ones. Rooms of one rank do not import each other.
RANK = {
    "core": 0,
    "rules": 1,
    "translate": 2,
    "ads": 3,
    "sim": 4,
    "harness": 5,
    "record": 6,
    "autoware": 6,
    "sweep": 7,
    "cli": 8,
}
EDGES = {  # a third-party module -> the only room that may import it
    "libsumo": {"sim"},
    "traci": {"sim"},
    "sumolib": {"sim"},
    "argparse": {"cli"},
    "rich": {"cli"},
    "rerun": {"record"},
}


@functools.cache
def _imports(top_level_only: bool = False) -> dict[str, set[str]]:
    """module path (flexsim.x.y) -> the modules it imports (at any depth of the file, or only at
    module level: what runs at import time, which is where a cycle bites)."""
    files = {
        ".".join(("flexsim", *f.relative_to(PKG).with_suffix("").parts)).removesuffix(
            ".__init__"
        ): f
        for f in PKG.rglob("*.py")
    }
    found: dict[str, set[str]] = {}
    for mod, f in files.items():
        tree = ast.parse(f.read_text(encoding="utf-8"))
        nodes = tree.body if top_level_only else ast.walk(tree)
        names: set[str] = set()
        for node in nodes:
            if isinstance(node, ast.Import):
                names |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                subs = {f"{node.module}.{a.name}" for a in node.names} & files.keys()
                names |= subs or {node.module}  # "from pkg import module" needs the module
        found[mod] = names
    return found


def _room(mod: str) -> str | None:
    if mod == "flexsim.__main__":  # `python -m flexsim`: the command line's front door
        return "cli"
    parts = mod.split(".")
    return parts[1] if len(parts) > 2 or (len(parts) == 2 and parts[1] in RANK) else None


def test_every_module_lives_in_a_room() -> None:
    loose = [m for m in _imports() if m != "flexsim" and _room(m) not in RANK]
    assert not loose, f"modules outside the rooms {sorted(RANK)}: {loose}"


def test_no_arrow_runs_back_up() -> None:
    up = []
    for mod, names in _imports().items():
        here = _room(mod)
        for n in names:
            there = _room(n) if n.startswith("flexsim.") else None
            if here and there and there != here and RANK[there] >= RANK[here]:
                up.append(f"{mod} -> {n}")
    assert not up, "imports that run up or sideways:\n" + "\n".join(sorted(up))


def test_third_party_edges_stay_in_their_room() -> None:
    wrong = []
    for mod, names in _imports().items():
        for n in names:
            top = n.split(".")[0]
            if top in EDGES and _room(mod) not in EDGES[top]:
                wrong.append(f"{mod} imports {n}")
    assert not wrong, "\n".join(sorted(wrong))


def test_no_import_cycle_between_modules() -> None:
    imports = _imports(top_level_only=True)
    graph = {m: {n for n in names if n in imports and n != m} for m, names in imports.items()}
    seen: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> list[str] | None:
        seen[m] = 1
        for n in graph[m]:
            if seen.get(n) == 1:
                return [*path, m, n]
            if n not in seen and (c := visit(n, [*path, m])):
                return c
        seen[m] = 2
        return None

    for m in graph:
        if m not in seen and (cycle := visit(m, [])):
            raise AssertionError("import cycle: " + " -> ".join(cycle))
