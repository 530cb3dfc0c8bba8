"""Hand-written C99 appended to the CasADi output: reference jets and closed-loop rollouts."""

from __future__ import annotations

from typing import Any

from ..control.bernstein import SUBDIVISIONS
from ..control.controller import Controller
from ..control.decoupling import SINGULAR_RATIO
from ..sampled.layout import Fault, fault_defines
from .c_instances import instantiate, template

__all__ = ["jet_function", "rollout_header", "rollout_source"]


def rollout_header(
    name: str, dims: dict[str, int], work: dict[str, int], controller: Controller
) -> str:
    """Macros for every dimension, the array-ordering comment block and the declarations."""
    p = name.upper()
    desc = controller.model.desc
    joints = ", ".join(j.name for j in desc.joints)
    elastic = ", ".join(desc.joints[i].name for i in desc.elastic_indices) or "(none)"
    xi_names = "\n".join(f" *     xi[{k}] = {v}" for k, v in enumerate(controller.layout.names))
    lines = [
        "",
        f"/* ===================== mixedctl: {name} ===================== */",
        "/*",
        f" * Robot {name}: joints (joint order) {joints}; elastic joints {elastic}.",
        " * Units: SI (m, kg, s, rad; N m or N for torques/forces).",
        " * Arrays (matrices are column-major, as in CasADi: A[i + rows*j]):",
        f" *   x   [{p}_NX]  plant state (q[N], theta[NE], qd[N], thetad[NE]); q in joint",
        " *                 order, theta the motor coordinates of the elastic joints",
        f" *   xi  [{p}_NXI] compensator state, layout:",
        xi_names if xi_names else " *     (empty)",
        f" *   X   [{p}_NS]  closed-loop state (x, xi)",
        f" *   ref [{p}_NREF] desired jet, N x (L+1): column d holds q_d^[d]",
        f" *   gains [{p}_NGAINS] N x L: v_i = q_di^[L] + sum_j gains[i+N*j] (q_di^[j] - q_i^[j])",
        " *   reference     a piecewise polynomial of degree `degree` (>= L) on n_pieces pieces",
        " *                 knots[0] < ... < knots[n_pieces] [s], held (derivatives zero)",
        " *                 outside; table: its derivative tables, written by mixedctl",
        f" *                 (JetTable.table): {p}_SUBDIVISIONS sub-pieces per piece, each",
        f" *                 {p}_TABLE_ROWS(degree) rows of N (joint fastest): for d = 0..L the",
        " *                 coefficients a_0..a_(degree-d) of q_d^[d] on the sub-piece, in",
        " *                 sum_k a_k v^k (1-v)^(degree-d-k), v in [0, 1] the sub-piece coordinate",
        " *   tau [N]       torques in joint order",
        " */",
        f"#define {p}_N {dims['N']}",
        f"#define {p}_NE {dims['NE']}",
        f"#define {p}_NX {dims['NX']}",
        f"#define {p}_NXI {dims['NXI']}",
        f"#define {p}_NS {dims['NS']}",
        f"#define {p}_L {dims['L']}",
        f"#define {p}_NREF {dims['NREF']}",
        f"#define {p}_NGAINS {dims['NGAINS']}",
        f"#define {p}_SUBDIVISIONS {SUBDIVISIONS}",
        f"#define {p}_TABLE_ROWS(degree) (({p}_L + 1) * ((degree) + 1) - {p}_L * ({p}_L + 1) / 2)",
        f"#define {p}_STEP_SZ_ARG {work['sz_arg']}",
        f"#define {p}_STEP_SZ_RES {work['sz_res']}",
        f"#define {p}_STEP_SZ_IW {work['sz_iw']}",
        f"#define {p}_STEP_SZ_W {work['sz_w']}",
        "/* workspace of the rollout: the functions' work, reference jets, RK4 stages */",
        f"#define {p}_ROLLOUT_SZ_IW ({p}_STEP_SZ_IW + 1)",
        f"#define {p}_ROLLOUT_SZ_W {work['rollout_sz_w']}",
        "/* fault codes of the rollout and the sampled loops (fault[0]); fault[1] is the",
        f" * offending state index, or k for SINGULAR (rho_k <= {SINGULAR_RATIO:g}) */",
        fault_defines(name).rstrip("\n"),
        *([f"#define {p}_NRHO {dims['NRHO']}"] if dims.get("NRHO") else []),
        "",
        "/* Desired jet at time t (ref: N x (L+1)); NaN everywhere if n_pieces < 1 or",
        " * degree < L. */",
        f"void {name}_reference_jet(int n_pieces, int degree, const casadi_real* knots,",
        "    const casadi_real* table, casadi_real t, casadi_real* ref);",
        "",
        "/* Closed-loop RK4 rollout of n_steps steps of size h from time t0 and state X0.",
        f" * X_out [(n_steps+1) * {p}_NS] (row k = state at t0 + k h), tau_out",
        f" * [(n_steps+1) * {p}_N] (row k = torque at t0 + k h). bounds: NULL, or {p}_NS",
        " * limits on |X|. fault[2]: fault code and state index. Returns the number of",
        " * completed steps (n_steps unless a fault stopped the run). Thread-safe: all",
        f" * scratch is in iw[{p}_ROLLOUT_SZ_IW] and w[{p}_ROLLOUT_SZ_W]. */",
        f"int {name}_rollout_ws(const casadi_real* X0, int n_pieces, int degree,",
        "    const casadi_real* knots, const casadi_real* table, const casadi_real* gains,",
        "    casadi_real t0, casadi_real h, int n_steps, const casadi_real* bounds,",
        "    casadi_real* X_out, casadi_real* tau_out, int* fault, casadi_int* iw,",
        "    casadi_real* w);",
        "",
        "/* The same with static work arrays (simple, not thread-safe). */",
        f"int {name}_rollout(const casadi_real* X0, int n_pieces, int degree,",
        "    const casadi_real* knots, const casadi_real* table, const casadi_real* gains,",
        "    casadi_real t0, casadi_real h, int n_steps, const casadi_real* bounds,",
        "    casadi_real* X_out, casadi_real* tau_out, int* fault);",
        "",
    ]
    return "\n".join(lines)


