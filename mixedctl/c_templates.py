"""Hand-written C99 appended to the CasADi output: reference jets and closed-loop rollouts."""

from __future__ import annotations

from typing import Any

from .controller import Controller

__all__ = ["rollout_header", "rollout_source"]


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
        f" *   coeffs [{p}_N*{p}_NCOEF] reference polynomials, N x NCOEF: for window[0] <= t <=",
        " *                 window[1], q_d,i(t) = sum_k coeffs[i+N*k] (t - window[0])^k; held",
        " *                 (derivatives zero) outside the window",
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
        f"#define {p}_NCOEF {dims['NCOEF']}",
        f"#define {p}_STEP_SZ_ARG {work['sz_arg']}",
        f"#define {p}_STEP_SZ_RES {work['sz_res']}",
        f"#define {p}_STEP_SZ_IW {work['sz_iw']}",
        f"#define {p}_STEP_SZ_W {work['sz_w']}",
        "/* workspace of the rollout: the functions' work, reference jets, RK4 stages */",
        f"#define {p}_ROLLOUT_SZ_IW ({p}_STEP_SZ_IW + 1)",
        f"#define {p}_ROLLOUT_SZ_W {work['rollout_sz_w']}",
        "/* rollout fault codes (fault[0]); fault[1] is the offending state index */",
        f"#define {p}_FAULT_NONE 0",
        f"#define {p}_FAULT_NONFINITE 1",
        f"#define {p}_FAULT_BOUND 2",
        "",
        "/* Desired jet at time t from the reference polynomials (ref: N x (L+1)). */",
        f"void {name}_reference_jet(const casadi_real* coeffs, const casadi_real* window,",
        "    casadi_real t, casadi_real* ref);",
        "",
        "/* Closed-loop RK4 rollout of n_steps steps of size h from time t0 and state X0.",
        f" * X_out [(n_steps+1) * {p}_NS] (row k = state at t0 + k h), tau_out",
        f" * [(n_steps+1) * {p}_N] (row k = torque at t0 + k h). bounds: NULL, or {p}_NS",
        " * limits on |X|. fault[2]: fault code and state index. Returns the number of",
        " * completed steps (n_steps unless a fault stopped the run). Thread-safe: all",
        f" * scratch is in iw[{p}_ROLLOUT_SZ_IW] and w[{p}_ROLLOUT_SZ_W]. */",
        f"int {name}_rollout_ws(const casadi_real* X0, const casadi_real* coeffs,",
        "    const casadi_real* window, const casadi_real* gains, casadi_real t0, casadi_real h,",
        "    int n_steps, const casadi_real* bounds, casadi_real* X_out, casadi_real* tau_out,",
        "    int* fault, casadi_int* iw, casadi_real* w);",
        "",
        "/* The same with static work arrays (simple, not thread-safe). */",
        f"int {name}_rollout(const casadi_real* X0, const casadi_real* coeffs,",
        "    const casadi_real* window, const casadi_real* gains, casadi_real t0, casadi_real h,",
        "    int n_steps, const casadi_real* bounds, casadi_real* X_out, casadi_real* tau_out,",
        "    int* fault);",
        "",
    ]
    return "\n".join(lines)


def _jet_function(name: str, dims: dict[str, int]) -> str:
    """Straight-line C for the desired jet from the derivative table.

    No loops and no branches inside the window, so the compiler schedules the
    ``(L+1) N NCOEF`` products freely.
    """
    n, length, n_coef = dims["N"], dims["L"], dims["NCOEF"]

    def row(d: int, i: int) -> str:
        base = (d * n + i) * n_coef
        terms = [f"table[{base + k}] * pw[{k - d}]" for k in range(d, n_coef)]
        return " + ".join(terms) if terms else "0"

    inside = [f"    ref[{i + n * d}] = {row(d, i)};" for d in range(length + 1) for i in range(n)]
    outside = [f"    ref[{i}] = {row(0, i)};" for i in range(n)]
    outside += [f"    ref[{i + n * d}] = 0;" for d in range(1, length + 1) for i in range(n)]
    return "\n".join(
        [
            f"static void {name}_jet_from_table(const casadi_real* table,",
            "    const casadi_real* window, casadi_real t, casadi_real* ref) {",
            "  casadi_real s = t < window[0] ? window[0] : (t > window[1] ? window[1] : t);",
            "  s -= window[0];",
            f"  casadi_real pw[{n_coef}];",
            "  int k;",
            "  pw[0] = 1;",
            f"  for (k = 1; k < {n_coef}; ++k) pw[k] = pw[k - 1] * s;",
            "  if ((t > window[0]) && (t < window[1])) {",
            *inside,
            "  } else {",
            *outside,
            "  }",
            "}",
        ]
    )


