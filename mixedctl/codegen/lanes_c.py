"""An SX Function evaluated for many samples at once, one sample per SIMD lane.

The Monte Carlo loop (``codegen/sampled_batch_c.py``) runs ``W`` samples side by side: every
per-sample array is laid out lane-minor (``a[e * W + l]``: element ``e`` of lane ``l``), and a
function is emitted as one loop over the lanes whose body is the SX algorithm with CasADi's
operations one for one, in its order (as ``c_chunks`` does for one sample). Without
floating-point contraction the compiler turns the loop into SIMD instructions that round every
lane exactly as the scalar code rounds one sample.

Where the body departs from the one-sample code, each measured by the tests:

- ``sin`` and ``cos`` are branch-free C written into the loop body (``_TRIG``; the C
  library's are calls, which no compiler vectorizes without ``-ffast-math``): a Cody-Waite
  reduction by ``pi/2`` with its tail, exact for ``|x| < 2^20 pi/2``, and fdlibm's kernels on
  ``[-pi/4, pi/4]``. Against the C library they differ by at most one unit in the last place,
  with no bias (tested); the Monte Carlo loop refuses coordinates beyond ``1e5`` (fault 6).
  With ``-DMIXEDCTL_LANES_SCALAR_ROUNDING`` they are the C library's (and shared divisors stay
  divisions), and the batched loop equals the one-sample loop bit for bit (tested).
- Values that depend only on a per-lane input constant over the batch call (the plant's
  parameters ``p``) are computed once per call by ``<name>_pre``, not at every evaluation:
  the same operations on the same values, so the same bits (16 values for the paper's 2R).
- A divisor shared by several quotients becomes one reciprocal and products (see ``_emit``).

A function that uses an operation this emitter does not know, or is too large to be one loop
body (``LANE_OPS``), is called lane by lane through CasADi's own C function instead
(:func:`lane_call_wrapper`): the same bits, without SIMD.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca

from .c_chunks import c_literal

__all__ = [
    "LANE_OPS",
    "LaneFunction",
    "emit_lanes",
    "lane_call_wrapper",
    "lane_log",
    "lane_trig",
]

# above this many operations a function is called lane by lane (gcc's cost in one loop body
# grows faster than linearly; the large controllers are throughput-bound anyway)
LANE_OPS = 8000

_BINARY = {ca.OP_ADD: "+", ca.OP_SUB: "-", ca.OP_MUL: "*", ca.OP_DIV: "/"}
_UNARY = {ca.OP_SQRT: "sqrt", ca.OP_FABS: "fabs", ca.OP_SIN: "sin", ca.OP_COS: "cos"}

# the vectorizable sine and cosine (see the module docstring), written into the loop body (an
# inliner may leave a function call, and a call stops the vectorizer): k = round(x 2/pi) by
# the 1.5 2^52 shift (round to nearest even), k mod 4 the low bits of the shifted double
# (1.5 2^52 + k has the bits of 1.5 2^52 plus k), the quadrant's swap and sign applied to the
# bits by masks (no compare, no branch: gcc's if-conversion gave up on the selects on AVX2 and
# left the loop scalar, 2.2x slower; the values are the same bits), x - k pi/2 as a head x
# and a tail y (k pio2_1 and k pio2_2 exact for |k| < 2^20: FreeBSD's e_rem_pio2.c
# split; the head's rounding error recovered exactly), and fdlibm's __kernel_sin(x, y, 1) and
# __kernel_cos(x, y) on [-pi/4, pi/4]. Without the tail the cosine came out 0.08 ulp high on
# average over [-1, 1] (against correctly rounded values, mpmath): a bias, now gone (tested)
_TRIG = """#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real {v} = {f}({a});
#else
    union {{ double d; uint64_t i; }} {v}u, {v}t;
    uint64_t {v}n;
    double {v}k;
    {v}u.d = {a} * 6.36619772367581382433e-01 + 6755399441055744.0;
    {v}n = {v}u.i;
    {v}k = {v}u.d - 6755399441055744.0;
    {{
    const double {v}a = {a} - {v}k * 1.57079632673412561417e+00;
    const double {v}b = {v}k * 6.07710050630396597660e-11;
    const double {v}x = {v}a - {v}b;
    const double {v}y = (({v}a - {v}x) - {v}b) - {v}k * 2.02226624879595063154e-21;
    const double {v}z = {v}x * {v}x, {v}v = {v}z * {v}x, {v}h = 0.5 * {v}z, {v}w = 1.0 - {v}h;
    const double {v}s = {v}x - (({v}z * (0.5 * {v}y - {v}v * (8.33333333332248946124e-03
        + {v}z * (-1.98412698298579493134e-04 + {v}z * (2.75573137070700676789e-06
        + {v}z * (-2.50507602534068634195e-08 + {v}z * 1.58969099521155010221e-10)))))
        - {v}y) - {v}v * -1.66666666666666324348e-01);
    const double {v}c = {v}w + (((1.0 - {v}w) - {v}h) + ({v}z * {v}z
        * (4.16666666666666019037e-02 + {v}z * (-1.38888888888741095749e-03
        + {v}z * (2.48015872894767294178e-05 + {v}z * (-2.75573143513906633035e-07
        + {v}z * (2.08757232129817482790e-09 + {v}z * -1.13596475577881948265e-11)))))
        - {v}x * {v}y));
    const uint64_t {v}o = (uint64_t)0 - ({v}n & 1u);
    {v}u.d = {first};
    {v}t.d = {second};
    {v}u.i = (({v}u.i & {v}o) | ({v}t.i & ~{v}o)) ^ ((({negate}) & 1u) << 63);
    }}
    const casadi_real {v} = {v}u.d;
