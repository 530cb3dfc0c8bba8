"""Layer 2: structural properties of the model, for every shipped robot."""

import casadi as ca
import numpy as np
import pytest
from helpers import SHIPPED, assert_allclose, random_state, shipped_model
from scipy.integrate import solve_ivp

from mixedctl.model.dynamics import build_dynamics

# The paper's 5R example (joints 1, 4 rigid; 2, 3, 5 elastic): 1 where the printed M_mixed
# has an entry, 0 where it prints 0. Order (q1, q4, q2, q3, q5, theta2, theta3, theta5).
PAPER_5R_PATTERN = np.array(
    [
        [1, 1, 1, 1, 1, 1, 1, 1],
        [1, 1, 1, 1, 1, 0, 0, 1],
        [1, 1, 1, 1, 1, 0, 1, 1],
        [1, 1, 1, 1, 1, 0, 0, 1],
        [1, 1, 1, 1, 1, 0, 0, 0],
        [1, 0, 0, 0, 0, 1, 0, 0],
        [1, 0, 1, 0, 0, 0, 1, 0],
        [1, 1, 1, 1, 0, 0, 0, 1],
    ]
)


def test_5r_zero_pattern(rng: np.random.Generator) -> None:
    model = shipped_model("5r_mixed.yaml")
    for _ in range(10):
        m = model.M_mixed_num(rng.uniform(-np.pi, np.pi, 5))
        assert np.array_equal((m != 0.0).astype(int), PAPER_5R_PATTERN)


@pytest.mark.parametrize("robot", SHIPPED)
def test_mass_matrix_spd(robot: str, rng: np.random.Generator) -> None:
    model = shipped_model(robot)
    for _ in range(30):
        q, _ = random_state(model, rng)
        m = model.M_mixed_num(q)
        assert_allclose(m, m.T, rtol=0.0, atol=1e-14)
        assert np.linalg.eigvalsh(m).min() > 0.0


@pytest.mark.parametrize("robot", SHIPPED)
def test_mdot_minus_2c_skew(robot: str, rng: np.random.Generator) -> None:
    """N = Bdot - 2C is skew-symmetric and c = C qd, with C from Christoffel symbols."""
    model = shipped_model(robot)
    q, qd = model.q, model.qd
    bdot = ca.reshape(ca.jtimes(ca.vec(model.B), q, qd), model.n_joints, model.n_joints)
    f = ca.Function("skew", [q, qd], [bdot - 2 * model.C, model.C @ qd, model.c])
    for _ in range(20):
        qv, qdv = random_state(model, rng)
        n_mat, c_from_matrix, c_vec = (np.asarray(v) for v in f(qv, qdv))
        scale = 1.0 + np.abs(n_mat).max()
        assert np.abs(n_mat + n_mat.T).max() <= 1e-12 * scale
        assert_allclose(c_from_matrix, c_vec, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("robot", SHIPPED)
def test_energy_conserved(robot: str, rng: np.random.Generator) -> None:
    """Zero torque, no gravity: kinetic plus elastic energy is constant (DOP853, rtol 1e-12)."""
    from dataclasses import replace

    desc = replace(shipped_model(robot).desc, gravity=(0.0, 0.0, 0.0))
    model = build_dynamics(desc)
    n, n_e = model.n_joints, model.n_elastic
    q0, qd0 = random_state(model, rng)
    theta0 = q0[list(desc.elastic_indices)] + rng.uniform(-0.01, 0.01, n_e)
    x0 = np.concatenate([q0, theta0, qd0, rng.uniform(-1, 1, n_e)])
    tau = np.zeros(n)
    sol = solve_ivp(
        lambda _t, x: model.x_dot_num(x, tau),
        (0.0, 0.5),
        x0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
        dense_output=False,
    )
    assert sol.success
    energy = np.array([float(model.f_energy(x)) for x in sol.y.T])
    assert np.abs(energy - energy[0]).max() <= 1e-9 * abs(energy[0])
    assert np.abs(sol.y[:, -1] - x0).max() > 1e-3  # the state really moved
