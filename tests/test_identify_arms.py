"""Identification of the 5R and the UR5 mixed from simulated real-loop logs.

The plant is not the description: the issue's errors (stiffness -20 %, rotors, link masses and
inertias +10 %, a tip payload of 10 % of the links' mass, motor viscous and Coulomb friction,
spring damping); the loop is ``scenarios/1khz_encoders.yaml`` with the recommended controller
on an excitation through random waypoints; the log is what ``simulate --scenario ... --log``
writes, read back from its CSV file. The shipped libraries run it (the reference is a run-time
table). The measured errors are in docs/identification.md. About a minute on two workers, most
of it the UR5's build and its 60 s log: ``make test-long`` (CI runs it after ``make test``).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR

from mixedctl.control.prepare import load
from mixedctl.identify.jets import Motion, motion_from_log
from mixedctl.identify.least_squares import estimate_base
from mixedctl.model.base_parameters import BaseParameters, base_parameters
from mixedctl.model.regressor import build_regressor, plant_parameters
from mixedctl.sampled.inputs import link_source
from mixedctl.sampled.log import log_csv, log_from_readings, read_log
from mixedctl.sampled.scenario import load_scenario
from mixedctl.sim.scenario_run import run_scenario, scenario_inputs

ROOT = Path(__file__).resolve().parent.parent

# (duration [s], waypoints, amplitude about the reference's start [rad])
EXCITATION = {"5r_mixed": (40.0, 16, 0.9), "ur5_mixed": (60.0, 20, 0.7)}

pytestmark = pytest.mark.long


def excitation_reference(name: str, tmp: Path) -> Any:
    """A reference through random waypoints about the shipped reference's start."""
    duration, count, amplitude = EXCITATION[name]
    data = yaml.safe_load((ROBOTS_DIR / f"{name}.yaml").read_text())
    if "urdf" in data:  # read from tmp: the URDF's path made absolute
        data["urdf"] = str((ROBOTS_DIR / data["urdf"]).resolve())
    shipped = load(ROBOTS_DIR / f"{name}.yaml")
    start = np.asarray(shipped.reference.jet(0.0, 0)[:, 0], dtype=float)
    rng = np.random.default_rng(1)
    inner = [start + amplitude * rng.uniform(-1, 1, start.size) for _ in range(count)]
    points = [start, *inner, start]
    data["trajectory"] = {
        "waypoints": [p.tolist() for p in points],
        "times": np.linspace(0.0, duration, len(points)).tolist(),
    }
    path = tmp / f"{name}_excite.yaml"
    path.write_text(yaml.safe_dump(data))
    return load(path).reference


def perturbed_scenario(tmp: Path, *, links_mass: float, t_final: float, spatial: bool) -> Path:
    """``scenarios/1khz_encoders.yaml`` on a plant with the issue's model errors."""
    data = yaml.safe_load((ROOT / "scenarios" / "1khz_encoders.yaml").read_text())
    data.update(controllers=["inverse"], t_final=t_final, start="reference")
    data["mismatch"] = {
        "link_mass": 0.1,
        "link_inertia": 0.1,
        "stiffness": -0.2,
        "rotor_inertia": 0.1,
        "payload": {"mass": 0.1 * links_mass, "com": [0.05, 0.02, 0.03 if spatial else 0.0]},
    }
    data["friction"] = {"viscous": 0.3, "coulomb": 0.1, "spring_damping": 1.0}
    path = tmp / "perturbed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def logged_motion(
    prep: Any, robot: Any, scenario: Any, csv: Path
) -> tuple[Any, BaseParameters, Motion, np.ndarray]:
    """The recommended controller's run of ``scenario`` logged to ``csv`` and read back:
    ``(regressor, base, motion, the plant's base parameters)``."""
    desc = prep.desc
    run = run_scenario(prep, robot, scenario)["inverse"]
    assert run.readings is not None
    log = log_from_readings(desc, link_source(scenario), period=scenario.period,
                            readings=run.readings, tau=run.tau)  # fmt: skip
    csv.write_bytes(log_csv(log))
    regressor = build_regressor(desc)
    base = base_parameters(desc, regressor)
    motion = motion_from_log(read_log(csv, desc, rate=1000.0), desc, source=str(csv))
    truth = base.of(plant_parameters(desc, scenario_inputs(prep, robot, scenario).p))
    return regressor, base, motion, truth


