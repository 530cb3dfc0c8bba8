"""Layer 3: the project's plant against MuJoCo, an independent physics engine.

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
    "panda_elastic (as shipped)": lambda: load_description(ROBOTS_DIR / "panda_elastic.yaml"),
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
    desc = load_description(ROBOTS_DIR / robot)
    held = rigid_rotors_held(desc, "armature")
    armature = _worst(desc, desc, "armature", seed=5)
    equality = _worst(desc, desc, "equality", seed=5)
    record_property("armature", armature)
    record_property("equality", equality)
    assert armature > 1e-3  # the cross terms matter on these arms
    assert equality < 1e-4  # measured 7e-6 .. 7e-5: the equality's softness
    assert _worst(without_cross_terms(desc, held), desc, "armature", seed=5) < 1e-9


def test_an_unphysical_rotor_is_refused() -> None:
    desc = with_transverse(load_description(ROBOTS_DIR / "5r_mixed.yaml"), ratio=0.0)
    with pytest.raises(DescriptionError) as info:
        mjcf_model(desc)
    text = str(info.value)
    assert "\n" not in text and "5r_mixed.yaml" in text
    assert "joints[0].motor.rotor_transverse_inertia" in text


_SHAPES_URDF = """<robot name="shapes">
  <link name="base"><visual><geometry><box size="0.2 0.2 0.1"/></geometry></visual></link>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0 0 0.01" rpy="0 0 1.5707963267948966"/>
      <geometry><mesh filename="package://shapes_description/meshes/arm.stl" scale="2 1 1"/>
      </geometry></visual>
    <visual><geometry><mesh filename="meshes/arm.dae"/></geometry></visual>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="1"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry></visual>
  </link>
  <link name="hand"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="3"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/></joint>
  <joint name="wrist_mount" type="fixed"><parent link="fore"/><child link="hand"/>
    <origin xyz="0.3 0 0"/></joint>
</robot>
"""


def _tetrahedron_stl() -> bytes:
    """A binary STL of the unit tetrahedron."""
    import struct

    p = [(0.0, 0.0, 0.0), (0.1, 0.0, 0.0), (0.0, 0.1, 0.0), (0.0, 0.0, 0.1)]
    faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    data = b"\0" * 80 + struct.pack("<I", len(faces))
    for f in faces:
        data += struct.pack("<3f", 0.0, 0.0, 0.0)
        for i in f:
            data += struct.pack("<3f", *p[i])
        data += b"\0\0"
    return data


def test_urdf_shapes_are_drawn_and_weigh_nothing(tmp_path: Any) -> None:
    """A link's URDF visuals (an STL mesh found through package://, primitives, a fixed child's
    sphere merged into its parent) become MuJoCo geoms; a COLLADA mesh MuJoCo cannot read is
    left out; the accelerations are the project's still (the shapes have no mass)."""
    pkg = tmp_path / "shapes_description"
    (pkg / "meshes").mkdir(parents=True)
    (pkg / "meshes" / "arm.stl").write_bytes(_tetrahedron_stl())
    (pkg / "urdf").mkdir()
    (pkg / "urdf" / "shapes.urdf").write_text(_SHAPES_URDF)
    sidecar = tmp_path / "shapes.yaml"
    sidecar.write_text(
        "name: shapes\nurdf: shapes_description/urdf/shapes.urdf\nbase: base\ntip: hand\n"
        "gravity: [0, 0, -9.81]\nactuators:\n"
        "  shoulder: {motor: {rotor_inertia: 1e-4, rotor_transverse_inertia: 6e-5, "
        "gear_ratio: 50}}\n"
        "  elbow: {elastic: true, stiffness: 500, motor: {rotor_inertia: 1e-4, "
        "rotor_transverse_inertia: 6e-5, gear_ratio: 50}}\n"
    )
    desc = load_description(sidecar)
    assert [v.kind for v in desc.base_visuals] == ["box"]
    upper, fore = desc.joints
    (mesh,) = upper.visuals  # the .dae is left out
    assert mesh.kind == "mesh" and mesh.size == (2.0, 1.0, 1.0)
    assert mesh.file == str((pkg / "meshes" / "arm.stl").resolve())
    assert [v.kind for v in fore.visuals] == ["cylinder", "sphere"]  # the hand merged in
    assert fore.visuals[1].translation == (0.3, 0.0, 0.0)
    mjcf = mjcf_model(desc)
    model = mujoco.MjModel.from_xml_string(mjcf.xml)
    assert model.nmesh == 1
    kinds = [int(t) for t in model.geom_type]
    assert kinds.count(int(mujoco.mjtGeom.mjGEOM_MESH)) == 1
    assert kinds.count(int(mujoco.mjtGeom.mjGEOM_BOX)) == 1
    assert kinds.count(int(mujoco.mjtGeom.mjGEOM_CYLINDER)) == 3  # the shape and two rotors
    assert _worst(desc, desc, "auto", seed=6) < 1e-9
