"""The Pinocchio DH oracle checked against textbook closed forms.

Before robodyn trusts the oracle, the oracle must reproduce the textbooks: Spong's planar
2R arm, a prismatic joint under gravity, a pendulum with a joint offset, an elbow arm
written in both DH conventions, Craig's static tool force, and the structural properties
of C (C qd, skew-symmetry of dM/dt - 2C, Christoffel symbols).
"""

import math

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from oracles.pinocchio_dh import (
    DHLink,
    DHRobot,
    build_model,
    coriolis_matrix,
    coriolis_times_qd,
    gravity_vector,
    inverse_dynamics,
    link_placements,
    mass_matrix,
    tool_jacobian,
    tool_placement,
)
from oracles.random_robots import dh_robots, dh_tools, random_states

TOL = 1e-10
G0 = 9.81


def diagonal(ixx, iyy, izz):
    return ((ixx, 0.0, 0.0), (0.0, iyy, 0.0), (0.0, 0.0, izz))


def rot_x(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def states(n_joints, seed, count=5):
    rng = np.random.default_rng(seed)
    return [random_states(n_joints, rng) for _ in range(count)]


# --- planar 2R arm (Spong, Robot Modeling and Control, sec. 7.4) -------------------------

def planar_2r(convention, m1, m2, l1, l2, lc1, lc2, I1, I2, offsets=(0.0, 0.0), shifts=(0.0, 0.0)):
    """Two links in the vertical x-y plane, gravity along -y; link i's CoM lies on its
    centre line at lc_i from joint i, and I_i is its inertia about the CoM (z axis).
    `offsets` are joint angle offsets, `shifts` the DH d_i (moves along z, out of the plane)."""
    if convention == "standard":
        # Frame i sits at the far end of link i, so the CoM is l_i - lc_i behind it.
        rows = [(0.0, l1, (lc1 - l1, 0.0, 0.0)), (0.0, l2, (lc2 - l2, 0.0, 0.0))]
    else:
        # Frame i sits at joint i: a_0 = 0, a_1 = l1.
        rows = [(0.0, 0.0, (lc1, 0.0, 0.0)), (0.0, l1, (lc2, 0.0, 0.0))]
    links = tuple(
        DHLink("revolute", alpha, a, d, offset, mass, com, diagonal(0.0, inertia, inertia))
        for (alpha, a, com), mass, inertia, offset, d
        in zip(rows, (m1, m2), (I1, I2), offsets, shifts)
    )
    return DHRobot(convention, links, (0.0, -G0, 0.0))


def spong_2r(q, qd, m1, m2, l1, l2, lc1, lc2, I1, I2):
    """Spong's closed form: M, Christoffel C, G of the planar 2R arm."""
    c1, c2, c12 = math.cos(q[0]), math.cos(q[1]), math.cos(q[0] + q[1])
    m11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2
    m12 = m2 * (lc2**2 + l1 * lc2 * c2) + I2
    m22 = m2 * lc2**2 + I2
    h = -m2 * l1 * lc2 * math.sin(q[1])
    M = np.array([[m11, m12], [m12, m22]])
    C = np.array([[h * qd[1], h * (qd[0] + qd[1])], [-h * qd[0], 0.0]])
    G = np.array([(m1 * lc1 + m2 * l1) * G0 * c1 + m2 * lc2 * G0 * c12, m2 * lc2 * G0 * c12])
    return M, C, G


ARMS_2R = {
    # point masses at the link ends (the first one massless, to exercise zero mass)
    "point_masses": dict(m1=0.0, m2=1.3, l1=0.7, l2=0.4, lc1=0.7, lc2=0.4, I1=0.0, I2=0.0),
    "point_masses_both": dict(m1=2.0, m2=1.3, l1=0.7, l2=0.4, lc1=0.7, lc2=0.4, I1=0.0, I2=0.0),
    # uniform slender rods: lc = l/2, I = m l^2 / 12
    "uniform_rods": dict(m1=2.5, m2=1.5, l1=0.9, l2=0.6, lc1=0.45, lc2=0.3,
                         I1=2.5 * 0.9**2 / 12, I2=1.5 * 0.6**2 / 12),
}


@pytest.mark.parametrize("convention", ["modified", "standard"])
@pytest.mark.parametrize("arm", sorted(ARMS_2R))
def test_planar_2r_matches_spong_closed_form(convention, arm):
    params = ARMS_2R[arm]
    robot = planar_2r(convention, **params)
    for q, qd, qdd in states(2, seed=1):
        M, C, G = spong_2r(q, qd, **params)
        np.testing.assert_allclose(mass_matrix(robot, q), M, rtol=0, atol=TOL)
        np.testing.assert_allclose(gravity_vector(robot, q), G, rtol=0, atol=TOL)
        np.testing.assert_allclose(coriolis_times_qd(robot, q, qd), C @ qd, rtol=0, atol=TOL)
        # Spong's C is the Christoffel one, which is what Pinocchio's matrix should be too.
        np.testing.assert_allclose(coriolis_matrix(robot, q, qd), C, rtol=0, atol=TOL)
        tau = M @ qdd + C @ qd + G
        np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd), tau, rtol=0, atol=TOL)


