"""The log's motion: positions, velocities and accelerations without phase lag.

The positions are low-passed by a Butterworth filter run forward and backward (zero phase:
at four times the identification's cutoff for the velocities, twice for the accelerations)
and differentiated by fourth-order central differences. The
regressor's columns and the torques then go through the same zero-phase filter at the cutoff
(``zero_phase``: parallel filtering, as in rigid-arm identification), so that every term of
an equation, friction's nonlinear ones too, sees the same attenuation. The torque held over
each period is first centred on its sample (the zero-order hold lags half a period) and its
mean over the period corrected to its value there. The first
and last ``edge`` rows, where the filters start and stop, are left out after filtering.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..errors import MixedctlError
from ..model.description import RobotDescription
from ..sampled.log import LoopLog

__all__ = ["IdentificationError", "Motion", "SensedTorque", "motion_from_log", "zero_phase"]

FloatArray = NDArray[np.float64]


class IdentificationError(MixedctlError):
    """A log that cannot identify the description (what is missing named)."""


@dataclass(frozen=True)
class SensedTorque:
    """The elastic joints' torque sensors, where the log has no link position for them.

    Their link positions are ``q = theta - c tau_J`` with the compliance ``c = 1 / K``
    being identified (:meth:`Motion.at`).

    Attributes:
        joints: the elastic joints' indices (joint order).
        tau_j: the readings (K, N_e) [N m or N], as logged.
        z, zd, zdd: the readings low-passed and differentiated as the positions are.
        described: the description's compliance ``1 / K`` of each, where the
            identification starts.
    """

    joints: tuple[int, ...]
    described: FloatArray
    tau_j: FloatArray
    z: FloatArray
    zd: FloatArray
    zdd: FloatArray


@dataclass(frozen=True)
class Motion:
    """The motion of a log, row ``k`` at ``t[k]`` (every row, edges included).

    Attributes:
        t: times [s] (K,).
        z, zd, zdd: ``(q, theta_E)`` and its first two derivatives (K, N + N_e), the model's
            units, from the positions low-passed at 2, 4 and 2 times ``cutoff_hz``.
        tau: applied torques centred on the samples (K, N), not filtered.
        cutoff_hz: the parallel filter's cutoff [Hz].
        edge: rows to leave out at each end after filtering.
        sensed: torque sensors in place of the elastic joints' link positions (``z``'s
            link columns of those joints then hold ``theta``: :meth:`at` gives the motion
            for a compliance), or ``None``.
    """

    t: FloatArray
    z: FloatArray
    zd: FloatArray
    zdd: FloatArray
    tau: FloatArray
    cutoff_hz: float
    edge: int
    sensed: SensedTorque | None = None

    @property
    def period(self) -> float:
        """The log's period [s]."""
        return float(self.t[1] - self.t[0])

    def rows(self, part: slice) -> Motion:
        """The motion at some of its samples (the filters already run on the whole log)."""
        sensed = self.sensed
        if sensed is not None:
            sensed = replace(sensed, tau_j=sensed.tau_j[part], z=sensed.z[part],
                             zd=sensed.zd[part], zdd=sensed.zdd[part])  # fmt: skip
        return replace(self, t=self.t[part], z=self.z[part], zd=self.zd[part],
                       zdd=self.zdd[part], tau=self.tau[part], sensed=sensed)  # fmt: skip

    def at(self, compliance: FloatArray) -> Motion:
        """The motion with the elastic joints at ``q = theta - c tau_J`` (``c`` per joint)."""
        sensed = self.sensed
        if sensed is None:
            raise ValueError("the motion has its link positions")
        z, zd, zdd = self.z.copy(), self.zd.copy(), self.zdd.copy()
        n = z.shape[1] - len(sensed.joints)
        for col, i in enumerate(sensed.joints):
            theta = n + col
            z[:, i] = self.z[:, theta] - compliance[col] * sensed.z[:, col]
            zd[:, i] = self.zd[:, theta] - compliance[col] * sensed.zd[:, col]
            zdd[:, i] = self.zdd[:, theta] - compliance[col] * sensed.zdd[:, col]
        return replace(self, z=z, zd=zd, zdd=zdd)

    def parallel(self, values: FloatArray) -> FloatArray:
        """``values`` (K, ...) through the zero-phase filter at the cutoff, edges left out."""
        out = zero_phase(values, period=self.period, cutoff_hz=self.cutoff_hz)
        return out[self.edge : out.shape[0] - self.edge]


def zero_phase(values: FloatArray, *, period: float, cutoff_hz: float) -> FloatArray:
    """A 4th-order Butterworth low-pass run forward and backward along axis 0."""
    from scipy.signal import butter, sosfiltfilt  # here: a slow import few commands need

    sos = butter(4, cutoff_hz * 2.0 * period, output="sos")
    out: FloatArray = sosfiltfilt(sos, values, axis=0)
    return out


