"""Writing output files safely: atomically, never over an input, never onto a device.

An output is written to a temporary file beside it and renamed over it (``os.replace``), so
a reader sees the old file or the new one, never half of one. A temporary file's (or
folder's) name carries the writer's process id (``.<name>.rd<pid>-<random>.tmp``, from
:func:`temporary_prefix`): an interrupted write removes its own, and one left by a killed
process (``kill -9`` runs no clean-up) is removed by the next write into the same folder
once that process is gone.

>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> write_atomic(folder / "out.txt", "hola").read_text()
'hola'
>>> sorted(p.name for p in folder.iterdir())
['out.txt']
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import stat
import tempfile
from pathlib import Path
from typing import Iterable

from robodyn.solvers.errors import OutputError

__all__ = ["write_atomic", "check_output_path", "remove_stale_temporaries", "temporary_prefix",
           "TEMPORARY_SUFFIX", "bounded_name", "MAX_NAME_BYTES"]

_NAME_BUDGET = 120   # characters of the output's name kept in its temporary file's name
_TEMPORARY = re.compile(r"^\..*\.rd(\d+)-[A-Za-z0-9_]+\.tmp$")
TEMPORARY_SUFFIX = ".tmp"


def temporary_prefix(name: str) -> str:
    """The prefix of this process's temporary files and folders for the output ``name``
    (give it to ``tempfile.mkstemp``/``mkdtemp`` with ``suffix=TEMPORARY_SUFFIX``)."""
    return f".{name[:_NAME_BUDGET]}.rd{os.getpid()}-"


MAX_NAME_BYTES = 100   # of a name made from an id; a longer one is cut and given a hash
_HASH_CHARS = 10


def bounded_name(name: str, source: str) -> str:
    """``name`` (already made of safe characters from the text ``source``, an id) as a file
    name stem of at most ``MAX_NAME_BYTES`` + 11 bytes: a longer one is cut and given ``-``
    and 10 hex digits of the SHA-256 of ``source``, so distinct ids keep distinct names.

    >>> bounded_name("S01", "S01"), len(bounded_name("x" * 300, "x" * 300))
    ('S01', 111)
    """
    encoded = name.encode("utf-8")
    if len(encoded) <= MAX_NAME_BYTES:
        return name
    cut = encoded[:MAX_NAME_BYTES].decode("utf-8", errors="ignore")
    return f"{cut}-{hashlib.sha256(source.encode('utf-8')).hexdigest()[:_HASH_CHARS]}"


def check_output_path(path: str | Path, *, protect: Iterable[str | Path] = ()) -> Path:
    """Refuse (OutputError) an output that is one of ``protect`` (the run's inputs) or that
    exists and is not a regular file (a device, a FIFO, a folder); return ``path``."""
    path = Path(path)
    target = path.resolve()
    if any(target == Path(p).resolve() for p in protect):
        raise OutputError(f"refusing to overwrite the input file {path}")
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return path
    except OSError as error:
        raise OutputError(f"{path}: cannot write ({error.strerror})") from None
    if not stat.S_ISREG(mode):
        kind = "a folder" if stat.S_ISDIR(mode) else "not a regular file"
        raise OutputError(f"refusing to write {path}: it is {kind} (give a new file name)")
    return path


def remove_stale_temporaries(folder: str | Path) -> None:
    """Remove temporary files and folders that a killed robodyn process left in ``folder``."""
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    for entry in entries:
        match = _TEMPORARY.match(entry.name)
        if match and not _alive(int(match.group(1))):
            try:
                if entry.is_dir(follow_symlinks=False):
                    shutil.rmtree(entry.path, ignore_errors=True)
                else:
                    os.unlink(entry.path)
            except OSError:
                pass


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:   # it exists but belongs to someone else
        return True
    return True


def write_atomic(path: str | Path, data: str | bytes, *, protect: Iterable[str | Path] = ()) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and
    ``os.replace``; refuse (OutputError) when ``path`` is one of ``protect`` (the inputs)
    or exists and is not a regular file."""
    path = check_output_path(path, protect=protect)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(path.parent)
        handle, temporary = tempfile.mkstemp(dir=path.parent, suffix=TEMPORARY_SUFFIX,
                                             prefix=temporary_prefix(path.name))
    except OSError as error:
        raise OutputError(f"{path}: cannot write ({error.strerror})") from None
    payload = data.encode("utf-8") if isinstance(data, str) else data
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(payload)
        # mkstemp makes the file private (0600); give it the permissions of a normal file.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise OutputError(f"{path}: cannot write ({error.strerror})") from None
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path