def _native_jet(name: str, dims: dict[str, int]) -> str:
    """Straight-line sums for the default degree ``2L + 1``.

    That is what ``prepare`` builds unless the description asks for a higher ``order``: the
    generic loops' operations in the same order, unrolled. What it buys, measured on the
    2R (L = 4): the 1e5-step rollout took 58 ms with the loops, 26.5 ms unrolled (27.0 ms
    with the earlier monomial reference, same run).
    """
    n, length = dims["N"], dims["L"]
    degree = 2 * length + 1
    lines = [
        f"static void {name}_jet_native(const casadi_real* a, int rev, casadi_real w,",
        "    casadi_real r, int held, casadi_real* ref) {",
        f"  casadi_real pw = 1, acc[{n}];",
        "  const casadi_real* row;",
        f"  const long step = rev ? {n} : -{n}; /* Horner runs up the rows above v = 1/2 */",
        "  int i;",
    ]
    lines += ["  pw *= w;"] * (degree - length)
    offset = (length + 1) * (degree + 1) - length * (length + 1) // 2
    for d in range(length, -1, -1):
        m = degree - d
        offset -= m + 1
        lines.append(f"  /* derivative {d}: rows {offset}..{offset + m} */")
        lines.append(f"  row = a + (rev ? {offset * n} : {(offset + m) * n});")
        lines.append(f"  for (i = 0; i < {n}; ++i) acc[i] = row[i];")
        for _ in range(m):
            lines.append(f"  row += step; for (i = 0; i < {n}; ++i) acc[i] = acc[i] * r + row[i];")
        held = "held ? 0 : " if d else ""
        lines.append(f"  for (i = 0; i < {n}; ++i) ref[i + {n * d}] = {held}acc[i] * pw;")
        lines.append("  pw *= w;")
    lines.pop()  # the last power is not used
    lines.append("}")
    return "\n".join(lines)


