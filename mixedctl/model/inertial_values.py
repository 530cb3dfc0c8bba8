"""The inertial values a model's graphs are built with: the description's, or parameters."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .description import RobotDescription, carried_inertia

__all__ = ["InertialValues", "Scalar", "link_inertia", "scaled"]

Scalar = float | ca.SX


@dataclass(frozen=True)
class InertialValues:
    """The inertial values the graphs are built with, numbers or SX.

    Attributes:
        link_mass: mass of link ``i`` [kg], joint order.
        inertia_factor: factor [-] on link ``i``'s inertia tensor (about its centre of mass).
        rotor_inertia: ``I_m`` of joint ``i``'s rotor about its spin axis [kg m^2].
        payload_mass: a point mass [kg] fixed in the tip link (the float ``0.0``: none).
        payload_com: its position [m] in the tip link's frame.
        rotor_factor: factor [-] on joint ``i``'s rotor inertia, axial and transverse (the
            rotor is one body); ``None``: the description's. The axial values are
            ``rotor_inertia``; this scales the transverse one, which the carrying link holds.
    """

    link_mass: tuple[Scalar, ...]
    inertia_factor: tuple[Scalar, ...]
    rotor_inertia: tuple[Scalar, ...]
    payload_mass: Scalar = 0.0
    payload_com: tuple[Scalar, Scalar, Scalar] = (0.0, 0.0, 0.0)
    rotor_factor: tuple[Scalar, ...] | None = None

    @staticmethod
    def nominal(desc: RobotDescription) -> InertialValues:
        """The description's own values, no payload."""
        return InertialValues(
            link_mass=tuple(j.link.mass for j in desc.joints),
            inertia_factor=tuple(1.0 for _ in desc.joints),
            rotor_inertia=tuple(j.motor.rotor_inertia for j in desc.joints),
        )

    @property
    def has_payload(self) -> bool:
        """Whether a payload is part of the graphs."""
        return not (isinstance(self.payload_mass, float) and self.payload_mass == 0.0)


def scaled(factor: Scalar, value: ca.SX | float) -> ca.SX | float:
    """``factor * value``, leaving the graph untouched for the float factor ``1.0``."""
    if isinstance(factor, float) and factor == 1.0:
        return value
    return factor * value


def link_inertia(
    desc: RobotDescription, values: InertialValues, link: int
) -> tuple[Scalar, ca.DM | ca.SX]:
    """``(f, I)``: link ``link``'s inertia with its rotors' transverse inertias is ``f I``.

    About the link's centre of mass, axes of link frame ``link`` (1..N). With the
    description's rotors, ``I`` is :func:`carried_inertia` and ``f`` the link's factor (the
    graphs as they always were); where a carried rotor's inertia is scaled apart from the
    link's (``values.rotor_factor``), ``f = 1`` and ``I`` sums the scaled parts.
    """
    rotors = [
        k
        for k, j in enumerate(desc.joints)
        if j.motor.link == link and j.motor.rotor_transverse_inertia != 0.0
    ]
    factors = values.rotor_factor
    if factors is None or not rotors:
        return values.inertia_factor[link - 1], ca.DM(carried_inertia(desc, link))
    own = ca.SX(ca.DM(desc.joints[link - 1].link.inertia))
    total = scaled(values.inertia_factor[link - 1], own)
    for k in rotors:
        motor = desc.joints[k].motor
        a = ca.DM(motor.axis)
        part = motor.rotor_transverse_inertia * (ca.DM.eye(3) - ca.mtimes(a, a.T))
        total = total + scaled(factors[k], ca.SX(part))
    return 1.0, ca.SX(total)
