"""The CSE form's JSON is compact: τ, M, C, G only as temporaries and outputs unless --expand,
the form said at the top level, and the compact numbers equal the expanded ones."""

import json
import math
import random
from pathlib import Path

import sympy as sp
from typer.testing import CliRunner

from robodyn.cli.main import app
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.serialize import solution_to_data
from robodyn.solvers.solve import solve

ROOT = Path(__file__).resolve().parents[1]
runner = CliRunner()

# Spong's planar elbow with values in SI and results asked in N*mm and mm (no state, so the
# numbers still depend on q, q-dot, q-double-dot)
_ELBOW = """\
id: elbow-cse
kind: robot
title: "Planar elbow"
statement: "Find the dynamic model."
robot:
  convention: standard
  angles: degrees
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: q1, a: L1, mass: m1, com: [-lc1, 0, 0], inertia: [0, 0, I1]}
    - {joint: prismatic, q: d2, theta: 0, a: 0, mass: m2, com: [0, 0, -lc2], inertia: [I2, I2, 0]}
method: newton-euler
want: [dynamics, matrices]
values: {L1: 0.4, lc1: 0.2, lc2: 0.15, m1: 2, m2: 1.5, I1: 0.03, I2: 0.012, g: 9.81}
units: {length: mm, torque: N*mm, force: N}
"""


def _read(text):
    """An entry of the JSON: a number (a result whose every entry is a number) or an expression."""
    if isinstance(text, (int, float)):
        return sp.Float(text)
    return parse_expression(text, new_symbol=sp.Symbol)


def _run_block(block: dict, point: dict[str, float]) -> list[float]:
    """Evaluate a JSON block (temporaries in order, then outputs) at ``point`` in floats.
    The JSON's expressions are read with robodyn's own parser, as any reader of the contract may."""
    env = dict(point)
    for name, text in block["temporaries"]:
        env[name] = float(_read(text).evalf(subs=env))
    flat = block["outputs"]
    flat = [x for row in flat for x in row] if flat and isinstance(flat[0], list) else flat
    return [float(_read(text).evalf(subs=env)) for text in flat]


def _flat(value) -> list:
    return [x for row in value for x in row] if value and isinstance(value[0], list) else value


def test_cse_json_leaves_the_expansions_out_and_says_so(tmp_path):
    path = str(ROOT / "exercises" / "unidad05" / "u05-e10.yaml")
    compact = json.loads(runner.invoke(app, ["solve", path, "--form", "cse", "--format", "json"]).stdout)
    assert compact["form"] == "cse" and compact["expanded"] is False
    assert not {"tau", "M", "C", "G"} & set(compact["results"])
    assert set(compact["results"]["cse"]) == {"tau", "M", "C", "G"}
    expanded = json.loads(runner.invoke(app, ["solve", path, "--form", "cse", "--format", "json",
                                              "--expand"]).stdout)
    assert expanded["form"] == "cse" and expanded["expanded"] is True
    assert len(expanded["results"]["tau"]) == 3
    assert expanded["results"]["cse"] == compact["results"]["cse"]
    readable = json.loads(runner.invoke(app, ["solve", path, "--format", "json"]).stdout)
    assert readable["form"] == "readable" and "expanded" not in readable
    assert "cse" not in readable["results"] and len(readable["results"]["tau"]) == 3


def test_compact_numbers_in_units_equal_the_expanded_ones(tmp_path):
    file = tmp_path / "elbow.yaml"
    file.write_text(_ELBOW, encoding="utf-8")
    solution = solve(load_exercise(file), form="cse")
    compact = json.loads(json.dumps(solution_to_data(solution)))
    expanded = json.loads(json.dumps(solution_to_data(solution, expand=True)))
    assert set(compact["numeric"]) == {"cse"} and set(compact["numeric"]["cse"]) == {"tau", "M", "C", "G"}
    assert compact["numeric_units"]["tau"] == ["N*mm", "N"]
    rng = random.Random(15)
    for _ in range(3):
        point = {"q1": rng.uniform(-3, 3), "d2": rng.uniform(-1, 1), "q1_dot": rng.uniform(-2, 2),
                 "d2_dot": rng.uniform(-2, 2), "q1_ddot": rng.uniform(-2, 2), "d2_ddot": rng.uniform(-2, 2)}
        for quantity in ("tau", "M", "C", "G"):
            got = _run_block(compact["numeric"]["cse"][quantity], point)
            want = [float(_read(text).evalf(subs=point)) for text in _flat(expanded["numeric"][quantity])]
            assert all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9) for a, b in zip(got, want)), quantity
    # N*mm: the torque of joint 1 is 1000 times its value in N*m, the force of joint 2 is not scaled
    tau_si = _run_block(_si_block(solution, "tau"), point)
    tau_units = _run_block(compact["numeric"]["cse"]["tau"], point)
    assert math.isclose(tau_units[0], 1000 * tau_si[0], rel_tol=1e-9)
    assert math.isclose(tau_units[1], tau_si[1], rel_tol=1e-9)


def _si_block(solution, quantity: str) -> dict:
    """The symbolic block with the values put in by hand, in SI (no unit conversion)."""
    values = {getattr(k, "name", str(k)): v for k, v in solution.exercise.problem.values.items()}
    block = solution.results["cse"][quantity]
    def put(expr):
        return str(expr.xreplace({s: values[s.name] for s in expr.free_symbols if s.name in values}))
    return {"temporaries": [[str(t), put(e)] for t, e in block["temporaries"]],
            "outputs": [put(e) for e in block["outputs"]]}


def test_the_panda_json_is_well_under_a_megabyte():
    solution = solve(load_exercise(ROOT / "exercises" / "robots" / "panda.yaml"))
    text = json.dumps(solution_to_data(solution), ensure_ascii=False, indent=2)
    assert len(text.encode()) < 500_000       # 26.7 MB with the expansions
    data = json.loads(text)
    assert data["form"] == "cse" and data["expanded"] is False
    assert len(data["results"]["cse"]["tau"]["outputs"]) == 7