@pytest.fixture(scope="module", params=sorted(EXCITATION))
def identified(
    request: pytest.FixtureRequest, shipped: Any, tmp_path_factory: pytest.TempPathFactory
) -> dict[str, Any]:
    name = request.param
    tmp = tmp_path_factory.mktemp(f"identify_{name}")
    prep, robot = shipped(name)
    prep = replace(prep, reference=excitation_reference(name, tmp))
    desc = prep.desc
    spatial = desc.gravity != (0.0, 0.0, 0.0)
    links_mass = sum(j.link.mass for j in desc.joints)
    path = perturbed_scenario(tmp, links_mass=links_mass, t_final=EXCITATION[name][0],
                              spatial=spatial)  # fmt: skip
    scenario = load_scenario(path, n_joints=desc.n_joints)
    csv = tmp / "excite.csv"
    regressor, base, motion, truth = logged_motion(prep, robot, scenario, csv)
    estimate = estimate_base(regressor, base, motion, source=str(csv))
    p_true = scenario_inputs(prep, robot, scenario).p
    return {"name": name, "desc": desc, "estimate": estimate, "truth": truth, "csv": csv,
            "p": p_true, "tmp": tmp}  # fmt: skip


def test_every_base_parameter_is_within_its_deviations(identified: dict[str, Any]) -> None:
    estimate, truth = identified["estimate"], identified["truth"]
    sigmas = dict(zip(estimate.names, np.abs(estimate.value - truth) / estimate.std,
                      strict=True))  # fmt: skip
    values = np.array(list(sigmas.values()))
    # b standard normal errors: each beyond 3 with probability 0.27 %, so on 33 or 59 of them
    # one beyond 3 is likely (9 %, 15 %); beyond 4 (6e-5 each) is not, and their RMS is 1
    assert values.max() < 4.0, sigmas
    assert np.sqrt(np.mean(values**2)) < 1.5
    assert estimate.condition < 2000


def test_stiffness_rotors_and_friction_within_the_bounds(identified: dict[str, Any]) -> None:
    desc, estimate, truth = identified["desc"], identified["estimate"], identified["truth"]
    error = np.abs(estimate.value - truth)
    relative = {k: e / abs(t) for k, e, t in zip(estimate.names, error, truth, strict=True) if t}
    for joint in desc.joints:
        name = joint.name
        if joint.elastic:
            assert relative[f"{name}.stiffness"] < 0.01
            assert relative[f"{name}.rotor_inertia"] < 0.02  # alone a base parameter
        viscous = [k for k in relative if k.startswith(f"{name}.viscous")]
        assert len(viscous) == 1 and relative[viscous[0]] < 0.1


