"""Rule-base generation sweeps (issue 6): grid -> runs -> outcomes -> derived rule.

- :mod:`flexsim.sweep.spec`: sweep files and the scenario knobs they vary, checked with located errors;
- :mod:`flexsim.sweep.point`: one point = one headless run (``validator=None``), its safety
  metrics, the ego's status when the program is submitted, and the outcome class;
- :mod:`flexsim.sweep.execute`: a local process pool forked from a preloaded fork server (one
  libsumo per process; :mod:`flexsim.sweep.preload`) or Ray,
  every finished point appended to ``points.jsonl`` so an interrupted sweep resumes;
- :mod:`flexsim.sweep.derive`: the largest all-safe axis-aligned region and its margins, then
  bounds on rule conditions (pure);
- :mod:`flexsim.sweep.ruleout` / :mod:`flexsim.sweep.report` / :mod:`flexsim.sweep.plot`: the
  rule in the ``rules/`` format, results as CSV and Parquet, the heatmap;
- :mod:`flexsim.cli.sweep`: ``flexsim sweep FILE``.
"""
