"""Where the MJCF's bodies sit: frames, rotations, and each kinematics' conventions.

:func:`geometry` makes the kinematics choice once (DH, planar or URDF); the MJCF builder asks
the returned :class:`Geometry` where a joint's body goes, its axis, its link's end and the tip,
and never looks at ``desc.kinematics`` itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..model.description import Joint, RobotDescription

__all__ = ["Frame", "Geometry", "axis_frame", "fmt", "geometry", "identity", "quat"]

FloatArray = NDArray[np.float64]


def fmt(values: object) -> str:
    """Numbers as MJCF writes them: shortest round-trip ``repr``, space separated."""
    return " ".join(repr(float(v)) for v in np.ravel(np.asarray(values, dtype=float)))


def _rot_x(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_z(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def quat(rot: FloatArray) -> FloatArray:
    """Unit quaternion ``(w, x, y, z)`` of a rotation matrix (Shepperd's method)."""
    r = np.asarray(rot, dtype=float)
    trace = float(np.trace(r))
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    out: FloatArray = np.array(q) / math.sqrt(sum(v * v for v in q))
    return out


def axis_frame(axis: FloatArray) -> FloatArray:
    """A rotation whose third column is the unit ``axis``."""
    z = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


@dataclass(frozen=True)
class Frame:
    """Link frame ``i`` in its MuJoCo body: ``p_body = translation + rotation p_link``."""

    rotation: FloatArray
    translation: FloatArray

    def point(self, p: object) -> FloatArray:
        """``p`` [m] of the link frame in the body's frame."""
        out: FloatArray = self.translation + self.rotation @ np.asarray(p, dtype=float)
        return out


def identity() -> Frame:
    """The base's frame (a fresh one: callers may keep its arrays)."""
    return Frame(np.eye(3), np.zeros(3))


@dataclass(frozen=True)
class Geometry:
    """The URDF convention: a link's body is its link frame at the joint's origin."""

    desc: RobotDescription

    def link_frame(self, joint: Joint) -> Frame:
        """Link frame of ``joint``'s link in its body."""
        return identity()

    def placement(self, index: int, parent: Frame) -> tuple[FloatArray, FloatArray]:
        """Position and rotation of joint ``index``'s body in its parent body."""
        joint = self.desc.joints[index]
        if joint.origin is not None:
            return np.array(joint.origin.translation), np.array(joint.origin.rotation)
        return self._offset(index, parent), parent.rotation @ _rot_z(joint.theta)

    def _offset(self, index: int, parent: Frame) -> FloatArray:
        """Where a joint without an origin sits in its parent body."""
        return parent.translation.copy()

    def axis(self, joint: Joint) -> FloatArray:
        """The joint's axis in its body."""
        if joint.origin is not None:
            return np.array(joint.origin.axis)
        return np.array([0.0, 0.0, 1.0])

    def inertia(self, inertia: FloatArray) -> FloatArray:
        """The link's inertia as MuJoCo gets it (as it is but for planar chains)."""
        return inertia

    def link_end(self, index: int, frame: Frame) -> tuple[FloatArray, FloatArray]:
        """The capsules' corner and end of link ``index`` (where the next joint sits)."""
        end = self._end(index, frame)
        if index + 1 < self.desc.n_joints and self.desc.joints[index + 1].origin is not None:
            end = np.array(self.desc.joints[index + 1].origin.translation)  # type: ignore[union-attr]
        return self._corner(end), end

    def _end(self, index: int, frame: Frame) -> FloatArray:
        return frame.translation

    def _corner(self, end: FloatArray) -> FloatArray:
        return end

    def tip(self, frame: Frame) -> FloatArray:
        """The tip in the last body (a URDF's: past its centre of mass, as far again)."""
        return frame.point(2.0 * np.array(self.desc.joints[-1].link.com))


class _Dh(Geometry):
    """DH: a body per joint frame, its link frame at ``(a, 0, d)`` turned by ``Rx(alpha)``."""

    def link_frame(self, joint: Joint) -> Frame:
        return Frame(_rot_x(joint.alpha), np.array([joint.a, 0.0, joint.d]))

    def _corner(self, end: FloatArray) -> FloatArray:
        return np.array([0.0, 0.0, end[2]])

    def tip(self, frame: Frame) -> FloatArray:
        return frame.point([0.0, 0.0, 0.0])  # the origin of frame N


class _Planar(Geometry):
    """Planar: a body per link frame, joints about the base ``z`` (prismatic: along ``x``)."""

    def _offset(self, index: int, parent: Frame) -> FloatArray:
        prev = self.desc.joints[index - 1].a if index > 0 else 0.0
        return parent.point([prev, 0.0, 0.0])

    def axis(self, joint: Joint) -> FloatArray:
        if joint.origin is None and joint.type == "prismatic":
            return np.array([1.0, 0.0, 0.0])
        return super().axis(joint)

    def inertia(self, inertia: FloatArray) -> FloatArray:
        # moments about in-plane axes never act in the plane; MuJoCo needs them physical
        return np.diag([inertia[2, 2]] * 3)

    def _end(self, index: int, frame: Frame) -> FloatArray:
        return np.array([self.desc.joints[index].a, 0.0, 0.0])

    def tip(self, frame: Frame) -> FloatArray:
        return np.array([self.desc.joints[-1].a, 0.0, 0.0])  # the end of the last link


def geometry(desc: RobotDescription) -> Geometry:
    """The body placement conventions of ``desc``'s kinematics (chosen here, once)."""
    if desc.kinematics == "dh":
        return _Dh(desc)
    if desc.kinematics == "planar":
        return _Planar(desc)
    return Geometry(desc)
