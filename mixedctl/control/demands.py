"""What a reference demands of the robot, its limits, and the shortest duration keeping them.

Along the reference the matched state (plant and compensator state whose link jet equals the
desired jet) is what the exactly linearized loop follows from a matched start, so the
feedforward torques and spring deflections there are exactly what a run will see.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.description import RobotDescription
from .controller import Controller
from .coordinates import loop_plant
from .timing import peak, sample_times
from .trajectory import Reference

__all__ = [
    "Demands",
    "LimitCheck",
    "check_limits",
    "demand_evaluator",
    "fit_duration",
    "reference_demands",
]

FloatArray = NDArray[np.float64]
QUANTITIES = ("velocity", "acceleration", "torque", "deflection")
UNITS = {"velocity": "rad/s", "acceleration": "rad/s^2", "torque": "N m", "deflection": "rad"}
LINEAR_UNITS = {"velocity": "m/s", "acceleration": "m/s^2", "torque": "N", "deflection": "m"}


@dataclass(frozen=True)
class Demands:
    """The reference's demands, sampled and at their peaks.

    Attributes:
        t: sample times [s] (K,).
        values: per quantity (``velocity``, ``acceleration``, ``torque``, ``deflection``)
            the samples ``(K, N)`` in joint order (deflection ``q - theta``, zero for rigid
            joints) [rad/s, rad/s^2, N m, rad; m and N for prismatic joints].
        peaks: per quantity the largest magnitude per joint ``(N,)``, refined between samples.
        peak_times: per quantity when each peak occurs [s] ``(N,)``.
    """

    t: FloatArray
    values: dict[str, FloatArray]
    peaks: dict[str, FloatArray]
    peak_times: dict[str, FloatArray]


def demand_evaluator(controller: Controller, count: int) -> ca.Function:
    """``jets (N, (L+1) K) -> (tau (N, K), q - theta (N_e, K))`` at the matched states."""
    n, length = controller.model.n_joints, controller.chain_length
    jet = ca.MX.sym("jet", n, length + 1)
    x, xi = controller.f_matched(jet[:, :length])
    _, tau = controller.f_closed_loop(
        ca.vertcat(loop_plant(controller, x), xi), jet, ca.DM.zeros(n, length)
    )
    el = list(controller.model.desc.elastic_indices)
    theta = x[n : n + len(el)]
    deflection = ca.vertcat(*[x[i] - theta[k] for k, i in enumerate(el)]) if el else ca.MX(0, 1)
    f = ca.Function("demands", [jet], [tau, deflection])
    return f.map(count) if count > 1 else f


def reference_demands(
    controller: Controller,
    reference: Reference,
    *,
    evaluators: tuple[ca.Function, ca.Function] | None = None,
) -> Demands:
    """Velocities, accelerations, feedforward torques and deflections along ``reference``.

    ``evaluators``: the matched-state torque and deflection Functions over all samples and
    at one time (built here when ``None``; :func:`fit_duration` builds them once for all
    the durations it tries, whose sample counts are the same).
    """
    model = controller.model
    n, length = model.n_joints, controller.chain_length
    el = list(model.desc.elastic_indices)
    table = reference.table(length)
    t = sample_times(table.knots)
    jets = table.jet(t)  # (K, N, L+1)
    many, one = evaluators or (
        demand_evaluator(controller, t.size),
        demand_evaluator(controller, 1),
    )

    def at(s: float) -> dict[str, FloatArray]:
        jet = table.jet(s)
        tau, defl = one(jet)
        full = np.zeros(n)
        full[el] = np.asarray(defl).ravel()
        return {
            "velocity": jet[:, 1],
            "acceleration": jet[:, 2],
            "torque": np.asarray(tau).ravel(),
            "deflection": full,
        }

    tau, defl = many(np.hstack(list(jets)))
    deflection = np.zeros((t.size, n))
    deflection[:, el] = np.asarray(defl).T.reshape(t.size, len(el))
    values = {
        "velocity": jets[:, :, 1],
        "acceleration": jets[:, :, 2],
        "torque": np.asarray(tau).T,
        "deflection": deflection,
    }
    peaks, times = {}, {}
    for name in QUANTITIES:

        def one_quantity(s: float, name: str = name) -> FloatArray:
            return at(s)[name]

        peaks[name], times[name] = peak(one_quantity, t, values[name])
    return Demands(t=t, values=values, peaks=peaks, peak_times=times)


@dataclass(frozen=True)
class LimitCheck:
    """One quantity of one joint against its limit.

    Attributes:
        joint: joint index (joint order).
        quantity: ``velocity``, ``acceleration``, ``torque`` or ``deflection``.
        peak: the demanded peak magnitude.
        limit: the limit.
        time: when the peak occurs [s].
    """

    joint: int
    quantity: str
    peak: float
    limit: float
    time: float

    @property
    def ratio(self) -> float:
        """``peak / limit`` (above 1: exceeded)."""
        return self.peak / self.limit

    def message(self, desc: RobotDescription) -> str:
        """One line: joint, quantity, peak, limit, time."""
        joint = desc.joints[self.joint]
        name = joint.name
        unit = (LINEAR_UNITS if joint.type == "prismatic" else UNITS)[self.quantity]
        return (
            f"joints[{self.joint}] ({name}): the reference demands |{self.quantity}| = "
            f"{self.peak:.4g} {unit} at t = {self.time:.4g} s, limit {self.limit:.4g} "
            f"{unit}"
        )


def check_limits(desc: RobotDescription, demands: Demands) -> list[LimitCheck]:
    """Every limited quantity of every joint, with its demanded peak."""
    checks = []
    for i, joint in enumerate(desc.joints):
        if joint.limits is None:
            continue
        for name in QUANTITIES:
            limit = getattr(joint.limits, name)
            if limit is not None:
                checks.append(
                    LimitCheck(
                        joint=i,
                        quantity=name,
                        peak=float(demands.peaks[name][i]),
                        limit=float(limit),
                        time=float(demands.peak_times[name][i]),
                    )
                )
    return checks


def fit_duration(
    controller: Controller, desc: RobotDescription, reference: Reference, *, margin: float = 1e-3
) -> tuple[Reference, list[LimitCheck]]:
    """The shortest uniform time scaling of ``reference`` that keeps every limit.

    Bisection on the scale ``lambda`` (durations times ``lambda``) of the largest
    ``peak / limit`` ratio, down to ``1 - margin``; the ratio need not be monotonic in
    ``lambda`` (gravity), so the result is checked, not assumed.

    Returns:
        The rescaled reference and its limit checks.

    Raises:
        ValueError: no limit to fit to, or no scaling up to 1e4 keeps the limits (e.g. the
            gravity torque at rest exceeds a torque limit).
    """
    samples = sample_times(reference.knots).size  # the same for every time scale
    evaluators = (demand_evaluator(controller, samples), demand_evaluator(controller, 1))

    def worst(scale: float) -> tuple[float, list[LimitCheck]]:
        scaled = reference.time_scaled(scale)
        demands = reference_demands(controller, scaled, evaluators=evaluators)
        checks = check_limits(desc, demands)
        return max((c.ratio for c in checks), default=0.0), checks

    if not any(
        j.limits is not None and any(getattr(j.limits, q) is not None for q in QUANTITIES)
        for j in desc.joints
    ):
        raise ValueError("no velocity, acceleration, torque or deflection limit to fit to")
    ratio, checks = worst(1.0)
    target = 1.0 - margin
    lo, hi = 1.0, 1.0
    if ratio > target:
        while ratio > target:
            lo, hi = hi, hi * 2.0
            if hi > 1e4:
                raise ValueError(
                    "no duration up to 1e4 times the given one keeps the limits: "
                    + max(checks, key=lambda c: c.ratio).message(desc)
                )
            ratio, checks = worst(hi)
    else:
        while ratio <= target and lo > 1e-4:
            hi, lo = lo, lo / 2.0
            ratio, checks = worst(lo)
        if ratio <= target:
            hi = lo
    for _ in range(60):
        if hi / lo < 1.0 + 1e-6:
            break
        mid = float(np.sqrt(lo * hi))
        if worst(mid)[0] > target:
            lo = mid
        else:
            hi = mid
    ratio, checks = worst(hi)
    if ratio > 1.0:
        raise ValueError(
            "the limits are not kept at the fitted duration: "
            + max(checks, key=lambda c: c.ratio).message(desc)
        )
    return reference.time_scaled(hi), checks
