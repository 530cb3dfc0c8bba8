"""Closed loops on MuJoCo's plant: the exactness check and a scenario's real loop.

- :func:`continuous_simulator`: the continuous closed loop (RK4 of plant and compensator at
  a fine step, the controller at every stage) with MuJoCo's ``mj_forward`` as the plant's
  accelerations: the same run as ``sim/simulate.py`` with another plant, for
  ``sim/verify.py``'s comparison with the linear error dynamics.
- :func:`mujoco_scenario`: a scenario's sampled loop (``sim/sampled_loop.py``: its sensors,
  hold, delay, saturation and compensator update) with the generated C library as the
  controller and MuJoCo's RK4 (``mj_step``) as the plant, the torque held over each period.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.controller import Controller
from ..control.coordinates import loop_state
from ..control.prepare import Prepared
from ..control.trajectory import Reference
from ..errors import DescriptionError
from ..model.description import RobotDescription
from ..sampled.inputs import layout_of
from ..sampled.scenario import Scenario
from ..sim.runtime import CompiledRobot
from ..sim.sampled import SampledRun
from ..sim.sampled_loop import rk4_periods, sensed_loop
from ..sim.scenario_run import sampled_run, scenario_inputs
from ..sim.simulate import SimulationResult, result_from_states
from .mjcf import Mjcf, PlantExtras, RigidRotors, mjcf_model
from .plant import MujocoPlant, compile_mjcf

__all__ = [
    "ConstraintLog",
    "MujocoRun",
    "ScenarioModel",
    "continuous_simulator",
    "mujoco_scenario",
    "scenario_mjcf",
    "scenario_plant",
]

FloatArray = NDArray[np.float64]
# ``(tau, xi_dot) = law(x, xi, ref)`` for the continuous loop
ContinuousLaw = Callable[[FloatArray, FloatArray, FloatArray], tuple[FloatArray, FloatArray]]


def continuous_simulator(
    controller: Controller,
    accelerations: Callable[[FloatArray, FloatArray], FloatArray],
    gains: FloatArray,
    *,
    law: ContinuousLaw | None = None,
) -> Callable[[Reference, FloatArray, FloatArray, float, float], SimulationResult]:
    """``simulator(reference, x0, xi0, step, t_final)`` of ``sim/verify.py`` on MuJoCo.

    Classic RK4 of ``(x, xi)``: the controller (``law``, default the CasADi graph
    ``f_controller``) at each stage with the reference jet at that stage's time, and
    ``accelerations(x, tau) -> x_dot`` for the plant (``MujocoPlant.accelerations``, or
    another model's ``x_dot`` to compare with).
    """

    def default(x: FloatArray, xi: FloatArray, ref: FloatArray) -> tuple[FloatArray, FloatArray]:
        tau, xi_dot = controller.f_controller(x, xi, ref, gains)
        return np.asarray(tau, dtype=float).ravel(), np.asarray(xi_dot, dtype=float).ravel()

    control = law or default
    nx = controller.model.n_state

    def rate(z: FloatArray, ref: FloatArray) -> tuple[FloatArray, FloatArray]:
        tau, xi_dot = control(z[:nx], z[nx:], ref)
        return np.concatenate([accelerations(z[:nx], tau), xi_dot]), tau

    def run(
        reference: Reference, x0: FloatArray, xi0: FloatArray, step: float, t_final: float
    ) -> SimulationResult:
        steps = round(t_final / step)
        t: FloatArray = np.arange(steps + 1, dtype=float) * step
        table = reference.table(controller.chain_length)
        jets, half = table.jet(t), table.jet(np.asarray(t[:-1] + step / 2, dtype=float))
        z = np.concatenate([x0, xi0])
        zs, taus = np.zeros((steps + 1, z.size)), np.zeros((steps + 1, controller.model.n_joints))
        zs[0] = z
        start = time.perf_counter()
        for k in range(steps):
            k1, taus[k] = rate(z, jets[k])
            k2, _ = rate(z + step / 2 * k1, half[k])
            k3, _ = rate(z + step / 2 * k2, half[k])
            k4, _ = rate(z + step * k3, jets[k + 1])
            z = z + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            zs[k + 1] = z
        taus[-1] = rate(z, jets[-1])[1]
        big_x = np.array([loop_state(controller, s[:nx], s[nx:]) for s in zs])
        return result_from_states(
            controller, t, big_x, taus, jets[:, :, 0], time.perf_counter() - start
        )

    return run


def scenario_plant(
    desc: RobotDescription, scenario: Scenario
) -> tuple[RobotDescription, PlantExtras]:
    """The true plant of ``scenario`` as a description and its extras (MuJoCo's plant).

    The mismatch scales masses, inertias, stiffnesses and rotors (a rotor is a body: its axial
    and transverse inertia, as in the project's plant); the payload is a point mass in
    the tip link's frame; viscous friction and spring damping are MuJoCo's joint and tendon
    damping.

    Raises:
        DescriptionError: Coulomb friction (MuJoCo's dry friction is another model).
    """
    mm, fr = scenario.mismatch, scenario.friction
    if any(v != 0.0 for v in fr.coulomb):
        raise DescriptionError(
            scenario.source,
            "friction.coulomb",
            "MuJoCo's plant has no smoothed Coulomb friction; set it to 0",
        )
    joints = []
    for i, j in enumerate(desc.joints):
        inertia = tuple(
            tuple(v * (1.0 + mm.link_inertia[i]) for v in row) for row in j.link.inertia
        )
        factor = 1.0 + mm.rotor_inertia[i]
        motor = replace(
            j.motor,
            rotor_inertia=j.motor.rotor_inertia * factor,
            rotor_transverse_inertia=j.motor.rotor_transverse_inertia * factor,
        )
        link = replace(j.link, mass=j.link.mass * (1.0 + mm.link_mass[i]), inertia=inertia)  # type: ignore[arg-type]
        stiffness = None if j.stiffness is None else j.stiffness * (1.0 + mm.stiffness[i])
        joints.append(replace(j, link=link, motor=motor, stiffness=stiffness))
    extras = PlantExtras(
        viscous=tuple(fr.viscous),
        spring_damping=tuple(fr.spring_damping),
        payload_mass=mm.payload_mass,
        payload_com=mm.payload_com,
    )
    return replace(desc, joints=tuple(joints)), extras


@dataclass(frozen=True)
class ScenarioModel:
    """A scenario's true plant as MuJoCo runs it.

    Attributes:
        desc: the plant as a description (the mismatch applied).
        mjcf: its MJCF (friction, payload, MuJoCo's step: the period over the substeps).
    """

    desc: RobotDescription
    mjcf: Mjcf


def scenario_mjcf(
    desc: RobotDescription,
    scenario: Scenario,
    *,
    rigid_rotors: RigidRotors = "auto",
    limits: bool = True,
    plane: float | None = None,
) -> ScenarioModel:
    """The MJCF of ``scenario``'s plant, checked by compiling it in MuJoCo (no library needed).

    The description's own model first, so that what it cannot hold names the robot file;
    then the scenario's plant, so that what only its model errors break names the scenario.

    Raises:
        DescriptionError: a model MuJoCo cannot hold or read (its file and key named).
    """
    compile_mjcf(desc, mjcf_model(desc, rigid_rotors=rigid_rotors, limits=limits))
    true_desc, extras = scenario_plant(desc, scenario)
    try:
        mjcf = mjcf_model(
            true_desc,
            rigid_rotors=rigid_rotors,
            limits=limits,
            plane=plane,
            extras=extras,
            timestep=scenario.period / scenario.plant_substeps,
        )
        compile_mjcf(true_desc, mjcf)
    except DescriptionError as exc:
        what = f"the plant it makes: {exc.key}: {exc.message}"
        raise DescriptionError(scenario.source, "mismatch", what) from None
    return ScenarioModel(desc=true_desc, mjcf=mjcf)


@dataclass(frozen=True)
class ConstraintLog:
    """When MuJoCo's constraints acted, sampled at the end of each period.

    Attributes:
        limit_periods: periods each joint spent at a position limit (joint name -> count).
        first_limit: time [s] of the first limit, ``None`` if none.
        contact_periods: periods with the tip on the plane.
        first_contact: time [s] of the first contact, ``None`` if none.
    """

    limit_periods: dict[str, int]
    first_limit: float | None
    contact_periods: int
    first_contact: float | None

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return {
            "limit_periods": dict(self.limit_periods),
            "first_limit": self.first_limit,
            "contact_periods": self.contact_periods,
            "first_contact": self.first_contact,
        }

    def summary(self) -> str:
        """One line."""
        parts = []
        if self.limit_periods:
            joints = ", ".join(f"{k} {v}" for k, v in sorted(self.limit_periods.items()))
            parts.append(f"joint limits active from t = {self.first_limit:g} s ({joints} periods)")
        if self.contact_periods:
            parts.append(
                f"tip contact from t = {self.first_contact:g} s ({self.contact_periods} periods)"
            )
        return "; ".join(parts) if parts else "no joint limit or contact was active"


@dataclass(frozen=True)
class MujocoRun:
    """One controller's run on MuJoCo.

    Attributes:
        run: the states, torques and errors, as the project's plant's runs.
        constraints: when limits and contacts acted.
        qpos: MuJoCo's ``qpos`` at the samples (for rendering).
        mjcf: the model it ran on.
    """

    run: SampledRun
    constraints: ConstraintLog
    qpos: FloatArray
    mjcf: Mjcf


class _Recorder:
    """The true plant's step for ``sensed_loop``: MuJoCo over one period, and what it did."""

    def __init__(self, plant: MujocoPlant, *, period: float, substeps: int) -> None:
        self.plant, self.period, self.substeps = plant, period, substeps
        self.qpos = [plant.data.qpos.copy()]
        self.limit_periods: dict[str, int] = {}
        self.first_limit: float | None = None
        self.contact_periods = 0
        self.first_contact: float | None = None

    def __call__(self, x: FloatArray, tau: FloatArray, k: int) -> FloatArray:
        del x  # MuJoCo's own state is the truth
        x_next = self.plant.advance(tau, period=self.period, substeps=self.substeps)
        self.qpos.append(self.plant.data.qpos.copy())
        active, t = self.plant.contacts(), (k + 1) * self.period
        for name in active.limits:
            self.limit_periods[name] = self.limit_periods.get(name, 0) + 1
            self.first_limit = t if self.first_limit is None else self.first_limit
        if active.contact:
            self.contact_periods += 1
            self.first_contact = t if self.first_contact is None else self.first_contact
        return x_next

    def log(self) -> ConstraintLog:
        return ConstraintLog(
            limit_periods=self.limit_periods,
            first_limit=self.first_limit,
            contact_periods=self.contact_periods,
            first_contact=self.first_contact,
        )


def _compiled(robot: CompiledRobot, symbol: str) -> Any:
    """The library's function of C symbol ``symbol``."""
    return robot.functions[symbol[len(robot.name) + 1 :]]


def _c(*arrays: FloatArray) -> list[FloatArray]:
    return [np.ascontiguousarray(a, dtype=np.float64) for a in arrays]


def _law(f: Any) -> Callable[[FloatArray, FloatArray, FloatArray, FloatArray], Any]:
    return lambda y, xi, ref, gains: tuple(f(*_c(y, xi, ref, gains)))


def _predictor(f: Any) -> Callable[[FloatArray, FloatArray, FloatArray], FloatArray]:
    return lambda big, ref, gains: np.asarray(f(*_c(big, ref, gains))[0], dtype=float)


def mujoco_scenario(
    prep: Prepared,
    robot: CompiledRobot,
    scenario: Scenario,
    *,
    rigid_rotors: RigidRotors = "auto",
    limits: bool = True,
    plane: float | None = None,
    model: ScenarioModel | None = None,
) -> dict[str, MujocoRun]:
    """Every controller of ``scenario`` on MuJoCo's plant, through the compiled library.

    The start, reference, sensors, estimator and gains are those of ``simulate --scenario``
    (``sim/scenario_run.py``); only the plant differs (``scenario_plant``: the mismatch,
    viscous friction and payload; MuJoCo's RK4 at the scenario's substeps). ``model``: the
    plant of :func:`scenario_mjcf` where the command checked it before the build.
    """
    desc = prep.desc
    if model is None:
        model = scenario_mjcf(desc, scenario, rigid_rotors=rigid_rotors, limits=limits, plane=plane)
    true_desc, mjcf = model.desc, model.mjcf
    period, n_sub = scenario.period, scenario.plant_substeps
    inputs = scenario_inputs(prep, robot, scenario)
    p_est = layout_of(desc).unpack(inputs.sc).p_est
    x_dot_p = robot.functions["x_dot_p"]

    def model_step(x_hat: FloatArray, tau: FloatArray) -> FloatArray:
        return rk4_periods(
            lambda a, b, c: x_dot_p(*_c(a, b, c))[0], x_hat, tau, p_est, period, n_sub
        )

    out: dict[str, MujocoRun] = {}
    for name in scenario.controllers:
        _, kind = inputs.kind(name)
        plant = MujocoPlant(true_desc, mjcf)
        plant.reset(inputs.x0)
        recorder = _Recorder(plant, period=period, substeps=n_sub)
        predictor = kind["predictor"]
        readings = np.full((inputs.n_periods, layout_of(desc).n_read), np.nan)
        x, tau = sensed_loop(
            inputs.loop(prep, scenario, name),
            law=_law(_compiled(robot, kind["function"])),
            predictor=None if predictor is None else _predictor(_compiled(robot, predictor)),
            windup=bool(kind["windup"]),
            chains=tuple((a, b) for a, b in kind["chains"]),
            chain_length=int(kind["L"]),
            plant_step=recorder,
            model_step=model_step,
            x0=inputs.x0,
            p=inputs.p,
            seed=scenario.seed,
            desc=desc,
            stop=lambda s: not bool(np.all(np.isfinite(s))),
            read_out=readings,
        )
        if not np.all(np.isfinite(x[-1])):  # the arrays stop at the last finite sample
            x, tau = x[:-1], tau[:-1]
        done = tau.shape[0]
        run = sampled_run(
            name,
            x=x,
            tau=tau,
            done=done,
            inputs=inputs,
            desc=desc,
            period=period,
            readings=readings,
        )
        out[name] = MujocoRun(
            run=run, constraints=recorder.log(), qpos=np.array(recorder.qpos[: done + 1]), mjcf=mjcf
        )
    return out
