"""The log's motion: positions, velocities and accelerations without phase lag.

The positions are low-passed by a Butterworth filter run forward and backward (zero phase:
at four times the identification's cutoff for the velocities, twice for the accelerations)
and differentiated by central differences. The
regressor's columns and the torques then go through the same zero-phase filter at the cutoff
(``zero_phase``: parallel filtering, as in rigid-arm identification), so that every term of
an equation, friction's nonlinear ones too, sees the same attenuation. The torque held over
each period is first centred on its sample (the zero-order hold lags half a period). The first
and last ``edge`` rows, where the filters start and stop, are left out after filtering.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import MixedctlError
from ..model.description import RobotDescription
from ..sampled.log import LoopLog

__all__ = ["IdentificationError", "Motion", "motion_from_log", "zero_phase"]

FloatArray = NDArray[np.float64]


class IdentificationError(MixedctlError):
    """A log that cannot identify the description (what is missing named)."""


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
    """

    t: FloatArray
    z: FloatArray
    zd: FloatArray
    zdd: FloatArray
    tau: FloatArray
    cutoff_hz: float
    edge: int

    @property
    def period(self) -> float:
        """The log's period [s]."""
        return float(self.t[1] - self.t[0])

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
        IdentificationError: a joint without its link position (a log of a loop with
            ``link_position`` torque or motor), or a log too short for the filter.
    """
    missing = [j.name for j in desc.joints if f"q_{j.name}" not in log.columns]
    if missing:
        raise IdentificationError(
            f"{source}: column q_{missing[0]}: identification needs every joint's link "
            "position (a log of a loop with link_position: encoder)"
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
    names = [f"q_{j.name}" for j in desc.joints]
    names += [f"theta_{desc.joints[i].name}" for i in desc.elastic_indices]
    positions = np.column_stack([log.column(c) for c in names])
    held = np.column_stack([log.column(f"tau_{j.name}") for j in desc.joints])
    # velocities from positions low-passed at 4x the cutoff (friction's sign near a reversal
    # needs them least smoothed), accelerations at 2x (twice differentiated, noisier)
    zd = np.gradient(zero_phase(positions, period=period, cutoff_hz=4 * cutoff_hz), period, axis=0)
    z = zero_phase(positions, period=period, cutoff_hz=2 * cutoff_hz)
    zdd = np.gradient(np.gradient(z, period, axis=0), period, axis=0)
    tau = np.vstack([held[:1], 0.5 * (held[:-1] + held[1:])])
    return Motion(t=t, z=z, zd=zd, zdd=zdd, tau=tau, cutoff_hz=cutoff_hz, edge=edge)
