"""A scenario turned into what the sampled loops read, in one place.

:func:`loop_settings` is the scenario's :class:`~mixedctl.sampled.layout.LoopSettings` for a
robot (resolutions, limits, offsets, filter constants, the estimator's gain), packed by
:func:`scenario_numbers` into the compiled loops' ``sc``; :func:`plant_parameters` is the
true plant's ``p`` (the mismatch and friction); :class:`LoopInputs` is what one run or a
study's samples share, taken by the compiled loop, the batched lanes and the Python mirror.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..control.bernstein import JetTable
from ..errors import DescriptionError
from ..model.description import RobotDescription
from ..model.parametric import drive_friction_coefficients, parameter_vector
from .layout import Layout, LinkSource, LoopSettings
from .plant import loop_plant, stiffness_ratio
from .scenario import Scenario, filter_constant

__all__ = [
    "LoopInputs",
    "check_sensing",
    "layout_of",
    "loop_settings",
    "plant_parameters",
    "position_resolutions",
    "scenario_numbers",
]

FloatArray = NDArray[np.float64]

_LINK_SOURCE = {
    "encoder": LinkSource.ENCODER,
    "torque": LinkSource.TORQUE,
    "motor": LinkSource.MOTOR,
}


@dataclass(frozen=True)
class LoopInputs:
    """What the runs of one controller share (a single run, or every sample of a study).

    Attributes:
        kind: the controller (its index in ``sampled/kinds.py``'s ``KINDS``).
        xi0: initial compensator state (the kind's ``xi_dim``).
        sc: the packed loop settings (:func:`scenario_numbers`).
        table: reference tables.
        gains: the controller's gains ``(N, n_gains)``.
        n_periods: controller periods per run.
        n_bins: time bins of a study's error envelope (0: none).
    """

    kind: int
    xi0: FloatArray
    sc: FloatArray
    table: JetTable
    gains: FloatArray
    n_periods: int
    n_bins: int = 0


def link_source(scenario: Scenario) -> LinkSource:
    """Where the scenario's loop reads its elastic joints' link positions."""
    return _LINK_SOURCE[scenario.link_position]


def layout_of(desc: RobotDescription) -> Layout:
    """The packed layout of ``sc`` for the robot ``desc``."""
    return Layout(n=desc.n_joints, ne=len(desc.elastic_indices), n_par=parameter_vector(desc).size)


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
                scenario.source,
                f"torque_sensors.offset[{k}]",
                f"joint {joint.name} is rigid: it has no torque sensor",
            )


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


def loop_settings(
    scenario: Scenario, desc: RobotDescription, *, gain: FloatArray | None = None
) -> LoopSettings:
    """The loop's settings for ``scenario`` on ``desc``; ``gain`` the estimator's ``L``.

    ``L`` is ``NX x (N + N_e)`` (zeros without an estimator); the estimator's model takes
    the description's nominal parameters. An infinite torque limit is packed as 1e300.

    Raises:
        DescriptionError: a torque sensor offset given for a rigid joint.
        ValueError: the scenario has an estimator and no ``gain`` was given, or ``gain``
            has the wrong shape.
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
    return LoopSettings(
        T=scenario.period,
        n_sub=scenario.plant_substeps,
        exact=scenario.compensator == "exact",
        delay=scenario.delay != 0,
        alpha=alpha,
        sd_q=scenario.noise[0],
        sd_theta=scenario.noise[1],
        sd_qd=scenario.noise[2],
        sd_thetad=scenario.noise[3],
        midpoint=scenario.hold == "midpoint",
        link_src=link_source(scenario),
        tau_res=0.0 if sensors is None else sensors.resolution,
        tau_sd=0.0 if sensors is None else sensors.noise,
        tau_alpha=tau_alpha,
        estimator=scenario.estimator is not None,
        res_q=np.array(res_q, dtype=float),
        res_theta=np.array(res_th, dtype=float),
        tau_limit=np.array(
            [v if math.isfinite(v) else 1e300 for v in scenario.torque_limit], dtype=float
        ),
        tau_offset=np.array(offsets, dtype=float),
        gain=gain_rows,
        p_est=parameter_vector(desc),
    )


def scenario_numbers(
    scenario: Scenario, desc: RobotDescription, *, gain: FloatArray | None = None
) -> FloatArray:
    """The compiled loops' ``sc``: :func:`loop_settings` packed by :func:`layout_of`.

    Raises:
        DescriptionError: a torque sensor offset given for a rigid joint.
        ValueError: the scenario has an estimator and no ``gain`` was given.
    """
    return layout_of(desc).pack(loop_settings(scenario, desc, gain=gain))


def plant_parameters(
    scenario: Scenario, desc: RobotDescription, plant: RobotDescription | None = None
) -> FloatArray:
    """The parametric plant's ``p`` for the scenario's mismatch and friction.

    The scenario's friction is unmodeled: it adds to the description's drive friction,
    which the controller knows. With ``plant`` (the scenario's ``plant:``, loaded), the
    library's plant is ``loop_plant(desc, plant)``: the mismatch scales the plant's values, its
    stiffness enters as ``K_plant / K_robot`` and its own drive friction replaces the robot's.
    """
    mm, fr = scenario.mismatch, scenario.friction
    viscous, coulomb = drive_friction_coefficients(desc if plant is None else plant)
    ratio = np.ones(desc.n_joints) if plant is None else stiffness_ratio(desc, plant)
    return parameter_vector(
        desc if plant is None else loop_plant(desc, plant),
        mass=1.0 + np.asarray(mm.link_mass),
        inertia=1.0 + np.asarray(mm.link_inertia),
        rotor=1.0 + np.asarray(mm.rotor_inertia),
        stiffness=ratio * (1.0 + np.asarray(mm.stiffness)),
        viscous=viscous + np.asarray(fr.viscous),
        coulomb=coulomb + np.asarray(fr.coulomb),
        damping=np.asarray(fr.spring_damping),
        payload_mass=mm.payload_mass,
        payload_com=mm.payload_com,
        coulomb_speed=fr.coulomb_speed,
    )
