"""Solved exercises kept on disk, so a command solves an unchanged exercise only once.

In: a loaded :class:`~robodyn.solvers.exercise.model.Exercise` and the solve options. Out:
its :class:`~robodyn.solvers.steps.Solution`, from the cache when an entry matches, else
solved (``solve``) and stored. ``solve``, ``render`` and ``check`` use it; ``--no-cache``
turns it off (:func:`cached_solve` with ``cache=False`` neither reads nor writes).

An entry's key is made of everything the solution depends on: the exercise file's bytes,
robodyn's version, a fingerprint of robodyn's own code (every file of the ``solvers``
package and the step formulas, so an edited solver never serves an old solution), the
versions of sympy and Python, and the solve options (``form``). Its value is the pickled
solution (:func:`robodyn.solvers.pickling.dumps`). On a hit the solution is returned
with its ``exercise`` replaced by the one just loaded (the same file at another path
reports the new path); an entry whose stored exercise differs from the loaded one (a file
edited between loading and solving) is not used.

Where: ``$ROBODYN_CACHE_DIR``, else ``$XDG_CACHE_HOME/robodyn``, else ``~/.cache/robodyn``;
entries are ``solutions/<sha256 of the key>.pickle`` there. The cache can never make a
command fail: an entry that is truncated, corrupted or unreadable, a folder that cannot be
written, one that others may write to (entries are pickles: only the user's own files are
read) are ignored and the exercise is solved. An entry is written to a temporary file in
the same folder and renamed (:func:`robodyn.solvers.output_files.write_atomic`), so
concurrent runs never see half an entry. Bounds (docs/limits.md): an entry of more than
``MAX_ENTRY_BYTES`` is not stored; beyond ``MAX_TOTAL_BYTES`` in all the entries used
least recently are removed. ``ROBODYN_CACHE_DEBUG=1`` reports each hit, miss and store on
stderr.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import os
import re
import stat
import sys
from pathlib import Path
from typing import Any

from robodyn.solvers.exercise.model import Exercise
from robodyn.solvers.exercise.yaml_source import read_descriptor
from robodyn.solvers.steps import Solution
from robodyn.solvers.time_limit import stage

__all__ = ["cached_solve", "stored_solution", "store_solution", "cache_folder", "entry_key",
           "code_fingerprint", "fingerprint",
           "MAX_ENTRY_BYTES", "MAX_TOTAL_BYTES", "CACHE_DIR_ENV", "DEBUG_ENV"]

CACHE_DIR_ENV = "ROBODYN_CACHE_DIR"
DEBUG_ENV = "ROBODYN_CACHE_DEBUG"
MAX_ENTRY_BYTES = 64 << 20     # a bigger solution is not stored (those in exercises/ are < 1 MiB)
MAX_TOTAL_BYTES = 256 << 20    # beyond it, the entries used least recently are removed
FORMAT = 1                     # of an entry; a new layout gets a new number
_MAGIC = b"robodyn solution cache\n"
_ENTRY = re.compile(r"^[0-9a-f]{64}\.pickle$")
_SOLUTIONS = "solutions"


def cache_folder() -> Path:
    """The cache's folder: ``$ROBODYN_CACHE_DIR``, else ``$XDG_CACHE_HOME/robodyn``, else
    ``~/.cache/robodyn`` (an empty or relative ``XDG_CACHE_HOME`` is ignored, as the XDG
    specification says)."""
    chosen = os.environ.get(CACHE_DIR_ENV)
    if chosen:
        return Path(chosen).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg and os.path.isabs(xdg):
        return Path(xdg) / "robodyn"
    return Path.home() / ".cache" / "robodyn"


# ------------------------------------------------------------------------------ the key

@functools.lru_cache(maxsize=None)
def code_fingerprint() -> str:
    """The :func:`fingerprint` of robodyn's solver code and data (every file of the
    ``solvers`` package) and of the step formulas (``templates/formulas``); once per process."""
    import robodyn.solvers
    import robodyn.templates

    return fingerprint({"solvers": Path(robodyn.solvers.__file__).parent,
                        "formulas": Path(robodyn.templates.__file__).parent / "formulas"})


def fingerprint(roots: dict[str, Path]) -> str:
    """SHA-256 over the names and contents of every file under each root (compiled files and
    ``__pycache__`` left out), so editing any byte of them changes it."""
    digest = hashlib.sha256()
    for name, root in sorted(roots.items()):
        files = sorted(path for path in root.rglob("*")
                       if "__pycache__" not in path.relative_to(root).parts
                       and path.suffix not in (".pyc", ".pyo") and path.is_file())
        for path in files:
            digest.update(f"{name}/{path.relative_to(root).as_posix()}\0".encode())
            digest.update(hashlib.sha256(path.read_bytes()).digest())
    return digest.hexdigest()


@functools.lru_cache(maxsize=None)
def _versions() -> dict[str, str]:
    import sympy
    try:
        from importlib.metadata import version
        robodyn = version("robodyn")
    except Exception:   # not installed as a distribution (a bare checkout on sys.path)
        robodyn = "unknown"
    return {"robodyn": robodyn, "code": code_fingerprint(), "sympy": sympy.__version__,
            "python": f"{sys.implementation.cache_tag} {sys.version}"}


def entry_key(content: bytes, *, form: str) -> str:
    """The key of the solution of an exercise file with the bytes ``content``, as text."""
    return json.dumps({"format": FORMAT, "content": hashlib.sha256(content).hexdigest(),
                       **_versions(), "options": {"form": form}}, sort_keys=True)


# ------------------------------------------------------------------------------ solving

def cached_solve(exercise: Exercise, *, form: str = "auto", cache: bool = True,
                 folder: str | Path | None = None) -> Solution:
    """``solve(exercise, form=form)``, served from the cache when it holds the solution.

    ``cache=False`` neither reads nor writes the cache; ``folder`` overrides
    :func:`cache_folder`. Runs as the stage ``solving <id>`` of a command's time limit,
    like ``solve``; a cache that cannot be used is never an error."""
    from robodyn.solvers.solve import solve

    with stage(f"solving {exercise.id}"):
        entry = _Entry.find(exercise, form, folder) if cache else None
        if entry is not None:
            solution = entry.read(exercise)
            if solution is not None:
                return solution
        solution = solve(exercise, form=form)
        if entry is not None:
            entry.write(solution)
        return solution


def stored_solution(exercise: Exercise, *, form: str = "auto",
                    folder: str | Path | None = None) -> Solution | None:
    """The cached solution of ``exercise`` (with ``exercise`` in it), or None."""
    entry = _Entry.find(exercise, form, folder)
    return entry.read(exercise) if entry is not None else None


def store_solution(exercise: Exercise, solution: Solution, *, form: str = "auto",
                   folder: str | Path | None = None) -> bool:
    """Store ``solution`` as the solution of ``exercise``; False when it was not stored."""
    entry = _Entry.find(exercise, form, folder)
    return entry is not None and entry.write(solution)


def _debug(message: str) -> None:
    if os.environ.get(DEBUG_ENV, "") not in ("", "0"):
        print(f"robodyn cache: {message}", file=sys.stderr)


class _Entry:
    """One exercise's place in the cache: its file and its key."""

    def __init__(self, path: Path, key: str, label: str):
        self.path, self.key, self.label = path, key, label

    @classmethod
    def find(cls, exercise: Exercise, form: str, folder: str | Path | None) -> _Entry | None:
        """The entry of ``exercise`` (None when it has no file to read, or on any error)."""
        label = repr(str(exercise.id))
        if exercise.source is None:
            return None
        try:
            from robodyn.solvers.exercise.yaml_source import read_bytes
            content = read_bytes(exercise.source)
            key = entry_key(content, form=form)
            root = Path(folder) if folder is not None else cache_folder()
        except Exception as error:   # the file went away, the home folder is unknown...
            _debug(f"not used for {label}: {error}")
            return None
        name = hashlib.sha256(key.encode()).hexdigest() + ".pickle"
        return cls(root / _SOLUTIONS / name, key, label)

    def read(self, exercise: Exercise) -> Solution | None:
        """The stored solution with ``exercise`` in it, or None (missing or unusable)."""
        try:
            data = _read_own_file(self.path, _MAGIC_LIMIT + len(self.key) + MAX_ENTRY_BYTES)
        except FileNotFoundError:
            _debug(f"miss {self.label}")
            return None
        except Exception as error:
            _debug(f"ignored the entry of {self.label}: {error}")
            return None
        try:
            solution = _decode(data, self.key)
            if not _same_exercise(solution.exercise, exercise):
                raise ValueError("it was made from another exercise")
        except Exception as error:   # truncated, corrupted, from another robodyn...
            _debug(f"ignored the entry of {self.label}: {error}")
            return None
        try:
            os.utime(self.path)   # used now: pruning removes the entries used least recently
        except OSError:
            pass
        _debug(f"hit {self.label} ({self.path.name})")
        return dataclasses.replace(solution, exercise=exercise)

    def write(self, solution: Solution) -> bool:
        """Store ``solution``; False when it was not (never an error: a cache that cannot
        be written is skipped)."""
        from robodyn.solvers.output_files import write_atomic
        from robodyn.solvers.pickling import dumps

        try:
            payload = dumps(solution)
            if len(payload) > MAX_ENTRY_BYTES:
                _debug(f"not stored {self.label}: {len(payload)} bytes is more than "
                       f"{MAX_ENTRY_BYTES} bytes")
                return False
            folder = self.path.parent
            _own_folder(folder)
            write_atomic(self.path, _encode(self.key, payload))
            _debug(f"stored {self.label} ({self.path.name})")
        except Exception as error:   # unwritable, full disk, a solution that does not pickle
            _debug(f"not stored {self.label}: {error}")
            return False
        try:
            _prune(folder, keep=self.path)
        except OSError as error:
            _debug(f"not pruned: {error}")
        return True


