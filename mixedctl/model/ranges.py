"""The accepted range of every physical value and the rule for names: one table, both routes.

A YAML description and a URDF with its sidecar describe the same quantities; each quantity is
checked here, against one ``Range``, whichever file it came from (so a 0 kg link or a 1e7 kg
link is refused in both, naming the YAML key or the URDF element). Units are SI.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

__all__ = [
    "ANGLE",
    "AXIS",
    "DISTANCE",
    "DITHER_AMPLITUDE",
    "DITHER_FREQUENCY",
    "FRICTION",
    "GEAR_RATIO",
    "INERTIA",
    "LENGTH",
    "LIMIT_POSITION",
    "LIMIT_RATE",
    "LINK_MASS",
    "MOMENT",
    "MOTOR_KEYS",
    "PART_MASS",
    "RESERVED_NAMES",
    "ROTOR_INERTIA",
    "ROTOR_MASS",
    "STIFFNESS",
    "Range",
    "inertia_problem",
    "name_problem",
]


@dataclass(frozen=True)
class Range:
    """What a number may be: sign, largest magnitude, smallest nonzero magnitude."""

    positive: bool = False
    nonnegative: bool = False
    limit: float = 1e12
    smallest: float = 0.0


LINK_MASS = Range(positive=True, limit=1e6, smallest=1e-6)  # kg, the body a joint moves
PART_MASS = Range(nonnegative=True, limit=1e6, smallest=1e-6)  # kg, a URDF link merged in
ROTOR_MASS = Range(nonnegative=True, limit=1e6, smallest=1e-6)  # kg
INERTIA = Range(limit=1e6, smallest=1e-12)  # kg m^2, each tensor entry
MOMENT = Range(nonnegative=True, limit=1e6, smallest=1e-12)  # kg m^2, a planar link's Izz
ROTOR_INERTIA = Range(nonnegative=True, limit=1e3, smallest=1e-12)  # kg m^2
# the keys of a motor, in a YAML joint and in a URDF sidecar alike
MOTOR_KEYS = (
    "rotor_mass",
    "rotor_inertia",
    "rotor_transverse_inertia",
    "gear_ratio",
    "link",
    "position",
    "axis",
)
GEAR_RATIO = Range(positive=True, limit=1e5, smallest=1e-3)
STIFFNESS = Range(positive=True, limit=1e10, smallest=1e-3)  # N m/rad or N/m
LENGTH = Range(limit=1e6)  # m: positions, centres of mass, DH a and d, URDF origins
DISTANCE = Range(nonnegative=True, limit=1e6)  # m: a planar link's length
ANGLE = Range(limit=1e3)  # rad: DH alpha and theta, URDF rpy
AXIS = Range(limit=1e6)  # a direction's entries (normalized afterwards)
LIMIT_POSITION = Range(limit=1e6)  # rad or m
LIMIT_RATE = Range(positive=True, limit=1e9)  # velocity, acceleration, torque, deflection
DITHER_FREQUENCY = Range(positive=True, limit=1e3)  # Hz
DITHER_AMPLITUDE = Range(positive=True, limit=10.0)  # rad or m
FRICTION = Range(nonnegative=True, limit=1e6)  # a drive's viscous [N m s/rad] or Coulomb [N m]

# a joint name is a key of the URDF sidecar's ``actuators`` and appears in generated C comments
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,63}\Z")  # \Z: no trailing newline
RESERVED_NAMES = frozenset({"defaults"})  # the sidecar's ``actuators.defaults``


def name_problem(name: object) -> str:
    """Why ``name`` cannot name a joint, or ``""``."""
    if not isinstance(name, str) or not _NAME.match(name):
        return "must be an identifier (letters, digits, _; at most 64; not starting with a digit)"
    if name in RESERVED_NAMES:
        return f"{name!r} is reserved (the sidecar's actuators.{name})"
    return ""


def inertia_problem(rows: object) -> str:
    """Why a symmetric 3x3 tensor [kg m^2] is not a body's inertia, or ``""``.

    Positive semi-definite, with principal moments obeying the triangle inequality.
    """
    tensor = np.asarray(rows, dtype=float)
    eig = np.linalg.eigvalsh(tensor)
    scale = max(1e-300, float(np.max(np.abs(eig))))
    if eig[0] < -1e-12 * scale:
        return "inertia tensor must be positive semi-definite"
    a, b, c = (float(e) for e in eig)
    if c > a + b + 1e-9 * scale:
        return "principal moments violate the triangle inequality"
    return ""
