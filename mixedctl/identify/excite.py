"""An excitation reference: waypoints that make the stacked regressor well conditioned.

The reference is one of the project's own (``control/trajectory.through_waypoints``: at rest
at the start configuration at both ends, ``C^L`` through ``M`` interior waypoints at evenly
spaced times), so the loop follows it as any other. Along it, sampled at ``RATE``, the
matched state (the plant state whose link jet is the reference, ``control/demands.py``)
gives ``z = (q, theta_E)``: ``theta_E = q_E - (q - theta)_E`` with the deflection the
reference demands, differentiated in time. The objective is ``log cond`` of the base
regressor stacked over those samples, each column scaled to its largest entry (noise free:
what the motion itself can tell apart). IPOPT (CasADi's ``nlpsol``) minimizes it over the
waypoints, with finite-difference gradients of the compiled regressor (``kernel.py``),
subject to every limit the description gives (positions, velocities, accelerations,
torques, deflections) sampled along the reference with the margin ``LIMIT_USE``.

The comparison is a sum of sines of the same duration and amplitude (five harmonics of
``1 / T`` with random phases, scaled to the same peak excursion per joint).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..control.controller import Controller
from ..control.demands import demand_evaluator
from ..control.trajectory import Reference, through_waypoints
from ..model.base_parameters import BaseParameters
from ..model.description import RobotDescription
from ..model.regressor import Regressor
from .kernel import CompiledColumns

__all__ = ["LIMIT_USE", "Excitation", "design_excitation", "measure_reference"]

FloatArray = NDArray[np.float64]

RATE = 100.0  # [Hz]: the samples the condition number and the limits are taken at
LIMIT_USE = 0.9  # the share of each limit the design may use (the loop's errors add to it)
HARMONICS = 5  # of the sum of sines compared with


@dataclass(frozen=True)
class Excitation:
    """A designed excitation and what it was measured against.

    Attributes:
        times: knot times [s] (M + 2,).
        points: waypoints (M + 2, N), the start configuration first and last.
        reference: the reference through them.
        condition: ``cond`` of the column-scaled stacked base regressor along it.
        condition_start: the same of the random waypoints IPOPT started from.
        condition_sines: the same of sums of sines of the same duration and amplitude, one
            per random phase set.
        sines_limit: each sum of sines' largest demand over its limit (they are not designed
            to keep any).
        worst_limit: the largest sampled demand over its limit (0 without limits).
        status: IPOPT's return status.
    """

    times: FloatArray
    points: FloatArray
    reference: Reference
    condition: float
    condition_start: float
    condition_sines: tuple[float, ...]
    sines_limit: tuple[float, ...]
    worst_limit: float
    status: str


def _limit_table(desc: RobotDescription) -> dict[str, FloatArray]:
    """Each quantity's limit per joint (inf where none), and the position range."""
    n = desc.n_joints
    out = {k: np.full(n, np.inf) for k in ("upper", "velocity", "acceleration", "torque",
                                             "deflection")}  # fmt: skip
    out["lower"] = np.full(n, -np.inf)
    for i, joint in enumerate(desc.joints):
        if joint.limits is None:
            continue
        for key in out:
            value = getattr(joint.limits, key)
            if value is not None:
                out[key][i] = value
    return out


class _Along:
    """What a motion gives along its samples: the regressor's condition, the limits' use."""

    def __init__(
        self, controller: Controller, base: BaseParameters, kernel: CompiledColumns, t: FloatArray
    ) -> None:
        self.controller, self.base, self.kernel, self.t = controller, base, kernel, t
        self.many = demand_evaluator(controller, t.size)
        desc = controller.model.desc
        self.elastic = list(desc.elastic_indices)
        self.limits = _limit_table(desc)

    def measure(self, jets: FloatArray) -> tuple[float, float]:
        """``(cond, worst limit use)`` of the jets ``(K, N, L + 1)`` at the samples."""
        t, el = self.t, self.elastic
        tau, defl = self.many(np.hstack(list(jets)))
        d = np.asarray(defl, dtype=float).T.reshape(t.size, len(el))
        q, qd, qdd = jets[:, :, 0], jets[:, :, 1], jets[:, :, 2]
        d1 = np.gradient(d, t, axis=0)
        d2 = np.gradient(d1, t, axis=0)
        z = np.hstack([q, q[:, el] - d])
        zd = np.hstack([qd, qd[:, el] - d1])
        zdd = np.hstack([qdd, qdd[:, el] - d2])
        a = self.kernel(z, zd, zdd).dense().reshape(-1, self.base.rank)
        scale = np.abs(a).max(axis=0)
        if np.any(scale == 0.0):
            return float("inf"), 0.0
        s = np.linalg.svd(a / scale, compute_uv=False)
        condition = float(s[0] / s[-1]) if s[-1] > 0 else float("inf")
        lim = self.limits
        deflection = np.zeros_like(q)
        deflection[:, el] = d
        ranged = np.isfinite(lim["lower"]) & np.isfinite(lim["upper"])
        center = np.where(ranged, 0.5 * (np.where(ranged, lim["lower"], 0.0)
                                         + np.where(ranged, lim["upper"], 0.0)), 0.0)  # fmt: skip
        half = np.where(ranged, 0.5 * (lim["upper"] - lim["lower"]), np.inf)
        uses = [np.abs(q - center) / half, np.abs(qd) / lim["velocity"],
                np.abs(qdd) / lim["acceleration"], np.abs(np.asarray(tau).T) / lim["torque"],
                np.abs(deflection) / lim["deflection"]]  # fmt: skip
        return condition, float(max(float(np.max(u)) for u in uses))


