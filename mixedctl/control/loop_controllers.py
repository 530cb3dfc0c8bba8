"""The sampled loop's controllers, each built like the exact one with one signature.

Every controller here is a CasADi Function ``(tau, xi_dot) = f(x, xi, ref, gains)``: ``x``
the measured plant state ``(q, theta, qd, thetad)``, ``ref`` the desired jet ``N x (L + 1)``
(its first columns: the exact controller's jet serves every controller), ``gains`` ``N x G``.
The registry of kinds (names, gain columns, which one is recommended) is
``mixedctl/sampled/kinds.py``; this module only builds them.

* ``exact``: the dynamic feedback linearization of ``controller.py`` (complete model).
* ``reduced``: the same construction on Spong's reduced model (``S = 0``): a static
  linearization when every joint is elastic, a ``2 N_r`` compensator otherwise ([11]).
* ``rigid``: computed torque on the rigid model (every joint rigid, rotor inertias folded in),
  fed with the motor-side positions and velocities as a drive with motor encoders does; it
  ignores the elasticity.
* ``pd``: motor-side PD with gravity compensation,
  ``tau = g(q_d) + Kp (theta_d - theta) + Kd (thetad_d - thetad)``, with
  ``theta_d = q_d + K^-1 g_E(q_d)`` (the spring preload) and ``thetad_d = qd_d``.
* ``inverse``: the exact model's inverse dynamics along the reference plus linear joint
  feedback with integral action (De Luca, ICRA 2000; ``inversion.py``).
* ``passivity``: joint-torque feedback and motor PD with the rigid model's feedforward
  (Albu-Schäffer, Ott, Hirzinger, IJRR 2007; ``passivity.py``), as torque-controlled arms run.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.dynamics import DynamicsModel, build_dynamics
from .controller import Controller, build_controller
from .inversion import INVERSE_GAINS, inverse_function, inverse_predictor
from .joint_model import rigid_description
from .passivity import passivity_function
from .poles import gains_from_poles

__all__ = [
    "LoopController",
    "build_exact",
    "build_inverse",
    "build_passivity",
    "build_pd",
    "build_reduced",
    "build_rigid",
    "default_pd_gains",
    "mean_pole_gains",
    "pd_gains_or_default",
    "rigid_description",
]


@dataclass(frozen=True)
class LoopController:
    """One controller of the sampled loop, as built.

    Attributes:
        name: its kind's name (``mixedctl/sampled/kinds.py``).
        f: ``(tau, xi_dot) = f(x, xi, ref, gains)`` named ``<robot>_<name>_controller``
            (the exact controller keeps its name ``<robot>_controller``).
        chain_length: ``L`` of its reference jet (``ref`` has ``L + 1`` columns); 1 for PD.
        xi_dim: compensator dimension.
        chains: the compensator's integrator chains as ``(first index, length)``; the top of
            a chain is fed by ``xi_dot`` of its last entry, every other ``xi_dot`` is the
            next state (exact discretization, ``discrete.py``).
        n_gains: columns of ``gains``.
        predictor: ``(X_dot, tau) = closed_loop(X, ref, gains)`` of the controller's own
            model (``X = (x, xi)``), used to hold the torque of the middle of the period
            (``hold: midpoint``); ``None`` for the controllers without one.
        windup: its compensator entry ``j`` integrates joint ``j``'s error: the loop holds
            it over a period whose torque ``j`` saturates (conditional integration).
    """

    name: str
    f: ca.Function
    chain_length: int
    xi_dim: int
    chains: tuple[tuple[int, int], ...]
    n_gains: int
    predictor: ca.Function | None = None
    windup: bool = False


def _chains(c: Controller) -> tuple[tuple[int, int], ...]:
    out = []
    for chain in (*c.layout.zeta, *c.layout.phi, *c.layout.psi):
        if chain:
            assert list(chain) == list(range(chain[0], chain[0] + len(chain)))
            out.append((chain[0], len(chain)))
    return tuple(out)


def mean_pole_gains(poles: NDArray[np.float64], length: int) -> NDArray[np.float64]:
    """Pole-placement gains ``(N, length)`` at each joint's mean pole (another chain length)."""
    return gains_from_poles(np.repeat(poles.mean(axis=1, keepdims=True), length, axis=1))


