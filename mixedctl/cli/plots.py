"""Figures of a closed-loop run (the paper's Figures 1-2, plus deflections), as PNG files."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ..files import write_file
from ..model.description import RobotDescription
from ..sim.sampled import SampledRun
from ..sim.simulate import SimulationResult

if TYPE_CHECKING:
    from .planning import Plan

__all__ = ["write_figures", "write_reference_figure", "write_scenario_figures"]


def _save(fig: Figure, path: Path) -> None:
    """``fig`` as ``path`` through :func:`mixedctl.files.write_file` (atomic, no symlink)."""
    try:
        write_file(path, lambda handle: fig.savefig(handle, dpi=110, format="png"))
    finally:
        plt.close(fig)


def write_figures(desc: RobotDescription, result: SimulationResult, out_dir: Path) -> list[Path]:
    """Write ``trajectories.png`` (Fig. 1), ``torques.png`` (Fig. 2) and ``deflections.png``.

    Args:
        desc: the robot (joint names and types for labels).
        result: the run.
        out_dir: target folder (created if missing).

    Returns:
        The written files.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    n = desc.n_joints
    unit = ["rad" if j.type == "revolute" else "m" for j in desc.joints]
    written: list[Path] = []

    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.4), squeeze=False)
    for i, ax in enumerate(axes[0]):
        ax.plot(result.t, result.q_des[:, i], "--", label="desired")
        ax.plot(result.t, result.q[:, i], "-", label="actual")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"q{i + 1} ({desc.joints[i].name}) [{unit[i]}]")
        ax.grid(True, alpha=0.3)
    axes[0][0].legend()
    fig.suptitle(f"{desc.name}: desired (--) and actual (-) link trajectories")
    fig.tight_layout()
    written.append(out_dir / "trajectories.png")
    _save(fig, written[-1])

    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.4), squeeze=False)
    for i, ax in enumerate(axes[0]):
        ax.plot(result.t, result.tau[:, i])
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"tau{i + 1} [{'N m' if unit[i] == 'rad' else 'N'}]")
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"{desc.name}: control torques")
    fig.tight_layout()
    written.append(out_dir / "torques.png")
    _save(fig, written[-1])

    el = desc.elastic_indices
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for e, i in enumerate(el):
        ax.plot(result.t, result.deflection[:, e], label=f"q{i + 1} - theta{i + 1}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("deflection [rad or m]")
    ax.grid(True, alpha=0.3)
    if el:
        ax.legend()
    ax.set_title(f"{desc.name}: elastic joint deflections")
    fig.tight_layout()
    written.append(out_dir / "deflections.png")
    _save(fig, written[-1])
    return written


def write_reference_figure(desc: RobotDescription, plan: Plan, out_dir: Path) -> Path:
    """Write ``reference.png``: the reference and what it demands.

    Position, velocity, feedforward torque and deflection per joint, with the joints'
    limits dashed in the same colour.

    Returns:
        The written file.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    t = plan.demands.t
    position = plan.reference.table(0).jet(t)[:, :, 0]
    panels = [
        ("position [rad or m]", position, ("lower", "upper")),
        ("velocity [rad/s or m/s]", plan.demands.values["velocity"], ("velocity",)),
        ("feedforward torque [N m or N]", plan.demands.values["torque"], ("torque",)),
        ("deflection q - theta [rad or m]", plan.demands.values["deflection"], ("deflection",)),
    ]
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5))
    for ax, (label, values, keys) in zip(axes.ravel(), panels, strict=True):
        for i, joint in enumerate(desc.joints):
            if label.startswith("deflection") and not joint.elastic:
                continue
            (line,) = ax.plot(t, values[:, i], color=f"C{i % 10}", label=joint.name)
            for key in keys:
                limit = getattr(joint.limits, key) if joint.limits is not None else None
                if limit is None:
                    continue
                bounds = [limit] if key in ("lower", "upper") else [limit, -limit]
                for b in bounds:
                    ax.axhline(b, color=line.get_color(), linestyle="--", linewidth=0.8)
        for knot in plan.reference.knots:
            ax.axvline(knot, color="0.8", linewidth=0.6, zorder=0)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(
        f"{desc.name}: the reference ({plan.reference.kind}) and what it demands; "
        "limits dashed, knots grey"
    )
    fig.tight_layout()
    path = out_dir / "reference.png"
    _save(fig, path)
    return path


def write_scenario_figures(
    desc: RobotDescription, runs: list[SampledRun], out_dir: Path
) -> list[Path]:
    """``scenario_error.png`` (``|q_d - q|``, log scale) and ``scenario_torque.png``.

    One curve per controller, one panel per joint.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    n = desc.n_joints
    written: list[Path] = []
    for name, label in (("error", "|q_d - q|"), ("torque", "tau")):
        fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.4), squeeze=False)
        for i, ax in enumerate(axes[0]):
            for run in runs:
                if name == "error":
                    ax.semilogy(run.t, np.abs(run.error[:, i]) + 1e-16, label=run.controller)
                else:
                    ax.step(run.t[:-1], run.tau[:, i], where="post", label=run.controller)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(f"{label} ({desc.joints[i].name})")
            ax.grid(True, alpha=0.3)
        axes[0][0].legend()
        fig.suptitle(f"{desc.name}: sampled-data runs, {label}")
        fig.tight_layout()
        written.append(out_dir / f"scenario_{name}.png")
        _save(fig, written[-1])
    return written


