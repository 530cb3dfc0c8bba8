"""Large robots: the chunked closed loop, the C file in parts, progress on the terminal."""

from __future__ import annotations

import ctypes
import io
import subprocess
import time
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from helpers import ROBOTS_DIR, planar

from mixedctl.codegen.artifacts import part_levels
from mixedctl.codegen.build import compiler_config
from mixedctl.codegen.c_chunks import emit_chunked
from mixedctl.codegen.generate import generate_code
from mixedctl.codegen.parts import CHAIN_PART_OPS, COLD_OPS, HOT_PART
from mixedctl.control.controller import build_controller
from mixedctl.control.prepare import prepare
from mixedctl.model.dynamics import build_dynamics
from mixedctl.sim.rollout import compiled_robot


@pytest.mark.parametrize("chunk", [37, 400])
def test_chunked_closed_loop_equals_casadis_bitwise(chunk: int, tmp_path: Path) -> None:
    """The chain of small functions performs CasADi's operations: the same bits as CasADi's
    own generated function, on a 3-joint arm with gravity (sines, divisions, long sums)."""
    c = build_controller(build_dynamics(planar("REE", seed=4)))
    f = c.f_closed_loop
    code = emit_chunked(f, "clx", chunk=chunk)
    assert code.parts > 1
    gen = ca.CodeGenerator("cl.c", {"with_header": False})
    gen.add(f)
    gen.generate(str(tmp_path) + "/")
    n_in = [f.numel_in(i) for i in range(3)]
    n_out = [f.numel_out(i) for i in range(2)]
    wrapper = f"""
#include <math.h>
#define casadi_real double
{code.source}
void chunked(const double* a, const double* b, const double* g, double* o0, double* o1,
             double* s) {{ clx(a, b, g, o0, o1, s); }}
"""
    (tmp_path / "chunked.c").write_text(wrapper)
    lib = tmp_path / "both.so"
    strict = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"]
    subprocess.run(["cc", *strict, "-fsyntax-only", str(tmp_path / "chunked.c")], check=True)
    subprocess.run(["cc", "-std=c99", "-O2", "-fPIC", "-shared", str(tmp_path / "chunked.c"),
                    str(tmp_path / "cl.c"), "-o", str(lib), "-lm"], check=True)  # fmt: skip
    dll = ctypes.CDLL(str(lib))
    p = ctypes.POINTER(ctypes.c_double)
    rng = np.random.default_rng(0)
    scratch = np.zeros(code.scratch)
    iw = np.zeros(f.sz_iw() + 1, dtype=np.int64)
    w = np.zeros(f.sz_w() + 1)
    for _ in range(20):
        ins = [rng.uniform(-1, 1, k) for k in n_in]
        ins[2] = rng.uniform(1, 100, n_in[2])  # gains
        ours = [np.full(k, np.nan) for k in n_out]
        theirs = [np.full(k, np.nan) for k in n_out]
        dll.chunked(*[a.ctypes.data_as(p) for a in ins], *[o.ctypes.data_as(p) for o in ours],
                    scratch.ctypes.data_as(p))  # fmt: skip
        args = (p * 3)(*[a.ctypes.data_as(p) for a in ins])
        res = (p * 2)(*[o.ctypes.data_as(p) for o in theirs])
        fn = getattr(dll, f.name())
        assert fn(args, res, iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
                  w.ctypes.data_as(p), 0) == 0  # fmt: skip
        for a, b in zip(ours, theirs, strict=True):
            np.testing.assert_array_equal(a, b)
        shaped = [np.reshape(a, (f.size1_in(i), f.size2_in(i)), order="F")
                  for i, a in enumerate(ins)]  # fmt: skip
        expected = [np.asarray(v).ravel(order="F") for v in f(*shaped)]
        for a, e in zip(ours, expected, strict=True):
            np.testing.assert_allclose(a, e, rtol=1e-13, atol=1e-13)


def test_part_levels_of_a_large_robot() -> None:
    """UR5 all elastic (controller 28,203 ops): the parts of CasADi's large functions, whose
    bodies are chains (``c_export``), at -O1 like the rollout part, the small parts at the
    library's level, and no part left at -O0 (the sampled loop's part held 106,484 ops before
    the inverse controller became calls into the controller's part: 15,466 now); the parts
    are compiled the most expensive first. (The UR5 mixed, 11,226 ops since the Newton-Euler
    jets, has only its controller part chained.)"""
    code = generate_code(prepare(ROBOTS_DIR / "ur5_elastic.yaml").controller)
    levels = dict(part_levels(code, compiler_config(optimization="-O2")))
    parts = {p["index"]: p for p in code.interface["parts"]}
    assert levels[HOT_PART] == "-O1" and parts[HOT_PART]["ops"] > COLD_OPS
    for index, level in levels.items():
        if index != HOT_PART:
            large = parts[index]["ops"] > COLD_OPS
            chained = parts[index]["ops"] <= CHAIN_PART_OPS
            assert not large or parts[index]["chained"] == chained, parts[index]
            expected = ("-O1" if chained else "-O0") if large else "-O2"
            assert level == expected, (index, parts[index])
    assert sorted(parts[i]["label"] for i, v in levels.items() if v == "-O1") == [
        "controller", "jet", "rollout"]  # fmt: skip
    assert "-O0" not in levels.values()
    # the inverse controller and its predictor are calls, in the part of what they call
    sampled = next(p for p in parts.values() if p["label"] == "sampled")
    assert sampled["ops"] <= COLD_OPS
    source = code.files["ur5_elastic.c"]
    start = source.index("/* controller */")
    end = source.index("#endif /* part", start)
    definition = source.index("CASADI_SYMBOL_EXPORT int ur5_elastic_inverse_controller(")
    assert start < definition < end
    order = [index for index, _ in part_levels(code, compiler_config())]
    assert parts[order[0]]["label"] == "controller" and parts[order[-1]]["label"] == "model"
    small = generate_code(prepare(ROBOTS_DIR / "2r_mixed.yaml").controller)
    assert set(dict(part_levels(small, compiler_config(optimization="-O3"))).values()) == {"-O3"}


