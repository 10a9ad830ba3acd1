"""A class of 30 generated answer files with planted mistakes (class_of_30.py) through
`robodyn check` as a process, two workers: the gradebook row for row, the errors a teacher
is told about, the exit code, and the class report's counts."""

from __future__ import annotations

import csv
from pathlib import Path

from checking.class_of_30 import EXPECTED_ERRORS, expected_gradebook, write_class
from support.processes import run_robodyn

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


def test_a_class_of_30_gets_the_gradebook_a_teacher_works_out_by_hand(tmp_path):
    write_class(tmp_path / "class")
    gradebook, report = tmp_path / "grades.csv", tmp_path / "class.html"
    result = run_robodyn("check", str(tmp_path / "class"), "--key", str(EXERCISES / "u05-e09.yaml"),
                         "--key", str(EXERCISES / "u05-e10.yaml"), "--jobs", "2", "--lang", "en",
                         "--gradebook", str(gradebook), "--class-report", str(report))
    assert result.returncode == 1, result.stderr          # some answers could not be used ...
    errors = {(Path(line.split(":")[1].strip()).name, int(line.split(":")[2]))
              for line in result.stderr.splitlines() if line.startswith("error: ")}
    assert errors == EXPECTED_ERRORS                       # ... each named with its line
    with gradebook.open(encoding="utf-8", newline="") as handle:
        rows = [(r["student_id"], r["exercise"], r["item"], r["verdict"], r["score"], r["max_score"])
                for r in csv.DictReader(handle)]
    assert sorted(rows) == sorted(expected_gradebook())
    assert {row[0] for row in rows} == {f"S{n:02d}" for n in range(1, 31)}   # nobody dropped
    page = report.read_text(encoding="utf-8")
    assert "6 of 29 dropped" in page and "answered" in page and "more than once" in page
    assert "2 of 29 got the sign of" in page and "1 of 29 transposed" in page
    assert page.count("data:image/png;base64,") == len({(r[1], r[2]) for r in rows if r[1]})
