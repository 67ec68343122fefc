"""``flexsim paper``: the paper's experiment tables, reproduced on SUMO, beside the paper's claims.

The experiments are data (``experiments/paper.yaml``): a scenario case, a sentence said at a
time, behavioural goals measured in the simulation. For each sentence flexsim translates it (in
the loop, with the situation of that moment), validates it against the rule base, executes it,
and judges the run by the goals; the native ADS runs the same case with nothing said. The
verdict compares the yes/no columns with the paper's; rule-matching cost per round and the
end-to-end latency from sentence to activation are reported beside the paper's figures.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field

from flexsim.core import autoir, catalog, limits, resources
from flexsim.core import load as loading
from flexsim.core.errors import ProblemsError, UserError
from flexsim.core.load import Strict
from flexsim.harness import metrics, scenario
from flexsim.harness.loop import RunResult, run
from flexsim.harness.metrics import Expectation
from flexsim.harness.scenario import ExpectDoc
from flexsim.translate.speech import Speech, said

EXPERIMENTS = resources.data("experiments", "paper.yaml")
PAPER_RULE_MS = 0.77  # the paper's worst rule-matching delay per round


@dataclass(frozen=True)
class Experiment:
    table: str  # "simulation" or "real_vehicle"
    name: str
    scenario: str
    case: str
    at_s: float
    goal: tuple[Expectation, ...]
    paper: dict[str, Any]
    sentences: tuple[str, ...]
    duration_s: float | None = None
    params: dict[str, Any] = field(default_factory=dict)


@dataclass
class Row:
    experiment: Experiment
    sentence: str
    program: autoir.Program
    relevant: bool
    rule: str | None
    handled: bool
    goals: list[metrics.Check]
    translation_ms: float | None
    activation_after_s: float | None  # simulated seconds from the sentence to activation
    autoir_as_paper: bool
    result: RunResult


class SimulationPaperDoc(Strict):
    """What the paper's Table 2 reports for a row."""

    autoir: autoir.ProgramSpec
    rule: str
    flexsim: bool = Field(description="true or false")
    native: bool = Field(description="true or false")


class RealVehiclePaperDoc(Strict):
    """What the paper's Table 3 reports for a row."""

    autoir: autoir.ProgramSpec
    rule: str
    executed: bool = Field(description="true or false")


class _ExperimentDoc(Strict):
    experiment: str
    scenario: str = Field(description="a scenario name")
    case: str = Field(description="a case of that scenario")
    at: Annotated[
        float, Field(ge=0, le=limits.MAX_RUN_S, description="a simulation time in seconds")
    ]
    goal: list[ExpectDoc] = Field(min_length=1, description="the behavioural goals (expectations)")
    sentences: list[Annotated[str, Field(min_length=1)]] = Field(min_length=1)
    duration_s: (
        Annotated[
            float,
            Field(gt=0, le=limits.MAX_RUN_S, description="a number of seconds, at most a day"),
        ]
        | None
    ) = None
    params: dict[str, bool | str | float] = Field(default_factory=dict)


class SimulationDoc(_ExperimentDoc):
    paper: SimulationPaperDoc


class RealVehicleDoc(_ExperimentDoc):
    paper: RealVehiclePaperDoc


class ExperimentsDoc(Strict):
    """``experiments/paper.yaml``: the paper's two tables of experiments."""

    simulation: list[SimulationDoc] = Field(default_factory=list)
    real_vehicle: list[RealVehicleDoc] = Field(default_factory=list)


class ExperimentsError(ProblemsError, UserError):
    what = "experiments file"


def _label(path: tuple) -> tuple[str, str]:
    if len(path) >= 2 and path[0] in TABLES and isinstance(path[1], int):
        return f"{path[0]} experiment {path[1] + 1}: ", loading.dotted(path[2:])
    return "", loading.dotted(path)


def load(path: Path = EXPERIMENTS) -> list[Experiment]:
    """Read and check the experiments; every problem listed with its line and column."""
    try:
        doc = loading.read(path, "experiments file")
    except loading.LoadError as exc:
        raise ExperimentsError(exc.problems, str(path)) from None
    data = doc.data
    if (
        not isinstance(data, dict)
        or set(data) - set(TABLES)
        or not any(data.get(t) for t in TABLES)
    ):
        other = sorted(map(str, set(data) - set(TABLES))) if isinstance(data, dict) else []
        where = doc.where((other[0],) if other else (), key=True)
        raise ExperimentsError(
            [
                f"{where}: an experiments file is a mapping with the tables "
                f"{', '.join(TABLES)}, each a list of experiments"
                + (f"; unknown: {', '.join(other)}" if other else "")
            ],
            str(path),
        )
    try:
        m = loading.check(doc, ExperimentsDoc, _label)
    except loading.LoadError as exc:
        raise ExperimentsError(exc.problems, str(path)) from None
    assert isinstance(m, ExperimentsDoc)
    out, problems = [], []
    for table in TABLES:
        for i, e in enumerate(getattr(m, table)):
            at = (table, i)
            where = f"{table} experiment {i + 1}"
            try:
                out.append(_experiment(table, e, doc, at, where))
            except UserError as exc:
                problems += loading.located(
                    getattr(exc, "problems", None) or [str(exc)], doc.where(at)
                )
    if problems:
        raise ExperimentsError(problems, str(path))
    return out


