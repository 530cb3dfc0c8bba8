"""What a Monte Carlo study reports: percentiles, the worst samples, error envelopes.

Percentiles are sample values (``inverted_cdf``, no interpolation), over the finished samples;
a sample whose plant state became non-finite (or left the lane sine's range) counts as
``inf`` in every statistic, so it can never hide below a percentile. The worst samples are run
again with their trajectories; their statistics must equal the study's bit for bit (on this
machine: the loop's numbers depend only on the sample's inputs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .batch import BatchResult, run_lanes
from .montecarlo import StudyPlan, Tally, draw, quantiles
from .runtime import CompiledRobot

__all__ = ["QUANTILES", "Trajectories", "compared_row", "rerun", "study_data", "study_table"]

QUANTILES = (0.5, 0.95, 0.99, 1.0)  # median, 95 %, 99 %, worst
_LEVELS = ("median", "p95", "p99", "worst")
_METRICS = ("peak_error", "rms_error", "peak_torque", "peak_deflection")


@dataclass(frozen=True)
class Trajectories:
    """Samples run again with their trajectories.

    Attributes:
        samples: their indices.
        params: their plant parameters (S, NP).
        seeds: their noise seeds.
        result: their run (``x``, ``tau`` filled).
        matches: their statistics equal the study's bit for bit.
    """

    samples: list[int]
    params: NDArray[np.float64]
    seeds: list[int]
    result: BatchResult
    matches: bool


def rerun(robot: CompiledRobot, plan: StudyPlan, tally: Tally, samples: list[int]) -> Trajectories:
    """Run ``samples`` again with trajectories, and compare with the study's statistics."""
    rows = [draw(plan, s, s + 1) for s in samples]
    params = np.concatenate([r[0] for r in rows]) if rows else np.zeros((0, plan.base.size))
    seeds = [r[1][0] for r in rows]
    x0 = np.repeat(plan.x0[None, :], len(samples), axis=0)
    result = run_lanes(robot, plan.loop, x0=x0, params=params, seeds=seeds, trajectories=True)
    same = all(
        np.array_equal(getattr(result, key), tally.per_sample[key][samples], equal_nan=True)
        for key in (*_METRICS, "done", "fault")
    )
    return Trajectories(samples=samples, params=params, seeds=seeds, result=result, matches=same)


def _clean(value: float) -> float | str | None:
    """A number for strict JSON: NaN (no sample to take it from) as null, +-inf as a string."""
    if math.isnan(value):
        return None
    return value if math.isfinite(value) else str(value)


def _clean_rows(values: NDArray[np.float64]) -> list[list[float | str | None]]:
    return [[_clean(float(v)) for v in row] for row in values]


def _stats(values: NDArray[np.float64]) -> dict[str, Any]:
    """Median, 95 %, 99 % and worst (per column when 2-D)."""
    if values.ndim == 1:
        return dict(zip(_LEVELS, map(_clean, quantiles(values, QUANTILES)), strict=True))
    cols = [quantiles(values[:, j], QUANTILES) for j in range(values.shape[1])]
    return {k: [_clean(c[i]) for c in cols] for i, k in enumerate(_LEVELS)}


def compared_row(controller: str, tally: Tally) -> dict[str, Any]:
    """One compared controller's line: its peak error over the joints, and its stops."""
    stopped = tally.per_sample["fault"] != 0
    return {
        "controller": controller,
        "finished": tally.count,
        "stopped": int(stopped[tally.finished].sum()),
        "peak_error_any_joint": _stats(_peak_any_joint(tally)),
    }


def _peak_any_joint(tally: Tally) -> NDArray[np.float64]:
    """Each finished sample's peak error over the joints (``inf`` for a stopped one)."""
    done = tally.finished
    overall = np.array(tally.per_sample["peak_error"][done].max(axis=1, initial=0.0))
    overall[(tally.per_sample["fault"] != 0)[done]] = np.inf
    return overall


