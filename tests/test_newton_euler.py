"""The recursive Newton-Euler inverse dynamics against the Lagrangian graphs.

``model/newton_euler.py`` must give ``M_hat zdd + c_z + g_z`` of ``inertial.py`` for every
kinematics (planar, DH, URDF), revolute and prismatic joints, rigid and elastic, rotors with
mass on any link (the base included), payloads and the reduced model, at random states and
accelerations; the plant then takes whichever exact form of ``x_dot`` has fewer operations.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, planar_data

from mixedctl.control.layout import count_operations
from mixedctl.model.description import RobotDescription
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.inertial import inertial_graphs
from mixedctl.model.inertial_values import InertialValues
from mixedctl.model.loader import load_description, parse_description
from mixedctl.model.newton_euler import newton_euler
from mixedctl.model.parametric import build_parametric_plant


def _dh_data(pattern: str, seed: int) -> dict[str, Any]:
    """A random spatial DH arm: R/P/E letters, twists, offsets, rotors on earlier links."""
    rng = np.random.default_rng(seed)
    joints = []
    for k, letter in enumerate(pattern):
        joint: dict[str, Any] = {
            "name": f"j{k}", "type": "prismatic" if letter == "P" else "revolute",
            "elastic": letter == "E", "a": float(rng.uniform(0.1, 0.4)),
            "alpha": float(rng.choice([0.0, 1.5707963267948966, -0.7, 2.1])),
            "d": float(rng.uniform(0.0, 0.3)), "theta": float(rng.uniform(-1, 1)),
            "link": {"mass": float(rng.uniform(1, 4)),
                     "com": [float(v) for v in rng.uniform(-0.15, 0.15, 3)],
                     "inertia": [*(float(v) for v in rng.uniform(0.02, 0.03, 3)),
                                 0.001, -0.0005, 0.001]},
            "motor": {"rotor_mass": float(rng.uniform(0.0, 0.5)),
                      "rotor_inertia": float(rng.uniform(1e-3, 1e-2)),
                      "gear_ratio": float(rng.uniform(2, 20))},
        }  # fmt: skip
        if letter == "E":
            joint["stiffness"] = float(rng.uniform(500, 2000))
        joints.append(joint)
    return {"name": "dharm", "kinematics": "dh", "gravity": [0.3, -0.2, -9.81], "joints": joints}


def _planar_with_prismatic(seed: int) -> dict[str, Any]:
    data = planar_data("RERE", seed=seed, gravity=(0.0, -9.81, 0.0))
    data["joints"][2]["type"] = "prismatic"
    return data


def _descriptions() -> list[tuple[str, RobotDescription]]:
    out = [(p.stem, load_description(p)) for p in sorted(ROBOTS_DIR.glob("*.yaml"))]
    out += [("dh RPEE", parse_description(_dh_data("RPEE", 1), "t")),
            ("dh ERPR", parse_description(_dh_data("ERPR", 2), "t")),
            ("planar RE(P)E", parse_description(_planar_with_prismatic(3), "t"))]  # fmt: skip
    reduced = _dh_data("REER", 4) | {"model": "reduced"}
    out.append(("dh reduced", parse_description(reduced, "t")))
    return out


DESCRIPTIONS = _descriptions()


@pytest.mark.parametrize(("label", "desc"), DESCRIPTIONS, ids=[d[0] for d in DESCRIPTIONS])
def test_newton_euler_is_the_lagrangian_inverse_dynamics(
    label: str, desc: RobotDescription
) -> None:
    n, ne = desc.n_joints, len(desc.elastic_indices)
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
    th, thd, thdd = ca.SX.sym("th", ne), ca.SX.sym("thd", ne), ca.SX.sym("thdd", ne)
    values = InertialValues.nominal(desc)
    if label.startswith("dh"):  # a payload and scaled inertias on the random arms
        values = InertialValues(link_mass=values.link_mass,
                                inertia_factor=tuple(1.1 for _ in desc.joints),
                                rotor_inertia=values.rotor_inertia, payload_mass=0.7,
                                payload_com=(0.05, -0.02, 0.1))  # fmt: skip
    graphs = inertial_graphs(desc, q=q, qd=qd, theta=th, thetad=thd, values=values)
    zdd = ca.vertcat(qdd, thdd)
    g_z = ca.vertcat(graphs.g, ca.SX.zeros(ne, 1))
    lagrange = ca.mtimes(graphs.m_hat, zdd) + graphs.c_z + g_z
    links, motors = newton_euler(desc, q=q, qd=qd, qdd=qdd, thetad=thd, thetadd=thdd,
                                 values=values)  # fmt: skip
    f = ca.Function("both", [q, qd, qdd, th, thd, thdd], [lagrange, ca.vertcat(links, motors)])
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(30):
        args = [rng.uniform(-2, 2, k) for k in (n, n, n, ne, ne, ne)]
        a, b = (np.asarray(v).ravel() for v in f(*args))
        worst = max(worst, float(np.abs(a - b).max()) / max(1.0, float(np.abs(a).max())))
    assert worst < 1e-12, (label, worst)


def test_the_parametric_plant_with_newton_euler_is_the_lagrangian_one() -> None:
    """The Monte Carlo plant (link masses, inertias, rotors, payload as run-time parameters)
    takes the recursive form too; its accelerations equal the Lagrangian form's."""
    desc = load_description(ROBOTS_DIR / "5r_mixed.yaml")
    plant = build_parametric_plant(desc)
    rng = np.random.default_rng(2)
    lagrange = build_parametric_plant(desc, form="lagrange").f_x_dot
    for _ in range(20):
        x = rng.uniform(-1, 1, plant.f_x_dot.size1_in(0))
        tau = rng.uniform(-5, 5, desc.n_joints)
        p = plant.nominal * (1 + 0.1 * rng.standard_normal(plant.nominal.size))
        a = np.asarray(plant.f_x_dot(x, tau, p)).ravel()
        b = np.asarray(lagrange(x, tau, p)).ravel()
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)
    assert count_operations(plant.f_x_dot) < count_operations(lagrange)


def test_the_ur5_rigid_plant_in_at_most_1300_operations(tmp_path: Path) -> None:
    """The UR5 with every joint rigid (rotors kept, as the sidecar gives them) has
    its ``x_dot`` in at most 1,300 operations (Pinocchio's ABA through CasADi on the URDF:
    1,295, the issue's measurement); the Lagrangian form took 2,752. Measured: 1,050."""
    data = yaml.safe_load((ROBOTS_DIR / "ur5_mixed.yaml").read_text())
    for key, actuator in data["actuators"].items():
        if isinstance(actuator, dict) and "elastic" in actuator:
            data["actuators"][key] = {"motor": actuator["motor"]}
    data["urdf"] = str(ROBOTS_DIR / "urdf" / "ur5_robot.urdf")
    path = tmp_path / "ur5_rigid.yaml"
    path.write_text(yaml.safe_dump(data))
    desc = load_description(path)
    assert not desc.elastic_indices
    model = build_dynamics(desc)
    assert count_operations(model.f_x_dot) <= 1300
    assert count_operations(build_dynamics(desc, form="lagrange").f_x_dot) > 2000
