"""The identified parameters written into the robot's own description file.

Each joint's body (``BODY_PARAMETERS``, which lump the link with the rotor masses and
transverse inertias it carries and, for the tip link, the payload) becomes its link's
``mass``, ``com`` and ``inertia`` once the described rotors are taken back out (the
description lists them apart and the model adds them again); the rotor's axial inertia, the
spring's stiffness and the drive friction are written as they are. The spring damping has no
key in a description (the model has no such term): it is reported, not written.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from ..model.description import RobotDescription
from ..model.regressor import BODY_PARAMETERS
from .jets import IdentificationError

__all__ = ["identified_yaml", "link_values"]

FloatArray = NDArray[np.float64]


def link_values(
    desc: RobotDescription, pi: FloatArray, names: tuple[str, ...], *, source: str
) -> list[dict[str, Any]]:
    """Each link's ``mass``, ``com`` and ``inertia`` (about the com) of ``pi``.

    Raises:
        IdentificationError: a body lighter than the rotors the description puts on it, or
            whose inertia without them is not positive definite.
    """
    at = {name: k for k, name in enumerate(names)}
    out = []
    for i, joint in enumerate(desc.joints, start=1):
        first = at[f"{joint.name}.m"]
        m, hx, hy, hz, ixx, ixy, ixz, iyy, iyz, izz = pi[first : first + len(BODY_PARAMETERS)]
        h = np.array([hx, hy, hz])
        i_o = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        for other in desc.joints:  # the rotors the model adds to this link again
            motor = other.motor
            if motor.link != i:
                continue
            p, a = np.array(motor.position), np.array(motor.axis)
            m -= motor.rotor_mass
            h = h - motor.rotor_mass * p
            i_o = i_o - motor.rotor_transverse_inertia * (np.eye(3) - np.outer(a, a))
            i_o = i_o - motor.rotor_mass * (float(p @ p) * np.eye(3) - np.outer(p, p))
        if not m > 0:
            raise IdentificationError(
                f"{source}: link of joint {joint.name}: identified lighter ({m + 0:.6g} kg "
                "without its rotors) than the rotors the description puts on it"
            )
        com = h / m
        i_c = i_o - m * (float(com @ com) * np.eye(3) - np.outer(com, com))
        i_c = 0.5 * (i_c + i_c.T)
        if desc.kinematics == "planar":  # the plane's Izz alone (a planar link is no 3-D body)
            if not i_c[2, 2] > 0:
                raise IdentificationError(
                    f"{source}: link of joint {joint.name}: its identified Izz without the "
                    f"described rotors is {i_c[2, 2]:.6g}"
                )
            out.append({"mass": float(m), "com": [float(com[0]), float(com[1])],
                        "inertia": float(i_c[2, 2])})  # fmt: skip
            continue
        if np.linalg.eigvalsh(i_c).min() <= -1e-12 * max(1e-12, float(np.abs(i_c).max())):
            raise IdentificationError(
                f"{source}: link of joint {joint.name}: its identified inertia without the "
                "described rotors is not positive definite"
            )
        out.append({
            "mass": float(m),
            "com": [float(v) for v in com],
            "inertia": [[float(v) for v in row] for row in i_c],
        })  # fmt: skip
    return out


def identified_yaml(
    path: Path, desc: RobotDescription, pi: FloatArray, names: tuple[str, ...]
) -> bytes:
    """The description at ``path`` with the identified values in place of its own.

    Raises:
        IdentificationError: a description whose joints come from a URDF (its links are
            the URDF's: writing a URDF is not supported), or links :func:`link_values`
            refuses.
    """
    data = yaml.safe_load(path.read_text())
    joints = data.get("joints") if isinstance(data, dict) else None
    if not isinstance(joints, list) or len(joints) != desc.n_joints:
        raise IdentificationError(
            f"{path}: joints: the links are not in this file (a URDF's): writing the "
            "identified values needs a description that lists its joints"
        )
    at = {name: k for k, name in enumerate(names)}
    links = link_values(desc, pi, names, source=str(path))
    for entry, joint, link in zip(joints, desc.joints, links, strict=True):
        entry["link"] = link
        entry.setdefault("motor", {})["rotor_inertia"] = float(
            pi[at[f"{joint.name}.rotor_inertia"]]
        )
        if joint.elastic:
            entry["stiffness"] = float(pi[at[f"{joint.name}.stiffness"]])
        viscous = float(pi[at[f"{joint.name}.viscous"]])
        coulomb = float(pi[at[f"{joint.name}.coulomb"]])
        entry.pop("friction", None)
        if viscous > 0 or coulomb > 0:
            entry["friction"] = {"viscous": viscous, "coulomb": coulomb}
    header = f"# {path.name} with the parameters identified by mixedctl identify\n"
    return (header + yaml.safe_dump(data, sort_keys=False)).encode()