#endif"""
_TRIG_FORMS = {
    ca.OP_SIN: {"f": "sin", "first": "{v}c", "second": "{v}s", "negate": "{v}n >> 1"},
    ca.OP_COS: {"f": "cos", "first": "{v}s", "second": "{v}c", "negate": "({v}n >> 1) ^ {v}n"},
}


def _trig(op: int, v: str, a: str) -> str:
    """The lane sine or cosine of ``a`` into the local ``v``."""
    form = {k: t.format(v=v) for k, t in _TRIG_FORMS[op].items()}
    return _TRIG.format(v=v, a=a, **form)


def lane_trig(name: str, v: str, a: str) -> str:
    """C declaring ``v``, the lane ``sin`` or ``cos`` (``name``) of the expression ``a``."""
    return _trig(ca.OP_SIN if name == "sin" else ca.OP_COS, v, a)


# the vectorizable natural logarithm of a positive normal double (the Box-Muller radius of the
# batched noise, ``sampled_batch_c``): fdlibm's e_log.c without its branches. x = 2^k (1 + f)
# with 1 + f in [sqrt(2)/2, sqrt(2)) by integer operations on the high word (musl's
# normalization; the bits read through a union, C99 6.5.2.3, no string.h on a target),
# s = f / (2 + f), fdlibm's Remez polynomial R(s^2) and always its more accurate form
# k ln2_hi - ((f^2/2 - (s (f^2/2 + R) + k ln2_lo)) - f). Zero, negative, subnormal and
# non-finite arguments are not handled (the uniforms are in [2^-54, 1))
_LOG = """#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const double {v} = log({a});
#else
    union {{ double d; uint64_t i; }} {v}u;
    uint64_t {v}i;
    double {v}x;
    uint32_t {v}h;
    {v}u.d = {a};
    {v}i = {v}u.i;
    {v}h = (uint32_t)({v}i >> 32) + (0x3ff00000u - 0x3fe6a09eu);
    {v}u.i = (uint64_t)(({v}h & 0x000fffffu) + 0x3fe6a09eu) << 32 | ({v}i & 0xffffffffu);
    {v}x = {v}u.d;
    {{
    const double {v}k = (double)((int32_t)({v}h >> 20) - 0x3ff);
    const double {v}f = {v}x - 1.0, {v}q = 0.5 * {v}f * {v}f, {v}s = {v}f / (2.0 + {v}f);
    const double {v}z = {v}s * {v}s, {v}w = {v}z * {v}z;
    const double {v}r = {v}z * (6.666666666666735130e-01 + {v}w * (2.857142874366239149e-01
        + {v}w * (1.818357216161805012e-01 + {v}w * 1.479819860511658591e-01)))
        + {v}w * (3.999999999940941908e-01 + {v}w * (2.222219843214978396e-01
        + {v}w * 1.531383769920937332e-01));
    {v}x = {v}k * 6.93147180369123816490e-01
        - (({v}q - ({v}s * ({v}q + {v}r) + {v}k * 1.90821492927058770002e-10)) - {v}f);
    }}
    const double {v} = {v}x;
#endif"""


