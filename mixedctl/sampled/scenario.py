"""Scenario files: how a run departs from the ideal loop (``simulate --scenario FILE``).

A scenario is a YAML mapping (every key optional)::

    rate: 1000               # controller rate [Hz]; the torque is held between samples (ZOH)
    plant_substeps: 10       # RK4 steps of the plant per controller period
    compensator: exact       # xi update per period: exact (integrator chains, top held) | euler
    hold: midpoint           # the held torque: midpoint (computed for the middle of its hold
                             #   from the state and reference predicted with the controller's
                             #   own model; exact and reduced) | plain (this sample's)
    delay: 0                 # samples of computation delay (0 or 1)
    encoders:                # counts per revolution; absent: exact positions
      link: 1048576          #   link side, every revolute joint's q
      linear: 1000000        #   link side of prismatic joints [counts per metre]
      motor: 16384           #   motor side (before the gear), every elastic joint's theta
    torque_sensors:          # link-side joint torque sensors of the elastic joints, reading
                             #   tau_J = K (theta - q) of the plant's spring (defaults below)
      resolution: 0.01       #   quantization step [N m, or N]
      noise: 0.01            #   Gaussian standard deviation [N m, or N]
      bandwidth: none        #   first-order low-pass [Hz] per sample, or none
      offset: 0              #   bias [N m, or N], a number or one per joint (rigid: 0)
    estimator: {torque_noise: 1.0}   # a Kalman filter on the model (control/estimator.py)
                             #   gives the controllers the state (in place of the velocity
                             #   estimate); torque_noise: the unmodeled torque's standard
                             #   deviation per period [N m], its process noise
    link_position: encoder   # how the loop knows the elastic joints' link positions: encoder
                             #   (link encoders), torque (theta - tau_J / K, K the model's,
                             #   from the torque sensors) or motor (theta); with torque or
                             #   motor the rigid joints are read by their motor encoders
    noise: {q: 0, theta: 0, qd: 0, thetad: 0}   # Gaussian standard deviations [rad, rad/s]
    velocity: measured       # measured (true + noise) | {filter_hz: 200}: finite difference of
                             #   the measured positions through a first-order filter
    torque_limit: 50         # |tau_i| <= limit [N m or N], a number or one per joint
    friction:                # unmodeled (the plant only; added to the description's drive
                             #   friction, which the controller knows); numbers or per joint
      viscous: 0             #   motor viscous friction [N m s/rad]
      coulomb: 0             #   motor Coulomb friction [N m], smoothed as
                             #   v / sqrt(v^2 + coulomb_speed^2)
      coulomb_speed: 1e-3    #   [rad/s]
      spring_damping: 0      #   D (thetad - qd) in each elastic joint [N m s/rad]
    mismatch:                # plant parameters against the controller's (relative errors)
      link_mass: 0.1         #   m_i (1 + 0.1), a number or one per joint
      link_inertia: 0        #   I_i (1 + .)
      stiffness: 0           #   K_i (1 + .)
      rotor_inertia: 0       #   the rotor, axial I_m and transverse I_t, (1 + .)
      payload: {mass: 0, com: [0, 0, 0]}   # point mass [kg] in the tip link's frame [m]
    seed: 1                  # noise generator seed (runs are deterministic)
    start: description       # at rest at the description's initial_q (its initial error), or
                             #   reference: at rest at the reference's start (no error)
    t_final: 2               # [s] (default: the description's)
    controllers: [exact, reduced, rigid, pd, inverse, passivity]   # absent: the recommended
                             #   one: exact with exact measurements and the model as plant,
                             #   else inverse (control/inversion.py)
    pd: {kp: ..., kd: ...}   # motor PD gains per joint (default from the poles)
    montecarlo: ...          # what varies between samples (mixedctl montecarlo; sampled/study.py)
    plant: true.yaml         # the plant as a description of its own (the same arm, its own
                             #   masses, inertias, rotors, stiffness, friction; mismatch and
                             #   friction apply to it; sampled/plant.py); absent: the robot's

Every problem is one ``DescriptionError`` naming the file and the key.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import DescriptionError
from ..model.reader import Reader, read_text
from ..model.strict_yaml import load_yaml
from .kinds import EXACT, NAMES, RECOMMENDED
from .study import RELATIVE, Study, parse_study

__all__ = [
    "CONTROLLERS",
    "LINK_POSITIONS",
    "Friction",
    "Mismatch",
    "Scenario",
    "TorqueSensors",
    "filter_constant",
    "load_scenario",
    "parse_scenario",
]

CONTROLLERS = NAMES  # the kinds of kinds.py
_KEYS = ("rate", "plant_substeps", "compensator", "delay", "encoders", "noise", "velocity",
         "torque_limit", "friction", "mismatch", "seed", "t_final", "controllers",
         "pd", "start", "hold", "montecarlo", "torque_sensors", "link_position",
         "estimator", "plant")  # fmt: skip
LINK_POSITIONS = ("encoder", "torque", "motor")
# Joint torque sensor defaults: a strain-gauge sensor read by a 16-bit converter over about
# +-300 N m of range is 0.01 N m per count; the noise is taken as one count. These are of the
# order of the torque-controlled arms' sensors (DLR LWR III, KUKA LBR iiwa, Franka), not any
# one datasheet's figures: set them from the sensor you have.
TORQUE_SENSOR_DEFAULTS = {"resolution": 0.01, "noise": 0.01, "bandwidth": None, "offset": 0.0}
_MAX_BYTES = 1 << 20


@dataclass(frozen=True)
class Friction:
    """Unmodeled friction and spring damping of the plant (per joint, joint order).

    Attributes:
        viscous: motor viscous coefficient [N m s/rad] (on ``thetad``, or ``qd`` when rigid).
        coulomb: motor Coulomb level [N m], as ``coulomb v / sqrt(v^2 + coulomb_speed^2)``.
        coulomb_speed: smoothing speed [rad/s].
        spring_damping: ``D_i`` of ``D_i (thetad_i - qd_i)`` in elastic joints [N m s/rad].
    """

    viscous: tuple[float, ...]
    coulomb: tuple[float, ...]
    coulomb_speed: float
    spring_damping: tuple[float, ...]


@dataclass(frozen=True)
class TorqueSensors:
    """Link-side joint torque sensors of the elastic joints (``tau_J = K (theta - q)``).

    Attributes:
        resolution: quantization step [N m or N] (0: none).
        noise: Gaussian standard deviation [N m or N].
        bandwidth: cutoff of a first-order low-pass applied per sample [Hz], or ``None``.
        offset: constant bias per joint [N m or N] (joint order; 0 for rigid joints).
    """

    resolution: float
    noise: float
    bandwidth: float | None
    offset: tuple[float, ...]


@dataclass(frozen=True)
class Mismatch:
    """Relative errors of the plant's parameters against the controller's (joint order).

    Attributes:
        link_mass: ``m_i`` becomes ``m_i (1 + link_mass_i)``.
        link_inertia: the inertia tensor of link ``i`` becomes ``I_i (1 + link_inertia_i)``.
        stiffness: ``K_i (1 + stiffness_i)``.
        rotor_inertia: the rotor as one body: ``I_m (1 + rotor_inertia_i)`` (``J``, ``S`` and
            the spin part of ``B``) and its transverse ``I_t`` by the same factor.
        payload_mass: point mass at the tip [kg], unknown to the controller.
        payload_com: its position in the tip link's frame [m].
    """

    link_mass: tuple[float, ...]
    link_inertia: tuple[float, ...]
    stiffness: tuple[float, ...]
    rotor_inertia: tuple[float, ...]
    payload_mass: float
    payload_com: tuple[float, float, float]


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario (see the module docstring for the keys and units).

    Attributes:
        source: the file it came from.
        rate: controller rate [Hz].
        plant_substeps: plant RK4 steps per period.
        compensator: ``exact`` or ``euler``.
        delay: samples of computation delay (0 or 1).
        link_counts: link encoder counts per revolution of revolute joints (``None``: exact).
        linear_counts: link encoder counts per metre of prismatic joints (``None``: exact).
        motor_counts: motor encoder counts per motor revolution (``None``: exact).
        noise: standard deviations ``(q, theta, qd, thetad)`` [rad, rad, rad/s, rad/s].
        filter_hz: ``None`` for measured velocities, else the cutoff of the filtered
            finite difference [Hz].
        torque_limit: per joint [N m or N] (``inf``: none).
        friction: unmodeled friction.
        mismatch: parameter errors.
        seed: noise seed.
        t_final: run length [s] (``None``: the description's).
        controllers: which controllers to run, in order.
        pd_gains: ``(kp, kd)`` per joint, or ``None`` for the default from the poles.
        start: ``description`` (its initial configuration) or ``reference`` (its start).
        hold: ``midpoint`` or ``plain`` (see the module docstring).
        study: the ``montecarlo`` section, or ``None``.
        torque_sensors: the joint torque sensors, or ``None``.
        link_position: ``encoder``, ``torque`` or ``motor`` (see the module docstring).
        recommended: the project's controller for this scenario: ``exact`` when the loop
            measures the state exactly and the plant is the model, else ``inverse``.
        controllers_given: whether the file named the controllers (else they are
            ``(recommended,)``).
        estimator: the Kalman filter's ``torque_noise`` [N m], or ``None`` for the measured
            positions and the velocity estimate.
        plant: the plant description's path (``sampled/plant.py``), or ``None``: the robot's.
    """

    source: str
    rate: float
    plant_substeps: int
    compensator: str
    delay: int
    link_counts: float | None
    motor_counts: float | None
    noise: tuple[float, float, float, float]
    filter_hz: float | None
    torque_limit: tuple[float, ...]
    friction: Friction
    mismatch: Mismatch
    seed: int
    t_final: float | None
    controllers: tuple[str, ...]
    pd_gains: tuple[tuple[float, ...], tuple[float, ...]] | None
    start: str = "description"
    hold: str = "midpoint"
    linear_counts: float | None = None
    study: Study | None = None
    torque_sensors: TorqueSensors | None = None
    link_position: str = "encoder"
    recommended: str = "exact"
    controllers_given: bool = True
    estimator: float | None = None
    plant: str | None = None

    @property
    def period(self) -> float:
        """Controller period [s]."""
        return 1.0 / self.rate


