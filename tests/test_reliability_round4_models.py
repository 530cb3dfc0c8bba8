"""Reliability, fourth round: what a URDF holds reaches the model or is listed, and the MJCF
export runs as it is in MuJoCo, through its own motors.

The URDF's ``<dynamics damping friction>`` are the joint's drive friction (motor side): the
plant subtracts it, the controller adds it (the closed loop is the frictionless one exactly),
the MJCF carries it (read back from MuJoCo), and ``analyze`` lists what the model leaves out.
"""

from __future__ import annotations

import os
import struct
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR, assert_one_line_error

mujoco = pytest.importorskip("mujoco")

from mixedctl.cli import main  # noqa: E402
from mixedctl.control.controller import build_controller  # noqa: E402
from mixedctl.model.description import RobotDescription  # noqa: E402
from mixedctl.model.dynamics import build_dynamics  # noqa: E402
from mixedctl.model.loader import load_description  # noqa: E402
from mixedctl.model.parametric import build_parametric_plant  # noqa: E402
from mixedctl.mujoco.loop import scenario_plant  # noqa: E402
from mixedctl.mujoco.mjcf import mjcf_model  # noqa: E402
from mixedctl.mujoco.plant import MujocoPlant  # noqa: E402
from mixedctl.sampled.inputs import plant_parameters  # noqa: E402
from mixedctl.sampled.scenario import parse_scenario  # noqa: E402

ARM = ROBOTS_DIR / "2r_mixed.yaml"

_URDF = """<robot name="damped">
  <link name="base"/>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
    <visual><geometry>MESH</geometry></visual>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="1"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="camera"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="3"/>
    <dynamics damping="0.05" friction="FRICTION"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/>
    <dynamics damping="0.02" friction="FRICTION" mu_viscous="16"/>
    <safety_controller k_velocity="1"/></joint>
  <joint name="mount" type="fixed"><parent link="base"/><child link="camera"/></joint>
  <gazebo reference="upper"/>
</robot>
"""
_SIDECAR = (
    "name: damped\nurdf: damped.urdf\nbase: base\ntip: fore\ngravity: [0, 0, -9.81]\n"
    "actuators:\n"
    "  shoulder: {motor: {rotor_inertia: 1e-4, rotor_transverse_inertia: 6e-5, gear_ratio: 50}}\n"
    "  elbow: {elastic: true, stiffness: 500, motor: {rotor_inertia: 1e-4, "
    "rotor_transverse_inertia: 6e-5, gear_ratio: 40}}\n"
)


def _arm(folder: Path, *, friction: str = "0.0", mesh: str = '<box size="0.1 0.1 0.1"/>') -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "damped.urdf").write_text(_URDF.replace("FRICTION", friction).replace("MESH", mesh))
    sidecar = folder / "damped.yaml"
    sidecar.write_text(_SIDECAR)
    return sidecar


def _frictionless(desc: RobotDescription) -> RobotDescription:
    return replace(desc, joints=tuple(replace(j, friction=None) for j in desc.joints))


def test_urdf_damping_and_friction_are_the_drive_friction(
    tmp_path: Path, rng: np.random.Generator
) -> None:
    """The plant's x_dot is the frictionless one at the torque less the friction, on the
    motor coordinate (qd of the rigid shoulder, thetad of the elastic elbow)."""
    desc = load_description(_arm(tmp_path, friction="0.3"))
    shoulder, elbow = (j.friction for j in desc.joints)
    assert shoulder is not None and (shoulder.viscous, shoulder.coulomb) == (0.05, 0.3)
    assert elbow is not None and (elbow.viscous, elbow.coulomb) == (0.02, 0.3)
    model, bare = build_dynamics(desc), build_dynamics(_frictionless(desc))
    for _ in range(10):
        x = rng.uniform(-1, 1, 6)  # (q1, q2, theta2, qd1, qd2, thetad2)
        tau = rng.uniform(-3, 3, 2)
        smooth = [v / np.sqrt(v**2 + 1e-6) for v in (x[3], x[5])]
        lost = np.array([0.05 * x[3] + 0.3 * smooth[0], 0.02 * x[5] + 0.3 * smooth[1]])
        want = bare.x_dot_num(x, tau - lost)
        np.testing.assert_allclose(model.x_dot_num(x, tau), want, rtol=1e-13, atol=1e-13)


