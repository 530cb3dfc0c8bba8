"""Piecewise polynomials in Bernstein form and their derivative tables, exact to the last bit.

A reference is a piecewise polynomial ``q_d(t)``: on piece ``p``, ``t`` in ``[t_p, t_(p+1)]``,
``q_d(t) = sum_k c_(p,k) B_(k,n)(u)`` with ``u = (t - t_p) / (t_(p+1) - t_p)`` and the
Bernstein basis ``B_(k,n)(u) = C(n,k) u^k (1-u)^(n-k)``.

The controller needs ``q_d`` and ``L`` derivatives (``L = 16`` for a 7-joint all-elastic
arm). In the monomial basis a rest-to-rest polynomial of degree 33 has coefficients near
1e13 of alternating sign and loses every digit; in Bernstein form it does not. Two more
measures make every derivative accurate to a few ulps of its own scale (measured against
``fractions`` in ``tests/test_trajectories.py``; 1.1e-15 to 2.3e-15 up to the 16th derivative
of a degree-33 rest-to-rest, against 1.5e-12 with the same algorithm on the undivided piece):

* every piece is split into ``SUBDIVISIONS`` equal sub-pieces in its own coordinate ``u``
  (``v = SUBDIVISIONS u - floor(...)``, exact in floating point), where the control
  polygon hugs the polynomial;
* the derivative tables are computed in exact rational arithmetic (Python integers) from
  the exact coefficients and rounded once: for derivative ``d`` of sub-piece ``s``,
  ``a_(d,k) = n!/(n-d)! C(n-d,k) Delta^d b_k (SUBDIVISIONS / W)^d`` (``b``: the sub-piece's
  Bernstein coefficients, ``W`` the piece's duration [s]).

Evaluation (here and in the generated C, the same operations in the same order) is the
Horner-like form of the Bernstein sum (Schumaker and Volk): for ``v <= 1/2``,
``(1-v)^m sum_k a_k r^k`` with ``r = v / (1-v)`` (Horner from ``k = m`` down), else
``v^m sum_k a_k r^(m-k)`` with ``r = (1-v)/v`` (Horner from ``k = 0`` up), ``m = n - d``;
``O(n)`` per derivative and joint, with de Casteljau's error bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from numpy.typing import NDArray

__all__ = ["SUBDIVISIONS", "JetTable", "jet_table", "table_rows"]

FloatArray = NDArray[np.float64]
SUBDIVISIONS = 4


def table_rows(degree: int, n_derivatives: int) -> int:
    """Rows of one sub-piece's table: ``sum_(d=0..L) (n + 1 - d)``."""
    return (n_derivatives + 1) * (degree + 1) - n_derivatives * (n_derivatives + 1) // 2


@dataclass(frozen=True)
class JetTable:
    """Derivative tables of a piecewise polynomial, as the generated C reads them.

    Attributes:
        knots: piece boundaries ``t_0 < ... < t_P`` [s] (P + 1,).
        degree: ``n``, the degree of every piece.
        n_derivatives: ``L``, the highest derivative tabulated.
        table: ``(P * SUBDIVISIONS, table_rows(n, L), N)``: sub-piece, then for ``d = 0..L``
            the ``n - d + 1`` coefficients of derivative ``d``, then the joint (fastest, as
            in C: ``table[((s * rows) + row) * N + i]``).
    """

    knots: FloatArray
    degree: int
    n_derivatives: int
    table: FloatArray

    @property
    def n_pieces(self) -> int:
        """Number of pieces ``P``."""
        return int(self.knots.size - 1)

    def jet(self, t: FloatArray | float, n_derivatives: int | None = None) -> FloatArray:
        """Desired jet at times ``t``; held (derivatives zero) outside ``[t_0, t_P]``.

        Args:
            t: scalar or ``(K,)`` times [s].
            n_derivatives: highest derivative ``D <= L`` (default ``L``).

        Returns:
            ``(K, N, D + 1)`` (``(N, D + 1)`` for a scalar ``t``): ``q_d^[j](t)``.
        """
        top = self.n_derivatives if n_derivatives is None else n_derivatives
        if not 0 <= top <= self.n_derivatives:
            raise ValueError(f"derivatives up to {self.n_derivatives} are tabulated, not {top}")
        times = np.atleast_1d(np.asarray(t, dtype=float))
        knots, n, big_l = self.knots, self.degree, self.n_derivatives
        held = ~((times > knots[0]) & (times < knots[-1]))
        tc = np.clip(times, knots[0], knots[-1])
        piece = np.clip(np.searchsorted(knots, tc, side="right") - 1, 0, self.n_pieces - 1)
        u = (tc - knots[piece]) / (knots[piece + 1] - knots[piece])
        u = u * SUBDIVISIONS
        sub = np.minimum(np.floor(u), SUBDIVISIONS - 1)
        v = u - sub
        block = piece * SUBDIVISIONS + sub.astype(np.int64)
        rev = v > 0.5
        w = np.where(rev, v, 1.0 - v)
        r = np.where(rev, 1.0 - v, v) / np.where(rev, v, 1.0 - v)
        pw = np.ones_like(v)
        for _ in range(n - big_l):
            pw *= w
        out = np.empty((times.size, self.table.shape[2], top + 1))
        offset = table_rows(n, big_l)
        for d in range(big_l, -1, -1):
            m = n - d
            offset -= m + 1
            if d <= top:
                # one (K, N) gather per coefficient: no (K, rows, N) temporary
                acc = self.table[block, offset + np.where(rev, 0, m)]
                for k in range(1, m + 1):
                    acc *= r[:, None]
                    acc += self.table[block, offset + np.where(rev, k, m - k)]
                acc *= pw[:, None]
                if d:
                    acc[held] = 0.0
                out[:, :, d] = acc
            pw *= w
        return out[0] if np.ndim(t) == 0 else out


