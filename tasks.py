#!/usr/bin/env python3
"""Set up robodyn in a local virtual environment and run its two jobs.

    python3 tasks.py main   # create .venv, install, solve and render Unit 05 into out/
    python3 tasks.py test   # create .venv, install with test extras, run the whole test suite

Only the standard library is used here, so a fresh machine with Python >= 3.11 suffices.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PYTHON = BIN / ("python.exe" if os.name == "nt" else "python")
UNIT = ROOT / "exercises" / "unidad05"
OUT = ROOT / "out"
TITLES = {"es": "Cinemática y dinámica de robots manipuladores: respuestas de ejercicios, Unidad 05",
          "en": "Kinematics and dynamics of robot manipulators: answers to the Unit 05 exercises"}


def run(*args: str | Path, check: bool = True) -> int:
    print("+", " ".join(str(a) for a in args), flush=True)
    return subprocess.run([str(a) for a in args], cwd=ROOT, check=check).returncode


def ensure_venv(extras: str) -> None:
    """Create .venv if needed and install robodyn (editable) with ``extras``."""
    if sys.version_info < (3, 11):
        sys.exit(f"robodyn needs Python 3.11 or newer; this is {sys.version.split()[0]}")
    if not PYTHON.exists():
        print(f"creating the virtual environment {VENV}", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    stamp = VENV / f".installed-{extras or 'base'}"
    pyproject = ROOT / "pyproject.toml"
    if stamp.exists() and stamp.stat().st_mtime >= pyproject.stat().st_mtime:
        return
    run(PYTHON, "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
        "-e", f".[{extras}]" if extras else ".")
    stamp.touch()


def main_job() -> int:
    """Solve and render the Unit 05 set: HTML and Markdown always, PDF when TeX is present."""
    ensure_venv("")
    robodyn = BIN / "robodyn"
    OUT.mkdir(exist_ok=True)
    for lang in ("es", "en"):
        title = ("--title", TITLES[lang])
        run(robodyn, "render", UNIT, "--format", "html", "--lang", lang, *title, "-o", OUT / f"unidad05-{lang}.html")
        run(robodyn, "render", UNIT, "--format", "md", "--lang", lang, *title, "-o", OUT / f"unidad05-{lang}" / "unidad05.md")
        run(robodyn, "render", UNIT, "--format", "tex", "--lang", lang, *title, "-o", OUT / f"unidad05-{lang}-tex" / "unidad05.tex")
    if shutil.which("latexmk") or shutil.which("pdflatex"):
        for lang in ("es", "en"):
            run(robodyn, "render", UNIT, "--format", "pdf", "--lang", lang, "--title", TITLES[lang],
                "-o", OUT / f"unidad05-{lang}.pdf")
    else:
        print("note: no TeX engine found, so no PDF was made. Install one with\n"
              "  sudo apt-get install texlive-latex-base texlive-latex-recommended "
              "texlive-latex-extra texlive-lang-spanish latexmk lmodern\n"
              "(or TeX Live / MiKTeX on other systems), then run this command again.")
    print(f"done: see {OUT}")
    return 0


def test_job() -> int:
    """Run the whole test suite; pytest's 'no tests collected' (5) counts as a failure."""
    ensure_venv("test")
    code = run(PYTHON, "-m", "pytest", *sys.argv[2:], check=False)
    if code == 5:
        print("error: pytest collected no tests", file=sys.stderr)
        return 1
    return code


if __name__ == "__main__":
    jobs = {"main": main_job, "test": test_job}
    if len(sys.argv) < 2 or sys.argv[1] not in jobs:
        sys.exit("usage: python3 tasks.py main | test [pytest options]")
    sys.exit(jobs[sys.argv[1]]())
