"""ctypes binding of a generated library: typed, shape-checked, work buffers preallocated.

Every call checks each array (type, dtype, shape, contiguity) in Python before any C code
runs, so a bad call raises ``ValueError`` instead of corrupting memory. Matrices are passed
to C in column-major order (CasADi's), copied into preallocated buffers.
"""

from __future__ import annotations

import ctypes
import json
import mmap
import sys
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..codegen.artifacts import MANIFEST, sha256_file
from ..errors import MixedctlError

__all__ = ["CompiledRobot", "RolloutResult", "StaleLibraryError", "check_array"]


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


class StaleLibraryError(MixedctlError):
    """The generated library does not match its description or its manifest."""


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


class _Function:
    """One CasADi-generated function of the library."""

    def __init__(self, lib: ctypes.CDLL, sig: dict[str, Any], dtype: type) -> None:
        self.name = sig["name"]
        self.dtype = dtype
        c_real = ctypes.c_double if dtype is np.float64 else ctypes.c_float
        p_real = ctypes.POINTER(c_real)
        self._fn = getattr(lib, self.name)
        self._fn.argtypes = [
            ctypes.POINTER(p_real),
            ctypes.POINTER(p_real),
            ctypes.POINTER(ctypes.c_longlong),
            p_real,
            ctypes.c_int,
        ]
        self._fn.restype = ctypes.c_int
        work = sig["work"]
        self.in_shapes = [tuple(s["shape"]) for s in sig["inputs"]]
        self.in_names = [s["name"] for s in sig["inputs"]]
        self.out_shapes = [tuple(s["shape"]) for s in sig["outputs"]]
        self._in = [np.zeros(s, dtype=dtype, order="F") for s in self.in_shapes]
        self._out = [np.zeros(s, dtype=dtype, order="F") for s in self.out_shapes]
        self._iw = np.zeros(max(1, work["sz_iw"]), dtype=np.int64)
        self._w = np.zeros(max(1, work["sz_w"]), dtype=dtype)
        self._arg = (p_real * max(1, work["sz_arg"]))()
        self._res = (p_real * max(1, work["sz_res"]))()
        for i, buf in enumerate(self._in):
            self._arg[i] = buf.ctypes.data_as(p_real)
        for i, buf in enumerate(self._out):
            self._res[i] = buf.ctypes.data_as(p_real)
        self._iw_p = self._iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong))
        self._w_p = self._w.ctypes.data_as(p_real)

    def expected_shape(self, i: int) -> tuple[int, ...]:
        rows, cols = self.in_shapes[i]
        return (rows,) if cols == 1 else (rows, cols)

    def __call__(self, *arrays: np.ndarray) -> list[np.ndarray]:
        if len(arrays) != len(self._in):
            raise ValueError(
                f"{self.name}: expected {len(self._in)} arrays ({', '.join(self.in_names)})"
            )
        for i, value in enumerate(arrays):
            shape = self.expected_shape(i)
            check_array(
                value, name=f"{self.name}.{self.in_names[i]}", shape=shape, dtype=self.dtype
            )
            self._in[i][...] = value.reshape(self._in[i].shape)
        if self._fn(self._arg, self._res, self._iw_p, self._w_p, 0) != 0:
            raise RuntimeError(f"{self.name}: the generated function reported an error")
        return [o[:, 0].copy() if o.shape[1] == 1 else np.ascontiguousarray(o) for o in self._out]


@dataclass(frozen=True)
class RolloutResult:
    """Output of the compiled rollout.

    Attributes:
        X: closed-loop states, row ``k`` at ``t0 + k h`` (completed rows only).
        tau: torques at the same times.
        steps: completed steps.
        fault: ``None``, or ``(kind, state index)`` with kind ``nonfinite`` or ``bound``.
    """

    X: NDArray[Any]
    tau: NDArray[Any]
    steps: int
    fault: tuple[str, int] | None