def _integers(values: list[Fraction]) -> tuple[list[int], int]:
    """``values`` as integers over one common denominator."""
    den = math.lcm(*(v.denominator for v in values))
    return [v.numerator * (den // v.denominator) for v in values], den


def _sub_piece(coeffs: list[int], k: int) -> tuple[list[int], int]:
    """Bernstein coefficients (integers, and their extra denominator) on ``[k/K, (k+1)/K]``.

    De Casteljau at ``beta = (k+1)/K`` keeps ``[0, beta]``, then at ``k/(k+1)`` keeps the
    right part; each level's weights are integers over ``K`` (then ``k+1``), so everything
    stays an integer, scaled by ``K^n (k+1)^n``.
    """
    big_k, n = SUBDIVISIONS, len(coeffs) - 1
    level = list(coeffs)
    left = [level[0]]
    for _ in range(n):  # split at (k+1)/K: weights (K-k-1, k+1) / K
        level = [(big_k - k - 1) * level[i] + (k + 1) * level[i + 1] for i in range(len(level) - 1)]
        left.append(level[0])
    # left[j] carries the factor K^j; bring every entry to K^n
    left = [c * big_k ** (n - j) for j, c in enumerate(left)]
    level, right = left, [left[-1]]
    for _ in range(n):  # split at k/(k+1): weights (1, k) / (k+1), keep the right part
        level = [level[i] + k * level[i + 1] for i in range(len(level) - 1)]
        right.append(level[-1])
    # level r carries (k+1)^r: bring every entry to (k+1)^n
    right = [c * (k + 1) ** (n - r) for r, c in enumerate(right)]
    return right[::-1], big_k**n * (k + 1) ** n


def jet_table(
    knots: FloatArray, coefficients: list[list[list[Fraction]]], n_derivatives: int
) -> JetTable:
    """Exact derivative tables of a piecewise polynomial, each entry rounded once.

    Args:
        knots: ``(P + 1,)`` increasing piece boundaries [s].
        coefficients: ``[P][n + 1][N]`` exact Bernstein coefficients of every piece.
        n_derivatives: ``L``, the highest derivative to tabulate (``<= n``).

    Returns:
        The tables (see :class:`JetTable`).
    """
    n = len(coefficients[0]) - 1
    n_joints = len(coefficients[0][0])
    if not 0 <= n_derivatives <= n:
        raise ValueError(f"degree {n} has derivatives up to {n}, not {n_derivatives}")
    rows = table_rows(n, n_derivatives)
    table = np.empty((len(coefficients) * SUBDIVISIONS, rows, n_joints))
    for p, piece in enumerate(coefficients):
        width = Fraction(float(knots[p + 1])) - Fraction(float(knots[p]))
        for i in range(n_joints):
            ints, den = _integers([piece[k][i] for k in range(n + 1)])
            for s in range(SUBDIVISIONS):
                b, extra = _sub_piece(ints, s)
                row = 0
                for d in range(n_derivatives + 1):
                    scale_num = math.perm(n, d) * (SUBDIVISIONS * width.denominator) ** d
                    scale_den = den * extra * width.numerator**d
                    for k in range(n - d + 1):
                        num = math.comb(n - d, k) * b[k] * scale_num
                        table[p * SUBDIVISIONS + s, row, i] = num / scale_den  # rounded once
                        row += 1
                    b = [b[j + 1] - b[j] for j in range(len(b) - 1)]
    return JetTable(
        knots=np.asarray(knots, dtype=float).copy(),
        degree=n,
        n_derivatives=n_derivatives,
        table=table,
    )
