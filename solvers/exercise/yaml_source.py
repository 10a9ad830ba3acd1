"""Read a YAML file with ``yaml.safe_load`` semantics, bounded, keeping the line of every key.

``read_yaml(path)`` returns ``(data, lines)``: plain Python data and a mapping from a key
path (a tuple of mapping keys and list indices) to its 1-based line. Every failure is an
:class:`ExerciseError` naming the file, and the line (and key) where one is known:

- the path is not a regular file (a folder, a pipe, a device: refused without blocking),
  or is larger than :data:`MAX_FILE_BYTES` (at most that many bytes + 1 are ever read);
- bytes that are not UTF-8, or a control character other than tab, LF and CR (also one
  written as an escape in a quoted string);
- a syntax error, an empty file, a duplicate key, an unsupported tag, a value PyYAML cannot
  build (``2020-13-45``), a number that is not finite (``.nan``, ``.inf``, ``1.0e+400``);
- more than :data:`MAX_DEPTH` levels of nesting or :data:`MAX_NODES` nodes, more than
  :data:`MAX_ALIASES` aliases, a recursive alias, or aliases that would expand the document
  beyond :data:`MAX_EXPANDED_NODES` nodes. These are checked on the composed node graph,
  before any Python object is built (a "billion laughs" file never grows).

>>> data, lines = read_yaml_text("a: 1\\nb: [x, y]\\n", "e.yaml")
>>> data, lines[("b", 1)]
({'a': 1, 'b': ['x', 'y']}, 2)
>>> read_yaml_text("a: &x [1, *x]\\n", "e.yaml")
Traceback (most recent call last):
    ...
robodyn.solvers.errors.ExerciseError: e.yaml:1: a[2]: the alias *x refers to itself (hint: remove the anchor '&x' inside its own value)
"""

from __future__ import annotations

import math
import os
import re
import stat
from pathlib import Path
from typing import Any

import yaml

from robodyn.solvers.errors import ExerciseError

__all__ = ["read_yaml", "read_yaml_text", "read_bytes", "Lines", "MAX_FILE_BYTES", "MAX_DEPTH",
           "MAX_NODES", "MAX_ALIASES", "MAX_EXPANDED_NODES"]

Duplicate = tuple  # (key path, first line, later line)
Lines = dict[tuple, int]

#: largest file read, in bytes (1 MiB; the Puma 560 file, the largest shipped, is ~3 KiB)
MAX_FILE_BYTES = 1 << 20
#: deepest nesting of mappings and lists (an exercise file needs 5)
MAX_DEPTH = 50
#: most nodes (scalars, mappings, lists) in the file as written
MAX_NODES = 50_000
#: most aliases (``*name``) in one file
MAX_ALIASES = 100
#: most nodes once every alias is expanded (what the loader walks)
MAX_EXPANDED_NODES = 50_000

# what may appear in the text: tab, LF, CR and printable Unicode (no C0/C1 controls, DEL,
# surrogates or U+FFFE/U+FFFF), and none of the invisible characters that change how text
# reads on a terminal or a page: line and paragraph separators (U+2028, U+2029), bidi
# embeddings, overrides and isolates (U+202A-U+202E, U+2066-U+2069), a byte-order mark
# inside the text (U+FEFF) and tag characters (U+E0000-U+E007F). Joiners and the
# left-to-right/right-to-left marks stay: names in many scripts need them.
_FORBIDDEN = re.compile("[^\t\n\r\x20-\x7e\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]"
                        "|[\u2028-\u202e\u2066-\u2069\ufeff\U000e0000-\U000e007f]")


