"""The knowledge bases as data: our scenario <-> AutoIR entries, and the Autoware-manual baseline.

``kb/entries/*.yaml`` hold one family per parameter (plus the unsupported requests): cues that say a
sentence is about the parameter, and entries pairing a scenario and its phrasings with a program.
``kb/manual/*.md`` is prose in the style of the Autoware manual, cut into ~700-token chunks as the
paper did. Both become :class:`Doc` lists for the retriever; nothing here embeds or searches.

The YAML files are read by :mod:`flexsim.core.load` and checked against :class:`EntriesFileDoc`
and :class:`ChatterDoc` (unknown keys refused), so a mistake in a file is one line naming its
file, line and column, the entry, the field, the bad value and what is allowed.
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import Field

from flexsim.core import catalog, resources
from flexsim.core import load as loading
from flexsim.core.errors import ProblemsError, UserError
from flexsim.core.load import Strict

# the checkout root when run from one; installed, site-packages: look data up via core.resources
REPO = Path(__file__).resolve().parents[2]
KB_KINDS = ("ours", "manual")
CHUNK_TOKENS = 700  # the paper's chunk size


def kb_dir() -> Path:
    """``$FLEXSIM_KB`` or the data folder's ``kb/`` (``$FLEXSIM_DATA`` or the shipped one)."""
    return Path(os.environ.get("FLEXSIM_KB") or resources.data("kb"))


class KBError(UserError):
    pass


class KBFileError(ProblemsError, KBError):
    """A knowledge-base file with problems, each one line starting ``file:line:column:``."""

    what = "knowledge base"


def _bad(problem: str) -> KBFileError:
    return KBFileError([problem])


# --- the files' shapes (published as JSON Schema by `flexsim schema --write`) -----------------
# A description says what is allowed: it ends a refusal ("value.vague 'x' must be a number ...").


def _cues(what: str) -> Any:
    return Field(None, description=f"a list of regular expressions {what}")


class ValueDoc(Strict):
    """What an entry of a parameter's family sets: ``set``, or ``direction`` and ``vague``."""

    set: catalog.Value | None = Field(
        None, description="TRUE or FALSE, an enum choice, or a number: the value the entry sets"
    )
    direction: Literal["up", "down"] | None = Field(
        None, description="up or down: the side of the default a vague request lands on"
    )
    vague: float | None = Field(
        None, description="a number: the value used when the sentence states none"
    )


class EntryDoc(Strict):
    """One scenario of the knowledge base, its phrasings and the program (or refusal) it means.

    Cues are matched lower-cased, from a word boundary when they start with a word character; a
    leading ``!`` marks a complaint that already says its remedy (a negation does not flip it).
    """

    id: str = Field(description="a text id unique in the knowledge base, e.g. speed_down")
    scenario: str = Field(description="a text: the situation, in prose (retrieved)")
    phrasings: list[str] = Field(
        description="a list of sentences a passenger says in the scenario (retrieved)"
    )
    cues: list[str] | None = _cues("that pick this entry within its family")
    value: ValueDoc | None = Field(
        None, description="a mapping of set, or direction and vague (a parameter's entries)"
    )
    opposite: str | None = Field(
        None, description="an entry id: the entry the negation of this one means"
    )
    subsumes: list[str] | None = Field(
        None,
        description="a list of entry ids: requests this one already holds (staying in the right "
        "lane is keeping a lane); where the words license both equally, this one is meant",
    )
    unsupported: str | None = Field(
        None, description="a text: what the request is (the entries of an unsupported file)"
    )
    topic: list[str] | None = _cues("that name this request (the entries of an unsupported file)")
    context: list[str] | None = _cues(
        "that imply this request when the clause names no catalog concept (weight 1; the "
        "entries of an unsupported file)"
    )


class EntriesFileDoc(Strict):
    """``kb/entries/<family>.yaml``: a catalog parameter's cues and entries, or, with
    ``unsupported: true``, the driving requests the catalog cannot express."""

    param: str | None = Field(None, description="a catalog parameter name")
    unsupported: bool = Field(
        False, description="TRUE or FALSE: TRUE when every entry is a request the catalog lacks"
    )
    strong: list[str] | None = _cues("that name the parameter outright (weight 3)")
    topic: list[str] | None = _cues("that say a sentence is about the parameter (weight 2)")
    context: list[str] | None = _cues("that imply it when the clause names nothing else (weight 1)")
    hints: list[str] | None = _cues("that hint at it (weight 0.5)")
    ignore: list[str] | None = _cues("of spans that look like the family but are not")
    base: str | None = Field(
        None, description="an entry id: what a bare mention means when no entry cue speaks"
    )
    upsetting: str | None = Field(
        None,
        description="an entry id: what is meant when the concept as it is upsets someone and no "
        "entry cue speaks ('your acceleration is making me sick': gentler)",
    )
    entries: list[EntryDoc] = Field(description="a list of entries")


