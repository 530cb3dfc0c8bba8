"""Exact floating-point division of constants, or ``None`` when the result is rounded.

The straight-line pass (``c_schedule``) pulls a factor out of a sum, or folds a division by a
constant, only where the new coefficient is the exact real result: a rounded one on the state's
own coefficient is a bias that accumulates over the steps (see ``c_schedule``).
"""

from __future__ import annotations

import math
from fractions import Fraction

__all__ = ["exact_quotient"]


def exact_quotient(a: float, b: float) -> float | None:
    """``a / b`` when it is exact in floating point (``b`` nonzero)."""
    quotient = a / b
    if not math.isfinite(quotient) or Fraction(a) / Fraction(b) != Fraction(quotient):
        return None
    return quotient
