"""The regressor ``Y(z, zd, zdd) pi = F tau`` against the model and against Pinocchio.

``Y pi`` is the model's own equations at the description's parameters on every shipped arm
and the parametric plant's at perturbed ones (masses, inertias, rotors, stiffness, payload,
friction, spring damping); its rigid-body columns with random bodies are Pinocchio's inverse
dynamics; the base parameters reproduce ``Y pi`` with fewer columns.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest
from helpers import ROBOTS_DIR, SHIPPED
from test_pinocchio import pinocchio_model

from mixedctl.model.base_parameters import base_parameters
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.loader import load_description
from mixedctl.model.parametric import PARAMETER_GROUPS, build_parametric_plant, parameter_vector
from mixedctl.model.regressor import (
    BODY_PARAMETERS,
    build_regressor,
    nominal_parameters,
    plant_parameters,
)

ALL = sorted(p.stem for p in ROBOTS_DIR.glob("*.yaml"))


def _relative_residual(y: np.ndarray, pi: np.ndarray, rhs: np.ndarray) -> float:
    return float(np.abs(y @ pi - rhs).max() / np.abs(y * pi).max())


@pytest.mark.parametrize("robot", ALL)
def test_the_regressor_is_the_models_equations(robot: str, rng: np.random.Generator) -> None:
    desc = load_description(ROBOTS_DIR / f"{robot}.yaml")
    model, reg = build_dynamics(desc), build_regressor(desc)
    pi = nominal_parameters(desc)
    assert len(pi) == len(reg.names) == len(set(reg.names))
    m = desc.n_joints + len(desc.elastic_indices)
    for _ in range(10):
        x = rng.uniform(-1, 1, model.n_state)
        tau = rng.uniform(-5, 5, desc.n_joints)
        zdd = model.x_dot_num(x, tau)[m:]
        y = reg.evaluate(x[:m], x[m:], zdd)
        assert _relative_residual(y, pi, reg.torque_map @ tau) < 1e-13


def _perturbed(desc: object, rng: np.random.Generator) -> np.ndarray:
    """The issue's plant errors: stiffness -20 %, rotors +10 %, links +10 % (mass and
    inertia), a tip payload of 10 % of the links' mass, friction and spring damping."""
    p = parameter_vector(desc).copy()  # type: ignore[arg-type]
    n, groups = desc.n_joints, len(PARAMETER_GROUPS)  # type: ignore[attr-defined]
    at = {g: k for k, g in enumerate(PARAMETER_GROUPS)}
    for i in range(n):
        p[groups * i + at["mass"]] = 1.1
        p[groups * i + at["inertia"]] = 1.1
        p[groups * i + at["rotor"]] = 1.1
        p[groups * i + at["stiffness"]] = 0.8
        p[groups * i + at["viscous"]] += rng.uniform(0.1, 0.5)
        p[groups * i + at["coulomb"]] += rng.uniform(0.05, 0.2)
        p[groups * i + at["damping"]] = rng.uniform(0.5, 2.0)
    links = sum(j.link.mass for j in desc.joints)  # type: ignore[attr-defined]
    p[groups * n] = 0.1 * links
    p[groups * n + 1 : groups * n + 4] = rng.uniform(-0.05, 0.05, 3)
    return p


@pytest.mark.parametrize("robot", ["2r_mixed", "5r_mixed", "ur5_mixed"])
def test_the_regressor_is_the_perturbed_plant(robot: str, rng: np.random.Generator) -> None:
    desc = load_description(ROBOTS_DIR / f"{robot}.yaml")
    plant, reg = build_parametric_plant(desc), build_regressor(desc)
    p = _perturbed(desc, rng)
    pi = plant_parameters(desc, p)
    assert np.array_equal(plant_parameters(desc, parameter_vector(desc)), nominal_parameters(desc))
    m = desc.n_joints + len(desc.elastic_indices)
    for _ in range(10):
        x = rng.uniform(-1, 1, 2 * m)
        tau = rng.uniform(-5, 5, desc.n_joints)
        zdd = np.asarray(plant.f_x_dot(x, tau, p), dtype=float).ravel()[m:]
        y = reg.evaluate(x[:m], x[m:], zdd)
        assert _relative_residual(y, pi, reg.torque_map @ tau) < 1e-13


