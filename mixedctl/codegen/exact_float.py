"""Floating-point operations on constants that are exact, or reported as inexact.

The straight-line pass (``c_schedule``) folds constant factors only where the folded constant
is the exact real result: a rounded fold is a fixed relative error, the same at every step of
a simulation, and on a recurrence it accumulates into a bias (see ``c_schedule``). Each
function returns the double result when it is exact and ``None`` otherwise (also for
non-finite results).
"""

from __future__ import annotations

import math
from fractions import Fraction

__all__ = ["exact_product", "exact_quotient", "exact_sum"]


def exact_sum(a: float, b: float) -> float | None:
    """``a + b`` when it is exact in floating point (Knuth's two-sum error is zero)."""
    total = a + b
    if not math.isfinite(total):
        return None
    b_virtual = total - a
    error = (a - (total - b_virtual)) + (b - b_virtual)
    return total if error == 0.0 else None


def exact_product(a: float, b: float) -> float | None:
    """``a * b`` when it is exact in floating point."""
    product = a * b
    if not math.isfinite(product) or Fraction(a) * Fraction(b) != Fraction(product):
        return None
    return product


def exact_quotient(a: float, b: float) -> float | None:
    """``a / b`` when it is exact in floating point (``b`` nonzero)."""
    quotient = a / b
    if not math.isfinite(quotient) or Fraction(a) / Fraction(b) != Fraction(quotient):
        return None
    return quotient
