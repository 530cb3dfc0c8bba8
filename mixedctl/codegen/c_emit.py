"""Straight-line C99 for one SX Function, for the rollout's inner loop.

CasADi's generated functions take pointer arrays and test every input and output pointer for
NULL at each access; inside the rollout every pointer is known, so the hot closed-loop function
is emitted again as a plain ``static void f(const casadi_real* in0, ..., casadi_real* out0,
...)`` with one ``const`` local per SSA value of :func:`mixedctl.c_schedule.best_schedule`
(constant factors folded, sums added earliest-ready first, reciprocals off the critical path),
so that the compiler keeps values in registers and pairs ``sin``/``cos`` of the same argument.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from .c_schedule import Node, Schedule, best_schedule

__all__ = ["emit_schedule", "emit_straight_line"]

_BINARY = {"add": "+", "sub": "-", "mul": "*", "div": "/"}

# sin and cos - 1 of the small angle increments between RK4 stages (see c_schedule.trig):
# Taylor polynomials for |d| < 1/16 (truncation below 3e-20 relative), the C library otherwise
_SMALL_ANGLE = {
    "sin_small": """static casadi_real {f}_sin_small(casadi_real d) {{
  if (d > (casadi_real)-0.0625 && d < (casadi_real)0.0625) {{
    const casadi_real d2 = d * d;
    return d + d * d2 * ((casadi_real)(-1. / 6) + d2 * ((casadi_real)(1. / 120)
        + d2 * ((casadi_real)(-1. / 5040) + d2 * (casadi_real)(1. / 362880))));
  }}
  return sin(d);
}}
""",
    "cosm1_small": """static casadi_real {f}_cosm1_small(casadi_real d) {{
  if (d > (casadi_real)-0.0625 && d < (casadi_real)0.0625) {{
    const casadi_real d2 = d * d;
    return d2 * ((casadi_real)(-0.5) + d2 * ((casadi_real)(1. / 24) + d2 * ((casadi_real)(-1. / 720)
        + d2 * ((casadi_real)(1. / 40320) + d2 * (casadi_real)(-1. / 3628800)))));
  }}
  {{
    const casadi_real s = sin(d / 2);
    return -2 * s * s;
  }}
}}
""",
}


def _literal(value: float) -> str:
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        raise ValueError(f"non-finite constant {text} in the graph")
    return "(casadi_real)" + (text if any(ch in text for ch in ".e") else text + ".")


def _operand(nodes: Sequence[Node], k: int) -> str:
    node = nodes[k]
    if node.op == "const":
        literal = _literal(node.value)
        return f"({literal})" if node.value < 0 else literal
    return f"v{k}"


def emit_schedule(plan: Schedule, c_name: str, *, n_in: int, out_sizes: Sequence[int]) -> str:
    """C99 source of ``static void c_name(in..., out...)`` evaluating ``plan``."""
    params = [f"const casadi_real* restrict in{i}" for i in range(n_in)]
    params += [f"casadi_real* restrict out{i}" for i in range(len(out_sizes))]
    used = {node.op for node in plan.nodes}
    lines = [_SMALL_ANGLE[op].format(f=c_name) for op in sorted(_SMALL_ANGLE) if op in used]
    lines.append(f"static void {c_name}({', '.join(params)}) {{")
    for i, size in enumerate(out_sizes):
        if sum(1 for o, _, _ in plan.outputs if o == i) < size:  # structural zeros
            lines.append(f"  {{ int z; for (z = 0; z < {size}; ++z) out{i}[z] = 0; }}")
    nodes = plan.nodes
    for k, node in enumerate(nodes):
        if node.op == "const":
            continue
        if node.op == "input":
            rhs = f"in{node.source[0]}[{node.source[1]}]"
        elif node.op in _BINARY:
            a, b = (_operand(nodes, j) for j in node.args)
            rhs = f"{a} {_BINARY[node.op]} {b}"
        elif node.op == "neg":
            rhs = f"-{_operand(nodes, node.args[0])}"
        else:  # a C math function, or one of the small-angle helpers
            function = f"{c_name}_{node.op}" if node.op in _SMALL_ANGLE else node.op
            rhs = f"{function}({', '.join(_operand(nodes, j) for j in node.args)})"
        lines.append(f"  const casadi_real v{k} = {rhs};")
    for i, element, k in plan.outputs:
        lines.append(f"  out{i}[{element}] = {_operand(nodes, k)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def emit_straight_line(
    f: ca.Function,
    c_name: str,
    *,
    input_ready: Sequence[Sequence[float]] | None = None,
    small_inputs: Sequence[tuple[int, int]] = (),
) -> str:
    """C99 source of ``static void c_name(in..., out...)`` computing ``f`` on dense arrays.

    Args:
        f: the SX Function.
        c_name: the C function's name.
        input_ready: when each input element is known, for the latency model.
        small_inputs: the step size's ``(input, element)``, for angle addition.

    See :func:`mixedctl.c_schedule.best_schedule`.

    Raises:
        NotImplementedError: an operation this emitter does not know (use CasADi's function).
    """
    plan = best_schedule(f, input_ready=input_ready, small_inputs=small_inputs)
    out_sizes = [f.numel_out(i) for i in range(f.n_out())]
    return emit_schedule(plan, c_name, n_in=f.n_in(), out_sizes=out_sizes)
