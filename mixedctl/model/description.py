"""Robot descriptions as frozen dataclasses (loading and validation: ``loader``).

Frames (see docs/description.md for the full format):

* ``kinematics: dh`` uses standard Denavit-Hartenberg parameters. Joint ``i`` moves about (or
  along) ``z_{i-1}``; link ``i`` carries DH frame ``i`` and its centre of mass and inertia
  tensor are written in that frame.
* ``kinematics: urdf`` (a description naming ``urdf:``): joint ``i``'s frame sits in link
  ``i-1``'s frame at ``origin`` (a rotation and a translation, from the URDF's ``origin xyz
  rpy``, fixed joints merged); it turns about (slides along) ``axis``, written in the joint
  frame, which is link ``i``'s frame. Link ``i``'s centre of mass and inertia are in it.
* ``kinematics: planar`` is a chain in the ``x-y`` plane of the base frame. Link ``i`` has its
  frame at joint ``i`` with ``x`` pointing along the link to joint ``i+1`` at distance
  ``length``; a revolute joint turns about ``z`` (angle ``q_i + theta``), a prismatic joint
  slides along the link's ``x`` axis (at fixed angle ``theta``).

All quantities are SI: m, kg, kg m^2, N m/rad (or N/m), s, rad.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass
from typing import Literal

__all__ = [
    "COULOMB_SPEED",
    "ControllerSpec",
    "Inertial",
    "Joint",
    "JointFriction",
    "JointLimits",
    "JointOrigin",
    "Motor",
    "RobotDescription",
    "SimulationSpec",
    "TrajectorySpec",
    "Visual",
    "carried_inertia",
]

Vec3 = tuple[float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]


@dataclass(frozen=True)
class Inertial:
    """Inertial data of one link.

    Attributes:
        mass: link mass [kg].
        com: centre of mass [m] in the link frame.
        inertia: inertia tensor [kg m^2] about the centre of mass, axes of the link frame.
    """

    mass: float
    com: Vec3
    inertia: Mat3


@dataclass(frozen=True)
class Motor:
    """Actuator of one joint.

    The rotor is a body symmetric about its spin axis, sitting on link ``link`` (0 = base),
    whose angular velocity about ``axis`` is that link's plus ``gear_ratio * thetadot``.

    Attributes:
        rotor_mass: rotor mass [kg], added as a point mass at ``position``.
        rotor_inertia: rotor inertia about its spin axis [kg m^2].
        gear_ratio: reduction ratio ``k_r`` (rotor speed / joint speed; rad/m for prismatic).
        link: index of the link carrying the rotor, ``0`` (base) to ``i-1``.
        position: rotor centre [m] in the frame of ``link``.
        axis: unit spin axis in the frame of ``link``.
        rotor_transverse_inertia: rotor inertia about an axis through its centre normal to
            the spin axis [kg m^2]. For an axisymmetric rotor it is a constant inertia
            ``I_t (E - a a^T)`` of the carrying link (:func:`carried_inertia`): it changes
            ``B`` but not the structure. ``0`` (the default) keeps the earlier model; a
            physical rotor has ``I_t >= I_m / 2``, which MuJoCo requires.
    """

    rotor_mass: float
    rotor_inertia: float
    gear_ratio: float
    link: int
    position: Vec3
    axis: Vec3
    rotor_transverse_inertia: float = 0.0


@dataclass(frozen=True)
class JointFriction:
    """The drive's friction of one joint, on its motor coordinate (a model term).

    It acts on ``thetadot`` of an elastic joint and on ``qdot`` of a rigid one (link side of
    the gear, as ``theta`` and ``tau`` are): where a drive's bearing and gear friction sit,
    and a term of the motor equation only, so the controller cancels it exactly. A URDF's
    ``<dynamics damping friction>`` are read as these.

    Attributes:
        viscous: ``D_m`` of ``D_m v`` [N m s/rad, or N s/m].
        coulomb: ``F_c`` of ``F_c v / sqrt(v^2 + v_s^2)`` [N m, or N], smoothed with
            :data:`COULOMB_SPEED` (a dry friction the graphs can differentiate).
    """

    viscous: float = 0.0
    coulomb: float = 0.0


COULOMB_SPEED = 1e-3  # [rad/s or m/s]: v_s of the smoothed Coulomb friction (model and plant)


@dataclass(frozen=True)
class Visual:
    """A shape drawn on a link (URDF ``<visual>``); no part of the dynamics.

    Attributes:
        kind: ``mesh``, ``box``, ``cylinder`` or ``sphere``.
        size: mesh scale (3), box edge lengths (3) [m], cylinder ``(radius, length)`` or
            sphere ``(radius, 0)`` [m].
        file: the mesh file (absolute; STL, OBJ or MSH), ``""`` for the primitives.
        rotation: the shape's axes in the link frame (rows of a 3x3 matrix).
        translation: its origin in the link frame [m].
    """

    kind: Literal["mesh", "box", "cylinder", "sphere"]
    size: tuple[float, ...]
    file: str
    rotation: Mat3
    translation: Vec3


@dataclass(frozen=True)
class JointOrigin:
    """Where a URDF joint sits and how it moves (``kinematics: urdf``).

    Attributes:
        rotation: the joint frame's axes in the parent link frame (rows of a 3x3 matrix).
        translation: the joint origin in the parent link frame [m].
        axis: unit joint axis in the joint frame.
    """

    rotation: Mat3
    translation: Vec3
    axis: Vec3


@dataclass(frozen=True)
class JointLimits:
    """What a joint may do; ``None`` where there is no limit.

    Attributes:
        lower: lowest link position [rad or m].
        upper: highest link position [rad or m].
        velocity: largest link speed ``|qd|`` [rad/s or m/s].
        acceleration: largest link acceleration ``|qdd|`` [rad/s^2 or m/s^2].
        torque: largest motor torque or force ``|tau|`` [N m or N].
        deflection: largest spring deflection ``|q - theta|`` [rad or m] (elastic joints).
    """

    lower: float | None = None
    upper: float | None = None
    velocity: float | None = None
    acceleration: float | None = None
    torque: float | None = None
    deflection: float | None = None


@dataclass(frozen=True)
class Joint:
    """One joint with the link it moves and the motor that drives it.

    Attributes:
        name: unique joint name.
        type: ``revolute`` or ``prismatic``.
        elastic: whether a spring sits between motor and link.
        stiffness: spring stiffness [N m/rad or N/m], ``None`` for a rigid joint.
        a: DH link length, or the planar link length [m].
        alpha: DH link twist [rad] (0 for planar).
        d: DH offset along ``z_{i-1}`` [m] (0 for planar); added to ``q`` if prismatic.
        theta: angle offset [rad]; added to ``q`` if revolute.
        link: inertial data of the link this joint moves.
        motor: the actuator.
        origin: the joint's placement (``kinematics: urdf`` only; DH/planar keys are 0).
        limits: position, speed, torque and deflection limits, ``None`` for none.
        visuals: shapes drawn on the link (URDF ``<visual>``, for the MuJoCo export).
        friction: the drive's friction on the motor coordinate, ``None`` for none.
    """

    name: str
    type: Literal["revolute", "prismatic"]
    elastic: bool
    stiffness: float | None
    a: float
    alpha: float
    d: float
    theta: float
    link: Inertial
    motor: Motor
    origin: JointOrigin | None = None
    limits: JointLimits | None = None
    visuals: tuple[Visual, ...] = ()
    friction: JointFriction | None = None


@dataclass(frozen=True)
class ControllerSpec:
    """Controller settings from the description.

    Attributes:
        poles: ``None`` (use the default), one value repeated, or one tuple per joint.
        realization: ``direct`` (the default: the construction as written) or ``deviation``
            (the same controller computing exact differences from the desired jet's
            matched state: ``control/deviation.py``); ``None`` for the default.
    """

    poles: float | tuple[tuple[float, ...], ...] | None = None
    realization: str | None = None


@dataclass(frozen=True)
class SimulationSpec:
    """Simulation settings from the description.

    Attributes:
        step: fixed RK4 step [s].
        t_final: simulated time [s].
        initial_q: initial link coordinates in joint order, ``None`` for the trajectory start.
    """

    step: float = 1e-4
    t_final: float = 10.0
    initial_q: tuple[float, ...] | None = None


@dataclass(frozen=True)
class Dither:
    """Sines added to a reference (``control/trajectory.dithered``): they excite the springs.

    Attributes:
        frequency: each joint's sine [Hz] (joint order), 0 for none.
        amplitude: each joint's amplitude [rad or m].
        fade: the envelope's rise at the start and fall at the end [s].
    """

    frequency: tuple[float, ...]
    amplitude: tuple[float, ...]
    fade: float = 1.0


@dataclass(frozen=True)
class TrajectorySpec:
    """A reference through waypoints, at rest at both ends.

    Two waypoints are a rest-to-rest move (``start``, ``goal``, ``duration`` in YAML).

    Attributes:
        waypoints: link coordinates (joint order) at the knots, at least two.
        times: the knot times [s], increasing; ``None`` to time the moves from the joints'
            velocity and acceleration limits.
        order: derivatives ``1..order`` vanish at both ends and are continuous at every
            knot, ``None`` for what the chains need.
        source: where the waypoints came from (the CSV file, or the description).
        dither: sines added to the path, or ``None``.
    """

    waypoints: tuple[tuple[float, ...], ...]
    times: tuple[float, ...] | None
    order: int | None = None
    source: str = ""
    dither: Dither | None = None

    @property
    def start(self) -> tuple[float, ...]:
        """The first waypoint."""
        return self.waypoints[0]

    @property
    def goal(self) -> tuple[float, ...]:
        """The last waypoint."""
        return self.waypoints[-1]


@dataclass(frozen=True)
class RobotDescription:
    """A validated serial robot with mixed rigid/elastic joints, in kinematic order.

    Attributes:
        name: a C identifier, the prefix of generated symbols.
        kinematics: ``planar``, ``dh`` or ``urdf``.
        gravity: gravity acceleration [m/s^2] in the base frame.
        model: ``complete`` or ``reduced`` (``S = 0``, Spong's model).
        joints: the joints, in kinematic order.
        controller: controller settings.
        simulation: simulation settings.
        trajectory: reference settings, ``None`` to hold the start.
        source: the file the description came from (for messages).
        notes: what the loader changed on purpose (URDF angles snapped to multiples of pi/2).
        unused: what the source holds that the model leaves out (a URDF's collision shapes,
            unread attributes and elements, links off the chain), for ``analyze``.
        base_visuals: shapes drawn on the base (URDF ``<visual>``).
    """

    name: str
    kinematics: Literal["planar", "dh", "urdf"]
    gravity: Vec3
    model: Literal["complete", "reduced"]
    joints: tuple[Joint, ...]
    controller: ControllerSpec
    simulation: SimulationSpec
    trajectory: TrajectorySpec | None
    source: str = "<description>"
    notes: tuple[str, ...] = ()
    base_visuals: tuple[Visual, ...] = ()
    unused: tuple[str, ...] = ()

    @property
    def n_joints(self) -> int:
        """Number of joints ``N``."""
        return len(self.joints)

    @property
    def pattern(self) -> str:
        """One letter per joint in joint order, ``R`` (rigid) or ``E`` (elastic)."""
        return "".join("E" if j.elastic else "R" for j in self.joints)

    @property
    def rigid_indices(self) -> tuple[int, ...]:
        """Joint-order indices of the rigid joints."""
        return tuple(i for i, j in enumerate(self.joints) if not j.elastic)

    @property
    def elastic_indices(self) -> tuple[int, ...]:
        """Joint-order indices of the elastic joints."""
        return tuple(i for i, j in enumerate(self.joints) if j.elastic)

    def digest(self) -> str:
        """SHA-256 of the canonical content (independent of formatting and file name)."""
        content = asdict(self)
        content.pop("source")
        content.pop("notes")
        content.pop("unused")
        content.pop("base_visuals")  # drawn only: no part of the model or of the C
        if content["trajectory"] is not None:  # the waypoints count, not where they were read
            content["trajectory"].pop("source")
        if content["controller"]["realization"] is None:  # as before the key existed
            content["controller"].pop("realization")
        for joint in content["joints"]:  # joints hash as before origins and limits existed
            for key in ("origin", "limits", "friction"):
                if joint[key] is None:
                    joint.pop(key)
            joint.pop("visuals")
            if joint["motor"]["rotor_transverse_inertia"] == 0.0:  # as before the key existed
                joint["motor"].pop("rotor_transverse_inertia")
        text = json.dumps(content, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


def carried_inertia(desc: RobotDescription, link: int) -> Mat3:
    """Link ``link``'s inertia tensor with its rotors' transverse inertias [kg m^2].

    About the link's centre of mass, axes of link frame ``link`` (1..N). Every rotor carried
    by the link spins about its axis ``a`` at ``a^T omega + k_r thetadot``; the rest of its
    angular velocity is the link's own, so its transverse inertia adds ``I_t (E - a a^T)`` to
    the link (a rotation-only term: the rotor's mass is the point mass at its position).
    """
    total = [list(row) for row in desc.joints[link - 1].link.inertia]
    for joint in desc.joints:
        motor = joint.motor
        if motor.link != link or motor.rotor_transverse_inertia == 0.0:
            continue
        a, i_t = motor.axis, motor.rotor_transverse_inertia
        for r in range(3):
            for c in range(3):
                total[r][c] += i_t * ((1.0 if r == c else 0.0) - a[r] * a[c])
    return (
        (total[0][0], total[0][1], total[0][2]),
        (total[1][0], total[1][1], total[1][2]),
        (total[2][0], total[2][1], total[2][2]),
    )
