"""Pole placement (eq. (25)): Hurwitz coefficients of each output's error dynamics."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import RobotDescription

__all__ = ["DEFAULT_POLE", "gains_from_poles", "resolve_poles"]

DEFAULT_POLE = -10.0


def resolve_poles(
    desc: RobotDescription,
    chain_length: int,
    override: float | list[list[float]] | None = None,
) -> NDArray[np.float64]:
    """Poles of each chain, one row per joint (joint order).

    Args:
        desc: the robot (its ``controller.poles`` is used unless ``override`` is given).
        chain_length: integrators per chain ``L``.
        override: a single pole repeated, or one list of ``L`` poles per joint.

    Returns:
        Array ``(N, L)`` of real poles [1/s].

    Raises:
        DescriptionError: a pole not in the open left half plane, or lists of wrong length.
    """
    raw = override if override is not None else desc.controller.poles
    key = "--poles" if override is not None else "controller.poles"
    n = desc.n_joints
    if raw is None:
        raw = DEFAULT_POLE
    if isinstance(raw, int | float):
        poles = np.full((n, chain_length), float(raw))
    else:
        if len(raw) != n:
            raise DescriptionError(desc.source, key, f"must have one list per joint ({n})")
        for i, chain in enumerate(raw):
            if len(chain) != chain_length:
                raise DescriptionError(
                    desc.source, f"{key}[{i}]", f"must have {chain_length} poles (chain length)"
                )
        poles = np.array(raw, dtype=float)
    if not np.all(np.isfinite(poles)) or np.any(poles >= 0.0):
        bad = poles[~(poles < 0.0)][0] if np.any(~(poles < 0.0)) else float("nan")
        raise DescriptionError(desc.source, key, f"pole {bad:g} is not in the open left half plane")
    with np.errstate(over="ignore", invalid="ignore"):  # the overflow is the error below
        finite = bool(np.all(np.isfinite(gains_from_poles(poles))))
    if not finite:  # |p|^L past the largest double: no gain to feed back
        raise DescriptionError(
            desc.source,
            key,
            f"poles down to {poles.min():g} give gains (|p|^{chain_length}) that overflow a double",
        )
    return poles


def gains_from_poles(poles: NDArray[np.float64]) -> NDArray[np.float64]:
    """Coefficients ``k_{i,j}`` (``j = 0..L-1``) with ``s^L + sum_j k_ij s^j = prod (s - p)``.

    Args:
        poles: array ``(N, L)``.

    Returns:
        Array ``(N, L)``; column ``j`` multiplies the error's ``j``-th derivative.
    """
    rows = []
    for chain in np.atleast_2d(poles):
        coeffs = np.real(np.poly(chain))  # highest power first, leading 1
        rows.append(coeffs[1:][::-1])
    return np.array(rows, dtype=float)
