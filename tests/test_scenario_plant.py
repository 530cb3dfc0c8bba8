"""A scenario's ``plant:``: the robot's controllers on a plant described by a file of its own.

The reference: a plant whose values are the robot's scaled by factors is also the robot's own
library with the scenario's ``mismatch``. The two runs, with link encoders and with torque
sensors (which read the plant's spring), agree to round-off. Then what is refused, in one line.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, assert_one_line_error

from mixedctl.model.loader import parse_description
from mixedctl.sampled.scenario import load_scenario
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.scenario_run import run_scenario

ROOT = Path(__file__).resolve().parent.parent
FACTORS = {"mass": 1.1, "inertia": 1.1, "rotor": 1.1, "stiffness": 0.8}


def _scaled_plant(tmp: Path) -> Path:
    """The 2R with its masses, inertias and rotors x1.1 and its stiffness x0.8, as a file."""
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    desc = parse_description(data, "2r")  # the inertia expressions as numbers
    for joint, spec in zip(desc.joints, data["joints"], strict=True):
        spec["link"]["mass"] = joint.link.mass * FACTORS["mass"]
        spec["link"]["inertia"] = joint.link.inertia[2][2] * FACTORS["inertia"]
        for key in ("rotor_inertia", "rotor_transverse_inertia"):
            spec["motor"][key] = getattr(joint.motor, key) * FACTORS["rotor"]
        if joint.elastic:
            spec["stiffness"] = float(joint.stiffness or 0.0) * FACTORS["stiffness"]
    path = tmp / "plant.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _scenario(tmp: Path, base: str, name: str, extra: dict[str, Any]) -> Path:
    data = yaml.safe_load((ROOT / "scenarios" / base).read_text())
    data.update(controllers=["inverse", "rigid"], t_final=1.0, **extra)
    data["friction"] = {"viscous": 0.2, "spring_damping": 0.5}
    path = tmp / name
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("base", ["1khz_encoders.yaml", "1khz_torque_sensors.yaml"])
def test_a_plant_file_is_the_same_plant_as_its_mismatch(
    base: str, shipped: Any, tmp_path: Path
) -> None:
    prep, robot = shipped("2r_mixed")
    plant_path = _scaled_plant(tmp_path)
    mismatch = {"link_mass": 0.1, "link_inertia": 0.1, "rotor_inertia": 0.1, "stiffness": -0.2}
    by_factors = load_scenario(_scenario(tmp_path, base, "m.yaml", {"mismatch": mismatch}),
                               n_joints=2)  # fmt: skip
    by_file = load_scenario(_scenario(tmp_path, base, "p.yaml", {"plant": "plant.yaml"}),
                            n_joints=2)  # fmt: skip
    assert by_file.plant == str(plant_path)
    from mixedctl.sampled.plant import scenario_plant

    on_file = replace(prep, plant=scenario_plant(by_file, prep.desc))
    robot_file, _ = compiled_robot(on_file, out_root=tmp_path / "gen", stem="2r_plant")
    expected = run_scenario(prep, robot, by_factors)
    got = run_scenario(on_file, robot_file, by_file)
    for name, run in expected.items():
        scale = np.abs(run.x).max()
        assert run.diverged_at is None and got[name].diverged_at is None
        assert np.abs(got[name].x - run.x).max() <= 1e-12 * scale, name  # measured: 0
        assert np.abs(got[name].tau - run.tau).max() <= 1e-12 * np.abs(run.tau).max(), name
    # and a plant file is not the robot's nominal plant
    nominal = run_scenario(prep, robot, replace(by_file, plant=None))
    assert np.abs(nominal["inverse"].x - expected["inverse"].x).max() > 1e-6


def test_a_plant_that_is_another_arm_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    data["joints"][1]["length"] = 0.6
    (tmp_path / "other.yaml").write_text(yaml.safe_dump(data))
    robot, out = str(ROBOTS_DIR / "2r_mixed.yaml"), tmp_path / "out"
    cases = [  # (scenario keys, the file named, the message)
        ({"plant": "other.yaml"}, None, "plant: "),
        ({"plant": "other.yaml"}, None, "joints[1].a differs"),
        ({"plant": "missing.yaml"}, tmp_path / "missing.yaml", "cannot read"),
        ({"plant": "other.yaml", "estimator": {"torque_noise": 1.0}}, None, "unused with"),
    ]
    for k, (extra, named, message) in enumerate(cases):
        path = _scenario(tmp_path, "1khz_encoders.yaml", f"s{k}.yaml", extra)
        if "estimator" in extra:  # it estimates the velocities
            text = yaml.safe_load(path.read_text())
            text.pop("velocity")
            path.write_text(yaml.safe_dump(text))
        args = ["simulate", robot, "--scenario", str(path), "--out", str(out)]
        assert_one_line_error(capsys, args, path=named or path, message=message, out_dir=out)
    path = _scenario(tmp_path, "1khz_encoders.yaml", "mc.yaml", {"plant": "other.yaml"})
    for command in (["montecarlo", robot, "--samples", "2"], ["mujoco", robot]):
        args = [*command, "--scenario", str(path), "--out", str(out)]
        assert_one_line_error(capsys, args, path=path, message="plant", out_dir=out)
