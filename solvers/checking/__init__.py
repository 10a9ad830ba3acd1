"""Checking a class's answers against solved exercises: one folder, one pipeline.

::

    answer files ──answers──▶ StudentAnswers ──check/judge/numeric──▶ ItemResult ──report──▶ JSON,
    (YAML, CSV)   (read, never  (text + line)   (parse with the safe     (verdict,       gradebook CSV,
                  parsed)                        parser, compare at the   score,          feedback folder
    exercise files ──keys──▶ AnswerKey ──────▶  sampler's points,        Diagnosis)      (worded by
    (--key)        (solved once)  targets        confirm symbolically)       ▲            templates/)
                                                         └──diagnosis───────┘

- :mod:`.answers`: answer files -> :class:`StudentAnswers` (and :class:`FileError`), through
  :mod:`.answers_yaml` (with :mod:`.yaml_salvage` for broken lines) and :mod:`.answers_csv`
  (an LMS export through :mod:`.column_map`); the records are in :mod:`.answer_records`;
- :mod:`.keys`: solved exercises -> :class:`AnswerKey`; :mod:`.targets`: item paths -> key values;
- :mod:`.sampler`: evaluation at random points of the domain;
- :mod:`.check`: one item, one student; :mod:`.judge`: symbolic answers; :mod:`.numeric`:
  numbers with units; :mod:`.diagnosis`: what is wrong, as data; :mod:`.credit`: the
  partial credit of a wrong answer (considered entries, term by term);
- :mod:`.follow_through`: a wrong answer recomputed from the student's own earlier answers,
  and where their work departs; :mod:`.departure`: result paths -> the worked step;
- :mod:`.batch`: many files over a process pool that survives a dying worker;
- :mod:`.results`: :class:`ItemResult`, :class:`StudentResult`, :class:`CheckReport`, :class:`Settings`;
- :mod:`.report`: JSON data, gradebook (Moodle's and Canvas's in :mod:`.gradebook_lms`),
  feedback folder; :mod:`.outputs`: where outputs may go;
  :mod:`.class_summary`: the class report's counts.

The sentences live in :mod:`robodyn.templates.feedback_text` and :mod:`robodyn.templates.feedback`.
"""

from robodyn.solvers.checking.answers import (
    MAX_ANSWER_BYTES, MAX_CELL_CHARS, AnswerItem, FileError, StudentAnswers, answer_files, read_answers,
)
from robodyn.solvers.checking.batch import check_batch
from robodyn.solvers.checking.check import check_item, check_student
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.keys import AnswerKey, build_key, key_files, load_keys
from robodyn.solvers.checking.outputs import check_outputs
from robodyn.solvers.checking.report import write_gradebook
from robodyn.solvers.checking.results import CheckReport, ItemResult, Settings, StudentResult

__all__ = [
    "AnswerItem", "StudentAnswers", "FileError", "read_answers", "answer_files",
    "MAX_ANSWER_BYTES", "MAX_CELL_CHARS", "AnswerKey", "build_key", "key_files", "load_keys",
    "check_item", "check_student", "check_batch", "Diagnosis", "ItemResult", "StudentResult",
    "CheckReport", "Settings", "write_gradebook", "check_outputs",
]