def _random_body(rng: np.random.Generator) -> dict[str, object]:
    mass = rng.uniform(0.5, 5.0)
    a = rng.uniform(-1, 1, (3, 3))
    inertia = 0.05 * (a @ a.T + 0.1 * np.eye(3))  # positive definite
    return {"mass": mass, "com": tuple(rng.uniform(-0.2, 0.2, 3)),
            "inertia": tuple(tuple(r) for r in inertia)}  # fmt: skip


@pytest.mark.parametrize("robot", SHIPPED)
def test_the_body_columns_are_pinocchios_inverse_dynamics(
    robot: str, rng: np.random.Generator
) -> None:
    """Random bodies on the shipped chains, no rotors: ``Y_body pi_body`` is ``rnea``."""
    desc = load_description(ROBOTS_DIR / robot)
    joints = tuple(
        replace(j, link=replace(j.link, **_random_body(rng)),
                motor=replace(j.motor, rotor_inertia=0.0, rotor_mass=0.0,
                              rotor_transverse_inertia=0.0), friction=None)
        for j in desc.joints
    )  # fmt: skip
    desc = replace(desc, joints=joints)
    reg, pi = build_regressor(desc), nominal_parameters(desc)
    body = [k for k, name in enumerate(reg.names) if name.split(".")[-1] in BODY_PARAMETERS]
    pmodel = pinocchio_model(desc)
    data = pmodel.createData()
    n = desc.n_joints
    for _ in range(10):
        q, qd, qdd = (rng.uniform(-1, 1, n) for _ in range(3))
        z = np.concatenate([q, q[list(desc.elastic_indices)]])
        zd = np.concatenate([qd, qd[list(desc.elastic_indices)]])
        zdd = np.concatenate([qdd, qdd[list(desc.elastic_indices)]])
        y = reg.evaluate(z, zd, zdd)[:n][:, body]
        tau = pin.rnea(pmodel, data, q, qd, qdd)
        assert np.abs(y @ pi[body] - tau).max() < 1e-12 * max(1.0, np.abs(tau).max())


@pytest.mark.parametrize("robot", ["2r_mixed", "5r_mixed", "ur5_mixed", "panda_elastic"])
def test_the_base_parameters_give_the_same_equations(robot: str) -> None:
    desc = load_description(ROBOTS_DIR / f"{robot}.yaml")
    reg = build_regressor(desc)
    base = base_parameters(desc, reg, samples=120, seed=1)
    pi = nominal_parameters(desc)
    check = base_parameters(desc, reg, samples=120, seed=2)  # other states: the same base
    assert np.array_equal(check.independent, base.independent)
    assert np.abs(check.of(pi) - base.of(pi)).max() < 1e-9 * np.abs(base.of(pi)).max()
    rng = np.random.default_rng(3)
    m = desc.n_joints + len(desc.elastic_indices)
    for _ in range(10):
        z, zd, zdd = rng.uniform(-1, 1, (3, m))
        y = reg.evaluate(z, zd, zdd)
        assert _relative_residual(base.reduce(y), base.of(pi), y @ pi) < 1e-12
    if robot == "2r_mixed":  # the planar 2R: 3 inertial combinations, the elbow's rotor,
        # spring and friction, the shoulder's friction (its rotor sums into its link's izz)
        assert base.rank == 11
        assert "shoulder.m" in base.unused and "elbow.hz" in base.unused
    assert base.rank < len(pi) and set(base.unused).isdisjoint(
        {base.names[k] for k in base.independent}
    )


@pytest.mark.parametrize("robot", ["5r_mixed", "ur5_mixed"])
def test_the_compiled_columns_are_the_graphs(robot: str, rng: np.random.Generator) -> None:
    """``identify``'s compiled regressor (``kernel.py``) against CasADi's own evaluation.

    Over more samples than workers (each worker its own slice) and the base columns only.
    """
    from mixedctl.identify.kernel import regressor_columns

    desc = load_description(ROBOTS_DIR / f"{robot}.yaml")
    reg = build_regressor(desc)
    base = base_parameters(desc, reg)
    count, width = 37, desc.n_joints + len(desc.elastic_indices)
    z, zd, zdd = (rng.uniform(-2, 2, (count, width)) for _ in range(3))
    columns = regressor_columns(reg, base.independent, z, zd, zdd, workers=3)
    dense = columns.dense()
    assert dense.shape == (count, width, base.rank)
    for k in range(count):
        expected = reg.evaluate(z[k], zd[k], zdd[k])[:, base.independent]
        scale = np.abs(expected).max()
        assert np.abs(dense[k] - expected).max() <= 1e-14 * scale
