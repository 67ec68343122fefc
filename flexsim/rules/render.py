"""The rule base as people read it: the tree (``flexsim rules``) and a Markdown table (README)."""

from __future__ import annotations

from pathlib import Path

from flexsim.rules.model import Probe, RuleBase


def markdown_table(rb: RuleBase) -> str:
    """The rules as a Markdown table (README, ``flexsim rules --markdown``)."""
    rows = [
        "| action | rule | loosens | conditions (all must hold) | max timer | why |",
        "|---|---|---|---|---|---|",
    ]
    for r in rb.rules:
        groups: dict[str, list[str]] = {}
        for pr in r.probes:
            groups.setdefault(pr.name.split(".", 1)[0], []).append(pr.expected)
        conds = "; ".join(f"{c}: {', '.join(e)}" for c, e in groups.items()) or "none"
        why = " ".join(r.why.split()).replace("|", "/")
        rows.append(
            f"| `{r.param}` {r.index_text} | `{r.id}` | {'yes' if r.loosens else 'no'} | "
            f"{conds} | {r.max_timer_s:g} s | {why} |"
        )
    return "\n".join(rows)


def tree_text(rb: RuleBase) -> str:
    """The tree as indented text (``flexsim rules``)."""
    out = []
    for module, nodes in rb.tree.items():
        out.append(module)
        for node, params in nodes.items():
            out.append(f"  {node}")
            for param, keys in params.items():
                out.append(f"    {param}")
                for rules in keys.values():
                    for r in rules:
                        flag = "loosens" if r.loosens else "tightens"
                        out.append(
                            f"      {r.index_text}  [{r.id}]  {flag}, timer <= {r.max_timer_s:g} s"
                            f"  ({_short(r.file)})"
                        )
                        out.append(f"          why: {r.why}")
                        if not r.probes:
                            out.append("          (no conditions)")
                        groups: dict[str, list[Probe]] = {}
                        for pr in r.probes:
                            groups.setdefault(pr.name.split(".", 1)[0], []).append(pr)
                        for cname, prs in groups.items():
                            out.append(
                                f"          {cname}: " + "; ".join(pr.expected for pr in prs)
                            )
                            out.append(f"              ({prs[0].why})")
                        if r.watch is not None:
                            out.append(f"          {r.watch.describe()}")
    return "\n".join(out)


def _short(path: str) -> str:
    """A rule file's path relative to the working directory when it is inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd()))
    except ValueError:
        return path
