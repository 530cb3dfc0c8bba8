/* mixedctl: this file is in parts (see MIXEDCTL_PART below); compiled as a whole it
 * holds every function. A large function may have two bodies: CasADi's, and with
 * -DMIXEDCTL_CHAINS a chain of small functions that a compiler optimizes in linear
 * time (same results; CasADi's runs faster on a microcontroller). */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 0 /* rollout */
#undef CASADI_PREFIX
#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE 0
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
static inline float mixedctl_sincosf(float x, int cosine) {
  float k, t, u, v, h, r, lo, z, s, c, p;
  int q;
  const float big = 1024.0f;
  const float xs = fabsf(x) < big ? x : 0.0f; /* no float-to-int overflow for large or NaN x */
  k = (xs * 6.36619772367581343076e-1f + 12582912.0f) - 12582912.0f; /* nearest q: x ~ q pi/2 */
  q = (int)k;
  t = xs - k * 1.5703125f; /* exact: k has at most 11 bits, pi/2's first part 8 */
  u = k * 4.837512969970703125e-4f; /* exact: 12 bits */
  v = k * 7.54978995489188216e-8f;
  h = t - u; /* the reduced angle as r + lo: the two roundings recovered */
  lo = (t - h) - u;
  r = h - v;
  lo += (h - r) - v;
  z = r * r;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r;
  s = r + (s + lo); /* sin(r + lo) = sin r + lo cos r, to the last bit */
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z;
  c = c * z - 0.5f * z + 1.0f - lo * r; /* cos(r + lo) = cos r - lo sin r */
  q += cosine; /* sin: s, c, -s, -c by quadrant; cos: the next quadrant's */
  p = (q & 1) ? c : s;
  if (q & 2) p = -p;
  if (!(fabsf(x) < big)) p = cosine ? cosf(x) : sinf(x); /* last: the shared part stays shared */
  return p;
}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
#define mixedctl_tan tanf
#define mixedctl_sqrt sqrtf
#define mixedctl_fabs fabsf
#define mixedctl_floor floorf
#define mixedctl_ceil ceilf
#define mixedctl_exp expf
#define mixedctl_log logf
#define mixedctl_pow powf
#define mixedctl_atan2 atan2f
#define mixedctl_asin asinf
#define mixedctl_acos acosf
#define mixedctl_atan atanf
#define mixedctl_tanh tanhf
#define mixedctl_sinh sinhf
#define mixedctl_cosh coshf
#define mixedctl_fmin fminf
#define mixedctl_fmax fmaxf
#define mixedctl_erf erff
#else
#ifndef casadi_real
#define casadi_real double
#endif
#define mixedctl_sin sin
#define mixedctl_cos cos
#define mixedctl_tan tan
#define mixedctl_sqrt sqrt
#define mixedctl_fabs fabs
#define mixedctl_floor floor
#define mixedctl_ceil ceil
#define mixedctl_exp exp
#define mixedctl_log log
#define mixedctl_pow pow
#define mixedctl_atan2 atan2
#define mixedctl_asin asin
#define mixedctl_acos acos
#define mixedctl_atan atan
#define mixedctl_tanh tanh
#define mixedctl_sinh sinh
#define mixedctl_cosh cosh
#define mixedctl_fmin fmin
#define mixedctl_fmax fmax
#define mixedctl_erf erf
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif
#ifndef CASADI_SYMBOL_EXPORT
#if defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
#define CASADI_SYMBOL_EXPORT __attribute__((visibility("default")))
#else
#define CASADI_SYMBOL_EXPORT
#endif
#endif
int arm2r_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw,
    casadi_real* w, int mem);
int arm2r_x_dot_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_reduced_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_rigid_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_pd_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_inverse_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_passivity_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_reduced_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_inverse_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);

/* ===================== mixedctl: arm2r rollout ===================== */
#define ARM2R_N 2
#define ARM2R_NX 6
#define ARM2R_NXI 2
#define ARM2R_NS 8
#define ARM2R_L 4
#define ARM2R_NREF 10
#define ARM2R_STEP_SZ_ARG 4
#define ARM2R_STEP_SZ_RES 2
#define ARM2R_STEP_SZ_IW 0
#define ARM2R_STEP_SZ_W 31
#define ARM2R_ROLLOUT_SZ_IW (ARM2R_STEP_SZ_IW + 1)
#define ARM2R_ROLLOUT_SZ_W 124
#define ARM2R_FAULT_NONE 0 /* no fault */
#define ARM2R_FAULT_NONFINITE 1 /* non-finite plant state */
#define ARM2R_FAULT_BOUND 2 /* bound exceeded */
#define ARM2R_FAULT_REFERENCE 3 /* unusable reference table */
#define ARM2R_FAULT_SINGULAR 4 /* decoupling matrix near singular */
#define ARM2R_FAULT_SETTINGS 5 /* bad loop settings */
#define ARM2R_FAULT_RANGE 6 /* a coordinate beyond 1e5 (the lane sine's range) */

static void arm2r_jet_native(const casadi_real* a, int rev, casadi_real w,
    casadi_real r, int held, casadi_real* ref) {
  casadi_real pw = 1, acc[2];
  const casadi_real* row;
  const long step = rev ? 2 : -2; /* Horner runs up the rows above v = 1/2 */
  int i;
  pw *= w;
  pw *= w;
  pw *= w;
  pw *= w;
  pw *= w;
  /* derivative 4: rows 34..39 */
  row = a + (rev ? 68 : 78);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 8] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 3: rows 27..33 */
  row = a + (rev ? 54 : 66);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 6] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 2: rows 19..26 */
  row = a + (rev ? 38 : 52);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 4] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 1: rows 10..18 */
  row = a + (rev ? 20 : 36);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 2] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 0: rows 0..9 */
  row = a + (rev ? 0 : 18);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 0] = acc[i] * pw;
}

static void arm2r_desired_jet(int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, casadi_real t, casadi_real* ref) {
  const int rows = (4 + 1) * (degree + 1) - 4 * (4 + 1) / 2;
  int lo = 0, hi = n_pieces, sub, rev, d, j, i, m, offset, held = 0;
  casadi_real u, v, w, r, pw, acc[2];
  const casadi_real* a;
  if (n_pieces < 1 || degree < 4) {
    for (i = 0; i < 10; ++i) ref[i] = (casadi_real)NAN;
    return;
  }
  /* outside [knots[0], knots[n_pieces]] the reference is held: its derivatives are zero */
  if (!(t > knots[0])) { t = knots[0]; held = 1; }
  if (!(t < knots[n_pieces])) { t = knots[n_pieces]; held = 1; }
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (t < knots[mid]) hi = mid; else lo = mid;
  }
  u = (t - knots[lo]) / (knots[lo + 1] - knots[lo]) * 4;
  sub = (int)u;
  if (sub > 3) sub = 3;
  v = u - sub; /* exact: sub is the integer part */
  rev = 2 * v > 1; /* v > 1/2, with no double literal in a float build */
  w = rev ? v : 1 - v;
  r = rev ? (1 - v) / v : v / (1 - v);
  a = table + ((long)lo * 4 + sub) * rows * 2;
  if (degree == 9) {
    arm2r_jet_native(a, rev, w, r, held, ref);
    return;
  }
  pw = 1;
  for (j = 0; j < degree - 4; ++j) pw *= w;
  offset = rows;
  for (d = 4; d >= 0; --d) {
    m = degree - d;
    offset -= m + 1;
    for (i = 0; i < 2; ++i) acc[i] = a[(offset + (rev ? 0 : m)) * 2 + i];
    for (j = 1; j <= m; ++j) {
      const casadi_real* row = a + (offset + (rev ? j : m - j)) * 2;
      for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
    }
    for (i = 0; i < 2; ++i) ref[i + 2 * d] = (d && held) ? 0 : acc[i] * pw;
    pw *= w;
  }
}

static casadi_real arm2r_rk4_fast_cosm1_small(casadi_real d) {
  if (d > (casadi_real)-0.0625 && d < (casadi_real)0.0625) {
    const casadi_real d2 = d * d;
    return d2 * ((casadi_real)(-0.5) + d2 * ((casadi_real)(1. / 24) + d2 * ((casadi_real)(-1. / 720)
        + d2 * ((casadi_real)(1. / 40320) + d2 * (casadi_real)(-1. / 3628800)))));
  }
  {
    const casadi_real s = sin(d / 2);
    return -2 * s * s;
  }
}

static casadi_real arm2r_rk4_fast_sin_small(casadi_real d) {
  if (d > (casadi_real)-0.0625 && d < (casadi_real)0.0625) {
    const casadi_real d2 = d * d;
    return d + d * d2 * ((casadi_real)(-1. / 6) + d2 * ((casadi_real)(1. / 120)
        + d2 * ((casadi_real)(-1. / 5040) + d2 * (casadi_real)(1. / 362880))));
  }
  return sin(d);
}

static void arm2r_rk4_fast(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, const casadi_real* restrict in4, const casadi_real* restrict in5, casadi_real* restrict out0, casadi_real* restrict out1) {
  const casadi_real v0 = in5[0];
  const casadi_real v2 = v0 / (casadi_real)6.0;
  const casadi_real v3 = in0[3];
  const casadi_real v4 = in0[1];
  const casadi_real v5 = cos(v4);
  const casadi_real v6 = in0[6];
  const casadi_real v8 = v5 * (casadi_real)1.25;
  const casadi_real v10 = v8 + (casadi_real)3.6343750000000004;
  const casadi_real v11 = v6 * v10;
  const casadi_real v12 = in0[2];
  const casadi_real v13 = sin(v4);
  const casadi_real v14 = v3 * v3;
  const casadi_real v15 = v13 * v14;
  const casadi_real v16 = v12 - v4;
  const casadi_real v18 = v5 * (casadi_real)0.625;
  const casadi_real v20 = v18 + (casadi_real)0.4197916666666667;
  const casadi_real v21 = v6 * v20;
  const casadi_real v23 = v15 * (casadi_real)1.4888337468982629;
  const casadi_real v25 = v16 * (casadi_real)2382.1339950372208;
  const casadi_real v27 = v21 * (casadi_real)2.3821339950372207;
  const casadi_real v28 = v25 - v23;
  const casadi_real v29 = v28 - v27;
  const casadi_real v30 = v20 * v29;
  const casadi_real v31 = in0[7];
  const casadi_real v32 = v3 * v31;
  const casadi_real v33 = v6 * v6;
  const casadi_real v34 = v32 + v33;
  const casadi_real v35 = v13 * v34;
  const casadi_real v36 = in0[4];
  const casadi_real v37 = v5 * v36;
  const casadi_real v38 = v3 * v6;
  const casadi_real v39 = v37 * v38;
  const casadi_real v40 = v5 * v29;
  const casadi_real v41 = v13 * v36;
  const casadi_real v42 = v36 * v41;
  const casadi_real v43 = v40 - v42;
  const casadi_real v44 = v14 * v43;
  const casadi_real v45 = v31 * v41;
  const casadi_real v46 = v36 * v37;
  const casadi_real v47 = v13 * v29;
  const casadi_real v48 = v46 + v47;
  const casadi_real v49 = v6 * v48;
  const casadi_real v50 = in1[9];
  const casadi_real v51 = in4[1];
  const casadi_real v52 = in1[1];
  const casadi_real v53 = v52 - v4;
  const casadi_real v54 = v51 * v53;
  const casadi_real v55 = in4[3];
  const casadi_real v56 = in1[3];
  const casadi_real v57 = v56 - v36;
  const casadi_real v58 = v55 * v57;
  const casadi_real v59 = in4[5];
  const casadi_real v60 = in1[5];
  const casadi_real v61 = v60 - v29;
  const casadi_real v62 = v59 * v61;
  const casadi_real v63 = in4[7];
  const casadi_real v64 = in1[7];
  const casadi_real v65 = in0[5];
  const casadi_real v66 = v13 * v38;
  const casadi_real v67 = v14 * v37;
  const casadi_real v68 = v6 * v41;
  const casadi_real v69 = v20 * v31;
  const casadi_real v70 = (casadi_real)2382.1339950372208 * v36;
  const casadi_real v71 = (casadi_real)2382.1339950372208 * v65;
  const casadi_real v73 = v66 * (casadi_real)2.9776674937965257;
  const casadi_real v74 = (casadi_real)1.4888337468982629 * v67;
  const casadi_real v75 = (casadi_real)1.4888337468982629 * v68;
  const casadi_real v76 = (casadi_real)2.3821339950372207 * v69;
  const casadi_real v77 = v64 + v70;
  const casadi_real v78 = v77 - v71;
  const casadi_real v79 = v73 + v78;
  const casadi_real v80 = v74 - v75;
  const casadi_real v81 = v76 + v79;
  const casadi_real v82 = v80 + v81;
  const casadi_real v83 = v63 * v82;
  const casadi_real v84 = in1[8];
  const casadi_real v85 = in4[0];
  const casadi_real v86 = in1[0];
  const casadi_real v87 = in0[0];
  const casadi_real v88 = v86 - v87;
  const casadi_real v89 = v85 * v88;
  const casadi_real v90 = in4[2];
  const casadi_real v91 = in1[2];
  const casadi_real v92 = v91 - v3;
  const casadi_real v93 = v90 * v92;
  const casadi_real v94 = in4[4];
  const casadi_real v95 = in1[4];
  const casadi_real v96 = v95 - v6;
  const casadi_real v97 = v94 * v96;
  const casadi_real v98 = in4[6];
  const casadi_real v99 = in1[6];
  const casadi_real v100 = v99 - v31;
  const casadi_real v101 = v98 * v100;
  const casadi_real v102 = v84 + v89;
  const casadi_real v103 = v93 + v97;
  const casadi_real v104 = v101 + v102;
  const casadi_real v105 = v103 + v104;
  const casadi_real v106 = v20 * v105;
  const casadi_real v108 = v35 * (casadi_real)0.00125;
  const casadi_real v110 = v39 * (casadi_real)0.0025;
  const casadi_real v112 = v44 * (casadi_real)0.000625;
  const casadi_real v113 = v45 * (casadi_real)0.00125;
  const casadi_real v114 = v49 * (casadi_real)0.000625;
  const casadi_real v116 = v50 * (casadi_real)0.0004197916666666667;
  const casadi_real v117 = v54 * (casadi_real)0.0004197916666666667;
  const casadi_real v118 = v58 * (casadi_real)0.0004197916666666667;
  const casadi_real v119 = v62 * (casadi_real)0.0004197916666666667;
  const casadi_real v120 = v83 * (casadi_real)0.0004197916666666667;
  const casadi_real v122 = v106 * (casadi_real)0.001;
  const casadi_real v123 = v116 + v117;
  const casadi_real v124 = v118 + v123;
  const casadi_real v125 = v108 + v124;
  const casadi_real v126 = v110 - v113;
  const casadi_real v127 = v122 + v125;
  const casadi_real v128 = v29 + v126;
  const casadi_real v129 = v127 + v128;
  const casadi_real v130 = v119 + v129;
  const casadi_real v131 = v112 + v120;
  const casadi_real v132 = v130 - v114;
  const casadi_real v133 = v131 + v132;
  const casadi_real v135 = v133 * (casadi_real)0.5;
  const casadi_real v136 = v11 + v30;
  const casadi_real v137 = v135 + v136;
  const casadi_real v139 = (casadi_real)1.0 / v10;
  const casadi_real v140 = v137 * v139;
  const casadi_real v141 = v20 / v10;
  const casadi_real v142 = (casadi_real)0.5 / v10;
  const casadi_real v143 = v141 * v142;
  const casadi_real v144 = v10 * v143;
  const casadi_real v145 = v141 * v141;
  const casadi_real v146 = v10 * v145;
  const casadi_real v147 = (casadi_real)0.4197916666666667 - v146;
  const casadi_real v148 = v144 / v147;
  const casadi_real v149 = v137 * v142;
  const casadi_real v150 = v6 + v133;
  const casadi_real v151 = v3 + v36;
  const casadi_real v152 = v3 * v151;
  const casadi_real v153 = v13 * v152;
  const casadi_real v154 = v3 * v41;
  const casadi_real v155 = v137 * v141;
  const casadi_real v157 = v4 * (casadi_real)1000.0;
  const casadi_real v158 = v12 * (casadi_real)1000.0;
  const casadi_real v159 = (casadi_real)0.625 * v153;
  const casadi_real v160 = (casadi_real)0.625 * v154;
  const casadi_real v161 = v157 - v158;
  const casadi_real v162 = v159 + v161;
  const casadi_real v163 = v162 - v160;
  const casadi_real v164 = v155 + v163;
  const casadi_real v165 = v148 * v164;
  const casadi_real v166 = v142 * v142;
  const casadi_real v167 = v10 * v166;
  const casadi_real v168 = v148 * v148;
  const casadi_real v169 = v147 * v168;
  const casadi_real v170 = (casadi_real)0.5 * v150;
  const casadi_real v171 = v170 - v149;
  const casadi_real v172 = v171 - v165;
  const casadi_real v173 = (casadi_real)0.5 - v167;
  const casadi_real v174 = v173 - v169;
  const casadi_real v175 = (casadi_real)1.0 / v174;
  const casadi_real v176 = v172 * v175;
  const casadi_real v177 = v148 * v176;
  const casadi_real v178 = (casadi_real)1.0 / v147;
  const casadi_real v179 = v164 * v178;
  const casadi_real v180 = v177 - v179;
  const casadi_real v181 = v141 * v180;
  const casadi_real v182 = v142 * v176;
  const casadi_real v183 = v140 - v182;
  const casadi_real v184 = v183 - v181;
  const casadi_real v185 = v0 * v184;
  const casadi_real v187 = v3 * (casadi_real)2.0;
  const casadi_real v188 = v185 + v187;
  const casadi_real v189 = v0 * v36;
  const casadi_real v190 = v4 * (casadi_real)2.0;
  const casadi_real v191 = v189 + v190;
  const casadi_real v192 = (casadi_real)0.5 * v189;
  const casadi_real v193 = arm2r_rk4_fast_sin_small(v192);
  const casadi_real v194 = arm2r_rk4_fast_cosm1_small(v192);
  const casadi_real v195 = v5 * v194;
  const casadi_real v196 = v13 * v193;
  const casadi_real v197 = v5 + v195;
  const casadi_real v198 = v197 - v196;
  const casadi_real v199 = v0 * v31;
  const casadi_real v200 = (casadi_real)1.25 * v198;
  const casadi_real v201 = (casadi_real)3.6343750000000004 + v200;
  const casadi_real v202 = v6 * (casadi_real)2.0;
  const casadi_real v203 = v199 + v202;
  const casadi_real v204 = v201 * v203;
  const casadi_real v205 = v0 * v65;
  const casadi_real v206 = v12 * (casadi_real)2.0;
  const casadi_real v207 = v205 + v206;
  const casadi_real v208 = v13 * v194;
  const casadi_real v209 = v5 * v193;
  const casadi_real v210 = v188 * v188;
  const casadi_real v211 = v13 + v208;
  const casadi_real v212 = v209 + v211;
  const casadi_real v213 = v210 * v212;
  const casadi_real v214 = (casadi_real)0.625 * v198;
  const casadi_real v215 = (casadi_real)0.4197916666666667 + v214;
  const casadi_real v216 = v203 * v215;
  const casadi_real v218 = v191 * (casadi_real)1191.0669975186104;
  const casadi_real v219 = v207 * (casadi_real)1191.0669975186104;
  const casadi_real v221 = v213 * (casadi_real)0.3722084367245657;
  const casadi_real v223 = v216 * (casadi_real)1.1910669975186103;
  const casadi_real v224 = v219 - v218;
  const casadi_real v225 = v224 - v223;
  const casadi_real v226 = v225 - v221;
  const casadi_real v227 = v215 * v226;
  const casadi_real v228 = v0 * v105;
  const casadi_real v229 = v31 * (casadi_real)2.0;
  const casadi_real v230 = v228 + v229;
  const casadi_real v231 = v188 * v230;
  const casadi_real v232 = v203 * v203;
  const casadi_real v233 = v231 + v232;
  const casadi_real v234 = v212 * v233;
  const casadi_real v235 = v0 * v180;
  const casadi_real v236 = v36 * (casadi_real)2.0;
  const casadi_real v237 = v235 + v236;
  const casadi_real v238 = v198 * v237;
  const casadi_real v239 = v188 * v203;
  const casadi_real v240 = v238 * v239;
  const casadi_real v241 = v198 * v226;
  const casadi_real v242 = v212 * v237;
  const casadi_real v243 = v237 * v242;
  const casadi_real v245 = v243 * (casadi_real)0.25;
  const casadi_real v246 = v241 - v245;
  const casadi_real v247 = v210 * v246;
  const casadi_real v248 = v230 * v242;
  const casadi_real v249 = v237 * v238;
  const casadi_real v250 = v212 * v226;
  const casadi_real v251 = (casadi_real)0.25 * v249;
  const casadi_real v252 = v250 + v251;
  const casadi_real v253 = v203 * v252;
  const casadi_real v254 = in2[9];
  const casadi_real v255 = in2[1];
  const casadi_real v256 = (casadi_real)2.0 * v255;
  const casadi_real v257 = v256 - v191;
  const casadi_real v258 = v51 * v257;
  const casadi_real v259 = in2[3];
  const casadi_real v260 = (casadi_real)2.0 * v259;
  const casadi_real v261 = v260 - v237;
  const casadi_real v262 = v55 * v261;
  const casadi_real v263 = in2[5];
  const casadi_real v264 = v263 - v226;
  const casadi_real v265 = v59 * v264;
  const casadi_real v266 = in2[7];
  const casadi_real v267 = v0 * v176;
  const casadi_real v268 = v65 * (casadi_real)2.0;
  const casadi_real v269 = v267 + v268;
  const casadi_real v270 = v212 * v239;
  const casadi_real v271 = v210 * v238;
  const casadi_real v272 = v203 * v242;
  const casadi_real v273 = v215 * v230;
  const casadi_real v274 = (casadi_real)1191.0669975186104 * v237;
  const casadi_real v275 = (casadi_real)1191.0669975186104 * v269;
  const casadi_real v277 = v270 * (casadi_real)0.7444168734491314;
  const casadi_real v279 = v271 * (casadi_real)0.18610421836228286;
  const casadi_real v280 = (casadi_real)0.3722084367245657 * v272;
  const casadi_real v281 = (casadi_real)1.1910669975186103 * v273;
  const casadi_real v282 = v266 + v281;
  const casadi_real v283 = v282 - v275;
  const casadi_real v284 = v274 + v283;
  const casadi_real v285 = v284 - v280;
  const casadi_real v286 = v277 + v285;
  const casadi_real v287 = v279 + v286;
  const casadi_real v288 = v63 * v287;
  const casadi_real v289 = in2[8];
  const casadi_real v290 = in2[0];
  const casadi_real v291 = v0 * v3;
  const casadi_real v292 = (casadi_real)0.5 * v291;
  const casadi_real v293 = v290 - v87;
  const casadi_real v294 = v293 - v292;
  const casadi_real v295 = v85 * v294;
  const casadi_real v296 = in2[2];
  const casadi_real v297 = (casadi_real)2.0 * v296;
  const casadi_real v298 = v297 - v188;
  const casadi_real v299 = v90 * v298;
  const casadi_real v300 = in2[4];
  const casadi_real v301 = (casadi_real)2.0 * v300;
  const casadi_real v302 = v301 - v203;
  const casadi_real v303 = v94 * v302;
  const casadi_real v304 = in2[6];
  const casadi_real v305 = (casadi_real)2.0 * v304;
  const casadi_real v306 = v305 - v230;
  const casadi_real v307 = v98 * v306;
  const casadi_real v308 = (casadi_real)2.0 * v289;
  const casadi_real v309 = (casadi_real)2.0 * v295;
  const casadi_real v310 = v303 + v308;
  const casadi_real v311 = v309 + v310;
  const casadi_real v312 = v307 + v311;
  const casadi_real v313 = v299 + v312;
  const casadi_real v314 = v215 * v313;
  const casadi_real v316 = v234 * (casadi_real)0.0003125;
  const casadi_real v317 = v240 * (casadi_real)0.0003125;
  const casadi_real v319 = v247 * (casadi_real)0.00015625;
  const casadi_real v320 = v248 * (casadi_real)0.0003125;
  const casadi_real v321 = v253 * (casadi_real)0.0003125;
  const casadi_real v322 = (casadi_real)0.0004197916666666667 * v254;
  const casadi_real v324 = v258 * (casadi_real)0.00020989583333333334;
  const casadi_real v325 = v262 * (casadi_real)0.00020989583333333334;
  const casadi_real v326 = (casadi_real)0.0004197916666666667 * v265;
  const casadi_real v327 = (casadi_real)0.0004197916666666667 * v288;
  const casadi_real v329 = v314 * (casadi_real)0.0005;
  const casadi_real v330 = v322 + v324;
  const casadi_real v331 = v330 - v320;
  const casadi_real v332 = v325 + v331;
  const casadi_real v333 = v317 + v332;
  const casadi_real v334 = v226 + v316;
  const casadi_real v335 = v329 + v333;
  const casadi_real v336 = v334 + v335;
  const casadi_real v337 = v326 + v327;
  const casadi_real v338 = v319 + v336;
  const casadi_real v339 = v337 - v321;
  const casadi_real v340 = v338 + v339;
  const casadi_real v341 = (casadi_real)2.0 * v227;
  const casadi_real v342 = v204 + v341;
  const casadi_real v343 = v340 + v342;
  const casadi_real v344 = (casadi_real)1.0 / v201;
  const casadi_real v345 = v343 * v344;
  const casadi_real v346 = v215 / v201;
  const casadi_real v347 = (casadi_real)0.5 / v201;
  const casadi_real v348 = v346 * v347;
  const casadi_real v349 = v201 * v348;
  const casadi_real v350 = v346 * v346;
  const casadi_real v351 = v201 * v350;
  const casadi_real v352 = (casadi_real)0.4197916666666667 - v351;
  const casadi_real v353 = v349 / v352;
  const casadi_real v354 = v343 * v347;
  const casadi_real v355 = v188 + v237;
  const casadi_real v356 = v188 * v355;
  const casadi_real v357 = v212 * v356;
  const casadi_real v358 = v188 * v242;
  const casadi_real v359 = v343 * v346;
  const casadi_real v360 = (casadi_real)1000.0 * v191;
  const casadi_real v361 = (casadi_real)1000.0 * v207;
  const casadi_real v363 = v357 * (casadi_real)0.3125;
  const casadi_real v364 = v358 * (casadi_real)0.3125;
  const casadi_real v365 = v360 - v361;
  const casadi_real v366 = v365 - v364;
  const casadi_real v367 = v363 + v366;
  const casadi_real v368 = v359 + v367;
  const casadi_real v369 = v353 * v368;
  const casadi_real v370 = v347 * v347;
  const casadi_real v371 = v201 * v370;
  const casadi_real v372 = v353 * v353;
  const casadi_real v373 = v352 * v372;
  const casadi_real v374 = (casadi_real)0.5 * v203;
  const casadi_real v375 = v340 + v374;
  const casadi_real v376 = v375 - v354;
  const casadi_real v377 = v376 - v369;
  const casadi_real v378 = (casadi_real)0.5 - v371;
  const casadi_real v379 = v378 - v373;
  const casadi_real v380 = (casadi_real)1.0 / v379;
  const casadi_real v381 = v377 * v380;
  const casadi_real v382 = v353 * v381;
  const casadi_real v383 = (casadi_real)1.0 / v352;
  const casadi_real v384 = v368 * v383;
  const casadi_real v385 = v382 - v384;
  const casadi_real v386 = v346 * v385;
  const casadi_real v387 = v347 * v381;
  const casadi_real v388 = v345 - v387;
  const casadi_real v389 = v388 - v386;
  const casadi_real v390 = v0 * v389;
  const casadi_real v392 = v3 * (casadi_real)4.0;
  const casadi_real v393 = v390 + v392;
  const casadi_real v394 = v0 * v237;
  const casadi_real v395 = v4 * (casadi_real)4.0;
  const casadi_real v396 = v394 + v395;
  const casadi_real v397 = (casadi_real)0.25 * v394;
  const casadi_real v398 = arm2r_rk4_fast_sin_small(v397);
  const casadi_real v399 = arm2r_rk4_fast_cosm1_small(v397);
  const casadi_real v400 = v5 * v399;
  const casadi_real v401 = v13 * v398;
  const casadi_real v402 = v5 + v400;
  const casadi_real v403 = v402 - v401;
  const casadi_real v404 = v0 * v230;
  const casadi_real v405 = (casadi_real)1.25 * v403;
  const casadi_real v406 = (casadi_real)3.6343750000000004 + v405;
  const casadi_real v407 = v6 * (casadi_real)4.0;
  const casadi_real v408 = v404 + v407;
  const casadi_real v409 = v406 * v408;
  const casadi_real v410 = v0 * v269;
  const casadi_real v411 = v12 * (casadi_real)4.0;
  const casadi_real v412 = v410 + v411;
  const casadi_real v413 = v13 * v399;
  const casadi_real v414 = v5 * v398;
  const casadi_real v415 = v393 * v393;
  const casadi_real v416 = v13 + v413;
  const casadi_real v417 = v414 + v416;
  const casadi_real v418 = v415 * v417;
  const casadi_real v419 = (casadi_real)0.625 * v403;
  const casadi_real v420 = (casadi_real)0.4197916666666667 + v419;
  const casadi_real v421 = v408 * v420;
  const casadi_real v423 = v396 * (casadi_real)595.5334987593052;
  const casadi_real v424 = v412 * (casadi_real)595.5334987593052;
  const casadi_real v426 = v418 * (casadi_real)0.09305210918114143;
  const casadi_real v428 = v421 * (casadi_real)0.5955334987593052;
  const casadi_real v429 = v424 - v423;
  const casadi_real v430 = v429 - v428;
  const casadi_real v431 = v430 - v426;
  const casadi_real v432 = v420 * v431;
  const casadi_real v433 = v0 * v313;
  const casadi_real v434 = v31 * (casadi_real)4.0;
  const casadi_real v435 = v433 + v434;
  const casadi_real v436 = v393 * v435;
  const casadi_real v437 = v408 * v408;
  const casadi_real v438 = v436 + v437;
  const casadi_real v439 = v417 * v438;
  const casadi_real v440 = v0 * v385;
  const casadi_real v441 = v36 * (casadi_real)4.0;
  const casadi_real v442 = v440 + v441;
  const casadi_real v443 = v403 * v442;
  const casadi_real v444 = v393 * v408;
  const casadi_real v445 = v443 * v444;
  const casadi_real v446 = v403 * v431;
  const casadi_real v447 = v417 * v442;
  const casadi_real v448 = v442 * v447;
  const casadi_real v450 = v448 * (casadi_real)0.0625;
  const casadi_real v451 = v446 - v450;
  const casadi_real v452 = v415 * v451;
  const casadi_real v453 = v435 * v447;
  const casadi_real v454 = v442 * v443;
  const casadi_real v455 = v417 * v431;
  const casadi_real v456 = (casadi_real)0.0625 * v454;
  const casadi_real v457 = v455 + v456;
  const casadi_real v458 = v408 * v457;
  const casadi_real v459 = v255 * (casadi_real)4.0;
  const casadi_real v460 = v459 - v396;
  const casadi_real v461 = v51 * v460;
  const casadi_real v462 = v259 * (casadi_real)4.0;
  const casadi_real v463 = v462 - v442;
  const casadi_real v464 = v55 * v463;
  const casadi_real v465 = v263 - v431;
  const casadi_real v466 = v59 * v465;
  const casadi_real v467 = v0 * v381;
  const casadi_real v468 = v65 * (casadi_real)4.0;
  const casadi_real v469 = v467 + v468;
  const casadi_real v470 = v417 * v444;
  const casadi_real v471 = v415 * v443;
  const casadi_real v472 = v408 * v447;
  const casadi_real v473 = v420 * v435;
  const casadi_real v474 = (casadi_real)595.5334987593052 * v442;
  const casadi_real v475 = (casadi_real)595.5334987593052 * v469;
  const casadi_real v476 = (casadi_real)0.18610421836228286 * v470;
  const casadi_real v478 = v471 * (casadi_real)0.023263027295285357;
  const casadi_real v479 = (casadi_real)0.09305210918114143 * v472;
  const casadi_real v480 = (casadi_real)0.5955334987593052 * v473;
  const casadi_real v481 = v266 + v480;
  const casadi_real v482 = v481 - v475;
  const casadi_real v483 = v474 + v482;
  const casadi_real v484 = v483 - v479;
  const casadi_real v485 = v476 + v484;
  const casadi_real v486 = v478 + v485;
  const casadi_real v487 = v63 * v486;
  const casadi_real v488 = v0 * v188;
  const casadi_real v489 = (casadi_real)0.25 * v488;
  const casadi_real v490 = v293 - v489;
  const casadi_real v491 = v85 * v490;
  const casadi_real v492 = v296 * (casadi_real)4.0;
  const casadi_real v493 = v492 - v393;
  const casadi_real v494 = v90 * v493;
  const casadi_real v495 = v300 * (casadi_real)4.0;
  const casadi_real v496 = v495 - v408;
  const casadi_real v497 = v94 * v496;
  const casadi_real v498 = v304 * (casadi_real)4.0;
  const casadi_real v499 = v498 - v435;
  const casadi_real v500 = v98 * v499;
  const casadi_real v501 = v289 * (casadi_real)4.0;
  const casadi_real v502 = (casadi_real)4.0 * v491;
  const casadi_real v503 = v497 + v501;
  const casadi_real v504 = v502 + v503;
  const casadi_real v505 = v500 + v504;
  const casadi_real v506 = v494 + v505;
  const casadi_real v507 = v420 * v506;
  const casadi_real v509 = v439 * (casadi_real)7.8125e-05;
  const casadi_real v511 = v445 * (casadi_real)3.90625e-05;
  const casadi_real v512 = v452 * (casadi_real)3.90625e-05;
  const casadi_real v513 = v453 * (casadi_real)7.8125e-05;
  const casadi_real v514 = (casadi_real)0.00015625 * v458;
  const casadi_real v516 = v461 * (casadi_real)0.00010494791666666667;
  const casadi_real v517 = v464 * (casadi_real)0.00010494791666666667;
  const casadi_real v518 = (casadi_real)0.0004197916666666667 * v466;
  const casadi_real v519 = (casadi_real)0.0004197916666666667 * v487;
  const casadi_real v521 = v507 * (casadi_real)0.00025;
  const casadi_real v522 = v322 + v516;
  const casadi_real v523 = v522 - v513;
  const casadi_real v524 = v517 + v523;
  const casadi_real v525 = v511 + v524;
  const casadi_real v526 = v431 + v509;
  const casadi_real v527 = v521 + v525;
  const casadi_real v528 = v526 + v527;
  const casadi_real v529 = v518 + v519;
  const casadi_real v530 = v512 + v528;
  const casadi_real v531 = v529 - v514;
  const casadi_real v532 = v530 + v531;
  const casadi_real v533 = (casadi_real)0.5 * v409;
  const casadi_real v534 = (casadi_real)2.0 * v432;
  const casadi_real v535 = v533 + v534;
  const casadi_real v536 = v532 + v535;
  const casadi_real v537 = (casadi_real)1.0 / v406;
  const casadi_real v538 = v536 * v537;
  const casadi_real v539 = v420 / v406;
  const casadi_real v540 = (casadi_real)0.5 / v406;
  const casadi_real v541 = v539 * v540;
  const casadi_real v542 = v406 * v541;
  const casadi_real v543 = v539 * v539;
  const casadi_real v544 = v406 * v543;
  const casadi_real v545 = (casadi_real)0.4197916666666667 - v544;
  const casadi_real v546 = v542 / v545;
  const casadi_real v547 = v536 * v540;
  const casadi_real v548 = v393 + v442;
  const casadi_real v549 = v393 * v548;
  const casadi_real v550 = v417 * v549;
  const casadi_real v551 = v393 * v447;
  const casadi_real v552 = v536 * v539;
  const casadi_real v554 = v396 * (casadi_real)500.0;
  const casadi_real v555 = v412 * (casadi_real)500.0;
  const casadi_real v557 = v550 * (casadi_real)0.078125;
  const casadi_real v558 = v551 * (casadi_real)0.078125;
  const casadi_real v559 = v554 - v555;
  const casadi_real v560 = v559 - v558;
  const casadi_real v561 = v557 + v560;
  const casadi_real v562 = v552 + v561;
  const casadi_real v563 = v546 * v562;
  const casadi_real v564 = v540 * v540;
  const casadi_real v565 = v406 * v564;
  const casadi_real v566 = v546 * v546;
  const casadi_real v567 = v545 * v566;
  const casadi_real v568 = (casadi_real)0.25 * v408;
  const casadi_real v569 = v532 + v568;
  const casadi_real v570 = v569 - v547;
  const casadi_real v571 = v570 - v563;
  const casadi_real v572 = (casadi_real)0.5 - v565;
  const casadi_real v573 = v572 - v567;
  const casadi_real v574 = (casadi_real)1.0 / v573;
  const casadi_real v575 = v571 * v574;
  const casadi_real v576 = v546 * v575;
  const casadi_real v577 = (casadi_real)1.0 / v545;
  const casadi_real v578 = v562 * v577;
  const casadi_real v579 = v576 - v578;
  const casadi_real v580 = v539 * v579;
  const casadi_real v581 = v540 * v575;
  const casadi_real v582 = v538 - v581;
  const casadi_real v583 = v582 - v580;
  const casadi_real v584 = v0 * v583;
  const casadi_real v585 = v187 + v584;
  const casadi_real v586 = (casadi_real)2.0 * v188;
  const casadi_real v587 = v187 + v586;
  const casadi_real v588 = v393 + v587;
  const casadi_real v589 = v585 + v588;
  const casadi_real v590 = v2 * v589;
  const casadi_real v591 = (casadi_real)0.5 * v590;
  const casadi_real v592 = v0 * v579;
  const casadi_real v593 = v236 + v592;
  const casadi_real v594 = (casadi_real)2.0 * v237;
  const casadi_real v595 = v236 + v594;
  const casadi_real v596 = v442 + v595;
  const casadi_real v597 = v593 + v596;
  const casadi_real v598 = v2 * v597;
  const casadi_real v599 = (casadi_real)0.5 * v598;
  const casadi_real v600 = v0 * v575;
  const casadi_real v601 = v268 + v600;
  const casadi_real v602 = (casadi_real)2.0 * v269;
  const casadi_real v603 = v268 + v602;
  const casadi_real v604 = v469 + v603;
  const casadi_real v605 = v601 + v604;
  const casadi_real v606 = v2 * v605;
  const casadi_real v607 = (casadi_real)0.5 * v606;
  const casadi_real v608 = v0 * v442;
  const casadi_real v609 = v395 + v608;
  const casadi_real v610 = (casadi_real)0.25 * v608;
  const casadi_real v611 = arm2r_rk4_fast_sin_small(v610);
  const casadi_real v612 = arm2r_rk4_fast_cosm1_small(v610);
  const casadi_real v613 = v5 * v612;
  const casadi_real v614 = v13 * v611;
  const casadi_real v615 = v5 + v613;
  const casadi_real v616 = v615 - v614;
  const casadi_real v617 = v0 * v435;
  const casadi_real v618 = (casadi_real)1.25 * v616;
  const casadi_real v619 = (casadi_real)3.6343750000000004 + v618;
  const casadi_real v620 = v407 + v617;
  const casadi_real v621 = v619 * v620;
  const casadi_real v622 = v0 * v469;
  const casadi_real v623 = v411 + v622;
  const casadi_real v624 = v13 * v612;
  const casadi_real v625 = v5 * v611;
  const casadi_real v626 = v585 * v585;
  const casadi_real v627 = v13 + v624;
  const casadi_real v628 = v625 + v627;
  const casadi_real v629 = v626 * v628;
  const casadi_real v630 = (casadi_real)0.625 * v616;
  const casadi_real v631 = (casadi_real)0.4197916666666667 + v630;
  const casadi_real v632 = v620 * v631;
  const casadi_real v633 = (casadi_real)595.5334987593052 * v609;
  const casadi_real v634 = (casadi_real)595.5334987593052 * v623;
  const casadi_real v635 = (casadi_real)0.3722084367245657 * v629;
  const casadi_real v636 = (casadi_real)0.5955334987593052 * v632;
  const casadi_real v637 = v634 - v633;
  const casadi_real v638 = v637 - v636;
  const casadi_real v639 = v638 - v635;
  const casadi_real v640 = v631 * v639;
  const casadi_real v641 = v0 * v506;
  const casadi_real v642 = v434 + v641;
  const casadi_real v643 = v585 * v642;
  const casadi_real v644 = v620 * v620;
  const casadi_real v645 = (casadi_real)0.5 * v644;
  const casadi_real v646 = v643 + v645;
  const casadi_real v647 = v628 * v646;
  const casadi_real v648 = v593 * v616;
  const casadi_real v649 = v585 * v620;
  const casadi_real v650 = v648 * v649;
  const casadi_real v651 = v616 * v639;
  const casadi_real v652 = v593 * v628;
  const casadi_real v653 = v593 * v652;
  const casadi_real v654 = (casadi_real)0.25 * v653;
  const casadi_real v655 = v651 - v654;
  const casadi_real v656 = v626 * v655;
  const casadi_real v657 = v642 * v652;
  const casadi_real v658 = v593 * v648;
  const casadi_real v659 = v628 * v639;
  const casadi_real v660 = (casadi_real)0.25 * v658;
  const casadi_real v661 = v659 + v660;
  const casadi_real v662 = v620 * v661;
  const casadi_real v663 = in3[9];
  const casadi_real v664 = in3[1];
  const casadi_real v665 = (casadi_real)4.0 * v664;
  const casadi_real v666 = v665 - v609;
  const casadi_real v667 = v51 * v666;
  const casadi_real v668 = in3[3];
  const casadi_real v669 = (casadi_real)2.0 * v668;
  const casadi_real v670 = v669 - v593;
  const casadi_real v671 = v55 * v670;
  const casadi_real v672 = in3[5];
  const casadi_real v673 = v672 - v639;
  const casadi_real v674 = v59 * v673;
  const casadi_real v675 = in3[7];
  const casadi_real v676 = v628 * v649;
  const casadi_real v677 = v626 * v648;
  const casadi_real v678 = v620 * v652;
  const casadi_real v679 = v631 * v642;
  const casadi_real v680 = (casadi_real)1191.0669975186104 * v593;
  const casadi_real v681 = (casadi_real)1191.0669975186104 * v601;
  const casadi_real v682 = (casadi_real)0.3722084367245657 * v676;
  const casadi_real v683 = (casadi_real)0.18610421836228286 * v677;
  const casadi_real v684 = (casadi_real)0.18610421836228286 * v678;
  const casadi_real v685 = (casadi_real)0.5955334987593052 * v679;
  const casadi_real v686 = v675 + v685;
  const casadi_real v687 = v686 - v681;
  const casadi_real v688 = v680 + v687;
  const casadi_real v689 = v688 - v684;
  const casadi_real v690 = v682 + v689;
  const casadi_real v691 = v683 + v690;
  const casadi_real v692 = v63 * v691;
  const casadi_real v693 = in3[8];
  const casadi_real v694 = in3[0];
  const casadi_real v695 = v0 * v393;
  const casadi_real v696 = (casadi_real)0.25 * v695;
  const casadi_real v697 = v694 - v87;
  const casadi_real v698 = v697 - v696;
  const casadi_real v699 = v85 * v698;
  const casadi_real v700 = in3[2];
  const casadi_real v701 = (casadi_real)2.0 * v700;
  const casadi_real v702 = v701 - v585;
  const casadi_real v703 = v90 * v702;
  const casadi_real v704 = in3[4];
  const casadi_real v705 = (casadi_real)4.0 * v704;
  const casadi_real v706 = v705 - v620;
  const casadi_real v707 = v94 * v706;
  const casadi_real v708 = in3[6];
  const casadi_real v709 = (casadi_real)4.0 * v708;
  const casadi_real v710 = v709 - v642;
  const casadi_real v711 = v98 * v710;
  const casadi_real v712 = (casadi_real)4.0 * v693;
  const casadi_real v713 = (casadi_real)4.0 * v699;
  const casadi_real v714 = (casadi_real)2.0 * v703;
  const casadi_real v715 = v707 + v712;
  const casadi_real v716 = v713 + v715;
  const casadi_real v717 = v711 + v716;
  const casadi_real v718 = v714 + v717;
  const casadi_real v719 = v631 * v718;
  const casadi_real v720 = (casadi_real)0.00015625 * v647;
  const casadi_real v721 = (casadi_real)0.00015625 * v650;
  const casadi_real v722 = (casadi_real)0.00015625 * v656;
  const casadi_real v723 = (casadi_real)0.00015625 * v657;
  const casadi_real v724 = (casadi_real)0.00015625 * v662;
  const casadi_real v725 = (casadi_real)0.0004197916666666667 * v663;
  const casadi_real v726 = (casadi_real)0.00010494791666666667 * v667;
  const casadi_real v727 = (casadi_real)0.00020989583333333334 * v671;
  const casadi_real v728 = (casadi_real)0.0004197916666666667 * v674;
  const casadi_real v729 = (casadi_real)0.0004197916666666667 * v692;
  const casadi_real v730 = (casadi_real)0.00025 * v719;
  const casadi_real v731 = v725 + v726;
  const casadi_real v732 = v731 - v723;
  const casadi_real v733 = v727 + v732;
  const casadi_real v734 = v721 + v733;
  const casadi_real v735 = v639 + v720;
  const casadi_real v736 = v734 + v735;
  const casadi_real v737 = v730 + v736;
  const casadi_real v738 = v728 + v729;
  const casadi_real v739 = v722 + v737;
  const casadi_real v740 = v738 - v724;
  const casadi_real v741 = v739 + v740;
  const casadi_real v742 = (casadi_real)0.5 * v621;
  const casadi_real v743 = (casadi_real)2.0 * v640;
  const casadi_real v744 = v742 + v743;
  const casadi_real v745 = v741 + v744;
  const casadi_real v746 = (casadi_real)1.0 / v619;
  const casadi_real v747 = v745 * v746;
  const casadi_real v748 = v631 / v619;
  const casadi_real v749 = (casadi_real)0.5 / v619;
  const casadi_real v750 = v748 * v749;
  const casadi_real v751 = v619 * v750;
  const casadi_real v752 = v748 * v748;
  const casadi_real v753 = v619 * v752;
  const casadi_real v754 = (casadi_real)0.4197916666666667 - v753;
  const casadi_real v755 = v751 / v754;
  const casadi_real v756 = v745 * v749;
  const casadi_real v757 = v585 + v593;
  const casadi_real v758 = v585 * v757;
  const casadi_real v759 = v628 * v758;
  const casadi_real v760 = v585 * v652;
  const casadi_real v761 = v745 * v748;
  const casadi_real v762 = (casadi_real)500.0 * v609;
  const casadi_real v763 = (casadi_real)500.0 * v623;
  const casadi_real v764 = (casadi_real)0.3125 * v759;
  const casadi_real v765 = (casadi_real)0.3125 * v760;
  const casadi_real v766 = v762 - v763;
  const casadi_real v767 = v766 - v765;
  const casadi_real v768 = v764 + v767;
  const casadi_real v769 = v761 + v768;
  const casadi_real v770 = v755 * v769;
  const casadi_real v771 = v749 * v749;
  const casadi_real v772 = v619 * v771;
  const casadi_real v773 = v755 * v755;
  const casadi_real v774 = v754 * v773;
  const casadi_real v775 = (casadi_real)0.25 * v620;
  const casadi_real v776 = v741 + v775;
  const casadi_real v777 = v776 - v756;
  const casadi_real v778 = v777 - v770;
  const casadi_real v779 = (casadi_real)0.5 - v772;
  const casadi_real v780 = v779 - v774;
  const casadi_real v781 = (casadi_real)1.0 / v780;
  const casadi_real v782 = v778 * v781;
  const casadi_real v783 = v755 * v782;
  const casadi_real v784 = (casadi_real)1.0 / v754;
  const casadi_real v785 = v769 * v784;
  const casadi_real v786 = v783 - v785;
  const casadi_real v787 = v748 * v786;
  const casadi_real v788 = v749 * v782;
  const casadi_real v789 = v184 * (casadi_real)2.0;
  const casadi_real v790 = (casadi_real)2.0 * v389;
  const casadi_real v791 = (casadi_real)2.0 * v583;
  const casadi_real v792 = v789 + v790;
  const casadi_real v793 = v791 + v792;
  const casadi_real v794 = v747 + v793;
  const casadi_real v795 = v794 - v788;
  const casadi_real v796 = v795 - v787;
  const casadi_real v797 = v2 * v796;
  const casadi_real v798 = (casadi_real)0.5 * v797;
  const casadi_real v799 = (casadi_real)0.5 * v786;
  const casadi_real v800 = v180 + v385;
  const casadi_real v801 = v579 + v800;
  const casadi_real v802 = v799 + v801;
  const casadi_real v803 = v2 * v802;
  const casadi_real v804 = (casadi_real)0.5 * v782;
  const casadi_real v805 = v176 + v381;
  const casadi_real v806 = v575 + v805;
  const casadi_real v807 = v804 + v806;
  const casadi_real v808 = v2 * v807;
  const casadi_real v809 = (casadi_real)0.5 * v435;
  const casadi_real v810 = (casadi_real)0.25 * v642;
  const casadi_real v811 = v31 + v230;
  const casadi_real v812 = v809 + v811;
  const casadi_real v813 = v810 + v812;
  const casadi_real v814 = v2 * v813;
  const casadi_real v815 = (casadi_real)0.5 * v506;
  const casadi_real v816 = (casadi_real)0.25 * v718;
  const casadi_real v817 = v105 + v313;
  const casadi_real v818 = v815 + v817;
  const casadi_real v819 = v816 + v818;
  const casadi_real v820 = v2 * v819;
  const casadi_real v821 = v41 * v151;
  const casadi_real v822 = (casadi_real)0.625 * v821;
  const casadi_real v823 = v160 + v822;
  const casadi_real v824 = v137 - v823;
  const casadi_real v826 = v16 * (casadi_real)2000.0;
  const casadi_real v827 = v150 + v826;
  const casadi_real v828 = (casadi_real)0.5 * v827;
  out0[0] = v591;
  out0[1] = v599;
  out0[2] = v607;
  out0[3] = v798;
  out0[4] = v803;
  out0[5] = v808;
  out0[6] = v814;
  out0[7] = v820;
  out1[0] = v824;
  out1[1] = v828;
}

