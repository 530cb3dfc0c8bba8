"""The real loop as arms sense it: torque sensors, the inverse and passivity
controllers, the recommended default.

The inverse controller's gains are checked against the closed loop of the model's own graphs
(characteristic polynomial of the linearized loop on a one-joint arm, where the model is
linear), the passivity controller's against the analytic two-mass loop with the motor made
lighter; every new scenario key changes the run as physics says (a loop that ignored it fails).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, ROOT, Build, assert_one_line_error

from mixedctl.cli import main
from mixedctl.control.inversion import INTEGRAL_RATIO
from mixedctl.control.prepare import Prepared, prepare
from mixedctl.sampled.kinds import build_kind, kind_gains
from mixedctl.sampled.scenario import load_scenario, parse_scenario
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.scenario_run import metrics, run_scenario

PAYLOAD_2R = {"mass": 1.5, "com": [0.5, 0.0, 0.0]}  # 10 % of the links' mass, at the tip
IDEAL_TORQUE = {"link_position": "torque",
                "torque_sensors": {"resolution": 0, "noise": 0}}  # fmt: skip


def _one_joint(tmp_path: Path, *, elastic: bool) -> Prepared:
    """A horizontal one-link arm: its model is linear (constant inertia, no gravity)."""
    joint: dict[str, Any] = {
        "name": "j", "type": "revolute", "elastic": elastic, "length": 0.5,
        "link": {"mass": 2.0, "com": [0.25, 0.0], "inertia": 0.05},
        "motor": {"rotor_inertia": 0.1, "gear_ratio": 1},
    }  # fmt: skip
    if elastic:
        joint["stiffness"] = 500.0
    desc = {"name": "one", "kinematics": "planar", "gravity": [0, 0, 0], "model": "complete",
            "joints": [joint], "controller": {"poles": -10},
            "simulation": {"step": 1e-3, "t_final": 1, "initial_q": [0]},
            "trajectory": {"start": [0], "goal": [0.5], "duration": 2}}  # fmt: skip
    path = tmp_path / f"one_{int(elastic)}.yaml"
    path.write_text(yaml.safe_dump(desc))
    return prepare(path)


def _closed_loop_polynomial(prep: Prepared, name: str) -> np.ndarray:
    """Characteristic polynomial of the plant with controller ``name``, linearized at rest."""
    c = prep.controller
    kind = build_kind(name, c)
    model = c.model
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    xi = ca.SX.sym("xi", kind.xi_dim)
    ref = np.zeros((model.desc.n_joints, kind.chain_length + 1))
    gains = kind_gains(name, kind.chain_length, c, prep.poles, q0=np.zeros(1))
    tau, xi_dot = kind.f(x, xi, ref, gains)
    big = ca.vertcat(x, xi)
    rate = ca.vertcat(model.f_x_dot(x, tau), xi_dot)
    a = np.asarray(ca.Function("a", [big], [ca.jacobian(rate, big)])(np.zeros(big.numel())))
    return np.real(np.poly(np.linalg.eigvals(a)))


@pytest.mark.parametrize("elastic", [True, False])
def test_inverse_gains_place_the_designed_poles(tmp_path: Path, elastic: bool) -> None:
    """(p, p, 3p) for the rigid mode and integral, the spring mode at its own frequency with
    damping 0.7: the linearized closed loop of the model's graphs has exactly these poles."""
    prep = _one_joint(tmp_path, elastic=elastic)
    p = -10.0
    poles: list[complex] = [p, p, INTEGRAL_RATIO * p]
    if elastic:
        m, b, k = 0.05 + 2.0 * 0.25**2, 0.1, 500.0  # link about its joint, motor, spring
        w = np.sqrt(k * (1 / m + 1 / b))
        pair = w * np.exp(1j * (np.pi - np.arccos(0.7)))
        poles += [pair, np.conj(pair)]
    expected = np.real(np.poly(poles))
    got = _closed_loop_polynomial(prep, "inverse")
    np.testing.assert_allclose(got, expected, rtol=1e-8)


