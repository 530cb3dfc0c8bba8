"""The estimator's numbers for a scenario: each position channel's noise, the Kalman gain.

``control/estimator.py`` designs the filter on the model; this module says what the loop's
position channels carry (:func:`channel_variance`) and hands the gain to the loop
(:func:`estimator_gain`); :func:`estimator_step` calls the generated filter step.
"""

from __future__ import annotations

import ctypes

import numpy as np
from numpy.typing import NDArray

from ..control.estimator import kalman_gain
from ..model.dynamics import DynamicsModel
from ..sampled.inputs import position_resolutions
from ..sampled.scenario import Scenario
from .runtime import CompiledRobot, check_array, check_count
from .sampled import require_double

__all__ = ["channel_variance", "estimator_gain", "estimator_step"]

FloatArray = NDArray[np.float64]


def channel_variance(scenario: Scenario, model: DynamicsModel) -> FloatArray:
    """Measurement variance of the loop's position channels ``(q, theta)`` [rad^2 or m^2].

    Quantization ``res^2 / 12`` plus the noise variance; an elastic joint's link position
    read as ``theta - tau_J / K`` carries the torque sensor's variance over ``K^2`` and the
    motor encoder's; read as ``theta`` (no link-side sensing) the motor encoder's (its
    deflection is a bias the filter does not know).
    """
    desc = model.desc
    res_q, res_th = position_resolutions(scenario, desc)
    sd_q, sd_th = scenario.noise[0], scenario.noise[1]
    var_th = [r * r / 12.0 + sd_th**2 for r in res_th]
    var_q = [r * r / 12.0 + sd_q**2 for r in res_q]
    sensors = scenario.torque_sensors
    for col, i in enumerate(desc.elastic_indices):
        if scenario.link_position == "motor":
            var_q[i] = var_th[col]
        elif scenario.link_position == "torque" and sensors is not None:
            k = float(desc.joints[i].stiffness or 1.0)
            var_q[i] = var_th[col] + (sensors.resolution**2 / 12.0 + sensors.noise**2) / k**2
    return np.array(var_q + var_th)


def estimator_gain(scenario: Scenario, model: DynamicsModel, *, q0: FloatArray) -> FloatArray:
    """The Kalman gain ``L`` of the scenario's estimator, linearized at ``q0``.

    Raises:
        ValueError: the scenario has no estimator.
    """
    if scenario.estimator is None:
        raise ValueError("the scenario has no estimator")
    design = kalman_gain(
        model,
        q0=q0,
        period=scenario.period,
        torque_noise=scenario.estimator,
        channel_variance=channel_variance(scenario, model),
    )
    return design.gain


def estimator_step(
    robot: CompiledRobot,
    *,
    x_hat: FloatArray,
    y: FloatArray,
    tau: FloatArray,
    gain: FloatArray,
    p_est: FloatArray,
    period: float,
    n_sub: int,
) -> FloatArray:
    """One step of the generated ``<name>_estimator_step`` (``control/estimator.py``).

    Returns the corrected estimate (``x_hat`` predicted over ``period`` with ``tau``, then
    corrected with the measured positions ``y`` through ``gain``).
    """
    require_double(robot, "the estimator step")  # its arrays below are doubles
    d = robot.dims
    n_pos = d["N"] + d["NE"]
    out = np.array(x_hat, dtype=np.float64)
    check_array(out, name="x_hat", shape=(d["NX"],), dtype=np.float64)
    y_in = np.ascontiguousarray(y, dtype=np.float64)
    tau_in = np.ascontiguousarray(tau, dtype=np.float64)
    gain_in = np.ascontiguousarray(gain, dtype=np.float64)  # row-major, as the C reads it
    p_in = np.ascontiguousarray(p_est, dtype=np.float64)
    check_array(y_in, name="y", shape=(n_pos,), dtype=np.float64)
    check_array(tau_in, name="tau", shape=(d["N"],), dtype=np.float64)
    check_array(gain_in, name="gain", shape=(d["NX"], n_pos), dtype=np.float64)
    check_array(p_in, name="p_est", shape=(d["NP"],), dtype=np.float64)
    n_sub = check_count(n_sub, name="n_sub", high=10_000)
    if n_sub < 1 or not period > 0:
        raise ValueError("n_sub must be >= 1 and period > 0")
    work = robot.manifest["sampled"]["work"]
    iw = np.zeros(work["sz_iw"] + 1, dtype=np.int64)
    w = np.zeros(work["sz_w"] + 1)
    p_real = ctypes.POINTER(ctypes.c_double)
    fn = robot.symbol(f"{robot.name}_estimator_step")
    if fn.argtypes is None:
        fn.restype = None
        fn.argtypes = [
            p_real,
            p_real,
            p_real,
            p_real,
            p_real,
            ctypes.c_double,
            ctypes.c_int,
            ctypes.POINTER(ctypes.c_longlong),
            p_real,
        ]
    iw_p = iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong))
    fn(
        out.ctypes.data_as(p_real),
        y_in.ctypes.data_as(p_real),
        tau_in.ctypes.data_as(p_real),
        gain_in.ctypes.data_as(p_real),
        p_in.ctypes.data_as(p_real),
        ctypes.c_double(period),
        n_sub,
        iw_p,
        w.ctypes.data_as(p_real),
    )
    return out
