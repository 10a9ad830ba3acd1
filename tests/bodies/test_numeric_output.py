"""Numeric results as JSON data: always finite numbers, or a clear error naming the file."""

import json
from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.model import ConceptProblem, Exercise, Text
from robodyn.solvers.serialize import solution_to_data
from robodyn.solvers.steps import Solution


def exercise():
    return Exercise(id="e", number=1, title=Text(es="t"), statement=Text(es="s"), kind="body",
                    problem=ConceptProblem(answer=Text(es="a")), source=Path("e.yaml"))


def test_finite_numbers_become_json_numbers():
    solution = Solution(exercise(), results={"mass": sp.Symbol("m")},
                        numeric={"mass": sp.Float("1e300"), "center_of_mass": sp.ImmutableMatrix([1, 2, 3])})
    data = solution_to_data(solution)
    assert data["numeric"] == {"mass": 1e300, "center_of_mass": [1.0, 2.0, 3.0]}
    json.dumps(data, allow_nan=False)


@pytest.mark.parametrize("value,where", [
    (sp.Float("1e400"), "numeric.mass"),
    (sp.ImmutableMatrix([[1, 0], [0, sp.Float("-1e999")]]), "numeric.mass[2][2]"),
    ({"1": sp.ImmutableMatrix([sp.nan, 0, 0])}, "numeric.mass.1[1]"),
    (float("inf"), "numeric.mass"),
])
def test_a_number_beyond_a_double_is_an_error_not_infinity(value, where):
    solution = Solution(exercise(), results={}, numeric={"mass": value})
    with pytest.raises(ExerciseError) as info:
        solution_to_data(solution)
    assert info.value.file == "e.yaml" and info.value.key == "values"
    assert f"the numeric result {where} is not finite" in info.value.message


def test_symbolic_results_stay_strings_whatever_their_size():
    solution = Solution(exercise(), results={"mass": sp.Integer(10) ** 400 * sp.Symbol("m")})
    assert solution_to_data(solution)["results"]["mass"].startswith("1000")
