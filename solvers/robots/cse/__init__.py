"""The fast path: a robot's τ, M, C, G as straight-line programs (common subexpressions named).

- :mod:`~robodyn.solvers.robots.cse.program` -- straight-line programs (:class:`Program`,
  :class:`CSEBlock`) and the 3-vector algebra they are written with;
- :mod:`~robodyn.solvers.robots.cse.recursion` -- the customized Newton-Euler recursion
  (:class:`Chain` of :class:`RecursionLink`) that writes τ into a program;
- :mod:`~robodyn.solvers.robots.cse.base_parameters` and
  :mod:`~robodyn.solvers.robots.cse.shoulder` -- the regrouped inertias and the shoulder's
  projected moments the recursion uses;
- :mod:`~robodyn.solvers.robots.cse.optimize` -- the post-pass on τ's program (fewer
  operations, same values);
- :mod:`~robodyn.solvers.robots.cse.model` -- :func:`fast_model`: τ, M (column by
  column), C (the polarised recursion) and G of one robot, values baked in;
- :mod:`~robodyn.solvers.robots.cse.steps` -- the CSE form of a solution (results, steps).
"""

from robodyn.solvers.robots.cse.model import CSEModel, fast_model

__all__ = ["fast_model", "CSEModel"]
