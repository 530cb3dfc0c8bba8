"""The base parameters from a motion by weighted least squares.

The regressor's base columns (``model/base_parameters.py``) and the torques are low-passed
alike and decimated (``filtered_system``), stacked, and solved by ordinary least squares;
each equation (a joint's link or motor row) is then weighted by the inverse of its residual's
standard deviation and solved again (Gautier's weighted least squares). Each estimate's
standard deviation comes from a covariance robust to residuals correlated in time
(``_sandwich``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..model.base_parameters import BaseParameters
from ..model.regressor import Regressor
from .jets import IdentificationError, Motion
from .kernel import SparseColumns, regressor_columns

__all__ = ["Estimate", "decimation", "estimate_base", "filtered_system", "solve_system"]

FloatArray = NDArray[np.float64]

# [rad/s or m/s]: 20 times the Coulomb smoothing speed; below it a velocity estimate's error
# moves the smoothed sign function's step (``filtered_system``)
SLOW_SPEED = 0.02
# the column-scaled system's condition number beyond which an estimate is round-off, not data
MAX_CONDITION = 1e10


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
        weights: each equation's weight in the weighted solve, the inverse of its ordinary
            least-squares residual's RMS (N + N_e) [1/(N m) or 1/N].
        samples: samples stacked.
    """

    names: tuple[str, ...]
    value: FloatArray
    std: FloatArray
    covariance: FloatArray
    condition: float
    residual_rms: FloatArray
    weights: FloatArray
    samples: int


def decimation(motion: Motion) -> int:
    """Rows kept after the parallel filter: one every ``decimation`` (a rate of 4x its cutoff).

    The filtered columns hold nothing above the cutoff, so the rows in between repeat what
    their neighbours say; kept, they would only make the residuals correlated and the
    standard deviations too small.
    """
    return max(1, int(1.0 / (motion.period * 4.0 * motion.cutoff_hz)))