@pytest.mark.parametrize("convention", ["modified", "standard"])
def test_planar_2r_with_offsets_and_z_shifts_is_spong_at_the_shifted_angles(convention):
    # Joint offsets only shift the angles; d_i slides links along the parallel joint axes,
    # which changes nothing in a planar arm's dynamics.
    params = ARMS_2R["uniform_rods"]
    offsets = np.array([0.35, -1.2])
    robot = planar_2r(convention, **params, offsets=tuple(offsets), shifts=(0.2, -0.3))
    for q, qd, qdd in states(2, seed=9):
        M, C, G = spong_2r(q + offsets, qd, **params)
        np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd), M @ qdd + C @ qd + G,
                                   rtol=0, atol=TOL)
        np.testing.assert_allclose(coriolis_matrix(robot, q, qd), C, rtol=0, atol=TOL)


@pytest.mark.parametrize("convention", ["modified", "standard"])
def test_planar_2r_frames_reach_the_textbook_tip(convention):
    params = ARMS_2R["uniform_rods"]
    robot = planar_2r(convention, **params)
    l1, l2 = params["l1"], params["l2"]
    tool = (0.0, 0.0, 0.0, 0.0) if convention == "standard" else (0.0, l2, 0.0, 0.0)
    q = np.array([0.4, -1.1])
    tip = [l1 * math.cos(q[0]) + l2 * math.cos(q.sum()),
           l1 * math.sin(q[0]) + l2 * math.sin(q.sum()), 0.0]
    np.testing.assert_allclose(tool_placement(robot, q, tool)[:3, 3], tip, rtol=0, atol=TOL)
    elbow = [l1 * math.cos(q[0]), l1 * math.sin(q[0]), 0.0]
    # Standard frame 1 sits at the elbow; modified frame 2 does.
    frame_at_elbow = link_placements(robot, q)[0 if convention == "standard" else 1]
    np.testing.assert_allclose(frame_at_elbow[:3, 3], elbow, rtol=0, atol=TOL)


# --- one prismatic joint --------------------------------------------------------------

def test_prismatic_joint_under_gravity_pushes_mass_along_its_axis():
    # Modified: alpha_0 tilts the axis, z_1 = RotX(alpha_0) z_0; a pure translation sees
    # only m (qdd - g . axis), whatever the CoM and inertia are.
    alpha0, mass = 0.7, 2.3
    gravity = (1.2, -3.4, -9.0)
    link = DHLink("prismatic", alpha0, 0.4, 0.15, 0.9, mass, (0.1, -0.2, 0.3),
                  diagonal(0.02, 0.03, 0.04))
    axis = rot_x(alpha0) @ np.array([0.0, 0.0, 1.0])
    modified = DHRobot("modified", (link,), gravity)
    # Standard: the joint moves along z_0 whatever alpha_1 and a_1 are.
    standard = DHRobot("standard", (link,), gravity)
    for robot, joint_axis in ((modified, axis), (standard, np.array([0.0, 0.0, 1.0]))):
        for q, qd, qdd in states(1, seed=2):
            expected = mass * (qdd[0] - np.dot(gravity, joint_axis))
            np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd), [expected],
                                       rtol=0, atol=TOL)
            np.testing.assert_allclose(mass_matrix(robot, q), [[mass]], rtol=0, atol=TOL)


def test_prismatic_tool_force_adds_its_axial_component():
    # The tool pushes on the environment with f (tool frame); with the tool rotated by
    # theta about z the axial component is still f_z, and the joint must supply it.
    mass, f, n = 1.7, np.array([0.3, -0.8, 2.5]), np.array([0.4, 0.1, -0.6])
    robot = DHRobot("modified", (DHLink("prismatic", 0.0, 0.0, 0.0, 0.0, mass),), (0.0, 0.0, -G0))
    for q, qd, qdd in states(1, seed=3):
        tau = inverse_dynamics(robot, q, qd, qdd, tool=(0.0, 0.0, 0.2, 0.8), f_ext_tool=(f, n))
        np.testing.assert_allclose(tau, [mass * (qdd[0] + G0) + f[2]], rtol=0, atol=TOL)


