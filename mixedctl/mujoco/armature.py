"""The project's model of what MuJoCo's ``armature`` holds: the rigid rotors' cross terms out.

A rigid joint's rotor held as armature plus a body fixed to its carrier (``mjcf.py``) has the
kinetic energy ``1/2 I_m k_r^2 qd_j^2 + 1/2 omega_c^T I_r omega_c``; the description's rotor
also has the cross term ``I_m k_r qd_j a^T omega_c``. :func:`without_cross_terms` writes the
first as a description: the rotor moves to the base (a fixed axis: its spin is
``k_r qd_j`` alone, which is the armature), and its mass and full inertia
``I_t E + (I_m - I_t) a a^T`` join the carrier (a composite body). Its plant, next to
MuJoCo's, tells how much of a difference the missing cross terms explain.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..model.description import Inertial, Joint, RobotDescription

__all__ = ["without_cross_terms"]


def _merge(link: Inertial, mass: float, point: np.ndarray, inertia: np.ndarray) -> Inertial:
    """``link`` plus a body of ``mass`` at ``point`` with ``inertia`` about it (link frame)."""
    total = link.mass + mass
    com = np.array(link.com)
    new_com = (link.mass * com + mass * point) / total if total > 0 else com
    out = np.array(link.inertia) + inertia
    for m, c in ((link.mass, com), (mass, point)):
        d = c - new_com
        out = out + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    rows = tuple(tuple(float(v) for v in row) for row in out)
    return Inertial(
        mass=float(total),
        com=tuple(float(v) for v in new_com),  # type: ignore[arg-type]
        inertia=rows,  # type: ignore[arg-type]
    )


def without_cross_terms(desc: RobotDescription, held: tuple[str, ...]) -> RobotDescription:
    """``desc`` with every rotor held as ``armature`` turned into armature exactly.

    Args:
        desc: the robot.
        held: per joint, ``body``, ``armature`` or ``equality`` (``mjcf.rigid_rotors_held``).
    """
    links = [j.link for j in desc.joints]
    joints: list[Joint] = list(desc.joints)
    for k, joint in enumerate(desc.joints):
        m = joint.motor
        if held[k] != "armature" or m.link == 0:
            continue
        a = np.array(m.axis)
        inertia = m.rotor_transverse_inertia * np.eye(3) + (
            m.rotor_inertia - m.rotor_transverse_inertia
        ) * np.outer(a, a)
        links[m.link - 1] = _merge(links[m.link - 1], m.rotor_mass, np.array(m.position), inertia)
        moved = replace(
            m,
            link=0,
            rotor_mass=0.0,
            rotor_transverse_inertia=0.0,
            position=(0.0, 0.0, 0.0),
            axis=(0.0, 0.0, 1.0),
        )
        joints[k] = replace(joint, motor=moved)
    joints = [replace(j, link=links[i]) for i, j in enumerate(joints)]
    return replace(desc, joints=tuple(joints))