#define MX(s) arm2r_##s
#define MX_N ARM2R_N
#define MX_NX ARM2R_NX
#define MX_NXI ARM2R_NXI
#define MX_NS ARM2R_NS
#define MX_L ARM2R_L
#define MX_NREF ARM2R_NREF
#define MX_STEP_SZ_ARG ARM2R_STEP_SZ_ARG
#define MX_STEP_SZ_RES ARM2R_STEP_SZ_RES
#define MX_STEP_SZ_W ARM2R_STEP_SZ_W
#define MX_ROLLOUT_SZ_IW ARM2R_ROLLOUT_SZ_IW
#define MX_ROLLOUT_SZ_W ARM2R_ROLLOUT_SZ_W
#define MX_FAULT_NONE ARM2R_FAULT_NONE
#define MX_FAULT_NONFINITE ARM2R_FAULT_NONFINITE
#define MX_FAULT_BOUND ARM2R_FAULT_BOUND
#define MX_FAULT_REFERENCE ARM2R_FAULT_REFERENCE
#define MX_FAULT_SINGULAR ARM2R_FAULT_SINGULAR
#define MX_FAULT_SETTINGS ARM2R_FAULT_SETTINGS
#define MX_FAULT_RANGE ARM2R_FAULT_RANGE
#define MX_PROBE(X) (((X[0] * 0 + X[1] * 0) + (X[2] * 0 + X[3] * 0)) + ((X[4] * 0 + X[5] * 0) + (X[6] * 0 + X[7] * 0)))
#define MX_FUSED 1
#define MX_GUARD 0
#define MX_SINGULAR_RATIO 1e-06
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
#undef MX
#undef MX_N
#undef MX_NX
#undef MX_NXI
#undef MX_NS
#undef MX_L
#undef MX_NREF
#undef MX_STEP_SZ_ARG
#undef MX_STEP_SZ_RES
#undef MX_STEP_SZ_W
#undef MX_ROLLOUT_SZ_IW
#undef MX_ROLLOUT_SZ_W
#undef MX_FAULT_NONE
#undef MX_FAULT_NONFINITE
#undef MX_FAULT_BOUND
#undef MX_FAULT_REFERENCE
#undef MX_FAULT_SINGULAR
#undef MX_FAULT_SETTINGS
#undef MX_FAULT_RANGE
#undef MX_PROBE
#undef MX_FUSED
#undef MX_GUARD
#undef MX_SINGULAR_RATIO

/* ===================== mixedctl: arm2r sampled-data loop ===================== */
#include <stdint.h>
/* ARM2R: kinds 0 exact, 1 reduced, 2 rigid, 3 pd, 4 inverse, 5 passivity */
typedef int (*arm2r_fn)(const casadi_real** arg, casadi_real** res, casadi_int* iw,
    casadi_real* w, int mem);
static const arm2r_fn arm2r_kind_fn[6] = {arm2r_controller, arm2r_reduced_controller, arm2r_rigid_controller, arm2r_pd_controller, arm2r_inverse_controller, arm2r_passivity_controller};
static const arm2r_fn arm2r_kind_pred[6] = {arm2r_closed_loop, arm2r_reduced_closed_loop, 0, 0, arm2r_inverse_closed_loop, 0};
static const int arm2r_kind_windup[6] = {0, 0, 0, 0, 1, 0};
static const int arm2r_kind_chains[7] = {0, 1, 2, 2, 2, 4, 4};
static const int arm2r_chain_first[] = {0, 0, 0, 1};
static const int arm2r_chain_len[] = {2, 2, 1, 1};
static const int arm2r_link_of[] = {1};
static const int arm2r_is_elastic[] = {0, 1};
static const casadi_real arm2r_stiffness[] = {1000.0};
#define MX(s) arm2r_##s
#define MX_N 2
#define MX_NE 1
#define MX_NX 6
#define MX_NPOS 3
#define MX_NE1 1
#define MX_L 4
#define MX_NREF 10
#define MX_SC_T 0
#define MX_SC_N_SUB 1
#define MX_SC_EXACT 2
#define MX_SC_DELAY 3
#define MX_SC_ALPHA 4
#define MX_SC_SD_Q 5
#define MX_SC_SD_THETA 6
#define MX_SC_SD_QD 7
#define MX_SC_SD_THETAD 8
#define MX_SC_MIDPOINT 9
#define MX_SC_LINK_SRC 10
#define MX_SC_TAU_RES 11
#define MX_SC_TAU_SD 12
#define MX_SC_TAU_ALPHA 13
#define MX_SC_ESTIMATOR 14
#define MX_SC_RES_Q 15
#define MX_SC_RES_THETA 17
#define MX_SC_TAU_LIMIT 18
#define MX_SC_TAU_OFFSET 20
#define MX_SC_GAIN 21
#define MX_SC_P_EST 39
#define MX_READ_Q 0
#define MX_READ_THETA 2
#define MX_READ_TAU_J 3
#define MX_NREAD 4
#define MX_FAULT_NONE 0
#define MX_FAULT_NONFINITE 1
#define MX_FAULT_BOUND 2
#define MX_FAULT_REFERENCE 3
#define MX_FAULT_SINGULAR 4
#define MX_FAULT_SETTINGS 5
#define MX_FAULT_RANGE 6
#define MX_LINK_ENCODER 0
#define MX_LINK_TORQUE 1
#define MX_LINK_MOTOR 2
#define MX_NXI 2
#define MX_NS 8
#define MX_NKINDS 6
#define MX_SZ_ARG 7
#define MX_SZ_RES 4
#define MX_P_STRIDE 7
#define MX_P_STIFFNESS 3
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
#undef MX
#undef MX_N
#undef MX_NE
#undef MX_NX
#undef MX_NPOS
#undef MX_NE1
#undef MX_L
#undef MX_NREF
#undef MX_SC_T
#undef MX_SC_N_SUB
#undef MX_SC_EXACT
#undef MX_SC_DELAY
#undef MX_SC_ALPHA
#undef MX_SC_SD_Q
#undef MX_SC_SD_THETA
#undef MX_SC_SD_QD
#undef MX_SC_SD_THETAD
#undef MX_SC_MIDPOINT
#undef MX_SC_LINK_SRC
#undef MX_SC_TAU_RES
#undef MX_SC_TAU_SD
#undef MX_SC_TAU_ALPHA
#undef MX_SC_ESTIMATOR
#undef MX_SC_RES_Q
#undef MX_SC_RES_THETA
#undef MX_SC_TAU_LIMIT
#undef MX_SC_TAU_OFFSET
#undef MX_SC_GAIN
#undef MX_SC_P_EST
#undef MX_READ_Q
#undef MX_READ_THETA
#undef MX_READ_TAU_J
#undef MX_NREAD
#undef MX_FAULT_NONE
#undef MX_FAULT_NONFINITE
#undef MX_FAULT_BOUND
#undef MX_FAULT_REFERENCE
#undef MX_FAULT_SINGULAR
#undef MX_FAULT_SETTINGS
#undef MX_FAULT_RANGE
#undef MX_LINK_ENCODER
#undef MX_LINK_TORQUE
#undef MX_LINK_MOTOR
#undef MX_NXI
#undef MX_NS
#undef MX_NKINDS
#undef MX_SZ_ARG
#undef MX_SZ_RES
#undef MX_P_STRIDE
#undef MX_P_STIFFNESS

#endif /* part 0 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 1 /* model */
#undef CASADI_PREFIX
/* This file was automatically generated by CasADi 3.8.2.
 *  It consists of: 
 *   1) content generated by CasADi runtime: not copyrighted
 *   2) template code copied from CasADi source: permissively licensed (MIT-0)
 *   3) user code: owned by the user
 *
 */
#ifdef __cplusplus
extern "C" {
#endif

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) arm2r_model_ ## ID
#endif

#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE 0
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
static inline float mixedctl_sincosf(float x, int cosine) {
  (void)x; (void)cosine;
  float k, t, u, v, h, r, lo, z, s, c, p;
  int q;
  const float big = 1024.0f;
  const float xs = fabsf(x) < big ? x : 0.0f; /* no float-to-int overflow for large or NaN x */
  k = (xs * 6.36619772367581343076e-1f + 12582912.0f) - 12582912.0f; /* nearest q: x ~ q pi/2 */
  q = (int)k;
  t = xs - k * 1.5703125f; /* exact: k has at most 11 bits, pi/2's first part 8 */
  u = k * 4.837512969970703125e-4f; /* exact: 12 bits */
  v = k * 7.54978995489188216e-8f;
  h = t - u; /* the reduced angle as r + lo: the two roundings recovered */
  lo = (t - h) - u;
  r = h - v;
  lo += (h - r) - v;
  z = r * r;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r;
  s = r + (s + lo); /* sin(r + lo) = sin r + lo cos r, to the last bit */
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z;
  c = c * z - 0.5f * z + 1.0f - lo * r; /* cos(r + lo) = cos r - lo sin r */
  q += cosine; /* sin: s, c, -s, -c by quadrant; cos: the next quadrant's */
  p = (q & 1) ? c : s;
  if (q & 2) p = -p;
  if (!(fabsf(x) < big)) p = cosine ? cosf(x) : sinf(x); /* last: the shared part stays shared */
  return p;
}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
#define mixedctl_tan tanf
#define mixedctl_sqrt sqrtf
#define mixedctl_fabs fabsf
#define mixedctl_floor floorf
#define mixedctl_ceil ceilf
#define mixedctl_exp expf
#define mixedctl_log logf
#define mixedctl_pow powf
#define mixedctl_atan2 atan2f
#define mixedctl_asin asinf
#define mixedctl_acos acosf
#define mixedctl_atan atanf
#define mixedctl_tanh tanhf
#define mixedctl_sinh sinhf
#define mixedctl_cosh coshf
#define mixedctl_fmin fminf
#define mixedctl_fmax fmaxf
#define mixedctl_erf erff
#else
#ifndef casadi_real
#define casadi_real double
#endif
#define mixedctl_sin sin
#define mixedctl_cos cos
#define mixedctl_tan tan
#define mixedctl_sqrt sqrt
#define mixedctl_fabs fabs
#define mixedctl_floor floor
#define mixedctl_ceil ceil
#define mixedctl_exp exp
#define mixedctl_log log
#define mixedctl_pow pow
#define mixedctl_atan2 atan2
#define mixedctl_asin asin
#define mixedctl_acos acos
#define mixedctl_atan atan
#define mixedctl_tanh tanh
#define mixedctl_sinh sinh
#define mixedctl_cosh cosh
#define mixedctl_fmin fmin
#define mixedctl_fmax fmax
#define mixedctl_erf erf
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void arm2r_model_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int arm2r_model_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int arm2r_model_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {2, 1, 1};
static const casadi_int casadi_s1[3] = {3, 3, 1};

/* arm2r_M_mixed:(q[2])->(M_mixed[3x3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2;
  a0=3.6343750000000004e+00;
  a1=1.2500000000000000e+00;
  a2=arg[0]? arg[0][1] : 0;
  a2=mixedctl_cos(a2);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  a0=4.1979166666666667e-01;
  a1=6.2500000000000000e-01;
  a1=(a1*a2);
  a1=(a0+a1);
  if (res[0]!=0) res[0][1]=a1;
  a2=5.0000000000000000e-01;
  if (res[0]!=0) res[0][2]=a2;
  if (res[0]!=0) res[0][3]=a1;
  if (res[0]!=0) res[0][4]=a0;
  a0=0.;
  if (res[0]!=0) res[0][5]=a0;
  if (res[0]!=0) res[0][6]=a2;
  if (res[0]!=0) res[0][7]=a0;
  if (res[0]!=0) res[0][8]=a2;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_M_mixed(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_M_mixed_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_M_mixed_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_M_mixed_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_M_mixed_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_M_mixed_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_M_mixed_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_M_mixed_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_M_mixed_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_M_mixed_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "M_mixed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_M_mixed_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_M_mixed_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_M_mixed_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_M_mixed_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_n:(q[2],qd[2])->(n[2]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8;
  a0=2.5000000000000000e-01;
  a1=5.0000000000000000e-01;
  a2=arg[1]? arg[1][0] : 0;
  a3=(a1*a2);
  a4=5.;
  a5=arg[0]? arg[0][1] : 0;
  a5=mixedctl_sin(a5);
  a6=arg[1]? arg[1][1] : 0;
  a7=(a5*a6);
  a7=(a4*a7);
  a8=(a3*a7);
  a8=(a0*a8);
  a2=(a2+a6);
  a0=(a0*a2);
  a7=(a0*a7);
  a1=(a1*a7);
  a1=(a8+a1);
  a1=(-a1);
  if (res[0]!=0) res[0][0]=a1;
  a0=(a0*a3);
  a4=(a4*a0);
  a5=(a5*a4);
  a5=(a5-a8);
  if (res[0]!=0) res[0][1]=a5;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_n(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_n_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_n_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_n_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_n_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_n_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_n_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_n_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_n_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_n_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "n";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_n_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_n_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_n_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_n_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* part 1 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 2 /* controller */
#undef CASADI_PREFIX
/* This file was automatically generated by CasADi 3.8.2.
 *  It consists of: 
 *   1) content generated by CasADi runtime: not copyrighted
 *   2) template code copied from CasADi source: permissively licensed (MIT-0)
 *   3) user code: owned by the user
 *
 */
#ifdef __cplusplus
extern "C" {
#endif

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) arm2r_controller_ ## ID
#endif

