"""The plant with its physical parameters as run-time inputs (model errors, friction).

``x_dot = f(x, tau, p)``: the mixed model of ``dynamics.py`` whose link masses and inertias,
rotor inertias and stiffnesses are scaled by factors in ``p``, with a point payload at the tip,
motor viscous and Coulomb friction and spring damping. One compiled function serves every
perturbed plant. The controller keeps the description's nominal values compiled in.

The inertial terms are the compact forms of ``inertial.py``, the description's own, built with
the scaled masses, inertias and rotor inertias and the payload as SX of ``p``: their
coefficients are expressions of ``p`` only, which the batched loop computes once per call, so
a step costs about what the nominal plant's does. The tests hold the graph to a reference
built independently (``M_hat(q; p)`` summed body by body from the Jacobians, the Christoffel
terms of all of ``M_hat``), to descriptions with the perturbed values baked in, and to the
description's plant at the nominal ``p``.

Layout of ``p`` (joint order, ``N`` joints), see :data:`PARAMETER_GROUPS`: per joint the mass
factor, inertia factor, rotor inertia factor, stiffness factor, viscous friction
[N m s/rad], Coulomb friction [N m] and spring damping [N m s/rad]; then the payload mass [kg],
its position in the tip link's frame (3) [m] and the Coulomb smoothing speed [rad/s].
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .description import COULOMB_SPEED, RobotDescription
from .dynamics import smoothed_friction
from .inertial import inertial_graphs
from .inertial_values import InertialValues
from .linalg import fewest_operations, ldl_solve
from .newton_euler import PlantForm, bias_terms

__all__ = [
    "PARAMETER_GROUPS",
    "ParametricPlant",
    "PlantSymbols",
    "applied_forces",
    "build_parametric_plant",
    "drive_friction_coefficients",
    "friction_torque",
    "parameter_vector",
    "plant_function",
    "plant_symbols",
]

PARAMETER_GROUPS = ("mass", "inertia", "rotor", "stiffness", "viscous", "coulomb", "damping")
_NOMINAL = {
    "mass": 1.0,
    "inertia": 1.0,
    "rotor": 1.0,
    "stiffness": 1.0,
    "viscous": 0.0,
    "coulomb": 0.0,
    "damping": 0.0,
}


@dataclass(frozen=True)
class ParametricPlant:
    """The run-time-parameter plant of one robot.

    Attributes:
        f_x_dot: ``x_dot = <robot>_x_dot_p(x, tau, p)``.
        names: a readable name of every entry of ``p``.
        nominal: ``p`` of the description itself (no error, no friction, no payload).
    """

    f_x_dot: ca.Function
    names: tuple[str, ...]
    nominal: NDArray[np.float64]


def drive_friction_coefficients(
    desc: RobotDescription,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The description's drive friction per joint: viscous [N m s/rad] and Coulomb [N m]."""
    pairs = [
        (j.friction.viscous, j.friction.coulomb) if j.friction else (0.0, 0.0) for j in desc.joints
    ]
    return np.array([v for v, _ in pairs]), np.array([c for _, c in pairs])


def parameter_vector(
    desc: RobotDescription,
    *,
    mass: NDArray[np.float64] | None = None,
    inertia: NDArray[np.float64] | None = None,
    rotor: NDArray[np.float64] | None = None,
    stiffness: NDArray[np.float64] | None = None,
    viscous: NDArray[np.float64] | None = None,
    coulomb: NDArray[np.float64] | None = None,
    damping: NDArray[np.float64] | None = None,
    payload_mass: float = 0.0,
    payload_com: tuple[float, float, float] = (0.0, 0.0, 0.0),
    coulomb_speed: float = COULOMB_SPEED,
) -> NDArray[np.float64]:
    """``p`` for the given factors and coefficients (``None``: nominal), per joint.

    The nominal viscous and Coulomb coefficients are the description's drive friction
    (``Joint.friction``); a scenario's unmodeled friction is passed on top of them.
    """
    n = desc.n_joints
    given = {
        "mass": mass,
        "inertia": inertia,
        "rotor": rotor,
        "stiffness": stiffness,
        "viscous": viscous,
        "coulomb": coulomb,
        "damping": damping,
    }
    nominal = {g: np.full(n, _NOMINAL[g]) for g in PARAMETER_GROUPS}
    nominal["viscous"], nominal["coulomb"] = drive_friction_coefficients(desc)
    rows = [
        nominal[g] if given[g] is None else np.asarray(given[g], dtype=float)
        for g in PARAMETER_GROUPS
    ]
    tail = [payload_mass, *payload_com, coulomb_speed]
    return np.concatenate([np.stack(rows, axis=1).ravel(), np.asarray(tail, dtype=float)])


@dataclass(frozen=True)
class PlantSymbols:
    """The symbols of ``x_dot(x, tau, p)``.

    Attributes:
        q, qd: link coordinates and velocities (N, joint order).
        theta, thetad: motor coordinates of the elastic joints and their velocities (N_e).
        tau: motor torques (N).
        p: the parameters (layout: the module docstring).
        per: the entries of ``p`` by group (``PARAMETER_GROUPS``), one per joint.
        payload_mass, payload_com, coulomb_speed: the tail of ``p``.
    """

    q: ca.SX
    qd: ca.SX
    theta: ca.SX
    thetad: ca.SX
    tau: ca.SX
    p: ca.SX
    per: dict[str, list[ca.SX]]
    payload_mass: ca.SX
    payload_com: ca.SX
    coulomb_speed: ca.SX


