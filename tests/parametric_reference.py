"""An independent reference for the parametric plant (``mixedctl.model.parametric``).

The graph shares none of the library's compact forms: ``M_hat(q; p)`` is summed body by body
from the Jacobians of the world kinematics, and the Coriolis terms are the Christoffel terms of
all of ``M_hat`` in ``(q, theta)``. It is the construction the library used before the plant
moved onto ``inertial.py``'s compact forms (parameter layout: ``PARAMETER_GROUPS``).
"""

from __future__ import annotations

import casadi as ca

from mixedctl.model.description import RobotDescription
from mixedctl.model.inertial import motor_map
from mixedctl.model.kinematics import forward_kinematics
from mixedctl.model.linalg import ldl_solve
from mixedctl.model.parametric import PARAMETER_GROUPS, friction_torque

__all__ = ["reference_parametric_plant"]


def reference_parametric_plant(desc: RobotDescription) -> ca.Function:
    """``x_dot(x, tau, p)`` built body by body (see the module docstring)."""
    n = desc.n_joints
    rigid, elastic = desc.rigid_indices, desc.elastic_indices
    n_e = len(elastic)
    groups = len(PARAMETER_GROUPS)
    p = ca.SX.sym("p", groups * n + 5)
    per = {g: [p[groups * i + k] for i in range(n)] for k, g in enumerate(PARAMETER_GROUPS)}
    m_pay, r_pay, v_s = p[groups * n], p[groups * n + 1 : groups * n + 4], p[groups * n + 4]
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    theta, thetad = ca.SX.sym("theta", n_e), ca.SX.sym("thetad", n_e)
    kin = forward_kinematics(desc, q)
    grav = ca.DM(desc.gravity)
    b = ca.SX.zeros(n, n)
    u_g: ca.SX = ca.SX(0.0)

    def point_mass(mass: ca.SX, point: ca.SX) -> None:
        nonlocal b, u_g
        jv = ca.jacobian(point, q)
        b = b + mass * ca.mtimes(jv.T, jv)
        u_g = u_g - mass * ca.dot(grav, point)

    for i, joint in enumerate(desc.joints, start=1):
        rot, origin, jw = kin.rotations[i], kin.origins[i], kin.omega_jacobians[i]
        point_mass(joint.link.mass * per["mass"][i - 1],
                   origin + ca.mtimes(rot, ca.DM(joint.link.com)))  # fmt: skip
        world = ca.mtimes([rot, ca.DM(joint.link.inertia), rot.T])
        b = b + per["inertia"][i - 1] * ca.mtimes([jw.T, world, jw])
    point_mass(m_pay, kin.origins[n] + ca.mtimes(kin.rotations[n], r_pay))
    s = ca.SX.zeros(n, n)
    j_diag = []
    for k, joint in enumerate(desc.joints):
        motor = joint.motor
        rot, origin = kin.rotations[motor.link], kin.origins[motor.link]
        if motor.rotor_mass > 0.0:
            point_mass(ca.SX(motor.rotor_mass), origin + ca.mtimes(rot, ca.DM(motor.position)))
        h = ca.mtimes(ca.mtimes(rot, ca.DM(motor.axis)).T, kin.omega_jacobians[motor.link])
        i_m = motor.rotor_inertia * per["rotor"][k]
        b = b + i_m * ca.mtimes(h.T, h)
        if desc.model != "reduced":
            s[:, k] = i_m * motor.gear_ratio * h.T
        j_diag.append(i_m * motor.gear_ratio**2)
    a_map = motor_map(desc)
    j_mat = ca.diag(ca.vertcat(*j_diag))
    m_hat = ca.mtimes([a_map.T, ca.vertcat(ca.horzcat(b, s), ca.horzcat(s.T, j_mat)), a_map])
    z, zd = ca.vertcat(q, theta), ca.vertcat(qd, thetad)
    momentum = ca.mtimes(m_hat, zd)
    coriolis = ca.jtimes(momentum, z, zd) - ca.gradient(0.5 * ca.dot(zd, momentum), z)
    g_z = ca.vertcat(ca.gradient(u_g, q), ca.SX.zeros(n_e, 1))
    tau = ca.SX.sym("tau", n)
    force = ca.SX.zeros(n + n_e, 1)
    for i in rigid:  # the motor turns with the link: its friction acts on qd
        force[i] = tau[i] - friction_torque(per, i, qd[i], v_s)
    for col, i in enumerate(elastic):
        k_i = (desc.joints[i].stiffness or 0.0) * per["stiffness"][i]
        spring = k_i * (q[i] - theta[col]) + per["damping"][i] * (qd[i] - thetad[col])
        force[i] = -spring
        force[n + col] = tau[i] + spring - friction_torque(per, i, thetad[col], v_s)
    zdd = ldl_solve(m_hat, force - coriolis - g_z)
    x = ca.vertcat(z, zd)
    return ca.Function(f"{desc.name}_x_dot_p_ref", [x, tau, p], [ca.vertcat(zd, zdd)],
                       ["x", "tau", "p"], ["x_dot"])  # fmt: skip
