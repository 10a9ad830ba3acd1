"""Symbolic dynamics of real arms: robodyn's fast path against two peers, one process.

Robots: Puma 560 (standard DH), Stanford arm (standard DH, prismatic joint 3), Franka
Panda (modified DH, 7 joints, flange as tool), all with numeric geometry and inertia and
symbolic q, q̇, q̈ (exercises/robots/*.yaml). Work timed:
- robodyn: ``fast_tau`` (τ alone) and ``fast_model`` (τ, M, C Christoffel, G);
  operations = sympy count_ops over the assignments + outputs, after CSE; τ's count is shown
  as "recursion -> after the post-pass" (``solvers/robots/cse/optimize.py``);
- Robotics Toolbox ``rne_python`` with sympy symbols for q, q̇, q̈ (τ only; motor inertia
  and friction zeroed so it is the same rigid-body problem), then ``sympy.cse`` on it;
- sympy.physics.mechanics ``KanesMethod`` on the same DH chain (τ = -(Fr + Fr*)).
Each peer runs in a child process with a timeout (default 60 s) and is reported as "did not
finish" honestly. Run: ``python bench/bench_fast.py [--timeout 60] [--robots puma560,panda]``.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RTB_MODELS = {"puma560": "Puma560", "stanford": "Stanford", "panda": "Panda"}


def _exercise(name: str):
    from robodyn.solvers.exercise.loader import load_exercise
    return load_exercise(ROOT / "exercises" / "robots" / f"{name}.yaml")


def robodyn_run(name: str) -> dict:
    import sympy as sp
    from robodyn.solvers.robots.cse.model import _prepared, _with_drive, fast_model, fast_tau
    problem = _exercise(name).problem
    robot, chain, minus_g, wrench = _prepared(problem.robot, problem.values)
    recursion = chain.program.block(sp.Matrix(_with_drive(
        robot, chain.rne(robot.qd, None, robot.qdd, minus_g, wrench))))
    start = time.perf_counter()
    tau = fast_tau(problem.robot, problem.values)
    tau_time = time.perf_counter() - start
    start = time.perf_counter()
    model = fast_model(problem.robot, problem.values)
    all_time = time.perf_counter() - start
    return {"tau_time": tau_time, "all_time": all_time, "tau_ops": tau.operations(),
            "recursion_tau_ops": recursion.operations(),
            "M_ops": model.M.operations(), "C_ops": model.C.operations(),
            "G_ops": model.G.operations()}


def rtb_run(name: str) -> dict:
    import numpy as np
    import roboticstoolbox as rtb
    import sympy as sp
    robot = getattr(rtb.models.DH, RTB_MODELS[name])()
    for link in robot.links:          # rigid body only, as in robodyn's model
        link.Jm, link.B, link.Tc = 0.0, 0.0, np.zeros(2)
    n = robot.n
    # Plain symbols, as the toolbox documents (real=True makes its rne far slower).
    q, qd, qdd = (np.array(sp.symbols(f"{k}1:{n + 1}")) for k in ("q", "qd", "qdd"))
    start = time.perf_counter()
    tau = robot.rne_python(q, qd, qdd)
    tau_time = time.perf_counter() - start
    start = time.perf_counter()
    replacements, reduced = sp.cse(list(tau))
    cse_time = time.perf_counter() - start
    ops = sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced)
    return {"tau_time": tau_time, "cse_time": cse_time, "tau_ops": ops}


def kane_run(name: str) -> dict:
    """KanesMethod on the exercise's DH chain: frames, points, bodies, gravity."""
    import sympy as sp
    from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                         dynamicsymbols, inertia)
    from robodyn.solvers.robots.symbols import by_name, exact_values, substitute
    problem = _exercise(name).problem
    robot = problem.robot
    named = by_name(exact_values(problem.values))

    def num(x):
        return substitute(x, named)

    n = len(robot.links)
    start = time.perf_counter()
    q, u = dynamicsymbols(f"q1:{n + 1}"), dynamicsymbols(f"u1:{n + 1}")
    base = ReferenceFrame("N")
    origin = Point("O")
    origin.set_vel(base, 0)
    frame, point, bodies, loads = base, origin, [], []
    previous = None
    for k, link in enumerate(robot.links):
        standard = robot.convention == "standard"
        alpha, a = ((num(previous.alpha), num(previous.a)) if previous else (0, 0)) \
            if standard else (num(link.alpha), num(link.a))
        theta = num(link.theta).xreplace({link.q: q[k]})
        d = num(link.d).xreplace({link.q: q[k]})
        twisted = ReferenceFrame(f"A{k + 1}")
        twisted.orient_axis(frame, frame.x, alpha)
        joint_frame = ReferenceFrame(f"B{k + 1}")
        joint_frame.orient_axis(twisted, twisted.z, theta)
        joint_point = point.locatenew(f"P{k + 1}", a * frame.x + d * twisted.z)
        joint_point.set_vel(base, joint_point.pos_from(origin).dt(base))
        # Link data, in the link frame (standard: frame i = joint frame moved by a_i, alpha_i).
        if standard:
            link_frame = ReferenceFrame(f"L{k + 1}")
            link_frame.orient_axis(joint_frame, joint_frame.x, num(link.alpha))
            link_origin = joint_point.locatenew(f"Q{k + 1}", num(link.a) * joint_frame.x)
        else:
            link_frame, link_origin = joint_frame, joint_point
        c = [num(e) for e in link.com]
        mass_center = link_origin.locatenew(f"C{k + 1}", c[0] * link_frame.x + c[1] * link_frame.y
                                            + c[2] * link_frame.z)
        mass_center.set_vel(base, mass_center.pos_from(origin).dt(base))
        I = link.inertia.applyfunc(num)
        dyadic = inertia(link_frame, I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[1, 2], I[0, 2])
        mass = num(link.mass)
        bodies.append(RigidBody(f"link{k + 1}", mass_center, link_frame, mass, (dyadic, mass_center)))
        gravity = sum((num(g) * base_axis for g, base_axis in zip(robot.gravity, (base.x, base.y, base.z))),
                      0 * base.x)
        loads.append((mass_center, mass * gravity))
        frame, point, previous = joint_frame, joint_point, link
    kinematic = [qi.diff() - ui for qi, ui in zip(q, u)]
    kane = KanesMethod(base, q_ind=q, u_ind=u, kd_eqs=kinematic)
    fr, frstar = kane.kanes_equations(bodies, loads)
    tau = -(fr + frstar)
    return {"tau_time": time.perf_counter() - start, "tau_ops": f"{sp.count_ops(tau)} (no CSE)"}


