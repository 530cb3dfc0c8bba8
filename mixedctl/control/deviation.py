"""The deviation realization of the controller: the loop computes differences, not values.

Why (measured, ``docs/roundoff.md``): on long elastic chains the link jets ``q^[k]`` that the
direct realization recovers from ``(x, xi)`` are large (``8.5e5`` for ``q^[11]`` of a planar
5E arm mid-move) and come out of sums of still larger terms (compensator states up to
``2.4e8``), so they carry absolute errors of ``1e-10 .. 4e-2``; the pole placement multiplies
those by gains up to ``p^L`` and feeds them back. That is the rounding floor of the tracking.

The same controller, in exact arithmetic, is: the matched state of the desired jet
``X_d = matched(ref)`` (the state whose link jet *is* ``ref``), the state's deviation
``dX = X - X_d``, and every quantity ``w`` of the construction written as ``w(X_d) + dw``
with ``dw = w(X_d + dX) - w(X_d)`` propagated exactly operation by operation
(:func:`split_evaluate`: ``d(ab) = da (b + db) + a db``, ``d(a/b) = (da - (a/b) db) /
(b + db)``, ``d sin a = 2 cos(a + da/2) sin(da/2)``, ...). The tracking error is then
``ref - q_jet(X) = -d q_jet`` exactly (``q_jet(X_d) = ref``), so the pole placement reads
``v = ref^[L] - sum_j k_j d q^[j]``: the feedback sees only small, accurately computed
differences, and the large values enter as a feedforward (the torque, compensator rate and
plant rate along the reference: the inversion-based feedforward of De Luca, ICRA 2000, taken
from the matched state), whose relative rounding the loop does not amplify. The closed loop,
``P`` and the chains are unchanged; only the rounding changes.

It costs 2.5x (2R) to 4.8x (planar 7E) the operations of the direct realization (the
reference values plus the differences), so it is a description key
(``controller: {realization: deviation}``), for the chains whose predicted direct floor
(``roundoff.py``, printed by ``analyze`` and ``simulate``) exceeds what double carries.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import casadi as ca

from .controller import Controller, count_operations, law_function
from .coordinates import deflection_of, in_deflection

__all__ = ["deviation_loop", "feedforward_split", "split_evaluate", "with_realization"]


def _delta_binary(
    op: int, a: ca.SX, b: ca.SX, r: ca.SX, da: ca.SX | None, db: ca.SX | None
) -> ca.SX | None:
    """``op(a + da, b + db) - op(a, b)`` exactly, for ``r = op(a, b)``; ``None`` for 0."""
    if db is None:
        if da is None:
            return None
        if op in (ca.OP_ADD, ca.OP_SUB):
            return da
        if op == ca.OP_MUL:
            return da * b
        if op == ca.OP_DIV:
            return da / b
    elif da is None:
        if op == ca.OP_ADD:
            return db
        if op == ca.OP_SUB:
            return -db
        if op == ca.OP_MUL:
            return a * db
        if op == ca.OP_DIV:
            return -r * db / (b + db)
    else:
        if op == ca.OP_ADD:
            return da + db
        if op == ca.OP_SUB:
            return da - db
        if op == ca.OP_MUL:
            return da * (b + db) + a * db
        if op == ca.OP_DIV:
            return (da - r * db) / (b + db)
    raise NotImplementedError(f"operation {op} in the deviation realization")


def _delta_unary(op: int, a: ca.SX, r: ca.SX, da: ca.SX | None) -> ca.SX | None:
    """``op(a + da) - op(a)`` exactly, for ``r = op(a)``; ``None`` for 0."""
    if da is None:
        return None
    if op == ca.OP_ASSIGN:
        return da
    if op == ca.OP_NEG:
        return -da
    if op == ca.OP_TWICE:
        return 2.0 * da
    if op == ca.OP_SQ:
        return da * (2.0 * a + da)
    if op == ca.OP_SQRT:
        return da / (ca.sqrt(a + da) + r)
    if op == ca.OP_SIN:
        return 2.0 * ca.cos(a + 0.5 * da) * ca.sin(0.5 * da)
    if op == ca.OP_COS:
        return -2.0 * ca.sin(a + 0.5 * da) * ca.sin(0.5 * da)
    if op == ca.OP_INV:
        return -da / (a * (a + da))
    raise NotImplementedError(f"operation {op} in the deviation realization")


_BINARY = {
    ca.OP_ADD: lambda a, b: a + b,
    ca.OP_SUB: lambda a, b: a - b,
    ca.OP_MUL: lambda a, b: a * b,
    ca.OP_DIV: lambda a, b: a / b,
}
_UNARY = {
    ca.OP_ASSIGN: lambda a: a,
    ca.OP_NEG: lambda a: -a,
    ca.OP_TWICE: lambda a: 2.0 * a,
    ca.OP_SQ: lambda a: a * a,
    ca.OP_SQRT: ca.sqrt,
    ca.OP_SIN: ca.sin,
    ca.OP_COS: ca.cos,
    ca.OP_INV: lambda a: 1.0 / a,
}


def _scalars(value: ca.SX) -> list[ca.SX]:
    flat = ca.vec(value)
    return [flat[k] for k in range(flat.numel())]


def split_evaluate(
    f: ca.Function, refs: Sequence[ca.SX], deltas: Sequence[ca.SX | None]
) -> tuple[list[ca.SX], list[ca.SX]]:
    """``f`` at ``refs + deltas`` as ``(f(refs), f(refs + deltas) - f(refs))``, exactly.

    Args:
        f: an SX Function with dense inputs and outputs, built of ``+ - * /``, negation,
            squares, square roots, sines and cosines (what the construction uses).
        refs: the reference inputs (one per input of ``f``).
        deltas: their deviations (``None``: zero, not propagated).

    Returns:
        The outputs at ``refs`` and their deviations (dense, shaped like ``f``'s outputs).
    """
    ins_r = [_scalars(r) for r in refs]
    ins_d = [None if d is None else _scalars(d) for d in deltas]
    work_r: dict[int, ca.SX] = {}
    work_d: dict[int, ca.SX | None] = {}
    out_r = [[ca.SX(0.0)] * f.nnz_out(i) for i in range(f.n_out())]
    out_d = [[ca.SX(0.0)] * f.nnz_out(i) for i in range(f.n_out())]
    for k in range(f.n_instructions()):
        op, i, o = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_INPUT:
            work_r[o[0]] = ins_r[i[0]][i[1]]
            d = ins_d[i[0]]
            work_d[o[0]] = None if d is None else d[i[1]]
        elif op == ca.OP_OUTPUT:
            out_r[o[0]][o[1]] = work_r[i[0]]
            d_out = work_d[i[0]]
            out_d[o[0]][o[1]] = ca.SX(0.0) if d_out is None else d_out
        elif op == ca.OP_CONST:
            work_r[o[0]] = ca.SX(f.instruction_constant(k))
            work_d[o[0]] = None
        elif op in _BINARY:
            a, b = work_r[i[0]], work_r[i[1]]
            r = _BINARY[op](a, b)
            work_d[o[0]] = _delta_binary(op, a, b, r, work_d[i[0]], work_d[i[1]])
            work_r[o[0]] = r
        elif op in _UNARY:
            a = work_r[i[0]]
            r = _UNARY[op](a)
            work_d[o[0]] = _delta_unary(op, a, r, work_d[i[0]])
            work_r[o[0]] = r
        else:
            raise NotImplementedError(f"operation {op} in the deviation realization")

    def shaped(values: list[list[ca.SX]]) -> list[ca.SX]:
        out = []
        for m, vals in enumerate(values):
            if f.nnz_out(m) != f.numel_out(m):
                raise ValueError(f"{f.name()}: output {m} is sparse")
            out.append(ca.reshape(ca.vertcat(*vals), f.size1_out(m), f.size2_out(m)))
        return out

    return shaped(out_r), shaped(out_d)


def _pieces(controller: Controller) -> dict[str, ca.Function]:
    """The construction's functions with the plant state in deflection coordinates."""
    model = controller.model
    return {
        "jet": in_deflection(controller.f_jet, model, state_in=0),
        "matched": in_deflection(controller.f_matched, model, state_in=None, state_out=0),
        "law": in_deflection(law_function(controller), model, state_in=0),
        "y_dot": in_deflection(model.f_x_dot, model, state_in=0, state_out=0),
    }


def _loop_symbols(controller: Controller) -> tuple[ca.SX, ca.SX, ca.SX, ca.SX]:
    """The controller's inputs ``(y, xi, ref, gains)``: ``ref`` is ``N x (L + 1)``."""
    n, length = controller.model.n_joints, controller.chain_length
    return (
        ca.SX.sym("y", controller.model.n_state),
        ca.SX.sym("xi", controller.layout.dim),
        ca.SX.sym("ref", n, length + 1),
        ca.SX.sym("gains", n, length),
    )


def _feedback(
    controller: Controller,
    pieces: dict[str, ca.Function],
    y: ca.SX,
    xi: ca.SX,
    ref: ca.SX,
    gains: ca.SX,
    y_d: ca.SX,
    xi_d: ca.SX,
) -> tuple[ca.SX, ca.SX, ca.SX, ca.SX, ca.SX]:
    """``(tau_d, xi_dot_d, d_tau, d_xi_dot, dy)`` about the matched state ``(y_d, xi_d)``.

    The chain shifts of ``xi_dot_d + d_xi_dot`` are to be replaced by exact copies of ``xi``
    (:func:`_shifted`); ``dy`` is ``y - y_d``.
    """
    length = controller.chain_length
    dy, dxi = y - y_d, xi - xi_d
    _, (d_jet,) = split_evaluate(pieces["jet"], [y_d, xi_d], [dy, dxi])
    dv = -ca.sum2(gains * d_jet)  # ref - q_jet(X) = -d q_jet exactly
    (tau_d, xi_dot_d), (d_tau, d_xi_dot) = split_evaluate(
        pieces["law"], [y_d, xi_d, ref[:, :length], ref[:, length]], [dy, dxi, d_jet, dv]
    )
    return tau_d, xi_dot_d, d_tau, d_xi_dot, dy


def _shifted(controller: Controller, xi_dot: ca.SX, xi: ca.SX) -> ca.SX:
    """``xi_dot`` with the chains' shifts as exact copies of ``xi`` (no rounding)."""
    layout = controller.layout
    for chain in (*layout.zeta, *layout.phi, *layout.psi):
        for m in range(len(chain) - 1):
            xi_dot[chain[m]] = xi[chain[m + 1]]
    return xi_dot


def deviation_loop(controller: Controller) -> tuple[ca.Function, ca.Function, ca.Function]:
    """``(f_controller, f_closed_loop, f_controller_y)`` in the deviation realization.

    Same names, inputs and outputs as the direct ones (``controller.py``), except that the
    closed loop's plant state is in deflection coordinates (``coordinates.py``): the whole
    loop is written in ``y = (q, theta - q_E, qd, thetad - qd_E)``, and ``f_controller``
    (which reads ``x``, as firmware does) forms ``y`` from it first. The values along the
    reference come from the desired jet itself (the law at ``(y_d, ref)``, the plant at
    ``y_d``), never from a jet recovered from a state; the recovery enters only the deviation
    ``d q_jet``, as the factor of small differences.
    """
    model, length, name = controller.model, controller.chain_length, controller.model.desc.name
    y, xi, ref, gains = _loop_symbols(controller)
    pieces = _pieces(controller)
    y_d, xi_d = pieces["matched"](ref[:, :length])
    tau_d, xi_dot_d, d_tau, d_xi_dot, dy = _feedback(
        controller, pieces, y, xi, ref, gains, y_d, xi_d
    )
    tau = tau_d + d_tau
    xi_dot = _shifted(controller, xi_dot_d + d_xi_dot, xi)
    (y_dot_d,), (d_y_dot,) = split_evaluate(pieces["y_dot"], [y_d, tau_d], [dy, d_tau])
    f_controller_y = ca.Function(
        f"{name}_controller_y",
        [y, xi, ref, gains],
        ca.cse([tau, xi_dot]),
        ["y", "xi", "ref", "gains"],
        ["tau", "xi_dot"],
    )
    x = ca.SX.sym("x", model.n_state)
    f_controller = ca.Function(
        f"{name}_controller",
        [x, xi, ref, gains],
        f_controller_y.call([deflection_of(model, x), xi, ref, gains]),
        ["x", "xi", "ref", "gains"],
        ["tau", "xi_dot"],
    )
    big_y = ca.vertcat(y, xi)
    closed = ca.cse([ca.vertcat(y_dot_d + d_y_dot, xi_dot), tau])
    f_closed = ca.Function(
        f"{name}_closed_loop", [big_y, ref, gains], closed, ["X", "ref", "gains"], ["X_dot", "tau"]
    )
    return f_controller, f_closed, f_controller_y


def feedforward_split(controller: Controller) -> tuple[ca.Function, ca.Function]:
    """The deviation controller as ``(f_feedforward, f_feedback)``: reference, then state.

    ``f_feedforward(ref) -> (y_d, xi_d, tau_d, xi_dot_d)`` depends on the reference alone:
    the matched state and the torque and compensator rate along it (the inversion-based
    feedforward). It holds the construction's large terms (a 5R's torque comes out of sums
    far larger than itself), so it is the part to evaluate in double, where the reference is
    planned, while ``f_feedback(y, xi, ref, gains, y_d, xi_d, tau_d, xi_dot_d) -> (tau,
    xi_dot)`` runs in the drive's precision: it computes only differences about the matched
    state, whose rounding scales with the deviation. ``y`` and ``y_d`` are in deflection
    coordinates ``(q, theta - q_E, qd, thetad - qd_E)`` (rad, or m for prismatic joints),
    ``tau_d`` in N m (N), ``ref`` the desired jet ``N x (L + 1)``. Together they give
    ``f_controller_y``'s numbers; the feedback recomputes the reference-side values that its
    differences need, so the two parts hold more operations than the whole (2R 102 + 296
    against 318, 5R 6,898 + 19,209 against 22,377).
    """
    if controller.realization != "deviation":
        raise ValueError("the feedforward split is of the deviation realization")
    model, length, name = controller.model, controller.chain_length, controller.model.desc.name
    y, xi, ref, gains = _loop_symbols(controller)
    pieces = _pieces(controller)
    y_d_out, xi_d_out = pieces["matched"](ref[:, :length])
    tau_d_out, xi_dot_d_out = pieces["law"](y_d_out, xi_d_out, ref[:, :length], ref[:, length])
    f_ff = ca.Function(
        f"{name}_feedforward",
        [ref],
        ca.cse([y_d_out, xi_d_out, tau_d_out, xi_dot_d_out]),
        ["ref"],
        ["y_d", "xi_d", "tau_d", "xi_dot_d"],
    )
    y_d = ca.SX.sym("y_d", model.n_state)
    xi_d = ca.SX.sym("xi_d", controller.layout.dim)
    tau_d = ca.SX.sym("tau_d", model.n_joints)
    xi_dot_d = ca.SX.sym("xi_dot_d", controller.layout.dim)
    _, _, d_tau, d_xi_dot, _ = _feedback(controller, pieces, y, xi, ref, gains, y_d, xi_d)
    outs = ca.cse([tau_d + d_tau, _shifted(controller, xi_dot_d + d_xi_dot, xi)])
    f_fb = ca.Function(
        f"{name}_feedback",
        [y, xi, ref, gains, y_d, xi_d, tau_d, xi_dot_d],
        outs,
        ["y", "xi", "ref", "gains", "y_d", "xi_d", "tau_d", "xi_dot_d"],
        ["tau", "xi_dot"],
    )
    return f_ff, f_fb


def with_realization(controller: Controller, realization: str) -> Controller:
    """``controller`` with its loop functions in ``realization`` (``direct``: unchanged)."""
    if realization == controller.realization:
        return controller
    if realization != "deviation" or controller.realization != "direct":
        raise ValueError(f"cannot turn a {controller.realization} controller {realization}")
    f_controller, f_closed, f_controller_y = deviation_loop(controller)
    return replace(
        controller,
        f_controller=f_controller,
        f_closed_loop=f_closed,
        operations=count_operations(f_controller),
        realization=realization,
        loop_coordinates="deflection",
        f_controller_y=f_controller_y,
    )