def write_study_figures(
    name: str,
    data: dict[str, Any],
    *,
    per_sample: dict[str, Any],
    kept: Any,
    q_des: Any,
    period: float,
    out_dir: Path,
) -> list[Path]:
    """``montecarlo_envelope.png`` and ``montecarlo_histograms.png`` of a Monte Carlo study.

    The envelope: per joint and time bin, the largest ``|q_d - q|`` of every sample, and the
    95 % and median levels (histogram edges, 12 % apart), with the worst samples' own
    ``|e(t)|``. The histograms: peak error (any joint), torque and deflection per sample.
    """
    env, joints = data["envelope"], data["joints"]
    t = 0.5 * (np.asarray(env["t_start"]) + np.asarray(env["t_end"]))
    # the JSON's levels: null for a bin no sample reached, "inf" above the histogram's range
    levels = {
        key: np.array(
            [[np.nan if v is None else float(v) for v in row] for row in env[key]], dtype=float
        ).reshape(len(t), len(joints))
        for key in ("max", "p95", "p50")
    }
    n = len(joints)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.4), squeeze=False)
    result = kept.result
    for i, ax in enumerate(axes[0]):
        for key, style in (("max", "-"), ("p95", "--"), ("p50", ":")):
            ax.semilogy(t, levels[key][:, i] + 1e-16, style, color="k", label=key)
        if result.x is not None:
            for k, s in enumerate(kept.samples[:3]):
                done = int(result.done[k])
                err = np.abs(q_des[: done + 1, i] - result.x[k, : done + 1, i])
                ax.semilogy(np.arange(done + 1) * period, err + 1e-16, lw=0.6, label=f"sample {s}")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"|q_d - q| ({joints[i]})")
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"{name}: {data['finished']} samples, error envelope")
    fig.tight_layout()
    written = [out_dir / "montecarlo_envelope.png"]
    _save(fig, written[0])
    fig, axes = plt.subplots(1, 3, figsize=(12.6, 3.4), squeeze=False)
    labels = (
        ("peak_error", "peak |e|, any joint [rad]"),
        ("peak_torque", "peak |tau| [N m]"),
        ("peak_deflection", "peak deflection [rad]"),
    )
    for ax, (key, label) in zip(axes[0], labels, strict=True):
        values = np.asarray(per_sample[key], dtype=float)
        values = values[np.isfinite(values) & (values > 0)]
        if values.size:
            low, high = np.log10(values.min()) - 0.05, np.log10(values.max()) + 0.05
            ax.hist(values, bins=np.logspace(low, high, 40), color="0.4")
            ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("samples")
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"{name}: {data['finished']} samples, {data['stopped']} stopped")
    fig.tight_layout()
    written.append(out_dir / "montecarlo_histograms.png")
    _save(fig, written[1])
    return written
