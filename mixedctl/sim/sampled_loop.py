"""The sampled-data loop of the generated C, written once in Python with pluggable parts.

:func:`sensed_loop` performs the C loop's sensing (quantization, noise, torque sensors, the
filtered velocities or the estimator), its hold, delay, saturation and anti-windup, and the
compensator's exact update, in the C's operation order. What it calls is given: the
controller law and its predictor (the CasADi graphs in ``sampled.sampled_python``, the
compiled library's functions for MuJoCo), the true plant's step over one period (the
parametric plant's RK4, or MuJoCo) and the estimator's model step.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.bernstein import JetTable
from ..control.discrete import update_compensator
from ..model.description import RobotDescription
from ..model.parametric import PARAMETER_GROUPS
from ..sampled.inputs import LoopInputs, layout_of
from ..sampled.layout import LinkSource

__all__ = ["Law", "PlantStep", "rk4_periods", "sensed_loop"]

FloatArray = NDArray[np.float64]
_MASK = (1 << 64) - 1
# ``(tau, xi_dot) = law(y, xi, ref, gains)`` and ``X_dot = predictor(X, ref, gains)``
Law = Callable[[FloatArray, FloatArray, FloatArray, FloatArray], tuple[FloatArray, FloatArray]]
Predictor = Callable[[FloatArray, FloatArray, FloatArray], FloatArray]
# ``x_next = step(x, tau, k)``: the true plant over period ``k`` with ``tau`` held
PlantStep = Callable[[FloatArray, FloatArray, int], FloatArray]


class _Stream:
    """SplitMix64 and Box-Muller (both values of a pair, the cosine's first), as in the C."""

    def __init__(self, seed: int) -> None:
        self.state = seed & _MASK
        self.spare: float | None = None

    def _mix(self) -> int:
        self.state = (self.state + 0x9E3779B97F4A7C15) & _MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
        return z ^ (z >> 31)

    def gauss(self) -> float:
        if self.spare is not None:
            value, self.spare = self.spare, None
            return value
        u1 = ((self._mix() >> 11) + 0.5) * (1.0 / 9007199254740992.0)
        u2 = ((self._mix() >> 11) + 0.5) * (1.0 / 9007199254740992.0)
        r = math.sqrt(-2.0 * math.log(u1))
        self.spare = r * math.sin(6.283185307179586 * u2)
        return r * math.cos(6.283185307179586 * u2)

    def sense(self, v: float, res: float, sd: float) -> float:
        y = math.floor(v / res + 0.5) * res if res > 0 else v
        return y + sd * self.gauss() if sd > 0 else y


def rk4_periods(
    f_plant: Any, x: FloatArray, tau: FloatArray, p: FloatArray, period: float, n_sub: int
) -> FloatArray:
    """``n_sub`` RK4 steps of ``x_dot_p`` over ``period``, as the C (same operation order)."""
    h = period / n_sub
    for _ in range(n_sub):
        k1 = np.asarray(f_plant(x, tau, p), dtype=float).ravel()
        k2 = np.asarray(f_plant(x + h / 2 * k1, tau, p), dtype=float).ravel()
        k3 = np.asarray(f_plant(x + h / 2 * k2, tau, p), dtype=float).ravel()
        k4 = np.asarray(f_plant(x + h * k3, tau, p), dtype=float).ravel()
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


class _Jets:
    """The reference jets at ``k T`` (``shifted``: ``k T + ahead``), a block at a time.

    ``JetTable.jet`` works element by element, so row ``k`` of a block has the bits of a
    call at that one time; it saves the loop 2 ms per period on the UR5 (the call overhead).
    """

    BLOCK = 512

    def __init__(self, table: JetTable, *, period: float, ahead: float) -> None:
        self.table, self.period, self.ahead = table, period, ahead
        self.start = {False: -self.BLOCK - 1, True: -self.BLOCK - 1}
        self.block: dict[bool, FloatArray] = {}

    def at(self, k: int, *, shifted: bool = False) -> FloatArray:
        """The jet ``(N, L + 1)`` of period ``k``."""
        start = self.start[shifted]
        if not start <= k < start + self.BLOCK:
            times = np.array([j * self.period for j in range(k, k + self.BLOCK)], dtype=float)
            if shifted:  # the loop's t + ahead, in its order
                times = np.array([v + self.ahead for v in times], dtype=float)
            self.block[shifted], self.start[shifted] = self.table.jet(times), k
            start = k
        row: FloatArray = self.block[shifted][k - start]
        return row


def sensed_loop(
    loop: LoopInputs,
    *,
    law: Law,
    predictor: Predictor | None,
    windup: bool,
    chains: tuple[tuple[int, int], ...],
    chain_length: int,
    plant_step: PlantStep,
    model_step: Callable[[FloatArray, FloatArray], FloatArray],
    x0: FloatArray,
    p: FloatArray,
    seed: int,
    desc: RobotDescription,
    stop: Callable[[FloatArray], bool] | None = None,
    read_out: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray]:
    """The loop of the generated C with the given parts (the C's operation order).

    Args:
        loop: the run's shared inputs (``loop.kind`` is not read: ``law`` is the kind).
        law: the controller.
        predictor: the controller's closed loop (midpoint hold), or ``None``.
        windup: hold ``xi_j`` while torque ``j`` saturates (conditional integration).
        chains: the compensator's integrator chains.
        chain_length: ``L`` (the law reads ``L + 1`` columns of the reference jet).
        plant_step: the true plant over one period.
        model_step: the estimator's model over one period, ``x_hat_next = f(x_hat, tau)``.
        x0: initial plant state.
        p: the true plant's parameters (torque sensors read ``K (1 + dK)``).
        seed: noise seed.
        desc: the robot (its elastic joints and stiffnesses, for the torque sensors).
        stop: called with each new plant state; ``True`` ends the run there (a diverged
            plant): the arrays then stop at that state.
        read_out: ``(K, NREAD)``, where given: what the sensors read each period, as the C's
            ``read_out`` (``Layout.readings``; entries no sensor reads keep their values).

    Returns:
        The plant states (K+1, NX) and the applied torques (K, N).
    """
    elastic = list(desc.elastic_indices)
    stiffness = [float(desc.joints[i].stiffness or 0.0) for i in elastic]
    layout = layout_of(desc)
    st, reads = layout.unpack(loop.sc), layout.readings()
    gains, n_periods = loop.gains, loop.n_periods
    nx = x0.size
    n = gains.shape[0]
    n_pos = nx // 2
    ne = n_pos - n
    res = np.concatenate([st.res_q, st.res_theta])
    lim = st.tau_limit
    x_hat = np.zeros(nx)
    tau_a = np.zeros(n)  # the torque applied over the last period (the estimator's input)
    link_src = st.link_src
    stride, at = len(PARAMETER_GROUPS), PARAMETER_GROUPS.index("stiffness")
    tau_j, raw_j = np.zeros(ne), np.zeros(ne)
    period = st.T
    stream = _Stream(seed)
    x = np.array(x0, dtype=float)
    xi = np.array(loop.xi0, dtype=float)
    xs = np.zeros((n_periods + 1, nx))
    taus = np.zeros((n_periods, n))
    xs[0] = x
    vel, prev = np.zeros(n_pos), np.zeros(n_pos)
    tau_prev = np.zeros(n)
    ahead = (float(st.delay) + 0.5) * period
    jets = _Jets(loop.table, period=period, ahead=ahead)
    for k in range(n_periods):
        y = np.zeros(nx)
        for j in range(n_pos):
            if j < n and link_src and j in elastic:
                continue  # from the torque sensor or the motor below
            y[j] = stream.sense(x[j], res[j], st.sd_q if j < n else st.sd_theta)
        for c in range(ne if link_src else 0):
            i = elastic[c]
            if link_src == LinkSource.TORQUE:
                k_p = stiffness[c] * p[i * stride + at]
                raw = raw_j[c] = stream.sense(
                    k_p * (x[n + c] - x[i]) + st.tau_offset[c], st.tau_res, st.tau_sd
                )
                alpha = st.tau_alpha
                tau_j[c] = raw if k == 0 or not alpha > 0 else tau_j[c] + alpha * (raw - tau_j[c])
                y[i] = y[n + c] - tau_j[c] / stiffness[c]
            else:
                y[i] = y[n + c]
        if read_out is not None:  # the log, before any filter or estimator (as the C)
            for j in range(n):
                if not (link_src and j in elastic):
                    read_out[k, reads["q"] + j] = y[j]
            read_out[k, reads["theta"] : reads["theta"] + ne] = y[n:n_pos]
            if link_src == LinkSource.TORQUE:
                read_out[k, reads["tau_j"] : reads["tau_j"] + ne] = raw_j
        if st.estimator:
            if k == 0:
                x_hat = np.concatenate([y[:n_pos], np.zeros(n_pos)])
            else:
                x_hat = model_step(x_hat, tau_a)
                x_hat = x_hat + st.gain @ (y[:n_pos] - x_hat[:n_pos])
            y = x_hat.copy()
        for j in range(n_pos if not st.estimator else 0):
            if st.alpha > 0:
                vel[j] = (
                    x[n_pos + j]
                    if k == 0
                    else vel[j] + st.alpha * ((y[j] - prev[j]) / period - vel[j])
                )
                prev[j] = y[j]
                y[n_pos + j] = vel[j]
            else:
                sd = st.sd_qd if j < n else st.sd_thetad
                y[n_pos + j] = stream.sense(x[n_pos + j], 0.0, sd)
        ref = jets.at(k)
        y_c, xi_c = y, xi
        if st.midpoint and predictor is not None:
            big = np.concatenate([y, xi])
            big_dot = np.asarray(
                predictor(big, ref[:, : chain_length + 1], gains), dtype=float
            ).ravel()
            big = big + ahead * big_dot
            y_c, xi_c = big[:nx], big[nx:]
            ref = jets.at(k, shifted=True)
        ref = ref[:, : chain_length + 1]
        tau_c, xi_dot = (np.asarray(v, dtype=float).ravel() for v in law(y_c, xi_c, ref, gains))
        if windup:  # conditional integration, as the C
            xi_dot = np.where((tau_c > lim) | (tau_c < -lim), 0.0, xi_dot)
        xi = update_compensator(xi, xi_dot, chains, period=period, exact=st.exact)
        u = tau_prev if st.delay and k > 0 else tau_c
        tau_prev = tau_c
        tau_a = np.clip(u, -lim, lim)
        taus[k] = tau_a
        x = plant_step(x, tau_a, k)
        xs[k + 1] = x
        if stop is not None and stop(x):
            return xs[: k + 2], taus[: k + 1]
    return xs, taus