class ChatterDoc(Strict):
    """``kb/chatter.yaml``: talk that is not about driving, and the things of the cabin."""

    anchors: list[str] = Field(
        default_factory=list,
        description="a list of sentences of small talk (the anchors of the relevance check)",
    )
    objects: list[str] | None = _cues("naming things in the cabin (a clause about one is no drive)")
    places: list[str] | None = _cues(
        "naming a cabin thing as where something is ('sliding off the seat'): not what is asked about"
    )


def read(path: Path, model: type[Strict], what: str = "knowledge base file") -> loading.Document:
    """``path`` read by the project's one reader and checked against ``model``: every problem of
    the file positioned, raised together as a :class:`KBFileError`."""
    try:
        doc = loading.read(path, what)
        if doc.data is None:  # an empty file: no anchors, no words, and no entries (refused)
            doc = dataclasses.replace(doc, data={})
        loading.check(doc, model, _labeler(doc))
    except loading.LoadError as exc:
        raise KBFileError(exc.problems) from None
    return doc


def _entry_label(doc: loading.Document, i: int) -> str:
    eid = doc.get(("entries", i, "id"))
    return f"entry {i + 1} ({eid!r})" if isinstance(eid, str) and eid else f"entry {i + 1}"


def _labeler(doc: loading.Document) -> loading.Labeler:
    def label(path: loading.Path_) -> tuple[str, str]:
        if len(path) >= 2 and path[0] == "entries" and isinstance(path[1], int):
            return f"{_entry_label(doc, path[1])}: ", loading.dotted(path[2:])
        return "", loading.dotted(path)

    return label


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