def lane_log(v: str, a: str) -> str:
    """C declaring ``v``, the lane natural logarithm of the positive normal double ``a``."""
    return _LOG.format(v=v, a=a)


@dataclass(frozen=True)
class LaneFunction:
    """The C of one function over ``W`` lanes.

    Attributes:
        source: C99 definitions: ``static void <c_name>(in..., out..., pre, iw, w)`` and, with
            a hoisted input, ``static void <c_name>_pre(in, pre)``; they need ``<math.h>``
            and ``<stdint.h>`` (the lane sine's bit masks).
        n_pre: per-lane values of ``<c_name>_pre`` (0: none).
        vectorized: emitted as a loop over the lanes (else CasADi's function lane by lane).
    """

    source: str
    n_pre: int
    vectorized: bool


def _operation(op: int) -> str | None:
    """The C of ``op`` as a format string of its arguments (CasADi's code generator's)."""
    if op in _BINARY:
        return "{} " + _BINARY[op] + " {}"
    if op in _UNARY:
        return _UNARY[op] + "({})"
    return {
        ca.OP_ASSIGN: "{}",
        ca.OP_NEG: "-{}",
        ca.OP_SQ: "{0} * {0}",
        ca.OP_TWICE: "2. * {}",
        ca.OP_INV: "1. / {}",
    }.get(op)


def emit_lanes(
    f: ca.Function,
    c_name: str,
    *,
    lanes: str,
    shared: Sequence[int] = (),
    hoisted: int | None = None,
    call: str | None = None,
) -> LaneFunction:
    """C99 of ``f`` over ``lanes`` (a macro) lanes.

    Args:
        f: an SX Function (an MX one is called lane by lane through ``call``).
        c_name: the C name.
        lanes: the lane count's macro.
        shared: inputs the same for every lane (plain arrays, no lane stride).
        hoisted: a lane input constant over the call: its values are computed by
            ``<c_name>_pre``, and the function takes ``pre`` in its place.
        call: CasADi's C function of ``f``, for the lane-by-lane fallback.
    """
    try:
        if not f.is_a("SXFunction"):  # an MX Function calls others: called lane by lane
            raise NotImplementedError("an MX Function")
        if f.n_instructions() > LANE_OPS:
            raise NotImplementedError(f"{f.n_instructions()} operations")
        return _emit(f, c_name, lanes=lanes, shared=set(shared), hoisted=hoisted)
    except NotImplementedError:
        if call is None:
            raise
        return lane_call_wrapper(
            f, c_name, lanes=lanes, shared=set(shared), hoisted=hoisted, call=call
        )


