#ifndef CONTROL_LOOP_H
#define CONTROL_LOOP_H
#include "arm2r.h"

#ifndef MIXEDCTL_TICK_S
#define MIXEDCTL_TICK_S 1e-4 /* control period [s] (10 kHz) */

/* The desired jet at time t [s] (jet[ARM2R_NREF]), as control_tick sees it. */
void control_reference(casadi_real t, casadi_real* jet);
#endif

/* Zero the compensator state (the paper's start: at rest, compensator zero). */
void control_reset(void);

/* One control period: x[ARM2R_NX] measured state, t time [s], gains[ARM2R_NGAINS]; writes
 * tau[ARM2R_N] [N m]. The reference is the description's (arm2r_reference.h). */
int control_tick(const casadi_real* x, casadi_real t, const casadi_real* gains, casadi_real* tau);

/* The desired jet at time t [s] (jet[ARM2R_NREF]), as control_tick sees it. */
void control_reference(casadi_real t, casadi_real* jet);
#endif
