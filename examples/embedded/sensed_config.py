"""Write sensed_config.h: the numbers the torque-sensed firmware loop (sensed_loop.c) needs.

The paper's 2R with the sensors of ``scenarios/1khz_torque_sensors.yaml`` (17-bit motor
encoders, joint torque sensor on the elbow, no link encoder) and the Kalman filter
(``estimator: {torque_noise: 1.0}``): the filter's gain L (row-major NX x (N + NE)) and model
parameters, the recommended controller's gains (column-major N x 5), the elbow stiffness and
the sensor resolutions. Run from the project root:
``.venv/bin/python examples/embedded/sensed_config.py`` (``make -C examples/embedded config``).
"""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def header() -> str:
    from mixedctl.sampled.kinds import kind_gains
    from mixedctl.control.prepare import prepare
    from mixedctl.model.parametric import parameter_vector
    from mixedctl.sampled.scenario import load_scenario
    from mixedctl.sim.sensing import estimator_gain

    prep = prepare(ROOT / "robots" / "2r_mixed.yaml")
    c = prep.controller
    sc = load_scenario(ROOT / "scenarios" / "1khz_torque_sensors.yaml", n_joints=2)
    sc = replace(sc, estimator=1.0, filter_hz=None)
    q0 = np.asarray(prep.reference.jet(float(prep.reference.knots[0]), 0)[:, 0], dtype=float)
    gain = estimator_gain(sc, c.model, q0=q0)
    gains = kind_gains("inverse", c.chain_length, c, prep.poles, q0=q0)
    p_est = parameter_vector(prep.desc)
    assert sc.motor_counts is not None and sc.torque_sensors is not None

    def arr(name: str, values: np.ndarray) -> str:
        body = ", ".join(repr(float(v)) for v in values)
        return f"static const casadi_real {name}[{values.size}] = {{{body}}};\n"

    return (
        "/* Written by sensed_config.py (scenarios/1khz_torque_sensors.yaml, estimator\n"
        " * torque_noise 1.0 N m, the 2R's reference start): do not edit. */\n"
        "#ifndef SENSED_CONFIG_H\n#define SENSED_CONFIG_H\n#include \"arm2r.h\"\n"
        f"#define SENSED_K {float(prep.desc.joints[1].stiffness)!r} /* elbow [N m/rad] */\n"
        f"#define SENSED_MOTOR_RES {2 * math.pi / sc.motor_counts!r} /* [rad], k_r = 1 */\n"
        f"#define SENSED_TAU_RES {sc.torque_sensors.resolution!r} /* [N m] */\n"
        f"#define SENSED_NSUB {sc.plant_substeps} /* the filter's RK4 steps per period */\n"
        + arr("sensed_gain", gain.ravel())
        + arr("sensed_p_est", p_est)
        + arr("sensed_gains", gains.ravel(order="F"))
        + "#endif\n"
    )


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent / "sensed_config.h"
    out.write_text(header())
    print(f"wrote {out}")