def motion_from_log(
    log: LoopLog,
    desc: RobotDescription,
    *,
    source: str,
    cutoff_hz: float = 25.0,
    edge_s: float = 0.2,
) -> Motion:
    """The motion of ``log`` (``sampled/log.py``'s columns) for ``desc``.

    Args:
        log: a log checked by ``read_log``.
        desc: the robot.
        source: the log's name for messages.
        cutoff_hz: the parallel filter's cutoff [Hz] (the positions' are multiples of it).
        edge_s: time left out at each end [s].

    Raises:
        IdentificationError: a joint without its link position and its torque sensor (a
            log of a loop with ``link_position: motor``), or a log too short for the filter.
    """
    missing = [i for i, j in enumerate(desc.joints) if f"q_{j.name}" not in log.columns]
    sensed = [i for i in missing if f"tauJ_{desc.joints[i].name}" in log.columns]
    if missing and (missing != sensed or sensed != list(desc.elastic_indices)):
        raise IdentificationError(
            f"{source}: column q_{desc.joints[missing[0]].name}: identification needs every "
            "joint's link position, or every elastic joint's torque sensor (a log of a loop "
            "with link_position: encoder or torque)"
        )
    t = log.t
    period = float(t[1] - t[0])
    nyquist = 0.5 / period
    if not 0 < 4 * cutoff_hz < nyquist:
        raise IdentificationError(
            f"{source}: filter cutoff {cutoff_hz:g} Hz: four times it must lie below the "
            f"log's Nyquist frequency {nyquist:g} Hz"
        )
    edge = max(1, round(edge_s / period))
    if t.size <= 2 * edge + 10:
        raise IdentificationError(
            f"{source}: {t.size} rows: too few for the filter's {edge} rows at each end"
        )
    # a torque-sensed joint's link column holds theta until a compliance is given (Motion.at)
    names = [f"q_{j.name}" if i not in sensed else f"theta_{j.name}"
             for i, j in enumerate(desc.joints)]  # fmt: skip
    names += [f"theta_{desc.joints[i].name}" for i in desc.elastic_indices]
    positions = np.column_stack([log.column(c) for c in names])
    held = np.column_stack([log.column(f"tau_{j.name}") for j in desc.joints])
    z, zd, zdd = _jets(positions, period=period, cutoff_hz=cutoff_hz)
    tau = np.vstack([held[:1], 0.5 * (held[:-1] + held[1:])])  # the hold's mean about t_k
    # the mean over a period is the value plus T^2/24 of its curvature: taken off, the torque
    # is the sample's to (omega T)^4 (the regressor's side is sampled, not averaged)
    tau[1:-1] -= (tau[2:] - 2.0 * tau[1:-1] + tau[:-2]) / 24.0
    torque = None
    if sensed:
        read = np.column_stack([log.column(f"tauJ_{desc.joints[i].name}") for i in sensed])
        jets = _jets(read, period=period, cutoff_hz=cutoff_hz)
        described = np.array([1.0 / float(desc.joints[i].stiffness or 1.0) for i in sensed])
        torque = SensedTorque(joints=tuple(sensed), described=described, tau_j=read,
                              z=jets[0], zd=jets[1], zdd=jets[2])  # fmt: skip
    return Motion(t=t, z=z, zd=zd, zdd=zdd, tau=tau, cutoff_hz=cutoff_hz, edge=edge,
                  sensed=torque)  # fmt: skip


def _derivative(values: FloatArray, period: float) -> FloatArray:
    """``d/dt`` along axis 0 by fourth-order central differences (second order at the ends).

    The second-order ones err by ``(omega T)^2 / 6`` of the signal, which a stiff
    spring's share of a link's acceleration does not outweigh (``identify/spring.py``).
    """
    out: FloatArray = np.gradient(values, period, axis=0)
    if values.shape[0] > 4:
        out[2:-2] = (values[:-4] - 8.0 * values[1:-3] + 8.0 * values[3:-1] - values[4:]) / (
            12.0 * period
        )
    return out


def _second_derivative(values: FloatArray, period: float) -> FloatArray:
    """``d^2/dt^2`` along axis 0 by fourth-order central differences."""
    out: FloatArray = np.gradient(np.gradient(values, period, axis=0), period, axis=0)
    if values.shape[0] > 4:
        out[2:-2] = (
            -values[:-4] + 16.0 * values[1:-3] - 30.0 * values[2:-2] + 16.0 * values[3:-1]
            - values[4:]
        ) / (12.0 * period**2)  # fmt: skip
    return out


def _jets(
    values: FloatArray, *, period: float, cutoff_hz: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Signals low-passed without phase lag and differentiated: ``(z, zd, zdd)``.

    Velocities from the signals low-passed at 4x the cutoff (friction's sign near a
    reversal needs them least smoothed), the values and accelerations at 2x (twice
    differentiated, noisier).
    """
    zd = _derivative(zero_phase(values, period=period, cutoff_hz=4 * cutoff_hz), period)
    z = zero_phase(values, period=period, cutoff_hz=2 * cutoff_hz)
    return z, zd, _second_derivative(z, period)
