"""MuJoCo as the second plant: model agreement, the closed loop, the loop's cost.

1. MuJoCo's accelerations (``mj_forward``, torques applied) against the project's ``x_dot`` at
   20 random states per arm, for every way of holding rigid rotors (``mixedctl/mujoco/mjcf.py``);
   where the file has no transverse rotor inertias they are set to 0.6 of the axial ones.
2. The exact controller's continuous loop on both plants (RK4 at 1 ms, ideal sensors), from
   rest 0.05 rad off a constant reference: deviation from the linear error dynamics.
3. A scenario's sampled loop on MuJoCo (the compiled controller, MuJoCo's RK4) against the
   compiled loop on the project's plant: the states' difference and the time of each, side by
   side in one run.

Run: ``.venv/bin/python benchmarks/mujoco_plant.py`` (part of ``make bench``; writes
``benchmarks/results/mujoco.md``, which ``BENCHMARKS.md`` includes).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
os.environ.setdefault("MUJOCO_GL", "egl")
from roundoff import cpu_name  # noqa: E402

from mixedctl.control.prepare import initial_q, prepare  # noqa: E402
from mixedctl.model.description import RobotDescription  # noqa: E402
from mixedctl.model.dynamics import build_dynamics  # noqa: E402
from mixedctl.model.loader import load_description  # noqa: E402
from mixedctl.mujoco.armature import without_cross_terms  # noqa: E402
from mixedctl.mujoco.loop import continuous_simulator, mujoco_scenario  # noqa: E402
from mixedctl.mujoco.mjcf import mjcf_model, rigid_rotors_held  # noqa: E402
from mixedctl.mujoco.plant import MujocoPlant, load_mujoco  # noqa: E402
from mixedctl.sampled.scenario import load_scenario, parse_scenario  # noqa: E402
from mixedctl.sim.rollout import compiled_robot  # noqa: E402
from mixedctl.sim.scenario_run import run_scenario  # noqa: E402
from mixedctl.sim.verify import verify_linearity  # noqa: E402

ROBOTS = ROOT / "robots"


def _transverse(desc: RobotDescription) -> tuple[RobotDescription, bool]:
    if any(j.motor.rotor_transverse_inertia for j in desc.joints):
        return desc, False
    joints = tuple(replace(j, motor=replace(j.motor, rotor_transverse_inertia=0.6
                                            * j.motor.rotor_inertia)) for j in desc.joints)  # fmt: skip
    return replace(desc, joints=joints), True


def _worst(model_desc: RobotDescription, desc: RobotDescription, rigid: str) -> float:
    model = build_dynamics(model_desc)
    plant = MujocoPlant(desc, mjcf_model(desc, rigid_rotors=rigid, limits=False))  # type: ignore[arg-type]
    rng = np.random.default_rng(3)
    n, el = desc.n_joints, list(desc.elastic_indices)
    worst = 0.0
    for _ in range(20):
        q, qd = rng.uniform(-1.5, 1.5, n), rng.uniform(-1.0, 1.0, n)
        x = np.concatenate([q, q[el] + rng.uniform(-0.01, 0.01, len(el)), qd,
                            rng.uniform(-1.0, 1.0, len(el))])  # fmt: skip
        tau = rng.uniform(-2.0, 2.0, n)
        a = model.x_dot_num(x, tau)[n + len(el) :]
        b = plant.accelerations(x, tau)[n + len(el) :]
        worst = max(worst, float(np.abs(a - b).max() / np.abs(a).max()))
    return worst


def agreement() -> list[str]:
    """Table 1: MuJoCo's accelerations against ``x_dot``, per rigid-rotor representation."""
    lines = ["| arm | transverse inertias | rigid rotors | armature | equality | auto | armature vs the model without cross terms |",
             "| --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for name in ("2r_mixed", "3r_elbow", "5r_mixed", "scara_prismatic", "ur5_elastic",
                 "ur5_mixed", "panda_elastic", "panda_mixed"):  # fmt: skip
        desc, added = _transverse(load_description(ROBOTS / f"{name}.yaml"))
        held = rigid_rotors_held(desc, "auto")
        rigid = ", ".join(f"{j.name} {h}" for j, h in zip(desc.joints, held, strict=True)
                          if h != "body") or "none"  # fmt: skip
        arm = _worst(desc, desc, "armature")
        eq = _worst(desc, desc, "equality")
        auto = _worst(desc, desc, "auto")
        nocross = _worst(without_cross_terms(desc, rigid_rotors_held(desc, "armature")), desc,
                         "armature")  # fmt: skip
        lines.append(f"| {name} | {'0.6 I_m (added)' if added else 'the file'} | {rigid} | "
                     f"{arm:.1e} | {eq:.1e} | {auto:.1e} | {nocross:.1e} |")  # fmt: skip
    return lines


