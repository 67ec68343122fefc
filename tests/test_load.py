"""One way to read a file: every input defect gets one positioned line and exit 2, never a traceback.

Each kind of defect the reader and the loaders refuse is shown once through the command line
(file:line:column, the field, the bad value, what is allowed); then a property-based test feeds
malformed variants of a valid document of every schema to its loader and asserts that the only
outcome besides success is a positioned refusal, and that a duplicate key or a non-finite number
is never accepted.
"""

from __future__ import annotations

import atexit
import copy
import json
import math
import re
import shutil
import tempfile
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from flexsim.cli import main
from flexsim.cli import schemas as schema_files
from flexsim.core import autoir, load
from flexsim.core.errors import UserError
from flexsim.harness import paper, scenario
from flexsim.rules import base as rules
from flexsim.sweep import spec
from flexsim.translate import kb, vocabulary

ACTION = (
    "moduleSelect: planning\nnodeSelect: velocity_smoother\nparamSelect: max_vel\n"
    "configAction: 8\ntimer: 10\n"
)
LINE = re.compile(
    r"^\s+- (\S+?):(\d+):(\d+): (.+)$|^flexsim \w+: error: invalid [^:]+: (\S+?):(\d+):(\d+): (.+)$"
)


def _check(tmp_path: Path, text: str, name: str = "p.yaml") -> tuple[int, str]:
    f = tmp_path / name
    f.write_text(text)
    return main(["check", str(f)]), str(f)


def _lines(err: str) -> list[tuple[str, int, int, str]]:
    out = []
    for line in err.splitlines():
        m = LINE.match(line)
        if m:
            g = [x for x in m.groups() if x is not None]
            out.append((g[0], int(g[1]), int(g[2]), g[3]))
    return out


@pytest.mark.parametrize(
    "text, line, col, message",
    [
        (ACTION + "configAction: 33\n", 6, 1, "duplicate key 'configAction' (first at line 4)"),
        (
            ACTION.replace("timer: 10", "timer: .nan"),
            5,
            8,
            "bad value '.nan'; numbers must be finite",
        ),
        (
            ACTION.replace("timer: 10", "timer: 1e400"),
            5,
            8,
            "bad value '1e400'; numbers must be finite",
        ),
        (
            ACTION.replace("timer: 10", "timer: " + "9" * 400),
            5,
            8,
            "a whole number of 400 digits; at most 30",
        ),
        (
            ACTION.replace("moduleSelect: planning", "moduleSelect: [planning]"),
            1,
            15,
            "action: moduleSelect ['planning'] must be a module name: perception or planning",
        ),
        (
            ACTION.replace("timer: 10", "timr: 10"),
            5,
            1,
            "action: unknown field 'timr' (did you mean 'timer'?); allowed: moduleSelect",
        ),
        (
            ACTION.replace("configAction: 8", "configAction: &a 8") + "x: *a\n",
            4,
            15,
            "anchors and aliases (&name, *name) are not allowed",
        ),
        (ACTION.replace("timer: 10", "timer: !!python/name:os.system x"), 5, 8, "tag "),
        (ACTION.replace("timer: 10", "timer: [1"), 6, 1, "not valid YAML at line 6, column 1"),
        ("[" * 60 + "]" * 60 + "\n", 1, 51, "nested more than 50 levels deep"),
        (
            ACTION.replace("configAction: 8", "configAction: '" + "x" * 5000 + "'"),
            4,
            15,
            "(5000 characters)",
        ),
    ],
)
def test_each_kind_of_defect_is_one_positioned_line_and_exit_2(
    tmp_path, capsys, text, line, col, message
):
    rc, f = _check(tmp_path, text)
    err = capsys.readouterr().err
    assert rc == 2 and "Traceback" not in err
    lines = _lines(err)
    assert (f, line, col) in [(a, b, c) for a, b, c, _ in lines], err
    assert any(message in m for *_, m in lines), err
    assert len(err) < 2000  # a 5000-character value is not echoed back whole


