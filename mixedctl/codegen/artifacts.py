"""Write generated code to disk (atomically, skipping unchanged files) and build it (cached).

Concurrency: every process that writes an output folder holds an exclusive ``flock`` on its
``.lock`` file from the first write to the last (and, through ``while_locked``, while it
loads the library it built), so two processes on one folder, even for different descriptions
with the same file stem, never see each other's half-written state. The library is compiled
from a private copy of the source held in memory, never from the shared ``<name>.c``, and its
file name carries its build key, which derives from the source bytes: a library at a given name
is always built from the source of that key.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca

from .. import __version__
from ..control.prepare import Prepared
from ..errors import MixedctlError
from ..files import read_regular, safe_component, write_file
from ..progress import Phase, quiet
from ..sampled.plant import library_digest
from .build import CompilerConfig, compile_shared, compiler_config
from .c_export import CHAINS_MACRO
from .generate import GeneratedCode, generate_code
from .identity import BUILD_KEY_MACRO, identity_text
from .parts import COLD_OPS, HOT_PART
from .reference_c import reference_header

__all__ = [
    "MANIFEST",
    "BuildReport",
    "OutputError",
    "generate_and_build",
    "library_name",
    "publish_shipped",
    "read_manifest",
    "sha256_file",
]

MANIFEST = "manifest.json"
LOCK = ".lock"
MAX_MANIFEST_BYTES = 16 << 20
MAX_LIBRARY_BYTES = 256 << 20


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
    """SHA-256 of a regular file's bytes (``OSError`` for anything else, e.g. a FIFO)."""
    return hashlib.sha256(read_regular(path, limit=MAX_LIBRARY_BYTES)).hexdigest()


def read_manifest(path: Path) -> dict[str, Any] | None:
    """The manifest as a JSON object, or ``None`` when missing, unreadable or malformed."""
    try:
        data = json.loads(read_regular(path, limit=MAX_MANIFEST_BYTES))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


@contextmanager
def _folder_lock(directory: Path) -> Iterator[None]:
    """Exclusive lock of an output folder (``flock`` on ``directory/.lock``)."""
    try:
        fd = os.open(directory / LOCK, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC | os.O_NOFOLLOW, 0o644)
    except OSError as exc:
        raise OutputError(f"{directory}: cannot lock the output folder: {exc.strerror}") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _write_atomic(path: Path, data: bytes) -> None:
    try:
        write_file(path, data)
    except OSError as exc:
        raise OutputError(f"{path}: cannot write: {exc.strerror or exc}") from None


