"""The wheel carries every module and template, and robodyn runs from it alone.

A subpackage missing from ``[tool.setuptools] packages`` silently drops out of the wheel
while the editable install keeps working; this test is what notices.
"""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = {"cli": "robodyn/cli", "solvers": "robodyn/solvers", "templates": "robodyn/templates"}


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    # an isolated build, as a user's pip makes it (the venv's own setuptools may be older)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--disable-pip-version-check", "-w", str(out), str(ROOT)],
                   check=True, capture_output=True, text=True)
    (found,) = out.glob("robodyn-*.whl")
    return found


def test_the_wheel_holds_every_module_and_template(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for folder, package in FOLDERS.items():
        for source in (ROOT / folder).rglob("*"):
            if source.is_file() and "__pycache__" not in source.parts:
                member = f"{package}/{source.relative_to(ROOT / folder).as_posix()}"
                assert member in names, f"{member} is missing from the wheel"


def test_robodyn_help_runs_from_the_wheel_alone(wheel, tmp_path):
    zipfile.ZipFile(wheel).extractall(tmp_path / "site")
    # -S: no .pth files, so the editable install cannot stand in for the wheel
    path = os.pathsep.join([str(tmp_path / "site"), sysconfig.get_paths()["purelib"]])
    result = subprocess.run([sys.executable, "-S", "-c", "from robodyn.cli.main import main; main()",
                             "--help"], capture_output=True, text=True, cwd=tmp_path,
                            env={**os.environ, "PYTHONPATH": path})
    assert result.returncode == 0, result.stderr
    for command in ("solve", "validate", "render", "check", "export"):
        assert command in result.stdout
    import_check = ("import robodyn.solvers.robots.solver, robodyn.solvers.checking.check, "
                    "robodyn.templates.rendering; import robodyn.solvers as s; print(s.__file__)")
    where = subprocess.run([sys.executable, "-S", "-c", import_check], capture_output=True,
                           text=True, cwd=tmp_path, env={**os.environ, "PYTHONPATH": path})
    assert where.returncode == 0, where.stderr
    assert where.stdout.strip().startswith(str(tmp_path / "site"))
