"""Where a check may write: never over a device, an input, or one output inside another."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from robodyn.solvers.checking.outputs import HASH_CHARS, MAX_STEM_BYTES, check_outputs, file_stem, write_folder
from robodyn.solvers.errors import OutputError


def test_file_stems_are_safe_and_bounded():
    assert [file_stem(s) for s in ("S01", "../x", "a/b", ".hidden", "", "Ana López")] == \
        ["S01", "_x", "a_b", "hidden", "student", "Ana_López"]
    long = file_stem("ñ" * 200)
    assert len(long.encode()) <= MAX_STEM_BYTES + 1 + HASH_CHARS
    assert long != file_stem("ñ" * 201) and long.startswith("ñ" * 50 + "-")


@pytest.mark.skipif(not Path("/dev/null").exists(), reason="needs /dev/null")
def test_a_device_is_no_gradebook(tmp_path):
    with pytest.raises(OutputError, match="regular file"):
        check_outputs(Path("/dev/null"), None, [])


def test_a_fifo_or_folder_is_no_gradebook(tmp_path):
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    for target in (fifo, tmp_path):
        with pytest.raises(OutputError, match="regular file"):
            check_outputs(target, None, [])


def test_a_refused_gradebook_says_what_the_path_is(tmp_path):
    # the one check of output_files, as render's outputs get it: the kind of path is named
    with pytest.raises(OutputError, match="it is a folder .*regular file or a new path"):
        check_outputs(tmp_path, None, [])
    os.mkfifo(tmp_path / "pipe.csv")
    with pytest.raises(OutputError, match="it is not a regular file"):
        check_outputs(tmp_path / "pipe.csv", None, [])
    check_outputs(tmp_path / "new.csv", None, [])   # a new path is fine


def test_outputs_never_overlap_and_never_hit_an_input(tmp_path):
    answer = tmp_path / "answers" / "ana.yaml"
    answer.parent.mkdir()
    answer.write_text("x", encoding="utf-8")
    with pytest.raises(OutputError, match="inside the feedback folder"):
        check_outputs(tmp_path / "fb" / "grades.md", tmp_path / "fb", [answer])
    with pytest.raises(OutputError, match="input file"):
        check_outputs(answer, None, [answer])
    with pytest.raises(OutputError, match="cannot hold an input"):
        check_outputs(None, tmp_path / "answers", [answer])
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "keep.txt").write_text("mine", encoding="utf-8")
    with pytest.raises(OutputError, match="keep.txt"):
        check_outputs(None, tmp_path / "notes", [answer])
    check_outputs(tmp_path / "grades.csv", tmp_path / "fb", [answer])   # new paths are fine


def test_write_folder_creates_or_replaces_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "out"
    write_folder(target, {"a.md": "1"})
    write_folder(target, {"b.md": "2"})
    assert [p.name for p in target.iterdir()] == ["b.md"] and (target / "b.md").read_text() == "2"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_a_failed_write_leaves_the_old_folder_and_no_temporary(tmp_path):
    target = tmp_path / "out"
    write_folder(target, {"a.md": "1"})
    with pytest.raises(OutputError):
        write_folder(target, {"sub/b.md": "2"})   # no such subfolder: the write fails
    assert [p.name for p in target.iterdir()] == ["a.md"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]
