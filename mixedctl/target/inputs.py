"""The bench's samples: states along the robot's own reference, as a running controller sees."""

from __future__ import annotations

import numpy as np

from ..control.prepare import Prepared
from .program import BenchInputs

__all__ = ["sample_inputs"]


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
