/* mixedctl: the closed-loop RK4 rollout, a template of codegen/c_templates.py.
 *
 * Valid C99 after the generator's prelude: MX(symbol) (the robot's prefix); MX_N, MX_NX,
 * MX_NXI, MX_NS, MX_L, MX_NREF, MX_STEP_SZ_ARG, MX_STEP_SZ_RES, MX_STEP_SZ_W,
 * MX_ROLLOUT_SZ_IW, MX_ROLLOUT_SZ_W (the robot's <P>_* macros); MX_FAULT_*; MX_PROBE(X), a
 * balanced sum of X[j] * 0 over the state; MX_FUSED (1: one straight-line RK4 step
 * MX(rk4_fast) gives the increment; 0: four calls of the closed loop MX(cl_fast)); MX_GUARD,
 * the number of ratios rho_k checked after every step (0: none), with MX_SINGULAR_RATIO and
 * MX(decoupling); and MX(desired_jet), MX(controller). No heap, no output. */

/* Desired jet at time t (ref: N x (L+1)); NaN everywhere if n_pieces < 1 or degree < L. */
CASADI_SYMBOL_EXPORT void MX(reference_jet)(int n_pieces, int degree, const casadi_real* knots,
                                            const casadi_real* table, casadi_real t,
                                            casadi_real* ref) {
  MX(desired_jet)(n_pieces, degree, knots, table, t, ref);
}

static int MX(check_state)(const casadi_real* X, const casadi_real* bounds, int* fault) {
  /* x * 0 is 0 for finite x and NaN for NaN or inf: one sum (a balanced tree, no long
     dependency chain) tests the whole state */
  const casadi_real probe = MX_PROBE(X);
  int j;
  if (probe != 0 || probe != probe) {
    for (j = 0; j < MX_NS; ++j) {
      if (X[j] * 0 != 0 || X[j] != X[j]) {
        fault[0] = MX_FAULT_NONFINITE;
        fault[1] = j;
        return 1;
      }
    }
  }
  if (bounds) {
    for (j = 0; j < MX_NS; ++j) {
      if (X[j] > bounds[j] || -X[j] > bounds[j]) {
        fault[0] = MX_FAULT_BOUND;
        fault[1] = j;
        return 1;
      }
    }
  }
  return 0;
}

#if MX_GUARD
/* rho_k(q) = det(B_EE + S_EE^(k)) / det(B_EE) must keep its initial sign and stay above
   MX_SINGULAR_RATIO in magnitude: at rho_k = 0 the linearizing coordinates are singular */
static int MX(check_coupling)(const casadi_real* X, casadi_real* sign, int first, int* fault,
                              casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[1];
  casadi_real* res[1];
  casadi_real rho[MX_GUARD];
  int j;
  arg[0] = X;
  res[0] = rho;
  if (MX(decoupling)(arg, res, iw, w, 0)) {
    fault[0] = MX_FAULT_NONFINITE;
    return 1;
  }
  for (j = 0; j < MX_GUARD; ++j) {
    if (first) sign[j] = rho[j] < 0 ? -1 : 1;
    if (!(rho[j] * sign[j] > (casadi_real)MX_SINGULAR_RATIO)) {
      fault[0] = MX_FAULT_SINGULAR;
      fault[1] = j;
      return 1;
    }
  }
  return 0;
}
#endif