#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE 0
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
static inline float mixedctl_sincosf(float x, int cosine) {
  (void)x; (void)cosine;
  float k, t, u, v, h, r, lo, z, s, c, p;
  int q;
  const float big = 1024.0f;
  const float xs = fabsf(x) < big ? x : 0.0f; /* no float-to-int overflow for large or NaN x */
  k = (xs * 6.36619772367581343076e-1f + 12582912.0f) - 12582912.0f; /* nearest q: x ~ q pi/2 */
  q = (int)k;
  t = xs - k * 1.5703125f; /* exact: k has at most 11 bits, pi/2's first part 8 */
  u = k * 4.837512969970703125e-4f; /* exact: 12 bits */
  v = k * 7.54978995489188216e-8f;
  h = t - u; /* the reduced angle as r + lo: the two roundings recovered */
  lo = (t - h) - u;
  r = h - v;
  lo += (h - r) - v;
  z = r * r;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r;
  s = r + (s + lo); /* sin(r + lo) = sin r + lo cos r, to the last bit */
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z;
  c = c * z - 0.5f * z + 1.0f - lo * r; /* cos(r + lo) = cos r - lo sin r */
  q += cosine; /* sin: s, c, -s, -c by quadrant; cos: the next quadrant's */
  p = (q & 1) ? c : s;
  if (q & 2) p = -p;
  if (!(fabsf(x) < big)) p = cosine ? cosf(x) : sinf(x); /* last: the shared part stays shared */
  return p;
}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
#define mixedctl_tan tanf
#define mixedctl_sqrt sqrtf
#define mixedctl_fabs fabsf
#define mixedctl_floor floorf
#define mixedctl_ceil ceilf
#define mixedctl_exp expf
#define mixedctl_log logf
#define mixedctl_pow powf
#define mixedctl_atan2 atan2f
#define mixedctl_asin asinf
#define mixedctl_acos acosf
#define mixedctl_atan atanf
#define mixedctl_tanh tanhf
#define mixedctl_sinh sinhf
#define mixedctl_cosh coshf
#define mixedctl_fmin fminf
#define mixedctl_fmax fmaxf
#define mixedctl_erf erff
#else
#ifndef casadi_real
#define casadi_real double
#endif
#define mixedctl_sin sin
#define mixedctl_cos cos
#define mixedctl_tan tan
#define mixedctl_sqrt sqrt
#define mixedctl_fabs fabs
#define mixedctl_floor floor
#define mixedctl_ceil ceil
#define mixedctl_exp exp
#define mixedctl_log log
#define mixedctl_pow pow
#define mixedctl_atan2 atan2
#define mixedctl_asin asin
#define mixedctl_acos acos
#define mixedctl_atan atan
#define mixedctl_tanh tanh
#define mixedctl_sinh sinh
#define mixedctl_cosh cosh
#define mixedctl_fmin fmin
#define mixedctl_fmax fmax
#define mixedctl_erf erf
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_copy CASADI_PREFIX(copy)
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_sq CASADI_PREFIX(sq)
#define casadi_zeros CASADI_PREFIX(zeros)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

