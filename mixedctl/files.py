"""Reading files that must be regular files, and checking names used as folder names.

A FIFO, a device (``/dev/zero``) or a directory where a description, a manifest or a library
is expected would block forever or read without end; every file the toolchain reads goes
through :func:`read_regular` (a library too, before ``dlopen``), which opens with
``O_NONBLOCK``, checks the type of what it opened (no race with a swapped path) and caps the
size.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path

__all__ = ["NotRegularError", "read_regular", "safe_component"]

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
