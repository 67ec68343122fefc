"""One way to read a file: YAML or JSON text -> plain data with positions -> a checked model.

Every input of flexsim (AutoIR programs, scenario manifests, rule files, sweep files, the
Autoware mapping, the paper's experiments) is read here, in two stages:

1. :func:`read` / :func:`parse` turn text into a :class:`Document`: plain ``dict``/``list``/
   ``str``/``int``/``float``/``bool``/``None`` plus the YAML node tree that knows where each value
   was written. YAML is read with the YAML 1.2 core scalars (``yes``/``off``/``010``/``1:30`` stay
   strings; ``TRUE``/``FALSE`` are booleans; ``1e1`` is a number); ``.json`` files are read as
   JSON. Refused, every one listed with its line and column: duplicate keys (PyYAML would keep
   the last one), non-finite numbers (``.nan``, ``.inf``, ``1e400``, JSON ``NaN``), whole numbers
   longer than :data:`MAX_INT_DIGITS` digits, anchors and aliases (a 400-byte alias bomb expands
   to gigabytes), nesting deeper than :data:`MAX_DEPTH`, tags other than the plain ones, files
   over :data:`MAX_BYTES`.
2. :func:`check` validates a document against a pydantic model (``extra="forbid"``, strict
   types, finite numbers) and turns every error into one line ``file:line:column: ...`` naming
   the field, the bad value (shortened when long) and what is allowed, with the nearest allowed
   name suggested for an unknown field.

The loaders of each input then add their own checks (the catalog, ranges) through
:meth:`Document.where`, so their messages carry positions too. Nothing here raises anything but
:class:`LoadError` for a user's text.
"""

from __future__ import annotations

import json
import math
import re
import reprlib
import types
import typing
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from flexsim.core import catalog
from flexsim.core.errors import ProblemsError

MAX_BYTES = 2_000_000  # the largest shipped input is 30 KB; anything this big is a mistake
MAX_DEPTH = 50  # mappings and lists inside each other; ours go 6 deep
MAX_INT_DIGITS = 30  # no count, seed or time needs more; int("9" * 5000) is itself refused
MAX_ECHO = 60  # characters of a bad value shown back

Path_ = tuple[str | int, ...]


class LoadError(ProblemsError, ValueError):
    """A document that cannot be used; ``problems`` lists every reason, each ``file:line:col: ...``."""

    what = "input"


class Strict(BaseModel):
    """The base of every input model: unknown keys, wrong types and NaN/infinity are errors.

    ``noun``: what the model's keys are called in messages ("unknown threshold 'x'").
    """

    noun: ClassVar[str] = "field"

    model_config = ConfigDict(
        extra="forbid", strict=True, allow_inf_nan=False, frozen=True, populate_by_name=False
    )


# --- shortening what is echoed back ------------------------------------------------------------

_repr = reprlib.Repr()
_repr.maxstring = MAX_ECHO
_repr.maxother = MAX_ECHO
_repr.maxlong = 40
_repr.maxlist = _repr.maxdict = _repr.maxtuple = 4
_repr.maxlevel = 3


def show(value: Any) -> str:
    """``repr`` of a bad value, shortened: a 5 MB string is not echoed back whole."""
    text = _repr.repr(value)
    if isinstance(value, str) and len(value) > MAX_ECHO:
        text += f" ({len(value)} characters)"
    return text


# --- YAML with the 1.2 core schema -------------------------------------------------------------


