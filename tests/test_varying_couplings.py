"""Beyond the paper: exact linearization with configuration-dependent couplings ``S(q)``.

Spatial arms whose elastic joints' motor columns of ``S`` depend on the configuration (the
UR5 and the Panda with every joint elastic, random 3- and 4-joint chains with non-coplanar
axes) must follow the linear error dynamics to 1e-8 of the initial error; every term the
construction adds is shown necessary (dropping it breaks exactness); robots with constant
``S`` keep their structure and operation counts; a singular configuration of the
construction stops a run with one line.
"""

from __future__ import annotations

import json
from functools import cache
from typing import Any

import casadi as ca
import numpy as np
import pytest
from helpers import ROBOTS_DIR, shipped_model

from mixedctl.cli import main
from mixedctl.control import couplings as couplings_module
from mixedctl.control import structure as structure_module
from mixedctl.control.controller import Controller, build_controller
from mixedctl.control.couplings import motor_couplings
from mixedctl.control.decoupling import decoupling_report
from mixedctl.control.poles import gains_from_poles
from mixedctl.control.structure import analyze_structure
from mixedctl.control.trajectory import rest_to_rest
from mixedctl.errors import NumericalFaultError
from mixedctl.model.dynamics import DynamicsModel, build_dynamics
from mixedctl.model.loader import load_description, parse_description
from mixedctl.sim.simulate import at_rest_state, simulate_reference
from mixedctl.sim.verify import verify_linearity

TOL = 1e-8


def random_chain(n: int, seed: int, *, perpendicular: bool = False) -> dict[str, Any]:
    """A DH chain, every joint elastic, random twists (non-coplanar axes), masses, rotors."""
    rng = np.random.default_rng(seed)
    joints = []
    for k in range(n):
        alpha = "pi/2" if perpendicular else float(rng.uniform(0.3, 1.3) * rng.choice([-1, 1]))
        joints.append({
            "name": f"j{k + 1}", "type": "revolute", "elastic": True,
            "stiffness": float(rng.uniform(2e3, 1e4)),
            "alpha": alpha, "a": float(rng.uniform(0.1, 0.4)), "d": float(rng.uniform(-0.2, 0.2)),
            "link": {"mass": float(rng.uniform(0.5, 3.0)),
                     "com": [float(x) for x in rng.uniform(-0.1, 0.1, 3)],
                     "inertia": [float(x) for x in rng.uniform(0.01, 0.018, 3)] + [0, 0, 0]},
            "motor": {"rotor_inertia": float(rng.uniform(1e-5, 5e-5)),
                      "gear_ratio": float(rng.uniform(50, 120))},
        })  # fmt: skip
    return {"name": f"chain{n}_{seed}", "kinematics": "dh", "gravity": [0, 0, -9.81],
            "joints": joints}  # fmt: skip


def chain_model(n: int, seed: int, *, perpendicular: bool = False) -> DynamicsModel:
    return build_dynamics(parse_description(random_chain(n, seed, perpendicular=perpendicular),
                                            "chain.yaml"))  # fmt: skip


def linearity(c: Controller, q_ref: np.ndarray, *, step: float = 1e-3, t: float = 0.3) -> float:
    gains = gains_from_poles(np.full((c.model.n_joints, c.chain_length), -15.0))
    report = verify_linearity(c, gains, q0=q_ref + 0.03, q_ref=q_ref, step=step, t_final=t)
    return report.max_linearity_error


@cache
def ur5_controller() -> Controller:
    return build_controller(shipped_model("ur5_elastic.yaml"))


UR5_Q = np.array([0.1, -1.2, 1.3, -1.5, -1.4, 0.3])


def test_ur5_all_elastic_structure_and_exactness() -> None:
    c = ur5_controller()
    s = c.structure
    assert not s.S_elastic_constant
    assert s.r == (2, 2, 4, 6, 7, 8) and s.compensator_dim == 36 and c.chain_length == 10
    assert linearity(c, UR5_Q) < TOL


def test_panda_all_elastic_exact() -> None:
    c = build_controller(shipped_model("panda_elastic.yaml"))
    s = c.structure
    assert s.r == (2, 2, 4, 5, 6, 7, 8) and s.compensator_dim == 42 and c.chain_length == 10
    # neighbouring axes perpendicular: S_{i,i+1} = 0 and C_{i,i+1} != 0 (degree-1 couplings)
    assert s.velocity_couplings == ((), (2,), (3,), (4,), (5,), (6,), ())
    assert linearity(c, np.array([0.1, -0.6, 0.2, -2.0, 0.3, 1.6, 0.6])) < TOL


