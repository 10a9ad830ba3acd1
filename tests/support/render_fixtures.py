"""Solutions built by hand for the renderer tests, modelled on the seed's Soluciones 8 and 10."""

import sympy as sp

from robodyn.solvers.exercise import model
from robodyn.solvers.unevaluated import cross, plus, times
from robodyn.solvers.steps import Solution, Step, section

a, b, c, m = sp.symbols("a b c m", positive=True)


def prism_solution(title="Tensor de inercia de un prisma") -> Solution:
    """Seed exercise 8: I^1 of a prism from I^C by Steiner, R = diag(1, -1, -1)."""
    R = sp.ImmutableMatrix([[1, 0, 0], [0, -1, 0], [0, 0, -1]])
    p = sp.ImmutableMatrix([b / 2, a / 2, c / 2])
    I_C = sp.ImmutableMatrix(sp.diag(m * (a**2 + c**2) / 12, m * (b**2 + c**2) / 12,
                                     m * (a**2 + b**2) / 12))
    I_1 = (R * I_C * R.T + m * ((p.T * p)[0] * sp.eye(3) - p * p.T)).applyfunc(sp.factor)
    display = plus(times(R, I_C, sp.Transpose(R)),
                   times(m, plus(times((p.T * p)[0], sp.ImmutableMatrix(sp.eye(3))),
                                 times(-1, p, sp.Transpose(p)))))
    frame = model.Frame(name="1", R=R, p_com=p)
    exercise = model.Exercise(
        id="u05-e08", number=8,
        title=model.Text(es=title, en="Inertia tensor of a prism"),
        statement=model.Text(es="Sea el prisma de la Fig. 1. Determinar el tensor de inercia "
                                "con respecto al sistema de referencia {1}.",
                             en="Let the prism of Fig. 1. Find the inertia tensor about "
                                "frame {1}."),
        kind="body",
        problem=model.BodyProblem(
            body=model.Body(shape="cuboid", dimensions={"x": b, "y": a, "z": c}, mass=m),
            frames=(frame,), want=("inertia_com", "inertia")),
        symbols={"a": a, "b": b, "c": c, "m": m})
    steps = (
        section("body.inertia_com"),
        Step("body.inertia_com.result", forms=(I_C,)),
        section("body.frames"),
        Step("body.frame.steiner", labels={"frame": "1"}, forms=(display, I_1)),
    )
    return Solution(exercise=exercise, results={"inertia_com": I_C, "inertia": {"1": I_1},
                                                "center_of_mass": sp.ImmutableMatrix([0, 0, 0])},
                    steps=steps)


def prr_solution() -> Solution:
    """Seed exercise 10 (PRR, modified DH): T_2^1, omega_2^2 and a long tau_3."""
    d1, t2, t3 = sp.symbols("d1 theta2 theta3", real=True)
    L1, L2, L3, l3, m3, g = sp.symbols("L1 L2 L3 l3 m3 g", positive=True)
    t2d, t3d, t2dd, t3dd, d1dd = sp.symbols("theta2_dot theta3_dot theta2_ddot theta3_ddot "
                                            "d1_ddot", real=True)
    Ix3, Iy3, Iz3 = sp.symbols("Ix3 Iy3 Iz3", positive=True)
    zero = sp.ImmutableMatrix([0, 0, 0])
    inertia = sp.ImmutableMatrix(sp.diag(Ix3, Iy3, Iz3))

    def link(joint, q, alpha, a_, d, theta):
        return model.Link(joint=joint, q=q, alpha=alpha, a=a_, d=d, theta=theta, offset=0,
                          mass=m3, com=sp.ImmutableMatrix([0, 0, l3]), inertia=inertia)

    robot = model.Robot(convention="modified", gravity=sp.ImmutableMatrix([-g, 0, 0]), links=(
        link("prismatic", d1, 0, L1, d1, 0),
        link("revolute", t2, -sp.pi / 2, 0, L2, t2),
        link("revolute", t3, sp.pi / 2, 0, L3, t3)))
    T21 = sp.ImmutableMatrix([[sp.cos(t2), -sp.sin(t2), 0, 0], [0, 0, 1, L2],
                              [-sp.sin(t2), -sp.cos(t2), 0, 0], [0, 0, 0, 1]])
    R21 = T21[:3, :3]
    omega2 = sp.ImmutableMatrix([0, 0, t2d])
    z = sp.ImmutableMatrix([0, 0, 1])
    tau3 = (Iz3 * t3dd + (Iy3 - Ix3) * t2d**2 * sp.sin(t3) * sp.cos(t3)
            + m3 * l3 * (g * sp.cos(t2) * sp.sin(t3) - d1dd * sp.sin(t2) * sp.sin(t3)
                         + (L3 + l3) * t2dd * sp.sin(t3) + l3 * t3dd + L1 * t2d * t3d
                         + L2 * t2d**2 * sp.cos(t2 + t3)))
    exercise = model.Exercise(
        id="u05-e10", number=10,
        title=model.Text(es="Dinámica de un manipulador PRR", en="Dynamics of a PRR arm"),
        statement=model.Text(es="Empleando las ecuaciones de Newton-Euler, determinar las "
                                "ecuaciones dinámicas del robot manipulador de la Fig. 4.",
                             en="Using the Newton-Euler equations, find the dynamic "
                                "equations of the manipulator of Fig. 4."),
        kind="robot", problem=model.RobotProblem(robot=robot, method="newton-euler"),
        symbols={s.name: s for s in (d1, t2, t3, L1, L2, L3, l3, m3, g, Ix3, Iy3, Iz3)})
    steps = (
        section("robot.kinematics"),
        Step("kin.link_transform.modified", {"i": "2", "p": "1"}, (T21,)),
        section("ne.outward"),
        Step("ne.outward.omega.revolute", {"i": "2", "p": "1"},
             (plus(times(sp.Transpose(R21), zero), times(t2d, z)), omega2)),
        Step("ne.outward.vcdot", {"i": "2"},
             (plus(cross(omega2, cross(omega2, sp.ImmutableMatrix([0, 0, -l3]))),
                   zero), sp.ImmutableMatrix([0, 0, 0]))),
        Step("ne.inward.tau.revolute", {"i": "3"}, (tau3,)),
        Step("ne.result", {}, (sp.ImmutableMatrix([d1dd * m3 + tau3, tau3, tau3]),)),
    )
    T0 = {"1": sp.ImmutableMatrix([[1, 0, 0, L1], [0, 1, 0, 0], [0, 0, 1, d1], [0, 0, 0, 1]])}
    T0["2"] = T0["1"] * T21
    return Solution(exercise=exercise, results={"tau": sp.ImmutableMatrix([tau3] * 3), "T0": T0},
                    steps=steps)


def concept_solution(title: str, statement: str = "¿Qué es el tensor de inercia?") -> Solution:
    answer = model.Text(es="Es una matriz que caracteriza la inercia rotacional.",
                        en="A matrix that characterises rotational inertia.")
    exercise = model.Exercise(id="u05-e02", number=2, title=model.Text(es=title, en=title),
                              statement=model.Text(es=statement, en=statement), kind="concept",
                              problem=model.ConceptProblem(answer=answer))
    return Solution(exercise=exercise, results={"answer": answer},
                    steps=(Step("concept.answer", data={"text": answer}),))