def build_rigid(controller: Controller) -> LoopController:
    """Computed torque on the rigid model, fed with the motor-side state."""
    model = controller.model
    desc = model.desc
    n, el = desc.n_joints, list(desc.elastic_indices)
    ct = build_controller(build_dynamics(rigid_description(desc)))
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    pos, vel = ca.SX(model.q), ca.SX(model.qd)
    for col, i in enumerate(el):  # motor encoders: the motor angle stands for the link's
        pos[i], vel[i] = model.theta[col], model.thetad[col]
    ref = ca.SX.sym("ref", n, 3)
    gains = ca.SX.sym("gains", n, 2)
    tau = ct.f_controller(ca.vertcat(pos, vel), ca.SX(0, 1), ref, gains)[0]
    f = ca.Function(
        f"{desc.name}_rigid_controller",
        [x, ca.SX(0, 1), ref, gains],
        ca.cse([tau, ca.SX(0, 1)]),
        ["x", "xi", "ref", "gains"],
        ["tau", "xi_dot"],
    )
    return LoopController(name="rigid", f=f, chain_length=2, xi_dim=0, chains=(), n_gains=2)


def default_pd_gains(
    model: DynamicsModel, poles: NDArray[np.float64], q0: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``(Kp, Kd)`` per joint: critically damped at each joint's mean ``|pole|``.

    For the diagonal of the rigid-model inertia (links plus rotors) at ``q0``.
    """
    rigid = build_dynamics(rigid_description(model.desc))
    inertia = np.diag(rigid.M_mixed_num(q0, reordered=False))
    omega = np.abs(poles.mean(axis=1))
    return np.stack([inertia * omega**2, 2.0 * inertia * omega], axis=1)


def pd_gains_or_default(
    controller: Controller,
    poles: NDArray[np.float64],
    *,
    q0: NDArray[np.float64],
    pd_gains: tuple[tuple[float, ...], tuple[float, ...]] | None,
) -> NDArray[np.float64]:
    """The scenario's ``(Kp, Kd)`` per joint, or :func:`default_pd_gains` at ``q0``."""
    if pd_gains is not None:
        return np.stack([np.asarray(pd_gains[0]), np.asarray(pd_gains[1])], axis=1)
    return default_pd_gains(controller.model, poles, q0)


def build_pd(controller: Controller) -> LoopController:
    """Motor-side PD with gravity compensation and the spring preload."""
    model = controller.model
    desc = model.desc
    n, el = desc.n_joints, list(desc.elastic_indices)
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    ref = ca.SX.sym("ref", n, 2)
    k = ca.SX.sym("gains", n, 2)
    q_d, qd_d = ref[:, 0], ref[:, 1]
    grav = ca.Function("g", [model.q], [model.g])(q_d)
    pos, vel, pos_d = ca.SX(model.q), ca.SX(model.qd), ca.SX(q_d)
    for col, i in enumerate(el):
        pos[i], vel[i] = model.theta[col], model.thetad[col]
        pos_d[i] = q_d[i] + grav[i] * (1.0 / (desc.joints[i].stiffness or 1.0))
    tau = grav + k[:, 0] * (pos_d - pos) + k[:, 1] * (qd_d - vel)
    f = ca.Function(
        f"{desc.name}_pd_controller",
        [x, ca.SX(0, 1), ref, k],
        ca.cse([tau, ca.SX(0, 1)]),
        ["x", "xi", "ref", "gains"],
        ["tau", "xi_dot"],
    )
    return LoopController(name="pd", f=f, chain_length=1, xi_dim=0, chains=(), n_gains=2)


def _construction(name: str, controller: Controller) -> LoopController:
    """An exact construction as the loop runs it, its closed loop as the predictor."""
    return LoopController(
        name=name,
        f=controller.f_controller,
        chain_length=controller.chain_length,
        xi_dim=controller.layout.dim,
        chains=_chains(controller),
        n_gains=controller.chain_length,
        predictor=controller.f_closed_loop,
    )


def build_exact(controller: Controller) -> LoopController:
    """The exact controller itself, with its closed loop as the predictor."""
    return _construction("exact", controller)


def build_reduced(controller: Controller) -> LoopController:
    """The exact construction on the reduced model (``S = 0``)."""
    desc = controller.model.desc
    desc = replace(desc, model="reduced", name=f"{desc.name}_reduced")
    return _construction("reduced", build_controller(build_dynamics(desc)))


def build_inverse(controller: Controller) -> LoopController:
    """Inverse dynamics along the reference, joint feedback with integral action.

    With its midpoint predictor: a plain hold applies the torque of the period's start, an
    ``O(T)`` error that the model-based feedforward does not correct.
    """
    n = controller.model.desc.n_joints
    f = inverse_function(controller)
    return LoopController(
        name="inverse",
        f=f,
        chain_length=controller.chain_length,
        xi_dim=n,
        chains=tuple((i, 1) for i in range(n)),
        n_gains=len(INVERSE_GAINS),
        predictor=inverse_predictor(controller, f),
        windup=True,
    )


def build_passivity(controller: Controller) -> LoopController:
    """Joint-torque feedback and motor PD with the rigid model's feedforward."""
    return LoopController(
        name="passivity",
        f=passivity_function(controller),
        chain_length=2,
        xi_dim=0,
        chains=(),
        n_gains=3,
    )
