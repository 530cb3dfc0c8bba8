"""The mixed robot as an MJCF model: MuJoCo as a second, independent plant.

Bodies follow the description's frames. A DH link is one body whose frame is the joint's
(``z_{i-1}`` rotated by ``theta_i + q_i``): its link frame ``i`` sits at ``(a, 0, d)``,
turned by ``Rx(alpha)``. A planar link's body is its link frame, a URDF link's body its
link frame at the joint's origin. Link inertials are the description's (MuJoCo's
``fullinertia``), and gravity is the description's.

Rotors. Every elastic joint's rotor is its own body on the carrying link, spinning about its
axis (a hinge ``phi = k_r theta``), with its mass, axial inertia ``I_m`` and transverse
inertia ``I_t`` (``diaginertia (I_t, I_t, I_m)``). The spring is a fixed tendon
``q - phi / k_r`` with the joint's stiffness. A rigid joint's rotor is held one of two ways:

- ``armature`` (exact where it can be): ``I_m k_r^2`` as the joint's armature plus a body
  fixed to the carrying link with the rotor's mass and inertia. It leaves out the rotor's
  cross term ``I_m k_r qd_j a^T omega_carrier``, which vanishes when the carrier is the base or
  its angular velocity stays normal to ``a`` (the paper's 2R), and not otherwise (the 5R,
  SCARA, UR5 mixed, Panda mixed).
- ``equality``: the rotor as its own body and hinge, tied to the link by MuJoCo's joint
  equality ``phi = k_r q``: it has the cross term, but MuJoCo's equality constraints are soft
  (``solref``/``solimp`` below).
- ``auto`` (the default): ``armature`` for each rigid joint where it is exact, ``equality``
  elsewhere (:func:`rigid_rotors_held`).

MuJoCo needs physical inertias (``A + B >= C``): a rotor needs ``I_t >= I_m / 2``
(``motor.rotor_transverse_inertia``), and the export refuses one without it.

Actuators: one ``<motor>`` per joint (joint order), ``ctrl`` the joint's torque in the model's
units, on the rotor hinge through ``gear = 1 / k_r`` where the rotor has one: the file runs as
it is in MuJoCo's own viewer and tools.

Geometry: a URDF link's ``<visual>`` shapes where it has usable ones (boxes, cylinders,
spheres, and meshes in MuJoCo's formats: ``model/urdf_visuals.py``), capsules between joint
origins otherwise (the shipped URDFs come without their mesh files). Only the tip sphere and
an optional horizontal plane (a thin slab at the given height, met from above or below)
collide, so that contact means the arm's tip on the plane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal
from xml.etree import ElementTree as ET

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import Joint, RobotDescription, Visual
from .mjcf_geometry import Frame, Geometry, axis_frame, fmt, geometry, identity, quat

__all__ = [
    "EQUALITY_SOLIMP",
    "EQUALITY_SOLREF",
    "Mjcf",
    "PlantExtras",
    "RigidRotors",
    "mjcf_model",
    "rigid_rotors_held",
]

FloatArray = NDArray[np.float64]
RigidRotors = Literal["auto", "armature", "equality"]

# a stiff joint equality: MuJoCo clamps the impedance to 0.9999, whose softness is what is
# left (with these, 7e-6 .. 7e-5 relative in the accelerations of tests/test_mujoco_model.py;
# no sweep of other settings was run)
EQUALITY_SOLREF = (0.0002, 1.0)
EQUALITY_SOLIMP = (0.99999, 0.99999, 0.001, 0.5, 2.0)


@dataclass(frozen=True)
class Mjcf:
    """An exported model.

    Attributes:
        xml: the MJCF document.
        link_joints: the MuJoCo joint of each link coordinate ``q_i`` (joint order).
        rotor_joints: the rotor hinge of each joint with its own rotor body, else ``None``.
        held: how each joint's rotor is held: ``body`` (elastic), ``armature`` or
            ``equality`` (rigid).
        tip_site: the site at the arm's tip.
    """

    xml: str
    link_joints: tuple[str, ...]
    rotor_joints: tuple[str | None, ...]
    held: tuple[str, ...]
    tip_site: str = "tip"


@dataclass(frozen=True)
class PlantExtras:
    """What a scenario's true plant has beyond the description (joint order).

    Attributes:
        viscous: motor viscous friction [N m s/rad] on ``thetad`` (``qd`` when rigid).
        spring_damping: ``D_i (thetad_i - qd_i)`` in elastic joints [N m s/rad].
        payload_mass: point mass at the tip [kg].
        payload_com: its position in the tip link's frame [m].
    """

    viscous: tuple[float, ...]
    spring_damping: tuple[float, ...]
    payload_mass: float = 0.0
    payload_com: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @staticmethod
    def none(n: int) -> PlantExtras:
        """No friction, no payload."""
        return PlantExtras(viscous=(0.0,) * n, spring_damping=(0.0,) * n)


def rigid_rotors_held(desc: RobotDescription, choice: RigidRotors) -> tuple[str, ...]:
    """How each joint's rotor is held: ``body``, ``armature`` or ``equality``.

    ``auto`` takes ``armature`` where it is exact: the rotor's coupling column of ``S`` is zero
    (its carrier is the base, or the carrier's angular velocity stays normal to the spin axis,
    checked at random configurations), else ``equality``.
    """
    if choice != "auto":
        return tuple("body" if j.elastic else choice for j in desc.joints)
    import casadi as ca

    from ..model.kinematics import forward_kinematics

    q = ca.SX.sym("q", desc.n_joints)
    kin = forward_kinematics(desc, q)
    rng = np.random.default_rng(0)
    samples = [rng.uniform(-math.pi, math.pi, desc.n_joints) for _ in range(3)]
    held = []
    for j in desc.joints:
        m = j.motor
        if j.elastic:
            held.append("body")
            continue
        h = ca.mtimes(ca.mtimes(kin.rotations[m.link], ca.DM(m.axis)).T,
                      kin.omega_jacobians[m.link])  # fmt: skip
        f = ca.Function("h", [q], [h])
        zero = m.rotor_inertia == 0.0 or all(
            float(np.abs(np.asarray(f(s))).max()) < 1e-14 for s in samples
        )
        held.append("armature" if zero else "equality")
    return tuple(held)


def _check_rotor(desc: RobotDescription, k: int, joint: Joint) -> None:
    m = joint.motor
    if m.rotor_inertia > 0.0 and m.rotor_transverse_inertia < 0.5 * m.rotor_inertia:
        raise DescriptionError(
            desc.source, f"joints[{k}].motor.rotor_transverse_inertia",
            f"{m.rotor_transverse_inertia:g} < rotor_inertia / 2 = {0.5 * m.rotor_inertia:g}: "
            "MuJoCo needs a physical rotor (A + B >= C); give the rotor's transverse inertia",
        )  # fmt: skip


def _sub(parent: ET.Element, tag: str, **attrs: str) -> ET.Element:
    return ET.SubElement(parent, tag, {k.rstrip("_"): v for k, v in attrs.items()})


def _shapes(body: ET.Element, asset: ET.Element, visuals: tuple[Visual, ...], *,
            prefix: str) -> None:  # fmt: skip
    """A link's URDF shapes as geoms that neither collide nor weigh (meshes as assets)."""
    for k, v in enumerate(visuals):
        where = {"pos": fmt(v.translation), "quat": fmt(quat(np.array(v.rotation)))}
        common = {"material": "link", "contype": "0", "conaffinity": "0", "mass": "0"}
        if v.kind == "mesh":
            name = f"{prefix}_mesh{k}"
            _sub(asset, "mesh", name=name, file=v.file, scale=fmt(v.size))
            _sub(body, "geom", type="mesh", mesh=name, **where, **common)
        elif v.kind == "box":
            _sub(body, "geom", type="box", size=fmt(np.array(v.size) / 2), **where, **common)
        elif v.kind == "cylinder":
            size = [v.size[0], v.size[1] / 2]
            _sub(body, "geom", type="cylinder", size=fmt(size), **where, **common)
        else:
            _sub(body, "geom", type="sphere", size=fmt(v.size[:1]), **where, **common)


