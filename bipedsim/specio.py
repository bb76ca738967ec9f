"""Reading validated YAML documents with key paths and line numbers in every error.

World, robot, options and sweep files all go through :class:`SpecReader`, so every bad value is reported
the same way: ``FILE:LINE: key.path[3]: what is wrong``.
"""

from __future__ import annotations

import gc
import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any, NoReturn

import yaml

from bipedsim import limits
from bipedsim.errors import SpecError

#: libyaml's safe loader when PyYAML was built with it (about ten times faster on large imported worlds).
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

ErrorFactory = Callable[[str, str, str, "int | None"], SpecError]

#: Deepest nesting of lists and mappings a document may have.
MAX_DEPTH = 100


class _MemoLoader(_LOADER):  # type: ignore[misc,valid-type]
    """The safe loader with its implicit-tag resolution memoised: large documents repeat few scalar spellings."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._tags: dict[tuple[Any, str, Any], str] = {}

    def resolve(self, kind: Any, value: Any, implicit: Any) -> Any:
        if kind is not yaml.ScalarNode:
            return super().resolve(kind, value, implicit)
        key = (kind, value, implicit)
        tag = self._tags.get(key)
        if tag is None:
            tag = self._tags[key] = super().resolve(kind, value, implicit)
        return tag


def load_yaml(text: str, path: str | Path, error: type[SpecError]) -> tuple[yaml.Node | None, Any]:
    """Parse YAML ``text`` into its data, refusing what could exhaust memory or recurse.

    Aliases are allowed (``&anchor`` / ``*anchor``) as long as they add at most
    :data:`bipedsim.limits.ALIAS_NODES` nodes to the document once expanded (a "billion laughs" of nested
    aliases is refused in milliseconds, before anything is built); an alias inside its own anchor, nesting
    deeper than :data:`MAX_DEPTH` levels and integers too long for Python are refused too.

    A document without anchors, explicit tags or merge keys (nearly every world, robot and options file) is
    built straight from the parser's events, several times faster than through the node tree; its node tree
    (for line numbers) is composed only when a line is asked for. The data are the safe loader's either way.

    Returns:
        The root node (None when not composed, or for an empty document) and the data.

    Raises:
        SpecError: of class ``error``, one line naming ``path`` (and the line where YAML knows it).
    """
    if "&" not in text:  # without an anchor there is no alias
        with _translated_errors(path, error), paused_collection():
            try:
                return None, _build_from_events(text)
            except _NotPlain:
                pass
    return _load_through_nodes(text, path, error)


@contextmanager
def paused_collection() -> Iterator[None]:
    """Pause the cyclic garbage collector: building many containers (none in a cycle) would trigger collections
    that rescan all of them again and again."""
    collecting = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if collecting:
            gc.enable()


def _load_through_nodes(text: str, path: str | Path, error: type[SpecError]) -> tuple[yaml.Node | None, Any]:
    loader = _MemoLoader(text)
    try:
        with _translated_errors(path, error), paused_collection():
            node = loader.get_single_node()
            if node is None:
                return None, None
            if "&" in text:
                _check_aliases(node, path, error)  # checks the depth too
            else:
                _check_depth(node)
            return node, loader.construct_document(node)
    finally:
        loader.dispose()


@contextmanager
def _translated_errors(path: str | Path, error: type[SpecError]) -> Iterator[None]:
    """Turn what PyYAML and Python raise on a bad document into one-line errors of class ``error``."""
    try:
        yield
    except _TooDeep:
        raise error(str(path), "", f"nested deeper than {MAX_DEPTH} levels") from None
    except RecursionError:
        raise error(str(path), "", f"nested deeper than {MAX_DEPTH} levels") from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise error(str(path), "", f"not valid YAML ({_one_line(exc.problem)})",
                    mark.line + 1 if mark is not None else None) from None
    except (ValueError, OverflowError) as exc:
        if "digits" in str(exc):  # Python refuses to convert integers of more than 4300 digits
            raise error(str(path), "", "an integer has too many digits (at most 4300)") from None
        raise error(str(path), "", f"not a valid value ({_one_line(exc)})") from None
    except yaml.YAMLError as exc:
        raise error(str(path), "", f"not valid YAML ({_one_line(exc)})") from None


class _TooDeep(Exception):
    pass


class _NotPlain(Exception):
    """The document uses something the event builder leaves to the safe loader (aliases, explicit tags, merge
    keys, collections as keys, several documents)."""


#: Scalar tags whose values are immutable, so one constructed value may stand for every equal spelling.
_SCALAR_TAGS = frozenset(f"tag:yaml.org,2002:{t}" for t in ("null", "bool", "int", "float", "str"))
_NO_KEY = object()


def _build_from_events(text: str) -> Any:
    """What the safe loader builds from ``text``, made from the parser's events without a node tree.

    Raises:
        _NotPlain: the document needs the safe loader's own rules (see :class:`_NotPlain`).
    """
    loader = _MemoLoader(text)
    scalars: dict[tuple[str, Any], Any] = {}
    containers: list[Any] = []  # open lists and dicts, innermost last
    keys: list[Any] = []  # per open container: the key waiting for its value (dicts) or _NO_KEY
    root: Any = None
    documents = 0
    try:
        while True:
            event = loader.get_event()
            kind = type(event)
            if kind is yaml.ScalarEvent:
                if event.anchor is not None or event.tag not in (None, "!"):
                    raise _NotPlain
                key = (event.value, event.implicit)
                value = scalars.get(key, _NO_KEY)
                if value is _NO_KEY:
                    value = scalars[key] = _construct_scalar(loader, event)
            elif kind is yaml.MappingStartEvent or kind is yaml.SequenceStartEvent:
                if event.anchor is not None or event.tag is not None:
                    raise _NotPlain
                if len(containers) >= MAX_DEPTH:
                    raise _TooDeep
                value = {} if kind is yaml.MappingStartEvent else []
            elif kind is yaml.MappingEndEvent or kind is yaml.SequenceEndEvent:
                containers.pop()
                keys.pop()
                continue
            elif kind is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise _NotPlain  # the safe loader names the second document
                continue
            elif kind is yaml.StreamEndEvent:
                return root
            elif kind is yaml.AliasEvent:
                raise _NotPlain
            else:  # stream start, document end
                continue
            if not containers:
                root = value
            else:
                parent = containers[-1]
                if type(parent) is list:
                    parent.append(value)
                elif keys[-1] is _NO_KEY:
                    if type(value) in (dict, list):
                        raise _NotPlain  # a collection as a key: the safe loader's message
                    keys[-1] = value
                else:
                    parent[keys[-1]] = value
                    keys[-1] = _NO_KEY
            if type(value) in (dict, list):
                containers.append(value)
                keys.append(_NO_KEY)
    finally:
        loader.dispose()


def _construct_scalar(loader: Any, event: Any) -> Any:
    tag = loader.resolve(yaml.ScalarNode, event.value, event.implicit)
    if tag not in _SCALAR_TAGS:
        raise _NotPlain  # merge keys, timestamps, binary, '=': the safe loader's rules
    return loader.construct_object(yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark, event.style))


def _check_depth(root: yaml.Node) -> None:
    stack = [(root, 1)]
    seen: set[int] = set()
    while stack:
        node, depth = stack.pop()
        if depth > MAX_DEPTH:
            raise _TooDeep
        if id(node) in seen:
            continue
        seen.add(id(node))
        stack.extend((c, depth + 1) for c in _children(node))


def _one_line(message: object) -> str:
    text = " ".join(str(message).split())
    return text if len(text) <= 200 else text[:197] + "..."


def _check_aliases(root: yaml.Node, path: str | Path, error: type[SpecError]) -> None:
    """Refuse a node graph whose aliases recurse or expand beyond the bound (iterative: no deep recursion)."""
    bound = limits.ALIAS_NODES.value
    size: dict[int, float] = {}  # expanded node count below and including each node, once finished
    on_path: set[int] = set()
    distinct = 0
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, children_done = stack.pop()
        key = id(node)
        children = _children(node)
        if children_done:
            on_path.discard(key)
            size[key] = 1.0 + sum(size[id(c)] for c in children)
            if size[key] - distinct > bound:
                raise error(str(path), "", f"aliases expand the document too far: "
                            f"{limits.ALIAS_NODES.exceeded(size[key] - distinct)}", node.start_mark.line + 1)
            continue
        if key in size:
            continue
        if key in on_path:
            raise error(str(path), "", "an alias refers to its own anchor (a recursive document)",
                        node.start_mark.line + 1)
        if depth > MAX_DEPTH:
            raise error(str(path), "", f"nested deeper than {MAX_DEPTH} levels", node.start_mark.line + 1)
        distinct += 1
        on_path.add(key)
        stack.append((node, depth, True))
        for c in children:
            if id(c) in on_path:
                raise error(str(path), "", "an alias refers to its own anchor (a recursive document)",
                            c.start_mark.line + 1)
            if id(c) not in size:
                stack.append((c, depth + 1, False))


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def parse_value(text: str, what: str, error: type[SpecError]) -> Any:
    """One YAML value given on the command line (``--set KEY=VALUE``), with the same bounds as a file."""
    return load_yaml(text, what, error)[1]


def _line_in(root: yaml.Node, key: str) -> int | None:
    """1-based line of the node at key path ``key`` (``walls[3].center``), or of its deepest ancestor found.

    Entries of a mapping are found at their key's line, items of a list at their own first line. Keys that
    contain dots are matched whole (the longest key that fits wins).
    """
    node, line, rest = root, root.start_mark.line + 1, key
    while rest:
        if isinstance(node, yaml.SequenceNode) and rest.startswith("["):
            close = rest.find("]")
            if close < 0 or not rest[1:close].isdigit() or int(rest[1:close]) >= len(node.value):
                break
            node = node.value[int(rest[1:close])]
            line, rest = node.start_mark.line + 1, rest[close + 1:]
        elif isinstance(node, yaml.MappingNode):
            name = rest[1:] if rest.startswith(".") else rest
            best: tuple[yaml.Node, yaml.Node] | None = None
            for key_node, value_node in node.value:
                k = str(key_node.value)
                fits = name == k or name.startswith((k + ".", k + "["))
                if fits and (best is None or len(k) > len(str(best[0].value))):
                    best = (key_node, value_node)
            if best is None:
                break
            line, node, rest = best[0].start_mark.line + 1, best[1], name[len(str(best[0].value)):]
        else:
            break
    return line


def join(path: str, key: str | int) -> str:
    """Key path of a child: ``join("walls", 3) == "walls[3]"``, ``join("goal", "position") == "goal.position"``."""
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else key


class SpecReader:
    """A parsed YAML document plus the helpers that validate its values.

    Args:
        path: the file it came from (used in messages and to resolve relative paths).
        data: the parsed document.
        error: the :class:`SpecError` subclass to raise.
        text: the document's YAML text, composed into a node tree when a line number is first needed
            (None: no line numbers).
        root: that node tree, if already composed.
    """

    def __init__(self, path: str | Path, data: Any, error: type[SpecError], text: str | None = None,
                 root: yaml.Node | None = None) -> None:
        self.path = Path(path)
        self.data = data
        self.error = error
        self._text = text
        self._root = root

    @classmethod
    def from_file(cls, path: str | Path, error: type[SpecError]) -> SpecReader:
        """Read and parse ``path``; a missing, unreadable, empty or non-YAML file raises ``error``."""
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise error(str(p), "", "file not found") from None
        except IsADirectoryError:
            raise error(str(p), "", "is a directory, expected a YAML file") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise error(str(p), "", f"cannot read file ({exc.__class__.__name__})") from None
        return cls.from_text(text, p, error)

    @classmethod
    def from_text(cls, text: str, path: str | Path, error: type[SpecError]) -> SpecReader:
        """Parse YAML ``text`` as if read from ``path`` (see :func:`load_yaml` for the bounds on aliases)."""
        node, data = load_yaml(text, path, error)
        if data is None:
            raise error(str(path), "", "file is empty")
        if not isinstance(data, dict):
            raise error(str(path), "", f"top level must be a mapping, got {type_name(data)}", 1)
        return cls(path, data, error, text, node)

    # -- errors -------------------------------------------------------------------------------------------
    def line_of(self, key: str) -> int | None:
        """Line of ``key`` or of its nearest parent that has one."""
        if self._root is None and self._text is not None:
            self._root = _load_through_nodes(self._text, self.path, self.error)[0]
        return None if self._root is None else _line_in(self._root, key)

    def fail(self, key: str, reason: str) -> NoReturn:
        raise self.error(str(self.path), key, reason, self.line_of(key))

    # -- structure ----------------------------------------------------------------------------------------
    def mapping(self, value: Any, key: str, allowed: Sequence[str] | None = None) -> Mapping[str, Any]:
        if not isinstance(value, dict):
            self.fail(key, f"expected a mapping, got {type_name(value)}")
        if allowed is not None:
            for k in value:
                if k not in allowed:
                    self.fail(join(key, str(k)), f"unknown key (expected one of: {', '.join(allowed)})")
        return value

    def sequence(self, value: Any, key: str) -> list[Any]:
        if not isinstance(value, list):
            self.fail(key, f"expected a list, got {type_name(value)}")
        return value

    def require(self, mapping: Mapping[str, Any], name: str, parent: str = "") -> Any:
        if name not in mapping:
            self.fail(join(parent, name) if parent else name, "required key is missing")
        return mapping[name]

    # -- scalars ------------------------------------------------------------------------------------------
    def number(self, value: Any, key: str, *, positive: bool = False, nonneg: bool = False,
               minimum: float | None = None, maximum: float | None = None) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            self.fail(key, f"expected a number, got {type_name(value)}")
        x = float(value)
        if not math.isfinite(x):
            self.fail(key, f"must be finite, got {x}")
        if positive and x <= 0:
            self.fail(key, f"must be positive, got {x:g}")
        if nonneg and x < 0:
            self.fail(key, f"must not be negative, got {x:g}")
        if minimum is not None and x < minimum:
            self.fail(key, f"must be at least {minimum:g}, got {x:g}")
        if maximum is not None and x > maximum:
            self.fail(key, f"must be at most {maximum:g}, got {x:g}")
        return x

    def integer(self, value: Any, key: str, *, minimum: int | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(key, f"expected an integer, got {type_name(value)}")
        if minimum is not None and value < minimum:
            self.fail(key, f"must be at least {minimum}, got {value}")
        return int(value)

    def boolean(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            self.fail(key, f"expected true or false, got {type_name(value)}")
        return value

    def string(self, value: Any, key: str, choices: Sequence[str] | None = None) -> str:
        if not isinstance(value, str) or not value:
            self.fail(key, f"expected a non-empty string, got {type_name(value)}")
        if choices is not None and value not in choices:
            self.fail(key, f"must be one of {', '.join(choices)}; got {value!r}")
        return value

    def vector(self, value: Any, key: str, n: int, *, positive: bool = False) -> tuple[float, ...]:
        if not isinstance(value, list | tuple):
            self.fail(key, f"expected a list of {n} numbers, got {type_name(value)}")
        if len(value) != n:
            self.fail(key, f"expected {n} numbers, got {len(value)}")
        return tuple(self.number(v, join(key, i), positive=positive) for i, v in enumerate(value))

    def resolve_path(self, value: Any, key: str) -> Path:
        """A path value, relative paths resolved against the file's own folder."""
        s = self.string(value, key)
        p = Path(s).expanduser()
        return p if p.is_absolute() else (self.path.parent / p)


def type_name(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int | float):
        return f"a number ({value!r})"
    if isinstance(value, str):
        return f"a string ({value!r})"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__
