/* mixedctl: the batched sampled-data loop (MX_LANES samples per call), a template of
 * codegen/sampled_batch_c.py.
 *
 * Valid C99 after the generator's prelude: the macros of sampled_loop.c (MX(symbol), the
 * dimensions, MX_SC_*, MX_FAULT_*, MX_LINK_*), MX_LANES (the robot's <P>_LANES), MX_NP,
 * MX_RANGE (the lane sine's exact range), MX_W_<ROW> (each lane-minor work row's offset in
 * w, in rows of MX_LANES values) and MX_SZ_W (w's size); the tables MX(b_kind_chains),
 * MX(b_chain_first), MX(b_chain_len), MX(b_kind_windup), MX(b_link_of), MX(b_is_elastic),
 * MX(b_stiffness); the lane noise MX(b_noise), MX(b_sense); the lane functions MX(bxdp),
 * MX(bxdp_pre), MX(b_control), MX(b_predict) and MX(b_desired_jet). Per period and lane it
 * performs the one-sample loop's operations in its order (templates/sampled_loop.c). */

static void MX(b_rk4)(casadi_real* x, const casadi_real* tau, const casadi_real* pre,
                      casadi_real h, casadi_real* xs, casadi_real* k1, casadi_real* k2,
                      casadi_real* k3, casadi_real* k4) {
  int j;
  MX(bxdp)(x, tau, pre, k1);
  for (j = 0; j < MX_NX * MX_LANES; ++j) xs[j] = x[j] + h / 2 * k1[j];
  MX(bxdp)(xs, tau, pre, k2);
  for (j = 0; j < MX_NX * MX_LANES; ++j) xs[j] = x[j] + h / 2 * k2[j];
  MX(bxdp)(xs, tau, pre, k3);
  for (j = 0; j < MX_NX * MX_LANES; ++j) xs[j] = x[j] + h * k3[j];
  MX(bxdp)(xs, tau, pre, k4);
  for (j = 0; j < MX_NX * MX_LANES; ++j)
    x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}

/* the compensator over one period, lane by lane (sampled_loop.c's xi_step, same operations) */
static void MX(b_xi_step)(int kind, casadi_real* xi, const casadi_real* xi_dot, casadi_real T,
                          int exact) {
  int c, j, m, l;
  casadi_real tmp[MX_NXI];
  for (c = MX(b_kind_chains)[kind]; c < MX(b_kind_chains)[kind + 1]; ++c) {
    const int s = MX(b_chain_first)[c], len = MX(b_chain_len)[c];
    for (l = 0; l < MX_LANES; ++l) {
      const casadi_real top = xi_dot[(s + len - 1) * MX_LANES + l];
      for (j = 0; j < len; ++j) {
        casadi_real acc = 0, power = 1;
        if (!exact) {
          tmp[j] = xi[(s + j) * MX_LANES + l] + T * xi_dot[(s + j) * MX_LANES + l];
          continue;
        }
        for (m = 0; m < len - j; ++m) {
          acc += xi[(s + j + m) * MX_LANES + l] * power;
          power *= T / (m + 1);
        }
        tmp[j] = acc + top * power;
      }
      for (j = 0; j < len; ++j) xi[(s + j) * MX_LANES + l] = tmp[j];
    }
  }
}

CASADI_SYMBOL_EXPORT int MX(batch_lanes)(void) { return MX_LANES; }
CASADI_SYMBOL_EXPORT long MX(batch_sz_w)(void) { return (long)(MX_SZ_W); }

/* statistics of sample k of lane l: the error against ref_k (q_d at t_k) and the deflection */
static void MX(b_sample)(const casadi_real* x, const casadi_real* ref_k, int l, long k,
                         int n_periods, int n_bins, casadi_real* st, casadi_real* env) {
  const long bin = k * n_bins / ((long)n_periods + 1);
  int i;
  for (i = 0; i < MX_N; ++i) {
    const casadi_real e = ref_k[i] - x[i * MX_LANES + l], a = fabs(e);
    if (a > st[i]) st[i] = a;
    st[MX_N + i] += e * e;
    if (n_bins > 0 && a > env[bin * MX_N + i]) env[bin * MX_N + i] = a;
  }
  for (i = 0; i < MX_NE; ++i) {
    const casadi_real d =
        fabs(x[MX(b_link_of)[i] * MX_LANES + l] - x[(MX_N + i) * MX_LANES + l]);
    if (d > st[3 * MX_N]) st[3 * MX_N] = d;
  }
}

