"""The real loop's log: what the sensors read and the torque applied, one row per period.

A CSV file with one header line and one row per control period ``k``:

``t, q_<joint>..., theta_<joint>..., tau_<joint>..., tauJ_<joint>...``

- ``t`` [s]: the period's start ``k T`` (strictly increasing, evenly spaced);
- ``q_<joint>`` [rad or m]: the link position as its encoder read it, for every joint that
  has one (every rigid joint; an elastic joint where ``link_position: encoder``);
- ``theta_<joint>`` [rad or m]: the motor position of every elastic joint as its encoder read
  it, on the link side of the gear (the model's ``theta``);
- ``tau_<joint>`` [N m or N]: the torque applied over ``[k T, (k + 1) T)`` (after the delay
  and the limit), on the link side of the gear, every joint;
- ``tauJ_<joint>`` [N m or N]: the spring torque as the joint torque sensor read it, for the
  elastic joints where ``link_position: torque``.

Joint order within each group, names as in the description. The readings are the raw ones
(quantized, with their noise and offset), before any filter or estimator: what a logger on
the drive records. ``mixedctl simulate --scenario ... --log FILE.csv`` and ``mixedctl mujoco
--log`` write it; ``read_log`` reads it back (or a user's own logger's file) against a
description.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..errors import MixedctlError
from ..model.description import RobotDescription
from .layout import Layout, LinkSource

__all__ = [
    "MAX_LOG_BYTES",
    "LogError",
    "LoopLog",
    "check_header",
    "log_columns",
    "log_csv",
    "log_from_readings",
    "read_log",
]

FloatArray = NDArray[np.float64]

# a log is read whole into memory: a larger file is refused before it is read
MAX_LOG_BYTES = 256 << 20


class LogError(MixedctlError):
    """A log file that cannot be read as the description's (file, row or column named)."""


@dataclass(frozen=True)
class LoopLog:
    """A loop's log.

    Attributes:
        columns: the header's names, ``t`` first.
        values: ``(K, len(columns))`` one row per period (units in the module docstring).
    """

    columns: tuple[str, ...]
    values: FloatArray

    def column(self, name: str) -> FloatArray:
        """One column by its header name.

        Raises:
            KeyError: no such column.
        """
        out: FloatArray = self.values[:, self.columns.index(name)]
        return out

    @property
    def t(self) -> FloatArray:
        """The periods' start times [s]."""
        return self.column("t")


def log_columns(desc: RobotDescription, link_source: LinkSource) -> tuple[str, ...]:
    """The header a loop with ``link_source`` on ``desc`` writes (module docstring)."""
    elastic = set(desc.elastic_indices)
    names = [j.name for j in desc.joints]
    q = [
        f"q_{name}"
        for i, name in enumerate(names)
        if i not in elastic or link_source == LinkSource.ENCODER
    ]
    theta = [f"theta_{names[i]}" for i in desc.elastic_indices]
    tau_j = [f"tauJ_{names[i]}" for i in desc.elastic_indices]
    return (
        "t",
        *q,
        *theta,
        *(f"tau_{name}" for name in names),
        *(tau_j if link_source == LinkSource.TORQUE else []),
    )


def log_from_readings(
    desc: RobotDescription,
    link_source: LinkSource,
    *,
    period: float,
    readings: FloatArray,
    tau: FloatArray,
) -> LoopLog:
    """The log of a run.

    ``readings`` (K, NREAD) as the loop's ``read_out`` gives them (``Layout.readings``),
    ``tau`` (K, N) the applied torques, ``period`` [s].
    """
    n, ne = desc.n_joints, len(desc.elastic_indices)
    at = Layout(n=n, ne=ne, n_par=0).readings()
    elastic = set(desc.elastic_indices)
    k = readings.shape[0]
    cols = [np.arange(k, dtype=np.float64) * period]
    cols += [
        readings[:, at["q"] + i]
        for i in range(n)
        if i not in elastic or link_source == LinkSource.ENCODER
    ]
    cols += [readings[:, at["theta"] + e] for e in range(ne)]
    cols += [tau[:k, i] for i in range(n)]
    if link_source == LinkSource.TORQUE:
        cols += [readings[:, at["tau_j"] + e] for e in range(ne)]
    return LoopLog(columns=log_columns(desc, link_source), values=np.column_stack(cols))


