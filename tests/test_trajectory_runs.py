"""Closed-loop runs on the new references: waypoints (compiled and Python), fitted
durations, and the 7-joint all-elastic arm whose monomial reference used to fail."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, Build, planar_data

from mixedctl.cli import main
from mixedctl.control.prepare import Prepared, prepare
from mixedctl.control.trajectory import through_waypoints
from mixedctl.sim.rollout import simulate_compiled
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.simulate import matched_state, simulate_reference


@pytest.fixture(scope="module")
def compiled(shipped: Build) -> dict[str, tuple[Prepared, CompiledRobot]]:
    return {name: shipped(name[:-5]) for name in ("2r_mixed.yaml", "5r_mixed.yaml")}


VIA = {
    "2r_mixed.yaml": ([[0.0, 0.0], [0.6, -0.3], [0.9, 0.5], [0.4, 0.8], [1.0, 1.0]],
                      [0.0, 0.7, 1.5, 2.1, 3.0]),
    "5r_mixed.yaml": ([[0.0] * 5, [0.3, -0.2, 0.1, 0.4, -0.3], [0.5, 0.1, -0.2, 0.2, 0.0],
                       [0.2, 0.3, 0.0, -0.1, 0.2]], [0.0, 0.8, 1.9, 3.0]),
}  # fmt: skip


@pytest.mark.parametrize("robot", sorted(VIA))
def test_waypoints_tracked_at_round_off_on_both_paths(
    robot: str, compiled: dict[str, tuple[Prepared, CompiledRobot]]
) -> None:
    prep, lib = compiled[robot]
    points, times = VIA[robot]
    ref = through_waypoints(points=points, times=times, order=prep.controller.chain_length)
    x0, xi0 = matched_state(prep.controller, ref)
    kw: dict[str, Any] = {"x0": x0, "xi0": xi0, "step": 5e-4, "t_final": 3.5}
    slow = simulate_reference(prep.controller, ref, prep.gains, **kw)
    fast = simulate_compiled(prep, lib, reference=ref, **kw)
    motion = np.abs(slow.q_des - slow.q_des[0]).max()
    assert motion > 0.5
    # through every knot: the largest error over the whole run, knots included (the RK4
    # error at h = 1e-3 is 1.9e-9 on the 5R, 1.2e-10 at 5e-4: h^4)
    assert np.abs(slow.error).max() < 1e-9
    assert np.abs(fast.error).max() < 1e-9
    assert np.abs(fast.x - slow.x).max() < 1e-10
    assert np.abs(fast.tau - slow.tau).max() < 1e-10 * np.abs(slow.tau).max()
    knots = np.round(np.array(times) / 5e-4).astype(int)
    assert np.abs(slow.q_des[knots] - np.array(points)).max() < 1e-15


def test_fit_duration_on_the_2r(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A 20 N m torque limit: the fitted duration's peak torque is 20 N m within 1 %, and
    the run at that duration keeps it."""
    text = (ROBOTS_DIR / "2r_mixed.yaml").read_text()
    text = text.replace("    elastic: false\n", "    elastic: false\n    limits: {torque: 20}\n")
    text = text.replace("    stiffness: 1000\n", "    stiffness: 1000\n    limits: {torque: 20}\n")
    path = tmp_path / "arm.yaml"
    path.write_text(text)
    args = ["simulate", str(path), "--out", str(tmp_path / "gen"), "--start", "matched", "--json"]
    # the description's 10 s move is far below the limit; a 1 s move is refused up front
    assert main([*args, "--fit-duration", "--plot", str(tmp_path / "fig")]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert str(tmp_path / "fig" / "reference.png") in summary["figures"]
    assert (tmp_path / "fig" / "reference.png").stat().st_size > 10_000
    ref = summary["reference"]
    assert 1.5 < ref["duration"] < 3.0 and ref["fitted_scale"] == pytest.approx(
        ref["duration"] / 10.0)  # fmt: skip
    demanded = max(ref["peaks"]["torque"])
    run_peak = max(summary["peak_abs_torque"])
    assert 0.99 * 20 <= demanded <= 20 and 0.99 * 20 <= run_peak <= 20
    assert run_peak == pytest.approx(demanded, rel=1e-6)  # the matched run follows the plan
    fast = text.replace("  duration: 10", "  duration: 1")
    path.write_text(fast)
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "demands |torque| =" in err[0] and "limit 20 N m" in err[0]
    assert main([*args, "--limits", "warn", "--t-final", "1.5"]) == 0
    assert "warning" in capsys.readouterr().err
    # nothing to fit to: one line, exit 2
    assert main(["simulate", str(ROBOTS_DIR / "2r_mixed.yaml"), "--fit-duration", "--out",
                 str(tmp_path / "gen")]) == 2  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no velocity, acceleration, torque or deflection limit" in err[0]


def _seven(tmp_path: Path, duration: float) -> Path:
    data = planar_data("EEEEEEE", seed=7)
    for joint in data["joints"]:
        joint["limits"] = {"torque": 300.0}
    data["controller"] = {"poles": -20}
    data["simulation"] = {"step": 1e-3, "t_final": duration + 2}
    data["trajectory"] = {"start": [0.0] * 7, "goal": [0.3] * 7, "duration": duration}
    path = tmp_path / "seven.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.long  # the 7-joint arm: make test-long
def test_seven_joint_all_elastic_arm(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """L = 16, P = 84: a 4 s move of 0.3 rad reaches its goal (the monomial reference stopped
    0.0157 rad short); a 1 s move asks for torques beyond the limits and is refused up front."""
    prep = prepare(_seven(tmp_path, 4.0))
    assert prep.controller.chain_length == 16 and prep.controller.layout.dim == 84
    x0, xi0 = matched_state(prep.controller, prep.reference)
    run = simulate_reference(prep.controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                             step=1e-3, t_final=4.5)  # fmt: skip
    assert np.all(np.isfinite(run.x))
    assert np.abs(run.error[-1]).max() < 1e-9  # half a second after the move ends
    assert np.abs(run.error).max() < 2e-6  # during the move (measured 5e-7; docs/controller.md)
    fast = _seven(tmp_path, 1.0)
    assert main(["simulate", str(fast), "--out", str(tmp_path / "gen")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "demands |torque| =" in err[0] and "limit 300 N m" in err[0]
    assert not (tmp_path / "gen").exists()  # refused before any code generation
