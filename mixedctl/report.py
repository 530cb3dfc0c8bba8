"""Human-readable and JSON reports (pure functions returning data or text)."""

from __future__ import annotations

from typing import Any

from .description import RobotDescription
from .structure import Structure

__all__ = ["analysis_data", "analysis_text"]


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
        "S_constant": structure.S_constant,
        "S_EE_zero": structure.S_EE_zero,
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


def analysis_text(data: dict[str, Any]) -> str:
    """Format the analysis dictionary as a readable report."""
    lines = [
        f"robot {data['name']} ({data['source']}): {data['n_joints']} joints, "
        f"{data['kinematics']} kinematics, {data['model']} model",
        f"  pattern            {data['pattern']}  (N_r = {data['n_rigid']}, "
        f"N_e = {data['n_elastic']})",
        f"  joints             {', '.join(data['joints'])}",
        f"  S constant         {'yes' if data['S_constant'] else 'NO (controller refuses)'}",
        f"  S_EE               {'zero' if data['S_EE_zero'] else data['S_EE']}",
        f"  f_E orders r_i     {data['f_E_orders']}",
        f"  phi / psi chains   {data['phi_dims']} / {data['psi_dims']}",
        f"  zeta per rigid     {data['zeta_dim_per_rigid_joint']}",
        f"  compensator P      {data['compensator_dim']}  "
        f"(upper bound 2 N_e (N-1) = {data['compensator_dim_upper_bound']})",
        f"  chain lengths      {data['chain_lengths']}",
        f"  feedback           {'static' if data['static_feedback'] else 'dynamic'}",
    ]
    if data["bre_zero_columns"]:
        lines.append(f"  zero B~_RE columns {', '.join(data['bre_zero_columns'])} (P kept)")
    if "controller_ops" in data:
        lines.append(f"  controller ops     {data['controller_ops']}")
    return "\n".join(lines)
