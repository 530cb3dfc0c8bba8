"""The identifiable (base) parameters of a regressor, found numerically.

Some combinations of ``pi`` never reach the equations (a first link's mass, the inertia about
axes that never turn) and some reach them only together. As the rigid-body tools do, ``Y`` is
stacked at random states and reduced by a QR decomposition with column pivoting:
a QR decomposition of the columns in ``pi``'s order tells each column that adds to the span of
the ones before it (``pi_1``, ``b`` of them) from the ones that do not (``pi_2``), so that
``Y pi = Y_b pi_b`` with ``pi_b = pi_1 + beta pi_2`` (``beta`` the least-squares fit of
``pi_2``'s columns on ``pi_1``'s, exact to round-off). The columns that are zero at every
sample are the parameters no motion can identify.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .description import RobotDescription
from .regressor import Regressor

__all__ = ["BaseParameters", "base_parameters"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

# rank tolerance relative to the largest diagonal entry of R: a dependent column leaves only
# the stacked Y's round-off there, an identifiable one far more
RANK_TOL = 1e-9
# a combination's coefficient below this, relative to the two columns' scales, is round-off
BETA_TOL = 1e-8


@dataclass(frozen=True)
class BaseParameters:
    """The base parameters of a regressor.

    Attributes:
        names: every parameter's name (``Regressor.names``).
        independent: indices of ``pi_1`` (``b`` of them), in ``pi``'s order.
        dependent: indices of ``pi_2``, in ``pi``'s order.
        beta: ``(b, len(dependent))``: ``pi_b = pi[independent] + beta @ pi[dependent]``.
        unused: parameters whose column is zero at every sample (never identifiable).
    """

    names: tuple[str, ...]
    independent: IntArray
    dependent: IntArray
    beta: FloatArray
    unused: tuple[str, ...]

    @property
    def rank(self) -> int:
        """The number of base parameters ``b``."""
        return int(self.independent.size)

    def reduce(self, y: FloatArray) -> FloatArray:
        """``Y_b``: the columns of ``Y`` (rows, P) that multiply ``pi_b``."""
        out: FloatArray = y[:, self.independent]
        return out

    def of(self, pi: FloatArray) -> FloatArray:
        """``pi_b`` of a full parameter vector ``pi``."""
        out: FloatArray = pi[self.independent] + self.beta @ pi[self.dependent]
        return out

    def describe(self, k: int, *, tol: float = 1e-12) -> str:
        """Base parameter ``k`` as its combination, e.g. ``elbow.izz + 0.25 elbow.m``."""
        terms = [self.names[int(self.independent[k])]]
        for coef, j in zip(self.beta[k], self.dependent, strict=True):
            if abs(coef) > tol:
                terms.append(f"{'+' if coef > 0 else '-'} {abs(coef):.6g} {self.names[int(j)]}")
        return " ".join(terms)


def _random_state(
    desc: RobotDescription, rng: np.random.Generator, count: int
) -> tuple[FloatArray, FloatArray, FloatArray]:
    n, n_e = desc.n_joints, len(desc.elastic_indices)
    low, high = np.full(n, -np.pi), np.full(n, np.pi)
    for i, joint in enumerate(desc.joints):
        limits = joint.limits
        if joint.type == "prismatic":
            low[i], high[i] = -0.5, 0.5
        if limits is not None and limits.lower is not None:
            low[i] = limits.lower
        if limits is not None and limits.upper is not None:
            high[i] = limits.upper
    q = rng.uniform(low, high, (count, n))
    theta = q[:, list(desc.elastic_indices)] + rng.uniform(-0.05, 0.05, (count, n_e))
    z = np.hstack([q, theta])
    return z, rng.uniform(-2, 2, z.shape), rng.uniform(-10, 10, z.shape)


def base_parameters(
    desc: RobotDescription, regressor: Regressor, *, samples: int = 200, seed: int = 0
) -> BaseParameters:
    """The base parameters of ``regressor`` from ``samples`` random states.

    Positions within the joints' ranges, velocities and accelerations of order 1.
    """
    from scipy.linalg import qr  # here: scipy.linalg is a slow import few commands need

    rng = np.random.default_rng(seed)
    z, zd, zdd = _random_state(desc, rng, samples)
    stacked = np.vstack([regressor.evaluate(z[k], zd[k], zdd[k]) for k in range(samples)])
    scale = np.abs(stacked).max(axis=0)
    unused = scale == 0.0
    columns = np.flatnonzero(~unused)
    # each column scaled to its largest entry: the rank does not depend on the units; in
    # pi's order (a joint's parameters before the next joint's), so that a combination is
    # named by its first parameter and the choice does not depend on the samples
    scaled = stacked[:, columns] / scale[columns]
    _, r = qr(scaled, mode="economic")
    diag = np.abs(np.diag(r))
    keep = diag > RANK_TOL * diag.max()
    ind, dep = columns[keep], columns[~keep]
    beta, *_ = np.linalg.lstsq(stacked[:, ind], stacked[:, dep], rcond=None)
    # a coefficient the solve leaves at round-off (relative to the columns' scales) is none:
    # the combinations hold kinematic constants, not 1e-11s
    relative = np.abs(beta) * scale[ind][:, None] / scale[dep][None, :]
    beta = np.where(relative < BETA_TOL, 0.0, beta)
    return BaseParameters(
        names=regressor.names,
        independent=ind.astype(np.int64),
        dependent=dep.astype(np.int64),
        beta=np.asarray(beta, dtype=np.float64),
        unused=tuple(regressor.names[j] for j in np.flatnonzero(unused)),
    )
