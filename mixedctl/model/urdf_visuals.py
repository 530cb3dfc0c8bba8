"""A URDF link's ``<visual>`` shapes: drawn by the MuJoCo export, never part of the dynamics.

Boxes, cylinders and spheres are kept as they are; a mesh is kept where MuJoCo reads its
format (STL, OBJ, MSH) and the file resolves to a regular file: relative to the URDF,
``file://`` absolute, or ``package://PKG/REST`` found as ``PKG/REST`` beside the URDF or in a
folder above it (or as ``REST`` in an enclosing folder named ``PKG``). Anything else (COLLADA
``.dae``, missing files, names the file system refuses, meshes over ``MAX_MESH_BYTES``) is left
out, listed by ``analyze``, and the link is drawn as capsules. The loader only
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

__all__ = ["MAX_MESH_BYTES", "MESH_SUFFIXES", "link_visuals", "placed"]

MESH_SUFFIXES = (".stl", ".obj", ".msh")
Mat = NDArray[np.float64]
_SCALE = Range(nonnegative=True, limit=1e3, smallest=1e-9)
_SIZE = Range(nonnegative=True, limit=LENGTH.limit)  # m: a shape's edges and radii
MAX_MESH_BYTES = 256 << 20  # a drawn mesh larger than this is left out (MuJoCo reads it whole)


def _resolve(name: str, urdf_dir: Path) -> Path | str:
    """The mesh file of a ``filename``, or why it is left out."""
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
    if Path(name).suffix.lower() not in MESH_SUFFIXES:
        return f"a format MuJoCo does not read ({', '.join(MESH_SUFFIXES)} only)"
    for path in candidates:
        try:
            if not path.is_file() or path.is_symlink():
                continue
            size = path.stat().st_size
        except OSError as exc:  # a name too long for the file system, a loop of links
            return f"cannot be looked up ({exc.strerror or exc})"
        if size > MAX_MESH_BYTES:
            return f"{size / 2**20:.0f} MiB, over the {MAX_MESH_BYTES >> 20} MiB a drawn mesh has"
        return path.resolve()
    return "no such regular file"


def link_visuals(
    reader: Any,
    link: Element,
    urdf_dir: Path,
    *,
    rotation: Mat,
    translation: Mat,
    where: str,
) -> list[Visual]:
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
            filename = str(shape.get("filename", ""))
            path = _resolve(filename, urdf_dir)
            if isinstance(path, str):
                suffix = Path(filename[-200:]).suffix[:12] or "without a suffix"
                reader.unused.append(f"visual meshes {suffix} not drawn ({path}): {key}")
                continue
            size = tuple(
                float(v) for v in reader.floats(shape, "scale", 3, f"{key}.mesh", "1 1 1", _SCALE)
            )
            kind, file = "mesh", str(path)
        elif shape.tag == "box":
            size = tuple(float(v) for v in reader.floats(shape, "size", 3, f"{key}.box", "", _SIZE))
            kind, file = "box", ""
        elif shape.tag in ("cylinder", "sphere"):
            radius = reader.floats(shape, "radius", 1, f"{key}.{shape.tag}", "", _SIZE)
            length = (
                reader.floats(shape, "length", 1, f"{key}.cylinder", "", _SIZE)
                if shape.tag == "cylinder"
                else np.zeros(1)
            )
            size, kind, file = (float(radius[0]), float(length[0])), shape.tag, ""
        else:
            reader.unused.append(
                f"visual <{shape.tag}> not drawn (box, cylinder, sphere, mesh only): {key}"
            )
            continue
        out.append(
            placed(
                Visual(
                    kind=kind,  # type: ignore[arg-type]
                    size=size,
                    file=file,
                    rotation=_rows(rot),
                    translation=_vec(xyz),
                ),
                rotation=rotation,
                translation=translation,
            )
        )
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
    return Visual(
        kind=visual.kind,
        size=visual.size,
        file=visual.file,
        rotation=_rows(rot),
        translation=_vec(xyz),
    )