def test_each_part_alone_and_the_whole_file_define_every_symbol_once(tmp_path: Path) -> None:
    code = generate_code(prepare(ROBOTS_DIR / "3r_elbow.yaml").controller)
    name = code.name
    source = tmp_path / f"{name}.c"
    source.write_text(code.files[f"{name}.c"])
    objects = []
    for part in code.interface["parts"]:
        obj = tmp_path / f"p{part['index']}.o"
        subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-O0",
                        "-fPIC", f"-DMIXEDCTL_PART={part['index']}", "-c", str(source), "-o",
                        str(obj)], check=True)  # fmt: skip
        objects.append(str(obj))
    subprocess.run(["cc", "-shared", *objects, "-o", str(tmp_path / "parts.so"), "-lm"],
                   check=True)  # fmt: skip
    subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-O0", "-fPIC",
                    "-shared", str(source), "-o", str(tmp_path / "whole.so"), "-lm"],
                   check=True)  # fmt: skip

    def exported(lib: Path) -> set[str]:
        out = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True,
                             text=True, check=True).stdout  # fmt: skip
        return {line.split()[-1] for line in out.splitlines() if f" {name}_" in line}

    assert exported(tmp_path / "parts.so") == exported(tmp_path / "whole.so")
    assert {f"{name}_rollout_ws", f"{name}_controller", f"{name}_closed_loop"} <= exported(
        tmp_path / "whole.so")  # fmt: skip


def test_an_embedded_build_of_a_chained_part_runs_casadis_bodies(tmp_path: Path) -> None:
    """UR5 mixed (its controller part chained): compiled as a whole without MIXEDCTL_CHAINS,
    as a firmware build does, the file holds no chain, compiles warning-free and its
    controller gives the library's bits (whose body is the chain)."""
    prep = prepare(ROBOTS_DIR / "ur5_mixed.yaml")
    _, report = compiled_robot(prep, out_root=tmp_path / "lib", stem="ur5")
    assert any(p["chained"] for p in report.manifest["parts"])
    source = report.directory / "ur5.c"
    strict = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"]

    def preprocessed(*flags: str) -> str:
        return subprocess.run(["cc", "-E", "-P", *flags, str(source)], capture_output=True,
                              text=True, check=True).stdout  # fmt: skip

    # the chains' calls (``..., scratch);``) are all behind the macro
    assert "scratch);" in preprocessed("-DMIXEDCTL_CHAINS")
    assert "scratch);" not in preprocessed()
    whole = tmp_path / "libwhole.so"
    subprocess.run(["cc", *strict, "-O0", "-fPIC", "-shared", str(source), "-o", str(whole),
                    "-lm"], check=True)  # fmt: skip
    f = prep.controller.f_controller
    rng = np.random.default_rng(5)
    for _ in range(5):
        ins = [rng.uniform(-1, 1, f.nnz_in(i)) for i in range(f.n_in())]
        ins[-1] = rng.uniform(1, 100, f.nnz_in(f.n_in() - 1))  # gains
        ours, theirs = (_call_c(ctypes.CDLL(str(lib)), "ur5_controller", f, ins)
                        for lib in (whole, report.library))  # fmt: skip
        assert np.all(np.isfinite(ours))
        np.testing.assert_array_equal(ours, theirs)


def _call_c(lib: ctypes.CDLL, symbol: str, f: ca.Function, ins: list[np.ndarray]) -> np.ndarray:
    """The first output of ``f`` through CasADi's C API of ``symbol`` in ``lib``."""
    p = ctypes.POINTER(ctypes.c_double)
    out = np.full(f.nnz_out(0), np.nan)
    args = (p * f.sz_arg())(*[a.ctypes.data_as(p) for a in ins])
    res = (p * f.sz_res())(out.ctypes.data_as(p))
    iw = np.zeros(f.sz_iw() + 1, dtype=np.int64)
    w = np.zeros(f.sz_w() + 1)
    status = getattr(lib, symbol)(args, res, iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
                                  w.ctypes.data_as(p), 0)  # fmt: skip
    assert status == 0
    return out


def test_progress_on_a_terminal_only(monkeypatch: pytest.MonkeyPatch) -> None:
    from mixedctl import progress

    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    fake = Tty()
    monkeypatch.setattr("sys.stderr", fake)
    phase = progress.phases(enabled=True)
    with phase("compiling 6 parts"):
        time.sleep(1.05)
    with phase("short"):
        pass
    text = fake.getvalue()
    assert "compiling 6 parts: 1." in text and "short:" not in text
    assert progress.phases(enabled=False) is progress.quiet
    monkeypatch.setattr("sys.stderr", io.StringIO())  # not a terminal
    assert progress.phases(enabled=True) is progress.quiet
