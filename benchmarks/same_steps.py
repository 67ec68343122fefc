"""The check a speed change must pass: every step of every shipped case reads the same.

A change made for speed must not change what the loop does. ``dump`` runs every case of every
scenario as ``flexsim regress`` does (spoken lines translated, validation on) and writes each
step's trace row (time, the ego's pose, speed and lane, the status, the parameters in effect,
the actors perceived, the lights, what limited the speed), the events and the outcome to a
pickle; ``compare`` reads two such files and names the first step that differs in each case.

    .venv/bin/python benchmarks/same_steps.py dump before.pkl     # on the code before
    .venv/bin/python benchmarks/same_steps.py dump after.pkl      # on the code after
    .venv/bin/python benchmarks/same_steps.py compare before.pkl after.pkl

Exit code 0: the same, step for step; 1: a difference (printed); 2: bad usage. Timings (the
translator's latency, the wall time) are left out: they differ between any two runs.
"""

from __future__ import annotations

import argparse
import pickle
import sys
from pathlib import Path


def _event(e) -> str:
    d = e.to_dict()
    data = d.get("data", {})
    data.pop("latency_ms", None)  # a timing
    data.pop("traceback", None)  # names files and lines, not behaviour
    return repr(d)


def dump(out: Path) -> int:
    from flexsim.cli.run import default_speech, execute
    from flexsim.harness import scenario

    speech = default_speech()
    cases = {}
    for sc in scenario.discover().values():
        for case in sc.cases.values():
            r, checks = execute(sc, case, argparse.Namespace(), [], speech)
            t = r.trace
            steps = [
                repr(
                    (
                        t.time_s[i],
                        t.ego_x[i],
                        t.ego_y[i],
                        t.ego_angle_deg[i],
                        t.ego_speed_mps[i],
                        t.ego_lane[i],
                        t.status[i],
                        t.params[i].as_dict(),
                        t.actors[i],
                        t.lights[i],
                        t.constraints[i],
                        t.ego_on_opposite[i],
                    )
                )
                for i in range(len(t))
            ]
            end = (
                r.termination.value,
                r.steps,
                repr(r.collisions),
                repr(r.teleports),
                repr(r.red_light_runs),
                repr(r.ssm),
                r.error,
                repr([(c.metric, c.actual, c.passed) for c in checks]),
            )
            cases[f"{sc.name}/{case.name}"] = {
                "steps": steps,
                "events": [_event(e) for e in r.events],
                "end": end,
            }
            print(f"{sc.name}/{case.name}: {r.termination.value}, {r.steps} steps", file=sys.stderr)
    with open(out, "wb") as f:
        pickle.dump(cases, f)
    return 0


def compare(a: Path, b: Path) -> int:
    with open(a, "rb") as f:
        before = pickle.load(f)  # files this script wrote
    with open(b, "rb") as f:
        after = pickle.load(f)
    bad = 0
    if before.keys() != after.keys():
        print(f"the cases differ: {sorted(set(before) ^ set(after))}")
        bad += 1
    for name in before.keys() & after.keys():
        x, y = before[name], after[name]
        for part in ("end", "events"):
            if x[part] != y[part]:
                print(f"{name}: {part} differ:\n  {x[part]}\n  {y[part]}")
                bad += 1
        if len(x["steps"]) != len(y["steps"]):
            print(f"{name}: {len(x['steps'])} steps before, {len(y['steps'])} after")
            bad += 1
        for i, (s, t) in enumerate(zip(x["steps"], y["steps"], strict=False)):
            if s != t:
                print(f"{name}: step {i} differs:\n  {s[:600]}\n  {t[:600]}")
                bad += 1
                break
    steps = sum(len(v["steps"]) for v in before.values())
    print(f"{len(before)} cases, {steps} steps: " + ("the same" if not bad else f"{bad} differ"))
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("dump", help="run every case and write its steps")
    d.add_argument("out", type=Path)
    c = sub.add_parser("compare", help="compare two dumps step for step")
    c.add_argument("before", type=Path)
    c.add_argument("after", type=Path)
    args = ap.parse_args(argv)
    if args.cmd == "dump":
        return dump(args.out)
    for p in (args.before, args.after):
        if not p.is_file():
            print(f"same_steps: {p}: no such file", file=sys.stderr)
            return 2
    return compare(args.before, args.after)


if __name__ == "__main__":
    sys.exit(main())
