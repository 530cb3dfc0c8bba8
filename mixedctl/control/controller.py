"""Dynamic feedback linearization (Section 3 of the paper, as corrected in ERRATA).

Construction, for the structure of ``structure.py`` (orders ``r_i``, common order ``R``,
chains of ``L = R + 2``):

* Partial feedback linearization (7)-(8): ``qdd_R = u_R``, ``thetadd = u_E``.
* ``f_E = K theta - S_EE u_E`` (12); ``u_E`` gets the ``phi`` chains (13), ``wbar_E`` is
  solved backwards (14) so that ``f_Ei^[r_i] = w_Ei`` (15); ``w_E`` gets the ``psi`` chains
  (17), so that ``f_E^[R] = vbar_E``; the rigid joints get ``zeta`` chains (19),
  ``q_R^[k+1] = zeta_k`` and ``q_R^[R+2] = v_R``.
* The link jets ``q^[k]`` up to ``R + 1`` follow from the implicit equation (5)
  differentiated with the Leibniz rule (``jets.py``): one linear solve per order. The same
  expansion at order ``R`` without its top terms is ``nu`` (21);
  ``vbar_E = B~_RE^T v_R + B_EE v_E + nu`` (22).
* Pole placement (25): ``v_i = q_di^[L] + sum_j k_ij (q_di^[j] - q_i^[j])``.

Compensator coordinates. ``xi = (zeta_R, phi~_E, psi~_E)`` where ``zeta`` is as in (19) and

    phi~_{i,m} = phi_{i,m} - q_Ei^[m+1]          = theta_i^[m+1] - q_Ei^[m+1]
    psi~_{i,m} = psi_{i,m} - K_i q_Ei^[r_i+m-1]   = f_Ei^[r_i+m-1] - K_i q_Ei^[r_i+m-1]

i.e. the paper's states measured from the link-side jets (deflection-like quantities). This
change of compensator coordinates keeps the form (24), the dimension ``P`` and the closed
loop, and maps the paper's "at rest, compensator zero" start to ``xi = 0`` as well. It
removes a cancellation of the paper's coordinates, where ``f_E^[k] ~ K q_E^[k]`` is stored
and ``B_EE q_E^[k+2]`` recovered as a small difference, which amplifies round-off by about
``K / B_EE`` per pair of derivatives (``(omega_e / |pole|)^(2 N_e - 2)`` in the tracking).
``f_paper_xi`` converts to the paper's coordinates.

Layout of ``xi``: for each rigid joint in chain order its ``R`` entries ``zeta_{r,1..R}``;
then for each elastic joint its ``r_i - 2`` entries ``phi~_{i,1..}``; then for each elastic
joint its ``R - r_i`` entries ``psi~_{i,1..}``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..model.dynamics import DynamicsModel, drive_friction
from .couplings import CouplingJets, motor_couplings
from .decoupling import decoupling_function
from .jets import LinkJets
from .layout import CompensatorLayout, compensator_layout, count_operations
from .structure import Structure, analyze_structure

__all__ = [
    "CompensatorLayout",
    "Controller",
    "build_controller",
    "count_operations",
    "law_function",
]


@dataclass(frozen=True)
class Controller:
    """The dynamic feedback linearizing controller of one robot.

    Attributes:
        model: the dynamic model.
        structure: the structure analysis it follows.
        layout: compensator layout.
        chain_length: ``L = R + 2``, integrators from ``v_i`` to ``q_i``.
        f_controller: ``(tau, xi_dot) = controller(x, xi, ref, gains)`` with ``ref`` the
            desired jet ``(N, L+1)`` (columns ``q_d, q_d', ..., q_d^[L]``, joint order) and
            ``gains`` the ``(N, L)`` coefficients ``k_{i,j}``.
        f_jet: ``qjet = jet(x, xi)``, the link jet ``(N, L)``: ``q, q', ..., q^[L-1]``.
        f_matched: ``(x, xi) = matched(ref)``: the plant and compensator state whose link jet
            equals the desired jet ``ref`` ``(N, L)`` (inverse of the linearizing coordinates).
        f_closed_loop: ``(X_dot, tau) = closed_loop(X, ref, gains)`` with ``X = (x, xi)``.
        f_paper_xi: ``xi_paper = paper_xi(x, xi)``, the compensator in the paper's coordinates.
        operations: scalar operations of ``f_controller``.
        f_decoupling: ``rho = decoupling(q)``, the ratios ``det A_k / det B_EE`` whose zeros
            are the construction's singular configurations (``decoupling.py``); ``None``
            when no coupling enters the solves (no singular configuration).
        realization: ``direct`` or ``deviation`` (how ``f_controller`` and
            ``f_closed_loop`` round; the same controller in exact arithmetic).
        loop_coordinates: the plant part of ``f_closed_loop``'s state ``X``: ``motor``
            (``x`` itself) or ``deflection`` (``(q, theta - q_E, qd, thetad - qd_E)``,
            ``coordinates.py``); ``f_controller``, ``f_jet`` and ``f_matched`` read ``x``.
        f_controller_y: the deviation realization's controller reading the plant state in
            deflection coordinates ``y`` (what firmware with joint torque sensors, or two
            encoders differenced in counts, calls; the form that keeps single precision
            usable, ``docs/roundoff.md``); ``None`` for the direct realization.
    """

    model: DynamicsModel
    structure: Structure
    layout: CompensatorLayout
    chain_length: int
    f_controller: ca.Function
    f_jet: ca.Function
    f_matched: ca.Function
    f_closed_loop: ca.Function
    f_paper_xi: ca.Function
    operations: int
    f_decoupling: ca.Function | None = None
    realization: str = "direct"
    loop_coordinates: str = "motor"
    f_controller_y: ca.Function | None = None

    @property
    def n_state(self) -> int:
        """Closed-loop state dimension: plant plus compensator."""
        return self.model.n_state + self.layout.dim


class _Construction:
    """Shared quantities of the forward (state -> jets) and inverse (jets -> state) maps."""

    def __init__(self, model: DynamicsModel, s: Structure, layout: CompensatorLayout) -> None:
        desc = model.desc
        self.model, self.s, self.layout = model, s, layout
        self.n = desc.n_joints
        self.rigid = list(desc.rigid_indices)
        self.el = list(desc.elastic_indices)
        self.stiff = [desc.joints[i].stiffness or 0.0 for i in self.el]
        self.s_ee = s.S_EE
        self.mc = motor_couplings(model) if self.el else None
        # S(q) in the elastic motors' columns (beyond the paper): their jets enter every order
        self.varying = self.mc is not None and self.mc.varying

    def coupling_jets(self) -> CouplingJets | None:
        """Fresh jets of ``S_EE(q(t))`` and ``C_EE`` (``None`` for constant couplings)."""
        if not self.varying:
            return None
        assert self.mc is not None
        partners = [self.s.partners(i) for i in range(len(self.el))]
        return CouplingJets(self.model, self.mc, partners)

    def coupling(self, cj: CouplingJets | None, q_coeffs: list[ca.SX]) -> ca.SX:
        """``S_EE`` at the configuration of ``q_coeffs[0]`` (a constant when it is one)."""
        return ca.SX(ca.DM(self.s_ee)) if cj is None else cj.top(q_coeffs)

    def coupling_matrix(self, k: int, s_ee: ca.SX) -> ca.SX:
        """``S_EE`` entries that enter ``f_E^[k]`` through ``u_E^[k]`` (rows with ``k < r_i``)."""
        n_e = len(self.el)
        mat = ca.SX.zeros(n_e, n_e)
        for i in range(n_e):
            if k < self.s.r[i]:
                for j in self.s.couplings[i]:
                    mat[i, j] = s_ee[i, j]
        return mat


def build_controller(model: DynamicsModel, structure: Structure | None = None) -> Controller:
    """Build the controller graphs.

    The steps: the link jets ``q^[k]`` from the state and the compensator
    (:func:`_link_jets`), pole placement (25), the compensator chains (13), (14), (17), (19)
    (:func:`_compensator_chains`), the inverse-dynamics torque (7)-(8), (22) (:func:`_torque`)
    and the exported CasADi Functions (:func:`_functions`).

    Args:
        model: the dynamic model (``S`` constant, or depending on ``q``: ``couplings.py``).
        structure: its structure analysis (computed when omitted).

    Returns:
        The controller, with CasADi Functions named ``<robot>_controller`` etc.
    """
    s = structure if structure is not None else analyze_structure(model)
    layout = compensator_layout(model, s)
    c = _Construction(model, s, layout)
    length = s.chain_length
    xi = ca.SX.sym("xi", layout.dim)
    ref = ca.SX.sym("ref", c.n, length + 1)
    gains = ca.SX.sym("gains", c.n, length)
    jets = LinkJets(model) if c.el else None
    cj = c.coupling_jets()
    q_coeffs = _link_jets(c, xi, jets, cj)
    q_jet = ca.horzcat(*[math.factorial(k) * q_coeffs[k] for k in range(length)])
    # pole placement (25)
    v = ref[:, length] + ca.sum2(gains * (ref[:, :length] - q_jet))
    xi_dot, u_r, u_e_dev = _compensator_chains(c, xi, q_coeffs, v, jets, cj)
    tau = _torque(c, q_coeffs, u_r, u_e_dev)
    return _functions(c, xi=xi, ref=ref, gains=gains, q_coeffs=q_coeffs, q_jet=q_jet,
                      tau=tau, xi_dot=xi_dot)  # fmt: skip


def law_function(controller: Controller) -> ca.Function:
    """``(tau, xi_dot) = law(x, xi, jet, v)``: the chains and torques given the link jet.

    ``jet`` is ``(N, L)`` (``q .. q^[L-1]``; its first two columns are not read: ``q, qd``
    come from ``x``) and ``v`` the linearizing input (``N``). The direct controller is this
    law at the jet recovered from ``(x, xi)``; the deviation realization (``deviation.py``)
    evaluates it along the desired jet itself.
    """
    model, s = controller.model, controller.structure
    c = _Construction(model, s, controller.layout)
    length = s.chain_length
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    xi = ca.SX.sym("xi", controller.layout.dim)
    jet = ca.SX.sym("jet", c.n, length)
    v = ca.SX.sym("v", c.n)
    q_coeffs = [model.q, model.qd] + [jet[:, k] * (1.0 / math.factorial(k))
                                      for k in range(2, length)]  # fmt: skip
    jets = LinkJets(model) if c.el else None
    if jets is not None:
        jets.rest(q_coeffs, 0)  # advances the jets' Taylor graphs to B~_E(q)
    xi_dot, u_r, u_e_dev = _compensator_chains(c, xi, q_coeffs, v, jets, c.coupling_jets())
    tau = _torque(c, q_coeffs, u_r, u_e_dev)
    return ca.Function(f"{model.desc.name}_law", [x, xi, jet, v], ca.cse([tau, xi_dot]),
                       ["x", "xi", "jet", "v"], ["tau", "xi_dot"])  # fmt: skip


def _qder(q_coeffs: list[ca.SX], i: int, k: int) -> ca.SX:
    """``q_i^[k]`` from the normalized coefficients ``Q[k] = q^[k] / k!``."""
    return math.factorial(k) * q_coeffs[k][i]


def _link_jets(
    c: _Construction, xi: ca.SX, jets: LinkJets | None, cj: CouplingJets | None
) -> list[ca.SX]:
    """Link jets ``Q[k] = q^[k] / k!`` (joint order, ``k = 0 .. R+1``) from ``(x, xi)``.

    Order by order from the implicit equation (5): the rigid joints' ``q^[k+2]`` are the
    ``zeta`` states, the elastic joints' come from one linear solve of ``f_E^[k]`` expressed
    through the deflection-like states (``phi~``, ``psi~``). With ``S(q)`` the solve's matrix
    ``B_EE + S_EE^(k)`` depends on ``q`` and the lower coupling terms of ``G^[k]`` enter.
    """
    model, s, layout = c.model, c.s, c.layout
    n_e, rigid, el = len(c.el), c.rigid, c.el
    q_coeffs: list[ca.SX] = [model.q, model.qd]

    def theta(j: int, m: int) -> ca.SX:  # theta_j^[m], m < r_j, from the state
        if m < 2:
            return model.theta[j] if m == 0 else model.thetad[j]
        return xi[layout.phi[j][m - 2]] + _qder(q_coeffs, el[j], m)

    for k in range(s.R):
        coeff = ca.SX.zeros(c.n)
        for r_pos, i in enumerate(rigid):
            coeff[i] = xi[layout.zeta[r_pos][k]] * (1.0 / math.factorial(k + 2))
        assert jets is not None
        rest = jets.rest([*q_coeffs, coeff], k)
        s_ee = c.coupling(cj, q_coeffs)
        dev = []  # f_Ei^[k] - K_i q_Ei^[k] without the couplings' q^[k+2] terms
        for i in range(n_e):
            if k < s.r[i]:
                if k == 0:
                    d_i = model.theta[i] - model.q[el[i]]
                elif k == 1:
                    d_i = model.thetad[i] - model.qd[el[i]]
                else:
                    d_i = xi[layout.phi[i][k - 2]]
                value = c.stiff[i] * d_i
                for j in s.couplings[i]:
                    value = value - s_ee[i, j] * xi[layout.phi[j][k]]
                if cj is not None:
                    value = value - cj.lower(q_coeffs, i, k, theta)
            else:
                value = xi[layout.psi[i][k - s.r[i]]]
            dev.append(value)
        b_e = jets.B_E
        rhs = ca.vertcat(*dev) - rest
        if rigid:
            rhs = rhs - ca.mtimes(b_e[:, rigid], math.factorial(k + 2) * coeff[rigid])
        q_e_top = _solve(b_e[:, el] + c.coupling_matrix(k, s_ee), rhs)
        for e_pos, i in enumerate(el):
            coeff[i] = q_e_top[e_pos] * (1.0 / math.factorial(k + 2))
        q_coeffs.append(coeff)
    return q_coeffs


def _solve(a: ca.SX, b: ca.SX) -> ca.SX:
    """``a^-1 b``; a constant ``a`` (the 2R's ``B_EE``) is inverted once, here.

    Division by a model constant is written as a multiplication by its reciprocal throughout
    the controller (``1 / k!``, ``1 / K_i``, a constant pivot): the reciprocal is a model
    constant rounded once, like every other, and the generated code multiplies instead of
    dividing on the step's critical path (the 2R's fused step: 24 fewer divisions).
    """
    if a.is_constant():
        matrix = np.array(ca.DM(a))
        if np.linalg.cond(matrix) < 1e12:
            return ca.mtimes(ca.SX(ca.DM(np.linalg.inv(matrix))), b)
    return ca.solve(a, b)


def _integrator_chain(xi: ca.SX, xi_dot: ca.SX, chain: tuple[int, ...], top: ca.SX) -> ca.SX:
    """Set ``xi_dot`` along one chain of integrators fed by ``top``; return its output.

    The output is the chain's first state (``top`` itself for an empty chain).
    """
    for m, idx in enumerate(chain):
        xi_dot[idx] = xi[chain[m + 1]] if m + 1 < len(chain) else top
    return xi[chain[0]] if chain else top


def _compensator_chains(
    c: _Construction,
    xi: ca.SX,
    q_coeffs: list[ca.SX],
    v: ca.SX,
    jets: LinkJets | None,
    cj: CouplingJets | None,
) -> tuple[ca.SX, list[ca.SX], list[ca.SX]]:
    """The compensator dynamics and the inputs it delivers, from ``v`` (eqs. (13)-(22)).

    Returns:
        ``xi_dot``; the rigid joints' ``u_R = qdd_R`` (the ``zeta`` chains' outputs);
        ``thetadd_i - qdd_Ei`` per elastic joint (the ``phi~`` chains' outputs).
    """
    s, layout, rigid, el = c.s, c.layout, c.rigid, c.el
    model = c.model
    n_e = len(el)
    v_r, v_e = v[rigid], v[el]
    xi_dot = ca.SX.zeros(layout.dim)
    u_e_dev: list[ca.SX] = []  # thetadd_i - qdd_Ei
    if n_e:
        assert jets is not None
        b_e = jets.B_E
        vbar_dev = jets.rest([*q_coeffs, ca.SX.zeros(c.n)], s.R) + ca.mtimes(b_e[:, el], v_e)
        if rigid:
            vbar_dev = vbar_dev + ca.mtimes(b_e[:, rigid], v_r)  # vbar_E - K q_E^[R]  (22)
        # psi~ chains (17); w_dev_i = w_Ei - K_i q_Ei^[r_i].
        w_dev = [_integrator_chain(xi, xi_dot, layout.psi[i], vbar_dev[i]) for i in range(n_e)]
        # wbar (14), backwards; wbar_dev_i = wbar_Ei - q_Ei^[r_i].
        wbar_dev: list[ca.SX] = [ca.SX(0.0)] * n_e

        def theta(j: int, m: int) -> ca.SX:  # theta_j^[m], m <= r_j (the top: wbar_j)
            if m < 2:
                return model.theta[j] if m == 0 else model.thetad[j]
            dev = wbar_dev[j] if m == s.r[j] else xi[layout.phi[j][m - 2]]
            return dev + _qder(q_coeffs, el[j], m)

        s_ee = c.coupling(cj, q_coeffs)
        for i in reversed(range(n_e)):
            acc = w_dev[i]
            for j in s.couplings[i]:
                acc = acc + s_ee[i, j] * theta(j, s.r[i] + 2)
            if cj is not None:
                acc = acc + cj.lower(q_coeffs, i, s.r[i], theta)
            wbar_dev[i] = acc * (1.0 / c.stiff[i])
        # phi~ chains (13).
        u_e_dev = [_integrator_chain(xi, xi_dot, layout.phi[i], wbar_dev[i]) for i in range(n_e)]
    # zeta chains (19).
    u_r = [_integrator_chain(xi, xi_dot, layout.zeta[r], v_r[r]) for r in range(len(rigid))]
    return xi_dot, u_r, u_e_dev


def _torque(
    c: _Construction, q_coeffs: list[ca.SX], u_r: list[ca.SX], u_e_dev: list[ca.SX]
) -> ca.SX:
    """Torques (7)-(8) in joint order, with ``qdd_E`` from (5) and ``thetadd = u_E``."""
    model, rigid, el = c.model, c.rigid, c.el
    n, n_e = c.n, len(el)
    qdd = ca.SX.zeros(n)
    for r_pos, i in enumerate(rigid):
        qdd[i] = u_r[r_pos]
    for i in el:
        qdd[i] = _qder(q_coeffs, i, 2)
    theta_dd = ca.vertcat(*[qdd[el[e]] + u_e_dev[e] for e in range(n_e)]) if n_e else ca.SX(0, 1)
    m_hat = model.M_hat
    accel = ca.vertcat(qdd, theta_dd)
    tau = ca.SX.zeros(n)
    joints = model.desc.joints
    for i in rigid:
        tau[i] = ca.dot(m_hat[i, :].T, accel) + model.n_hat[i]
        if c.varying:  # the elastic motors' velocities in the rigid rows' Coriolis terms
            assert c.mc is not None
            tau[i] = tau[i] + c.mc.link_terms[i]
        if joints[i].friction is not None:  # the drive's friction, which the plant subtracts
            tau[i] = tau[i] + drive_friction(joints[i], model.qd[i])
    for e_pos, i in enumerate(el):
        spring = c.stiff[e_pos] * (model.theta[e_pos] - model.q[i])
        tau[i] = ca.dot(m_hat[n + e_pos, :].T, accel) + spring
        if c.varying:  # Sdot^T qd of (6) with S(q)
            assert c.mc is not None
            tau[i] = tau[i] + c.mc.motor_terms[e_pos]
        if joints[i].friction is not None:
            tau[i] = tau[i] + drive_friction(joints[i], model.thetad[e_pos])
    return tau


def _functions(
    c: _Construction,
    *,
    xi: ca.SX,
    ref: ca.SX,
    gains: ca.SX,
    q_coeffs: list[ca.SX],
    q_jet: ca.SX,
    tau: ca.SX,
    xi_dot: ca.SX,
) -> Controller:
    """The exported Functions (``<robot>_controller``, ``_jet``, ``_closed_loop``, ...)."""
    model, s, layout, el = c.model, c.s, c.layout, c.el
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    outputs = ca.cse([tau, xi_dot])
    name = model.desc.name
    f_controller = ca.Function(
        f"{name}_controller",
        [x, xi, ref, gains],
        outputs,
        ["x", "xi", "ref", "gains"],
        ["tau", "xi_dot"],
    )
    f_jet = ca.Function(f"{name}_jet", [x, xi], ca.cse([q_jet]), ["x", "xi"], ["qjet"])
    # closed loop inlined (controller and plant share their sines, cosines and terms); the
    # RK4 step calls it, so the generated C holds it once
    big_x = ca.vertcat(x, xi)
    closed = ca.cse([ca.vertcat(model.f_x_dot(x, tau), xi_dot), tau])
    f_closed = ca.Function(
        f"{name}_closed_loop",
        [big_x, ref, gains],
        closed,
        ["X", "ref", "gains"],
        ["X_dot", "tau"],
    )
    xi_paper = ca.SX(xi)
    for i in range(len(el)):
        for m, idx in enumerate(layout.phi[i]):
            xi_paper[idx] = xi[idx] + _qder(q_coeffs, el[i], m + 2)
        for m, idx in enumerate(layout.psi[i]):
            xi_paper[idx] = xi[idx] + c.stiff[i] * _qder(q_coeffs, el[i], s.r[i] + m)
    f_paper = ca.Function(f"{name}_paper_xi", [x, xi], [xi_paper], ["x", "xi"], ["xi_paper"])
    return Controller(
        model=model,
        structure=s,
        layout=layout,
        chain_length=s.chain_length,
        f_controller=f_controller,
        f_jet=f_jet,
        f_matched=_matched_start(c),
        f_closed_loop=f_closed,
        f_paper_xi=f_paper,
        operations=count_operations(f_controller),
        f_decoupling=decoupling_function(model, s, s_ee=None if c.mc is None else c.mc.S_EE),
    )


def _matched_start(c: _Construction) -> ca.Function:
    """Inverse of the linearizing coordinates: desired jet ``(N, L)`` -> ``(x, xi)``.

    Backwards over the elastic joints: ``theta_i^[k] - q_Ei^[k] = (f_Ei^[k] - K_i q_Ei^[k] +
    G_i^[k]) / K_i`` for ``k < r_i`` holds only later joints' motor jets, already known.
    """
    s, layout, el = c.s, c.layout, c.el
    n_e = len(el)
    length = s.chain_length
    jet = ca.SX.sym("ref", c.n, length)
    q_coeffs = [jet[:, k] / math.factorial(k) for k in range(length)]
    xi = ca.SX.zeros(layout.dim)
    for r_pos, i in enumerate(c.rigid):
        for m, idx in enumerate(layout.zeta[r_pos]):
            xi[idx] = jet[i, m + 2]
    theta = ca.SX(jet[el, 0]) if n_e else ca.SX(0, 1)
    thetad = ca.SX(jet[el, 1]) if n_e else ca.SX(0, 1)
    if n_e:
        jets = LinkJets(c.model)
        cj = c.coupling_jets()
        deviations: list[list[ca.SX]] = [[] for _ in range(n_e)]  # theta_j^[m] - q_Ej^[m]

        def theta_jet(j: int, m: int) -> ca.SX:
            return deviations[j][m] + jet[el[j], m]

        f_dev = []  # f_E^[k] - K q_E^[k]
        for k in range(s.R):
            rest = jets.rest(q_coeffs, k)
            f_dev.append(rest + ca.mtimes(jets.B_E, jet[:, k + 2]))
        s_ee = c.coupling(cj, q_coeffs)
        for i in reversed(range(n_e)):
            for k in range(s.r[i]):
                value = f_dev[k][i]
                for j in s.couplings[i]:
                    value = value + s_ee[i, j] * theta_jet(j, k + 2)
                if cj is not None:
                    value = value + cj.lower(q_coeffs, i, k, theta_jet)
                deviation = value / c.stiff[i]  # theta_i^[k] - q_Ei^[k]
                deviations[i].append(deviation)
                if k == 0:
                    theta[i] = jet[el[i], 0] + deviation
                elif k == 1:
                    thetad[i] = jet[el[i], 1] + deviation
                else:
                    xi[layout.phi[i][k - 2]] = deviation
            for m, idx in enumerate(layout.psi[i]):
                xi[idx] = f_dev[s.r[i] + m][i]
    x = ca.vertcat(jet[:, 0], theta, jet[:, 1], thetad)
    name = f"{c.model.desc.name}_matched"
    return ca.Function(name, [jet], ca.cse([x, xi]), ["ref"], ["x", "xi"])
