"""The knowledge bases as data: our scenario <-> AutoIR entries, and the Autoware-manual baseline.

``kb/entries/*.yaml`` hold one family per parameter (plus the unsupported requests): cues that say a
sentence is about the parameter, and entries pairing a scenario and its phrasings with a program.
``kb/manual/*.md`` is prose in the style of the Autoware manual, cut into ~700-token chunks as the
paper did. Both become :class:`Doc` lists for the retriever; nothing here embeds or searches.
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from flexsim.core import catalog, resources
from flexsim.core.errors import UserError

# the checkout root when run from one; installed, site-packages: look data up via core.resources
REPO = Path(__file__).resolve().parents[2]
KB_KINDS = ("ours", "manual")
CHUNK_TOKENS = 700  # the paper's chunk size


def kb_dir() -> Path:
    """``$FLEXSIM_KB`` or the data folder's ``kb/`` (``$FLEXSIM_DATA`` or the shipped one)."""
    return Path(os.environ.get("FLEXSIM_KB") or resources.data("kb"))


class KBError(UserError):
    pass


@dataclass(frozen=True)
class Cue:
    pattern: re.Pattern[str]
    weight: float
    text: str
    immune: bool = (
        False  # "!cue": a complaint that already says the remedy; a negation does not flip it
    )


_GENERIC = {
    "more",
    "less",
    "higher",
    "lower",
    "increase",
    "decrease",
    "reduce",
    "raise",
    "up",
    "down",
}


def _cues(raw: Any, weight: float, where: str) -> tuple[Cue, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list):
        raise KBError(f"{where}: must be a list of cue patterns, got {type(raw).__name__}")
    out = []
    for c in raw:
        text = str(c).lower()
        immune = text.startswith("!")
        text = text.removeprefix("!")
        try:
            # a cue starting with a word character must start at a word boundary ("less" not in "unless")
            # and so must one that starts with a group of words ("(too )?fast" not in "breakfast")
            start = r"\b" if re.match(r"\w", text) else ""
            if text.startswith("(") and not text.startswith("(?"):
                start = r"(?<!\w)"
            rx = re.compile(start + f"(?:{text})")
        except re.error as exc:
            raise KBError(f"{where}: cue {c!r} is not a valid regular expression: {exc}") from None
        # bare intensifiers say little on their own: "more closely" is closer, not more distance
        out.append(Cue(rx, weight * (0.5 if text in _GENERIC else 1.0), text, immune))
    return tuple(out)


@dataclass(frozen=True)
class Entry:
    """One scenario of the knowledge base and the program (or refusal) it stands for."""

    id: str
    family: str  # the parameter name, or "unsupported"
    scenario: str
    phrasings: tuple[str, ...]
    cues: tuple[Cue, ...] = ()
    value: dict[str, Any] = field(
        default_factory=dict
    )  # {set: X} or {direction: up|down, vague: X}
    opposite: str | None = None
    unsupported: str | None = None  # what the request is, when the catalog cannot express it

    @property
    def param(self) -> catalog.Param | None:
        return catalog.BY_NAME.get(self.family)

    def program_data(self) -> dict[str, Any] | None:
        """The entry's AutoIR action as data (the vague value for numeric entries)."""
        p = self.param
        if p is None:
            return None
        value = self.value["set"] if "set" in self.value else self.value["vague"]
        return {
            "moduleSelect": p.module,
            "nodeSelect": p.node,
            "paramSelect": p.name,
            "configAction": value,
        }


@dataclass(frozen=True)
class Family:
    name: str  # parameter name or "unsupported:<id>"
    topic: tuple[Cue, ...]
    entries: tuple[Entry, ...]
    unsupported: str | None = None
    base: str | None = (
        None  # the entry a bare mention means when no entry cue speaks (before negation)
    )
    ignore: tuple[
        Cue, ...
    ] = ()  # spans that look like this family but are not ("a slow truck ahead")


@dataclass(frozen=True)
class Doc:
    """A retrievable text: an entry's scenario or one phrasing, or a manual chunk."""

    id: str
    text: str
    meta: dict[str, Any]


@dataclass(frozen=True)
class KnowledgeBase:
    kind: str
    root: Path
    files: tuple[Path, ...]
    docs: tuple[Doc, ...]
    families: tuple[Family, ...] = ()
    entries: dict[str, Entry] = field(default_factory=dict)
    chatter: tuple[str, ...] = ()
    objects: re.Pattern[str] | None = None


