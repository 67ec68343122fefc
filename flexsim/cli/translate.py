"""``flexsim translate`` and ``flexsim eval``: argument helpers and the two commands."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

from rich.table import Table

from flexsim.core import autoir
from flexsim.core.errors import UserError
from flexsim.translate.kb import KB_KINDS, kb_dir

EXIT_OK, EXIT_FAILED = 0, 1


def add_backend_args(p: argparse.ArgumentParser) -> None:
    """Backend selection, shared by ``translate`` and ``eval`` (flags win over environment)."""
    p.add_argument(
        "--backend",
        choices=("offline", "llm"),
        default=os.environ.get("FLEXSIM_BACKEND", "offline"),
        help="offline (default: no network, no model download) or llm (LangChain chat model)",
    )
    p.add_argument(
        "--kb",
        choices=KB_KINDS,
        default="ours",
        help="knowledge base: ours (scenario entries) or manual (Autoware-manual prose, the baseline)",
    )
    g = p.add_argument_group("LLM backend (also from FLEXSIM_LLM_* environment variables)")
    g.add_argument(
        "--llm-provider",
        choices=("openai", "ollama"),
        help="openai: any OpenAI-compatible server "
        "(vLLM, llama.cpp, DashScope); ollama: an Ollama server [FLEXSIM_LLM_PROVIDER, default openai]",
    )
    g.add_argument(
        "--llm-base-url",
        metavar="URL",
        help="server URL, e.g. http://localhost:8000/v1 [FLEXSIM_LLM_BASE_URL]",
    )
    g.add_argument(
        "--llm-model", metavar="NAME", help="model name, e.g. qwen-max [FLEXSIM_LLM_MODEL]"
    )
    g.add_argument(
        "--llm-api-key-env",
        metavar="VAR",
        help="environment variable holding the API key "
        "[FLEXSIM_LLM_API_KEY_ENV, default FLEXSIM_LLM_API_KEY]",
    )
    g.add_argument(
        "--llm-timeout",
        metavar="SECONDS",
        type=float,
        help="per request [FLEXSIM_LLM_TIMEOUT, default 30]",
    )
    g.add_argument(
        "--relevance-prompt",
        choices=("cot", "simple"),
        default="cot",
        help="relevance prompt of the LLM backend: the paper's CoT few-shot (default) or the plain baseline",
    )


def _build(args: argparse.Namespace):
    from flexsim.translate import build

    llm = None
    if args.backend == "llm":
        from flexsim.translate.llm import LLMConfig

        llm = LLMConfig.from_env(
            provider=args.llm_provider,
            base_url=args.llm_base_url,
            model=args.llm_model,
            api_key_env=args.llm_api_key_env,
            timeout_s=args.llm_timeout,
        )
    return build(args.backend, args.kb, llm=llm, relevance_prompt=args.relevance_prompt)


def build_translator(args: argparse.Namespace):
    """The translator the backend flags ask for (``flexsim run --say`` and ``drive`` share it)."""
    return _build(args)


# --- translate -------------------------------------------------------------------------------


def translate_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("text", nargs="?", help="the sentence to translate (omit with --jsonl)")
    p.add_argument(
        "--jsonl",
        action="store_true",
        help="batch: one instruction per stdin line -> one JSON object per stdout line, nothing else",
    )
    p.add_argument(
        "--json", action="store_true", help="print the single result as the batch JSON object"
    )
    add_backend_args(p)


def translate(args: argparse.Namespace) -> int:
    if args.jsonl and args.text:
        raise UserError("give either TEXT or --jsonl (instructions on standard input), not both")
    if not args.jsonl and not args.text:
        raise UserError(
            'give the sentence to translate, e.g. flexsim translate "slow down to 30 km/h", or --jsonl'
        )
    t = _build(args)
    if args.jsonl:
        from flexsim.translate.result import read_lines

        out = sys.stdout
        for text, refused in read_lines(getattr(sys.stdin, "buffer", sys.stdin)):
            res = refused or t.translate(text)
            out.write(json.dumps(res.to_json()) + "\n")
            out.flush()
        return EXIT_OK
    res = t.translate(args.text)
    if args.json:
        print(json.dumps(res.to_json()))
        return EXIT_OK
    if res.program:
        print(autoir.dump_yaml(res.program), end="")
    else:
        print("# no program")
    print(f"# relevant: {str(res.relevant).lower()}")
    if res.reason:
        print(f"# reason: {res.reason}")
    print(f"# backend: {t.name}, kb: {args.kb}, {res.timings_ms.get('total', 0):.0f} ms")
    for line in res.why:
        print(f"# why: {line}")
    return EXIT_OK


# --- eval ------------------------------------------------------------------------------------


def eval_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--dataset",
        metavar="FILE.jsonl",
        default=None,
        help="gold dataset (default kb/dataset.jsonl)",
    )
    p.add_argument(
        "--json", metavar="FILE.json", help="also write the scores and the failures as JSON"
    )
    p.add_argument(
        "--failures",
        type=int,
        default=10,
        metavar="N",
        help="print the first N failures (default 10)",
    )
    p.add_argument("--no-targets", action="store_true", help="exit 0 even when a target is missed")
    add_backend_args(p)


def evaluate(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    from rich.text import Text

    from flexsim.cli.outputs import writable
    from flexsim.cli.text import plain
    from flexsim.translate import evaluate as ev

    writable(args.json, "--json")  # before the evaluation, not after it
    items = ev.load_dataset(args.dataset or kb_dir() / "dataset.jsonl")
    err = Console(stderr=True)
    t0 = time.perf_counter()
    t = _build(args)
    startup = time.perf_counter() - t0
    index_s = getattr(getattr(t, "retriever", None), "startup_s", float("nan"))
    built = getattr(getattr(t, "retriever", None), "built", False)
    with Progress(
        TextColumn("translating"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=err,
        transient=True,
    ) as bar:
        task = bar.add_task("eval", total=len(items))
        scores = ev.evaluate(items, t.translate, progress=lambda: bar.advance(task))
    scores.startup_s = startup
    con = Console()  # the terminal's width (80 in a log): every table below fits in 80
    con.print(score_table(scores, t.name, args.kb))
    con.print(ev.summary_line(scores))
    con.print(per_param_table(scores))
    con.print(
        f"relevance accuracy {100 * scores.relevance:.1f}% ({scores.relevance_right}/{scores.n_items}); "
        f"unsupported refused {scores.unsupported_right}/{scores.n_unsupported}; irrelevant refused "
        f"{scores.irrelevant_right}/{scores.n_irrelevant}; invalid programs emitted {scores.invalid_programs}"
    )
    lat = Table(title="latency per instruction after start-up (ms)")
    for col in ("stage", "mean", "p95", "max"):
        lat.add_column(col, justify="right")
    for stage in ("relevance", "retrieval", "generation", "total"):
        if stage in scores.latencies:
            lat.add_row(stage, *(f"{x:.1f}" for x in scores.latency(stage)))
    con.print(lat)
    con.print(
        f"start-up {startup:.2f} s (index {'built' if built else 'loaded'} in {index_s:.2f} s)"
    )
    for f in scores.failures[: args.failures]:
        got = f["got"]
        # the sentence and the programs are long: each on its own lines, wrapped under an indent
        con.print(f"[red]miss[/red] line {f['line']} ({plain(f['kind'])}):", highlight=False)
        body = [
            plain(repr(f["text"])),
            f"gold {plain(json.dumps(f['gold']))}",
            (
                f"got  relevant={got['relevant']} {plain(json.dumps(got['program']))} "
                f"{plain(got['reason'] or '')}"
            ),
        ]
        if f["wrong"]:
            body.append(f"[red]acted wrongly:[/red] {plain(', '.join(f['wrong']))}")
        for line in body:
            for part in con.render_str(line, highlight=False).wrap(con, max(20, con.width - 5)):
                part.rstrip()
                con.print(Text("     ") + part, soft_wrap=True)
    if args.json:
        Path(args.json).write_text(
            json.dumps({"backend": t.name, "kb": args.kb, **scores.to_json()}, indent=1)
        )
    if args.kb == "ours" and not args.no_targets:
        # Accuracy only: latency on a shared machine is a benchmark figure
        # (benchmarks/bench_translate.py), never a pass/fail check that load can flip.
        missed = scores.missed_targets()
        if missed:
            con.print("[red]targets missed:[/red] " + "; ".join(missed))
            return EXIT_FAILED
        con.print("targets met")
    return EXIT_OK


# the paper's Table 1, for comparison: moduleSelect, nodeSelect, paramSelect, configAction,
# overall, timer
PAPER = {
    "paper: our KB": ("95.5%", "95.5%", "93.5%", "87%", "87%", "-"),
    "paper: manual": ("81%", "64.5%", "50%", "32%", "32%", "-"),
}


def score_table(s: Any, backend: str, kb: str) -> Table:
    """Accuracy per AutoIR field beside the paper's, one row per field so that it fits in 80
    columns with every field name whole (a column per field took 94)."""
    from flexsim.translate import evaluate as ev

    t = Table(
        title=f"instruction translation: backend {backend}, kb {kb}, "
        f"{s.n_program} items with a program"
    )
    t.add_column("field", no_wrap=True)
    t.add_column(f"{kb} ({backend})", justify="right")
    for name in PAPER:
        t.add_column(name, justify="right", style="dim")
    fields = (*ev.FIELDS, "overall", "timer")
    for i, k in enumerate(fields):
        t.add_row(k, f"{100 * s.rate(k):.1f}%", *(paper[i] for paper in PAPER.values()))
    return t


def per_param_table(s: Any) -> Table:
    """A rich table, 80 columns: per gold parameter, items, right, acted wrongly, inverted."""
    t = Table(title="per parameter (gold)")
    for col in ("parameter", "items", "right", "acted wrongly", "inverted"):
        t.add_column(col, justify="right" if col != "parameter" else "left")
    for k, (n, right, wrong, inv) in sorted(s.per_param.items()):
        t.add_row(k, str(n), f"{100 * right / n:.0f}%", str(wrong), str(inv))
    return t
