"""The batched loop's lane functions are vectorized by gcc for AVX2 as for AVX-512 (issue 27).

A lane function the vectorizer refuses still runs (lane by lane, the same bits) but the study
is then 3x slower: on AVX2 gcc 12 gave up on the lane sine's quadrant selects ("control flow
in loop") while AVX-512 took them, and the 1,000-sample 2R study took 9.2 s instead of 2.9 s.
The emitted C is compiled here for both widths (no AVX-512 CPU needed: only the compiler's
report is read) and every function the manifest says runs in lanes must be vectorized.
"""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from helpers import ROBOTS_DIR

from mixedctl.codegen.build import BATCH_FLAGS
from mixedctl.codegen.generate import GeneratedCode, generate_code
from mixedctl.control.prepare import prepare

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