def load_scenario(path: str | Path, *, n_joints: int) -> Scenario:
    """Read and validate a scenario file for a robot of ``n_joints`` joints."""
    source = str(path)
    try:
        text = read_text(path, limit=_MAX_BYTES)
    except OSError as exc:
        raise DescriptionError(source, "", f"cannot read file: {exc.strerror or exc}") from None
    return parse_scenario(load_yaml(text, source), source, n_joints=n_joints)


def _relative(r: Reader, data: Mapping[str, Any], name: str, key: str, n: int) -> tuple[float, ...]:
    values = r.per_joint(data.get(name, 0.0), f"{key}.{name}", n, nonnegative=False, limit=10.0)
    for k, v in enumerate(values):
        if v <= -1.0:
            raise r.fail(f"{key}.{name}" + (f"[{k}]" if len(set(values)) > 1 else ""),
                         "relative error must be > -1 (a positive parameter)")  # fmt: skip
    return values


def _counts(r: Reader, value: object, key: str) -> float | None:
    if value is None:
        return None
    counts = r.number(value, key, positive=True, limit=2.0**40)
    if counts < 4 or counts != math.floor(counts):
        raise r.fail(key, "must be a whole number of counts per revolution, at least 4")
    return counts


def parse_scenario(data: object, source: str, *, n_joints: int) -> Scenario:
    """Validate a parsed scenario mapping (see the module docstring)."""
    r = Reader(source)
    top = r.mapping({} if data is None else data, "", _KEYS)
    n = n_joints
    rate = r.number(top.get("rate", 1000.0), "rate", positive=True, limit=1e7)
    if rate < 1.0:
        raise r.fail("rate", "must be at least 1 Hz")
    substeps = r.integer(top.get("plant_substeps", 10), "plant_substeps", low=1, high=10_000)
    compensator = r.choice(top.get("compensator", "exact"), "compensator", ("exact", "euler"))
    delay = r.integer(top.get("delay", 0), "delay", low=0, high=1)
    enc = r.mapping(top.get("encoders", {}) or {}, "encoders", ("link", "linear", "motor"))
    noise_map = r.mapping(top.get("noise", {}) or {}, "noise", ("q", "theta", "qd", "thetad"))
    noise = tuple(r.number(noise_map.get(k, 0.0), f"noise.{k}", nonnegative=True, limit=10.0)
                  for k in ("q", "theta", "qd", "thetad"))  # fmt: skip
    filter_hz = _velocity(r, top.get("velocity", "measured"), rate)
    limit_raw = top.get("torque_limit")
    limits = (math.inf,) * n if limit_raw is None else r.per_joint(limit_raw, "torque_limit", n)
    for k, v in enumerate(limits):
        if not v > 0:
            raise r.fail("torque_limit" + (f"[{k}]" if isinstance(limit_raw, list) else ""),
                         "must be > 0")  # fmt: skip
    fr = r.mapping(top.get("friction", {}) or {}, "friction",
                   ("viscous", "coulomb", "coulomb_speed", "spring_damping"))  # fmt: skip
    friction = Friction(
        viscous=r.per_joint(fr.get("viscous", 0.0), "friction.viscous", n),
        coulomb=r.per_joint(fr.get("coulomb", 0.0), "friction.coulomb", n),
        coulomb_speed=r.number(
            fr.get("coulomb_speed", 1e-3), "friction.coulomb_speed", positive=True, limit=1e3
        ),
        spring_damping=r.per_joint(fr.get("spring_damping", 0.0), "friction.spring_damping", n),
    )
    mismatch = _mismatch(r, top.get("mismatch", {}) or {}, n)
    seed = r.integer(top.get("seed", 1), "seed", low=0, high=2**63 - 1)
    t_raw = top.get("t_final")
    t_final = None if t_raw is None else r.number(t_raw, "t_final", positive=True, limit=1e5)
    sensors = (_torque_sensors(r, top["torque_sensors"], n, rate)
               if "torque_sensors" in top else None)  # fmt: skip
    link_position = r.choice(top.get("link_position", "encoder"), "link_position",
                             LINK_POSITIONS)  # fmt: skip
    if link_position == "torque" and sensors is None:
        raise r.fail("link_position", "torque needs torque_sensors")
    if sensors is not None and link_position != "torque":
        raise r.fail("torque_sensors", "unused unless link_position is torque")
    if link_position != "encoder" and (enc.get("link") is not None
                                       or enc.get("linear") is not None):  # fmt: skip
        raise r.fail("encoders.link" if enc.get("link") is not None else "encoders.linear",
                     f"unused with link_position {link_position} (no link encoders)")  # fmt: skip
    estimator = None
    if "estimator" in top:
        spec = r.mapping(top["estimator"], "estimator", ("torque_noise",))
        estimator = r.number(spec.get("torque_noise", 1.0), "estimator.torque_noise",
                             positive=True, limit=1e6)  # fmt: skip
        if "velocity" in top:
            raise r.fail("velocity", "unused with estimator (it estimates the velocities)")
    plant = _plant(r, top.get("plant"), source)
    if plant is not None and estimator is not None:
        raise r.fail("plant", "unused with estimator (the estimator's model would be the plant)")
    ideal = (not enc and sensors is None and link_position == "encoder" and filter_hz is None
             and not any(noise) and "montecarlo" not in top and plant is None
             and _is_model(mismatch, friction))  # fmt: skip
    recommended = EXACT if ideal else RECOMMENDED
    given = "controllers" in top
    controllers = _controllers(r, top["controllers"]) if given else (recommended,)
    pd_gains = _pd(r, top.get("pd"), n)
    study = None
    if "montecarlo" in top:
        study = parse_study(r, top["montecarlo"], n, controllers, known=CONTROLLERS)
        for group, dist in study.perturb.items():
            worst = tuple(3.0 * v if dist.kind == "normal" else v for v in dist.scale)
            if group in RELATIVE and any(
                1.0 + m - w <= 0.0 for m, w in zip(getattr(mismatch, group), worst, strict=True)
            ):
                raise r.fail(f"montecarlo.perturb.{group}",
                             "with mismatch the parameter can reach 0 or below")  # fmt: skip
    return Scenario(
        torque_sensors=sensors, link_position=link_position, recommended=recommended,
        estimator=estimator, plant=plant,
        controllers_given=given, source=source, rate=rate, plant_substeps=substeps,
        compensator=compensator, delay=delay,
        link_counts=_counts(r, enc.get("link"), "encoders.link"),
        motor_counts=_counts(r, enc.get("motor"), "encoders.motor"),
        linear_counts=_counts(r, enc.get("linear"), "encoders.linear"),
        noise=(noise[0], noise[1], noise[2], noise[3]), filter_hz=filter_hz,
        torque_limit=limits, friction=friction, mismatch=mismatch, seed=seed, t_final=t_final,
        controllers=controllers, pd_gains=pd_gains,
        start=r.choice(top.get("start", "description"), "start", ("description", "reference")),
        hold=r.choice(top.get("hold", "midpoint"), "hold", ("midpoint", "plain")), study=study,
    )  # fmt: skip