def measure_reference(
    controller: Controller,
    regressor: Regressor,
    base: BaseParameters,
    reference: Reference,
    *,
    rate: float = RATE,
) -> tuple[float, float]:
    """``(cond, worst limit use)`` of ``reference`` sampled at ``rate`` [Hz] (as a design's)."""
    t = float(reference.knots[0]) + np.arange(0.0, reference.duration, 1.0 / rate)
    with CompiledColumns(regressor, base.independent) as kernel:
        along = _Along(controller, base, kernel, t)
        return along.measure(reference.table(controller.chain_length).jet(t))


def _sines(
    t: FloatArray, start: FloatArray, amplitude: FloatArray, order: int, seed: int
) -> FloatArray:
    """A sum of ``HARMONICS`` sines of ``1 / T`` about ``start``: jets ``(K, N, order + 1)``."""
    rng = np.random.default_rng(seed)
    n, duration = start.size, float(t[-1] - t[0])
    phase = rng.uniform(0.0, 2.0 * np.pi, (HARMONICS, n))
    w = 2.0 * np.pi * np.arange(1, HARMONICS + 1) / duration
    jets = np.zeros((t.size, n, order + 1))
    for d in range(order + 1):
        for h in range(HARMONICS):
            jets[:, :, d] += w[h] ** d * np.sin(w[h] * t[:, None] + phase[h] + d * np.pi / 2)
    peak = np.abs(jets[:, :, 0]).max(axis=0)
    jets *= (amplitude / peak)[None, :, None]
    jets[:, :, 0] += start
    return jets


def design_excitation(
    controller: Controller,
    regressor: Regressor,
    base: BaseParameters,
    *,
    start: FloatArray,
    duration: float,
    waypoints: int,
    amplitude: FloatArray,
    iterations: int = 30,
    seed: int = 1,
    progress: Callable[[int, float], None] | None = None,
) -> Excitation:
    """The waypoints that minimize ``log cond`` within the limits (module docstring).

    Args:
        controller: the robot's controller (its chain length, its matched state).
        regressor: the robot's regressor.
        base: its base parameters.
        start: the start (and end) configuration (N,) [rad or m].
        duration: the reference's duration [s].
        waypoints: interior waypoints ``M``.
        amplitude: how far each joint's waypoints may go from ``start`` (N,).
        iterations: IPOPT's iteration limit.
        seed: the random start's and the sines' phases' seed.
        progress: called with each objective evaluation's count and condition number.
    """
    n, order = start.size, controller.chain_length
    times = np.linspace(0.0, duration, waypoints + 2)
    t = np.arange(0.0, duration, 1.0 / RATE)
    limits = _limit_table(controller.model.desc)
    low = np.maximum(start - amplitude, limits["lower"] + 0.02 * amplitude)
    high = np.minimum(start + amplitude, limits["upper"] - 0.02 * amplitude)

    def reference(x: FloatArray) -> Reference:
        inner = x.reshape(waypoints, n)
        return through_waypoints(points=np.vstack([start, inner, start]), times=times, order=order)

    rng = np.random.default_rng(seed)
    x0 = (low + (high - low) * rng.uniform(0.25, 0.75, (waypoints, n))).ravel()
    with CompiledColumns(regressor, base.independent) as kernel:
        along = _Along(controller, base, kernel, t)
        calls = [0]

        def measure(x: FloatArray) -> tuple[float, float]:
            calls[0] += 1
            cond, use = along.measure(reference(x).table(order).jet(t))
            if progress is not None:
                progress(calls[0], cond)
            return cond, use

        class Objective(ca.Callback):
            """``(log cond, worst limit use)`` of the waypoints, by finite differences."""

            def __init__(self) -> None:
                ca.Callback.__init__(self)
                self.construct("excitation", {"enable_fd": True, "fd_method": "forward"})

            def get_n_in(self) -> int:
                return 1

            def get_n_out(self) -> int:
                return 2

            def get_sparsity_in(self, i: int) -> ca.Sparsity:
                return ca.Sparsity.dense(waypoints * n, 1)

            def get_sparsity_out(self, i: int) -> ca.Sparsity:
                return ca.Sparsity.dense(1, 1)

            def eval(self, arg: Sequence[ca.DM]) -> list[float]:
                cond, use = measure(np.asarray(arg[0], dtype=float).ravel())
                return [float(np.log(min(cond, 1e300))), use]

        f = Objective()
        x = ca.MX.sym("x", waypoints * n)
        cost, use = f(x)
        solver = ca.nlpsol(
            "excite", "ipopt", {"x": x, "f": cost, "g": use},
            {"ipopt.hessian_approximation": "limited-memory", "ipopt.max_iter": iterations,
             "ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"},
        )  # fmt: skip
        bounds = {"lbx": np.tile(low, waypoints), "ubx": np.tile(high, waypoints)}
        out = solver(x0=x0, lbg=-np.inf, ubg=LIMIT_USE, **bounds)
        status = str(solver.stats()["return_status"])
        best = np.asarray(out["x"], dtype=float).ravel()
        condition, worst = measure(best)
        start_condition, _ = measure(x0)
        sines = [along.measure(_sines(t, start, amplitude, order, seed + k)) for k in range(5)]
    ref = reference(best)
    points = np.vstack([start, best.reshape(waypoints, n), start])
    return Excitation(times=times, points=points, reference=ref, condition=condition,
                      condition_start=start_condition,
                      condition_sines=tuple(c for c, _ in sines),
                      sines_limit=tuple(u for _, u in sines), worst_limit=worst,
                      status=status)  # fmt: skip
