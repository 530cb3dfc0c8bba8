/* Host check of the embedded loop: the loop runs at 10 kHz against the generated plant model
 * (x_dot, RK4 with the torque held over the period), from the paper's initial error. Prints
 * the tracking error at the end; exits non-zero when it did not converge. */
#include <math.h>
#include <stdio.h>

#include "control_loop.h"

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

int main(void) {
  /* the description's reference: q_d(t) = (pi/2) p(t/10), p(s) = 126 s^5 - 420 s^6 + 540 s^7
   * - 315 s^8 + 70 s^9 */
  casadi_real gains[ARM2R_NGAINS];
  /* (s + 12)^4 = s^4 + 48 s^3 + 864 s^2 + 6912 s + 20736 */
  static const casadi_real k4[4] = {20736, 6912, 864, 48};
  casadi_real x[ARM2R_NX] = {M_PI / 12, M_PI / 12, M_PI / 12, 0, 0, 0};
  casadi_real tau[ARM2R_N], ref[ARM2R_NREF];
  double peak[2] = {0, 0};
  long step, n_steps = (long)(2.0 / MIXEDCTL_TICK_S + 0.5);
  int i, k;
  for (i = 0; i < ARM2R_N; ++i)
    for (k = 0; k < ARM2R_L; ++k) gains[i + ARM2R_N * k] = k4[k];
  control_reset();
  for (step = 0; step < n_steps; ++step) {
    casadi_real t = (casadi_real)step * MIXEDCTL_TICK_S;
    if (control_tick(x, t, gains, tau)) return 2;
    for (i = 0; i < ARM2R_N; ++i) peak[i] = fabs(tau[i]) > peak[i] ? fabs(tau[i]) : peak[i];
    plant_rk4(x, tau, MIXEDCTL_TICK_S);
  }
  control_reference(2.0, ref);
  printf("embedded loop at %g Hz, 2 s: |e| = %.3e %.3e rad, peak |tau| = %.2f %.2f N m\n",
         1.0 / MIXEDCTL_TICK_S, fabs(ref[0] - x[0]), fabs(ref[1] - x[1]), peak[0], peak[1]);
  return (fabs(ref[0] - x[0]) < 1e-4 && fabs(ref[1] - x[1]) < 1e-4) ? 0 : 1;
}
