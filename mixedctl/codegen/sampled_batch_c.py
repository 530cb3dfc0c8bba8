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
from .c_instances import instantiate, template
from .lanes_c import lane_log, lane_trig
from .sampled_c import Sensing, c_ints, chain_tables, loop_prelude, sensing_tables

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

    ``templates/sampled_loop.c``'s streams, one per lane; ``<name>_gauss`` is a lane loop with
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

/* SplitMix64 (templates/sampled_loop.c), the state of lane l in s[l] */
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
    """``<name>_sampled_batch``: tables and kind switches, then ``templates/sampled_batch.c``.

    It follows the lane functions, ``<name>_b_desired_jet`` and the ``<NAME>_LANES`` macro.
    """
    p = name.upper()
    n, ne, nx = dims["N"], dims["NE"], dims["NX"]
    nxi = dims["SAMPLED_NXI"]
    nsm = nx + nxi
    nv = n + ne
    # the work array, in lanes: name -> rows of W values, then the reference's two jets
    rows = {
        "x": nx,
        "x_start": nx,
        "xs": nx,
        "k1": nx,
        "k2": nx,
        "k3": nx,
        "k4": nx,
        "y": nx,
        "xi": nxi,
        "xi_dot": nxi,
        "tau_c": n,
        "tau_prev": n,
        "tau_a": n,
        "vel": nv,
        "prev": nv,
        "big_x": nsm,
        "big_x_dot": nsm,
        "prm": dims["NP"],
        "pre": max(1, n_pre),
        "tau_j": max(1, ne),
        "raw": 1,
    }
    offsets, offset = {}, 0
    for key, count in rows.items():
        offsets[f"MX_W_{key.upper()}"], offset = str(offset), offset + count
    offsets["MX_W_REF"] = str(offset)
    ctrl_cases = "\n".join(
        f"    case {i}: {k.controller}(a, b, r, g, tau, xi_dot); break;"
        for i, k in enumerate(kinds)
    )
    pred_cases = "\n".join(
        f"    case {i}: {k.predictor}(big_x, r, g, big_x_dot, tau); return 1;"
        for i, k in enumerate(kinds)
        if k.predictor is not None
    )
    prelude = (
        loop_prelude(name, dims, layout)
        | offsets
        | {
            "MX_LANES": f"{p}_LANES",
            "MX_SZ_W": f"{offset} * {p}_LANES + {2 * dims['NREF']}",
            "MX_NXI": str(nxi),
            "MX_NS": str(nsm),
            "MX_NKINDS": str(len(kinds)),
            "MX_NP": str(dims["NP"]),
            "MX_NSTAT": f"{p}_NSTAT",
            "MX_RANGE": repr(RANGE),
            "MX_P_STRIDE": str(sensing.p_stride),
            "MX_P_STIFFNESS": str(sensing.p_stiffness),
        }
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
""" + instantiate(prelude, template("sampled_batch.c"))
