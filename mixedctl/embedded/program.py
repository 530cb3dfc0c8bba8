"""The bench program: the generated controller, reference and compensator update, timed.

For every input sample ``k`` the program evaluates, as a firmware's control period does,
``<name>_reference_jet`` at ``t_k``, ``<name>_controller`` at ``(x_k, xi_k)`` and
``<name>_xi_update`` over the period, and prints the torques and the updated compensator as
the bit patterns of their ``casadi_real`` values, and the stack the three used. The inputs
are C99 hexadecimal literals: a float or double build reads exactly the values Python wrote.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "BenchInputs",
    "controller_calls",
    "controller_program",
    "feedback_calls",
    "feedback_program",
    "parse_output",
]


@dataclass(frozen=True)
class BenchInputs:
    """What the bench feeds the controller (already rounded to the build's precision).

    Attributes:
        t: sample times [s], shape ``(K,)``.
        x: plant states ``(q, theta, qdot, thetadot)`` [rad, rad/s], ``(K, NX)``.
        xi: compensator states, ``(K, NXI)``.
        gains: the controller's gains, ``(NGAINS,)``.
        period: the control period the compensator is advanced over [s].
    """

    t: NDArray[np.float64]
    x: NDArray[np.float64]
    xi: NDArray[np.float64]
    gains: NDArray[np.float64]
    period: float


def _literal(v: float, precision: str) -> str:
    if precision == "float":
        return float(np.float32(v)).hex() + "f"
    return float(v).hex()


def _array(values: NDArray[np.float64], precision: str) -> str:
    cells = [_literal(float(v), precision) for v in np.ravel(values)]
    return ",\n  ".join(", ".join(cells[k : k + 4]) for k in range(0, len(cells), 4))


def _value_printer(precision: str) -> str:
    """C helpers printing values as the bit patterns of their ``casadi_real``."""
    digits = 8 if precision == "float" else 16
    uint = "uint32_t" if precision == "float" else "uint64_t"
    return f"""static void bench_hex(unsigned long long v, int digits, char* out) {{
  int i;
  for (i = digits - 1; i >= 0; --i, v >>= 4) out[i] = "0123456789abcdef"[v & 15u];
  out[digits] = ' ';
  out[digits + 1] = 0;
}}

static void bench_values(const casadi_real* v, int n) {{
  char text[{digits + 2}];
  int i;
  for (i = 0; i < n; ++i) {{
    union {{ casadi_real r; {uint} u; }} bits;
    bits.r = v[i];
    bench_hex(bits.u, {digits}, text);
    bench_put(text);
  }}
}}
"""


def _period_program(
    name: str,
    inputs: BenchInputs,
    *,
    precision: str,
    function: str,
    arrays: list[tuple[str, str, NDArray[np.float64]]],
    extra_args: list[str],
) -> str:
    """C99 ``main`` of one control period per sample: reference jet, ``function``, update.

    ``arrays``: per-sample inputs ``(name, length macro, values)``, the plant state it reads
    first (``x``, or ``y`` in deflection coordinates); ``extra_args``: the C expressions of
    ``function``'s arguments after ``(state, xi, ref, gains)``.
    """
    p = name.upper()
    k = len(inputs.t)
    uint = "uint32_t" if precision == "float" else "uint64_t"
    state_name, state_len, _ = arrays[0]
    tables = "".join(
        f"static const casadi_real bench_{a}[BENCH_K * {n}] = {{\n  {_array(v, precision)}}};\n"
        for a, n, v in arrays
    )
    args = [f"bench_{state_name} + k * {state_len}", "xi", "ref", "bench_gains", *extra_args]
    arg_lines = "\n".join(f"    arg[{i}] = {a};" for i, a in enumerate(args))
    return f"""/* mixedctl target bench for {name} ({precision}): written by mixedctl.embedded */
#include <stdint.h>
#include "{name}.h"
#include "{name}_reference.h"
#include "bench_io.h"
#define BENCH_K {k}
static const casadi_real bench_t[BENCH_K] = {{
  {_array(inputs.t, precision)}}};
{tables}static const casadi_real bench_xi[BENCH_K * {p}_NXI] = {{
  {_array(inputs.xi, precision)}}};
static const casadi_real bench_gains[{p}_NGAINS] = {{
  {_array(inputs.gains, precision)}}};
static casadi_int bench_iw[{function}_SZ_IW + 1];
static casadi_real bench_w[{function}_SZ_W + 1];

{_value_printer(precision)}
int main(void) {{
  int k, i;
  if (sizeof(casadi_real) != sizeof({uint})) return 2;
  for (k = 0; k < BENCH_K; ++k) {{
    casadi_real ref[{p}_NREF], tau[{p}_N], xi[{p}_NXI], xi_dot[{p}_NXI];
    const casadi_real* arg[{function}_SZ_ARG];
    casadi_real* res[{function}_SZ_RES];
    char text[10];
    for (i = 0; i < {p}_NXI; ++i) xi[i] = bench_xi[k * {p}_NXI + i];
    BENCH_PAINT();
    {name}_reference_jet({p}_REF_PIECES, {p}_REF_DEGREE, {name}_ref_knots, {name}_ref_table,
                         bench_t[k], ref);
{arg_lines}
    res[0] = tau;
    res[1] = xi_dot;
    if ({function}(arg, res, bench_iw, bench_w, 0)) return 3;
    {name}_xi_update(xi, xi_dot, (casadi_real){_literal(inputs.period, precision)}, 1);
    bench_hex(BENCH_STACK_USED(), 8, text);
    bench_values(tau, {p}_N);
    bench_values(xi, {p}_NXI);
    bench_put(text);
    bench_put("\\n");
  }}
  return 0;
}}
"""


def controller_program(name: str, inputs: BenchInputs, *, precision: str) -> str:
    """C99 source of the bench's ``main`` (with ``bench_io.h`` and the generated headers)."""
    state = ("x", f"{name.upper()}_NX", inputs.x)
    return _period_program(
        name,
        inputs,
        precision=precision,
        function=f"{name}_controller",
        arrays=[state],
        extra_args=[],
    )


def feedback_program(
    name: str,
    inputs: BenchInputs,
    *,
    y: NDArray[np.float64],
    feedforward: NDArray[np.float64],
    precision: str,
) -> str:
    """C99 ``main`` of a drive that runs the deviation controller's feedback only.

    The feedforward along the reference (``<name>_feedforward``: the matched state ``y_d``,
    ``xi_d``, the torque ``tau_d`` and ``xi_dot_d``) is the planner's, computed in double and
    streamed to the drive in its precision; per sample the program evaluates the reference
    jet, ``<name>_feedback`` at the deflection-coordinate state ``y`` (what joint torque
    sensors give) and the compensator update, and prints torques and compensator.

    Args:
        name: the robot's symbol prefix.
        inputs: the samples (``x`` is not read: ``y`` is).
        y: ``(q, theta - q_E, qd, thetad - qd_E)`` per sample, ``(K, NX)``.
        feedforward: ``(y_d, xi_d, tau_d, xi_dot_d)`` per sample, ``(K, NX + 2 NXI + N)``.
        precision: the build's ``casadi_real``.
    """
    p = name.upper()
    nff = f"({p}_NX + 2 * {p}_NXI + {p}_N)"
    ff = f"bench_ff + k * {nff}"
    return _period_program(
        name,
        inputs,
        precision=precision,
        function=f"{name}_feedback",
        arrays=[("y", f"{p}_NX", y), ("ff", nff, feedforward)],
        extra_args=[
            ff,
            f"{ff} + {p}_NX",
            f"{ff} + {p}_NX + {p}_NXI",
            f"{ff} + {p}_NX + {p}_NXI + {p}_N",
        ],
    )


def feedback_calls(name: str) -> tuple[str, ...]:
    """The functions ``feedback_program`` calls, as the bench counts them."""
    return (f"{name}_reference_jet", f"{name}_feedback", f"{name}_xi_update")


def controller_calls(name: str) -> tuple[str, ...]:
    """The functions ``controller_program`` calls, as the bench counts them."""
    return (f"{name}_reference_jet", f"{name}_controller", f"{name}_xi_update")


def parse_output(
    text: str, *, n_values: int, precision: str
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The printed values ``(K, n_values)`` and the stack bytes ``(K,)`` of each line."""
    dtype = np.uint32 if precision == "float" else np.uint64
    real = np.float32 if precision == "float" else np.float64
    rows, stack = [], []
    for line in text.strip().splitlines():
        cells = line.split()
        if len(cells) != n_values + 1:
            raise ValueError(f"bench line has {len(cells)} fields, not {n_values + 1}: {line!r}")
        bits = np.array([int(c, 16) for c in cells[:-1]], dtype=dtype)
        rows.append(bits.view(real).astype(np.float64))
        stack.append(int(cells[-1], 16))
    if not rows:
        raise ValueError("the bench printed nothing")
    return np.array(rows), np.array(stack, dtype=np.int64)


def tick_program(name: str, inputs: BenchInputs, *, precision: str) -> str:
    """C99 ``main`` driving a firmware loop's ``control_tick`` (``examples/embedded``).

    ``control_tick(pos, t, gains, tau)`` reads the encoder positions (the first ``N + NE``
    entries of ``x``), filters the velocities, and runs the reference jet, the controller and
    the compensator update: one whole control period. The program prints its torques.
    """
    p = name.upper()
    k = len(inputs.t)
    body = _value_printer(precision)
    return f"""/* mixedctl target bench: the firmware loop of examples/embedded ({precision}) */
#include <stdint.h>
#include "control_loop.h"
#include "bench_io.h"
#define BENCH_K {k}
static const casadi_real bench_t[BENCH_K] = {{
  {_array(inputs.t, precision)}}};
static const casadi_real bench_x[BENCH_K * {p}_NX] = {{
  {_array(inputs.x, precision)}}};
static const casadi_real bench_gains[{p}_NGAINS] = {{
  {_array(inputs.gains, precision)}}};
{body}
int main(void) {{
  int k;
  control_reset();
  for (k = 0; k < BENCH_K; ++k) {{
    casadi_real tau[{p}_N];
    char text[10];
    BENCH_PAINT();
    if (control_tick(bench_x + k * {p}_NX, bench_t[k], bench_gains, tau)) return 3;
    bench_hex(BENCH_STACK_USED(), 8, text);
    bench_values(tau, {p}_N);
    bench_put(text);
    bench_put("\\n");
  }}
  return 0;
}}
"""