def _plant(r: Reader, value: object, source: str) -> str | None:
    """The plant description's path (relative to the scenario file), or ``None``."""
    if value is None:
        return None
    if not isinstance(value, str) or not value:
        raise r.fail("plant", "must be a description file's name (relative to this file)")
    return str(Path(source).parent / value)


def _is_model(mismatch: Mismatch, friction: Friction) -> bool:
    """Whether the plant is the controller's model (no parameter error, no friction)."""
    groups = (mismatch.link_mass, mismatch.link_inertia, mismatch.stiffness,
              mismatch.rotor_inertia, friction.viscous, friction.coulomb,
              friction.spring_damping)  # fmt: skip
    return mismatch.payload_mass == 0 and not any(v for g in groups for v in g)


def _torque_sensors(r: Reader, value: object, n: int, rate: float) -> TorqueSensors:
    spec = r.mapping(value, "torque_sensors", tuple(TORQUE_SENSOR_DEFAULTS))
    d = TORQUE_SENSOR_DEFAULTS
    res = r.number(spec.get("resolution", d["resolution"]), "torque_sensors.resolution",
                   nonnegative=True, limit=1e4)  # fmt: skip
    noise = r.number(spec.get("noise", d["noise"]), "torque_sensors.noise", nonnegative=True,
                     limit=1e4)  # fmt: skip
    raw = spec.get("bandwidth", d["bandwidth"])
    bandwidth = None
    if raw is not None and raw != "none":
        bandwidth = _cutoff(r, raw, "torque_sensors.bandwidth", rate)
    offset = r.per_joint(spec.get("offset", d["offset"]), "torque_sensors.offset", n,
                         nonnegative=False, limit=1e4)  # fmt: skip
    return TorqueSensors(resolution=res, noise=noise, bandwidth=bandwidth, offset=offset)


