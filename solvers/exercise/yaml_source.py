"""Read a YAML file with ``yaml.safe_load`` semantics, keeping the line of every key.

``read_yaml(path)`` returns ``(data, lines)``: plain Python data and a mapping from a key
path (a tuple of mapping keys and list indices) to its 1-based line. Every failure — a
missing file, bytes that are not UTF-8, a syntax error, an empty file, a duplicate key —
is an :class:`ExerciseError` naming the file and the line.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from robodyn.solvers.errors import ExerciseError

__all__ = ["read_yaml", "read_yaml_text", "Lines"]

Lines = dict[tuple, int]


def read_yaml(path: str | Path) -> tuple[Any, Lines]:
    """Load ``path``; see the module docstring."""
    path = Path(path)
    name = str(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ExerciseError(None, "no such file", file=name, hint="check the path") from None
    except IsADirectoryError:
        raise ExerciseError(None, "is a folder, not a file", file=name) from None
    except OSError as error:
        raise ExerciseError(None, f"cannot be read ({error.strerror})", file=name) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        raise ExerciseError(None, f"byte 0x{raw[error.start]:02x} is not UTF-8", file=name,
                            line=line, hint="save the file as UTF-8") from None
    return read_yaml_text(text, name)


def read_yaml_text(text: str, name: str = "<input>") -> tuple[Any, Lines]:
    """Like :func:`read_yaml` for text already in memory."""
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise ExerciseError(None, "the file is empty", file=name, line=1,
                                hint="an exercise file is a YAML mapping with id, kind, ...")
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


_PLAIN_TAGS = ("tag:yaml.org,2002:map", "tag:yaml.org,2002:seq", "tag:yaml.org,2002:omap")


def _construct(loader: yaml.SafeLoader, node: yaml.Node, path: tuple, lines: Lines, name: str) -> Any:
    if isinstance(node, (yaml.MappingNode, yaml.SequenceNode)) and node.tag not in _PLAIN_TAGS:
        raise ExerciseError(_dotted(path) or None, f"unsupported YAML tag {node.tag}", file=name,
                            line=node.start_mark.line + 1, hint="remove the '!!...' tag")
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        result: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if isinstance(key, (list, dict)):
                raise ExerciseError(None, "a mapping key must be a plain value", file=name,
                                    line=key_node.start_mark.line + 1)
            if key in result:
                raise ExerciseError(_dotted(path + (key,)), "duplicate key", file=name,
                                    line=key_node.start_mark.line + 1,
                                    hint="each key may appear once; remove one of them")
            lines[path + (key,)] = key_node.start_mark.line + 1
            result[key] = _construct(loader, value_node, path + (key,), lines, name)
        return result
    if isinstance(node, yaml.SequenceNode):
        items = []
        for index, item in enumerate(node.value):
            lines[path + (index,)] = item.start_mark.line + 1
            items.append(_construct(loader, item, path + (index,), lines, name))
        return items
    return loader.construct_object(node, deep=True)


def _dotted(path: tuple) -> str:
    """``("robot", "links", 0, "mass")`` -> ``robot.links[1].mass`` (lists 1-based)."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part + 1}]"
        else:
            text += ("." if text else "") + str(part)
    return text
