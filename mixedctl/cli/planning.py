"""Before a run: what the reference demands, the limits it keeps, the duration that fits.

Used by ``mixedctl simulate``: the demands are computed when a joint has limits, a duration
is to be fitted, or figures are written.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..control.demands import (
    QUANTITIES,
    Demands,
    LimitCheck,
    check_limits,
    fit_duration,
    reference_demands,
)
from ..control.prepare import Prepared
from ..control.trajectory import Reference
from ..errors import MixedctlError

__all__ = ["LimitsExceededError", "Plan", "plan_reference", "plan_summary", "plan_text"]


class LimitsExceededError(MixedctlError):
    """The reference demands more than a joint's limit (``--limits refuse``)."""


@dataclass(frozen=True)
class Plan:
    """The reference a run will follow and what it demands.

    Attributes:
        reference: the reference (time-scaled when fitted).
        demands: its demands.
        checks: every limited quantity against its limit.
        fitted_scale: the time scale applied by ``--fit-duration`` (``None``: not fitted).
    """

    reference: Reference
    demands: Demands
    checks: list[LimitCheck]
    fitted_scale: float | None

    @property
    def exceeded(self) -> list[LimitCheck]:
        """The checks over their limit, worst first."""
        return sorted((c for c in self.checks if c.ratio > 1.0), key=lambda c: -c.ratio)


def plan_reference(prep: Prepared, *, fit: bool, policy: str) -> Plan:
    """Demands of ``prep.reference`` (fitted to the limits if ``fit``), checked per ``policy``.

    Args:
        prep: the prepared robot.
        fit: rescale the reference in time to the shortest duration that keeps every limit.
        policy: ``refuse`` (raise when a limit is exceeded) or ``warn``.

    Raises:
        LimitsExceededError: a limit exceeded under ``refuse``, or no duration fits.
    """
    desc, reference, scale = prep.desc, prep.reference, None
    if fit:
        try:
            reference, _checks = fit_duration(prep.controller, desc, reference)
        except ValueError as exc:
            raise LimitsExceededError(f"{desc.source}: --fit-duration: {exc}") from None
        scale = reference.duration / prep.reference.duration
    demands = reference_demands(prep.controller, reference)
    plan = Plan(
        reference=reference, demands=demands, checks=check_limits(desc, demands), fitted_scale=scale
    )
    if plan.exceeded and policy == "refuse":
        worst = plan.exceeded[0]
        more = len(plan.exceeded) - 1
        raise LimitsExceededError(
            f"{desc.source}: {worst.message(desc)}"
            + (f" (and {more} more over their limits)" if more else "")
            + "; lengthen the move, use --fit-duration, or --limits warn to run anyway"
        )
    return plan


def plan_summary(prep: Prepared, plan: Plan) -> dict[str, Any]:
    """The ``reference`` entry of ``simulate --json``."""
    ref = plan.reference
    return {
        "kind": ref.kind,
        "knots": ref.knots.tolist(),
        "duration": ref.duration,
        "degree": ref.degree,
        "fitted_scale": plan.fitted_scale,
        "peaks": {q: plan.demands.peaks[q].tolist() for q in QUANTITIES},
        "limits": [
            {
                "joint": prep.desc.joints[c.joint].name,
                "quantity": c.quantity,
                "peak": c.peak,
                "limit": c.limit,
                "time": c.time,
                "ratio": c.ratio,
            }
            for c in plan.checks
        ],
    }


def plan_text(summary: dict[str, Any]) -> list[str]:
    """Terminal lines for :func:`plan_summary`."""

    def fmt(values: list[float]) -> str:
        return "[" + ", ".join(f"{v:.4g}" for v in values) + "]"

    lines = [
        f"  reference             {summary['kind']}, {len(summary['knots']) - 1} piece(s) "
        f"of degree {summary['degree']}, {summary['duration']:.6g} s"
    ]
    if summary["fitted_scale"] is not None:
        lines.append(
            f"  fitted duration       {summary['duration']:.6g} s (the given one times "
            f"{summary['fitted_scale']:.6g})"
        )
    for q in QUANTITIES:
        lines.append(f"  demanded |{q}|{' ' * max(1, 12 - len(q))}{fmt(summary['peaks'][q])}")
    binding = max(summary["limits"], key=lambda c: c["ratio"], default=None)
    if binding is not None:
        lines.append(
            f"  closest to its limit  {binding['joint']} {binding['quantity']} "
            f"{binding['peak']:.4g} of {binding['limit']:.4g} "
            f"({100 * binding['ratio']:.1f} %)"
        )
    return lines