# --- pendulum with a joint offset -------------------------------------------------------

def test_pendulum_with_offset_modified():
    # CoM at l along x_1, x_1 at angle q + theta0 in the vertical x-y plane.
    m, l, theta0 = 1.4, 0.55, 0.6
    inertia = diagonal(0.011, 0.013, 0.017)
    link = DHLink("revolute", 0.0, 0.0, 0.25, theta0, m, (l, 0.0, 0.0), inertia)
    robot = DHRobot("modified", (link,), (0.0, -G0, 0.0))
    for q, qd, qdd in states(1, seed=4):
        expected = (m * l**2 + 0.017) * qdd[0] + m * G0 * l * math.cos(q[0] + theta0)
        np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd), [expected],
                                   rtol=0, atol=TOL)


def test_pendulum_with_offset_standard_twisted_link_frame():
    # Standard row (theta0, d, a = l, alpha = pi/2): frame 1 is at the bob, and RotX(pi/2)
    # turns y_1 into the joint axis z_0, so the inertia about the axis is I_yy of frame 1.
    m, l, theta0 = 1.4, 0.55, -0.9
    inertia = diagonal(0.011, 0.013, 0.017)
    link = DHLink("revolute", math.pi / 2, l, 0.3, theta0, m, (0.0, 0.0, 0.0), inertia)
    robot = DHRobot("standard", (link,), (0.0, -G0, 0.0))
    for q, qd, qdd in states(1, seed=5):
        expected = (m * l**2 + 0.013) * qdd[0] + m * G0 * l * math.cos(q[0] + theta0)
        np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd), [expected],
                                   rtol=0, atol=TOL)


# --- elbow arm in both conventions ----------------------------------------------------

def elbow_arm(convention, m1, m2, m3, d1, a2, a3):
    """Spong's elbow: a vertical column of height d1 turning about z_0, then two links of
    lengths a2, a3 in a vertical plane, all three uniform slender rods."""
    rod1, rod2, rod3 = (m * length**2 / 12 for m, length in ((m1, d1), (m2, a2), (m3, a3)))
    if convention == "standard":
        # Frame 1 at the top of the column with y_1 = z_0: the column hangs along -y_1.
        rows = [(math.pi / 2, 0.0, d1, (0.0, -d1 / 2, 0.0), diagonal(rod1, 0.0, rod1)),
                (0.0, a2, 0.0, (-a2 / 2, 0.0, 0.0), diagonal(0.0, rod2, rod2)),
                (0.0, a3, 0.0, (-a3 / 2, 0.0, 0.0), diagonal(0.0, rod3, rod3))]
    else:
        # Frame 1 at the top of the column with z_1 = z_0: the column hangs along -z_1.
        rows = [(0.0, 0.0, d1, (0.0, 0.0, -d1 / 2), diagonal(rod1, rod1, 0.0)),
                (math.pi / 2, 0.0, 0.0, (a2 / 2, 0.0, 0.0), diagonal(0.0, rod2, rod2)),
                (0.0, a2, 0.0, (a3 / 2, 0.0, 0.0), diagonal(0.0, rod3, rod3))]
    links = tuple(DHLink("revolute", alpha, a, d, 0.0, mass, com, inertia)
                  for (alpha, a, d, com, inertia), mass in zip(rows, (m1, m2, m3)))
    return DHRobot(convention, links, (0.0, 0.0, -G0))


def elbow_closed_form(q, m1, m2, m3, d1, a2, a3):
    """M and G of the rod elbow: links 2-3 are the planar 2R arm in a vertical plane; about
    the vertical axis a rod from radius r0 spanning dr has inertia m (r0^2 + r0 dr + dr^2/3)."""
    c2 = math.cos(q[1])
    c3, c23 = math.cos(q[2]), math.cos(q[1] + q[2])
    r0, dr = a2 * c2, a3 * c23
    m11 = m2 * (a2 * c2) ** 2 / 3 + m3 * (r0**2 + r0 * dr + dr**2 / 3)
    m22 = m2 * a2**2 / 3 + m3 * (a2**2 + a3**2 / 3 + a2 * a3 * c3)
    m23 = m3 * (a3**2 / 3 + a2 * a3 * c3 / 2)
    m33 = m3 * a3**2 / 3
    M = np.array([[m11, 0.0, 0.0], [0.0, m22, m23], [0.0, m23, m33]])
    G = G0 * np.array([0.0, m2 * a2 / 2 * c2 + m3 * (a2 * c2 + a3 / 2 * c23), m3 * a3 / 2 * c23])
    return M, G


