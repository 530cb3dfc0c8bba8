"""The closed loop's fixed-step RK4 step as one CasADi graph.

Code generation emits it (``<name>_rk4_step``) and its increment (the fused straight-line
rollout step), and the Python reference loop of ``mixedctl.sim.simulate`` calls the increment,
so both integrate the same graph; it lives in the control stage so that generating code never
imports a simulator.

The simulators add the increment to the state with compensated (Kahan) summation
(:func:`compensated_add`, and the same four operations in the rollout's C): a double state
accumulates the rounding of every step's sum, which long elastic chains amplify
(``docs/roundoff.md`` measures it).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .controller import Controller

__all__ = ["compensated_add", "rk4_increment_function", "rk4_step_function"]


_INPUTS = ["X", "ref0", "ref_half", "ref1", "gains", "h"]


def _stages(
    controller: Controller, closed_loop: ca.Function | None
) -> tuple[list[ca.MX], ca.MX, ca.MX]:
    """The step's inputs, its increment ``h/6 (k1 + 2 k2 + 2 k3 + k4)`` and ``tau`` at ``t``."""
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
    return [big_x, *refs, gains, h], h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), tau0


def rk4_step_function(
    controller: Controller, closed_loop: ca.Function | None = None
) -> ca.Function:
    """``(X_next, tau) = step(X, ref0, ref_half, ref1, gains, h)``, one RK4 step.

    ``X = (x, xi)`` is the closed-loop state (plant, compensator); ``ref*`` are the desired
    jets ``(N, L+1)`` at ``t``, ``t + h/2`` and ``t + h``; ``h`` the step [s]; ``tau`` is the
    torque at the start of the step (joint order, N m or N). ``closed_loop``: the closed-loop
    Function to call (default ``controller.f_closed_loop``).
    """
    inputs, dx, tau0 = _stages(controller, closed_loop)
    return ca.Function(
        f"{controller.model.desc.name}_rk4_step",
        inputs,
        [inputs[0] + dx, tau0],
        _INPUTS,
        ["X_next", "tau"],
    )


def rk4_increment_function(
    controller: Controller, closed_loop: ca.Function | None = None
) -> ca.Function:
    """``(dX, tau) = increment(X, ref0, ref_half, ref1, gains, h)``: one RK4 step's change.

    ``dX = h/6 (k1 + 2 k2 + 2 k3 + k4)``, the same graph as :func:`rk4_step_function` without
    the final sum ``X + dX``, which the simulators form with :func:`compensated_add`.
    """
    inputs, dx, tau0 = _stages(controller, closed_loop)
    return ca.Function(
        f"{controller.model.desc.name}_rk4_increment", inputs, [dx, tau0], _INPUTS, ["dX", "tau"]
    )


Vector = NDArray[np.float64]


def compensated_add(x: Vector, carry: Vector, dx: Vector) -> tuple[Vector, Vector]:
    """``(x + dx, carry)`` by Kahan's summation: ``carry`` holds what the sum rounded away.

    ``y = dx - carry; s = x + y; carry = (s - x) - y``: the state is the double nearest the
    exact sum of the increments (the rounding of each addition carried into the next), in
    NumPy's and in the rollout's C alike (no contraction, no reassociation).
    """
    y = dx - carry
    s = x + y
    return s, (s - x) - y
