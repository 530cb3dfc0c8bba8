"""The bench's samples: states along the robot's own reference, as a running controller sees."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..control.deviation import feedforward_split
from ..control.prepare import Prepared
from .program import BenchInputs

__all__ = ["planner_feedforward", "sample_inputs"]


def sample_inputs(
    prep: Prepared, *, samples: int, seed: int = 0, period: float = 1e-3, spread: float = 1e-3
) -> BenchInputs:
    """``samples`` times spread over the move, the matched state there plus a seeded error.

    Args:
        prep: the prepared robot (its controller, gains and reference).
        samples: how many samples.
        seed: the error's seed.
        period: the control period [s].
        spread: standard deviation of the error added to the matched ``x`` and ``xi`` (in
            their units: rad, rad/s, and the compensator's).
    """
    c = prep.controller
    ref_t = prep.reference
    t = np.linspace(ref_t.knots[0], ref_t.knots[-1], samples + 2)[1:-1]
    rng = np.random.default_rng(seed)
    xs, xis = [], []
    for tk in t:
        jet = np.asarray(ref_t.jet(float(tk), c.chain_length))
        x, xi = (np.asarray(v, dtype=float).ravel() for v in c.f_matched(jet[:, :-1]))
        xs.append(x + spread * rng.standard_normal(x.size))
        xis.append(xi + spread * rng.standard_normal(xi.size))
    return BenchInputs(
        t=t,
        x=np.array(xs),
        xi=np.array(xis),
        gains=np.asarray(prep.gains, dtype=float).ravel(order="F"),
        period=period,
    )


def planner_feedforward(
    prep: Prepared, inputs: BenchInputs
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The samples' states in deflection coordinates and the planner's feedforward there.

    For a drive that runs only the deviation controller's feedback: ``y = (q, theta - q_E,
    qd, thetad - qd_E)`` of each sample's ``x`` (what its joint torque sensors measure), and
    ``(y_d, xi_d, tau_d, xi_dot_d)`` of ``<name>_feedforward`` at the sample's reference
    jet, both in double as a planner computes them (rad, rad/s, the compensator's units,
    N m).

    Raises:
        ValueError: the controller is not in the deviation realization.
    """
    c = prep.controller
    f_ff, _ = feedforward_split(c)
    model = c.model
    n, el = model.n_joints, list(model.desc.elastic_indices)
    n_e = len(el)
    ys, ffs = [], []
    for tk, x in zip(inputs.t, inputs.x, strict=True):
        y = np.array(x, dtype=float)
        y[n : n + n_e] = x[n : n + n_e] - x[el]
        y[2 * n + n_e :] = x[2 * n + n_e :] - x[n + n_e : 2 * n + n_e][el]
        ys.append(y)
        ref = np.asarray(prep.reference.jet(float(tk), c.chain_length))
        ffs.append(np.concatenate([np.asarray(v, dtype=float).ravel() for v in f_ff(ref)]))
    return np.array(ys), np.array(ffs)
