"""Inversion-based feedforward with linear joint feedback (De Luca, ICRA 2000), and its gains.

The controller ``inverse`` is the exact model's inverse dynamics along the
reference plus a decentralized linear feedback that does not go through the model:

* feedforward: the matched state ``x_d(t) = (q_d, theta_d, qd_d, thetad_d)`` of the desired
  jet (``Controller.f_matched``: the plant state whose link jet is the reference) and the
  torque ``tau_d(t)`` that keeps the plant on it (the exact controller at ``x_d`` with
  ``v = q_d^[L]``, its feedback terms zero);
* feedback, per joint ``i``, on the measured state ``x`` and the integral ``xi_i`` of the
  link error::

      tau_i = tau_d,i + k_q e_q + d_q e_qd + k_I xi_i  [+ k_th e_th + d_th e_thd]  (elastic)
      xi_dot_i = e_q,i = q_d,i - q_i

  with ``e = x_d - x``. The feedback sees only deviations from the reference's own state,
  so quantization and noise enter through moderate, joint-level gains (not through the
  exact law's ``(K/B)^k``-sized ones), and the integral removes the slowly varying part of an
  unmodeled load (a payload's gravity and inertia torques on a slow move).

The gains are a pole placement on each joint's own linear model at the start configuration
(:func:`joint_gains`): for an elastic joint the two-mass system ``m qdd = K (theta - q)``,
``B thetadd = tau - K (theta - q)`` with the integral (5 states), for a rigid joint
``m qdd = tau`` with the integral (3 states). ``m`` is the link-side inertia ``B(q0)_ii``
(rigid joints: the rigid model's, rotors included), ``B`` the motor's ``I_m k_r^2``.
The rigid mode and the integral get the poles ``(p, p, 3 p)`` at the joint's mean pole ``p``
(:data:`INTEGRAL_RATIO`); the spring
mode is kept at its open-loop frequency ``w_s = sqrt(K (1/m + 1/B))`` and damped to
``zeta`` (the spring is not made softer than it is, which is what makes the exact law's
all-poles-at-``p`` placement sensitive to load: its static compliance is
``K / (m B p^4)`` against ``1 / (m p^2)`` here).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.linalg import count_operations
from .controller import Controller
from .joint_model import joint_inertias

__all__ = [
    "INLINE_OPS",
    "INTEGRAL_RATIO",
    "INVERSE_GAINS",
    "inverse_function",
    "inverse_gains",
    "inverse_predictor",
    "joint_gains",
]

FloatArray = NDArray[np.float64]

# columns of the inverse controller's gains
INVERSE_GAINS = ("k_q", "k_theta", "d_q", "d_theta", "k_i")
# the rigid mode and integral get the poles (p, p, 3 p): 1 does worse on every arm, 5 excites
# the 5R's couplings (the measured peak errors: docs/real_loop.md, the inverse controller)
INTEGRAL_RATIO = 3.0
# an inverse controller (or predictor) of at most this many operations is one SX graph, its
# calls inlined: the Monte Carlo lanes vectorize SX functions up to codegen's LANE_OPS (8,000),
# and a small graph costs the compiler little; a larger one stays an MX Function of calls
INLINE_OPS = 8000


def _ackermann(a: FloatArray, b: FloatArray, poles: list[complex]) -> FloatArray:
    """``F`` with ``eig(a - b F) = poles`` (single input; Ackermann's formula)."""
    n = a.shape[0]
    coeffs = np.real(np.poly(poles))
    ctrb = np.column_stack([np.linalg.matrix_power(a, k) @ b for k in range(n)])
    phi = sum(c * np.linalg.matrix_power(a, n - k) for k, c in enumerate(coeffs))
    last = np.zeros(n)
    last[-1] = 1.0
    out: FloatArray = last @ np.linalg.solve(ctrb, phi)
    return out


def joint_gains(
    *,
    link_inertia: float,
    motor_inertia: float | None,
    stiffness: float | None,
    pole: float,
    damping: float = 0.7,
    integral_ratio: float = INTEGRAL_RATIO,
) -> FloatArray:
    """One joint's ``(k_q, k_theta, d_q, d_theta, k_i)`` (module docstring).

    Args:
        link_inertia: ``m`` [kg m^2, or kg for a prismatic joint].
        motor_inertia: ``B = I_m k_r^2`` (elastic joints), ``None`` for a rigid joint.
        stiffness: ``K`` [N m/rad or N/m], ``None`` for a rigid joint.
        pole: the rigid mode's and the integral's pole [1/s], negative.
        damping: the spring mode's damping ratio.
        integral_ratio: the third pole of the rigid mode and integral is ``ratio * pole``.

    Returns:
        Gains [N m/rad, N m/rad, N m s/rad, N m s/rad, N m/(rad s)]; ``k_theta`` and
        ``d_theta`` are 0 for a rigid joint.
    """
    if not pole < 0:
        raise ValueError(f"pole must be negative, got {pole}")
    m = link_inertia
    slow: list[complex] = [pole, pole, integral_ratio * pole]
    if stiffness is None or motor_inertia is None:
        # deviation s = (z, q, qd) with z' = q - q_d, m qdd = u
        a = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
        f = _ackermann(a, np.array([0.0, 0.0, 1.0 / m]), slow)
        return np.array([f[1], 0.0, f[2], 0.0, f[0]])
    k, b = stiffness, motor_inertia
    w_s = float(np.sqrt(k * (1.0 / m + 1.0 / b)))
    pair = w_s * np.exp(1j * (np.pi - np.arccos(damping)))
    # deviation s = (z, q, theta, qd, thetad)
    a = np.zeros((5, 5))
    a[0, 1] = a[1, 3] = a[2, 4] = 1.0
    a[3, 1], a[3, 2], a[4, 1], a[4, 2] = -k / m, k / m, k / b, -k / b
    f = _ackermann(a, np.array([0.0, 0.0, 0.0, 0.0, 1.0 / b]), [*slow, pair, np.conj(pair)])
    return np.array([f[1], f[2], f[3], f[4], f[0]])


def inverse_gains(
    controller: Controller, poles: FloatArray, *, q0: FloatArray, damping: float = 0.7
) -> FloatArray:
    """The inverse controller's gains ``N x 5`` (:data:`INVERSE_GAINS`) at ``q0``.

    Each joint's pole is the mean of its row of the exact controller's ``poles``.
    """
    model = controller.model
    m, motor = joint_inertias(model, q0)
    rows = []
    for i, joint in enumerate(model.desc.joints):
        rows.append(
            joint_gains(
                link_inertia=float(m[i]),
                motor_inertia=float(motor[i]) if joint.elastic else None,
                stiffness=joint.stiffness if joint.elastic else None,
                pole=float(np.mean(poles[i]).real),
                damping=damping,
            )
        )
    return np.array(rows)


def inverse_function(controller: Controller) -> ca.Function:
    """``(tau, xi_dot) = <robot>_inverse_controller(x, xi, ref, gains)`` (module docstring).

    ``x`` the measured plant state ``(q, theta, qd, thetad)``, ``xi`` the integrals of the
    link errors (N) [rad s], ``ref`` the exact controller's jet ``N x (L + 1)``, ``gains``
    ``N x 5``.

    A Function of calls of ``Controller.f_matched`` and ``Controller.f_controller`` (with zero
    gains) rather than a copy of them, unless small (:func:`_inlined`): in the generated C a
    large one is a few calls into the controller's own part. What it buys: the 7-joint planar
    arm's sampled part held 101,630 operations, 44,041 of them this controller and 46,061 its
    predictor, none on the rollout's path, and compiled at -O0; now 11,528, at -O2.
    """
    model, length = controller.model, controller.chain_length
    desc = model.desc
    n, el = desc.n_joints, list(desc.elastic_indices)
    ne = len(el)
    x = ca.MX.sym("x", model.n_state)
    xi = ca.MX.sym("xi", n)
    ref = ca.MX.sym("ref", n, length + 1)
    gains = ca.MX.sym("gains", n, len(INVERSE_GAINS))
    x_d, xi_d = controller.f_matched(ref[:, :length])
    # at the matched state the link jet is the reference, so with zero gains the law's
    # torque is the inverse dynamics along it
    tau_d = controller.f_controller(x_d, xi_d, ref, ca.MX.zeros(n, length))[0]
    e = x_d - x
    e_q, e_th, e_qd, e_thd = e[:n], e[n : n + ne], e[n + ne : 2 * n + ne], e[2 * n + ne :]
    # per joint, in this order: tau_d + k_q e_q + d_q e_qd + k_I xi [+ (k_th e_th + d_th e_thd)]
    tau = tau_d + gains[:, 0] * e_q + gains[:, 2] * e_qd + gains[:, 4] * xi
    if ne:
        tau[el] = tau[el] + (gains[el, 1] * e_th + gains[el, 3] * e_thd)
    return _inlined(
        ca.Function(
            f"{desc.name}_inverse_controller",
            [x, xi, ref, gains],
            [tau, e_q],
            ["x", "xi", "ref", "gains"],
            ["tau", "xi_dot"],
        )
    )


def inverse_predictor(controller: Controller, f: ca.Function) -> ca.Function:
    """``(X_dot, tau) = closed_loop(X, ref, gains)`` of ``f`` on the nominal plant.

    ``X = (x, xi)``; the midpoint hold (``sim/sampled.py``) predicts with it. Calls ``f`` and
    the model's ``x_dot`` (MX, like ``f``).
    """
    model = controller.model
    n = model.desc.n_joints
    big = ca.MX.sym("X", model.n_state + n)
    ref = ca.MX.sym("ref", f.sparsity_in(2))
    gains = ca.MX.sym("gains", f.sparsity_in(3))
    x, xi = big[: model.n_state], big[model.n_state :]
    tau, xi_dot = f(x, xi, ref, gains)
    out = ca.vertcat(model.f_x_dot(x, tau), xi_dot)
    return _inlined(
        ca.Function(
            f"{model.desc.name}_inverse_closed_loop",
            [big, ref, gains],
            [out, tau],
            ["X", "ref", "gains"],
            ["X_dot", "tau"],
        )
    )


def _inlined(f: ca.Function) -> ca.Function:
    """``f`` (MX, of calls) as one SX graph, if its calls hold at most ``INLINE_OPS``.

    Common subexpressions merged; a larger ``f`` is returned as it is.

    The SX graph is CasADi's expansion, which simplifies as it goes (``(a + b) - a`` is
    ``b``, ``0 * e`` vanishes): it takes the spring deflection of the matched state as the
    matched state computed it, where the calls read the motor position rounded (as a plant's
    state is). The two differ by the spring torque of about one unit in the last place of
    the motor position (``K eps |theta|``: UR5 4.2e-12 N m, long-double reference 2e-14 for
    the graph); every path of one build (the sampled loop, its lanes, the Python mirror)
    uses the same form (``tests/test_inverse_forms.py``).
    """
    if sum(count_operations(g) for g in f.find_functions()) > INLINE_OPS:
        return f
    sx = f.expand()
    inputs = sx.sx_in()
    return ca.Function(f.name(), inputs, ca.cse(sx.call(inputs)), f.name_in(), f.name_out())
