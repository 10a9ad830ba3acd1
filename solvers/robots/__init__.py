"""Robot exercises, one algorithm per module, one result interface for both methods.

::

    exercise.model.Robot (DH table, links' inertial data, gravity, tool, tool wrench)
        |
        v
    dh ............... T_i^{i-1} of each row (modified / standard), frame names
        |
        v
    kinematics ....... T_i^0, p_{C_i}^0, J_v, J_w, J_w in link frames   (+ their steps)
        |
        +--------------------------+
        v                          v
    newton_euler               euler_lagrange
    outward / inward pass      energies (M from the Jacobians, T, U, L),
    per convention             then the Lagrange equations
        |                          |
        +------------+-------------+   both give .tau and .steps (solver.InverseDynamics)
                     v
    matrix_form ...... M, C (Christoffel), G, Mdot, Mdot - 2C, skew-symmetry
                     |
                     v
    simplify ......... readable form (collected by qdd, qd qd; trig sums; factors)
       or
    cse/ ............. the fast path for big robots: straight-line programs (program),
                       the customized Newton-Euler (recursion), tau/M/C/G (model),
                       the CSE form of a solution (steps); exported by solvers.export

:func:`solve_robot` (in :mod:`~robodyn.solvers.robots.solver`) runs it for an exercise:
``want`` becomes flags (:class:`~robodyn.solvers.robots.solver.Wanted`) passed down, so each
section is produced or not where it is made. :mod:`~robodyn.solvers.robots.symbols`
holds the walks over a robot's symbols and the substitution of ``values``.
"""

from robodyn.solvers.robots.solver import solve_robot

__all__ = ["solve_robot"]