def test_the_controller_cancels_the_drive_friction_exactly(
    tmp_path: Path, rng: np.random.Generator
) -> None:
    """The closed loop with friction is the frictionless closed loop (the controller adds
    what the plant loses), and its torque differs by the friction alone."""
    desc = load_description(_arm(tmp_path, friction="0.3"))
    with_f, without = (
        build_controller(build_dynamics(desc)),
        build_controller(build_dynamics(_frictionless(desc))),
    )
    n_x, length = with_f.n_state, with_f.chain_length
    gains = np.tile(np.poly(np.full(length, -10.0))[1:][::-1], (2, 1))
    for _ in range(10):
        big_x = rng.uniform(-0.5, 0.5, n_x)
        ref = rng.uniform(-1, 1, (2, length + 1))
        rate_f, tau_f = (np.asarray(v).ravel() for v in with_f.f_closed_loop(big_x, ref, gains))
        rate_0, tau_0 = (np.asarray(v).ravel() for v in without.f_closed_loop(big_x, ref, gains))
        scale = max(1.0, float(np.abs(rate_0).max()))
        assert np.abs(rate_f - rate_0).max() <= 1e-12 * scale
        qd1, thetad2 = big_x[3], big_x[5]
        friction = [0.05 * qd1 + 0.3 * qd1 / np.sqrt(qd1**2 + 1e-6),
                    0.02 * thetad2 + 0.3 * thetad2 / np.sqrt(thetad2**2 + 1e-6)]  # fmt: skip
        np.testing.assert_allclose(tau_f - tau_0, friction, rtol=1e-9, atol=1e-12)


def test_the_mjcf_carries_the_friction_and_mujoco_agrees(
    tmp_path: Path, rng: np.random.Generator
) -> None:
    """Read back from MuJoCo: damping on the rigid joint, D / k_r^2 and F / k_r on the elastic
    joint's rotor hinge; with viscous friction alone MuJoCo's accelerations are the model's."""
    desc = load_description(_arm(tmp_path / "c", friction="0.3"))
    model = mujoco.MjModel.from_xml_string(mjcf_model(desc).xml)
    shoulder, rotor = model.joint("shoulder"), model.joint("rotor_elbow")
    assert model.dof_damping[shoulder.dofadr[0]] == pytest.approx(0.05, rel=1e-15)
    assert model.dof_frictionloss[shoulder.dofadr[0]] == pytest.approx(0.3, rel=1e-15)
    assert model.dof_damping[rotor.dofadr[0]] == pytest.approx(0.02 / 40**2, rel=1e-15)
    assert model.dof_frictionloss[rotor.dofadr[0]] == pytest.approx(0.3 / 40, rel=1e-15)
    viscous = load_description(_arm(tmp_path / "v"))
    dynamics = build_dynamics(viscous)
    plant = MujocoPlant(viscous, mjcf_model(viscous))
    for _ in range(10):
        x, tau = rng.uniform(-1, 1, 6), rng.uniform(-3, 3, 2)
        want = dynamics.x_dot_num(x, tau)
        got = plant.accelerations(x, tau)
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()


def test_analyze_lists_what_the_urdf_holds_and_the_model_leaves_out(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    long_name = "x" * 5000 + ".stl"  # a name the file system refuses: it was a traceback
    sidecar = _arm(tmp_path, mesh=f'<mesh filename="{long_name}"/>')
    assert main(["analyze", str(sidecar)]) == 0
    out = capsys.readouterr().out
    left = [line for line in out.splitlines() if "left out" in line]
    for expected in ("mu_viscous", "<safety_controller>", "<collision>", "camera",
                     "<gazebo>", "cannot be looked up"):  # fmt: skip
        assert any(expected in line for line in left), (expected, left)
    assert "drive friction" in out and "viscous 0.05" in out


def test_the_exported_mjcf_runs_as_it_is_through_its_motors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], rng: np.random.Generator
) -> None:
    """``--mjcf`` alone writes the model without a build (the output folder stays absent);
    the file, loaded as it is, has one motor per joint, and ``ctrl = tau`` gives the
    project's accelerations (the 2R: MuJoCo holds it exactly)."""
    xml, out = tmp_path / "arm.xml", tmp_path / "gen"
    assert main(["mujoco", str(ARM), "--mjcf", str(xml), "--out", str(out)]) == 0
    assert "wrote" in capsys.readouterr().out and not out.exists()
    desc = load_description(ARM)
    model = mujoco.MjModel.from_xml_path(str(xml))
    assert model.nu == desc.n_joints
    data = mujoco.MjData(model)
    dynamics = build_dynamics(desc)
    reference = mjcf_model(desc)
    assert reference.xml == xml.read_text()
    layout = MujocoPlant(desc, reference)  # its qpos/qvel layout: the same file's
    for _ in range(10):
        x, tau = rng.uniform(-1, 1, 6), rng.uniform(-5, 5, 2)
        layout.set_state(x)
        data.qpos[:], data.qvel[:] = layout.data.qpos, layout.data.qvel
        data.ctrl[:] = tau  # the motors, as MuJoCo's tools drive them
        mujoco.mj_forward(model, data)
        assert not data.qfrc_applied.any()
        links = [model.joint(name).dofadr[0] for name in reference.link_joints]
        rotor = model.joint(f"rotor_{desc.joints[1].name}").dofadr[0]
        gear = desc.joints[1].motor.gear_ratio
        got = np.concatenate([x[3:], data.qacc[links], [data.qacc[rotor] / gear]])
        want = dynamics.x_dot_num(x, tau)
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()


