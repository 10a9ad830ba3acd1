"""The bounded YAML reader: safe_load semantics, the line of every key, every refusal located."""

import os

import pytest

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise import yaml_source
from robodyn.solvers.exercise.yaml_source import (MAX_ALIASES, MAX_DEPTH, MAX_EXPANDED_NODES,
                                                  MAX_FILE_BYTES, MAX_NODES, read_bytes, read_yaml,
                                                  read_yaml_text)


def refusal(text: str, name: str = "e.yaml") -> ExerciseError:
    with pytest.raises(ExerciseError) as info:
        read_yaml_text(text, name)
    assert info.value.file == name
    return info.value


def test_data_and_the_line_of_every_key_and_entry():
    data, lines = read_yaml_text("id: x\nbody:\n  dims: [a, b]\n  mass: 2\n", "e.yaml")
    assert data == {"id": "x", "body": {"dims": ["a", "b"], "mass": 2}}
    assert lines == {(): 1, ("id",): 1, ("body",): 2, ("body", "dims"): 3, ("body", "dims", 0): 3,
                     ("body", "dims", 1): 3, ("body", "mass"): 4}


def test_safe_load_semantics_for_scalars_anchors_and_merge_keys():
    text = "base: &b {x: 1}\nother: {<<: *b, y: 2}\nflags: [yes, no, ~, 0.5, 3]\n"
    data, _ = read_yaml_text(text)
    assert data == {"base": {"x": 1}, "other": {"x": 1, "y": 2}, "flags": [True, False, None, 0.5, 3]}


def test_a_few_aliases_are_fine():
    text = "a: &a [1, 2]\n" + "".join(f"k{i}: *a\n" for i in range(MAX_ALIASES))
    data, lines = read_yaml_text(text)
    assert data["k0"] == [1, 2] and data["k99"] == [1, 2]
    assert lines[("k99",)] == MAX_ALIASES + 1 and lines[("k99", 1)] == 1   # an alias's entries: the anchor's lines


def test_too_many_aliases_are_refused_at_the_first_one_over():
    text = "a: &a 1\n" + "".join(f"k{i}: *a\n" for i in range(MAX_ALIASES + 1))
    error = refusal(text)
    assert f"more than {MAX_ALIASES} aliases" in error.message
    assert error.line == MAX_ALIASES + 2 and error.key == f"k{MAX_ALIASES}"


def test_billion_laughs_is_refused_from_the_node_graph():
    text = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 9)}]\n" for i in range(8))
    error = refusal(text)
    assert f"beyond {MAX_EXPANDED_NODES} values" in error.message
    assert error.key == "e" and error.line == 5   # 9**5 > 50 000: the first level over


def test_a_recursive_alias_is_refused():
    error = refusal("id: x\na: &x [1, *x]\n")
    assert error.message == "the alias *x refers to itself" and error.key == "a[2]" and error.line == 2


def test_a_recursive_mapping_alias_is_refused():
    error = refusal("a: &m {b: {c: *m}}\n")
    assert "*m refers to itself" in error.message and error.key == "a.b.c"


def test_nesting_deeper_than_the_limit():
    assert read_yaml_text("x: " + "[" * (MAX_DEPTH - 1) + "]" * (MAX_DEPTH - 1) + "\n")[0]
    error = refusal("x: " + "[" * 5000 + "]" * 5000 + "\n")
    assert f"nested more than {MAX_DEPTH} levels deep" in error.message and error.line == 1
    assert error.key.startswith("x[1][1]") and len(error.key) < 70


def test_aliases_cannot_nest_beyond_the_depth_limit():
    inner = "[" * 40 + "]" * 40
    error = refusal(f"a: &a {inner}\nb: [[[[[[[[[[[[*a]]]]]]]]]]]]\n")
    assert f"aliases nest this file more than {MAX_DEPTH}" in error.message
    assert error.key == "b" + "[1]" * 12   # where the alias is used


def test_too_many_nodes():
    error = refusal("[" + "1," * MAX_NODES + "1]")
    assert f"more than {MAX_NODES} values" in error.message


@pytest.mark.parametrize("character", ["\x00", "\x07", "\x1b", "\x7f", "\x85", "\x9f", "\ufffe"])
def test_control_characters_are_refused_with_line_and_column(character):
    error = refusal(f"id: x\nstatement: ab{character}c\n")
    assert error.line == 2 and f"U+{ord(character):04X} at column 14" in error.message


def test_tabs_and_crlf_line_ends_are_fine():
    data, lines = read_yaml_text("id: x\r\nstatement: 'a\tb'\r\n")
    assert data == {"id": "x", "statement": "a\tb"} and lines[("statement",)] == 2


