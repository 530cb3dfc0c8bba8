"""Loading and strict validation of robot descriptions from YAML.

Every problem is reported as ONE ``DescriptionError`` naming the file and the key path, e.g.
``robots/x.yaml: joints[1].stiffness: must be > 0``. YAML goes through a safe loader that
refuses aliases; numbers may be expressions of ``pi`` in the grammar of ``expr``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import casadi as ca

from ..errors import DescriptionError
from .description import (
    ControllerSpec,
    Inertial,
    Joint,
    Mat3,
    Motor,
    RobotDescription,
    SimulationSpec,
    Visual,
)
from .motion_spec import parse_friction, parse_limits, parse_trajectory
from .ranges import (
    ANGLE,
    AXIS,
    DISTANCE,
    GEAR_RATIO,
    INERTIA,
    LENGTH,
    LINK_MASS,
    MOMENT,
    MOTOR_KEYS,
    ROTOR_INERTIA,
    ROTOR_MASS,
    STIFFNESS,
    inertia_problem,
    name_problem,
)
from .reader import Reader, kind, read_text
from .strict_yaml import load_yaml
from .urdf_route import URDF_KEYS, urdf_joints

__all__ = ["MAX_FILE_BYTES", "MAX_JOINTS", "load_description", "parse_description"]

MAX_FILE_BYTES = 1 << 20
MAX_JOINTS = 12
_C_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,63}\Z")  # \Z: no trailing newline
# the CasADi Functions named "<robot>_<suffix>" (CasADi refuses "_x", "x__y", "jac_..." etc.)
_FUNCTION_SUFFIXES = (
    "M_mixed",
    "n",
    "x_dot",
    "controller",
    "closed_loop",
    "jet",
    "matched",
    "rk4_step",
    "paper_xi",
)
_C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if "
    "inline int long register restrict return short signed sizeof static struct switch typedef "
    "union unsigned void volatile while _Bool _Complex _Imaginary".split()
)


_TOP_KEYS = (
    "name",
    "kinematics",
    "gravity",
    "model",
    "joints",
    "controller",
    "simulation",
    "trajectory",
    "description",
)
_JOINT_KEYS = (
    "name",
    "type",
    "elastic",
    "stiffness",
    "length",
    "a",
    "alpha",
    "d",
    "theta",
    "link",
    "motor",
    "limits",
    "friction",
)
_LINK_KEYS = ("mass", "com", "inertia")


def _inertia(reader: Reader, value: object, key: str, planar: bool) -> Mat3:
    """Parse an inertia tensor: planar scalar ``Izz``, six numbers, or a 3x3 list."""
    if planar and not isinstance(value, list):
        izz = reader.within(value, key, MOMENT)
        return ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, izz))
    if isinstance(value, list) and len(value) == 6 and not any(isinstance(v, list) for v in value):
        ixx, iyy, izz, ixy, ixz, iyz = reader.vector_within(value, key, 6, INERTIA)
        rows = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
    elif isinstance(value, list) and len(value) == 3:
        rows = [reader.vector_within(row, f"{key}[{k}]", 3, INERTIA) for k, row in enumerate(value)]
        for r in range(3):
            for c in range(r + 1, 3):
                if abs(rows[r][c] - rows[c][r]) > 1e-12 * (1.0 + abs(rows[r][c])):
                    raise reader.fail(key, "must be symmetric")
    else:
        what = "Izz, " if planar else ""
        raise reader.fail(key, f"must be {what}[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a 3x3 list")
    problem = inertia_problem(rows)
    if problem:
        raise reader.fail(key, problem)
    return (
        (rows[0][0], rows[0][1], rows[0][2]),
        (rows[1][0], rows[1][1], rows[1][2]),
        (rows[2][0], rows[2][1], rows[2][2]),
    )


def _link(reader: Reader, value: object, key: str, planar: bool) -> Inertial:
    data = reader.mapping(value, key, _LINK_KEYS)
    mass = reader.within(reader.require(data, "mass", key), f"{key}.mass", LINK_MASS)
    com_raw = data.get("com", [0.0, 0.0, 0.0])
    if planar and isinstance(com_raw, list) and len(com_raw) == 2:
        com2 = reader.vector_within(com_raw, f"{key}.com", 2, LENGTH)
        com = (com2[0], com2[1], 0.0)
    else:
        cx, cy, cz = reader.vector_within(com_raw, f"{key}.com", 3, LENGTH)
        com = (cx, cy, cz)
    inertia = _inertia(reader, reader.require(data, "inertia", key), f"{key}.inertia", planar)
    return Inertial(mass=mass, com=com, inertia=inertia)


def _motor(
    reader: Reader,
    value: object,
    key: str,
    index: int,
    *,
    planar: bool,
    prev_length: float,
    elastic: bool,
) -> Motor:
    data = reader.mapping(value, key, MOTOR_KEYS)
    rotor_mass = reader.within(data.get("rotor_mass", 0.0), f"{key}.rotor_mass", ROTOR_MASS)
    rotor_inertia = reader.within(
        data.get("rotor_inertia", 0.0), f"{key}.rotor_inertia", ROTOR_INERTIA
    )
    if elastic and rotor_inertia <= 0.0:
        raise reader.fail(f"{key}.rotor_inertia", "must be > 0 for an elastic joint")
    transverse = reader.within(
        data.get("rotor_transverse_inertia", 0.0), f"{key}.rotor_transverse_inertia", ROTOR_INERTIA
    )
    gear = reader.within(data.get("gear_ratio", 1.0), f"{key}.gear_ratio", GEAR_RATIO)
    link = data.get("link", index)
    if isinstance(link, bool) or not isinstance(link, int) or not 0 <= link <= index:
        raise reader.fail(f"{key}.link", f"must be an integer from 0 (base) to {index}")
    if link == index:
        default_pos = [prev_length, 0.0, 0.0] if planar else [0.0, 0.0, 0.0]
        default_axis: list[float] | None = [0.0, 0.0, 1.0]
    else:
        default_pos, default_axis = [0.0, 0.0, 0.0], None
    if "axis" not in data and default_axis is None:
        raise reader.fail(f"{key}.axis", "required when the rotor is not on the previous link")
    px, py, pz = reader.vector_within(
        data.get("position", default_pos), f"{key}.position", 3, LENGTH
    )
    ax = reader.vector_within(data.get("axis", default_axis), f"{key}.axis", 3, AXIS)
    norm = math.sqrt(sum(v * v for v in ax))
    if norm < 1e-9:
        raise reader.fail(f"{key}.axis", "must be a nonzero vector")
    axis = (ax[0] / norm, ax[1] / norm, ax[2] / norm)
    return Motor(
        rotor_mass=rotor_mass,
        rotor_inertia=rotor_inertia,
        gear_ratio=gear,
        link=link,
        position=(px, py, pz),
        axis=axis,
        rotor_transverse_inertia=transverse,
    )


def _joint(
    reader: Reader, value: object, key: str, index: int, planar: bool, prev_length: float
) -> Joint:
    data = reader.mapping(value, key, _JOINT_KEYS)
    name = reader.require(data, "name", key)
    problem = name_problem(name)
    if problem:
        raise reader.fail(f"{key}.name", problem)
    jtype = reader.choice(
        reader.require(data, "type", key), f"{key}.type", ("revolute", "prismatic")
    )
    elastic = reader.boolean(reader.require(data, "elastic", key), f"{key}.elastic")
    stiffness: float | None = None
    if elastic:
        raw = reader.require(data, "stiffness", key)
        stiffness = reader.within(raw, f"{key}.stiffness", STIFFNESS)
    elif "stiffness" in data:
        raise reader.fail(f"{key}.stiffness", "only an elastic joint has a stiffness")
    if planar:
        for bad in ("a", "alpha", "d"):
            if bad in data:
                raise reader.fail(f"{key}.{bad}", "not a planar key (use length, theta)")
        a = reader.within(reader.require(data, "length", key), f"{key}.length", DISTANCE)
        alpha = d = 0.0
    else:
        if "length" in data:
            raise reader.fail(f"{key}.length", "not a DH key (use a, alpha, d, theta)")
        a = reader.within(data.get("a", 0.0), f"{key}.a", LENGTH)
        alpha = reader.within(data.get("alpha", 0.0), f"{key}.alpha", ANGLE)
        d = reader.within(data.get("d", 0.0), f"{key}.d", LENGTH)
    theta = reader.within(data.get("theta", 0.0), f"{key}.theta", ANGLE)
    link = _link(reader, reader.require(data, "link", key), f"{key}.link", planar)
    if elastic and "motor" not in data:
        raise reader.fail(f"{key}.motor", "missing required key (an elastic joint needs a motor)")
    motor = _motor(
        reader,
        data.get("motor", {}),
        f"{key}.motor",
        index,
        planar=planar,
        prev_length=prev_length,
        elastic=elastic,
    )
    limits = None
    if "limits" in data:
        limits = parse_limits(reader, data["limits"], f"{key}.limits", elastic=elastic)
    friction = None
    if "friction" in data:
        friction = parse_friction(reader, data["friction"], f"{key}.friction")
    return Joint(
        name=name,
        type="revolute" if jtype == "revolute" else "prismatic",
        elastic=elastic,
        stiffness=stiffness,
        a=a,
        alpha=alpha,
        d=d,
        theta=theta,
        link=link,
        motor=motor,
        limits=limits,
        friction=friction,
    )


def _float_list(reader: Reader, value: object, key: str, n: int) -> tuple[float, ...]:
    return tuple(reader.vector(value, key, n, limit=1e6))


def _controller(reader: Reader, value: object) -> ControllerSpec:
    data = reader.mapping(value, "controller", ("poles", "realization"))
    realization = None
    if "realization" in data:
        realization = reader.choice(
            data["realization"], "controller.realization", ("direct", "deviation")
        )
    if "poles" not in data:
        return ControllerSpec(realization=realization)
    raw = data["poles"]
    if isinstance(raw, list):
        if not raw:
            raise reader.fail("controller.poles", "must not be empty")
        lists: list[tuple[float, ...]] = []
        for k, chain in enumerate(raw):
            if not isinstance(chain, list) or not chain:
                raise reader.fail(f"controller.poles[{k}]", "must be a non-empty list of poles")
            lists.append(
                tuple(reader.number(p, f"controller.poles[{k}][{m}]") for m, p in enumerate(chain))
            )
        return ControllerSpec(poles=tuple(lists), realization=realization)
    return ControllerSpec(poles=reader.number(raw, "controller.poles"), realization=realization)


def _simulation(reader: Reader, value: object, n: int) -> SimulationSpec:
    data = reader.mapping(value, "simulation", ("step", "t_final", "initial_q"))
    step = reader.number(
        data.get("step", 1e-4), "simulation.step", positive=True, limit=1.0, smallest=1e-9
    )
    t_final = reader.number(
        data.get("t_final", 10.0), "simulation.t_final", positive=True, limit=1e6
    )
    if t_final / step > 1e8:
        raise reader.fail("simulation.t_final", "more than 1e8 steps")
    q0 = data.get("initial_q")
    initial_q = None if q0 is None else _float_list(reader, q0, "simulation.initial_q", n)
    return SimulationSpec(step=step, t_final=t_final, initial_q=initial_q)


def parse_description(data: object, source: str = "<description>") -> RobotDescription:
    """Validate parsed YAML data and build a ``RobotDescription``.

    Args:
        data: the object returned by a YAML safe loader.
        source: file name used in error messages.

    Returns:
        The validated description.

    Raises:
        DescriptionError: on the first problem, naming ``source`` and the key path.
    """
    reader = Reader(source)
    is_urdf = isinstance(data, Mapping) and "urdf" in data
    allowed = [k for k in _TOP_KEYS if k not in ("kinematics", "joints")] + list(URDF_KEYS)
    top = reader.mapping(data, "", allowed if is_urdf else _TOP_KEYS)
    name = reader.require(top, "name", "")
    if not isinstance(name, str) or not _C_IDENTIFIER.match(name) or name in _C_KEYWORDS:
        raise reader.fail("name", "must be a C identifier (letters, digits, _; not a keyword)")
    names = [name, *(f"{name}_{s}" for s in _FUNCTION_SUFFIXES)]  # the C file, the functions
    bad = [n for n in names if not ca.Function.check_name(n)]
    if bad:
        raise reader.fail(
            "name",
            f"{name!r} cannot name the generated code (CasADi refuses {bad[0]!r}): no leading "
            "or trailing '_', no '__', not 'jac' or 'hess'",
        )
    if "description" in top and not isinstance(top["description"], str):
        raise reader.fail("description", "must be a string")
    gx, gy, gz = reader.vector(top.get("gravity", [0.0, 0.0, 0.0]), "gravity", 3, limit=1e3)
    model = reader.choice(top.get("model", "complete"), "model", ("complete", "reduced"))
    notes: tuple[str, ...] = ()
    unused: tuple[str, ...] = ()
    base_visuals: tuple[Visual, ...] = ()
    if is_urdf:
        kin = "urdf"
        urdf_joint_list, notes, base_visuals, unused = urdf_joints(reader, top, source)
        if len(urdf_joint_list) > MAX_JOINTS:
            raise reader.fail("tip", f"at most {MAX_JOINTS} moving joints are supported")
        joints_tuple = urdf_joint_list
    else:
        kin = reader.choice(reader.require(top, "kinematics", ""), "kinematics", ("planar", "dh"))
        joints_tuple = _joints(reader, top, kin)
    n = len(joints_tuple)
    controller = _controller(reader, top.get("controller", {}))
    simulation = _simulation(reader, top.get("simulation", {}), n)
    raw_traj = top.get("trajectory")
    trajectory = None
    if raw_traj is not None:
        trajectory = parse_trajectory(reader, raw_traj, joints_tuple, source)
    return RobotDescription(
        name=name,
        kinematics=kin,  # type: ignore[arg-type]
        gravity=(gx, gy, gz),
        model=model,  # type: ignore[arg-type]
        joints=joints_tuple,
        controller=controller,
        simulation=simulation,
        trajectory=trajectory,
        source=source,
        notes=notes,
        base_visuals=base_visuals,
        unused=unused,
    )


def _joints(reader: Reader, top: Mapping[str, Any], kin: str) -> tuple[Joint, ...]:
    """The ``joints:`` list of a DH or planar description."""
    raw_joints = reader.require(top, "joints", "")
    if not isinstance(raw_joints, list):
        raise reader.fail("joints", f"must be a list, got {kind(raw_joints)}")
    if not raw_joints:
        raise reader.fail("joints", "must not be empty")
    if len(raw_joints) > MAX_JOINTS:
        raise reader.fail("joints", f"at most {MAX_JOINTS} joints are supported")
    joints: list[Joint] = []
    prev_length = 0.0
    for i, raw in enumerate(raw_joints):
        joint = _joint(reader, raw, f"joints[{i}]", i, kin == "planar", prev_length)
        if any(j.name == joint.name for j in joints):
            raise reader.fail(f"joints[{i}].name", f"duplicate joint name {joint.name!r}")
        joints.append(joint)
        prev_length = joint.a
    return tuple(joints)


def load_description(path: str | Path) -> RobotDescription:
    """Read, parse and validate a robot description file.

    Args:
        path: the YAML file.

    Returns:
        The validated description.

    Raises:
        DescriptionError: unreadable file, over ``MAX_FILE_BYTES``, not UTF-8, not YAML
            (aliases are refused), or invalid content.
    """
    source = str(path)
    try:
        text = read_text(path, limit=MAX_FILE_BYTES)
    except OSError as exc:
        raise DescriptionError(source, "", f"cannot read file: {exc.strerror or exc}") from None
    return parse_description(load_yaml(text, source), source)