def _friction(joint: Joint, unmodeled: float) -> tuple[float, float]:
    """The drive's viscous (the description's plus a scenario's) and Coulomb coefficients.

    MuJoCo's ``frictionloss`` is its dry friction (a constraint), not the model's smoothed
    Coulomb term: the export carries it so that the file keeps it, and a run on MuJoCo refuses
    a description with Coulomb friction (``mixedctl mujoco``).
    """
    f = joint.friction
    return (f.viscous if f else 0.0) + unmodeled, f.coulomb if f else 0.0


def _actuators(root: ET.Element, desc: RobotDescription, rotor_joints: list[str | None]) -> None:
    """One ``<motor>`` per joint, in joint order: ``ctrl_i`` is the joint's torque ``tau_i``.

    ``tau_i`` in the model's units (the link side of the gear, as the generated controller
    gives it): on the rotor hinge with ``gear = 1 / k_r`` where the rotor is a body of its own
    (``phi = k_r theta``), else on the link joint.
    """
    actuator = _sub(root, "actuator")
    for joint, hinge in zip(desc.joints, rotor_joints, strict=True):
        target, gear = (joint.name, 1.0) if hinge is None else (hinge, 1.0 / joint.motor.gear_ratio)
        _sub(actuator, "motor", name=f"motor_{joint.name}", joint=target, gear=repr(gear))


