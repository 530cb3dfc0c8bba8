"""The single-precision controller on a double-precision plant (issue 29, ``sim/float_loop.py``).

The controller compiled in float (float literals, ``sinf``), the plant and RK4 in double, the
compensator stored in float, from the matched start: the tracking error is the float
controller's rounding. The deviation realization in deflection coordinates is what makes it
usable; the direct realization in motor coordinates is shown losing on the same loop.
Measured (AMD EPYC, gcc 12, step 1e-3): 2R 1.4e-9 (direct 1.4e-6), 3R elbow 4.1e-5 (direct
2.8e-3); BENCHMARKS.md has every shipped arm.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.control.deviation import with_realization
from mixedctl.control.prepare import prepare
from mixedctl.sim.float_loop import build_float_loop, run_float_loop
from mixedctl.sim.simulate import matched_state


def _peak(name: str, realization: str) -> float:
    prep = prepare(ROBOTS_DIR / f"{name}.yaml")
    controller = with_realization(prep.controller, realization)
    loop = build_float_loop(controller)
    x0, xi0 = matched_state(controller, prep.reference)
    run = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                         step=1e-3, t_final=float(prep.reference.knots[-1]))  # fmt: skip
    return float(np.abs(run.error).max())


@pytest.mark.parametrize(("name", "target"), [("2r_mixed", 1e-5), ("3r_elbow", 1e-4)])
def test_float_controller_tracks_on_a_double_plant(name: str, target: float) -> None:
    deviation = _peak(name, "deviation")
    assert deviation < target / 2
    assert deviation > 1e-12  # it is float: a double controller here gives 1e-13 or less
    direct = _peak(name, "direct")
    assert direct > 30 * deviation  # the realization and coordinates are what carry it