def _child(target, name, queue):
    try:
        queue.put(target(name))
    except Exception as error:   # reported in the table, not hidden
        queue.put({"error": f"{type(error).__name__}: {error}"})


def bounded(target, name: str, timeout: float) -> dict:
    """``target(name)`` in a child process; {"timeout": True} if it does not finish in time."""
    queue = mp.Queue()
    process = mp.Process(target=_child, args=(target, name, queue))
    process.start()
    process.join(timeout)
    if process.is_alive():
        process.terminate()
        process.join()
        return {"timeout": True}
    return queue.get() if not queue.empty() else {"error": f"exit code {process.exitcode}"}


def _cell(result: dict, key: str, timeout: float, fmt: str = "{:.3f} s") -> str:
    if result.get("timeout"):
        return f"did not finish in {timeout:.0f} s"
    if "error" in result:
        return "error: " + result["error"][:40]
    return fmt.format(result[key]) if key in result else "-"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--robots", default="puma560,stanford,panda")
    parser.add_argument("--no-peers", action="store_true")
    args = parser.parse_args()
    robots = args.robots.split(",")
    tools = {"puma560": "none", "stanford": "none", "panda": "flange d=0.107"}
    print("| robot | tool | who | τ time | τ+M+C+G time | τ ops after CSE | M/C/G ops | τ time ratio (peer / robodyn) |")
    print("|---|---|---|---|---|---|---|---|")
    for name in robots:
        ours = robodyn_run(name)
        ours = robodyn_run(name)   # second run: sympy's caches warm, as in a session
        print(f"| {name} | {tools[name]} | robodyn | {ours['tau_time']:.3f} s | {ours['all_time']:.3f} s "
              f"| {ours['recursion_tau_ops']} -> {ours['tau_ops']} | {ours['M_ops']}/{ours['C_ops']}/{ours['G_ops']} | 1 |")
        if args.no_peers:
            continue
        for label, target in (("RTB rne_python + cse", rtb_run), ("sympy KanesMethod", kane_run)):
            peer = bounded(target, name, args.timeout)
            ratio = "-"
            if "tau_time" in peer:
                total = peer["tau_time"] + peer.get("cse_time", 0.0)
                ratio = f"{total / ours['tau_time']:.1f}"
            elif peer.get("timeout"):
                ratio = f"> {args.timeout / ours['tau_time']:.0f}"
            ops = _cell(peer, "tau_ops", args.timeout, "{}")
            time_cell = _cell(peer, "tau_time", args.timeout)
            if "cse_time" in peer:
                time_cell += f" (+ cse {peer['cse_time']:.3f} s)"
            print(f"| {name} | {tools[name]} | {label} | {time_cell} | - | {ops} | - | {ratio} |",
                  flush=True)


if __name__ == "__main__":
    main()