def _int(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> int:
    text = node.value.lstrip("+-")
    if not text.isdigit() or not text.isascii():
        raise yaml.constructor.ConstructorError(
            None, None, f"{node.value!r} is not a whole number", node.start_mark
        )
    return int(node.value, 10)


class _Core(yaml.SafeLoader):
    """PyYAML with YAML 1.2 core scalars only (no yes/no/on/off, octal 010, 1:30, dates, <<)."""

    yaml_implicit_resolvers: ClassVar[dict] = {}
    yaml_constructors: ClassVar[dict] = dict(yaml.SafeLoader.yaml_constructors)


for _tag, _rx, _first in [
    ("null", r"~|null|Null|NULL|", ["~", "n", "N", ""]),
    ("bool", r"true|True|TRUE|false|False|FALSE", list("tTfF")),
    ("int", r"[-+]?[0-9]+", list("-+0123456789")),
    (
        "float",
        (
            r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\.(inf|Inf|INF)"
            r"|\.(nan|NaN|NAN)"
        ),
        list("-+.0123456789"),
    ),
]:
    _Core.add_implicit_resolver(f"tag:yaml.org,2002:{_tag}", re.compile(rf"^(?:{_rx})$"), _first)
_Core.add_constructor("tag:yaml.org,2002:int", _int)

if getattr(yaml, "__with_libyaml__", False):  # libyaml: 8x faster, same rules

    class _CoreC(yaml.CSafeLoader):  # type: ignore[name-defined, misc]
        yaml_implicit_resolvers = _Core.yaml_implicit_resolvers
        yaml_constructors = _Core.yaml_constructors

    _LOADER: type = _CoreC
else:  # pragma: no cover - PyYAML without libyaml
    _LOADER = _Core

_PLAIN_TAGS = {
    f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool", "null", "map", "seq")
}
_FLOAT = "tag:yaml.org,2002:float"
_INT = "tag:yaml.org,2002:int"


@dataclass(frozen=True)
class Document:
    """Data read from one file, and where each part of it was written."""

    source: str
    data: Any
    root: yaml.Node | None = None  # None: positions unknown (JSON PyYAML cannot scan)

    def node(self, path: Path_, *, key: bool = False) -> yaml.Node | None:
        """The node at ``path`` (its key node with ``key``), or the deepest one on the way."""
        node, found = self.root, self.root
        for i, part in enumerate(path):
            if isinstance(node, yaml.MappingNode):
                for k, v in node.value:
                    if isinstance(k, yaml.ScalarNode) and k.value == str(part):
                        if key and i == len(path) - 1:
                            return k
                        node = found = v
                        break
                else:
                    return found
            elif (
                isinstance(node, yaml.SequenceNode)
                and isinstance(part, int)
                and 0 <= part < len(node.value)
            ):
                node = found = node.value[part]
            else:
                return found
        return found

    def where(self, path: Path_ = (), *, key: bool = False) -> str:
        """``file:line:column`` of the value at ``path`` (1-based), ``file`` when unknown."""
        n = self.node(path, key=key)
        if n is None:
            return self.source if self.root is None else f"{self.source}:1:1"
        return f"{self.source}:{n.start_mark.line + 1}:{n.start_mark.column + 1}"

    def get(self, path: Path_, default: Any = None) -> Any:
        d = self.data
        for part in path:
            try:
                d = d[part]
            except (KeyError, IndexError, TypeError):
                return default
        return d


def _mark(source: str, mark: Any) -> str:
    return f"{source}:{mark.line + 1}:{mark.column + 1}"


def _walk(root: yaml.Node, source: str, *, json_text: bool = False) -> list[str]:
    """Problems the node tree shows before anything is built: duplicate keys, aliases, depth,
    tags, non-finite numbers and overlong whole numbers. Iterative: no recursion limit to hit."""
    problems: list[str] = []
    seen: set[int] = set()
    stack: list[tuple[yaml.Node, int]] = [(root, 1)]
    probe = _Core("")
    while stack:
        node, depth = stack.pop()
        at = _mark(source, node.start_mark)
        if id(node) in seen:  # composed once, met twice: an alias (libyaml places it at the anchor)
            problems.append(
                f"{at}: anchors and aliases (&name, *name) are not allowed; write the value out"
            )
            continue
        seen.add(id(node))
        if node.tag not in _PLAIN_TAGS:
            problems.append(f"{at}: tag {node.tag!r} is not allowed; write a plain value")
            continue
        if isinstance(node, yaml.ScalarNode):
            problems += _scalar(node, at, probe, json_text)
            continue
        if depth > MAX_DEPTH:
            problems.append(f"{at}: nested more than {MAX_DEPTH} levels deep")
            continue
        if isinstance(node, yaml.MappingNode):
            first: dict[Any, int] = {}
            for k, v in node.value:
                kat = _mark(source, k.start_mark)
                if not isinstance(k, yaml.ScalarNode):
                    problems.append(f"{kat}: a key must be a plain name, not a list or mapping")
                    continue
                if id(k) in seen:
                    problems.append(f"{kat}: anchors and aliases (&name, *name) are not allowed")
                    continue
                seen.add(id(k))
                bad = _scalar(k, kat, probe, json_text)
                if bad or k.tag not in _PLAIN_TAGS:
                    problems += bad or [f"{kat}: tag {k.tag!r} is not allowed"]
                    continue
                value = probe.construct_object(k)
                try:
                    if value in first:
                        problems.append(
                            f"{kat}: duplicate key {show(value)} (first at line {first[value]}); "
                            f"each key may appear once"
                        )
                        continue
                    first[value] = k.start_mark.line + 1
                except TypeError:
                    problems.append(f"{kat}: a key must be a plain name")
                    continue
                stack.append((v, depth + 1))
        else:
            stack.extend((v, depth + 1) for v in reversed(node.value))
    return sorted(dict.fromkeys(problems), key=_position_key)  # one line per anchor, not per use


def _scalar(node: yaml.ScalarNode, at: str, probe: yaml.SafeLoader, json_text: bool) -> list[str]:
    if node.tag == _FLOAT:
        try:
            v = probe.construct_object(node)
        except (ValueError, yaml.YAMLError):
            return [f"{at}: {show(node.value)} is not a number"]
        if not math.isfinite(v):
            return [
                f"{at}: bad value {show(node.value)}; numbers must be finite (no .nan, .inf, 1e400)"
            ]
    elif node.tag == _INT:
        digits = node.value.lstrip("+-")
        if len(digits) > MAX_INT_DIGITS:
            return [
                (
                    f"{at}: bad value {show(node.value)}: a whole number of {len(digits)} digits; "
                    f"at most {MAX_INT_DIGITS}"
                )
            ]
        if not digits.isdigit() or not digits.isascii():
            return [f"{at}: {show(node.value)} is not a whole number"]
    elif json_text and not node.style and node.value in ("NaN", "Infinity", "-Infinity"):
        return [f"{at}: bad value {node.value}; numbers must be finite"]
    return []


def _position_key(problem: str) -> tuple[int, int]:
    m = re.match(r".*?:(\d+):(\d+): ", problem)
    return (int(m.group(1)), int(m.group(2))) if m else (0, 0)


def _syntax(exc: yaml.YAMLError, source: str, text: str, kind: str) -> str:
    mark = getattr(exc, "problem_mark", None)
    if mark is None and isinstance(exc, yaml.reader.ReaderError):
        before = text[: exc.position]
        line, col = before.count("\n"), exc.position - (before.rfind("\n") + 1)
        return (
            f"{source}:{line + 1}:{col + 1}: not valid {kind} at line {line + 1}, column {col + 1}: "
            f"character {chr(exc.character) if isinstance(exc.character, int) else exc.character!r} is not allowed (control characters are refused)"
        )
    problem = getattr(exc, "problem", None) or str(exc)
    if mark is None:
        return f"{source}: not valid {kind}: {problem}"
    return (
        f"{source}:{mark.line + 1}:{mark.column + 1}: not valid {kind} at line {mark.line + 1}, "
        f"column {mark.column + 1}: {problem}"
    )


def _compose(
    text: str, source: str, kind: str, *, json_text: bool = False
) -> tuple[yaml.Node | None, Any]:
    loader = _LOADER(text)
    try:
        root = loader.get_single_node()
        if root is None:
            return None, None
        problems = _walk(root, source, json_text=json_text)
        if problems:
            raise LoadError(problems)
        return root, loader.construct_document(root)
    except yaml.YAMLError as exc:
        raise LoadError([_syntax(exc, source, text, kind)]) from None
    except RecursionError:  # the pure-Python composer on thousands of nested brackets
        mark = loader.get_mark()
        raise LoadError(
            [f"{_mark(source, mark)}: nested more than {MAX_DEPTH} levels deep"]
        ) from None
    finally:
        loader.dispose()


class _JSONRefusal(ValueError):
    pass


def _pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in items:
        if k in out:
            raise _JSONRefusal(f"duplicate key {show(k)}; each key may appear once")
        out[k] = v
    return out


def _json_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise _JSONRefusal(
            f"a whole number of {len(text.lstrip('-'))} digits; at most {MAX_INT_DIGITS}"
        )
    return int(text)


def _json_float(text: str) -> float:
    v = float(text)
    if not math.isfinite(v):
        raise _JSONRefusal(f"bad value {show(text)}; numbers must be finite")
    return v


def _json_constant(name: str) -> float:
    raise _JSONRefusal(f"bad value {name}; numbers must be finite")


# \uD83D-style escapes (json.dumps writes every character beyond U+FFFF as a surrogate pair)
# that PyYAML cannot decode; for positions only, each becomes \u0078 ("x"), of the same length
_SURROGATE = re.compile(r"(?<!\\)((?:\\\\)*)\\u[dD][89a-fA-F][0-9a-fA-F]{2}")


def _for_positions(text: str) -> str:
    # JSON strings cannot hold raw tabs, so replacing them keeps every column where it was
    return _SURROGATE.sub(lambda m: m.group(1) + "\\u0078", text.replace("\t", " "))


def _parse_json(text: str, source: str) -> Document:
    try:
        data = json.loads(
            text,
            object_pairs_hook=_pairs,
            parse_int=_json_int,
            parse_float=_json_float,
            parse_constant=_json_constant,
        )
    except json.JSONDecodeError as exc:
        raise LoadError(
            [
                (
                    f"{source}:{exc.lineno}:{exc.colno}: not valid JSON at line {exc.lineno}, "
                    f"column {exc.colno}: {exc.msg}"
                )
            ]
        ) from None
    except _JSONRefusal as exc:  # no position from json: find it in the node tree
        try:
            _compose(_for_positions(text), source, "JSON", json_text=True)
        except LoadError as located:
            raise located from None
        raise LoadError([f"{source}: {exc}"]) from None
    except RecursionError:
        raise LoadError([f"{source}: nested more than {MAX_DEPTH} levels deep"]) from None
    try:
        root, _ = _compose(_for_positions(text), source, "JSON", json_text=True)
    except LoadError as located:
        if any(
            re.match(r".*?:\d+:\d+: (nested|duplicate|bad value|a whole)", p)
            for p in located.problems
        ):
            raise
        root = None  # valid JSON PyYAML cannot scan (raw C1 controls, 1024+ character keys)
    if root is None:
        problems = _depth(data, source)
        if problems:
            raise LoadError(problems)
    return Document(source, data, root)


def _depth(data: Any, source: str) -> list[str]:
    stack = [(data, 1)]
    while stack:
        d, n = stack.pop()
        if n > MAX_DEPTH:
            return [f"{source}: nested more than {MAX_DEPTH} levels deep"]
        if isinstance(d, dict):
            stack.extend((v, n + 1) for v in d.values())
        elif isinstance(d, list):
            stack.extend((v, n + 1) for v in d)
    return []


def parse(text: str, source: str = "<string>", *, as_json: bool | None = None) -> Document:
    """Text -> :class:`Document`. ``as_json``: read as JSON (default: when ``source`` ends in .json)."""
    if len(text) > MAX_BYTES:
        raise LoadError([f"{source}: {len(text)} characters; an input file is at most {MAX_BYTES}"])
    if as_json is None:
        as_json = source.lower().endswith(".json")
    if as_json:
        return _parse_json(text, source)
    kind = "YAML" if source.lower().endswith((".yaml", ".yml")) else "YAML or JSON"
    root, data = _compose(text, source, kind)
    return Document(source, data, root)


def read(path: str | Path, what: str = "file") -> Document:
    """Read ``path`` (UTF-8) into a :class:`Document`; a missing or unreadable file is a LoadError."""
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_BYTES:
            raise LoadError([f"{p}: {size} bytes; an input file is at most {MAX_BYTES}"])
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise LoadError([f"{p}: {what} not found: {p}"]) from None
    except IsADirectoryError:
        raise LoadError([f"{p}: is a folder, not a {what}"]) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise LoadError([f"{p}: cannot read the {what}: {exc}"]) from None
    return parse(text, str(p))


# --- pydantic errors as positioned lines -------------------------------------------------------

Labeler = Callable[[Path_], tuple[str, str]]


def plain_label(path: Path_) -> tuple[str, str]:
    """Default wording: no context, the field as a dotted path (``cases.native.expect[1].min``)."""
    return "", f"field {dotted(path)!r}:" if path else "the document"


def dotted(path: Path_) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _strip(t: Any) -> Any:
    while typing.get_origin(t) is typing.Annotated:
        t = typing.get_args(t)[0]
    return t


def _member_name(t: Any) -> str:
    if typing.get_origin(t) is typing.Annotated:
        for meta in typing.get_args(t)[1:]:
            tag = getattr(meta, "tag", None)
            if isinstance(tag, str):
                return tag
        t = typing.get_args(t)[0]
    return getattr(t, "__name__", str(t))


def _is_model(t: Any) -> bool:
    return isinstance(t, type) and issubclass(t, BaseModel)


def _field(model: type[BaseModel], name: str) -> tuple[str, Any] | None:
    for fname, f in model.model_fields.items():
        if (f.alias or fname) == name:
            return fname, f
    return None


def _follow(
    model: type[BaseModel], loc: Sequence[str | int]
) -> tuple[Path_, type[BaseModel] | None, Any]:
    """The data path of a pydantic ``loc`` (union labels dropped), the model that owns its last
    field and that field's info."""
    t: Any = model
    path: list[str | int] = []
    owner: type[BaseModel] | None = None
    info = None
    for part in loc:
        t = _strip(t)
        origin = typing.get_origin(t)
        if origin in (typing.Union, types.UnionType):
            members = typing.get_args(t)
            pick = next((m for m in members if _member_name(m) == part), None)
            if pick is not None:
                t = pick
                continue
            non_none = [m for m in members if m is not type(None)]
            if len(non_none) == 1:
                t = _strip(non_none[0])
                origin = typing.get_origin(t)
            else:
                continue  # a label of a member we cannot follow (a scalar): skip it
        if _is_model(t) and isinstance(part, str):
            f = _field(t, part)
            path.append(part)
            owner, info = t, (f[1] if f else None)
            t = f[1].annotation if f else None
            continue
        if origin in (list, tuple, Sequence) and isinstance(part, int):
            path.append(part)
            args = typing.get_args(t)
            t = args[0] if args else None
            info = None  # the field's description is about the list, not one item
            continue
        if origin in (dict, typing.Mapping) or (origin is None and t is dict):
            if part == "[key]":
                continue
            path.append(part)
            args = typing.get_args(t)
            t = args[1] if len(args) == 2 else None
            owner, info = None, None
            continue
        if part == "[key]":
            continue
        if t is None or not (_is_model(t) or origin):
            if isinstance(part, int) or (
                isinstance(part, str) and not re.match(r"^[a-z_-]+(\[.*\])?$", part)
            ):
                path.append(part)  # beyond what we know: keep data-like parts
            continue
    return tuple(path), owner, info


_WORDS = [
    (r"a valid dictionary( or instance of \w+)?", "a mapping"),
    (r"a valid number", "a number"),
    (r"a valid boolean", "TRUE or FALSE"),
    (r"a valid integer", "a whole number"),
    (r"a valid string", "a text string"),
    (r"a valid list", "a list"),
    (r"a finite number", "a finite number"),
]


def _wording(msg: str) -> str:
    msg = re.sub(r"^Value error, ", "", msg)
    msg = re.sub(r"^Assertion failed, ", "", msg)
    msg = re.sub(r"^(Input|String|List|Dictionary|Value|Tuple) should (have|be) ", r"must \2 ", msg)
    msg = re.sub(r" after validation, not \d+$", "", msg)
    for rx, word in _WORDS:
        msg = re.sub(rx, word, msg)
    return msg


def problems_of(
    exc: ValidationError,
    doc: Document,
    model: type[BaseModel],
    label: Labeler = plain_label,
    prefix: Path_ = (),
) -> list[str]:
    """Each pydantic error of ``exc`` as one positioned line; errors on one value merged."""
    merged: dict[tuple[Path_, str], list[str]] = {}
    order: list[tuple[Path_, str]] = []
    for err in exc.errors(include_url=False):
        path, owner, info = _follow(model, err["loc"])
        path = prefix + path
        kind = err["type"]
        if kind == "extra_forbidden":
            name = path[-1] if path else "?"
            allowed = [f.alias or n for n, f in owner.model_fields.items()] if owner else []
            ctx, parent = label(path[:-1])
            if not ctx and len(path) > 1:
                ctx = f"{parent.rstrip(':')}: "
            noun = getattr(owner, "noun", "field")
            line = (
                f"{doc.where(path, key=True)}: {ctx}unknown {noun} {show(name)}"
                f"{catalog.suggest(str(name), allowed)}; allowed: {', '.join(allowed)}"
            )
            key = (path, line)
        elif kind == "missing":
            ctx, parent = label(path[:-1])
            if not ctx and len(path) > 1:
                ctx = f"{parent.rstrip(':')}: "
            name = path[-1] if path else "?"
            line = f"{doc.where(path[:-1])}: {ctx}missing field {show(name)}; it is required"
            key = (path, line)
        else:
            ctx, field = label(path)
            desc = getattr(info, "description", None)
            if kind.endswith("_type") or kind in (
                "literal_error",
                "union_tag_invalid",
                "step_kind",
                "finite_number",
                "model_type",
                "model_attributes_type",
                "enum",
                "bool_parsing",
                "int_from_float",
            ):
                msg = f"must be {desc}" if desc else _wording(err["msg"])
            else:
                msg = _wording(err["msg"])
            key = (path, "")
            named = f"{field} " if field else ""
            line = f"{doc.where(path)}: {ctx}{named}{show(err.get('input'))} {msg}"
        if key in merged:
            if line not in merged[key]:
                merged[key].append(line)
        else:
            merged[key] = [line]
            order.append(key)
    out = []
    for key in order:
        lines = merged[key]
        if len(lines) == 1:
            out.append(lines[0])
        else:  # the members of a union: one line, the allowed forms joined
            head, _, first = lines[0].rpartition(" must ")
            rest = [ln.rpartition(" must ")[2] for ln in lines[1:]]
            alts = list(dict.fromkeys([first, *rest]))
            out.append(f"{head} must " + ", or ".join(alts))
    return sorted(dict.fromkeys(out), key=_position_key)


def check(doc: Document, model: type[BaseModel], label: Labeler = plain_label) -> BaseModel:
    """``doc.data`` validated as ``model``; a LoadError listing every problem, positioned."""
    try:
        return model.model_validate(doc.data)
    except ValidationError as exc:
        raise LoadError(problems_of(exc, doc, model, label)) from None


def schema(model: type[BaseModel], title: str) -> dict[str, Any]:
    """The JSON Schema of ``model`` for editors (draft 2020-12, what pydantic emits)."""
    out = {"$schema": "https://json-schema.org/draft/2020-12/schema", **model.model_json_schema()}
    out["title"] = title
    return out


_POSITIONED = re.compile(r"^.+?:\d+:\d+: ")


def located(problems: Iterable[str], where: str) -> list[str]:
    """``problems``, each placed at ``where`` unless it already names its file:line:column."""
    return [p if _POSITIONED.match(p) else f"{where}: {p}" for p in problems]


def raise_if(
    problems: Iterable[str], error: type[ProblemsError] = LoadError, source: str = ""
) -> None:
    problems = list(problems)
    if problems:
        raise error(problems, source)