# ------------------------------------------------------------------------------ entries

_MAGIC_LIMIT = len(_MAGIC) + 64 + 2 + 20   # magic, payload digest, new lines, slack


def _encode(key: str, payload: bytes) -> bytes:
    """An entry: magic line, the key (JSON, one line), the payload's SHA-256, the payload."""
    digest = hashlib.sha256(payload).hexdigest().encode()
    return b"".join((_MAGIC, key.encode(), b"\n", digest, b"\n", payload))


def _decode(data: bytes, key: str) -> Solution:
    """The solution in an entry for ``key``; ValueError when it is not a whole entry."""
    from robodyn.solvers.pickling import loads

    if not data.startswith(_MAGIC):
        raise ValueError("not a cache entry")
    header = len(_MAGIC)
    key_end = data.find(b"\n", header)
    digest_end = data.find(b"\n", key_end + 1) if key_end >= 0 else -1
    if digest_end < 0 or data[header:key_end] != key.encode():
        raise ValueError("another key")
    payload = data[digest_end + 1:]
    if hashlib.sha256(payload).hexdigest().encode() != data[key_end + 1:digest_end]:
        raise ValueError("truncated or corrupted")
    solution = loads(payload)
    if not isinstance(solution, Solution):
        raise ValueError("not a solution")
    return solution


