"""The real loop: sampled control, measurement, model errors, limits, baselines.

The compiled sampled-data loop is held to its Python mirror; the parametric plant to the
description's plant and to plants with the perturbed values baked in; every scenario option
changes the run (a loop that ignored it would fail here), and the physically checkable ones are
checked against an independent expectation.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, ROOT, Build, assert_one_line_error
from scipy.linalg import expm

from mixedctl.cli import main
from mixedctl.control.discrete import update_compensator
from mixedctl.control.loop_controllers import default_pd_gains
from mixedctl.control.prepare import Prepared, initial_q, prepare
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.parametric import build_parametric_plant, parameter_vector
from mixedctl.sampled.inputs import LoopInputs, layout_of, plant_parameters, scenario_numbers
from mixedctl.sampled.kinds import NAMES, build_kind, kind_gains
from mixedctl.sampled.scenario import Scenario, parse_scenario
from mixedctl.sim.rollout import compiled_robot, simulate_compiled
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.sampled import run_compiled, sampled_python
from mixedctl.sim.scenario_run import run_scenario
from mixedctl.sim.sensing import estimator_gain
from mixedctl.sim.simulate import at_rest_state

PAYLOAD_2R = {"mass": 1.5, "com": [0.5, 0.0, 0.0]}  # 10 % of the links' mass, at the tip


@pytest.fixture(scope="module")
def arm(shipped: Build) -> tuple[Prepared, CompiledRobot]:
    prep, robot = shipped("2r_mixed")
    return prep, robot


def scenario(data: dict[str, Any], n: int = 2) -> Scenario:
    return parse_scenario(data, "test.yaml", n_joints=n)


def run(arm: tuple[Prepared, CompiledRobot], data: dict[str, Any], name: str = "exact",
        t_final: float = 0.3) -> Any:  # fmt: skip
    prep, robot = arm
    sc = scenario({"t_final": t_final, "controllers": [name]} | data)
    return run_scenario(prep, robot, sc)[name]


# --- the compiled loop against its Python mirror -------------------------------------------

EVERYTHING = {
    "rate": 1000, "plant_substeps": 3, "delay": 1, "encoders": {"link": 2**16, "motor": 2**12},
    "noise": {"q": 1e-5, "theta": 2e-5, "qd": 1e-3, "thetad": 2e-3}, "torque_limit": 25,
    "friction": {"viscous": 0.1, "coulomb": 0.2, "coulomb_speed": 0.01, "spring_damping": 0.5},
    "mismatch": {"link_mass": 0.1, "link_inertia": -0.05, "stiffness": 0.1,
                 "rotor_inertia": 0.05, "payload": PAYLOAD_2R},
    "seed": 7,
}  # fmt: skip


# the torque sensors in place of the link encoders (rigid joints on their motor encoders)
TORQUE_SENSED = {
    "link_position": "torque", "encoders": {"motor": 2**12},
    "torque_sensors": {"resolution": 0.02, "noise": 0.01, "bandwidth": 300,
                       "offset": [0.0, 0.05]},
}  # fmt: skip
SENSING = [
    *((name, velocity, {}) for name in NAMES for velocity in ("measured", {"filter_hz": 200})),
    *((name, {"filter_hz": 200}, TORQUE_SENSED) for name in NAMES),
    ("inverse", {"filter_hz": 200}, {"link_position": "motor", "encoders": {"motor": 2**12}}),
    # the Kalman filter in place of the velocity estimate
    *((name, None, {"estimator": {"torque_noise": 0.5}}) for name in ("exact", "inverse")),
    ("inverse", None, TORQUE_SENSED | {"estimator": {"torque_noise": 0.5}}),
]


@pytest.mark.parametrize(("name", "velocity", "sensing"), SENSING)
def test_compiled_loop_is_its_python_mirror(
    arm: tuple[Prepared, CompiledRobot], name: str, velocity: Any, sensing: dict[str, Any]
) -> None:
    prep, robot = arm
    c = prep.controller
    sc = scenario(EVERYTHING | ({} if velocity is None else {"velocity": velocity}) | sensing)
    kind = build_kind(name, c)
    q0 = initial_q(prep.desc, prep.reference)
    x0, _ = at_rest_state(c, q0)
    gains = kind_gains(name, kind.chain_length, c, prep.poles, q0=q0)
    table = prep.reference.table(c.chain_length)
    gain = None if sc.estimator is None else estimator_gain(sc, c.model, q0=q0)
    loop = LoopInputs(kind=NAMES.index(name), xi0=np.zeros(kind.xi_dim),
                      sc=scenario_numbers(sc, prep.desc, gain=gain), table=table, gains=gains,
                      n_periods=150)  # fmt: skip
    common = dict(x0=x0, p=plant_parameters(sc, prep.desc), seed=sc.seed)
    x_c, tau_c, done = run_compiled(robot, loop, source="t", **common)
    x_p, tau_p = sampled_python(kind, build_parametric_plant(prep.desc).f_x_dot, loop,
                                desc=prep.desc, **common)  # fmt: skip
    assert done == 150
    assert np.abs(x_c - x_p).max() <= 1e-12 * np.abs(x_p).max()
    assert np.abs(tau_c - tau_p).max() <= 1e-12 * max(1.0, np.abs(tau_p).max())
    assert np.abs(tau_c).max() <= 25.0 + 1e-12


# --- must show: 10 kHz within 1 % of the continuous run ----------------------------------


def test_ten_khz_is_within_one_percent_of_continuous(arm: tuple[Prepared, CompiledRobot]) -> None:
    """The paper's 2R from its initial error: |e(1 s)| of the 10 kHz loop (ZOH torque, exact
    compensator update, plant RK4 at 1e-4 s) against the continuous rollout at 1e-4 s."""
    prep, robot = arm
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    cont = simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=1e-4, t_final=1.0)
    e_cont = np.abs(cont.q_des[-1] - cont.x[-1, :2])
    rel = {}
    for hold in ("midpoint", "plain"):
        r = run(arm, {"rate": 10_000, "plant_substeps": 1, "hold": hold}, t_final=1.0)
        rel[hold] = np.abs(np.abs(r.error[-1]) - e_cont) / e_cont
    assert rel["midpoint"].max() < 0.01, rel
    # the plain hold's O(T) error is an order of magnitude larger (a loop that ignored the
    # hold setting would fail one of the two)
    assert rel["plain"].max() > 0.05, rel


def test_error_grows_as_the_rate_drops(arm: tuple[Prepared, CompiledRobot]) -> None:
    """Started on the reference (the continuous loop tracks exactly): the sampled loop's
    error is the sampling's own, and grows as the rate drops."""
    errs = []
    for rate in (10_000, 1_000, 500):
        r = run(arm, {"rate": rate, "plant_substeps": max(1, 10_000 // rate),
                      "start": "reference"}, t_final=3.0)  # fmt: skip
        assert np.allclose(np.diff(r.t), 1.0 / rate) and r.t[-1] == pytest.approx(3.0)
        errs.append(np.abs(r.error).max())
    assert errs[0] < errs[1] < errs[2], errs


# --- each option changes the run -----------------------------------------------------------

BASE: dict[str, Any] = {"rate": 1000}
OPTIONS: dict[str, dict[str, Any]] = {
    "plant_substeps": {"plant_substeps": 1},
    "compensator": {"compensator": "euler", "rate": 200, "hold": "plain"},
    "hold": {"hold": "plain"},
    "delay": {"delay": 1},
    "encoders.link": {"encoders": {"link": 4096}},
    "encoders.motor": {"encoders": {"motor": 4096}},
    "noise.q": {"noise": {"q": 1e-5}},
    "noise.theta": {"noise": {"theta": 1e-5}},
    "noise.qd": {"noise": {"qd": 1e-3}},
    "noise.thetad": {"noise": {"thetad": 1e-3}},
    "velocity": {"velocity": {"filter_hz": 300}},
    "torque_limit": {"torque_limit": 10},
    "friction.viscous": {"friction": {"viscous": 0.5}},
    "friction.coulomb": {"friction": {"coulomb": 0.5}},
    "friction.coulomb_speed": {"friction": {"coulomb": 0.5, "coulomb_speed": 10.0}},
    "friction.spring_damping": {"friction": {"spring_damping": 2.0}},
    "mismatch.link_mass": {"mismatch": {"link_mass": 0.1}},
    "mismatch.link_inertia": {"mismatch": {"link_inertia": 0.1}},
    "mismatch.stiffness": {"mismatch": {"stiffness": 0.1}},
    "mismatch.rotor_inertia": {"mismatch": {"rotor_inertia": 0.1}},
    "mismatch.payload.mass": {"mismatch": {"payload": {"mass": 1.5}}},
    "mismatch.payload.com": {"mismatch": {"payload": {"mass": 1.5, "com": [0.5, 0.0, 0.0]}}},
    "start": {"start": "reference"},
}
REFERENCE_FOR = {  # options compared with a run that differs only in that option
    "friction.coulomb_speed": {"friction": {"coulomb": 0.5}},
    "mismatch.payload.com": {"mismatch": {"payload": {"mass": 1.5}}},
    "compensator": {"rate": 200, "hold": "plain"},
}


@pytest.mark.parametrize("option", sorted(OPTIONS))
def test_every_option_changes_the_run(arm: tuple[Prepared, CompiledRobot], option: str) -> None:
    base = run(arm, BASE | REFERENCE_FOR.get(option, {}))
    changed = run(arm, BASE | OPTIONS[option])
    assert base.x.shape == changed.x.shape
    assert np.abs(base.x - changed.x).max() > 1e-12, option


def test_noise_is_deterministic_per_seed(arm: tuple[Prepared, CompiledRobot]) -> None:
    noisy = {"noise": {"q": 1e-5, "qd": 1e-3}}
    a, b = run(arm, noisy | {"seed": 1}), run(arm, noisy | {"seed": 1})
    c = run(arm, noisy | {"seed": 2})
    assert np.array_equal(a.x, b.x) and np.abs(a.x - c.x).max() > 1e-9


def test_delay_applies_the_previous_samples_torque(arm: tuple[Prepared, CompiledRobot]) -> None:
    """With one sample of delay the first two periods apply the first computed torque."""
    now, late = run(arm, {"hold": "plain"}), run(arm, {"hold": "plain", "delay": 1})
    assert np.array_equal(late.tau[0], now.tau[0]) and np.array_equal(late.tau[1], late.tau[0])
    assert not np.array_equal(now.tau[1], now.tau[0])


def test_torque_limit_saturates(arm: tuple[Prepared, CompiledRobot]) -> None:
    r = run(arm, {"torque_limit": [12.0, 4.0]}, t_final=0.1)
    peak = np.abs(r.tau).max(axis=0)
    assert np.allclose(peak, [12.0, 4.0], rtol=0, atol=1e-12)


def test_quantized_link_encoder_error_floor(arm: tuple[Prepared, CompiledRobot]) -> None:
    """A 12-bit link encoder, started on the reference: the error rises to the quantization
    scale (2 pi / 4096 = 1.5e-3 rad), far above the unquantized loop's."""
    clean = run(arm, {"start": "reference"}, t_final=1.0)
    coarse = run(arm, {"start": "reference", "encoders": {"link": 4096}}, t_final=1.0)
    step = 2 * math.pi / 4096
    assert np.abs(clean.error).max() < 1e-2 * step
    assert np.abs(coarse.error).max() > 0.05 * step


def test_controllers_and_pd_gains(arm: tuple[Prepared, CompiledRobot]) -> None:
    prep, robot = arm
    runs = run_scenario(prep, robot, scenario({"t_final": 0.2, "controllers": ["pd", "rigid"]}))
    assert list(runs) == ["pd", "rigid"]
    soft = run(arm, {"pd": {"kp": [50, 20], "kd": [5, 2]}}, name="pd", t_final=0.2)
    assert np.abs(soft.x - runs["pd"].x).max() > 1e-6
    q0 = initial_q(prep.desc, prep.reference)
    kp_kd = default_pd_gains(prep.controller.model, prep.poles, q0)
    inertia = np.diag(build_dynamics(replace(prep.desc, joints=tuple(
        replace(j, elastic=False, stiffness=None) for j in prep.desc.joints))).M_mixed_num(
            q0, reordered=False))  # fmt: skip
    assert np.allclose(kp_kd[:, 0], inertia * 144.0) and np.allclose(kp_kd[:, 1], inertia * 24.0)


# --- the compensator update ----------------------------------------------------------------


def test_exact_compensator_update_is_the_chain_exponential(rng: np.random.Generator) -> None:
    """A chain of 5 integrators with its top input held: the polynomial update equals the
    matrix exponential of the augmented chain; Euler does not."""
    m, period = 5, 0.01
    xi = rng.uniform(-1, 1, m)
    top = 0.7
    xi_dot = np.append(xi[1:], top)
    a = np.zeros((m + 1, m + 1))
    a[np.arange(m), np.arange(1, m + 1)] = 1.0
    expected = (expm(a * period) @ np.append(xi, top))[:m]
    exact = update_compensator(xi, xi_dot, [(0, m)], period=period, exact=True)
    euler = update_compensator(xi, xi_dot, [(0, m)], period=period, exact=False)
    assert np.allclose(exact, expected, rtol=1e-14, atol=1e-15)
    assert np.abs(euler - expected).max() > 1e-6


def test_generated_xi_update_matches(arm: tuple[Prepared, CompiledRobot]) -> None:
    import ctypes

    prep, robot = arm
    kind = build_kind("exact", prep.controller)
    fn = robot.symbol(f"{robot.name}_xi_update")
    p_real = ctypes.POINTER(ctypes.c_double)
    fn.argtypes = [p_real, p_real, ctypes.c_double, ctypes.c_int]
    rng = np.random.default_rng(3)
    for exact in (1, 0):
        xi, xi_dot = rng.uniform(-1, 1, kind.xi_dim), rng.uniform(-1, 1, kind.xi_dim)
        expected = update_compensator(xi, xi_dot, kind.chains, period=1e-3, exact=bool(exact))
        fn(xi.ctypes.data_as(p_real), xi_dot.ctypes.data_as(p_real), 1e-3, exact)
        assert np.array_equal(xi, expected)


# --- the plant with run-time parameters ----------------------------------------------------


def _baked(desc: Any, f: float) -> Any:
    """The description with masses, inertias, rotor inertias and stiffnesses scaled and the
    2R payload merged into the last link (composite body, parallel axes)."""
    joints = []
    for k, j in enumerate(desc.joints):
        scaled = tuple(tuple(v * f for v in row) for row in j.link.inertia)
        link = replace(j.link, mass=j.link.mass * f, inertia=scaled)
        if k == len(desc.joints) - 1:
            m_p, r_p = PAYLOAD_2R["mass"], np.array(PAYLOAD_2R["com"])
            m, c = link.mass, np.array(link.com)
            com = (m * c + m_p * r_p) / (m + m_p)
            inertia = np.array(link.inertia)
            for mass, point in ((m, c), (m_p, r_p)):
                d = point - com
                inertia = inertia + mass * (d @ d * np.eye(3) - np.outer(d, d))
            link = replace(link, mass=m + m_p, com=tuple(com),
                           inertia=tuple(tuple(r) for r in inertia))  # fmt: skip
        motor = replace(j.motor, rotor_inertia=j.motor.rotor_inertia * f)
        stiffness = None if j.stiffness is None else j.stiffness * f
        joints.append(replace(j, link=link, motor=motor, stiffness=stiffness))
    return replace(desc, joints=tuple(joints))


def test_runtime_parameters_agree_with_baked_values(
    arm: tuple[Prepared, CompiledRobot], tmp_path: Path, rng: np.random.Generator
) -> None:
    """The library's x_dot_p at the nominal p equals its x_dot; at perturbed p it equals the
    x_dot of a library compiled with the same values baked in, to 1e-13."""
    prep, robot = arm
    desc = prep.desc
    f = 1.1
    baked_desc = _baked(desc, f)
    baked_model = build_dynamics(baked_desc)
    baked = replace(prep, desc=baked_desc, controller=replace(prep.controller, model=baked_model))
    baked_robot, _ = compiled_robot(baked, out_root=tmp_path, stem="baked")
    p_nom = parameter_vector(desc)
    p = parameter_vector(desc, mass=np.full(2, f), inertia=np.full(2, f), rotor=np.full(2, f),
                         stiffness=np.full(2, f), payload_mass=PAYLOAD_2R["mass"],
                         payload_com=tuple(PAYLOAD_2R["com"]))  # fmt: skip
    for _ in range(20):
        x = np.concatenate([rng.uniform(-2, 2, 3), rng.uniform(-1, 1, 3)])
        tau = rng.uniform(-5, 5, 2)
        nominal = robot("x_dot", x, tau)[0]
        scale = np.abs(nominal).max()
        assert np.abs(robot("x_dot_p", x, tau, p_nom)[0] - nominal).max() <= 1e-13 * scale
        target = baked_robot("x_dot", x, tau)[0]
        got = robot("x_dot_p", x, tau, p)[0]
        assert np.abs(got - target).max() <= 1e-13 * np.abs(target).max()


@pytest.mark.parametrize(
    "robot",
    ["2r_mixed", "3r_elbow", "5r_mixed", "scara_prismatic", "ur5_mixed", "ur5_mixed:reduced"],
)
def test_parametric_plant_equals_the_body_by_body_reference(
    robot: str, rng: np.random.Generator
) -> None:
    """The plant on the compact forms equals an independent body-by-body build (world
    Jacobians, Christoffel terms of all of M_hat) at random plants, payloads and states
    (``:reduced``: Spong's model, no couplings S)."""
    from parametric_reference import reference_parametric_plant

    from mixedctl.model.loader import load_description

    name, _, model = robot.partition(":")
    desc = load_description(ROBOTS_DIR / f"{name}.yaml")
    desc = replace(desc, model=model) if model else desc
    n, n_x = desc.n_joints, 2 * (desc.n_joints + len(desc.elastic_indices))
    fast, ref = build_parametric_plant(desc).f_x_dot, reference_parametric_plant(desc)
    for _ in range(8):
        p = parameter_vector(
            desc, mass=rng.uniform(0.7, 1.3, n), inertia=rng.uniform(0.7, 1.3, n),
            rotor=rng.uniform(0.7, 1.3, n), stiffness=rng.uniform(0.7, 1.3, n),
            viscous=rng.uniform(0, 0.3, n), coulomb=rng.uniform(0, 0.3, n),
            damping=rng.uniform(0, 2, n), payload_mass=float(rng.uniform(0, 2)),
            payload_com=tuple(rng.uniform(-0.2, 0.2, 3)), coulomb_speed=0.05,
        )  # fmt: skip
        x = np.concatenate([rng.uniform(-2, 2, n_x // 2), rng.uniform(-1, 1, n_x // 2)])
        tau = rng.uniform(-5, 5, n)
        want = np.asarray(ref(x, tau, p)).ravel()
        got = np.asarray(fast(x, tau, p)).ravel()
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()


def test_friction_and_damping_dissipate_as_modeled(rng: np.random.Generator) -> None:
    """dE/dt of the plant = tau . motor speeds - viscous - Coulomb - spring damping powers."""
    prep = prepare(ROBOTS_DIR / "3r_elbow.yaml")
    desc, model = prep.desc, prep.controller.model
    plant = build_parametric_plant(desc)
    b, fc, vs, d = np.array([0.3, 0.2, 0.1]), np.array([0.4, 0.3, 0.2]), 0.05, np.array(
        [0.0, 2.0, 1.5])  # fmt: skip
    p = parameter_vector(desc, viscous=b, coulomb=fc, damping=d, coulomb_speed=vs)
    x_sym = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    grad_e = ca.Function("dE", [x_sym], [ca.gradient(model.energy, x_sym)])
    el = list(desc.elastic_indices)
    for _ in range(10):
        x = np.concatenate([rng.uniform(-1, 1, 5), rng.uniform(-2, 2, 5)])
        tau = rng.uniform(-3, 3, 3)
        x_dot = np.asarray(plant.f_x_dot(x, tau, p)).ravel()
        power = float(np.asarray(grad_e(x)).ravel() @ x_dot)
        qd, thd = x[5:8], x[8:10]
        speed = qd.copy()
        speed[el] = thd
        expected = tau @ speed - b @ speed**2 - fc @ (speed / np.sqrt(speed**2 + vs**2) * speed)
        expected -= sum(d[i] * (thd[c] - qd[i]) ** 2 for c, i in enumerate(el))
        assert abs(power - expected) <= 1e-9 * max(1.0, abs(expected))


# --- the command ---------------------------------------------------------------------------


def test_scenario_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({"rate": 1000, "t_final": 0.5, "start": "reference",
                                    "mismatch": {"payload": PAYLOAD_2R}}))  # fmt: skip
    args = ["simulate", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
            "--controller", "exact,pd", "--json", "--out", str(tmp_path / "gen"),
            "--plot", str(tmp_path)]  # fmt: skip
    assert main(args) == 0
    data = json.loads(capsys.readouterr().out)
    assert [r["controller"] for r in data["results"]] == ["exact", "pd"]
    assert all(len(r["peak_torque"]) == 2 for r in data["results"])
    assert (tmp_path / "scenario_error.png").stat().st_size > 1000
    assert json.loads((tmp_path / "scenario.json").read_text())["results"]


BAD = {
    "rate: -5": "rate: must be > 0",
    "rate: 1000\nbogus: 1": "bogus: unknown key",
    "encoders: {link: 10.5}": "encoders.link: must be a whole number",
    "noise: {q: -1}": "noise.q: must be >= 0",
    "velocity: {filter_hz: 900}": "velocity.filter_hz: must be below half the rate",
    "torque_limit: [1, 2, 3]": "torque_limit: must have 2 entries",
    "mismatch: {link_mass: -1.5}": "mismatch.link_mass: relative error must be > -1",
    "controllers: [exact, fancy]": "controllers[1]: must be one of",
    "delay: 2": "delay: must be an integer from 0 to 1",
    "compensator: rk4": "compensator: must be one of exact, euler",
    "friction: {viscous: [1, -2]}": "friction.viscous[1]: must be >= 0",
    "mismatch: {payload: {com: [0, 0]}}": "mismatch.payload.com: must have 3 entries",
}


@pytest.mark.parametrize("text", sorted(BAD))
def test_bad_scenario_input(text: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text + "\n")
    args = ["simulate", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
            "--out", str(tmp_path / "gen")]  # fmt: skip
    assert_one_line_error(capsys, args, path=path, message=BAD[text], out_dir=tmp_path / "gen")


def test_embedded_loop_on_the_host(tmp_path: Path) -> None:
    """examples/embedded at 1 kHz with quantized encoders, estimated velocities and the exact
    compensator update, against the generated plant: converges, and equals the generated
    sampled-data loop (arm2r_sampled_ws) run with the same settings."""
    import shutil
    import subprocess

    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    example, gen = ROOT / "examples" / "embedded", ROOT / "generated" / "2r_mixed"
    exe = tmp_path / "host_loop"
    sources = [str(example / "host_main.c"), str(example / "control_loop.c"), str(gen / "arm2r.c")]
    cmd = [cc, "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-D_DEFAULT_SOURCE",
           "-O2", f"-I{gen}", f"-I{example}", *sources, "-lm", "-o", str(exe)]  # fmt: skip
    subprocess.run(cmd, check=True, capture_output=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "at 1000 Hz" in out.stdout
    assert float(out.stdout.rsplit("arm2r_sampled_ws: ", 1)[1].split()[0]) < 1e-9


def test_single_precision_library_is_refused(tmp_path: Path) -> None:
    """The loop's arrays are doubles: a float build is refused, never read as doubles."""
    from mixedctl.errors import NumericalFaultError

    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    robot, _ = compiled_robot(prep, out_root=tmp_path, stem="f32", precision="float")
    with pytest.raises(NumericalFaultError, match="double-precision"):
        run_scenario(prep, robot, scenario({"t_final": 0.01}))


def test_encoder_resolutions_in_joint_units() -> None:
    """Revolute joints: 2 pi / counts [rad]; prismatic: 1 / counts per metre [m]; motors:
    2 pi / (counts k_r) in the joint's unit."""
    from mixedctl.model.loader import load_description

    desc = load_description(ROBOTS_DIR / "scara_prismatic.yaml")
    sc = parse_scenario({"encoders": {"link": 4096, "linear": 1e5, "motor": 1024}}, "s.yaml",
                        n_joints=desc.n_joints)  # fmt: skip
    settings = layout_of(desc).unpack(scenario_numbers(sc, desc))
    res_q, res_th = settings.res_q, settings.res_theta
    for j, res in zip(desc.joints, res_q, strict=True):
        assert res == (1e-5 if j.type == "prismatic" else 2 * math.pi / 4096)
    for i, res in zip(desc.elastic_indices, res_th, strict=True):
        assert res == 2 * math.pi / (1024 * desc.joints[i].motor.gear_ratio)


@pytest.mark.parametrize("robot", ["2r_mixed", "5r_mixed"])
def test_block_reference_jets_have_the_one_time_bits(robot: str) -> None:
    """The Python loop's jets, evaluated 512 periods at a time (``sampled_loop._Jets``), are
    the bits of ``JetTable.jet`` at each period's own time, across block boundaries, shifted
    (midpoint hold) or not."""
    from mixedctl.control.prepare import prepare
    from mixedctl.sim.sampled_loop import _Jets

    prep = prepare(ROBOTS_DIR / f"{robot}.yaml")
    table = prep.reference.table(prep.controller.chain_length)
    period = 1e-3
    jets = _Jets(table, period=period, ahead=1.5 * period)
    for k in [*range(0, 1100, 7), 511, 512, 1023, 1024, 9999]:
        t = k * period
        assert np.array_equal(jets.at(k), table.jet(np.array([t]))[0]), k
        shifted = table.jet(np.array([t + 1.5 * period]))[0]
        assert np.array_equal(jets.at(k, shifted=True), shifted), k
