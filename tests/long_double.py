"""A CasADi function evaluated in the C ``long double`` (x86: 64-bit mantissa), for tests.

The reference against which a double evaluation's rounding is measured: 2^-64 is 2,048 times
finer than double's 2^-53, so the difference of a double result from this one is the double
result's own rounding to about 1/2000. Built with CasADi's ``casadi_real = long double`` and
``tgmath.h``, so that the sines and square roots are ``sinl`` and ``sqrtl``.
"""

from __future__ import annotations

import ctypes
import tempfile
from collections.abc import Callable
from pathlib import Path

import casadi as ca
import numpy as np

from mixedctl.codegen.build import compile_shared, compiler_config
from mixedctl.codegen.generate import silence_unused

__all__ = ["long_double_available", "long_double_function"]


def long_double_available() -> bool:
    """Whether ``long double`` is wider than ``double`` here and NumPy's is the C one."""
    wide = np.finfo(np.longdouble).nmant > np.finfo(np.float64).nmant
    return bool(wide and ctypes.sizeof(ctypes.c_longdouble) == np.dtype(np.longdouble).itemsize)


def long_double_function(f: ca.Function) -> Callable[..., list[np.ndarray]]:
    """``call(*inputs) -> outputs``: ``f`` in ``long double`` (dense inputs and outputs)."""
    gen = ca.CodeGenerator("ld.c", {"casadi_real": "long double", "with_header": False})
    gen.add(f)
    source = f"#if MIXEDCTL_PART == 1\n{silence_unused(gen.dump())}\n#endif\n"
    with tempfile.TemporaryDirectory(prefix="mixedctl-ld-") as folder:
        c_file = Path(folder) / "ld.c"
        c_file.write_text(source)
        library = Path(folder) / "ld.so"
        compile_shared(c_file, library, compiler_config(optimization="-O1"), parts=[(1, "-O1")],
                       part_flags={1: ("-O1", "-include", "tgmath.h")})  # fmt: skip
        lib = ctypes.CDLL(str(library))
    fn = getattr(lib, f.name())
    fn.restype = ctypes.c_int
    pointers = ctypes.c_void_p * max(1, f.sz_arg())
    results = ctypes.c_void_p * max(1, f.sz_res())

    def call(*inputs: object) -> list[np.ndarray]:
        args = [np.ascontiguousarray(np.asarray(v, dtype=np.longdouble).ravel(order="F"))
                for v in inputs]  # fmt: skip
        for i, a in enumerate(args):
            assert a.size == f.nnz_in(i) == f.numel_in(i), (i, a.size)
        outs = [np.zeros(f.nnz_out(i), dtype=np.longdouble) for i in range(f.n_out())]
        arg = pointers(*[a.ctypes.data for a in args])
        res = results(*[o.ctypes.data for o in outs])
        iw = np.zeros(max(1, f.sz_iw()), dtype=np.int64)
        w = np.zeros(max(1, f.sz_w()), dtype=np.longdouble)
        if fn(arg, res, ctypes.c_void_p(iw.ctypes.data), ctypes.c_void_p(w.ctypes.data), 0):
            raise RuntimeError(f"{f.name()} failed in long double")
        return outs

    return call
