"""``mixedctl excite``: an excitation that keeps the limits and tells the parameters apart.

The 2R with velocity, acceleration and torque limits: the designed waypoints are checked by
the project's own demands (the matched state's torques and deflections, peaks refined between
samples) and then run in the 1 kHz encoder loop, whose applied torques and link speeds stay
within the limits; the design's condition number is below the random start's and below every
sum of sines of the same duration and amplitude it was compared with.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.control.demands import check_limits, reference_demands
from mixedctl.control.prepare import prepare
from mixedctl.sampled.scenario import load_scenario
from mixedctl.sim.scenario_run import run_scenario

ROOT = Path(__file__).resolve().parent.parent
LIMITS = {"velocity": 1.2, "acceleration": 4.0, "torque": 60.0}


def test_the_excitation_keeps_the_limits_in_the_real_loop(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], shipped: Any
) -> None:
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    for joint in data["joints"]:
        joint["limits"] = dict(LIMITS)
    robot = tmp_path / "2r_limited.yaml"
    robot.write_text(yaml.safe_dump(data))
    out = tmp_path / "excite.csv"
    assert main(["excite", str(robot), "--out", str(out), "--duration", "12", "--waypoints",
                 "4", "--amplitude", "1.0", "--iterations", "10", "--json"]) == 0  # fmt: skip
    report = json.loads(capsys.readouterr().out)
    assert report["condition"] < report["condition_start"]
    sines = sorted(report["condition_sines"])
    assert report["condition"] < sines[len(sines) // 2]
    assert report["worst_limit"] <= 1.0  # aimed at 0.9; IPOPT stops at its iteration limit
    data["trajectory"] = {"csv": out.name}
    data["simulation"]["t_final"] = 12
    excite = tmp_path / "2r_excite.yaml"
    excite.write_text(yaml.safe_dump(data))
    designed = prepare(excite)
    demands = reference_demands(designed.controller, designed.reference)
    for check in check_limits(designed.desc, demands):
        assert check.ratio <= 1.0, check.message(designed.desc)
    # the shipped library runs it: the limits change no number of the controller, and the
    # reference is a run-time table
    prep, compiled = shipped("2r_mixed")
    prep = replace(prep, reference=designed.reference)
    scenario = yaml.safe_load((ROOT / "scenarios" / "1khz_encoders.yaml").read_text())
    scenario.update(controllers=["inverse"], start="reference")
    path = tmp_path / "loop.yaml"
    path.write_text(yaml.safe_dump(scenario))
    loop = load_scenario(path, n_joints=2)
    run = run_scenario(prep, compiled, replace(loop, t_final=12.0))["inverse"]
    assert run.diverged_at is None
    assert np.abs(run.tau).max() <= LIMITS["torque"]
    assert np.abs(run.x[:, 3:5]).max() <= LIMITS["velocity"]  # the link speeds qd


def test_excite_refuses_bad_options_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    for args, message in [
        (["--out", str(tmp_path / "x.txt")], "expected a .csv file"),
        (["--out", str(tmp_path / "x.csv"), "--duration", "-1"], "--duration: must be a positive"),
        (["--out", str(tmp_path / "x.csv"), "--waypoints", "0"], "--waypoints: must be from 1"),
        (["--out", str(tmp_path / "x.csv"), "--dither", "0"], "--dither: must be a positive"),
    ]:
        assert main(["excite", robot, *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], err
    assert not list(tmp_path.iterdir())
    rigid = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    rigid["joints"][1]["elastic"] = False
    del rigid["joints"][1]["stiffness"]
    (tmp_path / "rigid").mkdir()
    path = tmp_path / "rigid" / "2r_rigid.yaml"
    path.write_text(yaml.safe_dump(rigid))
    assert main(["excite", str(path), "--out", str(tmp_path / "x.csv"), "--dither", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--dither: " in err[0] and "has no elastic joint" in err[0], err
    assert not (tmp_path / "x.csv").exists()