class CompiledRobot:
    """A generated library loaded through ctypes.

    Args:
        directory: the generated folder (``manifest.json``, ``lib<name>.so``).
        digest: when given, the description digest the library must have been built from.

    Raises:
        StaleLibraryError: missing files, a library changed since its manifest, or a
            manifest of another description.
    """

    def __init__(self, directory: Path, *, digest: str | None = None) -> None:
        manifest_path = directory / MANIFEST
        try:
            manifest = json.loads(manifest_path.read_text())
        except (OSError, ValueError):
            raise StaleLibraryError(f"{manifest_path}: missing or unreadable manifest") from None
        library = directory / manifest["library"]
        if not library.exists():
            raise StaleLibraryError(f"{library}: library missing; run mixedctl codegen")
        if sha256_file(library) != manifest["library_sha256"]:
            raise StaleLibraryError(f"{library}: library does not match its manifest; regenerate")
        if digest is not None and manifest["description_sha256"] != digest:
            raise StaleLibraryError(
                f"{library}: built from another version of the description; regenerate"
            )
        self.directory = directory
        self.manifest = manifest
        self.name: str = manifest["robot"]
        self.dtype: type = np.float64 if manifest["precision"] == "double" else np.float32
        self.dims: dict[str, int] = manifest["dimensions"]
        self._lib = ctypes.CDLL(str(library.resolve()))
        self.functions = {
            sig["name"][len(self.name) + 1 :]: _Function(self._lib, sig, self.dtype)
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
        jet.argtypes = [p_real, p_real, c_real, p_real]
        jet.restype = None
        self._reference_jet = jet
        work = self.manifest["rollout_work"]
        self._r_iw = np.zeros(work["sz_iw"] + 1, dtype=np.int64)
        self._r_w = np.zeros(work["rollout_sz_w"], dtype=self.dtype)
        self._fault = (ctypes.c_int * 2)()

    def reference_jet(self, *, coeffs: np.ndarray, window: np.ndarray, t: float) -> np.ndarray:
        """The desired jet ``(N, L+1)`` at time ``t`` [s], as the rollout evaluates it in C.

        Args:
            coeffs: reference polynomials ``(N, NCOEF)`` in ``t - window[0]``.
            window: ``[t_start, t_end]`` [s]; outside it the reference is held.
            t: time [s].
        """
        d, dt = self.dims, self.dtype
        check_array(coeffs, name="coeffs", shape=(d["N"], d["NCOEF"]), dtype=dt)
        check_array(window, name="window", shape=(2,), dtype=dt)
        ref: NDArray[Any] = np.zeros((d["N"], d["L"] + 1), dtype=dt, order="F")
        coeffs_f = np.asfortranarray(coeffs)
        p = self._p_real
        self._reference_jet(
            coeffs_f.ctypes.data_as(p), window.ctypes.data_as(p), self._c_real(t),
            ref.ctypes.data_as(p),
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
        coeffs: np.ndarray,
        window: np.ndarray,
        gains: np.ndarray,
        t0: float,
        h: float,
        n_steps: int,
        bounds: np.ndarray | None = None,
    ) -> RolloutResult:
        """Run ``n_steps`` closed-loop RK4 steps in C (see the generated header)."""
        d, dt = self.dims, self.dtype
        check_array(X0, name="X0", shape=(d["NS"],), dtype=dt)
        check_array(coeffs, name="coeffs", shape=(d["N"], d["NCOEF"]), dtype=dt)
        check_array(window, name="window", shape=(2,), dtype=dt)
        check_array(gains, name="gains", shape=(d["N"], d["L"]), dtype=dt)
        if bounds is not None:
            check_array(bounds, name="bounds", shape=(d["NS"],), dtype=dt)
        if not isinstance(n_steps, int) or n_steps < 0 or not np.isfinite(h) or h <= 0:
            raise ValueError("n_steps must be a non-negative int and h a positive number")
        x_out = _output_array((n_steps + 1, d["NS"]), dt)
        tau_out = _output_array((n_steps + 1, d["N"]), dt)
        coeffs_f = np.asfortranarray(coeffs)
        gains_f = np.asfortranarray(gains)
        p = self._p_real

        def ptr(a: np.ndarray) -> Any:
            return a.ctypes.data_as(p)

        populate = _populate_in_background(x_out)
        done = self._rollout(
            ptr(X0),
            ptr(coeffs_f),
            ptr(window),
            ptr(gains_f),
            self._c_real(t0),
            self._c_real(h),
            n_steps,
            ptr(bounds) if bounds is not None else None,
            ptr(x_out),
            ptr(tau_out),
            self._fault,
            self._r_iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
            ptr(self._r_w),
        )
        if populate is not None:
            populate.join()
        kind = {0: None, 1: "nonfinite", 2: "bound"}[self._fault[0]]
        fault = None if kind is None else (kind, int(self._fault[1]))
        return RolloutResult(X=x_out[: done + 1], tau=tau_out[: done + 1], steps=done, fault=fault)