def test_elbow_arm_standard_and_modified_agree_with_closed_form_and_each_other():
    params = dict(m1=3.0, m2=2.0, m3=1.2, d1=0.8, a2=0.6, a3=0.45)
    standard, modified = elbow_arm("standard", **params), elbow_arm("modified", **params)
    for q, qd, qdd in states(3, seed=6):
        M, G = elbow_closed_form(q, **params)
        for robot in (standard, modified):
            np.testing.assert_allclose(mass_matrix(robot, q), M, rtol=0, atol=TOL)
            np.testing.assert_allclose(gravity_vector(robot, q), G, rtol=0, atol=TOL)
        np.testing.assert_allclose(inverse_dynamics(standard, q, qd, qdd),
                                   inverse_dynamics(modified, q, qd, qdd), rtol=0, atol=TOL)
        np.testing.assert_allclose(coriolis_matrix(standard, q, qd),
                                   coriolis_matrix(modified, q, qd), rtol=0, atol=TOL)


def standard_to_modified(robot):
    """The same physical robot in modified DH: row i takes alpha, a of standard row i-1,
    modified frame i is standard frame i before its TransX(a_i) RotX(alpha_i), so a CoM p in
    standard frame i is (a_i, 0, 0) + RotX(alpha_i) p in modified frame i."""
    links, previous = [], (0.0, 0.0)
    for link in robot.links:
        rotation = rot_x(link.alpha)
        com = np.array([link.a, 0.0, 0.0]) + rotation @ np.asarray(link.com)
        inertia = rotation @ np.asarray(link.inertia) @ rotation.T
        links.append(DHLink(link.joint, previous[0], previous[1], link.d, link.theta, link.mass,
                            tuple(com), tuple(map(tuple, inertia))))
        previous = (link.alpha, link.a)
    return DHRobot("modified", tuple(links), robot.gravity), previous


@settings(max_examples=25, deadline=None)
@given(robot=dh_robots(max_joints=5, conventions=("standard",)), seed=st.integers(0, 2**16))
def test_random_standard_robot_equals_its_modified_rewrite(robot, seed):
    modified, (alpha_n, a_n) = standard_to_modified(robot)
    last_step = np.eye(4)
    last_step[:3, :3], last_step[0, 3] = rot_x(alpha_n), a_n
    q, qd, qdd = random_states(robot.n_joints, np.random.default_rng(seed))
    np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd),
                               inverse_dynamics(modified, q, qd, qdd), rtol=0, atol=1e-9)
    standard_frames = link_placements(robot, q)
    modified_frames = link_placements(modified, q)
    # Standard frame N is modified frame N followed by the last row's TransX RotX.
    np.testing.assert_allclose(standard_frames[-1], modified_frames[-1] @ last_step,
                               rtol=0, atol=1e-12)


# --- structure of C -----------------------------------------------------------------------

def christoffel_c(robot, q, qd, step=1e-6):
    """(dM/dt, Christoffel C) from central differences of M: dM/dt = sum_i dM/dq_i qd_i and
    C_kj = sum_i 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) qd_i."""
    n = robot.n_joints
    partial = np.empty((n, n, n))  # partial[i] = dM/dq_i
    for i in range(n):
        e = np.zeros(n)
        e[i] = step
        partial[i] = (mass_matrix(robot, q + e) - mass_matrix(robot, q - e)) / (2 * step)
    C = np.zeros((n, n))
    for k in range(n):
        for j in range(n):
            C[k, j] = sum(0.5 * (partial[i, k, j] + partial[j, k, i] - partial[k, i, j]) * qd[i]
                          for i in range(n))
    return np.einsum("ikj,i->kj", partial, qd), C


def assert_coriolis_structure(robot, q, qd):
    C = coriolis_matrix(robot, q, qd)
    np.testing.assert_allclose(C @ qd, coriolis_times_qd(robot, q, qd), rtol=0, atol=1e-9)
    M_dot, C_christoffel = christoffel_c(robot, q, qd)
    N = M_dot - 2 * C
    np.testing.assert_allclose(N + N.T, np.zeros_like(N), rtol=0, atol=1e-6)
    np.testing.assert_allclose(C, C_christoffel, rtol=0, atol=1e-6)


