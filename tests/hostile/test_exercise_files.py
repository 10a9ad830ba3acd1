"""Hostile exercise files through the CLI (issue 10): each is refused with exit code 2 and one
located message (the file, and the line and key where there is one), never a traceback, in a
bounded child process (see conftest.py).

The static cases live in ``exercises/``; the FIFO and the 20 MB list are made in tmp_path.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from hostile.conftest import assert_clean_error

HERE = Path(__file__).resolve().parent / "exercises"
COMMANDS = [("validate",), ("solve", "--format", "json")]
SMALL_MEMORY = 1 * 2 ** 30   # far below what the billion-laughs expansion needs (GBs)
SMALL_CPU = 30


def run(robodyn, command, path, **limits):
    return robodyn(*command[:1], str(path), *command[1:], **limits)


@pytest.fixture(params=COMMANDS, ids=lambda command: command[0])
def command(request):
    return request.param


def test_billion_laughs_fails_fast_within_a_small_memory_bound(robodyn, command):
    path = HERE / "billion-laughs.yaml"
    result = run(robodyn, command, path, memory_bytes=SMALL_MEMORY, cpu_seconds=SMALL_CPU)
    assert_clean_error(result, says=f"{path}:9: lol5: aliases expand this file beyond 50000 values")


def test_recursive_alias(robodyn, command):
    path = HERE / "recursive-alias.yaml"
    assert_clean_error(run(robodyn, command, path),
                       says=f"{path}:4: body.inner: the alias *loop refers to itself")


def test_deep_nesting(robodyn, command):
    path = HERE / "deep-nesting.yaml"
    result = run(robodyn, command, path)
    assert_clean_error(result, says=f"{path}:4: body[1][1]")
    assert "nested more than 50 levels deep" in result.stderr


def test_a_fifo_is_refused_without_blocking(robodyn, command, tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    # no writer ever opens the FIFO: reading it would block until the wall-time bound
    result = run(robodyn, command, fifo, cpu_seconds=SMALL_CPU)
    assert_clean_error(result, says=f"{fifo}: is not a regular file")


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_dev_zero_is_refused_without_reading_it(robodyn, command):
    result = run(robodyn, command, "/dev/zero", memory_bytes=SMALL_MEMORY)
    assert_clean_error(result, says="/dev/zero: is not a regular file")


def test_a_folder_is_refused(robodyn, command, tmp_path):
    assert_clean_error(run(robodyn, command, tmp_path), says=f"{tmp_path}: is a folder, not a file")


def test_a_control_byte_names_line_and_column(robodyn, command):
    path = HERE / "control-byte.yaml"
    assert_clean_error(run(robodyn, command, path), says=f"{path}:4: control character U+0007 at column 14")


def test_a_20_mb_list_is_refused_by_the_size_limit(robodyn, command, tmp_path):
    path = tmp_path / "list.yaml"
    with path.open("w") as out:
        out.write('id: big\nkind: body\nstatement: "big"\nvalues: [')
        out.write("1, " * 6_700_000)
        out.write("1]\n")
    assert path.stat().st_size > 20 * 10 ** 6
    result = run(robodyn, command, path, memory_bytes=SMALL_MEMORY, cpu_seconds=SMALL_CPU)
    assert_clean_error(result, says=f"{path}: is larger than 1 MiB, the limit for an input file")


@pytest.mark.parametrize("name,line,key", [("nan.yaml", 7, "body.mass"), ("inf.yaml", 8, "values.R")])
def test_nan_and_inf_are_refused_not_read_as_symbols(robodyn, command, name, line, key):
    path = HERE / name
    assert_clean_error(run(robodyn, command, path), says=f"{path}:{line}: {key}: the number")
    assert "is not finite" in run(robodyn, command, path).stderr


def test_a_value_overflowing_in_unit_conversion(robodyn, command):
    path = HERE / "huge-unit.yaml"
    assert_clean_error(run(robodyn, command, path),
                       says=f"{path}:8: values.R: 1e80 km is larger than 1e40 (in SI units) in magnitude")


def test_a_number_beyond_a_double(robodyn, command):
    path = HERE / "huge-number.yaml"
    assert_clean_error(run(robodyn, command, path),
                       says=f"{path}:8: values.m: 1e400 is larger than 1e40")


def test_non_utf8_names_the_line(robodyn, command):
    path = HERE / "not-utf8.yaml"
    assert_clean_error(run(robodyn, command, path), says=f"{path}:4: byte 0xf1 is not UTF-8")


def test_json_numbers_stay_finite_at_the_magnitude_limit(robodyn, tmp_path):
    # the largest values allowed still give finite JSON numbers (no Infinity, no NaN)
    path = tmp_path / "limit.yaml"
    path.write_text('id: limit\nkind: body\nstatement: "s"\n'
                    "body: {shape: cuboid, dimensions: {x: a, y: a, z: a}, density: rho}\n"
                    "values: {a: 1e40, rho: 1e40}\nunits: {length: mm, mass: mg}\n", encoding="utf-8")
    result = robodyn("solve", str(path), "--format", "json")
    assert result.returncode == 0, result.stderr
    numeric = json.loads(result.stdout, parse_constant=lambda name: pytest.fail(f"{name} in the JSON"))
    assert numeric["numeric"]["inertia_com"][0][0] == pytest.approx(1e40 * 1e200 / 6 * 1e12, rel=1e-9)
