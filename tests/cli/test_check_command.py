"""`robodyn check` end to end with typer's CliRunner: exit codes, table, JSON, gradebook."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from robodyn.cli.check_command import register

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = ROOT / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"

app = typer.Typer()
register(app)


@app.callback()
def _main() -> None:
    """A group, so that the command is invoked by name as in robodyn."""


runner = CliRunner()


@pytest.fixture(scope="module")
def key_dir(tmp_path_factory):
    # exercises 9 and 10 only (exercise 11 takes seconds to solve), plus an answer file in
    # the key folder that must be skipped
    folder = tmp_path_factory.mktemp("key")
    for name in ("u05-e09.yaml", "u05-e10.yaml"):
        shutil.copy(EXERCISES / name, folder / name)
    shutil.copy(DATA / "class" / "S01.yaml", folder / "stray-answers.yaml")
    return folder


def run(*args: str):
    return runner.invoke(app, ["check", *map(str, args)])


def test_json_report_follows_the_contract(key_dir):
    result = run(DATA / "class", "--key", key_dir, "--format", "json", "--jobs", "1")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(data) == {"students", "errors"} and data["errors"] == []
    students = {s["id"]: s for s in data["students"]}
    assert set(students) == {"S01", "S02", "S10", "S11"}
    lucia = students["S01"]
    assert lucia["name"] == "Lucía Fernández" and lucia["source"].endswith("S01.yaml")
    assert (lucia["score"], lucia["max_score"]) == (4, 5)
    g2 = next(item for item in lucia["items"] if item["item"] == "G.2")
    assert set(g2) == {"exercise", "item", "answer", "verdict", "score", "max_score", "feedback", "note",
                       "consistent_with", "departs"}
    assert g2["verdict"] == "incorrect" and g2["feedback"] == "el signo de toda la expresión está cambiado"
    pablo = {item["item"]: item for item in students["S02"]["items"]}
    assert pablo["tau.1"]["feedback"] == "falta el término m₁ d̈₁"
    assert pablo["numeric.mass"]["verdict"] == "correct" and pablo["numeric.mass"]["answer"] == "2827.430"
    # S11's M.1.1 = m2 + m3 has 2 of the 3 terms of m1 + m2 + m3
    assert (students["S11"]["items"][0]["verdict"], students["S11"]["items"][0]["score"]) == ("partial", 0.6667)


def test_english_feedback(key_dir):
    result = run(DATA / "class" / "S02.yaml", "--key", key_dir, "--format", "json", "--lang", "en")
    items = {i["item"]: i for i in json.loads(result.stdout)["students"][0]["items"]}
    assert items["tau.1"]["feedback"] == "the term m₁ d̈₁ is missing"


def test_table_gradebook_and_feedback_documents(key_dir, tmp_path):
    gradebook = tmp_path / "grades.csv"
    feedback = tmp_path / "feedback"
    result = run(DATA / "class" / "S01.yaml", DATA / "class" / "class.csv", "--key", key_dir,
                 "--gradebook", gradebook, "--feedback", feedback, "--jobs", "2")
    assert result.exit_code == 0, result.output
    assert "Lucía Fernández" in result.stdout and "incorrecta" in result.stdout
    with open(gradebook, encoding="utf-8", newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[0] == ["student_id", "student_name", "exercise", "item", "verdict", "score", "max_score"]
    assert ["S01", "Lucía Fernández", "u05-e10", "G.2", "incorrect", "0", "1"] in rows
    assert ["S11", "Juan Pérez", "u05-e10", "M.1.1", "partial", "0.6667", "1"] in rows
    assert len(rows) == 1 + 5 + 2 + 1
    document = (feedback / "S11.md").read_text(encoding="utf-8")
    assert "`M.1.1` — parcial" in document
    assert "$$m_{2} + m_{3}$$" in document
    assert "falta el término $m_{1}$" in document
    assert sorted(p.name for p in feedback.iterdir()) == ["S01.md", "S10.md", "S11.md"]


def test_bad_files_are_reported_with_file_and_line_and_the_rest_goes_on(key_dir):
    result = run(DATA / "bad", DATA / "class" / "S01.yaml", "--key", key_dir, "--format", "json")
    assert result.exit_code == 1, result.output   # some answers could not be used
    data = json.loads(result.stdout)
    errors = {(Path(e["file"]).name, e["line"]) for e in data["errors"]}
    assert {("duplicate.yaml", 5), ("syntax.yaml", 4), ("latin1.yaml", 1), ("missing-column.csv", 1),
            ("duplicate-row.csv", 4), ("unknown.yaml", 4), ("unknown.yaml", 6)} <= errors
    ids = {s["id"] for s in data["students"]}
    # every student with a readable id is graded: a duplicate or a broken line costs that answer
    assert ids == {"S01", "S30", "S31", "B01", "B02", "B04"}
    broken = next(s for s in data["students"] if s["id"] == "B02")
    assert {i["item"]: i["verdict"] for i in broken["items"]} == {"tau.1": "invalid", "M.1.1": "partial"}
    lost = next(s for s in data["students"] if s["id"] == "B04")
    verdicts = {i["item"]: i["verdict"] for i in lost["items"]}
    assert verdicts == {"tau.1": "invalid", "tau.9": "invalid", "M.3.3": "correct"}
    assert (lost["score"], lost["max_score"]) == (1, 1)


def test_table_output_reports_file_errors_on_stderr(key_dir):
    result = run(DATA / "bad" / "duplicate.yaml", "--key", key_dir)
    assert result.exit_code == 1
    assert "duplicate.yaml:5" in result.stderr and "duplicate key" in result.stderr


@pytest.mark.parametrize("args, message", [
    (["--key", EXERCISES / "u05-e10.yaml"], "Missing argument"),
    ([DATA / "class" / "S01.yaml"], "no answer key"),
    ([DATA / "class" / "S01.yaml", "--key", DATA / "no-such-key.yaml"], "no-such-key.yaml: no such file"),
    ([DATA / "nowhere", "--key", EXERCISES / "u05-e10.yaml"], "nowhere: no such file"),
    ([DATA / "class" / "S01.yaml", "--key", DATA / "bad" / "syntax.yaml"], "syntax.yaml"),
])
def test_unusable_arguments_exit_2_with_a_located_message(args, message):
    result = run(*args)
    assert result.exit_code == 2
    assert message in result.stderr or message in result.output


def test_an_unreadable_key_names_its_line(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("id: x\nkind: robot\nstatement: s\nrobot: {links: 3}\n", encoding="utf-8")
    result = run(DATA / "class" / "S01.yaml", "--key", broken)
    assert result.exit_code == 2
    assert f"{broken}:4" in result.stderr


def test_the_source_document_is_right_except_for_m1_in_exercise_10():
    # The seed's own results, checked against robodyn's solutions of exercises 8, 9, 10:
    # the source drops m_1 d1_ddot from tau_1 and m_1 from M_11: M_11 earns credit for the
    # terms it has (2 of 3), M for its five non-zero entries ((4 + 2/3) / 5), and tau_1 is
    # what its own M gives (tau = M q'' + C q' + G): follow-through, full marks.
    result = run(EXERCISES / "source-answers.yaml", "--key", EXERCISES, "--format", "json", "--jobs", "1")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["errors"] == []
    (source,) = data["students"]
    assert source["id"] == "fuente"
    verdicts = {(i["exercise"], i["item"]): i["verdict"] for i in source["items"]}
    wrong = {item: verdict for item, verdict in verdicts.items() if verdict != "correct"}
    assert wrong == {("u05-e10", "tau.1"): "follow_through", ("u05-e10", "M.1.1"): "partial",
                     ("u05-e10", "M"): "partial"}
    scores = {i["item"]: i["score"] for i in source["items"] if i["exercise"] == "u05-e10"}
    assert (scores["tau.1"], scores["M.1.1"], scores["M"]) == (1, 0.6667, 0.9333)
    assert source["score"] == 14.6
    assert len(verdicts) == 15
    feedback = {i["item"]: i["feedback"] for i in source["items"] if i["exercise"] == "u05-e10"}
    assert feedback["tau.1"] == "coherente con tu M y M₁,₁ = $m_2 + m_3$; falta el término m₁ d̈₁"
    assert feedback["M.1.1"] == "falta el término m₁"
    assert feedback["M"] == "M_{1,1}: falta el término m₁"


def test_gradebook_never_overwrites_an_answer_file(tmp_path):
    answer = tmp_path / "ana.yaml"
    answer.write_text("student: {id: A1, name: Ana}\nanswers:\n  u05-e09: {center_of_mass: '[0, 0, h/4]'}\n",
                      encoding="utf-8")
    before = answer.read_bytes()
    app = typer.Typer()
    register(app)
    result = CliRunner().invoke(app, [str(answer), "--key", str(EXERCISES / "u05-e09.yaml"),
                                      "--gradebook", str(answer)])
    assert result.exit_code == 2 and "refusing to overwrite the input file" in result.stderr
    assert answer.read_bytes() == before


def test_timeout_zero_means_no_limit_and_the_option_is_documented(key_dir):
    result = run(DATA / "class" / "S02.yaml", "--key", key_dir, "--format", "json", "--timeout", "0")
    assert result.exit_code == 0, result.output
    assert [s["id"] for s in json.loads(result.stdout)["students"]] == ["S02"]
    help_text = runner.invoke(app, ["check", "--help"]).output
    assert "--timeout" in help_text and "600" in help_text
    negative = run(DATA / "class" / "S02.yaml", "--key", key_dir, "--timeout", "-1")
    assert negative.exit_code == 2


def test_a_gradebook_inside_the_feedback_folder_is_refused_before_grading(key_dir, tmp_path):
    feedback = tmp_path / "fb"
    result = run(DATA / "class" / "S01.yaml", "--key", key_dir, "--gradebook", feedback / "g.csv",
                 "--feedback", feedback)
    assert result.exit_code == 2 and "inside the feedback folder" in result.stderr
    assert not feedback.exists()