def _ensure_dir(directory: Path, *, ours: bool = False) -> None:
    """Create ``directory`` if missing.

    ``ours``: a folder the toolchain names (the robot's, below ``--out``), which must not be a
    symlink (it would carry the writes elsewhere).
    """
    if ours and directory.is_symlink():
        raise OutputError(
            f"{directory}: is a symlink; the robot's output folder must be a "
            "real folder below the one named (remove the link)"
        )
    parent = directory.parent
    if not parent.exists():
        raise OutputError(f"{directory}: cannot create: parent folder {parent} does not exist")
    try:
        directory.mkdir(exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{directory}: cannot create: {exc.strerror or exc}") from None
    if not os.access(directory, os.W_OK):
        raise OutputError(f"{directory}: output folder is not writable")


def _manifest_base(prep: Prepared, code: GeneratedCode, *, precision: str) -> dict[str, Any]:
    """The manifest without what the build decides (compiler, keys, library)."""
    s = prep.controller.structure
    return {
        "robot": prep.desc.name,
        "description": prep.desc.source,
        "description_sha256": library_digest(prep.desc, prep.plant),
        "pattern": s.pattern,
        "mixedctl_version": __version__,
        "casadi_version": ca.CasadiMeta.version(),
        "precision": precision,
        "compensator_dim": s.compensator_dim,
        "chain_lengths": list(s.chain_lengths),
        **code.interface,
        "rollout": {
            "name": f"{code.name}_rollout_ws",
            "inputs": [
                "X0[NS]",
                "n_pieces",
                "degree",
                "knots[n_pieces + 1]",
                "table[n_pieces x SUBDIVISIONS x TABLE_ROWS(degree) x N]",
                "gains[N x L]",
                "t0",
                "h",
                "n_steps",
                "bounds[NS] or NULL",
            ],
            "outputs": ["X_out[(n_steps+1) x NS]", "tau_out[(n_steps+1) x N]", "fault[2]"],
        },
        "files": sorted(code.files),
    }


# what a build adds to the manifest (publish_shipped recomputes them on another machine)
BUILD_FIELDS = ("compiler", "source_sha256", "build_key", "library", "library_sha256")


def generate_and_build(
    prep: Prepared,
    *,
    out_root: Path,
    stem: str,
    precision: str = "double",
    optimization: str = "-O2",
    phase: Phase = quiet,
    while_locked: Callable[[BuildReport], object] | None = None,
) -> BuildReport:
    """Generate the C of a robot into ``out_root/stem`` and build its shared library.

    Unchanged files are not rewritten (regeneration is byte-identical); the library is only
    recompiled when the sources, compiler, flags or precision changed, or it was tampered with.
    ``while_locked`` is called with the report while the folder is still locked: load the
    library there, and no other mixedctl process can replace or delete it meanwhile.

    Raises:
        OutputError: a bad folder name, or the folder cannot be created or written.
        BuildError: compilation failed.
    """
    if not safe_component(stem):
        raise OutputError(
            f"{out_root}/{stem!r}: not a usable output folder name (letters, digits, _ . + -; "
            "no '..', separators or control characters): rename the description file"
        )
    directory = out_root / stem
    _ensure_dir(out_root)
    _ensure_dir(directory, ours=True)
    with phase("generating C"):
        code = generate_code(prep.controller, precision=precision, plant_desc=prep.plant)
    compiler = compiler_config(optimization=optimization)
    with _folder_lock(directory):
        report = _publish(prep, code, directory, compiler, precision, phase)
        if while_locked is not None:
            while_locked(report)
    return report


def _publish(
    prep: Prepared,
    code: GeneratedCode,
    directory: Path,
    compiler: CompilerConfig,
    precision: str,
    phase: Phase,
) -> BuildReport:
    """Write the files, compile when needed and write the manifest (folder locked)."""
    # the description's reference as C data for embedded loops: not compiled into the library
    reference = reference_header(
        code.name,
        prep.reference,
        prep.reference.table(prep.controller.chain_length),
        Path(prep.desc.source).name,
    )
    extra = {f"{code.name}_reference.h": reference}
    base = _manifest_base(prep, code, precision=precision)
    return _build(code, extra, base, directory, compiler, precision, phase)


def publish_shipped(
    files: dict[str, str], manifest: dict[str, Any], directory: Path, *, phase: Phase = quiet
) -> BuildReport:
    """Build generated code shipped from another process or machine (a Dask worker's copy).

    ``files`` and ``manifest`` are those of a build (``BuildReport``); the library is compiled
    here with this machine's compiler (and CPU: ``-march=native``) into ``directory`` unless
    an identical build is already there, and the manifest gets this build's keys.

    Raises:
        OutputError: the folder cannot be created or written, or the files do not match the
            manifest's source hash.
        BuildError: compilation failed.
    """
    code = GeneratedCode(name=str(manifest["robot"]), files=dict(files), interface=manifest)
    shipped = _source_sha(files) == manifest.get("source_sha256")
    if not shipped or sorted(files) != manifest.get("files"):
        raise OutputError(f"{directory}: the shipped files are not the manifest's sources")
    base = {k: v for k, v in manifest.items() if k not in BUILD_FIELDS}
    _ensure_dir(directory.parent)
    _ensure_dir(directory, ours=True)
    with _folder_lock(directory):
        return _build(
            code, {}, base, directory, compiler_config(), str(manifest["precision"]), phase
        )


def _source_sha(files: dict[str, str]) -> str:
    """The generated sources' hash (the manifest's ``source_sha256``)."""
    return hashlib.sha256(b"\0".join(files[f].encode() for f in sorted(files))).hexdigest()


def _build(
    code: GeneratedCode,
    extra: dict[str, str],
    base: dict[str, Any],
    directory: Path,
    compiler: CompilerConfig,
    precision: str,
    phase: Phase,
) -> BuildReport:
    """Write ``code.files`` and ``extra``, compile when needed, write the manifest."""
    written, unchanged = [], []
    for fname, text in sorted({**code.files, **extra}.items()):
        path = directory / fname
        data = text.encode()
        if _same_bytes(path, data):
            unchanged.append(path)
        else:
            _write_atomic(path, data)
            written.append(path)
    source_sha = _source_sha(code.files)
    levels = part_levels(code, compiler)
    level_key = ",".join(f"{k}{o}" for k, o in levels)
    build_key = hashlib.sha256(
        f"{source_sha}:{compiler.key()}:{precision}:{level_key}".encode()
    ).hexdigest()
    library = directory / library_name(code.name, build_key)
    manifest_path = directory / MANIFEST
    old = read_manifest(manifest_path) or {}
    # fresh: the manifest's key and hash, and the library's own identity (a literal in its
    # data, read from the file, never by dlopen: a loaded path would be cached by the loader)
    identity = identity_text(code.interface["identity"], build_key).encode()
    image = _bytes_or_empty(library)
    fresh = (
        old.get("build_key") == build_key
        and bool(image)
        and hashlib.sha256(image).hexdigest() == old.get("library_sha256")
        and identity in image
    )
    if not fresh:
        with (
            phase(f"compiling {len(levels)} parts, {os.cpu_count() or 1} at a time"),
            tempfile.TemporaryDirectory(dir=directory, prefix=".build-") as tmp,
        ):
            private = Path(tmp) / f"{code.name}.c"  # the bytes in memory, not the shared file
            private.write_text(code.files[f"{code.name}.c"])
            compile_shared(
                private,
                library,
                compiler,
                defines={BUILD_KEY_MACRO: f'"{build_key}"', CHAINS_MACRO: "1"},
                parts=levels,
                part_flags=batch_flags(code, compiler),
            )
        for old_lib in directory.glob(f"lib{code.name}.*.so"):
            if old_lib != library and old_lib.is_file() and not old_lib.is_symlink():
                try:
                    old_lib.unlink()
                except OSError:
                    pass  # an old library that cannot be removed is only clutter
        image = _bytes_or_empty(library)
    if not image:
        raise OutputError(f"{library}: the library is not a readable regular file")
    manifest = {
        **base,
        "compiler": {
            "cc": list(compiler.cc),
            "version": compiler.version,
            "flags": list(compiler.flags),
            "batch_flags": list(compiler.batch_flags),
            "cpu": compiler.cpu,
        },
        "source_sha256": source_sha,
        "build_key": build_key,
        "library": library.name,
        "library_sha256": hashlib.sha256(image).hexdigest(),
    }
    data = (json.dumps(manifest, indent=2, sort_keys=True) + "\n").encode()
    if _same_bytes(manifest_path, data):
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


def _bytes_or_empty(path: Path) -> bytes:
    try:
        return read_regular(path, limit=MAX_LIBRARY_BYTES)
    except OSError:
        return b""


def _same_bytes(path: Path, data: bytes) -> bool:
    """Whether ``path`` is a regular file holding exactly ``data``."""
    try:
        return read_regular(path, limit=len(data)) == data
    except OSError:
        return False


def batch_flags(code: GeneratedCode, compiler: CompilerConfig) -> dict[int, tuple[str, ...]]:
    """The batched Monte Carlo part's flags (``build.BATCH_FLAGS``), by part index."""
    return {
        int(p["index"]): compiler.batch_flags
        for p in code.interface["parts"]
        if p["label"] == "batch"
    }


def part_levels(code: GeneratedCode, compiler: CompilerConfig) -> list[tuple[int, str]]:
    """The optimization level of each part, in the order to compile them.

    The compiler's, except for parts of more than ``parts.COLD_OPS`` operations: ``-O1``
    (instead of ``-O2`` or ``-O3``) where their large functions have chained bodies
    (``c_export``: linear compile time, and at -O1 as fast as CasADi's body at -O2), ``-O0``
    where one has not. The most expensive part comes first (:func:`_compile_cost`), so that
    the workers finish together.
    """
    level = next(f for f in compiler.flags if f in ("-O0", "-O1", "-O2", "-O3", "-Os"))
    cheap = "-O1" if level in ("-O2", "-O3") else level
    out = []
    for p in code.interface["parts"]:
        index, large = int(p["index"]), int(p["ops"]) > COLD_OPS
        if index != HOT_PART:
            out.append((index, (cheap if p.get("chained") else "-O0") if large else level))
        else:  # a large chunked closed loop: -O1 runs it as fast as -O2 (see parts.py)
            out.append((index, "-O1" if large and level == "-O2" else level))
    sizes = {int(p["index"]): int(p.get("bytes", 0)) for p in code.interface["parts"]}
    batch = set(batch_flags(code, compiler))
    # longest first (LPT) by the bytes each part's build compiles (a chained part's CasADi
    # bodies are not): two cores finish sooner than in index order (docs/generated_c.md)
    return sorted(
        out, key=lambda item: -_compile_cost(sizes[item[0]], "-O2" if item[0] in batch else item[1])
    )


def _compile_cost(size: int, level: str) -> float:
    """The compiler's time for ``size`` bytes of a part at ``level``, relative.

    The weights are the 7-joint planar arm's measured compile times per byte
    (docs/generated_c.md).
    """
    return size * {"-O0": 0.5, "-O1": 1.0}.get(level, 2.7)
