"""Exercise files -> frozen exercise models: the input pipeline of every command.

::

    file.yaml ──► yaml_source.read_yaml ──► (data, lines)      bounded: size, depth, nodes,
                  (safe_load semantics,        plain data and      aliases, control characters,
                   line of every key)          key path -> line    finite numbers
                        │
                        ▼
                  field_reader.FieldReader     typed, located reading of fields; formulas
                                               through robodyn's own parser (never eval)
                        │
                        ▼
                  loader.load_exercise         top-level keys, texts, points, want, roles
                     ├─ load_body.body_problem      body, region, frames, units, values
                     └─ load_robot.robot_problem    links, gravity, tool, wrench, values
                        │
                        ▼
                  model.Exercise               frozen records of sympy objects

Every problem on the way is an :class:`~robodyn.solvers.errors.ExerciseError` naming the
file, the line and the key. ``exercise_files`` expands the paths of a command line into the
exercise files they stand for (:func:`files.find_files`).
"""

from robodyn.solvers.exercise.loader import exercise_files, load_exercise

__all__ = ["load_exercise", "exercise_files"]
