"""RK4 step-size check: fastest closed-loop and elastic modes against RK4's stability region."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..model.dynamics import DynamicsModel

__all__ = ["RK4_IMAG_LIMIT", "RK4_REAL_LIMIT", "step_warnings"]

RK4_REAL_LIMIT = 2.785  # |h lambda| on the negative real axis
RK4_IMAG_LIMIT = 2.828  # |h omega| on the imaginary axis (2 sqrt 2)


def elastic_frequencies(model: DynamicsModel, q: NDArray[np.float64]) -> NDArray[np.float64]:
    """Undamped natural frequencies [rad/s] of the locked-input plant at ``q``.

    Eigenvalues of ``M^-1 K_z`` with ``M`` the mixed inertia and ``K_z`` the spring stiffness
    in the coordinates ``(q, theta_E)``.
    """
    n = model.n_joints
    el = list(model.desc.elastic_indices)
    m = model.M_mixed_num(q, reordered=False)
    k = np.zeros_like(m)
    for col, i in enumerate(el):
        kk = model.desc.joints[i].stiffness or 0.0
        k[i, i] += kk
        k[n + col, n + col] += kk
        k[i, n + col] -= kk
        k[n + col, i] -= kk
    eig = np.linalg.eigvals(np.linalg.solve(m, k)).real
    freqs: NDArray[np.float64] = np.sqrt(np.clip(eig, 0.0, None))
    return freqs


def step_warnings(
    model: DynamicsModel, poles: NDArray[np.float64], q0: NDArray[np.float64], step: float
) -> list[str]:
    """One-line warnings when ``h |lambda|`` leaves RK4's stability region.

    Args:
        model: the plant.
        poles: the closed-loop poles ``(N, L)`` [1/s].
        q0: configuration at which the elastic modes are evaluated.
        step: RK4 step [s].
    """
    out = []
    fastest = float(np.max(np.abs(poles)))
    if step * fastest > RK4_REAL_LIMIT:
        out.append(
            f"step {step:g} s times the fastest closed-loop pole {fastest:g} 1/s = "
            f"{step * fastest:.3g} is outside RK4's stability region (> {RK4_REAL_LIMIT})"
        )
    if model.n_elastic:
        omega = float(np.max(elastic_frequencies(model, q0)))
        if step * omega > RK4_IMAG_LIMIT:
            out.append(
                f"step {step:g} s times the fastest elastic mode {omega:.4g} rad/s = "
                f"{step * omega:.3g} is outside RK4's stability region (> {RK4_IMAG_LIMIT})"
            )
    return out
