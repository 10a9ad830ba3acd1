"""FieldReader: typed, located reading of plain YAML data, formulas through robodyn's parser."""

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.field_reader import FieldReader, dotted
from robodyn.solvers.exercise.yaml_source import read_yaml_text

TEXT = """\
id: x
count: 3
ratio: 0.15
flag: true
body:
  mass: m*R**2/2
  com: [0, 0, -l1]
  R: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
  text_vector: "[a, b, c]"
  nothing:
links:
  - {mass: m1}
  - {mass: 1e400}
"""


@pytest.fixture
def reader():
    data, lines = read_yaml_text(TEXT, "e.yaml")
    return FieldReader(data, lines, "e.yaml", lambda name: sp.Symbol(name, real=True))


def error(call, *args) -> ExerciseError:
    with pytest.raises(ExerciseError) as info:
        call(*args)
    assert info.value.file == "e.yaml"
    return info.value


def test_dotted_keys_count_list_entries_from_one():
    assert dotted(("robot", "links", 0, "mass")) == "robot.links[1].mass"
    assert dotted(()) == ""


def test_get_has_and_line(reader):
    assert reader.get(("body", "com", 2)) == "-l1"
    assert reader.has(("body", "mass")) and not reader.has(("body", "colour"))
    assert not reader.has(("id", "deeper")) and not reader.has(("links", 7))
    assert reader.line(("body", "com", 2)) == 7
    assert reader.line(("body", "colour")) == 5   # a missing key: the line of its parent


def test_mapping_refuses_unknown_and_missing_keys(reader):
    assert reader.mapping(("body",), ("mass", "com", "R", "text_vector", "nothing"))["mass"] == "m*R**2/2"
    unknown = error(reader.mapping, ("body",), ("mass",))
    assert unknown.key == "body.com" and unknown.line == 7 and unknown.message == "unknown key"
    assert "allowed here: mass" in unknown.hint
    missing = error(reader.mapping, (), ("id", "count", "ratio", "flag", "body", "links", "kind"), ("kind",))
    assert missing.key is None and missing.message == "missing key 'kind'"
    assert "expected a mapping" in error(reader.mapping, ("count",), ()).message


def test_sequence_and_its_length(reader):
    assert reader.sequence(("body", "com"), 3) == [0, 0, "-l1"]
    assert error(reader.sequence, ("body", "com"), 2).message == "expected 2 entries, got 3"
    assert "expected a list" in error(reader.sequence, ("id",)).message


def test_string_integer_number(reader):
    assert reader.string(("id",)) == "x" and reader.string(("count",)) == "3"
    assert "is not one of: a, b" in error(reader.string, ("id",), ("a", "b")).message
    assert "expected a text, got true/false" in error(reader.string, ("flag",)).message
    assert reader.integer(("count",)) == 3
    assert "expected a whole number, got the number 0.15" in error(reader.integer, ("ratio",)).message
    assert reader.number(("ratio",)) == 0.15
    assert "expected a number, got the text 'x'" in error(reader.number, ("id",)).message
    assert "got true/false" in error(reader.number, ("flag",)).message


def test_expressions_are_exact_and_use_the_symbol_factory(reader):
    m, R = sp.Symbol("m", real=True), sp.Symbol("R", real=True)
    assert reader.expression(("body", "mass")) == m * R**2 / 2
    assert reader.expression(("ratio",)) == sp.Rational(3, 20)
    assert reader.expression(("count",)) == 3
    assert "expected a single value" in error(reader.expression, ("body", "text_vector")).message
    assert "got nothing" in error(reader.expression, ("body", "nothing")).message
    assert "got a list" in error(reader.expression, ("body", "com")).message


def test_unreadable_formula_names_its_key_and_line(reader):
    reader.data["body"]["mass"] = "2*/m"
    failure = error(reader.expression, ("body", "mass"))
    assert failure.key == "body.mass" and failure.line == 6 and "cannot read '2*/m'" in failure.message


def test_numbers_beyond_the_magnitude_limit_are_refused(reader):
    failure = error(reader.expression, ("links", 1, "mass"))
    assert failure.key == "links[2].mass" and failure.line == 13 and "out of range" in failure.message
    reader.data["links"][0]["mass"] = "m1*10**41"
    assert "out of range" in error(reader.expression, ("links", 0, "mass")).message
    reader.data["links"][0]["mass"] = "m1*10**40 + 1/10**60"
    assert reader.expression(("links", 0, "mass")) == sp.Symbol("m1", real=True) * 10**40 + sp.Rational(1, 10**60)


def test_vectors_from_lists_or_text(reader):
    l1 = sp.Symbol("l1", real=True)
    assert reader.vector(("body", "com")) == sp.ImmutableMatrix([0, 0, -l1])
    a, b, c = sp.symbols("a b c", real=True)
    assert reader.vector(("body", "text_vector")) == sp.ImmutableMatrix([a, b, c])
    assert "expected 2 entries" in error(reader.vector, ("body", "com"), 2).message
    assert "expected a list of 3 values" in error(reader.vector, ("body", "mass")).message


def test_matrices_row_by_row(reader):
    assert reader.matrix(("body", "R")) == sp.ImmutableMatrix(sp.diag(1, -1, -1))
    failure = error(reader.matrix, ("body", "com"))
    assert failure.key == "body.com[1]" and "expected a row of 3 values" in failure.message
    assert "expected a 3x3 matrix" in error(reader.matrix, ("body", "mass")).message