def test_passivity_loop_is_the_two_mass_loop_with_a_lighter_motor(tmp_path: Path) -> None:
    """Torque feedback with r = B / B_theta: the loop is the motor-PD loop of a motor of
    inertia B / r, as the analytic two-mass model gives it."""
    prep = _one_joint(tmp_path, elastic=True)
    gains = kind_gains("passivity", 2, prep.controller, prep.poles, q0=np.zeros(1))
    kp, kd, r = gains[0]
    m, b, k = 0.05 + 2.0 * 0.25**2, 0.1, 500.0
    assert r > 1.0
    # m qdd = K (th - q);  (B / r) thdd = -K (th - q) - Kp th - Kd thd  (about rest)
    a = np.zeros((4, 4))
    a[0, 2] = a[1, 3] = 1.0
    a[2, 0], a[2, 1] = -k / m, k / m
    a[3, 0], a[3, 1], a[3, 3] = k * r / b, -(k + kp) * r / b, -kd * r / b
    np.testing.assert_allclose(_closed_loop_polynomial(prep, "passivity"),
                               np.real(np.poly(np.linalg.eigvals(a))), rtol=1e-9)  # fmt: skip


@pytest.fixture(scope="module")
def arm(shipped: Build) -> tuple[Prepared, CompiledRobot]:
    return shipped("2r_mixed")


def _peak(arm: tuple[Prepared, CompiledRobot], data: dict[str, Any]) -> dict[str, Any]:
    prep, robot = arm
    sc = parse_scenario(data, "t.yaml", n_joints=2)
    return {name: metrics(run) for name, run in run_scenario(prep, robot, sc).items()}


def test_torque_sensor_offset_shifts_the_link_by_offset_over_k(
    arm: tuple[Prepared, CompiledRobot],
) -> None:
    """A bias b on the elbow's torque sensor: the loop believes q = theta - (tau_J + b) / K,
    and its integral puts the believed link on the reference, so the true elbow settles
    b / K off (K = 1000 N m/rad): e = q_d - q = -b / K."""
    prep, robot = arm
    data = IDEAL_TORQUE | {"torque_sensors": {"resolution": 0, "noise": 0, "offset": [0, 0.5]},
                           "start": "reference", "t_final": 14.0,
                           "controllers": ["inverse"]}  # fmt: skip
    run = run_scenario(prep, robot, parse_scenario(data, "t.yaml", n_joints=2))["inverse"]
    e = run.error[-1]
    assert abs(e[1] - (-0.5 / 1000.0)) <= 0.005 * 0.5 / 1000.0, e
    assert abs(e[0]) < 1e-6


def test_ideal_torque_sensors_are_exact_link_encoders(arm: tuple[Prepared, CompiledRobot]) -> None:
    """theta - K (theta - q) / K is q to rounding; without any link-side sensing (motor) the
    loop cannot see the deflection and the elbow is off by about it."""
    common = {"start": "reference", "t_final": 3.0, "controllers": ["inverse"]}
    prep, robot = arm
    runs = {}
    for label, extra in (("encoder", {}), ("torque", IDEAL_TORQUE),
                         ("motor", {"link_position": "motor"})):  # fmt: skip
        sc = parse_scenario(common | extra, "t.yaml", n_joints=2)
        runs[label] = run_scenario(prep, robot, sc)["inverse"]
    assert np.abs(runs["torque"].x - runs["encoder"].x).max() < 1e-10
    assert not np.array_equal(runs["torque"].x, runs["encoder"].x)  # the sensor path ran
    deflection = np.abs(runs["motor"].deflection).max()
    assert (
        np.abs(runs["motor"].error).max()
        > 0.3 * deflection
        > 100 * np.abs(runs["encoder"].error).max()
    )