def load(kind: str = "ours", root: Path | None = None) -> KnowledgeBase:
    """Read a knowledge base from its files; :class:`KBError` names the file and the problem."""
    if kind not in KB_KINDS:
        raise KBError(
            f"unknown knowledge base {kind!r}{catalog.suggest(kind, KB_KINDS)}; use one of {', '.join(KB_KINDS)}"
        )
    root = Path(root) if root else kb_dir()
    if not root.is_dir():
        raise KBError(
            f"knowledge base directory not found: {root} (set FLEXSIM_KB or run from the repository)"
        )
    chatter, objects = _load_chatter(root / "chatter.yaml")
    if kind == "manual":
        files = tuple(sorted((root / "manual").glob("*.md")))
        if not files:
            raise KBError(f"no manual pages (*.md) in {root / 'manual'}")
        docs = tuple(_manual_docs(files))
        return KnowledgeBase(
            kind, root, files + (root / "chatter.yaml",), docs, chatter=chatter, objects=objects
        )
    files = tuple(sorted((root / "entries").glob("*.yaml")))
    if not files:
        raise KBError(f"no knowledge base entries (*.yaml) in {root / 'entries'}")
    families: list[Family] = []
    entries: dict[str, Entry] = {}
    for f in files:
        for fam in _load_family(f):
            families.append(fam)
            for e in fam.entries:
                if e.id in entries:
                    raise KBError(f"{f}: entry id {e.id!r} is used twice")
                entries[e.id] = e
    for fam in families:
        if fam.base is not None and fam.base not in entries:
            raise KBError(
                f"family {fam.name}: base {fam.base!r} is not an entry{catalog.suggest(fam.base, entries)}"
            )
    for e in entries.values():
        if e.opposite and e.opposite not in entries:
            raise KBError(
                f"entry {e.id!r}: opposite {e.opposite!r} is not an entry{catalog.suggest(e.opposite, entries)}"
            )
    missing = [p.name for p in catalog.PARAMS if p.name not in {f.name for f in families}]
    if missing:
        raise KBError(
            f"knowledge base {root}: no entries for catalog parameter(s) {', '.join(missing)}"
        )
    docs = []
    for e in entries.values():
        meta = {"entry": e.id, "family": e.family}
        docs.append(Doc(f"{e.id}#scenario", e.scenario, meta))
        docs += [Doc(f"{e.id}#{i}", t, meta) for i, t in enumerate(e.phrasings)]
    return KnowledgeBase(
        kind,
        root,
        files + (root / "chatter.yaml",),
        tuple(docs),
        tuple(families),
        entries,
        chatter,
        objects,
    )


def _read_yaml(path: Path) -> Any:
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise KBError(f"{path}: not valid YAML: {exc}") from None
    except OSError as exc:
        raise KBError(f"{path}: cannot read: {exc}") from None


def _load_chatter(path: Path) -> tuple[tuple[str, ...], re.Pattern[str] | None]:
    if not path.exists():
        return (), None
    data = _read_yaml(path) or {}
    anchors = tuple(str(a) for a in data.get("anchors", []))
    objs = data.get("objects") or []
    rx = re.compile(r"\b(?:" + "|".join(str(o).lower() for o in objs) + r")\b") if objs else None
    return anchors, rx


def _load_family(path: Path) -> list[Family]:
    data = _read_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
        raise KBError(f"{path}: must be a mapping with a list of 'entries'")
    if data.get("unsupported"):
        fams = []
        for i, raw in enumerate(data["entries"]):
            where = f"{path}: entry {i + 1}"
            e = _entry(raw, "unsupported", where)
            if not e.unsupported:
                raise KBError(
                    f"{where}: an unsupported entry needs 'unsupported' (what the request is)"
                )
            fams.append(
                Family(
                    f"unsupported:{e.id}",
                    _cues(raw.get("topic"), 3.0, where + " topic"),
                    (e,),
                    e.unsupported,
                )
            )
        return fams
    name = data.get("param")
    if name not in catalog.BY_NAME:
        raise KBError(
            f"{path}: param {name!r} is not a catalog parameter{catalog.suggest(name, catalog.BY_NAME)}"
        )
    topic = (
        _cues([catalog_name_cue(name)], 3.0, f"{path} catalog name")
        + _cues(data.get("strong"), 3.0, f"{path} strong")
        + _cues(data.get("topic"), 2.0, f"{path} topic")
        + _cues(data.get("context"), 1.0, f"{path} context")
        + _cues(data.get("hints"), 0.5, f"{path} hints")
    )
    entries = tuple(
        _entry(raw, name, f"{path}: entry {i + 1}") for i, raw in enumerate(data["entries"])
    )
    base = data.get("base")  # checked against every entry once all files are read
    return [
        Family(
            name, topic, entries, base=base, ignore=_cues(data.get("ignore"), 0.0, f"{path} ignore")
        )
    ]