def jet_function(name: str, dims: dict[str, int]) -> str:
    """C for the desired jet at time ``t`` from the derivative tables (``control.bernstein``).

    The piece is found by bisection of the knots, the sub-piece exactly (``v = K u - s``).
    Each derivative is a Bernstein sum in Horner-like form (Schumaker and Volk), ``O(n)``
    per derivative with de Casteljau's error bound; the joints are the innermost loop, so
    the compiler packs them into SIMD instructions. Python's ``JetTable.jet`` performs the
    same operations in the same order.
    """
    n, length, k = dims["N"], dims["L"], SUBDIVISIONS
    return (
        _native_jet(name, dims)
        + f"""

static void {name}_desired_jet(int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, casadi_real t, casadi_real* ref) {{
  const int rows = ({length} + 1) * (degree + 1) - {length} * ({length} + 1) / 2;
  int lo = 0, hi = n_pieces, sub, rev, d, j, i, m, offset, held = 0;
  casadi_real u, v, w, r, pw, acc[{n}];
  const casadi_real* a;
  if (n_pieces < 1 || degree < {length}) {{
    for (i = 0; i < {n * (length + 1)}; ++i) ref[i] = (casadi_real)NAN;
    return;
  }}
  /* outside [knots[0], knots[n_pieces]] the reference is held: its derivatives are zero */
  if (!(t > knots[0])) {{ t = knots[0]; held = 1; }}
  if (!(t < knots[n_pieces])) {{ t = knots[n_pieces]; held = 1; }}
  while (hi - lo > 1) {{
    const int mid = lo + (hi - lo) / 2;
    if (t < knots[mid]) hi = mid; else lo = mid;
  }}
  u = (t - knots[lo]) / (knots[lo + 1] - knots[lo]) * {k};
  sub = (int)u;
  if (sub > {k - 1}) sub = {k - 1};
  v = u - sub; /* exact: sub is the integer part */
  rev = 2 * v > 1; /* v > 1/2, with no double literal in a float build */
  w = rev ? v : 1 - v;
  r = rev ? (1 - v) / v : v / (1 - v);
  a = table + ((long)lo * {k} + sub) * rows * {n};
  if (degree == {2 * length + 1}) {{
    {name}_jet_native(a, rev, w, r, held, ref);
    return;
  }}
  pw = 1;
  for (j = 0; j < degree - {length}; ++j) pw *= w;
  offset = rows;
  for (d = {length}; d >= 0; --d) {{
    m = degree - d;
    offset -= m + 1;
    for (i = 0; i < {n}; ++i) acc[i] = a[(offset + (rev ? 0 : m)) * {n} + i];
    for (j = 1; j <= m; ++j) {{
      const casadi_real* row = a + (offset + (rev ? j : m - j)) * {n};
      for (i = 0; i < {n}; ++i) acc[i] = acc[i] * r + row[i];
    }}
    for (i = 0; i < {n}; ++i) ref[i + {n} * d] = (d && held) ? 0 : acc[i] * pw;
    pw *= w;
  }}
}}"""
    )


def _balanced_sum(terms: list[str]) -> str:
    """``terms`` added as a balanced tree (C expression)."""
    if len(terms) == 1:
        return terms[0]
    half = len(terms) // 2
    return f"({_balanced_sum(terms[:half])} + {_balanced_sum(terms[half:])})"


def rollout_source(
    name: str,
    dims: dict[str, int],
    work: dict[str, Any],
    fast: str,
    *,
    fused: bool,
    guard: int = 0,
) -> str:
    """C99 definitions of the reference jet and the rollouts (no malloc, no printf).

    The jet functions and ``fast`` are generated; the rollout is ``templates/rollout.c``.

    Args:
        name: the robot name (symbol prefix).
        dims: the dimension macros' values.
        work: the work array sizes.
        fast: straight-line C of ``<name>_rk4_fast`` (``fused``), or ``<name>_cl_fast``
            (CasADi's closed loop called with the rollout's work arrays).
        fused: whether ``fast`` is one whole RK4 step or one closed-loop evaluation.
        guard: number of ratios ``rho_k`` the rollout checks after every step (fault 4).
    """
    p = name.upper()
    probe = _balanced_sum([f"X[{j}] * 0" for j in range(dims["NS"])])
    macros = (
        "N",
        "NX",
        "NXI",
        "NS",
        "L",
        "NREF",
        "STEP_SZ_ARG",
        "STEP_SZ_RES",
        "STEP_SZ_W",
        "ROLLOUT_SZ_IW",
        "ROLLOUT_SZ_W",
    )
    prelude = {
        "MX(s)": f"{name}_##s",
        **{f"MX_{m}": f"{p}_{m}" for m in macros},
        **{f"MX_FAULT_{f.name}": f"{p}_FAULT_{f.name}" for f in Fault},
        "MX_PROBE(X)": probe,
        "MX_FUSED": str(int(fused)),
        "MX_GUARD": str(guard),
        "MX_SINGULAR_RATIO": repr(SINGULAR_RATIO),
    }
    return f"""
/* ===================== mixedctl: {name} rollout ===================== */
#define {p}_N {dims["N"]}
#define {p}_NX {dims["NX"]}
#define {p}_NXI {dims["NXI"]}
#define {p}_NS {dims["NS"]}
#define {p}_L {dims["L"]}
#define {p}_NREF {dims["NREF"]}
#define {p}_STEP_SZ_ARG {work["sz_arg"]}
#define {p}_STEP_SZ_RES {work["sz_res"]}
#define {p}_STEP_SZ_IW {work["sz_iw"]}
#define {p}_STEP_SZ_W {work["sz_w"]}
#define {p}_ROLLOUT_SZ_IW ({p}_STEP_SZ_IW + 1)
#define {p}_ROLLOUT_SZ_W {work["rollout_sz_w"]}
{fault_defines(name)}
{jet_function(name, dims)}

{fast}
""" + instantiate(prelude, template("rollout.c"))