def _scene(root: ET.Element, desc: RobotDescription, plane: float | None,
           timestep: float) -> tuple[ET.Element, ET.Element, float]:  # fmt: skip
    """Compiler, options, lights, floor, the optional plane and the base's shapes.

    Returns the world body, the asset list and the capsules' radius [m].
    """
    _sub(root, "compiler", angle="radian", autolimits="true")
    _sub(root, "option", timestep=repr(timestep), gravity=fmt(desc.gravity), integrator="RK4")
    visual = _sub(root, "visual")
    _sub(visual, "global", offwidth="1280", offheight="960")
    _sub(visual, "headlight", ambient="0.35 0.35 0.35", diffuse="0.6 0.6 0.6")
    asset = _sub(root, "asset")
    _sub(asset, "texture", name="sky", type="skybox", builtin="gradient", width="256",
         height="256", rgb1="0.62 0.72 0.85", rgb2="0.95 0.96 0.98")  # fmt: skip
    _sub(asset, "texture", name="grid", type="2d", builtin="checker", width="256", height="256",
         rgb1="0.82 0.84 0.86", rgb2="0.72 0.74 0.77")  # fmt: skip
    _sub(asset, "material", name="grid", texture="grid", texrepeat="8 8")
    _sub(asset, "material", name="link", rgba="0.25 0.45 0.75 1")
    _sub(asset, "material", name="rotor", rgba="0.85 0.45 0.15 1")
    world = _sub(root, "worldbody")
    _sub(world, "light", pos="0 0 4", dir="0 0 -1", diffuse="0.5 0.5 0.5")
    scale = max(0.3, sum(abs(j.a) + abs(j.d) for j in desc.joints)
                + sum(float(np.linalg.norm(j.origin.translation)) for j in desc.joints
                      if j.origin is not None))  # fmt: skip
    _sub(world, "geom", name="floor", type="plane", size=fmt([2 * scale, 2 * scale, 0.1]),
         pos=fmt([0, 0, -0.02 * scale]), material="grid", contype="0",
         conaffinity="0")  # fmt: skip
    if plane is not None:  # a thin slab: the tip meets it from above or below
        _sub(world, "geom", name="plane", type="box", size=fmt([scale, scale, 0.005]),
             pos=fmt([0, 0, plane]), rgba="0.55 0.55 0.6 0.45", contype="0",
             conaffinity="1")  # fmt: skip
    return world, asset, 0.04 * scale


def _base(world: ET.Element, asset: ET.Element, geo: Geometry, radius: float) -> None:
    """The base's URDF shapes, or a pedestal up to the first joint and a foot."""
    desc = geo.desc
    _shapes(world, asset, desc.base_visuals, prefix="base")
    first, _ = geo.placement(0, identity())
    if not desc.base_visuals:
        if np.linalg.norm(first) > 1e-9:
            _sub(world, "geom", type="capsule", fromto=fmt([0, 0, 0, *first]), size=repr(radius),
                 material="link", contype="0", conaffinity="0")  # fmt: skip
        _sub(world, "geom", type="cylinder", size=fmt([2.5 * radius, 0.3 * radius]),
             material="link", contype="0", conaffinity="0")  # fmt: skip


