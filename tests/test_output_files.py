"""Outputs are written whole, never over an input, never onto a device, leaving no temporaries."""

import os
import subprocess
import sys

import pytest

from robodyn.solvers.errors import OutputError
from robodyn.solvers.output_files import check_output_path, remove_stale_temporaries, write_atomic


def test_writes_and_replaces_whole_files(tmp_path):
    target = tmp_path / "deep" / "report.md"
    write_atomic(target, "first")
    write_atomic(target, b"second")
    assert target.read_text() == "second"
    assert sorted(p.name for p in target.parent.iterdir()) == ["report.md"]


def test_refuses_an_input_of_the_run(tmp_path):
    source = tmp_path / "e.yaml"
    source.write_text("id: e")
    with pytest.raises(OutputError, match="input file"):
        write_atomic(tmp_path / "." / "e.yaml", "x", protect=[source])
    assert source.read_text() == "id: e"


@pytest.mark.skipif(not os.path.exists("/dev/null"), reason="no /dev/null")
def test_refuses_a_device_or_a_folder(tmp_path):
    with pytest.raises(OutputError, match="not a regular file"):
        write_atomic("/dev/null", "x")
    assert os.path.exists("/dev/null") and not os.path.isfile("/dev/null")
    with pytest.raises(OutputError, match="a folder"):
        check_output_path(tmp_path)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(OutputError, match="not a regular file"):
        write_atomic(fifo, "x")


def test_a_failed_write_leaves_no_temporary(tmp_path, monkeypatch):
    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OutputError, match="No space left"):
        write_atomic(tmp_path / "out.csv", "x")
    assert list(tmp_path.iterdir()) == []


def test_a_killed_writers_temporary_is_removed_by_the_next_write(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    leftover = tmp_path / f".grades.csv.rd{dead.stdout.strip()}-abc123.tmp"
    leftover.write_text("half")
    mine = tmp_path / f".grades.csv.rd{os.getpid()}-xyz789.tmp"   # a live writer's: kept
    mine.write_text("in progress")
    unrelated = tmp_path / ".hidden.tmp"
    unrelated.write_text("not ours")
    write_atomic(tmp_path / "grades.csv", "id,score")
    assert not leftover.exists() and mine.exists() and unrelated.exists()
    remove_stale_temporaries(tmp_path / "missing")   # a folder that is gone is no error


def test_a_killed_writers_temporary_folder_is_removed_too(tmp_path):
    from robodyn.solvers.checking.outputs import write_folder
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    leftover = tmp_path / f".fb.rd{dead.stdout.strip()}-k2j4.tmp"
    (leftover / "S01.md").parent.mkdir()
    (leftover / "S01.md").write_text("half a class")
    write_folder(tmp_path / "fb", {"S02.md": "# S02"})
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fb"]
    assert [p.name for p in (tmp_path / "fb").iterdir()] == ["S02.md"]
