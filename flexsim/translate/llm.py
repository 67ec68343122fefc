"""The LLM backend: relevance and generation by a chat model through LangChain.

Relevance uses the paper's prompt (a task description plus Q&A examples with reasoning,
``prompts/relevance_cot.txt``) or the plain baseline (``prompts/relevance_simple.txt``). Generation
uses a structured prompt (``prompts/generate.txt``) with the catalog and the entries retrieved from
the same knowledge base as the offline backend. The answer must pass :func:`flexsim.core.autoir.from_data`;
an invalid one is sent back once with the error, then refused with a reason.

Any OpenAI-compatible server (vLLM, llama.cpp server, DashScope's compatible mode for Qwen as in the
paper) through ``langchain_openai.ChatOpenAI(base_url=...)``, or Ollama through ``ChatOllama``.
"""

from __future__ import annotations

import json
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from flexsim.core import autoir, catalog
from flexsim.core.errors import UserError
from flexsim.translate import licensing, limits
from flexsim.translate.kb import KnowledgeBase
from flexsim.translate.result import Result
from flexsim.translate.retrieval import Retriever

PROMPTS = Path(__file__).with_name("prompts")
PROVIDERS = ("openai", "ollama")
RELEVANCE_PROMPTS = ("cot", "simple")


class LLMError(UserError):
    """The LLM server could not be reached, timed out or failed: a configuration problem."""


@dataclass(frozen=True)
class LLMConfig:
    provider: str = "openai"
    base_url: str | None = None
    model: str | None = None
    api_key_env: str = "FLEXSIM_LLM_API_KEY"
    timeout_s: float = 30.0
    temperature: float = 0.0

    @classmethod
    def from_env(cls, **flags: Any) -> LLMConfig:
        """Flags win; then ``FLEXSIM_LLM_PROVIDER``, ``_BASE_URL``, ``_MODEL``, ``_API_KEY_ENV``, ``_TIMEOUT``."""
        env = os.environ
        timeout = flags.get("timeout_s") or env.get("FLEXSIM_LLM_TIMEOUT") or 30.0
        try:
            timeout = float(timeout)
        except ValueError:
            raise LLMError(f"FLEXSIM_LLM_TIMEOUT {timeout!r} must be a number of seconds") from None
        cfg = cls(
            provider=flags.get("provider") or env.get("FLEXSIM_LLM_PROVIDER") or "openai",
            base_url=flags.get("base_url") or env.get("FLEXSIM_LLM_BASE_URL"),
            model=flags.get("model") or env.get("FLEXSIM_LLM_MODEL"),
            api_key_env=flags.get("api_key_env")
            or env.get("FLEXSIM_LLM_API_KEY_ENV")
            or "FLEXSIM_LLM_API_KEY",
            timeout_s=timeout,
        )
        cfg.check()
        return cfg

    def check(self) -> None:
        if self.provider not in PROVIDERS:
            raise LLMError(
                f"LLM provider {self.provider!r} is not supported{catalog.suggest(self.provider, PROVIDERS)}; "
                f"use one of {', '.join(PROVIDERS)}"
            )
        if not self.model:
            raise LLMError(
                "the LLM backend needs a model: pass --llm-model NAME or set FLEXSIM_LLM_MODEL "
                "(e.g. qwen-max on DashScope, llama3.1 on Ollama)"
            )
        if self.provider == "openai" and not self.base_url:
            raise LLMError(
                "the openai provider needs a server: pass --llm-base-url URL or set FLEXSIM_LLM_BASE_URL "
                "(e.g. http://localhost:8000/v1 for vLLM, "
                "https://dashscope.aliyuncs.com/compatible-mode/v1 for Qwen)"
            )
        if not self.timeout_s > 0:
            raise LLMError(f"LLM timeout {self.timeout_s!r} must be more than 0 seconds")

    def chat_model(self) -> Any:
        if self.provider == "ollama":
            from langchain_ollama import ChatOllama

            kw = {"base_url": self.base_url} if self.base_url else {}
            return ChatOllama(
                model=self.model,
                temperature=self.temperature,
                client_kwargs={"timeout": self.timeout_s},
                **kw,
            )
        from langchain_openai import ChatOpenAI

        key = os.environ.get(self.api_key_env) or os.environ.get("OPENAI_API_KEY") or "not-needed"
        return ChatOpenAI(
            model=self.model,
            base_url=self.base_url,
            api_key=key,
            temperature=self.temperature,
            timeout=self.timeout_s,
            max_retries=0,
        )


