"""A serial chain read from a URDF file (``defusedxml``: no entities, no external references).

From ``base`` to ``tip`` the chain's joints are kept in order; ``fixed`` joints are merged
exactly into their parent body (mass, centre of mass and inertia about it by the parallel-axis
theorem, in the parent's frame), ``continuous`` is a revolute joint without limits, and
``floating``, ``planar`` and ``mimic`` joints inside the chain are refused. ``origin xyz rpy``,
``axis`` and ``inertial origin rpy`` are honoured. Meshes are never opened (their names are
resolved for the MuJoCo export, ``urdf_visuals.py``).

Near-structural values: URDFs often round ``pi/2`` to ``1.5708``. An ``rpy`` angle within
``SNAP_ANGLE`` (1e-4 rad) of a multiple of ``pi/2`` is snapped to it, and the entries of the
resulting rotation within 1e-12 of 0 or +-1 are made exact, so that perpendicular and parallel
axes stay exactly so (a ``-3.7e-6`` coupling would change the zero pattern of ``S_EE`` and with
it the compensator). Every snap is listed in :attr:`UrdfChain.notes` (``mixedctl analyze``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from xml.etree.ElementTree import Element

import defusedxml.ElementTree as SafeET
import numpy as np
from defusedxml import DefusedXmlException
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..files import read_regular
from .description import Visual
from .ranges import (
    ANGLE,
    AXIS,
    FRICTION,
    GEAR_RATIO,
    INERTIA,
    LENGTH,
    LIMIT_POSITION,
    LIMIT_RATE,
    LINK_MASS,
    PART_MASS,
    ROTOR_INERTIA,
    Range,
    inertia_problem,
    name_problem,
)
from .reader import Reader
from .urdf_visuals import link_visuals

__all__ = ["SNAP_ANGLE", "UrdfBody", "UrdfChain", "UrdfJoint", "load_urdf_chain"]

SNAP_ANGLE = 1e-4
MAX_URDF_BYTES = 8 << 20
Mat = NDArray[np.float64]
# an XML number: ASCII digits only (float() would also read "1_0", "١", "inf" and "nan")
_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")


@dataclass(frozen=True)
class UrdfBody:
    """A rigid body after merging its fixed children.

    Mass [kg], centre of mass [m] and inertia about it [kg m^2], in the body's link frame.
    """

    mass: float
    com: Mat
    inertia: Mat


@dataclass(frozen=True)
class UrdfJoint:
    """One moving joint of the chain.

    Attributes:
        name: URDF joint name.
        type: ``revolute`` (also ``continuous``) or ``prismatic``.
        rotation: rotation of the joint frame in the parent link frame (3x3).
        translation: joint origin in the parent link frame [m].
        axis: unit joint axis in the joint frame.
        body: the child body (fixed descendants merged), in the joint (child link) frame.
        limits: ``(lower, upper, velocity, effort)``, ``None`` entries when absent.
        transmission: ``drake:rotor_inertia`` and ``drake:gear_ratio`` when given.
        visuals: the child body's drawable shapes (``urdf_visuals.py``), in its frame.
        dynamics: ``<dynamics damping friction>``: viscous [N m s/rad] and Coulomb [N m].
    """

    name: str
    type: str
    rotation: Mat
    translation: Mat
    axis: Mat
    body: UrdfBody
    limits: tuple[float | None, float | None, float | None, float | None]
    transmission: dict[str, float]
    visuals: tuple[Visual, ...] = ()
    dynamics: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class UrdfChain:
    """The moving joints from ``base`` to ``tip``, what was snapped, the base's shapes.

    ``base_visuals`` includes the shapes of links fixed to the base; ``unused`` lists what
    the URDF holds that the model leaves out.
    """

    joints: tuple[UrdfJoint, ...]
    notes: tuple[str, ...]
    base_visuals: tuple[Visual, ...] = ()
    unused: tuple[str, ...] = ()


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source
        self.notes: list[str] = []
        self.unused: list[str] = []

    def fail(self, where: str, message: str) -> DescriptionError:
        return DescriptionError(self.source, where, message)

    def floats(
        self, element: Element, attr: str, n: int, where: str, default: str, rng: Range
    ) -> Mat:
        """``n`` numbers of attribute ``attr``, each in ``rng`` (the YAML route's ranges)."""
        text = element.get(attr, default)
        words = text.split()
        if len(words) != n or not all(_NUMBER.match(w) for w in words):
            raise self.fail(f"{where}.{attr}", f"expected {n} decimal numbers, got "
                            f"{len(words)} word(s)")  # fmt: skip
        key = f"{where}.{attr}"
        values = [self.within(float(w), key if n == 1 else f"{key}[{k}]", rng)
                  for k, w in enumerate(words)]  # fmt: skip
        return np.array(values, dtype=float)

    def within(self, value: float, key: str, rng: Range) -> float:
        """``value`` checked against the YAML route's range (messages name this URDF)."""
        return Reader(self.source).within(value, key, rng)

    def number(self, element: Element | None, attr: str, where: str, rng: Range) -> float | None:
        if element is None or element.get(attr) is None:
            return None
        return float(self.floats(element, attr, 1, where, "", rng)[0])

    def rotation(self, rpy: Mat, where: str) -> Mat:
        snapped = []
        for k, angle in enumerate(rpy):
            quarter = round(angle / (math.pi / 2))
            target = quarter * math.pi / 2
            if angle != target and abs(angle - target) <= SNAP_ANGLE:
                self.notes.append(f"{where}: rpy[{k}] {float(angle)!r} snapped to {quarter}*pi/2")
                angle = target
            snapped.append(angle)
        r = _rpy_matrix(*snapped)
        exact = np.where(np.abs(r) < 1e-12, 0.0, r)
        exact = np.where(np.abs(np.abs(exact) - 1.0) < 1e-12, np.sign(exact), exact)
        return exact

    def origin(self, element: Element, where: str) -> tuple[Mat, Mat]:
        """``element``'s ``<origin>``: rotation and translation [m] in the parent frame.

        The rpy angles are snapped as ``rotation`` does; no ``<origin>``: identity and zero.
        """
        origin = element.find("origin")
        if origin is None:
            return np.eye(3), np.zeros(3)
        xyz = self.floats(origin, "xyz", 3, f"{where}.origin", "0 0 0", LENGTH)
        rpy = self.floats(origin, "rpy", 3, f"{where}.origin", "0 0 0", ANGLE)
        return self.rotation(rpy, f"{where}.origin"), xyz


def _rpy_matrix(roll: float, pitch: float, yaw: float) -> Mat:
    """URDF's fixed-axis roll-pitch-yaw: ``Rz(yaw) Ry(pitch) Rx(roll)``."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch),
                              math.sin(pitch), math.cos(yaw), math.sin(yaw))  # fmt: skip
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    out: Mat = rz @ ry @ rx
    return out


def _body(reader: _Reader, link: Element, *, required: bool) -> UrdfBody:
    """A link's inertial; ``required`` for the child of a moving joint."""
    where = f"link[{link.get('name')}]"
    inertial = link.find("inertial")
    if inertial is None:
        if required:
            raise reader.fail(f"{where}.inertial", "missing (a moving joint's link needs one)")
        return UrdfBody(0.0, np.zeros(3), np.zeros((3, 3)))
    rot, xyz = reader.origin(inertial, f"{where}.inertial")
    mass = reader.number(inertial.find("mass"), "value", f"{where}.inertial.mass", PART_MASS)
    if mass is None:
        raise reader.fail(f"{where}.inertial.mass", "missing")
    el = inertial.find("inertia")
    if el is None:
        raise reader.fail(f"{where}.inertial.inertia", "missing")
    names = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
    vals = [reader.number(el, k, f"{where}.inertial.inertia", INERTIA) for k in names]
    if any(v is None for v in vals):
        raise reader.fail(f"{where}.inertial.inertia", "needs ixx ixy ixz iyy iyz izz")
    ixx, ixy, ixz, iyy, iyz, izz = (float(v) for v in vals if v is not None)
    local = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    problem = inertia_problem(local)
    if problem:
        raise reader.fail(f"{where}.inertial.inertia", problem)
    return UrdfBody(mass, xyz, rot @ local @ rot.T)


def _merge(parent: UrdfBody, child: UrdfBody, rot: Mat, xyz: Mat) -> UrdfBody:
    """``child`` (in its frame, placed at ``rot, xyz`` in the parent's) merged into ``parent``."""
    mass = parent.mass + child.mass
    if mass == 0.0:
        return parent
    child_com = rot @ child.com + xyz
    com = (parent.mass * parent.com + child.mass * child_com) / mass
    total = np.zeros((3, 3))
    for body, c, inertia in ((parent, parent.com, parent.inertia),
                             (child, child_com, rot @ child.inertia @ rot.T)):  # fmt: skip
        d = c - com
        total += inertia + body.mass * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
    return UrdfBody(mass, com, total)


def load_urdf_chain(path: Path, *, base: str, tip: str, source: str) -> UrdfChain:
    """Read the serial chain from link ``base`` to link ``tip``.

    Args:
        path: the URDF file.
        base: name of the fixed base link.
        tip: name of the last link.
        source: the description file, for messages (``<source>: urdf ...: ...``).

    Raises:
        DescriptionError: one line naming the URDF file and the element.
    """
    where_file = f"urdf {path}"
    reader = _Reader(source)
    try:
        data = read_regular(path, limit=MAX_URDF_BYTES)
    except OSError as exc:
        raise reader.fail(where_file, f"cannot read: {exc.strerror or exc}") from None
    if len(data) > MAX_URDF_BYTES:
        raise reader.fail(where_file, f"larger than {MAX_URDF_BYTES} bytes")
    try:
        root = SafeET.fromstring(data, forbid_dtd=True)
    except DefusedXmlException as exc:
        raise reader.fail(where_file, f"refused: {type(exc).__name__} (entities and DTDs "
                          "are not allowed)") from None  # fmt: skip
    except SafeET.ParseError as exc:
        raise reader.fail(where_file, f"not well-formed XML: {exc}") from None
    if root.tag != "robot":
        # (the tag is not echoed: a urdf: path may name any XML file)
        raise reader.fail(where_file, "not a URDF: the root element is not <robot>")
    reader.source = f"{source}: {where_file}"
    links, by_child = _tree(reader, root)
    for name, what in ((base, "base"), (tip, "tip")):
        if name not in links:
            raise reader.fail(what, f"no link named {name!r} in the URDF")
    path_joints: list[Element] = []
    link = tip
    while link != base:
        up = by_child.get(link)
        if up is None:
            raise reader.fail("tip", f"no chain from {base!r} to {tip!r} (stopped at {link!r})")
        path_joints.append(up)
        parent = up.find("parent")
        link = str(parent.get("link")) if parent is not None else ""
        if len(path_joints) > len(links):
            raise reader.fail("tip", "the joints form a cycle")
    path_joints.reverse()
    transmissions = _transmissions(reader, root)
    # acc: the current path link's frame in the frame of the last moving joint's link (or the
    # base): fixed joints compose into it, the next moving joint's origin is taken through it
    acc_rot, acc_xyz = np.eye(3), np.zeros(3)
    joints: list[UrdfJoint] = []
    moving: list[Element] = []
    here = path.parent

    def shapes(name: str, rot: Mat, xyz: Mat) -> tuple[Visual, ...]:
        return tuple(link_visuals(reader, links[name], here, rotation=rot, translation=xyz,
                                  where=f"link[{name}]"))  # fmt: skip

    base_visuals = shapes(base, np.eye(3), np.zeros(3))
    for joint in path_joints:
        name = str(joint.get("name"))
        where = f"joint[{name}]"
        jtype = joint.get("type")
        problem = name_problem(name) if jtype != "fixed" else ""
        if problem:
            raise reader.fail(f"{where}.name", problem)
        if joint.find("mimic") is not None:
            raise reader.fail(where, "mimic joints are not supported inside the chain")
        if jtype not in ("revolute", "continuous", "prismatic", "fixed"):
            raise reader.fail(where, f"type {jtype!r} is not supported inside the chain "
                              "(revolute, continuous, prismatic, fixed)")  # fmt: skip
        rot, xyz = reader.origin(joint, where)
        rot, xyz = acc_rot @ rot, acc_rot @ xyz + acc_xyz
        child_name = str(joint.find("child").get("link"))  # type: ignore[union-attr]
        body = _body(reader, links[child_name], required=jtype != "fixed")
        if jtype == "fixed":
            if joints:
                last = joints[-1]
                merged = _merge(last.body, body, rot, xyz)
                drawn = last.visuals + shapes(child_name, rot, xyz)
                joints[-1] = replace(last, body=merged, visuals=drawn)
            else:
                base_visuals += shapes(child_name, rot, xyz)
                reader.notes.append(f"{where}: fixed joint before the first moving joint: "
                                    f"{child_name} is part of the base")  # fmt: skip
            acc_rot, acc_xyz = rot, xyz
            continue
        axis_el = joint.find("axis")  # (an Element without children is falsy: test for None)
        axis_el = axis_el if axis_el is not None else Element("axis")
        axis = reader.floats(axis_el, "xyz", 3, f"{where}.axis", "1 0 0", AXIS)
        norm = float(np.linalg.norm(axis))
        if norm < 1e-9:
            raise reader.fail(f"{where}.axis", "must be a nonzero vector")
        axis = axis / norm
        axis = np.where(np.abs(axis) < 1e-12, 0.0, axis)
        lo, hi, vel, eff = _limits(reader, joint.find("limit"), where)
        if jtype == "continuous":
            lo = hi = None
        joints.append(UrdfJoint(
            name=name, type="prismatic" if jtype == "prismatic" else "revolute", rotation=rot,
            translation=xyz, axis=axis, body=body, limits=(lo, hi, vel, eff),
            transmission=transmissions.get(name, {}),
            visuals=shapes(child_name, np.eye(3), np.zeros(3)),
            dynamics=_dynamics(reader, joint.find("dynamics"), where),
        ))  # fmt: skip
        moving.append(joint)
        acc_rot, acc_xyz = np.eye(3), np.zeros(3)
    if not joints:
        raise reader.fail("tip", f"no moving joint between {base!r} and {tip!r}")
    for uj, joint in zip(joints, moving, strict=True):  # the moved body, fixed children merged
        child = joint.find("child").get("link")  # type: ignore[union-attr]
        reader.within(uj.body.mass, f"link[{child}].inertial.mass (with its fixed children)",
                      LINK_MASS)  # fmt: skip
    chain_links = {base, *(str(j.find("child").get("link")) for j in path_joints)}  # type: ignore[union-attr]
    _unused(reader, root, path_joints, chain_links)
    return UrdfChain(joints=tuple(joints), notes=tuple(reader.notes), base_visuals=base_visuals,
                     unused=tuple(reader.unused))  # fmt: skip


def _dynamics(reader: _Reader, element: Element | None, where: str) -> tuple[float, float]:
    """``<dynamics damping friction>`` (0 when absent); other attributes listed as unused."""
    if element is None:
        return 0.0, 0.0
    key = f"{where}.dynamics"
    damping = reader.number(element, "damping", key, FRICTION) or 0.0
    friction = reader.number(element, "friction", key, FRICTION) or 0.0
    others = sorted(a for a in element.attrib if a not in ("damping", "friction"))
    if others:
        reader.unused.append(f"<dynamics> attributes {', '.join(others)} (not URDF's): {where}")
    return damping, friction


_JOINT_READ = {"parent", "child", "origin", "axis", "limit", "dynamics"}
_LINK_READ = {"inertial", "visual"}


def _unused(
    reader: _Reader, root: Element, path_joints: list[Element], chain_links: set[str]
) -> None:
    """What the URDF holds that the model leaves out, for ``analyze`` (never silently).

    One line per kind of thing, naming where (``reader.unused`` already holds the visuals
    and ``<dynamics>`` attributes; those of one kind are merged into one line here).
    """
    found: dict[str, list[str]] = {}
    for line in reader.unused:
        what, _, where = line.rpartition(": ")
        found.setdefault(what, []).append(where)
    for joint in path_joints:
        for tag in sorted({c.tag for c in joint} - _JOINT_READ):
            found.setdefault(f"<{tag}> (not part of the model)", []).append(
                f"joint[{joint.get('name')}]"
            )
    for link in root.findall("link"):
        name = link.get("name")
        if name not in chain_links:
            continue
        if link.findall("collision"):
            found.setdefault("<collision> shapes (the MuJoCo export's tip alone collides)",
                             []).append(f"link[{name}]")  # fmt: skip
        for tag in sorted({c.tag for c in link} - _LINK_READ - {"collision"}):
            found.setdefault(f"<{tag}> (not part of the model)", []).append(f"link[{name}]")
    off = sorted(str(link.get("name")) for link in root.findall("link")
                 if link.get("name") not in chain_links)  # fmt: skip
    if off:
        found["links off the chain from base to tip"] = off
    for tag in sorted({c.tag for c in root} - {"link", "joint", "transmission"}):
        found[f"<{tag}> elements (not part of the model)"] = [str(len(root.findall(tag)))]
    reader.unused = [f"{what}: {_some(where)}" for what, where in found.items()]


def _some(names: list[str]) -> str:
    shown = ", ".join(names[:4])
    return shown + (f" and {len(names) - 4} more" if len(names) > 4 else "")


def _tree(reader: _Reader, root: Element) -> tuple[dict[str, Element], dict[str, Element]]:
    """The links by name and each link's parent joint, refusing what is not a tree.

    Every link and joint is named once, every joint names a declared parent and child, and
    no link is the child of two joints (else which joint moves it would depend on the order
    of the XML).
    """
    links: dict[str, Element] = {}
    for el in root.findall("link"):
        name = el.get("name")
        if not name:
            raise reader.fail("link", "a <link> has no name")
        if name in links:
            raise reader.fail(f"link[{name}]", "duplicate link name")
        links[name] = el
    by_child: dict[str, Element] = {}
    seen: set[str] = set()
    for joint in root.findall("joint"):
        name = joint.get("name")
        if not name:
            raise reader.fail("joint", "a <joint> has no name")
        where = f"joint[{name}]"
        if name in seen:
            raise reader.fail(where, "duplicate joint name (one sidecar entry would name both)")
        seen.add(name)
        ends: dict[str, str] = {}
        for end in ("parent", "child"):
            end_el = joint.find(end)
            link = end_el.get("link") if end_el is not None else None
            if not link:
                raise reader.fail(f"{where}.{end}", f'missing (<{end} link="..."/>)')
            if link not in links:
                raise reader.fail(f"{where}.{end}", f"link {link!r} is not declared")
            ends[end] = link
        child = ends["child"]
        if child == ends["parent"]:
            raise reader.fail(where, f"link {child!r} is both its parent and its child")
        if child in by_child:
            other = by_child[child].get("name")
            message = f"link {child!r} is already the child of joint {other!r}"
            raise reader.fail(f"{where}.child", f"{message} (a URDF is a tree: one parent each)")
        by_child[child] = joint
    return links, by_child


_URDF_RATE = Range(nonnegative=True, limit=LIMIT_RATE.limit)  # URDF writes 0 for "not given"


def _limits(
    reader: _Reader, limit: Element | None, where: str
) -> tuple[float | None, float | None, float | None, float | None]:
    """``<limit lower upper velocity effort>`` in the YAML route's ranges.

    ``lower > upper`` and negative rates are refused; 0 for a rate, and ``lower == upper``
    (URDF's default 0 for both), mean "not given" (noted).
    """
    key = f"{where}.limit"
    lo, hi = (reader.number(limit, k, key, LIMIT_POSITION) for k in ("lower", "upper"))
    vel, eff = (reader.number(limit, k, key, _URDF_RATE) for k in ("velocity", "effort"))
    if lo is not None and hi is not None:
        if lo > hi:
            raise reader.fail(f"{key}.upper", f"must be >= lower ({lo:g}), got {hi:g}")
        if lo == hi:
            reader.notes.append(f"{key}: lower = upper = {lo:g} read as no position range")
            lo = hi = None
    return lo, hi, vel or None, eff or None


_TRANSMISSION = {"rotor_inertia": ROTOR_INERTIA, "gear_ratio": GEAR_RATIO}


def _transmissions(reader: _Reader, root: Element) -> dict[str, dict[str, float]]:
    """``drake:rotor_inertia`` / ``drake:gear_ratio`` of ``<transmission>`` tags, by joint."""
    out: dict[str, dict[str, float]] = {}
    for trans in root.findall("transmission"):
        joint = trans.find("joint")
        if joint is None or joint.get("name") is None:
            continue
        values: dict[str, float] = {}
        for child in trans.iter():
            tag = child.tag.rsplit("}", 1)[-1]
            if tag in ("rotor_inertia", "gear_ratio") and child.get("value") is not None:
                where = f"transmission[{trans.get('name')}].{tag}"
                value = reader.number(child, "value", where, _TRANSMISSION[tag])
                if value is not None:
                    values[tag] = value
        if values:
            out[str(joint.get("name"))] = values
    return out
