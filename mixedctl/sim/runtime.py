"""ctypes binding of a generated library: typed, shape-checked, identity-checked, thread-safe.

On load the library itself is asked what it is (``<name>_identity``, ``<name>_real_bytes``,
and each function's ``_n_in``/``_sparsity_in``/``_work``), and that must agree with the
manifest and with the description the caller expects; the manifest alone is never trusted
with a dimension. Every call checks each array (type, dtype, shape, contiguity) in Python
before any C code runs, so a bad call raises ``ValueError`` instead of corrupting memory.
Matrices are passed to C in column-major order (CasADi's). Work buffers are per thread (a
``CompiledRobot`` may be shared by threads; ctypes releases the GIL during each C call), and
the rollout's are allocated per call.
"""

from __future__ import annotations

import ctypes
import math
import mmap
import sys
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.bernstein import SUBDIVISIONS, JetTable, table_rows
from ..sampled.layout import Fault
from .budget import MAX_STEPS
from .library import StaleLibraryError, open_library

__all__ = [
    "CompiledRobot",
    "RolloutResult",
    "StaleLibraryError",
    "check_array",
    "check_count",
    "check_finite",
    "check_time",
]


# outputs at least this large are kept off transparent huge pages (see _output_array)
_LARGE_BYTES = 1 << 22


