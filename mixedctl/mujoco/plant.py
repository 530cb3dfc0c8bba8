"""MuJoCo's physics as the plant: state in the project's coordinates, accelerations, steps.

The project's state is ``x = (q, theta, qd, thetad)`` (``theta`` per elastic joint, reflected
through the gear); MuJoCo's has each link coordinate and each rotor hinge ``phi`` (a rotor body
of its own: ``phi = k_r theta`` for an elastic joint, ``phi = k_r q`` for a rigid one held by an
equality). The motor torque ``tau_i`` acts on the rotor hinge as ``tau_i / k_r`` where the
rotor is a body of its own, else on the link coordinate.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..model.description import RobotDescription
from .mjcf import Mjcf

__all__ = ["Contacts", "MujocoPlant", "load_mujoco"]

FloatArray = NDArray[np.float64]


def load_mujoco() -> Any:
    """Import MuJoCo (an optional dependency: ``pip install mujoco``).

    Raises:
        ImportError: with the install hint.
    """
    if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
        # before the import, which picks the GL back end: offscreen EGL without a display
        os.environ["MUJOCO_GL"] = "egl"
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - installed by make install
        raise ImportError("the MuJoCo plant needs the mujoco package: pip install mujoco") from exc
    return mujoco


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
        rigid = [i for i, name in enumerate(mjcf.rotor_joints)
                 if name is not None and i not in desc.elastic_indices]  # fmt: skip
        self._el_q, self._el_v = self._addresses(jnt, [mjcf.rotor_joints[i] for i in el])
        self._rigid = rigid
        self._rigid_q, self._rigid_v = self._addresses(jnt, [mjcf.rotor_joints[i] for i in rigid])
        self._el_gear, self._rigid_gear = gear[el], gear[rigid]
        # where motor torque i acts: tau_i / k_r on its rotor hinge, else tau_i on q_i
        self._tau_dof, self._tau_divisor = self._v_adr.copy(), np.ones(desc.n_joints)
        for i, vadr in zip([*el, *rigid], [*self._el_v, *self._rigid_v], strict=True):
            self._tau_dof[i], self._tau_divisor[i] = vadr, gear[i]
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
        """Motor torques ``tau`` (joint order) as MuJoCo's applied generalized forces."""
        d = self.data
        d.qfrc_applied[:] = 0.0
        d.qfrc_applied[self._tau_dof] = np.asarray(tau, dtype=float) / self._tau_divisor

    def accelerations(self, x: FloatArray, tau: FloatArray) -> FloatArray:
        """``x_dot`` of the project's state by ``mj_forward`` (constraints included)."""
        self.set_state(x)
        self.apply(tau)
        self.mj.mj_forward(self.model, self.data)
        n, ne = self.desc.n_joints, len(self.desc.elastic_indices)
        d = self.data
        return np.concatenate(
            [x[n + ne :], d.qacc[self._v_adr], d.qacc[self._el_v] / self._el_gear]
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
        bad = self.data.warning[self.mj.mjtWarning.mjWARN_BADQACC]
        before = int(bad.number)
        for _ in range(substeps):
            self.mj.mj_step(self.model, self.data)
        if int(bad.number) != before:  # MuJoCo reset its state: the run diverged here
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
