"""Where a check writes: outputs are regular files or new paths, never an input, never
inside one another; the feedback folder is replaced as a whole.

:func:`check_outputs` refuses (:class:`~robodyn.solvers.errors.OutputError`, before any
grading) a gradebook or class report that is a device, FIFO or folder, either inside the
feedback folder or both one path, an output that is an input of the run or a folder holding
one, and an existing feedback folder with anything but feedback documents of the formats
written (``*.md``, ``*.html``, ``*.pdf``) in it.
:func:`write_folder` writes a folder's files into a temporary folder beside it and swaps it
in (an atomic exchange where the system has one), so a kill leaves the old folder or the
new one, and no temporary folder survives a normal or failed run. :func:`file_stem` makes a
student id a bounded, safe file name.

>>> file_stem("../x"), file_stem("a/b"), len(file_stem("é" * 300).encode())
('_x', 'a_b', 111)
"""

from __future__ import annotations

import ctypes
import os
import re
import shutil
import tempfile
from pathlib import Path
from typing import Iterable, Mapping

from robodyn.solvers.errors import OutputError
from robodyn.solvers.output_files import (
    MAX_NAME_BYTES, TEMPORARY_SUFFIX, bounded_name, check_output_path, remove_stale_temporaries,
    temporary_prefix,
)

__all__ = ["check_outputs", "write_folder", "file_stem", "MAX_STEM_BYTES", "HASH_CHARS"]

MAX_STEM_BYTES = MAX_NAME_BYTES   # a longer id is cut there and given a hash suffix
HASH_CHARS = 10                  # hex digits of sha256(id) in that suffix


def file_stem(student_id: str) -> str:
    """A student id as a safe file name stem: no folders, no hidden files, at most
    ``MAX_STEM_BYTES + 1 + HASH_CHARS`` bytes of UTF-8 (cut ids keep a hash of the whole id)."""
    name = re.sub(r"[^\w.-]", "_", student_id).lstrip(".") or "student"
    return bounded_name(name, student_id)


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def check_outputs(gradebook: Path | None, feedback: Path | None, inputs: Iterable[Path], *,
                  feedback_suffixes: Iterable[str] = (".md",), class_report: Path | None = None) -> None:
    """Refuse outputs that would destroy something (see the module docstring);
    ``feedback_suffixes``: the documents the feedback folder will hold."""
    inputs = [Path(p).resolve() for p in inputs]
    suffixes = tuple(feedback_suffixes)
    if class_report is not None:
        target = _file_output(class_report, "class report", feedback, inputs)
        if gradebook is not None and Path(gradebook).resolve() == target:
            raise OutputError(f"{class_report}: the class report and the gradebook are one path")
    if gradebook is not None:
        _file_output(gradebook, "gradebook", feedback, inputs)
    if feedback is not None:
        folder = Path(feedback).resolve()
        if any(_inside(p, folder) for p in inputs):
            raise OutputError(f"{feedback}: the feedback folder cannot hold an input of the "
                              "check (answers or keys): it is replaced as a whole")
        if folder.exists() and not folder.is_dir():
            raise OutputError(f"{feedback}: the feedback output is a folder; this path is not one")
        if folder.is_dir():
            others = [p.name for p in folder.iterdir()
                      if p.suffix not in suffixes or p.is_symlink() or not p.is_file()]
            if others:
                raise OutputError(f"{feedback}: the feedback folder is replaced as a whole, and it "
                                  f"holds {others[0]!r}, which is no feedback document; give a new "
                                  "or an empty folder")


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically (Linux renameat2 RENAME_EXCHANGE); False where unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    return renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


def write_folder(folder: str | Path, files: Mapping[str, str | bytes]) -> list[Path]:
    """Replace ``folder`` by a folder holding exactly ``files`` (name -> text or bytes)."""
    folder = Path(folder)
    try:
        folder.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(folder.parent)
        temporary = Path(tempfile.mkdtemp(dir=folder.parent, prefix=temporary_prefix(folder.name),
                                          suffix=TEMPORARY_SUFFIX))
    except OSError as error:
        raise OutputError(f"{folder}: cannot create the feedback folder ({error.strerror})") from None
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o777 & ~umask)
        for name, text in files.items():
            if isinstance(text, bytes):
                (temporary / name).write_bytes(text)
            else:
                (temporary / name).write_text(text, encoding="utf-8")
        if folder.is_dir() and not folder.is_symlink():
            if not _exchange(temporary, folder):
                old = Path(tempfile.mkdtemp(dir=folder.parent, prefix=temporary_prefix(folder.name),
                                            suffix=TEMPORARY_SUFFIX))
                os.rename(folder, old / folder.name)
                os.rename(temporary, folder)
                temporary = old
        else:
            if folder.is_symlink():
                folder.unlink()
            os.rename(temporary, folder)
            temporary = None
    except OSError as error:
        raise OutputError(f"{folder}: cannot write the feedback ({error.strerror})") from None
    finally:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)
    return [folder / name for name in files]


def _file_output(path: Path, what: str, feedback: Path | None, inputs: list[Path]) -> Path:
    """One output file (the gradebook, the class report): not an input, a folder, a device
    or a FIFO, and not inside the feedback folder (replaced as a whole). Its resolved path."""
    try:
        check_output_path(path, protect=inputs)
    except OutputError as error:
        raise OutputError(f"{error}; the {what} must be a regular file or a new path") from None
    target = Path(path).resolve()
    if feedback is not None and _inside(target, Path(feedback).resolve()):
        raise OutputError(f"{path}: the {what} cannot be inside the feedback folder "
                          f"{feedback} (it is replaced as a whole)")
    return target
