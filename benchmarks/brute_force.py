"""Baseline: link jets by nested Lie derivatives (``jtimes``) of the explicit extended system.

The dynamic extension of the paper in its own coordinates, with the tops of the chains set to
zero (they do not enter the link jets below order ``L``); ``qdd_E`` solved explicitly from
(5). ``q^[k+1] = jtimes(q^[k], X, F(X))``: what one writes without the structure.
"""

from __future__ import annotations

import casadi as ca

from mixedctl.control.controller import Controller


def brute_force_jet(c: Controller) -> ca.Function:
    """``X -> (q, q', ..., q^[L-1])`` by nested ``jtimes`` of the explicit drift."""
    model, s, layout = c.model, c.structure, c.layout
    desc = model.desc
    n, n_e = desc.n_joints, s.n_elastic
    rigid, el = list(desc.rigid_indices), list(desc.elastic_indices)
    xi = ca.SX.sym("xi", layout.dim)
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    big_x = ca.vertcat(x, xi)
    stiff = [desc.joints[i].stiffness or 0.0 for i in el]
    # paper coordinates: phi_{i,m} = u_Ei^[m-1], psi_{i,m} = w_Ei^[m-1], zeta_{r,m} = q_r^[m+1]
    u_r = ca.vertcat(*[xi[ch[0]] if ch else 0 for ch in layout.zeta]) if rigid else ca.SX(0, 1)
    w = [xi[layout.psi[i][0]] if layout.psi[i] else ca.SX(0.0) for i in range(n_e)]
    wbar: list[ca.SX] = [ca.SX(0.0)] * n_e
    for i in reversed(range(n_e)):
        acc = w[i]
        for j in s.couplings[i]:
            order = s.r[i]
            term = wbar[j] if order == s.phi_lengths[j] else xi[layout.phi[j][order]]
            acc = acc + s.S_EE[i, j] * term
        wbar[i] = acc / stiff[i]
    u_e = ca.vertcat(*[xi[layout.phi[i][0]] if layout.phi[i] else wbar[i] for i in range(n_e)])
    m_hat = model.M_hat
    qdd = ca.SX.zeros(n)
    for r_pos, i in enumerate(rigid):
        qdd[i] = u_r[r_pos]
    if n_e:
        b_ee = m_hat[el, el]
        rhs = -model.n_hat[el] - ca.mtimes(m_hat[el, n:], u_e)
        for e_pos, i in enumerate(el):
            rhs[e_pos] -= stiff[e_pos] * (model.q[i] - model.theta[e_pos])
        if rigid:
            rhs = rhs - ca.mtimes(m_hat[el, rigid], u_r)
        qdd_e = ca.solve(b_ee, rhs)
        for e_pos, i in enumerate(el):
            qdd[i] = qdd_e[e_pos]
    xi_dot = ca.SX.zeros(layout.dim)
    for chains, tops in ((layout.zeta, None), (layout.phi, wbar), (layout.psi, None)):
        for idx, chain in enumerate(chains):
            for m, k in enumerate(chain):
                if m + 1 < len(chain):
                    xi_dot[k] = xi[chain[m + 1]]
                elif tops is not None:
                    xi_dot[k] = tops[idx]
    drift = ca.vertcat(model.qd, model.thetad, qdd, u_e, xi_dot)
    jets = [model.q]
    for _ in range(c.chain_length - 1):
        jets.append(ca.jtimes(jets[-1], big_x, drift))
    return ca.Function("brute_jet", [x, xi], ca.cse([ca.horzcat(*jets)]))
