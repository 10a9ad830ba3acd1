"""``variants.json``: every student's numbers, ``{student_id: {exercise_id: {parameter: "95 mm"}}}``.

Each value is a string, the number, a space and its unit (just the number without a unit),
as :class:`~.quantities.Choice` writes it. :func:`variants_text` gives the file's exact text
(students in roster order, exercises in the order given, parameters in the file's order;
UTF-8, two-space indent, a final newline), so the same seed gives byte-identical files.
:func:`read_variants_file` reads one back: every problem an ExerciseError naming the file and
the key (a student, an exercise, a parameter).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping

from robodyn.solvers.errors import ExerciseError, ExpressionError
from robodyn.solvers.variants.quantities import Choice, read_choice

__all__ = ["variants_text", "read_variants_file", "MAX_VARIANTS_BYTES"]

MAX_VARIANTS_BYTES = 50 << 20

Table = Mapping[str, Mapping[str, Mapping[str, Choice]]]


def variants_text(table: Table) -> str:
    data = {student: {exercise: {name: choice.text for name, choice in drawn.items()}
                      for exercise, drawn in exercises.items()}
            for student, exercises in table.items()}
    return json.dumps(data, ensure_ascii=False, indent=2) + "\n"


def read_variants_file(path: str | Path) -> dict[str, dict[str, dict[str, Choice]]]:
    name = str(path)

    def error(key, message, hint=None):
        return ExerciseError(key, message, file=name, hint=hint)

    try:
        data = Path(path).read_bytes()
    except OSError as failure:
        raise error(None, f"cannot read the variants file: {failure.strerror or failure}") from None
    if len(data) > MAX_VARIANTS_BYTES:
        raise error(None, f"the variants file is larger than {MAX_VARIANTS_BYTES >> 20} MiB")
    try:
        table = json.loads(data.decode("utf-8-sig"))
    except (UnicodeDecodeError, ValueError) as failure:
        raise error(None, f"not a JSON file: {failure}",
                    hint="give the variants.json that robodyn sheets wrote") from None
    if not isinstance(table, dict):
        raise error(None, "expected an object {student_id: {exercise_id: {parameter: value}}}")
    found: dict[str, dict[str, dict[str, Choice]]] = {}
    for student, exercises in table.items():
        if not isinstance(exercises, dict):
            raise error(student, "expected an object {exercise_id: {parameter: value}}")
        found[student] = {}
        for exercise, values in exercises.items():
            where = f"{student}.{exercise}"
            if not isinstance(values, dict):
                raise error(where, "expected an object {parameter: value}")
            found[student][exercise] = {}
            for parameter, text in values.items():
                if not isinstance(text, str):
                    raise error(f"{where}.{parameter}", "expected a string such as \"95 mm\"")
                try:
                    found[student][exercise][parameter] = read_choice(text)
                except ExpressionError as failure:
                    raise error(f"{where}.{parameter}", str(failure)) from None
    return found