def _emit(
    f: ca.Function, c_name: str, *, lanes: str, shared: set[int], hoisted: int | None
) -> LaneFunction:
    in_index = [f.sparsity_in(i).find() for i in range(f.n_in())]
    out_index = [f.sparsity_out(i).find() for i in range(f.n_out())]
    current: dict[int, int] = {}  # work slot -> value
    text: list[str] = []  # value -> C expression of its operands' names
    pre_only: list[bool] = []  # value depends on the hoisted input and constants only
    args_of: list[tuple[int, ...]] = []
    outputs: list[tuple[int, int, int]] = []  # (output, dense element, value)
    ops: list[int] = []  # value -> its CasADi operation
    for k in range(f.n_instructions()):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_OUTPUT:
            outputs.append((outs[0], int(out_index[outs[0]][outs[1]]), current[ins[0]]))
            continue
        v = len(text)
        ops.append(op)
        if op == ca.OP_CONST:
            text.append(c_literal(float(f.instruction_constant(k))))
            pre_only.append(True)
            args_of.append(())
        elif op == ca.OP_INPUT:
            i, e = ins[0], int(in_index[ins[0]][ins[1]])
            text.append(f"in{i}[{e}]" if i in shared else f"in{i}[{e} * {lanes} + l]")
            pre_only.append(i == hoisted)
            args_of.append(())
        else:
            form = _operation(op)
            if form is None:
                raise NotImplementedError(f"CasADi operation {op}")
            arity = 2 if op in _BINARY else 1
            args = tuple(current[s] for s in ins[:arity])
            text.append(form)
            pre_only.append(all(pre_only[a] for a in args))
            args_of.append(args)
        current[outs[0]] = v
    consts = {v for v, op in enumerate(ops) if op == ca.OP_CONST}  # written as literals
    # the hoisted values the per-evaluation body reads (or outputs)
    needed: dict[int, int] = {}
    for v, args in enumerate(args_of):
        if not pre_only[v]:
            for a in args:
                if pre_only[a] and a not in consts and a not in needed:
                    needed[a] = len(needed)
    for _, _, v in outputs:
        if pre_only[v] and v not in consts and v not in needed:
            needed[v] = len(needed)
    hoist = hoisted is not None

    def name(v: int, in_pre: bool) -> str:
        if v in consts:
            return text[v]
        if hoist and pre_only[v] and not in_pre:
            return f"p{v}"
        return f"v{v}"

    # divisors of several quotients in the per-evaluation body (the pivots of the plant's
    # LDL^T solve): one reciprocal each, then products. What it buys: a SIMD division costs
    # as much as ten products (the 2R plant: 6 divisions by 3 pivots, 3 of them saved); its
    # rounding, data-dependent and unbiased, is measured against the scalar loop (tests).
    uses: dict[int, int] = {}
    for v, args in enumerate(args_of):
        if ops[v] == ca.OP_DIV and not (hoist and pre_only[v]) and args[1] not in consts:
            uses[args[1]] = uses.get(args[1], 0) + 1
    shared_divisors = {b for b, count in uses.items() if count > 1}

    def body(in_pre: bool) -> list[str]:
        lines = []
        for v, args in enumerate(args_of):
            if v in consts or (hoist and pre_only[v] != in_pre):
                continue
            if ops[v] in _TRIG_FORMS:
                lines.append(_trig(ops[v], f"v{v}", name(args[0], in_pre)))
                continue
            rhs = text[v] if not args else text[v].format(*(name(a, in_pre) for a in args))
            if not in_pre and ops[v] == ca.OP_DIV and args[1] in shared_divisors:
                fast = f"{name(args[0], in_pre)} * r{args[1]}"
                lines += [
                    "#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING",
                    f"    const casadi_real v{v} = {rhs};",
                    "#else",
                    f"    const casadi_real v{v} = {fast};",
                    "#endif",
                ]
            else:
                lines.append(f"    const casadi_real v{v} = {rhs};")
            if not in_pre and v in shared_divisors:
                lines += [
                    "#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING",
                    f"    const casadi_real r{v} = 1. / {name(v, in_pre)};",
                    "#endif",
                ]
        return lines

    params = [f"const casadi_real* restrict in{i}" for i in range(f.n_in()) if i != hoisted]
    if hoist:
        params.append("const casadi_real* restrict pre")
    params += [f"casadi_real* restrict out{o}" for o in range(f.n_out())]
    used = " ".join(f"(void){q.split()[-1]};" for q in params)
    lines = [
        f"static void {c_name}({', '.join(params)}) {{",
        "  int l;",
        f"  {used}",
        f"  for (l = 0; l < {lanes}; ++l) {{",
    ]
    for o in range(f.n_out()):
        if f.nnz_out(o) < f.numel_out(o):
            lines.append(
                f"    {{ int z; for (z = 0; z < {f.numel_out(o)}; ++z) "
                f"out{o}[z * {lanes} + l] = 0; }}"
            )
    lines += [f"    const casadi_real p{v} = pre[{s} * {lanes} + l];" for v, s in needed.items()]
    # a shared divisor computed by the pre pass (a pivot that depends on p alone: a prismatic
    # joint's constant mass) has its reciprocal here, where the quotients read it
    for b in sorted(d for d in shared_divisors if hoist and pre_only[d]):
        lines += [
            "#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING",
            f"    const casadi_real r{b} = 1. / p{b};",
            "#endif",
        ]
    lines += body(False)
    lines += [f"    out{o}[{e} * {lanes} + l] = {name(v, False)};" for o, e, v in outputs]
    lines += ["  }", "}", ""]
    pre_lines: list[str] = []
    if hoist:
        pre_lines = [
            f"static void {c_name}_pre(const casadi_real* restrict in{hoisted}, "
            "casadi_real* restrict pre) {",
            "  int l;",
            f"  for (l = 0; l < {lanes}; ++l) {{",
            *body(True),
        ]
        pre_lines += [f"    pre[{s} * {lanes} + l] = v{v};" for v, s in needed.items()]
        pre_lines += ["  }", "}", ""]
    return LaneFunction(
        source="\n".join(pre_lines + lines), n_pre=len(needed) if hoist else 0, vectorized=True
    )


