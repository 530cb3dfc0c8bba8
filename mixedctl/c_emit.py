"""Straight-line C99 for one SX Function, for the rollout's inner loop.

CasADi's generated functions take pointer arrays and test every input and output pointer for
NULL at each access; inside the rollout every pointer is known, so the hot closed-loop function
is emitted again as a plain ``static void f(const casadi_real* in0, ..., casadi_real* out0,
...)`` with one local per CasADi work slot, so that the compiler keeps values in registers
and pairs ``sin``/``cos`` of the same argument. It computes the same operations in the same
order as CasADi's algorithm, except that a division by a constant becomes a multiplication by
its reciprocal, and several divisions by the same value share one reciprocal (rounding
differences of at most one unit in the last place per operation, and a much shorter latency on
the critical path of each RK4 stage).
"""

from __future__ import annotations

import casadi as ca

__all__ = ["emit_straight_line"]

# C expression of each operation, on its operands {a} and {b}
_FORMATS = {
    ca.OP_ADD: "{a} + {b}", ca.OP_SUB: "{a} - {b}", ca.OP_MUL: "{a} * {b}",
    ca.OP_DIV: "{a} / {b}", ca.OP_ASSIGN: "{a}", ca.OP_NEG: "-{a}", ca.OP_TWICE: "{a} + {a}",
    ca.OP_SQ: "{a} * {a}", ca.OP_INV: "1. / {a}", ca.OP_POW: "pow({a}, {b})",
    ca.OP_CONSTPOW: "pow({a}, {b})", ca.OP_SIN: "sin({a})", ca.OP_COS: "cos({a})",
    ca.OP_SQRT: "sqrt({a})", ca.OP_EXP: "exp({a})", ca.OP_LOG: "log({a})",
    ca.OP_TAN: "tan({a})", ca.OP_FABS: "fabs({a})",
}  # fmt: skip


def _literal(value: float) -> str:
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        raise ValueError(f"non-finite constant {text} in the graph")
    return text if any(ch in text for ch in ".e") else text + "."


def emit_straight_line(f: ca.Function, c_name: str) -> str:
    """C99 source of ``static void c_name(in..., out...)`` computing ``f`` on dense arrays.

    Raises:
        NotImplementedError: an operation this emitter does not know (use CasADi's function).
    """
    n_work = f.sz_w()
    in_index = [f.sparsity_in(i).find() for i in range(f.n_in())]
    out_index = [f.sparsity_out(i).find() for i in range(f.n_out())]
    params = [f"const casadi_real* restrict in{i}" for i in range(f.n_in())]
    params += [f"casadi_real* restrict out{i}" for i in range(f.n_out())]
    lines = [f"static void {c_name}({', '.join(params)}) {{"]
    if n_work:
        names = [f"w{k}" for k in range(n_work)]
        for start in range(0, n_work, 12):
            lines.append(f"  casadi_real {', '.join(names[start : start + 12])};")
    for i in range(f.n_out()):
        size = f.numel_out(i)
        if len(out_index[i]) < size:  # structural zeros
            lines.append(f"  {{ int z; for (z = 0; z < {size}; ++z) out{i}[z] = 0; }}")
    # versions of the work slots: divisions by the same (slot, version) share a reciprocal
    version: dict[int, int] = {}
    uses: dict[tuple[int, int], int] = {}
    for k in range(f.n_instructions()):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_DIV:
            used = (ins[1], version.get(ins[1], 0))
            uses[used] = uses.get(used, 0) + 1
        if op != ca.OP_OUTPUT:
            version[outs[0]] = version.get(outs[0], 0) + 1
    version.clear()
    reciprocal: dict[tuple[int, int], str] = {}
    constants: dict[int, float] = {}  # work slot -> constant it holds now
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        ins = f.instruction_input(k)
        outs = f.instruction_output(k)
        target = outs[0] if op != ca.OP_OUTPUT else None
        divisor = constants.get(ins[1]) if op == ca.OP_DIV else None
        key = (ins[1], version.get(ins[1], 0)) if op == ca.OP_DIV else None
        if key is not None and divisor is None and uses.get(key, 0) > 1:
            if key not in reciprocal:
                reciprocal[key] = f"r{len(reciprocal)}"
                lines.append(f"  casadi_real {reciprocal[key]} = 1. / w{ins[1]};")
            lines.append(f"  w{outs[0]} = w{ins[0]} * {reciprocal[key]};")
            constants.pop(outs[0], None)
            version[outs[0]] = version.get(outs[0], 0) + 1
            continue
        if target is not None:
            constants.pop(target, None)
            version[target] = version.get(target, 0) + 1
        if op == ca.OP_CONST:
            constants[outs[0]] = float(f.instruction_constant(k))
        if divisor is not None and divisor != 0.0:
            lines.append(f"  w{outs[0]} = w{ins[0]} * {_literal(1.0 / divisor)};")
        elif op == ca.OP_INPUT:
            lines.append(f"  w{outs[0]} = in{ins[0]}[{in_index[ins[0]][ins[1]]}];")
        elif op == ca.OP_OUTPUT:
            lines.append(f"  out{outs[0]}[{out_index[outs[0]][outs[1]]}] = w{ins[0]};")
        elif op == ca.OP_CONST:
            lines.append(f"  w{outs[0]} = {_literal(f.instruction_constant(k))};")
        elif op in _FORMATS:
            args = {"a": f"w{ins[0]}", "b": f"w{ins[1]}" if len(ins) > 1 else ""}
            lines.append(f"  w{outs[0]} = {_FORMATS[op].format(**args)};")
        else:
            raise NotImplementedError(f"straight-line C: CasADi operation {op}")
    lines.append("}")
    return "\n".join(lines) + "\n"
