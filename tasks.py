#!/usr/bin/env python3
"""Set up robodyn in a local virtual environment and run its two jobs.

    python3 tasks.py main   # create .venv, install, solve Unit 05 once, render its 8 documents into out/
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
    """Solve the Unit 05 set once and render it: HTML, Markdown and LaTeX in Spanish and
    English, and both PDFs when TeX is present (each PDF compiled from its LaTeX document),
    all by one ``robodyn render`` process."""
    ensure_venv("")
    robodyn = BIN / "robodyn"
    OUT.mkdir(exist_ok=True)
    outputs = [OUT / "unidad05-{lang}.html", OUT / "unidad05-{lang}" / "unidad05.md",
               OUT / "unidad05-{lang}-tex" / "unidad05.tex"]
    tex = shutil.which("pdflatex")
    if tex:
        outputs.append(OUT / "unidad05-{lang}.pdf")
    titles = [arg for lang in ("es", "en") for arg in ("--title", TITLES[lang])]
    run(robodyn, "render", UNIT, "--lang", "es,en", *titles,
        *(arg for path in outputs for arg in ("-o", path)))
    if not tex:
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
