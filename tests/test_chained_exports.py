"""Exported SX functions with chained bodies (``codegen/c_export.py``).

The chain performs CasADi's operations in CasADi's order: every output of the exported
function, and of an MX function calling it, has the bits of CasADi's own body, also with a
null input (zeros) or a null output (skipped). The chain compiles warning-free. Built without
``MIXEDCTL_CHAINS`` the same file runs CasADi's body (an embedded controller's build).
"""

from __future__ import annotations

import ctypes
import subprocess

import casadi as ca
import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.codegen.c_export import CHAINS_MACRO, chunk_exports
from mixedctl.codegen.generate import _functions
from mixedctl.control.prepare import prepare

STRICT = ["-std=c99", "-Wall", "-Wextra", "-pedantic"]
REAL = ctypes.POINTER(ctypes.c_double)


@pytest.fixture(scope="module")
def libraries(tmp_path_factory: pytest.TempPathFactory) -> tuple[list[ca.Function], dict]:
    c = prepare(ROBOTS_DIR / "5r_mixed.yaml").controller
    roles, optional = _functions(c)
    exported = {f.name(): f for f in [*roles.values(), *optional]}  # as the library exports them
    functions = [exported[c.f_controller.name()], exported[c.f_closed_loop.name()]]
    assert functions[1].is_a("MXFunction")  # the closed loop calls the controller
    folder = tmp_path_factory.mktemp("chained")
    gen = ca.CodeGenerator("plain.c", {"with_header": False})
    for f in functions:
        gen.add(f)
    gen.generate(str(folder) + "/")
    plain = (folder / "plain.c").read_text()
    result = chunk_exports(plain, functions, prefix="t5", min_ops=1000)
    chained, done = result.source, result.done
    assert done == (c.f_controller.name(),)  # the MX function keeps its body and calls it
    assert chained.count("static void t5_x0_p") > 5  # a real chain
    (folder / "chained.c").write_text(chained)
    # the chains are compiled only with MIXEDCTL_CHAINS (the host library's build); without
    # it (an embedded build of the file as it is) CasADi's body is what remains
    for defined, expected in ((True, True), (False, False)):
        flags = [f"-D{CHAINS_MACRO}"] if defined else []
        text = subprocess.run(["cc", "-E", "-P", *flags, str(folder / "chained.c")],
                              capture_output=True, text=True, check=True).stdout  # fmt: skip
        assert ("t5_x0(" in text) is expected
    libs = {}
    for tag, src, macros in (("plain", "plain", []), ("chained", "chained", [f"-D{CHAINS_MACRO}"]),
                             ("whole", "chained", [])):  # fmt: skip
        path, lib = folder / f"{src}.c", folder / f"lib{tag}.so"
        cmd = ["cc", *STRICT, *macros, "-O1", "-fPIC", "-shared", str(path), "-o", str(lib), "-lm"]
        built = subprocess.run(cmd, capture_output=True, text=True, check=True)
        # CasADi's own C warns (unused parameters: the library silences them); the chain not
        assert "t5_x" not in built.stderr and "scratch" not in built.stderr, built.stderr[-2000:]
        libs[tag] = ctypes.CDLL(str(lib))
    return functions, libs


def _call(lib: ctypes.CDLL, f: ca.Function, ins: list[np.ndarray | None], skip: int | None):
    """CasADi's C API of ``f``: outputs (``None`` where the output was not asked for)."""
    outs = [None if o == skip else np.full(f.nnz_out(o), np.nan) for o in range(f.n_out())]
    # the MX function uses the arg and res arrays beyond its own inputs and outputs
    args = (REAL * f.sz_arg())(*[None if a is None else a.ctypes.data_as(REAL) for a in ins])
    res = (REAL * f.sz_res())(*[None if o is None else o.ctypes.data_as(REAL) for o in outs])
    iw = np.zeros(f.sz_iw() + 1, dtype=np.int64)
    w = np.zeros(f.sz_w() + 1)
    fn = getattr(lib, f.name())
    assert fn(args, res, iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
              w.ctypes.data_as(REAL), 0) == 0  # fmt: skip
    return outs


@pytest.mark.parametrize("case", ["all", "null input", "null output"])
def test_chained_body_has_casadis_bits(libraries, case: str) -> None:  # type: ignore[no-untyped-def]
    functions, libs = libraries
    rng = np.random.default_rng(3)
    for f in functions:
        for _ in range(10):
            ins: list[np.ndarray | None] = [rng.uniform(-1, 1, f.nnz_in(i))
                                            for i in range(f.n_in())]  # fmt: skip
            ins[-1] = rng.uniform(1, 100, f.nnz_in(f.n_in() - 1))  # gains
            if case == "null input":
                ins[1] = None
            skip = 1 if case == "null output" else None
            plain = _call(libs["plain"], f, ins, skip)
            for other in ("chained", "whole"):
                for a, b in zip(plain, _call(libs[other], f, ins, skip), strict=True):
                    assert (a is None) == (b is None)
                    if a is not None:
                        assert np.all(np.isfinite(a))
                        np.testing.assert_array_equal(a, b)