def study_data(
    plan: StudyPlan,
    tally: Tally,
    *,
    joints: list[str],
    worst: Trajectories,
    period: float,
) -> dict[str, Any]:
    """The JSON-ready report of a (possibly incomplete) study."""
    done = tally.finished
    stopped = tally.per_sample["fault"] != 0
    stats: dict[str, Any] = {}
    for key in _METRICS:
        values = np.array(tally.per_sample[key][done], dtype=float)
        values[stopped[done]] = np.inf
        stats[key] = _stats(values)
    stats["peak_error_any_joint"] = _stats(_peak_any_joint(tally))
    names = plan.names
    perturbed = sorted(
        {names[c] for g in plan.perturb for c, _ in plan.columns(g)}, key=names.index
    )
    worst_rows = []
    for k, s in enumerate(worst.samples):
        worst_rows.append(
            {
                "sample": s,
                "noise_seed": worst.seeds[k],
                "parameters": {n: float(worst.params[k, names.index(n)]) for n in perturbed},
                "peak_error": [_clean(v) for v in tally.per_sample["peak_error"][s]],
                "peak_torque": [_clean(v) for v in tally.per_sample["peak_torque"][s]],
                "peak_deflection": _clean(float(tally.per_sample["peak_deflection"][s])),
                "stopped_at": (
                    float((worst.result.done[k] + 1) * period) if worst.result.fault[k] else None
                ),
            }
        )
    k_total = plan.loop.n_periods + 1
    edges = [b * k_total // tally.bins for b in range(tally.bins + 1)]
    return {
        "samples": plan.samples,
        "finished": tally.count,
        "complete": tally.count == plan.samples,
        "seed": plan.seed,
        "joints": joints,
        "perturbed": perturbed,
        "stopped": int(stopped[done].sum()),
        "stopped_samples": [int(s) for s in np.flatnonzero(stopped & done)[:100]],
        "statistics": stats,
        "worst": worst_rows,
        "worst_rerun_matches": worst.matches,
        "envelope": {
            "t_start": [edges[b] * period for b in range(tally.bins)],
            "t_end": [(edges[b + 1] - 1) * period for b in range(tally.bins)],
            "max": _clean_rows(tally.envelope_max),
            "p50": _clean_rows(tally.envelope_quantile(0.5)),
            "p95": _clean_rows(tally.envelope_quantile(0.95)),
        },
    }


def study_table(data: dict[str, Any]) -> str:
    """A readable summary: one line per statistic, median / 95 % / worst per joint."""

    def fmt(values: Any) -> str:
        items = values if isinstance(values, list) else [values]
        return " ".join(f"{v:.2e}" if isinstance(v, float) else str(v or "-") for v in items)

    state = "" if data["complete"] else "  INCOMPLETE: statistics of the finished samples only"
    lines = [
        f"{data['finished']} of {data['samples']} samples{state}; "
        f"{data['stopped']} stopped (non-finite state)",
        f"{'statistic':<24} {'median':<22} {'95 %':<22} {'99 %':<22} worst",
    ]
    labels = {
        "peak_error": "peak |e| [rad]",
        "rms_error": "RMS e [rad]",
        "peak_torque": "peak |tau| [N m]",
        "peak_deflection": "peak defl. [rad]",
    }
    for key, label in labels.items():
        s = data["statistics"][key]
        lines.append(
            f"{label:<24} {fmt(s['median']):<22} {fmt(s['p95']):<22} "
            f"{fmt(s['p99']):<22} {fmt(s['worst'])}"
        )
    rows = [
        {
            "controller": data.get("controller", "study"),
            "stopped": data["stopped"],
            "peak_error_any_joint": data["statistics"]["peak_error_any_joint"],
        },
        *data.get("compare", []),
    ]
    if len(rows) > 1:
        lines.append("peak |e| over the joints [rad], the same samples for every controller:")
        lines.append(
            f"{'controller':<12} {'stopped':<8} {'median':<10} {'95 %':<10} {'99 %':<10} worst"
        )
        for row in rows:
            st = row["peak_error_any_joint"]
            cells = " ".join(f"{fmt(st[k]):<10}" for k in ("median", "p95", "p99"))
            state = (
                ""
                if row.get("complete", True)
                else f"  INCOMPLETE: {row['finished']} of {data['samples']} samples"
            )
            lines.append(
                f"{row['controller']:<12} {row['stopped']:<8} {cells} {fmt(st['worst'])}{state}"
            )
    for row in data["worst"][:3]:
        params = ", ".join(f"{k} {v:.4g}" for k, v in row["parameters"].items())
        lines.append(
            f"worst: sample {row['sample']} (peak |e| {fmt(row['peak_error'])})"
            + (f": {params}" if params else "")
        )
    return "\n".join(lines)
