"""The Python backend: generated NumPy modules against Pinocchio, single states and batches."""

from __future__ import annotations

import math

import numpy as np
import pytest

from oracles.arms import E10, PUMA, TOLERANCE, check_against_oracle, e10_oracle, states
from oracles.pinocchio_dh import coriolis_matrix, gravity_vector, inverse_dynamics, mass_matrix
from robodyn.solvers.export.python import python_module


def test_generated_python_for_the_puma_560_matches_pinocchio_single_and_batched(tmp_path, exercise_model, import_module):
    path = tmp_path / "puma.py"
    path.write_text(python_module(exercise_model("robots/puma560.yaml")))
    puma = import_module(path)
    q, qd, qdd = states(6, 4)
    check_against_oracle((puma.tau, puma.M, puma.C, puma.G), PUMA, q, qd, qdd)
    # A batch gives the per-state answers stacked, shapes (B, N) and (B, N, N).
    tau, M, C, G = puma.tau(q, qd, qdd), puma.M(q), puma.C(q, qd), puma.G(q)
    assert tau.shape == (4, 6) and M.shape == (4, 6, 6) and C.shape == (4, 6, 6) and G.shape == (4, 6)
    for k in range(4):
        np.testing.assert_allclose(tau[k], inverse_dynamics(PUMA, q[k], qd[k], qdd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(M[k], mass_matrix(PUMA, q[k]), atol=TOLERANCE)
        np.testing.assert_allclose(C[k], coriolis_matrix(PUMA, q[k], qd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(G[k], gravity_vector(PUMA, q[k]), atol=TOLERANCE)


def test_generated_python_takes_free_parameters_as_keyword_arguments(tmp_path, exercise_model, import_module):
    model = exercise_model("unidad05/u05-e10.yaml")   # no values: every parameter is free
    path = tmp_path / "prr.py"
    path.write_text(python_module(model))
    prr = import_module(path)
    assert set(prr.PARAMETERS) == {p.name for p in model.parameters}
    params = {name: E10[name] for name in prr.PARAMETERS}
    q, qd, qdd = states(3, 3)
    functions = (lambda *a: prr.tau(*a, **params), lambda *a: prr.M(*a, **params),
                 lambda *a: prr.C(*a, **params), lambda *a: prr.G(*a, **params))
    check_against_oracle(functions, e10_oracle(E10), q, qd, qdd)
    with pytest.raises(TypeError):
        prr.tau(q[0], qd[0], qdd[0])   # parameters are required
    with pytest.raises(ValueError):
        prr.M(np.zeros(4), **params)   # wrong number of joints


def test_generated_python_batch_across_chunks_matches_single_states_and_pinocchio(tmp_path, exercise_model, import_module):
    # More states than one kernel chunk, angles near ±pi where tan(q/2) is large (cos and
    # sin come from the half-angle tangent): every state must still be Pinocchio's.
    path = tmp_path / "puma.py"
    path.write_text(python_module(exercise_model("robots/puma560.yaml")))
    puma = import_module(path)
    count = puma.CHUNK + 3
    q, qd, qdd = states(6, count, seed=17)
    q[-1] = [math.pi, -math.pi, math.pi - 1e-9, -math.pi + 1e-12, 3 * math.pi, 0.0]
    q[puma.CHUNK] = [1e-15, -1e-15, math.pi / 2, -math.pi / 2, 2 * math.pi, -3.0]
    tau, M = puma.tau(q, qd, qdd), puma.M(q)
    assert tau.shape == (count, 6) and M.shape == (count, 6, 6)
    for k in (0, puma.CHUNK - 1, puma.CHUNK, count - 1):
        np.testing.assert_allclose(tau[k], inverse_dynamics(PUMA, q[k], qd[k], qdd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(tau[k], puma.tau(q[k], qd[k], qdd[k]), atol=1e-12)
        np.testing.assert_allclose(M[k], mass_matrix(PUMA, q[k]), atol=TOLERANCE)
    # One configuration broadcast against a batch of velocities.
    G = puma.G(q[0])
    C = puma.C(q[0], qd[:3])
    assert C.shape == (3, 6, 6)
    np.testing.assert_allclose(C[2], coriolis_matrix(PUMA, q[0], qd[2]), atol=TOLERANCE)
    np.testing.assert_allclose(G, gravity_vector(PUMA, q[0]), atol=TOLERANCE)


def test_generated_python_single_state_plain_float_path_matches_pinocchio_and_the_batch(tmp_path, exercise_model, import_module):
    # One state (array, list or tuple, ints allowed) takes the plain-float path; the same
    # state inside a batch takes the NumPy path: both equal Pinocchio's.
    path = tmp_path / "puma.py"
    path.write_text(python_module(exercise_model("robots/puma560.yaml")))
    puma = import_module(path)
    q, qd, qdd = states(6, 3, seed=29)
    batch_tau, batch_M, batch_C = puma.tau(q, qd, qdd), puma.M(q), puma.C(q, qd)
    for k in range(3):
        for convert in (np.asarray, list, tuple):
            tau = puma.tau(convert(q[k]), convert(qd[k]), convert(qdd[k]))
            assert isinstance(tau, np.ndarray) and tau.shape == (6,)
            np.testing.assert_allclose(tau, inverse_dynamics(PUMA, q[k], qd[k], qdd[k]), atol=TOLERANCE)
            np.testing.assert_allclose(tau, batch_tau[k], atol=1e-12)
        M = puma.M(list(q[k]))
        assert M.shape == (6, 6)
        np.testing.assert_allclose(M, mass_matrix(PUMA, q[k]), atol=TOLERANCE)
        np.testing.assert_allclose(M, batch_M[k], atol=1e-12)
        np.testing.assert_allclose(puma.C(q[k], qd[k]), batch_C[k], atol=1e-12)
        np.testing.assert_allclose(puma.G(q[k]), gravity_vector(PUMA, q[k]), atol=TOLERANCE)
    np.testing.assert_allclose(puma.G([0, 1, 0, 0, 2, 0]), gravity_vector(PUMA, np.array([0., 1, 0, 0, 2, 0])),
                               atol=TOLERANCE)
    with pytest.raises(ValueError):
        puma.tau([0.0] * 5, [0.0] * 5, [0.0] * 5)   # a wrong length still raises on either path
    # math.sin(inf) raises where NumPy gives nan: such a state takes the NumPy path.
    with np.errstate(invalid="ignore"):
        assert np.isnan(puma.G([0, math.inf, 0, 0, 0, 0])).any()


def test_generated_python_single_state_with_free_parameters_scalar_and_array(tmp_path, exercise_model, import_module):
    # Number parameters take the plain-float path; an array parameter broadcasts (NumPy path).
    model = exercise_model("unidad05/u05-e10.yaml")
    path = tmp_path / "prr.py"
    path.write_text(python_module(model))
    prr = import_module(path)
    params = {name: E10[name] for name in prr.PARAMETERS}
    q, qd, qdd = states(3, 2, seed=5)
    oracle = e10_oracle(E10)
    np.testing.assert_allclose(prr.tau(q[0], qd[0], qdd[0], **params),
                               inverse_dynamics(oracle, q[0], qd[0], qdd[0]), atol=TOLERANCE)
    np.testing.assert_allclose(prr.M(q[1], **params), mass_matrix(oracle, q[1]), atol=TOLERANCE)
    doubled = dict(params, m3=np.array([params["m3"], 2 * params["m3"]]))
    G = prr.G(q, **doubled)
    assert G.shape == (2, 3)
    np.testing.assert_allclose(G[0], prr.G(q[0], **params), atol=1e-12)
    np.testing.assert_allclose(G[1], gravity_vector(e10_oracle(dict(E10, m3=2 * E10["m3"])), q[1]),
                               atol=TOLERANCE)
