"""Link-side jets of the implicit equation (5) via Taylor arithmetic.

With ``M_qq`` the link block of the mixed inertia (joint order), ``T = 1/2 qd^T B(q) qd``
(``M_qq - B`` is constant) and ``h_E = -dT/dq_E + g_E``, the generalized force of Section 3.1 is

    f_E = d/dt (B~_E(q) qd) + h_E(q, qd) + K q_E,       B~_E = E-rows of M_qq,

and its ``k``-th derivative has a single term in ``q^[k+2]``: ``B~_E(q) q^[k+2]``; everything
else (``rest``) depends on lower orders.

``LinkJets`` (what the controller uses) takes ``f_E - K q_E`` as the E rows of the recursive
Newton-Euler inverse dynamics (``model/newton_euler.py``) at ``(q, qd, qdd)`` with the elastic
motors at rest (``thetad_E = thetadd_E = 0``: then the link rows are exactly
``d/dt dT/dqd - dT/dq`` of ``T``) plus the gravity ``g_E(q)`` of the potential, and carries
one Taylor graph of it order by order with ``qdd``'s newest coefficient left open until the
solve has found it. The UR5 mixed controller (chains of 8) takes 11,226 operations so, where
the Lagrangian jets made it 30,574.

``LagrangeLinkJets`` is the earlier construction, kept as the tests' reference: the jets of
``B~_E(q(t))`` (to order ``k+1``) and of ``h_E`` (to order ``k``) by the Leibniz rule, ``h_E``
by reverse differentiation of ``T``.
"""

from __future__ import annotations

import math
from dataclasses import replace

import casadi as ca

from ..model.dynamics import DynamicsModel
from ..model.inertial_values import InertialValues
from ..model.newton_euler import newton_euler
from .taylor import TaylorGraph

__all__ = ["LagrangeLinkJets", "LinkJets"]


class LinkJets:
    """Jets of ``f_E - K q_E`` along ``q(t)`` by Newton-Euler, advanced order by order.

    Coefficients are normalized (``x_k = x^[k] / k!``); ``q_coeffs[k]`` is ``Q[k]`` (N,).

    Args:
        model: the dynamic model.
    """

    def __init__(self, model: DynamicsModel) -> None:
        desc = model.desc
        n = model.n_joints
        self.el = list(desc.elastic_indices)
        self.n = n
        n_e = len(self.el)
        qdd = ca.SX.sym("qdd", n)
        # gravity from the potential's gradient, not as the base's upward acceleration: the
        # recursion then carries only the motion's (smaller) forces, and its rounding with
        # them. Measured in float on the 3R elbow's reference: the matched deflections 9.4e-10
        # rad off with gravity in the recursion, 5.0e-10 so (as the Lagrangian jets), and the
        # float deviation loop 1.9e-4 against 3.0e-5 rad; it costs the UR5 mixed 963 operations
        weightless = replace(desc, gravity=(0.0, 0.0, 0.0))
        links, _ = newton_euler(
            weightless,
            q=model.q,
            qd=model.qd,
            qdd=qdd,
            thetad=ca.SX.zeros(n_e, 1),
            thetadd=ca.SX.zeros(n_e, 1),
            values=InertialValues.nominal(desc),
        )
        f_e = ca.Function("f_E", [model.q, model.qd, qdd], ca.cse([(links + model.g)[self.el]]))
        self._graph = TaylorGraph(f_e)
        m_qq = model.M_hat[:n, :n]
        self._f_b = ca.Function("B_E", [model.q], ca.cse([m_qq[self.el, :]]))
        self._b: ca.SX | None = None
        self._rest: list[ca.SX] = []  # normalized coefficients of f_E at a zero Q[k+2]

    def _extend(self, q_coeffs: list[ca.SX], k: int) -> None:
        if self._b is None:
            self._b = self._f_b(q_coeffs[0])
        g = self._graph
        while len(self._rest) <= k:
            m = len(self._rest)
            if g.is_open:  # order m - 1's qdd coefficient: m (m + 1) Q[m + 1]
                g.close(m * (m + 1) * q_coeffs[m + 1])
            zeros = ca.SX.zeros(self.n)
            coeffs = [q_coeffs[m], (m + 1) * q_coeffs[m + 1], zeros]
            self._rest.append(g.advance(coeffs, open_input=2)[0])

    @property
    def B_E(self) -> ca.SX:
        """``B~_E(q)`` (N_e x N) (available after the first ``rest``)."""
        assert self._b is not None
        return self._b

    def rest(self, q_coeffs: list[ca.SX], k: int) -> ca.SX:
        """``f_E^[k] - K q_E^[k] - B~_E(q) q^[k+2]`` in derivative units (N_e).

        Args:
            q_coeffs: ``Q[0..k+1]`` at least (higher entries are not read). Successive calls
                must pass the same coefficients: a call of order ``k`` fixes ``Q[k+1]`` of
                the previous order's open term.
            k: the derivative order.
        """
        self._extend(q_coeffs, k)
        return math.factorial(k) * self._rest[k]


class LagrangeLinkJets:
    """Jets of ``B~_E(q(t))`` and ``h_E(q(t), qd(t))``, advanced order by order (reference).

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
