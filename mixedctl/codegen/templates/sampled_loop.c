/* mixedctl: the sampled-data loop (one run), a template of codegen/sampled_c.py.
 *
 * Valid C99 once the generator's prelude has defined MX(symbol) (the robot's prefix), the
 * dimensions MX_N, MX_NE, MX_NX, MX_NPOS (= N + NE), MX_NE1 (max(1, NE)), MX_NXI (the
 * largest compensator), MX_NS (NX + MX_NXI), MX_NKINDS, MX_NREF, MX_L, MX_SZ_ARG, MX_SZ_RES,
 * MX_P_STRIDE and MX_P_STIFFNESS (where p scales a joint's stiffness), the settings' offsets
 * MX_SC_* in sc (sampled/layout.py), the fault codes MX_FAULT_* and link sources MX_LINK_*,
 * and the tables of the kinds (MX(kind_fn), MX(kind_pred), MX(kind_windup), MX(kind_chains),
 * MX(chain_first), MX(chain_len)) and of the elastic joints (MX(link_of), MX(is_elastic),
 * MX(stiffness)). The loop's steps per period are documented in codegen/sampled_c.py. */

typedef struct {
  uint64_t s;
  double spare;
  int has;
} MX(stream);

static uint64_t MX(mix)(uint64_t* s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/* Box-Muller: both values of a pair, the cosine's first */
static double MX(gauss)(MX(stream)* g) {
  double u1, u2, r;
  if (g->has) {
    g->has = 0;
    return g->spare;
  }
  u1 = ((double)(MX(mix)(&g->s) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  u2 = ((double)(MX(mix)(&g->s) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  r = sqrt(-2.0 * log(u1));
  g->spare = r * sin(6.283185307179586 * u2);
  g->has = 1;
  return r * cos(6.283185307179586 * u2);
}

/* quantize to res (0: exact), then add noise of deviation sd (0: none) */
static casadi_real MX(sense)(casadi_real v, casadi_real res, casadi_real sd, MX(stream)* g) {
  casadi_real y = res > 0 ? (casadi_real)floor(v / res + (casadi_real)0.5) * res : v;
  return sd > 0 ? y + sd * (casadi_real)MX(gauss)(g) : y;
}

static void MX(plant_rk4)(casadi_real* x, const casadi_real* tau, const casadi_real* prm,
                          casadi_real h, casadi_int* iw, casadi_real* w) {
  casadi_real k1[MX_NX], k2[MX_NX], k3[MX_NX], k4[MX_NX], xs[MX_NX];
  const casadi_real* arg[MX_SZ_ARG];
  casadi_real* res[MX_SZ_RES];
  int j;
  arg[1] = tau;
  arg[2] = prm;
  arg[0] = x;
  res[0] = k1;
  MX(x_dot_p)(arg, res, iw, w, 0);
  for (j = 0; j < MX_NX; ++j) xs[j] = x[j] + h / 2 * k1[j];
  arg[0] = xs;
  res[0] = k2;
  MX(x_dot_p)(arg, res, iw, w, 0);
  for (j = 0; j < MX_NX; ++j) xs[j] = x[j] + h / 2 * k2[j];
  res[0] = k3;
  MX(x_dot_p)(arg, res, iw, w, 0);
  for (j = 0; j < MX_NX; ++j) xs[j] = x[j] + h * k3[j];
  res[0] = k4;
  MX(x_dot_p)(arg, res, iw, w, 0);
  for (j = 0; j < MX_NX; ++j) x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}

/* One controller period of the compensator (control/discrete.py). */
static void MX(xi_step)(int kind, casadi_real* xi, const casadi_real* xi_dot, casadi_real T,
                        int exact, casadi_real* tmp) {
  int c, j, m;
  for (c = MX(kind_chains)[kind]; c < MX(kind_chains)[kind + 1]; ++c) {
    int s = MX(chain_first)[c], len = MX(chain_len)[c];
    casadi_real top = xi_dot[s + len - 1];
    for (j = 0; j < len; ++j) {
      casadi_real acc = 0, power = 1;
      if (!exact) {
        tmp[j] = xi[s + j] + T * xi_dot[s + j];
        continue;
      }
      for (m = 0; m < len - j; ++m) {
        acc += xi[s + j + m] * power;
        power *= T / (m + 1);
      }
      tmp[j] = acc + top * power;
    }
    for (j = 0; j < len; ++j) xi[s + j] = tmp[j];
  }
}

/* The compensator update of the exact controller over one period T: exact != 0 for the
   exact polynomial update of its chains (top inputs held), 0 for Euler. In place. */
CASADI_SYMBOL_EXPORT void MX(xi_update)(casadi_real* xi, const casadi_real* xi_dot,
                                        casadi_real T, int exact) {
  casadi_real tmp[MX_NXI];
  MX(xi_step)(0, xi, xi_dot, T, exact, tmp);
}

CASADI_SYMBOL_EXPORT void MX(estimator_step)(casadi_real* x_hat, const casadi_real* y,
                                             const casadi_real* tau, const casadi_real* L,
                                             const casadi_real* p_est, casadi_real T,
                                             int n_sub, casadi_int* iw, casadi_real* w) {
  casadi_real innov[MX_NPOS];
  int i, j, sub;
  for (sub = 0; sub < n_sub; ++sub) MX(plant_rk4)(x_hat, tau, p_est, T / n_sub, iw, w);
  for (j = 0; j < MX_NPOS; ++j) innov[j] = y[j] - x_hat[j];
  for (i = 0; i < MX_NX; ++i) {
    casadi_real acc = 0;
    for (j = 0; j < MX_NPOS; ++j) acc += L[i * MX_NPOS + j] * innov[j];
    x_hat[i] += acc;
  }
}

CASADI_SYMBOL_EXPORT int MX(sampled_ws)(int kind, const casadi_real* x0, const casadi_real* xi0,
                                        const casadi_real* prm, const casadi_real* sc,
                                        unsigned long long seed, int n_pieces, int degree,
                                        const casadi_real* knots, const casadi_real* table,
                                        const casadi_real* gains, casadi_real t0, int n_periods,
                                        casadi_real* x_out, casadi_real* tau_out,
                                        casadi_real* read_out, int* fault, casadi_int* iw,
                                        casadi_real* w) {
  casadi_real y[MX_NX], ref[MX_NREF], xi[MX_NXI], xi_dot[MX_NXI], tmp[MX_NXI];
  casadi_real tau_c[MX_N], tau_prev[MX_N], tau_a[MX_N];
  casadi_real vel[MX_NPOS] = {0}, prev[MX_NPOS] = {0}; /* set before use: for -O3's warning */
  casadi_real tau_j[MX_NE1], raw_j[MX_NE1], x_hat[MX_NX];
  casadi_real big_x[MX_NS], big_x_dot[MX_NS];
  const casadi_real* res_q = sc + MX_SC_RES_Q;
  const casadi_real* res_th = sc + MX_SC_RES_THETA;
  const casadi_real* lim = sc + MX_SC_TAU_LIMIT;
  const casadi_real* tau_off = sc + MX_SC_TAU_OFFSET;
  const casadi_real* gain = sc + MX_SC_GAIN;
  const casadi_real* p_est = sc + MX_SC_P_EST;
  const int estimate = sc[MX_SC_ESTIMATOR] != 0;
  const casadi_real T = sc[MX_SC_T], alpha = sc[MX_SC_ALPHA], tau_alpha = sc[MX_SC_TAU_ALPHA];
  const int n_sub = (int)sc[MX_SC_N_SUB], exact = sc[MX_SC_EXACT] != 0;
  const int delay = sc[MX_SC_DELAY] != 0, link_src = (int)sc[MX_SC_LINK_SRC];
  const casadi_real* arg[MX_SZ_ARG];
  casadi_real* res[MX_SZ_RES];
  MX(stream) s;
  int j, k, sub;
  s.s = (uint64_t)seed;
  s.spare = 0;
  s.has = 0;
  fault[0] = MX_FAULT_NONE;
  fault[1] = -1;
  if (kind < 0 || kind >= MX_NKINDS || n_sub < 1 || !(T > 0) || link_src < MX_LINK_ENCODER ||
      link_src > MX_LINK_MOTOR) {
    fault[0] = MX_FAULT_SETTINGS;
    return 0;
  }
  if (n_pieces < 1 || degree < MX_L) {
    fault[0] = MX_FAULT_REFERENCE;
    return 0;
  }
  for (j = 0; j < MX_NX; ++j) x_out[j] = x0[j];
  for (j = 0; j < MX_NXI; ++j) xi[j] = 0;
  for (j = 0; j < MX_N; ++j) tau_prev[j] = 0; /* read only from k = 1 on; gcc -O3 cannot see it */
  for (j = 0; j < MX_NE1; ++j) tau_j[j] = raw_j[j] = 0; /* the same (the torque sensors) */
  for (j = 0; j < MX_NX; ++j) x_hat[j] = 0;
  for (j = 0; j < MX_N; ++j) tau_a[j] = 0; /* the estimator reads the last period's */
  for (j = MX(kind_chains)[kind]; j < MX(kind_chains)[kind + 1]; ++j) {
    int e;
    for (e = 0; e < MX(chain_len)[j]; ++e)
      xi[MX(chain_first)[j] + e] = xi0[MX(chain_first)[j] + e];
  }
  for (k = 0; k < n_periods; ++k) {
    casadi_real* x = x_out + (long)k * MX_NX;
    casadi_real t = t0 + (casadi_real)k * T;
    for (j = 0; j < MX_N; ++j)
      if (!link_src || !MX(is_elastic)[j]) y[j] = MX(sense)(x[j], res_q[j], sc[MX_SC_SD_Q], &s);
    for (j = 0; j < MX_NE; ++j)
      y[MX_N + j] = MX(sense)(x[MX_N + j], res_th[j], sc[MX_SC_SD_THETA], &s);
    for (j = 0; j < MX_NE && link_src; ++j) { /* the elastic joints' link positions */
      int i = MX(link_of)[j];
      if (link_src == MX_LINK_TORQUE) {
        casadi_real k_p = MX(stiffness)[j] * prm[i * MX_P_STRIDE + MX_P_STIFFNESS];
        casadi_real raw = MX(sense)(k_p * (x[MX_N + j] - x[i]) + tau_off[j], sc[MX_SC_TAU_RES],
                                    sc[MX_SC_TAU_SD], &s);
        raw_j[j] = raw;
        tau_j[j] = (k == 0 || !(tau_alpha > 0)) ? raw : tau_j[j] + tau_alpha * (raw - tau_j[j]);
        y[i] = y[MX_N + j] - tau_j[j] / MX(stiffness)[j];
      } else {
        y[i] = y[MX_N + j];
      }
    }
    if (read_out) { /* the log: what the sensors read, before any filter or estimator */
      casadi_real* row = read_out + (long)k * MX_NREAD;
      for (j = 0; j < MX_N; ++j)
        if (!link_src || !MX(is_elastic)[j]) row[MX_READ_Q + j] = y[j];
      for (j = 0; j < MX_NE; ++j) row[MX_READ_THETA + j] = y[MX_N + j];
      for (j = 0; j < MX_NE && link_src == MX_LINK_TORQUE; ++j) row[MX_READ_TAU_J + j] = raw_j[j];
    }
    if (estimate) { /* the Kalman filter's state in place of the measured one */
      if (k == 0) {
        for (j = 0; j < MX_NPOS; ++j) x_hat[j] = y[j];
        for (j = MX_NPOS; j < MX_NX; ++j) x_hat[j] = 0;
      } else {
        MX(estimator_step)(x_hat, y, tau_a, gain, p_est, T, n_sub, iw, w);
      }
      for (j = 0; j < MX_NX; ++j) y[j] = x_hat[j];
    }
    for (j = 0; j < MX_NPOS && !estimate; ++j) {
      casadi_real sd = j < MX_N ? sc[MX_SC_SD_QD] : sc[MX_SC_SD_THETAD];
      if (alpha > 0) {
        if (k == 0)
          vel[j] = x[MX_NPOS + j];
        else
          vel[j] += alpha * ((y[j] - prev[j]) / T - vel[j]);
        prev[j] = y[j];
        y[MX_NPOS + j] = vel[j];
      } else {
        y[MX_NPOS + j] = MX(sense)(x[MX_NPOS + j], 0, sd, &s);
      }
    }
    MX(desired_jet)(n_pieces, degree, knots, table, t, ref);
    arg[0] = y;
    arg[1] = xi;
    if (sc[MX_SC_MIDPOINT] != 0 && MX(kind_pred)[kind]) {
      /* the torque of the middle of its hold: state and reference (delay + 1/2) T ahead,
         predicted with the controller's own closed loop */
      casadi_real ahead = ((casadi_real)delay + (casadi_real)0.5) * T;
      for (j = 0; j < MX_NX; ++j) big_x[j] = y[j];
      for (j = 0; j < MX_NXI; ++j) big_x[MX_NX + j] = xi[j];
      for (j = 0; j < MX_NS; ++j) big_x_dot[j] = 0;
      arg[0] = big_x;
      arg[1] = ref;
      arg[2] = gains;
      res[0] = big_x_dot;
      res[1] = tau_c;
      if (MX(kind_pred)[kind](arg, res, iw, w, 0)) {
        fault[0] = MX_FAULT_NONFINITE;
        return k;
      }
      for (j = 0; j < MX_NS; ++j) big_x[j] += ahead * big_x_dot[j];
      MX(desired_jet)(n_pieces, degree, knots, table, t + ahead, ref);
      arg[0] = big_x;
      arg[1] = big_x + MX_NX;
    }
    arg[2] = ref;
    arg[3] = gains;
    res[0] = tau_c;
    res[1] = xi_dot;
    if (MX(kind_fn)[kind](arg, res, iw, w, 0)) {
      fault[0] = MX_FAULT_NONFINITE;
      return k;
    }
    if (MX(kind_windup)[kind]) /* conditional integration: a saturated joint's integral holds */
      for (j = 0; j < MX_N; ++j)
        if (tau_c[j] > lim[j] || tau_c[j] < -lim[j]) xi_dot[j] = 0;
    MX(xi_step)(kind, xi, xi_dot, T, exact, tmp);
    for (j = 0; j < MX_N; ++j) {
      casadi_real u = (delay && k > 0) ? tau_prev[j] : tau_c[j];
      tau_prev[j] = tau_c[j];
      tau_a[j] = u > lim[j] ? lim[j] : (u < -lim[j] ? -lim[j] : u);
      tau_out[(long)k * MX_N + j] = tau_a[j];
    }
    for (j = 0; j < MX_NX; ++j) x[MX_NX + j] = x[j];
    for (sub = 0; sub < n_sub; ++sub) MX(plant_rk4)(x + MX_NX, tau_a, prm, T / n_sub, iw, w);
    for (j = 0; j < MX_NX; ++j) {
      if (x[MX_NX + j] * 0 != 0 || x[MX_NX + j] != x[MX_NX + j]) {
        fault[0] = MX_FAULT_NONFINITE;
        fault[1] = j;
        return k;
      }
    }
  }
  return n_periods;
}
