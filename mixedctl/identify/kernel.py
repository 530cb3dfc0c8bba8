"""The regressor's columns at every sample of a log, in compiled C.

A log of 60 s at 1 kHz is 60,000 samples of a regressor with a few hundred nonzeros: CasADi's
virtual machine evaluates them in seconds, and converting its result to NumPy takes as long
again. Here the regressor's nonzeros (the chosen columns only) are generated as C, compiled
into a library private to this call (built, loaded and deleted: nothing cached can be stale)
and evaluated straight into a NumPy array, split over the cores.
"""

from __future__ import annotations

import ctypes
import os
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..codegen.build import compile_shared, compiler_config
from ..codegen.c_instances import instantiate, template
from ..codegen.generate import silence_unused
from ..model.regressor import Regressor

__all__ = ["CompiledColumns", "SparseColumns", "regressor_columns"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class SparseColumns:
    """Some columns of ``Y`` at every sample, as their structural nonzeros.

    Attributes:
        values: ``(samples, nnz)``: the nonzeros at each sample.
        rows, cols: each nonzero's equation row and column (among the columns chosen).
        shape: ``(N + N_e, columns)`` of one sample's matrix.
    """

    values: FloatArray
    rows: IntArray
    cols: IntArray
    shape: tuple[int, int]

    def take(self, samples: slice) -> SparseColumns:
        """The same columns at some of the samples."""
        return SparseColumns(values=self.values[samples], rows=self.rows, cols=self.cols,
                             shape=self.shape)  # fmt: skip

    def dense(self, values: FloatArray | None = None) -> FloatArray:
        """``(samples, N + N_e, columns)`` from ``values`` (default: this one's)."""
        v = self.values if values is None else values
        out = np.zeros((v.shape[0], *self.shape))
        out[:, self.rows, self.cols] = v
        return out


def _nonzero_function(regressor: Regressor, columns: IntArray) -> tuple[ca.Function, ca.Sparsity]:
    f = regressor.f_regressor
    ins = f.sx_in()
    y = f(*ins)[:, [int(c) for c in columns]]
    sparsity = y.sparsity()
    nz = ca.vertcat(*[y.nz[k] for k in range(y.nnz())]) if y.nnz() else ca.SX(1, 1)
    g = ca.Function(f"{f.name()}_nz", ins, [nz], ["z", "zd", "zdd"], ["nz"])
    return g, sparsity


class CompiledColumns:
    """``Y[:, columns]`` compiled once, evaluated at many motions (a context manager).

    The library lives in a private temporary folder for the ``with`` block only.

    Raises:
        BuildError: on entry, the C compiler failed or is missing.
    """

    def __init__(self, regressor: Regressor, columns: IntArray) -> None:
        self._g, self._sparsity = _nonzero_function(regressor, columns)
        self._prefix = regressor.f_regressor.name().removesuffix("_regressor")  # the robot's
        self._width = regressor.f_regressor.size1_in(0)
        self._columns = len(columns)
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self._batch: Any = None

    def __enter__(self) -> CompiledColumns:
        g, prefix = self._g, self._prefix
        prelude = {
            "MX(s)": f"{prefix}_##s",
            "MX_NZ": str(self._width),
            "MX_NNZ": str(max(1, self._sparsity.nnz())),
            "MX_SZ_ARG": str(g.sz_arg()),
            "MX_SZ_RES": str(g.sz_res()),
        }
        self._tmp = tempfile.TemporaryDirectory(prefix="mixedctl-regressor-")
        folder = Path(self._tmp.name)
        gen = ca.CodeGenerator(f"{prefix}_regressor_nz.c", {"with_header": False, "verbose": False})
        gen.add(g)
        gen.generate(str(folder) + "/")
        source = folder / f"{prefix}_regressor_nz.c"
        body = instantiate(prelude, template("regressor_batch.c"))
        source.write_text(silence_unused(source.read_text()) + body)
        library = folder / f"lib{prefix}_regressor.so"
        try:
            compile_shared(source, library, compiler_config(optimization="-O1"))
        except BaseException:
            self._tmp.cleanup()
            raise
        batch = ctypes.CDLL(str(library))[f"{prefix}_regressor_batch"]
        pointer = ctypes.POINTER(ctypes.c_double)
        batch.argtypes = [ctypes.c_int, ctypes.c_int, pointer, pointer, pointer, pointer,
                          ctypes.POINTER(ctypes.c_longlong), pointer]  # fmt: skip
        batch.restype = ctypes.c_int
        self._batch = batch
        return self

    def __exit__(self, *exc: object) -> None:
        self._batch = None
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def __call__(
        self, z: FloatArray, zd: FloatArray, zdd: FloatArray, *, workers: int | None = None
    ) -> SparseColumns:
        """The columns at every row of ``z``, ``zd``, ``zdd`` (samples, N + N_e).

        Raises:
            FloatingPointError: the generated function reported a failure at a sample.
        """
        if self._batch is None:
            raise RuntimeError("CompiledColumns is evaluated inside its with block")
        g, sparsity, batch = self._g, self._sparsity, self._batch
        pointer = ctypes.POINTER(ctypes.c_double)
        inputs = [np.ascontiguousarray(a, dtype=np.float64) for a in (z, zd, zdd)]
        count = inputs[0].shape[0]
        if any(a.shape != (count, self._width) for a in inputs):  # the C reads count rows
            raise ValueError(f"z, zd, zdd: expected ({count}, {self._width}) each")
        out = np.empty((count, max(1, sparsity.nnz())))
        n_workers = max(1, min(workers or os.cpu_count() or 1, count))
        bounds = np.linspace(0, count, n_workers + 1).astype(int)

        def run(k: int) -> int:
            # each worker its own scratch; ctypes releases the GIL for the call
            iw = np.zeros(max(1, g.sz_iw()), dtype=np.int64)
            w = np.zeros(max(1, g.sz_w()))
            first, size = int(bounds[k]), int(bounds[k + 1] - bounds[k])
            done: int = batch(first, size, *(a.ctypes.data_as(pointer) for a in inputs),
                              out.ctypes.data_as(pointer),
                              iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
                              w.ctypes.data_as(pointer))  # fmt: skip
            return done - size

        with ThreadPoolExecutor(max_workers=n_workers) as pool:
            failed = [k for k, short in enumerate(pool.map(run, range(n_workers))) if short]
        if failed:
            raise FloatingPointError("the generated regressor failed at a sample")
        rows, cols = (np.asarray(v, dtype=np.int64) for v in sparsity.get_triplet())
        return SparseColumns(values=out[:, : sparsity.nnz()], rows=rows, cols=cols,
                             shape=(sparsity.size1(), self._columns))  # fmt: skip


def regressor_columns(
    regressor: Regressor,
    columns: IntArray,
    z: FloatArray,
    zd: FloatArray,
    zdd: FloatArray,
    *,
    workers: int | None = None,
) -> SparseColumns:
    """``Y[:, columns]`` at every row of ``z``, ``zd``, ``zdd`` (samples, N + N_e).

    Compiled for this call only (:class:`CompiledColumns`).

    Raises:
        BuildError: the C compiler failed or is missing.
        FloatingPointError: the generated function reported a failure at a sample.
    """
    with CompiledColumns(regressor, columns) as kernel:
        return kernel(z, zd, zdd, workers=workers)
