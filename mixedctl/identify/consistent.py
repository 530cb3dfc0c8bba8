"""Physically consistent parameters from the base estimates: a description that can be built.

The base parameters fix only some combinations of ``pi``; a description needs every body's
mass, centre of mass and inertia, and they must be physical. Each body is parameterized by the
Cholesky factor ``L`` of its pseudo-inertia ``J = [[Sigma, h], [h^T, m]] = L L^T`` (``Sigma =
tr(I_O)/2 E - I_O``): every ``L`` gives a body whose mass is positive and whose inertia about
its centre of mass is positive definite and meets the triangle inequalities (Wensing, Kim and
Slotine, RA-L 2017). The rotors' inertias, the springs' stiffness and damping and the friction
coefficients are bounded below. IPOPT (CasADi's ``nlpsol``) minimizes the base estimates'
Mahalanobis distance ``(pi_b(pi) - pi_b_hat)^T C^-1 (pi_b(pi) - pi_b_hat)`` plus a small pull
toward the description's values, which alone sets what the log cannot identify.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.base_parameters import BaseParameters
from ..model.description import RobotDescription
from ..model.regressor import BODY_PARAMETERS, nominal_parameters
from .jets import IdentificationError

__all__ = ["Consistent", "consistent_parameters"]

FloatArray = NDArray[np.float64]

# the pull toward the description: a 100 % change of one parameter costs what 0.03 standard
# deviations of the estimates do, so it moves no identified combination measurably and
# alone fixes what the log cannot identify
PRIOR_WEIGHT = 1e-3


@dataclass(frozen=True)
class Consistent:
    """A physically consistent ``pi`` near the estimates.

    Attributes:
        pi: the full parameters (``Regressor.names``' order).
        base: ``pi_b`` of ``pi``.
        distance: the Mahalanobis distance of ``base`` from the estimates (0: the estimates
            themselves were consistent).
    """

    pi: FloatArray
    base: FloatArray
    distance: float


def _pseudo_inertia(body: FloatArray) -> FloatArray:
    m, h = body[0], body[1:4]
    ixx, ixy, ixz, iyy, iyz, izz = body[4:]
    i_o = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    sigma = 0.5 * np.trace(i_o) * np.eye(3) - i_o
    out = np.zeros((4, 4))
    out[:3, :3], out[:3, 3], out[3, :3], out[3, 3] = sigma, h, h, m
    return out


def _factor(j: FloatArray) -> FloatArray:
    """A Cholesky factor of the positive definite matrix nearest ``j``.

    Its eigenvalues are raised to a small fraction of the largest: a planar arm's description
    often gives only ``izz``, which is no 3-D body.
    """
    w, v = np.linalg.eigh(0.5 * (j + j.T))
    floor = 1e-6 * max(float(w.max()), 1e-12)
    out: FloatArray = np.linalg.cholesky((v * np.maximum(w, floor)) @ v.T)
    return out


def _body_of(factor: ca.SX) -> list[ca.SX]:
    """``(m, h, I_O)`` entries (``BODY_PARAMETERS``' order) of ``J = L L^T``."""
    j = ca.mtimes(factor, factor.T)
    sigma = j[:3, :3]
    trace = sigma[0, 0] + sigma[1, 1] + sigma[2, 2]
    i_o = trace * ca.SX.eye(3) - sigma
    return [j[3, 3], j[0, 3], j[1, 3], j[2, 3], i_o[0, 0], i_o[0, 1], i_o[0, 2], i_o[1, 1],
            i_o[1, 2], i_o[2, 2]]  # fmt: skip


def consistent_parameters(
    desc: RobotDescription,
    base: BaseParameters,
    *,
    value: FloatArray,
    covariance: FloatArray,
    source: str,
) -> Consistent:
    """The consistent ``pi`` nearest the estimates ``value`` (covariance ``covariance``).

    Raises:
        IdentificationError: IPOPT found no solution.
    """
    nominal = nominal_parameters(desc)
    names = base.names
    at = {name: k for k, name in enumerate(names)}
    variables: list[ca.SX] = []
    x0: list[float] = []
    lower: list[float] = []
    slot: dict[int, ca.SX] = {}  # pi's entries as functions of the decision variables
    for joint in desc.joints:
        first = at[f"{joint.name}.m"]
        body = nominal[first : first + len(BODY_PARAMETERS)]
        start = _factor(_pseudo_inertia(body))
        factor = ca.SX.zeros(4, 4)
        for r in range(4):
            for c in range(r + 1):
                v = ca.SX.sym(f"L_{joint.name}_{r}{c}")
                factor[r, c] = v
                variables.append(v)
                x0.append(float(start[r, c]))
                lower.append(-np.inf)
        for k, entry in enumerate(_body_of(factor)):
            slot[first + k] = entry
    for k, name in enumerate(names):
        if k in slot:
            continue
        v = ca.SX.sym(name)
        # each variable in its nominal's unit: stiffness (1e3) and a rotor (1e-5) alike
        unit = abs(float(nominal[k])) or 1.0
        variables.append(v)
        x0.append(float(nominal[k]) / unit)
        positive = name.endswith((".stiffness", ".rotor_inertia"))
        lower.append(1e-12 if positive else 0.0)
        slot[k] = unit * v
    pi = ca.vertcat(*(slot[k] for k in range(len(names))))
    x = ca.vertcat(*variables)
    pi_b = pi[base.independent.tolist()] + ca.mtimes(ca.DM(base.beta), pi[base.dependent.tolist()])
    info = np.linalg.inv(covariance)
    info = 0.5 * (info + info.T)
    diff = pi_b - ca.DM(value)
    fit = ca.dot(diff, ca.mtimes(ca.DM(info), diff))
    scale = np.maximum(np.abs(nominal), 1e-3 * max(1e-12, float(np.abs(nominal).max())))
    prior = ca.sumsqr((pi - ca.DM(nominal)) / ca.DM(scale))
    objective = fit + PRIOR_WEIGHT * prior
    solver = ca.nlpsol(
        "consistent",
        "ipopt",
        {"x": x, "f": objective},
        # the adaptive barrier: the monotone one crawls where deviations are 1e-4 of their
        # parameters, even from an estimate that is consistent already
        {
            "ipopt.print_level": 0,
            "print_time": False,
            "ipopt.sb": "yes",
            "ipopt.max_iter": 10000,
            "ipopt.mu_strategy": "adaptive",
        },
    )
    out = solver(x0=x0, lbx=lower)
    status = solver.stats()["return_status"]
    if status not in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
        raise IdentificationError(f"{source}: the consistent parameters: IPOPT ended with {status}")
    f_pi = ca.Function("pi_of_x", [x], [pi, pi_b])
    full, reduced = (np.asarray(v, dtype=float).ravel() for v in f_pi(out["x"]))
    d = reduced - value
    return Consistent(pi=full, base=reduced, distance=float(np.sqrt(d @ info @ d)))
