"""Write generated code to disk (atomically, skipping unchanged files) and build it (cached)."""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca

from .. import __version__
from ..control.prepare import Prepared
from ..errors import MixedctlError
from .build import compile_shared, compiler_config
from .generate import GeneratedCode, generate_code

__all__ = ["BuildReport", "OutputError", "generate_and_build", "library_name", "sha256_file"]

MANIFEST = "manifest.json"


class OutputError(MixedctlError):
    """The output folder cannot be created or written."""


@dataclass(frozen=True)
class BuildReport:
    """What ``generate_and_build`` did.

    Attributes:
        directory: the output folder.
        written: files written (changed or new).
        unchanged: files left as they were (byte-identical).
        compiled: whether the library was (re)compiled.
        library: path of the shared library.
        manifest: the manifest content.
    """

    directory: Path
    written: list[Path] = field(default_factory=list)
    unchanged: list[Path] = field(default_factory=list)
    compiled: bool = False
    library: Path = Path()
    manifest: dict[str, Any] = field(default_factory=dict)


def library_name(name: str, build_key: str) -> str:
    """File name of a robot's shared library, unique per build.

    The dynamic loader returns an already loaded library for a known path, so a rebuilt
    library must get a new name to be picked up by a running process.
    """
    return f"lib{name}.{build_key[:12]}.so"


def sha256_file(path: Path) -> str:
    """SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _write_atomic(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.write_bytes(data)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OutputError(f"{path}: cannot write: {exc.strerror or exc}") from None


def _ensure_dir(directory: Path) -> None:
    parent = directory.parent
    if not parent.exists():
        raise OutputError(f"{directory}: cannot create: parent folder {parent} does not exist")
    try:
        directory.mkdir(exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{directory}: cannot create: {exc.strerror or exc}") from None
    if not os.access(directory, os.W_OK):
        raise OutputError(f"{directory}: output folder is not writable")


def _manifest(
    prep: Prepared,
    code: GeneratedCode,
    *,
    precision: str,
    compiler: dict[str, Any],
    source_sha: str,
    build_key: str,
    library: Path,
) -> dict[str, Any]:
    s = prep.controller.structure
    return {
        "robot": prep.desc.name,
        "description": prep.desc.source,
        "description_sha256": prep.desc.digest(),
        "pattern": s.pattern,
        "mixedctl_version": __version__,
        "casadi_version": ca.CasadiMeta.version(),
        "precision": precision,
        "compiler": compiler,
        "compensator_dim": s.compensator_dim,
        "chain_lengths": list(s.chain_lengths),
        **code.interface,
        "rollout": {
            "name": f"{code.name}_rollout_ws",
            "inputs": [
                "X0[NS]",
                "coeffs[N x NCOEF]",
                "window[2]",
                "gains[N x L]",
                "t0",
                "h",
                "n_steps",
                "bounds[NS] or NULL",
            ],
            "outputs": ["X_out[(n_steps+1) x NS]", "tau_out[(n_steps+1) x N]", "fault[2]"],
        },
        "files": sorted(code.files),
        "source_sha256": source_sha,
        "build_key": build_key,
        "library": library.name,
        "library_sha256": sha256_file(library),
    }


def generate_and_build(
    prep: Prepared,
    *,
    out_root: Path,
    stem: str,
    precision: str = "double",
    optimization: str = "-O2",
) -> BuildReport:
    """Generate the C of a robot into ``out_root/stem`` and build its shared library.

    Unchanged files are not rewritten (regeneration is byte-identical); the library is only
    recompiled when the sources, compiler, flags or precision changed, or it was tampered with.

    Raises:
        OutputError: the folder cannot be created or written.
        BuildError: compilation failed.
    """
    directory = out_root / stem
    _ensure_dir(out_root)
    _ensure_dir(directory)
    length = prep.controller.chain_length
    n_coef = 2 * max(prep.reference.order, length) + 2
    code = generate_code(prep.controller, n_coef=n_coef, precision=precision)
    written, unchanged = [], []
    for fname, text in sorted(code.files.items()):
        path = directory / fname
        data = text.encode()
        if path.exists() and path.read_bytes() == data:
            unchanged.append(path)
        else:
            _write_atomic(path, data)
            written.append(path)
    compiler = compiler_config(optimization=optimization)
    source_sha = hashlib.sha256(
        b"\0".join(code.files[f].encode() for f in sorted(code.files))
    ).hexdigest()
    build_key = hashlib.sha256(f"{source_sha}:{compiler.key()}:{precision}".encode()).hexdigest()
    library = directory / library_name(code.name, build_key)
    manifest_path = directory / MANIFEST
    old: dict[str, Any] = {}
    if manifest_path.exists():
        try:
            old = json.loads(manifest_path.read_text())
        except (OSError, ValueError):
            old = {}
    fresh = (
        library.exists()
        and old.get("build_key") == build_key
        and old.get("library_sha256") == sha256_file(library)
    )
    if not fresh:
        compile_shared(directory / f"{code.name}.c", library, compiler)
        for old_lib in directory.glob(f"lib{code.name}.*.so"):
            if old_lib != library:
                old_lib.unlink(missing_ok=True)
    compiler_info = {
        "cc": list(compiler.cc),
        "version": compiler.version,
        "flags": list(compiler.flags),
    }
    manifest = _manifest(
        prep,
        code,
        precision=precision,
        compiler=compiler_info,
        source_sha=source_sha,
        build_key=build_key,
        library=library,
    )
    data = (json.dumps(manifest, indent=2, sort_keys=True) + "\n").encode()
    if manifest_path.exists() and manifest_path.read_bytes() == data:
        unchanged.append(manifest_path)
    else:
        _write_atomic(manifest_path, data)
        written.append(manifest_path)
    return BuildReport(
        directory=directory,
        written=written,
        unchanged=unchanged,
        compiled=not fresh,
        library=library,
        manifest=manifest,
    )
