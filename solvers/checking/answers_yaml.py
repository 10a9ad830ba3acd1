"""One student's YAML answer file -> :class:`StudentAnswers` and the file's errors.

Whatever one line does, it costs that line, never the student's other answers
(docs/answers.md#yaml-one-file-per-student):

- a line with a YAML syntax error is blanked (:mod:`.yaml_salvage`) and the answer it held
  is ``invalid`` with the YAML problem;
- an item answered twice is ``invalid`` with both lines (neither attempt is graded);
- an exercise written twice is merged, item by item;
- an unknown top-level or ``student`` key, or an exercise whose value is not a mapping, is
  an error of its line and the rest is read;
- an answer that is not a text (a list, a mapping, ``.nan``) or holds a control character
  (written as a YAML escape) is ``invalid``.

Only a file with no readable student id is lost whole (there is nobody to give the
answers to). Every problem is also a :class:`FileError` with its line.
"""

from __future__ import annotations

import math

import yaml

from robodyn.solvers.checking.answer_records import (
    CONTROL, AnswerItem, FileError, StudentAnswers, control_message, error_message, is_answer_data,
)
from robodyn.solvers.checking.yaml_salvage import item_at, salvage
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.yaml_source import read_yaml_text

__all__ = ["read_yaml_answers"]

_SYNTAX = "YAML syntax error"


def read_yaml_answers(text: str, name: str, limit: int) -> tuple[list[StudentAnswers], list[FileError]]:
    """Read one YAML answer file already decoded; never raises for bad content."""
    errors: list[FileError] = []
    duplicates: list = []
    mended, skipped = text, {}
    try:
        data, lines = read_yaml_text(text, name, finite_numbers=False, limit=limit, duplicates=duplicates)
    except ExerciseError as error:
        if not error.message.startswith(_SYNTAX):
            return [], [FileError(name, error.line, error_message(error))]
        mended, skipped = salvage(text)
        if not skipped:
            return [], [FileError(name, error.line, error_message(error))]
        duplicates = []
        try:
            data, lines = read_yaml_text(mended, name, finite_numbers=False, limit=limit,
                                         duplicates=duplicates)
        except ExerciseError as again:
            return [], [FileError(name, again.line, error_message(again))]
    student, found = _student(data, lines, name)
    if student is None:
        return [], found
    errors += found
    items, found = _items(data, lines, name, mended)
    errors += found
    items += _skipped_items(text, skipped, name, errors)
    items = _without_duplicates(items, duplicates, name, errors)
    items.sort(key=lambda item: item.line or 0)
    return [StudentAnswers(student[0], student[1], name, tuple(items), email=student[2])], errors


def _student(data, lines, name: str) -> tuple[tuple[str, str, str] | None, list[FileError]]:
    """(id, name, email) of the student, or None with the reason; unknown keys are errors only."""
    if not is_answer_data(data):
        return None, [FileError(name, 1, "an answer file is a mapping with 'student' and 'answers' "
                                         "(hint: start with 'student: {id: ..., name: ...}')")]
    errors = [FileError(name, lines.get((key,)), f"{key}: unknown key, ignored (an answer file has only "
                                                  "'student' and 'answers')")
              for key in data if key not in ("student", "answers")]
    student = data["student"]
    if not isinstance(student, dict) or student.get("id") in (None, ""):
        return None, [FileError(name, lines.get(("student",)), "student: expected a mapping with 'id' "
                                "(and 'name'), so nothing in this file can be graded "
                                "(hint: student: {id: A0123, name: Ana})")]
    errors += [FileError(name, lines.get(("student", key)), f"student.{key}: unknown key, ignored "
                                                            "(a student has id, name and email)")
               for key in student if key not in ("id", "name", "email")]
    identity = str(student["id"])
    control = CONTROL.search(identity)
    if control or isinstance(student["id"], (list, dict)):
        reason = control_message(control) if control else "the id is not a text"
        return None, [FileError(name, lines.get(("student", "id")), f"student.id: {reason}, so nothing in "
                                                                     "this file can be graded")]
    full_name = student.get("name")
    full_name = "" if full_name is None or isinstance(full_name, (list, dict)) else str(full_name)
    control = CONTROL.search(full_name)
    if control:
        errors.append(FileError(name, lines.get(("student", "name")),
                                f"student.name: {control_message(control)}; the name is left out"))
        full_name = ""
    return (identity, full_name, _email(student, lines, name, errors)), errors


def _email(student: dict, lines, name: str, errors: list[FileError]) -> str:
    """The optional ``student.email`` (for the LMS gradebooks); one that is not a plain text
    is reported and left out."""
    email = student.get("email")
    if email is None:
        return ""
    if not isinstance(email, str) or CONTROL.search(email) or not email.strip():
        errors.append(FileError(name, lines.get(("student", "email")),
                                "student.email: expected a text such as ana@example.org; the email is left out"))
        return ""
    return email.strip()