def filtered_system(
    regressor: Regressor,
    base: BaseParameters,
    motion: Motion,
    *,
    columns: SparseColumns | None = None,
    slow: float = SLOW_SPEED,
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """``(Y_b, F tau, kept)`` low-passed in parallel and decimated.

    Shapes (rows, N + N_e, b), (rows, N + N_e), (rows, N + N_e). ``Y``'s base columns are
    evaluated in compiled C (``kernel.py``; ``columns``: already evaluated at the motion's
    samples) and filtered as their nonzeros, then spread into the dense system. ``kept`` is
    false for a friction row (a motor's equation) within the parallel filter's span of a
    moment its motor turns slower than ``slow`` [rad/s or m/s]: there the Coulomb column's
    step lies within the velocity estimate's error.
    """
    if columns is None:
        columns = regressor_columns(regressor, base.independent, motion.z, motion.zd, motion.zdd)
    every = decimation(motion)
    y_b = columns.dense(motion.parallel(columns.values)[::every])
    rhs = motion.parallel(np.einsum("rj,kj->kr", regressor.torque_map, motion.tau))[::every]
    speed = motion.zd @ regressor.speed_map.T  # each motor's speed, on its equation's row
    span = max(1, round(1.0 / (motion.cutoff_hz * motion.period)))
    from scipy.ndimage import maximum_filter1d  # here: a slow import few commands need

    near = maximum_filter1d((np.abs(speed) < slow).astype(np.int8), size=2 * span + 1, axis=0)
    near &= (regressor.speed_map != 0).any(axis=1)[None, :]
    kept = (near == 0)[motion.edge : near.shape[0] - motion.edge][::every]
    return y_b, rhs, kept


def _sandwich(a: FloatArray, residual: FloatArray, *, count: int, rank: int) -> FloatArray:
    """The estimate's covariance robust to residuals correlated in time (Newey and West).

    Residuals left by the filters and the sensors are not white: each sample's score
    ``g_t = sum_eq a_t,eq e_t,eq`` is correlated with its neighbours', which the plain
    ``sigma^2 (A^T A)^-1`` ignores. The Bartlett-weighted sum of the scores' lagged products,
    up to the usual lag ``4 (n / 100)^(2/9)``, takes it in; for white residuals it is the
    plain covariance.
    """
    scores = (a * residual[:, None]).reshape(count, -1, rank).sum(axis=1)
    lags = max(1, int(4.0 * (count / 100.0) ** (2.0 / 9.0)))
    middle = scores.T @ scores
    for lag in range(1, min(lags, count - 1) + 1):
        gamma = scores[lag:].T @ scores[:-lag]
        middle += (1.0 - lag / (lags + 1.0)) * (gamma + gamma.T)
    bread = np.linalg.inv(a.T @ a)
    dof = a.shape[0] / max(1, a.shape[0] - rank)  # n / (n - b), as sigma^2's
    out: FloatArray = dof * bread @ middle @ bread
    return out


def estimate_base(
    regressor: Regressor,
    base: BaseParameters,
    motion: Motion,
    *,
    source: str,
    columns: SparseColumns | None = None,
) -> Estimate:
    """Weighted least squares for ``base`` on ``motion`` (module docstring).

    ``columns``: ``Y``'s base columns already evaluated at the motion's samples. A motion
    whose elastic joints' link positions come from torque sensors is ``sensed.py``'s.

    Raises:
        IdentificationError: the motion does not excite every base parameter (those named).
        ValueError: a torque-sensed motion (``sensed.estimate_sensed`` identifies it).
    """
    if motion.sensed is not None:
        raise ValueError("a torque-sensed motion: identify it with sensed.estimate_sensed")
    y_b, rhs, kept = filtered_system(regressor, base, motion, columns=columns)
    return solve_system(y_b, rhs, kept, names=[base.describe(k) for k in range(base.rank)],
                        source=source)  # fmt: skip


def solve_system(
    y_b: FloatArray,
    rhs: FloatArray,
    kept: NDArray[np.bool_],
    *,
    names: Sequence[str],
    source: str,
) -> Estimate:
    """OLS, then WLS by each equation's residual, of ``y_b x = rhs`` on the ``kept`` rows.

    Shapes as :func:`filtered_system`'s; ``names`` of the unknowns (``y_b``'s last axis).

    Raises:
        IdentificationError: an unknown never excited, or two the motion cannot tell apart.
    """
    y_b, rhs = y_b * kept[:, :, None], rhs * kept  # a row left out: zeros in A and b
    count, rows, width = y_b.shape
    scale = np.abs(y_b).reshape(-1, width).max(axis=0)
    if np.any(scale == 0.0):
        idle = [names[int(k)] for k in np.flatnonzero(scale == 0.0)]
        raise IdentificationError(f"{source}: the motion never excites {idle[0]}")

    def solve(weights: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(A, b, solution, each equation's residual RMS)`` of one weighted solve."""
        a = (y_b * weights[None, :, None]).reshape(-1, width) / scale
        b = (rhs * weights[None, :]).reshape(-1)
        solution, *_ = np.linalg.lstsq(a, b, rcond=None)
        residual = (b - a @ solution).reshape(count, rows) / weights[None, :]
        mean = np.sum(residual**2, axis=0) / np.maximum(1, kept.sum(axis=0))
        return a, b, solution, np.sqrt(mean)

    *_, rms = solve(np.ones(rows))  # OLS, then weighted by each equation's residual
    weights = 1.0 / np.maximum(rms, 1e-12 * max(1.0, float(np.abs(rhs).max())))
    a, b, solution, rms = solve(weights)
    _, singular, vt = np.linalg.svd(a, full_matrices=False)
    condition = float(singular[0] / singular[-1]) if singular[-1] > 0 else float("inf")
    if not np.isfinite(condition) or condition > MAX_CONDITION:
        # the direction the log cannot see, by the unknowns it weighs most
        weakest = np.argsort(-np.abs(vt[-1]))[:2]
        pair = " and ".join(names[int(k)] for k in sorted(weakest))
        raise IdentificationError(
            f"{source}: the motion cannot tell {pair} apart (condition number "
            f"{condition:.3g}): excite every joint over its range"
        )
    cov = _sandwich(a, b - a @ solution, count=count, rank=width) / np.outer(scale, scale)
    return Estimate(
        names=tuple(names),
        value=solution / scale,
        std=np.sqrt(np.diag(cov)),
        covariance=cov,
        condition=condition,
        residual_rms=rms,
        weights=weights,
        samples=count,
    )