@pytest.mark.parametrize("key", ["resolution", "noise", "bandwidth"])
def test_each_torque_sensor_setting_changes_the_run(
    arm: tuple[Prepared, CompiledRobot], key: str
) -> None:
    value = {"resolution": 0.05, "noise": 0.02, "bandwidth": 30}[key]
    base = IDEAL_TORQUE | {"start": "reference", "t_final": 1.0, "controllers": ["inverse"]}
    sensors = IDEAL_TORQUE["torque_sensors"] | {key: value}
    a, b = (_peak(arm, base)["inverse"],
            _peak(arm, base | {"torque_sensors": sensors})["inverse"])  # fmt: skip
    assert b.peak_error != a.peak_error
    assert max(b.peak_error) > max(a.peak_error)  # a worse sensor tracks worse


@pytest.mark.parametrize("sensors", ["1khz_encoders.yaml", "1khz_torque_sensors.yaml"])
@pytest.mark.parametrize("payload", [0.0, 1.5, 3.0])
def test_recommended_beats_the_best_baseline_by_half_on_the_2r(
    arm: tuple[Prepared, CompiledRobot], sensors: str, payload: float
) -> None:
    """The real-loop rows of the 2R (docs/real_loop.md): inverse at most half the best of
    rigid, pd and passivity."""
    sc = load_scenario(ROOT / "scenarios" / sensors, n_joints=2)
    data = yaml.safe_load((ROOT / "scenarios" / sensors).read_text())
    data |= {"controllers": ["inverse", "rigid", "pd", "passivity"],
             "mismatch": {"payload": {"mass": payload, "com": [0.5, 0.0, 0.0]}}}  # fmt: skip
    results = _peak(arm, data)
    assert sc.link_position == data.get("link_position", "encoder")
    assert all(m.diverged_at is None for m in results.values())
    best = min(max(results[k].peak_error) for k in ("rigid", "pd", "passivity"))
    assert max(results["inverse"].peak_error) <= 0.5 * best


