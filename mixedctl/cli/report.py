"""Human-readable and JSON reports (pure functions returning data or text)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..control.decoupling import SINGULAR_RATIO, DecouplingReport
from ..control.roundoff import DOUBLE_LIMIT, REFUSE_FLOOR, RoundoffEstimate
from ..control.structure import Structure
from ..model.description import RobotDescription
from ..sim.simulate import SimulationResult

__all__ = [
    "analysis_data",
    "analysis_text",
    "decoupling_data",
    "simulation_summary",
    "simulation_text",
]


def analysis_data(
    desc: RobotDescription, structure: Structure, extra: dict[str, Any] | None = None
) -> dict[str, Any]:
    """The ``mixedctl analyze --json`` object.

    Args:
        desc: the robot.
        structure: its structure analysis.
        extra: further entries (e.g. controller operation counts).

    Returns:
        A JSON-serializable dictionary.
    """
    elastic = desc.elastic_indices
    data: dict[str, Any] = {
        "name": desc.name,
        "source": desc.source,
        "kinematics": desc.kinematics,
        "model": desc.model,
        "n_joints": desc.n_joints,
        "n_rigid": structure.n_rigid,
        "n_elastic": structure.n_elastic,
        "pattern": structure.pattern,
        "joints": [j.name for j in desc.joints],
        "notes": list(desc.notes),
        "unused": list(desc.unused),
        "friction": {
            j.name: {"viscous": j.friction.viscous, "coulomb": j.friction.coulomb}
            for j in desc.joints
            if j.friction is not None
        },
        "S_constant": structure.S_constant,
        "S_elastic_constant": structure.S_elastic_constant,
        "S_varying": [
            {
                "row": desc.joints[i].name,
                "column": desc.joints[j].name,
                "depends_on": [desc.joints[k].name for k in deps],
            }
            for i, j, deps in structure.S_varying
        ],
        "S_EE_zero": structure.S_EE_zero,
        "velocity_couplings": [
            [desc.joints[elastic[i]].name, desc.joints[elastic[j]].name]
            for i, later in enumerate(structure.velocity_couplings)
            for j in later
        ],
        "S_EE": structure.S_EE.tolist(),
        "f_E_orders": list(structure.r),
        "phi_dims": list(structure.phi_lengths),
        "psi_dims": list(structure.psi_lengths),
        "zeta_dim_per_rigid_joint": structure.zeta_length,
        "compensator_dim": structure.compensator_dim,
        "compensator_dim_upper_bound": 2 * structure.n_elastic * (desc.n_joints - 1),
        "chain_lengths": list(structure.chain_lengths),
        "static_feedback": structure.static_feedback,
        "bre_zero_columns": [desc.joints[i].name for i in structure.bre_zero_columns],
    }
    if extra:
        data.update(extra)
    return data


def decoupling_data(desc: RobotDescription, report: DecouplingReport) -> dict[str, Any]:
    """The ``decoupling`` entry of ``analyze --json``: sampled ``rho_k`` (``decoupling.py``)."""
    el = desc.elastic_indices
    return {
        "condition": "rho_k(q) = det(B_EE(q) + S_EE^(k)(q)) / det(B_EE(q)) != 0, S_EE^(k) the "
        "coupling rows of the elastic joints with k < r_i",
        "samples": report.samples,
        "threshold": SINGULAR_RATIO,
        "singular_somewhere": report.singular_somewhere,
        "ratios": [
            {
                "rows": [desc.joints[el[i]].name for i in rows],
                "min": low,
                "max": high,
                "at_q": list(q),
            }
            for rows, low, high, q in zip(
                report.row_sets, report.min_ratio, report.max_ratio, report.worst_q, strict=True
            )
        ],
    }


def analysis_text(data: dict[str, Any]) -> str:
    """Format the analysis dictionary as a readable report."""
    lines = [
        f"robot {data['name']} ({data['source']}): {data['n_joints']} joints, "
        f"{data['kinematics']} kinematics, {data['model']} model",
        f"  pattern            {data['pattern']}  (N_r = {data['n_rigid']}, "
        f"N_e = {data['n_elastic']})",
        f"  joints             {', '.join(data['joints'])}",
        f"  S constant         {'yes' if data['S_constant'] else 'no'}; elastic columns "
        f"{'constant' if data['S_elastic_constant'] else 'vary with q (S(q) construction)'}",
        f"  S_EE               {'zero' if data['S_EE_zero'] else data['S_EE']}",
        f"  f_E orders r_i     {data['f_E_orders']}",
        f"  phi / psi chains   {data['phi_dims']} / {data['psi_dims']}",
        f"  zeta per rigid     {data['zeta_dim_per_rigid_joint']}",
        f"  compensator P      {data['compensator_dim']}  "
        f"(upper bound 2 N_e (N-1) = {data['compensator_dim_upper_bound']})",
        f"  chain lengths      {data['chain_lengths']}",
        f"  feedback           {'static' if data['static_feedback'] else 'dynamic'}",
    ]
    if data["velocity_couplings"]:
        pairs = ", ".join(f"{a}->{b}" for a, b in data["velocity_couplings"])
        lines.append(f"  C-only couplings   {pairs} (order +1)")
    if data["bre_zero_columns"]:
        lines.append(f"  zero B~_RE columns {', '.join(data['bre_zero_columns'])} (P kept)")
    if "controller_ops" in data:
        lines.append(
            f"  controller ops     {data['controller_ops']} ({data['realization']} realization)"
        )
    if "roundoff" in data:
        ro = data["roundoff"]
        flag = "  EXCEEDS what double carries" if ro["exceeds_double"] else ""
        lines.append(
            f"  round-off floor    {ro['predicted_floor']:.1e} rad predicted (direct "
            f"{ro['direct']:.1e}, deviation {ro['deviation']:.1e}, deviation in "
            f"float {ro['deviation_float']:.1e} from its state's rounding alone; "
            "float arithmetic adds to it, docs/roundoff.md)" + flag
        )
    dec = data.get("decoupling")
    if dec and dec["ratios"]:
        for k, item in enumerate(dec["ratios"]):
            crosses = item["min"] <= dec["threshold"] and item["max"] >= -dec["threshold"]
            verdict = "CROSSES 0: singular there" if crosses else "never 0"
            lines.append(
                f"  rho_{k}              {item['min']:.3g} .. {item['max']:.3g} over "
                f"{dec['samples']} samples, rows {', '.join(item['rows'])}: "
                f"{verdict}"
            )
        if dec["singular_somewhere"]:
            lines.append("  singular where     det(B_EE + S_EE^(k)) = 0: runs stop there")
    elif dec is not None:
        lines.append("  singular where     nowhere (no coupling enters the solves)")
    for item in data["S_varying"]:
        lines.append(
            f"  S varies           S[{item['row']},{item['column']}] on "
            f"{', '.join(item['depends_on'])}"
        )
    for name, f in data["friction"].items():
        lines.append(
            f"  drive friction     {name}: viscous {f['viscous']:g}, Coulomb "
            f"{f['coulomb']:g} (motor side; the controller cancels it)"
        )
    for note in data["notes"]:
        lines.append(f"  note               {note}")
    for item in data["unused"]:
        lines.append(f"  left out          {item}")
    return "\n".join(lines)


def _time_key(t: float) -> str:
    """``"0.5"``, ``"1.0"``, ``"10.0"``; other times with ``%g``."""
    return f"{t:.1f}" if abs(10 * t - round(10 * t)) < 1e-9 else f"{t:g}"


def simulation_summary(
    desc: RobotDescription, result: SimulationResult, *, step: float
) -> dict[str, Any]:
    """The ``mixedctl simulate --json`` object.

    Args:
        desc: the robot.
        result: the run.
        step: RK4 step [s].

    Returns:
        A JSON-serializable dictionary: peaks in joint order, errors at 0.5, 1, 2 s and at the
        final time, ``peak_abs_torque_after_2s`` (the torque once on the trajectory).
    """
    t = result.t
    t_final = float(t[-1])
    abs_err = np.abs(result.error)
    at: dict[str, list[float]] = {}
    for when in (0.5, 1.0, 2.0, t_final):
        if when <= t_final + 1e-12:
            k = int(np.argmin(np.abs(t - when)))
            at[_time_key(when)] = abs_err[k].tolist()
    late = t >= 2.0
    return {
        "name": desc.name,
        "joints": [j.name for j in desc.joints],
        "peak_abs_torque": np.abs(result.tau).max(axis=0).tolist(),
        "peak_abs_torque_after_2s": np.abs(result.tau[late]).max(axis=0).tolist()
        if late.any()
        else None,
        "max_abs_deflection": float(np.abs(result.deflection).max())
        if result.deflection.size
        else 0.0,
        "abs_error_at": at,
        "max_abs_error_final": float(abs_err[-1].max()),
        "t_final": t_final,
        "step": step,
        "steps": int(t.size - 1),
        "wall_s": result.wall_s,
    }


def simulation_text(summary: dict[str, Any]) -> str:
    """Format the simulation summary for a terminal."""

    def fmt(values: list[float]) -> str:
        return "[" + ", ".join(f"{v:.4g}" for v in values) + "]"

    lines = [
        f"robot {summary['name']}: {summary['steps']} RK4 steps of {summary['step']:g} s "
        f"to t = {summary['t_final']:g} s in {summary['wall_s']:.3f} s wall",
        f"  peak |tau|            {fmt(summary['peak_abs_torque'])}",
    ]
    if summary["peak_abs_torque_after_2s"] is not None:
        lines.append(f"  peak |tau| (t >= 2 s) {fmt(summary['peak_abs_torque_after_2s'])}")
    lines.append(f"  max |deflection|      {summary['max_abs_deflection']:.4g}")
    for when, err in summary["abs_error_at"].items():
        lines.append(f"  |error| at {when:>5} s   {fmt(err)}")
    if "reference" in summary:
        from .planning import plan_text

        lines += plan_text(summary["reference"])
    for path in summary.get("figures", []):
        lines.append(f"  wrote {path}")
    if "saved" in summary:
        lines.append(f"  saved {summary['saved']}")
    return "\n".join(lines)


def roundoff_data(estimate: RoundoffEstimate, realization: str) -> dict[str, Any]:
    """The ``roundoff`` entry of ``analyze --json`` (``control/roundoff.py``), rad or m."""
    floor, worst_time = estimate.for_realization(realization)
    return {
        "realization": realization,
        "predicted_floor": floor,
        "direct": estimate.direct,
        "deviation": estimate.deviation,
        "deviation_float": estimate.deviation_float,
        "worst_time": worst_time,
        "double_limit": DOUBLE_LIMIT,
        "exceeds_double": floor > DOUBLE_LIMIT,
    }


def roundoff_problem(estimate: RoundoffEstimate, realization: str) -> tuple[str, bool] | None:
    """``(message, refuse)`` when the predicted floor exceeds what double carries, else None.

    The message names the knobs: the deviation realization (with its own prediction), faster
    poles, a longer move. ``refuse``: the floor is above :data:`REFUSE_FLOOR`.
    """
    floor, worst_time = estimate.for_realization(realization)
    if floor <= DOUBLE_LIMIT:
        return None
    knobs = ["faster poles", "a longer move"]
    if realization == "direct" and estimate.deviation < floor:
        knobs.insert(0, f"controller.realization: deviation (predicted {estimate.deviation:.1e})")
    message = (
        f"round-off: the predicted tracking floor {floor:.1e} rad of the {realization} "
        f"realization (worst near t = {worst_time:.3g} s) exceeds what double carries "
        f"({DOUBLE_LIMIT:g}): use {', '.join(knobs[:-1])} or {knobs[-1]}"
    )
    return message, floor > REFUSE_FLOOR
