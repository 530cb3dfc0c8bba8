"""A Kalman filter on the mixed model: the state the controllers need, from positions.

Why: the exact law and the joint feedback read the full state ``x = (q, theta, qd, thetad)``;
finite differences of quantized positions put ``res / T``-sized noise on the velocities (6e-3
rad/s for a 20-bit encoder at 1 kHz), which the exact law then pushes through its
``(K/B)^k``-sized gains. A model-based estimator predicts the state with the model itself and
corrects it with the measured positions only.

The filter (continuous-discrete, the gain of the steady state, as drives run it):

* predict over the period with the held torque ``tau_a`` the loop applied: the model's
  ``x_dot`` integrated by the same RK4 steps the simulator takes (``n_sub`` per period), so
  with the model as plant and exact measurements the prediction is the plant's step to
  rounding and the estimate stays on the true state;
* correct with the measured positions ``y = (q, theta)`` (link encoders, or ``theta - tau_J /
  K`` from the torque sensors, or motor encoders; ``C = [I 0]``):
  ``x_hat = x_pred + L (y - C x_pred)``.

``L`` (:func:`kalman_gain`) is the steady-state Kalman gain of the model linearized at rest at
``q0`` (holding its gravity torque) and discretized exactly over ``T`` (``Phi = expm(A T)``).
Process noise: an unmodeled generalized force on every coordinate, link and motor (a payload
loads the links, friction the motors), white, of spectral density ``sigma^2 T``
(``sigma = torque_noise`` [N m], its standard deviation averaged over a period), discretized
exactly by Van Loan's method, so ``Q`` has full rank. (A force held over each period, or one on
the motors alone, leaves the modes it does not excite to the model, uncorrected for seconds:
0.996-0.999 per period measured on the 2R; with the white force every error mode of the 2R
shrinks at least 3.7x per period.) Measurement noise: each channel's quantization
``res^2 / 12`` plus its noise variance, floored at ``(1e-9)^2`` so exact sensors still give a
finite gain. The linear error dynamics are ``e_k = (I - L C) Phi e_(k-1)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.dynamics import DynamicsModel

__all__ = ["KalmanDesign", "filter_riccati", "kalman_gain"]

FloatArray = NDArray[np.float64]
_R_FLOOR = 1e-18  # [rad^2]: (1e-9 rad)^2, the variance of an "exact" channel


@dataclass(frozen=True)
class KalmanDesign:
    """The filter's numbers (state and channels in the loop's order).

    Attributes:
        gain: ``L``, ``NX x NY`` (``NY = N + N_e`` positions).
        phi: ``Phi = expm(A T)`` of the linearization, ``NX x NX``.
        covariance: the a-priori steady-state covariance ``P`` solving the Riccati equation.
        q: process noise ``Q``; r: measurement noise ``R`` (diagonal, ``NY``).
    """

    gain: FloatArray
    phi: FloatArray
    covariance: FloatArray
    q: FloatArray
    r: FloatArray

    @property
    def error_dynamics(self) -> FloatArray:
        """``(I - L C) Phi``: the linearized estimation error's one-period map."""
        ny = self.gain.shape[1]
        c = np.eye(ny, self.phi.shape[0])
        out: FloatArray = (np.eye(self.phi.shape[0]) - self.gain @ c) @ self.phi
        return out