def log_csv(log: LoopLog) -> bytes:
    """The log as CSV text (every number to the 17 digits that give its double back)."""
    out = io.StringIO()
    out.write(",".join(log.columns) + "\n")
    np.savetxt(out, log.values, delimiter=",", fmt="%.17g")
    return out.getvalue().encode()


def _fail(path: Path, where: str, what: str) -> LogError:
    return LogError(f"{path}: {where}: {what}")


def read_log(path: Path, desc: RobotDescription, *, rate: float | None = None) -> LoopLog:
    """Read and check a log against ``desc`` (and the loop's ``rate`` [Hz], where given).

    Its header must be one that a loop on ``desc`` writes (:func:`log_columns`, for any link
    source), every value finite, ``t`` strictly increasing and evenly spaced.

    Raises:
        LogError: one line naming the file and the row or column.
    """
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise LogError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if size > MAX_LOG_BYTES:
        raise _fail(path, "size", f"{size} bytes, over the {MAX_LOG_BYTES} a log may have")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise LogError(f"{path}: cannot read as UTF-8 text: {exc}") from None
    lines = text.splitlines()
    if not lines or not lines[0].strip():
        raise _fail(path, "line 1", "no header (expected a header t, q_..., theta_..., tau_...)")
    header = tuple(name.strip() for name in lines[0].split(","))
    check_header(path, header, desc)
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        cells = line.split(",")
        if len(cells) != len(header):
            raise _fail(path, f"line {number}", f"{len(cells)} values, header has {len(header)}")
        try:
            row = [float(c) for c in cells]
        except ValueError:
            raise _fail(path, f"line {number}", "a value is not a number") from None
        for name, value in zip(header, row, strict=True):
            if not math.isfinite(value):
                raise _fail(path, f"line {number}, column {name}", f"{value} is not finite")
        rows.append(row)
    if len(rows) < 2:
        raise _fail(path, "rows", f"{len(rows)} row(s); a log needs at least two periods")
    values = np.array(rows, dtype=np.float64)
    _check_time(path, values[:, 0], rate)
    return LoopLog(columns=header, values=values)


def check_header(path: Path, header: tuple[str, ...], desc: RobotDescription) -> None:
    """Refuse a header that no loop on ``desc`` writes (:func:`log_columns`, any source).

    Raises:
        LogError: the first unknown, repeated or missing column, or the order, named.
    """
    allowed = {s: log_columns(desc, s) for s in LinkSource}
    if header not in allowed.values():
        _header_problem(path, header, desc, allowed[LinkSource.ENCODER])
        raise _fail(path, "header", "columns not in the order of docs/logs.md")


def _header_problem(
    path: Path, header: tuple[str, ...], desc: RobotDescription, every: tuple[str, ...]
) -> None:
    """Raise the header's first problem by name (unknown, repeated or missing column)."""
    known = set(every) | {f"tauJ_{desc.joints[i].name}" for i in desc.elastic_indices}
    seen: set[str] = set()
    for name in header:
        if name in seen:
            raise _fail(path, f"column {name}", "appears twice")
        seen.add(name)
        if name not in known:
            joints = ", ".join(j.name for j in desc.joints)
            raise _fail(
                path, f"column {name}", f"not a column of this robot's log (joints: {joints})"
            )
    missing = [
        name
        for name in every
        if name not in seen and not (name.startswith("q_") and f"theta_{name[2:]}" in seen)
    ]
    if missing:
        raise _fail(path, f"column {missing[0]}", "missing")


def _check_time(path: Path, t: FloatArray, rate: float | None) -> None:
    steps = np.diff(t)
    bad = np.flatnonzero(~(steps > 0))
    if bad.size:
        raise _fail(path, f"line {bad[0] + 3}, column t", "time does not increase")
    period = float(np.median(steps))
    uneven = np.flatnonzero(np.abs(steps - period) > 1e-6 * max(period, abs(float(t[-1]))))
    if uneven.size:
        raise _fail(
            path,
            f"line {uneven[0] + 3}, column t",
            f"step {steps[uneven[0]]:.6g} s, the log's period is {period:.6g} s",
        )
    if rate is not None and abs(period * rate - 1) > 1e-6:
        raise _fail(path, "column t", f"period {period:.6g} s, the loop's rate is {rate:g} Hz")
