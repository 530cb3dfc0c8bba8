"""The generated C on emulated Cortex-M boards (QEMU), against the host and the graphs.

Layers: the instruction count and the cycle model on a routine counted by hand; the math
layer's single-precision sine and cosine against double; the paper's 2R on the M4F in float
(bit for bit against the host, no double routine, the controller under 300 instructions) and
on the M7 in double; the embedded example's whole control period under 1 % of 1 ms at 168 MHz.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from mixedctl.codegen.c_math import math_layer
from mixedctl.codegen.generate import generate_code
from mixedctl.codegen.reference_c import reference_header
from mixedctl.control.prepare import prepare
from mixedctl.embedded.bench import call_costs, cross_compiler, run_bench
from mixedctl.embedded.boards import BOARDS, Board
from mixedctl.embedded.cycles import disassemble, m4_cycles, symbols
from mixedctl.embedded.inputs import planner_feedforward, sample_inputs
from mixedctl.embedded.program import (
    controller_calls,
    controller_program,
    feedback_calls,
    feedback_program,
    tick_program,
)
from mixedctl.embedded.qemu import qemu_available, run

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated" / "2r_mixed"
EMBEDDED = ROOT / "examples" / "embedded"
MISSING = qemu_available() or cross_compiler()
needs_board = pytest.mark.skipif(MISSING is not None, reason=f"no target bench here: {MISSING}")

# 1 + 10 * 2 + 2 instructions; cycles by the manual: movs 1, ten subs 1, nine bne taken
# 1 + 3, one not taken 1, movs 1, bx 1 + 3
_KNOWN_S = """    .syntax unified
    .thumb
    .text
    .global known
    .type known, %function
    .align 2
known:
    movs r1, #10
1:  subs r1, #1
    bne 1b
    movs r0, #0
    bx lr
    .size known, . - known
