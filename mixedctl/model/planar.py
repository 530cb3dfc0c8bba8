"""Compact kinetic energy of planar chains in relative angles (exact, trig identities applied).

A point of link ``k`` is ``P = sum_a R(phi_a) w_a`` with ``phi_a`` the absolute angle of frame
``a`` and ``w_a`` vectors in that frame (link lengths, prismatic strokes, the point's local
coordinates). With ``u_a = phid_a J w_a + wd_a`` (``J`` the rotation by 90 degrees),

    |Pd|^2 = sum_a |u_a|^2 + 2 sum_{a > b} [cos D_ab (u_a . u_b) + sin D_ab (u_a x u_b)],

``D_ab = phi_a - phi_b`` the sum of the joint angles between the two frames. Only sines and
cosines of relative angles appear (the kinetic energy does not depend on ``q_1``), shared by all
bodies, which makes ``B(q)``, ``n`` and every derived graph much smaller than products of world
rotations.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .description import RobotDescription, carried_inertia
from .inertial_values import InertialValues, scaled

__all__ = ["PlanarEnergy", "canonical_affine", "planar_kinetic_energy"]

_Terms = dict[int, ca.SX]  # angle index -> 2-vector in that frame


def _add(terms: _Terms, index: int, vec: ca.SX) -> _Terms:
    out = dict(terms)
    out[index] = out[index] + vec if index in out else vec
    return out


@dataclass(frozen=True)
class PlanarEnergy:
    """Kinetic energy of a planar chain with its sines and cosines as placeholder symbols.

    Attributes:
        t_body: energy [J] of links and rotor masses, in ``(q, qd, atoms)``.
        t_spin: rotor spin energy due to link motion, ``1/2 I_m (a_z phid_L)^2``.
        atoms: placeholder symbols, one per distinct cosine or sine of a relative angle.
        values: the expressions the atoms stand for (functions of ``q``).
    """

    t_body: ca.SX
    t_spin: ca.SX
    atoms: ca.SX
    values: ca.SX


def canonical_affine(exprs: list[ca.SX], atoms: ca.SX, params: ca.SX | None = None) -> list[ca.SX]:
    """Rewrite expressions affine in ``atoms`` as ``c0 + sum c_t a_t``.

    The coefficients are read exactly from the graph (Jacobian with respect to the atoms, value
    at zero). Without ``params`` they must be constants and are folded to numbers; with
    ``params`` they may be expressions of those symbols (run-time parameters) and stay
    expressions. Entries that are not of that form are returned unchanged.
    """
    out = []
    zero = ca.DM.zeros(atoms.numel())
    for expr in exprs:
        flat = ca.vec(expr)
        jac = ca.jacobian(flat, atoms)
        free = [v for v in ca.symvar(flat) if params is None or not ca.depends_on(v, params)]
        if free and ca.depends_on(jac, ca.vertcat(*free)):
            out.append(expr)
            continue
        coeff: ca.DM | ca.SX = jac
        c0: ca.DM | ca.SX = ca.substitute(flat, atoms, zero)
        if params is None:  # constant coefficients, folded to numbers
            coeff, c0 = ca.evalf(coeff), ca.evalf(c0)
        rebuilt = []
        for r in range(flat.numel()):
            value = ca.SX(_coefficient(c0[r, 0]))
            for t in range(atoms.numel()):
                factor = coeff[r, t]
                if not factor.is_zero():
                    value = value + _coefficient(factor) * atoms[t]
            rebuilt.append(value)
        out.append(ca.reshape(ca.vertcat(*rebuilt), expr.size1(), expr.size2()))
    return out


def _coefficient(entry: ca.DM | ca.SX) -> ca.SX | float:
    """A number as a Python float (folded into the graph), an expression as it is."""
    return float(entry) if isinstance(entry, ca.DM) else entry


def planar_kinetic_energy(
    desc: RobotDescription, q: ca.SX, qd: ca.SX, values: InertialValues
) -> PlanarEnergy:
    """Kinetic energy of a planar chain in relative angles (see the module docstring).

    The motor-velocity terms of the rotors live in ``S`` and ``J``, not here.
    """
    # absolute angles phi_a (a = 0 base) and their rates; offsets per joint
    increments: list[ca.SX] = []
    rates: list[ca.SX] = [ca.SX(0.0)]
    for i, joint in enumerate(desc.joints):
        revolute = joint.type == "revolute"
        increments.append(ca.SX(joint.theta) + (q[i] if revolute else 0.0))
        rates.append(rates[-1] + (qd[i] if revolute else 0.0))
    trig: dict[tuple[int, int], tuple[ca.SX, ca.SX]] = {}
    atoms: list[ca.SX] = []
    trig_values: list[ca.SX] = []

    def relative(a: int, b: int) -> tuple[ca.SX, ca.SX]:
        """cos, sin of phi_a - phi_b = sum of the increments of frames b+1..a (as atoms)."""
        if (a, b) not in trig:
            angle = sum((increments[j - 1] for j in range(b + 1, a + 1)), ca.SX(0.0))
            pair = (ca.SX.sym(f"cos_{a}_{b}"), ca.SX.sym(f"sin_{a}_{b}"))
            atoms.extend(pair)
            trig_values.extend([ca.cos(angle), ca.sin(angle)])
            trig[(a, b)] = pair
        return trig[(a, b)]

    origins: list[_Terms] = [{}]
    prev_length = 0.0
    for i, joint in enumerate(desc.joints, start=1):
        terms = (
            _add(origins[-1], i - 1, ca.SX(ca.vertcat(prev_length, 0.0)))
            if prev_length
            else origins[-1]
        )
        if joint.type == "prismatic":
            terms = _add(terms, i, ca.vertcat(q[i - 1], 0.0))
        origins.append(terms)
        prev_length = joint.a

    def speed_squared(terms: _Terms) -> ca.SX:
        u: dict[int, ca.SX] = {}
        for a, w in terms.items():
            rot = ca.vertcat(-w[1], w[0]) * rates[a]
            u[a] = rot + ca.jtimes(w, q, qd) if ca.depends_on(w, q) else rot
        keys = sorted(u)
        total: ca.SX = ca.SX(0.0)
        for idx, a in enumerate(keys):
            total = total + ca.dot(u[a], u[a])
            for b in keys[:idx]:
                cos_d, sin_d = relative(a, b)
                cross = u[a][0] * u[b][1] - u[a][1] * u[b][0]
                total = total + 2 * (cos_d * ca.dot(u[a], u[b]) + sin_d * cross)
        return total

    t_body: ca.SX = ca.SX(0.0)
    for k, joint in enumerate(desc.joints, start=1):
        com = ca.SX(ca.vertcat(joint.link.com[0], joint.link.com[1]))
        mass = values.link_mass[k - 1]
        t_body = t_body + 0.5 * mass * speed_squared(_add(origins[k], k, com))
        izz = scaled(values.inertia_factor[k - 1], carried_inertia(desc, k)[2][2])
        t_body = t_body + 0.5 * izz * rates[k] ** 2
    if values.has_payload:
        n = desc.n_joints
        pay = ca.vertcat(values.payload_com[0], values.payload_com[1])
        t_body = t_body + 0.5 * values.payload_mass * speed_squared(_add(origins[n], n, pay))
    t_spin: ca.SX = ca.SX(0.0)
    for k, joint in enumerate(desc.joints):
        motor = joint.motor
        if motor.rotor_mass > 0.0:
            pos = ca.SX(ca.vertcat(motor.position[0], motor.position[1]))
            point = _add(origins[motor.link], motor.link, pos)
            t_body = t_body + 0.5 * motor.rotor_mass * speed_squared(point)
        i_m = values.rotor_inertia[k]
        t_spin = t_spin + 0.5 * i_m * (motor.axis[2] * rates[motor.link]) ** 2
    atom_vec = ca.vertcat(*atoms) if atoms else ca.SX(0, 1)
    value_vec = ca.vertcat(*trig_values) if trig_values else ca.SX(0, 1)
    return PlanarEnergy(t_body=t_body, t_spin=t_spin, atoms=atom_vec, values=value_vec)