def _madvise(array: NDArray[Any], advice: int) -> None:
    """``madvise`` on the whole pages inside ``array`` (Linux only; failures are ignored)."""
    page = mmap.PAGESIZE
    start = -(-array.ctypes.data // page) * page
    end = (array.ctypes.data + array.nbytes) // page * page
    if end > start:
        madvise = ctypes.CDLL(None).madvise
        madvise.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
        madvise(start, end - start, advice)


def _output_array(shape: tuple[int, int], dtype: type) -> NDArray[Any]:
    """An uninitialized array for a rollout's output (the C code writes every kept row).

    NumPy advises the kernel to back allocations of 4 MiB and more with transparent huge
    pages. Where the kernel then compacts memory synchronously on page faults
    (``/sys/kernel/mm/transparent_hugepage/defrag = madvise``, as on this project's CI
    machines), a process that keeps many trajectories pays about 1 ms per MB on first touch:
    measured 10 ms for the 2R's 8 MB, against 2.5 ms with ordinary pages. On Linux the advice
    is withdrawn (``MADV_NOHUGEPAGE``) before the C code touches the memory.
    """
    out: NDArray[Any] = np.empty(shape, dtype=dtype)
    if out.nbytes >= _LARGE_BYTES and sys.platform.startswith("linux"):
        _madvise(out, mmap.MADV_NOHUGEPAGE)
    return out


def _populate_in_background(array: NDArray[Any]) -> threading.Thread | None:
    """Map a large output's pages from another thread while the rollout computes.

    ``MADV_POPULATE_WRITE`` (Linux 5.14) only fills the page tables, never the contents, so
    it is safe next to the C code writing the same memory; with a second core the first-touch
    page faults (about 2.5 ms for 8 MB) leave the rollout's critical path. Older kernels
    refuse the advice and nothing happens.
    """
    if array.nbytes < _LARGE_BYTES or not sys.platform.startswith("linux"):
        return None
    advice = getattr(mmap, "MADV_POPULATE_WRITE", 23)
    thread = threading.Thread(target=_madvise, args=(array, advice), daemon=True)
    thread.start()
    return thread


def check_array(value: object, *, name: str, shape: tuple[int, ...], dtype: type) -> np.ndarray:
    """Validate an input array; return it unchanged.

    Raises:
        ValueError: not an ndarray, wrong dtype, wrong shape, or not C-contiguous.
    """
    if not isinstance(value, np.ndarray):
        raise ValueError(
            f"{name}: expected a numpy.ndarray of shape {shape}, got {type(value).__name__}"
        )
    if value.dtype != np.dtype(dtype):
        raise ValueError(f"{name}: expected dtype {np.dtype(dtype)}, got {value.dtype}")
    if value.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {value.shape}")
    if not value.flags.c_contiguous:
        raise ValueError(f"{name}: expected a C-contiguous array of shape {shape}")
    return value


def check_finite(value: np.ndarray, *, name: str, positive: bool = False) -> None:
    """Every entry of an (already shape-checked) array finite (and ``> 0``)."""
    if not np.all(np.isfinite(value)):
        raise ValueError(f"{name}: every entry must be finite")
    if positive and not np.all(value > 0):
        raise ValueError(f"{name}: every entry must be > 0")


def check_time(value: object, *, name: str, positive: bool = False) -> float:
    """A finite real number [s] (``> 0`` if ``positive``), as the C ``double`` it becomes.

    A NaN time would be read by the reference lookup as "before the start" and run with
    finite, wrong numbers; it is refused here.
    """
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise ValueError(f"{name}: expected a real number, got {type(value).__name__}")
    number = float(value)
    if not math.isfinite(number) or (positive and not number > 0.0):
        raise ValueError(f"{name}: must be a finite{' positive' if positive else ''} number")
    return number


def check_count(value: object, *, name: str, low: int = 0, high: int = MAX_STEPS) -> int:
    """An integer in ``[low, high]``: a C ``int`` that cannot wrap (2**31 would be negative)."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise ValueError(f"{name}: expected an int, got {type(value).__name__}")
    if not low <= int(value) <= high:
        raise ValueError(f"{name}: must be from {low} to {high}, got {int(value)}")
    return int(value)


class _Function:
    """One CasADi-generated function of the library, its shapes read from the library."""

    def __init__(self, lib: ctypes.CDLL, sig: dict[str, Any], dtype: type, where: Path) -> None:
        self.name = sig["name"]
        self.dtype = dtype
        c_real = ctypes.c_double if dtype is np.float64 else ctypes.c_float
        self._p_real = ctypes.POINTER(c_real)
        self._fn = _symbol(lib, self.name, where)
        self._fn.argtypes = [
            ctypes.POINTER(self._p_real),
            ctypes.POINTER(self._p_real),
            ctypes.POINTER(ctypes.c_longlong),
            self._p_real,
            ctypes.c_int,
        ]
        self._fn.restype = ctypes.c_int
        self.in_names = [s["name"] for s in sig["inputs"]]
        self.in_shapes, self.out_shapes, work = _library_signature(lib, self.name, where)
        declared = (
            [tuple(s["shape"]) for s in sig["inputs"]],
            [tuple(s["shape"]) for s in sig["outputs"]],
        )
        if declared != (self.in_shapes, self.out_shapes):
            raise StaleLibraryError(
                f"{where}: {self.name}: the manifest's array shapes are not the library's; "
                "regenerate"
            )
        # the C function's own work sizes (CasADi's Function may report more than its C needs)
        self.work = work
        self._local = threading.local()

    def _buffers(self) -> tuple[list[np.ndarray], list[np.ndarray], Any, Any, Any, Any]:
        """This thread's argument buffers and pointer arrays (made on first use)."""
        bufs = getattr(self._local, "bufs", None)
        if bufs is None:
            p_real, work = self._p_real, self.work
            ins: list[NDArray[Any]] = [
                np.zeros(s, dtype=self.dtype, order="F") for s in self.in_shapes
            ]
            outs: list[NDArray[Any]] = [
                np.zeros(s, dtype=self.dtype, order="F") for s in self.out_shapes
            ]
            iw = np.zeros(max(1, work["sz_iw"]), dtype=np.int64)
            w: NDArray[Any] = np.zeros(max(1, work["sz_w"]), dtype=self.dtype)
            arg = (p_real * max(1, work["sz_arg"], len(ins)))()
            res = (p_real * max(1, work["sz_res"], len(outs)))()
            for i, buf in enumerate(ins):
                arg[i] = buf.ctypes.data_as(p_real)
            for i, buf in enumerate(outs):
                res[i] = buf.ctypes.data_as(p_real)
            bufs = (ins, outs, arg, res, iw, w)
            self._local.bufs = bufs
        return bufs

    def expected_shape(self, i: int) -> tuple[int, ...]:
        rows, cols = self.in_shapes[i]
        return (rows,) if cols == 1 else (rows, cols)

    def __call__(self, *arrays: np.ndarray) -> list[np.ndarray]:
        if len(arrays) != len(self.in_shapes):
            raise ValueError(
                f"{self.name}: expected {len(self.in_shapes)} arrays ({', '.join(self.in_names)})"
            )
        ins, outs, arg, res, iw, w = self._buffers()
        for i, value in enumerate(arrays):
            shape = self.expected_shape(i)
            check_array(
                value, name=f"{self.name}.{self.in_names[i]}", shape=shape, dtype=self.dtype
            )
            ins[i][...] = value.reshape(ins[i].shape)
        iw_p = iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong))
        if self._fn(arg, res, iw_p, w.ctypes.data_as(self._p_real), 0) != 0:
            raise RuntimeError(f"{self.name}: the generated function reported an error")
        return [o[:, 0].copy() if o.shape[1] == 1 else o.copy(order="C") for o in outs]


