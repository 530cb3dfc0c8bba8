"""Sampled-data runs: the compiled loop and its Python mirror, on one input record.

The compiled loop is ``codegen/sampled_c.py``; both take the shared inputs as
:class:`mixedctl.sampled.inputs.LoopInputs` and a run's own as ``x0``, ``p`` and ``seed``.
The Python mirror (:func:`sampled_python`) performs the loop of the C with the CasADi graphs
and the same noise stream: the tests hold the compiled loop to it.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.loop_controllers import LoopController
from ..errors import NumericalFaultError
from ..model.description import RobotDescription
from ..sampled.inputs import LoopInputs, layout_of
from ..sampled.layout import Fault
from .runtime import CompiledRobot, check_array, check_count, check_finite
from .sampled_loop import rk4_periods, sensed_loop

__all__ = [
    "SampledRun",
    "check_loop_inputs",
    "kind_entry",
    "require_double",
    "run_compiled",
    "sampled_python",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SampledRun:
    """One sampled-data run; row ``k`` of ``x`` at ``t[k] = k T``.

    Attributes:
        controller: which controller ran.
        t: sample times (K+1,) [s].
        x: true plant states at the samples (K+1, NX).
        tau: torque applied over period ``k`` (K, N) [N m or N].
        q_des: desired link coordinates at the samples (K+1, N).
        deflection: ``q_E - theta`` at the samples (K+1, N_e) [rad or m].
        diverged_at: the time [s] the plant state became non-finite (the arrays stop at
            the last finite sample), or ``None``.
        readings: what the sensors read each period (K, NREAD) at ``Layout.readings``'s
            offsets (NaN where no sensor reads), or ``None`` where not recorded.
    """

    controller: str
    t: FloatArray
    x: FloatArray
    tau: FloatArray
    q_des: FloatArray
    deflection: FloatArray
    diverged_at: float | None = None
    readings: FloatArray | None = None

    @property
    def error(self) -> FloatArray:
        """Tracking error ``q_d - q`` at the samples (K+1, N)."""
        n = self.q_des.shape[1]
        out: FloatArray = self.q_des - self.x[:, :n]
        return out


def require_double(robot: CompiledRobot, what: str) -> None:
    """Refuse a ``--precision float`` library where the caller passes arrays of doubles.

    Raises:
        NumericalFaultError: the library was built in single precision.
    """
    if robot.dtype is not np.float64:
        raise NumericalFaultError(
            f"{robot.directory}: {what} needs a double-precision library "
            "(this one was built with --precision float)"
        )


def kind_entry(loop: LoopInputs, kinds: list[dict[str, Any]]) -> dict[str, Any]:
    """The manifest entry of ``loop.kind`` among the library's ``kinds``.

    Raises:
        ValueError: no kind of that index.
    """
    return kinds[check_count(loop.kind, name="loop.kind", high=len(kinds) - 1)]


def check_loop_inputs(loop: LoopInputs, kind: dict[str, Any], *, n: int, n_sc: int) -> None:
    """``loop`` against controller ``kind`` (its manifest entry), before C reads it.

    ``loop.xi0`` is the compensator (``xi_dim``), ``loop.gains`` ``(N, n_gains)``,
    ``loop.sc`` ``n_sc`` settings: a wrong shape would let the C read past the buffer or
    leave entries unread.

    Raises:
        ValueError: the argument named, with the shape expected and the shape given.
    """
    check_array(loop.xi0, name="loop.xi0", shape=(int(kind["xi_dim"]),), dtype=np.float64)
    check_array(loop.gains, name="loop.gains", shape=(n, int(kind["n_gains"])), dtype=np.float64)
    check_array(loop.sc, name="loop.sc", shape=(n_sc,), dtype=np.float64)
    for array, name in ((loop.xi0, "loop.xi0"), (loop.gains, "loop.gains"), (loop.sc, "loop.sc")):
        check_finite(np.asarray(array), name=name)
    check_count(loop.n_periods, name="loop.n_periods")
    check_count(loop.n_bins, name="loop.n_bins", high=loop.n_periods + 1)


def run_compiled(
    robot: CompiledRobot,
    loop: LoopInputs,
    *,
    x0: FloatArray,
    p: FloatArray,
    seed: int,
    source: str,
    allow_divergence: bool = False,
    read_out: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray, int]:
    """``<name>_sampled_ws`` through ctypes: one run of ``loop`` from ``x0`` on plant ``p``.

    Returns the true states (K+1, NX), the torques (K, N) and the periods completed
    (``loop.n_periods`` unless the run diverged). ``read_out`` (K, NREAD), where given,
    receives what the sensors read each period (``Layout.readings``; entries no sensor
    reads keep their values).

    Raises:
        NumericalFaultError: a bad input, or the plant state became non-finite (time and
            entry named) unless ``allow_divergence``.
    """
    d = robot.dims
    require_double(robot, "the sampled-data loop")
    kinds = robot.manifest["sampled"]["kinds"]
    check_loop_inputs(loop, kind_entry(loop, kinds), n=d["N"], n_sc=d["NSC"])
    check_array(x0, name="x0", shape=(d["NX"],), dtype=np.float64)
    check_array(p, name="p", shape=(d["NP"],), dtype=np.float64)
    for array, name in ((x0, "x0"), (p, "p")):
        check_finite(array, name=name)
    if read_out is not None:
        check_array(read_out, name="read_out", shape=(loop.n_periods, d["NREAD"]), dtype=np.float64)
    seed = check_count(seed, name="seed", high=2**64 - 1)
    n_periods, sc, table = loop.n_periods, loop.sc, loop.table
    knots, entries = robot.table_arrays(table)
    xi = np.zeros(max(1, d["SAMPLED_NXI"]))
    xi[: loop.xi0.size] = loop.xi0
    x_out = np.zeros((n_periods + 1, d["NX"]))
    tau_out = np.zeros((max(1, n_periods), d["N"]))
    gains_f = np.asfortranarray(loop.gains, dtype=float)
    fault = (ctypes.c_int * 2)()
    work = robot.manifest["sampled"]["work"]
    iw = np.zeros(work["sz_iw"] + 1, dtype=np.int64)
    w = np.zeros(work["sz_w"] + 1)
    p_real = ctypes.POINTER(ctypes.c_double)

    def ptr(a: np.ndarray) -> Any:
        return a.ctypes.data_as(p_real)

    fn = robot.symbol(f"{robot.name}_sampled_ws")
    if fn.argtypes is None:  # once per library (batches call from many threads)
        fn.restype = ctypes.c_int  # before argtypes, which other threads test
        fn.argtypes = [
            ctypes.c_int,
            p_real,
            p_real,
            p_real,
            p_real,
            ctypes.c_ulonglong,
            ctypes.c_int,
            ctypes.c_int,
            p_real,
            p_real,
            p_real,
            ctypes.c_double,
            ctypes.c_int,
            p_real,
            p_real,
            p_real,
            ctypes.POINTER(ctypes.c_int),
            ctypes.POINTER(ctypes.c_longlong),
            p_real,
        ]
    done = fn(
        loop.kind,
        ptr(x0),
        ptr(xi),
        ptr(p),
        ptr(sc),
        ctypes.c_ulonglong(seed),
        table.n_pieces,
        table.degree,
        ptr(knots),
        ptr(entries),
        ptr(gains_f),
        ctypes.c_double(0.0),
        n_periods,
        ptr(x_out),
        ptr(tau_out),
        None if read_out is None else ptr(read_out),
        fault,
        iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
        ptr(w),
    )
    if fault[0] == Fault.NONFINITE and allow_divergence:
        return x_out[: done + 1], tau_out[:done], done
    if fault[0] != Fault.NONE:
        names = robot.manifest["orderings"]["x"]
        entry = f" in {names[fault[1]]}" if 0 <= fault[1] < len(names) else ""
        raise NumericalFaultError(
            f"{source}: sampled run stopped in period {done + 1} "
            f"(t = {(done + 1) * sc[0]:.6g} s): {Fault.describe(fault[0])}{entry}"
        )
    return x_out, tau_out[:n_periods], n_periods


def sampled_python(
    controller: LoopController,
    f_plant: Any,
    loop: LoopInputs,
    *,
    x0: FloatArray,
    p: FloatArray,
    seed: int,
    desc: RobotDescription,
) -> tuple[FloatArray, FloatArray]:
    """The loop of the generated C with the CasADi graphs (for checks; slow).

    ``controller`` is the kind that runs (its law, predictor, windup and chains; ``loop.kind``
    is not read) and ``f_plant`` the parametric plant's ``x_dot_p(x, tau, p)``, RK4 over each
    period for the true plant (``p``) and for the estimator's model (``loop.sc``'s nominal
    parameters); the other arguments are :func:`mixedctl.sim.sampled_loop.sensed_loop`'s.
    """
    entry = {"xi_dim": controller.xi_dim, "n_gains": controller.n_gains}
    nx = 2 * (desc.n_joints + len(desc.elastic_indices))
    layout = layout_of(desc)
    check_loop_inputs(loop, entry, n=desc.n_joints, n_sc=layout.size)
    check_array(x0, name="x0", shape=(nx,), dtype=np.float64)
    check_finite(x0, name="x0")
    settings = layout.unpack(loop.sc)
    p_est = settings.p_est
    predictor = controller.predictor

    def predict(big: FloatArray, ref: FloatArray, gains: FloatArray) -> FloatArray:
        assert predictor is not None
        return np.asarray(predictor(big, ref, gains)[0], dtype=float).ravel()

    def law(y: FloatArray, xi: FloatArray, ref: FloatArray, g: FloatArray) -> Any:
        return controller.f(y, xi, ref, g)

    period, n_sub = settings.T, settings.n_sub
    return sensed_loop(
        loop,
        law=law,
        predictor=None if predictor is None else predict,
        windup=controller.windup,
        chains=controller.chains,
        chain_length=controller.chain_length,
        plant_step=lambda x, tau, _k: rk4_periods(f_plant, x, tau, p, period, n_sub),
        model_step=lambda x, tau: rk4_periods(f_plant, x, tau, p_est, period, n_sub),
        x0=x0,
        p=p,
        seed=seed,
        desc=desc,
    )
