"""An independent reference for the parametric plant (``mixedctl.model.parametric``).

The graph shares none of the library's compact forms: ``M_hat(q; p)`` is summed body by body
from the Jacobians of the world kinematics, and the Coriolis terms are the Christoffel terms of
all of ``M_hat`` in ``(q, theta)``. It is the construction the library used before the plant
moved onto ``inertial.py``'s compact forms. It shares the parameter layout and the applied
forces (springs, friction) with the library; those are checked by the dissipation test.
"""

from __future__ import annotations

import casadi as ca

from mixedctl.model.description import RobotDescription
from mixedctl.model.inertial import motor_map
from mixedctl.model.kinematics import forward_kinematics
from mixedctl.model.parametric import applied_forces, plant_function, plant_symbols

__all__ = ["reference_parametric_plant"]


def reference_parametric_plant(desc: RobotDescription) -> ca.Function:
    """``x_dot(x, tau, p)`` built body by body (see the module docstring)."""
    n, n_e = desc.n_joints, len(desc.elastic_indices)
    sym = plant_symbols(desc)
    per, q = sym.per, sym.q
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
    point_mass(sym.payload_mass, kin.origins[n] + ca.mtimes(kin.rotations[n], sym.payload_com))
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
        if motor.rotor_transverse_inertia and motor.link > 0:
            # 1/2 I_t (|omega_c|^2 - (a . omega_c)^2): the rotor's spin about a diameter is its
            # carrier's; the rotor is one body, its transverse inertia scaled with its axial one
            jw = kin.omega_jacobians[motor.link]
            i_t = motor.rotor_transverse_inertia * per["rotor"][k]
            b = b + i_t * (ca.mtimes(jw.T, jw) - ca.mtimes(h.T, h))
        if desc.model != "reduced":
            s[:, k] = i_m * motor.gear_ratio * h.T
        j_diag.append(i_m * motor.gear_ratio**2)
    a_map = motor_map(desc)
    j_mat = ca.diag(ca.vertcat(*j_diag))
    m_hat = ca.mtimes([a_map.T, ca.vertcat(ca.horzcat(b, s), ca.horzcat(s.T, j_mat)), a_map])
    z, zd = ca.vertcat(q, sym.theta), ca.vertcat(sym.qd, sym.thetad)
    momentum = ca.mtimes(m_hat, zd)
    coriolis = ca.jtimes(momentum, z, zd) - ca.gradient(0.5 * ca.dot(zd, momentum), z)
    g_z = ca.vertcat(ca.gradient(u_g, q), ca.SX.zeros(n_e, 1))
    rhs = applied_forces(desc, sym) - coriolis - g_z
    return plant_function(f"{desc.name}_x_dot_p_ref", sym, m_hat, rhs)
