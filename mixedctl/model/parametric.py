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

from .description import RobotDescription
from .inertial import inertial_graphs
from .inertial_values import InertialValues
from .linalg import ldl_solve

__all__ = [
    "PARAMETER_GROUPS",
    "ParametricPlant",
    "build_parametric_plant",
    "friction_torque",
    "parameter_vector",
]

PARAMETER_GROUPS = ("mass", "inertia", "rotor", "stiffness", "viscous", "coulomb", "damping")
_NOMINAL = {"mass": 1.0, "inertia": 1.0, "rotor": 1.0, "stiffness": 1.0, "viscous": 0.0,
            "coulomb": 0.0, "damping": 0.0}  # fmt: skip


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
    coulomb_speed: float = 1e-3,
) -> NDArray[np.float64]:
    """``p`` for the given factors and coefficients (``None``: nominal), per joint."""
    n = desc.n_joints
    given = {"mass": mass, "inertia": inertia, "rotor": rotor, "stiffness": stiffness,
             "viscous": viscous, "coulomb": coulomb, "damping": damping}  # fmt: skip
    rows = [np.full(n, _NOMINAL[g]) if given[g] is None else np.asarray(given[g], dtype=float)
            for g in PARAMETER_GROUPS]  # fmt: skip
    tail = [payload_mass, *payload_com, coulomb_speed]
    return np.concatenate([np.stack(rows, axis=1).ravel(), np.asarray(tail, dtype=float)])


def build_parametric_plant(desc: RobotDescription) -> ParametricPlant:
    """Build ``x_dot(x, tau, p)`` (see the module docstring)."""
    n = desc.n_joints
    rigid, elastic = desc.rigid_indices, desc.elastic_indices
    n_e = len(elastic)
    groups = len(PARAMETER_GROUPS)
    p = ca.SX.sym("p", groups * n + 5)
    per = {g: [p[groups * i + k] for i in range(n)] for k, g in enumerate(PARAMETER_GROUPS)}
    m_pay, r_pay, v_s = p[groups * n], p[groups * n + 1 : groups * n + 4], p[groups * n + 4]
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    theta, thetad = ca.SX.sym("theta", n_e), ca.SX.sym("thetad", n_e)
    values = InertialValues(
        link_mass=tuple(j.link.mass * per["mass"][i] for i, j in enumerate(desc.joints)),
        inertia_factor=tuple(per["inertia"]),
        rotor_inertia=tuple(j.motor.rotor_inertia * per["rotor"][i]
                            for i, j in enumerate(desc.joints)),
        payload_mass=m_pay,
        payload_com=(r_pay[0], r_pay[1], r_pay[2]),
    )  # fmt: skip
    graphs = inertial_graphs(desc, q=q, qd=qd, theta=theta, thetad=thetad, values=values,
                             params=p)  # fmt: skip
    tau = ca.SX.sym("tau", n)
    force = ca.SX.zeros(n + n_e, 1)
    for i in rigid:  # the motor turns with the link: its friction acts on qd
        force[i] = tau[i] - friction_torque(per, i, qd[i], v_s)
    for col, i in enumerate(elastic):
        k_i = (desc.joints[i].stiffness or 0.0) * per["stiffness"][i]
        spring = k_i * (q[i] - theta[col]) + per["damping"][i] * (qd[i] - thetad[col])
        force[i] = -spring
        force[n + col] = tau[i] + spring - friction_torque(per, i, thetad[col], v_s)
    g_z = ca.vertcat(graphs.g, ca.SX.zeros(n_e, 1))
    zdd = ldl_solve(graphs.m_hat, force - graphs.c_z - g_z)
    x = ca.vertcat(q, theta, qd, thetad)
    f = ca.Function(f"{desc.name}_x_dot_p", [x, tau, p], ca.cse([ca.vertcat(qd, thetad, zdd)]),
                    ["x", "tau", "p"], ["x_dot"])  # fmt: skip
    names = tuple(f"{g}[{j.name}]" for j in desc.joints for g in PARAMETER_GROUPS)
    names += ("payload_mass", "payload_com[x]", "payload_com[y]", "payload_com[z]",
              "coulomb_speed")  # fmt: skip
    return ParametricPlant(f_x_dot=f, names=names, nominal=parameter_vector(desc))


def friction_torque(per: dict[str, list[ca.SX]], i: int, speed: ca.SX, v_s: ca.SX) -> ca.SX:
    """Motor friction torque opposing ``speed``: viscous plus smoothed Coulomb [N m].

    The Coulomb level is smoothed as ``F_c v / sqrt(v^2 + v_s^2)``, a sigmoid like
    ``tanh(v / v_s)`` with the same slope at rest, made of operations the batched loop runs in
    SIMD lanes with the one-sample loop's rounding (``lanes_c``): ``tanh`` is a call.
    """
    return per["viscous"][i] * speed + per["coulomb"][i] * speed / ca.sqrt(speed**2 + v_s**2)