def test_simulate_names_the_recommended_controller(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    for data, expected in (({"t_final": 0.2, "encoders": {"motor": 2**17}}, "inverse"),
                           ({"t_final": 0.2}, "exact")):  # fmt: skip
        path = tmp_path / "s.yaml"
        path.write_text(yaml.safe_dump(data))
        args = ["simulate", robot, "--scenario", str(path), "--out", str(tmp_path / "gen")]
        assert main(args) == 0
        out = capsys.readouterr().out
        assert f"controller: {expected}, the recommended one" in out
        assert main([*args, "--json"]) == 0
        result = json.loads(capsys.readouterr().out)
        assert result["recommended"] == expected and result["controllers_chosen"] == "recommended"
        assert [r["controller"] for r in result["results"]] == [expected]
    path.write_text(yaml.safe_dump({"t_final": 0.2, "controllers": ["pd"]}))
    assert main(["simulate", robot, "--scenario", str(path), "--out", str(tmp_path / "gen"),
                 "--json"]) == 0  # fmt: skip
    assert json.loads(capsys.readouterr().out)["controllers_chosen"] == "given"


BAD = {
    "torque_sensors: null\nlink_position: torque": "torque_sensors: must be a mapping",
    "torque_sensors: {resolution: -1}\nlink_position: torque":
        "torque_sensors.resolution: must be >= 0",
    "torque_sensors: {noise: -0.1}\nlink_position: torque": "torque_sensors.noise: must be >= 0",
    "torque_sensors: {bandwidth: 600}\nlink_position: torque":
        "torque_sensors.bandwidth: must be below half the rate",
    "torque_sensors: {bandwidth: 0}\nlink_position: torque":
        "torque_sensors.bandwidth: must be > 0",
    "torque_sensors: {offset: [1, 2, 3]}\nlink_position: torque":
        "torque_sensors.offset: must have 2 entries",
    "torque_sensors: {offset: [0.1, 0]}\nlink_position: torque":
        "torque_sensors.offset[0]: joint shoulder is rigid",
    "torque_sensors: {gain: 1}\nlink_position: torque": "torque_sensors.gain: unknown key",
    "link_position: sideways": "link_position: must be one of encoder, torque, motor",
    "link_position: torque": "link_position: torque needs torque_sensors",
    "torque_sensors: {}": "torque_sensors: unused unless link_position is torque",
    "link_position: motor\nencoders: {link: 4096}": "encoders.link: unused with link_position",
    "controllers: [inverse, passivity, fancy]": "controllers[2]: must be one of",
    "estimator: {torque_noise: 0}": "estimator.torque_noise: must be > 0",
    "estimator: {gain: 2}": "estimator.gain: unknown key",
    "estimator: 5": "estimator: must be a mapping",
    "estimator: {}\nvelocity: {filter_hz: 100}": "velocity: unused with estimator",
}  # fmt: skip


@pytest.mark.parametrize("text", sorted(BAD))
def test_bad_sensing_input(text: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("rate: 1000\n" + text + "\n")
    args = ["simulate", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
            "--out", str(tmp_path / "gen")]  # fmt: skip
    assert_one_line_error(capsys, args, path=path, message=BAD[text], out_dir=tmp_path / "gen")


# --- the estimator -------------------------------------------------------------------------


def test_estimator_error_follows_its_linear_error_dynamics(tmp_path: Path) -> None:
    """On the one-joint elastic arm (a linear model) the generated filter step's error obeys
    e_k = (I - L C) Phi e_(k-1) with Phi = expm(A T): the C step against the analytic map,
    under an arbitrary torque sequence; and L is the Kalman gain (Riccati residual 0)."""
    from mixedctl.control.estimator import kalman_gain
    from mixedctl.model.parametric import parameter_vector
    from mixedctl.sim.sensing import estimator_step

    prep = _one_joint(tmp_path, elastic=True)
    robot, _ = compiled_robot(prep, out_root=tmp_path / "gen", stem="one")
    period, n_sub = 1e-3, 10
    design = kalman_gain(prep.controller.model, q0=np.zeros(1), period=period, torque_noise=1.0,
                         channel_variance=np.array([1e-10, 2e-10]))  # fmt: skip
    p_mat, phi, c = design.covariance, design.phi, np.eye(2, 4)
    r = np.diag(design.r)
    riccati = (phi @ p_mat @ phi.T - phi @ p_mat @ c.T @ np.linalg.inv(c @ p_mat @ c.T + r)
               @ c @ p_mat @ phi.T + design.q)  # fmt: skip
    np.testing.assert_allclose(riccati, p_mat, rtol=0, atol=1e-9 * np.abs(p_mat).max())
    assert np.abs(np.linalg.eigvals(design.error_dynamics)).max() < 1.0
    p_est = parameter_vector(prep.desc)
    rng = np.random.default_rng(5)
    x = np.zeros(4)
    x_hat = np.array([1e-3, -2e-3, 0.05, -0.1])  # a wrong start
    plant = prep.controller.model.f_x_dot
    e0 = x_hat - x
    for k in range(1, 41):
        tau = rng.uniform(-2.0, 2.0, 1)
        h = period / n_sub
        for _ in range(n_sub):  # the true plant: RK4 of the model's graph
            k1 = np.asarray(plant(x, tau)).ravel()
            k2 = np.asarray(plant(x + h / 2 * k1, tau)).ravel()
            k3 = np.asarray(plant(x + h / 2 * k2, tau)).ravel()
            k4 = np.asarray(plant(x + h * k3, tau)).ravel()
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x_hat = estimator_step(robot, x_hat=x_hat, y=x[:2], tau=tau, gain=design.gain,
                               p_est=p_est, period=period, n_sub=n_sub)  # fmt: skip
        predicted = np.linalg.matrix_power(design.error_dynamics, k) @ e0
        np.testing.assert_allclose(x_hat - x, predicted, rtol=0,
                                   atol=1e-9 * np.abs(e0).max() + 1e-14)  # fmt: skip


def test_estimator_fed_exact_controller_converges_to_its_ideal_run(
    arm: tuple[Prepared, CompiledRobot],
) -> None:
    """Exact sensors, the model as plant, the paper's initial error, and a plant that starts
    moving while the filter assumes rest: the estimate-fed exact run joins the run on the
    true state. The filter's own error dies in a few periods; the closed loop then forgets
    the push it got at its poles (-12, four times): within 1e-8 rad from 1.7 s on, 1e-12
    from 2.5 s. From the start at rest the filter starts on the true state: 1e-12 throughout."""
    from mixedctl.control.prepare import initial_q
    from mixedctl.sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
    from mixedctl.sim.sampled import run_compiled
    from mixedctl.sim.sensing import estimator_gain
    from mixedctl.sim.simulate import at_rest_state

    prep, robot = arm
    c = prep.controller
    x0, xi0 = at_rest_state(c, initial_q(prep.desc, prep.reference))
    x0 = x0.copy()
    x0[3:] = [0.02, -0.03, 0.01]  # the plant moves at the start; the filter starts at rest
    table = prep.reference.table(c.chain_length)
    gains = kind_gains("exact", c.chain_length, c, prep.poles, q0=x0[:2])
    runs = []
    for data in ({"start": "description"}, {"start": "description",
                                            "estimator": {"torque_noise": 1.0}}):  # fmt: skip
        sc = parse_scenario(data, "t.yaml", n_joints=2)
        gain = None if sc.estimator is None else estimator_gain(sc, c.model, q0=x0[:2])
        loop = LoopInputs(kind=0, xi0=xi0, sc=scenario_numbers(sc, prep.desc, gain=gain),
                          table=table, gains=gains, n_periods=3000)  # fmt: skip
        x, _, done = run_compiled(robot, loop, x0=x0, p=plant_parameters(sc, prep.desc), seed=1,
                                  source="t")  # fmt: skip
        assert done == 3000
        runs.append(x)
    gap = np.abs(runs[1][:, :2] - runs[0][:, :2]).max(axis=1)
    assert gap[:50].max() > 1e-6  # there is a transient to converge from
    assert gap[1700:].max() < 1e-8, gap[1700:].max()
    assert gap[2500:].max() < 1e-12, gap[2500:].max()
    # from the paper's start at rest the filter starts on the true state: no transient at all
    x_rest, _ = at_rest_state(c, initial_q(prep.desc, prep.reference))
    still = []
    for data in ({}, {"estimator": {}}):
        sc = parse_scenario(data, "t.yaml", n_joints=2)
        g = None if sc.estimator is None else estimator_gain(sc, c.model, q0=x_rest[:2])
        loop = LoopInputs(kind=0, xi0=xi0, sc=scenario_numbers(sc, prep.desc, gain=g),
                          table=table, gains=gains, n_periods=1000)  # fmt: skip
        x, _, _ = run_compiled(robot, loop, x0=x_rest, p=plant_parameters(sc, prep.desc), seed=1,
                               source="t")  # fmt: skip
        still.append(x)
    assert np.abs(still[1][:, :2] - still[0][:, :2]).max() < 1e-12


def test_montecarlo_refuses_the_estimator_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The batched loop has no estimator: a clear refusal, not a study without it."""
    path = tmp_path / "mc.yaml"
    path.write_text("t_final: 0.1\nestimator: {}\nmontecarlo: {perturb: {link_mass: "
                    "{normal: 0.01}}}\n")  # fmt: skip
    args = ["montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
            "--samples", "4", "--out", str(tmp_path / "gen")]  # fmt: skip
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "estimator: the Monte Carlo loop has no estimator" in err[0], err
    assert not (tmp_path / "gen").exists()


def test_montecarlo_compares_controllers_on_the_same_samples(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """montecarlo.compare: the rigid row equals a study of the rigid controller itself (same
    plants, same noise), and the text output has one row per controller."""
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    body = {"t_final": 0.5, "noise": {"q": 1e-5, "theta": 1e-5}, "seed": 3,
            "montecarlo": {"perturb": {"payload_mass": {"uniform": [0, 1]}}}}  # fmt: skip
    path = tmp_path / "mc.yaml"
    path.write_text(yaml.safe_dump(body | {"montecarlo": body["montecarlo"]
                                           | {"compare": ["rigid"]}}))  # fmt: skip
    args = ["montecarlo", robot, "--scenario", str(path), "--samples", "12", "--out",
            str(tmp_path / "gen")]  # fmt: skip
    assert main([*args, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["controller"] == "inverse"  # the recommended one: no controllers key
    assert data["controller_chosen"] == "recommended"
    (row,) = data["compare"]
    assert row["controller"] == "rigid" and row["finished"] == 12
    alone = tmp_path / "rigid.yaml"
    alone.write_text(yaml.safe_dump(body | {"controllers": ["rigid"]}))
    assert main(["montecarlo", robot, "--scenario", str(alone), "--samples", "12", "--out",
                 str(tmp_path / "gen"), "--json"]) == 0  # fmt: skip
    rigid = json.loads(capsys.readouterr().out)
    assert row["peak_error_any_joint"] == rigid["statistics"]["peak_error_any_joint"]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "the same samples for every controller" in out
    assert "inverse controller (the recommended one)" in out
    assert any(line.startswith("rigid ") for line in out.splitlines())


@pytest.mark.parametrize(("compare", "message"), [
    ("[fancy]", "montecarlo.compare[0]: must be one of"),
    ("[inverse]", "montecarlo.compare: lists a controller twice"),
    ("rigid", "montecarlo.compare: must be a list"),
])  # fmt: skip
def test_bad_compare_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], compare: str, message: str
) -> None:
    path = tmp_path / "mc.yaml"
    path.write_text(f"t_final: 0.1\nmontecarlo: {{compare: {compare}}}\n")
    args = ["montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
            "--samples", "4", "--out", str(tmp_path / "gen")]  # fmt: skip
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def test_embedded_torque_sensed_loop_on_the_host(tmp_path: Path) -> None:
    """examples/embedded/sensed_loop.c: the Kalman filter and the inverse controller on motor
    encoders and the elbow's torque sensor, against the generated plant: tracks, and equals
    arm2r_sampled_ws run with the same settings bit for bit."""
    import shutil
    import subprocess

    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    example, gen = ROOT / "examples" / "embedded", ROOT / "generated" / "2r_mixed"
    exe = tmp_path / "host_sensed"
    sources = [str(example / "host_sensed.c"), str(example / "sensed_loop.c"),
               str(gen / "arm2r.c")]  # fmt: skip
    cmd = [cc, "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-D_DEFAULT_SOURCE",
           "-O2", f"-I{gen}", f"-I{example}", *sources, "-lm", "-o", str(exe)]  # fmt: skip
    subprocess.run(cmd, check=True, capture_output=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr
    peaks = out.stdout.split("peak |e| = ", 1)[1].split(" rad")[0].split()
    assert max(float(v) for v in peaks) < 1e-4
    assert float(out.stdout.rsplit("arm2r_sampled_ws: ", 1)[1].split()[0]) == 0.0


def test_embedded_sensed_config_is_up_to_date(tmp_path: Path) -> None:
    """The committed sensed_config.h is what sensed_config.py writes from today's project."""
    import importlib.util

    path = ROOT / "examples" / "embedded" / "sensed_config.py"
    spec = importlib.util.spec_from_file_location("sensed_config", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    committed = (ROOT / "examples" / "embedded" / "sensed_config.h").read_text()
    assert module.header() == committed, "run make -C examples/embedded config"


def test_saturated_torque_holds_the_inverse_integral(arm: tuple[Prepared, CompiledRobot]) -> None:
    """From the paper's 15-degree initial error with a 50 N m torque limit: the integral holds
    while a joint saturates (conditional integration), so the arm is never thrown further
    than its start (without the guard: 7 rad on the shoulder) and it settles."""
    data = {"rate": 1000, "t_final": 4.0, "torque_limit": 50, "controllers": ["inverse"]}
    (m,) = _peak(arm, data).values()
    assert m.diverged_at is None and max(m.peak_torque) == 50.0
    assert max(m.peak_error) < 0.3, m.peak_error
    prep, robot = arm
    run = run_scenario(prep, robot, parse_scenario(data, "t.yaml", n_joints=2))["inverse"]
    assert np.abs(run.error[-1]).max() < 1e-4, run.error[-1]
