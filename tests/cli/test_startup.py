"""What a command imports, and shell completion: `robodyn --help` never loads sympy, `validate`
never loads the renderers, and Tab completes exercise files and folders.

Each import check runs the command in a fresh interpreter (the test process has long since
imported everything) and reads ``sys.modules`` afterwards.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robodyn.cli.common import complete_exercise_path
from robodyn.cli.main import app

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
_RUN = "from robodyn.cli.main import app; app(prog_name='robodyn')"

_IMPORTED_AFTER = """
import json, sys
from robodyn.cli.main import app
try:
    app(args=sys.argv[1:], prog_name="robodyn")
except SystemExit as stop:
    code = stop.code
print(json.dumps({"code": code, "modules": sorted(sys.modules)}))
"""


def _modules_after(*args: str) -> tuple[int, set[str]]:
    done = subprocess.run([sys.executable, "-c", _IMPORTED_AFTER, *args], capture_output=True,
                          text=True, timeout=120, check=True)
    report = json.loads(done.stdout.strip().splitlines()[-1])
    return report["code"], set(report["modules"])


def _loaded(modules: set[str], package: str) -> list[str]:
    return sorted(m for m in modules if m == package or m.startswith(package + "."))


def test_help_imports_no_sympy_and_no_renderer():
    code, modules = _modules_after("--help")
    assert code == 0
    for package in ("sympy", "mpmath", "numpy", "matplotlib", "jinja2", "robodyn.templates",
                    "robodyn.solvers.exercise"):
        assert _loaded(modules, package) == [], package


def test_validate_loads_the_exercise_but_no_renderer():
    code, modules = _modules_after("validate", str(UNIT / "u05-e10.yaml"))
    assert code == 0
    assert "robodyn.solvers.exercise.loader" in modules     # it did read the file
    for package in ("matplotlib", "jinja2", "robodyn.templates", "numpy", "latex2mathml"):
        assert _loaded(modules, package) == [], package


def test_a_body_solve_imports_neither_the_robot_side_nor_simplify(tmp_path):
    # the cone integrates by exact rules: no sympy.simplify (which loads sympy.physics.units),
    # no robot readers or solvers, no numeric or plotting libraries for terminal output
    env_cache = {"ROBODYN_CACHE_DIR": str(tmp_path)}
    done = subprocess.run([sys.executable, "-c", _IMPORTED_AFTER, "solve", str(UNIT / "u05-e09.yaml"),
                           "--no-cache"], capture_output=True, text=True, timeout=120, check=True,
                          env={**os.environ, **env_cache})
    report = json.loads(done.stdout.strip().splitlines()[-1])
    modules = set(report["modules"])
    assert report["code"] in (0, None)
    assert "robodyn.solvers.bodies.definite" in modules     # it did solve the body
    for package in ("numpy", "matplotlib", "sympy.physics", "robodyn.solvers.robots",
                    "robodyn.solvers.exercise.load_robot"):
        assert _loaded(modules, package) == [], package


def test_show_completion_prints_a_bash_script():
    # the shell given as the argument (detection off, as Typer's own tests do); Typer reads
    # that setting when it builds the command, so a fresh interpreter
    env = {**os.environ, "_TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION": "1"}
    done = subprocess.run([sys.executable, "-c", _RUN, "--show-completion", "bash"],
                          capture_output=True, text=True, env=env, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "complete -o default -F _robodyn_completion robodyn" in done.stdout
    assert "_ROBODYN_COMPLETE=complete_bash" in done.stdout


def test_help_lists_the_completion_options():
    result = CliRunner().invoke(app, ["--help"], prog_name="robodyn")
    assert result.exit_code == 0
    assert "--install-completion" in result.stdout and "--show-completion" in result.stdout


def test_completion_offers_exercise_files_and_folders_only(tmp_path, monkeypatch):
    (tmp_path / "unit").mkdir()
    (tmp_path / ".hidden").mkdir()
    for name in ("e01.yaml", "e02.YML", "notes.txt", "e03.yaml.bak"):
        (tmp_path / name).write_text("")
    (tmp_path / "unit" / "u1.yaml").write_text("")
    monkeypatch.chdir(tmp_path)
    assert complete_exercise_path("") == ["e01.yaml", "e02.YML", "unit" + os.sep]
    assert complete_exercise_path("e0") == ["e01.yaml", "e02.YML"]
    assert complete_exercise_path("unit/") == [os.path.join("unit", "u1.yaml")]
    assert complete_exercise_path(".h") == [".hidden" + os.sep]
    assert complete_exercise_path("missing/") == []


@pytest.mark.parametrize("command", ["solve", "render", "validate"])
def test_tab_on_a_path_argument_completes_from_the_folder(command):
    # the very request bash makes on Tab: the completion function runs inside robodyn
    env = {**os.environ, "_ROBODYN_COMPLETE": "complete_bash",
           "COMP_WORDS": f"robodyn {command} {UNIT}/u05-e1", "COMP_CWORD": "2"}
    done = subprocess.run([sys.executable, "-c", _RUN], capture_output=True, text=True, env=env, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == [f"{UNIT}/u05-e10.yaml", f"{UNIT}/u05-e11.yaml"]
