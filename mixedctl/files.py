"""Reading files that must be regular files, writing output files, and safe folder names.

A FIFO, a device (``/dev/zero``) or a directory where a description, a manifest or a library
is expected would block forever or read without end; every file the toolchain reads goes
through :func:`read_regular` (a library too, before ``dlopen``), which opens with
``O_NONBLOCK``, checks the type of what it opened (no race with a swapped path) and caps the
size.

Every file a command writes (generated C, manifests, libraries, figures, JSON, arrays) goes
through :func:`write_file` (or :func:`place_file` for what a compiler wrote): a temporary with a
unique name in the target folder, created exclusively (``O_CREAT | O_EXCL | O_NOFOLLOW``: a
symlink planted there is never followed), written, fsynced and renamed over the final name.
A rename replaces a symlink standing at the final name instead of writing through it, two
concurrent writers never share a temporary, and a failed write (a full disk) leaves neither
the temporary nor a truncated file under the final name.
"""

from __future__ import annotations

import errno
import os
import re
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

__all__ = [
    "NotRegularError",
    "place_file",
    "read_regular",
    "safe_component",
    "write_file",
]

_COMPONENT = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+-]{0,127}\Z")


class NotRegularError(OSError):
    """The path exists but is not a regular file (or cannot be read)."""


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_regular(path: str | Path, *, limit: int) -> bytes:
    """The bytes of the regular file ``path`` (symlinks followed), at most ``limit`` + 1.

    Raises:
        NotRegularError: not a regular file (message says what it is).
        OSError: it cannot be opened or read (``strerror`` says why).
    """
    if "\0" in os.fsdecode(path):
        raise OSError(errno.EINVAL, "the path holds a NUL byte")
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise NotRegularError(0, f"is {_kind(mode)}, not a regular file")
        chunks: list[bytes] = []
        size = 0
        while size <= limit:
            block = os.read(fd, min(1 << 20, limit + 1 - size))
            if not block:
                break
            chunks.append(block)
            size += len(block)
        return b"".join(chunks)
    finally:
        os.close(fd)


def safe_component(name: str) -> bool:
    """Whether ``name`` can be one folder name below an output root.

    Letters, digits and ``_ . + -``, starting with a letter, digit or ``_``, no ``..``, at most
    128 characters: never ``.``/``..``, a separator or a control character.
    """
    return bool(_COMPONENT.match(name)) and ".." not in name


FILE_MODE = 0o644  # outputs are readable by all, as with the default umask 022


def _fsync_folder(folder: Path) -> None:
    """Make a rename in ``folder`` durable (best effort: some file systems refuse)."""
    try:
        fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_file(path: Path, content: bytes | Callable[[BinaryIO], None]) -> None:
    """Write ``path`` atomically: ``content`` (bytes, or a function writing to a binary file).

    The temporary ``.<name>.<random>.tmp`` is created exclusively in ``path``'s folder (never
    through a symlink), fsynced and renamed over ``path``; on any failure (or Ctrl-C) it is
    removed and ``path`` is left as it was.

    Raises:
        OSError: the folder cannot be written, the disk is full, ``path`` is a directory.
    """
    _check_replaceable(path)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    tmp = Path(name)
    try:
        with os.fdopen(fd, "wb") as handle:
            os.fchmod(handle.fileno(), FILE_MODE)
            if callable(content):
                content(handle)
            else:
                handle.write(content)
            handle.flush()
            os.fsync(handle.fileno())
    except BaseException:
        _unlink_quietly(tmp)
        raise
    _rename_into_place(tmp, path)


def _check_replaceable(path: Path) -> None:
    """``path`` is absent, a regular file or a symlink (which the rename replaces).

    A device, FIFO, socket or directory standing there is refused: renaming over
    ``/dev/full`` would replace the device node with a regular file.
    """
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return
    if not (stat.S_ISREG(mode) or stat.S_ISLNK(mode)):
        raise NotRegularError(errno.EEXIST, f"is {_kind(mode)}, not a regular file")


def place_file(written: Path, path: Path) -> None:
    """Put a file that another program wrote in a private folder at ``path``.

    The folder must be this process's own (``tempfile.TemporaryDirectory`` in ``path``'s
    folder, created exclusively); ``written`` is fsynced and renamed over ``path`` (the same
    guarantees as :func:`write_file`).

    Raises:
        OSError: it cannot be synced or renamed (``written`` is then removed).
    """
    try:
        _check_replaceable(path)
        fd = os.open(written, os.O_RDONLY | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0))
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    except BaseException:
        _unlink_quietly(written)
        raise
    _rename_into_place(written, path)


def _rename_into_place(tmp: Path, path: Path) -> None:
    """``rename(tmp, path)`` made durable; ``tmp`` removed if it fails."""
    try:
        os.replace(tmp, path)
    except BaseException:
        _unlink_quietly(tmp)
        raise
    _fsync_folder(path.parent)


def _unlink_quietly(path: Path) -> None:
    try:
        path.unlink(missing_ok=True)
    except OSError:
        pass
