"""A YAML answer file with broken lines -> the same text with those lines blanked, and why.

One student's mistyped line (an unclosed quote, ``G: a: b``) must not cost them every other
answer. :func:`salvage` finds the syntax error with PyYAML's parser (events only: nothing
is built, an alias is never expanded), blanks the line that caused it -- the reported line,
one of the three before it or the line where the broken quote or bracket opened, whichever
lets the file parse furthest -- and repeats, at most :data:`MAX_BLANKED` times. Line numbers
are kept (a blanked line stays, empty). :func:`item_at` tells which answer a blanked line
held, from its indentation.

>>> text, skipped = salvage('student: {id: A1}\\nanswers:\\n  e1:\\n    a: "x\\n    b: "y"\\n')
>>> sorted(skipped), item_at('student: {id: A1}\\nanswers:\\n  e1:\\n    a: "x\\n', 4)
([4], ('e1', 'a', '"x'))
"""

from __future__ import annotations

import re

import yaml

__all__ = ["salvage", "item_at", "syntax_error", "MAX_BLANKED", "MAX_SALVAGE_CHARS"]

MAX_BLANKED = 20                 # broken lines blanked in one file before giving up
MAX_SALVAGE_CHARS = 256 * 1024   # larger files are not salvaged (each try parses them again)
_KEY = re.compile(r"""^(?P<indent>[ ]*)(?P<quote>["']?)(?P<key>[^\s:#"'][^:#"']*?)(?P=quote)[ ]*:(?:[ ]+(?P<value>.*))?$""")


def syntax_error(text: str) -> tuple[int, int | None, str] | None:
    """(problem line, context line or None, problem) of the first syntax error, 1-based."""
    try:
        for _ in yaml.parse(text, Loader=yaml.SafeLoader):
            pass
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        context = error.context_mark.line + 1 if error.context_mark else None
        return (mark.line + 1 if mark else 1), context, error.problem or error.context or "invalid YAML"
    except yaml.YAMLError as error:
        return 1, None, str(error)
    return None


def salvage(text: str) -> tuple[str, dict[int, str]]:
    """The text with its broken lines blanked, and {line: syntax problem} for each one.

    Returns the text unchanged (and ``{}``) when it parses, or when it cannot be mended
    within the limits (the caller then reports the file's first syntax error)."""
    if len(text) > MAX_SALVAGE_CHARS:
        return text, {}
    skipped: dict[int, str] = {}
    current = text
    for _ in range(MAX_BLANKED):
        found = syntax_error(current)
        if found is None:
            return current, skipped
        line, context, problem = found
        best = _best_line(current, line, context)
        if best is None:
            break
        skipped[best] = problem
        current = _blank(current, best)
    return (current, skipped) if syntax_error(current) is None else (text, {})


def _best_line(text: str, line: int, context: int | None) -> int | None:
    """The candidate line whose blanking lets the text parse furthest (or entirely)."""
    lines = text.split("\n")
    candidates = [n for n in dict.fromkeys([line, line - 1, line - 2, line - 3, context])
                  if n is not None and 1 <= n <= len(lines) and lines[n - 1].strip()]
    best, reach = None, -1
    for n in candidates:
        after = syntax_error(_blank(text, n))
        if after is None:
            return n
        if after[0] > reach:
            best, reach = n, after[0]
    return best


def _blank(text: str, line: int) -> str:
    lines = text.split("\n")
    lines[line - 1] = ""
    return "\n".join(lines)


def item_at(original: str, line: int) -> tuple[str, str, str] | None:
    """(exercise, item, the answer as written) held by ``line`` of ``original`` when it is an
    item line under ``answers:``; None otherwise."""
    lines = original.split("\n")
    if not 1 <= line <= len(lines):
        return None
    own = _KEY.match(lines[line - 1])
    if own is None or not own["indent"]:
        return None
    indent = len(own["indent"])
    exercise = None
    for above in reversed(lines[: line - 1]):
        found = _KEY.match(above)
        if found is None or len(found["indent"]) >= indent:
            continue
        if exercise is None:
            if found["value"]:          # "key: value" above: not the exercise's opening line
                return None
            exercise = found["key"]
            indent = len(found["indent"])
            if indent == 0:
                return None
        else:
            return (exercise, own["key"].strip(), (own["value"] or "").strip()) \
                if found["key"] == "answers" and not found["indent"] else None
    return None
