"""The torque-feedback passivity-based controller of torque-controlled arms (comparator).

Albu-Schäffer, Ott, Hirzinger, IJRR 2007 (the DLR LWR III, and the control structure of the
KUKA LBR iiwa and the Franka arms): a joint-torque feedback makes each elastic joint's motor
look lighter, and a motor-position PD on the gravity- (here: rigid-model-) compensated motor
position closes the loop; tracking as in Ott et al. (ICRA 2008) with the rigid model's
inverse dynamics along the reference as feedforward. Per elastic joint ``i``, with the joint
torque ``tau_J = K (theta - q)`` (from the measured state: a torque sensor, or the link and
motor encoders)::

    tau_i = r_i u_i + (1 - r_i) tau_J,i               r_i = B_i / B_theta,i >= 1
    u_i   = tau_link,i + (B_i / r_i) qdd_d,i + Kp_i (theta_d,i - theta_i) + Kd_i (qd_d,i - thetad_i)
    theta_d,i = q_d,i + tau_link,i / K_i

so that the motor obeys ``B_theta thetadd + tau_J = u``. ``tau_rig(q_d, qd_d, qdd_d)`` is the
rigid model's inverse dynamics (every joint rigid, rotors folded in) and
``tau_link = tau_rig - B qdd_d`` its link-side part, which the spring carries. A rigid joint
gets ``tau_rig,i + Kp_i (q_d,i - q_i) + Kd_i (qd_d,i - qd_i)`` on its measured position.

Default gains (:func:`passivity_gains`): ``Kp = m w^2``, ``Kd = 2 m w`` at each joint's mean
pole ``w`` for the apparent inertia ``m`` (link-side ``B(q0)_ii + B_i / r``, rigid joints the
rigid model's), ``r = 4``.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..model.dynamics import build_dynamics
from .controller import Controller
from .joint_model import joint_inertias, rigid_description

__all__ = ["INERTIA_SCALING", "passivity_function", "passivity_gains"]

FloatArray = NDArray[np.float64]

INERTIA_SCALING = 4.0  # default r = B / B_theta: the motor made to look 4x lighter


def passivity_gains(
    controller: Controller,
    poles: FloatArray,
    *,
    q0: FloatArray,
    scaling: float = INERTIA_SCALING,
) -> FloatArray:
    """``(Kp, Kd, r)`` per joint, ``N x 3`` (module docstring)."""
    m, motor = joint_inertias(controller.model, q0)
    rows = []
    for i, joint in enumerate(controller.model.desc.joints):
        w = abs(float(np.mean(poles[i]).real))
        r = scaling if joint.elastic else 1.0
        apparent = m[i] + (motor[i] / r if joint.elastic else 0.0)
        rows.append([apparent * w**2, 2.0 * apparent * w, r])
    return np.array(rows)


def passivity_function(controller: Controller) -> ca.Function:
    """``(tau, xi_dot) = <robot>_passivity_controller(x, xi, ref, gains)``, ``ref`` ``N x 3``.

    ``x`` the measured ``(q, theta, qd, thetad)``, ``xi`` empty, ``ref`` ``(q_d, qd_d,
    qdd_d)`` per joint, ``gains`` ``(Kp, Kd, r)`` per joint.
    """
    model = controller.model
    desc = model.desc
    n, el = desc.n_joints, list(desc.elastic_indices)
    rigid = build_dynamics(rigid_description(desc))
    ref = ca.SX.sym("ref", n, 3)
    gains = ca.SX.sym("gains", n, 3)
    q_d, qd_d, qdd_d = ref[:, 0], ref[:, 1], ref[:, 2]
    inertia = ca.Function("m", [rigid.q], [rigid.M_hat])(q_d)
    bias = ca.Function("n", [rigid.q, rigid.qd], [rigid.n_hat])(q_d, qd_d)
    tau_rig = ca.mtimes(inertia, qdd_d) + bias
    motor = ca.Function("j", [model.q, model.qd], [ca.diag(model.J)])(q_d, qd_d)
    tau = []
    for i in range(n):
        kp, kd, r = gains[i, 0], gains[i, 1], gains[i, 2]
        if i not in el:
            tau.append(tau_rig[i] + kp * (q_d[i] - model.q[i]) + kd * (qd_d[i] - model.qd[i]))
            continue
        col = el.index(i)
        stiffness = float(desc.joints[i].stiffness or 1.0)
        theta, thetad = model.theta[col], model.thetad[col]
        tau_link = tau_rig[i] - motor[i] * qdd_d[i]
        theta_d = q_d[i] + tau_link / stiffness
        u = tau_link + motor[i] / r * qdd_d[i] + kp * (theta_d - theta) + kd * (qd_d[i] - thetad)
        tau_j = stiffness * (theta - model.q[i])
        tau.append(r * u + (1.0 - r) * tau_j)
    x = ca.vertcat(model.q, model.theta, model.qd, model.thetad)
    return ca.Function(
        f"{desc.name}_passivity_controller",
        [x, ca.SX(0, 1), ref, gains],
        ca.cse([ca.vertcat(*tau), ca.SX(0, 1)]),
        ["x", "xi", "ref", "gains"],
        ["tau", "xi_dot"],
    )
