"""The inertial graphs of the mixed model: ``B``, ``S``, ``J``, ``M_hat``, ``c``, ``g``.

Built for inertial values that are numbers (the description's own, ``dynamics.py``) or SX of
run-time parameters (the perturbed plant of ``parametric.py``). Either way the same compact
forms are used: planar chains in relative angles, affine in their sines and cosines
(``planar.py``); spatial chains with ``c`` from the kinetic energy of body velocities, and the
first joint's angle folded out of ``B`` and ``S``. With parameters the coefficients of those
forms are expressions of the parameters only, which the batched loop computes once per call
(``codegen/lanes_c.py``).

Kinetic energy. Links carry their own mass and inertia; the rotor of joint ``j`` adds its
mass as a point mass to the link it sits on and spins about its axis ``a`` with
``omega_s = a^T omega_link + k_r thetadot_j``. Hence (ERRATA) ``I_m k_r^2`` in ``J``,
``I_m k_r a^T J_omega`` in column ``j`` of ``S`` and ``I_m (a^T J_omega)^T (a^T J_omega)`` in
``B``. ``model: reduced`` drops ``S`` (Spong's model). A payload is a point mass fixed in the
tip link's frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .description import RobotDescription
from .inertial_values import InertialValues, Scalar, link_inertia, scaled
from .kinematics import forward_kinematics
from .planar import canonical_affine, planar_kinetic_energy

__all__ = ["InertialGraphs", "InertialValues", "inertial_graphs", "motor_map"]


@dataclass(frozen=True)
class InertialGraphs:
    """The inertial terms in link coordinates ``q`` and motor coordinates ``theta_E``.

    Attributes:
        b_body: link-side inertia of links, rotor masses and payload (N x N).
        b_spin: rotor spin inertia due to link motion (N x N).
        b: ``B = B_body + B_spin``.
        s: motor/link couplings ``S`` (N x N, columns motors).
        j: diagonal ``I_m k_r^2`` (N x N).
        m_hat: ``M^_mixed`` in joint order, coordinates ``(q, theta_E)``.
        t_link: link-side kinetic energy ``1/2 qd^T B qd`` (plus the rigid rotors' cross
            terms) [J], compact graph.
        c: Coriolis and centrifugal terms of the link side (N).
        u_g: gravitational energy [J].
        g: gravity terms (N).
        c_z: Coriolis terms of the full coordinates ``(q, theta_E)``.
    """

    b_body: ca.SX
    b_spin: ca.SX
    b: ca.SX
    s: ca.SX
    j: ca.SX
    m_hat: ca.SX
    t_link: ca.SX
    c: ca.SX
    u_g: ca.SX
    g: ca.SX
    c_z: ca.SX


def motor_map(desc: RobotDescription) -> ca.DM:
    """``(q, theta_E) -> (q, theta_all)``: rigid joints' motors follow their links."""
    n, n_e = desc.n_joints, len(desc.elastic_indices)
    a_map = ca.DM.zeros(2 * n, n + n_e)
    for i in range(n):
        a_map[i, i] = 1.0
    for i in desc.rigid_indices:
        a_map[n + i, i] = 1.0
    for col, i in enumerate(desc.elastic_indices):
        a_map[n + i, n + col] = 1.0
    return a_map