def _symbol(lib: ctypes.CDLL, name: str, where: Path) -> Any:
    try:
        return getattr(lib, name)
    except AttributeError:
        raise StaleLibraryError(f"{where}: the library has no function {name}") from None


def _library_signature(
    lib: ctypes.CDLL, name: str, where: Path
) -> tuple[list[tuple[int, int]], list[tuple[int, int]], dict[str, int]]:
    """Input and output shapes and work sizes, as the library's own CasADi metadata says."""
    c_int = ctypes.c_longlong
    shapes: list[list[tuple[int, int]]] = []
    for kind in ("in", "out"):
        count = _symbol(lib, f"{name}_n_{kind}", where)
        count.restype, count.argtypes = c_int, []
        sparsity = _symbol(lib, f"{name}_sparsity_{kind}", where)
        sparsity.restype, sparsity.argtypes = ctypes.POINTER(c_int), [c_int]
        n = int(count())
        if not 0 <= n <= 64:
            raise StaleLibraryError(f"{where}: {name}: implausible number of {kind}puts {n}")
        found = []
        for i in range(n):
            sp = sparsity(i)
            if not sp:
                raise StaleLibraryError(f"{where}: {name}: no sparsity for {kind}put {i}")
            found.append((int(sp[0]), int(sp[1])))
        shapes.append(found)
    work_fn = _symbol(lib, f"{name}_work", where)
    work_fn.restype = ctypes.c_int
    work_fn.argtypes = [ctypes.POINTER(c_int)] * 4
    sizes = [c_int() for _ in range(4)]
    work_fn(*(ctypes.byref(v) for v in sizes))
    work = dict(zip(("sz_arg", "sz_res", "sz_iw", "sz_w"), (int(v.value) for v in sizes),
                    strict=True))  # fmt: skip
    return shapes[0], shapes[1], work


@dataclass(frozen=True)
class RolloutResult:
    """Output of the compiled rollout.

    Attributes:
        X: closed-loop states, row ``k`` at ``t0 + k h`` (completed rows only).
        tau: torques at the same times.
        steps: completed steps.
        fault: ``None``, or ``(kind, index)``: kind ``nonfinite`` or ``bound`` with the state
            index, ``reference``, or ``singular`` with the index of the ratio ``rho_k``.
        X_next: on a fault after the start, the state that failed the check, else ``None``.
    """

    X: NDArray[Any]
    tau: NDArray[Any]
    steps: int
    fault: tuple[str, int] | None
    X_next: NDArray[Any] | None = None