CASADI_SYMBOL_EXPORT int MX(rollout_ws)(const casadi_real* X0, int n_pieces, int degree,
                                        const casadi_real* knots, const casadi_real* table,
                                        const casadi_real* gains, casadi_real t0, casadi_real h,
                                        int n_steps, const casadi_real* bounds,
                                        casadi_real* X_out, casadi_real* tau_out, int* fault,
                                        casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[MX_STEP_SZ_ARG];
  casadi_real* res[MX_STEP_SZ_RES];
  casadi_real* ref0 = w + MX_STEP_SZ_W;
  casadi_real* refh = ref0 + MX_NREF;
  casadi_real* ref1 = refh + MX_NREF;
  casadi_real* tau_last = ref1 + MX_NREF;
  casadi_real* xi_dot = tau_last + MX_N;
  casadi_real* hp = xi_dot + MX_NXI;
  /* after h: the compensation and the step's increment, then (four closed-loop calls) the
     RK4 stages, a stage state and a scratch torque */
  casadi_real* comp = hp + 1;
  casadi_real* delta = hp + 1 + 1 * MX_NS;
#if !MX_FUSED
  casadi_real* k1 = hp + 1 + 2 * MX_NS;
  casadi_real* k2 = hp + 1 + 3 * MX_NS;
  casadi_real* k3 = hp + 1 + 4 * MX_NS;
  casadi_real* k4 = hp + 1 + 5 * MX_NS;
  casadi_real* xs = hp + 1 + 6 * MX_NS;
  casadi_real* tau_tmp = hp + 1 + 7 * MX_NS;
#endif
#if MX_GUARD
  casadi_real rho_sign[MX_GUARD];
#endif
  casadi_real* swap;
  int j, k;
  fault[0] = MX_FAULT_NONE;
  fault[1] = -1;
  for (j = 0; j < MX_NS; ++j) {
    X_out[j] = X0[j];
    comp[j] = 0;
  }
  if (n_pieces < 1 || degree < MX_L) {
    fault[0] = MX_FAULT_REFERENCE;
    return 0;
  }
  if (MX(check_state)(X_out, bounds, fault)) return 0;
#if MX_GUARD
  if (MX(check_coupling)(X_out, rho_sign, 1, fault, iw, w)) return 0;
#endif
  *hp = h;
  MX(desired_jet)(n_pieces, degree, knots, table, t0, ref1);
  for (k = 0; k < n_steps; ++k) {
    casadi_real t = t0 + (casadi_real)k * h;
    casadi_real* X = X_out + (long)k * MX_NS;
    swap = ref0; /* the jet at t is last step's jet at t + h */
    ref0 = ref1;
    ref1 = swap;
#if MX_FUSED
    MX(desired_jet)(n_pieces, degree, knots, table, t + h / 2, refh);
    MX(desired_jet)(n_pieces, degree, knots, table, t + h, ref1);
    MX(rk4_fast)(X, ref0, refh, ref1, gains, hp, delta, tau_out + (long)k * MX_N);
#else
    MX(cl_fast)(X, ref0, gains, k1, tau_out + (long)k * MX_N, iw, w);
    /* the reference jets do not depend on the state: evaluated between the stages, they
       overlap with the stages' dependency chains */
    MX(desired_jet)(n_pieces, degree, knots, table, t + h / 2, refh);
    for (j = 0; j < MX_NS; ++j) xs[j] = X[j] + h / 2 * k1[j];
    MX(cl_fast)(xs, refh, gains, k2, tau_tmp, iw, w);
    for (j = 0; j < MX_NS; ++j) xs[j] = X[j] + h / 2 * k2[j];
    MX(cl_fast)(xs, refh, gains, k3, tau_tmp, iw, w);
    MX(desired_jet)(n_pieces, degree, knots, table, t + h, ref1);
    for (j = 0; j < MX_NS; ++j) xs[j] = X[j] + h * k3[j];
    MX(cl_fast)(xs, ref1, gains, k4, tau_tmp, iw, w);
    for (j = 0; j < MX_NS; ++j) delta[j] = h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
#endif
    /* X_next = X + delta by Kahan's summation (control.rk4.compensated_add): comp carries
       what each sum rounds away into the next, so the state is the double nearest the exact
       sum of the increments, as the Python loop's */
    for (j = 0; j < MX_NS; ++j) {
      const casadi_real y = delta[j] - comp[j];
      const casadi_real s = X[j] + y;
      comp[j] = (s - X[j]) - y;
      X[MX_NS + j] = s;
    }
    if (MX(check_state)(X + MX_NS, bounds, fault)) return k;
#if MX_GUARD
    if (MX(check_coupling)(X + MX_NS, rho_sign, 0, fault, iw, w)) return k;
#endif
  }
  MX(desired_jet)(n_pieces, degree, knots, table, t0 + (casadi_real)n_steps * h, ref1);
  arg[0] = X_out + (long)n_steps * MX_NS;
  arg[1] = arg[0] + MX_NX;
  arg[2] = ref1;
  arg[3] = gains;
  res[0] = tau_out + (long)n_steps * MX_N;
  res[1] = xi_dot;
  if (MX(controller)(arg, res, iw, w, 0)) {
    fault[0] = MX_FAULT_NONFINITE;
    return n_steps;
  }
  return n_steps;
}

static casadi_int MX(static_iw)[MX_ROLLOUT_SZ_IW];
static casadi_real MX(static_w)[MX_ROLLOUT_SZ_W];

CASADI_SYMBOL_EXPORT int MX(rollout)(const casadi_real* X0, int n_pieces, int degree,
                                     const casadi_real* knots, const casadi_real* table,
                                     const casadi_real* gains, casadi_real t0, casadi_real h,
                                     int n_steps, const casadi_real* bounds, casadi_real* X_out,
                                     casadi_real* tau_out, int* fault) {
  return MX(rollout_ws)(X0, n_pieces, degree, knots, table, gains, t0, h, n_steps, bounds,
                        X_out, tau_out, fault, MX(static_iw), MX(static_w));
}
