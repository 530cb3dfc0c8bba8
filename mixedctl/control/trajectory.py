"""Rest-to-rest reference trajectories and their exact derivatives."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import RobotDescription

__all__ = [
    "RestToRest",
    "polynomial_in_time",
    "reference_for",
    "rest_to_rest",
    "smoothstep_coefficients",
]

FloatArray = NDArray[np.float64]


def smoothstep_coefficients(order: int) -> tuple[int, ...]:
    """Integer coefficients ``c_0..c_{2m+1}`` of ``p(s)``, ``p(0) = 0``, ``p(1) = 1``.

    ``p(s) = s^(m+1) sum_{k=0}^{m} C(m+k, k) (1 - s)^k`` has zero derivatives of orders
    ``1..m`` at both ends (``m = order``); degree ``2m + 1`` (9 for ``m = 4``, the paper's).
    """
    m = order
    coeffs = [0] * (2 * m + 2)
    for k in range(m + 1):
        weight = math.comb(m + k, k)
        for i in range(k + 1):
            coeffs[m + 1 + i] += weight * math.comb(k, i) * (-1) ** i
    return tuple(coeffs)


@dataclass(frozen=True)
class RestToRest:
    """``q_d(t) = start + (goal - start) p(t / T)`` for ``0 <= t <= T``, held outside.

    Attributes:
        start: initial link coordinates (N,), joint order.
        goal: final link coordinates (N,).
        duration: ``T`` [s].
        order: ``m``, derivatives ``1..m`` vanish at both ends.
        coefficients: ``p``'s coefficients, lowest power first.
    """

    start: FloatArray
    goal: FloatArray
    duration: float
    order: int
    coefficients: tuple[int, ...]

    def jet(self, t: FloatArray | float, n_derivatives: int) -> FloatArray:
        """Desired jet at times ``t``.

        Args:
            t: scalar or array ``(K,)`` of times [s].
            n_derivatives: highest derivative ``D``.

        Returns:
            Array ``(K, N, D + 1)`` (``(N, D + 1)`` for a scalar ``t``): ``q_d^[j](t)``.
        """
        times = np.atleast_1d(np.asarray(t, dtype=float))
        s = np.clip(times / self.duration, 0.0, 1.0)
        outside = ~((times > 0.0) & (times < self.duration))
        delta = self.goal - self.start
        coef = np.array(self.coefficients, dtype=float)
        out = np.empty((times.size, self.start.size, n_derivatives + 1))
        values = np.empty_like(s)
        for d in range(n_derivatives + 1):
            c = np.polynomial.polynomial.polyder(coef, d) / self.duration**d if d else coef
            values.fill(c[-1] if c.size else 0.0)
            for ck in c[-2::-1]:  # Horner, in place (numpy's polyval without temporaries)
                values *= s
                values += ck
            if d:
                values[outside] = 0.0
            np.multiply(values[:, None], delta, out=out[:, :, d])
            if d == 0:
                out[:, :, 0] += self.start
        return out[0] if np.ndim(t) == 0 else out


def rest_to_rest(*, start: FloatArray, goal: FloatArray, duration: float, order: int) -> RestToRest:
    """Build a rest-to-rest polynomial reference.

    Args:
        start: initial link coordinates (N,).
        goal: final link coordinates (N,).
        duration: transfer time ``T`` [s], > 0.
        order: ``m`` >= 1, derivatives up to ``m`` vanish at both ends.

    Returns:
        The reference.
    """
    if duration <= 0.0 or order < 1:
        raise ValueError("duration must be > 0 and order >= 1")
    return RestToRest(
        start=np.asarray(start, dtype=float),
        goal=np.asarray(goal, dtype=float),
        duration=float(duration),
        order=int(order),
        coefficients=smoothstep_coefficients(order),
    )


def reference_for(desc: RobotDescription, chain_length: int) -> RestToRest:
    """The description's reference, checked smooth enough for chains of ``chain_length``.

    The linearizing input needs ``q_d^[L]`` and the held trajectory must be ``L`` times
    continuously differentiable (the paper: at least ``2 (N_e + 1)``), so ``order >= L``.
    Without a ``trajectory`` section the reference holds ``simulation.initial_q`` (or 0).

    Raises:
        DescriptionError: ``trajectory.order`` below the chain length.
    """
    traj = desc.trajectory
    if traj is None:
        hold = np.array(desc.simulation.initial_q or [0.0] * desc.n_joints)
        return rest_to_rest(start=hold, goal=hold, duration=1.0, order=chain_length)
    order = traj.order if traj.order is not None else chain_length
    if order < chain_length:
        raise DescriptionError(
            desc.source,
            "trajectory.order",
            f"{order} is not smooth enough: chains of {chain_length} integrators need "
            f"zero derivatives up to order {chain_length} (at least {chain_length} times "
            "continuously differentiable)",
        )
    return rest_to_rest(
        start=np.array(traj.start), goal=np.array(traj.goal), duration=traj.duration, order=order
    )


def polynomial_in_time(reference: RestToRest, n_coef: int) -> tuple[FloatArray, FloatArray]:
    """Coefficients in ``t`` for the C rollout: ``q_d,i(t) = sum_k a[i, k] t^k`` on ``[0, T]``.

    Args:
        reference: the rest-to-rest reference.
        n_coef: number of coefficients per joint (at least the degree + 1; zero padded).

    Returns:
        ``(a, window)``: ``a`` of shape ``(N, n_coef)`` and ``window = [0, T]``.

    Raises:
        ValueError: ``n_coef`` below the polynomial's degree + 1.
    """
    coeffs = reference.coefficients
    if n_coef < len(coeffs):
        raise ValueError(f"the reference needs {len(coeffs)} coefficients, the code has {n_coef}")
    delta = reference.goal - reference.start
    a = np.zeros((reference.start.size, n_coef))
    for k, c in enumerate(coeffs):
        a[:, k] = delta * (c / reference.duration**k)
    a[:, 0] += reference.start
    return a, np.array([0.0, reference.duration])
