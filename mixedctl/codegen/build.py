"""Compile generated C into a shared library: argument lists, ``$CC``/``$CFLAGS``, atomic."""

from __future__ import annotations

import hashlib
import os
import platform
import shlex
import subprocess
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from ..errors import MixedctlError
from ..files import place_file

__all__ = [
    "BATCH_FLAGS",
    "WARNING_FLAGS",
    "BuildError",
    "CompilerConfig",
    "compile_shared",
    "compiler_config",
    "cpu_signature",
]

WARNING_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror")
# the batched Monte Carlo part (codegen/batch_part.py): the loop vectorizer, no contraction
# (a fused multiply-add rounds unlike the one-sample loop), sqrt without errno (same value)
BATCH_FLAGS = ("-O2", "-ffp-contract=off", "-fno-math-errno")
NATIVE_FLAG = "-march=native"


class BuildError(MixedctlError):
    """The C compiler failed or is missing."""


@dataclass(frozen=True)
class CompilerConfig:
    """How to compile.

    Attributes:
        cc: compiler command as an argument list (``$CC``, default ``cc``).
        flags: all flags in order: warnings, optimization, ``$CFLAGS``, ``-fPIC -shared``.
        version: first line of ``cc --version``.
        batch_flags: the batch part's flags in place of the optimization level
            (``BATCH_FLAGS``, and ``-march=native`` where the compiler takes it).
        cpu: the host CPU's signature when ``-march=native`` is used (the library runs on
            that kind of CPU only), else empty.
    """

    cc: tuple[str, ...]
    flags: tuple[str, ...]
    version: str
    batch_flags: tuple[str, ...] = BATCH_FLAGS
    cpu: str = ""

    def key(self) -> str:
        """A short hash of the compiler, flags and CPU (part of the build cache key)."""
        text = "\0".join([*self.cc, *self.flags, self.version, *self.batch_flags, self.cpu])
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def compiler_config(*, optimization: str = "-O2") -> CompilerConfig:
    """The compiler from ``$CC`` (default ``cc``) with the project's flags and ``$CFLAGS``.

    The compiler runs in the build's own folder (:func:`compile_shared`): a path in
    ``$CFLAGS`` (``-I``, ``-include``) must be absolute.

    Args:
        optimization: ``-O0`` .. ``-O3`` or ``-Os``.

    Raises:
        BuildError: unknown optimization level, or the compiler does not run.
    """
    if optimization not in ("-O0", "-O1", "-O2", "-O3", "-Os"):
        raise BuildError(f"optimization must be one of -O0 -O1 -O2 -O3 -Os, got {optimization!r}")
    cc = tuple(shlex.split(os.environ.get("CC", "cc"))) or ("cc",)
    # the compiler runs in the build's folder: a relative compiler path is taken from here
    cc = tuple(str(Path(w).resolve()) if "/" in w and not Path(w).is_absolute() else w for w in cc)
    extra = tuple(shlex.split(os.environ.get("CFLAGS", "")))
    try:
        out = subprocess.run([*cc, "--version"], capture_output=True, text=True, check=False)
    except OSError as exc:
        raise BuildError(f"C compiler {cc[0]!r} cannot be run: {exc.strerror}") from None
    version = (out.stdout or out.stderr).splitlines()[0] if (out.stdout or out.stderr) else ""
    flags = (*WARNING_FLAGS, optimization, *extra, "-fPIC", "-shared")
    probe = subprocess.run(
        [*cc, NATIVE_FLAG, "-E", "-x", "c", os.devnull], capture_output=True, check=False
    )
    native = probe.returncode == 0
    return CompilerConfig(
        cc=cc,
        flags=flags,
        version=version,
        batch_flags=(*BATCH_FLAGS, NATIVE_FLAG) if native else BATCH_FLAGS,
        cpu=cpu_signature() if native else "",
    )


