"""Opening a generated library safely: regular files only, identity asked of the library.

Nothing the manifest says is used before the library has confirmed it: the library must be a
regular file (not a FIFO, a device or a link to one) whose SHA-256 is the manifest's, and its
``<name>_identity()`` must name the robot, description, code digest, dimensions, work sizes
and build key the manifest names (and the description digest the caller expects), with the
manifest's ``sizeof(casadi_real)``.
"""

from __future__ import annotations

import ctypes
import hashlib
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..codegen.artifacts import MANIFEST, MAX_LIBRARY_BYTES, read_manifest
from ..codegen.identity import identity_fields, identity_text, parse_identity
from ..errors import MixedctlError
from ..files import read_regular, safe_component

__all__ = ["LoadedLibrary", "StaleLibraryError", "open_library"]

_REQUIRED = {
    "robot": str,
    "library": str,
    "library_sha256": str,
    "description_sha256": str,
    "content_sha256": str,
    "build_key": str,
    "precision": str,
    "dimensions": dict,
    "rollout_work": dict,
    "functions": list,
    "orderings": dict,
}


class StaleLibraryError(MixedctlError):
    """The generated library does not match its description or its manifest."""


@dataclass(frozen=True)
class LoadedLibrary:
    """A library that has confirmed its identity.

    Attributes:
        lib: the ctypes handle.
        path: the library file.
        manifest: its manifest (checked against the library).
    """

    lib: ctypes.CDLL
    path: Path
    manifest: dict[str, Any]


def _checked_manifest(directory: Path, manifest: dict[str, Any] | None) -> dict[str, Any]:
    path = directory / MANIFEST
    data = manifest if manifest is not None else read_manifest(path)
    if data is None:
        raise StaleLibraryError(f"{path}: missing, unreadable or not a JSON object; regenerate")
    for key, kind in _REQUIRED.items():
        if not isinstance(data.get(key), kind):
            raise StaleLibraryError(f"{path}: {key}: missing or malformed; regenerate")
    name, library = data["robot"], data["library"]
    if not (safe_component(library) and library.startswith(f"lib{name}.")):
        raise StaleLibraryError(f"{path}: library: not a library file name of {name}")
    if data["precision"] not in ("double", "float"):
        raise StaleLibraryError(f"{path}: precision: must be double or float")
    return data


def open_library(
    directory: Path, *, digest: str | None = None, manifest: dict[str, Any] | None = None
) -> LoadedLibrary:
    """Open the library of a generated folder after checking what it is.

    Args:
        directory: the generated folder.
        digest: the description digest the library must have been built from.
        manifest: the manifest to hold the library to (default: the folder's file).

    Raises:
        StaleLibraryError: anything that does not match, with one line saying what.
    """
    data = _checked_manifest(directory, manifest)
    path = directory / data["library"]
    try:
        image = read_regular(path, limit=MAX_LIBRARY_BYTES)
    except FileNotFoundError:
        raise StaleLibraryError(f"{path}: library missing; run mixedctl codegen") from None
    except OSError as exc:
        raise StaleLibraryError(f"{path}: library {exc.strerror or exc}") from None
    if hashlib.sha256(image).hexdigest() != data["library_sha256"]:
        raise StaleLibraryError(f"{path}: library does not match its manifest; regenerate")
    # before dlopen, which maps the file and dies of SIGBUS on a truncated one
    expected = _expected_identity(data, path)
    problem = _elf_problem(image)
    if problem is None and expected.encode() not in image:
        problem = "its identity is not the manifest's"
    if problem is not None:
        raise StaleLibraryError(f"{path}: library cannot be loaded ({problem}); regenerate")
    if digest is not None and data["description_sha256"] != digest:
        raise StaleLibraryError(
            f"{path}: built from another version of the description; regenerate"
        )
    try:
        lib = ctypes.CDLL(str(path.resolve()))
    except OSError as exc:
        raise StaleLibraryError(
            f"{path}: cannot be loaded ({str(exc)[:120]}); regenerate"
        ) from None
    _check_identity(lib, data, path, digest, expected)
    return LoadedLibrary(lib=lib, path=path, manifest=data)


def _elf_problem(image: bytes) -> str | None:
    """Why a 64-bit little-endian ELF image cannot be mapped whole, or ``None``.

    Checks that the program and section header tables and every loadable segment lie inside
    the file. Other formats are left to the loader.
    """
    if image[:4] != b"\x7fELF" or image[4:6] != b"\x02\x01" or len(image) < 64:
        return None if image[:4] != b"\x7fELF" else "not a 64-bit little-endian ELF file"
    (phoff, shoff) = struct.unpack_from("<QQ", image, 32)
    (phentsize, phnum, shentsize, shnum) = struct.unpack_from("<HHHH", image, 54)
    size = len(image)
    if phoff + phnum * phentsize > size or shoff + shnum * shentsize > size:
        return "truncated: header tables past the end of the file"
    for k in range(phnum):
        p_type, _, p_offset = struct.unpack_from("<IIQ", image, phoff + k * phentsize)
        (p_filesz,) = struct.unpack_from("<Q", image, phoff + k * phentsize + 32)
        if p_type == 1 and p_offset + p_filesz > size:  # PT_LOAD
            return "truncated: a loadable segment past the end of the file"
    return None


def _expected_identity(data: dict[str, Any], path: Path) -> str:
    try:
        fields = identity_fields(
            robot=data["robot"],
            description=data["description_sha256"],
            content=data["content_sha256"],
            dims={k: int(v) for k, v in data["dimensions"].items()},
            work={k: int(v) for k, v in data["rollout_work"].items()},
        )
    except (TypeError, ValueError):
        raise StaleLibraryError(f"{path}: the manifest's dimensions are malformed") from None
    return identity_text(fields, data["build_key"])


def _check_identity(
    lib: ctypes.CDLL, data: dict[str, Any], path: Path, digest: str | None, expected_text: str
) -> None:
    """The loaded library's own answer against the identity the manifest implies."""
    name = data["robot"]
    try:
        identity_fn = getattr(lib, f"{name}_identity")
        real_bytes_fn = getattr(lib, f"{name}_real_bytes")
    except AttributeError:
        raise StaleLibraryError(
            f"{path}: the library does not say what it was built from (built by an older "
            "mixedctl, or not a mixedctl library); regenerate"
        ) from None
    identity_fn.restype, identity_fn.argtypes = ctypes.c_char_p, []
    real_bytes_fn.restype, real_bytes_fn.argtypes = ctypes.c_int, []
    raw = (identity_fn() or b"").decode("ascii", "replace")
    fields = parse_identity(raw)
    if fields is None:
        raise StaleLibraryError(f"{path}: the library's identity is unreadable; regenerate")
    expected = parse_identity(expected_text)
    assert expected is not None
    wrong = [k for k, v in expected.items() if fields.get(k) != v]
    if digest is not None and fields.get("description") != digest:
        wrong.append("description")
    if wrong:
        raise StaleLibraryError(
            f"{path}: the library was built from something else than its manifest says "
            f"({', '.join(sorted(set(wrong)))} differ); regenerate"
        )
    if real_bytes_fn() != (8 if data["precision"] == "double" else 4):
        raise StaleLibraryError(f"{path}: the library's precision is not {data['precision']}")