def test_json_is_read_as_json_with_positions(tmp_path, capsys):
    good = json.dumps(yaml.safe_load(ACTION), indent="\t")  # tab-indented JSON is valid JSON
    assert _check(tmp_path, good, "p.json")[0] == 0
    assert (
        autoir.parse_text(
            "moduleSelect: planning\nnodeSelect: velocity_smoother\n"
            "paramSelect: max_vel\nconfigAction: 1e1\n"
        )[0].configAction
        == 10.0
    )
    rc, f = _check(tmp_path, good.replace('"timer": 10', '"timer": NaN, "timer": 3'), "p.json")
    err = capsys.readouterr().err
    assert rc == 2 and f"{f}:6:" in err and "duplicate key 'timer'" in err
    rc, f = _check(tmp_path, '{"moduleSelect": "planning",}', "p.json")
    assert rc == 2 and f"{f}:1:29: not valid JSON" in capsys.readouterr().err


def test_yaml_12_scalars_yes_no_off_stay_strings():
    doc = load.parse("a: [off, yes, TRUE, NO, 010, 1:30, 2024-01-01]\n", "f.yaml")
    assert doc.data == {"a": ["off", "yes", True, "NO", 10, "1:30", "2024-01-01"]}


def test_check_lists_every_problem_of_every_file(tmp_path, capsys):
    (tmp_path / "a.yaml").write_text(ACTION.replace("max_vel", "max_vell"))
    (tmp_path / "b.yaml").write_text(ACTION + "timer: 3\n")
    assert main(["check", str(tmp_path / "a.yaml"), str(tmp_path / "b.yaml")]) == 2
    files = {f for f, *_ in _lines(capsys.readouterr().err)}
    assert files == {str(tmp_path / "a.yaml"), str(tmp_path / "b.yaml")}


@pytest.fixture()
def cone_copy(tmp_path, monkeypatch):
    root = tmp_path / "scenarios"
    shutil.copytree(scenario.scenarios_dir() / "cone", root / "cone")
    monkeypatch.setenv("FLEXSIM_SCENARIOS", str(root))
    return root / "cone" / "scenario.yaml"


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("  native:\n", "  listed: [1, 2]\n  native:\n", "case listed: [1, 2] must be a mapping"),
        (
            "{autoir: opposite_lane.yaml, at: 35}",
            "{autoir: 5, at: 35}",
            "case opposite_lane: instruction 1: autoir 5 must be an AutoIR file name",
        ),
        (
            "sources: [net.nod.xml, net.edg.xml]",
            "sources: [5]",
            "field 'network.sources[0]': 5 must be a text string",
        ),
        ("seed: 42", "seed: " + "4" * 400, "a whole number of 400 digits"),
        (
            "duration_s: 90",
            "duration_s: 100000",
            "field 'duration_s': 100000 must be less than or equal to 86400",
        ),
        ("duration_s: 90", "duration_s: 90\nduration_s: 30", "duplicate key 'duration_s'"),
        (
            "{autoir: opposite_lane.yaml, at: 35}",
            "{autoir: opposite_lane.yaml, at: 95}",
            "case opposite_lane: instruction 1 at 95 s comes after the run ends at 90 s",
        ),
        (
            "routes: [routes.rou.xml]",
            "routes: [../pedestrian/routes.rou.xml]",
            "routes file '../pedestrian/routes.rou.xml' is outside the scenario folder",
        ),
        (
            'options: [--opposites.guess, "true"]',
            "options: [--output-file, /tmp/x.xml]",
            "netconvert option '--output-file' is not allowed",
        ),
        ("seed: 42", "sed: 42", "unknown field 'sed' (did you mean 'seed'"),
    ],
)
def test_a_bad_manifest_is_one_positioned_line_per_problem(cone_copy, capsys, old, new, message):
    text = cone_copy.read_text()
    assert old in text
    cone_copy.write_text(text.replace(old, new, 1))
    assert main(["scenarios"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = _lines(err)
    assert lines and all(f == str(cone_copy) for f, *_ in lines), err
    assert any(message in m for *_, m in lines), err


def test_a_manifest_lists_all_its_problems_at_once(cone_copy, capsys):
    text = cone_copy.read_text().replace("routes: [routes.rou.xml]", "routes: [/etc/passwd]")
    text = text.replace(
        "{autoir: opposite_lane.yaml, at: 35}", "{autoir: opposite_lane.yaml, at: 95}"
    )
    text = text.replace("{metric: collisions, max: 0}", "{metric: colisions, max: 0}", 1)
    cone_copy.write_text(text)
    assert main(["scenarios"]) == 2
    lines = _lines(capsys.readouterr().err)
    assert len(lines) == 3 and len({ln for _, ln, _, _ in lines}) == 3


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["run", "cone", "--duration", "nan"],
            "--duration: 'nan': must be a finite number of seconds",
        ),
        (
            ["run", "cone", "--autoir", "x.yaml", "--at", "nan"],
            "--at: 'nan': must be a finite number",
        ),
        (["run", "cone", "--seed", "1e400"], "--seed: '1e400' is not a whole number"),
        (["run", "cone", "--seed", "9" * 400], "is not a whole number from 0 to 2147483647"),
        (["drive", "cone", "--duration", "inf"], "must be a finite number of seconds"),
    ],
)
def test_non_finite_or_huge_numbers_on_the_command_line_exit_2(capsys, argv, message):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and message in err and "Traceback" not in err
    assert len(err.splitlines()) == 1 and len(err) < 200


