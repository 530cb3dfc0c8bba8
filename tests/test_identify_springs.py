"""A torque-sensed spring's stiffness: told by a dithered excitation, not by a slow path.

The 2R with ``scenarios/1khz_torque_sensors.yaml``'s sensors (no link encoder) on a plant
with the issue's errors (``test_identify.py``'s). Through waypoints alone the elbow's
deflection acceleration is a sliver of its motor's and the stiffness comes out several times
too stiff, which the report says, with the frequency to dither at. As a user runs it:
``excite --dither``, the printed ``dither`` in a copy of the robot, ``simulate --scenario
--log``, ``identify``. The 5R's and the UR5's are in ``test_identify_arms.py``.
"""

from __future__ import annotations

import io
import json
import math
from contextlib import redirect_stdout
from pathlib import Path
from typing import Any

import pytest
import yaml
from test_identify import ROOT, _excitation, _scenario

from mixedctl.cli import main
from mixedctl.control.prepare import load
from mixedctl.identify.spring import DITHER_FRACTION
from mixedctl.model.base_parameters import base_parameters
from mixedctl.model.regressor import build_regressor, plant_parameters
from mixedctl.sampled.inputs import plant_parameters as loop_parameters
from mixedctl.sampled.scenario import load_scenario

# three runs of the 15 s loop and their identifications: in make test-long, beside the arms'
pytestmark = pytest.mark.long

# the elbow's spring on its link, the motor held: B_22 = I + m c^2 of the elbow's thin
# cylinder about the joint (the planar 2R's, constant), K = 1000 N m/rad
B_22 = 5 * 0.5**2 / 12 + 5 * 0.05**2 / 4 + 5 * 0.25**2
NATURAL_HZ = math.sqrt(1000.0 / B_22) / (2 * math.pi)


def _sensed_scenario(tmp: Path) -> Path:
    """The torque-sensor loop on the perturbed plant of ``test_identify.py``."""
    data = yaml.safe_load((ROOT / "scenarios" / "1khz_torque_sensors.yaml").read_text())
    perturbed = yaml.safe_load(_scenario(tmp).read_text())
    data.update({k: perturbed[k] for k in ("mismatch", "friction", "t_final", "controllers")})
    path = tmp / "sensed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _identify(robot: Path, scenario: Path, log: Path, capsys: Any, *extra: str) -> dict[str, Any]:
    assert main(["simulate", str(robot), "--scenario", str(scenario), "--log", str(log)]) == 0
    capsys.readouterr()
    assert main(["identify", str(robot), "--log", str(log), "--json", *extra]) == 0
    report: dict[str, Any] = json.loads(capsys.readouterr().out)
    return report


def _truth(robot: Path, scenario: Path) -> dict[str, float]:
    desc = load(robot).desc
    regressor = build_regressor(desc)
    base = base_parameters(desc, regressor)
    loop = load_scenario(scenario, n_joints=desc.n_joints)
    values = base.of(plant_parameters(desc, loop_parameters(loop, desc)))
    return {base.describe(k): float(v) for k, v in enumerate(values)}


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    tmp = tmp_path_factory.mktemp("springs")
    return {"tmp": tmp, "robot": _excitation(tmp), "scenario": _sensed_scenario(tmp)}


def test_a_slow_path_does_not_tell_the_stiffness_and_the_report_says_why(
    runs: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    report = _identify(runs["robot"], runs["scenario"], runs["tmp"] / "slow.csv", capsys)
    truth = _truth(runs["robot"], runs["scenario"])
    got = {row["name"]: row["value"] for row in report["base"]}
    assert got["elbow.stiffness"] > 2.0 * truth["elbow.stiffness"]  # docs/identification.md
    spring = report["springs"]["elbow"]
    assert spring["deviation"] > 0.05
    assert spring["natural_hz"] == pytest.approx(NATURAL_HZ, rel=1e-9)
    assert spring["dither_hz"] == pytest.approx(DITHER_FRACTION * NATURAL_HZ, rel=1e-9)


@pytest.fixture(scope="module")
def dithered(runs: dict[str, Any]) -> dict[str, Any]:
    """``excite --dither 3`` and a copy of the robot running it, as the command prints."""
    tmp = runs["tmp"]
    csv = tmp / "excite.csv"
    args = ["excite", str(runs["robot"]), "--out", str(csv), "--duration", "15",
            "--waypoints", "6", "--amplitude", "1.2", "--iterations", "3", "--dither", "3",
            "--json"]  # fmt: skip
    with redirect_stdout(io.StringIO()) as out:
        assert main(args) == 0
    design = json.loads(out.getvalue())
    data = yaml.safe_load(runs["robot"].read_text())
    data["trajectory"] = {"csv": csv.name, "dither": {"fade": 1.0, "joints": design["dither"]}}
    robot = tmp / "2r_dithered.yaml"
    robot.write_text(yaml.safe_dump(data))
    return {"design": design, "robot": robot}


def test_a_dithered_excitation_tells_it_within_one_percent(
    runs: dict[str, Any], dithered: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    tmp, design, robot = runs["tmp"], dithered["design"], dithered["robot"]
    sine = design["dither"]["elbow"]
    assert set(design["dither"]) == {"elbow"}  # the shoulder is rigid: no spring
    assert sine["frequency"] == pytest.approx(DITHER_FRACTION * NATURAL_HZ, rel=1e-9)
    # the 2R's motor encoders read the link side at 4.8e-5 rad (17 bits, k_r = 1): twice
    # differentiated up to 25 Hz their steps bias the stiffness; the dither at 3.9 Hz passes
    # a 10 Hz filter (docs/identification.md)
    report = _identify(robot, runs["scenario"], tmp / "dithered.csv", capsys, "--cutoff", "10")
    truth = _truth(robot, runs["scenario"])
    got = {row["name"]: row for row in report["base"]}

    def error(name: str) -> float:
        return abs(got[name]["value"] / truth[name] - 1.0)

    assert error("elbow.stiffness") < 0.01
    assert error("elbow.rotor_inertia") < 0.02
    assert error("elbow.viscous") < 0.1 and error("shoulder.viscous") < 0.1
    assert report["springs"]["elbow"]["deviation"] < 0.01
    assert report["springs"]["elbow"]["share"] > 0.1


def test_the_same_on_mujoco(
    runs: dict[str, Any], dithered: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    """The dithered excitation on a plant the project did not write (``mujoco --log``;
    MuJoCo's plant has no smoothed Coulomb friction, so the scenario has none)."""
    tmp, robot = runs["tmp"], dithered["robot"]
    data = yaml.safe_load(runs["scenario"].read_text())
    data["friction"] = {"viscous": 0.3, "spring_damping": 1.0}
    scenario = tmp / "sensed_mujoco.yaml"
    scenario.write_text(yaml.safe_dump(data))
    log = tmp / "mujoco.csv"
    assert main(["mujoco", str(robot), "--scenario", str(scenario), "--log", str(log),
                 "--out", str(tmp / "gen")]) == 0  # fmt: skip
    capsys.readouterr()
    assert main(["identify", str(robot), "--log", str(log), "--json", "--cutoff", "10"]) == 0
    report = json.loads(capsys.readouterr().out)
    truth = _truth(robot, scenario)
    got = {row["name"]: row["value"] for row in report["base"]}
    for name, bound in (("elbow.stiffness", 0.01), ("elbow.rotor_inertia", 0.02),
                        ("elbow.viscous", 0.1), ("shoulder.viscous", 0.1)):  # fmt: skip
        assert abs(got[name] / truth[name] - 1.0) < bound, (name, got[name], truth[name])