"""
_KNOWN_MAIN = """#include "bench_io.h"
int known(void);
int main(void) {
  BENCH_PAINT();
  if (known() != 0) return 1;
  bench_put("00000000 00000000\\n");
  return 0;
}
"""


@needs_board
def test_instruction_count_and_cycle_model_on_a_routine_counted_by_hand(tmp_path: Path) -> None:
    (tmp_path / "known.S").write_text(_KNOWN_S)
    (tmp_path / "main.c").write_text(_KNOWN_MAIN)
    board = BOARDS["m4"]
    # the host side cannot assemble Thumb: build the board's program only, by hand
    elf, _ = _board_only(tmp_path, board)
    traced = run(elf, board, trace=True)
    assert traced.trace is not None
    (cost,) = call_costs(traced.trace, elf, ("known",), m4=True)
    assert cost.instructions == 23
    assert cost.cycles == 1 + 10 + 9 * 4 + 1 + 1 + 4
    entry = symbols(elf)["known"][0]
    start = int(np.flatnonzero(traced.trace == entry)[0])
    assert m4_cycles(traced.trace[start : start + 24], disassemble(elf)) == cost.cycles


def _board_only(work: Path, board: Board) -> tuple[Path, None]:
    from mixedctl.embedded import bench, firmware

    for name, text in {"startup.c": firmware.STARTUP, "link.ld": firmware.LINKER_SCRIPT,
                       "bench_io.h": firmware.BENCH_IO_H}.items():  # fmt: skip
        (work / name).write_text(text)
    flags = [*bench.STRICT, *bench.ROUNDING, *board.cflags, "-DMIXEDCTL_BENCH_TARGET",
             f"-I{work}"]  # fmt: skip
    elf = work / "known.elf"
    subprocess.run([bench.CROSS, *flags, "-nostartfiles", "-specs=nosys.specs", "-T",
                    str(work / "link.ld"), str(work / "startup.c"), str(work / "main.c"),
                    str(work / "known.S"), "-o", str(elf)], check=True)  # fmt: skip
    return elf, None


_ACCURACY = """#include <stdio.h>
#include "layer.h"
int main(void) {
  double amax = 0, rmax = 0, bias = 0;
  long n = 0, i, k;
  for (i = -4000000; i <= 4000000; ++i) {
    const float x = (float)i * 1.25e-5f; /* [-50, 50] rad */
    for (k = 0; k < 2; ++k) {
      const double ref = k ? cos((double)x) : sin((double)x);
      const double got = k ? (double)mixedctl_cos(x) : (double)mixedctl_sin(x);
      const double e = (got - ref) / ldexp(1.0, -24);
      if (fabs(e) > amax) amax = fabs(e);
      if (fabs(ref) > 0.0625) {
        const double r = fabs(got - ref) / ldexp(1.0, ilogb(ref) - 23);
        if (r > rmax) rmax = r;
      }
      bias += e;
      ++n;
    }
  }
  printf("%.6f %.6f %.6e\\n", amax, rmax, bias / n);
  {
    volatile float b1 = 1e5f, b2 = 3e6f, nan = NAN; /* at run time: libm on both sides */
    printf("%d %d %d\\n", mixedctl_sin(b1) == sinf(b1), mixedctl_cos(b2) == cosf(b2),
           mixedctl_sin(nan) != mixedctl_sin(nan));
  }
  return 0;
}
"""


def test_single_precision_sine_and_cosine_against_double(tmp_path: Path) -> None:
    (tmp_path / "layer.h").write_text("#define MIXEDCTL_SINGLE 1\n" + math_layer(single=False))
    (tmp_path / "acc.c").write_text(_ACCURACY)
    exe = tmp_path / "acc"
    subprocess.run(["cc", "-std=c99", "-O2", "-ffp-contract=off", "-Wall", "-Wextra",
                    "-Werror", f"-I{tmp_path}", str(tmp_path / "acc.c"), "-lm", "-o", str(exe)],
                   check=True)  # fmt: skip
    lines = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    first, second = lines.splitlines()
    amax, rmax, bias = (float(v) for v in first.split())
    # measured: 1.29 units of 2^-24 absolute, 1.29 ulp relative where |f| > 1/16 (glibc's
    # sinf: 0.56), mean -6e-4 units: unbiased
    assert amax < 1.5
    assert rmax < 2.0
    assert abs(bias) < 0.01
    assert second.split() == ["1", "1", "1"]  # libm beyond 1024 rad, NaN stays NaN


def test_a_float_build_of_a_double_source_needs_the_single_switch(tmp_path: Path) -> None:
    cmd = ["cc", "-std=c99", "-c", str(GENERATED / "arm2r.c"), "-o", str(tmp_path / "a.o")]
    wrong = subprocess.run([*cmd, "-Dcasadi_real=float"], capture_output=True, text=True)
    assert wrong.returncode != 0
    assert "mixedctl_real_matches_single" in wrong.stderr
    right = subprocess.run([*cmd, "-DMIXEDCTL_SINGLE=1", "-DMIXEDCTL_PART=2"],
                           capture_output=True, text=True)  # fmt: skip
    assert right.returncode == 0, right.stderr[-2000:]


@pytest.fixture(scope="module")
def prep_2r():  # type: ignore[no-untyped-def]
    return prepare(ROOT / "robots" / "2r_mixed.yaml")


def _graphs(prep, inputs) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Torques of the controller graphs in double at the bench's inputs."""
    c = prep.controller
    gains = inputs.gains.reshape(c.model.n_joints, c.chain_length, order="F")
    rows = []
    for t, x, xi in zip(inputs.t, inputs.x, inputs.xi, strict=True):
        ref = prep.reference.jet(float(t), c.chain_length)
        tau, _ = c.f_controller(x, xi, ref, gains)
        rows.append(np.asarray(tau, dtype=float).ravel())
    return np.array(rows)


