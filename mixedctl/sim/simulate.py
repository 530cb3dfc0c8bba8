"""Closed-loop simulation of the full plant under the controller (fixed-step RK4).

This module holds the Python reference loop: each step calls one CasADi Function that runs
the four RK4 stages of plant plus compensator. The compiled rollout of ``runtime`` runs the
same step in C.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..control.controller import Controller
from ..control.coordinates import loop_state, plant_state
from ..control.decoupling import SINGULAR_RATIO, coupled_row_sets
from ..control.rk4 import compensated_add, rk4_increment_function
from ..control.trajectory import Reference
from ..errors import NumericalFaultError
from ..model.dynamics import DynamicsModel

__all__ = [
    "SimulationResult",
    "at_rest_state",
    "matched_state",
    "rest_state",
    "result_from_states",
    "simulate_reference",
    "singular_message",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SimulationResult:
    """Arrays of one closed-loop run; row ``k`` is time ``t[k]``.

    Attributes:
        t: times (K+1,) [s].
        x: plant states ``(q, theta, qd, thetad)`` (K+1, 2(N+N_e)).
        xi: compensator states (K+1, P).
        tau: torques at ``t[k]`` (K+1, N) [N m or N], joint order.
        q_des: desired link coordinates (K+1, N).
        deflection: ``q_E - theta`` over the elastic joints (K+1, N_e) [rad or m].
        wall_s: wall time of the integration loop [s].
    """

    t: FloatArray
    x: FloatArray
    xi: FloatArray
    tau: FloatArray
    q_des: FloatArray
    deflection: FloatArray
    wall_s: float

    @property
    def q(self) -> FloatArray:
        """Link coordinates (K+1, N)."""
        return self.x[:, : self.q_des.shape[1]]

    @property
    def error(self) -> FloatArray:
        """Tracking error ``q_d - q`` (K+1, N)."""
        return self.q_des - self.q


def at_rest_state(controller: Controller, q0: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The paper's start: at rest at ``q0``, motors at spring equilibrium, compensator zero.

    With gravity the springs hold the links: ``theta = q_E + K^{-1} g_E(q0)``.
    """
    return rest_state(controller.model, q0), np.zeros(controller.layout.dim)


def rest_state(model: DynamicsModel, q0: FloatArray) -> FloatArray:
    """The plant state of :func:`at_rest_state` (no controller needed)."""
    q0 = np.asarray(q0, dtype=float)
    el = list(model.desc.elastic_indices)
    g = model.terms_num(q0, np.zeros(model.n_joints))["g"]
    k = np.array([model.desc.joints[i].stiffness or 0.0 for i in el])
    theta = q0[el] + g[el] / k if el else np.zeros(0)
    x0: FloatArray = np.concatenate([q0, theta, np.zeros(model.n_joints), np.zeros(len(el))])
    return x0


def matched_state(
    controller: Controller, reference: Reference, t0: float = 0.0
) -> tuple[FloatArray, FloatArray]:
    """Plant and compensator state whose link jet equals the desired jet at ``t0``."""
    jet = reference.jet(t0, controller.chain_length - 1)
    x0, xi0 = controller.f_matched(jet)
    return np.asarray(x0, dtype=float).ravel(), np.asarray(xi0, dtype=float).ravel()


