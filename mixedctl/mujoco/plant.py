"""MuJoCo's physics as the plant: state in the project's coordinates, accelerations, steps.

The project's state is ``x = (q, theta, qd, thetad)`` (``theta`` per elastic joint, reflected
through the gear); MuJoCo's has each link coordinate and each rotor hinge ``phi`` (a rotor body
of its own: ``phi = k_r theta`` for an elastic joint, ``phi = k_r q`` for a rigid one held by an
equality). The motor torque ``tau_i`` is the control of the model's ``<motor>`` actuator
``i``: on the rotor hinge through ``gear = 1 / k_r`` where the rotor is a body of its own, else
on the link coordinate.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import RobotDescription
from .mjcf import Mjcf

__all__ = ["GL_BACKENDS", "Contacts", "MujocoPlant", "compile_mjcf", "gl_problem", "load_mujoco"]

FloatArray = NDArray[np.float64]


# the values MuJoCo's bindings accept for MUJOCO_GL on Linux (others raise at their import)
GL_BACKENDS = (
    "egl",
    "osmesa",
    "glfw",
    "glx",
    "enable",
    "enabled",
    "on",
    "true",
    "1",
    "",
    "disable",
    "disabled",
    "off",
    "false",
    "0",
)


def gl_problem() -> str | None:
    """What is wrong with ``MUJOCO_GL`` for rendering, or ``None`` (physics never needs it)."""
    value = os.environ.get("MUJOCO_GL")
    if value is None or value.lower().strip() in GL_BACKENDS:
        return None
    return f"MUJOCO_GL={value[:40]!r} is not a MuJoCo GL back end (egl, osmesa, glfw)"


def load_mujoco() -> Any:
    """Import MuJoCo (an optional dependency: ``pip install mujoco``).

    MuJoCo's bindings raise at their import for an ``MUJOCO_GL`` they do not know, though the
    physics needs no GL: such a value is set aside for the import (rendering then refuses it,
    :func:`gl_problem`). MuJoCo's warnings are counted in ``MjData.warning``, which the plant
    reads; without a handler their text would go to ``MUJOCO_LOG.TXT`` in the working folder
    and as raw lines to stdout.

    Raises:
        ImportError: with the install hint.
    """
    if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
        # before the import, which picks the GL back end: offscreen EGL without a display
        os.environ["MUJOCO_GL"] = "egl"
    invalid = gl_problem() is not None
    value = os.environ.get("MUJOCO_GL", "")
    try:
        if invalid:
            os.environ["MUJOCO_GL"] = "disable"
        import mujoco
    except ImportError as exc:  # pragma: no cover - installed by make install
        raise ImportError("the MuJoCo plant needs the mujoco package: pip install mujoco") from exc
    finally:
        if invalid:
            os.environ["MUJOCO_GL"] = value
    mujoco.set_mju_user_warning(_counted)
    return mujoco


def _counted(message: str) -> None:
    """MuJoCo's warning handler: nothing to print (the plant reads ``MjData.warning``)."""
    del message


def compile_mjcf(desc: RobotDescription, mjcf: Mjcf) -> None:
    """Compile ``mjcf`` in MuJoCo (meshes read, sizes checked) before anything is built.

    Raises:
        DescriptionError: what MuJoCo refused (its first line; the mesh's file where it is
            one), naming the description.
    """
    mj = load_mujoco()
    try:
        mj.MjModel.from_xml_string(mjcf.xml)
    except ValueError as exc:
        text = " ".join(str(exc).split())
        # the mesh it names, by its file or by its asset's name in the MJCF
        assets = re.findall(r'<mesh name="([^"]+)" file="([^"]+)"', mjcf.xml)
        named = [file for name, file in assets if f"'{name}'" in text or Path(file).name in text]
        where = f"visual mesh {named[0]}" if named else "mujoco"
        message = f"MuJoCo cannot load the model: {text[:300]}"
        raise DescriptionError(desc.source, where, message) from None


@dataclass(frozen=True)
class Contacts:
    """What MuJoCo's constraints did at one instant.

    Attributes:
        limits: names of the joints at a position limit.
        contact: whether the tip touches the plane.
    """

    limits: tuple[str, ...]
    contact: bool


