"""Per-student variants of an exercise (docs/variants.md).

- :mod:`.spec`: the ``variants:`` and ``constraints:`` blocks of an exercise file -> a
  :class:`~.spec.VariantSpec` (read by the loader, every problem a located error).
- :mod:`.draw`: a student's numbers from a hash of seed, exercise id and student id.
- :mod:`.apply`: an exercise with a student's numbers as its ``values``.
- :mod:`.roster`: the class list (CSV ``student_id,name[,email]``).
- :mod:`.variants_file`: ``variants.json`` (``{student: {exercise: {parameter: "95 mm"}}}``).
"""
