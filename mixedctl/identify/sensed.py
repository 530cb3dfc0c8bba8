"""The base parameters from a log whose elastic joints have torque sensors, not link encoders.

A loop with ``link_position: torque`` reads each elastic joint's spring torque
``tau_J = K (theta - q)`` and no link position: ``q = theta - c tau_J`` with the compliance
``c = 1 / K`` being identified. With ``tau_J`` measured the spring's term in the link and the
motor equations is known (``K (q - theta) = -tau_J``), so it moves to the right-hand side:

    Y'(z(c)) pi' = F tau + G tau_J      (G: +1 on a link row, -1 on its motor's row)

with ``pi'`` the base parameters but the stiffnesses. ``c`` enters through the positions only
and nearly linearly (``c tau_J`` is a small deflection), so Gauss-Newton converges in a few
steps: at each, ``Y'`` is evaluated at the current ``c`` and at ``c + dc_j`` per joint
(compiled once, ``kernel.py``), and the weighted least squares of ``least_squares.py`` solves
for ``pi'`` and ``c`` together; its covariance gives ``K = 1 / c`` its deviation.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..model.base_parameters import BaseParameters
from ..model.regressor import Regressor
from .jets import IdentificationError, Motion
from .kernel import CompiledColumns
from .least_squares import Estimate, decimation, filtered_system, solve_system

__all__ = ["compliance", "estimate_sensed"]

FloatArray = NDArray[np.float64]

ITERATIONS = 8
# a compliance step below this, relative, is converged (the estimate's own deviation is
# orders of magnitude larger)
STEP_TOL = 1e-8
# the finite-difference step of c, relative: Y is smooth in the positions
DC = 1e-4


def _stiffness_slots(base: BaseParameters, count: int, source: str) -> list[int]:
    """The base parameters that are the elastic joints' stiffnesses (joint order)."""
    slots = [k for k in range(base.rank)
             if base.names[int(base.independent[k])].endswith(".stiffness")]  # fmt: skip
    alone = [k for k in slots if " " not in base.describe(k)]
    if len(slots) != count or alone != slots:
        raise IdentificationError(f"{source}: a spring's stiffness is no base parameter of its "
                                  "own: the torque sensors cannot identify it")  # fmt: skip
    return slots


def compliance(estimate: Estimate) -> FloatArray:
    """``c = 1 / K`` of the elastic joints from an estimate's stiffnesses (joint order)."""
    return np.array(
        [1.0 / v for n, v in zip(estimate.names, estimate.value, strict=True)
         if n.endswith(".stiffness")]
    )  # fmt: skip


def estimate_sensed(
    regressor: Regressor,
    base: BaseParameters,
    motion: Motion,
    *,
    source: str,
) -> Estimate:
    """Base parameters and stiffnesses of a torque-sensed motion (module docstring).

    Gauss-Newton starts from the description's stiffnesses.

    Raises:
        IdentificationError: as ``least_squares.solve_system``; or Gauss-Newton did not
            converge (a log that does not deflect the springs).
    """
    sensed = motion.sensed
    assert sensed is not None
    slots = _stiffness_slots(base, len(sensed.joints), source)
    rest = [k for k in range(base.rank) if k not in slots]
    names = [base.describe(k) for k in rest]
    n_e = len(sensed.joints)
    n = motion.z.shape[1] - n_e
    g = np.zeros((n + n_e, n_e))  # tau_J onto the right-hand side: +1 link, -1 motor
    for col, i in enumerate(sensed.joints):
        g[i, col], g[n + col, col] = 1.0, -1.0
    c = sensed.described.copy()
    with CompiledColumns(regressor, base.independent[rest]) as kernel:

        def system(at: FloatArray) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
            m = motion.at(at)
            y, rhs, kept = filtered_system(regressor, base, m, columns=kernel(m.z, m.zd, m.zdd))
            extra = m.parallel(sensed.tau_j @ g.T)[:: decimation(m)]
            return y, rhs + extra, kept

        y, rhs, kept = system(c)
        pi = solve_system(y, rhs, kept, names=names, source=source).value
        for _ in range(ITERATIONS):
            steps = DC * c
            jac = np.stack([(system(c + steps[j] * np.eye(n_e)[j])[0] @ pi - y @ pi) / steps[j]
                            for j in range(n_e)], axis=2)  # fmt: skip
            augmented = np.concatenate([y, jac], axis=2)
            unknowns = [*names, *(f"compliance {j}" for j in range(n_e))]
            est = solve_system(augmented, rhs + jac @ c, kept, names=unknowns, source=source)
            pi, c_new = est.value[: len(rest)], est.value[len(rest) :]
            if not np.all(c_new > 0):
                why = "the log does not deflect the springs"
                raise IdentificationError(f"{source}: a compliance came out non-positive: {why}")
            done = bool(np.all(np.abs(c_new - c) <= STEP_TOL * np.abs(c)))
            c = c_new
            y, rhs, kept = system(c)
            if done:
                break
        else:
            raise IdentificationError(f"{source}: the torque sensors' compliance did not "
                                      f"converge in {ITERATIONS} Gauss-Newton steps")  # fmt: skip
    # K = 1 / c, its covariance by the Jacobian of the map
    t = np.eye(est.value.size)
    for j in range(n_e):
        t[len(rest) + j, len(rest) + j] = -1.0 / c[j] ** 2
    cov = t @ est.covariance @ t.T
    order = [*rest, *slots]
    value = np.empty(base.rank)
    covariance = np.empty((base.rank, base.rank))
    value[order] = np.concatenate([pi, 1.0 / c])
    covariance[np.ix_(order, order)] = cov
    return Estimate(
        names=tuple(base.describe(k) for k in range(base.rank)),
        value=value,
        std=np.sqrt(np.diag(covariance)),
        covariance=covariance,
        condition=est.condition,
        residual_rms=est.residual_rms,
        weights=est.weights,
        samples=est.samples,
    )