class CompiledRobot:
    """A generated library loaded through ctypes.

    Args:
        directory: the generated folder (``manifest.json``, ``lib<name>.so``).
        digest: when given, the description digest the library must have been built from.

    Raises:
        StaleLibraryError: missing files, a library changed since its manifest, or a
            manifest of another description.
    """

    def __init__(
        self,
        directory: Path,
        *,
        digest: str | None = None,
        manifest: dict[str, Any] | None = None,
    ) -> None:
        loaded = open_library(directory, digest=digest, manifest=manifest)
        manifest = loaded.manifest
        self.directory = directory
        self.manifest = manifest
        self.name: str = manifest["robot"]
        self.dtype: type = np.float64 if manifest["precision"] == "double" else np.float32
        self.dims: dict[str, int] = {k: int(v) for k, v in manifest["dimensions"].items()}
        self._lib = loaded.lib
        self.functions = {
            sig["name"][len(self.name) + 1 :]: _Function(self._lib, sig, self.dtype, loaded.path)
            for sig in manifest["functions"]
        }
        self._setup_rollout()

    def _setup_rollout(self) -> None:
        c_real = ctypes.c_double if self.dtype is np.float64 else ctypes.c_float
        p_real = ctypes.POINTER(c_real)
        self._p_real = p_real
        self._c_real = c_real
        fn = getattr(self._lib, f"{self.name}_rollout_ws")
        fn.argtypes = [
            p_real,
            ctypes.c_int,
            ctypes.c_int,
            p_real,
            p_real,
            p_real,
            c_real,
            c_real,
            ctypes.c_int,
            p_real,
            p_real,
            p_real,
            ctypes.POINTER(ctypes.c_int),
            ctypes.POINTER(ctypes.c_longlong),
            p_real,
        ]
        fn.restype = ctypes.c_int
        self._rollout = fn
        jet = getattr(self._lib, f"{self.name}_reference_jet")
        jet.argtypes = [ctypes.c_int, ctypes.c_int, p_real, p_real, c_real, p_real]
        jet.restype = None
        self._reference_jet = jet
        self._work = {k: int(v) for k, v in self.manifest["rollout_work"].items()}

    def symbol(self, name: str) -> Any:
        """A C symbol of the library (its ``argtypes`` are the caller's to set)."""
        return _symbol(self._lib, name, self.directory)

    def table_arrays(self, table: JetTable) -> tuple[np.ndarray, np.ndarray]:
        """``table``'s knots and entries as the library reads them (checked)."""
        return self._table_arrays(table)

    def _table_arrays(self, table: JetTable) -> tuple[np.ndarray, np.ndarray]:
        """``table``'s knots and entries as C-contiguous arrays of the library's type."""
        d = self.dims
        if table.table.shape[2] != d["N"] or table.n_derivatives < d["L"]:
            raise ValueError(
                f"the reference table has {table.table.shape[2]} joints and derivatives up "
                f"to {table.n_derivatives}; this library needs {d['N']} and {d['L']}"
            )
        if table.n_derivatives != d["L"]:
            raise ValueError(f"tabulate the reference to exactly L = {d['L']} derivatives")
        # the C reads n_pieces x SUBDIVISIONS blocks of table_rows(degree, L) rows: a table of
        # any other shape would be read out of bounds
        expected = (table.n_pieces * SUBDIVISIONS, table_rows(table.degree, d["L"]), d["N"])
        if table.table.shape != expected or table.knots.shape != (table.n_pieces + 1,):
            raise ValueError(
                f"the reference table has shape {table.table.shape}, its degree "
                f"{table.degree} and {table.n_pieces} pieces need {expected}"
            )
        knots: NDArray[Any] = np.ascontiguousarray(table.knots, dtype=self.dtype)
        entries: NDArray[Any] = np.ascontiguousarray(table.table, dtype=self.dtype)
        if not (np.all(np.isfinite(knots)) and np.all(np.diff(knots) > 0)):
            raise ValueError("the reference knots must be finite and increasing")
        check_finite(entries, name="the reference table")
        return knots, entries

    def reference_jet(self, *, table: JetTable, t: float) -> np.ndarray:
        """The desired jet ``(N, L+1)`` at time ``t`` [s], as the rollout evaluates it in C.

        Args:
            table: the reference's derivative tables up to ``L`` (``Reference.table(L)``).
            t: time [s].
        """
        d, dt = self.dims, self.dtype
        t = check_time(t, name="t")
        knots, entries = self._table_arrays(table)
        ref: NDArray[Any] = np.zeros((d["N"], d["L"] + 1), dtype=dt, order="F")
        p = self._p_real
        self._reference_jet(
            table.n_pieces, table.degree, knots.ctypes.data_as(p), entries.ctypes.data_as(p),
            self._c_real(t), ref.ctypes.data_as(p),
        )  # fmt: skip
        return ref

    def __call__(self, function: str, *arrays: np.ndarray) -> list[np.ndarray]:
        """Call a generated function by its short name (``controller``, ``x_dot``, ...)."""
        try:
            f = self.functions[function]
        except KeyError:
            raise ValueError(f"no function {function!r}; have {sorted(self.functions)}") from None
        return f(*arrays)

    def rollout(
        self,
        X0: np.ndarray,
        *,
        table: JetTable,
        gains: np.ndarray,
        t0: float,
        h: float,
        n_steps: int,
        bounds: np.ndarray | None = None,
    ) -> RolloutResult:
        """Run ``n_steps`` closed-loop RK4 steps in C (see the generated header)."""
        d, dt = self.dims, self.dtype
        check_array(X0, name="X0", shape=(d["NS"],), dtype=dt)
        knots, entries = self._table_arrays(table)
        check_array(gains, name="gains", shape=(d["N"], d["L"]), dtype=dt)
        check_finite(X0, name="X0")
        check_finite(gains, name="gains")
        if bounds is not None:
            check_array(bounds, name="bounds", shape=(d["NS"],), dtype=dt)
            check_finite(bounds, name="bounds", positive=True)  # a NaN bound would never stop
        t0 = check_time(t0, name="t0")
        h = check_time(h, name="h", positive=True)
        n_steps = check_count(n_steps, name="n_steps")
        if not math.isfinite(t0 + n_steps * h):
            raise ValueError("t0 + n_steps * h: must be finite")
        x_out = _output_array((n_steps + 1, d["NS"]), dt)
        tau_out = _output_array((n_steps + 1, d["N"]), dt)
        gains_f = np.asfortranarray(gains)
        p = self._p_real

        def ptr(a: np.ndarray) -> Any:
            return a.ctypes.data_as(p)

        # work arrays per call: a CompiledRobot may run rollouts in several threads at once
        r_iw = np.zeros(self._work["sz_iw"] + 1, dtype=np.int64)
        r_w: NDArray[Any] = np.zeros(self._work["rollout_sz_w"], dtype=dt)
        fault_code = (ctypes.c_int * 2)()
        populate = _populate_in_background(x_out)
        done = self._rollout(
            ptr(X0),
            table.n_pieces,
            table.degree,
            ptr(knots),
            ptr(entries),
            ptr(gains_f),
            self._c_real(t0),
            self._c_real(h),
            n_steps,
            ptr(bounds) if bounds is not None else None,
            ptr(x_out),
            ptr(tau_out),
            fault_code,
            r_iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
            ptr(r_w),
        )
        if populate is not None:
            populate.join()
        # the rollout emits NONFINITE, BOUND, REFERENCE and SINGULAR: "nonfinite", ...
        kind = None if fault_code[0] == Fault.NONE else Fault(fault_code[0]).name.lower()
        fault = None if kind is None else (kind, int(fault_code[1]))
        failed = x_out[done + 1] if fault is not None and done < n_steps else None
        return RolloutResult(X=x_out[: done + 1], tau=tau_out[: done + 1], steps=done,
                             fault=fault, X_next=failed)  # fmt: skip
