"""A small C harness that times generated functions in a loop (compiled by the benchmark)."""

from __future__ import annotations

import subprocess
from pathlib import Path

TEMPLATE = r"""
#include <stdio.h>
#include <time.h>
#include "{name}.h"

static double now(void) {{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}}

{bodies}

int main(void) {{
{calls}
  return 0;
}}
"""

BODY = r"""
static void time_{fn}(long reps) {{
  static casadi_real in[{n_in}][{max_in}];
  static casadi_real out[{n_out}][{max_out}];
  static casadi_int iw[{sz_iw} + 1];
  static casadi_real w[{sz_w} + 1];
  const casadi_real* arg[{sz_arg} + 1];
  casadi_real* res[{sz_res} + 1];
  double t0, t1, sink = 0;
  long r;
  int i, j;
  for (i = 0; i < {n_in}; ++i) {{ arg[i] = in[i]; for (j = 0; j < {max_in}; ++j) in[i][j] = 0.01 * (i + 1) * (j + 1); }}
  for (i = 0; i < {n_out}; ++i) res[i] = out[i];
  t0 = now();
  for (r = 0; r < reps; ++r) {{
    in[0][0] = 1e-6 * (double)(r & 1023); /* vary an input: nothing can be hoisted */
    {name}_{fn}(arg, res, iw, w, 0);
    sink += out[0][0];
  }}
  t1 = now();
  printf("{fn} %.3f %g\n", 1e9 * (t1 - t0) / reps, sink);
}}
"""


def build_harness(directory: Path, name: str, functions: dict[str, dict], reps: int) -> Path:
    """Write and compile ``bench_harness`` for the given function signatures (manifest)."""
    bodies, calls = [], []
    for fn, sig in functions.items():
        sizes_in = [s["shape"][0] * s["shape"][1] for s in sig["inputs"]]
        sizes_out = [s["shape"][0] * s["shape"][1] for s in sig["outputs"]]
        work = sig["work"]
        bodies.append(
            BODY.format(
                fn=fn,
                name=name,
                n_in=len(sizes_in),
                max_in=max(sizes_in),
                n_out=len(sizes_out),
                max_out=max(sizes_out),
                **work,
            )
        )
        calls.append(f"  time_{fn}({reps}L);")
    src = directory / "bench_harness.c"
    src.write_text(TEMPLATE.format(name=name, bodies="\n".join(bodies), calls="\n".join(calls)))
    exe = directory / "bench_harness"
    subprocess.run(
        [
            "cc",
            "-std=c99",
            "-O2",
            "-D_POSIX_C_SOURCE=199309L",
            f"-I{directory}",
            str(src),
            str(directory / f"{name}.c"),
            "-lm",
            "-o",
            str(exe),
        ],
        check=True,
    )
    return exe


def run_harness(exe: Path) -> dict[str, float]:
    """Ns per call of each function."""
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    return {line.split()[0]: float(line.split()[1]) for line in out.splitlines()}