void casadi_copy(const casadi_real* x, casadi_int n, casadi_real* y) {
  casadi_int i;
  if (y) {
    if (x) {
      for (i=0; i<n; ++i) *y++ = *x++;
    } else {
      for (i=0; i<n; ++i) *y++ = 0.;
    }
  }
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void arm2r_controller_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int arm2r_controller_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int arm2r_controller_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {2, 5, 1};
static const casadi_int casadi_s3[3] = {2, 4, 1};
static const casadi_int casadi_s4[3] = {8, 1, 1};
static const casadi_int casadi_s5[3] = {1, 1, 1};

static const casadi_real casadi_zeros[10] = 
  {0.};

/* arm2r_x_dot:(x[6],tau[2])->(x_dot[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a02=arg[1]? arg[1][0] : 0;
  a03=2.5000000000000000e-01;
  a04=5.0000000000000000e-01;
  a05=(a04*a00);
  a06=5.;
  a07=arg[0]? arg[0][1] : 0;
  a08=mixedctl_sin(a07);
  a09=(a08*a01);
  a09=(a06*a09);
  a10=(a05*a09);
  a10=(a03*a10);
  a00=(a00+a01);
  a03=(a03*a00);
  a09=(a03*a09);
  a09=(a04*a09);
  a09=(a10+a09);
  a02=(a02+a09);
  a09=3.6343750000000004e+00;
  a00=1.2500000000000000e+00;
  a01=mixedctl_cos(a07);
  a00=(a00*a01);
  a09=(a09+a00);
  a00=(a02/a09);
  a11=4.1979166666666667e-01;
  a12=6.2500000000000000e-01;
  a12=(a12*a01);
  a12=(a11+a12);
  a12=(a12/a09);
  a01=(a04/a09);
  a13=(a01*a12);
  a13=(a13*a09);
  a14=casadi_sq(a12);
  a14=(a14*a09);
  a11=(a11-a14);
  a13=(a13/a11);
  a14=arg[1]? arg[1][1] : 0;
  a15=1000.;
  a16=arg[0]? arg[0][2] : 0;
  a17=(a16-a07);
  a17=(a15*a17);
  a14=(a14-a17);
  a17=(a01*a02);
  a14=(a14-a17);
  a03=(a03*a05);
  a06=(a06*a03);
  a08=(a08*a06);
  a08=(a08-a10);
  a07=(a07-a16);
  a15=(a15*a07);
  a08=(a08+a15);
  a02=(a12*a02);
  a08=(a08+a02);
  a02=(a13*a08);
  a14=(a14-a02);
  a02=casadi_sq(a01);
  a02=(a02*a09);
  a04=(a04-a02);
  a02=casadi_sq(a13);
  a02=(a02*a11);
  a04=(a04-a02);
  a14=(a14/a04);
  a13=(a13*a14);
  a08=(a08/a11);
  a13=(a13-a08);
  a12=(a12*a13);
  a00=(a00-a12);
  a01=(a01*a14);
  a00=(a00-a01);
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a13;
  if (res[0]!=0) res[0][5]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_x_dot_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_x_dot_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_x_dot_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_x_dot_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_x_dot_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_x_dot_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_x_dot_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_x_dot_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_x_dot_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_x_dot_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_controller:(x[6],xi[2],ref[2x5],gains[2x4])->(tau[2],xi_dot[2]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[0]? arg[0][1] : 0;
  a03=mixedctl_cos(a02);
  a04=(a01*a03);
  a00=(a00+a04);
  a04=arg[1]? arg[1][0] : 0;
  a00=(a00*a04);
  a05=4.1979166666666667e-01;
  a06=6.2500000000000000e-01;
  a06=(a06*a03);
  a06=(a05+a06);
  a07=2.3821339950372207e+00;
  a08=1000.;
  a09=arg[0]? arg[0][2] : 0;
  a09=(a09-a02);
  a09=(a08*a09);
  a10=mixedctl_sin(a02);
  a11=arg[0]? arg[0][3] : 0;
  a12=5.0000000000000000e-01;
  a13=(a12*a11);
  a14=(a11*a13);
  a15=(a10*a14);
  a15=(a01*a15);
  a15=(a09-a15);
  a16=(a06*a04);
  a15=(a15-a16);
  a15=(a07*a15);
  a16=(a06*a15);
  a00=(a00+a16);
  a16=1.0000000000000000e-03;
  a17=2.5000000000000000e+00;
  a18=2.5000000000000000e-01;
  a19=arg[1]? arg[1][1] : 0;
  a20=(a18*a19);
  a20=(a11*a20);
  a21=(a12*a04);
  a22=(a04*a21);
  a20=(a20+a22);
  a22=(a12*a19);
  a23=(a22*a13);
  a20=(a20+a23);
  a20=(a10*a20);
  a23=arg[0]? arg[0][4] : 0;
  a24=(a23*a03);
  a25=(a11*a21);
  a26=(a04*a13);
  a25=(a25+a26);
  a26=(a24*a25);
  a20=(a20+a26);
  a03=(a15*a03);
  a26=(a23*a10);
  a27=(a23*a26);
  a03=(a03-a27);
  a03=(a12*a03);
  a03=(a03*a14);
  a20=(a20+a03);
  a22=(a26*a22);
  a03=(a23*a24);
  a27=(a15*a10);
  a03=(a03+a27);
  a03=(a12*a03);
  a03=(a03*a21);
  a22=(a22+a03);
  a20=(a20-a22);
  a17=(a17*a20);
  a20=arg[2]? arg[2][9] : 0;
  a22=arg[3]? arg[3][1] : 0;
  a03=arg[2]? arg[2][1] : 0;
  a03=(a03-a02);
  a22=(a22*a03);
  a03=arg[3]? arg[3][3] : 0;
  a02=arg[2]? arg[2][3] : 0;
  a02=(a02-a23);
  a03=(a03*a02);
  a22=(a22+a03);
  a03=arg[3]? arg[3][5] : 0;
  a02=arg[2]? arg[2][5] : 0;
  a02=(a02-a15);
  a03=(a03*a02);
  a22=(a22+a03);
  a03=arg[3]? arg[3][7] : 0;
  a02=arg[2]? arg[2][7] : 0;
  a27=arg[0]? arg[0][5] : 0;
  a27=(a27-a23);
  a08=(a08*a27);
  a25=(a10*a25);
  a24=(a24*a14);
  a25=(a25+a24);
  a26=(a26*a21);
  a25=(a25-a26);
  a01=(a01*a25);
  a08=(a08-a01);
  a01=(a06*a19);
  a08=(a08-a01);
  a07=(a07*a08);
  a02=(a02-a07);
  a03=(a03*a02);
  a22=(a22+a03);
  a20=(a20+a22);
  a05=(a05*a20);
  a17=(a17+a05);
  a05=arg[2]? arg[2][8] : 0;
  a20=arg[3]? arg[3][0] : 0;
  a22=arg[2]? arg[2][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a22=(a22-a03);
  a20=(a20*a22);
  a22=arg[3]? arg[3][2] : 0;
  a03=arg[2]? arg[2][2] : 0;
  a03=(a03-a11);
  a22=(a22*a03);
  a20=(a20+a22);
  a22=arg[3]? arg[3][4] : 0;
  a03=arg[2]? arg[2][4] : 0;
  a03=(a03-a04);
  a22=(a22*a03);
  a20=(a20+a22);
  a22=arg[3]? arg[3][6] : 0;
  a03=arg[2]? arg[2][6] : 0;
  a03=(a03-a19);
  a22=(a22*a03);
  a20=(a20+a22);
  a05=(a05+a20);
  a06=(a06*a05);
  a17=(a17+a06);
  a16=(a16*a17);
  a15=(a15+a16);
  a15=(a12*a15);
  a00=(a00+a15);
  a16=5.;
  a10=(a10*a23);
  a16=(a16*a10);
  a13=(a13*a16);
  a13=(a18*a13);
  a11=(a11+a23);
  a18=(a18*a11);
  a18=(a18*a16);
  a12=(a12*a18);
  a13=(a13+a12);
  a00=(a00-a13);
  if (res[0]!=0) res[0][0]=a00;
  a21=(a21+a15);
  a21=(a21+a09);
  if (res[0]!=0) res[0][1]=a21;
  if (res[1]!=0) res[1][0]=a19;
  if (res[1]!=0) res[1][1]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_controller_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_controller_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_controller_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_controller_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_controller_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_controller_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_controller_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_controller_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    case 2: return "ref";
    case 3: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_controller_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau";
    case 1: return "xi_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_controller_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_controller_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_closed_loop:(X[8],ref[2x5],gains[2x4])->(X_dot[8],tau[2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real **res1=res+2, *w2=w+28, *w5=w+34, *w6=w+36;
  const casadi_real **arg1=arg+3, *wr0, *wr1, *wr2, *wr3, *wr4;
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  wr1 = wr0+0;
  wr2 = wr0+0;
  wr3 = wr0+6;
  wr4 = arg[1] ? arg[1] : casadi_zeros;
  wr0 = arg[2] ? arg[2] : casadi_zeros;
  arg1[0]=wr2;
  arg1[1]=wr3;
  arg1[2]=wr4;
  arg1[3]=wr0;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f1(arg1, res1, iw, w, 0)) return 1;
  arg1[0]=wr1;
  arg1[1]=w5;
  res1[0]=w2;
  if (casadi_f0(arg1, res1, iw, w, 0)) return 1;
  casadi_copy(w2, 6, res[0]);
  if (res[0]) casadi_copy(w6, 2, res[0]+6);
  casadi_copy(w5, 2, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_closed_loop_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_closed_loop_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_closed_loop_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_closed_loop_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_closed_loop_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_closed_loop_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_closed_loop_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_closed_loop_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X";
    case 1: return "ref";
    case 2: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_closed_loop_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X_dot";
    case 1: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_closed_loop_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_closed_loop_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_closed_loop_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_closed_loop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38*sizeof(casadi_real);
  return 0;
}

/* arm2r_matched:(ref[2x4])->(x[6],xi[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a01=1.2500000000000000e+00;
  a02=mixedctl_sin(a00);
  a03=arg[0]? arg[0][2] : 0;
  a04=5.0000000000000000e-01;
  a05=(a04*a03);
  a06=(a03*a05);
  a07=(a02*a06);
  a07=(a01*a07);
  a08=4.1979166666666667e-01;
  a09=6.2500000000000000e-01;
  a10=mixedctl_cos(a00);
  a09=(a09*a10);
  a09=(a08+a09);
  a11=arg[0]? arg[0][4] : 0;
  a12=(a09*a11);
  a13=arg[0]? arg[0][5] : 0;
  a13=(a08*a13);
  a12=(a12+a13);
  a07=(a07+a12);
  a12=1000.;
  a07=(a07/a12);
  a00=(a00+a07);
  if (res[0]!=0) res[0][2]=a00;
  if (res[0]!=0) res[0][3]=a03;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][4]=a00;
  a04=(a04*a11);
  a03=(a03*a04);
  a05=(a11*a05);
  a03=(a03+a05);
  a03=(a02*a03);
  a10=(a00*a10);
  a10=(a10*a06);
  a03=(a03+a10);
  a02=(a00*a02);
  a02=(a02*a04);
  a03=(a03-a02);
  a01=(a01*a03);
  a03=arg[0]? arg[0][6] : 0;
  a09=(a09*a03);
  a02=arg[0]? arg[0][7] : 0;
  a08=(a08*a02);
  a09=(a09+a08);
  a01=(a01+a09);
  a01=(a01/a12);
  a00=(a00+a01);
  if (res[0]!=0) res[0][5]=a00;
  if (res[1]!=0) res[1][0]=a11;
  if (res[1]!=0) res[1][1]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_matched(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_matched_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_matched_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_matched_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_matched_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_matched_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_matched_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_matched_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_matched_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_matched_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_matched_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_matched_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_matched_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_matched_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_rk4_step:(X[8],ref0[2x5],ref_half[2x5],ref1[2x5],gains[2x4],h)->(X_next[8],tau[2]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_int i;
  casadi_real **res1=res+2, *rr, *w0=w+64, w1, w2, *w5=w+72, *w6=w+80, w7, *w8=w+82, *w9=w+90;
  const casadi_real **arg1=arg+6, *cr, *cs, *wr0, *wr3, *wr4;
  wr0 = arg[0] ? arg[0] : casadi_zeros;
  w1 = arg[5] ? arg[5][0] : 0;
  w2 = 6.;
  w2  = (w1/w2);
  wr3 = arg[1] ? arg[1] : casadi_zeros;
  wr4 = arg[4] ? arg[4] : casadi_zeros;
  arg1[0]=wr0;
  arg1[1]=wr3;
  arg1[2]=wr4;
  res1[0]=w5;
  res1[1]=w6;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  w7 = 2.;
  w7  = (w1/w7);
  for (i=0, rr=w8, cs=w5; i<8; ++i) (*rr++)  = (w7*(*cs++));
  for (i=0, rr=w8, cr=wr0, cs=w8; i<8; ++i) (*rr++)  = ((*cr++)+(*cs++));
  wr3 = arg[2] ? arg[2] : casadi_zeros;
  arg1[0]=w8;
  arg1[1]=wr3;
  arg1[2]=wr4;
  res1[0]=w9;
  res1[1]=0;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  for (i=0, rr=w8, cs=w9; i<8; ++i) *rr++ = (2* *cs++ );
  for (i=0, rr=w5, cs=w8; i<8; ++i) (*rr++) += (*cs++);
  w7 = 2.;
  w7  = (w1/w7);
  for (i=0, rr=w9, cs=w9; i<8; ++i) (*rr++)  = (w7*(*cs++));
  for (i=0, rr=w9, cr=wr0, cs=w9; i<8; ++i) (*rr++)  = ((*cr++)+(*cs++));
  arg1[0]=w9;
  arg1[1]=wr3;
  arg1[2]=wr4;
  res1[0]=w8;
  res1[1]=0;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  for (i=0, rr=w9, cs=w8; i<8; ++i) *rr++ = (2* *cs++ );
  for (i=0, rr=w5, cs=w9; i<8; ++i) (*rr++) += (*cs++);
  for (i=0, rr=w8, cs=w8; i<8; ++i) (*rr++)  = (w1*(*cs++));
  for (i=0, rr=w8, cr=wr0, cs=w8; i<8; ++i) (*rr++)  = ((*cr++)+(*cs++));
  wr3 = arg[3] ? arg[3] : casadi_zeros;
  arg1[0]=w8;
  arg1[1]=wr3;
  arg1[2]=wr4;
  res1[0]=w9;
  res1[1]=0;
  if (casadi_f2(arg1, res1, iw, w, 0)) return 1;
  for (i=0, rr=w5, cs=w9; i<8; ++i) (*rr++) += (*cs++);
  for (i=0, rr=w5, cs=w5; i<8; ++i) (*rr++)  = (w2*(*cs++));
  for (i=0, rr=w0, cr=wr0, cs=w5; i<8; ++i) (*rr++)  = ((*cr++)+(*cs++));
  casadi_copy(w0, 8, res[0]);
  casadi_copy(w6, 2, res[1]);
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_rk4_step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_rk4_step_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_rk4_step_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_rk4_step_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_rk4_step_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_rk4_step_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_rk4_step_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_rk4_step_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_rk4_step_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X";
    case 1: return "ref0";
    case 2: return "ref_half";
    case 3: return "ref1";
    case 4: return "gains";
    case 5: return "h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_rk4_step_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X_next";
    case 1: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_rk4_step_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s2;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_rk4_step_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_rk4_step_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 13;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 98;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_rk4_step_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 13*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 98*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* part 2 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 3 /* jet */
#undef CASADI_PREFIX
/* This file was automatically generated by CasADi 3.8.2.
 *  It consists of: 
 *   1) content generated by CasADi runtime: not copyrighted
 *   2) template code copied from CasADi source: permissively licensed (MIT-0)
 *   3) user code: owned by the user
 *
 */
#ifdef __cplusplus
extern "C" {
#endif

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) arm2r_jet_ ## ID
#endif

#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE 0
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
static inline float mixedctl_sincosf(float x, int cosine) {
  (void)x; (void)cosine;
  float k, t, u, v, h, r, lo, z, s, c, p;
  int q;
  const float big = 1024.0f;
  const float xs = fabsf(x) < big ? x : 0.0f; /* no float-to-int overflow for large or NaN x */
  k = (xs * 6.36619772367581343076e-1f + 12582912.0f) - 12582912.0f; /* nearest q: x ~ q pi/2 */
  q = (int)k;
  t = xs - k * 1.5703125f; /* exact: k has at most 11 bits, pi/2's first part 8 */
  u = k * 4.837512969970703125e-4f; /* exact: 12 bits */
  v = k * 7.54978995489188216e-8f;
  h = t - u; /* the reduced angle as r + lo: the two roundings recovered */
  lo = (t - h) - u;
  r = h - v;
  lo += (h - r) - v;
  z = r * r;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r;
  s = r + (s + lo); /* sin(r + lo) = sin r + lo cos r, to the last bit */
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z;
  c = c * z - 0.5f * z + 1.0f - lo * r; /* cos(r + lo) = cos r - lo sin r */
  q += cosine; /* sin: s, c, -s, -c by quadrant; cos: the next quadrant's */
  p = (q & 1) ? c : s;
  if (q & 2) p = -p;
  if (!(fabsf(x) < big)) p = cosine ? cosf(x) : sinf(x); /* last: the shared part stays shared */
  return p;
}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
#define mixedctl_tan tanf
#define mixedctl_sqrt sqrtf
#define mixedctl_fabs fabsf
#define mixedctl_floor floorf
#define mixedctl_ceil ceilf
#define mixedctl_exp expf
#define mixedctl_log logf
#define mixedctl_pow powf
#define mixedctl_atan2 atan2f
#define mixedctl_asin asinf
#define mixedctl_acos acosf
#define mixedctl_atan atanf
#define mixedctl_tanh tanhf
#define mixedctl_sinh sinhf
#define mixedctl_cosh coshf
#define mixedctl_fmin fminf
#define mixedctl_fmax fmaxf
#define mixedctl_erf erff
#else
#ifndef casadi_real
#define casadi_real double
#endif
#define mixedctl_sin sin
#define mixedctl_cos cos
#define mixedctl_tan tan
#define mixedctl_sqrt sqrt
#define mixedctl_fabs fabs
#define mixedctl_floor floor
#define mixedctl_ceil ceil
#define mixedctl_exp exp
#define mixedctl_log log
#define mixedctl_pow pow
#define mixedctl_atan2 atan2
#define mixedctl_asin asin
#define mixedctl_acos acos
#define mixedctl_atan atan
#define mixedctl_tanh tanh
#define mixedctl_sinh sinh
#define mixedctl_cosh cosh
#define mixedctl_fmin fmin
#define mixedctl_fmax fmax
#define mixedctl_erf erf
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void arm2r_jet_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int arm2r_jet_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int arm2r_jet_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {2, 4, 1};

/* arm2r_jet:(x[6],xi[2])->(qjet[2x4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a01=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][2]=a01;
  a02=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][3]=a02;
  a03=arg[1]? arg[1][0] : 0;
  if (res[0]!=0) res[0][4]=a03;
  a04=2.3821339950372207e+00;
  a05=1000.;
  a06=arg[0]? arg[0][2] : 0;
  a06=(a06-a00);
  a06=(a05*a06);
  a07=1.2500000000000000e+00;
  a08=mixedctl_sin(a00);
  a09=5.0000000000000000e-01;
  a10=(a09*a01);
  a11=(a01*a10);
  a12=(a08*a11);
  a12=(a07*a12);
  a06=(a06-a12);
  a12=4.1979166666666667e-01;
  a13=6.2500000000000000e-01;
  a00=mixedctl_cos(a00);
  a13=(a13*a00);
  a12=(a12+a13);
  a13=(a12*a03);
  a06=(a06-a13);
  a06=(a04*a06);
  if (res[0]!=0) res[0][5]=a06;
  a06=arg[1]? arg[1][1] : 0;
  if (res[0]!=0) res[0][6]=a06;
  a13=arg[0]? arg[0][5] : 0;
  a13=(a13-a02);
  a05=(a05*a13);
  a09=(a09*a03);
  a01=(a01*a09);
  a03=(a03*a10);
  a01=(a01+a03);
  a01=(a08*a01);
  a00=(a02*a00);
  a00=(a00*a11);
  a01=(a01+a00);
  a02=(a02*a08);
  a02=(a02*a09);
  a01=(a01-a02);
  a07=(a07*a01);
  a05=(a05-a07);
  a12=(a12*a06);
  a05=(a05-a12);
  a04=(a04*a05);
  if (res[0]!=0) res[0][7]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_jet(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_jet_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_jet_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_jet_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_jet_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_jet_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_jet_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_jet_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_jet_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_jet_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "qjet";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_jet_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_jet_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_jet_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_jet_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* part 3 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 4 /* sampled */
#undef CASADI_PREFIX
/* This file was automatically generated by CasADi 3.8.2.
 *  It consists of: 
 *   1) content generated by CasADi runtime: not copyrighted
 *   2) template code copied from CasADi source: permissively licensed (MIT-0)
 *   3) user code: owned by the user
 *
 */
#ifdef __cplusplus
extern "C" {
#endif

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) arm2r_sampled_ ## ID
#endif

#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE 0
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
static inline float mixedctl_sincosf(float x, int cosine) {
  (void)x; (void)cosine;
  float k, t, u, v, h, r, lo, z, s, c, p;
  int q;
  const float big = 1024.0f;
  const float xs = fabsf(x) < big ? x : 0.0f; /* no float-to-int overflow for large or NaN x */
  k = (xs * 6.36619772367581343076e-1f + 12582912.0f) - 12582912.0f; /* nearest q: x ~ q pi/2 */
  q = (int)k;
  t = xs - k * 1.5703125f; /* exact: k has at most 11 bits, pi/2's first part 8 */
  u = k * 4.837512969970703125e-4f; /* exact: 12 bits */
  v = k * 7.54978995489188216e-8f;
  h = t - u; /* the reduced angle as r + lo: the two roundings recovered */
  lo = (t - h) - u;
  r = h - v;
  lo += (h - r) - v;
  z = r * r;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r;
  s = r + (s + lo); /* sin(r + lo) = sin r + lo cos r, to the last bit */
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z;
  c = c * z - 0.5f * z + 1.0f - lo * r; /* cos(r + lo) = cos r - lo sin r */
  q += cosine; /* sin: s, c, -s, -c by quadrant; cos: the next quadrant's */
  p = (q & 1) ? c : s;
  if (q & 2) p = -p;
  if (!(fabsf(x) < big)) p = cosine ? cosf(x) : sinf(x); /* last: the shared part stays shared */
  return p;
}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
#define mixedctl_tan tanf
#define mixedctl_sqrt sqrtf
#define mixedctl_fabs fabsf
#define mixedctl_floor floorf
#define mixedctl_ceil ceilf
#define mixedctl_exp expf
#define mixedctl_log logf
#define mixedctl_pow powf
#define mixedctl_atan2 atan2f
#define mixedctl_asin asinf
#define mixedctl_acos acosf
#define mixedctl_atan atanf
#define mixedctl_tanh tanhf
#define mixedctl_sinh sinhf
#define mixedctl_cosh coshf
#define mixedctl_fmin fminf
#define mixedctl_fmax fmaxf
#define mixedctl_erf erff
#else
#ifndef casadi_real
#define casadi_real double
#endif
#define mixedctl_sin sin
#define mixedctl_cos cos
#define mixedctl_tan tan
#define mixedctl_sqrt sqrt
#define mixedctl_fabs fabs
#define mixedctl_floor floor
#define mixedctl_ceil ceil
#define mixedctl_exp exp
#define mixedctl_log log
#define mixedctl_pow pow
#define mixedctl_atan2 atan2
#define mixedctl_asin asin
#define mixedctl_acos acos
#define mixedctl_atan atan
#define mixedctl_tanh tanh
#define mixedctl_sinh sinh
#define mixedctl_cosh cosh
#define mixedctl_fmin fmin
#define mixedctl_fmax fmax
#define mixedctl_erf erf
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void arm2r_sampled_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int arm2r_sampled_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int arm2r_sampled_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {19, 1, 1};
static const casadi_int casadi_s3[3] = {2, 5, 1};
static const casadi_int casadi_s4[3] = {2, 4, 1};
static const casadi_int casadi_s5[3] = {0, 1, 1};
static const casadi_int casadi_s6[3] = {2, 3, 1};
static const casadi_int casadi_s7[3] = {2, 2, 1};
static const casadi_int casadi_s8[3] = {8, 1, 1};

/* arm2r_x_dot_p:(x[6],tau[2],p[19])->(x_dot[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=arg[1]? arg[1][0] : 0;
  a04=arg[2]? arg[2][4] : 0;
  a04=(a04*a00);
  a05=arg[2]? arg[2][5] : 0;
  a05=(a05*a00);
  a06=casadi_sq(a00);
  a07=arg[2]? arg[2][18] : 0;
  a07=casadi_sq(a07);
  a06=(a06+a07);
  a06=mixedctl_sqrt(a06);
  a05=(a05/a06);
  a04=(a04+a05);
  a03=(a03-a04);
  a04=2.5000000000000000e-01;
  a05=5.;
  a06=arg[2]? arg[2][7] : 0;
  a05=(a05*a06);
  a08=arg[0]? arg[0][1] : 0;
  a09=mixedctl_sin(a08);
  a10=5.0000000000000000e-01;
  a11=(a10*a00);
  a11=(a00*a11);
  a12=(a09*a11);
  a13=(a05*a12);
  a14=(a04*a13);
  a15=arg[2]? arg[2][15] : 0;
  a16=arg[2]? arg[2][14] : 0;
  a00=(a00+a01);
  a17=arg[2]? arg[2][16] : 0;
  a18=(a00*a17);
  a18=(a00*a18);
  a12=(a12-a18);
  a12=(a16*a12);
  a18=(a15*a12);
  a19=mixedctl_cos(a08);
  a11=(a19*a11);
  a20=(a00*a15);
  a20=(a00*a20);
  a20=(a11+a20);
  a20=(a16*a20);
  a21=(a17*a20);
  a18=(a18+a21);
  a14=(a14+a18);
  a13=(a13+a12);
  a13=(a19*a13);
  a12=(a04*a00);
  a00=(a00*a12);
  a11=(a11+a00);
  a05=(a05*a11);
  a05=(a05+a20);
  a05=(a09*a05);
  a13=(a13-a05);
  a13=(a10*a13);
  a13=(a14+a13);
  a03=(a03-a13);
  a13=1.2500000000000000e-01;
  a04=(a04*a16);
  a13=(a13+a04);
  a04=(a10*a16);
  a05=(2*a15);
  a05=(a04*a05);
  a05=(a15*a05);
  a20=(2*a17);
  a20=(a04*a20);
  a20=(a17*a20);
  a05=(a05+a20);
  a20=1.0729166666666667e-01;
  a11=arg[2]? arg[2][8] : 0;
  a20=(a20*a11);
  a05=(a05+a20);
  a20=3.1250000000000000e-01;
  a20=(a20*a06);
  a05=(a05+a20);
  a13=(a13+a05);
  a20=1.2500000000000000e+00;
  a20=(a20*a06);
  a13=(a13+a20);
  a20=2.1458333333333335e-01;
  a11=arg[2]? arg[2][1] : 0;
  a20=(a20*a11);
  a13=(a13+a20);
  a20=6.2500000000000000e-01;
  a11=arg[2]? arg[2][0] : 0;
  a11=(a20*a11);
  a13=(a13+a11);
  a11=arg[2]? arg[2][9] : 0;
  a11=(a10*a11);
  a13=(a13+a11);
  a00=arg[2]? arg[2][2] : 0;
  a00=(a10*a00);
  a13=(a13+a00);
  a00=(a15*a16);
  a00=(a10*a00);
  a15=(a15*a04);
  a20=(a20*a06);
  a15=(a15+a20);
  a15=(a00+a15);
  a15=(a15+a20);
  a15=(a15*a19);
  a13=(a13+a15);
  a16=(a17*a16);
  a10=(a10*a16);
  a17=(a17*a04);
  a17=(a10+a17);
  a17=(a17*a09);
  a13=(a13-a17);
  a17=(a03/a13);
  a00=(a00+a20);
  a00=(a00*a19);
  a00=(a05+a00);
  a10=(a10*a09);
  a00=(a00-a10);
  a00=(a00/a13);
  a10=(a11/a13);
  a09=(a10*a00);
  a09=(a09*a13);
  a19=casadi_sq(a00);
  a19=(a19*a13);
  a05=(a05-a19);
  a09=(a09/a05);
  a19=arg[1]? arg[1][1] : 0;
  a20=1000.;
  a04=arg[2]? arg[2][10] : 0;
  a20=(a20*a04);
  a04=arg[0]? arg[0][2] : 0;
  a08=(a08-a04);
  a20=(a20*a08);
  a08=arg[2]? arg[2][13] : 0;
  a01=(a01-a02);
  a08=(a08*a01);
  a20=(a20+a08);
  a19=(a19+a20);
  a08=arg[2]? arg[2][11] : 0;
  a08=(a08*a02);
  a01=arg[2]? arg[2][12] : 0;
  a01=(a01*a02);
  a02=casadi_sq(a02);
  a02=(a02+a07);
  a02=mixedctl_sqrt(a02);
  a01=(a01/a02);
  a08=(a08+a01);
  a19=(a19-a08);
  a08=(a10*a03);
  a19=(a19-a08);
  a20=(a20+a14);
  a03=(a00*a03);
  a20=(a20+a03);
  a03=(a09*a20);
  a19=(a19-a03);
  a03=casadi_sq(a10);
  a03=(a03*a13);
  a11=(a11-a03);
  a03=casadi_sq(a09);
  a03=(a03*a05);
  a11=(a11-a03);
  a19=(a19/a11);
  a09=(a09*a19);
  a20=(a20/a05);
  a09=(a09-a20);
  a00=(a00*a09);
  a17=(a17-a00);
  a10=(a10*a19);
  a17=(a17-a10);
  if (res[0]!=0) res[0][3]=a17;
  if (res[0]!=0) res[0][4]=a09;
  if (res[0]!=0) res[0][5]=a19;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_p_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_x_dot_p_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_x_dot_p_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_x_dot_p_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_x_dot_p_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_x_dot_p_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_x_dot_p_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_x_dot_p_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "tau";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_x_dot_p_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_x_dot_p_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_x_dot_p_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_p_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_x_dot_p_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_reduced_controller:(x[6],xi[2],ref[2x5],gains[2x4])->(tau[2],xi_dot[2]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[0]? arg[0][1] : 0;
  a03=mixedctl_cos(a02);
  a04=(a01*a03);
  a00=(a00+a04);
  a04=arg[1]? arg[1][0] : 0;
  a00=(a00*a04);
  a05=4.1979166666666667e-01;
  a06=6.2500000000000000e-01;
  a06=(a06*a03);
  a06=(a05+a06);
  a07=2.3821339950372207e+00;
  a08=1000.;
  a09=arg[0]? arg[0][2] : 0;
  a09=(a09-a02);
  a09=(a08*a09);
  a10=mixedctl_sin(a02);
  a11=arg[0]? arg[0][3] : 0;
  a12=5.0000000000000000e-01;
  a13=(a12*a11);
  a14=(a11*a13);
  a15=(a10*a14);
  a15=(a01*a15);
  a15=(a09-a15);
  a16=(a06*a04);
  a15=(a15-a16);
  a15=(a07*a15);
  a16=(a06*a15);
  a00=(a00+a16);
  a16=2.5000000000000000e-01;
  a17=5.;
  a18=arg[0]? arg[0][4] : 0;
  a19=(a10*a18);
  a17=(a17*a19);
  a19=(a13*a17);
  a19=(a16*a19);
  a20=(a11+a18);
  a20=(a16*a20);
  a20=(a20*a17);
  a20=(a12*a20);
  a19=(a19+a20);
  a00=(a00-a19);
  if (res[0]!=0) res[0][0]=a00;
  a00=1.0000000000000000e-03;
  a19=2.5000000000000000e+00;
  a20=arg[1]? arg[1][1] : 0;
  a16=(a16*a20);
  a16=(a11*a16);
  a17=(a12*a04);
  a21=(a04*a17);
  a16=(a16+a21);
  a21=(a12*a20);
  a22=(a21*a13);
  a16=(a16+a22);
  a16=(a10*a16);
  a22=(a18*a03);
  a23=(a11*a17);
  a13=(a04*a13);
  a23=(a23+a13);
  a13=(a22*a23);
  a16=(a16+a13);
  a03=(a15*a03);
  a13=(a18*a10);
  a24=(a18*a13);
  a03=(a03-a24);
  a03=(a12*a03);
  a03=(a03*a14);
  a16=(a16+a03);
  a21=(a13*a21);
  a03=(a18*a22);
  a24=(a15*a10);
  a03=(a03+a24);
  a03=(a12*a03);
  a03=(a03*a17);
  a21=(a21+a03);
  a16=(a16-a21);
  a19=(a19*a16);
  a16=arg[2]? arg[2][9] : 0;
  a21=arg[3]? arg[3][1] : 0;
  a03=arg[2]? arg[2][1] : 0;
  a03=(a03-a02);
  a21=(a21*a03);
  a03=arg[3]? arg[3][3] : 0;
  a02=arg[2]? arg[2][3] : 0;
  a02=(a02-a18);
  a03=(a03*a02);
  a21=(a21+a03);
  a03=arg[3]? arg[3][5] : 0;
  a02=arg[2]? arg[2][5] : 0;
  a02=(a02-a15);
  a03=(a03*a02);
  a21=(a21+a03);
  a03=arg[3]? arg[3][7] : 0;
  a02=arg[2]? arg[2][7] : 0;
  a24=arg[0]? arg[0][5] : 0;
  a24=(a24-a18);
  a08=(a08*a24);
  a10=(a10*a23);
  a22=(a22*a14);
  a10=(a10+a22);
  a13=(a13*a17);
  a10=(a10-a13);
  a01=(a01*a10);
  a08=(a08-a01);
  a01=(a06*a20);
  a08=(a08-a01);
  a07=(a07*a08);
  a02=(a02-a07);
  a03=(a03*a02);
  a21=(a21+a03);
  a16=(a16+a21);
  a05=(a05*a16);
  a19=(a19+a05);
  a05=arg[2]? arg[2][8] : 0;
  a16=arg[3]? arg[3][0] : 0;
  a21=arg[2]? arg[2][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a21=(a21-a03);
  a16=(a16*a21);
  a21=arg[3]? arg[3][2] : 0;
  a03=arg[2]? arg[2][2] : 0;
  a03=(a03-a11);
  a21=(a21*a03);
  a16=(a16+a21);
  a21=arg[3]? arg[3][4] : 0;
  a03=arg[2]? arg[2][4] : 0;
  a03=(a03-a04);
  a21=(a21*a03);
  a16=(a16+a21);
  a21=arg[3]? arg[3][6] : 0;
  a03=arg[2]? arg[2][6] : 0;
  a03=(a03-a20);
  a21=(a21*a03);
  a16=(a16+a21);
  a05=(a05+a16);
  a06=(a06*a05);
  a19=(a19+a06);
  a00=(a00*a19);
  a15=(a15+a00);
  a12=(a12*a15);
  a12=(a12+a09);
  if (res[0]!=0) res[0][1]=a12;
  if (res[1]!=0) res[1][0]=a20;
  if (res[1]!=0) res[1][1]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_controller_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_reduced_controller_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_reduced_controller_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_reduced_controller_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_reduced_controller_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_reduced_controller_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_reduced_controller_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_reduced_controller_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    case 2: return "ref";
    case 3: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_reduced_controller_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau";
    case 1: return "xi_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_reduced_controller_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_reduced_controller_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_rigid_controller:(x[6],xi[0],ref[2x3],gains[2x2])->(tau[2],xi_dot[0]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[0]? arg[0][2] : 0;
  a03=mixedctl_cos(a02);
  a01=(a01*a03);
  a00=(a00+a01);
  a01=arg[2]? arg[2][4] : 0;
  a04=arg[3]? arg[3][0] : 0;
  a05=arg[2]? arg[2][0] : 0;
  a06=arg[0]? arg[0][0] : 0;
  a05=(a05-a06);
  a04=(a04*a05);
  a05=arg[3]? arg[3][2] : 0;
  a06=arg[2]? arg[2][2] : 0;
  a07=arg[0]? arg[0][3] : 0;
  a06=(a06-a07);
  a05=(a05*a06);
  a04=(a04+a05);
  a01=(a01+a04);
  a00=(a00*a01);
  a04=9.1979166666666667e-01;
  a05=6.2500000000000000e-01;
  a05=(a05*a03);
  a05=(a04+a05);
  a03=arg[2]? arg[2][5] : 0;
  a06=arg[3]? arg[3][1] : 0;
  a08=arg[2]? arg[2][1] : 0;
  a08=(a08-a02);
  a06=(a06*a08);
  a08=arg[3]? arg[3][3] : 0;
  a09=arg[2]? arg[2][3] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a09=(a09-a10);
  a08=(a08*a09);
  a06=(a06+a08);
  a03=(a03+a06);
  a06=(a05*a03);
  a00=(a00+a06);
  a06=2.5000000000000000e-01;
  a08=5.0000000000000000e-01;
  a09=(a08*a07);
  a11=5.;
  a02=mixedctl_sin(a02);
  a12=(a02*a10);
  a12=(a11*a12);
  a13=(a09*a12);
  a13=(a06*a13);
  a07=(a07+a10);
  a06=(a06*a07);
  a12=(a06*a12);
  a08=(a08*a12);
  a08=(a13+a08);
  a00=(a00-a08);
  if (res[0]!=0) res[0][0]=a00;
  a05=(a05*a01);
  a04=(a04*a03);
  a05=(a05+a04);
  a06=(a06*a09);
  a11=(a11*a06);
  a02=(a02*a11);
  a02=(a02-a13);
  a05=(a05+a02);
  if (res[0]!=0) res[0][1]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_rigid_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_rigid_controller_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_rigid_controller_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_rigid_controller_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_rigid_controller_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_rigid_controller_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_rigid_controller_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_rigid_controller_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_rigid_controller_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    case 2: return "ref";
    case 3: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_rigid_controller_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau";
    case 1: return "xi_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_rigid_controller_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s5;
    case 2: return casadi_s6;
    case 3: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_rigid_controller_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_rigid_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_rigid_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_pd_controller:(x[6],xi[0],ref[2x2],gains[2x2])->(tau[2],xi_dot[0]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3;
  a0=arg[3]? arg[3][0] : 0;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[0]? arg[0][0] : 0;
  a1=(a1-a2);
  a0=(a0*a1);
  a1=arg[3]? arg[3][2] : 0;
  a2=arg[2]? arg[2][2] : 0;
  a3=arg[0]? arg[0][3] : 0;
  a2=(a2-a3);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[3]? arg[3][1] : 0;
  a1=arg[2]? arg[2][1] : 0;
  a2=arg[0]? arg[0][2] : 0;
  a1=(a1-a2);
  a0=(a0*a1);
  a1=arg[3]? arg[3][3] : 0;
  a2=arg[2]? arg[2][3] : 0;
  a3=arg[0]? arg[0][5] : 0;
  a2=(a2-a3);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][1]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_pd_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_pd_controller_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_pd_controller_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_pd_controller_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_pd_controller_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_pd_controller_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_pd_controller_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_pd_controller_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_pd_controller_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    case 2: return "ref";
    case 3: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_pd_controller_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau";
    case 1: return "xi_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_pd_controller_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s5;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_pd_controller_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_pd_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_pd_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_inverse_controller:(x[6],xi[2],ref[2x5],gains[2x5])->(tau[2],xi_dot[2]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[2]? arg[2][1] : 0;
  a03=mixedctl_cos(a02);
  a04=(a01*a03);
  a00=(a00+a04);
  a04=arg[2]? arg[2][4] : 0;
  a00=(a00*a04);
  a05=4.1979166666666667e-01;
  a06=6.2500000000000000e-01;
  a06=(a06*a03);
  a06=(a05+a06);
  a07=arg[2]? arg[2][5] : 0;
  a08=(a06*a07);
  a00=(a00+a08);
  a08=5.0000000000000000e-01;
  a09=1.0000000000000000e-03;
  a10=2.5000000000000000e+00;
  a11=mixedctl_sin(a02);
  a12=arg[2]? arg[2][2] : 0;
  a13=2.5000000000000000e-01;
  a14=arg[2]? arg[2][6] : 0;
  a15=(a13*a14);
  a15=(a12*a15);
  a16=(a08*a04);
  a17=(a04*a16);
  a15=(a15+a17);
  a17=(a08*a14);
  a18=(a08*a12);
  a19=(a17*a18);
  a15=(a15+a19);
  a15=(a11*a15);
  a19=arg[2]? arg[2][3] : 0;
  a20=(a19*a03);
  a21=(a12*a16);
  a22=(a04*a18);
  a21=(a21+a22);
  a22=(a20*a21);
  a15=(a15+a22);
  a03=(a07*a03);
  a22=(a19*a11);
  a23=(a19*a22);
  a03=(a03-a23);
  a03=(a08*a03);
  a23=(a12*a18);
  a03=(a03*a23);
  a15=(a15+a03);
  a17=(a22*a17);
  a03=(a19*a20);
  a24=(a07*a11);
  a03=(a03+a24);
  a03=(a08*a03);
  a03=(a03*a16);
  a17=(a17+a03);
  a15=(a15-a17);
  a10=(a10*a15);
  a15=arg[2]? arg[2][9] : 0;
  a15=(a05*a15);
  a10=(a10+a15);
  a15=arg[2]? arg[2][8] : 0;
  a15=(a06*a15);
  a10=(a10+a15);
  a09=(a09*a10);
  a09=(a07+a09);
  a09=(a08*a09);
  a00=(a00+a09);
  a10=5.;
  a15=(a11*a19);
  a10=(a10*a15);
  a18=(a18*a10);
  a18=(a13*a18);
  a15=(a12+a19);
  a13=(a13*a15);
  a13=(a13*a10);
  a08=(a08*a13);
  a18=(a18+a08);
  a00=(a00-a18);
  a18=arg[3]? arg[3][0] : 0;
  a08=arg[2]? arg[2][0] : 0;
  a13=arg[0]? arg[0][0] : 0;
  a08=(a08-a13);
  a18=(a18*a08);
  a00=(a00+a18);
  a18=arg[3]? arg[3][4] : 0;
  a13=arg[0]? arg[0][3] : 0;
  a12=(a12-a13);
  a18=(a18*a12);
  a00=(a00+a18);
  a18=arg[3]? arg[3][8] : 0;
  a12=arg[1]? arg[1][0] : 0;
  a18=(a18*a12);
  a00=(a00+a18);
  if (res[0]!=0) res[0][0]=a00;
  a09=(a16+a09);
  a00=(a11*a23);
  a00=(a01*a00);
  a04=(a06*a04);
  a07=(a05*a07);
  a04=(a04+a07);
  a00=(a00+a04);
  a09=(a09+a00);
  a04=arg[3]? arg[3][1] : 0;
  a07=arg[0]? arg[0][1] : 0;
  a07=(a02-a07);
  a04=(a04*a07);
  a09=(a09+a04);
  a04=arg[3]? arg[3][5] : 0;
  a18=arg[0]? arg[0][4] : 0;
  a18=(a19-a18);
  a04=(a04*a18);
  a09=(a09+a04);
  a04=arg[3]? arg[3][9] : 0;
  a18=arg[1]? arg[1][1] : 0;
  a04=(a04*a18);
  a09=(a09+a04);
  a04=arg[3]? arg[3][3] : 0;
  a18=1000.;
  a00=(a00/a18);
  a02=(a02+a00);
  a00=arg[0]? arg[0][2] : 0;
  a02=(a02-a00);
  a04=(a04*a02);
  a02=arg[3]? arg[3][7] : 0;
  a11=(a11*a21);
  a20=(a20*a23);
  a11=(a11+a20);
  a22=(a22*a16);
  a11=(a11-a22);
  a01=(a01*a11);
  a06=(a06*a14);
  a14=arg[2]? arg[2][7] : 0;
  a05=(a05*a14);
  a06=(a06+a05);
  a01=(a01+a06);
  a01=(a01/a18);
  a19=(a19+a01);
  a01=arg[0]? arg[0][5] : 0;
  a19=(a19-a01);
  a02=(a02*a19);
  a04=(a04+a02);
  a09=(a09+a04);
  if (res[0]!=0) res[0][1]=a09;
  if (res[1]!=0) res[1][0]=a08;
  if (res[1]!=0) res[1][1]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_controller_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_inverse_controller_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_inverse_controller_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_inverse_controller_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_inverse_controller_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_inverse_controller_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_inverse_controller_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_inverse_controller_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    case 2: return "ref";
    case 3: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_inverse_controller_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau";
    case 1: return "xi_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_inverse_controller_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_inverse_controller_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_passivity_controller:(x[6],xi[0],ref[2x3],gains[2x3])->(tau[2],xi_dot[0]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[2]? arg[2][1] : 0;
  a03=mixedctl_cos(a02);
  a01=(a01*a03);
  a00=(a00+a01);
  a01=arg[2]? arg[2][4] : 0;
  a00=(a00*a01);
  a04=9.1979166666666667e-01;
  a05=6.2500000000000000e-01;
  a05=(a05*a03);
  a05=(a04+a05);
  a03=arg[2]? arg[2][5] : 0;
  a06=(a05*a03);
  a00=(a00+a06);
  a06=2.5000000000000000e-01;
  a07=5.0000000000000000e-01;
  a08=arg[2]? arg[2][2] : 0;
  a09=(a07*a08);
  a10=5.;
  a11=mixedctl_sin(a02);
  a12=arg[2]? arg[2][3] : 0;
  a13=(a11*a12);
  a13=(a10*a13);
  a14=(a09*a13);
  a14=(a06*a14);
  a15=(a08+a12);
  a06=(a06*a15);
  a13=(a06*a13);
  a13=(a07*a13);
  a13=(a14+a13);
  a00=(a00-a13);
  a13=arg[3]? arg[3][0] : 0;
  a15=arg[2]? arg[2][0] : 0;
  a16=arg[0]? arg[0][0] : 0;
  a15=(a15-a16);
  a13=(a13*a15);
  a00=(a00+a13);
  a13=arg[3]? arg[3][2] : 0;
  a15=arg[0]? arg[0][3] : 0;
  a08=(a08-a15);
  a13=(a13*a08);
  a00=(a00+a13);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[3]? arg[3][5] : 0;
  a05=(a05*a01);
  a04=(a04*a03);
  a05=(a05+a04);
  a06=(a06*a09);
  a10=(a10*a06);
  a11=(a11*a10);
  a11=(a11-a14);
  a05=(a05+a11);
  a11=(a07*a03);
  a05=(a05-a11);
  a07=(a07/a00);
  a07=(a07*a03);
  a07=(a05+a07);
  a03=arg[3]? arg[3][1] : 0;
  a11=1000.;
  a05=(a05/a11);
  a02=(a02+a05);
  a05=arg[0]? arg[0][2] : 0;
  a02=(a02-a05);
  a03=(a03*a02);
  a07=(a07+a03);
  a03=arg[3]? arg[3][3] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a12=(a12-a02);
  a03=(a03*a12);
  a07=(a07+a03);
  a07=(a00*a07);
  a03=1.;
  a03=(a03-a00);
  a00=arg[0]? arg[0][1] : 0;
  a05=(a05-a00);
  a11=(a11*a05);
  a03=(a03*a11);
  a07=(a07+a03);
  if (res[0]!=0) res[0][1]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_passivity_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_passivity_controller_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_passivity_controller_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_passivity_controller_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_passivity_controller_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_passivity_controller_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_passivity_controller_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_passivity_controller_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_passivity_controller_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "x";
    case 1: return "xi";
    case 2: return "ref";
    case 3: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_passivity_controller_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau";
    case 1: return "xi_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_passivity_controller_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s5;
    case 2: return casadi_s6;
    case 3: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_passivity_controller_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_passivity_controller_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_passivity_controller_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_reduced_closed_loop:(X[8],ref[2x5],gains[2x4])->(X_dot[8],tau[2]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=3.6343750000000004e+00;
  a04=1.2500000000000000e+00;
  a05=arg[0]? arg[0][1] : 0;
  a06=mixedctl_cos(a05);
  a07=(a04*a06);
  a03=(a03+a07);
  a07=arg[0]? arg[0][6] : 0;
  a08=(a03*a07);
  a09=4.1979166666666667e-01;
  a10=6.2500000000000000e-01;
  a10=(a10*a06);
  a10=(a09+a10);
  a11=2.3821339950372207e+00;
  a12=1000.;
  a13=arg[0]? arg[0][2] : 0;
  a14=(a13-a05);
  a14=(a12*a14);
  a15=mixedctl_sin(a05);
  a16=5.0000000000000000e-01;
  a17=(a16*a00);
  a18=(a00*a17);
  a19=(a15*a18);
  a19=(a04*a19);
  a19=(a14-a19);
  a20=(a10*a07);
  a19=(a19-a20);
  a19=(a11*a19);
  a20=(a10*a19);
  a08=(a08+a20);
  a20=(a08/a03);
  a21=(a10/a03);
  a22=5.;
  a23=2.5000000000000000e-01;
  a24=(a00+a01);
  a24=(a23*a24);
  a25=(a24*a17);
  a25=(a22*a25);
  a25=(a15*a25);
  a26=(a15*a01);
  a22=(a22*a26);
  a26=(a17*a22);
  a26=(a23*a26);
  a25=(a25-a26);
  a13=(a05-a13);
  a13=(a12*a13);
  a25=(a25+a13);
  a13=(a21*a08);
  a25=(a25+a13);
  a13=casadi_sq(a21);
  a13=(a13*a03);
  a13=(a09-a13);
  a25=(a25/a13);
  a21=(a21*a25);
  a20=(a20+a21);
  if (res[0]!=0) res[0][3]=a20;
  a25=(-a25);
  if (res[0]!=0) res[0][4]=a25;
  a25=1.0000000000000000e-03;
  a20=2.5000000000000000e+00;
  a21=arg[0]? arg[0][7] : 0;
  a23=(a23*a21);
  a23=(a00*a23);
  a13=(a16*a07);
  a03=(a07*a13);
  a23=(a23+a03);
  a03=(a16*a21);
  a27=(a03*a17);
  a23=(a23+a27);
  a23=(a15*a23);
  a27=(a01*a06);
  a28=(a00*a13);
  a17=(a07*a17);
  a28=(a28+a17);
  a17=(a27*a28);
  a23=(a23+a17);
  a06=(a19*a06);
  a17=(a01*a15);
  a29=(a01*a17);
  a06=(a06-a29);
  a06=(a16*a06);
  a06=(a06*a18);
  a23=(a23+a06);
  a03=(a17*a03);
  a06=(a01*a27);
  a29=(a19*a15);
  a06=(a06+a29);
  a06=(a16*a06);
  a06=(a06*a13);
  a03=(a03+a06);
  a23=(a23-a03);
  a20=(a20*a23);
  a23=arg[1]? arg[1][9] : 0;
  a03=arg[2]? arg[2][1] : 0;
  a06=arg[1]? arg[1][1] : 0;
  a06=(a06-a05);
  a03=(a03*a06);
  a06=arg[2]? arg[2][3] : 0;
  a05=arg[1]? arg[1][3] : 0;
  a05=(a05-a01);
  a06=(a06*a05);
  a03=(a03+a06);
  a06=arg[2]? arg[2][5] : 0;
  a05=arg[1]? arg[1][5] : 0;
  a05=(a05-a19);
  a06=(a06*a05);
  a03=(a03+a06);
  a06=arg[2]? arg[2][7] : 0;
  a05=arg[1]? arg[1][7] : 0;
  a02=(a02-a01);
  a12=(a12*a02);
  a15=(a15*a28);
  a27=(a27*a18);
  a15=(a15+a27);
  a17=(a17*a13);
  a15=(a15-a17);
  a04=(a04*a15);
  a12=(a12-a04);
  a04=(a10*a21);
  a12=(a12-a04);
  a11=(a11*a12);
  a05=(a05-a11);
  a06=(a06*a05);
  a03=(a03+a06);
  a23=(a23+a03);
  a09=(a09*a23);
  a20=(a20+a09);
  a09=arg[1]? arg[1][8] : 0;
  a23=arg[2]? arg[2][0] : 0;
  a03=arg[1]? arg[1][0] : 0;
  a06=arg[0]? arg[0][0] : 0;
  a03=(a03-a06);
  a23=(a23*a03);
  a03=arg[2]? arg[2][2] : 0;
  a06=arg[1]? arg[1][2] : 0;
  a06=(a06-a00);
  a03=(a03*a06);
  a23=(a23+a03);
  a03=arg[2]? arg[2][4] : 0;
  a06=arg[1]? arg[1][4] : 0;
  a06=(a06-a07);
  a03=(a03*a06);
  a23=(a23+a03);
  a03=arg[2]? arg[2][6] : 0;
  a06=arg[1]? arg[1][6] : 0;
  a06=(a06-a21);
  a03=(a03*a06);
  a23=(a23+a03);
  a09=(a09+a23);
  a10=(a10*a09);
  a20=(a20+a10);
  a25=(a25*a20);
  a19=(a19+a25);
  if (res[0]!=0) res[0][5]=a19;
  if (res[0]!=0) res[0][6]=a21;
  if (res[0]!=0) res[0][7]=a09;
  a24=(a24*a22);
  a24=(a16*a24);
  a26=(a26+a24);
  a08=(a08-a26);
  if (res[1]!=0) res[1][0]=a08;
  a16=(a16*a19);
  a16=(a16+a14);
  if (res[1]!=0) res[1][1]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_closed_loop_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_reduced_closed_loop_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_reduced_closed_loop_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_reduced_closed_loop_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_reduced_closed_loop_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_reduced_closed_loop_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_reduced_closed_loop_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_reduced_closed_loop_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X";
    case 1: return "ref";
    case 2: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_reduced_closed_loop_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X_dot";
    case 1: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_reduced_closed_loop_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_reduced_closed_loop_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_closed_loop_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_reduced_closed_loop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* arm2r_inverse_closed_loop:(X[8],ref[2x5],gains[2x5])->(X_dot[8],tau[2]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33;
  a00=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][1]=a01;
  a02=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][2]=a02;
  a03=3.6343750000000004e+00;
  a04=1.2500000000000000e+00;
  a05=arg[1]? arg[1][1] : 0;
  a06=mixedctl_cos(a05);
  a07=(a04*a06);
  a07=(a03+a07);
  a08=arg[1]? arg[1][4] : 0;
  a07=(a07*a08);
  a09=4.1979166666666667e-01;
  a10=6.2500000000000000e-01;
  a11=(a10*a06);
  a11=(a09+a11);
  a12=arg[1]? arg[1][5] : 0;
  a13=(a11*a12);
  a07=(a07+a13);
  a13=5.0000000000000000e-01;
  a14=1.0000000000000000e-03;
  a15=2.5000000000000000e+00;
  a16=mixedctl_sin(a05);
  a17=arg[1]? arg[1][2] : 0;
  a18=2.5000000000000000e-01;
  a19=arg[1]? arg[1][6] : 0;
  a20=(a18*a19);
  a20=(a17*a20);
  a21=(a13*a08);
  a22=(a08*a21);
  a20=(a20+a22);
  a22=(a13*a19);
  a23=(a13*a17);
  a24=(a22*a23);
  a20=(a20+a24);
  a20=(a16*a20);
  a24=arg[1]? arg[1][3] : 0;
  a25=(a24*a06);
  a26=(a17*a21);
  a27=(a08*a23);
  a26=(a26+a27);
  a27=(a25*a26);
  a20=(a20+a27);
  a06=(a12*a06);
  a27=(a24*a16);
  a28=(a24*a27);
  a06=(a06-a28);
  a06=(a13*a06);
  a28=(a17*a23);
  a06=(a06*a28);
  a20=(a20+a06);
  a22=(a27*a22);
  a06=(a24*a25);
  a29=(a12*a16);
  a06=(a06+a29);
  a06=(a13*a06);
  a06=(a06*a21);
  a22=(a22+a06);
  a20=(a20-a22);
  a15=(a15*a20);
  a20=arg[1]? arg[1][9] : 0;
  a20=(a09*a20);
  a15=(a15+a20);
  a20=arg[1]? arg[1][8] : 0;
  a20=(a11*a20);
  a15=(a15+a20);
  a14=(a14*a15);
  a14=(a12+a14);
  a14=(a13*a14);
  a07=(a07+a14);
  a15=5.;
  a20=(a16*a24);
  a20=(a15*a20);
  a23=(a23*a20);
  a23=(a18*a23);
  a22=(a17+a24);
  a22=(a18*a22);
  a22=(a22*a20);
  a22=(a13*a22);
  a23=(a23+a22);
  a07=(a07-a23);
  a23=arg[2]? arg[2][0] : 0;
  a22=arg[1]? arg[1][0] : 0;
  a20=arg[0]? arg[0][0] : 0;
  a22=(a22-a20);
  a23=(a23*a22);
  a07=(a07+a23);
  a23=arg[2]? arg[2][4] : 0;
  a17=(a17-a00);
  a23=(a23*a17);
  a07=(a07+a23);
  a23=arg[2]? arg[2][8] : 0;
  a17=arg[0]? arg[0][6] : 0;
  a23=(a23*a17);
  a07=(a07+a23);
  a23=(a13*a00);
  a17=arg[0]? arg[0][1] : 0;
  a20=mixedctl_sin(a17);
  a06=(a20*a01);
  a06=(a15*a06);
  a29=(a23*a06);
  a29=(a18*a29);
  a00=(a00+a01);
  a18=(a18*a00);
  a06=(a18*a06);
  a06=(a13*a06);
  a06=(a29+a06);
  a06=(a07+a06);
  a00=mixedctl_cos(a17);
  a30=(a04*a00);
  a03=(a03+a30);
  a30=(a06/a03);
  a10=(a10*a00);
  a10=(a09+a10);
  a10=(a10/a03);
  a00=(a13/a03);
  a31=(a00*a10);
  a31=(a31*a03);
  a32=casadi_sq(a10);
  a32=(a32*a03);
  a32=(a09-a32);
  a31=(a31/a32);
  a14=(a21+a14);
  a33=(a16*a28);
  a33=(a04*a33);
  a08=(a11*a08);
  a12=(a09*a12);
  a08=(a08+a12);
  a33=(a33+a08);
  a14=(a14+a33);
  a08=arg[2]? arg[2][1] : 0;
  a12=(a05-a17);
  a08=(a08*a12);
  a14=(a14+a08);
  a08=arg[2]? arg[2][5] : 0;
  a01=(a24-a01);
  a08=(a08*a01);
  a14=(a14+a08);
  a08=arg[2]? arg[2][9] : 0;
  a01=arg[0]? arg[0][7] : 0;
  a08=(a08*a01);
  a14=(a14+a08);
  a08=arg[2]? arg[2][3] : 0;
  a01=1000.;
  a33=(a33/a01);
  a05=(a05+a33);
  a33=arg[0]? arg[0][2] : 0;
  a05=(a05-a33);
  a08=(a08*a05);
  a05=arg[2]? arg[2][7] : 0;
  a16=(a16*a26);
  a25=(a25*a28);
  a16=(a16+a25);
  a27=(a27*a21);
  a16=(a16-a27);
  a04=(a04*a16);
  a11=(a11*a19);
  a19=arg[1]? arg[1][7] : 0;
  a09=(a09*a19);
  a11=(a11+a09);
  a04=(a04+a11);
  a04=(a04/a01);
  a24=(a24+a04);
  a24=(a24-a02);
  a05=(a05*a24);
  a08=(a08+a05);
  a14=(a14+a08);
  a08=(a33-a17);
  a08=(a01*a08);
  a08=(a14-a08);
  a05=(a00*a06);
  a08=(a08-a05);
  a18=(a18*a23);
  a15=(a15*a18);
  a20=(a20*a15);
  a20=(a20-a29);
  a17=(a17-a33);
  a01=(a01*a17);
  a20=(a20+a01);
  a06=(a10*a06);
  a20=(a20+a06);
  a06=(a31*a20);
  a08=(a08-a06);
  a06=casadi_sq(a00);
  a06=(a06*a03);
  a13=(a13-a06);
  a06=casadi_sq(a31);
  a06=(a06*a32);
  a13=(a13-a06);
  a08=(a08/a13);
  a31=(a31*a08);
  a20=(a20/a32);
  a31=(a31-a20);
  a10=(a10*a31);
  a30=(a30-a10);
  a00=(a00*a08);
  a30=(a30-a00);
  if (res[0]!=0) res[0][3]=a30;
  if (res[0]!=0) res[0][4]=a31;
  if (res[0]!=0) res[0][5]=a08;
  if (res[0]!=0) res[0][6]=a22;
  if (res[0]!=0) res[0][7]=a12;
  if (res[1]!=0) res[1][0]=a07;
  if (res[1]!=0) res[1][1]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_closed_loop_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void arm2r_inverse_closed_loop_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void arm2r_inverse_closed_loop_incref(void) {
}

CASADI_SYMBOL_EXPORT void arm2r_inverse_closed_loop_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int arm2r_inverse_closed_loop_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int arm2r_inverse_closed_loop_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real arm2r_inverse_closed_loop_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_inverse_closed_loop_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X";
    case 1: return "ref";
    case 2: return "gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* arm2r_inverse_closed_loop_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "X_dot";
    case 1: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_inverse_closed_loop_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_inverse_closed_loop_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s8;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_closed_loop_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_inverse_closed_loop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* part 4 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 5 /* batch */
#undef CASADI_PREFIX
#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE 0
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
static inline float mixedctl_sincosf(float x, int cosine) {
  float k, t, u, v, h, r, lo, z, s, c, p;
  int q;
  const float big = 1024.0f;
  const float xs = fabsf(x) < big ? x : 0.0f; /* no float-to-int overflow for large or NaN x */
  k = (xs * 6.36619772367581343076e-1f + 12582912.0f) - 12582912.0f; /* nearest q: x ~ q pi/2 */
  q = (int)k;
  t = xs - k * 1.5703125f; /* exact: k has at most 11 bits, pi/2's first part 8 */
  u = k * 4.837512969970703125e-4f; /* exact: 12 bits */
  v = k * 7.54978995489188216e-8f;
  h = t - u; /* the reduced angle as r + lo: the two roundings recovered */
  lo = (t - h) - u;
  r = h - v;
  lo += (h - r) - v;
  z = r * r;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * r;
  s = r + (s + lo); /* sin(r + lo) = sin r + lo cos r, to the last bit */
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z;
  c = c * z - 0.5f * z + 1.0f - lo * r; /* cos(r + lo) = cos r - lo sin r */
  q += cosine; /* sin: s, c, -s, -c by quadrant; cos: the next quadrant's */
  p = (q & 1) ? c : s;
  if (q & 2) p = -p;
  if (!(fabsf(x) < big)) p = cosine ? cosf(x) : sinf(x); /* last: the shared part stays shared */
  return p;
}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
#define mixedctl_tan tanf
#define mixedctl_sqrt sqrtf
#define mixedctl_fabs fabsf
#define mixedctl_floor floorf
#define mixedctl_ceil ceilf
#define mixedctl_exp expf
#define mixedctl_log logf
#define mixedctl_pow powf
#define mixedctl_atan2 atan2f
#define mixedctl_asin asinf
#define mixedctl_acos acosf
#define mixedctl_atan atanf
#define mixedctl_tanh tanhf
#define mixedctl_sinh sinhf
#define mixedctl_cosh coshf
#define mixedctl_fmin fminf
#define mixedctl_fmax fmaxf
#define mixedctl_erf erff
#else
#ifndef casadi_real
#define casadi_real double
#endif
#define mixedctl_sin sin
#define mixedctl_cos cos
#define mixedctl_tan tan
#define mixedctl_sqrt sqrt
#define mixedctl_fabs fabs
#define mixedctl_floor floor
#define mixedctl_ceil ceil
#define mixedctl_exp exp
#define mixedctl_log log
#define mixedctl_pow pow
#define mixedctl_atan2 atan2
#define mixedctl_asin asin
#define mixedctl_acos acos
#define mixedctl_atan atan
#define mixedctl_tanh tanh
#define mixedctl_sinh sinh
#define mixedctl_cosh cosh
#define mixedctl_fmin fmin
#define mixedctl_fmax fmax
#define mixedctl_erf erf
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif
#ifndef CASADI_SYMBOL_EXPORT
#if defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
#define CASADI_SYMBOL_EXPORT __attribute__((visibility("default")))
#else
#define CASADI_SYMBOL_EXPORT
#endif
#endif
int arm2r_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw,
    casadi_real* w, int mem);