def _linearization(model: DynamicsModel, q0: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``A = d x_dot / d x`` at rest at ``q0`` (springs at equilibrium), and ``G``.

    ``G = [0; M_hat^-1]`` is the rate's response to a generalized force on every coordinate
    ``(q, theta)``.
    """
    n = model.desc.n_joints
    x = ca.SX.sym("x", model.n_state)
    tau = ca.SX.sym("tau", n)
    rate = model.f_x_dot(x, tau)
    jac = ca.Function("linearization", [x, tau], [ca.jacobian(rate, x), ca.jacobian(rate, tau)])
    grav = np.asarray(model.n_num(np.asarray(q0, dtype=float), np.zeros(n)), dtype=float).ravel()
    x0 = np.zeros(model.n_state)
    x0[:n] = q0
    for col, i in enumerate(model.desc.elastic_indices):  # theta = q + K^-1 g at rest
        x0[n + col] = q0[i] + grav[i] / float(model.desc.joints[i].stiffness or 1.0)
    a = np.asarray(jac(x0, grav)[0], dtype=float)
    n_pos = model.n_state // 2
    g = np.zeros((model.n_state, n_pos))
    g[n_pos:] = np.linalg.inv(model.M_mixed_num(np.asarray(q0, dtype=float), reordered=False))
    return a, g


def kalman_gain(
    model: DynamicsModel,
    *,
    q0: FloatArray,
    period: float,
    torque_noise: float,
    channel_variance: FloatArray,
) -> KalmanDesign:
    """The steady-state gain of the module docstring.

    Args:
        model: the controller's model.
        q0: configuration of the linearization [rad or m].
        period: controller period ``T`` [s].
        torque_noise: standard deviation of the unmodeled torque per joint per period [N m].
        channel_variance: each position channel's measurement variance ``(N + N_e)``
            [rad^2 or m^2].

    Raises:
        ValueError: a non-positive ``torque_noise`` or ``period``.
    """
    if not (torque_noise > 0 and period > 0):
        raise ValueError("torque_noise and period must be > 0")
    from scipy.linalg import expm  # here: only a run with the filter needs it

    a, g = _linearization(model, q0)
    nx = a.shape[0]
    # Van Loan: Phi and the exact discrete covariance of a white generalized force of
    # spectral density sigma^2 T (standard deviation sigma when averaged over a period)
    density = g @ (torque_noise**2 * period * np.eye(g.shape[1])) @ g.T
    big = np.zeros((2 * nx, 2 * nx))
    big[:nx, :nx], big[:nx, nx:], big[nx:, nx:] = -a, density, a.T
    e = expm(big * period)
    phi = e[nx:, nx:].T
    q = phi @ e[:nx, nx:]
    q = 0.5 * (q + q.T)
    r = np.maximum(np.asarray(channel_variance, dtype=float), _R_FLOOR)
    ny = r.size
    c = np.eye(ny, nx)
    p = filter_riccati(phi, c, q, r)
    gain = p @ c.T @ np.linalg.inv(c @ p @ c.T + np.diag(r))
    return KalmanDesign(gain=gain, phi=phi, covariance=p, q=q, r=r)


def filter_riccati(
    phi: FloatArray, c: FloatArray, q: FloatArray, r: FloatArray, *, max_iterations: int = 200
) -> FloatArray:
    """The a-priori covariance ``P = Phi P Phi' - Phi P C' (C P C' + R)^-1 C P Phi' + Q``.

    By the structure-preserving doubling algorithm (Chu, Fan, Lin, Wang 2004): each step
    doubles the horizon of the Riccati recursion, so it converges in tens of steps even when
    ``Q`` is tiny against ``R`` (a filter that trusts its model: ``torque_noise`` 1e-6 N m and
    below), where the QZ reordering of ``scipy.linalg.solve_discrete_are`` gives up.

    Raises:
        ValueError: no converged, stabilizing solution in double (the residual or the error
            dynamics' spectral radius named).
    """
    n = phi.shape[0]
    eye = np.eye(n)
    a, g, h = phi.T, c.T @ np.diag(1.0 / r) @ c, q
    for _ in range(max_iterations):
        w = eye + g @ h
        wa, wg = np.linalg.solve(w, a), np.linalg.solve(w, g)
        a, g, h_next = a @ wa, g + a @ wg @ a.T, h + a.T @ h @ wa
        done = np.linalg.norm(h_next - h) <= 1e-15 * np.linalg.norm(h_next)
        h = 0.5 * (h_next + h_next.T)
        if done:
            break
    residual = (
        phi @ h @ phi.T
        + q
        - h
        - phi @ h @ c.T @ np.linalg.solve(c @ h @ c.T + np.diag(r), c @ h @ phi.T)
    )
    relative = float(np.linalg.norm(residual)) / max(float(np.linalg.norm(h)), 1e-300)
    gain = h @ c.T @ np.linalg.inv(c @ h @ c.T + np.diag(r))
    radius = float(np.abs(np.linalg.eigvals((eye - gain @ c) @ phi)).max())
    if not (np.all(np.isfinite(h)) and relative < 1e-8 and radius < 1.0):
        raise ValueError(
            f"the Kalman filter's Riccati equation has no stabilizing solution in "
            f"double (relative residual {relative:.1e}, error dynamics' spectral "
            f"radius {radius:.12g})"
        )
    out: FloatArray = h
    return out