class MujocoPlant:
    """One MuJoCo model and data; not thread-safe (one per thread)."""

    def __init__(self, desc: RobotDescription, mjcf: Mjcf) -> None:
        mj = load_mujoco()
        self.mj = mj
        self.desc = desc
        self.mjcf = mjcf
        self.model = mj.MjModel.from_xml_string(mjcf.xml)
        self.data = mj.MjData(self.model)
        jnt = self.model.joint
        self._q_adr = np.array([jnt(n).qposadr[0] for n in mjcf.link_joints])
        self._v_adr = np.array([jnt(n).dofadr[0] for n in mjcf.link_joints])
        gear = np.array([j.motor.gear_ratio for j in desc.joints])
        # rotor hinges: elastic joints' (in the order of theta) and rigid ones' held by equality
        el = list(desc.elastic_indices)
        rigid = [
            i
            for i, name in enumerate(mjcf.rotor_joints)
            if name is not None and i not in desc.elastic_indices
        ]
        self._el_q, self._el_v = self._addresses(jnt, [mjcf.rotor_joints[i] for i in el])
        self._rigid = rigid
        self._rigid_q, self._rigid_v = self._addresses(jnt, [mjcf.rotor_joints[i] for i in rigid])
        self._el_gear, self._rigid_gear = gear[el], gear[rigid]
        self._limit_joint = {int(jnt(n).id): n for n in mjcf.link_joints}
        self._tip_geom = int(self.model.geom("tip").id)

    @staticmethod
    def _addresses(
        jnt: Any, names: list[str | None]
    ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        q = np.array([int(jnt(n).qposadr[0]) for n in names], dtype=np.int64)
        v = np.array([int(jnt(n).dofadr[0]) for n in names], dtype=np.int64)
        return q, v

    def set_state(self, x: FloatArray) -> None:
        """Put the project's state ``x`` into MuJoCo's ``qpos``/``qvel``."""
        n, ne = self.desc.n_joints, len(self.desc.elastic_indices)
        q, qd = x[:n], x[n + ne : 2 * n + ne]
        d = self.data
        d.qpos[self._q_adr], d.qvel[self._v_adr] = q, qd
        d.qpos[self._el_q] = self._el_gear * x[n : n + ne]
        d.qvel[self._el_v] = self._el_gear * x[2 * n + ne :]
        d.qpos[self._rigid_q] = self._rigid_gear * q[self._rigid]  # on their equality
        d.qvel[self._rigid_v] = self._rigid_gear * qd[self._rigid]

    def state(self) -> FloatArray:
        """The project's ``x`` from MuJoCo's ``qpos``/``qvel``."""
        d = self.data
        theta, thetad = d.qpos[self._el_q] / self._el_gear, d.qvel[self._el_v] / self._el_gear
        return np.concatenate([d.qpos[self._q_adr], theta, d.qvel[self._v_adr], thetad])

    def apply(self, tau: FloatArray) -> None:
        """Motor torques ``tau`` (joint order) through the model's own ``<motor>`` actuators."""
        self.data.ctrl[:] = np.asarray(tau, dtype=float)

    def accelerations(self, x: FloatArray, tau: FloatArray) -> FloatArray:
        """``x_dot`` of the project's state by ``mj_forward`` (constraints included)."""
        self.set_state(x)
        self.apply(tau)
        before = self._faults()
        self.mj.mj_forward(self.model, self.data)
        n, ne = self.desc.n_joints, len(self.desc.elastic_indices)
        if self._faults() != before:
            return np.full(x.size, np.nan)
        d = self.data
        return np.concatenate(
            [x[n + ne :], d.qacc[self._v_adr], d.qacc[self._el_v] / self._el_gear]
        )

    def _faults(self) -> int:
        """MuJoCo's count of the warnings after which its numbers are not the plant's.

        A non-finite or huge ``qacc``, ``qvel`` or ``qpos`` resets the state; a ``ctrl`` above
        ``mjMAXVAL`` (1e10) is set to 0: either would run on as if nothing happened.
        """
        kinds = self.mj.mjtWarning
        return sum(
            int(self.data.warning[k].number)
            for k in (
                kinds.mjWARN_BADQACC,
                kinds.mjWARN_BADQVEL,
                kinds.mjWARN_BADQPOS,
                kinds.mjWARN_BADCTRL,
            )
        )

    def reset(self, x: FloatArray) -> None:
        """Start from the project's state ``x`` (time 0, no forces)."""
        self.mj.mj_resetData(self.model, self.data)
        self.set_state(x)

    def advance(self, tau: FloatArray, *, period: float, substeps: int) -> FloatArray:
        """``substeps`` of MuJoCo's RK4 over ``period`` with ``tau`` held (zero-order hold).

        MuJoCo's state is the plant's truth (never rewritten from ``x``); returns ``x`` after,
        or NaN where MuJoCo found its accelerations non-finite (it then resets its state,
        which must not pass for a plant state).
        """
        self.model.opt.timestep = period / substeps
        self.apply(tau)
        before = self._faults()
        for _ in range(substeps):
            self.mj.mj_step(self.model, self.data)
        if self._faults() != before:  # MuJoCo reset its state (or zeroed ctrl): diverged here
            return np.full(self.desc.n_joints * 2 + 2 * len(self.desc.elastic_indices), np.nan)
        return self.state()

    def contacts(self) -> Contacts:
        """The joint limits and tip contacts active in the last step."""
        d, mj = self.data, self.mj
        limited = set()
        for k in range(d.nefc):
            if d.efc_type[k] == mj.mjtConstraint.mjCNSTR_LIMIT_JOINT:
                limited.add(self._limit_joint.get(int(d.efc_id[k]), ""))
        geoms = (d.contact.geom1[: d.ncon], d.contact.geom2[: d.ncon])
        touch = bool(np.any(geoms[0] == self._tip_geom) or np.any(geoms[1] == self._tip_geom))
        return Contacts(limits=tuple(sorted(n for n in limited if n)), contact=touch)
