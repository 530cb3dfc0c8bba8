"""Predicted round-off floor of the exact controller's tracking, before a run.

The pole placement feeds back ``e_k = q_d^[k] - q^[k]`` with gains ``k_k`` up to ``|p|^L``;
in the closed loop an error ``de_k`` in the jet it reads moves the position by about
``(k_k / k_0) de_k`` (the error dynamics' gain from that order to the position). So the
floor is the gain-weighted error of the jets the controller computes, measured here along the
reference (``docs/roundoff.md`` compares it with the runs):

* ``direct``: the jets recovered from the matched state ``X_d = matched(q_d)`` differ from
  ``q_d`` by what the recovery loses (computed in double, the realization's own rounding):
  ``max_t sum_k (k_k / k_0) |jet(X_d) - q_d|_k``.
* ``deviation``: the recovery no longer enters the feedback; what remains is the jets'
  sensitivity to the state's own rounding, ``|J(Y_d) (u |Y_d| s)|`` (``J = d jet / dY``,
  ``Y`` the loop state in deflection coordinates, ``coordinates.py``; random signs ``s``,
  ``u`` the unit round-off), gain-weighted the same way. With the float ``u`` it predicts a
  single-precision controller's floor. (The direct realization's state is in motor
  coordinates, whose rounding is larger: the same sensitivity in ``X`` is its other term.)

Against the runs of ``benchmarks/roundoff.py`` (planar 3E..7E, poles -10, 4 s, steps 1e-3 to
1e-5; ``docs/roundoff.md``): below the runs where their floor is under 1e-10 (there the
state's rounding accumulated over 1e4-1e6 steps dominates: 3E direct 0.01x-0.1x), above them
where it matters (direct 4E-7E 0.9x-220x, deviation 4E-6E 0.1x-16x): an order-of-magnitude
check that errs on the safe side near the 1e-6 threshold, not a bound.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .controller import Controller
from .coordinates import motor_of, to_deflection
from .trajectory import Reference

__all__ = ["DOUBLE_LIMIT", "REFUSE_FLOOR", "UNIT_ROUNDOFF", "RoundoffEstimate", "roundoff_estimate"]

UNIT_ROUNDOFF = {"double": 2.0**-53, "float": 2.0**-24}
DOUBLE_LIMIT = 1e-6  # rad (or m): a floor above this is reported as losing the reference
REFUSE_FLOOR = 1e-2  # rad (or m): a predicted floor this large means the run cannot track


@dataclass(frozen=True)
class RoundoffEstimate:
    """Predicted peak tracking error from round-off alone [rad or m].

    Attributes:
        direct: the direct realization in double.
        deviation: the deviation realization in double.
        deviation_float: the deviation realization in single precision, from the state's
            rounding alone: a lower bound where the float arithmetic itself loses more
            (the 5R: 1.1e-6 predicted, 8.9e-4 run, the rigid joints' torque;
            ``docs/roundoff.md``).
        direct_time: where along the reference ``direct`` peaks [s].
        deviation_time: where ``deviation`` (and ``deviation_float``) peaks [s].
    """

    direct: float
    deviation: float
    deviation_float: float
    direct_time: float
    deviation_time: float

    def for_realization(self, realization: str) -> tuple[float, float]:
        """The estimate of ``realization`` in double [rad or m] and where it peaks [s]."""
        if realization == "direct":
            return self.direct, self.direct_time
        return self.deviation, self.deviation_time


def _weights(gains: NDArray[np.float64]) -> NDArray[np.float64]:
    """``|k_k / k_0|`` per joint and order (the position's gain from an error of order k)."""
    out: NDArray[np.float64] = np.abs(gains) / np.abs(gains[:, :1])
    return out


def roundoff_estimate(
    controller: Controller, gains: NDArray[np.float64], reference: Reference, *, samples: int = 41
) -> RoundoffEstimate:
    """The round-off floor predicted at ``samples`` times along ``reference``.

    Args:
        controller: the controller (either realization: both are estimated).
        gains: ``(N, L)`` pole-placement coefficients.
        reference: the desired trajectory.
        samples: evaluation times, evenly spread over the reference's knots.
    """
    model = controller.model
    n, length, nx = model.n_joints, controller.chain_length, model.n_state
    weights = _weights(np.asarray(gains, dtype=float))
    big_x = ca.SX.sym("X", controller.n_state)
    direction = ca.SX.sym("s", controller.n_state)
    sensitivities = []  # the state in motor coordinates (direct), in deflection (deviation)
    for plant in (big_x[:nx], motor_of(model, big_x[:nx])):
        jet = ca.vec(controller.f_jet(plant, big_x[nx:]))
        sensitivities.append(
            ca.Function("sensitivity", [big_x, direction], [ca.jtimes(jet, big_x, direction)])
        )
    rng = np.random.default_rng(0)
    signs = rng.choice([-1.0, 1.0], size=(4, controller.n_state))
    times = np.linspace(float(reference.knots[0]), float(reference.knots[-1]), samples)

    def weighted(jet_error: object) -> float:  # sum_k (k_k / k_0) |.|_k, worst joint
        error = np.abs(np.asarray(jet_error, dtype=float)).reshape(n, length, order="F")
        return float((weights * error).sum(axis=1).max())

    # per time: recovery (direct), state rounding in motor and in deflection coordinates
    values = np.zeros((samples, 3))
    for k, ref in enumerate(reference.table(length).jet(times)):
        x_d, xi_d = (np.asarray(v).ravel() for v in controller.f_matched(ref[:, :length]))
        values[k, 0] = weighted(np.asarray(controller.f_jet(x_d, xi_d)) - ref[:, :length])
        states = (np.concatenate([x_d, xi_d]), np.concatenate([to_deflection(model, x_d), xi_d]))
        for m, state in enumerate(states):
            values[k, 1 + m] = max(
                weighted(sensitivities[m](state, s * np.abs(state))) for s in signs
            )
    worst = values.argmax(axis=0)
    peak = values.max(axis=0)
    motor, deviation = peak[1] * UNIT_ROUNDOFF["double"], peak[2] * UNIT_ROUNDOFF["double"]
    # the direct realization also rounds its state (in motor coordinates): the larger of the
    # two is its floor
    direct, direct_time = max((peak[0], times[worst[0]]), (motor, times[worst[1]]))
    return RoundoffEstimate(
        direct=float(direct),
        deviation=float(deviation),
        deviation_float=peak[2] * UNIT_ROUNDOFF["float"],
        direct_time=float(direct_time),
        deviation_time=float(times[worst[2]]),
    )
