"""The mixed rigid/elastic dynamic model, eqs. (1)-(6) of the paper, as CasADi graphs.

Coordinates. ``q_hat`` (here simply ``q``) are the ``N`` link coordinates in joint order,
``theta`` one motor coordinate per *elastic* joint (reflected through the gear). For a rigid
joint the motor coordinate equals the link coordinate. The paper's reordering
``q = T_q^T q_hat = (q_R, q_E)`` puts rigid joints first; ``perm`` holds it.

The inertial terms (kinetic energy, ``B``, ``S``, ``J``, ``c``, ``g``) are built in
``inertial.py``; this module adds the springs, the plant and the numeric entry points.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .description import COULOMB_SPEED, Joint, RobotDescription
from .inertial import inertial_graphs, motor_map
from .inertial_values import InertialValues
from .linalg import fewest_operations, ldl_solve
from .newton_euler import PlantForm, bias_terms

__all__ = [
    "DynamicsModel",
    "PlantForm",
    "build_dynamics",
    "drive_friction",
    "motor_map",
    "smoothed_friction",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class DynamicsModel:
    """Symbolic model and numeric entry points of one robot.

    Symbols (SX columns): ``q``, ``qd`` (N, joint order), ``theta``, ``thetad`` (N_e).

    Attributes:
        desc: the robot description.
        q: link coordinates symbol.
        qd: link velocities symbol.
        theta: motor coordinates of elastic joints (joint order).
        thetad: their velocities.
        perm: ``T_q^T`` as an index list: rigid joints first, then elastic (joint order).
        B_body: link-side inertia of links and rotor masses (the rigid-body part) (N x N).
        B: ``B(q)`` including rotor spin inertia due to link motion (N x N).
        S: motor/link couplings, rows link coordinates, columns motors (N x N).
        J: diagonal effective motor inertias ``I_m k_r^2`` (N x N).
        K: diagonal stiffness, zero for rigid joints (N x N).
        c: Coriolis and centrifugal terms ``c(q, qd)`` (N).
        g: gravity terms ``g(q)`` (N).
        M_hat: ``M^_mixed(q)`` in joint order, coordinates ``(q, theta)``.
        M_mixed: eq. (3) inertia in coordinates ``(q_R, q_E, theta)``.
        n_hat: ``n(q, qd) = c + g`` in joint order.
        C: Coriolis matrix from Christoffel symbols with ``c = C qd`` (N x N).
        energy: kinetic plus elastic plus gravitational energy of the full state.
        T_link: ``1/2 qd^T B(q) qd`` built from body velocities (compact graph).
        f_x_dot: Function ``x_dot(x, tau)``, plant forward dynamics.
        f_M_mixed: Function ``M_mixed(q)`` (reordered, paper's coordinates).
        f_M_hat: Function ``M_hat(q)`` (joint order).
        f_n: Function ``n(q, qd)`` (joint order).
        f_terms: Function of ``(q, qd)`` returning ``B, S, J, K, c, g, B_body``.
        f_energy: Function ``E(x)`` [J], total energy of the plant state.
    """

    desc: RobotDescription
    q: ca.SX
    qd: ca.SX
    theta: ca.SX
    thetad: ca.SX
    perm: tuple[int, ...]
    B_body: ca.SX
    B: ca.SX
    S: ca.SX
    J: ca.SX
    K: ca.SX
    c: ca.SX
    g: ca.SX
    M_hat: ca.SX
    M_mixed: ca.SX
    n_hat: ca.SX
    C: ca.SX
    energy: ca.SX
    T_link: ca.SX
    f_x_dot: ca.Function
    f_M_mixed: ca.Function
    f_M_hat: ca.Function
    f_n: ca.Function
    f_terms: ca.Function
    f_energy: ca.Function

    @property
    def n_joints(self) -> int:
        """Number of joints ``N``."""
        return self.desc.n_joints

    @property
    def n_elastic(self) -> int:
        """Number of elastic joints ``N_e``."""
        return len(self.desc.elastic_indices)

    @property
    def n_state(self) -> int:
        """Plant state dimension ``2 (N + N_e)``."""
        return 2 * (self.n_joints + self.n_elastic)

    def M_mixed_num(self, q: FloatArray, *, reordered: bool = True) -> FloatArray:
        """Evaluate the mixed inertia matrix.

        Args:
            q: link coordinates in joint order (N,).
            reordered: ``True`` for the paper's coordinates ``(q_R, q_E, theta)``,
                ``False`` for joint order ``(q, theta)``.

        Returns:
            The (N + N_e) square matrix [SI].
        """
        f = self.f_M_mixed if reordered else self.f_M_hat
        return np.asarray(f(np.asarray(q, dtype=float)), dtype=float)

    def n_num(self, q: FloatArray, qd: FloatArray, *, reordered: bool = False) -> FloatArray:
        """Evaluate ``n(q, qd) = c + g`` (joint order, or ``(n_R, n_E)`` when reordered)."""
        value = np.asarray(self.f_n(q, qd), dtype=float).ravel()
        return value[list(self.perm)] if reordered else value

    def x_dot_num(self, x: FloatArray, tau: FloatArray) -> FloatArray:
        """Evaluate the plant dynamics ``x_dot(x, tau)`` with ``x = (q, theta, qd, thetad)``."""
        return np.asarray(self.f_x_dot(x, tau), dtype=float).ravel()

    def terms_num(self, q: FloatArray, qd: FloatArray) -> dict[str, FloatArray]:
        """Evaluate ``B, S, J, K, c, g`` in joint order."""
        out = self.f_terms(q, qd)
        names = self.f_terms.name_out()
        arrays = {k: np.asarray(out[i], dtype=float) for i, k in enumerate(names)}
        return {k: (v.ravel() if k in ("c", "g") else v) for k, v in arrays.items()}


def _christoffel_matrix(mass: ca.SX, q: ca.SX, qd: ca.SX) -> ca.SX:
    """Coriolis matrix ``C_kj = sum_i Gamma_kji qd_i`` (Christoffel symbols of the first kind)."""
    n = q.numel()
    dm = [ca.jacobian(mass[:, j], q) for j in range(n)]  # dm[j][k, i] = dM_kj/dq_i
    c = ca.SX.zeros(n, n)
    for k in range(n):
        for j in range(n):
            acc: ca.SX = ca.SX(0.0)
            for i in range(n):
                gamma = 0.5 * (dm[j][k, i] + dm[i][k, j] - dm[j][i, k])
                acc = acc + gamma * qd[i]
            c[k, j] = acc
    return c


def smoothed_friction(
    viscous: ca.SX | float, coulomb: ca.SX | float, speed: ca.SX, v_s: ca.SX | float
) -> ca.SX | float:
    """Friction opposing ``speed``: ``D v + F_c v / sqrt(v^2 + v_s^2)`` [N m or N].

    The Coulomb level is smoothed, a sigmoid like ``tanh(v / v_s)`` with the same slope at
    rest, made of operations the batched loop runs in SIMD lanes with the one-sample loop's
    rounding (``lanes_c``): ``tanh`` is a call. A coefficient that is the float 0 leaves its
    term out of the graph (the float 0 for none).
    """
    out: ca.SX | float = 0.0
    if not (isinstance(viscous, float) and viscous == 0.0):
        out = viscous * speed
    if not (isinstance(coulomb, float) and coulomb == 0.0):
        out = out + coulomb * speed / ca.sqrt(speed**2 + v_s**2)
    return out


def drive_friction(joint: Joint, speed: ca.SX) -> ca.SX | float:
    """The joint's drive friction at the motor ``speed`` [N m]; the float 0 for none.

    ``description.JointFriction``: the plant subtracts it from the motor's torque and the
    controller adds it to its own, so it cancels exactly.
    """
    f = joint.friction
    if f is None:
        return 0.0
    return smoothed_friction(float(f.viscous), float(f.coulomb), speed, COULOMB_SPEED)


def build_dynamics(desc: RobotDescription, *, form: PlantForm = "fewest") -> DynamicsModel:
    """Build the CasADi graphs of the mixed model.

    Args:
        desc: a validated description.
        form: how the plant's ``x_dot`` gets ``c_z + g_z``: by the Lagrangian graphs
            (``lagrange``), the recursive Newton-Euler algorithm (``newton_euler``), or
            whichever of the two exact forms has fewer operations (``fewest``, the default:
            Newton-Euler on every shipped arm but the 2R, UR5 2,920 -> 1,218).

    Returns:
        The symbolic model with compiled-on-demand CasADi Functions.
    """
    n = desc.n_joints
    rigid, elastic = desc.rigid_indices, desc.elastic_indices
    n_e = len(elastic)
    perm = rigid + elastic
    q = ca.SX.sym("q", n)
    qd = ca.SX.sym("qd", n)
    theta = ca.SX.sym("theta", n_e)
    thetad = ca.SX.sym("thetad", n_e)

    graphs = inertial_graphs(
        desc, q=q, qd=qd, theta=theta, thetad=thetad, values=InertialValues.nominal(desc)
    )
    b_body, b, s, j, m_hat = graphs.b_body, graphs.b, graphs.s, graphs.j, graphs.m_hat
    c, g, u_g, t_link = graphs.c, graphs.g, graphs.u_g, graphs.t_link
    k_diag = [
        jt.stiffness if jt.elastic and jt.stiffness is not None else 0.0 for jt in desc.joints
    ]
    k = ca.SX(ca.diag(ca.DM(k_diag)))
    order = list(perm) + [n + k_ for k_ in range(n_e)]
    m_mixed = m_hat[order, order]

    # Plant: generalized coordinates z = (q, theta_E); full Lagrangian terms.
    z = ca.vertcat(q, theta)
    zd = ca.vertcat(qd, thetad)
    spring = ca.SX.zeros(n + n_e, 1)
    tau = ca.SX.sym("tau", n)
    force = ca.SX.zeros(n + n_e, 1)
    for col, i in enumerate(elastic):
        kk = k_diag[i]
        spring[i] = kk * (q[i] - theta[col])
        spring[n + col] = kk * (theta[col] - q[i])
        force[n + col] = tau[i]
        if desc.joints[i].friction is not None:
            force[n + col] = tau[i] - drive_friction(desc.joints[i], thetad[col])
    for i in rigid:
        force[i] = tau[i]
        if desc.joints[i].friction is not None:
            force[i] = tau[i] - drive_friction(desc.joints[i], qd[i])
    x = ca.vertcat(z, zd)
    forms = []
    for terms in bias_terms(
        desc, graphs, q=q, qd=qd, thetad=thetad, values=InertialValues.nominal(desc), form=form
    ):
        rhs = force
        for term in terms:
            rhs = rhs - term
        zdd = ldl_solve(m_hat, rhs - spring)
        forms.append(
            ca.Function(
                f"{desc.name}_x_dot",
                [x, tau],
                ca.cse([ca.vertcat(zd, zdd)]),
                ["x", "tau"],
                ["x_dot"],
            )
        )
    f_x_dot = fewest_operations(forms)
    elastic_energy = sum(
        (0.5 * k_diag[i] * (q[i] - theta[col]) ** 2 for col, i in enumerate(elastic)),
        ca.SX(0.0),
    )
    energy = 0.5 * ca.dot(zd, ca.mtimes(m_hat, zd)) + u_g + elastic_energy

    f_m_mixed = ca.Function(f"{desc.name}_M_mixed", [q], ca.cse([m_mixed]), ["q"], ["M_mixed"])
    f_m_hat = ca.Function(f"{desc.name}_M_hat", [q], ca.cse([m_hat]), ["q"], ["M_hat"])
    f_n = ca.Function(f"{desc.name}_n", [q, qd], ca.cse([c + g]), ["q", "qd"], ["n"])
    f_terms = ca.Function(
        f"{desc.name}_terms",
        [q, qd],
        [b, s, j, k, c, g, b_body],
        ["q", "qd"],
        ["B", "S", "J", "K", "c", "g", "B_body"],
    )
    f_energy = ca.Function(f"{desc.name}_energy", [x], [energy], ["x"], ["E"])
    return DynamicsModel(
        desc=desc,
        q=q,
        qd=qd,
        theta=theta,
        thetad=thetad,
        perm=perm,
        B_body=b_body,
        B=b,
        S=s,
        J=j,
        K=k,
        c=c,
        g=g,
        M_hat=m_hat,
        M_mixed=m_mixed,
        n_hat=c + g,
        C=_christoffel_matrix(b, q, qd),
        energy=energy,
        T_link=t_link,
        f_x_dot=f_x_dot,
        f_M_mixed=f_m_mixed,
        f_M_hat=f_m_hat,
        f_n=f_n,
        f_terms=f_terms,
        f_energy=f_energy,
    )
