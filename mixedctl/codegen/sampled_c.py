"""Hand-written C99 of the sampled-data loop.

Plant, sampling, measurement model, controller, compensator update and saturation in one call.

Per controller period ``T`` (``k = 0 .. n_periods - 1``, ``t = t0 + k T``):

1. measure the true plant state ``x``: positions quantized to the encoder resolution
   (``floor(x / res + 1/2) res``, ``res = 0``: exact) plus Gaussian noise; an elastic joint's
   link position from its link encoder, or (``link_src`` 1) ``theta - tau_J / K`` from its
   joint torque sensor (``tau_J = K_p (theta - q) + offset`` of the plant's stiffness ``K_p``,
   quantized, noisy, through a first-order low-pass ``tau_alpha``; ``K`` the model's), or
   (``link_src`` 2) ``theta`` itself; velocities measured
   (true plus noise) or estimated (``alpha > 0``): ``v += alpha ((y - y_prev) / T - v)``,
   started from the true velocity; or (``estimator``) the whole state from the Kalman filter
   ``<name>_estimator_step`` (the model's RK4 prediction with the torque applied over the last
   period, corrected by ``L`` with the measured positions), started from the first
   measured positions at rest;
2. the reference jet at ``t`` and the chosen controller (exact, reduced, rigid, PD, inverse
   or passivity); with ``midpoint`` (exact, reduced and inverse) the controller is evaluated
   at the state and reference predicted ``(delay + 1/2) T`` ahead by one Euler step of its
   own closed loop, so that the held torque is the one of the middle of its hold (the plain
   hold's ``O(T)`` error, large because the linearizing torque is amplified by the
   high-order decoupling gain, becomes ``O(T^2)``);
3. the compensator over the period: the exact polynomial update of its chains with the top
   inputs held, or Euler (``control/discrete.py``, same operations in the same order);
4. the torque applied over the period: this sample's (or, with one sample of delay, the
   previous sample's; the first period applies its own), saturated;
5. the plant: ``n_sub`` RK4 steps of ``T / n_sub`` of ``x_dot_p(x, tau, p)``.

Noise comes from a SplitMix64 stream seeded by ``seed`` (Box-Muller pairs, cosine then sine),
so runs are deterministic; ``sim/sampled.py`` mirrors it in Python.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

__all__ = [
    "SC",
    "SampledKind",
    "Sensing",
    "c_ints",
    "chain_tables",
    "noise_source",
    "sampled_declarations",
    "sampled_header",
    "sampled_source",
    "sensing_tables",
]

# layout of the scenario numbers ``sc`` (see sim/sampled.py), then res_q[N], res_theta[NE],
# tau_limit[N], tau_offset[NE], the estimator's gain L[NX][N + NE] and model parameters
# p_est[NP]; link_src: 0 link encoders, 1 torque sensors, 2 motor only; estimator: 0 the
# measured positions and velocity estimate, 1 the Kalman filter (control/estimator.py)
SC = ("T", "n_sub", "exact", "delay", "alpha", "sd_q", "sd_theta", "sd_qd", "sd_thetad",
      "midpoint", "link_src", "tau_res", "tau_sd", "tau_alpha", "estimator")  # fmt: skip


@dataclass(frozen=True)
class SampledKind:
    """One selectable controller of the sampled loop.

    Attributes:
        function: the C symbol of its CasADi function ``(x, xi, ref, gains) -> (tau, xi_dot)``.
        xi_dim: compensator dimension.
        chains: ``(first index, length)`` of its integrator chains.
        predictor: the C symbol of its closed loop ``(X, ref, gains) -> (X_dot, tau)``
            (midpoint hold), or ``None``.
        windup: its ``xi[j]`` integrates joint ``j``'s error: held while torque ``j``
            saturates.
    """

    function: str
    xi_dim: int
    chains: tuple[tuple[int, int], ...]
    predictor: str | None = None
    windup: bool = False


def c_ints(values: Sequence[int]) -> str:
    """A C initializer of ints (``{0}`` for none: C99 has no empty initializer)."""
    return "{" + ", ".join(str(v) for v in values) + "}" if values else "{0}"


def chain_tables(prefix: str, chains: Sequence[tuple[tuple[int, int], ...]]) -> str:
    """The integrator chains of each kind, in kind order, as C tables.

    ``<prefix>_kind_chains`` (offsets of each kind's chains), ``<prefix>_chain_first`` and
    ``<prefix>_chain_len``.
    """
    first = [c[0] for k in chains for c in k]
    length = [c[1] for k in chains for c in k]
    offsets = [0]
    for k in chains:
        offsets.append(offsets[-1] + len(k))
    return (f"static const int {prefix}_kind_chains[{len(chains) + 1}] = {c_ints(offsets)};\n"
            f"static const int {prefix}_chain_first[] = {c_ints(first)};\n"
            f"static const int {prefix}_chain_len[] = {c_ints(length)};\n")  # fmt: skip


def noise_source(name: str) -> str:
    """C of the one-sample loop's measurement noise, with names ``<name>_...``.

    ``_stream`` (SplitMix64 state and the spare value of a Box-Muller pair), ``_gauss`` and
    ``_sense`` (quantize, add noise). ``sim/sampled.py`` mirrors it; the batched loop draws the
    same streams for all its lanes at once (``sampled_batch_c._lane_noise``).
    """
    return f"""typedef struct {{ uint64_t s; double spare; int has; }} {name}_stream;

static uint64_t {name}_mix(uint64_t* s) {{
  uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}}

/* Box-Muller: both values of a pair, the cosine's first */
static double {name}_gauss({name}_stream* g) {{
  double u1, u2, r;
  if (g->has) {{ g->has = 0; return g->spare; }}
  u1 = ((double)({name}_mix(&g->s) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  u2 = ((double)({name}_mix(&g->s) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  r = sqrt(-2.0 * log(u1));
  g->spare = r * sin(6.283185307179586 * u2);
  g->has = 1;
  return r * cos(6.283185307179586 * u2);
}}

static casadi_real {name}_sense(casadi_real v, casadi_real res, casadi_real sd, {name}_stream* g) {{
  casadi_real y = res > 0 ? (casadi_real)floor(v / res + (casadi_real)0.5) * res : v;
  return sd > 0 ? y + sd * (casadi_real){name}_gauss(g) : y;
}}
"""


def sampled_declarations(kinds: Sequence[SampledKind], name: str) -> str:
    """Declarations the hot part needs: the plant with parameters and every controller."""
    functions = [f"{name}_x_dot_p", *(k.function for k in kinds)]
    functions += [k.predictor for k in kinds if k.predictor is not None]
    return "".join(
        f"int {f}(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,\n"
        "    int mem);\n"
        for f in dict.fromkeys(functions)
    )


def sampled_header(name: str, dims: dict[str, int]) -> str:
    """Header block: macros and the declarations of the sampled loop and the xi update."""
    p = name.upper()
    return f"""
/* ----- sampled-data loop (mixedctl simulate --scenario; see manifest.json "sampled") -----
 * p [{p}_NP]: plant parameters (manifest "parameters"); sc [{p}_NSC]: T, n_sub, exact,
 * delay, alpha, sd_q, sd_theta, sd_qd, sd_thetad, midpoint, link_src, tau_res, tau_sd,
 * tau_alpha, estimator, res_q[N], res_theta[NE], tau_limit[N], tau_offset[NE],
 * L[NX][N + NE] (row-major), p_est[NP].
 * kind: 0 exact, 1 reduced, 2 rigid, 3 pd, 4 inverse, 5 passivity (manifest "kinds": jet
 * order L, xi size, gains).
 * x_out [(n_periods+1) * {p}_NX] true plant states at the samples, tau_out
 * [n_periods * {p}_N] applied torques. fault: 1 non-finite, 3 bad reference, 5 bad
 * settings. Returns the completed periods. Scratch: iw, w of the manifest's sampled work. */
#define {p}_NP {dims["NP"]}
#define {p}_NSC {dims["NSC"]}
#define {p}_SC_HEAD {len(SC)} /* sc: where res_q[N] starts, after the named settings */
#define {p}_SAMPLED_NXI {dims["SAMPLED_NXI"]}
int {name}_sampled_ws(int kind, const casadi_real* x0, const casadi_real* xi0,
    const casadi_real* p, const casadi_real* sc, unsigned long long seed, int n_pieces,
    int degree, const casadi_real* knots, const casadi_real* table,
    const casadi_real* gains, casadi_real t0, int n_periods, casadi_real* x_out,
    casadi_real* tau_out, int* fault, casadi_int* iw, casadi_real* w);

/* The exact controller's compensator over one controller period T, in place: the exact
 * polynomial update of its integrator chains with the top inputs held (exact != 0), or
 * Euler (exact = 0). xi_dot is the controller's output at the start of the period. */
void {name}_xi_update(casadi_real* xi, const casadi_real* xi_dot, casadi_real T, int exact);

/* The state estimator's step (control/estimator.py), in place: x_hat [{p}_NX] is predicted
 * over T with the torque tau [{p}_N] applied over it (n_sub RK4 steps of x_dot_p with the
 * model's parameters p_est [{p}_NP]), then corrected with the measured positions
 * y [{p}_N + {p}_NE] through the gain L [{p}_NX][{p}_N + {p}_NE] (row-major).
 * Scratch: iw, w of the manifest's sampled work. */
void {name}_estimator_step(casadi_real* x_hat, const casadi_real* y, const casadi_real* tau,
    const casadi_real* L, const casadi_real* p_est, casadi_real T, int n_sub, casadi_int* iw,
    casadi_real* w);
"""


@dataclass(frozen=True)
class Sensing:
    """What the loop's torque sensors need of the robot.

    Attributes:
        elastic: the joint index of every elastic joint (joint order).
        stiffness: the model's ``K`` of each [N m/rad or N/m].
        p_stride: entries of ``p`` per joint; p_stiffness: the stiffness factor's offset.
    """

    elastic: tuple[int, ...]
    stiffness: tuple[float, ...]
    p_stride: int
    p_stiffness: int


def sensing_tables(name: str, n: int, sensing: Sensing) -> str:
    """C tables of the elastic joints for the torque sensors."""
    stiff = ", ".join(repr(float(v)) for v in sensing.stiffness) or "1.0"
    is_el = [1 if i in sensing.elastic else 0 for i in range(n)]
    return (f"static const int {name}_link_of[] = {c_ints(sensing.elastic)};\n"
            f"static const int {name}_is_elastic[] = {c_ints(is_el)};\n"
            f"static const casadi_real {name}_stiffness[] = {{{stiff}}};\n")  # fmt: skip


def sampled_source(
    name: str,
    dims: dict[str, int],
    kinds: Sequence[SampledKind],
    work: dict[str, int],
    sensing: Sensing,
) -> str:
    """``<name>_sampled_ws`` and its helpers (after ``<name>_desired_jet`` in the same part)."""
    p = name.upper()
    n, ne, nx = dims["N"], dims["NE"], dims["NX"]
    stride, k_at = sensing.p_stride, sensing.p_stiffness
    nxi_max = max(1, *(k.xi_dim for k in kinds))
    table = ", ".join(k.function for k in kinds)
    predictors = ", ".join(k.predictor or "0" for k in kinds)
    ns_max = nx + nxi_max
    return f"""
/* ===================== mixedctl: {name} sampled-data loop ===================== */
#include <stdint.h>
#define {p}_NKINDS {len(kinds)}
/* arg and res arrays large enough for every function the loop calls */
#define {p}_SAMPLED_SZ_ARG {max(4, work["sz_arg"])}
#define {p}_SAMPLED_SZ_RES {max(2, work["sz_res"])}

typedef int (*{name}_fn)(const casadi_real** arg, casadi_real** res, casadi_int* iw,
    casadi_real* w, int mem);
static const {name}_fn {name}_kind_fn[{len(kinds)}] = {{{table}}};
static const {name}_fn {name}_kind_pred[{len(kinds)}] = {{{predictors}}};
static const int {name}_kind_windup[{len(kinds)}] = {c_ints([int(k.windup) for k in kinds])};
{chain_tables(name, [k.chains for k in kinds])}
{sensing_tables(name, n, sensing)}
{noise_source(name)}
static void {name}_plant_rk4(casadi_real* x, const casadi_real* tau, const casadi_real* prm,
    casadi_real h, casadi_int* iw, casadi_real* w) {{
  casadi_real k1[{nx}], k2[{nx}], k3[{nx}], k4[{nx}], xs[{nx}];
  const casadi_real* arg[{p}_SAMPLED_SZ_ARG];
  casadi_real* res[{p}_SAMPLED_SZ_RES];
  int j;
  arg[1] = tau;
  arg[2] = prm;
  arg[0] = x; res[0] = k1; {name}_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < {nx}; ++j) xs[j] = x[j] + h / 2 * k1[j];
  arg[0] = xs; res[0] = k2; {name}_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < {nx}; ++j) xs[j] = x[j] + h / 2 * k2[j];
  res[0] = k3; {name}_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < {nx}; ++j) xs[j] = x[j] + h * k3[j];
  res[0] = k4; {name}_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < {nx}; ++j) x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}}

/* One controller period of the compensator (control/discrete.py). */
static void {name}_xi_step(int kind, casadi_real* xi, const casadi_real* xi_dot, casadi_real T,
    int exact, casadi_real* tmp) {{
  int c, j, m;
  for (c = {name}_kind_chains[kind]; c < {name}_kind_chains[kind + 1]; ++c) {{
    int s = {name}_chain_first[c], len = {name}_chain_len[c];
    casadi_real top = xi_dot[s + len - 1];
    for (j = 0; j < len; ++j) {{
      casadi_real acc = 0, power = 1;
      if (!exact) {{ tmp[j] = xi[s + j] + T * xi_dot[s + j]; continue; }}
      for (m = 0; m < len - j; ++m) {{
        acc += xi[s + j + m] * power;
        power *= T / (m + 1);
      }}
      tmp[j] = acc + top * power;
    }}
    for (j = 0; j < len; ++j) xi[s + j] = tmp[j];
  }}
}}

/* The compensator update of the exact controller over one period T: exact != 0 for the
   exact polynomial update of its chains (top inputs held), 0 for Euler. In place. */
CASADI_SYMBOL_EXPORT void {name}_xi_update(casadi_real* xi, const casadi_real* xi_dot,
    casadi_real T, int exact) {{
  casadi_real tmp[{nxi_max}];
  {name}_xi_step(0, xi, xi_dot, T, exact, tmp);
}}

CASADI_SYMBOL_EXPORT void {name}_estimator_step(casadi_real* x_hat, const casadi_real* y,
    const casadi_real* tau, const casadi_real* L, const casadi_real* p_est, casadi_real T,
    int n_sub, casadi_int* iw, casadi_real* w) {{
  casadi_real innov[{n + ne}];
  int i, j, sub;
  for (sub = 0; sub < n_sub; ++sub) {name}_plant_rk4(x_hat, tau, p_est, T / n_sub, iw, w);
  for (j = 0; j < {n + ne}; ++j) innov[j] = y[j] - x_hat[j];
  for (i = 0; i < {nx}; ++i) {{
    casadi_real acc = 0;
    for (j = 0; j < {n + ne}; ++j) acc += L[i * {n + ne} + j] * innov[j];
    x_hat[i] += acc;
  }}
}}

CASADI_SYMBOL_EXPORT int {name}_sampled_ws(int kind, const casadi_real* x0,
    const casadi_real* xi0, const casadi_real* prm, const casadi_real* sc,
    unsigned long long seed, int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, const casadi_real* gains, casadi_real t0, int n_periods,
    casadi_real* x_out, casadi_real* tau_out, int* fault, casadi_int* iw, casadi_real* w) {{
  casadi_real y[{nx}], ref[{p}_NREF], xi[{nxi_max}], xi_dot[{nxi_max}], tmp[{nxi_max}];
  casadi_real tau_c[{n}], tau_prev[{n}], tau_a[{n}];
  casadi_real vel[{n + ne}] = {{0}}, prev[{n + ne}] = {{0}}; /* set before use: for -O3's warning */
  casadi_real tau_j[{max(1, ne)}], x_hat[{nx}];
  casadi_real big_x[{ns_max}], big_x_dot[{ns_max}];
  const casadi_real* res_q = sc + {len(SC)};
  const casadi_real* res_th = res_q + {n};
  const casadi_real* lim = res_th + {ne};
  const casadi_real* tau_off = lim + {n};
  const casadi_real* gain = tau_off + {ne};
  const casadi_real* p_est = gain + {nx * (n + ne)};
  const int estimate = sc[14] != 0;
  const casadi_real T = sc[0], alpha = sc[4], tau_alpha = sc[13];
  const int n_sub = (int)sc[1], exact = sc[2] != 0, delay = sc[3] != 0, link_src = (int)sc[10];
  const casadi_real* arg[{p}_SAMPLED_SZ_ARG];
  casadi_real* res[{p}_SAMPLED_SZ_RES];
  {name}_stream s;
  int j, k, sub;
  s.s = (uint64_t)seed;
  s.spare = 0;
  s.has = 0;
  fault[0] = 0;
  fault[1] = -1;
  if (kind < 0 || kind >= {p}_NKINDS || n_sub < 1 || !(T > 0) || link_src < 0 || link_src > 2) {{
    fault[0] = 5;
    return 0;
  }}
  if (n_pieces < 1 || degree < {p}_L) {{ fault[0] = 3; return 0; }}
  for (j = 0; j < {nx}; ++j) x_out[j] = x0[j];
  for (j = 0; j < {nxi_max}; ++j) xi[j] = 0;
  for (j = 0; j < {n}; ++j) tau_prev[j] = 0; /* read only from k = 1 on; gcc -O3 cannot see it */
  for (j = 0; j < {max(1, ne)}; ++j) tau_j[j] = 0; /* the same (the torque sensors' filter) */
  for (j = 0; j < {nx}; ++j) x_hat[j] = 0;
  for (j = 0; j < {n}; ++j) tau_a[j] = 0; /* the estimator reads the last period's */
  for (j = {name}_kind_chains[kind]; j < {name}_kind_chains[kind + 1]; ++j) {{
    int e;
    for (e = 0; e < {name}_chain_len[j]; ++e)
      xi[{name}_chain_first[j] + e] = xi0[{name}_chain_first[j] + e];
  }}
  for (k = 0; k < n_periods; ++k) {{
    casadi_real* x = x_out + (long)k * {nx};
    casadi_real t = t0 + (casadi_real)k * T;
    for (j = 0; j < {n}; ++j)
      if (!link_src || !{name}_is_elastic[j]) y[j] = {name}_sense(x[j], res_q[j], sc[5], &s);
    for (j = 0; j < {ne}; ++j) y[{n} + j] = {name}_sense(x[{n} + j], res_th[j], sc[6], &s);
    for (j = 0; j < {ne} && link_src; ++j) {{ /* the elastic joints' link positions */
      int i = {name}_link_of[j];
      if (link_src == 1) {{
        casadi_real k_p = {name}_stiffness[j] * prm[i * {stride} + {k_at}];
        casadi_real raw = {name}_sense(k_p * (x[{n} + j] - x[i]) + tau_off[j], sc[11], sc[12], &s);
        tau_j[j] = (k == 0 || !(tau_alpha > 0)) ? raw : tau_j[j] + tau_alpha * (raw - tau_j[j]);
        y[i] = y[{n} + j] - tau_j[j] / {name}_stiffness[j];
      }} else {{
        y[i] = y[{n} + j];
      }}
    }}
    if (estimate) {{ /* the Kalman filter's state in place of the measured one */
      if (k == 0) {{
        for (j = 0; j < {n + ne}; ++j) x_hat[j] = y[j];
        for (j = {n + ne}; j < {nx}; ++j) x_hat[j] = 0;
      }} else {{
        {name}_estimator_step(x_hat, y, tau_a, gain, p_est, T, n_sub, iw, w);
      }}
      for (j = 0; j < {nx}; ++j) y[j] = x_hat[j];
    }}
    for (j = 0; j < {n + ne} && !estimate; ++j) {{
      casadi_real sd = j < {n} ? sc[7] : sc[8];
      if (alpha > 0) {{
        if (k == 0) vel[j] = x[{n + ne} + j];
        else vel[j] += alpha * ((y[j] - prev[j]) / T - vel[j]);
        prev[j] = y[j];
        y[{n + ne} + j] = vel[j];
      }} else {{
        y[{n + ne} + j] = {name}_sense(x[{n + ne} + j], 0, sd, &s);
      }}
    }}
    {name}_desired_jet(n_pieces, degree, knots, table, t, ref);
    arg[0] = y;
    arg[1] = xi;
    if (sc[9] != 0 && {name}_kind_pred[kind]) {{
      /* the torque of the middle of its hold: state and reference (delay + 1/2) T ahead,
         predicted with the controller's own closed loop */
      casadi_real ahead = ((casadi_real)delay + (casadi_real)0.5) * T;
      for (j = 0; j < {nx}; ++j) big_x[j] = y[j];
      for (j = 0; j < {nxi_max}; ++j) big_x[{nx} + j] = xi[j];
      for (j = 0; j < {ns_max}; ++j) big_x_dot[j] = 0;
      arg[0] = big_x;
      arg[1] = ref;
      arg[2] = gains;
      res[0] = big_x_dot;
      res[1] = tau_c;
      if ({name}_kind_pred[kind](arg, res, iw, w, 0)) {{ fault[0] = 1; return k; }}
      for (j = 0; j < {ns_max}; ++j) big_x[j] += ahead * big_x_dot[j];
      {name}_desired_jet(n_pieces, degree, knots, table, t + ahead, ref);
      arg[0] = big_x;
      arg[1] = big_x + {nx};
    }}
    arg[2] = ref;
    arg[3] = gains;
    res[0] = tau_c;
    res[1] = xi_dot;
    if ({name}_kind_fn[kind](arg, res, iw, w, 0)) {{ fault[0] = 1; return k; }}
    if ({name}_kind_windup[kind]) /* conditional integration: a saturated joint's integral holds */
      for (j = 0; j < {n}; ++j)
        if (tau_c[j] > lim[j] || tau_c[j] < -lim[j]) xi_dot[j] = 0;
    {name}_xi_step(kind, xi, xi_dot, T, exact, tmp);
    for (j = 0; j < {n}; ++j) {{
      casadi_real u = (delay && k > 0) ? tau_prev[j] : tau_c[j];
      tau_prev[j] = tau_c[j];
      tau_a[j] = u > lim[j] ? lim[j] : (u < -lim[j] ? -lim[j] : u);
      tau_out[(long)k * {n} + j] = tau_a[j];
    }}
    for (j = 0; j < {nx}; ++j) x[{nx} + j] = x[j];
    for (sub = 0; sub < n_sub; ++sub)
      {name}_plant_rk4(x + {nx}, tau_a, prm, T / n_sub, iw, w);
    for (j = 0; j < {nx}; ++j) {{
      if (x[{nx} + j] * 0 != 0 || x[{nx} + j] != x[{nx} + j]) {{
        fault[0] = 1; fault[1] = j; return k;
      }}
    }}
  }}
  return n_periods;
}}
"""