def _links(world: ET.Element, asset: ET.Element, geo: Geometry, *, radius: float,
           held: tuple[str, ...], limits: bool,
           extras: PlantExtras) -> tuple[list[ET.Element], list[Frame]]:  # fmt: skip
    """The chain of link bodies with their joints, inertials and shapes.

    Returns the bodies (the world first) and the link frames in them (the base's first).
    """
    desc = geo.desc
    bodies: list[ET.Element] = [world]
    frames: list[Frame] = [identity()]
    for i, joint in enumerate(desc.joints):
        pos, rot = geo.placement(i, frames[-1])
        body = _sub(bodies[-1], "body", name=f"link_{joint.name}", pos=fmt(pos),
                    quat=fmt(quat(rot)))  # fmt: skip
        attrs = {"name": joint.name, "type": "hinge" if joint.type == "revolute" else "slide",
                 "axis": fmt(geo.axis(joint))}  # fmt: skip
        lim = joint.limits
        if limits and lim is not None and lim.lower is not None and lim.upper is not None:
            attrs["range"] = fmt([lim.lower, lim.upper])
        if not joint.elastic and held[i] == "armature":
            attrs["armature"] = repr(joint.motor.rotor_inertia * joint.motor.gear_ratio**2)
        viscous, coulomb = _friction(joint, extras.viscous[i])
        if not joint.elastic and viscous != 0.0:
            attrs["damping"] = repr(viscous)
        if not joint.elastic and coulomb != 0.0:
            attrs["frictionloss"] = repr(coulomb)
        _sub(body, "joint", **attrs)
        frame = geo.link_frame(joint)
        link = joint.link
        inertia = geo.inertia(frame.rotation @ np.array(link.inertia) @ frame.rotation.T)
        _sub(body, "inertial", pos=fmt(frame.point(link.com)), mass=repr(link.mass),
             fullinertia=fmt([inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1],
                              inertia[0, 2], inertia[1, 2]]))  # fmt: skip
        corner, end = geo.link_end(i, frame)
        if joint.visuals:  # the URDF's shapes (link frame = this body's frame)
            _shapes(body, asset, joint.visuals, prefix=f"link_{joint.name}")
        else:
            for a, b in ((np.zeros(3), corner), (corner, end)):
                if np.linalg.norm(b - a) > 1e-9:
                    _sub(body, "geom", type="capsule", fromto=fmt([*a, *b]), size=repr(radius),
                         material="link", contype="0", conaffinity="0", mass="0")  # fmt: skip
            _sub(body, "geom", type="sphere", size=repr(1.3 * radius), material="link",
                 contype="0", conaffinity="0", mass="0")  # fmt: skip
        bodies.append(body)
        frames.append(frame)
    return bodies, frames


def _tip(body: ET.Element, frame: Frame, geo: Geometry, *, radius: float,
         extras: PlantExtras) -> None:  # fmt: skip
    """The colliding tip sphere, its site, and a scenario's payload (a point mass)."""
    tip = geo.tip(frame)
    _sub(body, "geom", name="tip", type="sphere", size=repr(1.2 * radius), pos=fmt(tip),
         rgba="0.9 0.2 0.2 1", contype="1", conaffinity="0", mass="0",
         condim="3")  # fmt: skip
    _sub(body, "site", name="tip", pos=fmt(tip), size=repr(0.5 * radius))
    if extras.payload_mass > 0.0:
        payload = _sub(body, "body", name="payload", pos=fmt(frame.point(extras.payload_com)))
        _sub(
            payload,
            "inertial",
            pos="0 0 0",
            mass=repr(extras.payload_mass),
            diaginertia="1e-12 1e-12 1e-12",
        )  # a point mass (MuJoCo's floor on inertia)


