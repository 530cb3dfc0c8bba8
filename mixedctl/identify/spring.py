"""What a torque-sensed log tells of a spring, and the dither that makes it tell more.

Without a link encoder an elastic joint's link position is ``q = theta - c tau_J`` with the
compliance ``c = 1 / K`` unknown (``sensed.py``), so ``c`` reaches the link equation only
through the deflection ``c tau_J`` and its acceleration, beside the link's ``q''``. Moving at
``omega`` a link of inertia ``B_jj`` on a spring ``K`` deflects by ``B_jj q'' / K``: its
acceleration is the share ``(omega / omega_n)^2`` of the link's, ``omega_n = sqrt(K / B_jj)``.
A path through waypoints seconds apart moves at a few rad/s against natural frequencies of
tens to hundreds: a share of 1e-3 or less, which the filters' and the model's own errors
swamp (docs/identification.md). A dither of the joint at a fraction of ``omega_n``
raises it to that fraction squared.

:func:`spring_share` measures the share in a log; :func:`spring_dither` chooses, per elastic
joint, a sine at ``DITHER_FRACTION`` of its lowest natural frequency along the path (at most
``MAX_DITHER_HZ``; a slightly different one per joint, so that the sensors tell the joints
apart) with the amplitude that swings its spring torque by ``torque``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..control.trajectory import Reference
from ..model.description import Dither, RobotDescription
from ..model.dynamics import DynamicsModel
from .jets import Motion

__all__ = [
    "DITHER_FRACTION",
    "MAX_DITHER_HZ",
    "SAMPLES",
    "SHARE_NEEDED",
    "natural_frequencies",
    "spring_dither",
    "spring_share",
]

FloatArray = NDArray[np.float64]

# of each spring's natural frequency: a share of (0.5)^2 = 25 % of the link's acceleration
# (a lower one leaves the model's other errors projected on the stiffness: docs)
DITHER_FRACTION = 0.5
# [Hz]: no faster, well below identify's 25 Hz filter (a stiff spring's share is then less)
MAX_DITHER_HZ = 10.0
# a share below this leaves the stiffness to the filters' and the model's errors
SHARE_NEEDED = 0.02
# each further elastic joint's sine a little lower than the last (joint order)
SPREAD = 0.93
SAMPLES = 200  # instants of a path its natural frequencies are taken at


def _heaviest(dynamics: DynamicsModel, positions: FloatArray) -> FloatArray:
    """Each elastic joint's largest link-side inertia ``B_jj(q)`` over ``positions`` (K, N)."""
    desc = dynamics.desc
    still = np.zeros(desc.n_joints)
    diagonal = np.max([np.diag(np.asarray(dynamics.f_terms(q, still)[0], dtype=float))
                       for q in positions], axis=0)  # fmt: skip
    out: FloatArray = diagonal[list(desc.elastic_indices)]
    return out


def _stiffness(desc: RobotDescription) -> FloatArray:
    return np.array([float(desc.joints[i].stiffness or 0.0) for i in desc.elastic_indices])


def natural_frequencies(dynamics: DynamicsModel, positions: FloatArray) -> FloatArray:
    """``omega_n / 2 pi`` [Hz] of each elastic joint (joint order), the lowest over ``positions``.

    ``sqrt(K_j / B_jj(q))`` with the link-side inertia ``B(q)`` (motor held) at each row of
    ``positions`` (K, N) [rad or m].
    """
    out: FloatArray = np.sqrt(_stiffness(dynamics.desc) / _heaviest(dynamics, positions))
    return out / (2.0 * math.pi)


def spring_dither(
    dynamics: DynamicsModel,
    reference: Reference,
    *,
    torque: float,
    fraction: float = DITHER_FRACTION,
    fade: float = 1.0,
) -> Dither:
    """A sine per elastic joint that swings its spring torque by ``torque`` [N m or N].

    At ``fraction`` of the joint's natural frequency (:func:`natural_frequencies`; at most
    ``MAX_DITHER_HZ``, times ``SPREAD`` per earlier elastic joint); the amplitude
    ``torque / (B_jj omega^2)`` [rad or m], ``B_jj`` the joint's link-side inertia at its
    heaviest.
    """
    desc = dynamics.desc
    t = np.linspace(float(reference.knots[0]), float(reference.knots[-1]), SAMPLES)
    inertia = _heaviest(dynamics, reference.jet(t, 0)[:, :, 0])
    natural = np.sqrt(_stiffness(desc) / inertia) / (2.0 * math.pi)
    frequency, amplitude = [0.0] * desc.n_joints, [0.0] * desc.n_joints
    for col, i in enumerate(desc.elastic_indices):
        f = min(fraction * float(natural[col]), MAX_DITHER_HZ) * SPREAD**col
        frequency[i] = float(f)
        amplitude[i] = float(torque / (inertia[col] * (2.0 * math.pi * f) ** 2))
    return Dither(frequency=tuple(frequency), amplitude=tuple(amplitude), fade=fade)


def spring_share(motion: Motion, compliance: FloatArray) -> FloatArray:
    """Each torque-sensed joint's deflection acceleration over its motor's, RMS (joint order).

    ``c_j tau_J''`` against ``theta''``, both through the parallel filter (what the
    regression sees), over the log's rows inside its edges: the share of the link equation
    that tells ``c`` (module docstring). Sensor noise, twice differentiated, adds to it: a
    share above ``SHARE_NEEDED`` that the estimate's deviation does not confirm is noise.
    """
    sensed = motion.sensed
    if sensed is None:
        raise ValueError("the motion has its link positions")
    n = motion.z.shape[1] - len(sensed.joints)
    deflection = motion.parallel(sensed.zdd * compliance[None, :])
    motor = motion.parallel(motion.zdd[:, n:])
    out: FloatArray = np.sqrt(np.mean(deflection**2, axis=0) / np.mean(motor**2, axis=0))
    return out
