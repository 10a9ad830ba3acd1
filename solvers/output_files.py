"""Writing output files safely: atomically, and never over an input file.

>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> write_atomic(folder / "out.txt", "hola").read_text()
'hola'
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Iterable

from robodyn.solvers.errors import OutputError

__all__ = ["write_atomic"]


def write_atomic(path: str | Path, data: str | bytes, *, protect: Iterable[str | Path] = ()) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and
    ``os.replace``; refuse (OutputError) when ``path`` is one of ``protect`` (the inputs)."""
    path = Path(path)
    target = path.resolve()
    if any(target == Path(p).resolve() for p in protect):
        raise OutputError(f"refusing to overwrite the input file {path}")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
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