def closed_loop() -> list[str]:
    """Table 2: the exact controller's continuous loop on both plants."""
    lines = ["| arm | rigid rotors | t_final [s] | on the project's plant | on MuJoCo | max abs(e_MuJoCo - e_project) / e0 | MuJoCo loop [s] |",
             "| --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    for name, choices, t_final in (("2r_mixed", ("auto",), 1.0), ("ur5_elastic", ("auto",), 0.5),
                                   ("ur5_mixed", ("auto", "armature", "equality"), 0.5)):  # fmt: skip
        prep = prepare(ROBOTS / f"{name}.yaml")
        q_ref = np.array(prep.reference.start, dtype=float)
        q0 = initial_q(prep.desc, prep.reference)
        q0 = q_ref + 0.05 if np.allclose(q0, q_ref) else q0
        ours = verify_linearity(prep.controller, prep.gains, q0=q0, q_ref=q_ref, step=1e-3,
                                t_final=t_final)  # fmt: skip
        scale = float(np.abs(q_ref - q0).max())
        for rigid in choices:
            plant = MujocoPlant(prep.desc, mjcf_model(prep.desc, rigid_rotors=rigid))  # type: ignore[arg-type]
            start = time.perf_counter()
            theirs = verify_linearity(prep.controller, prep.gains, q0=q0, q_ref=q_ref,
                                      step=1e-3, t_final=t_final,
                                      simulator=continuous_simulator(
                                          prep.controller, plant.accelerations, prep.gains))  # fmt: skip
            wall = time.perf_counter() - start
            diff = float(np.abs(theirs.result.error - ours.result.error).max()) / scale
            lines.append(f"| {name} | {rigid} | {t_final:g} | {ours.max_linearity_error:.1e} | "
                         f"{theirs.max_linearity_error:.1e} | {diff:.1e} | {wall:.1f} |")  # fmt: skip
    return lines


def sampled() -> list[str]:
    """Table 3: a scenario's sampled loop on both plants, side by side."""
    lines = ["| arm | scenario | controllers | max abs(x_MuJoCo - x_project) | compiled loop [s] | MuJoCo loop [s] | ratio |",
             "| --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    with tempfile.TemporaryDirectory() as out:
        for name, scenario_file in (("2r_mixed", "1khz_encoders.yaml"), ("ur5_mixed", None)):
            prep = prepare(ROBOTS / f"{name}.yaml")
            n = prep.desc.n_joints
            if scenario_file is None:
                scenario = parse_scenario({}, "ideal sensors at 1 kHz", n_joints=n)
            else:
                scenario = load_scenario(ROOT / "scenarios" / scenario_file, n_joints=n)
            robot, _ = compiled_robot(prep, out_root=Path(out), stem=name)
            start = time.perf_counter()
            ours = run_scenario(prep, robot, scenario)
            t_ours = time.perf_counter() - start
            start = time.perf_counter()
            theirs = mujoco_scenario(prep, robot, scenario)
            t_theirs = time.perf_counter() - start
            diff = max(float(np.abs(theirs[k].run.x - ours[k].x).max()) for k in ours)
            label = scenario_file or scenario.source
            lines.append(f"| {name} | {label} | {len(ours)} | {diff:.1e} | {t_ours:.2f} | "
                         f"{t_theirs:.2f} | {t_theirs / t_ours:.0f}x |")  # fmt: skip
    return lines


def main() -> None:
    """Run the three tables and write ``results/mujoco.md``."""
    mj = load_mujoco()
    text = "\n".join([
        "## 9. MuJoCo as the second plant (issue 28)", "",
        f"`benchmarks/mujoco_plant.py` (host {cpu_name()}, MuJoCo {mj.__version__}).", "",
        "Model agreement: largest relative difference of the accelerations, MuJoCo against "
        "the project's `x_dot`, at 20 random states (springs near their loads).", "",
        *agreement(), "",
        "The exact controller's continuous loop (RK4 at 1 ms, the controller at every stage, "
        "ideal sensors) from rest 0.05 rad off a constant reference: deviation from the "
        "linear error dynamics relative to the initial error.", "",
        *closed_loop(), "",
        "A scenario's sampled loop: the compiled controller on MuJoCo (its RK4, 10 steps per "
        "period; the loop's sensing in Python) against the compiled loop on the project's "
        "plant (one C call per run), every controller of the scenario, side by side.", "",
        *sampled(), "",
    ])  # fmt: skip
    (ROOT / "benchmarks" / "results").mkdir(exist_ok=True)
    (ROOT / "benchmarks" / "results" / "mujoco.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
