"""Output files given on the command line (``--save``, ``--plot``).

They are checked before the run and written through :func:`mixedctl.files.write_file` (a
unique, exclusive temporary in the target folder, fsynced and renamed): never through a symlink
standing at the final name, never left half-written.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

from ..errors import MixedctlError
from ..files import write_file

__all__ = ["OutputPathError", "check_output_dir", "check_output_file", "write_output"]


class OutputPathError(MixedctlError):
    """An output path that cannot be written."""


def check_output_file(path: Path, *, option: str) -> None:
    """Check before a run that ``path`` can be written (its folder exists and is writable).

    Raises:
        OutputPathError: the folder is missing or not writable, or ``path`` is a directory.
    """
    parent = path.parent
    if not parent.is_dir():
        raise OutputPathError(f"{option} {path}: folder {parent} does not exist")
    if path.is_dir():
        raise OutputPathError(f"{option} {path}: is a directory")
    if path.exists() and not path.is_symlink() and not path.is_file():
        raise OutputPathError(
            f"{option} {path}: exists and is not a regular file (a device "
            "or FIFO is never replaced)"
        )
    if not os.access(parent, os.W_OK):
        raise OutputPathError(f"{option} {path}: folder {parent} is not writable")


def check_output_dir(path: Path, *, option: str) -> None:
    """Create ``path`` if needed and check it is a writable folder.

    Raises:
        OutputPathError: it is a file, or cannot be created or written.
    """
    if path.exists() and not path.is_dir():
        raise OutputPathError(f"{option} {path}: exists and is not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputPathError(f"{option} {path}: cannot create: {exc.strerror or exc}") from None
    if not os.access(path, os.W_OK):
        raise OutputPathError(f"{option} {path}: folder is not writable")


def write_output(path: Path, content: bytes | Callable[[BinaryIO], None], *, option: str) -> None:
    """Write one output file atomically (:func:`mixedctl.files.write_file`).

    Raises:
        OutputPathError: one line naming the option and the file (e.g. a full disk).
    """
    try:
        write_file(path, content)
    except OSError as exc:
        raise OutputPathError(f"{option} {path}: cannot write: {exc.strerror or exc}") from None