def _same_exercise(stored: Any, loaded: Exercise) -> bool:
    """Whether the entry was made from this exercise (wherever its file is now)."""
    return (isinstance(stored, Exercise)
            and dataclasses.replace(stored, source=None) == dataclasses.replace(loaded, source=None))


def _own_folder(folder: Path) -> None:
    """Create the entries' folder (only its owner may use it) or check the existing one."""
    try:
        _check_own_folder(folder)
    except FileNotFoundError:
        folder.parent.mkdir(parents=True, exist_ok=True)
        try:
            os.mkdir(folder, 0o700)
        except FileExistsError:   # a concurrent run made it
            pass
        _check_own_folder(folder)


def _check_own_folder(folder: Path) -> None:
    """A real folder, the user's, that nobody else can write to (entries are pickles)."""
    info = os.lstat(folder)   # FileNotFoundError when there is none yet
    if not stat.S_ISDIR(info.st_mode):
        raise OSError(f"{folder} is not a folder")
    if hasattr(os, "geteuid") and (info.st_uid != os.geteuid() or info.st_mode & 0o022):
        raise PermissionError(f"{folder} is not the user's own folder (others may write to it)")


def _read_own_file(path: Path, limit: int) -> bytes:
    """The bytes of ``path``, a regular file of at most ``limit`` bytes in the user's own
    folder, owned by the user (never a link, a FIFO, someone else's file)."""
    _check_own_folder(path.parent)   # FileNotFoundError: an empty cache, a miss
    flags = (os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOFOLLOW", 0)
             | getattr(os, "O_BINARY", 0))
    descriptor = os.open(path, flags)
    try:
        info = os.fstat(descriptor)
        if not stat.S_ISREG(info.st_mode):
            raise OSError("not a regular file")
        if hasattr(os, "geteuid") and info.st_uid != os.geteuid():
            raise PermissionError("the file belongs to someone else")
        if info.st_size > limit:
            raise ValueError(f"larger than {limit} bytes")
        data = read_descriptor(descriptor, limit)
    finally:
        os.close(descriptor)
    if len(data) > limit:
        raise ValueError(f"larger than {limit} bytes")
    return data


def _prune(folder: Path, *, keep: Path, limit: int | None = None) -> None:
    """Remove the entries used least recently until all of them take at most ``limit``
    bytes (``MAX_TOTAL_BYTES``); ``keep`` (the entry just written) stays."""
    limit = MAX_TOTAL_BYTES if limit is None else limit
    entries = []
    total = 0
    with os.scandir(folder) as found:
        for item in found:
            if not _ENTRY.match(item.name):
                continue
            try:
                info = item.stat(follow_symlinks=False)
            except OSError:
                continue
            total += info.st_size
            entries.append((info.st_mtime_ns, item.name, info.st_size))
    entries.sort()
    for _, name, size in entries:
        if total <= limit:
            break
        if name == keep.name:
            continue
        try:
            os.unlink(folder / name)
        except FileNotFoundError:   # a concurrent run removed it
            pass
        total -= size
