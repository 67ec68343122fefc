"""The rule base's former single module, kept as an import surface: ``from flexsim.rules import
base as rules`` keeps working. The code lives in rooms named after their concepts:

- :mod:`flexsim.rules.model`: rules, probes, match results, the indexed rule base;
- :mod:`flexsim.rules.conditions`: the condition compiler and the contradiction checks;
- :mod:`flexsim.rules.load`: reading and validating the rule files;
- :mod:`flexsim.rules.render`: the tree and the Markdown table.
"""

from __future__ import annotations

from flexsim.core.conditions import FIELDS as CONDITION_FIELDS
from flexsim.rules.conditions import STOPPED_SPEED_MPS, compile_condition, contradictions
from flexsim.rules.load import DEFAULT_DIR, RuleDoc, RuleFileDoc, load, parse_document, parse_file
from flexsim.rules.model import (
    DIRECTIONS,
    Failure,
    MatchResult,
    Probe,
    Rule,
    RuleBase,
    RuleError,
    build,
)

__all__ = [
    "CONDITION_FIELDS",
    "DEFAULT_DIR",
    "DIRECTIONS",
    "STOPPED_SPEED_MPS",
    "Failure",
    "MatchResult",
    "Probe",
    "Rule",
    "RuleBase",
    "RuleDoc",
    "RuleError",
    "RuleFileDoc",
    "build",
    "compile_condition",
    "contradictions",
    "load",
    "parse_document",
    "parse_file",
]
