"""Code export of a robot's dynamic model: one module per language over a shared naming.

The shape follows sympy's printers (``printing/codeprinter.py`` under ``c.py``,
``octave.py``, ``numpy.py``): :mod:`~robodyn.solvers.export.names` holds what every
language shares (quantities, identifiers, header lines) and each backend --
:mod:`~robodyn.solvers.export.python`, :mod:`~robodyn.solvers.export.c`,
:mod:`~robodyn.solvers.export.octave` -- prints a
:class:`~robodyn.solvers.robots.cse.model.CSEModel` (from
:func:`robodyn.solvers.robots.cse.fast_model`) in its language.

:data:`TARGETS` is the registry the ``export`` command uses: per language, the files to
write for ``-o PATH`` and, where there is one, the single text printed to stdout.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

from robodyn.solvers.export import c, octave, python
from robodyn.solvers.robots.cse.model import CSEModel

__all__ = ["Target", "TARGETS"]


@dataclass(frozen=True)
class Target:
    """One export language.

    ``files(model, output, prefix, source)`` gives {path: text} in the order to write;
    ``standalone(model, prefix, source)`` the one text for stdout, None when the language
    needs several files; ``prefixed`` whether ``prefix`` names its functions.
    """

    name: str
    files: Callable[[CSEModel, Path, str, str], dict[Path, str]]
    standalone: Optional[Callable[[CSEModel, str, str], str]]
    prefixed: bool


TARGETS: dict[str, Target] = {
    "python": Target("python", python.files, python.standalone, prefixed=False),
    "c": Target("c", c.files, c.standalone, prefixed=True),
    "octave": Target("octave", octave.files, None, prefixed=True),
}
