"""Descriptions that take their geometry from a URDF, with an actuator sidecar.

```yaml
name: ur5
urdf: urdf/ur5_robot.urdf          # relative to this file
base: base_link
tip: wrist_3_link
gravity: [0, 0, -9.81]
actuators:                          # keyed by URDF joint name; joints not listed are rigid
  defaults:                         # optional, for every listed joint
    motor: {rotor_inertia: 5e-5, gear_ratio: 100}
  shoulder_lift_joint: {elastic: true, stiffness: 2.0e4}
  wrist_2_joint: {motor: {rotor_inertia: 1e-5}}
```

A joint's motor sits by default on the previous link at the joint's origin and spins about
the joint's axis (``link``, ``position``, ``axis`` in that link's frame override it). Where a
URDF ``<transmission>`` carries Drake's ``drake:rotor_inertia`` / ``drake:gear_ratio``, they
are the defaults of that joint's motor. Joints neither listed nor with such tags are rigid and
have no rotor.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .description import (
    Inertial,
    Joint,
    JointFriction,
    JointLimits,
    JointOrigin,
    Motor,
    Visual,
)
from .motion_spec import parse_friction, parse_limits
from .ranges import (
    AXIS,
    GEAR_RATIO,
    LENGTH,
    MOTOR_KEYS,
    ROTOR_INERTIA,
    ROTOR_MASS,
    STIFFNESS,
)
from .reader import Reader
from .urdf import UrdfJoint, load_urdf_chain

__all__ = ["URDF_KEYS", "urdf_joints"]

URDF_KEYS = ("urdf", "base", "tip", "actuators")
_ACTUATOR_KEYS = ("elastic", "stiffness", "motor", "limits", "friction")


_Reader = Reader


def _vec(values: Any) -> tuple[float, float, float]:
    return (float(values[0]), float(values[1]), float(values[2]))


def _mat(m: Any) -> tuple[tuple[float, float, float], ...]:
    return tuple(_vec(row) for row in np.asarray(m))


def urdf_joints(
    reader: _Reader, top: Mapping[str, Any], source: str
) -> tuple[tuple[Joint, ...], tuple[str, ...], tuple[Visual, ...], tuple[str, ...]]:
    """A URDF description's joints, notes (snapped angles), base shapes and unused content.

    The last is what the URDF holds that the model leaves out (``analyze`` lists it).

    Raises:
        DescriptionError: naming the description (and the URDF) and the key or element.
    """
    for key in ("urdf", "base", "tip"):
        if not isinstance(top.get(key), str) or not top[key]:
            raise reader.fail(key, "missing, or not a non-empty string")
    path = Path(source).parent / str(top["urdf"])
    chain = load_urdf_chain(path, base=str(top["base"]), tip=str(top["tip"]), source=source)
    names = [j.name for j in chain.joints]
    actuators = reader.mapping(top.get("actuators", {}), "actuators", ["defaults", *names])
    defaults = reader.mapping(actuators.get("defaults", {}), "actuators.defaults", _ACTUATOR_KEYS)
    default_motor = reader.mapping(
        defaults.get("motor", {}), "actuators.defaults.motor", MOTOR_KEYS
    )
    joints = []
    for index, uj in enumerate(chain.joints):
        listed = uj.name in actuators
        spec = dict(defaults) if listed else {}
        if listed:
            own = reader.mapping(actuators[uj.name], f"actuators.{uj.name}", _ACTUATOR_KEYS)
            spec.update({k: v for k, v in own.items() if k not in ("motor", "limits", "friction")})
            for key in ("limits", "friction"):
                if key in own:
                    spec[key] = own[key]
            own_motor = reader.mapping(
                own.get("motor", {}), f"actuators.{uj.name}.motor", MOTOR_KEYS
            )
            spec["motor"] = {**default_motor, **own_motor}
        joints.append(_joint(reader, uj, index, spec, f"actuators.{uj.name}"))
    return tuple(joints), chain.notes, chain.base_visuals, chain.unused


def _joint(reader: _Reader, uj: UrdfJoint, index: int, spec: dict[str, Any], key: str) -> Joint:
    elastic = reader.boolean(spec.get("elastic", False), f"{key}.elastic")
    stiffness = None
    if elastic:
        if "stiffness" not in spec:
            raise reader.fail(f"{key}.stiffness", "missing required key (elastic joint)")
        stiffness = reader.within(spec["stiffness"], f"{key}.stiffness", STIFFNESS)
    elif "stiffness" in spec:
        raise reader.fail(f"{key}.stiffness", "only an elastic joint has a stiffness")
    motor_raw = reader.mapping(spec.get("motor", {}), f"{key}.motor", MOTOR_KEYS)
    trans = uj.transmission
    rotor_inertia = reader.within(
        motor_raw.get("rotor_inertia", trans.get("rotor_inertia", 0.0)),
        f"{key}.motor.rotor_inertia",
        ROTOR_INERTIA,
    )
    if elastic and rotor_inertia <= 0.0:
        raise reader.fail(f"{key}.motor.rotor_inertia", "must be > 0 for an elastic joint")
    transverse = reader.within(
        motor_raw.get("rotor_transverse_inertia", 0.0),
        f"{key}.motor.rotor_transverse_inertia",
        ROTOR_INERTIA,
    )
    gear = reader.within(
        motor_raw.get("gear_ratio", trans.get("gear_ratio", 1.0)),
        f"{key}.motor.gear_ratio",
        GEAR_RATIO,
    )
    rotor_mass = reader.within(
        motor_raw.get("rotor_mass", 0.0), f"{key}.motor.rotor_mass", ROTOR_MASS
    )
    link = motor_raw.get("link", index)
    if isinstance(link, bool) or not isinstance(link, int) or not 0 <= link <= index:
        raise reader.fail(f"{key}.motor.link", f"must be an integer from 0 (base) to {index}")
    default_axis = uj.rotation @ uj.axis  # the joint axis in the parent link's frame
    if link != index and "axis" not in motor_raw:
        raise reader.fail(
            f"{key}.motor.axis", "required when the rotor is not on the previous link"
        )
    position = motor_raw.get("position", list(uj.translation) if link == index else [0, 0, 0])
    px, py, pz = reader.vector_within(position, f"{key}.motor.position", 3, LENGTH)
    ax = reader.vector_within(
        motor_raw.get("axis", list(default_axis)), f"{key}.motor.axis", 3, AXIS
    )
    norm = math.sqrt(sum(v * v for v in ax))
    if norm < 1e-9:
        raise reader.fail(f"{key}.motor.axis", "must be a nonzero vector")
    axis = tuple(0.0 if abs(v / norm) < 1e-12 else v / norm for v in ax)
    lower, upper, velocity, effort = uj.limits  # checked by the URDF reader
    limits: JointLimits | None = JointLimits(
        lower=lower, upper=upper, velocity=velocity, torque=effort
    )
    if "limits" in spec:
        limits = parse_limits(reader, spec["limits"], f"{key}.limits", elastic=elastic, base=limits)
    if limits == JointLimits():
        limits = None
    damping, coulomb = uj.dynamics  # the URDF's <dynamics damping friction>
    friction = parse_friction(
        reader,
        spec.get("friction", {}),
        f"{key}.friction",
        base=JointFriction(viscous=damping, coulomb=coulomb),
    )
    body = uj.body
    inertial = Inertial(mass=float(body.mass), com=_vec(body.com), inertia=_mat(body.inertia))  # type: ignore[arg-type]
    return Joint(
        name=uj.name,
        type="revolute" if uj.type == "revolute" else "prismatic",
        elastic=elastic,
        stiffness=stiffness,
        a=0.0,
        alpha=0.0,
        d=0.0,
        theta=0.0,
        link=inertial,
        motor=Motor(
            rotor_mass=rotor_mass,
            rotor_inertia=rotor_inertia,
            gear_ratio=gear,
            link=link,
            position=(px, py, pz),
            axis=_vec(axis),
            rotor_transverse_inertia=transverse,
        ),
        origin=JointOrigin(
            rotation=_mat(uj.rotation),  # type: ignore[arg-type]
            translation=_vec(uj.translation),
            axis=_vec(uj.axis),
        ),
        limits=limits,
        visuals=uj.visuals,
        friction=friction,
    )
