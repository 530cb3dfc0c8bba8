"""The identified parameters written into a URDF description: a new URDF and its sidecar.

A URDF description (``urdf:``, ``base``, ``tip``, ``actuators``) keeps its links in the URDF:
each moving joint's child link gets the identified ``<inertial>`` (its frame is the link's,
where the model's link values are; ``writeback.link_values``), and a link fixed to it on the
chain loses its own (the loader merges it into the moving body, whose identified values
already hold it). The sidecar's ``actuators`` get each rotor's axial inertia, each spring's
stiffness and each drive's friction (which overrides the URDF's ``<dynamics>``). Meshes named
by a relative path are made absolute, so the new URDF can live in another folder.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any
from xml.etree.ElementTree import Element, SubElement, tostring

import defusedxml.ElementTree as SafeET
import numpy as np
import yaml
from numpy.typing import NDArray

from ..model.description import RobotDescription
from .jets import IdentificationError
from .writeback import identified_yaml, link_values

__all__ = ["identified_files", "identified_paths", "identified_urdf"]

FloatArray = NDArray[np.float64]


def _chain(root: Element, base: str, tip: str, source: str) -> list[Element]:
    """The URDF's joints from ``base`` to ``tip``, in order."""
    parent_joint = {}
    for joint in root.findall("joint"):
        child = joint.find("child")
        if child is not None:
            parent_joint[child.get("link")] = joint
    out: list[Element] = []
    link = tip
    while link != base:
        up = parent_joint.get(link)
        parent = None if up is None else up.find("parent")
        if up is None or parent is None or len(out) > len(parent_joint):
            raise IdentificationError(f"{source}: no chain from {base} to {tip} in its URDF")
        out.append(up)
        link = str(parent.get("link"))
    return out[::-1]


def _set_inertial(link: Element, values: dict[str, Any]) -> None:
    for old in link.findall("inertial"):
        link.remove(old)
    inertial = SubElement(link, "inertial")
    SubElement(inertial, "origin", {"xyz": " ".join(repr(float(v)) for v in values["com"]),
                                    "rpy": "0 0 0"})  # fmt: skip
    SubElement(inertial, "mass", {"value": repr(float(values["mass"]))})
    i = np.asarray(values["inertia"], dtype=float)
    keys = {"ixx": i[0, 0], "ixy": i[0, 1], "ixz": i[0, 2], "iyy": i[1, 1], "iyz": i[1, 2],
            "izz": i[2, 2]}  # fmt: skip
    SubElement(inertial, "inertia", {k: repr(float(v)) for k, v in keys.items()})


def _absolute_meshes(root: Element, folder: Path) -> None:
    for mesh in root.iter("mesh"):
        name = mesh.get("filename", "")
        if name and "://" not in name and not Path(name).is_absolute():
            mesh.set("filename", str((folder / name).resolve()))


def identified_urdf(
    path: Path, desc: RobotDescription, pi: FloatArray, names: tuple[str, ...], *, urdf_name: str
) -> tuple[bytes, bytes]:
    """``(sidecar, URDF)``: the description at ``path`` with the identified values.

    The sidecar names the new URDF as ``urdf_name`` (relative to where the sidecar goes).

    Raises:
        IdentificationError: the URDF has no chain from ``base`` to ``tip``, or a link
            ``writeback.link_values`` refuses.
    """
    data = yaml.safe_load(path.read_text())
    urdf = path.parent / str(data["urdf"])
    root = SafeET.parse(urdf).getroot()
    if root is None:
        raise IdentificationError(f"{urdf}: no robot element")
    links = {str(link.get("name")): link for link in root.findall("link")}
    values = iter(link_values(desc, pi, names, source=str(path)))
    moved = False
    for element in _chain(root, str(data["base"]), str(data["tip"]), str(path)):
        child = element.find("child")
        link = links[str(child.get("link") if child is not None else "")]
        if element.get("type") == "fixed":
            if moved:  # merged into the moving body before it, which holds it now
                for old in link.findall("inertial"):
                    link.remove(old)
            continue
        moved = True
        _set_inertial(link, next(values))
    _absolute_meshes(root, urdf.parent)
    at = {name: k for k, name in enumerate(names)}
    actuators = data.get("actuators") or {}
    for joint in desc.joints:
        entry = actuators.get(joint.name) or {}
        entry.setdefault("motor", {})["rotor_inertia"] = float(
            pi[at[f"{joint.name}.rotor_inertia"]]
        )
        if joint.elastic:
            entry["stiffness"] = float(pi[at[f"{joint.name}.stiffness"]])
        entry["friction"] = {"viscous": float(pi[at[f"{joint.name}.viscous"]]),
                             "coulomb": float(pi[at[f"{joint.name}.coulomb"]])}  # fmt: skip
        actuators[joint.name] = entry
    data["actuators"] = actuators
    data["urdf"] = urdf_name
    header = f"# {path.name} with the parameters identified by mixedctl identify\n"
    sidecar = (header + yaml.safe_dump(data, sort_keys=False)).encode()
    return sidecar, tostring(root, encoding="utf-8", xml_declaration=True)


def identified_paths(desc: RobotDescription, out: Path) -> list[Path]:
    """The files :func:`identified_files` writes for ``out``, in writing order."""
    return [out.with_suffix(".urdf"), out] if desc.kinematics == "urdf" else [out]


def identified_files(
    path: Path, desc: RobotDescription, pi: FloatArray, names: tuple[str, ...], *, out: Path
) -> dict[Path, bytes]:
    """The files that describe ``pi`` with ``out`` as the description, in writing order.

    A URDF description: its new URDF (``out`` with ``.urdf``), then the sidecar; else the
    description alone.

    Raises:
        IdentificationError: as :func:`identified_urdf` or ``writeback.identified_yaml``.
    """
    if desc.kinematics != "urdf":
        return {out: identified_yaml(path, desc, pi, names)}
    urdf_path = identified_paths(desc, out)[0]
    sidecar, urdf = identified_urdf(path, desc, pi, names, urdf_name=urdf_path.name)
    return {urdf_path: urdf, out: sidecar}
