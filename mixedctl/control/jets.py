"""Link-side jets of the implicit equation (5) via Taylor arithmetic and the Leibniz rule.

With ``M_qq`` the link block of the mixed inertia (joint order), ``T = 1/2 qd^T B(q) qd``
(``M_qq - B`` is constant) and ``h_E = -dT/dq_E + g_E``, the generalized force of Section 3.1 is

    f_E = d/dt (B~_E(q) qd) + h_E(q, qd) + K q_E,       B~_E = E-rows of M_qq,

so its ``k``-th derivative needs the jets of ``B~_E(q(t))`` (to order ``k+1``) and of
``h_E`` (to order ``k``) only: no jets of the Coriolis terms. Its single term in
``q^[k+2]`` is ``B~_E(q) q^[k+2]``; everything else (``rest``) depends on lower orders.
"""

from __future__ import annotations

import math

import casadi as ca

from ..model.dynamics import DynamicsModel
from .taylor import TaylorGraph

__all__ = ["LinkJets"]


class LinkJets:
    """Jets of ``B~_E(q(t))`` and ``h_E(q(t), qd(t))``, advanced order by order.

    Coefficients are normalized (``x_k = x^[k] / k!``); ``q_coeffs[k]`` is ``Q[k]`` (N,).

    Args:
        model: the dynamic model.
    """

    def __init__(self, model: DynamicsModel) -> None:
        n = model.n_joints
        self.el = list(model.desc.elastic_indices)
        self.n = n
        m_qq = model.M_hat[:n, :n]
        h_e = -ca.gradient(model.T_link, model.q)[self.el] + model.g[self.el]
        self._graph_b = TaylorGraph(ca.Function("B_E", [model.q], ca.cse([m_qq[self.el, :]])))
        self._graph_h = TaylorGraph(ca.Function("h_E", [model.q, model.qd], ca.cse([h_e])))
        self.b: list[ca.SX] = []  # coefficients of B~_E (N_e x N)
        self.h: list[ca.SX] = []  # coefficients of h_E (N_e)

    def _extend(self, q_coeffs: list[ca.SX], k: int) -> None:
        while len(self.b) <= k + 1:
            m = len(self.b)
            self.b.append(self._graph_b.advance([q_coeffs[m]])[0])
        while len(self.h) <= k:
            m = len(self.h)
            self.h.append(self._graph_h.advance([q_coeffs[m], (m + 1) * q_coeffs[m + 1]])[0])

    @property
    def B_E(self) -> ca.SX:
        """``B~_E(q)`` (N_e x N), order 0 (available after the first ``rest``)."""
        return self.b[0]

    def rest(self, q_coeffs: list[ca.SX], k: int) -> ca.SX:
        """``f_E^[k] - K q_E^[k] - B~_E(q) q^[k+2]`` in derivative units (N_e).

        Args:
            q_coeffs: ``Q[0..k+1]`` at least (higher entries are not read).
            k: the derivative order.
        """
        self._extend(q_coeffs, k)
        total = ca.SX.zeros(len(self.el))
        for j in range(1, k + 2):
            m = k + 1 - j  # coefficient of qd(t): (m + 1) Q[m + 1]
            total = total + ca.mtimes(self.b[j], (m + 1) * q_coeffs[m + 1])
        return math.factorial(k) * ((k + 1) * total + self.h[k])