@pytest.mark.parametrize(("n", "seed"), [(3, 1), (3, 2), (4, 1)])
def test_random_spatial_chains_exact(n: int, seed: int) -> None:
    model = chain_model(n, seed)
    c = build_controller(model)
    assert not c.structure.S_elastic_constant
    q_ref = np.random.default_rng(seed + 1).uniform(-1, 1, n)
    assert linearity(c, q_ref, t=0.4) < TOL


def test_random_chain_verify_command_both_paths(
    tmp_path: Any, capsys: pytest.CaptureFixture[str]
) -> None:
    """``mixedctl verify`` on a random 3R chain: the compiled rollout as exact as the loop."""
    import yaml

    data = random_chain(3, 2)
    data["controller"] = {"poles": -15}
    data["trajectory"] = {"start": [0.2, -0.3, 0.4], "goal": [0.2, -0.3, 0.4], "duration": 1}
    path = tmp_path / "chain.yaml"
    path.write_text(yaml.safe_dump(data))
    args = ["verify", str(path), "--json", "--steps", "1e-3", "--t-final", "0.3",
            "--out", str(tmp_path / "out")]  # fmt: skip
    assert main(args) == 0
    report = json.loads(capsys.readouterr().out)
    assert {c["path"] for c in report["checks"]} == {"python", "compiled"}
    assert report["passed"] and report["max_linearity_error"] < TOL


def test_perpendicular_chain_has_odd_orders_and_is_exact() -> None:
    """Twists of pi/2: degree-1 couplings only between neighbours, odd R (chains of 7)."""
    c = build_controller(chain_model(4, 1, perpendicular=True))
    s = c.structure
    assert s.r == (2, 2, 4, 5) and c.chain_length == 7 and s.compensator_dim == 12
    assert linearity(c, np.array([0.3, -0.4, 0.5, 0.2]), t=0.4) < TOL


def test_every_new_term_is_needed(monkeypatch: pytest.MonkeyPatch) -> None:
    """Dropping the lower coupling terms, the velocity couplings or the motor-side Coriolis
    terms of the torque each breaks exactness by orders of magnitude."""
    model = chain_model(4, 1, perpendicular=True)
    q_ref = np.array([0.3, -0.4, 0.5, 0.2])
    with monkeypatch.context() as m:
        m.setattr(couplings_module.CouplingJets, "lower", lambda *a, **k: ca.SX(0.0))
        assert linearity(build_controller(model), q_ref, t=0.4) > 1e3 * TOL
    with monkeypatch.context() as m:
        zeros = np.zeros((4, 4), dtype=bool)
        m.setattr(structure_module, "_velocity_couplings", lambda *a, **k: zeros)
        assert analyze_structure(model).r == (2, 2, 4, 4)
        assert linearity(build_controller(model), q_ref, t=0.4) > 1e3 * TOL
    with monkeypatch.context() as m:
        original = couplings_module.motor_couplings

        def without_motor_terms(mod: DynamicsModel) -> couplings_module.MotorCouplings:
            mc = original(mod)
            return couplings_module.MotorCouplings(
                S_EE=mc.S_EE, C_EE=mc.C_EE, link_terms=mc.link_terms,
                motor_terms=ca.SX.zeros(mc.motor_terms.shape), varying=mc.varying)  # fmt: skip

        m.setattr("mixedctl.control.controller.motor_couplings", without_motor_terms)
        assert linearity(build_controller(model), q_ref, t=0.4) > 1e3 * TOL


def test_coupling_terms_are_the_plants_christoffel_terms(rng: np.random.Generator) -> None:
    """``couplings.py`` against the plant's independent Coriolis terms of ``M_hat(q)``."""
    model = shipped_model("ur5_elastic.yaml")
    mc = motor_couplings(model)
    n, n_e = model.n_joints, model.n_elastic
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    tau = ca.SX.sym("tau", n)
    zdd = ca.Function("zdd", [x, tau], [model.f_x_dot(x, tau)[n + n_e :]])
    m_hat = ca.Function("m", [model.q], [model.M_hat])
    ours = ca.Function("ours", [x], [ca.vertcat(model.n_hat + mc.link_terms, mc.motor_terms)])
    for _ in range(5):
        xv = np.concatenate([rng.uniform(-2, 2, n + n_e), rng.uniform(-1, 1, n + n_e)])
        q = xv[:n]
        # M zdd + c_z + g_z + spring = force; with tau = 0 and no spring (theta = q_E):
        xv[n : n + n_e] = q[list(model.desc.elastic_indices)]
        force_free = -np.asarray(m_hat(q)) @ np.asarray(zdd(xv, np.zeros(n))).ravel()
        expected = np.asarray(ours(xv)).ravel()
        assert np.allclose(force_free, expected, rtol=1e-10, atol=1e-10 * np.abs(expected).max())