def catalog_name_cue(name: str) -> str:
    """A pattern for a parameter's catalog name as people who know it type or say it:
    ``common.safe_distance_margin`` also as "safe distance margin", "safe_distance_margin";
    ``normal.max_acc`` as "max acc", "max_acc", "normal.max_acc". The namespace before the dot
    is optional; separators may be ``_``, ``.``, ``-`` or a space."""
    *space, last = name.split(".")
    parts = last.split("_")
    words = r"[ _.-]?".join(re.escape(w) for w in parts)
    # a namespace is optional only before a name of two words or more: "max_acc" alone is
    # clear, "request" alone (lane_change.request) is not
    sep = "" if len(parts) > 1 else "?"
    ns = "".join(rf"{re.escape(s).replace('_', '[ _.-]?')}[ _.-]" for s in space)
    prefix = f"(?:{ns})?" if space and len(parts) > 1 else ns
    return rf"{prefix}{words}\w*" if sep == "" else rf"{prefix}{words}(?![\w])"


def _entry(raw: Any, family: str, where: str) -> Entry:
    if not isinstance(raw, dict):
        raise KBError(f"{where}: must be a mapping, got {type(raw).__name__}")
    for key in ("id", "scenario", "phrasings"):
        if key not in raw:
            raise KBError(f"{where}: missing field {key!r}")
    e = Entry(
        id=str(raw["id"]),
        family=family,
        scenario=" ".join(str(raw["scenario"]).split()),
        phrasings=tuple(str(p) for p in raw["phrasings"]),
        cues=_cues(raw.get("cues"), 1.0, f"{where} cues"),
        value=dict(raw.get("value") or {}),
        opposite=raw.get("opposite"),
        unsupported=raw.get("unsupported"),
    )
    if e.param is not None:
        from flexsim.core import autoir

        data = e.program_data() if ("set" in e.value or "vague" in e.value) else None
        if data is None:
            raise KBError(f"{where} ({e.id}): value needs 'set' or 'direction' and 'vague'")
        if "direction" in e.value and e.value["direction"] not in ("up", "down"):
            raise KBError(
                f"{where} ({e.id}): value.direction {e.value['direction']!r} must be 'up' or 'down'"
            )
        autoir.from_data(data, f"{where} ({e.id})")  # an entry's program is a valid program
    return e


# --- the manual baseline ---------------------------------------------------------------------


def _manual_docs(files: Sequence[Path]) -> list[Doc]:
    """The whole manual cut into ~700-token chunks, across page boundaries, as a splitter over
    the concatenated documentation does."""
    text = "\n\n".join(f.read_text(encoding="utf-8") for f in files)
    return [
        Doc(f"manual#{i}", chunk, {"chunk": i})
        for i, chunk in enumerate(chunk_text(text, CHUNK_TOKENS))
    ]


def approx_tokens(text: str) -> int:
    """Word-piece tokens, approximated as 1.3 per word (close to e5's tokenizer on English prose)."""
    return int(len(text.split()) * 1.3) + 1


def chunk_text(text: str, max_tokens: int) -> list[str]:
    """Paragraphs packed into chunks of at most ~``max_tokens`` (a long paragraph is split by words)."""
    paras = [p.strip() for p in re.split(r"\n\s*\n", text) if p.strip()]
    chunks: list[str] = []
    cur: list[str] = []
    size = 0
    for p in paras:
        n = approx_tokens(p)
        if n > max_tokens:
            words = p.split()
            step = int(max_tokens / 1.3)
            pieces = [" ".join(words[i : i + step]) for i in range(0, len(words), step)]
        else:
            pieces = [p]
        for piece in pieces:
            n = approx_tokens(piece)
            if cur and size + n > max_tokens:
                chunks.append("\n\n".join(cur))
                cur, size = [], 0
            cur.append(piece)
            size += n
    if cur:
        chunks.append("\n\n".join(cur))
    return chunks