CASADI_SYMBOL_EXPORT int MX(sampled_batch)(int kind, const casadi_real* x0,
                                           const casadi_real* xi0, const casadi_real* prm_in,
                                           const casadi_real* sc,
                                           const unsigned long long* seeds, int n_pieces,
                                           int degree, const casadi_real* knots,
                                           const casadi_real* table, const casadi_real* gains,
                                           casadi_real t0, int n_periods, int n_bins,
                                           casadi_real* stats, casadi_real* env,
                                           casadi_real* x_out, casadi_real* tau_out, int* done,
                                           int* fault, casadi_real* w) {
  const int W = MX_LANES;
  casadi_real* x = w + MX_W_X * MX_LANES;
  casadi_real* x_start = w + MX_W_X_START * MX_LANES;
  casadi_real* xs = w + MX_W_XS * MX_LANES;
  casadi_real* k1 = w + MX_W_K1 * MX_LANES;
  casadi_real* k2 = w + MX_W_K2 * MX_LANES;
  casadi_real* k3 = w + MX_W_K3 * MX_LANES;
  casadi_real* k4 = w + MX_W_K4 * MX_LANES;
  casadi_real* y = w + MX_W_Y * MX_LANES;
  casadi_real* xi = w + MX_W_XI * MX_LANES;
  casadi_real* xi_dot = w + MX_W_XI_DOT * MX_LANES;
  casadi_real* tau_c = w + MX_W_TAU_C * MX_LANES;
  casadi_real* tau_prev = w + MX_W_TAU_PREV * MX_LANES;
  casadi_real* tau_a = w + MX_W_TAU_A * MX_LANES;
  casadi_real* vel = w + MX_W_VEL * MX_LANES;
  casadi_real* prev = w + MX_W_PREV * MX_LANES;
  casadi_real* big_x = w + MX_W_BIG_X * MX_LANES;
  casadi_real* big_x_dot = w + MX_W_BIG_X_DOT * MX_LANES;
  casadi_real* prm = w + MX_W_PRM * MX_LANES;
  casadi_real* pre = w + MX_W_PRE * MX_LANES;
  casadi_real* tau_j = w + MX_W_TAU_J * MX_LANES;
  casadi_real* raw = w + MX_W_RAW * MX_LANES;
  casadi_real* ref = w + MX_W_REF * MX_LANES;
  casadi_real* ref_k = ref + MX_NREF;
  const casadi_real* res_q = sc + MX_SC_RES_Q;
  const casadi_real* res_th = sc + MX_SC_RES_THETA;
  const casadi_real* lim = sc + MX_SC_TAU_LIMIT;
  const casadi_real* tau_off = sc + MX_SC_TAU_OFFSET;
  const casadi_real T = sc[MX_SC_T], alpha = sc[MX_SC_ALPHA], tau_alpha = sc[MX_SC_TAU_ALPHA];
  const int n_sub = (int)sc[MX_SC_N_SUB], exact = sc[MX_SC_EXACT] != 0;
  const int delay = sc[MX_SC_DELAY] != 0, link_src = (int)sc[MX_SC_LINK_SRC];
  MX(b_noise) g;
  int dead[MX_LANES];
  int j, l, sub;
  long k;
  if (kind < 0 || kind >= MX_NKINDS || n_sub < 1 || !(T > 0) || n_periods < 0 || n_bins < 0 ||
      link_src < MX_LINK_ENCODER || link_src > MX_LINK_MOTOR ||
      sc[MX_SC_ESTIMATOR] != 0) /* no estimator in the lanes */
    return MX_FAULT_SETTINGS;
  if (n_pieces < 1 || degree < MX_L) return MX_FAULT_REFERENCE;
  g.has = 0;
  for (l = 0; l < W; ++l) {
    g.s[l] = (uint64_t)seeds[l];
    g.spare[l] = 0;
    dead[l] = 0;
    done[l] = n_periods;
    fault[l] = MX_FAULT_NONE;
    for (j = 0; j < MX_NSTAT; ++j) stats[l * MX_NSTAT + j] = 0;
    for (j = 0; j < MX_NX; ++j) x_start[j * W + l] = x[j * W + l] = x0[l * MX_NX + j];
    for (j = 0; j < MX_NP; ++j) prm[j * W + l] = prm_in[l * MX_NP + j];
    for (j = 0; j < MX_NXI; ++j) xi[j * W + l] = 0;
  }
  for (j = 0; j < n_bins * MX_N * W; ++j) env[j] = 0;
  for (j = MX(b_kind_chains)[kind]; j < MX(b_kind_chains)[kind + 1]; ++j) {
    int e;
    for (e = 0; e < MX(b_chain_len)[j]; ++e)
      for (l = 0; l < W; ++l)
        xi[(MX(b_chain_first)[j] + e) * W + l] = xi0[MX(b_chain_first)[j] + e];
  }
  MX(bxdp_pre)(prm, pre);
  for (k = 0; k <= n_periods; ++k) {
    const casadi_real t = t0 + (casadi_real)k * T;
    MX(b_desired_jet)(n_pieces, degree, knots, table, t, ref_k);
    for (l = 0; l < W; ++l) {
      if (dead[l]) continue;
      MX(b_sample)(x, ref_k, l, k, n_periods, n_bins, stats + l * MX_NSTAT,
                   n_bins > 0 ? env + (long)l * n_bins * MX_N : env);
      if (x_out)
        for (j = 0; j < MX_NX; ++j)
          x_out[((long)l * (n_periods + 1) + k) * MX_NX + j] = x[j * W + l];
    }
    if (k == n_periods) break;
    for (j = 0; j < MX_NREF; ++j) ref[j] = ref_k[j];
    /* channel by channel over the lanes: every lane draws its values in the order of the
     * one-sample loop (q, theta, the torque sensors, then the velocities), all lanes in step */
    for (j = 0; j < MX_N; ++j)
      if (!link_src || !MX(b_is_elastic)[j])
        MX(b_sense)(x + j * W, res_q[j], sc[MX_SC_SD_Q], &g, y + j * W);
    for (j = 0; j < MX_NE; ++j)
      MX(b_sense)(x + (MX_N + j) * W, res_th[j], sc[MX_SC_SD_THETA], &g, y + (MX_N + j) * W);
    for (j = 0; j < MX_NE && link_src; ++j) { /* the elastic joints' link positions */
      const int i = MX(b_link_of)[j];
      for (l = 0; l < W && link_src == MX_LINK_TORQUE; ++l) {
        const casadi_real k_p =
            MX(b_stiffness)[j] * prm[(MX_P_STRIDE * i + MX_P_STIFFNESS) * W + l];
        raw[l] = k_p * (x[(MX_N + j) * W + l] - x[i * W + l]) + tau_off[j];
      }
      if (link_src == MX_LINK_TORQUE)
        MX(b_sense)(raw, sc[MX_SC_TAU_RES], sc[MX_SC_TAU_SD], &g, raw);
      for (l = 0; l < W; ++l) {
        casadi_real* tj = tau_j + j * W + l;
        if (link_src == MX_LINK_TORQUE) {
          *tj = (k == 0 || !(tau_alpha > 0)) ? raw[l] : *tj + tau_alpha * (raw[l] - *tj);
          y[i * W + l] = y[(MX_N + j) * W + l] - *tj / MX(b_stiffness)[j];
        } else {
          y[i * W + l] = y[(MX_N + j) * W + l];
        }
      }
    }
    for (j = 0; j < MX_NPOS; ++j) {
      const casadi_real sd = j < MX_N ? sc[MX_SC_SD_QD] : sc[MX_SC_SD_THETAD];
      const int v = (MX_NPOS + j) * W;
      if (!(alpha > 0)) {
        MX(b_sense)(x + v, 0, sd, &g, y + v);
        continue;
      }
      for (l = 0; l < W; ++l) {
        const int a = j * W + l;
        if (k == 0)
          vel[a] = x[v + l];
        else
          vel[a] += alpha * ((y[a] - prev[a]) / T - vel[a]);
        prev[a] = y[a];
        y[v + l] = vel[a];
      }
    }
    if (sc[MX_SC_MIDPOINT] != 0) {
      /* the torque of the middle of its hold (see sampled_loop.c) */
      const casadi_real ahead = ((casadi_real)delay + (casadi_real)0.5) * T;
      for (j = 0; j < MX_NX * W; ++j) big_x[j] = y[j];
      for (j = 0; j < MX_NXI * W; ++j) big_x[MX_NX * W + j] = xi[j];
      for (j = 0; j < MX_NS * W; ++j) big_x_dot[j] = 0;
      if (MX(b_predict)(kind, big_x, ref, gains, big_x_dot, tau_c)) {
        for (j = 0; j < MX_NS * W; ++j) big_x[j] += ahead * big_x_dot[j];
        MX(b_desired_jet)(n_pieces, degree, knots, table, t + ahead, ref);
        MX(b_control)(kind, big_x, big_x + MX_NX * W, ref, gains, tau_c, xi_dot);
      } else {
        MX(b_control)(kind, y, xi, ref, gains, tau_c, xi_dot);
      }
    } else {
      MX(b_control)(kind, y, xi, ref, gains, tau_c, xi_dot);
    }
    if (MX(b_kind_windup)[kind]) /* conditional integration, as sampled_ws */
      for (j = 0; j < MX_N; ++j)
        for (l = 0; l < W; ++l)
          if (tau_c[j * W + l] > lim[j] || tau_c[j * W + l] < -lim[j]) xi_dot[j * W + l] = 0;
    MX(b_xi_step)(kind, xi, xi_dot, T, exact);
    for (j = 0; j < MX_N; ++j) {
      for (l = 0; l < W; ++l) {
        const int a = j * W + l;
        const casadi_real u = (delay && k > 0) ? tau_prev[a] : tau_c[a];
        tau_prev[a] = tau_c[a];
        tau_a[a] = u > lim[j] ? lim[j] : (u < -lim[j] ? -lim[j] : u);
      }
    }
    for (sub = 0; sub < n_sub; ++sub) MX(b_rk4)(x, tau_a, pre, T / n_sub, xs, k1, k2, k3, k4);
    for (l = 0; l < W; ++l) {
      int bad = MX_FAULT_NONE;
      if (dead[l]) continue;
      for (j = 0; j < MX_NX; ++j) {
        const casadi_real v = x[j * W + l];
        if (v * 0 != 0 || v != v) {
          bad = MX_FAULT_NONFINITE;
          break;
        }
        if (j < MX_NPOS && !(fabs(v) <= MX_RANGE)) bad = MX_FAULT_RANGE;
      }
      if (bad) {
        dead[l] = 1;
        done[l] = (int)k;
        fault[l] = bad;
        for (j = 0; j < MX_NX; ++j) x[j * W + l] = x_start[j * W + l];
        for (j = 0; j < MX_NXI; ++j) xi[j * W + l] = 0;
        for (j = 0; j < MX_NPOS; ++j) vel[j * W + l] = 0;
        continue;
      }
      for (j = 0; j < MX_N; ++j) {
        const casadi_real a = fabs(tau_a[j * W + l]);
        if (a > stats[l * MX_NSTAT + 2 * MX_N + j]) stats[l * MX_NSTAT + 2 * MX_N + j] = a;
        if (tau_out) tau_out[((long)l * n_periods + k) * MX_N + j] = tau_a[j * W + l];
      }
    }
  }
  return 0;
}
