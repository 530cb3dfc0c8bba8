"""Layer 3: the project's plant against MuJoCo, an independent physics engine (issue 28).

MuJoCo's accelerations (``mj_forward`` with the torques applied) at random states equal the
project's ``x_dot`` wherever MuJoCo holds the model exactly: every elastic joint's rotor as its
own body and hinge, and a rigid joint's rotor as armature plus a body fixed to its carrier
where its cross term vanishes. Where it does not (the 5R, SCARA, UR5 mixed, Panda mixed), the
two representations' differences are measured, and MuJoCo's armature model equals the
project's model without those cross terms exactly.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.errors import DescriptionError
from mixedctl.model.description import RobotDescription
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.loader import load_description, parse_description

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is installed by make install")

from mixedctl.mujoco.armature import without_cross_terms  # noqa: E402
from mixedctl.mujoco.mjcf import mjcf_model, rigid_rotors_held  # noqa: E402
from mixedctl.mujoco.plant import MujocoPlant  # noqa: E402


def with_transverse(desc: RobotDescription, ratio: float = 0.6) -> RobotDescription:
    """Every rotor given a transverse inertia of ``ratio`` times its axial one."""
    return replace(desc, joints=tuple(
        replace(j, motor=replace(j.motor, rotor_transverse_inertia=ratio * j.motor.rotor_inertia))
        for j in desc.joints))  # fmt: skip


def _dh_arm(pattern: str, seed: int, *, base_rotor_first: bool) -> RobotDescription:
    """A random spatial DH arm (R/P rigid, E/Q elastic revolute/prismatic) with rotor masses
    and transverse inertias."""
    rng = np.random.default_rng(seed)
    joints: list[dict[str, Any]] = []
    for k, letter in enumerate(pattern):
        i_m = float(rng.uniform(1e-3, 1e-2))
        motor: dict[str, Any] = {"rotor_mass": float(rng.uniform(0.1, 0.5)), "rotor_inertia": i_m,
                                 "rotor_transverse_inertia": float(rng.uniform(0.5, 2.0)) * i_m,
                                 "gear_ratio": float(rng.uniform(2, 20))}  # fmt: skip
        if k == 0 and base_rotor_first:
            motor |= {"link": 0, "axis": [0, 0, 1]}
        joint: dict[str, Any] = {
            "name": f"j{k}", "type": "prismatic" if letter in "PQ" else "revolute",
            "elastic": letter in "EQ", "a": float(rng.uniform(0.1, 0.4)),
            "alpha": float(rng.choice([0.0, 1.5707963267948966, -0.7])),
            "d": float(rng.uniform(0.0, 0.3)), "theta": float(rng.uniform(-1, 1)),
            "link": {"mass": float(rng.uniform(1, 4)),
                     "com": [float(v) for v in rng.uniform(-0.15, 0.15, 3)],
                     "inertia": [*(float(v) for v in rng.uniform(0.02, 0.03, 3)),
                                 0.001, -0.0005, 0.001]},
            "motor": motor,
        }  # fmt: skip
        if letter in "EQ":
            joint["stiffness"] = float(rng.uniform(500, 2000))
        joints.append(joint)
    data = {"name": "dharm", "kinematics": "dh", "gravity": [0.3, -0.2, -9.81], "joints": joints}
    return parse_description(data, "t")


def _worst(desc: RobotDescription, plant_desc: RobotDescription, rigid: str, seed: int) -> float:
    """Largest relative difference of the accelerations at 20 random states."""
    model = build_dynamics(desc)
    mjcf = mjcf_model(plant_desc, rigid_rotors=rigid, limits=False)  # type: ignore[arg-type]
    plant = MujocoPlant(plant_desc, mjcf)
    rng = np.random.default_rng(seed)
    n, el = desc.n_joints, list(desc.elastic_indices)
    worst = 0.0
    for _ in range(20):
        q, qd = rng.uniform(-1.5, 1.5, n), rng.uniform(-1.0, 1.0, n)
        theta = q[el] + rng.uniform(-0.01, 0.01, len(el))  # springs near their loads
        x = np.concatenate([q, theta, qd, rng.uniform(-1.0, 1.0, len(el))])
        tau = rng.uniform(-2.0, 2.0, n)
        a = model.x_dot_num(x, tau)[n + len(el) :]
        b = plant.accelerations(x, tau)[n + len(el) :]
        worst = max(worst, float(np.abs(a - b).max() / np.abs(a).max()))
    return worst


EXACT = {
    "2r_mixed (as shipped)": lambda: load_description(ROBOTS_DIR / "2r_mixed.yaml"),
    "3r_elbow (as shipped)": lambda: load_description(ROBOTS_DIR / "3r_elbow.yaml"),
    "ur5_elastic (as shipped)": lambda: load_description(ROBOTS_DIR / "ur5_elastic.yaml"),
    "panda_elastic": lambda: with_transverse(load_description(ROBOTS_DIR / "panda_elastic.yaml")),
    "dh EQEE": lambda: _dh_arm("EQEE", 1, base_rotor_first=False),
    "dh REQE, base rotor": lambda: _dh_arm("REQE", 2, base_rotor_first=True),
}


@pytest.mark.parametrize("label", list(EXACT))
def test_mujoco_accelerations_are_the_plants_where_it_holds_the_model(label: str) -> None:
    desc = EXACT[label]()
    assert any(j.motor.rotor_transverse_inertia > 0 for j in desc.joints)
    assert "equality" not in rigid_rotors_held(desc, "auto")  # every rotor held exactly
    assert _worst(desc, desc, "auto", seed=3) < 1e-9


def test_the_transverse_inertia_is_in_the_model() -> None:
    """Without the rotors' transverse inertias the project's plant is not MuJoCo's."""
    desc = load_description(ROBOTS_DIR / "ur5_elastic.yaml")
    flat = with_transverse(desc, ratio=0.0)
    assert _worst(flat, desc, "auto", seed=4) > 1e-7


INEXACT = ["5r_mixed.yaml", "scara_prismatic.yaml", "ur5_mixed.yaml", "panda_mixed.yaml"]


@pytest.mark.parametrize("robot", INEXACT)
def test_rigid_rotors_with_cross_terms_measured(robot: str, record_property: Any) -> None:
    """Armature leaves the cross terms out (and is then the model without them, exactly);
    MuJoCo's joint equality keeps them but is soft."""
    desc = with_transverse(load_description(ROBOTS_DIR / robot))
    held = rigid_rotors_held(desc, "armature")
    armature = _worst(desc, desc, "armature", seed=5)
    equality = _worst(desc, desc, "equality", seed=5)
    record_property("armature", armature)
    record_property("equality", equality)
    assert armature > 1e-3  # the cross terms matter on these arms
    assert equality < 1e-4  # measured 7e-6 .. 5e-5: the equality's softness
    assert _worst(without_cross_terms(desc, held), desc, "armature", seed=5) < 1e-9


def test_an_unphysical_rotor_is_refused() -> None:
    desc = load_description(ROBOTS_DIR / "5r_mixed.yaml")
    with pytest.raises(DescriptionError) as info:
        mjcf_model(desc)
    text = str(info.value)
    assert "\n" not in text and "5r_mixed.yaml" in text
    assert "joints[0].motor.rotor_transverse_inertia" in text
