"""Deflection coordinates of the plant state: the springs' own variables, not two large angles.

The plant state of the model is ``x = (q, theta, qd, thetad)`` (joint order, ``theta`` and
``thetad`` over the elastic joints). Its loop-state form in deflection coordinates is
``y = (q, delta, qd, delta_d)`` with ``delta = theta - q_E`` and ``delta_d = thetad - qd_E``:
the deflection that a joint torque sensor measures (``tau_J = K delta``), stored in its own
floating-point number.

Why (measured, ``docs/roundoff.md``): on long elastic chains the link jets the controller feeds
back depend on the deflection through factors like ``(K/B)^k``; stored as ``theta`` (0.3 rad)
and ``q`` the deflection carries the rounding of both angles, ``u (|theta| + |q|)``, and that
alone set the 7-joint arm's floor (2.5e-8 rad with everything else in long double). Stored as
``delta`` it carries ``u |delta|``. The transform is linear and exact in exact arithmetic; the
graphs written in ``y`` (by substituting ``theta = q_E + delta``) let CasADi cancel
``theta - q_E`` to ``delta`` symbolically, so no subtraction of large angles is left.
"""

from __future__ import annotations

from typing import TypeVar

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.dynamics import DynamicsModel
from .controller import Controller

__all__ = [
    "deflection_of",
    "from_deflection",
    "in_deflection",
    "loop_plant",
    "loop_state",
    "motor_of",
    "plant_rate",
    "plant_state",
    "to_deflection",
]

Value = TypeVar("Value", ca.SX, ca.MX)


def _motor_rows(model: DynamicsModel) -> tuple[list[int], list[int]]:
    """Rows of ``theta``, ``thetad`` in the state and rows of ``q_E``, ``qd_E`` they pair with."""
    n, n_e, el = model.n_joints, model.n_elastic, list(model.desc.elastic_indices)
    motor = [*range(n, n + n_e), *range(2 * n + n_e, 2 * n + 2 * n_e)]
    return motor, [*el, *(n + n_e + i for i in el)]


def _shifted(model: DynamicsModel, v: Value, sign: float) -> Value:
    """``v`` with ``sign`` times the paired link rows added to its motor rows (symbolic)."""
    motor, link = _motor_rows(model)
    rows = [v[k] for k in range(v.numel())]
    for m, i in zip(motor, link, strict=True):
        rows[m] = rows[m] + v[i] if sign > 0 else rows[m] - v[i]
    return ca.vertcat(*rows) if rows else v


def motor_of(model: DynamicsModel, y: Value) -> Value:
    """``x = (q, q_E + delta, qd, qd_E + delta_d)`` from ``y`` (a symbolic column)."""
    return _shifted(model, y, 1.0)


def deflection_of(model: DynamicsModel, x: Value) -> Value:
    """``y = (q, theta - q_E, qd, thetad - qd_E)`` from ``x`` (a symbolic column)."""
    return _shifted(model, x, -1.0)


def to_deflection(model: DynamicsModel, x: NDArray[np.float64]) -> NDArray[np.float64]:
    """``y`` from plant states ``x`` (``(..., n_state)``, numbers)."""
    motor, link = _motor_rows(model)
    y = np.array(x, dtype=np.float64)
    y[..., motor] -= y[..., link]
    return y


def from_deflection(model: DynamicsModel, y: NDArray[np.float64]) -> NDArray[np.float64]:
    """Plant states ``x`` from ``y`` (``(..., n_state)``, numbers)."""
    motor, link = _motor_rows(model)
    x = np.array(y, dtype=np.float64)
    x[..., motor] += x[..., link]
    return x


def in_deflection(
    f: ca.Function, model: DynamicsModel, *, state_in: int | None, state_out: int | None = None
) -> ca.Function:
    """``f`` with its plant-state input ``state_in`` (and output ``state_out``) in ``y``.

    ``f`` is an SX Function (``state_in`` ``None``: no plant-state input); it is evaluated
    symbolically at ``x = motor_of(y)``, so every ``theta - q_E`` of its graph cancels to
    ``delta``. An output that is a plant state
    (``state_out``; a matched state, say) is returned as ``deflection_of`` it; an output that
    is a rate of the plant state is transformed the same way (``T`` is linear).
    """
    args = [ca.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    inputs = list(args)
    if state_in is not None:
        inputs[state_in] = motor_of(model, args[state_in])
    outputs = f.call(inputs)
    if state_out is not None:
        outputs[state_out] = deflection_of(model, outputs[state_out])
    return ca.Function(
        f.name(),
        args,
        ca.cse(outputs),
        [f.name_in(i) for i in range(f.n_in())],
        [f.name_out(i) for i in range(f.n_out())],
    )


def loop_state(
    controller: Controller, x: NDArray[np.float64], xi: NDArray[np.float64]
) -> NDArray[np.float64]:
    """The closed-loop state ``X`` that ``controller.f_closed_loop`` integrates."""
    if controller.loop_coordinates == "deflection":
        x = to_deflection(controller.model, x)
    return np.concatenate([np.asarray(x, dtype=np.float64), np.asarray(xi, dtype=np.float64)])


def plant_state(controller: Controller, big_x: NDArray[np.float64]) -> NDArray[np.float64]:
    """Plant states ``x = (q, theta, qd, thetad)`` from closed-loop states ``(..., n_state)``."""
    x = np.asarray(big_x, dtype=np.float64)[..., : controller.model.n_state]
    if controller.loop_coordinates == "deflection":
        return from_deflection(controller.model, x)
    return x


def plant_rate(controller: Controller) -> ca.Function:
    """The plant's ``x_dot(x, tau)`` in ``controller.loop_coordinates`` (``y_dot(y, tau)``)."""
    model = controller.model
    if controller.loop_coordinates == "deflection":
        return in_deflection(model.f_x_dot, model, state_in=0, state_out=0)
    return model.f_x_dot


def loop_plant(controller: Controller, x: Value) -> Value:
    """The plant part of the closed-loop state from ``x`` (symbolic; see :func:`loop_state`)."""
    return deflection_of(controller.model, x) if controller.loop_coordinates == "deflection" else x