#if !MIXEDCTL_SINGLE
#include <stdint.h>
int arm2r_x_dot_p(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_reduced_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_rigid_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_pd_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_inverse_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_passivity_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_reduced_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
int arm2r_inverse_closed_loop(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,
    int mem);
#ifndef ARM2R_LANES
#define ARM2R_LANES 16
#endif
static void arm2r_bxdp_pre(const casadi_real* restrict in2, casadi_real* restrict pre) {
  int l;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v4 = in2[4 * ARM2R_LANES + l];
    const casadi_real v6 = in2[5 * ARM2R_LANES + l];
    const casadi_real v9 = in2[18 * ARM2R_LANES + l];
    const casadi_real v10 = v9 * v9;
    const casadi_real v18 = in2[7 * ARM2R_LANES + l];
    const casadi_real v19 = ((casadi_real)5.0) * v18;
    const casadi_real v28 = in2[15 * ARM2R_LANES + l];
    const casadi_real v29 = in2[14 * ARM2R_LANES + l];
    const casadi_real v31 = in2[16 * ARM2R_LANES + l];
    const casadi_real v59 = ((casadi_real)0.25) * v29;
    const casadi_real v60 = ((casadi_real)0.125) + v59;
    const casadi_real v61 = ((casadi_real)0.5) * v29;
    const casadi_real v62 = 2. * v28;
    const casadi_real v63 = v61 * v62;
    const casadi_real v64 = v28 * v63;
    const casadi_real v65 = 2. * v31;
    const casadi_real v66 = v61 * v65;
    const casadi_real v67 = v31 * v66;
    const casadi_real v68 = v64 + v67;
    const casadi_real v70 = in2[8 * ARM2R_LANES + l];
    const casadi_real v71 = ((casadi_real)0.10729166666666667) * v70;
    const casadi_real v72 = v68 + v71;
    const casadi_real v74 = ((casadi_real)0.3125) * v18;
    const casadi_real v75 = v72 + v74;
    const casadi_real v76 = v60 + v75;
    const casadi_real v78 = ((casadi_real)1.25) * v18;
    const casadi_real v79 = v76 + v78;
    const casadi_real v81 = in2[1 * ARM2R_LANES + l];
    const casadi_real v82 = ((casadi_real)0.21458333333333335) * v81;
    const casadi_real v83 = v79 + v82;
    const casadi_real v85 = in2[0 * ARM2R_LANES + l];
    const casadi_real v86 = ((casadi_real)0.625) * v85;
    const casadi_real v87 = v83 + v86;
    const casadi_real v88 = in2[9 * ARM2R_LANES + l];
    const casadi_real v89 = ((casadi_real)0.5) * v88;
    const casadi_real v90 = v87 + v89;
    const casadi_real v91 = in2[2 * ARM2R_LANES + l];
    const casadi_real v92 = ((casadi_real)0.5) * v91;
    const casadi_real v93 = v90 + v92;
    const casadi_real v94 = v28 * v29;
    const casadi_real v95 = ((casadi_real)0.5) * v94;
    const casadi_real v96 = v28 * v61;
    const casadi_real v97 = ((casadi_real)0.625) * v18;
    const casadi_real v98 = v96 + v97;
    const casadi_real v99 = v95 + v98;
    const casadi_real v100 = v99 + v97;
    const casadi_real v103 = v31 * v29;
    const casadi_real v104 = ((casadi_real)0.5) * v103;
    const casadi_real v105 = v31 * v61;
    const casadi_real v106 = v104 + v105;
    const casadi_real v110 = v95 + v97;
    const casadi_real v125 = in2[10 * ARM2R_LANES + l];
    const casadi_real v126 = ((casadi_real)1000.0) * v125;
    const casadi_real v130 = in2[13 * ARM2R_LANES + l];
    const casadi_real v135 = in2[11 * ARM2R_LANES + l];
    const casadi_real v137 = in2[12 * ARM2R_LANES + l];
    pre[0 * ARM2R_LANES + l] = v4;
    pre[1 * ARM2R_LANES + l] = v6;
    pre[2 * ARM2R_LANES + l] = v10;
    pre[3 * ARM2R_LANES + l] = v19;
    pre[4 * ARM2R_LANES + l] = v31;
    pre[5 * ARM2R_LANES + l] = v29;
    pre[6 * ARM2R_LANES + l] = v28;
    pre[7 * ARM2R_LANES + l] = v100;
    pre[8 * ARM2R_LANES + l] = v93;
    pre[9 * ARM2R_LANES + l] = v106;
    pre[10 * ARM2R_LANES + l] = v110;
    pre[11 * ARM2R_LANES + l] = v75;
    pre[12 * ARM2R_LANES + l] = v104;
    pre[13 * ARM2R_LANES + l] = v89;
    pre[14 * ARM2R_LANES + l] = v126;
    pre[15 * ARM2R_LANES + l] = v130;
    pre[16 * ARM2R_LANES + l] = v135;
    pre[17 * ARM2R_LANES + l] = v137;
  }
}

static void arm2r_bxdp(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict pre, casadi_real* restrict out0) {
  int l;
  (void)in0; (void)in1; (void)pre; (void)out0;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real p4 = pre[0 * ARM2R_LANES + l];
    const casadi_real p6 = pre[1 * ARM2R_LANES + l];
    const casadi_real p10 = pre[2 * ARM2R_LANES + l];
    const casadi_real p19 = pre[3 * ARM2R_LANES + l];
    const casadi_real p31 = pre[4 * ARM2R_LANES + l];
    const casadi_real p29 = pre[5 * ARM2R_LANES + l];
    const casadi_real p28 = pre[6 * ARM2R_LANES + l];
    const casadi_real p100 = pre[7 * ARM2R_LANES + l];
    const casadi_real p93 = pre[8 * ARM2R_LANES + l];
    const casadi_real p106 = pre[9 * ARM2R_LANES + l];
    const casadi_real p110 = pre[10 * ARM2R_LANES + l];
    const casadi_real p75 = pre[11 * ARM2R_LANES + l];
    const casadi_real p104 = pre[12 * ARM2R_LANES + l];
    const casadi_real p89 = pre[13 * ARM2R_LANES + l];
    const casadi_real p126 = pre[14 * ARM2R_LANES + l];
    const casadi_real p130 = pre[15 * ARM2R_LANES + l];
    const casadi_real p135 = pre[16 * ARM2R_LANES + l];
    const casadi_real p137 = pre[17 * ARM2R_LANES + l];
    const casadi_real v0 = in0[3 * ARM2R_LANES + l];
    const casadi_real v1 = in0[4 * ARM2R_LANES + l];
    const casadi_real v2 = in0[5 * ARM2R_LANES + l];
    const casadi_real v3 = in1[0 * ARM2R_LANES + l];
    const casadi_real v5 = p4 * v0;
    const casadi_real v7 = p6 * v0;
    const casadi_real v8 = v0 * v0;
    const casadi_real v11 = v8 + p10;
    const casadi_real v12 = sqrt(v11);
    const casadi_real v13 = v7 / v12;
    const casadi_real v14 = v5 + v13;
    const casadi_real v15 = v3 - v14;
    const casadi_real v20 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v21 = sin(v20);
#else
    union { double d; uint64_t i; } v21u, v21t;
    uint64_t v21n;
    double v21k;
    v21u.d = v20 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v21n = v21u.i;
    v21k = v21u.d - 6755399441055744.0;
    {
    const double v21a = v20 - v21k * 1.57079632673412561417e+00;
    const double v21b = v21k * 6.07710050630396597660e-11;
    const double v21x = v21a - v21b;
    const double v21y = ((v21a - v21x) - v21b) - v21k * 2.02226624879595063154e-21;
    const double v21z = v21x * v21x, v21v = v21z * v21x, v21h = 0.5 * v21z, v21w = 1.0 - v21h;
    const double v21s = v21x - ((v21z * (0.5 * v21y - v21v * (8.33333333332248946124e-03
        + v21z * (-1.98412698298579493134e-04 + v21z * (2.75573137070700676789e-06
        + v21z * (-2.50507602534068634195e-08 + v21z * 1.58969099521155010221e-10)))))
        - v21y) - v21v * -1.66666666666666324348e-01);
    const double v21c = v21w + (((1.0 - v21w) - v21h) + (v21z * v21z
        * (4.16666666666666019037e-02 + v21z * (-1.38888888888741095749e-03
        + v21z * (2.48015872894767294178e-05 + v21z * (-2.75573143513906633035e-07
        + v21z * (2.08757232129817482790e-09 + v21z * -1.13596475577881948265e-11)))))
        - v21x * v21y));
    const uint64_t v21o = (uint64_t)0 - (v21n & 1u);
    v21u.d = v21c;
    v21t.d = v21s;
    v21u.i = ((v21u.i & v21o) | (v21t.i & ~v21o)) ^ (((v21n >> 1) & 1u) << 63);
    }
    const casadi_real v21 = v21u.d;
#endif
    const casadi_real v23 = ((casadi_real)0.5) * v0;
    const casadi_real v24 = v0 * v23;
    const casadi_real v25 = v21 * v24;
    const casadi_real v26 = p19 * v25;
    const casadi_real v27 = ((casadi_real)0.25) * v26;
    const casadi_real v30 = v0 + v1;
    const casadi_real v32 = v30 * p31;
    const casadi_real v33 = v30 * v32;
    const casadi_real v34 = v25 - v33;
    const casadi_real v35 = p29 * v34;
    const casadi_real v36 = p28 * v35;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v37 = cos(v20);
#else
    union { double d; uint64_t i; } v37u, v37t;
    uint64_t v37n;
    double v37k;
    v37u.d = v20 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v37n = v37u.i;
    v37k = v37u.d - 6755399441055744.0;
    {
    const double v37a = v20 - v37k * 1.57079632673412561417e+00;
    const double v37b = v37k * 6.07710050630396597660e-11;
    const double v37x = v37a - v37b;
    const double v37y = ((v37a - v37x) - v37b) - v37k * 2.02226624879595063154e-21;
    const double v37z = v37x * v37x, v37v = v37z * v37x, v37h = 0.5 * v37z, v37w = 1.0 - v37h;
    const double v37s = v37x - ((v37z * (0.5 * v37y - v37v * (8.33333333332248946124e-03
        + v37z * (-1.98412698298579493134e-04 + v37z * (2.75573137070700676789e-06
        + v37z * (-2.50507602534068634195e-08 + v37z * 1.58969099521155010221e-10)))))
        - v37y) - v37v * -1.66666666666666324348e-01);
    const double v37c = v37w + (((1.0 - v37w) - v37h) + (v37z * v37z
        * (4.16666666666666019037e-02 + v37z * (-1.38888888888741095749e-03
        + v37z * (2.48015872894767294178e-05 + v37z * (-2.75573143513906633035e-07
        + v37z * (2.08757232129817482790e-09 + v37z * -1.13596475577881948265e-11)))))
        - v37x * v37y));
    const uint64_t v37o = (uint64_t)0 - (v37n & 1u);
    v37u.d = v37s;
    v37t.d = v37c;
    v37u.i = ((v37u.i & v37o) | (v37t.i & ~v37o)) ^ ((((v37n >> 1) ^ v37n) & 1u) << 63);
    }
    const casadi_real v37 = v37u.d;
#endif
    const casadi_real v38 = v37 * v24;
    const casadi_real v39 = v30 * p28;
    const casadi_real v40 = v30 * v39;
    const casadi_real v41 = v38 + v40;
    const casadi_real v42 = p29 * v41;
    const casadi_real v43 = p31 * v42;
    const casadi_real v44 = v36 + v43;
    const casadi_real v45 = v27 + v44;
    const casadi_real v46 = v26 + v35;
    const casadi_real v47 = v37 * v46;
    const casadi_real v48 = ((casadi_real)0.25) * v30;
    const casadi_real v49 = v30 * v48;
    const casadi_real v50 = v38 + v49;
    const casadi_real v51 = p19 * v50;
    const casadi_real v52 = v51 + v42;
    const casadi_real v53 = v21 * v52;
    const casadi_real v54 = v47 - v53;
    const casadi_real v55 = ((casadi_real)0.5) * v54;
    const casadi_real v56 = v45 + v55;
    const casadi_real v57 = v15 - v56;
    const casadi_real v101 = p100 * v37;
    const casadi_real v102 = p93 + v101;
    const casadi_real v107 = p106 * v21;
    const casadi_real v108 = v102 - v107;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r108 = 1. / v108;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v109 = v57 / v108;
#else
    const casadi_real v109 = v57 * r108;
#endif
    const casadi_real v111 = p110 * v37;
    const casadi_real v112 = p75 + v111;
    const casadi_real v113 = p104 * v21;
    const casadi_real v114 = v112 - v113;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v115 = v114 / v108;
#else
    const casadi_real v115 = v114 * r108;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v116 = p89 / v108;
#else
    const casadi_real v116 = p89 * r108;
#endif
    const casadi_real v117 = v116 * v115;
    const casadi_real v118 = v117 * v108;
    const casadi_real v119 = v115 * v115;
    const casadi_real v120 = v119 * v108;
    const casadi_real v121 = p75 - v120;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r121 = 1. / v121;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v122 = v118 / v121;
#else
    const casadi_real v122 = v118 * r121;
#endif
    const casadi_real v123 = in1[1 * ARM2R_LANES + l];
    const casadi_real v127 = in0[2 * ARM2R_LANES + l];
    const casadi_real v128 = v20 - v127;
    const casadi_real v129 = p126 * v128;
    const casadi_real v131 = v1 - v2;
    const casadi_real v132 = p130 * v131;
    const casadi_real v133 = v129 + v132;
    const casadi_real v134 = v123 + v133;
    const casadi_real v136 = p135 * v2;
    const casadi_real v138 = p137 * v2;
    const casadi_real v139 = v2 * v2;
    const casadi_real v140 = v139 + p10;
    const casadi_real v141 = sqrt(v140);
    const casadi_real v142 = v138 / v141;
    const casadi_real v143 = v136 + v142;
    const casadi_real v144 = v134 - v143;
    const casadi_real v145 = v116 * v57;
    const casadi_real v146 = v144 - v145;
    const casadi_real v147 = v133 + v45;
    const casadi_real v148 = v115 * v57;
    const casadi_real v149 = v147 + v148;
    const casadi_real v150 = v122 * v149;
    const casadi_real v151 = v146 - v150;
    const casadi_real v152 = v116 * v116;
    const casadi_real v153 = v152 * v108;
    const casadi_real v154 = p89 - v153;
    const casadi_real v155 = v122 * v122;
    const casadi_real v156 = v155 * v121;
    const casadi_real v157 = v154 - v156;
    const casadi_real v158 = v151 / v157;
    const casadi_real v159 = v122 * v158;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v160 = v149 / v121;
#else
    const casadi_real v160 = v149 * r121;
#endif
    const casadi_real v161 = v159 - v160;
    const casadi_real v162 = v115 * v161;
    const casadi_real v163 = v109 - v162;
    const casadi_real v164 = v116 * v158;
    const casadi_real v165 = v163 - v164;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v165;
    out0[4 * ARM2R_LANES + l] = v161;
    out0[5 * ARM2R_LANES + l] = v158;
  }
}

static void arm2r_bk0(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)in3; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v2 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v3 = cos(v2);
#else
    union { double d; uint64_t i; } v3u, v3t;
    uint64_t v3n;
    double v3k;
    v3u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v3n = v3u.i;
    v3k = v3u.d - 6755399441055744.0;
    {
    const double v3a = v2 - v3k * 1.57079632673412561417e+00;
    const double v3b = v3k * 6.07710050630396597660e-11;
    const double v3x = v3a - v3b;
    const double v3y = ((v3a - v3x) - v3b) - v3k * 2.02226624879595063154e-21;
    const double v3z = v3x * v3x, v3v = v3z * v3x, v3h = 0.5 * v3z, v3w = 1.0 - v3h;
    const double v3s = v3x - ((v3z * (0.5 * v3y - v3v * (8.33333333332248946124e-03
        + v3z * (-1.98412698298579493134e-04 + v3z * (2.75573137070700676789e-06
        + v3z * (-2.50507602534068634195e-08 + v3z * 1.58969099521155010221e-10)))))
        - v3y) - v3v * -1.66666666666666324348e-01);
    const double v3c = v3w + (((1.0 - v3w) - v3h) + (v3z * v3z
        * (4.16666666666666019037e-02 + v3z * (-1.38888888888741095749e-03
        + v3z * (2.48015872894767294178e-05 + v3z * (-2.75573143513906633035e-07
        + v3z * (2.08757232129817482790e-09 + v3z * -1.13596475577881948265e-11)))))
        - v3x * v3y));
    const uint64_t v3o = (uint64_t)0 - (v3n & 1u);
    v3u.d = v3s;
    v3t.d = v3c;
    v3u.i = ((v3u.i & v3o) | (v3t.i & ~v3o)) ^ ((((v3n >> 1) ^ v3n) & 1u) << 63);
    }
    const casadi_real v3 = v3u.d;
#endif
    const casadi_real v4 = ((casadi_real)1.25) * v3;
    const casadi_real v5 = ((casadi_real)3.6343750000000004) + v4;
    const casadi_real v6 = in1[0 * ARM2R_LANES + l];
    const casadi_real v7 = v5 * v6;
    const casadi_real v10 = ((casadi_real)0.625) * v3;
    const casadi_real v11 = ((casadi_real)0.4197916666666667) + v10;
    const casadi_real v14 = in0[2 * ARM2R_LANES + l];
    const casadi_real v15 = v14 - v2;
    const casadi_real v16 = ((casadi_real)1000.0) * v15;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v17 = sin(v2);
#else
    union { double d; uint64_t i; } v17u, v17t;
    uint64_t v17n;
    double v17k;
    v17u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v17n = v17u.i;
    v17k = v17u.d - 6755399441055744.0;
    {
    const double v17a = v2 - v17k * 1.57079632673412561417e+00;
    const double v17b = v17k * 6.07710050630396597660e-11;
    const double v17x = v17a - v17b;
    const double v17y = ((v17a - v17x) - v17b) - v17k * 2.02226624879595063154e-21;
    const double v17z = v17x * v17x, v17v = v17z * v17x, v17h = 0.5 * v17z, v17w = 1.0 - v17h;
    const double v17s = v17x - ((v17z * (0.5 * v17y - v17v * (8.33333333332248946124e-03
        + v17z * (-1.98412698298579493134e-04 + v17z * (2.75573137070700676789e-06
        + v17z * (-2.50507602534068634195e-08 + v17z * 1.58969099521155010221e-10)))))
        - v17y) - v17v * -1.66666666666666324348e-01);
    const double v17c = v17w + (((1.0 - v17w) - v17h) + (v17z * v17z
        * (4.16666666666666019037e-02 + v17z * (-1.38888888888741095749e-03
        + v17z * (2.48015872894767294178e-05 + v17z * (-2.75573143513906633035e-07
        + v17z * (2.08757232129817482790e-09 + v17z * -1.13596475577881948265e-11)))))
        - v17x * v17y));
    const uint64_t v17o = (uint64_t)0 - (v17n & 1u);
    v17u.d = v17c;
    v17t.d = v17s;
    v17u.i = ((v17u.i & v17o) | (v17t.i & ~v17o)) ^ (((v17n >> 1) & 1u) << 63);
    }
    const casadi_real v17 = v17u.d;
#endif
    const casadi_real v18 = in0[3 * ARM2R_LANES + l];
    const casadi_real v20 = ((casadi_real)0.5) * v18;
    const casadi_real v21 = v18 * v20;
    const casadi_real v22 = v17 * v21;
    const casadi_real v23 = ((casadi_real)1.25) * v22;
    const casadi_real v24 = v16 - v23;
    const casadi_real v25 = v11 * v6;
    const casadi_real v26 = v24 - v25;
    const casadi_real v27 = ((casadi_real)2.3821339950372207) * v26;
    const casadi_real v28 = v11 * v27;
    const casadi_real v29 = v7 + v28;
    const casadi_real v33 = in1[1 * ARM2R_LANES + l];
    const casadi_real v34 = ((casadi_real)0.25) * v33;
    const casadi_real v35 = v18 * v34;
    const casadi_real v36 = ((casadi_real)0.5) * v6;
    const casadi_real v37 = v6 * v36;
    const casadi_real v38 = v35 + v37;
    const casadi_real v39 = ((casadi_real)0.5) * v33;
    const casadi_real v40 = v39 * v20;
    const casadi_real v41 = v38 + v40;
    const casadi_real v42 = v17 * v41;
    const casadi_real v43 = in0[4 * ARM2R_LANES + l];
    const casadi_real v44 = v43 * v3;
    const casadi_real v45 = v18 * v36;
    const casadi_real v46 = v6 * v20;
    const casadi_real v47 = v45 + v46;
    const casadi_real v48 = v44 * v47;
    const casadi_real v49 = v42 + v48;
    const casadi_real v50 = v27 * v3;
    const casadi_real v51 = v43 * v17;
    const casadi_real v52 = v43 * v51;
    const casadi_real v53 = v50 - v52;
    const casadi_real v54 = ((casadi_real)0.5) * v53;
    const casadi_real v55 = v54 * v21;
    const casadi_real v56 = v49 + v55;
    const casadi_real v57 = v51 * v39;
    const casadi_real v58 = v43 * v44;
    const casadi_real v59 = v27 * v17;
    const casadi_real v60 = v58 + v59;
    const casadi_real v61 = ((casadi_real)0.5) * v60;
    const casadi_real v62 = v61 * v36;
    const casadi_real v63 = v57 + v62;
    const casadi_real v64 = v56 - v63;
    const casadi_real v65 = ((casadi_real)2.5) * v64;
    const casadi_real v66 = in2[9];
    const casadi_real v67 = in3[1];
    const casadi_real v68 = in2[1];
    const casadi_real v69 = v68 - v2;
    const casadi_real v70 = v67 * v69;
    const casadi_real v71 = in3[3];
    const casadi_real v72 = in2[3];
    const casadi_real v73 = v72 - v43;
    const casadi_real v74 = v71 * v73;
    const casadi_real v75 = v70 + v74;
    const casadi_real v76 = in3[5];
    const casadi_real v77 = in2[5];
    const casadi_real v78 = v77 - v27;
    const casadi_real v79 = v76 * v78;
    const casadi_real v80 = v75 + v79;
    const casadi_real v81 = in3[7];
    const casadi_real v82 = in2[7];
    const casadi_real v83 = in0[5 * ARM2R_LANES + l];
    const casadi_real v84 = v83 - v43;
    const casadi_real v85 = ((casadi_real)1000.0) * v84;
    const casadi_real v86 = v17 * v47;
    const casadi_real v87 = v44 * v21;
    const casadi_real v88 = v86 + v87;
    const casadi_real v89 = v51 * v36;
    const casadi_real v90 = v88 - v89;
    const casadi_real v91 = ((casadi_real)1.25) * v90;
    const casadi_real v92 = v85 - v91;
    const casadi_real v93 = v11 * v33;
    const casadi_real v94 = v92 - v93;
    const casadi_real v95 = ((casadi_real)2.3821339950372207) * v94;
    const casadi_real v96 = v82 - v95;
    const casadi_real v97 = v81 * v96;
    const casadi_real v98 = v80 + v97;
    const casadi_real v99 = v66 + v98;
    const casadi_real v100 = ((casadi_real)0.4197916666666667) * v99;
    const casadi_real v101 = v65 + v100;
    const casadi_real v102 = in2[8];
    const casadi_real v103 = in3[0];
    const casadi_real v104 = in2[0];
    const casadi_real v105 = in0[0 * ARM2R_LANES + l];
    const casadi_real v106 = v104 - v105;
    const casadi_real v107 = v103 * v106;
    const casadi_real v108 = in3[2];
    const casadi_real v109 = in2[2];
    const casadi_real v110 = v109 - v18;
    const casadi_real v111 = v108 * v110;
    const casadi_real v112 = v107 + v111;
    const casadi_real v113 = in3[4];
    const casadi_real v114 = in2[4];
    const casadi_real v115 = v114 - v6;
    const casadi_real v116 = v113 * v115;
    const casadi_real v117 = v112 + v116;
    const casadi_real v118 = in3[6];
    const casadi_real v119 = in2[6];
    const casadi_real v120 = v119 - v33;
    const casadi_real v121 = v118 * v120;
    const casadi_real v122 = v117 + v121;
    const casadi_real v123 = v102 + v122;
    const casadi_real v124 = v11 * v123;
    const casadi_real v125 = v101 + v124;
    const casadi_real v126 = ((casadi_real)0.001) * v125;
    const casadi_real v127 = v27 + v126;
    const casadi_real v128 = ((casadi_real)0.5) * v127;
    const casadi_real v129 = v29 + v128;
    const casadi_real v131 = v17 * v43;
    const casadi_real v132 = ((casadi_real)5.0) * v131;
    const casadi_real v133 = v20 * v132;
    const casadi_real v134 = ((casadi_real)0.25) * v133;
    const casadi_real v135 = v18 + v43;
    const casadi_real v136 = ((casadi_real)0.25) * v135;
    const casadi_real v137 = v136 * v132;
    const casadi_real v138 = ((casadi_real)0.5) * v137;
    const casadi_real v139 = v134 + v138;
    const casadi_real v140 = v129 - v139;
    const casadi_real v141 = v36 + v128;
    const casadi_real v142 = v141 + v16;
    out0[0 * ARM2R_LANES + l] = v140;
    out0[1 * ARM2R_LANES + l] = v142;
    out1[0 * ARM2R_LANES + l] = v33;
    out1[1 * ARM2R_LANES + l] = v123;
  }
}

