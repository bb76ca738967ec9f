"""Reading validated YAML documents with key paths and line numbers in every error.

World, robot, options and sweep files all go through :class:`SpecReader`, so every bad value is reported
the same way: ``FILE:LINE: key.path[3]: what is wrong``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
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


def load_yaml(text: str, path: str | Path, error: type[SpecError]) -> tuple[yaml.Node | None, Any]:
    """Parse YAML ``text`` once into its node tree and its data, refusing what could exhaust memory or recurse.

    Aliases are allowed (``&anchor`` / ``*anchor``) as long as they add at most
    :data:`bipedsim.limits.ALIAS_NODES` nodes to the document once expanded (a "billion laughs" of nested
    aliases is refused in milliseconds, before anything is built); an alias inside its own anchor, nesting
    deeper than :data:`MAX_DEPTH` levels and integers too long for Python are refused too.

    Returns:
        The root node (None for an empty document) and the data built from it.

    Raises:
        SpecError: of class ``error``, one line naming ``path`` (and the line where YAML knows it).
    """
    try:
        node = yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as exc:
        line = exc.problem_mark.line + 1 if exc.problem_mark is not None else None
        raise error(str(path), "", f"not valid YAML ({_one_line(exc.problem)})", line) from None
    except yaml.YAMLError as exc:
        raise error(str(path), "", f"not valid YAML ({_one_line(exc)})") from None
    except RecursionError:
        raise error(str(path), "", f"nested deeper than {MAX_DEPTH} levels") from None
    if node is None:
        return None, None
    if "&" in text:  # without an anchor there is no alias: skip the walk (large imported worlds load faster)
        _check_aliases(node, path, error)
    loader = _LOADER("")
    try:
        data = loader.construct_document(node)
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
    finally:
        loader.dispose()
    return node, data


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
    node, data = load_yaml(text, what, error)
    return data


class _TooDeep(Exception):
    pass


def _collect_lines(node: yaml.Node, path: str, lines: dict[str, int], depth: int = 0) -> None:
    if depth > MAX_DEPTH:
        raise _TooDeep
    lines[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            key = str(key_node.value)
            child = f"{path}.{key}" if path else key
            lines[child] = key_node.start_mark.line + 1
            _collect_lines(value_node, child, lines, depth + 1)
            lines[child] = key_node.start_mark.line + 1
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _collect_lines(item, f"{path}[{i}]", lines, depth + 1)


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
        lines: key path -> 1-based line number.
        error: the :class:`SpecError` subclass to raise.
    """

    def __init__(self, path: str | Path, data: Any, lines: dict[str, int], error: type[SpecError]) -> None:
        self.path = Path(path)
        self.data = data
        self.lines = lines
        self.error = error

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
        if node is None or data is None:
            raise error(str(path), "", "file is empty")
        lines: dict[str, int] = {}
        try:
            _collect_lines(node, "", lines)
        except (_TooDeep, RecursionError):
            raise error(str(path), "", f"nested deeper than {MAX_DEPTH} levels") from None
        if not isinstance(data, dict):
            raise error(str(path), "", f"top level must be a mapping, got {type_name(data)}", 1)
        return cls(path, data, lines, error)

    # -- errors -------------------------------------------------------------------------------------------
    def line_of(self, key: str) -> int | None:
        """Line of ``key`` or of its nearest parent that has one."""
        k = key
        while k:
            if k in self.lines:
                return self.lines[k]
            cut = max(k.rfind("."), k.rfind("["))
            k = k[:cut] if cut > 0 else ""
        return self.lines.get("")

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
