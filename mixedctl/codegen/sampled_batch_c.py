"""Hand-written C99 of the batched sampled-data loop: ``W`` Monte Carlo samples per call.

``<name>_sampled_batch`` is ``<name>_sampled_ws`` (``sampled_c.py``) for ``W`` samples at once,
each with its own plant parameters, initial state and noise seed, and the same reference,
gains and loop settings. Every per-sample array is lane-minor (``a[e * W + l]``); the plant,
the controllers and their predictors are the lane loops of ``lanes_c.py``, so the compiler
runs the samples in SIMD lanes. Per period and lane it performs the one-sample loop's
operations in its order (the measurement noise too: one SplitMix64 stream per lane, drawn for
all lanes at once), so a sample's numbers do not depend on its lane or its neighbours.

It keeps per-sample statistics instead of trajectories: for lane ``l`` (``NSTAT = 3 N + 1``)
``stats[l * NSTAT + ...]`` holds ``max_k |e_i|``, ``sum_k e_i^2`` over the samples
``k = 0 .. done`` (``e = q_d - q``), ``max |tau_i|`` applied over the completed periods and
``max |q_E - theta|``; ``env[(l * n_bins + b) * N + i]`` the largest ``|e_i|`` of the samples
``k`` with ``k n_bins / (K + 1) = b``. ``x_out`` / ``tau_out`` (may be ``NULL``) take the
trajectories ``[l][k][.]``. ``done[l]`` counts the completed periods; ``fault[l]`` is 0, 1
(the plant state became non-finite in period ``done[l]``) or 6 (a coordinate beyond ``1e5``,
the lane sine's range). A lane that faults is restarted from its initial state and ignored.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..sampled.layout import Layout, fault_defines, link_defines
from .lanes_c import lane_log, lane_trig
from .sampled_c import Sensing, c_ints, chain_tables, sensing_tables

__all__ = ["BatchKind", "batch_header", "batch_source"]

RANGE = 1e5  # coordinates beyond this stop a lane (Fault.RANGE): the lane sine's exact range


@dataclass(frozen=True)
class BatchKind:
    """One controller of the batched loop.

    Attributes:
        controller: C name of its lane function ``(y, xi, ref, gains) -> (tau, xi_dot)``.
        predictor: C name of its closed loop's lane function ``(X, ref, gains) -> (X_dot,
            tau)`` (midpoint hold), or ``None``.
        chains: ``(first index, length)`` of its integrator chains.
        windup: its ``xi[j]`` integrates joint ``j``'s error (held while torque ``j`` saturates).
    """

    controller: str
    predictor: str | None
    chains: tuple[tuple[int, int], ...]
    windup: bool = False


def _lane_noise(name: str, lanes: str) -> str:
    """The measurement noise of the lanes, drawn for all lanes at once.

    ``sampled_c.noise_source``'s streams, one per lane; ``<name>_gauss`` is a lane loop with
    the lane logarithm, sine and cosine of ``lanes_c`` (it buys a fifth of the batched loop's
    time: the scalar draws were 28 % of it, the lane draws 7 %). Every lane draws the same
    number of values, so the spare value of the Box-Muller pair has one flag. Without
    ``MIXEDCTL_LANES_SCALAR_ROUNDING`` a value may differ from the one-sample loop's in its last
    bits (the logarithm, sine and cosine within an ulp of the C library's).
    """
    log, cos, sin = lane_log("r", "u1"), lane_trig("cos", "c", "t"), lane_trig("sin", "s", "t")
    return f"""typedef struct {{
  uint64_t s[{lanes}];
  double spare[{lanes}];
  int has;
}} {name}_noise;

/* SplitMix64 (sampled_c.noise_source), the state of lane l in s[l] */
#define {name.upper()}_MIX(z, st) \\
  (z = (st += 0x9E3779B97F4A7C15ULL), z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL, \\
   z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL, z ^ (z >> 31))

/* the next standard normal value of every lane: Box-Muller, both values, the cosine's first */
static void {name}_gauss({name}_noise* g, double* out) {{
  int l;
  if (g->has) {{
    for (l = 0; l < {lanes}; ++l) out[l] = g->spare[l];
    g->has = 0;
    return;
  }}
  for (l = 0; l < {lanes}; ++l) {{
    uint64_t z;
    const double u1 = ((double)({name.upper()}_MIX(z, g->s[l]) >> 11) + 0.5)
        * (1.0 / 9007199254740992.0);
    const double u2 = ((double)({name.upper()}_MIX(z, g->s[l]) >> 11) + 0.5)
        * (1.0 / 9007199254740992.0);
    const double t = 6.283185307179586 * u2;
{log}
{cos}
{sin}
    const double rad = sqrt(-2.0 * r);
    g->spare[l] = rad * s;
    out[l] = rad * c;
  }}
  g->has = 1;
}}

/* one measured channel of every lane: quantized to res (if > 0), plus noise of sd (if > 0) */
static void {name}_sense(const casadi_real* v, casadi_real res, casadi_real sd,
    {name}_noise* g, casadi_real* y) {{
  double e[{lanes}];
  int l;
  if (sd > 0) {name}_gauss(g, e);
  for (l = 0; l < {lanes}; ++l) {{
    const casadi_real q = res > 0 ? (casadi_real)floor(v[l] / res + 0.5) * res : v[l];
    y[l] = sd > 0 ? q + sd * (casadi_real)e[l] : q;
  }}
}}
"""


def batch_header(name: str, dims: dict[str, int]) -> str:
    """Header block of the batched loop."""
    p = name.upper()
    return f"""
/* ----- batched sampled-data loop (mixedctl montecarlo; manifest.json "batch") -----
 * <name>_sampled_ws for {p}_LANES samples at once: x0 [W][NX], p [W][NP], seeds [W]; the
 * rest as <name>_sampled_ws. stats [W][{p}_NSTAT], env [W][n_bins][N], x_out / tau_out NULL
 * or [W][n_periods + 1][NX] / [W][n_periods][N]; done, fault [W]. w: {p}_BATCH_SZ_W.
 * Returns {p}_FAULT_NONE, _REFERENCE or _SETTINGS; fault[l] {p}_FAULT_NONE, _NONFINITE or
 * _RANGE (a coordinate beyond {RANGE:g}, the lane sine's range). */
#define {p}_NSTAT {3 * dims["N"] + 1}
int {name}_batch_lanes(void);
long {name}_batch_sz_w(void);
int {name}_sampled_batch(int kind, const casadi_real* x0, const casadi_real* xi0,
    const casadi_real* p, const casadi_real* sc, const unsigned long long* seeds,
    int n_pieces, int degree, const casadi_real* knots, const casadi_real* table,
    const casadi_real* gains, casadi_real t0, int n_periods, int n_bins, casadi_real* stats,
    casadi_real* env, casadi_real* x_out, casadi_real* tau_out, int* done, int* fault,
    casadi_real* w);
"""


def batch_source(
    name: str,
    dims: dict[str, int],
    kinds: Sequence[BatchKind],
    *,
    n_pre: int,
    sensing: Sensing,
    layout: Layout,
) -> str:
    """``<name>_sampled_batch``.

    It follows the lane functions, ``<name>_b_desired_jet`` and the ``<NAME>_LANES`` macro.
    """
    p = name.upper()
    n, ne, nx = dims["N"], dims["NE"], dims["NX"]
    nxi = dims["SAMPLED_NXI"]
    nsm = nx + nxi
    nv = n + ne
    # the work array, in lanes: name -> rows of W values
    rows = {"x": nx, "x_start": nx, "xs": nx, "k1": nx, "k2": nx, "k3": nx, "k4": nx, "y": nx,
            "xi": nxi, "xi_dot": nxi, "tau_c": n, "tau_prev": n, "tau_a": n, "vel": nv,
            "prev": nv, "big_x": nsm, "big_x_dot": nsm, "prm": dims["NP"],
            "pre": max(1, n_pre), "tau_j": max(1, ne), "raw": 1}  # fmt: skip
    stride, k_at = sensing.p_stride, sensing.p_stiffness
    offset, decls = 0, []
    for key, count in rows.items():
        decls.append(f"  casadi_real* {key} = w + {offset} * {p}_LANES;")
        offset += count
    shared = f"{offset} * {p}_LANES + {2 * dims['NREF']}"
    decls.append(f"  casadi_real* ref = w + {offset} * {p}_LANES;")
    decls.append(f"  casadi_real* ref_k = ref + {dims['NREF']};")
    ctrl_cases = "\n".join(
        f"    case {i}: {k.controller}(a, b, r, g, tau, xi_dot); break;"
        for i, k in enumerate(kinds)
    )
    pred_cases = "\n".join(
        f"    case {i}: {k.predictor}(big_x, r, g, big_x_dot, tau); return 1;"
        for i, k in enumerate(kinds)
        if k.predictor is not None
    )
    return f"""
/* ================= mixedctl: {name} batched sampled-data loop (W lanes) ================= */
{layout.c_defines(name)}{fault_defines(name)}{link_defines(name)}#ifndef {p}_NSTAT
#define {p}_NSTAT {3 * n + 1}
#endif
{chain_tables(name + "_b", [k.chains for k in kinds])}
static const int {name}_b_kind_windup[{len(kinds)}] = {c_ints([int(k.windup) for k in kinds])};
{sensing_tables(name + "_b", n, sensing)}
{_lane_noise(name + "_b", p + "_LANES")}
static void {name}_b_control(int kind, const casadi_real* a, const casadi_real* b,
    const casadi_real* r, const casadi_real* g, casadi_real* tau, casadi_real* xi_dot) {{
  switch (kind) {{
{ctrl_cases}
    default: break;
  }}
}}

/* the kind's closed loop, when it has one (midpoint hold); 0 if it has none */
static int {name}_b_predict(int kind, const casadi_real* big_x, const casadi_real* r,
    const casadi_real* g, casadi_real* big_x_dot, casadi_real* tau) {{
  switch (kind) {{
{pred_cases}
    default: break;
  }}
  (void)big_x; (void)r; (void)g; (void)big_x_dot; (void)tau;
  return 0;
}}

static void {name}_b_rk4(casadi_real* x, const casadi_real* tau, const casadi_real* pre,
    casadi_real h, casadi_real* xs, casadi_real* k1, casadi_real* k2, casadi_real* k3,
    casadi_real* k4) {{
  int j;
  {name}_bxdp(x, tau, pre, k1);
  for (j = 0; j < {nx} * {p}_LANES; ++j) xs[j] = x[j] + h / 2 * k1[j];
  {name}_bxdp(xs, tau, pre, k2);
  for (j = 0; j < {nx} * {p}_LANES; ++j) xs[j] = x[j] + h / 2 * k2[j];
  {name}_bxdp(xs, tau, pre, k3);
  for (j = 0; j < {nx} * {p}_LANES; ++j) xs[j] = x[j] + h * k3[j];
  {name}_bxdp(xs, tau, pre, k4);
  for (j = 0; j < {nx} * {p}_LANES; ++j)
    x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}}

/* the compensator over one period, lane by lane (sampled_c.py's xi_step, same operations) */
static void {name}_b_xi_step(int kind, casadi_real* xi, const casadi_real* xi_dot,
    casadi_real T, int exact) {{
  int c, j, m, l;
  casadi_real tmp[{max(1, nxi)}];
  for (c = {name}_b_kind_chains[kind]; c < {name}_b_kind_chains[kind + 1]; ++c) {{
    const int s = {name}_b_chain_first[c], len = {name}_b_chain_len[c];
    for (l = 0; l < {p}_LANES; ++l) {{
      const casadi_real top = xi_dot[(s + len - 1) * {p}_LANES + l];
      for (j = 0; j < len; ++j) {{
        casadi_real acc = 0, power = 1;
        if (!exact) {{
          tmp[j] = xi[(s + j) * {p}_LANES + l] + T * xi_dot[(s + j) * {p}_LANES + l];
          continue;
        }}
        for (m = 0; m < len - j; ++m) {{
          acc += xi[(s + j + m) * {p}_LANES + l] * power;
          power *= T / (m + 1);
        }}
        tmp[j] = acc + top * power;
      }}
      for (j = 0; j < len; ++j) xi[(s + j) * {p}_LANES + l] = tmp[j];
    }}
  }}
}}

CASADI_SYMBOL_EXPORT int {name}_batch_lanes(void) {{ return {p}_LANES; }}
CASADI_SYMBOL_EXPORT long {name}_batch_sz_w(void) {{ return (long)({shared}); }}

/* statistics of sample k of lane l: the error against ref_k (q_d at t_k) and the deflection */
static void {name}_b_sample(const casadi_real* x, const casadi_real* ref_k, int l, long k,
    int n_periods, int n_bins, casadi_real* st, casadi_real* env) {{
  static const int el[{max(1, ne)}] = {c_ints(sensing.elastic)};
  const long bin = k * n_bins / ((long)n_periods + 1);
  int i;
  for (i = 0; i < {n}; ++i) {{
    const casadi_real e = ref_k[i] - x[i * {p}_LANES + l], a = fabs(e);
    if (a > st[i]) st[i] = a;
    st[{n} + i] += e * e;
    if (n_bins > 0 && a > env[bin * {n} + i]) env[bin * {n} + i] = a;
  }}
  for (i = 0; i < {ne}; ++i) {{
    const casadi_real d = fabs(x[el[i] * {p}_LANES + l] - x[({n} + i) * {p}_LANES + l]);
    if (d > st[{3 * n}]) st[{3 * n}] = d;
  }}
  (void)el;
}}

CASADI_SYMBOL_EXPORT int {name}_sampled_batch(int kind, const casadi_real* x0,
    const casadi_real* xi0, const casadi_real* prm_in, const casadi_real* sc,
    const unsigned long long* seeds, int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, const casadi_real* gains, casadi_real t0, int n_periods,
    int n_bins, casadi_real* stats, casadi_real* env, casadi_real* x_out,
    casadi_real* tau_out, int* done, int* fault, casadi_real* w) {{
  const int W = {p}_LANES;
{chr(10).join(decls)}
  const casadi_real* res_q = sc + {p}_SC_RES_Q;
  const casadi_real* res_th = sc + {p}_SC_RES_THETA;
  const casadi_real* lim = sc + {p}_SC_TAU_LIMIT;
  const casadi_real* tau_off = sc + {p}_SC_TAU_OFFSET;
  const casadi_real T = sc[{p}_SC_T], alpha = sc[{p}_SC_ALPHA], tau_alpha = sc[{p}_SC_TAU_ALPHA];
  const int n_sub = (int)sc[{p}_SC_N_SUB], exact = sc[{p}_SC_EXACT] != 0;
  const int delay = sc[{p}_SC_DELAY] != 0, link_src = (int)sc[{p}_SC_LINK_SRC];
  {name}_b_noise g;
  int dead[{p}_LANES];
  int j, l, sub;
  long k;
  if (kind < 0 || kind >= {len(kinds)} || n_sub < 1 || !(T > 0) || n_periods < 0 || n_bins < 0
      || link_src < {p}_LINK_ENCODER || link_src > {p}_LINK_MOTOR
      || sc[{p}_SC_ESTIMATOR] != 0) /* no estimator in the lanes */
    return {p}_FAULT_SETTINGS;
  if (n_pieces < 1 || degree < {dims["L"]}) return {p}_FAULT_REFERENCE;
  g.has = 0;
  for (l = 0; l < W; ++l) {{
    g.s[l] = (uint64_t)seeds[l];
    g.spare[l] = 0;
    dead[l] = 0;
    done[l] = n_periods;
    fault[l] = {p}_FAULT_NONE;
    for (j = 0; j < {p}_NSTAT; ++j) stats[l * {p}_NSTAT + j] = 0;
    for (j = 0; j < {nx}; ++j) x_start[j * W + l] = x[j * W + l] = x0[l * {nx} + j];
    for (j = 0; j < {dims["NP"]}; ++j) prm[j * W + l] = prm_in[l * {dims["NP"]} + j];
    for (j = 0; j < {nxi}; ++j) xi[j * W + l] = 0;
  }}
  for (j = 0; j < n_bins * {n} * W; ++j) env[j] = 0;
  for (j = {name}_b_kind_chains[kind]; j < {name}_b_kind_chains[kind + 1]; ++j) {{
    int e;
    for (e = 0; e < {name}_b_chain_len[j]; ++e)
      for (l = 0; l < W; ++l)
        xi[({name}_b_chain_first[j] + e) * W + l] = xi0[{name}_b_chain_first[j] + e];
  }}
  {name}_bxdp_pre(prm, pre);
  for (k = 0; k <= n_periods; ++k) {{
    const casadi_real t = t0 + (casadi_real)k * T;
    {name}_b_desired_jet(n_pieces, degree, knots, table, t, ref_k);
    for (l = 0; l < W; ++l) {{
      if (dead[l]) continue;
      {name}_b_sample(x, ref_k, l, k, n_periods, n_bins, stats + l * {p}_NSTAT,
                      n_bins > 0 ? env + (long)l * n_bins * {n} : env);
      if (x_out)
        for (j = 0; j < {nx}; ++j)
          x_out[((long)l * (n_periods + 1) + k) * {nx} + j] = x[j * W + l];
    }}
    if (k == n_periods) break;
    for (j = 0; j < {dims["NREF"]}; ++j) ref[j] = ref_k[j];
    /* channel by channel over the lanes: every lane draws its values in the order of the
     * one-sample loop (q, theta, the torque sensors, then the velocities), all lanes in step */
    for (j = 0; j < {n}; ++j)
      if (!link_src || !{name}_b_is_elastic[j])
        {name}_b_sense(x + j * W, res_q[j], sc[{p}_SC_SD_Q], &g, y + j * W);
    for (j = 0; j < {ne}; ++j)
      {name}_b_sense(x + ({n} + j) * W, res_th[j], sc[{p}_SC_SD_THETA], &g, y + ({n} + j) * W);
    for (j = 0; j < {ne} && link_src; ++j) {{ /* the elastic joints' link positions */
      const int i = {name}_b_link_of[j];
      for (l = 0; l < W && link_src == {p}_LINK_TORQUE; ++l) {{
        const casadi_real k_p = {name}_b_stiffness[j] * prm[({stride} * i + {k_at}) * W + l];
        raw[l] = k_p * (x[({n} + j) * W + l] - x[i * W + l]) + tau_off[j];
      }}
      if (link_src == {p}_LINK_TORQUE)
        {name}_b_sense(raw, sc[{p}_SC_TAU_RES], sc[{p}_SC_TAU_SD], &g, raw);
      for (l = 0; l < W; ++l) {{
        casadi_real* tj = tau_j + j * W + l;
        if (link_src == {p}_LINK_TORQUE) {{
          *tj = (k == 0 || !(tau_alpha > 0)) ? raw[l] : *tj + tau_alpha * (raw[l] - *tj);
          y[i * W + l] = y[({n} + j) * W + l] - *tj / {name}_b_stiffness[j];
        }} else {{
          y[i * W + l] = y[({n} + j) * W + l];
        }}
      }}
    }}
    for (j = 0; j < {nv}; ++j) {{
      const casadi_real sd = j < {n} ? sc[{p}_SC_SD_QD] : sc[{p}_SC_SD_THETAD];
      const int v = ({nv} + j) * W;
      if (!(alpha > 0)) {{
        {name}_b_sense(x + v, 0, sd, &g, y + v);
        continue;
      }}
      for (l = 0; l < W; ++l) {{
        const int a = j * W + l;
        if (k == 0) vel[a] = x[v + l];
        else vel[a] += alpha * ((y[a] - prev[a]) / T - vel[a]);
        prev[a] = y[a];
        y[v + l] = vel[a];
      }}
    }}
    if (sc[{p}_SC_MIDPOINT] != 0) {{
      /* the torque of the middle of its hold (see <name>_sampled_ws) */
      const casadi_real ahead = ((casadi_real)delay + (casadi_real)0.5) * T;
      for (j = 0; j < {nx} * W; ++j) big_x[j] = y[j];
      for (j = 0; j < {nxi} * W; ++j) big_x[{nx} * W + j] = xi[j];
      for (j = 0; j < {nsm} * W; ++j) big_x_dot[j] = 0;
      if ({name}_b_predict(kind, big_x, ref, gains, big_x_dot, tau_c)) {{
        for (j = 0; j < {nsm} * W; ++j) big_x[j] += ahead * big_x_dot[j];
        {name}_b_desired_jet(n_pieces, degree, knots, table, t + ahead, ref);
        {name}_b_control(kind, big_x, big_x + {nx} * W, ref, gains, tau_c, xi_dot);
      }} else {{
        {name}_b_control(kind, y, xi, ref, gains, tau_c, xi_dot);
      }}
    }} else {{
      {name}_b_control(kind, y, xi, ref, gains, tau_c, xi_dot);
    }}
    if ({name}_b_kind_windup[kind]) /* conditional integration, as sampled_ws */
      for (j = 0; j < {n}; ++j)
        for (l = 0; l < W; ++l)
          if (tau_c[j * W + l] > lim[j] || tau_c[j * W + l] < -lim[j]) xi_dot[j * W + l] = 0;
    {name}_b_xi_step(kind, xi, xi_dot, T, exact);
    for (j = 0; j < {n}; ++j) {{
      for (l = 0; l < W; ++l) {{
        const int a = j * W + l;
        const casadi_real u = (delay && k > 0) ? tau_prev[a] : tau_c[a];
        tau_prev[a] = tau_c[a];
        tau_a[a] = u > lim[j] ? lim[j] : (u < -lim[j] ? -lim[j] : u);
      }}
    }}
    for (sub = 0; sub < n_sub; ++sub) {name}_b_rk4(x, tau_a, pre, T / n_sub, xs, k1, k2, k3, k4);
    for (l = 0; l < W; ++l) {{
      int bad = 0;
      if (dead[l]) continue;
      for (j = 0; j < {nx}; ++j) {{
        const casadi_real v = x[j * W + l];
        if (v * 0 != 0 || v != v) {{ bad = {p}_FAULT_NONFINITE; break; }}
        if (j < {nv} && !(fabs(v) <= {RANGE!r})) bad = {p}_FAULT_RANGE;
      }}
      if (bad) {{
        dead[l] = 1;
        done[l] = (int)k;
        fault[l] = bad;
        for (j = 0; j < {nx}; ++j) x[j * W + l] = x_start[j * W + l];
        for (j = 0; j < {nxi}; ++j) xi[j * W + l] = 0;
        for (j = 0; j < {nv}; ++j) vel[j * W + l] = 0;
        continue;
      }}
      for (j = 0; j < {n}; ++j) {{
        const casadi_real a = fabs(tau_a[j * W + l]);
        if (a > stats[l * {p}_NSTAT + {2 * n} + j]) stats[l * {p}_NSTAT + {2 * n} + j] = a;
        if (tau_out) tau_out[((long)l * n_periods + k) * {n} + j] = tau_a[j * W + l];
      }}
    }}
  }}
  return 0;
}}
"""
