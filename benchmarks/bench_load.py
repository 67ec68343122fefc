"""Cost of the one reader against PyYAML's plain ``safe_load``, and of an alias bomb.

    .venv/bin/python benchmarks/bench_load.py [--n 200]

For every shipped YAML input (manifests, rule files, sweeps, experiments, AutoIR files), the best
of ``n`` loads with ``yaml.safe_load`` (pure Python, what the loaders used before), with
``flexsim.core.load.parse`` (libyaml with YAML 1.2 core scalars, plus the node walk that refuses
duplicate keys, aliases and non-finite numbers) and the same plus the pydantic check of a
manifest. Then a 7-level x 9-alias bomb of a few hundred bytes: PyYAML builds it in
milliseconds, but anything that walks the result (``json.dumps``) sees millions of nodes; the
reader refuses it at the first alias.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import yaml

from flexsim.core import load
from flexsim.harness import scenario

ROOT = Path(__file__).resolve().parents[1]


def best(fn, n: int) -> float:
    out = float("inf")
    for _ in range(n):
        t = time.perf_counter()
        fn()
        out = min(out, time.perf_counter() - t)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200)
    args = ap.parse_args()
    files = sorted(
        [
            *ROOT.glob("flexsim/data/**/*.yaml"),
            *ROOT.glob("sweeps/*.yaml"),
            ROOT / "flexsim/autoware/map.yaml",
        ]
    )
    texts = [(f, f.read_text()) for f in files]
    old = sum(best(lambda t=t: yaml.safe_load(t), args.n) for _, t in texts)
    new = sum(best(lambda f=f, t=t: load.parse(t, str(f)), args.n) for f, t in texts)
    print(
        f"{len(texts)} files: yaml.safe_load {old * 1e3:.2f} ms, load.parse {new * 1e3:.2f} ms "
        f"(ratio {new / old:.2f})"
    )
    manifest = scenario.scenarios_dir() / "cone" / "scenario.yaml"
    text = manifest.read_text()
    old_m = best(lambda: yaml.safe_load(text), args.n)
    new_m = best(lambda: load.check(load.parse(text, str(manifest)), scenario.ScenarioDoc), args.n)
    print(
        f"cone manifest: safe_load {old_m * 1e3:.3f} ms, parse + pydantic check "
        f"{new_m * 1e3:.3f} ms (ratio {new_m / old_m:.2f})"
    )
    bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n"
        for p, c in zip("abcdefg", "bcdefgh", strict=True)
    )
    t = time.perf_counter()
    yaml.safe_load(bomb)
    built = time.perf_counter() - t
    t = time.perf_counter()
    try:
        load.parse(bomb, "bomb.yaml")
    except load.LoadError as exc:
        refused = time.perf_counter() - t
        print(
            f"alias bomb, {len(bomb)} bytes: safe_load builds it in {built * 1e3:.2f} ms "
            f"(9^7 = {9**7} leaves behind it); the reader refuses it in {refused * 1e3:.2f} ms "
            f"with {len(exc.problems)} positioned problems"
        )


if __name__ == "__main__":
    main()
