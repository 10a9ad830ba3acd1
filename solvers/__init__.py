"""robodyn's computing core: one subpackage per domain, each stage runnable alone.

    exercise/     YAML file -> frozen Exercise (bounded reading, typed fields, per-kind loading)
    expressions/  text -> sympy, never eval (lexers, grammar, limits, units, Greek, trig zero test)
    bodies/       body -> mass, centre of mass, inertia tensors (integrals, Steiner)
    robots/       DH robot -> kinematics, Newton-Euler / Euler-Lagrange, M, C, G (cse/: fast path)
    export/       robot model -> Python, C, Octave source
    checking/     answers + keys -> verdicts, diagnoses (as data), gradebook

The exercise pipeline::

    load_exercise(path) -> Exercise -> solve(exercise) -> Solution (steps + results)
        -> robodyn.templates.rendering.render_document(...) -> output_files.write_atomic

Nothing here formats text for people: solvers record data (:mod:`robodyn.solvers.steps`)
and :mod:`robodyn.templates` words it.
"""