def filter_constant(hz: float, period: float) -> float:
    """The per-sample constant ``1 - exp(-2 pi f T)`` of a first-order low-pass.

    By ``expm1``: ``1 - exp(-x)`` rounds to 0 for ``x`` below about 1e-16 (a filter of 1e-14 Hz
    at 1 kHz), and 0 is what the loop reads as "no filter".
    """
    return -math.expm1(-2.0 * math.pi * hz * period)


def _cutoff(r: Reader, raw: object, key: str, rate: float) -> float:
    """A filter's cutoff [Hz]: below half the rate, and a constant per sample above 0."""
    hz = r.number(raw, key, positive=True, limit=1e7)
    if hz >= rate / 2:
        raise r.fail(key, f"must be below half the rate ({rate / 2:g} Hz)")
    if not filter_constant(hz, 1.0 / rate) > 0.0:
        raise r.fail(key, f"{hz:g} Hz is a filter constant of 0 per sample at {rate:g} Hz "
                     "(the filter would never move)")  # fmt: skip
    return hz


def _velocity(r: Reader, value: object, rate: float) -> float | None:
    if value == "measured":
        return None
    if isinstance(value, str):
        raise r.fail("velocity", f"must be measured or {{filter_hz: ...}}, got {value!r}")
    spec = r.mapping(value, "velocity", ("filter_hz",))
    return _cutoff(r, r.require(spec, "filter_hz", "velocity"), "velocity.filter_hz", rate)