static void arm2r_bp0(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v0 = in0[3 * ARM2R_LANES + l];
    const casadi_real v1 = in0[4 * ARM2R_LANES + l];
    const casadi_real v2 = in0[5 * ARM2R_LANES + l];
    const casadi_real v5 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v6 = cos(v5);
#else
    union { double d; uint64_t i; } v6u, v6t;
    uint64_t v6n;
    double v6k;
    v6u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v6n = v6u.i;
    v6k = v6u.d - 6755399441055744.0;
    {
    const double v6a = v5 - v6k * 1.57079632673412561417e+00;
    const double v6b = v6k * 6.07710050630396597660e-11;
    const double v6x = v6a - v6b;
    const double v6y = ((v6a - v6x) - v6b) - v6k * 2.02226624879595063154e-21;
    const double v6z = v6x * v6x, v6v = v6z * v6x, v6h = 0.5 * v6z, v6w = 1.0 - v6h;
    const double v6s = v6x - ((v6z * (0.5 * v6y - v6v * (8.33333333332248946124e-03
        + v6z * (-1.98412698298579493134e-04 + v6z * (2.75573137070700676789e-06
        + v6z * (-2.50507602534068634195e-08 + v6z * 1.58969099521155010221e-10)))))
        - v6y) - v6v * -1.66666666666666324348e-01);
    const double v6c = v6w + (((1.0 - v6w) - v6h) + (v6z * v6z
        * (4.16666666666666019037e-02 + v6z * (-1.38888888888741095749e-03
        + v6z * (2.48015872894767294178e-05 + v6z * (-2.75573143513906633035e-07
        + v6z * (2.08757232129817482790e-09 + v6z * -1.13596475577881948265e-11)))))
        - v6x * v6y));
    const uint64_t v6o = (uint64_t)0 - (v6n & 1u);
    v6u.d = v6s;
    v6t.d = v6c;
    v6u.i = ((v6u.i & v6o) | (v6t.i & ~v6o)) ^ ((((v6n >> 1) ^ v6n) & 1u) << 63);
    }
    const casadi_real v6 = v6u.d;
#endif
    const casadi_real v7 = ((casadi_real)1.25) * v6;
    const casadi_real v8 = ((casadi_real)3.6343750000000004) + v7;
    const casadi_real v9 = in0[6 * ARM2R_LANES + l];
    const casadi_real v10 = v8 * v9;
    const casadi_real v13 = ((casadi_real)0.625) * v6;
    const casadi_real v14 = ((casadi_real)0.4197916666666667) + v13;
    const casadi_real v17 = in0[2 * ARM2R_LANES + l];
    const casadi_real v18 = v17 - v5;
    const casadi_real v19 = ((casadi_real)1000.0) * v18;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v20 = sin(v5);
#else
    union { double d; uint64_t i; } v20u, v20t;
    uint64_t v20n;
    double v20k;
    v20u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v20n = v20u.i;
    v20k = v20u.d - 6755399441055744.0;
    {
    const double v20a = v5 - v20k * 1.57079632673412561417e+00;
    const double v20b = v20k * 6.07710050630396597660e-11;
    const double v20x = v20a - v20b;
    const double v20y = ((v20a - v20x) - v20b) - v20k * 2.02226624879595063154e-21;
    const double v20z = v20x * v20x, v20v = v20z * v20x, v20h = 0.5 * v20z, v20w = 1.0 - v20h;
    const double v20s = v20x - ((v20z * (0.5 * v20y - v20v * (8.33333333332248946124e-03
        + v20z * (-1.98412698298579493134e-04 + v20z * (2.75573137070700676789e-06
        + v20z * (-2.50507602534068634195e-08 + v20z * 1.58969099521155010221e-10)))))
        - v20y) - v20v * -1.66666666666666324348e-01);
    const double v20c = v20w + (((1.0 - v20w) - v20h) + (v20z * v20z
        * (4.16666666666666019037e-02 + v20z * (-1.38888888888741095749e-03
        + v20z * (2.48015872894767294178e-05 + v20z * (-2.75573143513906633035e-07
        + v20z * (2.08757232129817482790e-09 + v20z * -1.13596475577881948265e-11)))))
        - v20x * v20y));
    const uint64_t v20o = (uint64_t)0 - (v20n & 1u);
    v20u.d = v20c;
    v20t.d = v20s;
    v20u.i = ((v20u.i & v20o) | (v20t.i & ~v20o)) ^ (((v20n >> 1) & 1u) << 63);
    }
    const casadi_real v20 = v20u.d;
#endif
    const casadi_real v22 = ((casadi_real)0.5) * v0;
    const casadi_real v23 = v0 * v22;
    const casadi_real v24 = v20 * v23;
    const casadi_real v25 = ((casadi_real)1.25) * v24;
    const casadi_real v26 = v19 - v25;
    const casadi_real v27 = v14 * v9;
    const casadi_real v28 = v26 - v27;
    const casadi_real v29 = ((casadi_real)2.3821339950372207) * v28;
    const casadi_real v30 = v14 * v29;
    const casadi_real v31 = v10 + v30;
    const casadi_real v35 = in0[7 * ARM2R_LANES + l];
    const casadi_real v36 = ((casadi_real)0.25) * v35;
    const casadi_real v37 = v0 * v36;
    const casadi_real v38 = ((casadi_real)0.5) * v9;
    const casadi_real v39 = v9 * v38;
    const casadi_real v40 = v37 + v39;
    const casadi_real v41 = ((casadi_real)0.5) * v35;
    const casadi_real v42 = v41 * v22;
    const casadi_real v43 = v40 + v42;
    const casadi_real v44 = v20 * v43;
    const casadi_real v45 = v1 * v6;
    const casadi_real v46 = v0 * v38;
    const casadi_real v47 = v9 * v22;
    const casadi_real v48 = v46 + v47;
    const casadi_real v49 = v45 * v48;
    const casadi_real v50 = v44 + v49;
    const casadi_real v51 = v29 * v6;
    const casadi_real v52 = v1 * v20;
    const casadi_real v53 = v1 * v52;
    const casadi_real v54 = v51 - v53;
    const casadi_real v55 = ((casadi_real)0.5) * v54;
    const casadi_real v56 = v55 * v23;
    const casadi_real v57 = v50 + v56;
    const casadi_real v58 = v52 * v41;
    const casadi_real v59 = v1 * v45;
    const casadi_real v60 = v29 * v20;
    const casadi_real v61 = v59 + v60;
    const casadi_real v62 = ((casadi_real)0.5) * v61;
    const casadi_real v63 = v62 * v38;
    const casadi_real v64 = v58 + v63;
    const casadi_real v65 = v57 - v64;
    const casadi_real v66 = ((casadi_real)2.5) * v65;
    const casadi_real v67 = in1[9];
    const casadi_real v68 = in2[1];
    const casadi_real v69 = in1[1];
    const casadi_real v70 = v69 - v5;
    const casadi_real v71 = v68 * v70;
    const casadi_real v72 = in2[3];
    const casadi_real v73 = in1[3];
    const casadi_real v74 = v73 - v1;
    const casadi_real v75 = v72 * v74;
    const casadi_real v76 = v71 + v75;
    const casadi_real v77 = in2[5];
    const casadi_real v78 = in1[5];
    const casadi_real v79 = v78 - v29;
    const casadi_real v80 = v77 * v79;
    const casadi_real v81 = v76 + v80;
    const casadi_real v82 = in2[7];
    const casadi_real v83 = in1[7];
    const casadi_real v84 = v2 - v1;
    const casadi_real v85 = ((casadi_real)1000.0) * v84;
    const casadi_real v86 = v20 * v48;
    const casadi_real v87 = v45 * v23;
    const casadi_real v88 = v86 + v87;
    const casadi_real v89 = v52 * v38;
    const casadi_real v90 = v88 - v89;
    const casadi_real v91 = ((casadi_real)1.25) * v90;
    const casadi_real v92 = v85 - v91;
    const casadi_real v93 = v14 * v35;
    const casadi_real v94 = v92 - v93;
    const casadi_real v95 = ((casadi_real)2.3821339950372207) * v94;
    const casadi_real v96 = v83 - v95;
    const casadi_real v97 = v82 * v96;
    const casadi_real v98 = v81 + v97;
    const casadi_real v99 = v67 + v98;
    const casadi_real v100 = ((casadi_real)0.4197916666666667) * v99;
    const casadi_real v101 = v66 + v100;
    const casadi_real v102 = in1[8];
    const casadi_real v103 = in2[0];
    const casadi_real v104 = in1[0];
    const casadi_real v105 = in0[0 * ARM2R_LANES + l];
    const casadi_real v106 = v104 - v105;
    const casadi_real v107 = v103 * v106;
    const casadi_real v108 = in2[2];
    const casadi_real v109 = in1[2];
    const casadi_real v110 = v109 - v0;
    const casadi_real v111 = v108 * v110;
    const casadi_real v112 = v107 + v111;
    const casadi_real v113 = in2[4];
    const casadi_real v114 = in1[4];
    const casadi_real v115 = v114 - v9;
    const casadi_real v116 = v113 * v115;
    const casadi_real v117 = v112 + v116;
    const casadi_real v118 = in2[6];
    const casadi_real v119 = in1[6];
    const casadi_real v120 = v119 - v35;
    const casadi_real v121 = v118 * v120;
    const casadi_real v122 = v117 + v121;
    const casadi_real v123 = v102 + v122;
    const casadi_real v124 = v14 * v123;
    const casadi_real v125 = v101 + v124;
    const casadi_real v126 = ((casadi_real)0.001) * v125;
    const casadi_real v127 = v29 + v126;
    const casadi_real v128 = ((casadi_real)0.5) * v127;
    const casadi_real v129 = v31 + v128;
    const casadi_real v131 = v20 * v1;
    const casadi_real v132 = ((casadi_real)5.0) * v131;
    const casadi_real v133 = v22 * v132;
    const casadi_real v134 = ((casadi_real)0.25) * v133;
    const casadi_real v135 = v0 + v1;
    const casadi_real v136 = ((casadi_real)0.25) * v135;
    const casadi_real v137 = v136 * v132;
    const casadi_real v138 = ((casadi_real)0.5) * v137;
    const casadi_real v139 = v134 + v138;
    const casadi_real v140 = v129 - v139;
    const casadi_real v141 = ((casadi_real)0.5) * v0;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v142 = sin(v5);
#else
    union { double d; uint64_t i; } v142u, v142t;
    uint64_t v142n;
    double v142k;
    v142u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v142n = v142u.i;
    v142k = v142u.d - 6755399441055744.0;
    {
    const double v142a = v5 - v142k * 1.57079632673412561417e+00;
    const double v142b = v142k * 6.07710050630396597660e-11;
    const double v142x = v142a - v142b;
    const double v142y = ((v142a - v142x) - v142b) - v142k * 2.02226624879595063154e-21;
    const double v142z = v142x * v142x, v142v = v142z * v142x, v142h = 0.5 * v142z, v142w = 1.0 - v142h;
    const double v142s = v142x - ((v142z * (0.5 * v142y - v142v * (8.33333333332248946124e-03
        + v142z * (-1.98412698298579493134e-04 + v142z * (2.75573137070700676789e-06
        + v142z * (-2.50507602534068634195e-08 + v142z * 1.58969099521155010221e-10)))))
        - v142y) - v142v * -1.66666666666666324348e-01);
    const double v142c = v142w + (((1.0 - v142w) - v142h) + (v142z * v142z
        * (4.16666666666666019037e-02 + v142z * (-1.38888888888741095749e-03
        + v142z * (2.48015872894767294178e-05 + v142z * (-2.75573143513906633035e-07
        + v142z * (2.08757232129817482790e-09 + v142z * -1.13596475577881948265e-11)))))
        - v142x * v142y));
    const uint64_t v142o = (uint64_t)0 - (v142n & 1u);
    v142u.d = v142c;
    v142t.d = v142s;
    v142u.i = ((v142u.i & v142o) | (v142t.i & ~v142o)) ^ (((v142n >> 1) & 1u) << 63);
    }
    const casadi_real v142 = v142u.d;
#endif
    const casadi_real v143 = v142 * v1;
    const casadi_real v144 = ((casadi_real)5.0) * v143;
    const casadi_real v145 = v141 * v144;
    const casadi_real v146 = ((casadi_real)0.25) * v145;
    const casadi_real v147 = v0 + v1;
    const casadi_real v148 = ((casadi_real)0.25) * v147;
    const casadi_real v149 = v148 * v144;
    const casadi_real v150 = ((casadi_real)0.5) * v149;
    const casadi_real v151 = v146 + v150;
    const casadi_real v152 = v140 + v151;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v153 = cos(v5);
#else
    union { double d; uint64_t i; } v153u, v153t;
    uint64_t v153n;
    double v153k;
    v153u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v153n = v153u.i;
    v153k = v153u.d - 6755399441055744.0;
    {
    const double v153a = v5 - v153k * 1.57079632673412561417e+00;
    const double v153b = v153k * 6.07710050630396597660e-11;
    const double v153x = v153a - v153b;
    const double v153y = ((v153a - v153x) - v153b) - v153k * 2.02226624879595063154e-21;
    const double v153z = v153x * v153x, v153v = v153z * v153x, v153h = 0.5 * v153z, v153w = 1.0 - v153h;
    const double v153s = v153x - ((v153z * (0.5 * v153y - v153v * (8.33333333332248946124e-03
        + v153z * (-1.98412698298579493134e-04 + v153z * (2.75573137070700676789e-06
        + v153z * (-2.50507602534068634195e-08 + v153z * 1.58969099521155010221e-10)))))
        - v153y) - v153v * -1.66666666666666324348e-01);
    const double v153c = v153w + (((1.0 - v153w) - v153h) + (v153z * v153z
        * (4.16666666666666019037e-02 + v153z * (-1.38888888888741095749e-03
        + v153z * (2.48015872894767294178e-05 + v153z * (-2.75573143513906633035e-07
        + v153z * (2.08757232129817482790e-09 + v153z * -1.13596475577881948265e-11)))))
        - v153x * v153y));
    const uint64_t v153o = (uint64_t)0 - (v153n & 1u);
    v153u.d = v153s;
    v153t.d = v153c;
    v153u.i = ((v153u.i & v153o) | (v153t.i & ~v153o)) ^ ((((v153n >> 1) ^ v153n) & 1u) << 63);
    }
    const casadi_real v153 = v153u.d;
#endif
    const casadi_real v154 = ((casadi_real)1.25) * v153;
    const casadi_real v155 = ((casadi_real)3.6343750000000004) + v154;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r155 = 1. / v155;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v156 = v152 / v155;
#else
    const casadi_real v156 = v152 * r155;
#endif
    const casadi_real v157 = ((casadi_real)0.625) * v153;
    const casadi_real v158 = ((casadi_real)0.4197916666666667) + v157;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v159 = v158 / v155;
#else
    const casadi_real v159 = v158 * r155;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v160 = ((casadi_real)0.5) / v155;
#else
    const casadi_real v160 = ((casadi_real)0.5) * r155;
#endif
    const casadi_real v161 = v160 * v159;
    const casadi_real v162 = v161 * v155;
    const casadi_real v163 = v159 * v159;
    const casadi_real v164 = v163 * v155;
    const casadi_real v165 = ((casadi_real)0.4197916666666667) - v164;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r165 = 1. / v165;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v166 = v162 / v165;
#else
    const casadi_real v166 = v162 * r165;
#endif
    const casadi_real v167 = v38 + v128;
    const casadi_real v168 = v167 + v19;
    const casadi_real v169 = v17 - v5;
    const casadi_real v170 = ((casadi_real)1000.0) * v169;
    const casadi_real v171 = v168 - v170;
    const casadi_real v172 = v160 * v152;
    const casadi_real v173 = v171 - v172;
    const casadi_real v174 = v148 * v141;
    const casadi_real v175 = ((casadi_real)5.0) * v174;
    const casadi_real v176 = v142 * v175;
    const casadi_real v177 = v176 - v146;
    const casadi_real v178 = v5 - v17;
    const casadi_real v179 = ((casadi_real)1000.0) * v178;
    const casadi_real v180 = v177 + v179;
    const casadi_real v181 = v159 * v152;
    const casadi_real v182 = v180 + v181;
    const casadi_real v183 = v166 * v182;
    const casadi_real v184 = v173 - v183;
    const casadi_real v185 = v160 * v160;
    const casadi_real v186 = v185 * v155;
    const casadi_real v187 = ((casadi_real)0.5) - v186;
    const casadi_real v188 = v166 * v166;
    const casadi_real v189 = v188 * v165;
    const casadi_real v190 = v187 - v189;
    const casadi_real v191 = v184 / v190;
    const casadi_real v192 = v166 * v191;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v193 = v182 / v165;
#else
    const casadi_real v193 = v182 * r165;
#endif
    const casadi_real v194 = v192 - v193;
    const casadi_real v195 = v159 * v194;
    const casadi_real v196 = v156 - v195;
    const casadi_real v197 = v160 * v191;
    const casadi_real v198 = v196 - v197;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v198;
    out0[4 * ARM2R_LANES + l] = v194;
    out0[5 * ARM2R_LANES + l] = v191;
    out0[6 * ARM2R_LANES + l] = v35;
    out0[7 * ARM2R_LANES + l] = v123;
    out1[0 * ARM2R_LANES + l] = v140;
    out1[1 * ARM2R_LANES + l] = v168;
  }
}

static void arm2r_bk1(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)in3; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v2 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v3 = cos(v2);
#else
    union { double d; uint64_t i; } v3u, v3t;
    uint64_t v3n;
    double v3k;
    v3u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v3n = v3u.i;
    v3k = v3u.d - 6755399441055744.0;
    {
    const double v3a = v2 - v3k * 1.57079632673412561417e+00;
    const double v3b = v3k * 6.07710050630396597660e-11;
    const double v3x = v3a - v3b;
    const double v3y = ((v3a - v3x) - v3b) - v3k * 2.02226624879595063154e-21;
    const double v3z = v3x * v3x, v3v = v3z * v3x, v3h = 0.5 * v3z, v3w = 1.0 - v3h;
    const double v3s = v3x - ((v3z * (0.5 * v3y - v3v * (8.33333333332248946124e-03
        + v3z * (-1.98412698298579493134e-04 + v3z * (2.75573137070700676789e-06
        + v3z * (-2.50507602534068634195e-08 + v3z * 1.58969099521155010221e-10)))))
        - v3y) - v3v * -1.66666666666666324348e-01);
    const double v3c = v3w + (((1.0 - v3w) - v3h) + (v3z * v3z
        * (4.16666666666666019037e-02 + v3z * (-1.38888888888741095749e-03
        + v3z * (2.48015872894767294178e-05 + v3z * (-2.75573143513906633035e-07
        + v3z * (2.08757232129817482790e-09 + v3z * -1.13596475577881948265e-11)))))
        - v3x * v3y));
    const uint64_t v3o = (uint64_t)0 - (v3n & 1u);
    v3u.d = v3s;
    v3t.d = v3c;
    v3u.i = ((v3u.i & v3o) | (v3t.i & ~v3o)) ^ ((((v3n >> 1) ^ v3n) & 1u) << 63);
    }
    const casadi_real v3 = v3u.d;
#endif
    const casadi_real v4 = ((casadi_real)1.25) * v3;
    const casadi_real v5 = ((casadi_real)3.6343750000000004) + v4;
    const casadi_real v6 = in1[0 * ARM2R_LANES + l];
    const casadi_real v7 = v5 * v6;
    const casadi_real v10 = ((casadi_real)0.625) * v3;
    const casadi_real v11 = ((casadi_real)0.4197916666666667) + v10;
    const casadi_real v14 = in0[2 * ARM2R_LANES + l];
    const casadi_real v15 = v14 - v2;
    const casadi_real v16 = ((casadi_real)1000.0) * v15;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v17 = sin(v2);
#else
    union { double d; uint64_t i; } v17u, v17t;
    uint64_t v17n;
    double v17k;
    v17u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v17n = v17u.i;
    v17k = v17u.d - 6755399441055744.0;
    {
    const double v17a = v2 - v17k * 1.57079632673412561417e+00;
    const double v17b = v17k * 6.07710050630396597660e-11;
    const double v17x = v17a - v17b;
    const double v17y = ((v17a - v17x) - v17b) - v17k * 2.02226624879595063154e-21;
    const double v17z = v17x * v17x, v17v = v17z * v17x, v17h = 0.5 * v17z, v17w = 1.0 - v17h;
    const double v17s = v17x - ((v17z * (0.5 * v17y - v17v * (8.33333333332248946124e-03
        + v17z * (-1.98412698298579493134e-04 + v17z * (2.75573137070700676789e-06
        + v17z * (-2.50507602534068634195e-08 + v17z * 1.58969099521155010221e-10)))))
        - v17y) - v17v * -1.66666666666666324348e-01);
    const double v17c = v17w + (((1.0 - v17w) - v17h) + (v17z * v17z
        * (4.16666666666666019037e-02 + v17z * (-1.38888888888741095749e-03
        + v17z * (2.48015872894767294178e-05 + v17z * (-2.75573143513906633035e-07
        + v17z * (2.08757232129817482790e-09 + v17z * -1.13596475577881948265e-11)))))
        - v17x * v17y));
    const uint64_t v17o = (uint64_t)0 - (v17n & 1u);
    v17u.d = v17c;
    v17t.d = v17s;
    v17u.i = ((v17u.i & v17o) | (v17t.i & ~v17o)) ^ (((v17n >> 1) & 1u) << 63);
    }
    const casadi_real v17 = v17u.d;
#endif
    const casadi_real v18 = in0[3 * ARM2R_LANES + l];
    const casadi_real v20 = ((casadi_real)0.5) * v18;
    const casadi_real v21 = v18 * v20;
    const casadi_real v22 = v17 * v21;
    const casadi_real v23 = ((casadi_real)1.25) * v22;
    const casadi_real v24 = v16 - v23;
    const casadi_real v25 = v11 * v6;
    const casadi_real v26 = v24 - v25;
    const casadi_real v27 = ((casadi_real)2.3821339950372207) * v26;
    const casadi_real v28 = v11 * v27;
    const casadi_real v29 = v7 + v28;
    const casadi_real v32 = in0[4 * ARM2R_LANES + l];
    const casadi_real v33 = v17 * v32;
    const casadi_real v34 = ((casadi_real)5.0) * v33;
    const casadi_real v35 = v20 * v34;
    const casadi_real v36 = ((casadi_real)0.25) * v35;
    const casadi_real v37 = v18 + v32;
    const casadi_real v38 = ((casadi_real)0.25) * v37;
    const casadi_real v39 = v38 * v34;
    const casadi_real v40 = ((casadi_real)0.5) * v39;
    const casadi_real v41 = v36 + v40;
    const casadi_real v42 = v29 - v41;
    const casadi_real v45 = in1[1 * ARM2R_LANES + l];
    const casadi_real v46 = ((casadi_real)0.25) * v45;
    const casadi_real v47 = v18 * v46;
    const casadi_real v48 = ((casadi_real)0.5) * v6;
    const casadi_real v49 = v6 * v48;
    const casadi_real v50 = v47 + v49;
    const casadi_real v51 = ((casadi_real)0.5) * v45;
    const casadi_real v52 = v51 * v20;
    const casadi_real v53 = v50 + v52;
    const casadi_real v54 = v17 * v53;
    const casadi_real v55 = v32 * v3;
    const casadi_real v56 = v18 * v48;
    const casadi_real v57 = v6 * v20;
    const casadi_real v58 = v56 + v57;
    const casadi_real v59 = v55 * v58;
    const casadi_real v60 = v54 + v59;
    const casadi_real v61 = v27 * v3;
    const casadi_real v62 = v32 * v17;
    const casadi_real v63 = v32 * v62;
    const casadi_real v64 = v61 - v63;
    const casadi_real v65 = ((casadi_real)0.5) * v64;
    const casadi_real v66 = v65 * v21;
    const casadi_real v67 = v60 + v66;
    const casadi_real v68 = v62 * v51;
    const casadi_real v69 = v32 * v55;
    const casadi_real v70 = v27 * v17;
    const casadi_real v71 = v69 + v70;
    const casadi_real v72 = ((casadi_real)0.5) * v71;
    const casadi_real v73 = v72 * v48;
    const casadi_real v74 = v68 + v73;
    const casadi_real v75 = v67 - v74;
    const casadi_real v76 = ((casadi_real)2.5) * v75;
    const casadi_real v77 = in2[9];
    const casadi_real v78 = in3[1];
    const casadi_real v79 = in2[1];
    const casadi_real v80 = v79 - v2;
    const casadi_real v81 = v78 * v80;
    const casadi_real v82 = in3[3];
    const casadi_real v83 = in2[3];
    const casadi_real v84 = v83 - v32;
    const casadi_real v85 = v82 * v84;
    const casadi_real v86 = v81 + v85;
    const casadi_real v87 = in3[5];
    const casadi_real v88 = in2[5];
    const casadi_real v89 = v88 - v27;
    const casadi_real v90 = v87 * v89;
    const casadi_real v91 = v86 + v90;
    const casadi_real v92 = in3[7];
    const casadi_real v93 = in2[7];
    const casadi_real v94 = in0[5 * ARM2R_LANES + l];
    const casadi_real v95 = v94 - v32;
    const casadi_real v96 = ((casadi_real)1000.0) * v95;
    const casadi_real v97 = v17 * v58;
    const casadi_real v98 = v55 * v21;
    const casadi_real v99 = v97 + v98;
    const casadi_real v100 = v62 * v48;
    const casadi_real v101 = v99 - v100;
    const casadi_real v102 = ((casadi_real)1.25) * v101;
    const casadi_real v103 = v96 - v102;
    const casadi_real v104 = v11 * v45;
    const casadi_real v105 = v103 - v104;
    const casadi_real v106 = ((casadi_real)2.3821339950372207) * v105;
    const casadi_real v107 = v93 - v106;
    const casadi_real v108 = v92 * v107;
    const casadi_real v109 = v91 + v108;
    const casadi_real v110 = v77 + v109;
    const casadi_real v111 = ((casadi_real)0.4197916666666667) * v110;
    const casadi_real v112 = v76 + v111;
    const casadi_real v113 = in2[8];
    const casadi_real v114 = in3[0];
    const casadi_real v115 = in2[0];
    const casadi_real v116 = in0[0 * ARM2R_LANES + l];
    const casadi_real v117 = v115 - v116;
    const casadi_real v118 = v114 * v117;
    const casadi_real v119 = in3[2];
    const casadi_real v120 = in2[2];
    const casadi_real v121 = v120 - v18;
    const casadi_real v122 = v119 * v121;
    const casadi_real v123 = v118 + v122;
    const casadi_real v124 = in3[4];
    const casadi_real v125 = in2[4];
    const casadi_real v126 = v125 - v6;
    const casadi_real v127 = v124 * v126;
    const casadi_real v128 = v123 + v127;
    const casadi_real v129 = in3[6];
    const casadi_real v130 = in2[6];
    const casadi_real v131 = v130 - v45;
    const casadi_real v132 = v129 * v131;
    const casadi_real v133 = v128 + v132;
    const casadi_real v134 = v113 + v133;
    const casadi_real v135 = v11 * v134;
    const casadi_real v136 = v112 + v135;
    const casadi_real v137 = ((casadi_real)0.001) * v136;
    const casadi_real v138 = v27 + v137;
    const casadi_real v139 = ((casadi_real)0.5) * v138;
    const casadi_real v140 = v139 + v16;
    out0[0 * ARM2R_LANES + l] = v42;
    out0[1 * ARM2R_LANES + l] = v140;
    out1[0 * ARM2R_LANES + l] = v45;
    out1[1 * ARM2R_LANES + l] = v134;
  }
}

static void arm2r_bp1(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v0 = in0[3 * ARM2R_LANES + l];
    const casadi_real v1 = in0[4 * ARM2R_LANES + l];
    const casadi_real v2 = in0[5 * ARM2R_LANES + l];
    const casadi_real v5 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v6 = cos(v5);
#else
    union { double d; uint64_t i; } v6u, v6t;
    uint64_t v6n;
    double v6k;
    v6u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v6n = v6u.i;
    v6k = v6u.d - 6755399441055744.0;
    {
    const double v6a = v5 - v6k * 1.57079632673412561417e+00;
    const double v6b = v6k * 6.07710050630396597660e-11;
    const double v6x = v6a - v6b;
    const double v6y = ((v6a - v6x) - v6b) - v6k * 2.02226624879595063154e-21;
    const double v6z = v6x * v6x, v6v = v6z * v6x, v6h = 0.5 * v6z, v6w = 1.0 - v6h;
    const double v6s = v6x - ((v6z * (0.5 * v6y - v6v * (8.33333333332248946124e-03
        + v6z * (-1.98412698298579493134e-04 + v6z * (2.75573137070700676789e-06
        + v6z * (-2.50507602534068634195e-08 + v6z * 1.58969099521155010221e-10)))))
        - v6y) - v6v * -1.66666666666666324348e-01);
    const double v6c = v6w + (((1.0 - v6w) - v6h) + (v6z * v6z
        * (4.16666666666666019037e-02 + v6z * (-1.38888888888741095749e-03
        + v6z * (2.48015872894767294178e-05 + v6z * (-2.75573143513906633035e-07
        + v6z * (2.08757232129817482790e-09 + v6z * -1.13596475577881948265e-11)))))
        - v6x * v6y));
    const uint64_t v6o = (uint64_t)0 - (v6n & 1u);
    v6u.d = v6s;
    v6t.d = v6c;
    v6u.i = ((v6u.i & v6o) | (v6t.i & ~v6o)) ^ ((((v6n >> 1) ^ v6n) & 1u) << 63);
    }
    const casadi_real v6 = v6u.d;
#endif
    const casadi_real v7 = ((casadi_real)1.25) * v6;
    const casadi_real v8 = ((casadi_real)3.6343750000000004) + v7;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r8 = 1. / v8;
#endif
    const casadi_real v9 = in0[6 * ARM2R_LANES + l];
    const casadi_real v10 = v8 * v9;
    const casadi_real v13 = ((casadi_real)0.625) * v6;
    const casadi_real v14 = ((casadi_real)0.4197916666666667) + v13;
    const casadi_real v17 = in0[2 * ARM2R_LANES + l];
    const casadi_real v18 = v17 - v5;
    const casadi_real v19 = ((casadi_real)1000.0) * v18;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v20 = sin(v5);
#else
    union { double d; uint64_t i; } v20u, v20t;
    uint64_t v20n;
    double v20k;
    v20u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v20n = v20u.i;
    v20k = v20u.d - 6755399441055744.0;
    {
    const double v20a = v5 - v20k * 1.57079632673412561417e+00;
    const double v20b = v20k * 6.07710050630396597660e-11;
    const double v20x = v20a - v20b;
    const double v20y = ((v20a - v20x) - v20b) - v20k * 2.02226624879595063154e-21;
    const double v20z = v20x * v20x, v20v = v20z * v20x, v20h = 0.5 * v20z, v20w = 1.0 - v20h;
    const double v20s = v20x - ((v20z * (0.5 * v20y - v20v * (8.33333333332248946124e-03
        + v20z * (-1.98412698298579493134e-04 + v20z * (2.75573137070700676789e-06
        + v20z * (-2.50507602534068634195e-08 + v20z * 1.58969099521155010221e-10)))))
        - v20y) - v20v * -1.66666666666666324348e-01);
    const double v20c = v20w + (((1.0 - v20w) - v20h) + (v20z * v20z
        * (4.16666666666666019037e-02 + v20z * (-1.38888888888741095749e-03
        + v20z * (2.48015872894767294178e-05 + v20z * (-2.75573143513906633035e-07
        + v20z * (2.08757232129817482790e-09 + v20z * -1.13596475577881948265e-11)))))
        - v20x * v20y));
    const uint64_t v20o = (uint64_t)0 - (v20n & 1u);
    v20u.d = v20c;
    v20t.d = v20s;
    v20u.i = ((v20u.i & v20o) | (v20t.i & ~v20o)) ^ (((v20n >> 1) & 1u) << 63);
    }
    const casadi_real v20 = v20u.d;
#endif
    const casadi_real v22 = ((casadi_real)0.5) * v0;
    const casadi_real v23 = v0 * v22;
    const casadi_real v24 = v20 * v23;
    const casadi_real v25 = ((casadi_real)1.25) * v24;
    const casadi_real v26 = v19 - v25;
    const casadi_real v27 = v14 * v9;
    const casadi_real v28 = v26 - v27;
    const casadi_real v29 = ((casadi_real)2.3821339950372207) * v28;
    const casadi_real v30 = v14 * v29;
    const casadi_real v31 = v10 + v30;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v32 = v31 / v8;
#else
    const casadi_real v32 = v31 * r8;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v33 = v14 / v8;
#else
    const casadi_real v33 = v14 * r8;
#endif
    const casadi_real v36 = v0 + v1;
    const casadi_real v37 = ((casadi_real)0.25) * v36;
    const casadi_real v38 = v37 * v22;
    const casadi_real v39 = ((casadi_real)5.0) * v38;
    const casadi_real v40 = v20 * v39;
    const casadi_real v41 = v20 * v1;
    const casadi_real v42 = ((casadi_real)5.0) * v41;
    const casadi_real v43 = v22 * v42;
    const casadi_real v44 = ((casadi_real)0.25) * v43;
    const casadi_real v45 = v40 - v44;
    const casadi_real v46 = v5 - v17;
    const casadi_real v47 = ((casadi_real)1000.0) * v46;
    const casadi_real v48 = v45 + v47;
    const casadi_real v49 = v33 * v31;
    const casadi_real v50 = v48 + v49;
    const casadi_real v51 = v33 * v33;
    const casadi_real v52 = v51 * v8;
    const casadi_real v53 = ((casadi_real)0.4197916666666667) - v52;
    const casadi_real v54 = v50 / v53;
    const casadi_real v55 = v33 * v54;
    const casadi_real v56 = v32 + v55;
    const casadi_real v57 = -v54;
    const casadi_real v60 = in0[7 * ARM2R_LANES + l];
    const casadi_real v61 = ((casadi_real)0.25) * v60;
    const casadi_real v62 = v0 * v61;
    const casadi_real v63 = ((casadi_real)0.5) * v9;
    const casadi_real v64 = v9 * v63;
    const casadi_real v65 = v62 + v64;
    const casadi_real v66 = ((casadi_real)0.5) * v60;
    const casadi_real v67 = v66 * v22;
    const casadi_real v68 = v65 + v67;
    const casadi_real v69 = v20 * v68;
    const casadi_real v70 = v1 * v6;
    const casadi_real v71 = v0 * v63;
    const casadi_real v72 = v9 * v22;
    const casadi_real v73 = v71 + v72;
    const casadi_real v74 = v70 * v73;
    const casadi_real v75 = v69 + v74;
    const casadi_real v76 = v29 * v6;
    const casadi_real v77 = v1 * v20;
    const casadi_real v78 = v1 * v77;
    const casadi_real v79 = v76 - v78;
    const casadi_real v80 = ((casadi_real)0.5) * v79;
    const casadi_real v81 = v80 * v23;
    const casadi_real v82 = v75 + v81;
    const casadi_real v83 = v77 * v66;
    const casadi_real v84 = v1 * v70;
    const casadi_real v85 = v29 * v20;
    const casadi_real v86 = v84 + v85;
    const casadi_real v87 = ((casadi_real)0.5) * v86;
    const casadi_real v88 = v87 * v63;
    const casadi_real v89 = v83 + v88;
    const casadi_real v90 = v82 - v89;
    const casadi_real v91 = ((casadi_real)2.5) * v90;
    const casadi_real v92 = in1[9];
    const casadi_real v93 = in2[1];
    const casadi_real v94 = in1[1];
    const casadi_real v95 = v94 - v5;
    const casadi_real v96 = v93 * v95;
    const casadi_real v97 = in2[3];
    const casadi_real v98 = in1[3];
    const casadi_real v99 = v98 - v1;
    const casadi_real v100 = v97 * v99;
    const casadi_real v101 = v96 + v100;
    const casadi_real v102 = in2[5];
    const casadi_real v103 = in1[5];
    const casadi_real v104 = v103 - v29;
    const casadi_real v105 = v102 * v104;
    const casadi_real v106 = v101 + v105;
    const casadi_real v107 = in2[7];
    const casadi_real v108 = in1[7];
    const casadi_real v109 = v2 - v1;
    const casadi_real v110 = ((casadi_real)1000.0) * v109;
    const casadi_real v111 = v20 * v73;
    const casadi_real v112 = v70 * v23;
    const casadi_real v113 = v111 + v112;
    const casadi_real v114 = v77 * v63;
    const casadi_real v115 = v113 - v114;
    const casadi_real v116 = ((casadi_real)1.25) * v115;
    const casadi_real v117 = v110 - v116;
    const casadi_real v118 = v14 * v60;
    const casadi_real v119 = v117 - v118;
    const casadi_real v120 = ((casadi_real)2.3821339950372207) * v119;
    const casadi_real v121 = v108 - v120;
    const casadi_real v122 = v107 * v121;
    const casadi_real v123 = v106 + v122;
    const casadi_real v124 = v92 + v123;
    const casadi_real v125 = ((casadi_real)0.4197916666666667) * v124;
    const casadi_real v126 = v91 + v125;
    const casadi_real v127 = in1[8];
    const casadi_real v128 = in2[0];
    const casadi_real v129 = in1[0];
    const casadi_real v130 = in0[0 * ARM2R_LANES + l];
    const casadi_real v131 = v129 - v130;
    const casadi_real v132 = v128 * v131;
    const casadi_real v133 = in2[2];
    const casadi_real v134 = in1[2];
    const casadi_real v135 = v134 - v0;
    const casadi_real v136 = v133 * v135;
    const casadi_real v137 = v132 + v136;
    const casadi_real v138 = in2[4];
    const casadi_real v139 = in1[4];
    const casadi_real v140 = v139 - v9;
    const casadi_real v141 = v138 * v140;
    const casadi_real v142 = v137 + v141;
    const casadi_real v143 = in2[6];
    const casadi_real v144 = in1[6];
    const casadi_real v145 = v144 - v60;
    const casadi_real v146 = v143 * v145;
    const casadi_real v147 = v142 + v146;
    const casadi_real v148 = v127 + v147;
    const casadi_real v149 = v14 * v148;
    const casadi_real v150 = v126 + v149;
    const casadi_real v151 = ((casadi_real)0.001) * v150;
    const casadi_real v152 = v29 + v151;
    const casadi_real v153 = v37 * v42;
    const casadi_real v154 = ((casadi_real)0.5) * v153;
    const casadi_real v155 = v44 + v154;
    const casadi_real v156 = v31 - v155;
    const casadi_real v157 = ((casadi_real)0.5) * v152;
    const casadi_real v158 = v157 + v19;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v56;
    out0[4 * ARM2R_LANES + l] = v57;
    out0[5 * ARM2R_LANES + l] = v152;
    out0[6 * ARM2R_LANES + l] = v60;
    out0[7 * ARM2R_LANES + l] = v148;
    out1[0 * ARM2R_LANES + l] = v156;
    out1[1 * ARM2R_LANES + l] = v158;
  }
}

