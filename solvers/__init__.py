"""robodyn's computing core: exercise model, loader and solvers.

Pipeline (each stage runs alone)::

    load(path) -> Exercise -> solve(exercise) -> Solution -> render(...)
"""
