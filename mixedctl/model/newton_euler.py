"""The mixed model's inverse dynamics by the recursive Newton-Euler algorithm, rotors included.

``newton_euler(...)`` returns the generalized forces of inertia and gravity,
``M_hat(q) zdd + c_z(q, qd, thetad) + g_z(q)`` in the coordinates ``z = (q, theta)`` of
``dynamics.py``, without forming ``M`` or differentiating the kinetic energy: a forward pass
of link velocities and accelerations in each link's own frame (gravity as an upward
acceleration of the base, Luh-Walker-Paul) and a backward pass of forces and moments. With
``zdd = 0`` it is ``n_z = c_z + g_z``, which the plant's ``x_dot`` needs; the Lagrangian form
(``inertial.py``, ``c = d/dt(dT/dqd) - dT/dq`` by automatic differentiation) costs about three
times as many operations (UR5 with rigid joints: ``n`` 1,612 operations there, 438 here, and
``x_dot`` 2,752 against 1,050; Pinocchio's ABA generated through CasADi on the same URDF:
1,295, the issue's measurement).

The rotor of joint ``j`` (paper, eqs. (1)-(2)) is a body on link ``lambda = motor.link``: its
mass a point mass there, and its spin ``s = a . omega_lambda + k_r thetad_j`` (``a`` the spin
axis in link ``lambda``'s frame; ``thetad_j = qd_j`` for a rigid joint) carrying the angular
momentum ``h = I_m s a``. Link ``lambda`` supplies ``dh/dt = I_m (sdot a + s omega x a)``, and
the motor coordinate's equation is ``d/dt dT/dthetad = I_m k_r sdot``, which a rigid joint
adds to its link equation (its motor coordinate is ``q_j``). In the reduced model
(``model: reduced``, no couplings ``S``) the link sees ``s = a . omega`` and the motor
``I_m k_r^2 thetadd``.

Frames: ``urdf`` and ``planar`` joints move about an axis through the child frame's origin
(fixed in the parent frame, or sliding along the axis); a ``dh`` joint moves about the
parent's ``z`` axis through the parent's origin, which the child's origin circles at distance
``a``, so its velocities are propagated with the child's angular velocity and its torque is
taken about the parent's origin. Units: SI; every vector in the frame of the link it belongs
to.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import casadi as ca

from .description import RobotDescription
from .inertial import InertialGraphs
from .inertial_values import InertialValues, link_inertia, scaled
from .kinematics import _rot_axis, _rot_x, _rot_z, _snap

__all__ = ["PlantForm", "bias_terms", "newton_euler"]

PlantForm = Literal["fewest", "lagrange", "newton_euler"]


def _cross(a: ca.SX, b: ca.SX) -> ca.SX:
    return ca.vertcat(
        a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    )


def _vec(values: tuple[float, ...] | list[float]) -> ca.SX:
    return ca.SX(ca.DM([float(v) for v in values]))


@dataclass(frozen=True)
class _Motion:
    """One link's frame and motion (link frame).

    Attributes:
        rot: ``R`` of the link frame in its parent's (3x3).
        p: the link frame's origin in the parent frame [m].
        axis: the joint axis in the link frame.
        omega: angular velocity [rad/s]; domega its derivative [rad/s^2].
        acc: the origin's acceleration plus the upward gravity [m/s^2].
    """

    rot: ca.SX
    p: ca.SX
    axis: ca.SX
    omega: ca.SX
    domega: ca.SX
    acc: ca.SX


def _child(
    desc: RobotDescription,
    i: int,
    q: ca.SX,
    qd: ca.SX,
    qdd: ca.SX,
    parent: tuple[ca.SX, ca.SX, ca.SX],
) -> _Motion:
    """Link ``i + 1``'s frame and motion from its parent's ``(omega, domega, acc)``."""
    joint = desc.joints[i]
    revolute = joint.type == "revolute"
    w_p, dw_p, a_p = parent
    if desc.kinematics == "dh":
        angle = joint.theta + (q[i] if revolute else 0.0)
        rot = ca.mtimes(_rot_z(angle), _rot_x(joint.alpha))
        p = ca.vertcat(
            joint.a * ca.cos(angle), joint.a * ca.sin(angle), joint.d + (0.0 if revolute else q[i])
        )
        axis = _vec([0.0, _snap(math.sin(joint.alpha)), _snap(math.cos(joint.alpha))])
        z = _vec([0.0, 0.0, 1.0])
        if revolute:  # the origin turns about the parent's z with the child
            w = w_p + z * qd[i]
            dw = dw_p + z * qdd[i] + _cross(w_p, z * qd[i])
            a = a_p + _cross(dw, p) + _cross(w, _cross(w, p))
        else:
            w, dw = w_p, dw_p
            a = (
                a_p
                + _cross(dw_p, p)
                + _cross(w_p, _cross(w_p, p))
                + 2 * _cross(w_p, z * qd[i])
                + z * qdd[i]
            )
        return _Motion(
            rot=rot,
            p=p,
            axis=axis,
            omega=ca.mtimes(rot.T, w),
            domega=ca.mtimes(rot.T, dw),
            acc=ca.mtimes(rot.T, a),
        )
    if joint.origin is not None:  # urdf
        o = joint.origin
        fixed = ca.SX(ca.DM(o.rotation))
        rot = ca.mtimes(fixed, _rot_axis(o.axis, q[i])) if revolute else fixed
        p = _vec(o.translation)
        axis = _vec(o.axis)
        if not revolute:
            p = p + ca.mtimes(fixed, axis) * q[i]
    else:  # planar: about (along) the new frame's z (x), at the previous link's end
        rot = _rot_z(joint.theta + (q[i] if revolute else 0.0))
        p = _vec([desc.joints[i - 1].a if i > 0 else 0.0, 0.0, 0.0])
        axis = _vec([0.0, 0.0, 1.0] if revolute else [1.0, 0.0, 0.0])
        if not revolute:
            p = p + rot[:, 0] * q[i]
    w_in, dw_in = ca.mtimes(rot.T, w_p), ca.mtimes(rot.T, dw_p)
    a = ca.mtimes(rot.T, a_p + _cross(dw_p, p) + _cross(w_p, _cross(w_p, p)))
    if revolute:
        w = w_in + axis * qd[i]
        dw = dw_in + axis * qdd[i] + _cross(w_in, axis * qd[i])
    else:
        w, dw = w_in, dw_in
        a = a + 2 * _cross(w, axis * qd[i]) + axis * qdd[i]
    return _Motion(rot=rot, p=p, axis=axis, omega=w, domega=dw, acc=a)


def newton_euler(
    desc: RobotDescription,
    *,
    q: ca.SX,
    qd: ca.SX,
    qdd: ca.SX,
    thetad: ca.SX,
    thetadd: ca.SX,
    values: InertialValues,
) -> tuple[ca.SX, ca.SX]:
    """Generalized forces of inertia and gravity: ``(links (N), motors (N_e))``.

    Args:
        desc: a validated description (``dh``, ``urdf`` or ``planar`` kinematics).
        q: link coordinates, joint order [rad or m].
        qd: link velocities [rad/s or m/s].
        qdd: link accelerations [rad/s^2 or m/s^2].
        thetad: the elastic joints' motor velocities (reflected through the gear) [rad/s].
        thetadd: their accelerations [rad/s^2].
        values: the inertial values (numbers or SX).

    Returns:
        ``M_hat zdd + c_z + g_z`` split into the link rows and the motor rows.
    """
    n = desc.n_joints
    column = {j: k for k, j in enumerate(desc.elastic_indices)}
    zero = ca.SX.zeros(3, 1)
    omega, domega, acc = [zero], [zero], [-_vec(desc.gravity)]
    links: list[_Motion] = []
    for i in range(n):
        motion = _child(desc, i, q, qd, qdd, (omega[-1], domega[-1], acc[-1]))
        links.append(motion)
        omega.append(motion.omega)
        domega.append(motion.domega)
        acc.append(motion.acc)
    force = [ca.SX.zeros(3, 1) for _ in range(n + 1)]  # per link (0: base), about its origin
    moment = [ca.SX.zeros(3, 1) for _ in range(n + 1)]

    def point_mass(link: int, mass: ca.SX | float, c: ca.SX) -> None:
        w = omega[link]
        f = mass * (acc[link] + _cross(domega[link], c) + _cross(w, _cross(w, c)))
        force[link] = force[link] + f
        moment[link] = moment[link] + _cross(c, f)

    for i, joint in enumerate(desc.joints, start=1):
        point_mass(i, values.link_mass[i - 1], _vec(joint.link.com))
        factor, carried = link_inertia(desc, values, i)
        inertia = ca.SX(carried)
        w, dw = omega[i], domega[i]
        euler = ca.mtimes(inertia, dw) + _cross(w, ca.mtimes(inertia, w))
        moment[i] = moment[i] + scaled(factor, euler)
    if values.has_payload:
        point_mass(n, values.payload_mass, ca.vertcat(*values.payload_com))
    motor = [ca.SX(0.0) for _ in range(n)]  # each joint's motor-coordinate force
    for j, joint in enumerate(desc.joints):
        m, i_m, k = joint.motor, values.rotor_inertia[j], joint.motor.gear_ratio
        if m.rotor_mass > 0.0:
            point_mass(m.link, m.rotor_mass, _vec(m.position))
        a, w, dw = _vec(m.axis), omega[m.link], domega[m.link]
        spin_d = thetad[column[j]] if j in column else qd[j]
        spin_dd = thetadd[column[j]] if j in column else qdd[j]
        if desc.model == "reduced":  # no coupling: the link sees the spin due to its motion
            s, s_dot = ca.dot(a, w), ca.dot(a, dw)
            motor[j] = i_m * k * k * spin_dd
        else:
            s, s_dot = ca.dot(a, w) + k * spin_d, ca.dot(a, dw) + k * spin_dd
            motor[j] = i_m * k * s_dot
        moment[m.link] = moment[m.link] + i_m * (a * s_dot + s * _cross(w, a))
    tau: list[ca.SX] = [ca.SX(0.0)] * n
    f_next, n_next = zero, zero
    for i in range(n, 0, -1):
        f_i, n_i = force[i], moment[i]
        if i < n:
            child = links[i]
            transmitted = ca.mtimes(child.rot, f_next)
            f_i = f_i + transmitted
            n_i = n_i + ca.mtimes(child.rot, n_next) + _cross(child.p, transmitted)
        motion, joint = links[i - 1], desc.joints[i - 1]
        if joint.type != "revolute":
            tau[i - 1] = ca.dot(motion.axis, f_i)
        elif desc.kinematics == "dh":  # about the parent's origin, on the joint axis
            tau[i - 1] = ca.dot(motion.axis, n_i + _cross(ca.mtimes(motion.rot.T, motion.p), f_i))
        else:
            tau[i - 1] = ca.dot(motion.axis, n_i)
        f_next, n_next = f_i, n_i
    for j in range(n):
        if j not in column:  # a rigid joint's motor coordinate is its link's
            tau[j] = tau[j] + motor[j]
    motors = [motor[j] for j in desc.elastic_indices]
    return ca.vertcat(*tau), (ca.vertcat(*motors) if motors else ca.SX.zeros(0, 1))


def bias_terms(
    desc: RobotDescription,
    graphs: InertialGraphs,
    *,
    q: ca.SX,
    qd: ca.SX,
    thetad: ca.SX,
    values: InertialValues,
    form: PlantForm,
) -> list[tuple[ca.SX, ...]]:
    """``c_z + g_z`` by each form ``form`` asks for, as the terms a plant subtracts in order.

    ``lagrange``: ``(c_z, g_z)`` of the Lagrangian graphs; ``newton_euler``: one vector,
    :func:`newton_euler` at ``zdd = 0``; ``fewest``: both (the caller keeps the plant of fewer
    operations).
    """
    n_e = len(desc.elastic_indices)
    out: list[tuple[ca.SX, ...]] = []
    if form in ("fewest", "lagrange"):
        out.append((graphs.c_z, ca.vertcat(graphs.g, ca.SX.zeros(n_e, 1))))
    if form in ("fewest", "newton_euler"):
        links, motors = newton_euler(
            desc,
            q=q,
            qd=qd,
            qdd=ca.SX.zeros(desc.n_joints, 1),
            thetad=thetad,
            thetadd=ca.SX.zeros(n_e, 1),
            values=values,
        )
        out.append((ca.vertcat(links, motors),))
    return out