def inertial_graphs(
    desc: RobotDescription,
    *,
    q: ca.SX,
    qd: ca.SX,
    theta: ca.SX,
    thetad: ca.SX,
    values: InertialValues,
    params: ca.SX | None = None,
) -> InertialGraphs:
    """Build the inertial terms for ``values`` (``params``: the symbols ``values`` use)."""
    planar = desc.kinematics == "planar"
    b_body, b_spin, s, j, u_g = _inertia_terms(desc, q, values, with_b=not planar)
    if planar:  # the same matrices in relative angles, affine in their sines and cosines
        energy_p = planar_kinetic_energy(desc, q, qd, values)
        b_body = ca.hessian(energy_p.t_body, qd)[0]
        b_spin = ca.hessian(energy_p.t_spin, qd)[0]
        b_body, b_spin = canonical_affine([b_body, b_spin], energy_p.atoms, params)
        t_link = energy_p.t_body + energy_p.t_spin  # smaller derivatives than qd^T B qd / 2
    else:
        t_link = _link_kinetic_energy(desc, q, qd, values)
        t_link = t_link + _rigid_rotor_cross_terms(desc, s, q, qd)
    a_map = motor_map(desc)
    b = b_body + b_spin
    m_hat = ca.mtimes([a_map.T, ca.vertcat(ca.horzcat(b, s), ca.horzcat(s.T, j)), a_map])
    if planar:
        m_hat = canonical_affine([m_hat], energy_p.atoms, params)[0]
        b_body, b_spin, b, m_hat, t_link = ca.substitute(
            [b_body, b_spin, b, m_hat, t_link], [energy_p.atoms], [energy_p.values]
        )
    # c = d/dt(dT/dqd) at qdd = 0 minus dT/dq (Lagrange), from the compact kinetic energy
    c = ca.jtimes(ca.gradient(t_link, qd), q, qd) - ca.gradient(t_link, q)
    n_e = len(desc.elastic_indices)
    if ca.depends_on(s, q):  # S(q): the motor velocities enter the Coriolis terms too
        c_z = _coriolis(m_hat, ca.vertcat(q, theta), ca.vertcat(qd, thetad))
    else:
        c_z = ca.vertcat(c, ca.SX.zeros(n_e, 1))
    return InertialGraphs(
        b_body=b_body,
        b_spin=b_spin,
        b=b,
        s=s,
        j=j,
        m_hat=m_hat,
        t_link=t_link,
        c=c,
        u_g=u_g,
        g=ca.gradient(u_g, q),
        c_z=c_z,
    )


def _sum_matrices(parts: list[ca.SX], shape: tuple[int, int]) -> ca.SX:
    total = ca.SX.zeros(*shape)
    for part in parts:
        total = total + part
    return total


def _inertia_terms(
    desc: RobotDescription, q: ca.SX, values: InertialValues, *, with_b: bool = True
) -> tuple[ca.SX, ca.SX, ca.SX, ca.SX, ca.SX]:
    """Return ``B_body, B_spin, S, J, U_g`` for link coordinates ``q``.

    With ``with_b=False`` (planar chains, whose ``B`` is built in relative angles) the two
    ``B`` parts are returned as zeros and their Jacobian products are not formed.
    """
    n = desc.n_joints
    kin = forward_kinematics(desc, q)
    grav = ca.DM(desc.gravity)
    body_parts: list[ca.SX] = []
    u_g: ca.SX = ca.SX(0.0)

    def add_mass(mass: Scalar, point: ca.SX) -> None:
        nonlocal u_g
        if with_b:
            jv = ca.jacobian(point, q)
            body_parts.append(mass * ca.mtimes(jv.T, jv))
        u_g = u_g - mass * ca.dot(grav, point)

    for i, joint in enumerate(desc.joints, start=1):
        rot, origin, jw = kin.rotations[i], kin.origins[i], kin.omega_jacobians[i]
        add_mass(values.link_mass[i - 1], origin + ca.mtimes(rot, ca.DM(joint.link.com)))
        if with_b:
            factor, inertia = link_inertia(desc, values, i)
            inertia_world = ca.mtimes([rot, inertia, rot.T])
            jw_i_jw = ca.mtimes([jw.T, inertia_world, jw])
            body_parts.append(ca.SX(scaled(factor, jw_i_jw)))
    if values.has_payload:
        tip = kin.origins[n] + ca.mtimes(kin.rotations[n], ca.vertcat(*values.payload_com))
        add_mass(values.payload_mass, tip)
    spin_parts: list[ca.SX] = []
    s_cols: list[ca.SX] = []
    j_diag: list[Scalar] = []
    for k, joint in enumerate(desc.joints):
        motor, i_m = joint.motor, values.rotor_inertia[k]
        rot, origin = kin.rotations[motor.link], kin.origins[motor.link]
        if motor.rotor_mass > 0.0:
            add_mass(motor.rotor_mass, origin + ca.mtimes(rot, ca.DM(motor.position)))
        h = ca.mtimes(ca.mtimes(rot, ca.DM(motor.axis)).T, kin.omega_jacobians[motor.link])
        spin_parts.append(i_m * ca.mtimes(h.T, h))
        coupling = i_m * motor.gear_ratio * h.T
        s_cols.append(ca.SX.zeros(n, 1) if desc.model == "reduced" else coupling)
        j_diag.append(i_m * motor.gear_ratio**2)
    b_body = _sum_matrices(body_parts, (n, n))
    b_spin = _sum_matrices(spin_parts, (n, n))
    s = ca.horzcat(*s_cols)
    # The inertia metric is invariant under a motion of the whole chain about (along) the
    # first joint axis, so B and S do not depend on q_1: setting it to 0 folds its sines and
    # cosines away (exact, and a large saving in every derived graph).
    zero_first = ca.vertcat(ca.SX(0.0), q[1:]) if n > 1 else ca.SX(0.0)
    b_body, b_spin, s = ca.substitute([b_body, b_spin, s], [q], [zero_first])
    numbers = [v for v in j_diag if isinstance(v, float)]
    if len(numbers) == len(j_diag):
        j_mat = ca.SX(ca.diag(ca.DM(numbers)))
    else:
        j_mat = ca.diag(ca.vertcat(*[ca.SX(v) for v in j_diag]))
    return b_body, b_spin, s, j_mat, u_g


