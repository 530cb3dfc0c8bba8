"""The inertial values a model's graphs are built with: the description's, or parameters."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .description import RobotDescription

__all__ = ["InertialValues", "Scalar", "scaled"]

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
    """

    link_mass: tuple[Scalar, ...]
    inertia_factor: tuple[Scalar, ...]
    rotor_inertia: tuple[Scalar, ...]
    payload_mass: Scalar = 0.0
    payload_com: tuple[Scalar, Scalar, Scalar] = (0.0, 0.0, 0.0)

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