static void arm2r_bk2(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)in3; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v2 = in0[2 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v3 = cos(v2);
#else
    union { double d; uint64_t i; } v3u, v3t;
    uint64_t v3n;
    double v3k;
    v3u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v3n = v3u.i;
    v3k = v3u.d - 6755399441055744.0;
    {
    const double v3a = v2 - v3k * 1.57079632673412561417e+00;
    const double v3b = v3k * 6.07710050630396597660e-11;
    const double v3x = v3a - v3b;
    const double v3y = ((v3a - v3x) - v3b) - v3k * 2.02226624879595063154e-21;
    const double v3z = v3x * v3x, v3v = v3z * v3x, v3h = 0.5 * v3z, v3w = 1.0 - v3h;
    const double v3s = v3x - ((v3z * (0.5 * v3y - v3v * (8.33333333332248946124e-03
        + v3z * (-1.98412698298579493134e-04 + v3z * (2.75573137070700676789e-06
        + v3z * (-2.50507602534068634195e-08 + v3z * 1.58969099521155010221e-10)))))
        - v3y) - v3v * -1.66666666666666324348e-01);
    const double v3c = v3w + (((1.0 - v3w) - v3h) + (v3z * v3z
        * (4.16666666666666019037e-02 + v3z * (-1.38888888888741095749e-03
        + v3z * (2.48015872894767294178e-05 + v3z * (-2.75573143513906633035e-07
        + v3z * (2.08757232129817482790e-09 + v3z * -1.13596475577881948265e-11)))))
        - v3x * v3y));
    const uint64_t v3o = (uint64_t)0 - (v3n & 1u);
    v3u.d = v3s;
    v3t.d = v3c;
    v3u.i = ((v3u.i & v3o) | (v3t.i & ~v3o)) ^ ((((v3n >> 1) ^ v3n) & 1u) << 63);
    }
    const casadi_real v3 = v3u.d;
#endif
    const casadi_real v4 = ((casadi_real)1.25) * v3;
    const casadi_real v5 = ((casadi_real)3.6343750000000004) + v4;
    const casadi_real v6 = in2[4];
    const casadi_real v7 = in3[0];
    const casadi_real v8 = in2[0];
    const casadi_real v9 = in0[0 * ARM2R_LANES + l];
    const casadi_real v10 = v8 - v9;
    const casadi_real v11 = v7 * v10;
    const casadi_real v12 = in3[2];
    const casadi_real v13 = in2[2];
    const casadi_real v14 = in0[3 * ARM2R_LANES + l];
    const casadi_real v15 = v13 - v14;
    const casadi_real v16 = v12 * v15;
    const casadi_real v17 = v11 + v16;
    const casadi_real v18 = v6 + v17;
    const casadi_real v19 = v5 * v18;
    const casadi_real v22 = ((casadi_real)0.625) * v3;
    const casadi_real v23 = ((casadi_real)0.9197916666666667) + v22;
    const casadi_real v24 = in2[5];
    const casadi_real v25 = in3[1];
    const casadi_real v26 = in2[1];
    const casadi_real v27 = v26 - v2;
    const casadi_real v28 = v25 * v27;
    const casadi_real v29 = in3[3];
    const casadi_real v30 = in2[3];
    const casadi_real v31 = in0[5 * ARM2R_LANES + l];
    const casadi_real v32 = v30 - v31;
    const casadi_real v33 = v29 * v32;
    const casadi_real v34 = v28 + v33;
    const casadi_real v35 = v24 + v34;
    const casadi_real v36 = v23 * v35;
    const casadi_real v37 = v19 + v36;
    const casadi_real v40 = ((casadi_real)0.5) * v14;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v42 = sin(v2);
#else
    union { double d; uint64_t i; } v42u, v42t;
    uint64_t v42n;
    double v42k;
    v42u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v42n = v42u.i;
    v42k = v42u.d - 6755399441055744.0;
    {
    const double v42a = v2 - v42k * 1.57079632673412561417e+00;
    const double v42b = v42k * 6.07710050630396597660e-11;
    const double v42x = v42a - v42b;
    const double v42y = ((v42a - v42x) - v42b) - v42k * 2.02226624879595063154e-21;
    const double v42z = v42x * v42x, v42v = v42z * v42x, v42h = 0.5 * v42z, v42w = 1.0 - v42h;
    const double v42s = v42x - ((v42z * (0.5 * v42y - v42v * (8.33333333332248946124e-03
        + v42z * (-1.98412698298579493134e-04 + v42z * (2.75573137070700676789e-06
        + v42z * (-2.50507602534068634195e-08 + v42z * 1.58969099521155010221e-10)))))
        - v42y) - v42v * -1.66666666666666324348e-01);
    const double v42c = v42w + (((1.0 - v42w) - v42h) + (v42z * v42z
        * (4.16666666666666019037e-02 + v42z * (-1.38888888888741095749e-03
        + v42z * (2.48015872894767294178e-05 + v42z * (-2.75573143513906633035e-07
        + v42z * (2.08757232129817482790e-09 + v42z * -1.13596475577881948265e-11)))))
        - v42x * v42y));
    const uint64_t v42o = (uint64_t)0 - (v42n & 1u);
    v42u.d = v42c;
    v42t.d = v42s;
    v42u.i = ((v42u.i & v42o) | (v42t.i & ~v42o)) ^ (((v42n >> 1) & 1u) << 63);
    }
    const casadi_real v42 = v42u.d;
#endif
    const casadi_real v43 = v42 * v31;
    const casadi_real v44 = ((casadi_real)5.0) * v43;
    const casadi_real v45 = v40 * v44;
    const casadi_real v46 = ((casadi_real)0.25) * v45;
    const casadi_real v47 = v14 + v31;
    const casadi_real v48 = ((casadi_real)0.25) * v47;
    const casadi_real v49 = v48 * v44;
    const casadi_real v50 = ((casadi_real)0.5) * v49;
    const casadi_real v51 = v46 + v50;
    const casadi_real v52 = v37 - v51;
    const casadi_real v53 = v23 * v18;
    const casadi_real v54 = ((casadi_real)0.9197916666666667) * v35;
    const casadi_real v55 = v53 + v54;
    const casadi_real v56 = v48 * v40;
    const casadi_real v57 = ((casadi_real)5.0) * v56;
    const casadi_real v58 = v42 * v57;
    const casadi_real v59 = v58 - v46;
    const casadi_real v60 = v55 + v59;
    out0[0 * ARM2R_LANES + l] = v52;
    out0[1 * ARM2R_LANES + l] = v60;
  }
}

static void arm2r_bk3(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)in3; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v0 = in3[0];
    const casadi_real v1 = in2[0];
    const casadi_real v2 = in0[0 * ARM2R_LANES + l];
    const casadi_real v3 = v1 - v2;
    const casadi_real v4 = v0 * v3;
    const casadi_real v5 = in3[2];
    const casadi_real v6 = in2[2];
    const casadi_real v7 = in0[3 * ARM2R_LANES + l];
    const casadi_real v8 = v6 - v7;
    const casadi_real v9 = v5 * v8;
    const casadi_real v10 = v4 + v9;
    const casadi_real v11 = in3[1];
    const casadi_real v12 = in2[1];
    const casadi_real v13 = in0[2 * ARM2R_LANES + l];
    const casadi_real v14 = v12 - v13;
    const casadi_real v15 = v11 * v14;
    const casadi_real v16 = in3[3];
    const casadi_real v17 = in2[3];
    const casadi_real v18 = in0[5 * ARM2R_LANES + l];
    const casadi_real v19 = v17 - v18;
    const casadi_real v20 = v16 * v19;
    const casadi_real v21 = v15 + v20;
    out0[0 * ARM2R_LANES + l] = v10;
    out0[1 * ARM2R_LANES + l] = v21;
  }
}

static void arm2r_bk4(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)in3; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v2 = in2[1];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v3 = cos(v2);
#else
    union { double d; uint64_t i; } v3u, v3t;
    uint64_t v3n;
    double v3k;
    v3u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v3n = v3u.i;
    v3k = v3u.d - 6755399441055744.0;
    {
    const double v3a = v2 - v3k * 1.57079632673412561417e+00;
    const double v3b = v3k * 6.07710050630396597660e-11;
    const double v3x = v3a - v3b;
    const double v3y = ((v3a - v3x) - v3b) - v3k * 2.02226624879595063154e-21;
    const double v3z = v3x * v3x, v3v = v3z * v3x, v3h = 0.5 * v3z, v3w = 1.0 - v3h;
    const double v3s = v3x - ((v3z * (0.5 * v3y - v3v * (8.33333333332248946124e-03
        + v3z * (-1.98412698298579493134e-04 + v3z * (2.75573137070700676789e-06
        + v3z * (-2.50507602534068634195e-08 + v3z * 1.58969099521155010221e-10)))))
        - v3y) - v3v * -1.66666666666666324348e-01);
    const double v3c = v3w + (((1.0 - v3w) - v3h) + (v3z * v3z
        * (4.16666666666666019037e-02 + v3z * (-1.38888888888741095749e-03
        + v3z * (2.48015872894767294178e-05 + v3z * (-2.75573143513906633035e-07
        + v3z * (2.08757232129817482790e-09 + v3z * -1.13596475577881948265e-11)))))
        - v3x * v3y));
    const uint64_t v3o = (uint64_t)0 - (v3n & 1u);
    v3u.d = v3s;
    v3t.d = v3c;
    v3u.i = ((v3u.i & v3o) | (v3t.i & ~v3o)) ^ ((((v3n >> 1) ^ v3n) & 1u) << 63);
    }
    const casadi_real v3 = v3u.d;
#endif
    const casadi_real v4 = ((casadi_real)1.25) * v3;
    const casadi_real v5 = ((casadi_real)3.6343750000000004) + v4;
    const casadi_real v6 = in2[4];
    const casadi_real v7 = v5 * v6;
    const casadi_real v10 = ((casadi_real)0.625) * v3;
    const casadi_real v11 = ((casadi_real)0.4197916666666667) + v10;
    const casadi_real v12 = in2[5];
    const casadi_real v13 = v11 * v12;
    const casadi_real v14 = v7 + v13;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v18 = sin(v2);
#else
    union { double d; uint64_t i; } v18u, v18t;
    uint64_t v18n;
    double v18k;
    v18u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v18n = v18u.i;
    v18k = v18u.d - 6755399441055744.0;
    {
    const double v18a = v2 - v18k * 1.57079632673412561417e+00;
    const double v18b = v18k * 6.07710050630396597660e-11;
    const double v18x = v18a - v18b;
    const double v18y = ((v18a - v18x) - v18b) - v18k * 2.02226624879595063154e-21;
    const double v18z = v18x * v18x, v18v = v18z * v18x, v18h = 0.5 * v18z, v18w = 1.0 - v18h;
    const double v18s = v18x - ((v18z * (0.5 * v18y - v18v * (8.33333333332248946124e-03
        + v18z * (-1.98412698298579493134e-04 + v18z * (2.75573137070700676789e-06
        + v18z * (-2.50507602534068634195e-08 + v18z * 1.58969099521155010221e-10)))))
        - v18y) - v18v * -1.66666666666666324348e-01);
    const double v18c = v18w + (((1.0 - v18w) - v18h) + (v18z * v18z
        * (4.16666666666666019037e-02 + v18z * (-1.38888888888741095749e-03
        + v18z * (2.48015872894767294178e-05 + v18z * (-2.75573143513906633035e-07
        + v18z * (2.08757232129817482790e-09 + v18z * -1.13596475577881948265e-11)))))
        - v18x * v18y));
    const uint64_t v18o = (uint64_t)0 - (v18n & 1u);
    v18u.d = v18c;
    v18t.d = v18s;
    v18u.i = ((v18u.i & v18o) | (v18t.i & ~v18o)) ^ (((v18n >> 1) & 1u) << 63);
    }
    const casadi_real v18 = v18u.d;
#endif
    const casadi_real v19 = in2[2];
    const casadi_real v21 = in2[6];
    const casadi_real v22 = ((casadi_real)0.25) * v21;
    const casadi_real v23 = v19 * v22;
    const casadi_real v24 = ((casadi_real)0.5) * v6;
    const casadi_real v25 = v6 * v24;
    const casadi_real v26 = v23 + v25;
    const casadi_real v27 = ((casadi_real)0.5) * v21;
    const casadi_real v28 = ((casadi_real)0.5) * v19;
    const casadi_real v29 = v27 * v28;
    const casadi_real v30 = v26 + v29;
    const casadi_real v31 = v18 * v30;
    const casadi_real v32 = in2[3];
    const casadi_real v33 = v32 * v3;
    const casadi_real v34 = v19 * v24;
    const casadi_real v35 = v6 * v28;
    const casadi_real v36 = v34 + v35;
    const casadi_real v37 = v33 * v36;
    const casadi_real v38 = v31 + v37;
    const casadi_real v39 = v12 * v3;
    const casadi_real v40 = v32 * v18;
    const casadi_real v41 = v32 * v40;
    const casadi_real v42 = v39 - v41;
    const casadi_real v43 = ((casadi_real)0.5) * v42;
    const casadi_real v44 = v19 * v28;
    const casadi_real v45 = v43 * v44;
    const casadi_real v46 = v38 + v45;
    const casadi_real v47 = v40 * v27;
    const casadi_real v48 = v32 * v33;
    const casadi_real v49 = v12 * v18;
    const casadi_real v50 = v48 + v49;
    const casadi_real v51 = ((casadi_real)0.5) * v50;
    const casadi_real v52 = v51 * v24;
    const casadi_real v53 = v47 + v52;
    const casadi_real v54 = v46 - v53;
    const casadi_real v55 = ((casadi_real)2.5) * v54;
    const casadi_real v56 = in2[9];
    const casadi_real v57 = ((casadi_real)0.4197916666666667) * v56;
    const casadi_real v58 = v55 + v57;
    const casadi_real v59 = in2[8];
    const casadi_real v60 = v11 * v59;
    const casadi_real v61 = v58 + v60;
    const casadi_real v62 = ((casadi_real)0.001) * v61;
    const casadi_real v63 = v12 + v62;
    const casadi_real v64 = ((casadi_real)0.5) * v63;
    const casadi_real v65 = v14 + v64;
    const casadi_real v67 = v18 * v32;
    const casadi_real v68 = ((casadi_real)5.0) * v67;
    const casadi_real v69 = v28 * v68;
    const casadi_real v70 = ((casadi_real)0.25) * v69;
    const casadi_real v71 = v19 + v32;
    const casadi_real v72 = ((casadi_real)0.25) * v71;
    const casadi_real v73 = v72 * v68;
    const casadi_real v74 = ((casadi_real)0.5) * v73;
    const casadi_real v75 = v70 + v74;
    const casadi_real v76 = v65 - v75;
    const casadi_real v77 = in3[0];
    const casadi_real v78 = in2[0];
    const casadi_real v79 = in0[0 * ARM2R_LANES + l];
    const casadi_real v80 = v78 - v79;
    const casadi_real v81 = v77 * v80;
    const casadi_real v82 = v76 + v81;
    const casadi_real v83 = in3[4];
    const casadi_real v84 = in0[3 * ARM2R_LANES + l];
    const casadi_real v85 = v19 - v84;
    const casadi_real v86 = v83 * v85;
    const casadi_real v87 = v82 + v86;
    const casadi_real v88 = in3[8];
    const casadi_real v89 = in1[0 * ARM2R_LANES + l];
    const casadi_real v90 = v88 * v89;
    const casadi_real v91 = v87 + v90;
    const casadi_real v92 = v24 + v64;
    const casadi_real v93 = v18 * v44;
    const casadi_real v94 = ((casadi_real)1.25) * v93;
    const casadi_real v95 = v11 * v6;
    const casadi_real v96 = ((casadi_real)0.4197916666666667) * v12;
    const casadi_real v97 = v95 + v96;
    const casadi_real v98 = v94 + v97;
    const casadi_real v99 = v92 + v98;
    const casadi_real v100 = in3[1];
    const casadi_real v101 = in0[1 * ARM2R_LANES + l];
    const casadi_real v102 = v2 - v101;
    const casadi_real v103 = v100 * v102;
    const casadi_real v104 = v99 + v103;
    const casadi_real v105 = in3[5];
    const casadi_real v106 = in0[4 * ARM2R_LANES + l];
    const casadi_real v107 = v32 - v106;
    const casadi_real v108 = v105 * v107;
    const casadi_real v109 = v104 + v108;
    const casadi_real v110 = in3[9];
    const casadi_real v111 = in1[1 * ARM2R_LANES + l];
    const casadi_real v112 = v110 * v111;
    const casadi_real v113 = v109 + v112;
    const casadi_real v114 = in3[3];
    const casadi_real v116 = v98 / ((casadi_real)1000.0);
    const casadi_real v117 = v2 + v116;
    const casadi_real v118 = in0[2 * ARM2R_LANES + l];
    const casadi_real v119 = v117 - v118;
    const casadi_real v120 = v114 * v119;
    const casadi_real v121 = in3[7];
    const casadi_real v122 = v18 * v36;
    const casadi_real v123 = v33 * v44;
    const casadi_real v124 = v122 + v123;
    const casadi_real v125 = v40 * v24;
    const casadi_real v126 = v124 - v125;
    const casadi_real v127 = ((casadi_real)1.25) * v126;
    const casadi_real v128 = v11 * v21;
    const casadi_real v129 = in2[7];
    const casadi_real v130 = ((casadi_real)0.4197916666666667) * v129;
    const casadi_real v131 = v128 + v130;
    const casadi_real v132 = v127 + v131;
    const casadi_real v133 = v132 / ((casadi_real)1000.0);
    const casadi_real v134 = v32 + v133;
    const casadi_real v135 = in0[5 * ARM2R_LANES + l];
    const casadi_real v136 = v134 - v135;
    const casadi_real v137 = v121 * v136;
    const casadi_real v138 = v120 + v137;
    const casadi_real v139 = v113 + v138;
    out0[0 * ARM2R_LANES + l] = v91;
    out0[1 * ARM2R_LANES + l] = v139;
    out1[0 * ARM2R_LANES + l] = v80;
    out1[1 * ARM2R_LANES + l] = v102;
  }
}

static void arm2r_bp4(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v0 = in0[3 * ARM2R_LANES + l];
    const casadi_real v1 = in0[4 * ARM2R_LANES + l];
    const casadi_real v2 = in0[5 * ARM2R_LANES + l];
    const casadi_real v5 = in1[1];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v6 = cos(v5);
#else
    union { double d; uint64_t i; } v6u, v6t;
    uint64_t v6n;
    double v6k;
    v6u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v6n = v6u.i;
    v6k = v6u.d - 6755399441055744.0;
    {
    const double v6a = v5 - v6k * 1.57079632673412561417e+00;
    const double v6b = v6k * 6.07710050630396597660e-11;
    const double v6x = v6a - v6b;
    const double v6y = ((v6a - v6x) - v6b) - v6k * 2.02226624879595063154e-21;
    const double v6z = v6x * v6x, v6v = v6z * v6x, v6h = 0.5 * v6z, v6w = 1.0 - v6h;
    const double v6s = v6x - ((v6z * (0.5 * v6y - v6v * (8.33333333332248946124e-03
        + v6z * (-1.98412698298579493134e-04 + v6z * (2.75573137070700676789e-06
        + v6z * (-2.50507602534068634195e-08 + v6z * 1.58969099521155010221e-10)))))
        - v6y) - v6v * -1.66666666666666324348e-01);
    const double v6c = v6w + (((1.0 - v6w) - v6h) + (v6z * v6z
        * (4.16666666666666019037e-02 + v6z * (-1.38888888888741095749e-03
        + v6z * (2.48015872894767294178e-05 + v6z * (-2.75573143513906633035e-07
        + v6z * (2.08757232129817482790e-09 + v6z * -1.13596475577881948265e-11)))))
        - v6x * v6y));
    const uint64_t v6o = (uint64_t)0 - (v6n & 1u);
    v6u.d = v6s;
    v6t.d = v6c;
    v6u.i = ((v6u.i & v6o) | (v6t.i & ~v6o)) ^ ((((v6n >> 1) ^ v6n) & 1u) << 63);
    }
    const casadi_real v6 = v6u.d;
#endif
    const casadi_real v7 = ((casadi_real)1.25) * v6;
    const casadi_real v8 = ((casadi_real)3.6343750000000004) + v7;
    const casadi_real v9 = in1[4];
    const casadi_real v10 = v8 * v9;
    const casadi_real v13 = ((casadi_real)0.625) * v6;
    const casadi_real v14 = ((casadi_real)0.4197916666666667) + v13;
    const casadi_real v15 = in1[5];
    const casadi_real v16 = v14 * v15;
    const casadi_real v17 = v10 + v16;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v21 = sin(v5);
#else
    union { double d; uint64_t i; } v21u, v21t;
    uint64_t v21n;
    double v21k;
    v21u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v21n = v21u.i;
    v21k = v21u.d - 6755399441055744.0;
    {
    const double v21a = v5 - v21k * 1.57079632673412561417e+00;
    const double v21b = v21k * 6.07710050630396597660e-11;
    const double v21x = v21a - v21b;
    const double v21y = ((v21a - v21x) - v21b) - v21k * 2.02226624879595063154e-21;
    const double v21z = v21x * v21x, v21v = v21z * v21x, v21h = 0.5 * v21z, v21w = 1.0 - v21h;
    const double v21s = v21x - ((v21z * (0.5 * v21y - v21v * (8.33333333332248946124e-03
        + v21z * (-1.98412698298579493134e-04 + v21z * (2.75573137070700676789e-06
        + v21z * (-2.50507602534068634195e-08 + v21z * 1.58969099521155010221e-10)))))
        - v21y) - v21v * -1.66666666666666324348e-01);
    const double v21c = v21w + (((1.0 - v21w) - v21h) + (v21z * v21z
        * (4.16666666666666019037e-02 + v21z * (-1.38888888888741095749e-03
        + v21z * (2.48015872894767294178e-05 + v21z * (-2.75573143513906633035e-07
        + v21z * (2.08757232129817482790e-09 + v21z * -1.13596475577881948265e-11)))))
        - v21x * v21y));
    const uint64_t v21o = (uint64_t)0 - (v21n & 1u);
    v21u.d = v21c;
    v21t.d = v21s;
    v21u.i = ((v21u.i & v21o) | (v21t.i & ~v21o)) ^ (((v21n >> 1) & 1u) << 63);
    }
    const casadi_real v21 = v21u.d;
#endif
    const casadi_real v22 = in1[2];
    const casadi_real v24 = in1[6];
    const casadi_real v25 = ((casadi_real)0.25) * v24;
    const casadi_real v26 = v22 * v25;
    const casadi_real v27 = ((casadi_real)0.5) * v9;
    const casadi_real v28 = v9 * v27;
    const casadi_real v29 = v26 + v28;
    const casadi_real v30 = ((casadi_real)0.5) * v24;
    const casadi_real v31 = ((casadi_real)0.5) * v22;
    const casadi_real v32 = v30 * v31;
    const casadi_real v33 = v29 + v32;
    const casadi_real v34 = v21 * v33;
    const casadi_real v35 = in1[3];
    const casadi_real v36 = v35 * v6;
    const casadi_real v37 = v22 * v27;
    const casadi_real v38 = v9 * v31;
    const casadi_real v39 = v37 + v38;
    const casadi_real v40 = v36 * v39;
    const casadi_real v41 = v34 + v40;
    const casadi_real v42 = v15 * v6;
    const casadi_real v43 = v35 * v21;
    const casadi_real v44 = v35 * v43;
    const casadi_real v45 = v42 - v44;
    const casadi_real v46 = ((casadi_real)0.5) * v45;
    const casadi_real v47 = v22 * v31;
    const casadi_real v48 = v46 * v47;
    const casadi_real v49 = v41 + v48;
    const casadi_real v50 = v43 * v30;
    const casadi_real v51 = v35 * v36;
    const casadi_real v52 = v15 * v21;
    const casadi_real v53 = v51 + v52;
    const casadi_real v54 = ((casadi_real)0.5) * v53;
    const casadi_real v55 = v54 * v27;
    const casadi_real v56 = v50 + v55;
    const casadi_real v57 = v49 - v56;
    const casadi_real v58 = ((casadi_real)2.5) * v57;
    const casadi_real v59 = in1[9];
    const casadi_real v60 = ((casadi_real)0.4197916666666667) * v59;
    const casadi_real v61 = v58 + v60;
    const casadi_real v62 = in1[8];
    const casadi_real v63 = v14 * v62;
    const casadi_real v64 = v61 + v63;
    const casadi_real v65 = ((casadi_real)0.001) * v64;
    const casadi_real v66 = v15 + v65;
    const casadi_real v67 = ((casadi_real)0.5) * v66;
    const casadi_real v68 = v17 + v67;
    const casadi_real v70 = v21 * v35;
    const casadi_real v71 = ((casadi_real)5.0) * v70;
    const casadi_real v72 = v31 * v71;
    const casadi_real v73 = ((casadi_real)0.25) * v72;
    const casadi_real v74 = v22 + v35;
    const casadi_real v75 = ((casadi_real)0.25) * v74;
    const casadi_real v76 = v75 * v71;
    const casadi_real v77 = ((casadi_real)0.5) * v76;
    const casadi_real v78 = v73 + v77;
    const casadi_real v79 = v68 - v78;
    const casadi_real v80 = in2[0];
    const casadi_real v81 = in1[0];
    const casadi_real v82 = in0[0 * ARM2R_LANES + l];
    const casadi_real v83 = v81 - v82;
    const casadi_real v84 = v80 * v83;
    const casadi_real v85 = v79 + v84;
    const casadi_real v86 = in2[4];
    const casadi_real v87 = v22 - v0;
    const casadi_real v88 = v86 * v87;
    const casadi_real v89 = v85 + v88;
    const casadi_real v90 = in2[8];
    const casadi_real v91 = in0[6 * ARM2R_LANES + l];
    const casadi_real v92 = v90 * v91;
    const casadi_real v93 = v89 + v92;
    const casadi_real v94 = ((casadi_real)0.5) * v0;
    const casadi_real v95 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v96 = sin(v95);
#else
    union { double d; uint64_t i; } v96u, v96t;
    uint64_t v96n;
    double v96k;
    v96u.d = v95 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v96n = v96u.i;
    v96k = v96u.d - 6755399441055744.0;
    {
    const double v96a = v95 - v96k * 1.57079632673412561417e+00;
    const double v96b = v96k * 6.07710050630396597660e-11;
    const double v96x = v96a - v96b;
    const double v96y = ((v96a - v96x) - v96b) - v96k * 2.02226624879595063154e-21;
    const double v96z = v96x * v96x, v96v = v96z * v96x, v96h = 0.5 * v96z, v96w = 1.0 - v96h;
    const double v96s = v96x - ((v96z * (0.5 * v96y - v96v * (8.33333333332248946124e-03
        + v96z * (-1.98412698298579493134e-04 + v96z * (2.75573137070700676789e-06
        + v96z * (-2.50507602534068634195e-08 + v96z * 1.58969099521155010221e-10)))))
        - v96y) - v96v * -1.66666666666666324348e-01);
    const double v96c = v96w + (((1.0 - v96w) - v96h) + (v96z * v96z
        * (4.16666666666666019037e-02 + v96z * (-1.38888888888741095749e-03
        + v96z * (2.48015872894767294178e-05 + v96z * (-2.75573143513906633035e-07
        + v96z * (2.08757232129817482790e-09 + v96z * -1.13596475577881948265e-11)))))
        - v96x * v96y));
    const uint64_t v96o = (uint64_t)0 - (v96n & 1u);
    v96u.d = v96c;
    v96t.d = v96s;
    v96u.i = ((v96u.i & v96o) | (v96t.i & ~v96o)) ^ (((v96n >> 1) & 1u) << 63);
    }
    const casadi_real v96 = v96u.d;
#endif
    const casadi_real v97 = v96 * v1;
    const casadi_real v98 = ((casadi_real)5.0) * v97;
    const casadi_real v99 = v94 * v98;
    const casadi_real v100 = ((casadi_real)0.25) * v99;
    const casadi_real v101 = v0 + v1;
    const casadi_real v102 = ((casadi_real)0.25) * v101;
    const casadi_real v103 = v102 * v98;
    const casadi_real v104 = ((casadi_real)0.5) * v103;
    const casadi_real v105 = v100 + v104;
    const casadi_real v106 = v93 + v105;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v107 = cos(v95);
#else
    union { double d; uint64_t i; } v107u, v107t;
    uint64_t v107n;
    double v107k;
    v107u.d = v95 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v107n = v107u.i;
    v107k = v107u.d - 6755399441055744.0;
    {
    const double v107a = v95 - v107k * 1.57079632673412561417e+00;
    const double v107b = v107k * 6.07710050630396597660e-11;
    const double v107x = v107a - v107b;
    const double v107y = ((v107a - v107x) - v107b) - v107k * 2.02226624879595063154e-21;
    const double v107z = v107x * v107x, v107v = v107z * v107x, v107h = 0.5 * v107z, v107w = 1.0 - v107h;
    const double v107s = v107x - ((v107z * (0.5 * v107y - v107v * (8.33333333332248946124e-03
        + v107z * (-1.98412698298579493134e-04 + v107z * (2.75573137070700676789e-06
        + v107z * (-2.50507602534068634195e-08 + v107z * 1.58969099521155010221e-10)))))
        - v107y) - v107v * -1.66666666666666324348e-01);
    const double v107c = v107w + (((1.0 - v107w) - v107h) + (v107z * v107z
        * (4.16666666666666019037e-02 + v107z * (-1.38888888888741095749e-03
        + v107z * (2.48015872894767294178e-05 + v107z * (-2.75573143513906633035e-07
        + v107z * (2.08757232129817482790e-09 + v107z * -1.13596475577881948265e-11)))))
        - v107x * v107y));
    const uint64_t v107o = (uint64_t)0 - (v107n & 1u);
    v107u.d = v107s;
    v107t.d = v107c;
    v107u.i = ((v107u.i & v107o) | (v107t.i & ~v107o)) ^ ((((v107n >> 1) ^ v107n) & 1u) << 63);
    }
    const casadi_real v107 = v107u.d;
#endif
    const casadi_real v108 = ((casadi_real)1.25) * v107;
    const casadi_real v109 = ((casadi_real)3.6343750000000004) + v108;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r109 = 1. / v109;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v110 = v106 / v109;
#else
    const casadi_real v110 = v106 * r109;
#endif
    const casadi_real v111 = ((casadi_real)0.625) * v107;
    const casadi_real v112 = ((casadi_real)0.4197916666666667) + v111;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v113 = v112 / v109;
#else
    const casadi_real v113 = v112 * r109;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v114 = ((casadi_real)0.5) / v109;
#else
    const casadi_real v114 = ((casadi_real)0.5) * r109;
#endif
    const casadi_real v115 = v114 * v113;
    const casadi_real v116 = v115 * v109;
    const casadi_real v117 = v113 * v113;
    const casadi_real v118 = v117 * v109;
    const casadi_real v119 = ((casadi_real)0.4197916666666667) - v118;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r119 = 1. / v119;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v120 = v116 / v119;
#else
    const casadi_real v120 = v116 * r119;
#endif
    const casadi_real v121 = v27 + v67;
    const casadi_real v122 = v21 * v47;
    const casadi_real v123 = ((casadi_real)1.25) * v122;
    const casadi_real v124 = v14 * v9;
    const casadi_real v125 = ((casadi_real)0.4197916666666667) * v15;
    const casadi_real v126 = v124 + v125;
    const casadi_real v127 = v123 + v126;
    const casadi_real v128 = v121 + v127;
    const casadi_real v129 = in2[1];
    const casadi_real v130 = v5 - v95;
    const casadi_real v131 = v129 * v130;
    const casadi_real v132 = v128 + v131;
    const casadi_real v133 = in2[5];
    const casadi_real v134 = v35 - v1;
    const casadi_real v135 = v133 * v134;
    const casadi_real v136 = v132 + v135;
    const casadi_real v137 = in2[9];
    const casadi_real v138 = in0[7 * ARM2R_LANES + l];
    const casadi_real v139 = v137 * v138;
    const casadi_real v140 = v136 + v139;
    const casadi_real v141 = in2[3];
    const casadi_real v143 = v127 / ((casadi_real)1000.0);
    const casadi_real v144 = v5 + v143;
    const casadi_real v145 = in0[2 * ARM2R_LANES + l];
    const casadi_real v146 = v144 - v145;
    const casadi_real v147 = v141 * v146;
    const casadi_real v148 = in2[7];
    const casadi_real v149 = v21 * v39;
    const casadi_real v150 = v36 * v47;
    const casadi_real v151 = v149 + v150;
    const casadi_real v152 = v43 * v27;
    const casadi_real v153 = v151 - v152;
    const casadi_real v154 = ((casadi_real)1.25) * v153;
    const casadi_real v155 = v14 * v24;
    const casadi_real v156 = in1[7];
    const casadi_real v157 = ((casadi_real)0.4197916666666667) * v156;
    const casadi_real v158 = v155 + v157;
    const casadi_real v159 = v154 + v158;
    const casadi_real v160 = v159 / ((casadi_real)1000.0);
    const casadi_real v161 = v35 + v160;
    const casadi_real v162 = v161 - v2;
    const casadi_real v163 = v148 * v162;
    const casadi_real v164 = v147 + v163;
    const casadi_real v165 = v140 + v164;
    const casadi_real v166 = v145 - v95;
    const casadi_real v167 = ((casadi_real)1000.0) * v166;
    const casadi_real v168 = v165 - v167;
    const casadi_real v169 = v114 * v106;
    const casadi_real v170 = v168 - v169;
    const casadi_real v171 = v102 * v94;
    const casadi_real v172 = ((casadi_real)5.0) * v171;
    const casadi_real v173 = v96 * v172;
    const casadi_real v174 = v173 - v100;
    const casadi_real v175 = v95 - v145;
    const casadi_real v176 = ((casadi_real)1000.0) * v175;
    const casadi_real v177 = v174 + v176;
    const casadi_real v178 = v113 * v106;
    const casadi_real v179 = v177 + v178;
    const casadi_real v180 = v120 * v179;
    const casadi_real v181 = v170 - v180;
    const casadi_real v182 = v114 * v114;
    const casadi_real v183 = v182 * v109;
    const casadi_real v184 = ((casadi_real)0.5) - v183;
    const casadi_real v185 = v120 * v120;
    const casadi_real v186 = v185 * v119;
    const casadi_real v187 = v184 - v186;
    const casadi_real v188 = v181 / v187;
    const casadi_real v189 = v120 * v188;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v190 = v179 / v119;
#else
    const casadi_real v190 = v179 * r119;
#endif
    const casadi_real v191 = v189 - v190;
    const casadi_real v192 = v113 * v191;
    const casadi_real v193 = v110 - v192;
    const casadi_real v194 = v114 * v188;
    const casadi_real v195 = v193 - v194;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v195;
    out0[4 * ARM2R_LANES + l] = v191;
    out0[5 * ARM2R_LANES + l] = v188;
    out0[6 * ARM2R_LANES + l] = v83;
    out0[7 * ARM2R_LANES + l] = v130;
    out1[0 * ARM2R_LANES + l] = v93;
    out1[1 * ARM2R_LANES + l] = v165;
  }
}