def _link_kinetic_energy(
    desc: RobotDescription, q: ca.SX, qd: ca.SX, values: InertialValues
) -> ca.SX:
    """``1/2 qd^T B(q) qd`` from body velocities (forward mode), much smaller than via ``B``."""
    kin = forward_kinematics(desc, q)
    energy: ca.SX = ca.SX(0.0)

    def translational(mass: Scalar, point: ca.SX) -> ca.SX:
        v = ca.jtimes(point, q, qd)
        return 0.5 * mass * ca.dot(v, v)

    for i, joint in enumerate(desc.joints, start=1):
        rot, origin = kin.rotations[i], kin.origins[i]
        energy = energy + translational(
            values.link_mass[i - 1], origin + ca.mtimes(rot, ca.DM(joint.link.com))
        )
        omega_body = ca.mtimes(rot.T, ca.mtimes(kin.omega_jacobians[i], qd))
        factor, inertia = link_inertia(desc, values, i)
        spin = 0.5 * ca.dot(omega_body, ca.mtimes(inertia, omega_body))
        energy = energy + scaled(factor, spin)
    n = desc.n_joints
    if values.has_payload:
        tip = kin.origins[n] + ca.mtimes(kin.rotations[n], ca.vertcat(*values.payload_com))
        energy = energy + translational(values.payload_mass, tip)
    for k, joint in enumerate(desc.joints):
        motor = joint.motor
        rot, origin = kin.rotations[motor.link], kin.origins[motor.link]
        if motor.rotor_mass > 0.0:
            energy = energy + translational(
                motor.rotor_mass, origin + ca.mtimes(rot, ca.DM(motor.position))
            )
        spin = ca.dot(
            ca.mtimes(rot, ca.DM(motor.axis)), ca.mtimes(kin.omega_jacobians[motor.link], qd)
        )
        energy = energy + 0.5 * values.rotor_inertia[k] * spin**2
    zero_first = ca.vertcat(ca.SX(0.0), q[1:]) if n > 1 else ca.SX(0.0)
    return ca.substitute(energy, q, zero_first)


def _rigid_rotor_cross_terms(desc: RobotDescription, s: ca.SX, q: ca.SX, qd: ca.SX) -> ca.SX:
    """``sum_j qd_j S[:, j]^T qd`` over rigid joints ``j`` whose coupling column varies.

    A rigid joint's motor turns with its link (``thetadot_j = qd_j``), so the rotor's cross
    term ``I_m k_r qd_j a_j^T omega_(j-1)`` of the kinetic energy belongs to the link side:
    with it ``T_link`` is ``1/2 qd^T M_qq qd`` up to constants (``J``), and its
    configuration dependence enters ``c`` and the jets' ``h_E`` (zero for constant columns).
    """
    total: ca.SX = ca.SX(0.0)
    for j in desc.rigid_indices:
        column = s[:, j]
        if ca.depends_on(column, q):
            total = total + qd[j] * ca.dot(column, qd)
    return total


def _coriolis(mass: ca.SX, z: ca.SX, zd: ca.SX) -> ca.SX:
    """``c = Mdot zd - 1/2 d(zd^T M zd)/dz`` for an inertia matrix depending on ``z``."""
    momentum = ca.mtimes(mass, zd)
    mdot_zd = ca.jtimes(momentum, z, zd)
    grad = ca.gradient(0.5 * ca.dot(zd, momentum), z)
    return mdot_zd - grad