def cpu_signature() -> str:
    """The machine and, on Linux, a hash of the CPU's model and feature flags."""
    model = ""
    try:
        text = Path("/proc/cpuinfo").read_text(errors="replace")
        lines = [
            ln
            for ln in text.splitlines()
            if ln.split(":")[0].strip() in ("model name", "flags", "Features", "CPU part")
        ]
        model = "\n".join(dict.fromkeys(lines))
    except OSError:
        pass
    return platform.machine() + ":" + hashlib.sha256(model.encode()).hexdigest()[:16]


def compile_shared(
    source: Path,
    library: Path,
    config: CompilerConfig,
    *,
    defines: dict[str, str] | None = None,
    parts: list[tuple[int, str]] | None = None,
    part_flags: dict[int, tuple[str, ...]] | None = None,
) -> None:
    """Compile ``source`` into ``library`` through a temporary file renamed atomically.

    The compiler runs in ``source``'s folder, which must be private to this build (a
    ``tempfile.TemporaryDirectory`` beside ``library``, created exclusively), on file names
    relative to it: the same source compiles to the same command whatever the folder, which a
    compiler cache (``CC="ccache cc"``) needs to find it again. The library is then fsynced and
    renamed into place (:func:`mixedctl.files.place_file`).

    Args:
        source: the C file, in a private folder.
        library: the shared library to create or replace.
        config: compiler and flags.
        defines: ``-DNAME=VALUE`` macros (values as C tokens, e.g. a quoted string).
        parts: ``(MIXEDCTL_PART, optimization)`` of each part to compile separately (in
            parallel, one compiler per core) and link; ``None``: the file at once.
        part_flags: flags in place of the optimization level for some parts.

    Raises:
        BuildError: the compiler reported an error (its first lines are in the message), or
            the library cannot be put in place.
    """
    tmp = source.with_name(f"{library.name}.out")
    macros = [f"-D{k}={v}" for k, v in (defines or {}).items()]
    if parts is None:
        _run(
            [*config.cc, *config.flags, *macros, source.name, "-o", tmp.name, "-lm"],
            source,
            config,
            tmp,
        )
    else:
        objects = [source.with_name(f"{source.stem}.part{k}.o") for k, _ in parts]
        special = part_flags or {}
        commands = [
            [
                *config.cc,
                *_object_flags(config, special.get(k, (level,))),
                *macros,
                f"-DMIXEDCTL_PART={k}",
                "-c",
                source.name,
                "-o",
                obj.name,
            ]
            for (k, level), obj in zip(parts, objects, strict=True)
        ]
        with ThreadPoolExecutor(max_workers=max(1, os.cpu_count() or 1)) as pool:
            for future in [pool.submit(_run, cmd, source, config, tmp) for cmd in commands]:
                future.result()
        _run(
            [
                *config.cc,
                *[f for f in config.flags if f.startswith("-f")],
                "-shared",
                *(obj.name for obj in objects),
                "-o",
                tmp.name,
                "-lm",
            ],
            source,
            config,
            tmp,
        )
    try:
        place_file(tmp, library)
    except OSError as exc:
        raise BuildError(f"{library}: cannot put the library in place: {exc.strerror}") from None


def _object_flags(config: CompilerConfig, level: tuple[str, ...]) -> list[str]:
    """``config.flags`` for one object: ``level`` in place of the optimization, no -shared."""
    levels = ("-O0", "-O1", "-O2", "-O3", "-Os")
    out: list[str] = []
    placed = False
    for flag in config.flags:
        if flag in levels and not placed:
            out.extend(level)  # the project's level; a later one from $CFLAGS still wins
            placed = True
        elif flag != "-shared":
            out.append(flag)
    return out


def _run(cmd: list[str], source: Path, config: CompilerConfig, tmp: Path) -> None:
    """Run one compiler command in ``source``'s folder; a failure is a ``BuildError``."""
    try:
        result = subprocess.run(cmd, capture_output=True, text=True, check=False, cwd=source.parent)
    except OSError as exc:
        raise BuildError(f"C compiler {config.cc[0]!r} cannot be run: {exc.strerror}") from None
    if result.returncode != 0:
        tmp.unlink(missing_ok=True)
        first = " | ".join(result.stderr.strip().splitlines()[:3])
        raise BuildError(f"{source}: compilation failed: {first}")
