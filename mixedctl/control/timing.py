"""Peaks of a reference's derivatives, and knot times from velocity/acceleration limits."""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import RobotDescription
from .bernstein import JetTable
from .trajectory import rest_to_rest, through_waypoints

__all__ = ["SAMPLES_PER_PIECE", "peak", "sample_times", "time_waypoints"]

FloatArray = NDArray[np.float64]
# samples per piece before the refinement of each peak: a degree-33 piece's 16th derivative
# has 16 extrema, 8 samples apart
SAMPLES_PER_PIECE = 128


def sample_times(knots: FloatArray, per_piece: int = SAMPLES_PER_PIECE) -> FloatArray:
    """``per_piece`` equal steps in every piece, every knot included."""
    parts = [np.linspace(a, b, per_piece + 1)[:-1] for a, b in itertools.pairwise(knots)]
    return np.concatenate([*parts, knots[-1:]])


def peak(
    values: Callable[[float], FloatArray], t: FloatArray, sampled: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Largest ``|values(t)|`` per column, refined between the samples around each maximum.

    Args:
        values: ``t -> (C,)`` quantities at one time.
        t: sample times (K,), increasing.
        sampled: the quantities at those times ``(K, C)``.

    Returns:
        ``(peaks, where)``: ``(C,)`` largest magnitudes and the times they occur [s].
    """
    # imported here: scipy.optimize is 0.7 s of every command's start, and few need it
    from scipy.optimize import minimize_scalar

    peaks = np.abs(sampled).max(axis=0)
    where = t[np.abs(sampled).argmax(axis=0)]
    for c in range(sampled.shape[1]):
        k = int(np.abs(sampled[:, c]).argmax())
        lo, hi = t[max(k - 1, 0)], t[min(k + 1, t.size - 1)]
        if hi <= lo:
            continue
        best = minimize_scalar(
            lambda s, c=c: -abs(float(values(s)[c])),
            bounds=(lo, hi),
            method="bounded",
            options={"xatol": 1e-9 * (hi - lo)},
        )
        if -best.fun > peaks[c]:
            peaks[c], where[c] = -best.fun, best.x
    return peaks, where


def derivative_peaks(table: JetTable, order: int) -> FloatArray:
    """``max_t |q_d^(order)(t)|`` per joint."""
    t = sample_times(table.knots)
    sampled = table.jet(t, order)[:, :, order]
    peaks, _ = peak(lambda s: table.jet(s, order)[:, order], t, sampled)
    return peaks


def time_waypoints(desc: RobotDescription, order: int) -> tuple[float, ...]:
    """Knot times for waypoints without ``times``, from the velocity and acceleration limits.

    The shortest uniform scaling of the per-segment rest-to-rest times at which every joint
    keeps its limits (the binding limit is met with equality).

    Raises:
        DescriptionError: a moving joint without a velocity or acceleration limit, or two
            consecutive waypoints that are equal.
    """
    traj = desc.trajectory
    assert traj is not None
    points = np.array(traj.waypoints)
    v_lim = np.array([(j.limits.velocity if j.limits else None) or np.inf for j in desc.joints])
    a_lim = np.array([(j.limits.acceleration if j.limits else None) or np.inf for j in desc.joints])
    moving = np.any(np.diff(points, axis=0) != 0, axis=0)
    for i in np.flatnonzero(moving & ~np.isfinite(v_lim) & ~np.isfinite(a_lim)):
        raise DescriptionError(
            desc.source,
            f"joints[{i}].limits",
            f"{desc.joints[i].name} moves between the "
            "waypoints: the times need its velocity or acceleration limit (or give "
            "trajectory.times)",
        )
    unit = rest_to_rest(start=[0.0], goal=[1.0], duration=1.0, order=order).table(2)
    v_hat, a_hat = derivative_peaks(unit, 1)[0], derivative_peaks(unit, 2)[0]
    durations = []
    for w, step in enumerate(np.abs(np.diff(points, axis=0))):
        if not np.any(step):
            raise DescriptionError(
                traj.source,
                f"waypoints {w} and {w + 1}",
                "are equal: a pause needs trajectory.times",
            )
        durations.append(
            float(np.max(np.maximum(step * v_hat / v_lim, np.sqrt(step * a_hat / a_lim))))
        )
    times = np.concatenate([[0.0], np.cumsum(durations)])
    table = through_waypoints(points=points, times=times, order=order).table(2)
    ratio = max(
        float(np.max(derivative_peaks(table, 1) / v_lim)),
        float(np.sqrt(np.max(derivative_peaks(table, 2) / a_lim))),
    )
    return tuple(float(x) for x in times * ratio)
