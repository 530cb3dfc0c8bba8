"""The closed loop's fixed-step RK4 step as one CasADi graph.

Code generation emits it (``<name>_rk4_step`` and the fused straight-line rollout step) and
the Python reference loop of ``mixedctl.sim.simulate`` calls it, so both integrate the same
graph; it lives in the control stage so that generating code never imports a simulator.
"""

from __future__ import annotations

import casadi as ca

from .controller import Controller

__all__ = ["rk4_step_function"]


def rk4_step_function(
    controller: Controller, closed_loop: ca.Function | None = None
) -> ca.Function:
    """``(X_next, tau) = step(X, ref0, ref_half, ref1, gains, h)``, one RK4 step.

    ``X = (x, xi)`` is the closed-loop state (plant, compensator); ``ref*`` are the desired
    jets ``(N, L+1)`` at ``t``, ``t + h/2`` and ``t + h``; ``h`` the step [s]; ``tau`` is the
    torque at the start of the step (joint order, N m or N). ``closed_loop``: the closed-loop
    Function to call (default ``controller.f_closed_loop``).
    """
    f = controller.f_closed_loop if closed_loop is None else closed_loop
    n, length = controller.model.n_joints, controller.chain_length
    big_x = ca.MX.sym("X", controller.n_state)
    refs = [ca.MX.sym(name, n, length + 1) for name in ("ref0", "ref_half", "ref1")]
    gains = ca.MX.sym("gains", n, length)
    h = ca.MX.sym("h")
    k1, tau0 = f(big_x, refs[0], gains)
    k2, _ = f(big_x + h / 2 * k1, refs[1], gains)
    k3, _ = f(big_x + h / 2 * k2, refs[1], gains)
    k4, _ = f(big_x + h * k3, refs[2], gains)
    x_next = big_x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    name = f"{controller.model.desc.name}_rk4_step"
    return ca.Function(
        name,
        [big_x, *refs, gains, h],
        [x_next, tau0],
        ["X", "ref0", "ref_half", "ref1", "gains", "h"],
        ["X_next", "tau"],
    )