def _items(data, lines, name: str, text: str) -> tuple[list[AnswerItem], list[FileError]]:
    answers = data.get("answers")
    if answers is None:
        return [], []
    if not isinstance(answers, dict):
        return [], [FileError(name, lines.get(("answers",)), "answers: expected a mapping exercise -> "
                              "{item: answer} (hint: answers: {u05-e10: {tau.1: '...'}})")]
    plain = all(isinstance(v, str) for entries in answers.values() if isinstance(entries, dict)
                for v in entries.values())
    scalars = {} if plain else _scalar_texts(text)
    items: list[AnswerItem] = []
    errors: list[FileError] = []
    for exercise, entries in answers.items():
        if not isinstance(entries, dict):
            errors.append(FileError(name, lines.get(("answers", exercise)),
                                    f"answers.{exercise}: expected a mapping item -> answer, so its "
                                    "answers are not graded (hint: e.g. {tau.1: '...'})"))
            continue
        for item, value in entries.items():
            line = lines.get(("answers", exercise, item))
            answer, problem = _answer_text(value, scalars.get((str(exercise), str(item))))
            if problem is None:
                control = CONTROL.search(f"{exercise}{item}{answer}")
                if control:
                    answer, problem = "", control_message(control)
            items.append(AnswerItem(str(exercise), str(item), answer, line, problem))
            if problem is not None:
                errors.append(FileError(name, line, f"answers.{exercise}.{item}: {problem}"))
    return items, errors


def _skipped_items(original: str, skipped: dict[int, str], name: str,
                   errors: list[FileError]) -> list[AnswerItem]:
    """The answers on lines blanked for a syntax error: each invalid, each an error."""
    items = []
    for line, problem in sorted(skipped.items()):
        held = item_at(original, line)
        message = f"{_SYNTAX}: {problem}; the line is skipped (check its quotes, brackets and colons)"
        if held is None:
            errors.append(FileError(name, line, message))
            continue
        exercise, item, written = held
        items.append(AnswerItem(exercise, item, CONTROL.sub("", written), line, problem, "yaml_syntax"))
        errors.append(FileError(name, line, f"answers.{exercise}.{item}: {message}"))
    return items


def _without_duplicates(items: list[AnswerItem], duplicates: list, name: str,
                        errors: list[FileError]) -> list[AnswerItem]:
    """An item answered twice is invalid (both lines named); other duplicates are errors."""
    twice: dict[tuple[str, str], list[int]] = {}
    for path, first, later in duplicates:
        if len(path) == 3 and path[0] == "answers":
            twice.setdefault((str(path[1]), str(path[2])), [first]).append(later)
        else:
            dotted = ".".join(map(str, path))
            errors.append(FileError(name, later, f"{dotted}: duplicate key (first on line {first}); "
                                                 "the first is kept"))
    kept = []
    for item in items:
        found = twice.pop((item.exercise, item.item), None)
        if found is None:
            kept.append(item)
            continue
        where = " and ".join(map(str, found))
        problem = f"answered more than once (lines {where}): keep one answer"
        kept.append(AnswerItem(item.exercise, item.item, item.answer, found[0], problem, "duplicate", tuple(found)))
        errors.append(FileError(name, found[-1], f"answers.{item.exercise}.{item.item}: duplicate key "
                                                 f"(lines {where}); neither answer is graded"))
    return kept


def _answer_text(value: object, written: str | None) -> tuple[str, str | None]:
    """The answer as text: a string as is, any other scalar as written in the file."""
    if isinstance(value, str):
        return value, None
    if isinstance(value, (list, dict)):
        return "", "an answer is a text: write it in quotes, e.g. '[[a, 0], [0, b]]'"
    if value is None:
        return "", None
    if isinstance(value, float) and not math.isfinite(value):
        return "", f"{written or value} is not a finite number"
    return (written if written is not None else str(value)), None


def _scalar_texts(text: str) -> dict[tuple[str, str], str]:
    """Source text of the plain scalars under ``answers`` (compose only: nothing is built)."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return {}
    found: dict[tuple, str] = {}
    for key_node, entries in _children(_child(root, "answers")):
        for item_node, value in _children(entries):
            if isinstance(value, yaml.ScalarNode) and (str(key_node.value), str(item_node.value)) not in found:
                found[(key_node.value, item_node.value)] = value.value
    return found


def _children(node):
    if not isinstance(node, yaml.MappingNode):
        return []
    return [(k, v) for k, v in node.value if isinstance(k, yaml.ScalarNode)]


def _child(node, key: str):
    return next((value for k, value in _children(node) if k.value == key), None)