static void arm2r_bk5(const casadi_real* restrict in0, const casadi_real* restrict in1, const casadi_real* restrict in2, const casadi_real* restrict in3, casadi_real* restrict out0, casadi_real* restrict out1) {
  int l;
  (void)in0; (void)in1; (void)in2; (void)in3; (void)out0; (void)out1;
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real v2 = in2[1];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v3 = cos(v2);
#else
    union { double d; uint64_t i; } v3u, v3t;
    uint64_t v3n;
    double v3k;
    v3u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v3n = v3u.i;
    v3k = v3u.d - 6755399441055744.0;
    {
    const double v3a = v2 - v3k * 1.57079632673412561417e+00;
    const double v3b = v3k * 6.07710050630396597660e-11;
    const double v3x = v3a - v3b;
    const double v3y = ((v3a - v3x) - v3b) - v3k * 2.02226624879595063154e-21;
    const double v3z = v3x * v3x, v3v = v3z * v3x, v3h = 0.5 * v3z, v3w = 1.0 - v3h;
    const double v3s = v3x - ((v3z * (0.5 * v3y - v3v * (8.33333333332248946124e-03
        + v3z * (-1.98412698298579493134e-04 + v3z * (2.75573137070700676789e-06
        + v3z * (-2.50507602534068634195e-08 + v3z * 1.58969099521155010221e-10)))))
        - v3y) - v3v * -1.66666666666666324348e-01);
    const double v3c = v3w + (((1.0 - v3w) - v3h) + (v3z * v3z
        * (4.16666666666666019037e-02 + v3z * (-1.38888888888741095749e-03
        + v3z * (2.48015872894767294178e-05 + v3z * (-2.75573143513906633035e-07
        + v3z * (2.08757232129817482790e-09 + v3z * -1.13596475577881948265e-11)))))
        - v3x * v3y));
    const uint64_t v3o = (uint64_t)0 - (v3n & 1u);
    v3u.d = v3s;
    v3t.d = v3c;
    v3u.i = ((v3u.i & v3o) | (v3t.i & ~v3o)) ^ ((((v3n >> 1) ^ v3n) & 1u) << 63);
    }
    const casadi_real v3 = v3u.d;
#endif
    const casadi_real v4 = ((casadi_real)1.25) * v3;
    const casadi_real v5 = ((casadi_real)3.6343750000000004) + v4;
    const casadi_real v6 = in2[4];
    const casadi_real v7 = v5 * v6;
    const casadi_real v10 = ((casadi_real)0.625) * v3;
    const casadi_real v11 = ((casadi_real)0.9197916666666667) + v10;
    const casadi_real v12 = in2[5];
    const casadi_real v13 = v11 * v12;
    const casadi_real v14 = v7 + v13;
    const casadi_real v17 = in2[2];
    const casadi_real v18 = ((casadi_real)0.5) * v17;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v20 = sin(v2);
#else
    union { double d; uint64_t i; } v20u, v20t;
    uint64_t v20n;
    double v20k;
    v20u.d = v2 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v20n = v20u.i;
    v20k = v20u.d - 6755399441055744.0;
    {
    const double v20a = v2 - v20k * 1.57079632673412561417e+00;
    const double v20b = v20k * 6.07710050630396597660e-11;
    const double v20x = v20a - v20b;
    const double v20y = ((v20a - v20x) - v20b) - v20k * 2.02226624879595063154e-21;
    const double v20z = v20x * v20x, v20v = v20z * v20x, v20h = 0.5 * v20z, v20w = 1.0 - v20h;
    const double v20s = v20x - ((v20z * (0.5 * v20y - v20v * (8.33333333332248946124e-03
        + v20z * (-1.98412698298579493134e-04 + v20z * (2.75573137070700676789e-06
        + v20z * (-2.50507602534068634195e-08 + v20z * 1.58969099521155010221e-10)))))
        - v20y) - v20v * -1.66666666666666324348e-01);
    const double v20c = v20w + (((1.0 - v20w) - v20h) + (v20z * v20z
        * (4.16666666666666019037e-02 + v20z * (-1.38888888888741095749e-03
        + v20z * (2.48015872894767294178e-05 + v20z * (-2.75573143513906633035e-07
        + v20z * (2.08757232129817482790e-09 + v20z * -1.13596475577881948265e-11)))))
        - v20x * v20y));
    const uint64_t v20o = (uint64_t)0 - (v20n & 1u);
    v20u.d = v20c;
    v20t.d = v20s;
    v20u.i = ((v20u.i & v20o) | (v20t.i & ~v20o)) ^ (((v20n >> 1) & 1u) << 63);
    }
    const casadi_real v20 = v20u.d;
#endif
    const casadi_real v21 = in2[3];
    const casadi_real v22 = v20 * v21;
    const casadi_real v23 = ((casadi_real)5.0) * v22;
    const casadi_real v24 = v18 * v23;
    const casadi_real v25 = ((casadi_real)0.25) * v24;
    const casadi_real v26 = v17 + v21;
    const casadi_real v27 = ((casadi_real)0.25) * v26;
    const casadi_real v28 = v27 * v23;
    const casadi_real v29 = ((casadi_real)0.5) * v28;
    const casadi_real v30 = v25 + v29;
    const casadi_real v31 = v14 - v30;
    const casadi_real v32 = in3[0];
    const casadi_real v33 = in2[0];
    const casadi_real v34 = in0[0 * ARM2R_LANES + l];
    const casadi_real v35 = v33 - v34;
    const casadi_real v36 = v32 * v35;
    const casadi_real v37 = v31 + v36;
    const casadi_real v38 = in3[2];
    const casadi_real v39 = in0[3 * ARM2R_LANES + l];
    const casadi_real v40 = v17 - v39;
    const casadi_real v41 = v38 * v40;
    const casadi_real v42 = v37 + v41;
    const casadi_real v43 = in3[5];
    const casadi_real v44 = v11 * v6;
    const casadi_real v45 = ((casadi_real)0.9197916666666667) * v12;
    const casadi_real v46 = v44 + v45;
    const casadi_real v47 = v27 * v18;
    const casadi_real v48 = ((casadi_real)5.0) * v47;
    const casadi_real v49 = v20 * v48;
    const casadi_real v50 = v49 - v25;
    const casadi_real v51 = v46 + v50;
    const casadi_real v52 = ((casadi_real)0.5) * v12;
    const casadi_real v53 = v51 - v52;
    const casadi_real v54 = ((casadi_real)0.5) / v43;
    const casadi_real v55 = v54 * v12;
    const casadi_real v56 = v53 + v55;
    const casadi_real v57 = in3[1];
    const casadi_real v59 = v53 / ((casadi_real)1000.0);
    const casadi_real v60 = v2 + v59;
    const casadi_real v61 = in0[2 * ARM2R_LANES + l];
    const casadi_real v62 = v60 - v61;
    const casadi_real v63 = v57 * v62;
    const casadi_real v64 = v56 + v63;
    const casadi_real v65 = in3[3];
    const casadi_real v66 = in0[5 * ARM2R_LANES + l];
    const casadi_real v67 = v21 - v66;
    const casadi_real v68 = v65 * v67;
    const casadi_real v69 = v64 + v68;
    const casadi_real v70 = v43 * v69;
    const casadi_real v72 = ((casadi_real)1.0) - v43;
    const casadi_real v73 = in0[1 * ARM2R_LANES + l];
    const casadi_real v74 = v61 - v73;
    const casadi_real v75 = ((casadi_real)1000.0) * v74;
    const casadi_real v76 = v72 * v75;
    const casadi_real v77 = v70 + v76;
    out0[0 * ARM2R_LANES + l] = v42;
    out0[1 * ARM2R_LANES + l] = v77;
  }
}
static void arm2r_b_jet_native(const casadi_real* a, int rev, casadi_real w,
    casadi_real r, int held, casadi_real* ref) {
  casadi_real pw = 1, acc[2];
  const casadi_real* row;
  const long step = rev ? 2 : -2; /* Horner runs up the rows above v = 1/2 */
  int i;
  pw *= w;
  pw *= w;
  pw *= w;
  pw *= w;
  pw *= w;
  /* derivative 4: rows 34..39 */
  row = a + (rev ? 68 : 78);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 8] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 3: rows 27..33 */
  row = a + (rev ? 54 : 66);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 6] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 2: rows 19..26 */
  row = a + (rev ? 38 : 52);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 4] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 1: rows 10..18 */
  row = a + (rev ? 20 : 36);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 2] = held ? 0 : acc[i] * pw;
  pw *= w;
  /* derivative 0: rows 0..9 */
  row = a + (rev ? 0 : 18);
  for (i = 0; i < 2; ++i) acc[i] = row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  row += step; for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
  for (i = 0; i < 2; ++i) ref[i + 0] = acc[i] * pw;
}

static void arm2r_b_desired_jet(int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, casadi_real t, casadi_real* ref) {
  const int rows = (4 + 1) * (degree + 1) - 4 * (4 + 1) / 2;
  int lo = 0, hi = n_pieces, sub, rev, d, j, i, m, offset, held = 0;
  casadi_real u, v, w, r, pw, acc[2];
  const casadi_real* a;
  if (n_pieces < 1 || degree < 4) {
    for (i = 0; i < 10; ++i) ref[i] = (casadi_real)NAN;
    return;
  }
  /* outside [knots[0], knots[n_pieces]] the reference is held: its derivatives are zero */
  if (!(t > knots[0])) { t = knots[0]; held = 1; }
  if (!(t < knots[n_pieces])) { t = knots[n_pieces]; held = 1; }
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (t < knots[mid]) hi = mid; else lo = mid;
  }
  u = (t - knots[lo]) / (knots[lo + 1] - knots[lo]) * 4;
  sub = (int)u;
  if (sub > 3) sub = 3;
  v = u - sub; /* exact: sub is the integer part */
  rev = 2 * v > 1; /* v > 1/2, with no double literal in a float build */
  w = rev ? v : 1 - v;
  r = rev ? (1 - v) / v : v / (1 - v);
  a = table + ((long)lo * 4 + sub) * rows * 2;
  if (degree == 9) {
    arm2r_b_jet_native(a, rev, w, r, held, ref);
    return;
  }
  pw = 1;
  for (j = 0; j < degree - 4; ++j) pw *= w;
  offset = rows;
  for (d = 4; d >= 0; --d) {
    m = degree - d;
    offset -= m + 1;
    for (i = 0; i < 2; ++i) acc[i] = a[(offset + (rev ? 0 : m)) * 2 + i];
    for (j = 1; j <= m; ++j) {
      const casadi_real* row = a + (offset + (rev ? j : m - j)) * 2;
      for (i = 0; i < 2; ++i) acc[i] = acc[i] * r + row[i];
    }
    for (i = 0; i < 2; ++i) ref[i + 2 * d] = (d && held) ? 0 : acc[i] * pw;
    pw *= w;
  }
}
/* ================= mixedctl: arm2r batched sampled-data loop (W lanes) ================= */
#define ARM2R_SC_T 0
#define ARM2R_SC_N_SUB 1
#define ARM2R_SC_EXACT 2
#define ARM2R_SC_DELAY 3
#define ARM2R_SC_ALPHA 4
#define ARM2R_SC_SD_Q 5
#define ARM2R_SC_SD_THETA 6
#define ARM2R_SC_SD_QD 7
#define ARM2R_SC_SD_THETAD 8
#define ARM2R_SC_MIDPOINT 9
#define ARM2R_SC_LINK_SRC 10
#define ARM2R_SC_TAU_RES 11
#define ARM2R_SC_TAU_SD 12
#define ARM2R_SC_TAU_ALPHA 13
#define ARM2R_SC_ESTIMATOR 14
#define ARM2R_SC_RES_Q 15
#define ARM2R_SC_RES_THETA 17
#define ARM2R_SC_TAU_LIMIT 18
#define ARM2R_SC_TAU_OFFSET 20
#define ARM2R_SC_GAIN 21
#define ARM2R_SC_P_EST 39
#define ARM2R_READ_Q 0
#define ARM2R_READ_THETA 2
#define ARM2R_READ_TAU_J 3
#define ARM2R_NSC 58
#define ARM2R_NREAD 4
#define ARM2R_FAULT_NONE 0 /* no fault */
#define ARM2R_FAULT_NONFINITE 1 /* non-finite plant state */
#define ARM2R_FAULT_BOUND 2 /* bound exceeded */
#define ARM2R_FAULT_REFERENCE 3 /* unusable reference table */
#define ARM2R_FAULT_SINGULAR 4 /* decoupling matrix near singular */
#define ARM2R_FAULT_SETTINGS 5 /* bad loop settings */
#define ARM2R_FAULT_RANGE 6 /* a coordinate beyond 1e5 (the lane sine's range) */
#define ARM2R_LINK_ENCODER 0
#define ARM2R_LINK_TORQUE 1
#define ARM2R_LINK_MOTOR 2
#ifndef ARM2R_NSTAT
#define ARM2R_NSTAT 7
#endif
static const int arm2r_b_kind_chains[7] = {0, 1, 2, 2, 2, 4, 4};
static const int arm2r_b_chain_first[] = {0, 0, 0, 1};
static const int arm2r_b_chain_len[] = {2, 2, 1, 1};

static const int arm2r_b_kind_windup[6] = {0, 0, 0, 0, 1, 0};
static const int arm2r_b_link_of[] = {1};
static const int arm2r_b_is_elastic[] = {0, 1};
static const casadi_real arm2r_b_stiffness[] = {1000.0};

typedef struct {
  uint64_t s[ARM2R_LANES];
  double spare[ARM2R_LANES];
  int has;
} arm2r_b_noise;

/* SplitMix64 (templates/sampled_loop.c), the state of lane l in s[l] */
#define ARM2R_B_MIX(z, st) \
  (z = (st += 0x9E3779B97F4A7C15ULL), z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL, \
   z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL, z ^ (z >> 31))

/* the next standard normal value of every lane: Box-Muller, both values, the cosine's first */
static void arm2r_b_gauss(arm2r_b_noise* g, double* out) {
  int l;
  if (g->has) {
    for (l = 0; l < ARM2R_LANES; ++l) out[l] = g->spare[l];
    g->has = 0;
    return;
  }
  for (l = 0; l < ARM2R_LANES; ++l) {
    uint64_t z;
    const double u1 = ((double)(ARM2R_B_MIX(z, g->s[l]) >> 11) + 0.5)
        * (1.0 / 9007199254740992.0);
    const double u2 = ((double)(ARM2R_B_MIX(z, g->s[l]) >> 11) + 0.5)
        * (1.0 / 9007199254740992.0);
    const double t = 6.283185307179586 * u2;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const double r = log(u1);
#else
    union { double d; uint64_t i; } ru;
    uint64_t ri;
    double rx;
    uint32_t rh;
    ru.d = u1;
    ri = ru.i;
    rh = (uint32_t)(ri >> 32) + (0x3ff00000u - 0x3fe6a09eu);
    ru.i = (uint64_t)((rh & 0x000fffffu) + 0x3fe6a09eu) << 32 | (ri & 0xffffffffu);
    rx = ru.d;
    {
    const double rk = (double)((int32_t)(rh >> 20) - 0x3ff);
    const double rf = rx - 1.0, rq = 0.5 * rf * rf, rs = rf / (2.0 + rf);
    const double rz = rs * rs, rw = rz * rz;
    const double rr = rz * (6.666666666666735130e-01 + rw * (2.857142874366239149e-01
        + rw * (1.818357216161805012e-01 + rw * 1.479819860511658591e-01)))
        + rw * (3.999999999940941908e-01 + rw * (2.222219843214978396e-01
        + rw * 1.531383769920937332e-01));
    rx = rk * 6.93147180369123816490e-01
        - ((rq - (rs * (rq + rr) + rk * 1.90821492927058770002e-10)) - rf);
    }
    const double r = rx;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real c = cos(t);
#else
    union { double d; uint64_t i; } cu, ct;
    uint64_t cn;
    double ck;
    cu.d = t * 6.36619772367581382433e-01 + 6755399441055744.0;
    cn = cu.i;
    ck = cu.d - 6755399441055744.0;
    {
    const double ca = t - ck * 1.57079632673412561417e+00;
    const double cb = ck * 6.07710050630396597660e-11;
    const double cx = ca - cb;
    const double cy = ((ca - cx) - cb) - ck * 2.02226624879595063154e-21;
    const double cz = cx * cx, cv = cz * cx, ch = 0.5 * cz, cw = 1.0 - ch;
    const double cs = cx - ((cz * (0.5 * cy - cv * (8.33333333332248946124e-03
        + cz * (-1.98412698298579493134e-04 + cz * (2.75573137070700676789e-06
        + cz * (-2.50507602534068634195e-08 + cz * 1.58969099521155010221e-10)))))
        - cy) - cv * -1.66666666666666324348e-01);
    const double cc = cw + (((1.0 - cw) - ch) + (cz * cz
        * (4.16666666666666019037e-02 + cz * (-1.38888888888741095749e-03
        + cz * (2.48015872894767294178e-05 + cz * (-2.75573143513906633035e-07
        + cz * (2.08757232129817482790e-09 + cz * -1.13596475577881948265e-11)))))
        - cx * cy));
    const uint64_t co = (uint64_t)0 - (cn & 1u);
    cu.d = cs;
    ct.d = cc;
    cu.i = ((cu.i & co) | (ct.i & ~co)) ^ ((((cn >> 1) ^ cn) & 1u) << 63);
    }
    const casadi_real c = cu.d;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real s = sin(t);
#else
    union { double d; uint64_t i; } su, st;
    uint64_t sn;
    double sk;
    su.d = t * 6.36619772367581382433e-01 + 6755399441055744.0;
    sn = su.i;
    sk = su.d - 6755399441055744.0;
    {
    const double sa = t - sk * 1.57079632673412561417e+00;
    const double sb = sk * 6.07710050630396597660e-11;
    const double sx = sa - sb;
    const double sy = ((sa - sx) - sb) - sk * 2.02226624879595063154e-21;
    const double sz = sx * sx, sv = sz * sx, sh = 0.5 * sz, sw = 1.0 - sh;
    const double ss = sx - ((sz * (0.5 * sy - sv * (8.33333333332248946124e-03
        + sz * (-1.98412698298579493134e-04 + sz * (2.75573137070700676789e-06
        + sz * (-2.50507602534068634195e-08 + sz * 1.58969099521155010221e-10)))))
        - sy) - sv * -1.66666666666666324348e-01);
    const double sc = sw + (((1.0 - sw) - sh) + (sz * sz
        * (4.16666666666666019037e-02 + sz * (-1.38888888888741095749e-03
        + sz * (2.48015872894767294178e-05 + sz * (-2.75573143513906633035e-07
        + sz * (2.08757232129817482790e-09 + sz * -1.13596475577881948265e-11)))))
        - sx * sy));
    const uint64_t so = (uint64_t)0 - (sn & 1u);
    su.d = sc;
    st.d = ss;
    su.i = ((su.i & so) | (st.i & ~so)) ^ (((sn >> 1) & 1u) << 63);
    }
    const casadi_real s = su.d;
#endif
    const double rad = sqrt(-2.0 * r);
    g->spare[l] = rad * s;
    out[l] = rad * c;
  }
  g->has = 1;
}

/* one measured channel of every lane: quantized to res (if > 0), plus noise of sd (if > 0) */
static void arm2r_b_sense(const casadi_real* v, casadi_real res, casadi_real sd,
    arm2r_b_noise* g, casadi_real* y) {
  double e[ARM2R_LANES];
  int l;
  if (sd > 0) arm2r_b_gauss(g, e);
  for (l = 0; l < ARM2R_LANES; ++l) {
    const casadi_real q = res > 0 ? (casadi_real)floor(v[l] / res + 0.5) * res : v[l];
    y[l] = sd > 0 ? q + sd * (casadi_real)e[l] : q;
  }
}

static void arm2r_b_control(int kind, const casadi_real* a, const casadi_real* b,
    const casadi_real* r, const casadi_real* g, casadi_real* tau, casadi_real* xi_dot) {
  switch (kind) {
    case 0: arm2r_bk0(a, b, r, g, tau, xi_dot); break;
    case 1: arm2r_bk1(a, b, r, g, tau, xi_dot); break;
    case 2: arm2r_bk2(a, b, r, g, tau, xi_dot); break;
    case 3: arm2r_bk3(a, b, r, g, tau, xi_dot); break;
    case 4: arm2r_bk4(a, b, r, g, tau, xi_dot); break;
    case 5: arm2r_bk5(a, b, r, g, tau, xi_dot); break;
    default: break;
  }
}

/* the kind's closed loop, when it has one (midpoint hold); 0 if it has none */
static int arm2r_b_predict(int kind, const casadi_real* big_x, const casadi_real* r,
    const casadi_real* g, casadi_real* big_x_dot, casadi_real* tau) {
  switch (kind) {
    case 0: arm2r_bp0(big_x, r, g, big_x_dot, tau); return 1;
    case 1: arm2r_bp1(big_x, r, g, big_x_dot, tau); return 1;
    case 4: arm2r_bp4(big_x, r, g, big_x_dot, tau); return 1;
    default: break;
  }
  (void)big_x; (void)r; (void)g; (void)big_x_dot; (void)tau;
  return 0;
}
#define MX(s) arm2r_##s
#define MX_N 2
#define MX_NE 1
#define MX_NX 6
#define MX_NPOS 3
#define MX_NE1 1
#define MX_L 4
#define MX_NREF 10
#define MX_SC_T 0
#define MX_SC_N_SUB 1
#define MX_SC_EXACT 2
#define MX_SC_DELAY 3
#define MX_SC_ALPHA 4
#define MX_SC_SD_Q 5
#define MX_SC_SD_THETA 6
#define MX_SC_SD_QD 7
#define MX_SC_SD_THETAD 8
#define MX_SC_MIDPOINT 9
#define MX_SC_LINK_SRC 10
#define MX_SC_TAU_RES 11
#define MX_SC_TAU_SD 12
#define MX_SC_TAU_ALPHA 13
#define MX_SC_ESTIMATOR 14
#define MX_SC_RES_Q 15
#define MX_SC_RES_THETA 17
#define MX_SC_TAU_LIMIT 18
#define MX_SC_TAU_OFFSET 20
#define MX_SC_GAIN 21
#define MX_SC_P_EST 39
#define MX_READ_Q 0
#define MX_READ_THETA 2
#define MX_READ_TAU_J 3
#define MX_NREAD 4
#define MX_FAULT_NONE 0
#define MX_FAULT_NONFINITE 1
#define MX_FAULT_BOUND 2
#define MX_FAULT_REFERENCE 3
#define MX_FAULT_SINGULAR 4
#define MX_FAULT_SETTINGS 5
#define MX_FAULT_RANGE 6
#define MX_LINK_ENCODER 0
#define MX_LINK_TORQUE 1
#define MX_LINK_MOTOR 2
#define MX_W_X 0
#define MX_W_X_START 6
#define MX_W_XS 12
#define MX_W_K1 18
#define MX_W_K2 24
#define MX_W_K3 30
#define MX_W_K4 36
#define MX_W_Y 42
#define MX_W_XI 48
#define MX_W_XI_DOT 50
#define MX_W_TAU_C 52
#define MX_W_TAU_PREV 54
#define MX_W_TAU_A 56
#define MX_W_VEL 58
#define MX_W_PREV 61
#define MX_W_BIG_X 64
#define MX_W_BIG_X_DOT 72
#define MX_W_PRM 80
#define MX_W_PRE 99
#define MX_W_TAU_J 117
#define MX_W_RAW 118
#define MX_W_REF 119
#define MX_LANES ARM2R_LANES
#define MX_SZ_W 119 * ARM2R_LANES + 20
#define MX_NXI 2
#define MX_NS 8
#define MX_NKINDS 6
#define MX_NP 19
#define MX_NSTAT ARM2R_NSTAT
#define MX_RANGE 100000.0
#define MX_P_STRIDE 7
#define MX_P_STIFFNESS 3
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
#undef MX
#undef MX_N
#undef MX_NE
#undef MX_NX
#undef MX_NPOS
#undef MX_NE1
#undef MX_L
#undef MX_NREF
#undef MX_SC_T
#undef MX_SC_N_SUB
#undef MX_SC_EXACT
#undef MX_SC_DELAY
#undef MX_SC_ALPHA
#undef MX_SC_SD_Q
#undef MX_SC_SD_THETA
#undef MX_SC_SD_QD
#undef MX_SC_SD_THETAD
#undef MX_SC_MIDPOINT
#undef MX_SC_LINK_SRC
#undef MX_SC_TAU_RES
#undef MX_SC_TAU_SD
#undef MX_SC_TAU_ALPHA
#undef MX_SC_ESTIMATOR
#undef MX_SC_RES_Q
#undef MX_SC_RES_THETA
#undef MX_SC_TAU_LIMIT
#undef MX_SC_TAU_OFFSET
#undef MX_SC_GAIN
#undef MX_SC_P_EST
#undef MX_READ_Q
#undef MX_READ_THETA
#undef MX_READ_TAU_J
#undef MX_NREAD
#undef MX_FAULT_NONE
#undef MX_FAULT_NONFINITE
#undef MX_FAULT_BOUND
#undef MX_FAULT_REFERENCE
#undef MX_FAULT_SINGULAR
#undef MX_FAULT_SETTINGS
#undef MX_FAULT_RANGE
#undef MX_LINK_ENCODER
#undef MX_LINK_TORQUE
#undef MX_LINK_MOTOR
#undef MX_W_X
#undef MX_W_X_START
#undef MX_W_XS
#undef MX_W_K1
#undef MX_W_K2
#undef MX_W_K3
#undef MX_W_K4
#undef MX_W_Y
#undef MX_W_XI
#undef MX_W_XI_DOT
#undef MX_W_TAU_C
#undef MX_W_TAU_PREV
#undef MX_W_TAU_A
#undef MX_W_VEL
#undef MX_W_PREV
#undef MX_W_BIG_X
#undef MX_W_BIG_X_DOT
#undef MX_W_PRM
#undef MX_W_PRE
#undef MX_W_TAU_J
#undef MX_W_RAW
#undef MX_W_REF
#undef MX_LANES
#undef MX_SZ_W
#undef MX_NXI
#undef MX_NS
#undef MX_NKINDS
#undef MX_NP
#undef MX_NSTAT
#undef MX_RANGE
#undef MX_P_STRIDE
#undef MX_P_STIFFNESS
#endif /* !MIXEDCTL_SINGLE */

#endif /* part 5 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 0

/* ===================== mixedctl: arm2r identity ===================== */
#ifndef MIXEDCTL_BUILD_KEY
#define MIXEDCTL_BUILD_KEY "unspecified"
#endif
CASADI_SYMBOL_EXPORT const char* arm2r_identity(void) {
  return "mixedctl-library 1;robot=arm2r;description=3f42d937de973e0b6c94290f84c9665207ec56c249363db6c25be9bceb4bdd83;content=d80ba248d1fbfc58f22b40803366c80e2651aa1556ddc6c5f3b274e5a3f9ceb4;dims=L:4,N:2,NE:1,NGAINS:8,NP:19,NREAD:4,NREF:10,NS:8,NSC:58,NX:6,NXI:2,SAMPLED_NXI:2;work=rollout_sz_w:124,sz_arg:4,sz_iw:0,sz_res:2,sz_w:31;build=" MIXEDCTL_BUILD_KEY;
}

CASADI_SYMBOL_EXPORT int arm2r_real_bytes(void) { return (int)sizeof(casadi_real); }
#endif /* part 0 */
