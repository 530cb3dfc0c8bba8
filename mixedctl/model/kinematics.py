"""Forward kinematics of the serial chain as CasADi SX expressions."""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca

from .description import RobotDescription

__all__ = ["ChainKinematics", "forward_kinematics"]


@dataclass(frozen=True)
class ChainKinematics:
    """Poses of the link frames and joint axes, all in the base frame.

    Attributes:
        rotations: ``R_i`` (3x3) of link frames ``i = 0..N`` (0 is the base).
        origins: ``p_i`` (3x1) [m] of link frames ``i = 0..N``.
        joint_axes: unit axis (3x1) of joint ``i = 1..N`` (index ``i-1``), base frame.
        omega_jacobians: ``J_omega`` (3xN) of link frames ``i = 0..N``.
    """

    rotations: tuple[ca.SX, ...]
    origins: tuple[ca.SX, ...]
    joint_axes: tuple[ca.SX, ...]
    omega_jacobians: tuple[ca.SX, ...]


def _rot_z(angle: ca.SX | float) -> ca.SX:
    c, s = ca.cos(angle), ca.sin(angle)
    return ca.vertcat(ca.horzcat(c, -s, 0), ca.horzcat(s, c, 0), ca.horzcat(0, 0, 1))


def _snap(value: float) -> float:
    """Round values within 1e-15 of 0 or +-1 so that structural zeros stay exact."""
    for target in (0.0, 1.0, -1.0):
        if abs(value - target) < 1e-15:
            return target
    return value


def _rot_axis(axis: tuple[float, float, float], angle: ca.SX) -> ca.SX:
    """Rotation by ``angle`` about the unit ``axis`` (Rodrigues), entry by entry.

    Terms with a zero factor are left out, so a coordinate axis gives the plain rotation
    (exact ones and zeros, no ``c + (1 - c)``).
    """
    c, s = ca.cos(angle), ca.sin(angle)
    u = axis
    cross = ((0.0, -u[2], u[1]), (u[2], 0.0, -u[0]), (-u[1], u[0], 0.0))
    rows = []
    for r in range(3):
        row = []
        for k in range(3):
            outer = u[r] * u[k]
            if r == k:
                entry = 1.0 if outer == 1.0 else (c if outer == 0.0 else outer + (1 - outer) * c)
            else:
                entry = ca.SX(0.0)
                if outer != 0.0:
                    entry = entry + outer * (1 - c)
                if cross[r][k] != 0.0:
                    entry = entry + cross[r][k] * s
            row.append(entry)
        rows.append(ca.horzcat(*row))
    return ca.vertcat(*rows)


def _rot_x(angle: float) -> ca.SX:
    c, s = _snap(math.cos(angle)), _snap(math.sin(angle))
    return ca.SX(ca.DM([[1, 0, 0], [0, c, -s], [0, s, c]]))


def forward_kinematics(desc: RobotDescription, q: ca.SX) -> ChainKinematics:
    """Compute link frames for joint coordinates ``q`` (joint order).

    Args:
        desc: the robot.
        q: SX column of the ``N`` link coordinates [rad or m].

    Returns:
        The chain's frames, joint axes and angular-velocity Jacobians.
    """
    n = desc.n_joints
    rotations = [ca.SX.eye(3)]
    origins = [ca.SX.zeros(3, 1)]
    axes: list[ca.SX] = []
    omega = [ca.SX.zeros(3, n)]
    planar_angle: ca.SX = ca.SX(0.0)
    prev_length = 0.0
    e_x = ca.SX(ca.DM([1.0, 0.0, 0.0]))
    for i, joint in enumerate(desc.joints):
        r_prev, p_prev = rotations[-1], origins[-1]
        axis = r_prev[:, 2]
        revolute = joint.type == "revolute"
        if joint.origin is not None:  # URDF: parent frame * origin * motion about the axis
            o = joint.origin
            r_joint = ca.mtimes(r_prev, ca.SX(ca.DM(o.rotation)))
            a_local = ca.DM(o.axis)
            axis = ca.mtimes(r_joint, a_local)
            origin = p_prev + ca.mtimes(r_prev, ca.DM(o.translation))
            if revolute:
                rot = ca.mtimes(r_joint, _rot_axis(o.axis, q[i]))
            else:
                rot = r_joint
                origin = origin + axis * q[i]
        elif desc.kinematics == "planar":
            base = p_prev + ca.mtimes(r_prev, e_x * prev_length)
            planar_angle = planar_angle + joint.theta + (q[i] if revolute else 0.0)
            rot = _rot_z(planar_angle)
            slide = 0.0 if revolute else q[i]
            origin = base + ca.mtimes(rot, e_x * slide)
            prev_length = joint.a
        else:
            angle = joint.theta + (q[i] if revolute else 0.0)
            offset = joint.d + (0.0 if revolute else q[i])
            r_z = ca.mtimes(r_prev, _rot_z(angle))
            origin = p_prev + axis * offset + ca.mtimes(r_z, e_x * joint.a)
            rot = ca.mtimes(r_z, _rot_x(joint.alpha))
        jac = ca.SX(omega[-1])
        if revolute:
            jac[:, i] = axis
        rotations.append(rot)
        origins.append(origin)
        axes.append(axis)
        omega.append(jac)
    return ChainKinematics(
        rotations=tuple(rotations),
        origins=tuple(origins),
        joint_axes=tuple(axes),
        omega_jacobians=tuple(omega),
    )
