"""Layer 3: the rigid-body part (links plus rotor masses) against Pinocchio."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from helpers import SHIPPED, assert_allclose, random_state, shipped_model

from mixedctl.model.description import RobotDescription


def _dh_fixed(joint: object) -> pin.SE3:
    """``Rz(theta) Tz(d) Tx(a) Rx(alpha)``: the fixed part of a standard DH transform."""
    j = joint
    rz = pin.SE3(pin.utils.rotate("z", j.theta), np.zeros(3))  # type: ignore[attr-defined]
    tz = pin.SE3(np.eye(3), np.array([0.0, 0.0, j.d]))  # type: ignore[attr-defined]
    tx = pin.SE3(np.eye(3), np.array([j.a, 0.0, 0.0]))  # type: ignore[attr-defined]
    rx = pin.SE3(pin.utils.rotate("x", j.alpha), np.zeros(3))  # type: ignore[attr-defined]
    return rz * tz * tx * rx


def pinocchio_model(desc: RobotDescription) -> pin.Model:
    """Build the same chain in Pinocchio, independently of mixedctl's kinematics."""
    model = pin.Model()
    model.gravity = pin.Motion(np.array(desc.gravity), np.zeros(3))
    parent = 0
    ids: list[int] = [0]
    link_frame: list[pin.SE3] = [pin.SE3.Identity()]  # link frame i w.r.t. its pin joint
    for i, joint in enumerate(desc.joints):
        revolute = joint.type == "revolute"
        if desc.kinematics == "planar":
            prev_len = desc.joints[i - 1].a if i > 0 else 0.0
            placement = pin.SE3(pin.utils.rotate("z", joint.theta), np.array([prev_len, 0, 0.0]))
            jmodel = pin.JointModelRZ() if revolute else pin.JointModelPX()
            body = pin.SE3.Identity()
        else:
            placement = _dh_fixed(desc.joints[i - 1]) if i > 0 else pin.SE3.Identity()
            jmodel = pin.JointModelRZ() if revolute else pin.JointModelPZ()
            body = _dh_fixed(joint)
        parent = model.addJoint(parent, jmodel, placement, joint.name)
        ids.append(parent)
        link_frame.append(body)
        link = joint.link
        inertia = pin.Inertia(link.mass, np.array(link.com), np.array(link.inertia))
        model.appendBodyToJoint(parent, inertia, body)
    for joint in desc.joints:
        motor = joint.motor
        if motor.link > 0 and (motor.rotor_mass > 0.0 or motor.rotor_transverse_inertia > 0.0):
            # the rotor's mass, and its transverse inertia about its centre: what turns with
            # the carrying link (its spin about the axis is the rotor_inertia part, left out)
            a = np.array(motor.axis)
            spin_free = motor.rotor_transverse_inertia * (np.eye(3) - np.outer(a, a))
            point = pin.Inertia(motor.rotor_mass, np.array(motor.position), spin_free)
            model.appendBodyToJoint(ids[motor.link], point, link_frame[motor.link])
    return model


@pytest.mark.parametrize("robot", SHIPPED)
def test_rigid_body_part_matches_pinocchio(robot: str, rng: np.random.Generator) -> None:
    model = shipped_model(robot)
    pmodel = pinocchio_model(model.desc)
    data = pmodel.createData()
    # Rigid-body part: links and rotor masses; rotor spin inertia contributes only B - B_body.
    from dataclasses import replace

    no_spin = replace(
        model.desc,
        joints=tuple(
            replace(j, motor=replace(j.motor, rotor_inertia=0.0)) for j in model.desc.joints
        ),
    )
    from mixedctl.model.dynamics import build_dynamics

    rigid = build_dynamics(no_spin)
    for _ in range(25):
        q, qd = random_state(model, rng)
        m_pin = pin.crba(pmodel, data, q)
        m_pin = np.triu(m_pin) + np.triu(m_pin, 1).T
        nle_pin = pin.nonLinearEffects(pmodel, data, q, qd)
        terms = model.terms_num(q, qd)
        rigid_terms = rigid.terms_num(q, qd)
        assert_allclose(terms["B_body"], m_pin, kind="pinocchio", atol=1e-12)
        assert_allclose(rigid_terms["B"], m_pin, kind="pinocchio", atol=1e-12)
        assert_allclose(rigid_terms["c"] + rigid_terms["g"], nle_pin, kind="pinocchio", atol=1e-12)