def test_a_run_longer_than_a_day_and_a_late_instruction_are_refused(capsys):
    assert main(["run", "cone", "--duration", "86401"]) == 2
    assert "at most 86400 (a day)" in capsys.readouterr().err
    prog = str(scenario.scenarios_dir() / "cone" / "opposite_lane.yaml")
    assert main(["run", "cone", "--autoir", prog, "--at", "95"]) == 2
    assert "at 95 s comes after the run ends at 90 s" in capsys.readouterr().err


def test_a_sweep_file_lists_every_problem_positioned(tmp_path, capsys):
    f = tmp_path / "s.yaml"
    f.write_text(
        "scenario: cone\nprogram: {moduleSelect: planning, nodeSelect: behavior_path_planner, "
        "paramSelect: use_opposite_lane, configAction: TRUE}\nat_s: 30\n"
        "axes:\n  oncoming_vph: {values: [3, 1]}\n  speed: {values: [1]}\n"
        "safe: {min_ttc: 2}\n"
    )
    assert main(["sweep", str(f), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "unknown threshold 'min_ttc'" in err and f"{f}:7:8" in err
    f.write_text(f.read_text().replace("safe: {min_ttc: 2}\n", ""))
    assert main(["sweep", str(f), "--quiet"]) == 2
    lines = _lines(capsys.readouterr().err)
    assert [(ln, c) for _, ln, c, _ in lines] == [(5, 26), (6, 3)]  # the values, the unknown knob


def test_the_published_schemas_are_current_and_shipped_files_pass_them():
    jsonschema = pytest.importorskip("jsonschema")
    assert schema_files.stale() == [], "run `flexsim schema --write` to regenerate"
    root = scenario.scenarios_dir()
    shipped = {
        "autoir": [f for f in root.glob("*/*.yaml") if f.name != "scenario.yaml"],
        "scenario": list(root.glob("*/scenario.yaml")),
        "rules": list(rules.DEFAULT_DIR.glob("*.yaml")),
        "sweep": list(Path("sweeps").glob("*.yaml")),
        "experiments": [paper.EXPERIMENTS],
        "kb-entries": list((kb.kb_dir() / "entries").glob("*.yaml")),
        "kb-chatter": [kb.kb_dir() / "chatter.yaml"],
        "vocabulary": [kb.kb_dir() / "vocabulary.yaml"],
    }
    for stem, files in shipped.items():
        schema = json.loads((schema_files.SCHEMA_DIR / f"{stem}.schema.json").read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        assert files
        for f in files:
            jsonschema.validate(load.parse(f.read_text(), str(f)).data, schema)
    rules_schema = json.loads((schema_files.SCHEMA_DIR / "rules.schema.json").read_text())
    when = rules_schema["$defs"]["RuleDoc"]["properties"]["when"]["anyOf"][0]["properties"]
    assert set(when) == set(rules.CONDITION_FIELDS)  # the one vocabulary, completed by editors


# --- property-based: malformed documents of every schema -----------------------------------

_WORK = Path(tempfile.mkdtemp(prefix="flexsim-load-"))  # hypothesis examples share one folder
atexit.register(shutil.rmtree, _WORK, True)
_CONE = _WORK / "scenarios" / "cone"
shutil.copytree(scenario.scenarios_dir() / "cone", _CONE)
_KB = _WORK / "kb"  # a whole knowledge base: load() checks across files too
shutil.copytree(kb.kb_dir(), _KB, ignore=shutil.ignore_patterns("*.jsonl", "manual"))


def _sweep_base() -> dict:
    data = load.parse(Path("sweeps/cone.yaml").read_text(), "cone.yaml").data
    data["program"] = yaml.safe_load(
        (scenario.scenarios_dir() / "cone" / "opposite_lane.yaml").read_text()
    )
    return data


def _load_autoir(path: Path) -> None:
    autoir.load(path)


def _load_scenario(path: Path) -> None:
    target = _CONE / "scenario.yaml"
    target.write_text(path.read_text(encoding="utf-8", errors="replace"))
    scenario.load(_CONE)


def _load_rules(path: Path) -> None:
    _, problems = rules.parse_file(path.read_text(encoding="utf-8", errors="replace"), str(path))
    if problems:
        raise rules.RuleError(problems)


def _load_sweep(path: Path) -> None:
    spec.load(path)


def _load_experiments(path: Path) -> None:
    paper.load(path)


def _into_kb(name: str):
    def loader(path: Path) -> None:
        (_KB / name).write_text(path.read_text(encoding="utf-8", errors="replace"))
        try:
            if name == "vocabulary.yaml":
                vocabulary.load.__wrapped__(_KB)  # not the cached one: each example is new
            else:
                kb.load(root=_KB)
        finally:
            shutil.copy(kb.kb_dir() / name, _KB / name)

    return loader


SCHEMAS = {
    "autoir": (yaml.safe_load(ACTION), _load_autoir),
    "scenario": (
        load.parse((scenario.scenarios_dir() / "cone" / "scenario.yaml").read_text()).data,
        _load_scenario,
    ),
    "rules": (load.parse((rules.DEFAULT_DIR / "lane.yaml").read_text()).data, _load_rules),
    "sweep": (_sweep_base(), _load_sweep),
    "experiments": (load.parse(paper.EXPERIMENTS.read_text()).data, _load_experiments),
    "kb-entries": (
        load.read(kb.kb_dir() / "entries" / "speed.yaml").data,
        _into_kb("entries/speed.yaml"),
    ),
    "kb-chatter": (load.read(kb.kb_dir() / "chatter.yaml").data, _into_kb("chatter.yaml")),
    "vocabulary": (load.read(kb.kb_dir() / "vocabulary.yaml").data, _into_kb("vocabulary.yaml")),
    "autoir-json": (yaml.safe_load(ACTION), _load_autoir),
}

_scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(max_size=20),
    st.sampled_from(["", "off", "TRUE", "planning", "max_vel", "../x", "1e400", "x" * 300]),
)
_values = st.recursive(
    _scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=8), inner, max_size=3)
    ),
    max_leaves=6,
)