@pytest.mark.parametrize(
    ("robot", "ops"),
    [("2r_mixed.yaml", 106), ("3r_elbow.yaml", 2741), ("5r_mixed.yaml", 4027),
     ("scara_prismatic.yaml", 843), ("ur5_mixed.yaml", 11226), ("panda_mixed.yaml", 13416)],
)  # fmt: skip
def test_constant_couplings_unchanged(robot: str, ops: int) -> None:
    """Equal or fewer operations than pinned: the counts with the Newton-Euler link jets
    (the Lagrangian jets had 128, 3,870, 5,257, 828, 30,574 and 28,097); the Panda's 13,402
    became 13,416 with its URDF's drive friction (seven viscous terms, two operations each)."""
    c = build_controller(shipped_model(robot))
    assert c.structure.S_elastic_constant
    assert c.operations <= ops


# --- singular configurations of the construction ------------------------------------------

_SINGULAR = """
name: sing2r
kinematics: planar
gravity: [0, 0, 0]
joints:
  - {name: shoulder, type: revolute, elastic: true, stiffness: 1000, length: 0.5,
     link: {mass: 10, com: [0.25, 0], inertia: 0.2146},
     motor: {rotor_inertia: 0.5, gear_ratio: 2}}
  - {name: elbow, type: revolute, elastic: true, stiffness: 1000, length: 0.5,
     link: {mass: 5, com: [0.25, 0], inertia: 0.1073},
     motor: {rotor_mass: 0.5, rotor_inertia: 0.5, gear_ratio: 2}}
controller: {poles: -12}
simulation: {step: 1e-4, t_final: 2, initial_q: [0, pi/2]}
trajectory: {start: [0, pi/2], goal: [0, 0], duration: 2}
"""


def test_singular_configuration_is_reported_and_stops_runs(
    tmp_path: Any, capsys: pytest.CaptureFixture[str]
) -> None:
    """A large rotor coupling ``S_12 = I_m k_r = 1`` makes ``det(B_EE + S_EE)`` cross zero as
    the elbow stretches: ``analyze`` names the ratio, ``simulate`` stops with one line at the
    crossing (compiled path) and the Python loop stops at the same step."""
    path = tmp_path / "sing.yaml"
    path.write_text(_SINGULAR)
    assert main(["analyze", str(path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["decoupling"]["singular_somewhere"] is True
    assert data["decoupling"]["ratios"][0]["max"] > 0
    assert data["decoupling"]["ratios"][0]["min"] < 0
    assert main(["simulate", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "singular configuration of the controller: rho_0" in err[0], err
    step_c = int(err[0].split("stopped at step ")[1].split()[0])
    c = build_controller(build_dynamics(load_description(path)))
    x0, xi0 = at_rest_state(c, np.array([0.0, np.pi / 2]))
    reference = rest_to_rest(start=[0.0, np.pi / 2], goal=[0.0, 0.0], duration=2.0,
                             order=c.chain_length)  # fmt: skip
    gains = gains_from_poles(np.full((2, c.chain_length), -12.0))
    with pytest.raises(NumericalFaultError, match=rf"at step {step_c} .*rho_0") as info:
        simulate_reference(c, reference, gains, x0=x0, xi0=xi0, step=1e-4, t_final=2.0)
    assert str(info.value).count("\n") == 0


def test_shipped_arms_are_far_from_singular() -> None:
    for robot in ("ur5_elastic.yaml", "panda_elastic.yaml", "5r_mixed.yaml"):
        model = build_dynamics(load_description(ROBOTS_DIR / robot))
        report = decoupling_report(model, analyze_structure(model))
        assert report.row_sets and min(report.min_ratio) > 0.5, (robot, report.min_ratio)