def load_prompt(name: str) -> str:
    return (PROMPTS / f"{name}.txt").read_text(encoding="utf-8")


def catalog_text() -> str:
    lines = []
    for p in catalog.PARAMS:
        rng = f", range {p.low:g} to {p.high:g}" if p.kind == "float" else ""
        kind = "enum " + "|".join(p.choices) if p.kind == "enum" else p.kind
        lines.append(
            f"- {p.module} / {p.node} / {p.name}: {kind}, default {p.format(p.default)}, unit {p.unit}{rng}. {p.effect}"
        )
    return "\n".join(lines)


_ANSWER = re.compile(r"answer\s*:\s*(yes|no)\b", re.IGNORECASE)


def parse_relevance(text: str) -> bool | None:
    """The last "Answer: yes/no" of a reply; None when there is none."""
    found = _ANSWER.findall(text)
    if found:
        return found[-1].lower() == "yes"
    t = text.strip().lower()
    if t in ("yes", "no"):
        return t == "yes"
    return None


def parse_program(text: str) -> tuple[Any, str | None]:
    """The JSON object of a reply (fenced or bare): ``(program data, reason)``; ValueError if none."""
    m = re.search(r"```(?:json)?\s*(.*?)```", text, re.DOTALL)
    body = m.group(1) if m else text
    start, end = body.find("{"), body.rfind("}")
    lstart = body.find("[")
    if start < 0 or (0 <= lstart < start and body.rfind("]") > end):
        if lstart >= 0:
            return json.loads(body[lstart : body.rfind("]") + 1]), None
        raise ValueError("no JSON object in the answer")
    data = json.loads(body[start : end + 1])
    if not isinstance(data, dict):
        raise ValueError("the answer must be a JSON object")  # noqa: TRY004 - callers catch ValueError
    if "program" not in data and "moduleSelect" in data:
        return [data], None
    return data.get("program", []), data.get("reason")