def read_bytes(path: str | Path, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of the regular file ``path`` (at most ``limit``); anything else is refused.

    The type is checked with ``os.stat`` before opening, and again on the open descriptor
    (opened with ``O_NONBLOCK``, so a path swapped for a FIFO in between cannot block)."""
    name = str(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise ExerciseError(None, "no such file", file=name, hint="check the path") from None
    except OSError as error:
        raise ExerciseError(None, f"cannot be read ({error.strerror})", file=name) from None
    _check_regular(info, name, limit)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        descriptor = os.open(path, flags)
    except OSError as error:
        raise ExerciseError(None, f"cannot be read ({error.strerror})", file=name) from None
    try:
        _check_regular(os.fstat(descriptor), name, limit)
        data = read_descriptor(descriptor, limit)
    except OSError as error:
        raise ExerciseError(None, f"cannot be read ({error.strerror})", file=name) from None
    finally:
        os.close(descriptor)
    if len(data) > limit:
        raise _too_large(name, limit)
    return data


def read_descriptor(descriptor: int, limit: int) -> bytes:
    """At most ``limit`` + 1 bytes of an open file (one more than allowed tells it is too
    large without reading the rest)."""
    chunks, size = [], 0
    while size <= limit:
        chunk = os.read(descriptor, limit + 1 - size)
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
    return b"".join(chunks)


def _check_regular(info: os.stat_result, name: str, limit: int) -> None:
    if stat.S_ISDIR(info.st_mode):
        raise ExerciseError(None, "is a folder, not a file", file=name)
    if not stat.S_ISREG(info.st_mode):
        raise ExerciseError(None, "is not a regular file (a pipe, device or socket)", file=name,
                            hint="give the path of a YAML file")
    if info.st_size > limit:
        raise _too_large(name, limit)


def _too_large(name: str, limit: int) -> ExerciseError:
    size = f"{limit >> 20} MiB" if limit % (1 << 20) == 0 else f"{limit} bytes"
    return ExerciseError(None, f"is larger than {size}, the limit for an input file",
                         file=name, hint="an exercise or answer file is a few KiB of YAML")


def read_yaml(path: str | Path) -> tuple[Any, Lines]:
    """Load ``path``; see the module docstring."""
    name = str(path)
    raw = read_bytes(path)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        raise ExerciseError(None, f"byte 0x{raw[error.start]:02x} is not UTF-8", file=name,
                            line=line, hint="save the file as UTF-8") from None
    return read_yaml_text(text, name)


def read_yaml_text(text: str, name: str = "<input>", *, finite_numbers: bool = True,
                   limit: int = MAX_FILE_BYTES,
                   duplicates: list[Duplicate] | None = None) -> tuple[Any, Lines]:
    """Like :func:`read_yaml` for text already in memory. ``finite_numbers=False`` lets
    ``.nan``/``.inf`` through as floats, for a reader that judges each value on its own
    (an answer file: one such answer is that item's problem, not the whole file's).

    With a ``duplicates`` list, a duplicate key is recorded there instead of refused: the
    first value is kept, two mappings under the same key are merged (their common keys
    recorded in turn), and each record is ``(key path, first line, later line)``."""
    if len(text) > limit:
        raise _too_large(name, limit)
    if text.startswith("\ufeff"):
        text = text[1:]
    bad = _FORBIDDEN.search(text)
    if bad:
        line = text.count("\n", 0, bad.start()) + 1
        column = bad.start() - (text.rfind("\n", 0, bad.start()) + 1) + 1
        raise ExerciseError(None, f"{_describe(bad.group())} at column {column}",
                            file=name, line=line, hint="remove it; only tab and line breaks are allowed")
    loader = _BoundedLoader(text, name)
    loader.finite_numbers = finite_numbers
    loader.duplicates = duplicates
    try:
        node = loader.get_single_node()
        if node is None:
            raise ExerciseError(None, "the file is empty", file=name, line=1,
                                hint="an exercise file is a YAML mapping with id, kind, ...")
        _check_expansion(node, name, loader.anchor_names)
        lines: Lines = {(): node.start_mark.line + 1}
        data = _construct(loader, node, (), lines, name)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line = mark.line + 1 if mark else None
        problem = error.problem or error.context or "invalid YAML"
        raise ExerciseError(None, f"YAML syntax error: {problem}", file=name, line=line,
                            hint="check indentation, colons and quotes on that line") from None
    except yaml.YAMLError as error:
        raise ExerciseError(None, f"YAML error: {error}", file=name) from None
    finally:
        loader.dispose()
    return data, lines


class _BoundedLoader(yaml.SafeLoader):
    """A SafeLoader whose composer counts nodes, aliases and depth as it builds the graph."""

    def __init__(self, text: str, name: str):
        super().__init__(text)
        self.name = name
        self.depth = 0
        self.nodes = 0
        self.aliases = 0
        self.path: list = []
        self.anchor_names: dict[int, str] = {}   # id(node) -> its anchor, for messages
        self.finite_numbers = True
        self.duplicates: list[Duplicate] | None = None

    def compose_node(self, parent, index):  # noqa: D401 - PyYAML's hook
        event = self.peek_event()
        line = event.start_mark.line + 1
        if isinstance(index, yaml.ScalarNode):
            part = index.value
        elif isinstance(index, int) and not isinstance(index, bool):
            part = index
        else:
            part = None
        self.path.append(part)
        try:
            if isinstance(event, yaml.AliasEvent):
                self.aliases += 1
                if self.aliases > MAX_ALIASES:
                    raise self._refuse(f"more than {MAX_ALIASES} aliases", line,
                                       "write the values out; aliases (*name) are for a few repeats")
                return super().compose_node(parent, index)
            self.nodes += 1
            if self.nodes > MAX_NODES:
                raise self._refuse(f"more than {MAX_NODES} values in one file", line,
                                   "an exercise file holds a few hundred values")
            self.depth += 1
            if self.depth > MAX_DEPTH:
                raise self._refuse(f"nested more than {MAX_DEPTH} levels deep", line,
                                   "an exercise file nests a few levels of mappings and lists")
            try:
                node = super().compose_node(parent, index)
            finally:
                self.depth -= 1
            if getattr(event, "anchor", None):
                self.anchor_names[id(node)] = event.anchor
            return node
        finally:
            self.path.pop()

    def _refuse(self, message: str, line: int, hint: str) -> ExerciseError:
        parts = [p for p in self.path if p is not None]
        return ExerciseError(_short(_dotted(tuple(parts))) or None, message, file=self.name,
                             line=line, hint=hint)


def _check_expansion(root: yaml.Node, name: str, anchors: dict[int, str]) -> None:
    """Refuse recursive aliases, and graphs that expand beyond the node or depth limits.

    Each node is visited once (sizes and heights memoised), so the walk costs the composed
    size, not the expanded one."""
    memo: dict[int, tuple[int, int]] = {}
    active: set[int] = set()

    def walk(node: yaml.Node, depth: int, path: tuple) -> tuple[int, int]:
        key = id(node)
        if key in active:
            anchor = anchors.get(key, "...")
            raise ExerciseError(_dotted(path) or None, f"the alias *{anchor} refers to itself",
                                file=name, line=node.start_mark.line + 1,
                                hint=f"remove the anchor '&{anchor}' inside its own value")
        if key not in memo:
            active.add(key)
            size, height = 1, 0
            for part, child in _children(node):
                child_size, child_height = walk(child, depth + 1,
                                                path if part is None else path + (part,))
                size += child_size
                height = max(height, child_height + 1)
                if size > MAX_EXPANDED_NODES:
                    raise ExerciseError(_short(_dotted(path)) or None,
                                        f"aliases expand this file beyond {MAX_EXPANDED_NODES} values",
                                        file=name, line=node.start_mark.line + 1,
                                        hint="write the values out; aliases (*name) are for a few repeats")
            active.discard(key)
            memo[key] = (size, height)
        size, height = memo[key]
        if depth + height > MAX_DEPTH:
            raise ExerciseError(_short(_dotted(path)) or None,
                                f"aliases nest this file more than {MAX_DEPTH} levels deep",
                                file=name, line=node.start_mark.line + 1,
                                hint="an exercise file nests a few levels of mappings and lists")
        return memo[key]

    walk(root, 1, ())


def _children(node: yaml.Node):
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            yield None, key_node
            yield (key_node.value if isinstance(key_node, yaml.ScalarNode) else None), value_node
    elif isinstance(node, yaml.SequenceNode):
        yield from enumerate(node.value)


_PLAIN_TAGS = ("tag:yaml.org,2002:map", "tag:yaml.org,2002:seq", "tag:yaml.org,2002:omap")


def _construct(loader: yaml.SafeLoader, node: yaml.Node, path: tuple, lines: Lines, name: str) -> Any:
    if isinstance(node, (yaml.MappingNode, yaml.SequenceNode)) and node.tag not in _PLAIN_TAGS:
        raise ExerciseError(_dotted(path) or None, f"unsupported YAML tag {node.tag}", file=name,
                            line=node.start_mark.line + 1, hint="remove the '!!...' tag")
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        result: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = _construct(loader, key_node, path, {}, name) \
                if isinstance(key_node, yaml.ScalarNode) else None
            if not isinstance(key_node, yaml.ScalarNode) or isinstance(key, (list, dict)):
                raise ExerciseError(None, "a mapping key must be a plain value", file=name,
                                    line=key_node.start_mark.line + 1)
            if key in result:
                if loader.duplicates is None:
                    raise ExerciseError(_dotted(path + (key,)), "duplicate key", file=name,
                                        line=key_node.start_mark.line + 1,
                                        hint="each key may appear once; remove one of them")
                _merge_duplicate(loader, result, key, key_node, value_node, path, lines, name)
                continue
            lines[path + (key,)] = key_node.start_mark.line + 1
            result[key] = _construct(loader, value_node, path + (key,), lines, name)
        return result
    if isinstance(node, yaml.SequenceNode):
        items = []
        for index, item in enumerate(node.value):
            lines[path + (index,)] = item.start_mark.line + 1
            items.append(_construct(loader, item, path + (index,), lines, name))
        return items
    return _scalar(loader, node, path, name)


def _merge_duplicate(loader, result: dict, key, key_node, value_node, path: tuple, lines: Lines,
                     name: str) -> None:
    """A repeated key, when duplicates are recorded: keep the first value; merge a mapping
    into the first mapping, recording the keys both have (recursively)."""
    later: Lines = {}
    value = _construct(loader, value_node, path + (key,), later, name)
    first = result[key]
    if not (isinstance(first, dict) and isinstance(value, dict)):
        loader.duplicates.append((path + (key,), lines[path + (key,)], key_node.start_mark.line + 1))
        return
    _merge_mappings(loader, first, value, path + (key,), lines, later)


def _merge_mappings(loader, first: dict, value: dict, path: tuple, lines: Lines, later: Lines) -> None:
    for sub, sub_value in value.items():
        where = path + (sub,)
        if sub not in first:
            first[sub] = sub_value
            lines.update({p: n for p, n in later.items() if p[:len(where)] == where})
        elif isinstance(first[sub], dict) and isinstance(sub_value, dict):
            _merge_mappings(loader, first[sub], sub_value, where, lines, later)
        else:
            loader.duplicates.append((where, lines[where], later[where]))


def _scalar(loader: yaml.SafeLoader, node: yaml.Node, path: tuple, name: str) -> Any:
    line = node.start_mark.line + 1
    try:
        value = loader.construct_object(node, deep=True)
    except yaml.YAMLError:
        raise
    except Exception as error:  # PyYAML's constructors raise ValueError, IndexError...
        detail = f" ({error})" if str(error) else ""
        raise ExerciseError(_dotted(path) or None, f"cannot read the value {node.value!r}{detail}",
                            file=name, line=line, hint="quote it to make it a text") from None
    if isinstance(value, float) and not math.isfinite(value) and loader.finite_numbers:
        raise ExerciseError(_dotted(path) or None, f"the number {node.value} is not finite",
                            file=name, line=line, hint="write a finite number")
    if isinstance(value, str):
        bad = _FORBIDDEN.search(value)
        if bad:
            raise ExerciseError(_dotted(path) or None,
                                f"{_describe(bad.group())} in a quoted text",
                                file=name, line=line, hint="remove the escape ('\\x..', '\\u....')")
    return value


def _describe(character: str) -> str:
    code = ord(character)
    kind = "control character" if code < 0x20 or 0x7f <= code <= 0x9f else "unprintable character"
    return f"{kind} U+{code:04X}"


def _short(text: str, limit: int = 60) -> str:
    return text if len(text) <= limit else text[:limit] + "..."


def _dotted(path: tuple) -> str:
    """``("robot", "links", 0, "mass")`` -> ``robot.links[1].mass`` (lists 1-based)."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part + 1}]"
        else:
            text += ("." if text else "") + str(part)
    return text