def test_elbow_coriolis_is_christoffel_and_skew():
    for convention in ("standard", "modified"):
        robot = elbow_arm(convention, m1=3.0, m2=2.0, m3=1.2, d1=0.8, a2=0.6, a3=0.45)
        for q, qd, _ in states(3, seed=7, count=3):
            assert_coriolis_structure(robot, q, qd)


@settings(max_examples=30, deadline=None)
@given(robot=dh_robots(max_joints=6), seed=st.integers(0, 2**16))
def test_random_robot_obeys_the_lagrange_form_and_coriolis_structure(robot, seed):
    q, qd, qdd = random_states(robot.n_joints, np.random.default_rng(seed))
    M, G = mass_matrix(robot, q), gravity_vector(robot, q)
    C = coriolis_matrix(robot, q, qd)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12)
    np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd), M @ qdd + C @ qd + G,
                               rtol=0, atol=1e-9)
    assert_coriolis_structure(robot, q, qd)


# --- tool wrench (Craig, statics: tau = J^T F) -----------------------------------------

@pytest.mark.parametrize("convention", ["modified", "standard"])
def test_2r_tip_force_gives_craig_static_torques(convention):
    # The tool, at the tip, turned by theta_t about z_2, pushes on the environment with
    # (fx, fy, fz) and moment (nx, ny, nz) in its own frame. In frame 2's axes the planar
    # force is (fx cos t - fy sin t, fx sin t + fy cos t) = (f2x, f2y), and Craig's statics give
    #   tau_1 = l1 (s2 f2x + c2 f2y) + l2 f2y + nz,   tau_2 = l2 f2y + nz;
    # fz, nx, ny act out of the plane and load no joint.
    rods = ARMS_2R["uniform_rods"]
    l1, l2, turn = rods["l1"], rods["l2"], 0.5
    a_tool = 0.0 if convention == "standard" else l2
    massless = planar_2r(convention, 0.0, 0.0, l1, l2, 0.0, 0.0, 0.0, 0.0)
    massive = planar_2r(convention, **rods)
    f, n = np.array([1.5, -2.0, 3.0]), np.array([0.7, -0.4, 0.25])
    f2x = f[0] * math.cos(turn) - f[1] * math.sin(turn)
    f2y = f[0] * math.sin(turn) + f[1] * math.cos(turn)
    tool = (0.0, a_tool, 0.1, turn)
    for q, qd, qdd in states(2, seed=8):
        s2, c2 = math.sin(q[1]), math.cos(q[1])
        statics = np.array([l1 * (s2 * f2x + c2 * f2y) + l2 * f2y + n[2], l2 * f2y + n[2]])
        zero = np.zeros(2)
        np.testing.assert_allclose(inverse_dynamics(massless, q, zero, zero, tool, (f, n)),
                                   statics, rtol=0, atol=TOL)
        with_load = inverse_dynamics(massive, q, qd, qdd, tool, (f, n))
        np.testing.assert_allclose(with_load - inverse_dynamics(massive, q, qd, qdd), statics,
                                   rtol=0, atol=TOL)


@settings(max_examples=25, deadline=None)
@given(robot=dh_robots(max_joints=5), seed=st.integers(0, 2**16),
       tool=dh_tools())
def test_tool_wrench_by_jacobian_equals_rnea_external_force(robot, tool, seed):
    # Second route: Pinocchio's RNEA with the reaction -(f, n) applied to the last body,
    # moved from the tool frame to the last joint frame.
    rng = np.random.default_rng(seed)
    q, qd, qdd = random_states(robot.n_joints, rng)
    f, n = rng.uniform(-5, 5, 3), rng.uniform(-5, 5, 3)
    model = build_model(robot, tool)
    data = model.createData()
    tool_frame = model.frames[model.getFrameId("tool")]
    fext = pin.StdVec_Force()
    for _ in range(model.njoints):
        fext.append(pin.Force.Zero())
    fext[tool_frame.parentJoint] = tool_frame.placement.act(pin.Force(-f, -n))
    by_fext = pin.rnea(model, data, q, qd, qdd, fext)
    np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd, tool, (f, n)), by_fext,
                               rtol=0, atol=1e-9)
    assert tool_jacobian(robot, q, tool).shape == (6, robot.n_joints)


def test_wrong_state_length_is_refused():
    robot = planar_2r("standard", **ARMS_2R["uniform_rods"])
    with pytest.raises(ValueError, match="q must have 2 entries"):
        mass_matrix(robot, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="joint must be one of"):
        DHLink("spherical", 0.0, 0.0, 0.0, 0.0)
