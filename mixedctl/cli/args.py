"""What every command shares: exit codes, the usage error, argument parsing helpers."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import MixedctlError
from ..files import safe_component
from ..sampled.kinds import NAMES as CONTROLLERS
from ..sampled.kinds import help_text

if TYPE_CHECKING:  # the commands import CasADi when they build, not when they parse
    from ..control.prepare import Prepared

__all__ = [
    "CONTROLLER_HELP",
    "EXIT_BAD_INPUT",
    "EXIT_CHECK_FAILED",
    "EXIT_OK",
    "POLES_HELP",
    "UsageError",
    "announce",
    "controllers_arg",
    "poles_arg",
    "positive",
    "stem",
    "steps_arg",
]

EXIT_OK, EXIT_CHECK_FAILED, EXIT_BAD_INPUT = 0, 1, 2
POLES_HELP = "poles: one value (e.g. -12) or one JSON list per joint"
CONTROLLER_HELP = "comma-separated controllers (default: the scenario's): " + help_text()


class UsageError(MixedctlError):
    """A command-line value that cannot be used."""


def poles_arg(text: str | None) -> float | list[list[float]] | None:
    """``--poles``: one number, or one JSON list of poles per joint."""
    if text is None:
        return None
    try:
        value = json.loads(text)
    except json.JSONDecodeError:
        raise UsageError(f"--poles: expected a number or a list of lists, got {text!r}") from None
    if isinstance(value, int | float) and not isinstance(value, bool):
        return float(value)
    if isinstance(value, list) and all(
        isinstance(row, list) and all(isinstance(p, int | float) for p in row) for row in value
    ):
        return [[float(p) for p in row] for row in value]
    raise UsageError("--poles: expected a number or a list of lists of numbers")


def stem(robot: str) -> str:
    """The output folder name of a description: its file name without the suffix."""
    stem = Path(robot).stem
    if not safe_component(stem):
        raise UsageError(
            f"{robot}: {stem!r} cannot name an output folder (letters, digits, _ . + -; no "
            "'..', separators or control characters): rename the file"
        )
    return stem


def positive(name: str, value: float | None) -> None:
    """Refuse a given option value that is not a positive finite number."""
    if value is not None and not (np.isfinite(value) and value > 0.0):
        raise UsageError(f"{name}: must be a positive number")


def steps_arg(text: str | None, default: float) -> list[float]:
    """``--steps``: comma-separated RK4 steps [s] (default ``h, h/4``)."""
    if text is None:
        return [default, default / 4]
    try:
        steps = [float(v) for v in text.split(",")]
    except ValueError:
        raise UsageError(f"--steps: expected comma-separated numbers, got {text!r}") from None
    for value in steps:
        positive("--steps", value)
    return steps


def controllers_arg(text: str | None) -> tuple[str, ...] | None:
    """``--controller LIST``: controller names, each once."""
    if text is None:
        return None
    names = tuple(v.strip() for v in text.split(",") if v.strip())
    bad = [v for v in names if v not in CONTROLLERS]
    if not names or bad or len(set(names)) != len(names):
        raise UsageError(
            f"--controller: expected a comma-separated list of {', '.join(CONTROLLERS)}"
        )
    return names


def announce(prep: Prepared) -> None:
    """Say on stderr, in one line, what the preparation chose for the user (the realization)."""
    if prep.choice is not None:
        print(f"mixedctl: note: {prep.desc.source}: {prep.choice}", file=sys.stderr)
