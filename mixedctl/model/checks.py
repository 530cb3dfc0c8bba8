"""Physical sanity of a model at a configuration, checked before any controller is built."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from .dynamics import DynamicsModel

__all__ = ["MAX_CONDITION", "check_conditioning"]

# beyond this condition number of M_mixed the controller's solves lose more than 12 of the 16
# digits of a double: the description is physically degenerate (a massless link on its axis,
# rotor inertias or gear ratios many orders apart), not a robot to control
MAX_CONDITION = 1e12


def check_conditioning(model: DynamicsModel, q: NDArray[np.float64]) -> None:
    """Refuse a mixed inertia that is not positive definite or is ill-conditioned at ``q``.

    Raises:
        DescriptionError: naming the description, with the condition number found.
    """
    m = np.asarray(model.M_mixed_num(np.asarray(q, dtype=float)), dtype=float)
    eig = np.linalg.eigvalsh(m) if np.all(np.isfinite(m)) else np.array([np.nan])
    if not np.all(np.isfinite(eig)) or eig[0] <= 0.0:
        raise DescriptionError(
            model.desc.source,
            "joints",
            "the mixed inertia is not positive definite at the "
            "start configuration (massless or inertia-free links?)",
        )
    cond = float(eig[-1] / eig[0])
    if cond > MAX_CONDITION:
        raise DescriptionError(
            model.desc.source,
            "joints",
            f"the mixed inertia at the start configuration has "
            f"condition number {cond:.1e} (> {MAX_CONDITION:.0e}): masses, inertias, rotor "
            "inertias or gear ratios out of proportion",
        )
