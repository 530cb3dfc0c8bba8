/* Host check of the embedded loop: the loop runs at 1 kHz against the generated plant model
 * (x_dot, ten RK4 steps per period with the torque held), from the paper's initial error,
 * with a 20-bit link encoder on q1, q2 and a 17-bit motor encoder on theta2 (k_r = 1),
 * velocities estimated by the firmware. The same run through the generated sampled-data
 * loop (arm2r_sampled_ws, the one `mixedctl simulate --scenario` drives) must give the same
 * states. Prints the tracking error at 2 s; exits non-zero when it did not converge or the two
 * runs differ. */
#include <math.h>
#include <stdio.h>

#include "arm2r_reference.h"
#include "control_loop.h"

#define NSUB 10
#define N_TICKS 2000
#define LINK_RES (2 * M_PI / 1048576.0)
#define MOTOR_RES (2 * M_PI / 131072.0)

static casadi_real x_loop[(N_TICKS + 1) * ARM2R_NX];
static casadi_real x_ref[(N_TICKS + 1) * ARM2R_NX];
static casadi_real tau_ref[N_TICKS * ARM2R_N];
static casadi_int iw_s[1 << 12];
static casadi_real w_s[1 << 16];

static void plant_rk4(casadi_real* x, const casadi_real* tau, casadi_real h) {
  casadi_real k[4][ARM2R_NX], xs[ARM2R_NX];
  const casadi_real* arg[arm2r_x_dot_SZ_ARG];
  casadi_real* res[arm2r_x_dot_SZ_RES];
  casadi_int iw[arm2r_x_dot_SZ_IW + 1];
  casadi_real w[arm2r_x_dot_SZ_W + 1];
  static const casadi_real frac[4] = {0, 0.5, 0.5, 1};
  int s, j;
  for (s = 0; s < 4; ++s) {
    for (j = 0; j < ARM2R_NX; ++j) xs[j] = x[j] + (s ? frac[s] * h * k[s - 1][j] : 0);
    arg[0] = xs;
    arg[1] = tau;
    res[0] = k[s];
    arm2r_x_dot(arg, res, iw, w, 0);
  }
  for (j = 0; j < ARM2R_NX; ++j) x[j] += h / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
}

static casadi_real quantize(casadi_real v, casadi_real res) { return floor(v / res + 0.5) * res; }

int main(void) {
  casadi_real gains[ARM2R_NGAINS];
  /* (s + 12)^4 = s^4 + 48 s^3 + 864 s^2 + 6912 s + 20736 */
  static const casadi_real k4[4] = {20736, 6912, 864, 48};
  casadi_real x[ARM2R_NX] = {M_PI / 12, M_PI / 12, M_PI / 12, 0, 0, 0};
  casadi_real tau[ARM2R_N], ref[ARM2R_NREF], pos[3], p_nominal[ARM2R_NP], sc[ARM2R_NSC];
  casadi_real xi0[ARM2R_SAMPLED_NXI] = {0};
  double peak[2] = {0, 0}, diff = 0;
  int i, k, j, fault[2];
  for (i = 0; i < ARM2R_N; ++i)
    for (k = 0; k < ARM2R_L; ++k) gains[i + ARM2R_N * k] = k4[k];
  control_reset();
  for (j = 0; j < ARM2R_NX; ++j) x_loop[j] = x[j];
  for (k = 0; k < N_TICKS; ++k) {
    casadi_real t = (casadi_real)k * MIXEDCTL_TICK_S;
    pos[0] = quantize(x[0], LINK_RES);
    pos[1] = quantize(x[1], LINK_RES);
    pos[2] = quantize(x[2], MOTOR_RES);
    if (control_tick(pos, t, gains, tau)) return 2;
    for (i = 0; i < ARM2R_N; ++i) peak[i] = fabs(tau[i]) > peak[i] ? fabs(tau[i]) : peak[i];
    for (j = 0; j < NSUB; ++j) plant_rk4(x, tau, MIXEDCTL_TICK_S / NSUB);
    for (j = 0; j < ARM2R_NX; ++j) x_loop[(k + 1) * ARM2R_NX + j] = x[j];
  }
  /* the generated sampled-data loop with the same settings: nominal plant parameters
   * (mass, inertia, rotor, stiffness factors 1; no friction, damping or payload) */
  for (j = 0; j < ARM2R_NP; ++j) p_nominal[j] = 0;
  for (i = 0; i < ARM2R_N; ++i)
    for (j = 0; j < 4; ++j) p_nominal[7 * i + j] = 1;
  p_nominal[ARM2R_NP - 1] = 1e-3;
  for (j = 0; j < ARM2R_NSC; ++j) sc[j] = 0;
  sc[ARM2R_SC_T] = MIXEDCTL_TICK_S;
  sc[ARM2R_SC_N_SUB] = NSUB;
  sc[ARM2R_SC_EXACT] = 1; /* the compensator's exact update */
  sc[ARM2R_SC_ALPHA] = MIXEDCTL_VEL_ALPHA;
  sc[ARM2R_SC_RES_Q] = LINK_RES;
  sc[ARM2R_SC_RES_Q + 1] = LINK_RES;
  sc[ARM2R_SC_RES_THETA] = MOTOR_RES;
  sc[ARM2R_SC_TAU_LIMIT] = 1e300; /* no torque limit */
  sc[ARM2R_SC_TAU_LIMIT + 1] = 1e300;
  if (arm2r_sampled_ws(ARM2R_KIND_EXACT, x_loop, xi0, p_nominal, sc, 1, ARM2R_REF_PIECES, ARM2R_REF_DEGREE,
                       arm2r_ref_knots, arm2r_ref_table, gains, 0, N_TICKS, x_ref, tau_ref,
                       NULL, fault, iw_s, w_s) != N_TICKS)
    return 3;
  for (j = 0; j < (N_TICKS + 1) * ARM2R_NX; ++j)
    diff = fabs(x_ref[j] - x_loop[j]) > diff ? fabs(x_ref[j] - x_loop[j]) : diff;
  control_reference(2.0, ref);
  printf("embedded loop at %g Hz (20-bit link, 17-bit motor encoders), 2 s: |e| = %.3e %.3e "
         "rad, peak |tau| = %.2f %.2f N m; against arm2r_sampled_ws: %.1e rad\n",
         1.0 / MIXEDCTL_TICK_S, fabs(ref[0] - x[0]), fabs(ref[1] - x[1]), peak[0], peak[1],
         diff);
  return (fabs(ref[0] - x[0]) < 1e-2 && fabs(ref[1] - x[1]) < 1e-2 && diff < 1e-9) ? 0 : 1;
}
