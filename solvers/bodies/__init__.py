"""Rigid bodies: mass, centre of mass and inertia tensors, by integration, step by step.

::

    BodyProblem ──► integrals.region_of      every shape (cuboid ... custom) as a region
                    integrals.integrate_body  mass, centre of mass, tensor at the centre
                    definite                  each integral term by term: exact rules for
                                              powers and turns, sympy's integrate otherwise
                        │
                        ▼
                    steiner                   the body's frame changes: I^F = R I^C R^T + m(...)
                        │                     and the inverse check
                        ▼
                    solver.solve_body         Sections chosen by ``want``: mass, centre of
                                              mass, tensor at the centre, frames, numbers
                                              (units from expressions.units) -> Solution

The solver returns data (steps with forms and labels); the templates write the prose.
"""

from robodyn.solvers.bodies.solver import solve_body

__all__ = ["solve_body"]
