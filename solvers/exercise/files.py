"""Paths named on the command line -> the input files they stand for: the one folder walker.

In: files and folders, which suffixes count, whether folders are searched recursively, and
a test that keeps a file found inside a folder (an exercise file, an answer file). Out: the
files in order (each folder's files sorted). A file named explicitly is always kept, whatever
its suffix; a path that does not exist is an :class:`ExerciseError` naming it.

>>> import tempfile, pathlib
>>> root = pathlib.Path(tempfile.mkdtemp())
>>> for name in ("b.yaml", "a.yml", "notes.txt", "sub/c.yaml"):
...     (root / name).parent.mkdir(exist_ok=True); _ = (root / name).write_text("x: 1")
>>> [p.name for p in find_files([root], suffixes=(".yaml", ".yml"))]
['a.yml', 'b.yaml']
>>> [p.name for p in find_files([root], suffixes=(".yaml",), recursive=True)]
['b.yaml', 'c.yaml']
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Iterable

from robodyn.solvers.errors import ExerciseError

__all__ = ["find_files"]


def find_files(paths: Iterable[str | Path], *, suffixes: tuple[str, ...], recursive: bool = False,
               keep: Callable[[Path], bool] = lambda path: True,
               hint: str | None = None) -> list[Path]:
    """Expand ``paths``: folders give their regular files with one of ``suffixes``
    (case-insensitive) that ``keep`` accepts; files are kept as named."""
    found: list[Path] = []
    wanted = tuple(suffix.lower() for suffix in suffixes)
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            candidates = path.rglob("*") if recursive else path.iterdir()
            found += [candidate for candidate in sorted(candidates)
                      if candidate.suffix.lower() in wanted and candidate.is_file() and keep(candidate)]
        elif path.exists():
            found.append(path)
        else:
            raise ExerciseError(None, "no such file or folder", file=str(path), hint=hint)
    return found
