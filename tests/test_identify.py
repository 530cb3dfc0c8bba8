"""Identification from a log: the 2R's parameters from a simulated real loop.

The plant is not the description (the issue's errors: stiffness -20 %, rotors +10 %, links
+10 %, a tip payload of 10 % of the links' mass, motor viscous and Coulomb friction, spring
damping); the log is what ``simulate --scenario ... --log`` writes (20-bit link and 17-bit
motor encoders at 1 kHz), read back from its CSV file; the truth is the plant's own
parameters reduced to the base ones.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.control.prepare import prepare
from mixedctl.identify.jets import IdentificationError, motion_from_log
from mixedctl.identify.least_squares import estimate_base
from mixedctl.model.base_parameters import base_parameters
from mixedctl.model.regressor import build_regressor, plant_parameters
from mixedctl.sampled.inputs import link_source
from mixedctl.sampled.inputs import plant_parameters as loop_parameters
from mixedctl.sampled.layout import LinkSource
from mixedctl.sampled.log import log_columns, log_csv, log_from_readings, read_log
from mixedctl.sampled.scenario import load_scenario
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.scenario_run import run_scenario, scenario_inputs

ROOT = Path(__file__).resolve().parent.parent


def _excitation(tmp: Path) -> Path:
    """The 2R through waypoints over both joints' ranges in 15 s."""
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    data["trajectory"] = {
        "waypoints": [[0, 0], [1.2, -0.8], [-0.6, 1.1], [0.9, 0.4], [-1.0, -0.9], [0.3, 1.3],
                      [0, 0]],
        "times": [0, 2.5, 5, 7.5, 10, 12.5, 15],
    }  # fmt: skip
    data["simulation"].update(t_final=15, initial_q=[0, 0])
    path = tmp / "2r_excite.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _scenario(tmp: Path) -> Path:
    data = yaml.safe_load((ROOT / "scenarios" / "1khz_encoders.yaml").read_text())
    data.update(controllers=["inverse"], t_final=15)
    data["mismatch"] = {
        "link_mass": 0.1,
        "link_inertia": 0.1,
        "stiffness": -0.2,
        "rotor_inertia": 0.1,
        "payload": {"mass": 1.5, "com": [0.05, 0.02, 0]},
    }
    data["friction"] = {"viscous": 0.3, "coulomb": 0.1, "spring_damping": 1.0}  # fmt: skip
    path = tmp / "perturbed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.fixture(scope="module")
