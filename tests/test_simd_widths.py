"""The batched loop's lane functions are vectorized by gcc for AVX2 as for AVX-512.

A lane function the vectorizer refuses still runs (lane by lane, the same bits) but the study
is then 3x slower: on AVX2 gcc 12 gave up on the lane sine's quadrant selects ("control flow
in loop") while AVX-512 took them, and the 1,000-sample 2R study took 9.2 s instead of 2.9 s.
The emitted C is compiled here for both widths (no AVX-512 CPU needed: only the compiler's
report is read) and every function the manifest says runs in lanes must be vectorized.

On a CPU that runs AVX-512 both builds also run: a study must not depend on the width of the
machine that built it, so the AVX2 build (``-mno-avx512f`` after ``-march=native``) and the
AVX-512 one give the same bits in every lane.
"""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR
from test_montecarlo import EVERYTHING, _inputs, _perturbed

from mixedctl.codegen.build import BATCH_FLAGS
from mixedctl.codegen.generate import GeneratedCode, generate_code
from mixedctl.control.prepare import Prepared, prepare
from mixedctl.sampled.scenario import parse_scenario
from mixedctl.sim.batch import run_lanes
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.runtime import CompiledRobot

WIDTHS = {"AVX2": (("-mavx2", "-mfma"), 32), "AVX-512": (("-mavx512f", "-mavx512dq"), 64)}


def _x86_gcc() -> str | None:
    """Why the check cannot run here (None: it can)."""
    gcc = shutil.which("gcc")
    if gcc is None:
        return "no gcc"
    machine = subprocess.run([gcc, "-dumpmachine"], capture_output=True, text=True, check=True)
    if not machine.stdout.startswith("x86_64"):
        return f"gcc targets {machine.stdout.strip()}, not x86_64"
    return None


@functools.cache
def _code() -> GeneratedCode:
    """The paper's 2R as generated now (the committed folder has no manifest)."""
    return generate_code(prepare(ROBOTS_DIR / "2r_mixed.yaml").controller)


def _functions(source: list[str], name: str) -> dict[str, tuple[int, int]]:
    """Line ranges (1-based, end exclusive) of the lane functions ``<name>_b...``."""
    starts = [(i + 1, m.group(1)) for i, line in enumerate(source)
              if (m := re.match(rf"static void ({name}_b(?:xdp|k\d+|p\d+))\(", line))]  # fmt: skip
    ends = [s for s, _ in starts[1:]] + [len(source) + 1]
    return {fn: (start, end) for (start, fn), end in zip(starts, ends, strict=True)}


@pytest.mark.parametrize("width", sorted(WIDTHS))
def test_every_lane_function_is_vectorized(tmp_path: Path, width: str) -> None:
    """gcc's -fopt-info report: a vectorized loop in each lane function, at the width's size."""
    why = _x86_gcc()
    if why is not None:
        pytest.skip(f"the x86 vector widths need an x86_64 gcc: {why}")
    code = _code()
    name = "arm2r"
    (tmp_path / f"{name}.c").write_text(code.files[f"{name}.c"])
    (tmp_path / f"{name}.h").write_text(code.files[f"{name}.h"])
    source = code.files[f"{name}.c"].splitlines()
    functions = _functions(source, name)
    kinds = [k["name"] for k in code.interface["sampled"]["kinds"]]
    simd = code.interface["batch"]["simd"]
    expected = {"plant": f"{name}_bxdp"} | {k: f"{name}_bk{i}" for i, k in enumerate(kinds)}
    expected |= {f"{k} predictor": f"{name}_bp{i}" for i, k in enumerate(kinds)
                 if f"{k} predictor" in simd}  # fmt: skip
    assert set(functions) >= set(expected.values())
    flags, size = WIDTHS[width]
    report = subprocess.run(
        ["gcc", "-std=c99", "-fPIC", *BATCH_FLAGS, *flags, "-fopt-info-vec-optimized",
         "-c", str(tmp_path / f"{name}.c"), "-o", str(tmp_path / "lib.o")],
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    lines = [int(m.group(1)) for m in re.finditer(
        rf"{name}\.c:(\d+):\d+: optimized: loop vectorized using {size} byte vectors",
        report.stderr)]  # fmt: skip
    missing = []
    for what, fn in expected.items():
        if not simd[what]:
            continue  # emitted lane by lane on purpose (too large for one loop body)
        start, end = functions[fn]
        if not any(start <= line < end for line in lines):
            missing.append(f"{what} ({fn})")
    assert not missing, f"not vectorized for {width}: {', '.join(missing)}"


def _runs_avx512() -> bool:
    try:
        info = Path("/proc/cpuinfo").read_text()
    except OSError:
        return False
    return any(line.startswith("flags") and "avx512f" in line.split() for line in info.splitlines())


def _build(prep: Prepared, out: Path, cflags: str) -> tuple[CompiledRobot, Path]:
    """The robot built with ``cflags`` after the project's flags, and its library file."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CFLAGS", cflags)
        robot, report = compiled_robot(prep, out_root=out, stem="arm")
    return robot, report.library


def _zmm_instructions(library: Path) -> int:
    dump = subprocess.run(["objdump", "-d", str(library)], capture_output=True, text=True,
                          check=True)  # fmt: skip
    return dump.stdout.count("%zmm")


def test_avx2_and_avx512_lanes_give_the_same_bits(tmp_path: Path) -> None:
    """Every controller kind, 19 perturbed samples with noise (two groups, one padded), 1.5 s."""
    if not _runs_avx512():
        pytest.skip("this CPU has no AVX-512: only the AVX2 build can run here")
    if shutil.which("objdump") is None:
        pytest.skip("no objdump to tell the two builds' widths apart")
    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    wide, wide_lib = _build(prep, tmp_path / "avx512", "")
    narrow, narrow_lib = _build(prep, tmp_path / "avx2", "-mno-avx512f")
    # the two libraries really are the two widths (the lanes use zmm registers in one only)
    assert _zmm_instructions(wide_lib) > 100 and _zmm_instructions(narrow_lib) == 0
    sc = parse_scenario(EVERYTHING, "t.yaml", n_joints=2)
    for kind in ("exact", "reduced", "rigid", "pd", "inverse", "passivity"):
        runs = []
        for robot in (wide, narrow):
            loop, x0, p = _inputs(prep, robot, sc, kind, 1500)
            runs.append(run_lanes(robot, loop, x0=np.repeat(x0[None], 19, 0),
                                  params=_perturbed(p, 19), seeds=[7 * s + 3 for s in range(19)],
                                  trajectories=True))  # fmt: skip
        a, b = runs
        assert a.x is not None and b.x is not None and a.tau is not None and b.tau is not None
        assert np.array_equal(a.done, b.done) and int(a.done.min()) == 1500, kind
        assert np.array_equal(a.x, b.x) and np.array_equal(a.tau, b.tau), kind
        assert np.array_equal(a.envelope, b.envelope), kind
