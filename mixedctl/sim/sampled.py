"""Sampled-data runs: the compiled loop, its Python mirror, the scenario's numbers.

The compiled loop is ``codegen/sampled_c.py``.
The Python mirror (:func:`sampled_python`) performs the loop of the C with the CasADi graphs
and the same noise stream: the tests hold the compiled loop to it.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..codegen.sampled_c import SC
from ..control.baselines import Baseline
from ..control.bernstein import JetTable
from ..errors import DescriptionError, NumericalFaultError
from ..model.description import RobotDescription
from ..model.parametric import drive_friction_coefficients, parameter_vector
from ..model.scenario import Scenario, filter_constant
from .runtime import CompiledRobot, check_array, check_count, check_finite
from .sampled_loop import estimator_parameters, rk4_periods, sensed_loop

__all__ = [
    "SampledRun",
    "check_loop_arrays",
    "check_sensing",
    "plant_parameters",
    "position_resolutions",
    "require_double",
    "run_compiled",
    "sampled_python",
    "scenario_numbers",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SampledRun:
    """One sampled-data run; row ``k`` of ``x`` at ``t[k] = k T``.

    Attributes:
        controller: which controller ran.
        t: sample times (K+1,) [s].
        x: true plant states at the samples (K+1, NX).
        tau: torque applied over period ``k`` (K, N) [N m or N].
        q_des: desired link coordinates at the samples (K+1, N).
        deflection: ``q_E - theta`` at the samples (K+1, N_e) [rad or m].
        diverged_at: the time [s] the plant state became non-finite (the arrays stop at
            the last finite sample), or ``None``.
    """

    controller: str
    t: FloatArray
    x: FloatArray
    tau: FloatArray
    q_des: FloatArray
    deflection: FloatArray
    diverged_at: float | None = None

    @property
    def error(self) -> FloatArray:
        """Tracking error ``q_d - q`` at the samples (K+1, N)."""
        n = self.q_des.shape[1]
        out: FloatArray = self.q_des - self.x[:, :n]
        return out


_LINK_SOURCE = {"encoder": 0.0, "torque": 1.0, "motor": 2.0}


def check_sensing(scenario: Scenario, desc: RobotDescription) -> None:
    """The sensing checks that need the robot (before anything is built).

    Raises:
        DescriptionError: a torque sensor offset given for a rigid joint.
    """
    sensors = scenario.torque_sensors
    if sensors is None:
        return
    for k, joint in enumerate(desc.joints):
        if not joint.elastic and sensors.offset[k] != 0:
            raise DescriptionError(
                scenario.source, f"torque_sensors.offset[{k}]",
                f"joint {joint.name} is rigid: it has no torque sensor",
            )  # fmt: skip


def position_resolutions(
    scenario: Scenario, desc: RobotDescription
) -> tuple[list[float], list[float]]:
    """The quantization step of every link and motor position channel [rad or m].

    A motor encoder's resolution is ``2 pi / (counts k_r)`` in the joint's unit (``k_r`` in
    rad/m for a prismatic joint). Without link encoders (``link_position`` torque or motor) a
    rigid joint's position is read by its motor encoder (an elastic joint's link channel is
    then 0 here: it is derived).
    """
    two_pi = 2.0 * math.pi

    def motor_res(i: int) -> float:
        counts = scenario.motor_counts
        return 0.0 if counts is None else two_pi / (counts * desc.joints[i].motor.gear_ratio)

    def link_res(i: int) -> float:
        prismatic = desc.joints[i].type == "prismatic"
        if scenario.link_position != "encoder":
            return 0.0 if desc.joints[i].elastic else motor_res(i)
        counts = scenario.linear_counts if prismatic else scenario.link_counts
        return 0.0 if counts is None else (1.0 if prismatic else two_pi) / counts

    return [link_res(i) for i in range(desc.n_joints)], [motor_res(i) for i in desc.elastic_indices]


def scenario_numbers(
    scenario: Scenario, desc: RobotDescription, *, gain: FloatArray | None = None
) -> FloatArray:
    """The C loop's ``sc``: ``SC``, resolutions, limits, offsets, the estimator's numbers.

    After ``SC``: the link and motor resolutions [rad or m] (:func:`position_resolutions`),
    the torque limits and the torque sensor offsets [N m or N], the estimator's gain ``L``
    (row-major ``NX x (N + N_e)``; ``gain``, zeros without an estimator) and its model's
    parameters (the description's nominal ``p``).

    Raises:
        DescriptionError: a torque sensor offset given for a rigid joint.
        ValueError: the scenario has an estimator and no ``gain`` was given.
    """
    check_sensing(scenario, desc)
    res_q, res_th = position_resolutions(scenario, desc)
    sensors = scenario.torque_sensors
    n_pos = desc.n_joints + len(desc.elastic_indices)
    offsets = [0.0] * len(desc.elastic_indices)
    tau_alpha = 0.0
    if sensors is not None:
        offsets = [sensors.offset[i] for i in desc.elastic_indices]
        if sensors.bandwidth is not None:
            tau_alpha = filter_constant(sensors.bandwidth, scenario.period)
    if scenario.estimator is not None and gain is None:
        raise ValueError("the scenario's estimator needs its gain (sim/sensing.py)")
    gain_rows = np.zeros((2 * n_pos, n_pos)) if gain is None else np.asarray(gain, dtype=float)
    if gain_rows.shape != (2 * n_pos, n_pos):
        raise ValueError(f"gain: expected {(2 * n_pos, n_pos)}, got {gain_rows.shape}")
    alpha = 0.0
    if scenario.filter_hz is not None:
        alpha = filter_constant(scenario.filter_hz, scenario.period)
    head = {"T": scenario.period, "n_sub": float(scenario.plant_substeps),
            "exact": 1.0 if scenario.compensator == "exact" else 0.0,
            "delay": float(scenario.delay), "alpha": alpha, "sd_q": scenario.noise[0],
            "sd_theta": scenario.noise[1], "sd_qd": scenario.noise[2],
            "sd_thetad": scenario.noise[3],
            "midpoint": 1.0 if scenario.hold == "midpoint" else 0.0,
            "link_src": _LINK_SOURCE[scenario.link_position],
            "tau_res": 0.0 if sensors is None else sensors.resolution,
            "tau_sd": 0.0 if sensors is None else sensors.noise,
            "tau_alpha": tau_alpha,
            "estimator": 0.0 if scenario.estimator is None else 1.0}  # fmt: skip
    limits = [v if math.isfinite(v) else 1e300 for v in scenario.torque_limit]
    return np.concatenate([
        np.array([head[k] for k in SC] + res_q + res_th + limits + offsets, dtype=float),
        gain_rows.ravel(), parameter_vector(desc),
    ])  # fmt: skip


def plant_parameters(scenario: Scenario, desc: RobotDescription) -> FloatArray:
    """The parametric plant's ``p`` for the scenario's mismatch and friction.

    The scenario's friction is unmodeled: it adds to the description's drive friction,
    which the controller knows.
    """
    mm, fr = scenario.mismatch, scenario.friction
    viscous, coulomb = drive_friction_coefficients(desc)
    return parameter_vector(
        desc,
        mass=1.0 + np.asarray(mm.link_mass),
        inertia=1.0 + np.asarray(mm.link_inertia),
        rotor=1.0 + np.asarray(mm.rotor_inertia),
        stiffness=1.0 + np.asarray(mm.stiffness),
        viscous=viscous + np.asarray(fr.viscous),
        coulomb=coulomb + np.asarray(fr.coulomb),
        damping=np.asarray(fr.spring_damping),
        payload_mass=mm.payload_mass,
        payload_com=mm.payload_com,
        coulomb_speed=fr.coulomb_speed,
    )


def require_double(robot: CompiledRobot, what: str) -> None:
    """Refuse a ``--precision float`` library where the caller passes arrays of doubles.

    Raises:
        NumericalFaultError: the library was built in single precision.
    """
    if robot.dtype is not np.float64:
        raise NumericalFaultError(f"{robot.directory}: {what} needs a double-precision library "
                                  "(this one was built with --precision float)")  # fmt: skip


def check_loop_arrays(
    kind: dict[str, Any], *, n: int, nx: int, x0: object, xi0: object, gains: object
) -> None:
    """The state and gains of controller ``kind`` (its manifest entry), before C reads them.

    ``x0`` is one plant state (``nx`` entries), ``xi0`` the compensator (``xi_dim``),
    ``gains`` ``(N, n_gains)``: a wrong shape would let the C read past the buffer or leave
    entries unread.

    Raises:
        ValueError: the argument named, with the shape expected and the shape given.
    """
    check_array(x0, name="x0", shape=(nx,), dtype=np.float64)
    check_array(xi0, name="xi0", shape=(int(kind["xi_dim"]),), dtype=np.float64)
    check_array(gains, name="gains", shape=(n, int(kind["n_gains"])), dtype=np.float64)
    for array, name in ((x0, "x0"), (xi0, "xi0"), (gains, "gains")):
        check_finite(np.asarray(array), name=name)


def run_compiled(
    robot: CompiledRobot,
    *,
    kind: int,
    x0: FloatArray,
    xi0: FloatArray,
    p: FloatArray,
    sc: FloatArray,
    seed: int,
    table: JetTable,
    gains: FloatArray,
    n_periods: int,
    source: str,
    allow_divergence: bool = False,
) -> tuple[FloatArray, FloatArray, int]:
    """``<name>_sampled_ws`` through ctypes.

    Returns the true states (K+1, NX), the torques (K, N) and the periods completed
    (``n_periods`` unless the run diverged).

    Raises:
        NumericalFaultError: a bad input, or the plant state became non-finite (time and
            entry named) unless ``allow_divergence``.
    """
    d = robot.dims
    require_double(robot, "the sampled-data loop")
    kinds = robot.manifest["sampled"]["kinds"]
    kind = check_count(kind, name="kind", high=len(kinds) - 1)
    check_loop_arrays(kinds[kind], n=d["N"], x0=x0, xi0=xi0, gains=gains, nx=d["NX"])
    check_array(p, name="p", shape=(d["NP"],), dtype=np.float64)
    check_array(sc, name="sc", shape=(d["NSC"],), dtype=np.float64)
    for array, name in ((p, "p"), (sc, "sc")):
        check_finite(array, name=name)
    n_periods = check_count(n_periods, name="n_periods")
    seed = check_count(seed, name="seed", high=2**64 - 1)
    knots, entries = robot.table_arrays(table)
    xi = np.zeros(max(1, d["SAMPLED_NXI"]))
    xi[: xi0.size] = xi0
    x_out = np.zeros((n_periods + 1, d["NX"]))
    tau_out = np.zeros((max(1, n_periods), d["N"]))
    gains_f = np.asfortranarray(gains, dtype=float)
    fault = (ctypes.c_int * 2)()
    work = robot.manifest["sampled"]["work"]
    iw = np.zeros(work["sz_iw"] + 1, dtype=np.int64)
    w = np.zeros(work["sz_w"] + 1)
    p_real = ctypes.POINTER(ctypes.c_double)

    def ptr(a: np.ndarray) -> Any:
        return a.ctypes.data_as(p_real)

    fn = robot.symbol(f"{robot.name}_sampled_ws")
    if fn.argtypes is None:  # once per library (batches call from many threads)
        fn.restype = ctypes.c_int  # before argtypes, which other threads test
        fn.argtypes = [ctypes.c_int, p_real, p_real, p_real, p_real, ctypes.c_ulonglong,
                       ctypes.c_int, ctypes.c_int, p_real, p_real, p_real, ctypes.c_double,
                       ctypes.c_int, p_real, p_real, ctypes.POINTER(ctypes.c_int),
                       ctypes.POINTER(ctypes.c_longlong), p_real]  # fmt: skip
    done = fn(kind, ptr(x0), ptr(xi), ptr(p), ptr(sc), ctypes.c_ulonglong(seed),
              table.n_pieces, table.degree, ptr(knots), ptr(entries), ptr(gains_f),
              ctypes.c_double(0.0), n_periods, ptr(x_out), ptr(tau_out), fault,
              iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)), ptr(w))  # fmt: skip
    if fault[0] == 1 and allow_divergence:
        return x_out[: done + 1], tau_out[:done], done
    if fault[0] != 0:
        what = {1: "non-finite plant state", 3: "unusable reference table",
                5: "bad loop settings"}.get(fault[0], f"fault {fault[0]}")  # fmt: skip
        names = robot.manifest["orderings"]["x"]
        entry = f" in {names[fault[1]]}" if 0 <= fault[1] < len(names) else ""
        raise NumericalFaultError(
            f"{source}: sampled run stopped in period {done + 1} "
            f"(t = {(done + 1) * sc[0]:.6g} s): {what}{entry}"
        )
    return x_out, tau_out[:n_periods], n_periods


def sampled_python(
    baseline: Baseline,
    f_plant: Any,
    *,
    x0: FloatArray,
    xi0: FloatArray,
    p: FloatArray,
    sc: FloatArray,
    seed: int,
    table: JetTable,
    gains: FloatArray,
    n_periods: int,
    desc: RobotDescription,
) -> tuple[FloatArray, FloatArray]:
    """The loop of the generated C with the CasADi graphs (for checks; slow).

    ``baseline`` is the controller (its law, predictor, windup and chains) and ``f_plant``
    the parametric plant's ``x_dot_p(x, tau, p)``, RK4 over each period for the true plant
    (``p``) and for the estimator's model (``sc``'s nominal parameters); the other arguments
    are :func:`mixedctl.sim.sampled_loop.sensed_loop`'s.
    """
    entry = {"xi_dim": baseline.xi_dim, "n_gains": baseline.n_gains}
    nx = 2 * (desc.n_joints + len(desc.elastic_indices))
    check_loop_arrays(entry, n=desc.n_joints, nx=nx, x0=x0, xi0=xi0, gains=gains)
    period, n_sub = float(sc[SC.index("T")]), int(sc[SC.index("n_sub")])
    p_est = estimator_parameters(sc, x0.size)
    predictor = baseline.predictor

    def predict(big: FloatArray, ref: FloatArray, gains: FloatArray) -> FloatArray:
        assert predictor is not None
        return np.asarray(predictor(big, ref, gains)[0], dtype=float).ravel()

    def law(y: FloatArray, xi: FloatArray, ref: FloatArray, g: FloatArray) -> Any:
        return baseline.f(y, xi, ref, g)

    return sensed_loop(
        law=law, predictor=None if predictor is None else predict, windup=baseline.windup,
        chains=baseline.chains, chain_length=baseline.chain_length,
        plant_step=lambda x, tau, _k: rk4_periods(f_plant, x, tau, p, period, n_sub),
        model_step=lambda x, tau: rk4_periods(f_plant, x, tau, p_est, period, n_sub),
        x0=x0, xi0=xi0, p=p, sc=sc, seed=seed, table=table, gains=gains,
        n_periods=n_periods, desc=desc,
    )  # fmt: skip