def rollout_source(
    name: str, dims: dict[str, int], work: dict[str, Any], fast_closed_loop: str
) -> str:
    """C99 definitions of the reference jet and the rollouts (no malloc, no printf)."""
    p = name.upper()
    jet_function = _jet_function(name, dims) + "\n\n" + fast_closed_loop
    return f"""
/* ===================== mixedctl: {name} rollout ===================== */
#define {p}_N {dims["N"]}
#define {p}_NX {dims["NX"]}
#define {p}_NXI {dims["NXI"]}
#define {p}_NS {dims["NS"]}
#define {p}_L {dims["L"]}
#define {p}_NREF {dims["NREF"]}
#define {p}_NCOEF {dims["NCOEF"]}
#define {p}_STEP_SZ_ARG {work["sz_arg"]}
#define {p}_STEP_SZ_RES {work["sz_res"]}
#define {p}_STEP_SZ_IW {work["sz_iw"]}
#define {p}_STEP_SZ_W {work["sz_w"]}
#define {p}_ROLLOUT_SZ_IW ({p}_STEP_SZ_IW + 1)
#define {p}_ROLLOUT_SZ_W {work["rollout_sz_w"]}

/* table[(d * N + i) * NCOEF + k] = k! / (k-d)! coeffs[i + N k]: derivative coefficients */
static void {name}_derivative_table(const casadi_real* coeffs, casadi_real* table) {{
  int i, d, k, m;
  for (d = 0; d <= {p}_L; ++d) {{
    for (i = 0; i < {p}_N; ++i) {{
      for (k = 0; k < {p}_NCOEF; ++k) {{
        casadi_real falling = 1;
        for (m = 0; m < d; ++m) falling *= (casadi_real)(k - m);
        table[(d * {p}_N + i) * {p}_NCOEF + k] = k < d ? 0 : falling * coeffs[i + {p}_N * k];
      }}
    }}
  }}
}}

{jet_function}
CASADI_SYMBOL_EXPORT void {name}_reference_jet(const casadi_real* coeffs,
    const casadi_real* window, casadi_real t, casadi_real* ref) {{
  casadi_real table[({p}_L + 1) * {p}_N * {p}_NCOEF];
  {name}_derivative_table(coeffs, table);
  {name}_jet_from_table(table, window, t, ref);
}}

static int {name}_check_state(const casadi_real* X, const casadi_real* bounds, int* fault) {{
  /* x * 0 is 0 for finite x and NaN for NaN or inf: one sum tests the whole state */
  casadi_real probe = 0;
  int j;
  for (j = 0; j < {p}_NS; ++j) probe += X[j] * 0;
  if (probe != 0 || probe != probe) {{
    for (j = 0; j < {p}_NS; ++j) {{
      if (X[j] * 0 != 0 || X[j] != X[j]) {{ fault[0] = 1; fault[1] = j; return 1; }}
    }}
  }}
  if (bounds) {{
    for (j = 0; j < {p}_NS; ++j) {{
      if (X[j] > bounds[j] || -X[j] > bounds[j]) {{ fault[0] = 2; fault[1] = j; return 1; }}
    }}
  }}
  return 0;
}}

CASADI_SYMBOL_EXPORT int {name}_rollout_ws(const casadi_real* X0, const casadi_real* coeffs,
    const casadi_real* window, const casadi_real* gains, casadi_real t0, casadi_real h,
    int n_steps, const casadi_real* bounds, casadi_real* X_out, casadi_real* tau_out,
    int* fault, casadi_int* iw, casadi_real* w) {{
  const casadi_real* arg[{p}_STEP_SZ_ARG];
  casadi_real* res[{p}_STEP_SZ_RES];
  casadi_real* ref0 = w + {p}_STEP_SZ_W;
  casadi_real* refh = ref0 + {p}_NREF;
  casadi_real* ref1 = refh + {p}_NREF;
  casadi_real* tau_last = ref1 + {p}_NREF;
  casadi_real* xi_dot = tau_last + {p}_N;
  casadi_real* hp = xi_dot + {p}_NXI;
  casadi_real* table = hp + 1;
  casadi_real* k1 = table + ({p}_L + 1) * {p}_N * {p}_NCOEF;
  casadi_real* k2 = k1 + {p}_NS;
  casadi_real* k3 = k2 + {p}_NS;
  casadi_real* k4 = k3 + {p}_NS;
  casadi_real* xs = k4 + {p}_NS;
  casadi_real* tau_tmp = xs + {p}_NS;
  casadi_real* swap;
  int j, k;
  fault[0] = 0;
  fault[1] = -1;
  for (j = 0; j < {p}_NS; ++j) X_out[j] = X0[j];
  if ({name}_check_state(X_out, bounds, fault)) return 0;
  *hp = h;
  {name}_derivative_table(coeffs, table);
  {name}_jet_from_table(table, window, t0, ref1);
  for (k = 0; k < n_steps; ++k) {{
    casadi_real t = t0 + (casadi_real)k * h;
    casadi_real* X = X_out + (long)k * {p}_NS;
    swap = ref0; ref0 = ref1; ref1 = swap; /* the jet at t is last step's jet at t + h */
    {name}_cl_fast(X, ref0, gains, k1, tau_out + (long)k * {p}_N);
    /* the reference jets do not depend on the state: evaluated between the stages, they
       overlap with the stages' dependency chains */
    {name}_jet_from_table(table, window, t + h / 2, refh);
    for (j = 0; j < {p}_NS; ++j) xs[j] = X[j] + h / 2 * k1[j];
    {name}_cl_fast(xs, refh, gains, k2, tau_tmp);
    for (j = 0; j < {p}_NS; ++j) xs[j] = X[j] + h / 2 * k2[j];
    {name}_cl_fast(xs, refh, gains, k3, tau_tmp);
    {name}_jet_from_table(table, window, t + h, ref1);
    for (j = 0; j < {p}_NS; ++j) xs[j] = X[j] + h * k3[j];
    {name}_cl_fast(xs, ref1, gains, k4, tau_tmp);
    for (j = 0; j < {p}_NS; ++j)
      X[{p}_NS + j] = X[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    if ({name}_check_state(X + {p}_NS, bounds, fault)) return k;
  }}
  {name}_jet_from_table(table, window, t0 + (casadi_real)n_steps * h, ref1);
  arg[0] = X_out + (long)n_steps * {p}_NS;
  arg[1] = arg[0] + {p}_NX;
  arg[2] = ref1;
  arg[3] = gains;
  res[0] = tau_out + (long)n_steps * {p}_N;
  res[1] = xi_dot;
  if ({name}_controller(arg, res, iw, w, 0)) {{ fault[0] = 1; return n_steps; }}
  return n_steps;
}}

static casadi_int {name}_static_iw[{p}_ROLLOUT_SZ_IW];
static casadi_real {name}_static_w[{p}_ROLLOUT_SZ_W];

CASADI_SYMBOL_EXPORT int {name}_rollout(const casadi_real* X0, const casadi_real* coeffs,
    const casadi_real* window, const casadi_real* gains, casadi_real t0, casadi_real h,
    int n_steps, const casadi_real* bounds, casadi_real* X_out, casadi_real* tau_out,
    int* fault) {{
  return {name}_rollout_ws(X0, coeffs, window, gains, t0, h, n_steps, bounds, X_out, tau_out,
                          fault, {name}_static_iw, {name}_static_w);
}}
"""