def _mismatch(r: Reader, value: object, n: int) -> Mismatch:
    keys = ("link_mass", "link_inertia", "stiffness", "rotor_inertia", "payload")
    mm = r.mapping(value, "mismatch", keys)
    payload = r.mapping(mm.get("payload", {}) or {}, "mismatch.payload", ("mass", "com"))
    mass = r.number(payload.get("mass", 0.0), "mismatch.payload.mass", nonnegative=True,
                    limit=1e4)  # fmt: skip
    com = r.vector(payload.get("com", [0.0, 0.0, 0.0]), "mismatch.payload.com", 3, limit=100.0)
    return Mismatch(
        link_mass=_relative(r, mm, "link_mass", "mismatch", n),
        link_inertia=_relative(r, mm, "link_inertia", "mismatch", n),
        stiffness=_relative(r, mm, "stiffness", "mismatch", n),
        rotor_inertia=_relative(r, mm, "rotor_inertia", "mismatch", n),
        payload_mass=mass,
        payload_com=(com[0], com[1], com[2]),
    )


def _controllers(r: Reader, value: object) -> tuple[str, ...]:
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not items:
        raise r.fail("controllers", f"must be a non-empty list of {', '.join(CONTROLLERS)}")
    names = tuple(r.choice(v, f"controllers[{k}]", CONTROLLERS) for k, v in enumerate(items))
    if len(set(names)) != len(names):
        raise r.fail("controllers", "lists a controller twice")
    return names


def _pd(r: Reader, value: object, n: int) -> tuple[tuple[float, ...], tuple[float, ...]] | None:
    if value is None:
        return None
    spec = r.mapping(value, "pd", ("kp", "kd"))
    kp = r.per_joint(r.require(spec, "kp", "pd"), "pd.kp", n, limit=1e9)
    kd = r.per_joint(r.require(spec, "kd", "pd"), "pd.kd", n, limit=1e9)
    return kp, kd
