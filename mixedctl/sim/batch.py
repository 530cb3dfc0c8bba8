"""Many sampled-data runs of one robot and controller: SIMD lanes and every core.

``<name>_sampled_batch`` (``codegen/sampled_batch_c.py``) runs ``W`` samples per call, one per
SIMD lane, each with its own plant parameters, initial state and noise seed; a thread pool
runs groups side by side (a ctypes call releases the GIL). A sample's numbers depend only on
its own inputs, never on its group, lane or thread (tested), and only per-sample statistics
come back, never the trajectories (except for the samples asked for).
"""

from __future__ import annotations

import ctypes
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import NumericalFaultError
from ..sampled.inputs import LoopInputs
from ..sampled.layout import Fault
from .runtime import CompiledRobot, check_array, check_finite
from .sampled import check_loop_inputs, kind_entry

__all__ = ["BatchResult", "lanes", "run_lanes"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class BatchResult:
    """Per-sample statistics (row ``s`` is sample ``s``; joint order).

    Attributes:
        peak_error: ``max_k |e_i|`` over the samples ``k = 0 .. done`` (S, N) [rad or m].
        rms_error: RMS of ``e_i`` over the same samples (S, N) [rad or m].
        peak_torque: ``max |tau_i|`` applied over the completed periods (S, N) [N m or N].
        peak_deflection: ``max |q_E - theta|`` (S,) [rad or m].
        done: completed periods (S,).
        fault: 0, 1 (non-finite state in period ``done``) or 6 (beyond 1e5) (S,).
        envelope: largest ``|e_i|`` per time bin (S, n_bins, N) [rad or m].
        x: trajectories (S, K+1, NX), only when asked for.
        tau: applied torques (S, K, N), only when asked for.
    """

    peak_error: FloatArray
    rms_error: FloatArray
    peak_torque: FloatArray
    peak_deflection: FloatArray
    done: IntArray
    fault: IntArray
    envelope: FloatArray
    x: FloatArray | None = None
    tau: FloatArray | None = None

    def fault_text(self, s: int) -> str:
        """What stopped sample ``s`` (empty when it completed)."""
        code = int(self.fault[s])
        return Fault.describe(code) if code else ""


def _signature(robot: CompiledRobot) -> Any:
    fn = robot.symbol(f"{robot.name}_sampled_batch")
    if fn.argtypes is None:  # once per library (threads share it)
        fn.restype = ctypes.c_int  # before argtypes, which other threads test
        real = ctypes.POINTER(ctypes.c_double)
        ints = ctypes.POINTER(ctypes.c_int)
        fn.argtypes = [
            ctypes.c_int,
            real,
            real,
            real,
            real,
            ctypes.POINTER(ctypes.c_ulonglong),
            ctypes.c_int,
            ctypes.c_int,
            real,
            real,
            real,
            ctypes.c_double,
            ctypes.c_int,
            ctypes.c_int,
            real,
            real,
            real,
            real,
            ints,
            ints,
            real,
        ]
    return fn


def lanes(robot: CompiledRobot) -> int:
    """Samples per call of the library's batched loop."""
    fn = robot.symbol(f"{robot.name}_batch_lanes")
    fn.restype = ctypes.c_int
    return int(fn())


def run_lanes(
    robot: CompiledRobot,
    loop: LoopInputs,
    *,
    x0: FloatArray,
    params: FloatArray,
    seeds: Sequence[int],
    trajectories: bool = False,
) -> BatchResult:
    """Run ``len(seeds)`` samples, ``W`` per call of ``<name>_sampled_batch``, in this thread.

    Args:
        robot: the compiled library (double precision).
        loop: what the samples share.
        x0: initial plant states, one row per sample (S, NX).
        params: plant parameters, one row per sample (S, NP).
        seeds: noise seed per sample.
        trajectories: also return every sample's states and torques.

    Raises:
        NumericalFaultError: a float library, or the loop refused its settings.
    """
    d = robot.dims
    count, n, nx = len(seeds), d["N"], d["NX"]
    if robot.dtype is not np.float64:
        raise NumericalFaultError(f"{robot.directory}: the batched loop needs a double library")
    check_array(x0, name="x0", shape=(count, nx), dtype=np.float64)
    check_array(params, name="params", shape=(count, d["NP"]), dtype=np.float64)
    for array, name in ((x0, "x0"), (params, "params")):
        check_finite(array, name=name)
    kinds = robot.manifest["sampled"]["kinds"]
    check_loop_inputs(loop, kind_entry(loop, kinds), n=n, n_sc=d["NSC"])
    if len(seeds) and not all(0 <= int(v) < 2**64 for v in seeds):
        raise ValueError("seeds: every seed must be from 0 to 2**64 - 1")
    width = lanes(robot)
    fn = _signature(robot)
    sz = robot.symbol(f"{robot.name}_batch_sz_w")
    sz.restype = ctypes.c_long
    work = np.zeros(int(sz()))
    knots, entries = robot.table_arrays(loop.table)
    xi = np.zeros(max(1, d["SAMPLED_NXI"]))
    xi[: loop.xi0.size] = loop.xi0
    gains = np.asfortranarray(loop.gains, dtype=float)
    k, nstat, bins = loop.n_periods, 3 * n + 1, loop.n_bins
    groups = -(-count // width)
    stats = np.zeros((groups * width, nstat))
    env = np.zeros((groups * width, max(bins, 1), n))
    done = np.zeros(groups * width, dtype=np.int32)
    fault = np.zeros(groups * width, dtype=np.int32)
    x_out = np.zeros((groups * width, k + 1, nx)) if trajectories else None
    tau_out = np.zeros((groups * width, max(k, 1), n)) if trajectories else None
    real = ctypes.POINTER(ctypes.c_double)

    def ptr(a: np.ndarray | None) -> Any:
        return None if a is None else a.ctypes.data_as(real)

    for g in range(groups):
        rows = [min(g * width + i, count - 1) for i in range(width)]  # pad with the last
        x0_g = np.ascontiguousarray(x0[rows])
        p_g = np.ascontiguousarray(params[rows])
        seed_g = (ctypes.c_ulonglong * width)(*(int(seeds[r]) & (2**64 - 1) for r in rows))
        sl = slice(g * width, (g + 1) * width)
        code = fn(
            loop.kind,
            ptr(x0_g),
            ptr(xi),
            ptr(p_g),
            ptr(loop.sc),
            seed_g,
            loop.table.n_pieces,
            loop.table.degree,
            ptr(knots),
            ptr(entries),
            ptr(gains),
            ctypes.c_double(0.0),
            k,
            bins,
            ptr(stats[sl]),
            ptr(env[sl]),
            None if x_out is None else ptr(x_out[sl]),
            None if tau_out is None else ptr(tau_out[sl]),
            done[sl].ctypes.data_as(ctypes.POINTER(ctypes.c_int)),
            fault[sl].ctypes.data_as(ctypes.POINTER(ctypes.c_int)),
            ptr(work),
        )
        if code:
            raise NumericalFaultError(
                f"{robot.directory}: batched loop refused: {Fault.describe(code)}"
            )
    done64 = done[:count].astype(np.int64)
    return BatchResult(
        peak_error=stats[:count, :n],
        rms_error=np.sqrt(stats[:count, n : 2 * n] / (done64[:, None] + 1)),
        peak_torque=stats[:count, 2 * n : 3 * n],
        peak_deflection=stats[:count, 3 * n],
        done=done64,
        fault=fault[:count].astype(np.int64),
        envelope=env[:count, :bins],
        x=None if x_out is None else x_out[:count],
        tau=None if tau_out is None else tau_out[:count, :k],
    )
