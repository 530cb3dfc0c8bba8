"""Newton-Euler link jets against the Lagrangian ones, and Taylor orders left open.

``LinkJets`` (the controller's) carries one Taylor graph of the Newton-Euler ``f_E - K q_E``
with ``qdd``'s newest coefficient open; ``LagrangeLinkJets`` (the earlier construction) is
the reference: jets of ``B~_E`` and of ``h_E = -dT/dq_E + g_E`` by the Leibniz rule.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from helpers import shipped_model
from test_newton_euler import DESCRIPTIONS

import mixedctl.control.controller as controller_module
from mixedctl.control.controller import build_controller
from mixedctl.control.jets import LagrangeLinkJets, LinkJets
from mixedctl.control.taylor import TaylorGraph
from mixedctl.model.description import RobotDescription
from mixedctl.model.dynamics import build_dynamics


def _graph() -> tuple[ca.Function, int]:
    """A function of ``x`` (nonlinear) and ``y`` (affine at order 0), and its open input."""
    x, y = ca.SX.sym("x", 2), ca.SX.sym("y", 2)
    out = ca.vertcat(
        ca.sin(x[0]) * y[0] + x[1] ** 2 * y[1] / (2 + ca.cos(x[1])),
        ca.sqrt(3 + x[0] ** 2) * (y[0] - 2 * y[1]) + 1 / (4 + x[1]) + y[1] / (1 + x[0] ** 2),
    )
    return ca.Function("f", [x, y], [out]), 1


def test_an_open_order_closed_equals_the_plain_order(rng: np.random.Generator) -> None:
    f, open_input = _graph()
    order = 6
    xs = rng.uniform(-0.5, 0.5, (order + 1, 2))
    ys = rng.uniform(-0.5, 0.5, (order + 1, 2))
    plain, opened = TaylorGraph(f), TaylorGraph(f)
    for k in range(order + 1):
        want = np.asarray(ca.evalf(plain.advance([ca.DM(xs[k]), ca.DM(ys[k])])[0])).ravel()
        at_zero = opened.advance([ca.DM(xs[k]), ca.DM(np.nan * ys[k])], open_input=open_input)
        assert opened.is_open
        # the open coefficient is not read; at zero it is the plain order without y_k
        zero_y = TaylorGraph(f)
        for m in range(k):
            zero_y.advance([ca.DM(xs[m]), ca.DM(ys[m])])
        rest = zero_y.advance([ca.DM(xs[k]), ca.DM(np.zeros(2))])[0]
        got_rest = np.asarray(ca.evalf(at_zero[0])).ravel()
        np.testing.assert_allclose(got_rest, np.asarray(ca.evalf(rest)).ravel(), rtol=1e-13,
                                   atol=1e-14)  # fmt: skip
        got = np.asarray(ca.evalf(opened.close(ca.DM(ys[k]))[0])).ravel()
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-14)
        assert not opened.is_open


def test_a_nonlinear_input_opens_only_after_order_zero(rng: np.random.Generator) -> None:
    """Above order 0 every coefficient is affine in the input's newest one, whatever the op."""
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    f = ca.Function("g", [x, y], [ca.sin(y) * y / (2 + x * y) + ca.sqrt(2 + y**2) * ca.cos(x)])
    with pytest.raises(ValueError, match="not affine in input 1"):
        TaylorGraph(f).advance([ca.DM(0.1), ca.DM(0.0)], open_input=1)
    coeffs = rng.uniform(-0.5, 0.5, (6, 2))
    plain, opened = TaylorGraph(f), TaylorGraph(f)
    for k in range(6):
        want = float(ca.evalf(plain.advance([ca.DM(coeffs[k, 0]), ca.DM(coeffs[k, 1])])[0]))
        if k == 0:
            opened.advance([ca.DM(coeffs[k, 0]), ca.DM(coeffs[k, 1])])
            continue
        opened.advance([ca.DM(coeffs[k, 0]), ca.DM(0.0)], open_input=1)
        got = float(ca.evalf(opened.close(ca.DM(coeffs[k, 1]))[0]))
        assert abs(got - want) <= 1e-13 * max(1.0, abs(want)), k


def test_an_open_order_must_be_closed_before_the_next() -> None:
    f, open_input = _graph()
    g = TaylorGraph(f)
    with pytest.raises(ValueError, match="no order is open"):
        g.close(ca.DM.zeros(2))
    g.advance([ca.DM.zeros(2), ca.DM.zeros(2)], open_input=open_input)
    with pytest.raises(ValueError, match="close the open order"):
        g.advance([ca.DM.zeros(2), ca.DM.zeros(2)])


_ELASTIC = [(label, d) for label, d in DESCRIPTIONS if d.elastic_indices]


@pytest.mark.parametrize(("label", "desc"), _ELASTIC, ids=[d[0] for d in _ELASTIC])
def test_newton_euler_jets_are_the_lagrangian_jets(label: str, desc: RobotDescription) -> None:
    """``rest`` at orders 0..6 and ``B~_E`` at random jets, both constructions, 1e-12."""
    model = build_dynamics(desc)
    n, order = model.n_joints, 6
    q_sym = [ca.SX.sym(f"Q{k}", n) for k in range(order + 2)]
    forms = []
    for cls in (LinkJets, LagrangeLinkJets):
        jets = cls(model)
        rests = [jets.rest(q_sym, k) for k in range(order + 1)]
        forms.append(ca.Function(cls.__name__, q_sym, [ca.vertcat(*rests), ca.vec(jets.B_E)]))
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(8):
        args = [rng.uniform(-1.5, 1.5, n) / (k + 1) for k in range(order + 2)]
        for a, b in zip(*(f(*args) for f in forms), strict=True):
            a, b = np.asarray(a).ravel(), np.asarray(b).ravel()
            worst = max(worst, float(np.abs(a - b).max()) / max(1.0, float(np.abs(b).max())))
    assert worst < 1e-12, (label, worst)


@pytest.mark.parametrize("robot", ["2r_mixed.yaml", "5r_mixed.yaml", "scara_prismatic.yaml",
                                   "ur5_mixed.yaml"])  # fmt: skip
def test_the_controller_is_the_same_with_either_jets(
    robot: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Torques, compensator rates, link jets and matched starts of the two constructions."""
    model = shipped_model(robot)
    new = build_controller(model)
    monkeypatch.setattr(controller_module, "LinkJets", LagrangeLinkJets)
    old = build_controller(model)
    assert new.operations < old.operations or robot == "scara_prismatic.yaml"
    rng = np.random.default_rng(3)
    n, length = model.n_joints, new.chain_length
    worst = 0.0
    for _ in range(10):
        x = rng.uniform(-1, 1, model.n_state)
        xi = rng.uniform(-1, 1, new.layout.dim)
        ref, gains = rng.uniform(-1, 1, (n, length + 1)), rng.uniform(-1, 1, (n, length))
        jet = rng.uniform(-1, 1, (n, length))
        pairs = [(new.f_controller(x, xi, ref, gains), old.f_controller(x, xi, ref, gains)),
                 ((new.f_jet(x, xi),), (old.f_jet(x, xi),)),
                 (new.f_matched(jet), old.f_matched(jet))]  # fmt: skip
        for got, want in pairs:
            for a, b in zip(got, want, strict=True):
                a, b = np.asarray(a).ravel(), np.asarray(b).ravel()
                worst = max(worst, float(np.abs(a - b).max()) / max(1.0, float(np.abs(b).max())))
    assert worst < 1e-12, worst