def simulate_reference(
    controller: Controller,
    reference: Reference,
    gains: FloatArray,
    *,
    x0: FloatArray,
    xi0: FloatArray,
    step: float,
    t_final: float,
) -> SimulationResult:
    """Python reference loop: RK4 of plant plus compensator, one CasADi call per step.

    Args:
        controller: the controller.
        reference: desired trajectory.
        gains: ``(N, L)`` coefficients ``k_{i,j}``.
        x0: initial plant state.
        xi0: initial compensator state.
        step: RK4 step ``h`` [s].
        t_final: final time [s] (rounded to a whole number of steps).

    Returns:
        The arrays of the run.
    """
    model = controller.model
    n, length = model.n_joints, controller.chain_length
    steps = round(t_final / step)
    t: FloatArray = np.arange(steps + 1, dtype=float) * step
    table = reference.table(length)
    jets = table.jet(t)
    half = table.jet(np.asarray(t[:-1] + step / 2, dtype=float))
    f_step = rk4_increment_function(controller)
    big_x = np.zeros((steps + 1, controller.n_state))
    tau = np.zeros((steps + 1, n))
    big_x[0] = loop_state(controller, x0, xi0)
    carry = np.zeros(controller.n_state)  # what the state's sums rounded away (Kahan)
    guard = _SingularGuard(controller, big_x[0], step)
    start = time.perf_counter()
    for k in range(steps):
        dx, tau_k = f_step(big_x[k], jets[k], half[k], jets[k + 1], gains, step)
        big_x[k + 1], carry = compensated_add(big_x[k], carry, np.asarray(dx).ravel())
        tau[k] = np.asarray(tau_k).ravel()
        guard.check(big_x[k + 1], k + 1)
    _, tau_last = controller.f_closed_loop(big_x[-1], jets[-1], gains)
    tau[-1] = np.asarray(tau_last).ravel()
    wall = time.perf_counter() - start
    return result_from_states(controller, t, big_x, tau, jets[:, :, 0], wall)


def result_from_states(
    controller: Controller,
    t: FloatArray,
    big_x: FloatArray,
    tau: FloatArray,
    q_des: FloatArray,
    wall: float,
) -> SimulationResult:
    """Split closed-loop states ``X = (x, xi)`` into a ``SimulationResult``.

    ``X``'s plant part is in ``controller.loop_coordinates``; the result holds plant states
    ``x = (q, theta, qd, thetad)``.
    """
    model = controller.model
    n, n_e = model.n_joints, model.n_elastic
    x = plant_state(controller, big_x)
    el = list(model.desc.elastic_indices)
    deflection = x[:, el] - x[:, n : n + n_e]
    return SimulationResult(
        t=t,
        x=x,
        xi=big_x[:, model.n_state :],
        tau=tau,
        q_des=q_des,
        deflection=deflection,
        wall_s=wall,
    )


class _SingularGuard:
    """Stops a run where a ratio ``rho_k = det A_k / det B_EE`` reaches 0 (``decoupling.py``).

    A ratio must keep its initial sign and stay above :data:`SINGULAR_RATIO` in magnitude
    (a sign change between two steps is a crossing); the compiled rollout checks the same.
    """

    def __init__(self, controller: Controller, big_x0: FloatArray, step: float) -> None:
        self.controller, self.step = controller, step
        self.f = controller.f_decoupling
        self.sign: FloatArray | None = None
        if self.f is not None:
            self.sign = np.where(self._rho(big_x0) < 0, -1.0, 1.0)
        self.check(big_x0, 0)

    def _rho(self, big_x: FloatArray) -> FloatArray:
        assert self.f is not None
        n = self.controller.model.n_joints
        return np.asarray(self.f(big_x[:n]), dtype=float).ravel()

    def check(self, big_x: FloatArray, k: int) -> None:
        if self.f is None or self.sign is None:
            return
        bad = np.flatnonzero(~(self._rho(big_x) * self.sign > SINGULAR_RATIO))
        if bad.size:
            raise NumericalFaultError(
                singular_message(self.controller, k, self.step, big_x, int(bad[0]))
            )


def singular_message(
    controller: Controller, k: int, step: float, big_x: FloatArray | None, index: int
) -> str:
    """One line: when, which ``rho_k`` and its value at the state where the run stopped."""
    desc = controller.model.desc
    el = desc.elastic_indices
    rows = coupled_row_sets(controller.structure)[index]
    joints = ", ".join(desc.joints[el[i]].name for i in rows)
    value = ""
    if big_x is not None and controller.f_decoupling is not None:
        rho = np.asarray(controller.f_decoupling(big_x[: desc.n_joints]), dtype=float).ravel()
        value = f" = {rho[index]:.3g}"
    return (
        f"{desc.source}: simulation stopped at step {k} (t = {k * step:.6g} s): singular "
        f"configuration of the controller: rho_{index} = det(B_EE + S_EE rows {joints}) / "
        f"det(B_EE){value} reached 0 (|rho| <= {SINGULAR_RATIO:g} or a sign change)"
    )
