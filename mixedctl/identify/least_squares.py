"""The base parameters from a motion by weighted least squares.

The regressor's rows at every kept sample are stacked, reduced to the base parameters
(``model/base_parameters.py``) and solved by ordinary least squares; each equation (a joint's
link or motor row) is then weighted by the inverse of its residual's standard deviation and
solved again (Gautier's weighted least squares), which gives each estimate its standard
deviation ``sqrt(diag((W Y)^T (W Y))^-1)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..model.base_parameters import BaseParameters
from ..model.regressor import Regressor
from .jets import IdentificationError, Motion

__all__ = ["Estimate", "estimate_base", "stacked_regressor"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Estimate:
    """The base parameters a motion identifies.

    Attributes:
        names: each base parameter as its combination (``BaseParameters.describe``).
        value: the estimates ``pi_b``.
        std: their standard deviations.
        covariance: their covariance (b, b).
        condition: the condition number of the weighted, column-scaled stacked regressor.
        residual_rms: the final residual's RMS per equation (N + N_e) [N m or N].
        samples: samples stacked.
    """

    names: tuple[str, ...]
    value: FloatArray
    std: FloatArray
    covariance: FloatArray
    condition: float
    residual_rms: FloatArray
    samples: int


def stacked_regressor(regressor: Regressor, motion: Motion) -> FloatArray:
    """``Y`` at every sample of ``motion`` (samples, N + N_e, P)."""
    z, zd, zdd = motion.z, motion.zd, motion.zdd
    count = z.shape[0]
    mapped = regressor.f_regressor.map(count)
    y = np.asarray(mapped(z.T, zd.T, zdd.T), dtype=float)  # (rows, P * count)
    rows, cols = y.shape[0], y.shape[1] // count
    return y.reshape(rows, count, cols).transpose(1, 0, 2)


def estimate_base(
    regressor: Regressor, base: BaseParameters, motion: Motion, *, source: str, every: int = 1
) -> Estimate:
    """Weighted least squares for ``base`` on ``motion`` (module docstring).

    Raises:
        IdentificationError: the motion does not excite every base parameter (those named).
    """
    y = stacked_regressor(regressor, motion)
    rows = y.shape[1]
    # the same low-pass on every column and on the torques, then every ``every``-th row
    y_b = motion.parallel(y[:, :, base.independent])[::every]
    rhs = motion.parallel(np.einsum("rj,kj->kr", regressor.torque_map, motion.tau))[::every]
    count = y_b.shape[0]
    scale = np.abs(y_b).reshape(-1, base.rank).max(axis=0)
    if np.any(scale == 0.0):
        idle = [base.describe(int(k)) for k in np.flatnonzero(scale == 0.0)]
        raise IdentificationError(f"{source}: the motion never excites {idle[0]}")

    def solve(weights: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(A, b, solution, each equation's residual RMS)`` of one weighted solve."""
        a = (y_b * weights[None, :, None]).reshape(-1, base.rank) / scale
        b = (rhs * weights[None, :]).reshape(-1)
        solution, *_ = np.linalg.lstsq(a, b, rcond=None)
        residual = (b - a @ solution).reshape(count, rows) / weights[None, :]
        return a, b, solution, np.sqrt(np.mean(residual**2, axis=0))

    *_, rms = solve(np.ones(rows))  # OLS, then weighted by each equation's residual
    a, b, solution, rms = solve(1.0 / np.maximum(rms, 1e-12 * max(1.0, float(np.abs(rhs).max()))))
    singular = np.linalg.svd(a, compute_uv=False)
    condition = float(singular[0] / singular[-1]) if singular[-1] > 0 else float("inf")
    if not np.isfinite(condition) or condition > 1e12:
        raise IdentificationError(
            f"{source}: the motion does not tell the base parameters apart (condition number "
            f"{condition:.3g}): excite every joint over its range"
        )
    dof = max(1, a.shape[0] - base.rank)
    sigma2 = float(np.sum((b - a @ solution) ** 2) / dof)
    cov = sigma2 * np.linalg.inv(a.T @ a) / np.outer(scale, scale)
    return Estimate(
        names=tuple(base.describe(k) for k in range(base.rank)),
        value=solution / scale,
        std=np.sqrt(np.diag(cov)),
        covariance=cov,
        condition=condition,
        residual_rms=rms,
        samples=count,
    )
