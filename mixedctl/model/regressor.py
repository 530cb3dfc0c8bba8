"""The mixed model linear in its dynamic parameters: ``Y(z, zd, zdd) pi = F tau``.

``z = (q, theta_E)`` as in ``dynamics.py``: the ``N`` link coordinates and the ``N_e`` motor
coordinates of the elastic joints (joint order, theta on the link side of the gear). The rows
of ``Y`` are the link equations (``N``) then the motor equations of the elastic joints
(``N_e``); ``F`` puts each joint's torque on its motor's row (a rigid joint's motor is its
link). The parameters ``pi``, per joint in joint order:

- the standard parameters of the body that joint moves: its link with every rotor mass,
  rotor transverse inertia and payload it carries (``m`` [kg]; first moments ``m c`` as
  ``hx, hy, hz`` [kg m]; the inertia about the link frame's origin, link axes, as
  ``ixx, ixy, ixz, iyy, iyz, izz`` [kg m^2]);
- its rotor's axial inertia ``I_m`` [kg m^2] (spin ``a^T omega + k_r thetad``);
- elastic joints: the spring's stiffness ``K`` [N m/rad] and damping ``D`` [N m s/rad], the
  torque ``K (q - theta) + D (qd - thetad)`` on the link;
- the drive friction on the motor's speed: viscous [N m s/rad] and Coulomb [N m] (smoothed
  as ``dynamics.smoothed_friction``).

The graphs come from the Lagrangian written in those parameters (each body's kinetic energy
``1/2 m v^2 + v . (omega x h) + 1/2 omega^T I_O omega``), so ``Y`` is exact, not fitted; the
description's own ``pi`` (:func:`nominal_parameters`) gives back the model's equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .description import COULOMB_SPEED, RobotDescription
from .dynamics import smoothed_friction
from .kinematics import forward_kinematics
from .parametric import PARAMETER_GROUPS, parameter_vector

__all__ = [
    "BODY_PARAMETERS",
    "Regressor",
    "build_regressor",
    "nominal_parameters",
    "parameter_names",
    "plant_parameters",
]

FloatArray = NDArray[np.float64]

BODY_PARAMETERS = ("m", "hx", "hy", "hz", "ixx", "ixy", "ixz", "iyy", "iyz", "izz")


@dataclass(frozen=True)
class Regressor:
    """The regressor of one robot.

    Attributes:
        names: ``pi``'s entries, ``<joint>.<parameter>`` (module docstring).
        f_regressor: ``Y = f(z, zd, zdd)``, ``(N + N_e, P)``.
        torque_map: ``F`` (N + N_e, N): the torques' rows.
        speed_map: (N + N_e, N + N_e): each motor's speed (``zd``'s entry) on its equation's
            row (the friction's); zero on an elastic joint's link row.
    """

    names: tuple[str, ...]
    f_regressor: ca.Function
    torque_map: FloatArray
    speed_map: FloatArray

    def evaluate(self, z: FloatArray, zd: FloatArray, zdd: FloatArray) -> FloatArray:
        """``Y`` at one sample (``z``, ``zd``, ``zdd`` of length ``N + N_e``)."""
        return np.asarray(self.f_regressor(z, zd, zdd), dtype=float)


def parameter_names(desc: RobotDescription) -> tuple[str, ...]:
    """The names of ``pi``'s entries in order (module docstring)."""
    names: list[str] = []
    for joint in desc.joints:
        names += [f"{joint.name}.{p}" for p in BODY_PARAMETERS]
        names.append(f"{joint.name}.rotor_inertia")
        if joint.elastic:
            names += [f"{joint.name}.stiffness", f"{joint.name}.spring_damping"]
        names += [f"{joint.name}.viscous", f"{joint.name}.coulomb"]
    return tuple(names)


def _body_about_origin(
    mass: float, com: tuple[float, float, float], inertia: np.ndarray
) -> np.ndarray:
    """``(m, m c, I_O)`` of one body from its mass, centre of mass and inertia about it."""
    c = np.asarray(com, dtype=float)
    i_o = inertia + mass * (float(c @ c) * np.eye(3) - np.outer(c, c))
    return np.array([mass, *(mass * c), i_o[0, 0], i_o[0, 1], i_o[0, 2], i_o[1, 1], i_o[1, 2],
                     i_o[2, 2]])  # fmt: skip


def nominal_parameters(desc: RobotDescription) -> FloatArray:
    """The description's ``pi`` (no payload; spring damping 0; its drive friction)."""
    return plant_parameters(desc, parameter_vector(desc))


def plant_parameters(desc: RobotDescription, p: FloatArray) -> FloatArray:
    """``pi`` of the parametric plant ``p`` (``parametric.py``'s layout).

    Its factors scale each link's own mass and inertia, each rotor's axial and transverse
    inertia (a rotor's mass is not scaled) and each stiffness; friction and spring damping
    are its values; the payload is a point mass of the tip link.
    """
    n, groups = desc.n_joints, len(PARAMETER_GROUPS)
    per = {g: [float(p[groups * i + k]) for i in range(n)] for k, g in enumerate(PARAMETER_GROUPS)}
    payload_mass = float(p[groups * n])
    payload_com = (float(p[groups * n + 1]), float(p[groups * n + 2]), float(p[groups * n + 3]))
    out: list[float] = []
    for i, joint in enumerate(desc.joints, start=1):
        link = joint.link
        own = per["inertia"][i - 1] * np.array(link.inertia, dtype=float)
        body = _body_about_origin(link.mass * per["mass"][i - 1], link.com, own)
        for k, other in enumerate(desc.joints):
            motor = other.motor
            if motor.link != i:
                continue
            a = np.array(motor.axis, dtype=float)
            transverse = motor.rotor_transverse_inertia * (np.eye(3) - np.outer(a, a))
            body = body + _body_about_origin(
                motor.rotor_mass, motor.position, per["rotor"][k] * transverse
            )
        if i == n and payload_mass != 0.0:
            body = body + _body_about_origin(payload_mass, payload_com, np.zeros((3, 3)))
        out += list(body)
        out.append(joint.motor.rotor_inertia * per["rotor"][i - 1])
        if joint.elastic:
            out += [float(joint.stiffness or 0.0) * per["stiffness"][i - 1], per["damping"][i - 1]]
        out += [per["viscous"][i - 1], per["coulomb"][i - 1]]
    return np.array(out, dtype=float)


def build_regressor(desc: RobotDescription) -> Regressor:
    """The regressor's graphs for ``desc`` (module docstring)."""
    n, elastic = desc.n_joints, desc.elastic_indices
    n_e = len(elastic)
    names = parameter_names(desc)
    pi = ca.SX.sym("pi", len(names))
    at = {name: k for k, name in enumerate(names)}
    z, zd, zdd = (ca.SX.sym(s, n + n_e) for s in ("z", "zd", "zdd"))
    q, qd = z[:n], zd[:n]
    motor_speed = [zd[n + elastic.index(i)] if i in elastic else qd[i] for i in range(n)]
    kin = forward_kinematics(desc, q)
    grav = ca.DM(desc.gravity)
    kinetic: ca.SX = ca.SX(0.0)
    potential: ca.SX = ca.SX(0.0)
    for i, joint in enumerate(desc.joints, start=1):
        p = [pi[at[f"{joint.name}.{s}"]] for s in BODY_PARAMETERS]
        m, h = p[0], ca.vertcat(*p[1:4])
        i_o = ca.vertcat(
            ca.horzcat(p[4], p[5], p[6]), ca.horzcat(p[5], p[7], p[8]), ca.horzcat(p[6], p[8], p[9])
        )
        rot, origin = kin.rotations[i], kin.origins[i]
        v_b = ca.mtimes(rot.T, ca.jtimes(origin, q, qd))
        w_b = ca.mtimes(rot.T, ca.mtimes(kin.omega_jacobians[i], qd))
        kinetic = kinetic + 0.5 * m * ca.dot(v_b, v_b) + ca.dot(v_b, ca.cross(w_b, h))
        kinetic = kinetic + 0.5 * ca.dot(w_b, ca.mtimes(i_o, w_b))
        potential = potential - ca.dot(grav, m * origin + ca.mtimes(rot, h))
    for k, joint in enumerate(desc.joints):
        motor = joint.motor
        i_m = pi[at[f"{joint.name}.rotor_inertia"]]
        axis = ca.mtimes(kin.rotations[motor.link], ca.DM(motor.axis))
        carried = ca.dot(axis, ca.mtimes(kin.omega_jacobians[motor.link], qd))
        own = motor.gear_ratio * motor_speed[k]
        if desc.model == "reduced":  # no motor/link coupling S
            kinetic = kinetic + 0.5 * i_m * (carried**2 + own**2)
        else:
            kinetic = kinetic + 0.5 * i_m * (carried + own) ** 2
    momentum = ca.gradient(kinetic, zd)
    eom = ca.jtimes(momentum, zd, zdd) + ca.jtimes(momentum, z, zd) - ca.gradient(kinetic, z)
    eom = eom + ca.gradient(potential, z)
    for col, i in enumerate(elastic):
        name = desc.joints[i].name
        spring = pi[at[f"{name}.stiffness"]] * (z[i] - z[n + col])
        spring = spring + pi[at[f"{name}.spring_damping"]] * (zd[i] - zd[n + col])
        eom[i] += spring
        eom[n + col] -= spring
    torque_map = np.zeros((n + n_e, n))
    speed_map = np.zeros((n + n_e, n + n_e))
    for i, joint in enumerate(desc.joints):
        row = n + elastic.index(i) if i in elastic else i
        torque_map[row, i] = 1.0
        speed_map[row, row] = 1.0  # the motor's speed is zd's entry of its own row
        eom[row] += smoothed_friction(
            pi[at[f"{joint.name}.viscous"]],
            pi[at[f"{joint.name}.coulomb"]],
            motor_speed[i],
            COULOMB_SPEED,
        )
    y = ca.jacobian(eom, pi)  # eom is linear in pi: Y holds no pi
    f = ca.Function(f"{desc.name}_regressor", [z, zd, zdd], [ca.cse(y)], ["z", "zd", "zdd"], ["Y"])
    return Regressor(names=names, f_regressor=f, torque_map=torque_map, speed_map=speed_map)