def test_the_rotor_mismatch_scales_the_rotor_as_one_body(rng: np.random.Generator) -> None:
    """Both inertias scaled, on MuJoCo and in the project's plant, which then agree (the
    all-elastic UR5: every rotor a body of its own, held exactly); 0.6 on the axial inertia
    alone broke MuJoCo's A + B >= C."""
    desc = load_description(ROBOTS_DIR / "ur5_elastic.yaml")
    sc = parse_scenario({"mismatch": {"rotor_inertia": 0.6}}, "mm.yaml", n_joints=6)
    true_desc, extras = scenario_plant(desc, sc)
    for before, after in zip(desc.joints, true_desc.joints, strict=True):
        assert after.motor.rotor_inertia == pytest.approx(1.6 * before.motor.rotor_inertia)
        assert after.motor.rotor_transverse_inertia == pytest.approx(
            1.6 * before.motor.rotor_transverse_inertia)  # fmt: skip
    plant = MujocoPlant(true_desc, mjcf_model(true_desc, extras=extras))
    f = build_parametric_plant(desc).f_x_dot
    p = plant_parameters(sc, desc)
    for _ in range(5):
        x = np.concatenate([rng.uniform(-1, 1, 12), rng.uniform(-0.5, 0.5, 12)])
        tau = rng.uniform(-5, 5, 6)
        want = np.asarray(f(x, tau, p)).ravel()
        assert np.abs(plant.accelerations(x, tau) - want).max() <= 1e-9 * np.abs(want).max()


def test_mujoco_checks_what_it_can_before_the_build(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A mesh MuJoCo cannot read, a non-finite --plane: one line, nothing built or written."""
    nan = b"\0" * 80 + struct.pack("<I", 1) + struct.pack("<12f", 0, 0, 1, np.nan, *[0.0] * 8)
    flat = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n"
    meshes = {
        "empty.stl": b"",
        "ascii.stl": b"solid x\nendsolid x\n",
        "truncated.stl": b"\0" * 84,
        "nan.stl": nan + b"\0\0",
        "flat.obj": flat,
        "garbage.obj": b"hello\x00 v v f\n",
    }
    for k, (file, data) in enumerate(meshes.items()):
        folder = tmp_path / f"m{k}"
        sidecar = _arm(folder, mesh=f'<mesh filename="{file}"/>')
        (folder / file).write_bytes(data)
        out = folder / "gen"
        assert_one_line_error(capsys, ["mujoco", str(sidecar), "--mjcf", str(folder / "a.xml"),
                                       "--out", str(out)], path=sidecar,
                              message=f"visual mesh {(folder / file).resolve()}",
                              out_dir=out)  # fmt: skip
        assert not (folder / "a.xml").exists()
    out = tmp_path / "gen"
    for plane in ("nan", "inf"):
        assert_one_line_error(capsys, ["mujoco", str(ARM), "--plane", plane, "--out", str(out)],
                              path=Path("--plane"), message="finite", out_dir=out)  # fmt: skip


def _child(code: str, cwd: Path, **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True,
                          env={**os.environ, **env}, timeout=300)  # fmt: skip


def test_an_unknown_mujoco_gl_only_matters_for_rendering(tmp_path: Path) -> None:
    """It raised at MuJoCo's import, before anything was rendered."""
    code = "import sys; from mixedctl.cli import main; sys.exit(main(sys.argv[1:]))"
    args = f"{code}\n".replace("sys.argv[1:]", repr(["mujoco", str(ARM), "--mjcf", "a.xml"]))
    done = _child(args, tmp_path, MUJOCO_GL="bogus")
    assert done.returncode == 0, done.stderr
    still = code.replace("sys.argv[1:]", repr(["mujoco", str(ARM), "--still", "a.png",
                                                "--out", "gen"]))  # fmt: skip
    done = _child(still, tmp_path, MUJOCO_GL="bogus")
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1 and "MUJOCO_GL" in lines[0], lines
    assert not (tmp_path / "gen").exists()  # refused before the build


def test_mujoco_warnings_stay_out_of_the_working_folder(tmp_path: Path) -> None:
    """A diverging plant: MuJoCo wrote MUJOCO_LOG.TXT here and a raw WARNING line."""
    code = f"""
import numpy as np
from mixedctl.model.loader import load_description
from mixedctl.mujoco.mjcf import mjcf_model
from mixedctl.mujoco.plant import MujocoPlant
desc = load_description({str(ARM)!r})
plant = MujocoPlant(desc, mjcf_model(desc))
plant.reset(np.zeros(6))
x = plant.advance(np.full(2, 1e300), period=1e-3, substeps=2)
assert np.all(np.isnan(x))
"""
    done = _child(code, tmp_path)
    assert done.returncode == 0, done.stderr
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert "WARNING" not in done.stdout + done.stderr


def test_a_video_that_would_not_fit_is_refused_up_front() -> None:
    from mixedctl.cli.mujoco import check_video_size
    from mixedctl.errors import MixedctlError

    check_video_size(10.0, source="s.yaml")
    with pytest.raises(MixedctlError, match=r"--video: \d+ frames of 640x480"):
        check_video_size(1e6, source="s.yaml")