def _paths(d, prefix=()):
    out = [prefix] if prefix else []
    if isinstance(d, dict):
        for k, v in d.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out += _paths(v, (*prefix, i))
    return out


def _leaves(d):
    if isinstance(d, dict):
        for v in d.values():
            yield from _leaves(v)
    elif isinstance(d, list):
        for v in d:
            yield from _leaves(v)
    else:
        yield d


def _set(d, path, value):
    for p in path[:-1]:
        d = d[p]
    if value is _DELETE:
        del d[path[-1]]
    else:
        d[path[-1]] = value


_DELETE = object()


@st.composite
def bad_documents(draw, base, as_json=False):
    """(text, must_refuse): 1-3 mutations of a valid document, dumped, then 0-2 raw damages."""
    data = copy.deepcopy(base)
    must_refuse = False
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(data)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        op = draw(st.sampled_from(["retype", "unknown", "nonfinite", "wrap", "delete"]))
        if op == "retype":
            _set(data, path, draw(_values))
        elif op == "unknown" and isinstance(data, dict):
            data[draw(st.sampled_from(["colour", "seeds", "timr", "whne"]))] = draw(_scalars)
        elif op == "nonfinite":
            _set(data, path, draw(st.sampled_from([float("nan"), float("inf"), -float("inf")])))
        elif op == "wrap":
            depth = draw(st.integers(40, 120))
            v = "x"
            for _ in range(depth):
                v = [v]
            _set(data, path, v)
        elif op == "delete":
            _set(data, path, _DELETE)
    # a later mutation may have replaced the non-finite number: judge the final document
    must_refuse = any(isinstance(v, float) and not math.isfinite(v) for v in _leaves(data))
    if as_json:  # JSON writes NaN/Infinity, which JSON readers commonly accept
        text = json.dumps(data, indent=draw(st.sampled_from([None, 2, "\t"])))
        if draw(st.booleans()) and isinstance(data, dict) and data and text.startswith("{"):
            text = "{" + json.dumps(next(iter(data))) + ": 1, " + text[1:]
            must_refuse = True
        return text, must_refuse
    text = yaml.safe_dump(
        data, default_flow_style=draw(st.booleans()), sort_keys=False, width=10**6
    )
    for damage in draw(
        st.lists(st.sampled_from(["dup", "tab", "alias", "longint", "half", "bell"]), max_size=2)
    ):
        lines = text.splitlines(keepends=True)
        if (
            damage == "dup"
            and isinstance(data, dict)
            and data
            and lines
            and not text.startswith("{")
        ):
            key = next(iter(data))
            text += f"\n{key}: 1\n"
            must_refuse = True
        elif damage == "tab" and lines:
            i = draw(st.integers(0, len(lines) - 1))
            lines[i] = "\t" + lines[i]
            text = "".join(lines)
        elif damage == "alias":
            text = "&a " + text if not text.startswith(("{", "[")) else text + "\n*a\n"
        elif damage == "longint":
            text += "\nbig: " + "7" * 5000 + "\n"
        elif damage == "half" and lines and not must_refuse:  # would cut what must be refused
            i = draw(st.integers(0, len(lines) - 1))
            text = "".join(lines[:i]) + lines[i][: len(lines[i]) // 2]
        elif damage == "bell":
            text = text.replace(":", ":\x07", 1)
    return text, must_refuse


POSITIONED = re.compile(r"^\S+?:\d+:\d+: \S")


@pytest.mark.parametrize("kind", list(SCHEMAS))
def test_malformed_documents_are_refused_positioned_never_a_traceback(kind):
    base, loader = SCHEMAS[kind]
    name = {"sweep": "cone.yaml", "autoir-json": "autoir.json"}.get(kind, f"{kind}.yaml")
    target = _WORK / name
    counts = {"refused": 0, "accepted": 0}

    @settings(
        max_examples=200,
        deadline=None,
        suppress_health_check=list(HealthCheck),
        phases=[Phase.explicit, Phase.reuse, Phase.generate],
        database=None,
        print_blob=True,
    )
    @given(bad_documents(base, as_json=kind.endswith("json")))
    def run(case):
        text, must_refuse = case
        target.write_text(text, encoding="utf-8")
        try:
            loader(target)
        except UserError as exc:  # anything else escapes and fails the test with its traceback
            problems = getattr(exc, "problems", None) or [str(exc)]
            assert all(POSITIONED.match(p) for p in problems), problems
            counts["refused"] += 1
            return
        assert not must_refuse, f"accepted a duplicate key or a non-finite number:\n{text[:500]}"
        counts["accepted"] += 1

    run()
    assert counts["refused"] > 0