@needs_board
def test_2r_float_on_the_m4f_matches_the_host_bit_for_bit(prep_2r, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    inputs = sample_inputs(prep_2r, samples=4)
    inputs32 = type(inputs)(**{k: (np.asarray(v, np.float32).astype(float) if k != "period" else v)
                              for k, v in inputs.__dict__.items()})  # fmt: skip
    n, nxi = prep_2r.controller.model.n_joints, prep_2r.controller.layout.dim
    result = run_bench(GENERATED, "arm2r", controller_program("arm2r", inputs, precision="float"),
                       BOARDS["m4"], work=tmp_path, precision="float",
                       calls=controller_calls("arm2r"), n_values=n + nxi)  # fmt: skip
    assert result.bit_identical
    assert result.soft_double == ()  # no double routine linked on the single-precision FPU
    costs = {c.function: c for c in result.costs}
    assert costs["arm2r_controller"].instructions <= 300
    assert all(c.cycles is not None and c.cycles >= c.instructions for c in result.costs)
    assert 0 < result.stack_bytes < 512
    assert result.flash_bytes > 1000
    tau = _graphs(prep_2r, inputs32)
    scale = np.abs(tau).max()
    assert np.abs(result.outputs[:, :n] - tau).max() < 1e-4 * scale


@needs_board
def test_2r_double_on_the_m7_matches_the_graphs(prep_2r, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    inputs = sample_inputs(prep_2r, samples=3, seed=1)
    n, nxi = prep_2r.controller.model.n_joints, prep_2r.controller.layout.dim
    result = run_bench(GENERATED, "arm2r", controller_program("arm2r", inputs, precision="double"),
                       BOARDS["m7"], work=tmp_path, precision="double",
                       calls=controller_calls("arm2r"), n_values=n + nxi)  # fmt: skip
    tau = _graphs(prep_2r, inputs)
    assert np.abs(result.outputs[:, :n] - tau).max() < 1e-11 * np.abs(tau).max()
    assert np.abs(result.outputs - result.host_outputs).max() < 1e-12 * np.abs(tau).max()
    assert all(c.cycles is None and c.instructions > 0 for c in result.costs)


@needs_board
def test_embedded_loop_uses_under_one_percent_of_a_1khz_period(prep_2r, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    inputs = sample_inputs(prep_2r, samples=3)
    board = BOARDS["m4"]
    result = run_bench(GENERATED, "arm2r", tick_program("arm2r", inputs, precision="float"),
                       board, work=tmp_path, precision="float", calls=("control_tick",),
                       n_values=prep_2r.controller.model.n_joints,
                       sources=(EMBEDDED / "control_loop.c",), includes=(EMBEDDED,))  # fmt: skip
    assert result.bit_identical
    assert result.soft_double == ()
    (tick,) = result.costs
    assert tick.cycles is not None
    assert tick.cycles < 0.01 * board.clock_hz * 1e-3


@needs_board
def test_deviation_feedback_in_float_on_the_m4f_with_planner_feedforward(tmp_path: Path) -> None:
    """The deviation 2R as a float drive runs it: the planner's feedforward (double, streamed
    as float), ``<name>_feedback`` and the update on the board, bit for bit the host's, no
    double routine; its torques are the double controller's at the same inputs to float's
    precision (the float loop's tracking with this split: ``test_float_loop``; the 5R's, ten
    times the build, in ``make bench``'s target table)."""
    data = yaml.safe_load((ROOT / "robots" / "2r_mixed.yaml").read_text())
    data["controller"]["realization"] = "deviation"
    path = tmp_path / "2r_deviation.yaml"
    path.write_text(yaml.safe_dump(data))
    prep = prepare(path)
    c = prep.controller
    code = generate_code(c, precision="double")
    generated = tmp_path / "gen"
    generated.mkdir()
    table = prep.reference.table(c.chain_length)
    files = {**code.files, f"{code.name}_reference.h": reference_header(
        code.name, prep.reference, table, path.name)}  # fmt: skip
    for fname, text in files.items():
        (generated / fname).write_text(text)
    inputs = sample_inputs(prep, samples=3, seed=2)
    y, ff = planner_feedforward(prep, inputs)
    n, nxi = c.model.n_joints, c.layout.dim
    board_dir = tmp_path / "m4"
    board_dir.mkdir()
    program = feedback_program(code.name, inputs, y=y, feedforward=ff, precision="float")
    result = run_bench(generated, code.name, program, BOARDS["m4"], work=board_dir,
                       precision="float", calls=feedback_calls(code.name),
                       n_values=n + nxi)  # fmt: skip
    assert result.bit_identical
    assert result.soft_double == ()
    costs = {k.function: k for k in result.costs}
    assert costs[f"{code.name}_feedback"].instructions > 500
    inputs32 = type(inputs)(**{k: (np.asarray(v, np.float32).astype(float) if k != "period" else v)
                              for k, v in inputs.__dict__.items()})  # fmt: skip
    tau = _graphs(prep, inputs32)
    assert np.abs(result.outputs[:, :n] - tau).max() < 1e-3 * np.abs(tau).max()