TABLES = ("simulation", "real_vehicle")


def _experiment(
    table: str, e: _ExperimentDoc, doc: loading.Document, at: tuple, where: str
) -> Experiment:
    autoir.from_document(doc, (*at, "paper", "autoir"))
    goal = []
    for j, g in enumerate(e.goal):
        expectation = Expectation(
            g.metric, dict(g.args), g.equals, g.min, g.max, g.approx, g.tol, g.why
        )
        try:
            metrics.validate(expectation, f"{where}: goal {j + 1}")
        except UserError as exc:
            raise UserError(f"{doc.where((*at, 'goal', j, 'metric'))}: {exc}") from None
        goal.append(expectation)
    try:
        sc = scenario.get(e.scenario)
        sc.case(e.case)
    except UserError as exc:
        raise UserError(f"{doc.where((*at, 'scenario'))}: {where}: {exc}") from None
    params = {
        n: autoir.parse_start_value(
            n, v, f"{doc.where((*at, 'params', n), key=True)}: {where}: params"
        )
        for n, v in e.params.items()
    }
    run_s = e.duration_s or sc.case(e.case).duration_s or sc.duration_s
    for p in limits.late_instructions([(e.at, "the sentence")], run_s):
        raise UserError(f"{doc.where((*at, 'at'))}: {where}: {p}")
    paper = e.paper.model_dump(mode="python")
    paper["autoir"] = doc.get((*at, "paper", "autoir"))
    return Experiment(
        table,
        e.experiment,
        sc.name,
        e.case,
        float(e.at),
        tuple(goal),
        paper,
        tuple(e.sentences),
        e.duration_s,
        params,
    )


def _matches_paper(program: autoir.Program, paper_autoir: dict[str, Any]) -> bool:
    """Module, node, param as the paper's; the value equal, or for a vague request on the same
    side of the default (the paper's 3.0 m and 5.0 s are one choice of "larger" and "longer")."""
    gold = autoir.from_data(paper_autoir)[0]
    for a in program:
        if (a.moduleSelect, a.nodeSelect, a.paramSelect) != (
            gold.moduleSelect,
            gold.nodeSelect,
            gold.paramSelect,
        ):
            continue
        if a.configAction == gold.configAction:
            return True
        p = catalog.get(a.paramSelect)
        if p.kind == "float" and a.configMode == "set":
            return (a.configAction - p.default) * (gold.configAction - p.default) > 0  # type: ignore[operator]
    return False


def run_sentence(e: Experiment, sentence: str, speech: Speech) -> Row:
    sc = scenario.get(e.scenario)
    case = sc.case(e.case)
    r = run(
        sc,
        case,
        submissions=[said(e.at_s, sentence, "paper")],
        duration_s=e.duration_s,
        params=dict(e.params),
        speech=speech,
    )
    tr = next(ev for ev in r.events if ev.kind == "translated")
    program = autoir.from_data(tr.data["program"]) if tr.data["program"] else ()
    applied = [ev for ev in r.events if ev.kind == "applied"]
    goals = [metrics.check(r, g) for g in e.goal]
    handled = bool(program) and all(g.passed for g in goals) and r.error is None
    return Row(
        e,
        sentence,
        program,
        bool(tr.data["relevant"]),
        applied[0].data.get("rule") if applied else None,
        handled,
        goals,
        tr.data.get("latency_ms"),
        round(applied[0].time_s - e.at_s, 2) if applied else None,
        _matches_paper(program, e.paper["autoir"]),
        r,
    )


def run_native(e: Experiment) -> tuple[bool, RunResult]:
    sc = scenario.get(e.scenario)
    r = run(sc, sc.case(e.case), duration_s=e.duration_s, params=dict(e.params))
    return all(metrics.check(r, g).passed for g in e.goal), r


def reproduce(speech: Speech, experiments: list[Experiment]) -> dict[str, Any]:
    rows: list[Row] = []
    natives: dict[str, tuple[bool, RunResult]] = {}
    for e in experiments:
        if e.table == "simulation":
            natives[e.name] = run_native(e)
        for s in e.sentences:
            rows.append(run_sentence(e, s, speech))
    return {"rows": rows, "natives": natives}