def logged(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    tmp = tmp_path_factory.mktemp("identify")
    robot_path = _excitation(tmp)
    prep = prepare(robot_path)
    robot, _ = compiled_robot(prep, out_root=tmp / "gen", stem="2r_excite")
    scenario = load_scenario(_scenario(tmp), n_joints=2)
    run = run_scenario(prep, robot, scenario)["inverse"]
    assert run.readings is not None
    log = log_from_readings(prep.desc, link_source(scenario), period=scenario.period,
                            readings=run.readings, tau=run.tau)  # fmt: skip
    path = tmp / "excite.csv"
    path.write_bytes(log_csv(log))
    p_true = scenario_inputs(prep, robot, scenario).p
    return {"desc": prep.desc, "path": path, "p": p_true, "robot": robot_path, "gen": tmp / "gen",
            "scenario": _scenario(tmp)}  # fmt: skip


def test_the_2r_is_identified_from_its_log(logged: dict[str, Any]) -> None:
    desc = logged["desc"]
    log = read_log(logged["path"], desc, rate=1000.0)
    reg = build_regressor(desc)
    base = base_parameters(desc, reg)
    estimate = estimate_base(reg, base, motion_from_log(log, desc, source="log"), source="log")
    truth = base.of(plant_parameters(desc, logged["p"]))
    relative = dict(zip(estimate.names, np.abs(estimate.value - truth) / np.abs(truth),
                        strict=True))  # fmt: skip
    # the bounds (the measured errors: docs/identification.md)
    assert relative["elbow.stiffness"] < 0.01
    assert relative["elbow.rotor_inertia"] < 0.02
    assert relative["elbow.viscous"] < 0.1 and relative["shoulder.viscous"] < 0.1
    assert relative["elbow.spring_damping"] < 0.05
    assert max(relative.values()) < 0.02  # the worst: elbow.hy (the payload's m c_y)
    sigmas = np.abs(estimate.value - truth) / estimate.std
    assert sigmas.max() < 3  # every base parameter within 3 of its standard deviations
    assert estimate.condition < 100


def test_a_log_without_link_positions_is_refused(logged: dict[str, Any], tmp_path: Path) -> None:
    desc = logged["desc"]
    log = read_log(logged["path"], desc)
    columns = log_columns(desc, LinkSource.MOTOR)
    keep = [log.columns.index(c) for c in columns]
    path = tmp_path / "motor.csv"
    rows = [",".join(repr(float(v)) for v in row) for row in log.values[:2000, keep]]
    path.write_text(",".join(columns) + "\n" + "\n".join(rows) + "\n")
    motor_only = read_log(path, desc)
    with pytest.raises(IdentificationError, match="column q_elbow: identification needs"):
        motion_from_log(motor_only, desc, source=str(path))


def test_identify_writes_a_description_that_builds(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "identified.yaml"
    code = main(["identify", str(logged["robot"]), "--log", str(logged["path"]), "--out",
                 str(out), "--json"])  # fmt: skip
    report = json.loads(capsys.readouterr().out)
    assert code == 0 and report["description"] == str(out)
    assert report["condition"] < 100 and report["consistent_distance"] < 3
    assert max(report["validation"]["relative"]) < 0.05
    assert "shoulder.m" in report["unidentifiable"]
    assert abs(report["spring_damping"]["elbow"] - 1.0) < 0.05
    identified = prepare(out)  # the controller builds from it
    elbow = identified.desc.joints[1]
    assert abs(elbow.stiffness - 800.0) < 8.0  # the plant's 1000 (1 - 0.2), within 1 %
    assert abs(elbow.motor.rotor_inertia - 0.55) < 0.011  # 0.5 (1 + 0.1), within 2 %
    for joint in identified.desc.joints:  # the scenario's 0.3 N m s/rad
        assert joint.friction is not None and abs(joint.friction.viscous - 0.3) < 0.03


def test_identify_refuses_bad_input_in_one_line(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "never.yaml"
    robot, log = str(logged["robot"]), str(logged["path"])
    for args, message in [
        (["--holdout", "0.7"], "--holdout: must lie between 0 and 0.5"),
        (["--cutoff", "300"], "four times it must lie below the log's Nyquist frequency"),
    ]:
        assert main(["identify", robot, "--log", log, "--out", str(out), *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], err
    other = str(ROBOTS_DIR / "3r_elbow.yaml")
    assert main(["identify", other, "--log", log, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{log}: column" in err[0], err
    assert main(["identify", robot, "--log", log, "--out", str(out), "--rate", "500"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "period 0.001 s, the loop's rate is 500 Hz" in err[0], err
    assert not out.exists()


def _edited_log(source: Path, path: Path, still: list[str]) -> Path:
    """The log with the columns ``still`` held at their first value (those joints never move)."""
    lines = source.read_text().splitlines()
    header = lines[0].split(",")
    first = lines[1].split(",")
    keep = [header.index(c) for c in still]
    rows = []
    for line in lines[1:]:
        cells = line.split(",")
        for k in keep:
            cells[k] = first[k]
        rows.append(",".join(cells))
    path.write_text("\n".join([lines[0], *rows]) + "\n")
    return path


def test_identify_names_what_a_log_cannot_identify(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "never.yaml"
    robot, source = str(logged["robot"]), logged["path"]
    still = _edited_log(source, tmp_path / "still.csv",
                        ["q_shoulder", "q_elbow", "theta_elbow"])  # fmt: skip
    elbow = _edited_log(source, tmp_path / "elbow.csv", ["q_elbow"])
    huge = tmp_path / "huge.csv"
    with huge.open("wb") as f:  # 10 GB, sparse: refused by its size before any read
        f.truncate(10 * 2**30)
    for path, message in [
        (still, "the motion never excites"),
        (elbow, "the motion cannot tell"),
        (huge, f"{huge}: size: 10737418240 bytes"),
    ]:
        assert main(["identify", robot, "--log", str(path), "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0] and str(path) in err[0], err
        assert "elbow" in err[0] or path == huge, err  # the parameters named
    assert not out.exists()


def _peak(capsys: pytest.CaptureFixture[str], robot: Path, scenario: Path, out: Path) -> Any:
    """The recommended controller's peak error per joint [rad] of ``simulate --scenario``."""
    assert main(["simulate", str(robot), "--scenario", str(scenario), "--out", str(out),
                 "--json"]) == 0  # fmt: skip
    report = json.loads(capsys.readouterr().out)
    return np.array(report["results"][0]["peak_error"])


def test_the_identified_controller_tracks_as_the_true_ones(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Identified, rebuilt, rerun: the loop closed on the true plant (docs/identification.md).

    The true plant is a description of its own (the log's plant's parameters written into
    the shipped 2R's file); three controllers run on it in the 1 kHz encoder loop along the
    shipped reference: built from the true parameters, from the identified ones, and from the
    nominal description.
    """
    from mixedctl.identify.writeback import identified_yaml
    from mixedctl.model.regressor import parameter_names

    shipped = ROBOTS_DIR / "2r_mixed.yaml"
    desc = prepare(shipped).desc
    true = tmp_path / "true.yaml"
    pi = plant_parameters(desc, logged["p"])
    true.write_bytes(identified_yaml(shipped, desc, pi, parameter_names(desc)))
    identified = tmp_path / "identified.yaml"
    assert main(["identify", str(shipped), "--log", str(logged["path"]), "--out",
                 str(identified), "--json"]) == 0  # fmt: skip
    capsys.readouterr()
    data = yaml.safe_load((ROOT / "scenarios" / "1khz_encoders.yaml").read_text())
    data.update(controllers=["inverse"], start="reference")
    data["friction"] = {"spring_damping": 1.0}  # no key in a description: the plant's only
    own = tmp_path / "own.yaml"
    own.write_text(yaml.safe_dump(data))
    on_true = tmp_path / "on_true.yaml"
    on_true.write_text(yaml.safe_dump({**data, "plant": "true.yaml"}))
    out = tmp_path / "gen"
    best = _peak(capsys, true, own, out)
    rebuilt = _peak(capsys, identified, on_true, out)
    nominal = _peak(capsys, shipped, on_true, out)
    assert np.all(rebuilt <= 1.2 * best), (rebuilt, best)  # the bound
    assert np.all(nominal > 2.0 * best), (nominal, best)  # what identification removed


@pytest.mark.long  # MuJoCo's own loop over the 15 s log: about 15 s on a worker
def test_the_2r_is_identified_from_a_mujoco_log(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The same excitation and plant on a plant the project did not write: ``mujoco --log``.

    MuJoCo holds the 2R exactly (docs/mujoco.md) but not the smoothed Coulomb friction, which
    its scenario leaves out.
    """
    data = yaml.safe_load(logged["scenario"].read_text())
    data["friction"].pop("coulomb")
    scenario = tmp_path / "no_coulomb.yaml"
    scenario.write_text(yaml.safe_dump(data))
    log = tmp_path / "mujoco.csv"
    assert main(["mujoco", str(logged["robot"]), "--scenario", str(scenario), "--log", str(log),
                 "--out", str(logged["gen"]), "--json"]) == 0  # fmt: skip
    capsys.readouterr()
    desc = logged["desc"]
    reg = build_regressor(desc)
    base = base_parameters(desc, reg)
    loop = load_scenario(scenario, n_joints=2)
    truth = base.of(plant_parameters(desc, loop_parameters(loop, desc)))
    motion = motion_from_log(read_log(log, desc, rate=1000.0), desc, source=str(log))
    estimate = estimate_base(reg, base, motion, source=str(log))
    error = np.abs(estimate.value - truth)
    relative = {k: e / abs(t) for k, e, t in zip(estimate.names, error, truth, strict=True) if t}
    assert relative["elbow.stiffness"] < 0.01 and relative["elbow.rotor_inertia"] < 0.02
    assert relative["elbow.viscous"] < 0.1 and relative["shoulder.viscous"] < 0.1
    assert np.max(error / estimate.std) < 3.0  # measured: within 1 of the deviations


def test_a_torque_sensed_log_identifies_the_drives_and_names_its_weak_spring(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The same excitation and plant with ``scenarios/1khz_torque_sensors.yaml``'s sensors.

    No link encoder: the elbow's link position is ``theta - tau_J / K`` with ``K`` identified
    (``identify/sensed.py``). The drives' parameters come out as with link encoders; on this
    horizontal arm ``K`` reaches the equations only through the spring's own acceleration,
    which the sensor's noise swamps, so the report names it weak (docs/identification.md).
    """
    data = yaml.safe_load((ROOT / "scenarios" / "1khz_torque_sensors.yaml").read_text())
    perturbed = yaml.safe_load(logged["scenario"].read_text())
    data.update({k: perturbed[k] for k in ("mismatch", "friction", "t_final", "controllers")})
    scenario = tmp_path / "sensed.yaml"
    scenario.write_text(yaml.safe_dump(data))
    log = tmp_path / "sensed.csv"
    assert main(["simulate", str(logged["robot"]), "--scenario", str(scenario), "--log",
                 str(log), "--out", str(logged["gen"]), "--json"]) == 0  # fmt: skip
    capsys.readouterr()
    assert main(["identify", str(logged["robot"]), "--log", str(log), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    desc = logged["desc"]
    base = base_parameters(desc, build_regressor(desc))
    truth = dict(zip([base.describe(k) for k in range(base.rank)],
                     base.of(plant_parameters(desc, logged["p"])), strict=True))  # fmt: skip
    got = {row["name"]: row for row in report["base"]}
    assert abs(got["elbow.rotor_inertia"]["value"] / truth["elbow.rotor_inertia"] - 1) < 0.02
    for name in ("shoulder.viscous", "elbow.viscous"):
        assert abs(got[name]["value"] / truth[name] - 1) < 0.1
    assert "elbow.stiffness" in report["weak"]
    assert "elbow.rotor_inertia" not in report["weak"]


def _bag(log_path: Path, desc: Any, path: Path, *, storage: str, repeat: int = -1) -> None:
    """The CSV log as a rosbag2 of JointState messages, written by rosbags itself (the
    motors' message of row ``repeat`` written twice)."""
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    joint_state = store.types["sensor_msgs/msg/JointState"]
    header, time = store.types["std_msgs/msg/Header"], store.types["builtin_interfaces/msg/Time"]
    log = read_log(log_path, desc)
    plugin = {"sqlite3": StoragePlugin.SQLITE3, "mcap": StoragePlugin.MCAP}[storage]
    with Writer(path, version=9, storage_plugin=plugin) as writer:
        links = writer.add_connection("/joint_states", joint_state.__msgtype__, typestore=store)
        motors = writer.add_connection("/motor_states", joint_state.__msgtype__, typestore=store)
        for k in range(log.t.size):
            stamp = 1_767_225_600 * 10**9 + k * 1_000_000  # a drive's clock, 1 ms apart
            head = header(stamp=time(sec=stamp // 10**9, nanosec=stamp % 10**9), frame_id="")
            empty = np.zeros(0)
            for connection, names, position, effort in [
                (links, ["shoulder", "elbow"], ["q_shoulder", "q_elbow"], []),
                (motors, ["shoulder_motor", "elbow_motor"], ["q_shoulder", "theta_elbow"],
                 ["tau_shoulder", "tau_elbow"]),
            ]:  # fmt: skip
                message = joint_state(
                    header=head, name=names, velocity=empty,
                    position=np.array([log.column(c)[k] for c in position]),
                    effort=np.array([log.column(c)[k] for c in effort]),
                )  # fmt: skip
                for _ in range(2 if k == repeat and connection is motors else 1):
                    raw = store.serialize_cdr(message, message.__msgtype__)
                    writer.write(connection, stamp, raw)


TOPICS = """\
q: {topic: /joint_states, field: position}
theta: {topic: /motor_states, field: position}
tau: {topic: /motor_states, field: effort}
names: {shoulder_motor: shoulder, elbow_motor: elbow}
"""


@pytest.mark.parametrize("storage", ["sqlite3", "mcap"])
def test_a_rosbag2_log_identifies_as_its_csv(
    logged: dict[str, Any], storage: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The same log as a ROS 2 bag (read through rosbags and a topic mapping): the same
    columns, values and estimates."""
    from mixedctl.sampled.rosbag_log import read_bag

    desc, csv = logged["desc"], logged["path"]
    bag = tmp_path / "run_bag"
    _bag(csv, desc, bag, storage=storage)
    topics = tmp_path / "topics.yaml"
    topics.write_text(TOPICS)
    from_bag, from_csv = read_bag(bag, desc, topics=topics, rate=1000.0), read_log(csv, desc)
    assert from_bag.columns == from_csv.columns
    assert np.abs(from_bag.values - from_csv.values).max() < 1e-12
    if storage != "sqlite3":
        return  # the same columns and values: the same estimates (the command's run once)
    reports = []
    for args in (["--log", str(bag), "--topics", str(topics)], ["--log", str(csv)]):
        assert main(["identify", str(logged["robot"]), *args, "--json"]) == 0
        reports.append(json.loads(capsys.readouterr().out))
    bag_values, csv_values = ([b["value"] for b in r["base"]] for r in reports)
    assert np.allclose(bag_values, csv_values, rtol=1e-9, atol=0)


def test_a_bad_rosbag2_log_is_one_line(
    logged: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bag = tmp_path / "run_bag"
    _bag(logged["path"], logged["desc"], bag, storage="sqlite3")
    robot = str(logged["robot"])
    cases = [
        (TOPICS, [], f"--log {bag}: a rosbag2 log needs --topics"),
        (TOPICS.replace("/motor_states, field: effort", "/drive_torques, field: effort"),
         ["--topics"], "topic /drive_torques: not in the bag"),
        (TOPICS.replace("names: {shoulder_motor: shoulder, elbow_motor: elbow}\n", ""),
         ["--topics"], "joint 'shoulder_motor' is not the description's"),
        (TOPICS.replace("field: position}", "field: angle}", 1), ["--topics"],
         "q.field: must be one of position, velocity, effort"),
    ]  # fmt: skip
    for k, (text, extra, message) in enumerate(cases):
        topics = tmp_path / f"topics{k}.yaml"
        topics.write_text(text)
        args = ["identify", robot, "--log", str(bag), *(a for e in extra for a in (e, str(topics)))]
        assert main(args) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], err
    # a message logged twice in one period: refused, not one of them silently kept
    repeated = tmp_path / "repeated_bag"
    _bag(logged["path"], logged["desc"], repeated, storage="sqlite3", repeat=7)
    topics = tmp_path / "topics.yaml"
    topics.write_text(TOPICS)
    assert main(["identify", robot, "--log", str(repeated), "--topics", str(topics)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "stamp 1767225600.007000000 s: theta_elbow twice" in err[0], err
