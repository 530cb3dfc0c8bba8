"""The closed loop on MuJoCo's plant: exactness, the scenario loop, limits, contact.

- The exact controller on MuJoCo (continuous loop, RK4 at a fine step, ideal sensors) follows
  the linear error dynamics as on the project's plant, within 1e-6 of the initial error, on
  the 2R and on the UR5 whose rotors MuJoCo holds exactly (every joint elastic).
- On ``robots/ur5_mixed.yaml`` as shipped the deviation is measured; with its rigid rotors as
  armature it is the deviation of the project's plant without their cross terms.
- A scenario's sampled loop through the compiled library on MuJoCo equals the compiled loop
  on the project's plant where the plants agree (2R, encoders, filtered velocities).
- Joint limits and a plane at the tip change the run as MuJoCo says, and the run reports it.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import ROBOTS_DIR, Build

pytest.importorskip("mujoco", reason="MuJoCo is installed by make install")

from mixedctl.control.prepare import Prepared, initial_q, prepare
from mixedctl.errors import DescriptionError
from mixedctl.model.description import JointLimits
from mixedctl.model.dynamics import build_dynamics
from mixedctl.mujoco.armature import without_cross_terms
from mixedctl.mujoco.loop import continuous_simulator, mujoco_scenario, scenario_plant
from mixedctl.mujoco.mjcf import mjcf_model, rigid_rotors_held
from mixedctl.mujoco.plant import MujocoPlant
from mixedctl.sampled.scenario import load_scenario, parse_scenario
from mixedctl.sim.scenario_run import metrics, run_scenario
from mixedctl.sim.verify import LinearityReport, verify_linearity

SCENARIOS = ROBOTS_DIR.parent / "scenarios"


def _linearity(prep: Prepared, accelerations: Any, *, t_final: float) -> LinearityReport:
    """From rest 0.05 rad off a constant reference: the closed loop against the linear one."""
    desc = prep.desc
    q_ref = np.array(prep.reference.start, dtype=float)
    q0 = initial_q(desc, prep.reference)
    if np.allclose(q0, q_ref):
        q0 = q_ref + 0.05
    simulator = None
    if accelerations is not None:
        simulator = continuous_simulator(prep.controller, accelerations, prep.gains)
    return verify_linearity(prep.controller, prep.gains, q0=q0, q_ref=q_ref, step=1e-3,
                            t_final=t_final, simulator=simulator)  # fmt: skip


@pytest.mark.parametrize(("robot", "t_final"), [("2r_mixed", 1.0), ("ur5_elastic", 0.5)])
def test_the_exact_controller_is_exact_on_mujoco(robot: str, t_final: float) -> None:
    prep = prepare(ROBOTS_DIR / f"{robot}.yaml")
    plant = MujocoPlant(prep.desc, mjcf_model(prep.desc))
    ours = _linearity(prep, None, t_final=t_final)
    theirs = _linearity(prep, plant.accelerations, t_final=t_final)
    scale = float(np.abs(ours.initial_error).max())
    # measured: 2.1e-15 (2R) and 2.2e-8 (UR5: the two engines' rounding, amplified by chains
    # of 10); a one-joint slip of 1e-12 kg in a rotor moved the UR5's by 5e-8
    assert np.abs(theirs.result.error - ours.result.error).max() / scale < 1e-6
    assert theirs.max_linearity_error < ours.max_linearity_error + 1e-6


def test_ur5_mixed_deviation_is_the_missing_cross_terms() -> None:
    """Armature leaves out the wrist rotors' cross terms: the deviation (2.3e-2 measured) is
    the project's plant's without them, to 1.2e-8; MuJoCo's equality for those rotors (auto)
    leaves 6.4e-5, its softness."""
    prep = prepare(ROBOTS_DIR / "ur5_mixed.yaml")
    desc = prep.desc
    held = rigid_rotors_held(desc, "armature")
    armature = MujocoPlant(desc, mjcf_model(desc, rigid_rotors="armature"))
    auto = MujocoPlant(desc, mjcf_model(desc, rigid_rotors="auto"))
    no_cross = build_dynamics(without_cross_terms(desc, held))
    on_armature = _linearity(prep, armature.accelerations, t_final=0.5)
    on_auto = _linearity(prep, auto.accelerations, t_final=0.5)
    on_ours = _linearity(prep, no_cross.x_dot_num, t_final=0.5)
    scale = float(np.abs(on_ours.initial_error).max())
    assert on_armature.max_linearity_error > 1e-3
    assert np.abs(on_armature.result.error - on_ours.result.error).max() / scale < 1e-6
    assert on_auto.max_linearity_error < 1e-3


@pytest.fixture(scope="module")
def arm2r(shipped: Build) -> tuple[Prepared, Any]:
    prep, robot = shipped("2r_mixed")
    return prep, robot


def test_the_scenario_loop_on_mujoco_is_the_compiled_loop(arm2r: tuple[Prepared, Any]) -> None:
    prep, robot = arm2r
    scenario = replace(load_scenario(SCENARIOS / "1khz_encoders.yaml", n_joints=2), t_final=3.0)
    ours = run_scenario(prep, robot, scenario)
    theirs = mujoco_scenario(prep, robot, scenario)
    assert list(theirs) == list(ours) == list(scenario.controllers)
    for name, run in ours.items():
        other = theirs[name]
        assert other.run.x.shape == run.x.shape
        # measured 3.6e-13 .. 9.1e-13 over the scenario's 10 s (no encoder rounding flipped)
        assert np.abs(other.run.x - run.x).max() < 1e-10, name
        assert other.constraints.summary() == "no joint limit or contact was active"


def test_a_joint_limit_stops_the_elbow(arm2r: tuple[Prepared, Any]) -> None:
    """The plant's elbow stops at 0.6 rad, the reference goes on to pi/2 (the loader refuses
    such a description: the plant is given the limit behind its back)."""
    prep, robot = arm2r
    elbow = replace(prep.desc.joints[1], limits=JointLimits(lower=-1.0, upper=0.6))
    limited = replace(prep, desc=replace(prep.desc, joints=(prep.desc.joints[0], elbow)))
    scenario = parse_scenario({"t_final": 6.0, "torque_limit": 40}, "t", n_joints=2)
    free = mujoco_scenario(prep, robot, scenario, limits=False)["exact"]
    stopped = mujoco_scenario(limited, robot, scenario)["exact"]
    log = stopped.constraints
    assert free.constraints.limit_periods == {}
    assert set(log.limit_periods) == {"elbow"} and log.limit_periods["elbow"] > 100
    assert log.first_limit is not None and 0.5 < log.first_limit < 6.0
    elbow = stopped.run.x[:, 1]
    assert elbow.max() < 0.6 + 0.01  # MuJoCo's soft limit: a few mrad past it
    assert free.run.x[:, 1].max() > 1.0
    assert "joint limits active from t =" in log.summary()


def test_the_tip_against_a_plane(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, shipped: Build
) -> None:
    """The 3R elbow's tip sinks from z = 0.48 to 0.43 m: a plane at 0.39 m (the tip ball's
    radius is 0.06 m) stops it mid-move (pressed on by the exact controller, torques limited to
    60 N m, MuJoCo's contact goes unstable at 2.2 s: past this run)."""
    monkeypatch.chdir(tmp_path)  # MuJoCo logs its warning to MUJOCO_LOG.TXT in the cwd
    prep, robot = shipped("3r_elbow")
    scenario = parse_scenario({"t_final": 1.5, "torque_limit": 60}, "t", n_joints=3)
    free = mujoco_scenario(prep, robot, scenario)["exact"]
    touched = mujoco_scenario(prep, robot, scenario, plane=0.39)["exact"]
    assert free.constraints.contact_periods == 0 and free.run.diverged_at is None
    log = touched.constraints
    assert log.contact_periods > 100
    assert log.first_contact is not None and 0.3 < log.first_contact < 1.0
    assert "tip contact from t =" in log.summary()
    before = int(log.first_contact / scenario.period) - 1  # the same run until the contact
    assert np.abs(touched.run.x[:before] - free.run.x[:before]).max() < 1e-12
    assert max(metrics(touched.run).peak_error) > 10 * max(metrics(free.run).peak_error)


def test_a_plant_mujoco_resets_is_a_divergence(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """MuJoCo resets its state when its accelerations blow up: that must read as NaN."""
    monkeypatch.chdir(tmp_path)  # MuJoCo logs its warning to MUJOCO_LOG.TXT in the cwd
    desc = prepare(ROBOTS_DIR / "2r_mixed.yaml").desc
    plant = MujocoPlant(desc, mjcf_model(desc))
    plant.reset(np.zeros(6))
    assert np.all(np.isfinite(plant.advance(np.ones(2), period=1e-3, substeps=2)))
    assert np.all(np.isnan(plant.advance(np.full(2, 1e300), period=1e-3, substeps=2)))


def test_a_scenarios_plant_errors_and_friction_on_mujoco(arm2r: tuple[Prepared, Any]) -> None:
    """The scenario's mismatch (masses, inertias, stiffness, rotors), tip payload, viscous
    friction and spring damping, exported to MuJoCo (``loop.scenario_plant``), give the runs
    of the project's parametric plant with them (measured 2.8e-12 and 5.3e-12 rad; the errors
    themselves move the runs by 0.11 and 0.25 rad)."""
    prep, robot = arm2r
    scenario = parse_scenario({
        "t_final": 2.0, "controllers": ["exact", "pd"],
        "mismatch": {"link_mass": [0.1, -0.05], "link_inertia": [0.05, 0.1],
                     "stiffness": 0.08, "rotor_inertia": [0.1, -0.1],
                     "payload": {"mass": 0.7, "com": [0.05, 0.02, 0]}},
        "friction": {"viscous": [0.3, 0.2], "spring_damping": 1.5},
    }, "t", n_joints=2)  # fmt: skip
    ours = run_scenario(prep, robot, scenario)
    theirs = mujoco_scenario(prep, robot, scenario)
    for name, run in ours.items():
        assert np.abs(run.x).max() > 0.1  # the arm moved
        assert np.abs(theirs[name].run.x - run.x).max() < 1e-9, name


def test_coulomb_friction_is_refused_on_mujoco() -> None:
    desc = prepare(ROBOTS_DIR / "2r_mixed.yaml").desc
    scenario = parse_scenario({"friction": {"coulomb": 0.2}}, "s.yaml", n_joints=2)
    with pytest.raises(DescriptionError) as info:
        scenario_plant(desc, scenario)
    assert str(info.value).startswith("s.yaml: friction.coulomb:") and "\n" not in str(info.value)
