"""A URDF link's ``<visual>`` shapes: drawn by the MuJoCo export, never part of the dynamics.

Boxes, cylinders and spheres are kept as they are; a mesh is kept where MuJoCo reads its
format (STL, OBJ, MSH) and the file resolves to a regular file: relative to the URDF,
``file://`` absolute, or ``package://PKG/REST`` found as ``PKG/REST`` beside the URDF or in a
folder above it (or as ``REST`` in an enclosing folder named ``PKG``). Anything else (COLLADA
``.dae``, missing files) is left out and the link is drawn as capsules. The loader only
resolves names: the mesh files are opened by MuJoCo, when the model is exported.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any
from xml.etree.ElementTree import Element

import numpy as np
from numpy.typing import NDArray

from .description import Mat3, Visual
from .ranges import LENGTH, Range

__all__ = ["MESH_SUFFIXES", "link_visuals", "placed"]

MESH_SUFFIXES = (".stl", ".obj", ".msh")
Mat = NDArray[np.float64]
_SCALE = Range(nonnegative=True, limit=1e3, smallest=1e-9)


def _resolve(name: str, urdf_dir: Path) -> Path | None:
    if name.startswith("package://"):
        package, _, rest = name[len("package://") :].partition("/")
        candidates = []
        for folder in (urdf_dir, *urdf_dir.parents):
            candidates.append(folder / package / rest)
            if folder.name == package:
                candidates.append(folder / rest)
    elif name.startswith("file://"):
        candidates = [Path(name[len("file://") :])]
    else:
        candidates = [urdf_dir / name]
    for path in candidates:
        if path.suffix.lower() in MESH_SUFFIXES and path.is_file() and not path.is_symlink():
            return path.resolve()
    return None


def link_visuals(
    reader: Any, link: Element, urdf_dir: Path, *, rotation: Mat, translation: Mat,
    where: str,
) -> list[Visual]:  # fmt: skip
    """The usable visuals of ``link``, placed by ``rotation, translation`` in the body frame.

    ``reader`` is the URDF reader (``urdf._Reader``: its messages name the URDF).
    """
    out = []
    for k, visual in enumerate(link.findall("visual")):
        key = f"{where}.visual[{k}]"
        geometry = visual.find("geometry")
        if geometry is None or len(geometry) == 0:
            continue
        shape = geometry[0]
        rot, xyz = reader.origin(visual, key)  # rpy snapping, ranges
        if shape.tag == "mesh":
            path = _resolve(str(shape.get("filename", "")), urdf_dir)
            if path is None:
                continue
            size = tuple(float(v) for v in reader.floats(shape, "scale", 3, f"{key}.mesh",
                                                         "1 1 1", _SCALE))  # fmt: skip
            kind, file = "mesh", str(path)
        elif shape.tag == "box":
            size = tuple(float(v) for v in reader.floats(shape, "size", 3, f"{key}.box",
                                                         "", LENGTH))  # fmt: skip
            kind, file = "box", ""
        elif shape.tag in ("cylinder", "sphere"):
            radius = reader.floats(shape, "radius", 1, f"{key}.{shape.tag}", "", LENGTH)
            length = (reader.floats(shape, "length", 1, f"{key}.cylinder", "", LENGTH)
                      if shape.tag == "cylinder" else np.zeros(1))  # fmt: skip
            size, kind, file = (float(radius[0]), float(length[0])), shape.tag, ""
        else:
            continue
        out.append(placed(Visual(kind=kind, size=size, file=file,  # type: ignore[arg-type]
                                 rotation=_rows(rot), translation=_vec(xyz)),
                          rotation=rotation, translation=translation))  # fmt: skip
    return out


def _vec(v: Mat) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _rows(m: Mat) -> Mat3:
    r = np.asarray(m)
    return (_vec(r[0]), _vec(r[1]), _vec(r[2]))


def placed(visual: Visual, *, rotation: Mat, translation: Mat) -> Visual:
    """``visual`` (in a child frame) in the frame where that child sits at ``rotation, xyz``."""
    rot = np.asarray(rotation) @ np.asarray(visual.rotation)
    xyz = np.asarray(rotation) @ np.asarray(visual.translation) + np.asarray(translation)
    return Visual(kind=visual.kind, size=visual.size, file=visual.file,
                  rotation=_rows(rot), translation=_vec(xyz))  # fmt: skip
