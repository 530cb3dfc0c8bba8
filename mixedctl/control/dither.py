"""Sines added to a reference, exact in its Bernstein form: a dither that excites the springs.

A spring's stiffness reaches a torque-sensed arm's equations only through the deflection's
acceleration, a share ``(omega / omega_n)^2`` of the link's (``identify/dither.py``): a path
through waypoints moves far too slowly for it. The dither adds to joint ``j``

    d_j(t) = a_j e(t) sin(2 pi f_j (t - t_0))

with an envelope ``e`` that rises from 0 to 1 over ``fade`` seconds as the smoothstep of the
reference's order and falls back at the end, so every derivative up to the order still
vanishes at both ends. The sum is written as Hermite pieces of the reference's degree
``2m + 1`` on a grid of ``KNOTS_PER_PERIOD`` knots per period of the fastest sine (with the
path's own knots kept): each piece takes the sum's exact derivatives ``0..m`` at both its
ends, so the result is ``C^m`` exactly (the pieces share their knots' jets, as Fractions),
reproduces the path between its own knots, and holds a sine to ``(2 pi / 6)^(2m+2) /
(2m+2)!`` of its amplitude (2e-6 at ``m = 4``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from numpy.typing import NDArray

from .trajectory import Reference, rest_to_rest

__all__ = ["KNOTS_PER_PERIOD", "Dither", "dithered"]

FloatArray = NDArray[np.float64]

KNOTS_PER_PERIOD = 6


@dataclass(frozen=True)
class Dither:
    """Sines on some joints of a reference.

    Attributes:
        frequency: each joint's sine [Hz] (N,), 0 for none.
        amplitude: each joint's amplitude [rad or m] (N,).
        fade: the envelope's rise and fall [s].
    """

    frequency: tuple[float, ...]
    amplitude: tuple[float, ...]
    fade: float = 1.0


def _envelope(t: FloatArray, *, t0: float, t1: float, fade: float, order: int) -> FloatArray:
    """``e`` and its derivatives ``0..order`` at ``t``: ``(K, order + 1)``."""
    rise = rest_to_rest(start=np.zeros(1), goal=np.ones(1), duration=fade, order=order, t0=t0)
    up = rise.jet(t, order)[:, 0, :]
    down = rise.jet(t0 + (t1 - t), order)[:, 0, :] * (-1.0) ** np.arange(order + 1)
    return np.where((t - t0 < t1 - t)[:, None], up, down)


def _sine_jets(t: FloatArray, *, t0: float, frequency: float, order: int) -> FloatArray:
    """``sin(w (t - t0))`` and its derivatives ``0..order``: ``(K, order + 1)``."""
    w = 2.0 * math.pi * frequency
    phase = w * (t - t0)
    return np.stack([w**k * np.sin(phase + k * math.pi / 2) for k in range(order + 1)], axis=1)


def _grid(reference: Reference, step: float) -> FloatArray:
    """Knots every ``step`` with the reference's own kept (none closer than a quarter step)."""
    t0, t1 = float(reference.knots[0]), float(reference.knots[-1])
    dense = np.linspace(t0, t1, max(2, math.ceil((t1 - t0) / step) + 1))
    own = reference.knots
    near = np.min(np.abs(dense[:, None] - own[None, :]), axis=1) < 0.25 * step
    return np.union1d(own, dense[~near])


def _piece(
    left: list[list[Fraction]], right: list[list[Fraction]], width: Fraction, order: int
) -> tuple[tuple[Fraction, ...], ...]:
    """The Bernstein points of the degree ``2m + 1`` piece with the given end jets.

    ``left[i][j]`` is joint ``j``'s ``i``-th derivative at the piece's start, ``right`` at its
    end; with ``a_i = W^i p^(i) / i!`` the points are ``c_k = sum_i C(k, i) / C(n, i) a_i``
    from the start (``-W`` from the end).
    """
    n = 2 * order + 1
    joints = len(left[0])
    scale = [width**i / math.factorial(i) / math.comb(n, i) for i in range(order + 1)]
    points: list[tuple[Fraction, ...]] = []
    for k in range(order + 1):
        points.append(tuple(sum((math.comb(k, i) * scale[i] * left[i][j]
                                 for i in range(k + 1)), Fraction(0))
                            for j in range(joints)))  # fmt: skip
    ends = []
    for k in range(order + 1):
        ends.append(tuple(sum((math.comb(k, i) * (-1) ** i * scale[i] * right[i][j]
                               for i in range(k + 1)), Fraction(0))
                          for j in range(joints)))  # fmt: skip
    return tuple(points + ends[::-1])


def dithered(reference: Reference, dither: Dither) -> Reference:
    """``reference`` with ``dither``'s sines added (module docstring).

    Raises:
        ValueError: a negative frequency or amplitude, a fade longer than half the
            reference, or a sine on a reference held still (one piece).
    """
    frequency = np.asarray(dither.frequency, dtype=float)
    amplitude = np.asarray(dither.amplitude, dtype=float)
    n = reference.coefficients[0][0].__len__()
    if frequency.shape != (n,) or amplitude.shape != (n,):
        raise ValueError(f"a dither needs a frequency and an amplitude per joint ({n})")
    if np.any(frequency < 0) or np.any(amplitude < 0) or not np.all(np.isfinite(frequency)):
        raise ValueError("a dither's frequencies and amplitudes must be finite and >= 0")
    t0, t1 = float(reference.knots[0]), float(reference.knots[-1])
    if not 0 < dither.fade <= 0.5 * (t1 - t0):
        raise ValueError(f"the dither's fade {dither.fade:g} s must be within half the "
                         f"reference's {t1 - t0:g} s")  # fmt: skip
    active = (frequency > 0) & (amplitude > 0)
    if not active.any():
        return reference
    order = reference.order
    knots = _grid(reference, 1.0 / (KNOTS_PER_PERIOD * float(frequency[active].max())))
    jets = reference.jet(knots, order)  # (K, N, m + 1)
    envelope = _envelope(knots, t0=t0, t1=t1, fade=dither.fade, order=order)
    binomial = [[math.comb(k, i) for i in range(k + 1)] for k in range(order + 1)]
    for j in np.flatnonzero(active):
        sine = _sine_jets(knots, t0=t0, frequency=float(frequency[j]), order=order)
        for k in range(order + 1):  # Leibniz: (e s)^(k) = sum_i C(k, i) e^(i) s^(k - i)
            product = sum(binomial[k][i] * envelope[:, i] * sine[:, k - i] for i in range(k + 1))
            jets[:, j, k] += amplitude[j] * product
    exact = [[[Fraction(float(v)) for v in jets[s, :, i]] for i in range(order + 1)]
             for s in range(knots.size)]  # fmt: skip
    times = [Fraction(float(t)) for t in knots]
    pieces = tuple(_piece(exact[s], exact[s + 1], times[s + 1] - times[s], order)
                   for s in range(knots.size - 1))  # fmt: skip
    return Reference(knots=knots, coefficients=pieces, order=order, kind="dithered")