@pytest.mark.parametrize("escape", ["\\x01", "\\0", "\\ud800", "\\e"])
def test_control_characters_written_as_escapes_are_refused_with_their_key(escape):
    error = refusal(f'id: x\nstatement: "a{escape}b"\n')
    assert error.key == "statement" and error.line == 2 and "in a quoted text" in error.message


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf", ".NaN", "1.0e+400"])
def test_numbers_that_are_not_finite_are_refused(value):
    error = refusal(f"id: x\nbody: {{mass: {value}}}\n")
    assert error.key == "body.mass" and error.line == 2 and "not finite" in error.message


def test_a_key_that_is_not_finite_is_refused():
    assert "not finite" in refusal(".nan: 1\n").message


def test_a_value_pyyaml_cannot_build_is_located():
    error = refusal("id: x\nwhen: 2020-13-45\n")
    assert error.key == "when" and error.line == 2 and "cannot read the value '2020-13-45'" in error.message


@pytest.mark.parametrize("text", ["a: !!float ''\n", "a: !!int x\n", "a: !!timestamp 2020-02-30\n"])
def test_tagged_values_pyyaml_cannot_build_are_located(text):
    error = refusal(text)
    assert error.key == "a" and error.line == 1 and "cannot read the value" in error.message


def test_collection_keys_and_duplicate_keys():
    assert "plain value" in refusal("? [a, b]\n: 1\n").message
    error = refusal("a: 1\nb: 2\na: 3\n")
    assert error.key == "a" and error.line == 3 and "duplicate" in error.message


def test_tags_other_than_the_plain_ones():
    error = refusal("a: !!python/object:os.system {}\n")
    assert "unsupported YAML tag" in error.message
    assert "YAML syntax error" in refusal("a: !!python/name:os.system ''\n").message


def test_text_longer_than_the_size_limit():
    assert "larger than 1 MiB" in refusal("#" * (MAX_FILE_BYTES + 1)).message


def test_empty_and_syntax_errors():
    assert refusal("").message == "the file is empty"
    assert refusal("# only a comment\n").line == 1
    error = refusal("a: [1, 2\nb: 3\n")
    assert error.message.startswith("YAML syntax error") and error.line is not None


# ---------------------------------------------------------------------------- files

def test_read_yaml_reads_a_file_and_names_it(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_bytes(b"\xef\xbb\xbfid: x\n")
    assert read_yaml(path) == ({"id": "x"}, {(): 1, ("id",): 1})


def test_a_file_at_the_limit_is_read_and_one_byte_more_is_refused(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_bytes(b"a: 1\n" + b"#" * (MAX_FILE_BYTES - 6) + b"\n")
    assert read_bytes(path) == path.read_bytes()
    path.write_bytes(path.read_bytes() + b"#")
    with pytest.raises(ExerciseError) as info:
        read_yaml(path)
    assert info.value.file == str(path) and "larger than 1 MiB" in info.value.message


def test_a_small_limit_counts_bytes(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_bytes(b"12345")
    assert read_bytes(path, limit=5) == b"12345"
    with pytest.raises(ExerciseError, match="larger than 4 bytes"):
        read_bytes(path, limit=4)


def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    with pytest.raises(ExerciseError) as info:
        read_yaml(fifo)
    assert info.value.file == str(fifo) and "not a regular file" in info.value.message


def test_a_fifo_swapped_in_after_the_stat_is_refused_on_the_descriptor(tmp_path, monkeypatch):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    regular = os.stat(__file__)
    real_stat = os.stat
    monkeypatch.setattr(yaml_source.os, "stat", lambda path: regular if path == fifo else real_stat(path))
    with pytest.raises(ExerciseError, match="not a regular file"):
        read_yaml(fifo)


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_a_device_is_refused():
    with pytest.raises(ExerciseError, match="not a regular file"):
        read_yaml("/dev/zero")


def test_a_folder_and_a_missing_file(tmp_path):
    with pytest.raises(ExerciseError, match="is a folder"):
        read_yaml(tmp_path)
    with pytest.raises(ExerciseError, match="no such file"):
        read_yaml(tmp_path / "missing.yaml")


def test_non_utf8_names_the_line(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"id: x\nstatement: caf\xe9\n")
    with pytest.raises(ExerciseError) as info:
        read_yaml(path)
    assert info.value.line == 2 and "byte 0xe9 is not UTF-8" in info.value.message


@pytest.mark.parametrize("character", ["\u202e", "\u2066", "\u2028", "\ufeff", "\U000e0041"])
def test_invisible_characters_that_reorder_or_break_text_are_refused(character):
    with pytest.raises(ExerciseError) as caught:
        read_yaml_text(f"id: x\ntitle: 'abc{character}def'\n", "e.yaml")
    assert caught.value.line == 2 and f"U+{ord(character):04X}" in str(caught.value)


def test_joiners_and_direction_marks_that_names_need_are_kept():
    data, _ = read_yaml_text("name: 'می\u200cخواهم \u200f'\n", "e.yaml")
    assert "\u200c" in data["name"] and "\u200f" in data["name"]
