"""Output files given on the command line (``--save``, ``--plot``).

They are checked before the run, written to a temporary name and renamed, and never left
half-written.
"""

from __future__ import annotations

import os
import secrets
from pathlib import Path

from .errors import MixedctlError

__all__ = ["OutputPathError", "check_output_dir", "check_output_file", "remove_quietly"]


class OutputPathError(MixedctlError):
    """An output path that cannot be written."""


def check_output_file(path: Path, *, option: str) -> Path:
    """A temporary sibling of ``path`` to write first and rename, after checking the folder.

    Raises:
        OutputPathError: the folder is missing or not writable, or ``path`` is a directory.
    """
    parent = path.parent
    if not parent.is_dir():
        raise OutputPathError(f"{option} {path}: folder {parent} does not exist")
    if path.is_dir():
        raise OutputPathError(f"{option} {path}: is a directory")
    if not os.access(parent, os.W_OK):
        raise OutputPathError(f"{option} {path}: folder {parent} is not writable")
    return parent / f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp{path.suffix}"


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


def remove_quietly(path: Path) -> None:
    """Remove a temporary file if it exists (cleanup after a failed write)."""
    try:
        path.unlink(missing_ok=True)
    except OSError:
        pass