class LLMTranslator:
    name = "llm"

    def __init__(
        self,
        kb: KnowledgeBase,
        retriever: Retriever,
        relevance: Retriever | None = None,
        config: LLMConfig | None = None,
        chat_model: Any = None,
        relevance_prompt: str = "cot",
    ) -> None:
        if relevance_prompt not in RELEVANCE_PROMPTS:
            raise UserError(
                f"relevance prompt {relevance_prompt!r} is not known; use one of {', '.join(RELEVANCE_PROMPTS)}"
            )
        if chat_model is None:
            if config is None:
                raise LLMError(
                    "the LLM backend needs a configuration (--llm-model, --llm-base-url) or a chat model"
                )
            config.check()
            chat_model = config.chat_model()
        self.kb = kb
        self.retriever = retriever
        self.model = chat_model
        self.config = config
        self.relevance_template = load_prompt(f"relevance_{relevance_prompt}")
        self.generate_template = load_prompt("generate")
        self.retry_template = load_prompt("retry")
        self._catalog = catalog_text()
        # the same licensing reading as the offline backend: a model's answer is checked against
        # the sentence's words before AutoIR validation
        from flexsim.translate.offline import OfflineTranslator

        self._reader = OfflineTranslator(kb, retriever, relevance) if kb.kind == "ours" else None

    def _ask(self, messages: list[Any]) -> str:
        try:
            reply = self.model.invoke(messages)
        except Exception as exc:  # noqa: BLE001 - every client library has its own error types
            raise LLMError(_describe(exc, self.config)) from None
        content = getattr(reply, "content", reply)
        if isinstance(content, list):
            content = "".join(c.get("text", "") if isinstance(c, dict) else str(c) for c in content)
        return str(content)

    def translate(self, text: str, context: object | None = None) -> Result:
        from langchain_core.messages import AIMessage, HumanMessage

        t0 = time.perf_counter()
        refused = limits.refusal(text)
        if refused:
            return Result(text, False, (), refused, timings_ms={"total": 0.0}, supported=False)
        text = limits.clean(text)
        if not text.strip():
            return Result(
                text, False, (), "empty input: nothing to translate", timings_ms={"total": 0.0}
            )
        reply = self._ask([HumanMessage(self.relevance_template.format(instruction=text.strip()))])
        t1 = time.perf_counter()
        relevant = parse_relevance(reply)
        why = [f"relevance reply: {reply.strip()[-200:]!r}"]
        if relevant is None:
            relevant = False
            why.append("no 'Answer: yes/no' in the reply: treated as not relevant")
        if not relevant:
            return self._done(
                text,
                False,
                (),
                "not a driving instruction (LLM relevance step)",
                why,
                t0,
                t1,
                t1,
                t1,
            )
        vec = self.retriever.embed(text)
        hits = self.retriever.search(vec, 4)
        t2 = time.perf_counter()
        context = "\n".join(_context(self.kb, h) for h in hits)
        why += [f"retrieved: {h.doc_id} (score {h.score:.3f})" for h in hits]
        messages: list[Any] = [
            HumanMessage(
                self.generate_template.format(
                    catalog=self._catalog, context=context, instruction=text.strip()
                )
            )
        ]
        error = ""
        for attempt in (1, 2):
            answer = self._ask(messages)
            try:
                data, reason = parse_program(answer)
                if not data:
                    return self._done(
                        text,
                        True,
                        (),
                        reason or "a driving request no catalog parameter expresses",
                        why,
                        t0,
                        t1,
                        t2,
                        time.perf_counter(),
                    )
                program = autoir.from_data(data, "LLM answer")
                return self._licensed(text, program, why, t0, t1, t2)
            except (ValueError, autoir.AutoIRError) as exc:
                error = "; ".join(exc.problems) if isinstance(exc, autoir.AutoIRError) else str(exc)
                why.append(f"attempt {attempt}: invalid answer: {error}")
                messages += [
                    AIMessage(answer),
                    HumanMessage(self.retry_template.format(error=error)),
                ]
        return self._done(
            text,
            True,
            (),
            f"refused: the LLM gave no valid program after a retry ({error})",
            why,
            t0,
            t1,
            t2,
            time.perf_counter(),
        )

    def _licensed(self, text, program, why, t0, t1, t2) -> Result:
        """The model's valid program, less every action the sentence does not license."""
        if self._reader is None:
            return self._done(text, True, program, None, why, t0, t1, t2, time.perf_counter())
        kept, dropped = licensing.gate(program, self._reader.reading(text))
        why += dropped
        if not kept:
            reason = "not understood: the model's answer is not what the sentence says (" + (
                "; ".join(dropped) + ")"
            )
            return self._done(text, True, (), reason, why, t0, t1, t2, time.perf_counter())
        reason = "; ".join(dropped) if dropped else None
        return self._done(text, True, kept, reason, why, t0, t1, t2, time.perf_counter())

    def _done(self, text, relevant, program, reason, why, t0, t1, t2, t3) -> Result:
        return Result(
            text,
            relevant,
            tuple(program),
            reason,
            tuple(why),
            {
                "relevance": (t1 - t0) * 1e3,
                "retrieval": (t2 - t1) * 1e3,
                "generation": (t3 - t2) * 1e3,
                "total": (t3 - t0) * 1e3,
            },
        )


def _context(kb: KnowledgeBase, hit: Any) -> str:
    entry = kb.entries.get(hit.meta.get("entry", "")) if kb.entries else None
    if entry is None:
        return f"- {hit.text[:1500]}"
    if entry.unsupported:
        return f"- scenario: {entry.scenario}\n  program: [] (not expressible: {entry.unsupported})"
    data = entry.program_data()
    kind = (
        f"vague request, {entry.value['direction']} from the default"
        if "direction" in entry.value
        else "fixed value"
    )
    return f"- scenario: {entry.scenario}\n  example: {hit.text}\n  program: {json.dumps([data])} ({kind})"


def _describe(exc: Exception, config: LLMConfig | None) -> str:
    where = f" at {config.base_url or config.provider} (model {config.model})" if config else ""
    name = type(exc).__name__
    text = str(exc).splitlines()[0][:300] if str(exc) else name
    if "timeout" in name.lower() or "timed out" in text.lower():
        hint = (
            f"timed out after {config.timeout_s:g} s; raise --llm-timeout or check the server"
            if config
            else "timed out"
        )
        return f"LLM server{where} {hint}"
    if "connect" in name.lower() or "connection" in text.lower():
        return f"cannot reach the LLM server{where}: {text}; check --llm-base-url and that the server runs"
    if "auth" in name.lower() or "401" in text:
        return f"the LLM server{where} refused the credentials: {text}; set the key in the variable named by --llm-api-key-env"
    return f"the LLM server{where} failed: {name}: {text}"
