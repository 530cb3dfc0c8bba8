"""The compensator's update over one controller period (sampled control).

The compensator ``xi`` is a set of integrator chains (13), (17), (19): along a chain
``xi_j' = xi_{j+1}`` and the last entry is driven by the chain's top input ``u``. With ``u``
held over the period ``T`` (zero-order hold) the chain is solved exactly by a polynomial in
``T``:

    xi_j(t + T) = sum_{l=0}^{m-1-j} xi_{j+l}(t) T^l / l!  +  u T^(m-j) / (m-j)!

(``j = 0 .. m-1`` within a chain of length ``m``). ``euler`` is ``xi + T xi_dot``, exact only
for chains of length 1. The generated C (``codegen/sampled_c.py``) performs the same operations
in the same order.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

__all__ = ["update_compensator"]


def update_compensator(
    xi: NDArray[np.float64],
    xi_dot: NDArray[np.float64],
    chains: Sequence[tuple[int, int]],
    *,
    period: float,
    exact: bool,
) -> NDArray[np.float64]:
    """``xi`` one period ``T`` later, the top inputs (``xi_dot`` of chain ends) held.

    Args:
        xi: compensator state.
        xi_dot: its derivative at the start of the period (from the controller).
        chains: ``(first index, length)`` of every chain (contiguous entries).
        period: ``T`` [s].
        exact: the exact polynomial update, or explicit Euler.
    """
    if not exact:
        out: NDArray[np.float64] = xi + period * xi_dot
        return out
    new = np.array(xi, dtype=float)
    for start, length in chains:
        top = xi_dot[start + length - 1]
        for j in range(length):
            acc = 0.0
            power = 1.0  # T^l / l!
            for m in range(length - j):
                acc += xi[start + j + m] * power
                power *= period / (m + 1)
            new[start + j] = acc + top * power
    return new