def lane_call_wrapper(
    f: ca.Function, c_name: str, *, lanes: str, shared: set[int], hoisted: int | None, call: str
) -> LaneFunction:
    """``c_name`` with the lane signature, calling CasADi's C function ``call`` lane by lane.

    A hoisted input is then its own ``pre`` (copied by ``<c_name>_pre``).
    """
    n_in, n_out = f.n_in(), f.n_out()
    params = [f"const casadi_real* restrict in{i}" for i in range(n_in) if i != hoisted]
    if hoisted is not None:
        params.append(f"const casadi_real* restrict in{hoisted}")
    params += [f"casadi_real* restrict out{o}" for o in range(n_out)]
    sizes_in = [f.numel_in(i) for i in range(n_in)]
    sizes_out = [f.numel_out(o) for o in range(n_out)]
    lines = [f"static void {c_name}({', '.join(params)}) {{", "  int l, e;"]
    lines += [
        f"  casadi_real a{i}[{max(1, s)}];" for i, s in enumerate(sizes_in) if i not in shared
    ]
    lines += [f"  casadi_real r{o}[{max(1, s)}];" for o, s in enumerate(sizes_out)]
    lines += [
        f"  casadi_int iw[{max(1, f.sz_iw())}];",
        f"  casadi_real w[{max(1, f.sz_w())}];",
        f"  const casadi_real* arg[{max(n_in, f.sz_arg())}];",
        f"  casadi_real* res[{max(n_out, f.sz_res())}];",
    ]
    lines += [f"  arg[{i}] = {'in' if i in shared else 'a'}{i};" for i in range(n_in)]
    lines += [f"  res[{o}] = r{o};" for o in range(n_out)]
    lines.append(f"  for (l = 0; l < {lanes}; ++l) {{")
    for i, s in enumerate(sizes_in):
        if i not in shared:
            lines.append(f"    for (e = 0; e < {s}; ++e) a{i}[e] = in{i}[e * {lanes} + l];")
    lines.append(f"    {call}(arg, res, iw, w, 0);")
    for o, s in enumerate(sizes_out):
        lines.append(f"    for (e = 0; e < {s}; ++e) out{o}[e * {lanes} + l] = r{o}[e];")
    lines += ["  }", "}", ""]
    if hoisted is not None:  # the parameters are their own pre-computed values
        s = sizes_in[hoisted]
        lines += [
            f"static void {c_name}_pre(const casadi_real* restrict in{hoisted}, "
            "casadi_real* restrict pre) {",
            f"  int e; for (e = 0; e < {s} * {lanes}; ++e) pre[e] = in{hoisted}[e];",
            "}",
            "",
        ]
    n_pre = sizes_in[hoisted] if hoisted is not None else 0
    return LaneFunction(source="\n".join(lines), n_pre=n_pre, vectorized=False)
