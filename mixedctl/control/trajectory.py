"""Reference trajectories: rest-to-rest moves and moves through waypoints, exact at every order.

A :class:`Reference` is a piecewise polynomial of degree ``2m + 1`` kept as exact Bernstein
coefficients (``fractions``); :mod:`.bernstein` turns it into the derivative tables that
Python and the generated C evaluate.

* Rest to rest: ``q_d(t) = start + (goal - start) p(t / T)`` with the smoothstep
  ``p(s) = I_s(m + 1, m + 1)`` (the regularized incomplete beta function), whose Bernstein
  coefficients are ``0`` (``k <= m``) and ``1`` (``k > m``): derivatives ``1..m`` vanish at
  both ends.
* Waypoints: one piece per pair of consecutive waypoints, each the Hermite interpolant of
  degree ``2m + 1`` of the positions and velocities at its ends with derivatives ``2..m``
  zero there, so the whole reference is ``C^m`` at every knot and at rest at both ends. The
  velocity at an interior waypoint is the mean of the adjacent segments' slopes, or zero
  where the slope changes sign (no overshoot past a waypoint that is a turning point;
  Siciliano et al., Robotics, 2009, sec. 4.2.1); between equal slopes the reference is a
  straight line.
* Dithered (:func:`dithered`): sines added to either, for identification: a torque-sensed
  spring's stiffness reaches the equations only through the deflection's acceleration, a
  share ``(omega / omega_n)^2`` of the link's (``identify/spring.py``), which a path through
  waypoints moves far too slowly to give. Joint ``j`` gets ``a_j e(t) sin(2 pi f_j (t -
  t_0))``, the envelope ``e`` rising from 0 to 1 over ``fade`` seconds as the smoothstep of
  the reference's order and falling back at the end (derivatives ``1..m`` still vanish at
  both ends). The sum is written as Hermite pieces of degree ``2m + 1`` on a grid of ``k``
  knots per period of the fastest sine (the path's own knots kept), each taking the sum's
  derivatives ``0..m`` at its ends: ``C^m`` to round-off, the path itself between its
  knots, and a sine to ``(2 pi / k)^(2m+2) / (2m+2)!`` of its amplitude, 1e-6 with ``k``
  from :func:`knots_per_period` (6 at ``m = 4``, 3 at ``m = 8``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import Dither, RobotDescription
from .bernstein import JetTable, jet_table

__all__ = [
    "MAX_DITHER_PIECES",
    "Reference",
    "dithered",
    "knots_per_period",
    "reference_for",
    "rest_to_rest",
    "smoothstep_coefficients",
    "through_waypoints",
]

FloatArray = NDArray[np.float64]
Coefficients = tuple[tuple[tuple[Fraction, ...], ...], ...]


def smoothstep_coefficients(order: int) -> tuple[int, ...]:
    """Integer monomial coefficients ``c_0..c_{2m+1}`` of the smoothstep ``p(s)``.

    ``p(s) = s^(m+1) sum_{k=0}^{m} C(m+k, k) (1 - s)^k`` (``m = order``). For reference and
    the paper's comparisons only: in double, this basis is useless beyond ``m`` of about 8.
    """
    m = order
    coeffs = [0] * (2 * m + 2)
    for k in range(m + 1):
        weight = math.comb(m + k, k)
        for i in range(k + 1):
            coeffs[m + 1 + i] += weight * math.comb(k, i) * (-1) ** i
    return tuple(coeffs)


@dataclass(frozen=True)
class Reference:
    """A piecewise polynomial reference ``q_d(t)``, at rest at both ends, held outside.

    Attributes:
        knots: piece boundaries ``t_0 < ... < t_P`` [s]; the waypoints' times.
        coefficients: ``[P][2m + 2][N]`` exact Bernstein coefficients of every piece, in the
            piece's coordinate ``u = (t - t_p) / (t_(p+1) - t_p)``.
        order: ``m``: derivatives ``1..m`` vanish at both ends, continuous at every knot.
        kind: ``rest_to_rest``, ``waypoints`` or ``hold``.
    """

    knots: FloatArray
    coefficients: Coefficients
    order: int
    kind: str

    @property
    def degree(self) -> int:
        """The polynomial degree ``2m + 1`` of every piece."""
        return 2 * self.order + 1

    @property
    def waypoints(self) -> FloatArray:
        """The positions at the knots ``(P + 1, N)``."""
        first = [float(c) for c in self.coefficients[0][0]]
        rest = [[float(c) for c in piece[-1]] for piece in self.coefficients]
        return np.array([first, *rest])

    @property
    def start(self) -> FloatArray:
        """``q_d(t_0)`` (N,)."""
        return np.array([float(c) for c in self.coefficients[0][0]])

    @property
    def goal(self) -> FloatArray:
        """``q_d(t_P)`` (N,)."""
        return np.array([float(c) for c in self.coefficients[-1][-1]])

    @property
    def duration(self) -> float:
        """``t_P - t_0`` [s]."""
        return float(self.knots[-1] - self.knots[0])

    def table(self, n_derivatives: int) -> JetTable:
        """Exact derivative tables up to ``n_derivatives`` (what the C rollout reads)."""
        return jet_table(
            self.knots, [[list(row) for row in p] for p in self.coefficients], n_derivatives
        )

    def jet(self, t: FloatArray | float, n_derivatives: int) -> FloatArray:
        """Desired jet ``(K, N, D + 1)`` at times ``t`` (``(N, D + 1)`` for a scalar)."""
        return self.table(n_derivatives).jet(t)

    def time_scaled(self, factor: float) -> Reference:
        """The same path ``factor`` times slower: derivative ``d`` scales by ``factor^-d``."""
        if not (np.isfinite(factor) and factor > 0.0):
            raise ValueError("the time scale must be a positive number")
        knots = self.knots[0] + factor * (self.knots - self.knots[0])
        return Reference(
            knots=knots, coefficients=self.coefficients, order=self.order, kind=self.kind
        )


def _check_order(order: int) -> None:
    if not 1 <= order <= 40:
        raise ValueError("order must be from 1 to 40")


def rest_to_rest(
    *,
    start: Sequence[float] | FloatArray,
    goal: Sequence[float] | FloatArray,
    duration: float,
    order: int,
    t0: float = 0.0,
) -> Reference:
    """A rest-to-rest move from ``start`` to ``goal`` in ``duration`` [s] from ``t0``.

    Its Bernstein coefficients are exactly ``start`` and ``goal``: ``q_d(t0 + duration)`` is
    ``goal`` to the last bit.
    """
    _check_order(order)
    if not (np.isfinite(duration) and duration > 0.0):
        raise ValueError("duration must be > 0")
    a = tuple(Fraction(float(v)) for v in start)
    b = tuple(Fraction(float(v)) for v in goal)
    if len(a) != len(b):
        raise ValueError("start and goal have different lengths")
    piece = tuple([a] * (order + 1) + [b] * (order + 1))
    kind = "hold" if a == b else "rest_to_rest"
    return Reference(
        knots=np.array([t0, t0 + duration], dtype=float),
        coefficients=(piece,),
        order=order,
        kind=kind,
    )


def knot_velocities(points: FloatArray, times: FloatArray) -> FloatArray:
    """Velocities at the waypoints ``(W + 1, N)``.

    Zero at the ends and at turning points, else the mean of the adjacent slopes.
    """
    slopes = np.diff(points, axis=0) / np.diff(times)[:, None]
    v = np.zeros_like(points)
    left, right = slopes[:-1], slopes[1:]
    same = np.sign(left) * np.sign(right) > 0
    v[1:-1] = np.where(same, (left + right) / 2, 0.0)
    return v


def through_waypoints(
    *,
    points: Sequence[Sequence[float]] | FloatArray,
    times: Sequence[float] | FloatArray,
    order: int,
) -> Reference:
    """A ``C^order`` reference through ``points`` at ``times``, at rest at both ends.

    Args:
        points: ``(W + 1, N)`` waypoints, link coordinates in joint order.
        times: ``(W + 1,)`` increasing knot times [s].
        order: ``m``: derivatives ``1..m`` zero at both ends and continuous at every knot.
    """
    _check_order(order)
    p = np.asarray(points, dtype=float)
    t = np.asarray(times, dtype=float)
    if p.ndim != 2 or p.shape[0] < 2 or t.shape != (p.shape[0],):
        raise ValueError("need (W+1, N) points and W+1 times, W >= 1")
    if not np.all(np.diff(t) > 0):
        raise ValueError("times must increase")
    v = knot_velocities(p, t)
    n = 2 * order + 1
    pieces = []
    for w in range(p.shape[0] - 1):
        width = Fraction(float(t[w + 1])) - Fraction(float(t[w]))
        p0 = [Fraction(float(x)) for x in p[w]]
        p1 = [Fraction(float(x)) for x in p[w + 1]]
        v0 = [Fraction(float(x)) * width / n for x in v[w]]  # c_1 - c_0 = v0 W / n
        v1 = [Fraction(float(x)) * width / n for x in v[w + 1]]
        left = [tuple(a + j * b for a, b in zip(p0, v0, strict=True)) for j in range(order + 1)]
        right = [tuple(a - j * b for a, b in zip(p1, v1, strict=True)) for j in range(order + 1)]
        pieces.append(tuple(left + right[::-1]))
    return Reference(knots=t.copy(), coefficients=tuple(pieces), order=order, kind="waypoints")


MAX_DITHER_PIECES = 20_000  # the reference table (Python and C) grows with its pieces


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


def _pieces(left: FloatArray, right: FloatArray, width: FloatArray) -> FloatArray:
    """The Bernstein points of degree ``2m + 1`` pieces with the given end jets.

    ``left``, ``right``: ``(P, m + 1, N)``, derivatives ``0..m`` at each piece's start and
    end; ``width`` (P,) [s]. With ``a_i = W^i p^(i) / i!`` the points are ``c_k = sum_i
    C(k, i) / C(n, i) a_i`` from the start (``-W`` from the end). Returns ``(P, n + 1, N)``.
    """
    m = left.shape[1] - 1
    n = 2 * m + 1
    mix = np.array([[math.comb(k, i) / math.comb(n, i) if i <= k else 0.0
                     for i in range(m + 1)] for k in range(m + 1)])  # fmt: skip
    power = width[:, None] ** np.arange(m + 1) / [math.factorial(i) for i in range(m + 1)]
    sign = (-1.0) ** np.arange(m + 1)
    start = np.einsum("ki,pi,pij->pkj", mix, power, left)
    end = np.einsum("ki,pi,pij->pkj", mix, power * sign, right)
    out: FloatArray = np.concatenate([start, end[:, ::-1]], axis=1)
    return out


def knots_per_period(order: int) -> int:
    """Knots per period for a Hermite piece of degree ``2m + 1`` to hold a sine to 1e-6.

    Its error is about ``(2 pi / k)^(2m+2) / (2m+2)!`` of the amplitude.
    """
    k = 3
    while (2 * math.pi / k) ** (2 * order + 2) / math.factorial(2 * order + 2) > 1e-6:
        k += 1
    return k


def dithered(reference: Reference, dither: Dither) -> Reference:
    """``reference`` with ``dither``'s sines added (module docstring).

    Raises:
        ValueError: not one frequency and amplitude per joint, a negative or non-finite
            one, or a fade longer than half the reference.
    """
    frequency = np.asarray(dither.frequency, dtype=float)
    amplitude = np.asarray(dither.amplitude, dtype=float)
    n = len(reference.coefficients[0][0])
    if frequency.shape != (n,) or amplitude.shape != (n,):
        raise ValueError(f"a dither needs a frequency and an amplitude per joint ({n})")
    finite = np.all(np.isfinite(frequency)) and np.all(np.isfinite(amplitude))
    if np.any(frequency < 0) or np.any(amplitude < 0) or not finite:
        raise ValueError("a dither's frequencies and amplitudes must be finite and >= 0")
    t0, t1 = float(reference.knots[0]), float(reference.knots[-1])
    if not 0 < dither.fade <= 0.5 * (t1 - t0):
        raise ValueError(f"the dither's fade {dither.fade:g} s must be within half the "
                         f"reference's {t1 - t0:g} s")  # fmt: skip
    active = (frequency > 0) & (amplitude > 0)
    if not active.any():
        return reference
    order = reference.order
    step = 1.0 / (knots_per_period(order) * float(frequency[active].max()))
    knots = _grid(reference, step)
    jets = reference.jet(knots, order).transpose(0, 2, 1)  # (K, m + 1, N)
    envelope = _envelope(knots, t0=t0, t1=t1, fade=dither.fade, order=order)
    binomial = [[math.comb(k, i) for i in range(k + 1)] for k in range(order + 1)]
    for j in np.flatnonzero(active):
        sine = _sine_jets(knots, t0=t0, frequency=float(frequency[j]), order=order)
        for k in range(order + 1):  # Leibniz: (e s)^(k) = sum_i C(k, i) e^(i) s^(k - i)
            product = sum(binomial[k][i] * envelope[:, i] * sine[:, k - i] for i in range(k + 1))
            jets[:, k, j] += amplitude[j] * product
    points = _pieces(jets[:-1], jets[1:], np.diff(knots))
    pieces = tuple(tuple(tuple(Fraction(float(v)) for v in row) for row in piece)
                   for piece in points)  # fmt: skip
    return Reference(knots=knots, coefficients=pieces, order=order, kind="dithered")


def reference_for(
    desc: RobotDescription, chain_length: int, times: Sequence[float] | None = None
) -> Reference:
    """The description's reference, checked smooth enough for chains of ``chain_length``.

    The linearizing input needs ``q_d^[L]`` and the held trajectory must be ``L`` times
    continuously differentiable (the paper: at least ``2 (N_e + 1)``), so ``order >= L``.
    Without a ``trajectory`` section the reference holds ``simulation.initial_q`` (or 0).

    Args:
        desc: the description.
        chain_length: ``L``.
        times: knot times [s] when the description leaves them to the limits (see
            :func:`mixedctl.control.timing.time_waypoints`).

    Raises:
        DescriptionError: ``trajectory.order`` below the chain length, no times, or a
            dither that does not fit the move.
    """
    traj = desc.trajectory
    if traj is None:
        hold = np.array(desc.simulation.initial_q or [0.0] * desc.n_joints)
        return rest_to_rest(start=hold, goal=hold, duration=1.0, order=chain_length)
    order = traj.order if traj.order is not None else chain_length
    if order < chain_length:
        raise DescriptionError(
            desc.source,
            "trajectory.order",
            f"{order} is not smooth enough: chains of {chain_length} integrators need "
            f"zero derivatives up to order {chain_length} (at least {chain_length} times "
            "continuously differentiable)",
        )
    knots = traj.times if traj.times is not None else times
    if knots is None:
        raise DescriptionError(
            desc.source, "trajectory.times", "missing (no limits to time the waypoints with)"
        )
    if len(traj.waypoints) == 2:
        path = rest_to_rest(
            start=traj.start, goal=traj.goal, duration=knots[1] - knots[0], order=order, t0=knots[0]
        )
    else:
        path = through_waypoints(points=traj.waypoints, times=knots, order=order)
    if traj.dither is None:
        return path
    span = path.duration
    if traj.dither.fade > 0.5 * span:
        raise DescriptionError(desc.source, "trajectory.dither.fade",
                               f"{traj.dither.fade:g} s: longer than half the move's "
                               f"{span:g} s")  # fmt: skip
    fastest = max(traj.dither.frequency)
    if span * fastest * knots_per_period(order) > MAX_DITHER_PIECES:
        name = desc.joints[traj.dither.frequency.index(fastest)].name
        raise DescriptionError(desc.source, f"trajectory.dither.joints.{name}.frequency",
                               f"{fastest:g} Hz over {span:g} s: more than "
                               f"{MAX_DITHER_PIECES} pieces (a shorter move, or a lower "
                               "frequency)")  # fmt: skip
    return dithered(path, traj.dither)
