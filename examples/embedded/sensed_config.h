/* Written by sensed_config.py (scenarios/1khz_torque_sensors.yaml, estimator
 * torque_noise 1.0 N m, the 2R's reference start): do not edit. */
#ifndef SENSED_CONFIG_H
#define SENSED_CONFIG_H
#include "arm2r.h"
#define SENSED_K 1000.0 /* elbow [N m/rad] */
#define SENSED_MOTOR_RES 4.7936899621426287e-05 /* [rad], k_r = 1 */
#define SENSED_TAU_RES 0.01 /* [N m] */
#define SENSED_NSUB 10 /* the filter's RK4 steps per period */
static const casadi_real sensed_gain[18] = {0.1884423969442271, -0.08781067894285677, -0.047220632825158294, -0.13748715762063923, 0.5272239358229892, 0.07587838788478107, -0.04722063282515831, 0.04846221910876016, 0.44137453463827026, 32.404793324642945, -48.41586300732006, -27.681953987721112, -76.13287332928878, 211.81739633539857, 67.01885679051527, -27.418506515223033, 42.39959193815598, 134.00020834205023};
static const casadi_real sensed_p_est[19] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.001};
static const casadi_real sensed_gains[10] = {4923.450000000001, -2256.3113400735715, 0.0, 3284.302927244738, 293.0625, -0.45469572635210675, 0.0, 76.33838212074562, 25320.600000000002, 4768.200000000001};
#endif