def plant_symbols(desc: RobotDescription) -> PlantSymbols:
    """Fresh symbols for ``desc``'s parametric plant."""
    n, n_e, groups = desc.n_joints, len(desc.elastic_indices), len(PARAMETER_GROUPS)
    p = ca.SX.sym("p", groups * n + 5)
    per = {g: [p[groups * i + k] for i in range(n)] for k, g in enumerate(PARAMETER_GROUPS)}
    return PlantSymbols(
        q=ca.SX.sym("q", n),
        qd=ca.SX.sym("qd", n),
        theta=ca.SX.sym("theta", n_e),
        thetad=ca.SX.sym("thetad", n_e),
        tau=ca.SX.sym("tau", n),
        p=p,
        per=per,
        payload_mass=p[groups * n],
        payload_com=p[groups * n + 1 : groups * n + 4],
        coulomb_speed=p[groups * n + 4],
    )


def applied_forces(desc: RobotDescription, sym: PlantSymbols) -> ca.SX:
    """Generalized forces in ``(q, theta_E)`` other than inertia and gravity [N m or N].

    Motor torques, motor friction, the springs and their damping.
    """
    n, per, v_s = desc.n_joints, sym.per, sym.coulomb_speed
    q, qd, theta, thetad, tau = sym.q, sym.qd, sym.theta, sym.thetad, sym.tau
    force = ca.SX.zeros(n + len(desc.elastic_indices), 1)
    for i in desc.rigid_indices:  # the motor turns with the link: its friction acts on qd
        force[i] = tau[i] - friction_torque(per, i, qd[i], v_s)
    for col, i in enumerate(desc.elastic_indices):
        k_i = (desc.joints[i].stiffness or 0.0) * per["stiffness"][i]
        spring = k_i * (q[i] - theta[col]) + per["damping"][i] * (qd[i] - thetad[col])
        force[i] = -spring
        force[n + col] = tau[i] + spring - friction_torque(per, i, thetad[col], v_s)
    return force


def plant_function(name: str, sym: PlantSymbols, m_hat: ca.SX, rhs: ca.SX) -> ca.Function:
    """``x_dot(x, tau, p)`` of the plant ``M_hat zdd = rhs`` (LDL^T solve), ``x = (z, zd)``."""
    x = ca.vertcat(sym.q, sym.theta, sym.qd, sym.thetad)
    x_dot = ca.vertcat(sym.qd, sym.thetad, ldl_solve(m_hat, rhs))
    return ca.Function(name, [x, sym.tau, sym.p], ca.cse([x_dot]), ["x", "tau", "p"], ["x_dot"])


def build_parametric_plant(
    desc: RobotDescription, *, form: PlantForm = "fewest"
) -> ParametricPlant:
    """Build ``x_dot(x, tau, p)`` (see the module docstring).

    ``form``: as in ``dynamics.build_dynamics`` (the fewer operations of the Lagrangian and the
    Newton-Euler forms by default).
    """
    sym = plant_symbols(desc)
    per = sym.per
    values = InertialValues(
        link_mass=tuple(j.link.mass * per["mass"][i] for i, j in enumerate(desc.joints)),
        inertia_factor=tuple(per["inertia"]),
        rotor_inertia=tuple(
            j.motor.rotor_inertia * per["rotor"][i] for i, j in enumerate(desc.joints)
        ),
        payload_mass=sym.payload_mass,
        payload_com=(sym.payload_com[0], sym.payload_com[1], sym.payload_com[2]),
        rotor_factor=tuple(per["rotor"]),
    )
    graphs = inertial_graphs(
        desc, q=sym.q, qd=sym.qd, theta=sym.theta, thetad=sym.thetad, values=values, params=sym.p
    )
    applied = applied_forces(desc, sym)
    forms = []
    for terms in bias_terms(
        desc, graphs, q=sym.q, qd=sym.qd, thetad=sym.thetad, values=values, form=form
    ):
        rhs = applied
        for term in terms:
            rhs = rhs - term
        forms.append(plant_function(f"{desc.name}_x_dot_p", sym, graphs.m_hat, rhs))
    f = fewest_operations(forms)
    names = tuple(f"{g}[{j.name}]" for j in desc.joints for g in PARAMETER_GROUPS)
    names += ("payload_mass", "payload_com[x]", "payload_com[y]", "payload_com[z]", "coulomb_speed")
    return ParametricPlant(f_x_dot=f, names=names, nominal=parameter_vector(desc))


def friction_torque(per: dict[str, list[ca.SX]], i: int, speed: ca.SX, v_s: ca.SX) -> ca.SX:
    """Motor friction torque opposing ``speed``: viscous plus smoothed Coulomb [N m].

    :func:`dynamics.smoothed_friction` with joint ``i``'s run-time coefficients.
    """
    return ca.SX(smoothed_friction(per["viscous"][i], per["coulomb"][i], speed, v_s))
