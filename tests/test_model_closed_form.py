"""Layer 1: the 2R model against the paper's closed-form expressions of Section 4."""

import numpy as np
from helpers import assert_allclose, shipped_model

M1, M2, L1, D1, D2, R, MM2, JM1, JM2 = 10.0, 5.0, 0.5, 0.25, 0.25, 0.05, 0.5, 0.5, 0.5
IZZ1 = M1 * L1**2 / 12 + M1 * R**2 / 4
IZZ2 = M2 * 0.5**2 / 12 + M2 * R**2 / 4


def paper_terms(q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Section 4: ``M_mixed`` in (q1, q2, theta2) and ``(n_R, n_E)``, with the ERRATA reading."""
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    b_rr = IZZ1 + IZZ2 + JM2 + M1 * D1**2 + M2 * D2**2 + (M2 + MM2) * L1**2 + 2 * M2 * D2 * L1 * c2
    b_re = IZZ2 + M2 * D2**2 + M2 * D2 * L1 * c2
    b_ee = IZZ2 + M2 * D2**2
    s_re = JM2
    m = np.array([[b_rr + JM1, b_re, s_re], [b_re, b_ee, 0.0], [s_re, 0.0, JM2]])
    n_r = -M2 * D2 * L1 * s2 * qd[1] * (2 * qd[0] + qd[1])
    n_e = M2 * D2 * L1 * s2 * qd[0] ** 2
    return m, np.array([n_r, n_e])


def test_2r_matches_paper(rng: np.random.Generator) -> None:
    model = shipped_model("2r_mixed.yaml")
    assert model.perm == (0, 1)
    for _ in range(50):
        q = rng.uniform(-np.pi, np.pi, 2)
        qd = rng.uniform(-3, 3, 2)
        m_ref, n_ref = paper_terms(q, qd)
        assert_allclose(model.M_mixed_num(q), m_ref, kind="closed_form", atol=1e-14)
        assert_allclose(model.n_num(q, qd, reordered=True), n_ref, kind="closed_form", atol=1e-14)


def test_2r_blocks(rng: np.random.Generator) -> None:
    """S, J, K blocks of eqs. (1)-(2): S_RE = J_m2 only, J = diag(J_m1, J_m2), K = diag(0, K2)."""
    model = shipped_model("2r_mixed.yaml")
    terms = model.terms_num(rng.uniform(-3, 3, 2), np.zeros(2))
    assert_allclose(terms["S"], [[0.0, JM2], [0.0, 0.0]], kind="closed_form")
    assert_allclose(terms["J"], np.diag([JM1, JM2]), kind="closed_form")
    assert_allclose(terms["K"], np.diag([0.0, 1000.0]), kind="closed_form")


def test_reordering_is_a_permutation(rng: np.random.Generator) -> None:
    """M_mixed (paper's coordinates) equals T^T M_hat T for the 5R arm (REERE)."""
    model = shipped_model("5r_mixed.yaml")
    assert model.perm == (0, 3, 1, 2, 4)
    q = rng.uniform(-3, 3, 5)
    order = [*model.perm, 5, 6, 7]
    m_hat = model.M_mixed_num(q, reordered=False)
    assert_allclose(model.M_mixed_num(q), m_hat[np.ix_(order, order)], kind="closed_form")
