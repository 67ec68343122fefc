"""``flexsim schema --write``: the input formats as JSON Schema files, for editors and outside checks.

The schemas are generated from the pydantic models the loaders validate with, so the two cannot
drift (``--check``, run by the tests, fails when a file is stale). Editors that speak the YAML
language server complete and check a file given a first line such as
``# yaml-language-server: $schema=../../schemas/scenario.schema.json``. The loader still decides:
finiteness, the catalog, ranges and cross-field rules are not all expressible in JSON Schema.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

SCHEMA_DIR = Path(__file__).resolve().parents[1] / "data" / "schemas"


def models() -> dict[str, tuple[Any, str]]:
    """File stem -> (pydantic model, title)."""
    from flexsim.core.autoir import ProgramDoc
    from flexsim.harness.paper import ExperimentsDoc
    from flexsim.harness.scenario import ScenarioDoc
    from flexsim.rules.load import RuleFileDoc
    from flexsim.sweep.spec import SweepDoc
    from flexsim.translate.kb import ChatterDoc, EntriesFileDoc
    from flexsim.translate.vocabulary import VocabularyDoc

    return {
        "autoir": (ProgramDoc, "flexsim AutoIR program"),
        "scenario": (ScenarioDoc, "flexsim scenario manifest (scenarios/<name>/scenario.yaml)"),
        "rules": (RuleFileDoc, "flexsim rule file (rules/<family>.yaml)"),
        "sweep": (SweepDoc, "flexsim sweep file (sweeps/<name>.yaml)"),
        "experiments": (ExperimentsDoc, "flexsim paper experiments (experiments/paper.yaml)"),
        "kb-entries": (EntriesFileDoc, "flexsim knowledge-base entries (kb/entries/<family>.yaml)"),
        "kb-chatter": (ChatterDoc, "flexsim knowledge-base small talk (kb/chatter.yaml)"),
        "vocabulary": (VocabularyDoc, "flexsim translator vocabulary (kb/vocabulary.yaml)"),
    }


def render() -> dict[str, str]:
    """File name -> its text."""
    from flexsim.core import load

    return {
        f"{stem}.schema.json": json.dumps(load.schema(model, title), indent=2) + "\n"
        for stem, (model, title) in models().items()
    }


def stale(directory: Path = SCHEMA_DIR) -> list[str]:
    """The schema files that are missing or differ from what the models generate."""
    return [
        name
        for name, text in render().items()
        if not (directory / name).is_file()
        or (directory / name).read_text(encoding="utf-8") != text
    ]


def write(directory: Path = SCHEMA_DIR) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    out = []
    for name, text in render().items():
        (directory / name).write_text(text, encoding="utf-8")
        out.append(directory / name)
    return out
