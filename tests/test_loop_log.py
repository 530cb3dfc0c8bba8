"""The real loop's log (``simulate --scenario ... --log``): what the sensors read, per period.

The readings are the loop's own (the encoders' rounding reproduced from the true states bit
for bit, the torque sensors' within their noise), the torques the ones applied, and recording
them changes no number of the run; ``read_log`` refuses a file that is not a log of the robot
in one line naming the file and the row or column.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR, Build

from mixedctl.cli import main
from mixedctl.sampled.inputs import link_source, position_resolutions
from mixedctl.sampled.layout import LinkSource
from mixedctl.sampled.log import LogError, LoopLog, log_columns, log_csv, read_log
from mixedctl.sampled.scenario import load_scenario
from mixedctl.sim.sampled import run_compiled
from mixedctl.sim.scenario_run import run_scenario, scenario_inputs

ROOT = Path(__file__).resolve().parent.parent
ROBOT = ROBOTS_DIR / "2r_mixed.yaml"
SCENARIOS = {
    LinkSource.ENCODER: ROOT / "scenarios" / "1khz_encoders.yaml",
    LinkSource.TORQUE: ROOT / "scenarios" / "1khz_torque_sensors.yaml",
}


def _log(tmp_path: Path, source: LinkSource, shipped_out: Path, t_final: float = 0.5) -> Path:
    path = tmp_path / f"{source.name.lower()}.csv"
    code = main(["simulate", str(ROBOT), "--scenario", str(SCENARIOS[source]), "--controller",
                 "inverse", "--t-final", str(t_final), "--log", str(path), "--json",
                 "--out", str(shipped_out)])  # fmt: skip
    assert code == 0
    return path


@pytest.mark.parametrize("source", [LinkSource.ENCODER, LinkSource.TORQUE])
def test_the_log_is_what_the_sensors_read(
    source: LinkSource,
    tmp_path: Path,
    shipped: Build,
    shipped_out: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    prep, robot = shipped("2r_mixed")
    desc = prep.desc
    log = read_log(_log(tmp_path, source, shipped_out), desc, rate=1000.0)
    report = json.loads(capsys.readouterr().out)
    assert report["log"]["controller"] == "inverse" and report["log"]["rows"] == 500
    assert log.columns == log_columns(desc, source)
    scenario = load_scenario(SCENARIOS[source], n_joints=desc.n_joints)
    scenario = replace(scenario, t_final=0.5, controllers=("inverse",))
    assert link_source(scenario) == source
    run = run_scenario(prep, robot, scenario)["inverse"]
    k = len(log.values)
    assert np.array_equal(log.t, np.arange(k) * 1e-3)
    for i, joint in enumerate(desc.joints):  # the torques applied, bit for bit
        assert np.array_equal(log.column(f"tau_{joint.name}"), run.tau[:k, i])
    res_q, res_theta = position_resolutions(scenario, desc)
    x = run.x[:k]
    n = desc.n_joints
    for e, i in enumerate(desc.elastic_indices):  # the encoders' rounding of the true state
        name = desc.joints[i].name
        theta = np.floor(x[:, n + e] / res_theta[e] + 0.5) * res_theta[e]
        assert np.array_equal(log.column(f"theta_{name}"), theta)
    for i, joint in enumerate(desc.joints):
        if f"q_{joint.name}" in log.columns:
            q = np.floor(x[:, i] / res_q[i] + 0.5) * res_q[i]
            assert np.array_equal(log.column(f"q_{joint.name}"), q)
    if source == LinkSource.TORQUE:  # the sensor's rounding (0.01 N m) and noise (0.01 N m)
        for e, i in enumerate(desc.elastic_indices):
            name = desc.joints[i].name
            truth = desc.joints[i].stiffness * (x[:, n + e] - x[:, i])
            miss = log.column(f"tauJ_{name}") - truth
            expected = np.hypot(0.01, 0.01 / np.sqrt(12))
            assert abs(miss.mean()) < 4 * expected / np.sqrt(k)
            assert 0.8 * expected < miss.std() < 1.2 * expected


def test_recording_the_readings_changes_no_number(shipped: Build) -> None:
    prep, robot = shipped("2r_mixed")
    scenario = load_scenario(SCENARIOS[LinkSource.TORQUE], n_joints=prep.desc.n_joints)
    scenario = replace(scenario, t_final=0.3)
    inputs = scenario_inputs(prep, robot, scenario)
    for name in scenario.controllers:
        loop = inputs.loop(prep, scenario, name)
        kw = {"x0": inputs.x0, "p": inputs.p, "seed": 7, "source": name}
        x, tau, _ = run_compiled(robot, loop, **kw)  # type: ignore[arg-type]
        read = np.full((loop.n_periods, robot.dims["NREAD"]), np.nan)
        x_r, tau_r, _ = run_compiled(robot, loop, read_out=read, **kw)  # type: ignore[arg-type]
        assert np.array_equal(x, x_r) and np.array_equal(tau, tau_r)
        assert np.isfinite(read[:, : prep.desc.n_joints]).sum() == loop.n_periods  # the rigid q
        with pytest.raises(ValueError, match=r"read_out.*\(300, 4\)"):
            run_compiled(robot, loop, read_out=read[:, :3].copy(), **kw)  # type: ignore[arg-type]


def test_log_option_needs_a_scenario(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["simulate", str(ROBOT), "--log", str(tmp_path / "a.csv"), "--out",
                 str(tmp_path / "gen")])  # fmt: skip
    assert code == 2 and "--log: needs --scenario" in capsys.readouterr().err
    assert not (tmp_path / "gen").exists()


def _bad(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "bad.csv"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("edit", "where"),
    [
        (lambda lines: [lines[0], *lines[1:3], lines[3].replace("0.002,", "nan,", 1)],
         "line 4, column t"),
        (lambda lines: [lines[0], lines[2], lines[1], *lines[3:]], "line 3, column t"),
        (lambda lines: [lines[0].replace(",tau_shoulder", ""), *lines[1:]], "column tau_shoulder"),
        (lambda lines: [lines[0] + ",extra", *lines[1:]], "column extra"),
        (lambda lines: [lines[0].replace("q_shoulder", "q_hip"), *lines[1:]], "column q_hip"),
        (lambda lines: [lines[0], lines[1] + ",1", *lines[2:]], "line 2"),
        (lambda lines: [], "line 1"),
        (lambda lines: lines[:2], "rows"),
    ],
)  # fmt: skip
def test_a_bad_log_is_one_line(edit: object, where: str, tmp_path: Path, shipped: Build) -> None:
    prep, _ = shipped("2r_mixed")
    desc = prep.desc
    n = 5
    values = np.column_stack([np.arange(n) * 1e-3, *(np.full(n, 0.1 * k) for k in range(5))])
    good = log_csv(LoopLog(columns=log_columns(desc, LinkSource.ENCODER)[:6], values=values))
    lines = good.decode().splitlines()
    assert lines[0] == "t,q_shoulder,q_elbow,theta_elbow,tau_shoulder,tau_elbow"
    read_log(_bad(tmp_path, "\n".join(lines) + "\n"), desc)  # the unedited file reads
    path = _bad(tmp_path, "\n".join(edit(lines)) + "\n")  # type: ignore[operator]
    with pytest.raises(LogError) as err:
        read_log(path, desc)
    message = str(err.value)
    assert message.startswith(f"{path}: {where}") and "\n" not in message, message


def test_a_log_at_another_rate_is_refused(tmp_path: Path, shipped: Build) -> None:
    prep, _ = shipped("2r_mixed")
    columns = log_columns(prep.desc, LinkSource.ENCODER)
    rows = [",".join(["0"] * len(columns)), ",".join(["0.002"] + ["0"] * (len(columns) - 1))]
    path = _bad(tmp_path, ",".join(columns) + "\n" + "\n".join(rows) + "\n")
    assert read_log(path, prep.desc, rate=500.0).values.shape == (2, len(columns))
    with pytest.raises(LogError, match=r"column t: period 0\.002 s, the loop's rate is 1000 Hz"):
        read_log(path, prep.desc, rate=1000.0)


def test_mujoco_writes_the_same_log(
    tmp_path: Path, shipped: Build, shipped_out: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``mujoco --log``: the same columns; where MuJoCo holds the 2R exactly, the same
    torques to round-off and the same encoder counts but where a reading sits on a count's
    edge."""
    pytest.importorskip("mujoco", reason="MuJoCo is installed by make install")
    prep, _ = shipped("2r_mixed")
    ours = read_log(_log(tmp_path, LinkSource.TORQUE, shipped_out, t_final=0.3), prep.desc)
    path = tmp_path / "mujoco.csv"
    code = main(["mujoco", str(ROBOT), "--scenario", str(SCENARIOS[LinkSource.TORQUE]),
                 "--controller", "inverse", "--t-final", "0.3", "--log", str(path), "--out",
                 str(shipped_out)])  # fmt: skip
    assert code == 0 and f"wrote {path} (300 periods, inverse)" in capsys.readouterr().out
    theirs = read_log(path, prep.desc, rate=1000.0)
    assert theirs.columns == ours.columns and np.array_equal(theirs.t, ours.t)
    tau = [c for c in ours.columns if c.startswith("tau_")]
    for name in tau:
        scale = np.abs(ours.column(name)).max()
        assert np.abs(theirs.column(name) - ours.column(name)).max() < 1e-9 * scale
    res = position_resolutions(load_scenario(SCENARIOS[LinkSource.TORQUE], n_joints=2), prep.desc)[
        1
    ][0]
    counts = np.rint((theirs.column("theta_elbow") - ours.column("theta_elbow")) / res)
    assert np.abs(counts).max() <= 1 and np.count_nonzero(counts) <= 3


def test_the_log_format_is_specified_once() -> None:
    """docs/logs.md shows the module's own specification."""
    import mixedctl.sampled.log as log_module

    spec = (log_module.__doc__ or "").split("\n\n", 1)[1].rstrip()
    page = (ROOT / "docs" / "logs.md").read_text()
    assert spec in page
    import mixedctl.sampled.rosbag_log as bag_module  # and the bag mapping's

    mapping = (bag_module.__doc__ or "").split("```yaml\n", 1)[1].split("```", 1)[0]
    assert f"```yaml\n{mapping}```" in page
