"""LaTeX source -> PDF with latexmk (or pdflatex twice), in the source's folder.

In: the path of a ``.tex`` file whose figures sit next to it. Out: the path of the PDF.
Errors are :class:`~robodyn.solvers.errors.OutputError`: no TeX engine (with the command to
install one), or a LaTeX error shown as the failing lines of the generated source with
their line numbers (not the whole log).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

from robodyn.solvers.errors import OutputError

__all__ = ["compile_pdf", "tex_engine", "overfull_boxes", "INSTALL_HINT"]

INSTALL_HINT = ("install a TeX distribution: `apt-get install texlive-latex-base "
                "texlive-latex-recommended texlive-latex-extra texlive-lang-spanish latexmk "
                "lmodern` (Debian/Ubuntu), TeX Live (https://tug.org/texlive) or MiKTeX "
                "(https://miktex.org)")
_TIMEOUT = 300
_ERROR_LINE = re.compile(r"^l\.(\d+)", re.M)


def tex_engine() -> list[str] | None:
    """The command that builds a PDF here: latexmk if present, else pdflatex; None if neither."""
    if shutil.which("latexmk") and shutil.which("pdflatex"):
        return ["latexmk", "-pdf", "-interaction=nonstopmode", "-halt-on-error",
                "-no-shell-escape"]
    if shutil.which("pdflatex"):
        return ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape"]
    return None


def _environment() -> dict[str, str]:
    # Paranoid file access: TeX may read and write only below the working folder.
    return {**os.environ, "openin_any": "p", "openout_any": "p"}


def _failure(source: Path, log: str) -> OutputError:
    errors = [line for line in log.splitlines() if line.startswith("!")]
    message = errors[0][1:].strip() if errors else "LaTeX failed"
    match = _ERROR_LINE.search(log)
    lines = source.read_text(encoding="utf-8").splitlines()
    if match:
        number = int(match.group(1))
        first, last = max(1, number - 2), min(len(lines), number + 2)
        excerpt = "\n".join(f"{'>' if n == number else ' '}{n:5d} | {lines[n - 1]}"
                            for n in range(first, last + 1))
        return OutputError(f"LaTeX error in the generated {source.name}, line {number}: "
                           f"{message}\n{excerpt}")
    return OutputError(f"LaTeX error in the generated {source.name}: {message}")


def compile_pdf(source: Path) -> Path:
    """Compile ``source`` in its folder; return the PDF's path."""
    command = tex_engine()
    if command is None:
        raise OutputError(f"no TeX engine found (latexmk or pdflatex); {INSTALL_HINT}")
    runs = 1 if command[0] == "latexmk" else 2      # pdflatex twice for the contents
    for _ in range(runs):
        try:
            subprocess.run(command + [source.name], cwd=source.parent, env=_environment(),
                           stdin=subprocess.DEVNULL, capture_output=True, timeout=_TIMEOUT,
                           check=True)
        except subprocess.TimeoutExpired:
            raise OutputError(f"LaTeX did not finish in {_TIMEOUT} s on {source.name}") from None
        except subprocess.CalledProcessError:
            log = source.with_suffix(".log")
            text = log.read_text(encoding="utf-8", errors="replace") if log.exists() else ""
            raise _failure(source, text) from None
    pdf = source.with_suffix(".pdf")
    if not pdf.exists():
        raise OutputError(f"LaTeX produced no PDF for {source.name}")
    return pdf


def overfull_boxes(log_text: str) -> list[float]:
    """The widths (pt) of the ``Overfull \\hbox (X pt too wide)`` warnings of a LaTeX log."""
    return [float(x) for x in re.findall(r"Overfull \\hbox \((\d+(?:\.\d+)?)pt too wide\)", log_text)]
