"""``robodyn export FILE --target python|c|octave``: a robot exercise -> code for τ, M, C, G.

The languages are the registry :data:`robodyn.solvers.export.TARGETS`; :class:`Target`
lists the same names for typer (importing the registry would load sympy at start-up).
"""

from __future__ import annotations

import re
from enum import Enum
from pathlib import Path
from typing import Annotated, Optional

import typer

from robodyn.cli.common import DEFAULT_TIMEOUT, Timeout, exit_on_error
from robodyn.solvers.output_files import check_output_path, write_atomic
from robodyn.solvers.time_limit import command_time_limit, stage
from robodyn.solvers.errors import OutputError

__all__ = ["register", "Target"]

_HELP = """Write the dynamic model of a robot exercise as code: tau(q, qd, qdd), M(q),
C(q, qd) (the Christoffel matrix) and G(q), with tau = M qdd + C qd + G.

Parameters fixed by the exercise's `values` are baked in; every symbol left free becomes a
parameter: Python keyword arguments, a trailing `const double params[]` in C and a last
`params` argument in Octave, in the order the file's header comment lists.

python: a NumPy-only module; each function takes (N,) or batched (B, N) arrays.
c: PATH and PATH with suffix .h (C99, libm only): void robodyn_tau(q, qd, qdd, tau),
robodyn_M(q, M) (row-major N x N), robodyn_C(q, qd, C), robodyn_G(q, G).
octave: PATH is a folder (made if missing) with robodyn_tau.m, robodyn_M.m, robodyn_C.m,
robodyn_G.m. --prefix replaces `robodyn_` in C and Octave names.

Without -o, python and c print one self-contained file to stdout; octave needs -o.
Files are written atomically and never over the exercise file."""


class Target(str, Enum):
    """The programming language of the exported code (``--target``; ``--lang`` is its alias)."""

    python = "python"
    c = "c"
    octave = "octave"


def _write(path: Path, text: str, protected: Path) -> None:
    """Write ``text`` to ``path`` atomically, never over the exercise file."""
    write_atomic(path, text, protect=(protected,))


def _check_c_output(output: Path) -> None:
    """The C source's name also names its header (``#include "<name>.h"`` and the include
    guard): it must be a plain file name ending in ``.c``."""
    if output.suffix != ".c":
        raise OutputError(f"-o {output}: give the C source's name, ending in .c (the header "
                          "is written beside it with the suffix .h)")
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.-]*", output.name):
        raise OutputError(f"-o {output}: a C file name here is letters, digits, '_', '-' and '.', "
                          "starting with a letter (it is written into #include and the guard)")


def _model(file: Path):
    from robodyn.solvers.robots.cse import fast_model
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.exercise.model import RobotProblem

    exercise = load_exercise(file)
    if not isinstance(exercise.problem, RobotProblem):
        raise OutputError(f"{file}: only robot exercises can be exported (kind is {exercise.kind})")
    return fast_model(exercise.problem.robot, exercise.problem.values)


def register(app: typer.Typer) -> None:
    """Add the ``export`` command to ``app``."""

    @app.command(help=_HELP, short_help="Write a robot's dynamic model (tau, M, C, G) as Python, C or Octave code.")
    @exit_on_error
    def export(
        file: Annotated[Path, typer.Argument(help="A robot exercise YAML file.")],
        target: Annotated[Target, typer.Option("--target", "--lang", help="python, c or octave (--lang is an alias).")] = Target.python,
        output: Annotated[Optional[Path], typer.Option("--output", "-o", help="File to write (python, c) or folder (octave); stdout if absent (python, c).")] = None,
        prefix: Annotated[str, typer.Option("--prefix", help="Replaces 'robodyn_' in C and Octave function names.")] = "robodyn_",
        timeout: Timeout = DEFAULT_TIMEOUT,
    ) -> None:
        from robodyn.solvers.export import TARGETS

        language = TARGETS[target.value]
        if language.prefixed and not (prefix.isidentifier() and prefix.isascii()):
            raise OutputError(f"--prefix '{prefix}' is not a valid C/Octave identifier start")
        if language.standalone is None and output is None:
            raise OutputError(f"--target {language.name} writes one file per function: give a folder with -o")
        if output is not None and language.name == "c":
            _check_c_output(output)
        with command_time_limit(timeout):
            model = _model(file)
            source = file.name
            if output is None:
                typer.echo(language.standalone(model, prefix, source), nl=False)
                return
            with stage("writing the code"):
                written = language.files(model, output, prefix, source)
                for path in written:    # every target checked before the first is written
                    check_output_path(path, protect=(file,))
                for path, text in written.items():
                    _write(path, text, file)
        typer.echo(f"wrote {output}", err=True)
