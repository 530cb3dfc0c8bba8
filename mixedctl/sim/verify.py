"""Exactness check: the closed-loop error must follow the chosen linear error dynamics.

From rest with an initial error and a constant reference, each joint's error
``e_i = q_di - q_i`` of the full nonlinear closed loop must equal
``e_i(t) = c^T expm(A_i t) e_i(0)``, with ``A_i`` the companion matrix of
``s^L + sum_j k_ij s^j`` and ``e_i(0)`` the error jet of the initial state.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..control.controller import Controller
from ..control.trajectory import Reference, rest_to_rest
from .simulate import SimulationResult, at_rest_state, simulate_reference

__all__ = [
    "COMPILED_FLOOR",
    "COMPILED_RATIO",
    "LinearityReport",
    "PathCheck",
    "Simulator",
    "check_paths",
    "linear_error_prediction",
    "path_problems",
    "verify_linearity",
]

FloatArray = NDArray[np.float64]

# ``simulator(reference, x0, xi0, step, t_final)``: one closed-loop run on some path (the
# Python loop over the CasADi graphs, or the compiled rollout)
Simulator = Callable[[Reference, FloatArray, FloatArray, float, float], SimulationResult]


@dataclass(frozen=True)
class LinearityReport:
    """Outcome of ``verify_linearity``.

    Attributes:
        max_linearity_error: worst ``|e_sim - e_linear|`` over time and joints, divided by the
            largest initial position error.
        initial_error: ``q_d - q(0)`` per joint.
        worst_time: time of the worst deviation [s].
        result: the simulation.
        predicted: the linear prediction of the error (K+1, N).
    """

    max_linearity_error: float
    initial_error: FloatArray
    worst_time: float
    result: SimulationResult
    predicted: FloatArray


def linear_error_prediction(gains: FloatArray, error_jet0: FloatArray, t: FloatArray) -> FloatArray:
    """Solution of ``e^[L] + sum_j k_j e^[j] = 0`` per joint.

    Args:
        gains: ``(N, L)`` coefficients.
        error_jet0: ``(N, L)`` initial error and its derivatives up to ``L - 1``.
        t: times (K,).

    Returns:
        ``(K, N)`` predicted errors.
    """
    from scipy.linalg import expm  # here: scipy.linalg is a slow import few commands need

    n, length = gains.shape
    out = np.zeros((t.size, n))
    dt = t[1] - t[0] if t.size > 1 else 0.0
    for i in range(n):
        a = np.zeros((length, length))
        a[:-1, 1:] = np.eye(length - 1)
        a[-1, :] = -gains[i]
        phi = expm(a * dt)
        state = error_jet0[i].copy()
        for k in range(t.size):
            out[k, i] = state[0]
            state = phi @ state
    return out


def verify_linearity(
    controller: Controller,
    gains: FloatArray,
    *,
    q0: FloatArray,
    q_ref: FloatArray,
    step: float,
    t_final: float,
    simulator: Simulator | None = None,
) -> LinearityReport:
    """Compare the closed loop from rest at ``q0`` to the constant ``q_ref`` with the linear one.

    Args:
        controller: the controller.
        gains: ``(N, L)`` pole-placement coefficients.
        q0: initial link coordinates (the plant starts at rest, springs at equilibrium).
        q_ref: constant desired link coordinates.
        step: RK4 step [s].
        t_final: horizon [s].
        simulator: the path to check (default: the Python loop over the CasADi graphs).

    Returns:
        The report.
    """
    q0 = np.asarray(q0, dtype=float)
    q_ref = np.asarray(q_ref, dtype=float)
    reference = rest_to_rest(start=q_ref, goal=q_ref, duration=1.0, order=controller.chain_length)
    x0, xi0 = at_rest_state(controller, q0)
    if simulator is None:
        result = simulate_reference(
            controller, reference, gains, x0=x0, xi0=xi0, step=step, t_final=t_final
        )
    else:
        result = simulator(reference, x0, xi0, step, t_final)
    q_jet0 = np.asarray(controller.f_jet(x0, xi0), dtype=float)
    error_jet0 = -q_jet0
    error_jet0[:, 0] += q_ref
    predicted = linear_error_prediction(gains, error_jet0, result.t)
    deviation = np.abs(result.error - predicted)
    scale = float(np.max(np.abs(q_ref - q0)))
    worst = int(np.argmax(deviation.max(axis=1)))
    return LinearityReport(
        max_linearity_error=float(deviation.max() / scale),
        initial_error=q_ref - q0,
        worst_time=float(result.t[worst]),
        result=result,
        predicted=predicted,
    )


@dataclass(frozen=True)
class PathCheck:
    """Exactness of one simulation path at one step size.

    Attributes:
        path: ``python`` (the loop over the CasADi graphs) or ``compiled`` (the C rollout).
        step: RK4 step [s].
        max_linearity_error: as in :class:`LinearityReport`.
        worst_time: time of the worst deviation [s].
    """

    path: str
    step: float
    max_linearity_error: float
    worst_time: float


# the compiled rollout may deviate from the linear error dynamics by at most this many times
# the Python loop's deviation at the same step, plus COMPILED_FLOOR: below about 1e-12 (relative
# to the initial error) both are the round-off of 1e4..1e5 steps, whose maxima scatter by a
# few times between runs that round differently; a per-step rounding bias grows like 1/h and
# leaves that band as the step shrinks (1e-11 .. 2e-10 on the arms where one was found)
COMPILED_RATIO = 3.0
COMPILED_FLOOR = 1e-12


def check_paths(
    controller: Controller,
    gains: FloatArray,
    *,
    q0: FloatArray,
    q_ref: FloatArray,
    steps: list[float],
    t_final: float,
    simulators: dict[str, Simulator | None],
) -> list[PathCheck]:
    """:func:`verify_linearity` on every path (``None``: the Python loop) at every step."""
    checks = []
    for step in steps:
        for path, simulator in simulators.items():
            report = verify_linearity(
                controller,
                gains,
                q0=q0,
                q_ref=q_ref,
                step=step,
                t_final=t_final,
                simulator=simulator,
            )
            checks.append(PathCheck(path, step, report.max_linearity_error, report.worst_time))
    return checks


def path_problems(checks: list[PathCheck], *, tol: float) -> list[str]:
    """What fails: a deviation above ``tol``, or the compiled path off the Python loop's.

    At each step where both paths ran, the compiled deviation must stay within
    ``COMPILED_RATIO`` times the Python loop's plus ``COMPILED_FLOOR``; a fast path whose
    rounding is biased fails this as the step shrinks.
    """
    problems = [
        f"{c.path} path at step {c.step:g}: deviation {c.max_linearity_error:.3e} exceeds {tol:.1e}"
        for c in checks
        if not c.max_linearity_error <= tol
    ]
    python = {c.step: c.max_linearity_error for c in checks if c.path == "python"}
    for c in checks:
        if c.path == "compiled" and c.step in python:
            bound = COMPILED_RATIO * python[c.step] + COMPILED_FLOOR
            if not c.max_linearity_error <= bound:
                problems.append(
                    f"compiled path at step {c.step:g}: deviation {c.max_linearity_error:.3e} "
                    f"is more than {COMPILED_RATIO:g}x the Python loop's "
                    f"({python[c.step]:.3e}) + {COMPILED_FLOOR:.0e}"
                )
    return problems
