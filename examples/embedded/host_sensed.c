/* Host check of the torque-sensed loop (sensed_loop.c): 1 kHz against the generated plant
 * with run-time parameters (arm2r_x_dot_p at the nominal parameters, ten RK4 steps per period
 * with the torque held), started at rest on the reference, with 17-bit motor encoders and the
 * elbow's joint torque sensor quantized to 0.01 N m (no noise: the check is deterministic
 * without reproducing the loop's noise stream). The same run through the generated
 * sampled-data loop (arm2r_sampled_ws with link_position torque, the estimator and the
 * inverse controller, as `mixedctl simulate --scenario` drives it) must give the same states.
 * Prints the peak tracking error; exits non-zero when the two runs differ. */
#include <math.h>
#include <stdio.h>

#include "arm2r_reference.h"
#include "sensed_config.h"
#include "sensed_loop.h"

#define N_TICKS 3000

static casadi_real x_loop[(N_TICKS + 1) * ARM2R_NX];
static casadi_real x_ref[(N_TICKS + 1) * ARM2R_NX];
static casadi_real tau_ref[N_TICKS * ARM2R_N];
static casadi_int iw_s[1 << 12];
static casadi_real w_s[1 << 16];

/* RK4 of x_dot_p with the sampled loop's operations in its order */
static void plant_rk4(casadi_real* x, const casadi_real* tau, casadi_real h) {
  casadi_real k1[ARM2R_NX], k2[ARM2R_NX], k3[ARM2R_NX], k4[ARM2R_NX], xs[ARM2R_NX];
  const casadi_real* arg[arm2r_x_dot_p_SZ_ARG];
  casadi_real* res[arm2r_x_dot_p_SZ_RES];
  casadi_int iw[arm2r_x_dot_p_SZ_IW + 1];
  casadi_real w[arm2r_x_dot_p_SZ_W + 1];
  int j;
  arg[1] = tau;
  arg[2] = sensed_p_est;
  arg[0] = x; res[0] = k1; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < ARM2R_NX; ++j) xs[j] = x[j] + h / 2 * k1[j];
  arg[0] = xs; res[0] = k2; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < ARM2R_NX; ++j) xs[j] = x[j] + h / 2 * k2[j];
  res[0] = k3; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < ARM2R_NX; ++j) xs[j] = x[j] + h * k3[j];
  res[0] = k4; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < ARM2R_NX; ++j) x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}

static casadi_real quantize(casadi_real v, casadi_real res) { return floor(v / res + 0.5) * res; }

int main(void) {
  casadi_real x[ARM2R_NX] = {0, 0, 0, 0, 0, 0}; /* at rest on the reference's start */
  casadi_real tau[ARM2R_N], ref[ARM2R_NREF], motor[2], tau_j[1], sc[ARM2R_NSC];
  casadi_real xi0[ARM2R_SAMPLED_NXI] = {0};
  double peak[2] = {0, 0}, diff = 0;
  int i, k, j, fault[2];
  sensed_reset();
  for (j = 0; j < ARM2R_NX; ++j) x_loop[j] = x[j];
  for (k = 0; k < N_TICKS; ++k) {
    casadi_real t = (casadi_real)k * MIXEDCTL_TICK_S;
    arm2r_reference_jet(ARM2R_REF_PIECES, ARM2R_REF_DEGREE, arm2r_ref_knots,
                        arm2r_ref_table, t, ref);
    for (i = 0; i < ARM2R_N; ++i) peak[i] = fmax(peak[i], fabs(ref[i] - x[i]));
    motor[0] = quantize(x[0], SENSED_MOTOR_RES);
    motor[1] = quantize(x[2], SENSED_MOTOR_RES);
    /* the sensor reads the plant's spring: K times the elbow's stiffness factor p[7 * 1 + 3] */
    tau_j[0] = quantize(SENSED_K * sensed_p_est[7 * 1 + 3] * (x[2] - x[1]) + 0.0, SENSED_TAU_RES);
    if (sensed_tick(motor, tau_j, t, tau)) return 2;
    for (j = 0; j < SENSED_NSUB; ++j) plant_rk4(x, tau, MIXEDCTL_TICK_S / SENSED_NSUB);
    for (j = 0; j < ARM2R_NX; ++j) x_loop[(k + 1) * ARM2R_NX + j] = x[j];
  }
  /* the generated sampled-data loop with the same settings */
  for (j = 0; j < ARM2R_NSC; ++j) sc[j] = 0;
  sc[ARM2R_SC_T] = MIXEDCTL_TICK_S;
  sc[ARM2R_SC_N_SUB] = SENSED_NSUB;
  sc[ARM2R_SC_EXACT] = 1; /* the compensator's exact update */
  sc[ARM2R_SC_LINK_SRC] = ARM2R_LINK_TORQUE;
  sc[ARM2R_SC_TAU_RES] = SENSED_TAU_RES;
  sc[ARM2R_SC_ESTIMATOR] = 1;
  sc[ARM2R_SC_RES_Q] = SENSED_MOTOR_RES;
  sc[ARM2R_SC_RES_Q + 1] = 0; /* q2 is derived from the torque sensor */
  sc[ARM2R_SC_RES_THETA] = SENSED_MOTOR_RES;
  sc[ARM2R_SC_TAU_LIMIT] = 1e300; /* no torque limit */
  sc[ARM2R_SC_TAU_LIMIT + 1] = 1e300;
  sc[ARM2R_SC_TAU_OFFSET] = 0; /* no sensor offset */
  for (j = 0; j < ARM2R_NX * (ARM2R_N + ARM2R_NE); ++j) sc[ARM2R_SC_GAIN + j] = sensed_gain[j];
  for (j = 0; j < ARM2R_NP; ++j) sc[ARM2R_SC_P_EST + j] = sensed_p_est[j];
  if (arm2r_sampled_ws(ARM2R_KIND_INVERSE, x_loop, xi0, sensed_p_est, sc, 1, ARM2R_REF_PIECES,
                       ARM2R_REF_DEGREE, arm2r_ref_knots, arm2r_ref_table, sensed_gains, 0,
                       N_TICKS, x_ref, tau_ref, NULL, fault, iw_s, w_s) != N_TICKS)
    return 3;
  for (j = 0; j < (N_TICKS + 1) * ARM2R_NX; ++j) diff = fmax(diff, fabs(x_loop[j] - x_ref[j]));
  printf("torque-sensed loop at %.0f Hz, %d ticks: peak |e| = %.2e %.2e rad; against "
         "arm2r_sampled_ws: %.1e rad\n", 1.0 / MIXEDCTL_TICK_S, N_TICKS, peak[0], peak[1], diff);
  return diff < 1e-12 ? 0 : 4;
}