def test_the_identified_controller_tracks_as_the_true_ones(
    identified: dict[str, Any], capsys: pytest.CaptureFixture[str]
) -> None:
    """Identified, written (the UR5's as a URDF and sidecar), rebuilt, rerun on the true plant.

    The true plant is the log's plant's parameters written as a description of its own; the
    recommended controller built from the true, the identified and the nominal parameters
    runs on it (``plant:``) in the 1 kHz encoder loop along the shipped reference.
    """
    import json

    from mixedctl.cli import main
    from mixedctl.identify.writeback_urdf import identified_files
    from mixedctl.model.regressor import parameter_names

    name, desc, tmp = identified["name"], identified["desc"], identified["tmp"]
    shipped_path = ROBOTS_DIR / f"{name}.yaml"
    pi, names = plant_parameters(desc, identified["p"]), parameter_names(desc)
    true = tmp / "true.yaml"
    for path, data in identified_files(shipped_path, desc, pi, names, out=true).items():
        path.write_bytes(data)
    rebuilt = tmp / "identified.yaml"
    assert main(["identify", str(shipped_path), "--log", str(identified["csv"]), "--out",
                 str(rebuilt), "--json"]) == 0  # fmt: skip
    capsys.readouterr()
    loop = yaml.safe_load((ROOT / "scenarios" / "1khz_encoders.yaml").read_text())
    loop.update(controllers=["inverse"], start="reference", friction={"spring_damping": 1.0})
    own, on_true = tmp / "own.yaml", tmp / "on_true.yaml"
    own.write_text(yaml.safe_dump(loop))
    on_true.write_text(yaml.safe_dump({**loop, "plant": "true.yaml"}))
    peaks = {}
    for label, robot, scenario in [("true", true, own), ("identified", rebuilt, on_true),
                                   ("nominal", shipped_path, on_true)]:  # fmt: skip
        assert main(["simulate", str(robot), "--scenario", str(scenario), "--out",
                     str(tmp / "gen"), "--json"]) == 0  # fmt: skip
        peaks[label] = max(json.loads(capsys.readouterr().out)["results"][0]["peak_error"])
    assert peaks["identified"] <= 1.2 * peaks["true"], peaks  # the bound
    assert peaks["nominal"] > 5.0 * peaks["true"], peaks  # what the identification removed


@pytest.mark.parametrize("name", sorted(EXCITATION))
def test_torque_sensors_tell_the_stiffness_from_a_dithered_excitation(
    name: str, shipped: Any, tmp_path: Path
) -> None:
    """``scenarios/1khz_torque_sensors.yaml``'s sensors (no link encoder), the same plant.

    The random waypoints with ``spring_dither``'s sines (3 N m of spring torque each, at half
    the springs' natural frequencies, at most 10 Hz): every stiffness within 1 %, every
    elastic rotor within 2 %, viscous friction within 10 % (docs/identification.md).
    """
    from mixedctl.control.trajectory import dithered
    from mixedctl.identify.sensed import estimate_sensed
    from mixedctl.identify.spring import spring_dither

    prep, robot = shipped(name)
    slow = excitation_reference(name, tmp_path)
    shaken = dithered(slow, spring_dither(prep.controller.model, slow, torque=3.0))
    prep = replace(prep, reference=shaken)
    desc = prep.desc
    links_mass = sum(j.link.mass for j in desc.joints)
    perturbed = yaml.safe_load(perturbed_scenario(
        tmp_path, links_mass=links_mass, t_final=EXCITATION[name][0],
        spatial=desc.gravity != (0.0, 0.0, 0.0)).read_text())  # fmt: skip
    data = yaml.safe_load((ROOT / "scenarios" / "1khz_torque_sensors.yaml").read_text())
    data.update({k: perturbed[k] for k in ("mismatch", "friction", "t_final", "controllers",
                                            "start")})  # fmt: skip
    path = tmp_path / "sensed.yaml"
    path.write_text(yaml.safe_dump(data))
    scenario = load_scenario(path, n_joints=desc.n_joints)
    csv = tmp_path / "sensed.csv"
    regressor, base, motion, truth = logged_motion(prep, robot, scenario, csv)
    assert motion.sensed is not None
    estimate = estimate_sensed(regressor, base, motion, source=str(csv))
    error = np.abs(estimate.value - truth)
    relative = {k: e / abs(t) for k, e, t in zip(estimate.names, error, truth, strict=True) if t}
    for joint in desc.joints:
        if joint.elastic:
            assert relative[f"{joint.name}.stiffness"] < 0.01, relative
            assert relative[f"{joint.name}.rotor_inertia"] < 0.02, relative
        viscous = [k for k in relative if k.startswith(f"{joint.name}.viscous")]
        assert len(viscous) == 1 and relative[viscous[0]] < 0.1, relative
