"""Taylor arithmetic on SX graphs against nested differentiation of a polynomial path."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np


def test_jets_match_nested_derivatives(rng: np.random.Generator) -> None:
    from mixedctl.control.taylor import TaylorGraph

    x = ca.SX.sym("x", 2)
    expr = ca.vertcat(
        ca.sin(x[0]) * x[1] ** 2 / (1 + x[0] ** 2) - ca.cos(x[1]),
        ca.cos(x[0] * x[1]) + ca.sqrt(2 + x[1] ** 2) + 1 / (3 + x[0]),
    )
    f = ca.Function("f", [x], [expr])
    order = 6
    coeffs = rng.uniform(-0.5, 0.5, (order + 1, 2))
    t = ca.SX.sym("t")
    path = sum(ca.DM(coeffs[k]) * t**k for k in range(order + 1))
    derivs = [f(path)]
    for _ in range(order):
        derivs.append(ca.jacobian(derivs[-1], t))
    graph = TaylorGraph(f)
    for k in range(order + 1):
        got = np.asarray(ca.evalf(graph.advance([ca.DM(coeffs[k])])[0])).ravel()
        want = np.asarray(ca.Function("d", [t], [derivs[k]])(0.0)).ravel() / math.factorial(k)
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
    assert graph.order == order