def _rotors(root: ET.Element, desc: RobotDescription, bodies: list[ET.Element],
            frames: list[Frame], *, radius: float, held: tuple[str, ...],
            extras: PlantExtras) -> list[str | None]:  # fmt: skip
    """Each rotor on its carrying link: its body, hinge, spring or equality.

    Returns each joint's rotor hinge (``None`` where the rotor has no hinge of its own).
    """
    tendon = _sub(root, "tendon")
    equality = _sub(root, "equality")
    rotor_joints: list[str | None] = []
    for k, joint in enumerate(desc.joints):
        m = joint.motor
        own_body = joint.elastic or held[k] == "equality"
        if m.rotor_inertia == 0.0 and m.rotor_mass == 0.0:
            rotor_joints.append(None)
            continue
        carrier, frame = bodies[m.link], frames[m.link]
        rot = frame.rotation @ axis_frame(np.array(m.axis))
        rotor = _sub(carrier, "body", name=f"rotor_{joint.name}", pos=fmt(frame.point(m.position)),
                     quat=fmt(quat(rot)))  # fmt: skip
        # a moving body needs a mass above MuJoCo's 1e-15: a massless rotor gets 2e-15 kg at
        # its centre (a larger one moves the closed loop measurably)
        mass = m.rotor_mass if m.rotor_mass > 0.0 or not own_body else 2e-15
        diag = [m.rotor_transverse_inertia, m.rotor_transverse_inertia, m.rotor_inertia]
        if sum(diag) > 0.0 or mass > 0.0:
            _sub(rotor, "inertial", pos="0 0 0", mass=repr(mass), diaginertia=fmt(diag))
        size = radius * 0.9
        _sub(rotor, "geom", type="cylinder", size=fmt([size, 0.6 * size]), material="rotor",
             contype="0", conaffinity="0", mass="0")  # fmt: skip
        if not own_body:
            rotor_joints.append(None)
            continue
        hinge = f"rotor_{joint.name}"
        # viscous friction D thetad on the motor: D / k_r^2 on phi = k_r theta; a Coulomb
        # level F on theta is F / k_r on phi
        viscous, coulomb = _friction(joint, extras.viscous[k]) if joint.elastic else (0.0, 0.0)
        hinge_attrs = {"damping": repr(viscous / m.gear_ratio**2)}
        if coulomb != 0.0:
            hinge_attrs["frictionloss"] = repr(coulomb / m.gear_ratio)
        _sub(rotor, "joint", name=hinge, type="hinge", axis="0 0 1", **hinge_attrs)
        rotor_joints.append(hinge)
        if joint.elastic:
            spring = _sub(tendon, "fixed", name=f"spring_{joint.name}", springlength="0",
                          stiffness=repr(float(joint.stiffness or 0.0)),
                          damping=repr(extras.spring_damping[k]))  # fmt: skip
            _sub(spring, "joint", joint=joint.name, coef="1")
            _sub(spring, "joint", joint=hinge, coef=repr(-1.0 / m.gear_ratio))
        else:
            _sub(equality, "joint", joint1=hinge, joint2=joint.name,
                 polycoef=fmt([0.0, m.gear_ratio, 0.0, 0.0, 0.0]),
                 solref=fmt(EQUALITY_SOLREF), solimp=fmt(EQUALITY_SOLIMP))  # fmt: skip
    for element in (tendon, equality):
        if not len(element):
            root.remove(element)
    return rotor_joints


def mjcf_model(
    desc: RobotDescription,
    *,
    rigid_rotors: RigidRotors = "auto",
    timestep: float = 1e-4,
    limits: bool = True,
    plane: float | None = None,
    extras: PlantExtras | None = None,
) -> Mjcf:
    """Export ``desc`` as MJCF: the scene, the link bodies, the tip, the rotors, the motors.

    Args:
        desc: the robot.
        rigid_rotors: how rigid joints' rotors are held (module docstring).
        timestep: MuJoCo's step [s] (RK4).
        limits: give joints their position limits (``range``) where the description has them.
        plane: height [m] (base frame ``z``) of a plane the tip may touch, ``None`` for none.
        extras: friction and a payload the controller does not know (a scenario's plant).

    Raises:
        DescriptionError: a rotor without a physical inertia (``I_t < I_m / 2``).
    """
    for k, joint in enumerate(desc.joints):
        _check_rotor(desc, k, joint)
    extras = extras or PlantExtras.none(desc.n_joints)
    held = rigid_rotors_held(desc, rigid_rotors)
    geo = geometry(desc)
    root = ET.Element("mujoco", model=desc.name)
    world, asset, radius = _scene(root, desc, plane, timestep)
    _base(world, asset, geo, radius)
    bodies, frames = _links(world, asset, geo, radius=radius, held=held, limits=limits,
                            extras=extras)  # fmt: skip
    _tip(bodies[-1], frames[-1], geo, radius=radius, extras=extras)
    rotor_joints = _rotors(root, desc, bodies, frames, radius=radius, held=held, extras=extras)
    _actuators(root, desc, rotor_joints)
    ET.indent(root)
    return Mjcf(xml=ET.tostring(root, encoding="unicode"),
                link_joints=tuple(j.name for j in desc.joints),
                rotor_joints=tuple(rotor_joints), held=held)  # fmt: skip