def _cues(doc: loading.Document, at: loading.Path_, weight: float) -> tuple[Cue, ...]:
    raw = doc.get(at)
    if raw is None:
        return ()
    out = []
    for j, c in enumerate(raw):
        text = str(c).lower()
        immune = text.startswith("!")
        text = text.removeprefix("!")
        try:
            # a cue starting with a word character must start at a word boundary ("less" not in "unless")
            # and so must one that starts with a group of words ("(too )?fast" not in "breakfast")
            start = r"\b" if re.match(r"\w", text) else ""
            if text.startswith("(") and not text.startswith("(?"):
                start = r"(?<!\w)"
            # and none ends inside a negative contraction: "can" (a permission) is not in "can't"
            rx = re.compile(start + f"(?:{text})(?!n?'t\\b)")
        except re.error as exc:
            ctx = f"{_entry_label(doc, at[1])}: " if at[0] == "entries" else ""
            raise _bad(
                f"{doc.where((*at, j))}: {ctx}{at[-1]}: cue {c!r} is not a valid regular "
                f"expression: {exc}"
            ) from None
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
    subsumes: tuple[str, ...] = ()  # entries whose request this one holds: a tie goes to this one
    unsupported: str | None = None  # what the request is, when the catalog cannot express it
    at: str = field(default="", compare=False)  # file:line:column, for messages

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
    upsetting: str | None = None  # the entry meant when the concept, as it is, upsets someone
    at: str = field(default="", compare=False)  # file:line:column of `base`, for messages
    # cues read only when no clause of the sentence names a concept: a manoeuvre's bare shape
    # ("stop just after the bridge") must neither hide nor outvote a parameter's cue
    fallback: tuple[Cue, ...] = ()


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
    places: re.Pattern[str] | None = None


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
    chatter, objects, places = _load_chatter(root / "chatter.yaml")
    if kind == "manual":
        files = tuple(sorted((root / "manual").glob("*.md")))
        if not files:
            raise KBError(f"no manual pages (*.md) in {root / 'manual'}")
        docs = tuple(_manual_docs(files))
        return KnowledgeBase(
            kind,
            root,
            files + (root / "chatter.yaml",),
            docs,
            chatter=chatter,
            objects=objects,
            places=places,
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
                    raise _bad(
                        f"{e.at}: entry id {e.id!r} is used twice (first at {entries[e.id].at})"
                    )
                entries[e.id] = e
    for fam in families:
        if fam.base is not None and fam.base not in entries:
            raise _bad(
                f"{fam.at}: family {fam.name}: base {fam.base!r} is not an entry"
                f"{catalog.suggest(fam.base, entries)}"
            )
        up = fam.upsetting
        if up is not None and (up not in entries or entries[up].family != fam.name):
            raise _bad(
                f"{fam.at}: family {fam.name}: upsetting {up!r} is not an entry of {fam.name}"
                f"{catalog.suggest(up, entries)}"
            )
    for e in entries.values():
        if e.opposite and e.opposite not in entries:
            raise _bad(
                f"{e.at}: entry {e.id!r}: opposite {e.opposite!r} is not an entry"
                f"{catalog.suggest(e.opposite, entries)}"
            )
        for other in e.subsumes:
            if other not in entries or entries[other].family != e.family:
                raise _bad(
                    f"{e.at}: entry {e.id!r}: subsumes {other!r}, which is not an entry of "
                    f"{e.family}{catalog.suggest(other, entries)}"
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
        places,
    )


def regex_error(pattern: str) -> re.error | None:
    """Why ``pattern`` is no regular expression, or None: for naming the bad one of a list that
    is compiled as one."""
    try:
        re.compile(pattern)
    except re.error as exc:
        return exc
    return None


def _load_chatter(
    path: Path,
) -> tuple[tuple[str, ...], re.Pattern[str] | None, re.Pattern[str] | None]:
    if not path.exists():
        return (), None, None
    doc = read(path, ChatterDoc)
    data = doc.data
    anchors = tuple(str(a) for a in data.get("anchors", []))
    return anchors, _one_pattern(doc, data, "objects"), _one_pattern(doc, data, "places")


def _one_pattern(doc: loading.Document, data: dict, key: str) -> re.Pattern[str] | None:
    """The list ``key`` of ``data`` as one pattern of whole words, or None when it is empty."""
    items = data.get(key) or []
    for j, o in enumerate(items):  # each on its own first, so that the error names the bad one
        if (exc := regex_error(str(o).lower())) is not None:
            raise _bad(
                f"{doc.where((key, j))}: {key}: {o!r} is not a valid regular expression: {exc}"
            )
    return (
        re.compile(r"\b(?:" + "|".join(str(o).lower() for o in items) + r")\b") if items else None
    )


def _load_family(path: Path) -> list[Family]:
    doc = read(path, EntriesFileDoc)
    data = doc.data
    if data.get("unsupported"):
        fams = []
        for i, raw in enumerate(data["entries"]):
            e = _entry(doc, i, "unsupported")
            if not e.unsupported:
                raise _bad(
                    f"{e.at}: {_entry_label(doc, i)}: an unsupported entry needs "
                    f"'unsupported' (what the request is)"
                )
            fams.append(
                Family(
                    f"unsupported:{e.id}",
                    _cues(doc, ("entries", i, "topic"), 3.0),
                    (e,),
                    e.unsupported,
                    fallback=_cues(doc, ("entries", i, "context"), 1.0),
                )
            )
        return fams
    name = data.get("param")
    if name not in catalog.BY_NAME:
        raise _bad(
            f"{doc.where(('param',))}: param {name!r} is not a catalog parameter"
            f"{catalog.suggest(name, catalog.BY_NAME)}"
        )
    topic = (
        (Cue(re.compile(r"\b" + catalog_name_cue(name)), 3.0, catalog_name_cue(name)),)
        + _cues(doc, ("strong",), 3.0)
        + _cues(doc, ("topic",), 2.0)
        + _cues(doc, ("context",), 1.0)
        + _cues(doc, ("hints",), 0.5)
    )
    entries = tuple(_entry(doc, i, name) for i in range(len(data["entries"])))
    base = data.get("base")  # checked against every entry once all files are read
    return [
        Family(
            name,
            topic,
            entries,
            base=base,
            upsetting=data.get("upsetting"),
            ignore=_cues(doc, ("ignore",), 0.0),
            at=doc.where(("base",)),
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


def _entry(doc: loading.Document, i: int, family: str) -> Entry:
    raw = doc.data["entries"][i]  # the shape is checked (EntryDoc): what is left is meaning
    at = doc.where(("entries", i))
    e = Entry(
        id=str(raw["id"]),
        family=family,
        scenario=" ".join(str(raw["scenario"]).split()),
        phrasings=tuple(str(p) for p in raw["phrasings"]),
        cues=_cues(doc, ("entries", i, "cues"), 1.0),
        value=dict(raw.get("value") or {}),
        opposite=raw.get("opposite"),
        subsumes=tuple(raw.get("subsumes") or ()),
        unsupported=raw.get("unsupported"),
        at=at,
    )
    if e.param is not None:
        from flexsim.core import autoir

        where = f"{doc.where(('entries', i, 'value'))}: {_entry_label(doc, i)}: value"
        data = e.program_data() if ("set" in e.value or "vague" in e.value) else None
        if data is None:
            raise _bad(f"{where} needs 'set' or 'direction' and 'vague'")
        try:  # an entry's program is a valid program
            autoir.from_data(data, where)
        except autoir.AutoIRError as exc:
            raise KBFileError(exc.problems) from None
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
