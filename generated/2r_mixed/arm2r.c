/* mixedctl: this file is in parts (see MIXEDCTL_PART below); compiled as a whole it
 * holds every function. */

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
#define ARM2R_STEP_SZ_W 37
#define ARM2R_ROLLOUT_SZ_IW (ARM2R_STEP_SZ_IW + 1)
#define ARM2R_ROLLOUT_SZ_W 114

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
  const casadi_real v0 = in0[0];
  const casadi_real v1 = in5[0];
  const casadi_real v3 = v1 / (casadi_real)6.0;
  const casadi_real v4 = in0[3];
  const casadi_real v5 = in0[1];
  const casadi_real v6 = cos(v5);
  const casadi_real v7 = in0[6];
  const casadi_real v9 = v6 * (casadi_real)1.25;
  const casadi_real v11 = v9 + (casadi_real)3.6343750000000004;
  const casadi_real v12 = v7 * v11;
  const casadi_real v13 = in0[2];
  const casadi_real v14 = sin(v5);
  const casadi_real v15 = in0[4];
  const casadi_real v16 = v4 + v15;
  const casadi_real v17 = v4 * v16;
  const casadi_real v18 = v14 * v17;
  const casadi_real v19 = v14 * v15;
  const casadi_real v20 = v4 * v19;
  const casadi_real v21 = v13 - v5;
  const casadi_real v23 = v6 * (casadi_real)0.625;
  const casadi_real v25 = v23 + (casadi_real)0.4197916666666667;
  const casadi_real v26 = v7 * v25;
  const casadi_real v28 = v18 * (casadi_real)1.4888337468982629;
  const casadi_real v29 = v20 * (casadi_real)1.4888337468982629;
  const casadi_real v31 = v21 * (casadi_real)2382.1339950372208;
  const casadi_real v33 = v26 * (casadi_real)2.3821339950372207;
  const casadi_real v34 = v31 - v28;
  const casadi_real v35 = v29 + v34;
  const casadi_real v36 = v35 - v33;
  const casadi_real v37 = v25 * v36;
  const casadi_real v38 = in0[7];
  const casadi_real v39 = v16 * v38;
  const casadi_real v40 = v7 + v36;
  const casadi_real v41 = v7 * v40;
  const casadi_real v42 = in0[5];
  const casadi_real v43 = v7 * v19;
  const casadi_real v44 = v6 * v15;
  const casadi_real v45 = v15 * v44;
  const casadi_real v46 = v14 * v36;
  const casadi_real v47 = v45 + v46;
  const casadi_real v48 = v4 * v47;
  const casadi_real v49 = v7 * v16;
  const casadi_real v50 = v4 * v40;
  const casadi_real v51 = v49 + v50;
  const casadi_real v52 = v14 * v51;
  const casadi_real v53 = v17 * v44;
  const casadi_real v54 = v25 * v38;
  const casadi_real v56 = v15 * (casadi_real)1000.0;
  const casadi_real v57 = v42 * (casadi_real)1000.0;
  const casadi_real v58 = (casadi_real)1.25 * v43;
  const casadi_real v59 = (casadi_real)0.625 * v48;
  const casadi_real v60 = (casadi_real)0.625 * v52;
  const casadi_real v61 = (casadi_real)0.625 * v53;
  const casadi_real v62 = v57 - v56;
  const casadi_real v63 = v62 - v54;
  const casadi_real v64 = v58 - v61;
  const casadi_real v65 = v63 + v64;
  const casadi_real v66 = v59 + v65;
  const casadi_real v67 = v66 - v60;
  const casadi_real v68 = (casadi_real)2.3821339950372207 * v67;
  const casadi_real v69 = v38 + v68;
  const casadi_real v70 = v4 * v69;
  const casadi_real v72 = v41 * (casadi_real)2.0;
  const casadi_real v73 = v39 + v72;
  const casadi_real v74 = v70 + v73;
  const casadi_real v75 = v14 * v74;
  const casadi_real v76 = v44 * v51;
  const casadi_real v77 = v6 * v36;
  const casadi_real v78 = v15 * v19;
  const casadi_real v79 = v77 - v78;
  const casadi_real v80 = v17 * v79;
  const casadi_real v81 = v19 * v38;
  const casadi_real v82 = v7 * v47;
  const casadi_real v83 = v15 * v79;
  const casadi_real v84 = v36 * v44;
  const casadi_real v85 = v14 * v67;
  const casadi_real v87 = v83 * (casadi_real)0.10416666666666666;
  const casadi_real v89 = v84 * (casadi_real)0.20833333333333331;
  const casadi_real v91 = v85 * (casadi_real)0.24813895781637713;
  const casadi_real v92 = v87 + v89;
  const casadi_real v93 = v91 + v92;
  const casadi_real v94 = v4 * v93;
  const casadi_real v95 = in1[9];
  const casadi_real v96 = in4[1];
  const casadi_real v97 = in1[1];
  const casadi_real v98 = v97 - v5;
  const casadi_real v99 = v96 * v98;
  const casadi_real v100 = in4[3];
  const casadi_real v101 = in1[3];
  const casadi_real v102 = v101 - v15;
  const casadi_real v103 = v100 * v102;
  const casadi_real v104 = in4[5];
  const casadi_real v105 = in1[5];
  const casadi_real v106 = v105 - v36;
  const casadi_real v107 = v104 * v106;
  const casadi_real v108 = in4[7];
  const casadi_real v109 = in1[7];
  const casadi_real v110 = v109 - v68;
  const casadi_real v111 = v108 * v110;
  const casadi_real v112 = in1[8];
  const casadi_real v113 = in4[0];
  const casadi_real v114 = in1[0];
  const casadi_real v115 = v114 - v0;
  const casadi_real v116 = v113 * v115;
  const casadi_real v117 = in4[2];
  const casadi_real v118 = in1[2];
  const casadi_real v119 = v118 - v4;
  const casadi_real v120 = v117 * v119;
  const casadi_real v121 = in4[4];
  const casadi_real v122 = in1[4];
  const casadi_real v123 = v122 - v7;
  const casadi_real v124 = v121 * v123;
  const casadi_real v125 = in4[6];
  const casadi_real v126 = in1[6];
  const casadi_real v127 = v126 - v38;
  const casadi_real v128 = v125 * v127;
  const casadi_real v129 = v112 + v116;
  const casadi_real v130 = v120 + v124;
  const casadi_real v131 = v128 + v129;
  const casadi_real v132 = v130 + v131;
  const casadi_real v133 = v25 * v132;
  const casadi_real v135 = v75 * (casadi_real)0.000625;
  const casadi_real v137 = v76 * (casadi_real)0.00125;
  const casadi_real v138 = v80 * (casadi_real)0.000625;
  const casadi_real v140 = v81 * (casadi_real)0.001875;
  const casadi_real v141 = v82 * (casadi_real)0.001875;
  const casadi_real v143 = v94 * (casadi_real)0.006;
  const casadi_real v145 = v95 * (casadi_real)0.0004197916666666667;
  const casadi_real v146 = v99 * (casadi_real)0.0004197916666666667;
  const casadi_real v147 = v103 * (casadi_real)0.0004197916666666667;
  const casadi_real v148 = v107 * (casadi_real)0.0004197916666666667;
  const casadi_real v149 = v111 * (casadi_real)0.0004197916666666667;
  const casadi_real v151 = v133 * (casadi_real)0.001;
  const casadi_real v152 = v145 + v146;
  const casadi_real v153 = v147 + v152;
  const casadi_real v154 = v153 - v140;
  const casadi_real v155 = v151 + v154;
  const casadi_real v156 = v36 + v155;
  const casadi_real v157 = v148 + v156;
  const casadi_real v158 = v138 - v141;
  const casadi_real v159 = v137 + v157;
  const casadi_real v160 = v158 + v159;
  const casadi_real v161 = v149 + v160;
  const casadi_real v162 = v161 - v143;
  const casadi_real v163 = v135 + v162;
  const casadi_real v165 = v163 * (casadi_real)0.5;
  const casadi_real v166 = v12 + v37;
  const casadi_real v167 = v165 + v166;
  const casadi_real v169 = (casadi_real)1.0 / v11;
  const casadi_real v170 = v167 * v169;
  const casadi_real v171 = v25 / v11;
  const casadi_real v172 = (casadi_real)0.5 / v11;
  const casadi_real v173 = v171 * v172;
  const casadi_real v174 = v11 * v173;
  const casadi_real v175 = v171 * v171;
  const casadi_real v176 = v11 * v175;
  const casadi_real v177 = (casadi_real)0.4197916666666667 - v176;
  const casadi_real v178 = v174 / v177;
  const casadi_real v179 = v167 * v172;
  const casadi_real v180 = v7 + v163;
  const casadi_real v181 = v167 * v171;
  const casadi_real v182 = v5 * (casadi_real)1000.0;
  const casadi_real v183 = v13 * (casadi_real)1000.0;
  const casadi_real v184 = v18 * (casadi_real)0.625;
  const casadi_real v185 = v20 * (casadi_real)0.625;
  const casadi_real v186 = v182 - v183;
  const casadi_real v187 = v184 + v186;
  const casadi_real v188 = v187 - v185;
  const casadi_real v189 = v181 + v188;
  const casadi_real v190 = v178 * v189;
  const casadi_real v191 = v172 * v172;
  const casadi_real v192 = v11 * v191;
  const casadi_real v193 = v178 * v178;
  const casadi_real v194 = v177 * v193;
  const casadi_real v195 = (casadi_real)0.5 * v180;
  const casadi_real v196 = v195 - v179;
  const casadi_real v197 = v196 - v190;
  const casadi_real v198 = (casadi_real)0.5 - v192;
  const casadi_real v199 = v198 - v194;
  const casadi_real v200 = (casadi_real)1.0 / v199;
  const casadi_real v201 = v197 * v200;
  const casadi_real v202 = v178 * v201;
  const casadi_real v203 = (casadi_real)1.0 / v177;
  const casadi_real v204 = v189 * v203;
  const casadi_real v205 = v202 - v204;
  const casadi_real v206 = v171 * v205;
  const casadi_real v207 = v172 * v201;
  const casadi_real v208 = v170 - v207;
  const casadi_real v209 = v208 - v206;
  const casadi_real v210 = v1 * v209;
  const casadi_real v211 = v4 * (casadi_real)2.0;
  const casadi_real v212 = v210 + v211;
  const casadi_real v213 = v1 * v15;
  const casadi_real v214 = v5 * (casadi_real)2.0;
  const casadi_real v215 = v213 + v214;
  const casadi_real v216 = (casadi_real)0.5 * v213;
  const casadi_real v217 = arm2r_rk4_fast_sin_small(v216);
  const casadi_real v218 = arm2r_rk4_fast_cosm1_small(v216);
  const casadi_real v219 = v6 * v218;
  const casadi_real v220 = v14 * v217;
  const casadi_real v221 = v6 + v219;
  const casadi_real v222 = v221 - v220;
  const casadi_real v223 = v1 * v38;
  const casadi_real v224 = (casadi_real)1.25 * v222;
  const casadi_real v225 = (casadi_real)3.6343750000000004 + v224;
  const casadi_real v226 = v7 * (casadi_real)2.0;
  const casadi_real v227 = v223 + v226;
  const casadi_real v228 = v225 * v227;
  const casadi_real v229 = v1 * v42;
  const casadi_real v230 = v13 * (casadi_real)2.0;
  const casadi_real v231 = v229 + v230;
  const casadi_real v232 = v14 * v218;
  const casadi_real v233 = v6 * v217;
  const casadi_real v234 = v1 * v205;
  const casadi_real v235 = v15 * (casadi_real)2.0;
  const casadi_real v236 = v234 + v235;
  const casadi_real v237 = v212 + v236;
  const casadi_real v238 = v212 * v237;
  const casadi_real v239 = v14 + v232;
  const casadi_real v240 = v233 + v239;
  const casadi_real v241 = v238 * v240;
  const casadi_real v242 = v236 * v240;
  const casadi_real v243 = v212 * v242;
  const casadi_real v244 = (casadi_real)0.625 * v222;
  const casadi_real v245 = (casadi_real)0.4197916666666667 + v244;
  const casadi_real v246 = v227 * v245;
  const casadi_real v248 = v215 * (casadi_real)1191.0669975186104;
  const casadi_real v249 = v231 * (casadi_real)1191.0669975186104;
  const casadi_real v251 = v241 * (casadi_real)0.3722084367245657;
  const casadi_real v252 = v243 * (casadi_real)0.3722084367245657;
  const casadi_real v254 = v246 * (casadi_real)1.1910669975186103;
  const casadi_real v255 = v249 - v248;
  const casadi_real v256 = v255 - v254;
  const casadi_real v257 = v252 + v256;
  const casadi_real v258 = v257 - v251;
  const casadi_real v259 = v245 * v258;
  const casadi_real v260 = v1 * v132;
  const casadi_real v261 = v38 * (casadi_real)2.0;
  const casadi_real v262 = v260 + v261;
  const casadi_real v263 = v237 * v262;
  const casadi_real v264 = (casadi_real)0.5 * v227;
  const casadi_real v265 = v258 + v264;
  const casadi_real v266 = v227 * v265;
  const casadi_real v267 = v1 * v201;
  const casadi_real v268 = v42 * (casadi_real)2.0;
  const casadi_real v269 = v267 + v268;
  const casadi_real v270 = v227 * v242;
  const casadi_real v271 = v222 * v236;
  const casadi_real v272 = v236 * v271;
  const casadi_real v273 = v240 * v258;
  const casadi_real v275 = v272 * (casadi_real)0.25;
  const casadi_real v276 = v273 + v275;
  const casadi_real v277 = v212 * v276;
  const casadi_real v278 = v227 * v237;
  const casadi_real v279 = v212 * v265;
  const casadi_real v280 = (casadi_real)0.5 * v278;
  const casadi_real v281 = v279 + v280;
  const casadi_real v282 = v240 * v281;
  const casadi_real v283 = v238 * v271;
  const casadi_real v284 = v245 * v262;
  const casadi_real v285 = (casadi_real)1000.0 * v236;
  const casadi_real v286 = (casadi_real)1000.0 * v269;
  const casadi_real v287 = (casadi_real)0.625 * v270;
  const casadi_real v288 = (casadi_real)0.625 * v277;
  const casadi_real v289 = (casadi_real)0.625 * v282;
  const casadi_real v291 = v283 * (casadi_real)0.15625;
  const casadi_real v292 = v286 - v284;
  const casadi_real v293 = v292 - v285;
  const casadi_real v294 = v287 + v293;
  const casadi_real v295 = v294 - v291;
  const casadi_real v296 = v288 + v295;
  const casadi_real v297 = v296 - v289;
  const casadi_real v298 = (casadi_real)2.3821339950372207 * v297;
  const casadi_real v299 = v262 + v298;
  const casadi_real v300 = v212 * v299;
  const casadi_real v302 = v266 * (casadi_real)4.0;
  const casadi_real v303 = v263 + v302;
  const casadi_real v304 = v300 + v303;
  const casadi_real v305 = v240 * v304;
  const casadi_real v306 = v271 * v281;
  const casadi_real v307 = v222 * v258;
  const casadi_real v308 = v236 * v242;
  const casadi_real v309 = (casadi_real)0.25 * v308;
  const casadi_real v310 = v307 - v309;
  const casadi_real v311 = v238 * v310;
  const casadi_real v312 = v242 * v262;
  const casadi_real v313 = v227 * v276;
  const casadi_real v314 = v236 * v310;
  const casadi_real v315 = v258 * v271;
  const casadi_real v316 = v240 * v297;
  const casadi_real v318 = v314 * (casadi_real)0.05208333333333333;
  const casadi_real v319 = (casadi_real)0.10416666666666666 * v315;
  const casadi_real v321 = v316 * (casadi_real)0.12406947890818856;
  const casadi_real v322 = v318 + v319;
  const casadi_real v323 = v321 + v322;
  const casadi_real v324 = v212 * v323;
  const casadi_real v325 = in2[9];
  const casadi_real v326 = in2[1];
  const casadi_real v327 = (casadi_real)2.0 * v326;
  const casadi_real v328 = v327 - v215;
  const casadi_real v329 = v96 * v328;
  const casadi_real v330 = in2[3];
  const casadi_real v331 = (casadi_real)2.0 * v330;
  const casadi_real v332 = v331 - v236;
  const casadi_real v333 = v100 * v332;
  const casadi_real v334 = in2[5];
  const casadi_real v335 = v334 - v258;
  const casadi_real v336 = v104 * v335;
  const casadi_real v337 = in2[7];
  const casadi_real v338 = (casadi_real)1.1910669975186103 * v297;
  const casadi_real v339 = v337 - v338;
  const casadi_real v340 = v108 * v339;
  const casadi_real v341 = in2[8];
  const casadi_real v342 = in2[0];
  const casadi_real v343 = v1 * v4;
  const casadi_real v344 = (casadi_real)0.5 * v343;
  const casadi_real v345 = v342 - v0;
  const casadi_real v346 = v345 - v344;
  const casadi_real v347 = v113 * v346;
  const casadi_real v348 = in2[2];
  const casadi_real v349 = (casadi_real)2.0 * v348;
  const casadi_real v350 = v349 - v212;
  const casadi_real v351 = v117 * v350;
  const casadi_real v352 = in2[4];
  const casadi_real v353 = (casadi_real)2.0 * v352;
  const casadi_real v354 = v353 - v227;
  const casadi_real v355 = v121 * v354;
  const casadi_real v356 = in2[6];
  const casadi_real v357 = (casadi_real)2.0 * v356;
  const casadi_real v358 = v357 - v262;
  const casadi_real v359 = v125 * v358;
  const casadi_real v360 = (casadi_real)2.0 * v341;
  const casadi_real v361 = (casadi_real)2.0 * v347;
  const casadi_real v362 = v355 + v360;
  const casadi_real v363 = v361 + v362;
  const casadi_real v364 = v359 + v363;
  const casadi_real v365 = v351 + v364;
  const casadi_real v366 = v245 * v365;
  const casadi_real v368 = v305 * (casadi_real)0.00015625;
  const casadi_real v370 = v306 * (casadi_real)0.0003125;
  const casadi_real v371 = v311 * (casadi_real)0.00015625;
  const casadi_real v373 = v312 * (casadi_real)0.00046875;
  const casadi_real v375 = v313 * (casadi_real)0.0009375;
  const casadi_real v377 = v324 * (casadi_real)0.003;
  const casadi_real v378 = (casadi_real)0.0004197916666666667 * v325;
  const casadi_real v380 = v329 * (casadi_real)0.00020989583333333334;
  const casadi_real v381 = v333 * (casadi_real)0.00020989583333333334;
  const casadi_real v382 = (casadi_real)0.0004197916666666667 * v336;
  const casadi_real v383 = (casadi_real)0.0004197916666666667 * v340;
  const casadi_real v385 = v366 * (casadi_real)0.0005;
  const casadi_real v386 = v378 + v380;
  const casadi_real v387 = v386 - v373;
  const casadi_real v388 = v381 + v387;
  const casadi_real v389 = v258 + v388;
  const casadi_real v390 = v385 + v389;
  const casadi_real v391 = v382 + v390;
  const casadi_real v392 = v371 - v375;
  const casadi_real v393 = v370 + v391;
  const casadi_real v394 = v392 + v393;
  const casadi_real v395 = v383 + v394;
  const casadi_real v396 = v395 - v377;
  const casadi_real v397 = v368 + v396;
  const casadi_real v398 = (casadi_real)2.0 * v259;
  const casadi_real v399 = v228 + v398;
  const casadi_real v400 = v397 + v399;
  const casadi_real v401 = (casadi_real)1.0 / v225;
  const casadi_real v402 = v400 * v401;
  const casadi_real v403 = v245 / v225;
  const casadi_real v404 = (casadi_real)0.5 / v225;
  const casadi_real v405 = v403 * v404;
  const casadi_real v406 = v225 * v405;
  const casadi_real v407 = v403 * v403;
  const casadi_real v408 = v225 * v407;
  const casadi_real v409 = (casadi_real)0.4197916666666667 - v408;
  const casadi_real v410 = v406 / v409;
  const casadi_real v411 = v400 * v404;
  const casadi_real v412 = v400 * v403;
  const casadi_real v413 = (casadi_real)1000.0 * v215;
  const casadi_real v414 = (casadi_real)1000.0 * v231;
  const casadi_real v416 = v241 * (casadi_real)0.3125;
  const casadi_real v417 = v243 * (casadi_real)0.3125;
  const casadi_real v418 = v413 - v414;
  const casadi_real v419 = v418 - v417;
  const casadi_real v420 = v416 + v419;
  const casadi_real v421 = v412 + v420;
  const casadi_real v422 = v410 * v421;
  const casadi_real v423 = v404 * v404;
  const casadi_real v424 = v225 * v423;
  const casadi_real v425 = v410 * v410;
  const casadi_real v426 = v409 * v425;
  const casadi_real v427 = v264 + v397;
  const casadi_real v428 = v427 - v411;
  const casadi_real v429 = v428 - v422;
  const casadi_real v430 = (casadi_real)0.5 - v424;
  const casadi_real v431 = v430 - v426;
  const casadi_real v432 = (casadi_real)1.0 / v431;
  const casadi_real v433 = v429 * v432;
  const casadi_real v434 = v410 * v433;
  const casadi_real v435 = (casadi_real)1.0 / v409;
  const casadi_real v436 = v421 * v435;
  const casadi_real v437 = v434 - v436;
  const casadi_real v438 = v403 * v437;
  const casadi_real v439 = v404 * v433;
  const casadi_real v440 = v402 - v439;
  const casadi_real v441 = v440 - v438;
  const casadi_real v442 = v1 * v441;
  const casadi_real v443 = v4 * (casadi_real)4.0;
  const casadi_real v444 = v442 + v443;
  const casadi_real v445 = v1 * v236;
  const casadi_real v446 = v5 * (casadi_real)4.0;
  const casadi_real v447 = v445 + v446;
  const casadi_real v448 = (casadi_real)0.25 * v445;
  const casadi_real v449 = arm2r_rk4_fast_sin_small(v448);
  const casadi_real v450 = arm2r_rk4_fast_cosm1_small(v448);
  const casadi_real v451 = v6 * v450;
  const casadi_real v452 = v14 * v449;
  const casadi_real v453 = v6 + v451;
  const casadi_real v454 = v453 - v452;
  const casadi_real v455 = v1 * v262;
  const casadi_real v456 = (casadi_real)1.25 * v454;
  const casadi_real v457 = (casadi_real)3.6343750000000004 + v456;
  const casadi_real v458 = v7 * (casadi_real)4.0;
  const casadi_real v459 = v455 + v458;
  const casadi_real v460 = v457 * v459;
  const casadi_real v461 = v1 * v269;
  const casadi_real v462 = v13 * (casadi_real)4.0;
  const casadi_real v463 = v461 + v462;
  const casadi_real v464 = v14 * v450;
  const casadi_real v465 = v6 * v449;
  const casadi_real v466 = v1 * v437;
  const casadi_real v467 = v15 * (casadi_real)4.0;
  const casadi_real v468 = v466 + v467;
  const casadi_real v469 = v444 + v468;
  const casadi_real v470 = v444 * v469;
  const casadi_real v471 = v14 + v464;
  const casadi_real v472 = v465 + v471;
  const casadi_real v473 = v470 * v472;
  const casadi_real v474 = v468 * v472;
  const casadi_real v475 = v444 * v474;
  const casadi_real v476 = (casadi_real)0.625 * v454;
  const casadi_real v477 = (casadi_real)0.4197916666666667 + v476;
  const casadi_real v478 = v459 * v477;
  const casadi_real v480 = v447 * (casadi_real)595.5334987593052;
  const casadi_real v481 = v463 * (casadi_real)595.5334987593052;
  const casadi_real v483 = v473 * (casadi_real)0.09305210918114143;
  const casadi_real v484 = v475 * (casadi_real)0.09305210918114143;
  const casadi_real v486 = v478 * (casadi_real)0.5955334987593052;
  const casadi_real v487 = v481 - v480;
  const casadi_real v488 = v487 - v486;
  const casadi_real v489 = v484 + v488;
  const casadi_real v490 = v489 - v483;
  const casadi_real v491 = v477 * v490;
  const casadi_real v492 = v1 * v365;
  const casadi_real v493 = v38 * (casadi_real)4.0;
  const casadi_real v494 = v492 + v493;
  const casadi_real v495 = v469 * v494;
  const casadi_real v496 = (casadi_real)0.25 * v459;
  const casadi_real v497 = v490 + v496;
  const casadi_real v498 = v459 * v497;
  const casadi_real v499 = v1 * v433;
  const casadi_real v500 = v42 * (casadi_real)4.0;
  const casadi_real v501 = v499 + v500;
  const casadi_real v502 = v459 * v474;
  const casadi_real v503 = v454 * v468;
  const casadi_real v504 = v468 * v503;
  const casadi_real v505 = v472 * v490;
  const casadi_real v507 = v504 * (casadi_real)0.0625;
  const casadi_real v508 = v505 + v507;
  const casadi_real v509 = v444 * v508;
  const casadi_real v510 = v459 * v469;
  const casadi_real v511 = v444 * v497;
  const casadi_real v512 = (casadi_real)0.25 * v510;
  const casadi_real v513 = v511 + v512;
  const casadi_real v514 = v472 * v513;
  const casadi_real v515 = v470 * v503;
  const casadi_real v516 = v477 * v494;
  const casadi_real v517 = (casadi_real)1000.0 * v468;
  const casadi_real v518 = (casadi_real)1000.0 * v501;
  const casadi_real v519 = (casadi_real)0.3125 * v502;
  const casadi_real v520 = (casadi_real)0.625 * v509;
  const casadi_real v521 = (casadi_real)0.625 * v514;
  const casadi_real v523 = v515 * (casadi_real)0.0390625;
  const casadi_real v524 = v518 - v516;
  const casadi_real v525 = v524 - v517;
  const casadi_real v526 = v519 + v525;
  const casadi_real v527 = v526 - v523;
  const casadi_real v528 = v520 + v527;
  const casadi_real v529 = v528 - v521;
  const casadi_real v530 = (casadi_real)2.3821339950372207 * v529;
  const casadi_real v531 = v494 + v530;
  const casadi_real v532 = v444 * v531;
  const casadi_real v534 = v498 * (casadi_real)8.0;
  const casadi_real v535 = v495 + v534;
  const casadi_real v536 = v532 + v535;
  const casadi_real v537 = v472 * v536;
  const casadi_real v538 = v503 * v513;
  const casadi_real v539 = v454 * v490;
  const casadi_real v540 = v468 * v474;
  const casadi_real v541 = (casadi_real)0.0625 * v540;
  const casadi_real v542 = v539 - v541;
  const casadi_real v543 = v470 * v542;
  const casadi_real v544 = v474 * v494;
  const casadi_real v545 = v459 * v508;
  const casadi_real v546 = v468 * v542;
  const casadi_real v547 = v490 * v503;
  const casadi_real v548 = v472 * v529;
  const casadi_real v550 = v546 * (casadi_real)0.026041666666666664;
  const casadi_real v551 = (casadi_real)0.05208333333333333 * v547;
  const casadi_real v553 = v548 * (casadi_real)0.06203473945409428;
  const casadi_real v554 = v550 + v551;
  const casadi_real v555 = v553 + v554;
  const casadi_real v556 = v444 * v555;
  const casadi_real v557 = (casadi_real)4.0 * v326;
  const casadi_real v558 = v557 - v447;
  const casadi_real v559 = v96 * v558;
  const casadi_real v560 = (casadi_real)4.0 * v330;
  const casadi_real v561 = v560 - v468;
  const casadi_real v562 = v100 * v561;
  const casadi_real v563 = v334 - v490;
  const casadi_real v564 = v104 * v563;
  const casadi_real v565 = (casadi_real)0.5955334987593052 * v529;
  const casadi_real v566 = v337 - v565;
  const casadi_real v567 = v108 * v566;
  const casadi_real v568 = v1 * v212;
  const casadi_real v569 = (casadi_real)0.25 * v568;
  const casadi_real v570 = v345 - v569;
  const casadi_real v571 = v113 * v570;
  const casadi_real v572 = (casadi_real)4.0 * v348;
  const casadi_real v573 = v572 - v444;
  const casadi_real v574 = v117 * v573;
  const casadi_real v575 = (casadi_real)4.0 * v352;
  const casadi_real v576 = v575 - v459;
  const casadi_real v577 = v121 * v576;
  const casadi_real v578 = (casadi_real)4.0 * v356;
  const casadi_real v579 = v578 - v494;
  const casadi_real v580 = v125 * v579;
  const casadi_real v581 = (casadi_real)4.0 * v341;
  const casadi_real v582 = (casadi_real)4.0 * v571;
  const casadi_real v583 = v577 + v581;
  const casadi_real v584 = v582 + v583;
  const casadi_real v585 = v580 + v584;
  const casadi_real v586 = v574 + v585;
  const casadi_real v587 = v477 * v586;
  const casadi_real v589 = v537 * (casadi_real)3.90625e-05;
  const casadi_real v591 = v538 * (casadi_real)7.8125e-05;
  const casadi_real v592 = v543 * (casadi_real)3.90625e-05;
  const casadi_real v594 = v544 * (casadi_real)0.0001171875;
  const casadi_real v595 = (casadi_real)0.00046875 * v545;
  const casadi_real v597 = v556 * (casadi_real)0.0015;
  const casadi_real v599 = v559 * (casadi_real)0.00010494791666666667;
  const casadi_real v600 = v562 * (casadi_real)0.00010494791666666667;
  const casadi_real v601 = (casadi_real)0.0004197916666666667 * v564;
  const casadi_real v602 = (casadi_real)0.0004197916666666667 * v567;
  const casadi_real v604 = v587 * (casadi_real)0.00025;
  const casadi_real v605 = v378 + v599;
  const casadi_real v606 = v605 - v594;
  const casadi_real v607 = v600 + v606;
  const casadi_real v608 = v490 + v607;
  const casadi_real v609 = v604 + v608;
  const casadi_real v610 = v601 + v609;
  const casadi_real v611 = v592 - v595;
  const casadi_real v612 = v591 + v610;
  const casadi_real v613 = v611 + v612;
  const casadi_real v614 = v602 + v613;
  const casadi_real v615 = v614 - v597;
  const casadi_real v616 = v589 + v615;
  const casadi_real v617 = (casadi_real)0.5 * v460;
  const casadi_real v618 = (casadi_real)2.0 * v491;
  const casadi_real v619 = v617 + v618;
  const casadi_real v620 = v616 + v619;
  const casadi_real v621 = (casadi_real)1.0 / v457;
  const casadi_real v622 = v620 * v621;
  const casadi_real v623 = v477 / v457;
  const casadi_real v624 = (casadi_real)0.5 / v457;
  const casadi_real v625 = v623 * v624;
  const casadi_real v626 = v457 * v625;
  const casadi_real v627 = v623 * v623;
  const casadi_real v628 = v457 * v627;
  const casadi_real v629 = (casadi_real)0.4197916666666667 - v628;
  const casadi_real v630 = v626 / v629;
  const casadi_real v631 = v620 * v624;
  const casadi_real v632 = v620 * v623;
  const casadi_real v634 = v447 * (casadi_real)500.0;
  const casadi_real v635 = v463 * (casadi_real)500.0;
  const casadi_real v637 = v473 * (casadi_real)0.078125;
  const casadi_real v638 = v475 * (casadi_real)0.078125;
  const casadi_real v639 = v634 - v635;
  const casadi_real v640 = v639 - v638;
  const casadi_real v641 = v637 + v640;
  const casadi_real v642 = v632 + v641;
  const casadi_real v643 = v630 * v642;
  const casadi_real v644 = v624 * v624;
  const casadi_real v645 = v457 * v644;
  const casadi_real v646 = v630 * v630;
  const casadi_real v647 = v629 * v646;
  const casadi_real v648 = v496 + v616;
  const casadi_real v649 = v648 - v631;
  const casadi_real v650 = v649 - v643;
  const casadi_real v651 = (casadi_real)0.5 - v645;
  const casadi_real v652 = v651 - v647;
  const casadi_real v653 = (casadi_real)1.0 / v652;
  const casadi_real v654 = v650 * v653;
  const casadi_real v655 = v630 * v654;
  const casadi_real v656 = (casadi_real)1.0 / v629;
  const casadi_real v657 = v642 * v656;
  const casadi_real v658 = v655 - v657;
  const casadi_real v659 = v623 * v658;
  const casadi_real v660 = v624 * v654;
  const casadi_real v661 = v622 - v660;
  const casadi_real v662 = v661 - v659;
  const casadi_real v663 = v1 * v662;
  const casadi_real v664 = v211 + v663;
  const casadi_real v665 = (casadi_real)2.0 * v212;
  const casadi_real v666 = v211 + v665;
  const casadi_real v667 = v444 + v666;
  const casadi_real v668 = v664 + v667;
  const casadi_real v669 = v3 * v668;
  const casadi_real v670 = v0 * (casadi_real)2.0;
  const casadi_real v671 = v669 + v670;
  const casadi_real v672 = (casadi_real)0.5 * v671;
  const casadi_real v673 = v1 * v658;
  const casadi_real v674 = v235 + v673;
  const casadi_real v675 = (casadi_real)2.0 * v236;
  const casadi_real v676 = v235 + v675;
  const casadi_real v677 = v468 + v676;
  const casadi_real v678 = v674 + v677;
  const casadi_real v679 = v3 * v678;
  const casadi_real v680 = v214 + v679;
  const casadi_real v681 = (casadi_real)0.5 * v680;
  const casadi_real v682 = v1 * v654;
  const casadi_real v683 = v268 + v682;
  const casadi_real v684 = (casadi_real)2.0 * v269;
  const casadi_real v685 = v268 + v684;
  const casadi_real v686 = v501 + v685;
  const casadi_real v687 = v683 + v686;
  const casadi_real v688 = v3 * v687;
  const casadi_real v689 = v230 + v688;
  const casadi_real v690 = (casadi_real)0.5 * v689;
  const casadi_real v691 = v1 * v468;
  const casadi_real v692 = v446 + v691;
  const casadi_real v693 = (casadi_real)0.25 * v691;
  const casadi_real v694 = arm2r_rk4_fast_sin_small(v693);
  const casadi_real v695 = arm2r_rk4_fast_cosm1_small(v693);
  const casadi_real v696 = v6 * v695;
  const casadi_real v697 = v14 * v694;
  const casadi_real v698 = v6 + v696;
  const casadi_real v699 = v698 - v697;
  const casadi_real v700 = v1 * v494;
  const casadi_real v701 = (casadi_real)1.25 * v699;
  const casadi_real v702 = (casadi_real)3.6343750000000004 + v701;
  const casadi_real v703 = v458 + v700;
  const casadi_real v704 = v702 * v703;
  const casadi_real v705 = v1 * v501;
  const casadi_real v706 = v462 + v705;
  const casadi_real v707 = v14 * v695;
  const casadi_real v708 = v6 * v694;
  const casadi_real v709 = v664 + v674;
  const casadi_real v710 = v664 * v709;
  const casadi_real v711 = v14 + v707;
  const casadi_real v712 = v708 + v711;
  const casadi_real v713 = v710 * v712;
  const casadi_real v714 = v674 * v712;
  const casadi_real v715 = v664 * v714;
  const casadi_real v716 = (casadi_real)0.625 * v699;
  const casadi_real v717 = (casadi_real)0.4197916666666667 + v716;
  const casadi_real v718 = v703 * v717;
  const casadi_real v719 = (casadi_real)595.5334987593052 * v692;
  const casadi_real v720 = (casadi_real)595.5334987593052 * v706;
  const casadi_real v721 = (casadi_real)0.3722084367245657 * v713;
  const casadi_real v722 = (casadi_real)0.3722084367245657 * v715;
  const casadi_real v723 = (casadi_real)0.5955334987593052 * v718;
  const casadi_real v724 = v720 - v719;
  const casadi_real v725 = v724 - v723;
  const casadi_real v726 = v722 + v725;
  const casadi_real v727 = v726 - v721;
  const casadi_real v728 = v717 * v727;
  const casadi_real v729 = v1 * v586;
  const casadi_real v730 = v493 + v729;
  const casadi_real v731 = v709 * v730;
  const casadi_real v732 = (casadi_real)0.25 * v703;
  const casadi_real v733 = v727 + v732;
  const casadi_real v734 = v703 * v733;
  const casadi_real v735 = v703 * v714;
  const casadi_real v736 = v674 * v699;
  const casadi_real v737 = v674 * v736;
  const casadi_real v738 = v712 * v727;
  const casadi_real v739 = (casadi_real)0.25 * v737;
  const casadi_real v740 = v738 + v739;
  const casadi_real v741 = v664 * v740;
  const casadi_real v742 = v703 * v709;
  const casadi_real v743 = v664 * v733;
  const casadi_real v744 = (casadi_real)0.25 * v742;
  const casadi_real v745 = v743 + v744;
  const casadi_real v746 = v712 * v745;
  const casadi_real v747 = v710 * v736;
  const casadi_real v748 = v717 * v730;
  const casadi_real v750 = v674 * (casadi_real)2000.0;
  const casadi_real v751 = v683 * (casadi_real)2000.0;
  const casadi_real v752 = (casadi_real)0.625 * v735;
  const casadi_real v753 = (casadi_real)1.25 * v741;
  const casadi_real v754 = (casadi_real)1.25 * v746;
  const casadi_real v755 = (casadi_real)0.3125 * v747;
  const casadi_real v756 = v751 - v748;
  const casadi_real v757 = v756 - v750;
  const casadi_real v758 = v752 + v757;
  const casadi_real v759 = v758 - v755;
  const casadi_real v760 = v753 + v759;
  const casadi_real v761 = v760 - v754;
  const casadi_real v762 = (casadi_real)2.3821339950372207 * v761;
  const casadi_real v763 = v730 + v762;
  const casadi_real v764 = v664 * v763;
  const casadi_real v765 = (casadi_real)4.0 * v734;
  const casadi_real v766 = v731 + v765;
  const casadi_real v767 = v764 + v766;
  const casadi_real v768 = v712 * v767;
  const casadi_real v769 = v736 * v745;
  const casadi_real v770 = v699 * v727;
  const casadi_real v771 = v674 * v714;
  const casadi_real v772 = (casadi_real)0.25 * v771;
  const casadi_real v773 = v770 - v772;
  const casadi_real v774 = v710 * v773;
  const casadi_real v775 = v714 * v730;
  const casadi_real v776 = v703 * v740;
  const casadi_real v777 = v674 * v773;
  const casadi_real v778 = v727 * v736;
  const casadi_real v779 = v712 * v761;
  const casadi_real v780 = (casadi_real)0.05208333333333333 * v777;
  const casadi_real v781 = (casadi_real)0.10416666666666666 * v778;
  const casadi_real v782 = (casadi_real)0.06203473945409428 * v779;
  const casadi_real v783 = v780 + v781;
  const casadi_real v784 = v782 + v783;
  const casadi_real v785 = v664 * v784;
  const casadi_real v786 = in3[9];
  const casadi_real v787 = in3[1];
  const casadi_real v788 = (casadi_real)4.0 * v787;
  const casadi_real v789 = v788 - v692;
  const casadi_real v790 = v96 * v789;
  const casadi_real v791 = in3[3];
  const casadi_real v792 = (casadi_real)2.0 * v791;
  const casadi_real v793 = v792 - v674;
  const casadi_real v794 = v100 * v793;
  const casadi_real v795 = in3[5];
  const casadi_real v796 = v795 - v727;
  const casadi_real v797 = v104 * v796;
  const casadi_real v798 = in3[7];
  const casadi_real v799 = (casadi_real)0.5955334987593052 * v761;
  const casadi_real v800 = v798 - v799;
  const casadi_real v801 = v108 * v800;
  const casadi_real v802 = in3[8];
  const casadi_real v803 = in3[0];
  const casadi_real v804 = v1 * v444;
  const casadi_real v805 = (casadi_real)0.25 * v804;
  const casadi_real v806 = v803 - v0;
  const casadi_real v807 = v806 - v805;
  const casadi_real v808 = v113 * v807;
  const casadi_real v809 = in3[2];
  const casadi_real v810 = (casadi_real)2.0 * v809;
  const casadi_real v811 = v810 - v664;
  const casadi_real v812 = v117 * v811;
  const casadi_real v813 = in3[4];
  const casadi_real v814 = (casadi_real)4.0 * v813;
  const casadi_real v815 = v814 - v703;
  const casadi_real v816 = v121 * v815;
  const casadi_real v817 = in3[6];
  const casadi_real v818 = (casadi_real)4.0 * v817;
  const casadi_real v819 = v818 - v730;
  const casadi_real v820 = v125 * v819;
  const casadi_real v821 = (casadi_real)4.0 * v802;
  const casadi_real v822 = (casadi_real)4.0 * v808;
  const casadi_real v823 = (casadi_real)2.0 * v812;
  const casadi_real v824 = v816 + v821;
  const casadi_real v825 = v822 + v824;
  const casadi_real v826 = v820 + v825;
  const casadi_real v827 = v823 + v826;
  const casadi_real v828 = v717 * v827;
  const casadi_real v829 = (casadi_real)7.8125e-05 * v768;
  const casadi_real v830 = (casadi_real)0.0003125 * v769;
  const casadi_real v831 = (casadi_real)0.00015625 * v774;
  const casadi_real v833 = v775 * (casadi_real)0.000234375;
  const casadi_real v834 = (casadi_real)0.00046875 * v776;
  const casadi_real v835 = (casadi_real)0.003 * v785;
  const casadi_real v836 = (casadi_real)0.0004197916666666667 * v786;
  const casadi_real v837 = (casadi_real)0.00010494791666666667 * v790;
  const casadi_real v838 = (casadi_real)0.00020989583333333334 * v794;
  const casadi_real v839 = (casadi_real)0.0004197916666666667 * v797;
  const casadi_real v840 = (casadi_real)0.0004197916666666667 * v801;
  const casadi_real v841 = (casadi_real)0.00025 * v828;
  const casadi_real v842 = v836 + v837;
  const casadi_real v843 = v842 - v833;
  const casadi_real v844 = v838 + v843;
  const casadi_real v845 = v727 + v844;
  const casadi_real v846 = v841 + v845;
  const casadi_real v847 = v839 + v846;
  const casadi_real v848 = v831 - v834;
  const casadi_real v849 = v830 + v847;
  const casadi_real v850 = v848 + v849;
  const casadi_real v851 = v840 + v850;
  const casadi_real v852 = v851 - v835;
  const casadi_real v853 = v829 + v852;
  const casadi_real v854 = (casadi_real)0.5 * v704;
  const casadi_real v855 = (casadi_real)2.0 * v728;
  const casadi_real v856 = v854 + v855;
  const casadi_real v857 = v853 + v856;
  const casadi_real v858 = (casadi_real)1.0 / v702;
  const casadi_real v859 = v857 * v858;
  const casadi_real v860 = v717 / v702;
  const casadi_real v861 = (casadi_real)0.5 / v702;
  const casadi_real v862 = v860 * v861;
  const casadi_real v863 = v702 * v862;
  const casadi_real v864 = v860 * v860;
  const casadi_real v865 = v702 * v864;
  const casadi_real v866 = (casadi_real)0.4197916666666667 - v865;
  const casadi_real v867 = v863 / v866;
  const casadi_real v868 = v857 * v861;
  const casadi_real v869 = v857 * v860;
  const casadi_real v870 = (casadi_real)500.0 * v692;
  const casadi_real v871 = (casadi_real)500.0 * v706;
  const casadi_real v872 = (casadi_real)0.3125 * v713;
  const casadi_real v873 = (casadi_real)0.3125 * v715;
  const casadi_real v874 = v870 - v871;
  const casadi_real v875 = v874 - v873;
  const casadi_real v876 = v872 + v875;
  const casadi_real v877 = v869 + v876;
  const casadi_real v878 = v867 * v877;
  const casadi_real v879 = v861 * v861;
  const casadi_real v880 = v702 * v879;
  const casadi_real v881 = v867 * v867;
  const casadi_real v882 = v866 * v881;
  const casadi_real v883 = v732 + v853;
  const casadi_real v884 = v883 - v868;
  const casadi_real v885 = v884 - v878;
  const casadi_real v886 = (casadi_real)0.5 - v880;
  const casadi_real v887 = v886 - v882;
  const casadi_real v888 = (casadi_real)1.0 / v887;
  const casadi_real v889 = v885 * v888;
  const casadi_real v890 = v867 * v889;
  const casadi_real v891 = (casadi_real)1.0 / v866;
  const casadi_real v892 = v877 * v891;
  const casadi_real v893 = v890 - v892;
  const casadi_real v894 = v860 * v893;
  const casadi_real v895 = v861 * v889;
  const casadi_real v896 = (casadi_real)2.0 * v209;
  const casadi_real v897 = (casadi_real)2.0 * v441;
  const casadi_real v898 = (casadi_real)2.0 * v662;
  const casadi_real v899 = v896 + v897;
  const casadi_real v900 = v898 + v899;
  const casadi_real v901 = v859 + v900;
  const casadi_real v902 = v901 - v895;
  const casadi_real v903 = v902 - v894;
  const casadi_real v904 = v3 * v903;
  const casadi_real v905 = v211 + v904;
  const casadi_real v906 = (casadi_real)0.5 * v905;
  const casadi_real v907 = (casadi_real)0.5 * v893;
  const casadi_real v908 = v205 + v437;
  const casadi_real v909 = v658 + v908;
  const casadi_real v910 = v907 + v909;
  const casadi_real v911 = v3 * v910;
  const casadi_real v912 = v15 + v911;
  const casadi_real v913 = (casadi_real)0.5 * v889;
  const casadi_real v914 = v201 + v433;
  const casadi_real v915 = v654 + v914;
  const casadi_real v916 = v913 + v915;
  const casadi_real v917 = v3 * v916;
  const casadi_real v918 = v42 + v917;
  const casadi_real v919 = (casadi_real)0.5 * v494;
  const casadi_real v920 = (casadi_real)0.25 * v730;
  const casadi_real v921 = v38 + v262;
  const casadi_real v922 = v919 + v921;
  const casadi_real v923 = v920 + v922;
  const casadi_real v924 = v3 * v923;
  const casadi_real v925 = v7 + v924;
  const casadi_real v926 = (casadi_real)0.5 * v586;
  const casadi_real v927 = (casadi_real)0.25 * v827;
  const casadi_real v928 = v132 + v365;
  const casadi_real v929 = v926 + v928;
  const casadi_real v930 = v927 + v929;
  const casadi_real v931 = v3 * v930;
  const casadi_real v932 = v38 + v931;
  const casadi_real v933 = v16 * v19;
  const casadi_real v934 = (casadi_real)0.625 * v933;
  const casadi_real v935 = v185 + v934;
  const casadi_real v936 = v167 - v935;
  const casadi_real v937 = v21 * (casadi_real)2000.0;
  const casadi_real v938 = v180 + v937;
  const casadi_real v939 = (casadi_real)0.5 * v938;
  out0[0] = v672;
  out0[1] = v681;
  out0[2] = v690;
  out0[3] = v906;
  out0[4] = v912;
  out0[5] = v918;
  out0[6] = v925;
  out0[7] = v932;
  out1[0] = v936;
  out1[1] = v939;
}

CASADI_SYMBOL_EXPORT void arm2r_reference_jet(int n_pieces, int degree,
    const casadi_real* knots, const casadi_real* table, casadi_real t, casadi_real* ref) {
  arm2r_desired_jet(n_pieces, degree, knots, table, t, ref);
}

static int arm2r_check_state(const casadi_real* X, const casadi_real* bounds, int* fault) {
  /* x * 0 is 0 for finite x and NaN for NaN or inf: one sum (a balanced tree, no long
     dependency chain) tests the whole state */
  const casadi_real probe = (((X[0] * 0 + X[1] * 0) + (X[2] * 0 + X[3] * 0)) + ((X[4] * 0 + X[5] * 0) + (X[6] * 0 + X[7] * 0)));
  int j;
  if (probe != 0 || probe != probe) {
    for (j = 0; j < ARM2R_NS; ++j) {
      if (X[j] * 0 != 0 || X[j] != X[j]) { fault[0] = 1; fault[1] = j; return 1; }
    }
  }
  if (bounds) {
    for (j = 0; j < ARM2R_NS; ++j) {
      if (X[j] > bounds[j] || -X[j] > bounds[j]) { fault[0] = 2; fault[1] = j; return 1; }
    }
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_rollout_ws(const casadi_real* X0, int n_pieces, int degree,
    const casadi_real* knots, const casadi_real* table, const casadi_real* gains,
    casadi_real t0, casadi_real h, int n_steps, const casadi_real* bounds,
    casadi_real* X_out, casadi_real* tau_out, int* fault, casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[ARM2R_STEP_SZ_ARG];
  casadi_real* res[ARM2R_STEP_SZ_RES];
  casadi_real* ref0 = w + ARM2R_STEP_SZ_W;
  casadi_real* refh = ref0 + ARM2R_NREF;
  casadi_real* ref1 = refh + ARM2R_NREF;
  casadi_real* tau_last = ref1 + ARM2R_NREF;
  casadi_real* xi_dot = tau_last + ARM2R_N;
  casadi_real* hp = xi_dot + ARM2R_NXI;

  casadi_real* swap;
  int j, k;
  fault[0] = 0;
  fault[1] = -1;
  for (j = 0; j < ARM2R_NS; ++j) X_out[j] = X0[j];
  if (n_pieces < 1 || degree < ARM2R_L) { fault[0] = 3; return 0; /* FAULT_REFERENCE */ }
  if (arm2r_check_state(X_out, bounds, fault)) return 0;
  *hp = h;
  arm2r_desired_jet(n_pieces, degree, knots, table, t0, ref1);
  for (k = 0; k < n_steps; ++k) {
    casadi_real t = t0 + (casadi_real)k * h;
    casadi_real* X = X_out + (long)k * ARM2R_NS;
    swap = ref0; ref0 = ref1; ref1 = swap; /* the jet at t is last step's jet at t + h */
    arm2r_desired_jet(n_pieces, degree, knots, table, t + h / 2, refh);
    arm2r_desired_jet(n_pieces, degree, knots, table, t + h, ref1);
    arm2r_rk4_fast(X, ref0, refh, ref1, gains, hp, X + ARM2R_NS, tau_out + (long)k * ARM2R_N);
    if (arm2r_check_state(X + ARM2R_NS, bounds, fault)) return k;
  }
  arm2r_desired_jet(n_pieces, degree, knots, table, t0 + (casadi_real)n_steps * h, ref1);
  arg[0] = X_out + (long)n_steps * ARM2R_NS;
  arg[1] = arg[0] + ARM2R_NX;
  arg[2] = ref1;
  arg[3] = gains;
  res[0] = tau_out + (long)n_steps * ARM2R_N;
  res[1] = xi_dot;
  if (arm2r_controller(arg, res, iw, w, 0)) { fault[0] = 1; return n_steps; }
  return n_steps;
}

static casadi_int arm2r_static_iw[ARM2R_ROLLOUT_SZ_IW];
static casadi_real arm2r_static_w[ARM2R_ROLLOUT_SZ_W];

CASADI_SYMBOL_EXPORT int arm2r_rollout(const casadi_real* X0, int n_pieces, int degree,
    const casadi_real* knots, const casadi_real* table, const casadi_real* gains,
    casadi_real t0, casadi_real h, int n_steps, const casadi_real* bounds,
    casadi_real* X_out, casadi_real* tau_out, int* fault) {
  return arm2r_rollout_ws(X0, n_pieces, degree, knots, table, gains, t0, h, n_steps, bounds,
                          X_out, tau_out, fault, arm2r_static_iw, arm2r_static_w);
}

/* ===================== mixedctl: arm2r sampled-data loop ===================== */
#include <stdint.h>
#define ARM2R_NKINDS 6
/* arg and res arrays large enough for every function the loop calls */
#define ARM2R_SAMPLED_SZ_ARG 7
#define ARM2R_SAMPLED_SZ_RES 4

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

typedef struct { uint64_t s; double spare; int has; } arm2r_stream;

static uint64_t arm2r_mix(uint64_t* s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/* Box-Muller: both values of a pair, the cosine's first */
static double arm2r_gauss(arm2r_stream* g) {
  double u1, u2, r;
  if (g->has) { g->has = 0; return g->spare; }
  u1 = ((double)(arm2r_mix(&g->s) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  u2 = ((double)(arm2r_mix(&g->s) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  r = sqrt(-2.0 * log(u1));
  g->spare = r * sin(6.283185307179586 * u2);
  g->has = 1;
  return r * cos(6.283185307179586 * u2);
}

static casadi_real arm2r_sense(casadi_real v, casadi_real res, casadi_real sd, arm2r_stream* g) {
  casadi_real y = res > 0 ? (casadi_real)floor(v / res + (casadi_real)0.5) * res : v;
  return sd > 0 ? y + sd * (casadi_real)arm2r_gauss(g) : y;
}

static void arm2r_plant_rk4(casadi_real* x, const casadi_real* tau, const casadi_real* prm,
    casadi_real h, casadi_int* iw, casadi_real* w) {
  casadi_real k1[6], k2[6], k3[6], k4[6], xs[6];
  const casadi_real* arg[ARM2R_SAMPLED_SZ_ARG];
  casadi_real* res[ARM2R_SAMPLED_SZ_RES];
  int j;
  arg[1] = tau;
  arg[2] = prm;
  arg[0] = x; res[0] = k1; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < 6; ++j) xs[j] = x[j] + h / 2 * k1[j];
  arg[0] = xs; res[0] = k2; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < 6; ++j) xs[j] = x[j] + h / 2 * k2[j];
  res[0] = k3; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < 6; ++j) xs[j] = x[j] + h * k3[j];
  res[0] = k4; arm2r_x_dot_p(arg, res, iw, w, 0);
  for (j = 0; j < 6; ++j) x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}

/* One controller period of the compensator (control/discrete.py). */
static void arm2r_xi_step(int kind, casadi_real* xi, const casadi_real* xi_dot, casadi_real T,
    int exact, casadi_real* tmp) {
  int c, j, m;
  for (c = arm2r_kind_chains[kind]; c < arm2r_kind_chains[kind + 1]; ++c) {
    int s = arm2r_chain_first[c], len = arm2r_chain_len[c];
    casadi_real top = xi_dot[s + len - 1];
    for (j = 0; j < len; ++j) {
      casadi_real acc = 0, power = 1;
      if (!exact) { tmp[j] = xi[s + j] + T * xi_dot[s + j]; continue; }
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
CASADI_SYMBOL_EXPORT void arm2r_xi_update(casadi_real* xi, const casadi_real* xi_dot,
    casadi_real T, int exact) {
  casadi_real tmp[2];
  arm2r_xi_step(0, xi, xi_dot, T, exact, tmp);
}

CASADI_SYMBOL_EXPORT void arm2r_estimator_step(casadi_real* x_hat, const casadi_real* y,
    const casadi_real* tau, const casadi_real* L, const casadi_real* p_est, casadi_real T,
    int n_sub, casadi_int* iw, casadi_real* w) {
  casadi_real innov[3];
  int i, j, sub;
  for (sub = 0; sub < n_sub; ++sub) arm2r_plant_rk4(x_hat, tau, p_est, T / n_sub, iw, w);
  for (j = 0; j < 3; ++j) innov[j] = y[j] - x_hat[j];
  for (i = 0; i < 6; ++i) {
    casadi_real acc = 0;
    for (j = 0; j < 3; ++j) acc += L[i * 3 + j] * innov[j];
    x_hat[i] += acc;
  }
}

CASADI_SYMBOL_EXPORT int arm2r_sampled_ws(int kind, const casadi_real* x0,
    const casadi_real* xi0, const casadi_real* prm, const casadi_real* sc,
    unsigned long long seed, int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, const casadi_real* gains, casadi_real t0, int n_periods,
    casadi_real* x_out, casadi_real* tau_out, int* fault, casadi_int* iw, casadi_real* w) {
  casadi_real y[6], ref[ARM2R_NREF], xi[2], xi_dot[2], tmp[2];
  casadi_real tau_c[2], tau_prev[2], tau_a[2];
  casadi_real vel[3] = {0}, prev[3] = {0}; /* set before use: for -O3's warning */
  casadi_real tau_j[1], x_hat[6];
  casadi_real big_x[8], big_x_dot[8];
  const casadi_real* res_q = sc + 15;
  const casadi_real* res_th = res_q + 2;
  const casadi_real* lim = res_th + 1;
  const casadi_real* tau_off = lim + 2;
  const casadi_real* gain = tau_off + 1;
  const casadi_real* p_est = gain + 18;
  const int estimate = sc[14] != 0;
  const casadi_real T = sc[0], alpha = sc[4], tau_alpha = sc[13];
  const int n_sub = (int)sc[1], exact = sc[2] != 0, delay = sc[3] != 0, link_src = (int)sc[10];
  const casadi_real* arg[ARM2R_SAMPLED_SZ_ARG];
  casadi_real* res[ARM2R_SAMPLED_SZ_RES];
  arm2r_stream s;
  int j, k, sub;
  s.s = (uint64_t)seed;
  s.spare = 0;
  s.has = 0;
  fault[0] = 0;
  fault[1] = -1;
  if (kind < 0 || kind >= ARM2R_NKINDS || n_sub < 1 || !(T > 0) || link_src < 0 || link_src > 2) {
    fault[0] = 5;
    return 0;
  }
  if (n_pieces < 1 || degree < ARM2R_L) { fault[0] = 3; return 0; }
  for (j = 0; j < 6; ++j) x_out[j] = x0[j];
  for (j = 0; j < 2; ++j) xi[j] = 0;
  for (j = 0; j < 2; ++j) tau_prev[j] = 0; /* read only from k = 1 on; gcc -O3 cannot see it */
  for (j = 0; j < 1; ++j) tau_j[j] = 0; /* the same (the torque sensors' filter) */
  for (j = 0; j < 6; ++j) x_hat[j] = 0;
  for (j = 0; j < 2; ++j) tau_a[j] = 0; /* the estimator reads the last period's */
  for (j = arm2r_kind_chains[kind]; j < arm2r_kind_chains[kind + 1]; ++j) {
    int e;
    for (e = 0; e < arm2r_chain_len[j]; ++e)
      xi[arm2r_chain_first[j] + e] = xi0[arm2r_chain_first[j] + e];
  }
  for (k = 0; k < n_periods; ++k) {
    casadi_real* x = x_out + (long)k * 6;
    casadi_real t = t0 + (casadi_real)k * T;
    for (j = 0; j < 2; ++j)
      if (!link_src || !arm2r_is_elastic[j]) y[j] = arm2r_sense(x[j], res_q[j], sc[5], &s);
    for (j = 0; j < 1; ++j) y[2 + j] = arm2r_sense(x[2 + j], res_th[j], sc[6], &s);
    for (j = 0; j < 1 && link_src; ++j) { /* the elastic joints' link positions */
      int i = arm2r_link_of[j];
      if (link_src == 1) {
        casadi_real k_p = arm2r_stiffness[j] * prm[i * 7 + 3];
        casadi_real raw = arm2r_sense(k_p * (x[2 + j] - x[i]) + tau_off[j], sc[11], sc[12], &s);
        tau_j[j] = (k == 0 || !(tau_alpha > 0)) ? raw : tau_j[j] + tau_alpha * (raw - tau_j[j]);
        y[i] = y[2 + j] - tau_j[j] / arm2r_stiffness[j];
      } else {
        y[i] = y[2 + j];
      }
    }
    if (estimate) { /* the Kalman filter's state in place of the measured one */
      if (k == 0) {
        for (j = 0; j < 3; ++j) x_hat[j] = y[j];
        for (j = 3; j < 6; ++j) x_hat[j] = 0;
      } else {
        arm2r_estimator_step(x_hat, y, tau_a, gain, p_est, T, n_sub, iw, w);
      }
      for (j = 0; j < 6; ++j) y[j] = x_hat[j];
    }
    for (j = 0; j < 3 && !estimate; ++j) {
      casadi_real sd = j < 2 ? sc[7] : sc[8];
      if (alpha > 0) {
        if (k == 0) vel[j] = x[3 + j];
        else vel[j] += alpha * ((y[j] - prev[j]) / T - vel[j]);
        prev[j] = y[j];
        y[3 + j] = vel[j];
      } else {
        y[3 + j] = arm2r_sense(x[3 + j], 0, sd, &s);
      }
    }
    arm2r_desired_jet(n_pieces, degree, knots, table, t, ref);
    arg[0] = y;
    arg[1] = xi;
    if (sc[9] != 0 && arm2r_kind_pred[kind]) {
      /* the torque of the middle of its hold: state and reference (delay + 1/2) T ahead,
         predicted with the controller's own closed loop */
      casadi_real ahead = ((casadi_real)delay + (casadi_real)0.5) * T;
      for (j = 0; j < 6; ++j) big_x[j] = y[j];
      for (j = 0; j < 2; ++j) big_x[6 + j] = xi[j];
      for (j = 0; j < 8; ++j) big_x_dot[j] = 0;
      arg[0] = big_x;
      arg[1] = ref;
      arg[2] = gains;
      res[0] = big_x_dot;
      res[1] = tau_c;
      if (arm2r_kind_pred[kind](arg, res, iw, w, 0)) { fault[0] = 1; return k; }
      for (j = 0; j < 8; ++j) big_x[j] += ahead * big_x_dot[j];
      arm2r_desired_jet(n_pieces, degree, knots, table, t + ahead, ref);
      arg[0] = big_x;
      arg[1] = big_x + 6;
    }
    arg[2] = ref;
    arg[3] = gains;
    res[0] = tau_c;
    res[1] = xi_dot;
    if (arm2r_kind_fn[kind](arg, res, iw, w, 0)) { fault[0] = 1; return k; }
    if (arm2r_kind_windup[kind]) /* conditional integration: a saturated joint's integral holds */
      for (j = 0; j < 2; ++j)
        if (tau_c[j] > lim[j] || tau_c[j] < -lim[j]) xi_dot[j] = 0;
    arm2r_xi_step(kind, xi, xi_dot, T, exact, tmp);
    for (j = 0; j < 2; ++j) {
      casadi_real u = (delay && k > 0) ? tau_prev[j] : tau_c[j];
      tau_prev[j] = tau_c[j];
      tau_a[j] = u > lim[j] ? lim[j] : (u < -lim[j] ? -lim[j] : u);
      tau_out[(long)k * 2 + j] = tau_a[j];
    }
    for (j = 0; j < 6; ++j) x[6 + j] = x[j];
    for (sub = 0; sub < n_sub; ++sub)
      arm2r_plant_rk4(x + 6, tau_a, prm, T / n_sub, iw, w);
    for (j = 0; j < 6; ++j) {
      if (x[6 + j] * 0 != 0 || x[6 + j] != x[6 + j]) {
        fault[0] = 1; fault[1] = j; return k;
      }
    }
  }
  return n_periods;
}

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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[0]? arg[0][1] : 0;
  a03=mixedctl_cos(a02);
  a01=(a01*a03);
  a00=(a00+a01);
  a01=arg[1]? arg[1][0] : 0;
  a00=(a00*a01);
  a04=4.1979166666666667e-01;
  a05=6.2500000000000000e-01;
  a06=(a05*a03);
  a06=(a04+a06);
  a07=2.3821339950372207e+00;
  a08=1000.;
  a09=arg[0]? arg[0][2] : 0;
  a09=(a09-a02);
  a09=(a08*a09);
  a10=mixedctl_sin(a02);
  a11=5.;
  a12=2.5000000000000000e-01;
  a13=arg[0]? arg[0][3] : 0;
  a14=arg[0]? arg[0][4] : 0;
  a15=(a13+a14);
  a15=(a12*a15);
  a16=5.0000000000000000e-01;
  a17=(a16*a13);
  a18=(a15*a17);
  a18=(a11*a18);
  a19=(a10*a18);
  a20=(a14*a10);
  a05=(a05*a20);
  a21=(a05*a13);
  a19=(a19-a21);
  a19=(a09-a19);
  a21=(a06*a01);
  a19=(a19-a21);
  a19=(a07*a19);
  a21=(a06*a19);
  a00=(a00+a21);
  a21=1.0000000000000000e-03;
  a22=arg[1]? arg[1][1] : 0;
  a23=(a12*a22);
  a23=(a15*a23);
  a24=(a01+a19);
  a24=(a12*a24);
  a25=(a16*a01);
  a26=(a24*a25);
  a23=(a23+a26);
  a26=(a16*a22);
  a27=1.1910669975186103e+00;
  a28=arg[0]? arg[0][5] : 0;
  a28=(a28-a14);
  a08=(a08*a28);
  a28=(a05*a01);
  a29=3.1250000000000000e-01;
  a30=(a14*a03);
  a31=(a14*a30);
  a32=(a19*a10);
  a31=(a31+a32);
  a29=(a29*a31);
  a31=(a29*a13);
  a28=(a28+a31);
  a28=(-a28);
  a28=(2*a28);
  a31=(a15*a25);
  a24=(a24*a17);
  a31=(a31+a24);
  a31=(a11*a31);
  a24=(a10*a31);
  a32=(a30*a18);
  a24=(a24+a32);
  a28=(a28+a24);
  a08=(a08-a28);
  a28=(a06*a22);
  a08=(a08-a28);
  a27=(a27*a08);
  a28=(a26+a27);
  a28=(a12*a28);
  a28=(a28*a17);
  a23=(a23+a28);
  a23=(a11*a23);
  a23=(a10*a23);
  a31=(a30*a31);
  a23=(a23+a31);
  a03=(a19*a03);
  a20=(a14*a20);
  a03=(a03-a20);
  a03=(a16*a03);
  a18=(a03*a18);
  a23=(a23+a18);
  a18=3.;
  a05=(a05*a26);
  a29=(a29*a01);
  a05=(a05+a29);
  a29=2.0833333333333331e-01;
  a03=(a14*a03);
  a30=(a19*a30);
  a03=(a03+a30);
  a27=(a27*a10);
  a03=(a03+a27);
  a29=(a29*a03);
  a29=(a29*a13);
  a05=(a05+a29);
  a18=(a18*a05);
  a23=(a23-a18);
  a23=(2*a23);
  a18=arg[2]? arg[2][9] : 0;
  a05=arg[3]? arg[3][1] : 0;
  a29=arg[2]? arg[2][1] : 0;
  a29=(a29-a02);
  a05=(a05*a29);
  a29=arg[3]? arg[3][3] : 0;
  a02=arg[2]? arg[2][3] : 0;
  a02=(a02-a14);
  a29=(a29*a02);
  a05=(a05+a29);
  a29=arg[3]? arg[3][5] : 0;
  a02=arg[2]? arg[2][5] : 0;
  a02=(a02-a19);
  a29=(a29*a02);
  a05=(a05+a29);
  a29=arg[3]? arg[3][7] : 0;
  a02=arg[2]? arg[2][7] : 0;
  a07=(a07*a08);
  a02=(a02-a07);
  a29=(a29*a02);
  a05=(a05+a29);
  a18=(a18+a05);
  a04=(a04*a18);
  a23=(a23+a04);
  a04=arg[2]? arg[2][8] : 0;
  a18=arg[3]? arg[3][0] : 0;
  a05=arg[2]? arg[2][0] : 0;
  a29=arg[0]? arg[0][0] : 0;
  a05=(a05-a29);
  a18=(a18*a05);
  a05=arg[3]? arg[3][2] : 0;
  a29=arg[2]? arg[2][2] : 0;
  a29=(a29-a13);
  a05=(a05*a29);
  a18=(a18+a05);
  a05=arg[3]? arg[3][4] : 0;
  a29=arg[2]? arg[2][4] : 0;
  a29=(a29-a01);
  a05=(a05*a29);
  a18=(a18+a05);
  a05=arg[3]? arg[3][6] : 0;
  a29=arg[2]? arg[2][6] : 0;
  a29=(a29-a22);
  a05=(a05*a29);
  a18=(a18+a05);
  a04=(a04+a18);
  a06=(a06*a04);
  a23=(a23+a06);
  a21=(a21*a23);
  a19=(a19+a21);
  a19=(a16*a19);
  a00=(a00+a19);
  a10=(a10*a14);
  a11=(a11*a10);
  a17=(a17*a11);
  a12=(a12*a17);
  a15=(a15*a11);
  a16=(a16*a15);
  a12=(a12+a16);
  a00=(a00-a12);
  if (res[0]!=0) res[0][0]=a00;
  a25=(a25+a19);
  a25=(a25+a09);
  if (res[0]!=0) res[0][1]=a25;
  if (res[1]!=0) res[1][0]=a22;
  if (res[1]!=0) res[1][1]=a04;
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
  casadi_real **res1=res+2, *w2=w+33, *w5=w+39, *w6=w+41;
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
  if (sz_w) *sz_w = 43;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_closed_loop_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 43*sizeof(casadi_real);
  return 0;
}

/* arm2r_rk4_step:(X[8],ref0[2x5],ref_half[2x5],ref1[2x5],gains[2x4],h)->(X_next[8],tau[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_int i;
  casadi_real **res1=res+2, *rr, *w0=w+69, w1, w2, *w5=w+77, *w6=w+85, w7, *w8=w+87, *w9=w+95;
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
  return casadi_f3(arg, res, iw, w, mem);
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
  if (sz_w) *sz_w = 103;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_rk4_step_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 13*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 103*sizeof(casadi_real);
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
  casadi_real a12, a13, a14, a15, a16, a17, a18;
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
  a07=mixedctl_sin(a00);
  a08=5.;
  a09=2.5000000000000000e-01;
  a10=(a01+a02);
  a10=(a09*a10);
  a11=5.0000000000000000e-01;
  a12=(a11*a01);
  a13=(a10*a12);
  a13=(a08*a13);
  a14=(a07*a13);
  a15=6.2500000000000000e-01;
  a16=(a02*a07);
  a16=(a15*a16);
  a17=(a16*a01);
  a14=(a14-a17);
  a06=(a06-a14);
  a14=4.1979166666666667e-01;
  a00=mixedctl_cos(a00);
  a15=(a15*a00);
  a14=(a14+a15);
  a15=(a14*a03);
  a06=(a06-a15);
  a06=(a04*a06);
  if (res[0]!=0) res[0][5]=a06;
  a15=arg[1]? arg[1][1] : 0;
  if (res[0]!=0) res[0][6]=a15;
  a17=arg[0]? arg[0][5] : 0;
  a17=(a17-a02);
  a05=(a05*a17);
  a16=(a16*a03);
  a17=3.1250000000000000e-01;
  a00=(a02*a00);
  a02=(a02*a00);
  a18=(a06*a07);
  a02=(a02+a18);
  a17=(a17*a02);
  a17=(a17*a01);
  a16=(a16+a17);
  a16=(-a16);
  a16=(2*a16);
  a11=(a11*a03);
  a10=(a10*a11);
  a03=(a03+a06);
  a09=(a09*a03);
  a09=(a09*a12);
  a10=(a10+a09);
  a08=(a08*a10);
  a07=(a07*a08);
  a00=(a00*a13);
  a07=(a07+a00);
  a16=(a16+a07);
  a05=(a05-a16);
  a14=(a14*a15);
  a05=(a05-a14);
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

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 4 /* matched */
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
  #define CASADI_PREFIX(ID) arm2r_matched_ ## ID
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
CASADI_SYMBOL_EXPORT void arm2r_matched_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int arm2r_matched_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int arm2r_matched_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {2, 4, 1};
static const casadi_int casadi_s1[3] = {6, 1, 1};
static const casadi_int casadi_s2[3] = {2, 1, 1};

/* arm2r_matched:(ref[2x4])->(x[6],xi[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0]? arg[0][0] : 0;
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[0]? arg[0][1] : 0;
  if (res[0]!=0) res[0][1]=a00;
  a01=mixedctl_sin(a00);
  a02=5.;
  a03=2.5000000000000000e-01;
  a04=arg[0]? arg[0][2] : 0;
  a05=arg[0]? arg[0][3] : 0;
  a06=(a04+a05);
  a06=(a03*a06);
  a07=5.0000000000000000e-01;
  a08=(a07*a04);
  a09=(a06*a08);
  a09=(a02*a09);
  a10=(a01*a09);
  a11=6.2500000000000000e-01;
  a12=(a05*a01);
  a12=(a11*a12);
  a13=(a12*a04);
  a10=(a10-a13);
  a13=4.1979166666666667e-01;
  a14=mixedctl_cos(a00);
  a11=(a11*a14);
  a11=(a13+a11);
  a15=arg[0]? arg[0][4] : 0;
  a16=(a11*a15);
  a17=arg[0]? arg[0][5] : 0;
  a18=(a13*a17);
  a16=(a16+a18);
  a10=(a10+a16);
  a16=1000.;
  a10=(a10/a16);
  a00=(a00+a10);
  if (res[0]!=0) res[0][2]=a00;
  if (res[0]!=0) res[0][3]=a04;
  if (res[0]!=0) res[0][4]=a05;
  a12=(a12*a15);
  a00=3.1250000000000000e-01;
  a14=(a05*a14);
  a10=(a05*a14);
  a18=(a17*a01);
  a10=(a10+a18);
  a00=(a00*a10);
  a00=(a00*a04);
  a12=(a12+a00);
  a12=(-a12);
  a12=(2*a12);
  a07=(a07*a15);
  a06=(a06*a07);
  a17=(a15+a17);
  a03=(a03*a17);
  a03=(a03*a08);
  a06=(a06+a03);
  a02=(a02*a06);
  a01=(a01*a02);
  a14=(a14*a09);
  a01=(a01+a14);
  a12=(a12+a01);
  a01=arg[0]? arg[0][6] : 0;
  a11=(a11*a01);
  a14=arg[0]? arg[0][7] : 0;
  a13=(a13*a14);
  a11=(a11+a13);
  a12=(a12+a11);
  a12=(a12/a16);
  a05=(a05+a12);
  if (res[0]!=0) res[0][5]=a05;
  if (res[1]!=0) res[1][0]=a15;
  if (res[1]!=0) res[1][1]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int arm2r_matched(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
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
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* arm2r_matched_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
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


#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* part 4 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 5 /* sampled */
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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[0]? arg[0][1] : 0;
  a03=mixedctl_cos(a02);
  a01=(a01*a03);
  a00=(a00+a01);
  a01=arg[1]? arg[1][0] : 0;
  a00=(a00*a01);
  a04=4.1979166666666667e-01;
  a05=6.2500000000000000e-01;
  a06=(a05*a03);
  a06=(a04+a06);
  a07=2.3821339950372207e+00;
  a08=1000.;
  a09=arg[0]? arg[0][2] : 0;
  a09=(a09-a02);
  a09=(a08*a09);
  a10=mixedctl_sin(a02);
  a11=5.;
  a12=2.5000000000000000e-01;
  a13=arg[0]? arg[0][3] : 0;
  a14=arg[0]? arg[0][4] : 0;
  a15=(a13+a14);
  a15=(a12*a15);
  a16=5.0000000000000000e-01;
  a17=(a16*a13);
  a18=(a15*a17);
  a18=(a11*a18);
  a19=(a10*a18);
  a20=(a14*a10);
  a05=(a05*a20);
  a21=(a05*a13);
  a19=(a19-a21);
  a19=(a09-a19);
  a21=(a06*a01);
  a19=(a19-a21);
  a19=(a07*a19);
  a21=(a06*a19);
  a00=(a00+a21);
  a21=(a10*a14);
  a21=(a11*a21);
  a22=(a17*a21);
  a22=(a12*a22);
  a21=(a15*a21);
  a21=(a16*a21);
  a22=(a22+a21);
  a00=(a00-a22);
  if (res[0]!=0) res[0][0]=a00;
  a00=1.0000000000000000e-03;
  a22=arg[1]? arg[1][1] : 0;
  a21=(a12*a22);
  a21=(a15*a21);
  a23=(a01+a19);
  a23=(a12*a23);
  a24=(a16*a01);
  a25=(a23*a24);
  a21=(a21+a25);
  a25=(a16*a22);
  a26=1.1910669975186103e+00;
  a27=arg[0]? arg[0][5] : 0;
  a27=(a27-a14);
  a08=(a08*a27);
  a27=(a05*a01);
  a28=3.1250000000000000e-01;
  a29=(a14*a03);
  a30=(a14*a29);
  a31=(a19*a10);
  a30=(a30+a31);
  a28=(a28*a30);
  a30=(a28*a13);
  a27=(a27+a30);
  a27=(-a27);
  a27=(2*a27);
  a15=(a15*a24);
  a23=(a23*a17);
  a15=(a15+a23);
  a15=(a11*a15);
  a23=(a10*a15);
  a24=(a29*a18);
  a23=(a23+a24);
  a27=(a27+a23);
  a08=(a08-a27);
  a27=(a06*a22);
  a08=(a08-a27);
  a26=(a26*a08);
  a27=(a25+a26);
  a12=(a12*a27);
  a12=(a12*a17);
  a21=(a21+a12);
  a11=(a11*a21);
  a11=(a10*a11);
  a15=(a29*a15);
  a11=(a11+a15);
  a03=(a19*a03);
  a20=(a14*a20);
  a03=(a03-a20);
  a03=(a16*a03);
  a18=(a03*a18);
  a11=(a11+a18);
  a18=3.;
  a05=(a05*a25);
  a28=(a28*a01);
  a05=(a05+a28);
  a28=2.0833333333333331e-01;
  a03=(a14*a03);
  a29=(a19*a29);
  a03=(a03+a29);
  a26=(a26*a10);
  a03=(a03+a26);
  a28=(a28*a03);
  a28=(a28*a13);
  a05=(a05+a28);
  a18=(a18*a05);
  a11=(a11-a18);
  a11=(2*a11);
  a18=arg[2]? arg[2][9] : 0;
  a05=arg[3]? arg[3][1] : 0;
  a28=arg[2]? arg[2][1] : 0;
  a28=(a28-a02);
  a05=(a05*a28);
  a28=arg[3]? arg[3][3] : 0;
  a02=arg[2]? arg[2][3] : 0;
  a02=(a02-a14);
  a28=(a28*a02);
  a05=(a05+a28);
  a28=arg[3]? arg[3][5] : 0;
  a02=arg[2]? arg[2][5] : 0;
  a02=(a02-a19);
  a28=(a28*a02);
  a05=(a05+a28);
  a28=arg[3]? arg[3][7] : 0;
  a02=arg[2]? arg[2][7] : 0;
  a07=(a07*a08);
  a02=(a02-a07);
  a28=(a28*a02);
  a05=(a05+a28);
  a18=(a18+a05);
  a04=(a04*a18);
  a11=(a11+a04);
  a04=arg[2]? arg[2][8] : 0;
  a18=arg[3]? arg[3][0] : 0;
  a05=arg[2]? arg[2][0] : 0;
  a28=arg[0]? arg[0][0] : 0;
  a05=(a05-a28);
  a18=(a18*a05);
  a05=arg[3]? arg[3][2] : 0;
  a28=arg[2]? arg[2][2] : 0;
  a28=(a28-a13);
  a05=(a05*a28);
  a18=(a18+a05);
  a05=arg[3]? arg[3][4] : 0;
  a28=arg[2]? arg[2][4] : 0;
  a28=(a28-a01);
  a05=(a05*a28);
  a18=(a18+a05);
  a05=arg[3]? arg[3][6] : 0;
  a28=arg[2]? arg[2][6] : 0;
  a28=(a28-a22);
  a05=(a05*a28);
  a18=(a18+a05);
  a04=(a04+a18);
  a06=(a06*a04);
  a11=(a11+a06);
  a00=(a00*a11);
  a19=(a19+a00);
  a16=(a16*a19);
  a16=(a16+a09);
  if (res[0]!=0) res[0][1]=a16;
  if (res[1]!=0) res[1][0]=a22;
  if (res[1]!=0) res[1][1]=a04;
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
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=3.6343750000000004e+00;
  a01=1.2500000000000000e+00;
  a02=arg[2]? arg[2][1] : 0;
  a03=mixedctl_cos(a02);
  a01=(a01*a03);
  a00=(a00+a01);
  a01=arg[2]? arg[2][4] : 0;
  a00=(a00*a01);
  a04=4.1979166666666667e-01;
  a05=6.2500000000000000e-01;
  a06=(a05*a03);
  a06=(a04+a06);
  a07=arg[2]? arg[2][5] : 0;
  a08=(a06*a07);
  a00=(a00+a08);
  a08=5.0000000000000000e-01;
  a09=1.0000000000000000e-03;
  a10=mixedctl_sin(a02);
  a11=5.;
  a12=2.5000000000000000e-01;
  a13=arg[2]? arg[2][2] : 0;
  a14=arg[2]? arg[2][3] : 0;
  a15=(a13+a14);
  a15=(a12*a15);
  a16=arg[2]? arg[2][6] : 0;
  a17=(a12*a16);
  a17=(a15*a17);
  a18=(a01+a07);
  a18=(a12*a18);
  a19=(a08*a01);
  a20=(a18*a19);
  a17=(a17+a20);
  a20=(a08*a16);
  a21=arg[2]? arg[2][7] : 0;
  a22=(a08*a21);
  a23=(a20+a22);
  a23=(a12*a23);
  a24=(a08*a13);
  a23=(a23*a24);
  a17=(a17+a23);
  a17=(a11*a17);
  a17=(a10*a17);
  a23=(a14*a03);
  a25=(a15*a19);
  a18=(a18*a24);
  a25=(a25+a18);
  a25=(a11*a25);
  a18=(a23*a25);
  a17=(a17+a18);
  a03=(a07*a03);
  a18=(a14*a10);
  a26=(a14*a18);
  a03=(a03-a26);
  a03=(a08*a03);
  a26=(a15*a24);
  a26=(a11*a26);
  a27=(a03*a26);
  a17=(a17+a27);
  a27=3.;
  a05=(a05*a18);
  a20=(a05*a20);
  a18=3.1250000000000000e-01;
  a28=(a14*a23);
  a29=(a07*a10);
  a28=(a28+a29);
  a18=(a18*a28);
  a28=(a18*a01);
  a20=(a20+a28);
  a28=2.0833333333333331e-01;
  a03=(a14*a03);
  a29=(a07*a23);
  a03=(a03+a29);
  a22=(a22*a10);
  a03=(a03+a22);
  a28=(a28*a03);
  a28=(a28*a13);
  a20=(a20+a28);
  a27=(a27*a20);
  a17=(a17-a27);
  a17=(2*a17);
  a27=arg[2]? arg[2][9] : 0;
  a27=(a04*a27);
  a17=(a17+a27);
  a27=arg[2]? arg[2][8] : 0;
  a27=(a06*a27);
  a17=(a17+a27);
  a09=(a09*a17);
  a09=(a07+a09);
  a09=(a08*a09);
  a00=(a00+a09);
  a17=(a10*a14);
  a11=(a11*a17);
  a24=(a24*a11);
  a12=(a12*a24);
  a15=(a15*a11);
  a08=(a08*a15);
  a12=(a12+a08);
  a00=(a00-a12);
  a12=arg[3]? arg[3][0] : 0;
  a08=arg[2]? arg[2][0] : 0;
  a15=arg[0]? arg[0][0] : 0;
  a08=(a08-a15);
  a12=(a12*a08);
  a00=(a00+a12);
  a12=arg[3]? arg[3][4] : 0;
  a15=arg[0]? arg[0][3] : 0;
  a15=(a13-a15);
  a12=(a12*a15);
  a00=(a00+a12);
  a12=arg[3]? arg[3][8] : 0;
  a15=arg[1]? arg[1][0] : 0;
  a12=(a12*a15);
  a00=(a00+a12);
  if (res[0]!=0) res[0][0]=a00;
  a19=(a19+a09);
  a09=(a10*a26);
  a00=(a05*a13);
  a09=(a09-a00);
  a00=(a06*a01);
  a07=(a04*a07);
  a00=(a00+a07);
  a09=(a09+a00);
  a19=(a19+a09);
  a00=arg[3]? arg[3][1] : 0;
  a07=arg[0]? arg[0][1] : 0;
  a07=(a02-a07);
  a00=(a00*a07);
  a19=(a19+a00);
  a00=arg[3]? arg[3][5] : 0;
  a12=arg[0]? arg[0][4] : 0;
  a12=(a14-a12);
  a00=(a00*a12);
  a19=(a19+a00);
  a00=arg[3]? arg[3][9] : 0;
  a12=arg[1]? arg[1][1] : 0;
  a00=(a00*a12);
  a19=(a19+a00);
  a00=arg[3]? arg[3][3] : 0;
  a12=1000.;
  a09=(a09/a12);
  a02=(a02+a09);
  a09=arg[0]? arg[0][2] : 0;
  a02=(a02-a09);
  a00=(a00*a02);
  a02=arg[3]? arg[3][7] : 0;
  a05=(a05*a01);
  a18=(a18*a13);
  a05=(a05+a18);
  a05=(-a05);
  a05=(2*a05);
  a10=(a10*a25);
  a23=(a23*a26);
  a10=(a10+a23);
  a05=(a05+a10);
  a06=(a06*a16);
  a04=(a04*a21);
  a06=(a06+a04);
  a05=(a05+a06);
  a05=(a05/a12);
  a14=(a14+a05);
  a05=arg[0]? arg[0][5] : 0;
  a14=(a14-a05);
  a02=(a02*a14);
  a00=(a00+a02);
  a19=(a19+a00);
  if (res[0]!=0) res[0][1]=a19;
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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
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
  a04=(a04*a06);
  a03=(a03+a04);
  a04=arg[0]? arg[0][6] : 0;
  a07=(a03*a04);
  a08=4.1979166666666667e-01;
  a09=6.2500000000000000e-01;
  a10=(a09*a06);
  a10=(a08+a10);
  a11=2.3821339950372207e+00;
  a12=1000.;
  a13=arg[0]? arg[0][2] : 0;
  a14=(a13-a05);
  a14=(a12*a14);
  a15=mixedctl_sin(a05);
  a16=5.;
  a17=2.5000000000000000e-01;
  a18=(a00+a01);
  a18=(a17*a18);
  a19=5.0000000000000000e-01;
  a20=(a19*a00);
  a21=(a18*a20);
  a21=(a16*a21);
  a22=(a15*a21);
  a23=(a01*a15);
  a09=(a09*a23);
  a24=(a09*a00);
  a24=(a22-a24);
  a24=(a14-a24);
  a25=(a10*a04);
  a24=(a24-a25);
  a24=(a11*a24);
  a25=(a10*a24);
  a07=(a07+a25);
  a25=(a07/a03);
  a26=(a10/a03);
  a27=(a15*a01);
  a27=(a16*a27);
  a28=(a20*a27);
  a28=(a17*a28);
  a22=(a22-a28);
  a13=(a05-a13);
  a13=(a12*a13);
  a22=(a22+a13);
  a13=(a26*a07);
  a22=(a22+a13);
  a13=casadi_sq(a26);
  a13=(a13*a03);
  a13=(a08-a13);
  a22=(a22/a13);
  a26=(a26*a22);
  a25=(a25+a26);
  if (res[0]!=0) res[0][3]=a25;
  a22=(-a22);
  if (res[0]!=0) res[0][4]=a22;
  a22=1.0000000000000000e-03;
  a25=arg[0]? arg[0][7] : 0;
  a26=(a17*a25);
  a26=(a18*a26);
  a13=(a04+a24);
  a13=(a17*a13);
  a03=(a19*a04);
  a29=(a13*a03);
  a26=(a26+a29);
  a29=(a19*a25);
  a30=1.1910669975186103e+00;
  a02=(a02-a01);
  a12=(a12*a02);
  a02=(a09*a04);
  a31=3.1250000000000000e-01;
  a32=(a01*a06);
  a33=(a01*a32);
  a34=(a24*a15);
  a33=(a33+a34);
  a31=(a31*a33);
  a33=(a31*a00);
  a02=(a02+a33);
  a02=(-a02);
  a02=(2*a02);
  a03=(a18*a03);
  a13=(a13*a20);
  a03=(a03+a13);
  a03=(a16*a03);
  a13=(a15*a03);
  a33=(a32*a21);
  a13=(a13+a33);
  a02=(a02+a13);
  a12=(a12-a02);
  a02=(a10*a25);
  a12=(a12-a02);
  a30=(a30*a12);
  a02=(a29+a30);
  a17=(a17*a02);
  a17=(a17*a20);
  a26=(a26+a17);
  a16=(a16*a26);
  a16=(a15*a16);
  a03=(a32*a03);
  a16=(a16+a03);
  a06=(a24*a06);
  a23=(a01*a23);
  a06=(a06-a23);
  a06=(a19*a06);
  a21=(a06*a21);
  a16=(a16+a21);
  a21=3.;
  a09=(a09*a29);
  a31=(a31*a04);
  a09=(a09+a31);
  a31=2.0833333333333331e-01;
  a06=(a01*a06);
  a32=(a24*a32);
  a06=(a06+a32);
  a30=(a30*a15);
  a06=(a06+a30);
  a31=(a31*a06);
  a31=(a31*a00);
  a09=(a09+a31);
  a21=(a21*a09);
  a16=(a16-a21);
  a16=(2*a16);
  a21=arg[1]? arg[1][9] : 0;
  a09=arg[2]? arg[2][1] : 0;
  a31=arg[1]? arg[1][1] : 0;
  a31=(a31-a05);
  a09=(a09*a31);
  a31=arg[2]? arg[2][3] : 0;
  a05=arg[1]? arg[1][3] : 0;
  a05=(a05-a01);
  a31=(a31*a05);
  a09=(a09+a31);
  a31=arg[2]? arg[2][5] : 0;
  a05=arg[1]? arg[1][5] : 0;
  a05=(a05-a24);
  a31=(a31*a05);
  a09=(a09+a31);
  a31=arg[2]? arg[2][7] : 0;
  a05=arg[1]? arg[1][7] : 0;
  a11=(a11*a12);
  a05=(a05-a11);
  a31=(a31*a05);
  a09=(a09+a31);
  a21=(a21+a09);
  a08=(a08*a21);
  a16=(a16+a08);
  a08=arg[1]? arg[1][8] : 0;
  a21=arg[2]? arg[2][0] : 0;
  a09=arg[1]? arg[1][0] : 0;
  a31=arg[0]? arg[0][0] : 0;
  a09=(a09-a31);
  a21=(a21*a09);
  a09=arg[2]? arg[2][2] : 0;
  a31=arg[1]? arg[1][2] : 0;
  a31=(a31-a00);
  a09=(a09*a31);
  a21=(a21+a09);
  a09=arg[2]? arg[2][4] : 0;
  a31=arg[1]? arg[1][4] : 0;
  a31=(a31-a04);
  a09=(a09*a31);
  a21=(a21+a09);
  a09=arg[2]? arg[2][6] : 0;
  a31=arg[1]? arg[1][6] : 0;
  a31=(a31-a25);
  a09=(a09*a31);
  a21=(a21+a09);
  a08=(a08+a21);
  a10=(a10*a08);
  a16=(a16+a10);
  a22=(a22*a16);
  a24=(a24+a22);
  if (res[0]!=0) res[0][5]=a24;
  if (res[0]!=0) res[0][6]=a25;
  if (res[0]!=0) res[0][7]=a08;
  a18=(a18*a27);
  a18=(a19*a18);
  a28=(a28+a18);
  a07=(a07-a28);
  if (res[1]!=0) res[1][0]=a07;
  a19=(a19*a24);
  a19=(a19+a14);
  if (res[1]!=0) res[1][1]=a19;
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
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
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
  a15=mixedctl_sin(a05);
  a16=5.;
  a17=2.5000000000000000e-01;
  a18=arg[1]? arg[1][2] : 0;
  a19=arg[1]? arg[1][3] : 0;
  a20=(a18+a19);
  a20=(a17*a20);
  a21=arg[1]? arg[1][6] : 0;
  a22=(a17*a21);
  a22=(a20*a22);
  a23=(a08+a12);
  a23=(a17*a23);
  a24=(a13*a08);
  a25=(a23*a24);
  a22=(a22+a25);
  a25=(a13*a21);
  a26=arg[1]? arg[1][7] : 0;
  a27=(a13*a26);
  a28=(a25+a27);
  a28=(a17*a28);
  a29=(a13*a18);
  a28=(a28*a29);
  a22=(a22+a28);
  a22=(a16*a22);
  a22=(a15*a22);
  a28=(a19*a06);
  a30=(a20*a24);
  a23=(a23*a29);
  a30=(a30+a23);
  a30=(a16*a30);
  a23=(a28*a30);
  a22=(a22+a23);
  a06=(a12*a06);
  a23=(a19*a15);
  a31=(a19*a23);
  a06=(a06-a31);
  a06=(a13*a06);
  a31=(a20*a29);
  a31=(a16*a31);
  a32=(a06*a31);
  a22=(a22+a32);
  a32=3.;
  a23=(a10*a23);
  a25=(a23*a25);
  a33=3.1250000000000000e-01;
  a34=(a19*a28);
  a35=(a12*a15);
  a34=(a34+a35);
  a33=(a33*a34);
  a34=(a33*a08);
  a25=(a25+a34);
  a34=2.0833333333333331e-01;
  a06=(a19*a06);
  a35=(a12*a28);
  a06=(a06+a35);
  a27=(a27*a15);
  a06=(a06+a27);
  a34=(a34*a06);
  a34=(a34*a18);
  a25=(a25+a34);
  a32=(a32*a25);
  a22=(a22-a32);
  a22=(2*a22);
  a32=arg[1]? arg[1][9] : 0;
  a32=(a09*a32);
  a22=(a22+a32);
  a32=arg[1]? arg[1][8] : 0;
  a32=(a11*a32);
  a22=(a22+a32);
  a14=(a14*a22);
  a14=(a12+a14);
  a14=(a13*a14);
  a07=(a07+a14);
  a22=(a15*a19);
  a22=(a16*a22);
  a29=(a29*a22);
  a29=(a17*a29);
  a20=(a20*a22);
  a20=(a13*a20);
  a29=(a29+a20);
  a07=(a07-a29);
  a29=arg[2]? arg[2][0] : 0;
  a20=arg[1]? arg[1][0] : 0;
  a22=arg[0]? arg[0][0] : 0;
  a20=(a20-a22);
  a29=(a29*a20);
  a07=(a07+a29);
  a29=arg[2]? arg[2][4] : 0;
  a22=(a18-a00);
  a29=(a29*a22);
  a07=(a07+a29);
  a29=arg[2]? arg[2][8] : 0;
  a22=arg[0]? arg[0][6] : 0;
  a29=(a29*a22);
  a07=(a07+a29);
  a29=(a13*a00);
  a22=arg[0]? arg[0][1] : 0;
  a32=mixedctl_sin(a22);
  a25=(a32*a01);
  a25=(a16*a25);
  a34=(a29*a25);
  a34=(a17*a34);
  a00=(a00+a01);
  a17=(a17*a00);
  a25=(a17*a25);
  a25=(a13*a25);
  a25=(a34+a25);
  a25=(a07+a25);
  a00=mixedctl_cos(a22);
  a04=(a04*a00);
  a03=(a03+a04);
  a04=(a25/a03);
  a10=(a10*a00);
  a10=(a09+a10);
  a10=(a10/a03);
  a00=(a13/a03);
  a06=(a00*a10);
  a06=(a06*a03);
  a27=casadi_sq(a10);
  a27=(a27*a03);
  a27=(a09-a27);
  a06=(a06/a27);
  a24=(a24+a14);
  a14=(a15*a31);
  a35=(a23*a18);
  a14=(a14-a35);
  a35=(a11*a08);
  a12=(a09*a12);
  a35=(a35+a12);
  a14=(a14+a35);
  a24=(a24+a14);
  a35=arg[2]? arg[2][1] : 0;
  a12=(a05-a22);
  a35=(a35*a12);
  a24=(a24+a35);
  a35=arg[2]? arg[2][5] : 0;
  a01=(a19-a01);
  a35=(a35*a01);
  a24=(a24+a35);
  a35=arg[2]? arg[2][9] : 0;
  a01=arg[0]? arg[0][7] : 0;
  a35=(a35*a01);
  a24=(a24+a35);
  a35=arg[2]? arg[2][3] : 0;
  a01=1000.;
  a14=(a14/a01);
  a05=(a05+a14);
  a14=arg[0]? arg[0][2] : 0;
  a05=(a05-a14);
  a35=(a35*a05);
  a05=arg[2]? arg[2][7] : 0;
  a23=(a23*a08);
  a33=(a33*a18);
  a23=(a23+a33);
  a23=(-a23);
  a23=(2*a23);
  a15=(a15*a30);
  a28=(a28*a31);
  a15=(a15+a28);
  a23=(a23+a15);
  a11=(a11*a21);
  a09=(a09*a26);
  a11=(a11+a09);
  a23=(a23+a11);
  a23=(a23/a01);
  a19=(a19+a23);
  a19=(a19-a02);
  a05=(a05*a19);
  a35=(a35+a05);
  a24=(a24+a35);
  a35=(a14-a22);
  a35=(a01*a35);
  a35=(a24-a35);
  a05=(a00*a25);
  a35=(a35-a05);
  a17=(a17*a29);
  a16=(a16*a17);
  a32=(a32*a16);
  a32=(a32-a34);
  a22=(a22-a14);
  a01=(a01*a22);
  a32=(a32+a01);
  a25=(a10*a25);
  a32=(a32+a25);
  a25=(a06*a32);
  a35=(a35-a25);
  a25=casadi_sq(a00);
  a25=(a25*a03);
  a13=(a13-a25);
  a25=casadi_sq(a06);
  a25=(a25*a27);
  a13=(a13-a25);
  a35=(a35/a13);
  a06=(a06*a35);
  a32=(a32/a27);
  a06=(a06-a32);
  a10=(a10*a06);
  a04=(a04-a10);
  a00=(a00*a35);
  a04=(a04-a00);
  if (res[0]!=0) res[0][3]=a04;
  if (res[0]!=0) res[0][4]=a06;
  if (res[0]!=0) res[0][5]=a35;
  if (res[0]!=0) res[0][6]=a20;
  if (res[0]!=0) res[0][7]=a12;
  if (res[1]!=0) res[1][0]=a07;
  if (res[1]!=0) res[1][1]=a24;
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

#endif /* part 5 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 6 /* batch */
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
    const casadi_real v20 = in0[3 * ARM2R_LANES + l];
    const casadi_real v21 = in0[4 * ARM2R_LANES + l];
    const casadi_real v22 = v20 + v21;
    const casadi_real v23 = ((casadi_real)0.25) * v22;
    const casadi_real v25 = ((casadi_real)0.5) * v20;
    const casadi_real v26 = v23 * v25;
    const casadi_real v27 = ((casadi_real)5.0) * v26;
    const casadi_real v28 = v17 * v27;
    const casadi_real v29 = v21 * v17;
    const casadi_real v30 = ((casadi_real)0.625) * v29;
    const casadi_real v31 = v30 * v20;
    const casadi_real v32 = v28 - v31;
    const casadi_real v33 = v16 - v32;
    const casadi_real v34 = v11 * v6;
    const casadi_real v35 = v33 - v34;
    const casadi_real v36 = ((casadi_real)2.3821339950372207) * v35;
    const casadi_real v37 = v11 * v36;
    const casadi_real v38 = v7 + v37;
    const casadi_real v40 = in1[1 * ARM2R_LANES + l];
    const casadi_real v41 = ((casadi_real)0.25) * v40;
    const casadi_real v42 = v23 * v41;
    const casadi_real v43 = v6 + v36;
    const casadi_real v44 = ((casadi_real)0.25) * v43;
    const casadi_real v45 = ((casadi_real)0.5) * v6;
    const casadi_real v46 = v44 * v45;
    const casadi_real v47 = v42 + v46;
    const casadi_real v48 = ((casadi_real)0.5) * v40;
    const casadi_real v50 = in0[5 * ARM2R_LANES + l];
    const casadi_real v51 = v50 - v21;
    const casadi_real v52 = ((casadi_real)1000.0) * v51;
    const casadi_real v53 = v30 * v6;
    const casadi_real v55 = v21 * v3;
    const casadi_real v56 = v21 * v55;
    const casadi_real v57 = v36 * v17;
    const casadi_real v58 = v56 + v57;
    const casadi_real v59 = ((casadi_real)0.3125) * v58;
    const casadi_real v60 = v59 * v20;
    const casadi_real v61 = v53 + v60;
    const casadi_real v62 = -v61;
    const casadi_real v63 = 2. * v62;
    const casadi_real v64 = v23 * v45;
    const casadi_real v65 = v44 * v25;
    const casadi_real v66 = v64 + v65;
    const casadi_real v67 = ((casadi_real)5.0) * v66;
    const casadi_real v68 = v17 * v67;
    const casadi_real v69 = v55 * v27;
    const casadi_real v70 = v68 + v69;
    const casadi_real v71 = v63 + v70;
    const casadi_real v72 = v52 - v71;
    const casadi_real v73 = v11 * v40;
    const casadi_real v74 = v72 - v73;
    const casadi_real v75 = ((casadi_real)1.1910669975186103) * v74;
    const casadi_real v76 = v48 + v75;
    const casadi_real v77 = ((casadi_real)0.25) * v76;
    const casadi_real v78 = v77 * v25;
    const casadi_real v79 = v47 + v78;
    const casadi_real v80 = ((casadi_real)5.0) * v79;
    const casadi_real v81 = v17 * v80;
    const casadi_real v82 = v55 * v67;
    const casadi_real v83 = v81 + v82;
    const casadi_real v84 = v36 * v3;
    const casadi_real v85 = v21 * v29;
    const casadi_real v86 = v84 - v85;
    const casadi_real v87 = ((casadi_real)0.5) * v86;
    const casadi_real v88 = v87 * v27;
    const casadi_real v89 = v83 + v88;
    const casadi_real v91 = v30 * v48;
    const casadi_real v92 = v59 * v6;
    const casadi_real v93 = v91 + v92;
    const casadi_real v95 = v21 * v87;
    const casadi_real v96 = v36 * v55;
    const casadi_real v97 = v95 + v96;
    const casadi_real v98 = v75 * v17;
    const casadi_real v99 = v97 + v98;
    const casadi_real v100 = ((casadi_real)0.20833333333333331) * v99;
    const casadi_real v101 = v100 * v20;
    const casadi_real v102 = v93 + v101;
    const casadi_real v103 = ((casadi_real)3.0) * v102;
    const casadi_real v104 = v89 - v103;
    const casadi_real v105 = 2. * v104;
    const casadi_real v106 = in2[9];
    const casadi_real v107 = in3[1];
    const casadi_real v108 = in2[1];
    const casadi_real v109 = v108 - v2;
    const casadi_real v110 = v107 * v109;
    const casadi_real v111 = in3[3];
    const casadi_real v112 = in2[3];
    const casadi_real v113 = v112 - v21;
    const casadi_real v114 = v111 * v113;
    const casadi_real v115 = v110 + v114;
    const casadi_real v116 = in3[5];
    const casadi_real v117 = in2[5];
    const casadi_real v118 = v117 - v36;
    const casadi_real v119 = v116 * v118;
    const casadi_real v120 = v115 + v119;
    const casadi_real v121 = in3[7];
    const casadi_real v122 = in2[7];
    const casadi_real v123 = ((casadi_real)2.3821339950372207) * v74;
    const casadi_real v124 = v122 - v123;
    const casadi_real v125 = v121 * v124;
    const casadi_real v126 = v120 + v125;
    const casadi_real v127 = v106 + v126;
    const casadi_real v128 = ((casadi_real)0.4197916666666667) * v127;
    const casadi_real v129 = v105 + v128;
    const casadi_real v130 = in2[8];
    const casadi_real v131 = in3[0];
    const casadi_real v132 = in2[0];
    const casadi_real v133 = in0[0 * ARM2R_LANES + l];
    const casadi_real v134 = v132 - v133;
    const casadi_real v135 = v131 * v134;
    const casadi_real v136 = in3[2];
    const casadi_real v137 = in2[2];
    const casadi_real v138 = v137 - v20;
    const casadi_real v139 = v136 * v138;
    const casadi_real v140 = v135 + v139;
    const casadi_real v141 = in3[4];
    const casadi_real v142 = in2[4];
    const casadi_real v143 = v142 - v6;
    const casadi_real v144 = v141 * v143;
    const casadi_real v145 = v140 + v144;
    const casadi_real v146 = in3[6];
    const casadi_real v147 = in2[6];
    const casadi_real v148 = v147 - v40;
    const casadi_real v149 = v146 * v148;
    const casadi_real v150 = v145 + v149;
    const casadi_real v151 = v130 + v150;
    const casadi_real v152 = v11 * v151;
    const casadi_real v153 = v129 + v152;
    const casadi_real v154 = ((casadi_real)0.001) * v153;
    const casadi_real v155 = v36 + v154;
    const casadi_real v156 = ((casadi_real)0.5) * v155;
    const casadi_real v157 = v38 + v156;
    const casadi_real v158 = v17 * v21;
    const casadi_real v159 = ((casadi_real)5.0) * v158;
    const casadi_real v160 = v25 * v159;
    const casadi_real v161 = ((casadi_real)0.25) * v160;
    const casadi_real v162 = v23 * v159;
    const casadi_real v163 = ((casadi_real)0.5) * v162;
    const casadi_real v164 = v161 + v163;
    const casadi_real v165 = v157 - v164;
    const casadi_real v166 = v45 + v156;
    const casadi_real v167 = v166 + v16;
    out0[0 * ARM2R_LANES + l] = v165;
    out0[1 * ARM2R_LANES + l] = v167;
    out1[0 * ARM2R_LANES + l] = v40;
    out1[1 * ARM2R_LANES + l] = v151;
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
    const casadi_real v23 = v0 + v1;
    const casadi_real v24 = ((casadi_real)0.25) * v23;
    const casadi_real v26 = ((casadi_real)0.5) * v0;
    const casadi_real v27 = v24 * v26;
    const casadi_real v28 = ((casadi_real)5.0) * v27;
    const casadi_real v29 = v20 * v28;
    const casadi_real v30 = v1 * v20;
    const casadi_real v31 = ((casadi_real)0.625) * v30;
    const casadi_real v32 = v31 * v0;
    const casadi_real v33 = v29 - v32;
    const casadi_real v34 = v19 - v33;
    const casadi_real v35 = v14 * v9;
    const casadi_real v36 = v34 - v35;
    const casadi_real v37 = ((casadi_real)2.3821339950372207) * v36;
    const casadi_real v38 = v14 * v37;
    const casadi_real v39 = v10 + v38;
    const casadi_real v41 = in0[7 * ARM2R_LANES + l];
    const casadi_real v42 = ((casadi_real)0.25) * v41;
    const casadi_real v43 = v24 * v42;
    const casadi_real v44 = v9 + v37;
    const casadi_real v45 = ((casadi_real)0.25) * v44;
    const casadi_real v46 = ((casadi_real)0.5) * v9;
    const casadi_real v47 = v45 * v46;
    const casadi_real v48 = v43 + v47;
    const casadi_real v49 = ((casadi_real)0.5) * v41;
    const casadi_real v51 = v2 - v1;
    const casadi_real v52 = ((casadi_real)1000.0) * v51;
    const casadi_real v53 = v31 * v9;
    const casadi_real v55 = v1 * v6;
    const casadi_real v56 = v1 * v55;
    const casadi_real v57 = v37 * v20;
    const casadi_real v58 = v56 + v57;
    const casadi_real v59 = ((casadi_real)0.3125) * v58;
    const casadi_real v60 = v59 * v0;
    const casadi_real v61 = v53 + v60;
    const casadi_real v62 = -v61;
    const casadi_real v63 = 2. * v62;
    const casadi_real v64 = v24 * v46;
    const casadi_real v65 = v45 * v26;
    const casadi_real v66 = v64 + v65;
    const casadi_real v67 = ((casadi_real)5.0) * v66;
    const casadi_real v68 = v20 * v67;
    const casadi_real v69 = v55 * v28;
    const casadi_real v70 = v68 + v69;
    const casadi_real v71 = v63 + v70;
    const casadi_real v72 = v52 - v71;
    const casadi_real v73 = v14 * v41;
    const casadi_real v74 = v72 - v73;
    const casadi_real v75 = ((casadi_real)1.1910669975186103) * v74;
    const casadi_real v76 = v49 + v75;
    const casadi_real v77 = ((casadi_real)0.25) * v76;
    const casadi_real v78 = v77 * v26;
    const casadi_real v79 = v48 + v78;
    const casadi_real v80 = ((casadi_real)5.0) * v79;
    const casadi_real v81 = v20 * v80;
    const casadi_real v82 = v55 * v67;
    const casadi_real v83 = v81 + v82;
    const casadi_real v84 = v37 * v6;
    const casadi_real v85 = v1 * v30;
    const casadi_real v86 = v84 - v85;
    const casadi_real v87 = ((casadi_real)0.5) * v86;
    const casadi_real v88 = v87 * v28;
    const casadi_real v89 = v83 + v88;
    const casadi_real v91 = v31 * v49;
    const casadi_real v92 = v59 * v9;
    const casadi_real v93 = v91 + v92;
    const casadi_real v95 = v1 * v87;
    const casadi_real v96 = v37 * v55;
    const casadi_real v97 = v95 + v96;
    const casadi_real v98 = v75 * v20;
    const casadi_real v99 = v97 + v98;
    const casadi_real v100 = ((casadi_real)0.20833333333333331) * v99;
    const casadi_real v101 = v100 * v0;
    const casadi_real v102 = v93 + v101;
    const casadi_real v103 = ((casadi_real)3.0) * v102;
    const casadi_real v104 = v89 - v103;
    const casadi_real v105 = 2. * v104;
    const casadi_real v106 = in1[9];
    const casadi_real v107 = in2[1];
    const casadi_real v108 = in1[1];
    const casadi_real v109 = v108 - v5;
    const casadi_real v110 = v107 * v109;
    const casadi_real v111 = in2[3];
    const casadi_real v112 = in1[3];
    const casadi_real v113 = v112 - v1;
    const casadi_real v114 = v111 * v113;
    const casadi_real v115 = v110 + v114;
    const casadi_real v116 = in2[5];
    const casadi_real v117 = in1[5];
    const casadi_real v118 = v117 - v37;
    const casadi_real v119 = v116 * v118;
    const casadi_real v120 = v115 + v119;
    const casadi_real v121 = in2[7];
    const casadi_real v122 = in1[7];
    const casadi_real v123 = ((casadi_real)2.3821339950372207) * v74;
    const casadi_real v124 = v122 - v123;
    const casadi_real v125 = v121 * v124;
    const casadi_real v126 = v120 + v125;
    const casadi_real v127 = v106 + v126;
    const casadi_real v128 = ((casadi_real)0.4197916666666667) * v127;
    const casadi_real v129 = v105 + v128;
    const casadi_real v130 = in1[8];
    const casadi_real v131 = in2[0];
    const casadi_real v132 = in1[0];
    const casadi_real v133 = in0[0 * ARM2R_LANES + l];
    const casadi_real v134 = v132 - v133;
    const casadi_real v135 = v131 * v134;
    const casadi_real v136 = in2[2];
    const casadi_real v137 = in1[2];
    const casadi_real v138 = v137 - v0;
    const casadi_real v139 = v136 * v138;
    const casadi_real v140 = v135 + v139;
    const casadi_real v141 = in2[4];
    const casadi_real v142 = in1[4];
    const casadi_real v143 = v142 - v9;
    const casadi_real v144 = v141 * v143;
    const casadi_real v145 = v140 + v144;
    const casadi_real v146 = in2[6];
    const casadi_real v147 = in1[6];
    const casadi_real v148 = v147 - v41;
    const casadi_real v149 = v146 * v148;
    const casadi_real v150 = v145 + v149;
    const casadi_real v151 = v130 + v150;
    const casadi_real v152 = v14 * v151;
    const casadi_real v153 = v129 + v152;
    const casadi_real v154 = ((casadi_real)0.001) * v153;
    const casadi_real v155 = v37 + v154;
    const casadi_real v156 = ((casadi_real)0.5) * v155;
    const casadi_real v157 = v39 + v156;
    const casadi_real v158 = v20 * v1;
    const casadi_real v159 = ((casadi_real)5.0) * v158;
    const casadi_real v160 = v26 * v159;
    const casadi_real v161 = ((casadi_real)0.25) * v160;
    const casadi_real v162 = v24 * v159;
    const casadi_real v163 = ((casadi_real)0.5) * v162;
    const casadi_real v164 = v161 + v163;
    const casadi_real v165 = v157 - v164;
    const casadi_real v166 = ((casadi_real)0.5) * v0;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v167 = sin(v5);
#else
    union { double d; uint64_t i; } v167u, v167t;
    uint64_t v167n;
    double v167k;
    v167u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v167n = v167u.i;
    v167k = v167u.d - 6755399441055744.0;
    {
    const double v167a = v5 - v167k * 1.57079632673412561417e+00;
    const double v167b = v167k * 6.07710050630396597660e-11;
    const double v167x = v167a - v167b;
    const double v167y = ((v167a - v167x) - v167b) - v167k * 2.02226624879595063154e-21;
    const double v167z = v167x * v167x, v167v = v167z * v167x, v167h = 0.5 * v167z, v167w = 1.0 - v167h;
    const double v167s = v167x - ((v167z * (0.5 * v167y - v167v * (8.33333333332248946124e-03
        + v167z * (-1.98412698298579493134e-04 + v167z * (2.75573137070700676789e-06
        + v167z * (-2.50507602534068634195e-08 + v167z * 1.58969099521155010221e-10)))))
        - v167y) - v167v * -1.66666666666666324348e-01);
    const double v167c = v167w + (((1.0 - v167w) - v167h) + (v167z * v167z
        * (4.16666666666666019037e-02 + v167z * (-1.38888888888741095749e-03
        + v167z * (2.48015872894767294178e-05 + v167z * (-2.75573143513906633035e-07
        + v167z * (2.08757232129817482790e-09 + v167z * -1.13596475577881948265e-11)))))
        - v167x * v167y));
    const uint64_t v167o = (uint64_t)0 - (v167n & 1u);
    v167u.d = v167c;
    v167t.d = v167s;
    v167u.i = ((v167u.i & v167o) | (v167t.i & ~v167o)) ^ (((v167n >> 1) & 1u) << 63);
    }
    const casadi_real v167 = v167u.d;
#endif
    const casadi_real v168 = v167 * v1;
    const casadi_real v169 = ((casadi_real)5.0) * v168;
    const casadi_real v170 = v166 * v169;
    const casadi_real v171 = ((casadi_real)0.25) * v170;
    const casadi_real v172 = v0 + v1;
    const casadi_real v173 = ((casadi_real)0.25) * v172;
    const casadi_real v174 = v173 * v169;
    const casadi_real v175 = ((casadi_real)0.5) * v174;
    const casadi_real v176 = v171 + v175;
    const casadi_real v177 = v165 + v176;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v178 = cos(v5);
#else
    union { double d; uint64_t i; } v178u, v178t;
    uint64_t v178n;
    double v178k;
    v178u.d = v5 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v178n = v178u.i;
    v178k = v178u.d - 6755399441055744.0;
    {
    const double v178a = v5 - v178k * 1.57079632673412561417e+00;
    const double v178b = v178k * 6.07710050630396597660e-11;
    const double v178x = v178a - v178b;
    const double v178y = ((v178a - v178x) - v178b) - v178k * 2.02226624879595063154e-21;
    const double v178z = v178x * v178x, v178v = v178z * v178x, v178h = 0.5 * v178z, v178w = 1.0 - v178h;
    const double v178s = v178x - ((v178z * (0.5 * v178y - v178v * (8.33333333332248946124e-03
        + v178z * (-1.98412698298579493134e-04 + v178z * (2.75573137070700676789e-06
        + v178z * (-2.50507602534068634195e-08 + v178z * 1.58969099521155010221e-10)))))
        - v178y) - v178v * -1.66666666666666324348e-01);
    const double v178c = v178w + (((1.0 - v178w) - v178h) + (v178z * v178z
        * (4.16666666666666019037e-02 + v178z * (-1.38888888888741095749e-03
        + v178z * (2.48015872894767294178e-05 + v178z * (-2.75573143513906633035e-07
        + v178z * (2.08757232129817482790e-09 + v178z * -1.13596475577881948265e-11)))))
        - v178x * v178y));
    const uint64_t v178o = (uint64_t)0 - (v178n & 1u);
    v178u.d = v178s;
    v178t.d = v178c;
    v178u.i = ((v178u.i & v178o) | (v178t.i & ~v178o)) ^ ((((v178n >> 1) ^ v178n) & 1u) << 63);
    }
    const casadi_real v178 = v178u.d;
#endif
    const casadi_real v179 = ((casadi_real)1.25) * v178;
    const casadi_real v180 = ((casadi_real)3.6343750000000004) + v179;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r180 = 1. / v180;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v181 = v177 / v180;
#else
    const casadi_real v181 = v177 * r180;
#endif
    const casadi_real v182 = ((casadi_real)0.625) * v178;
    const casadi_real v183 = ((casadi_real)0.4197916666666667) + v182;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v184 = v183 / v180;
#else
    const casadi_real v184 = v183 * r180;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v185 = ((casadi_real)0.5) / v180;
#else
    const casadi_real v185 = ((casadi_real)0.5) * r180;
#endif
    const casadi_real v186 = v185 * v184;
    const casadi_real v187 = v186 * v180;
    const casadi_real v188 = v184 * v184;
    const casadi_real v189 = v188 * v180;
    const casadi_real v190 = ((casadi_real)0.4197916666666667) - v189;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r190 = 1. / v190;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v191 = v187 / v190;
#else
    const casadi_real v191 = v187 * r190;
#endif
    const casadi_real v192 = v46 + v156;
    const casadi_real v193 = v192 + v19;
    const casadi_real v194 = v17 - v5;
    const casadi_real v195 = ((casadi_real)1000.0) * v194;
    const casadi_real v196 = v193 - v195;
    const casadi_real v197 = v185 * v177;
    const casadi_real v198 = v196 - v197;
    const casadi_real v199 = v173 * v166;
    const casadi_real v200 = ((casadi_real)5.0) * v199;
    const casadi_real v201 = v167 * v200;
    const casadi_real v202 = v201 - v171;
    const casadi_real v203 = v5 - v17;
    const casadi_real v204 = ((casadi_real)1000.0) * v203;
    const casadi_real v205 = v202 + v204;
    const casadi_real v206 = v184 * v177;
    const casadi_real v207 = v205 + v206;
    const casadi_real v208 = v191 * v207;
    const casadi_real v209 = v198 - v208;
    const casadi_real v210 = v185 * v185;
    const casadi_real v211 = v210 * v180;
    const casadi_real v212 = ((casadi_real)0.5) - v211;
    const casadi_real v213 = v191 * v191;
    const casadi_real v214 = v213 * v190;
    const casadi_real v215 = v212 - v214;
    const casadi_real v216 = v209 / v215;
    const casadi_real v217 = v191 * v216;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v218 = v207 / v190;
#else
    const casadi_real v218 = v207 * r190;
#endif
    const casadi_real v219 = v217 - v218;
    const casadi_real v220 = v184 * v219;
    const casadi_real v221 = v181 - v220;
    const casadi_real v222 = v185 * v216;
    const casadi_real v223 = v221 - v222;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v223;
    out0[4 * ARM2R_LANES + l] = v219;
    out0[5 * ARM2R_LANES + l] = v216;
    out0[6 * ARM2R_LANES + l] = v41;
    out0[7 * ARM2R_LANES + l] = v151;
    out1[0 * ARM2R_LANES + l] = v165;
    out1[1 * ARM2R_LANES + l] = v193;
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
    const casadi_real v20 = in0[3 * ARM2R_LANES + l];
    const casadi_real v21 = in0[4 * ARM2R_LANES + l];
    const casadi_real v22 = v20 + v21;
    const casadi_real v23 = ((casadi_real)0.25) * v22;
    const casadi_real v25 = ((casadi_real)0.5) * v20;
    const casadi_real v26 = v23 * v25;
    const casadi_real v27 = ((casadi_real)5.0) * v26;
    const casadi_real v28 = v17 * v27;
    const casadi_real v29 = v21 * v17;
    const casadi_real v30 = ((casadi_real)0.625) * v29;
    const casadi_real v31 = v30 * v20;
    const casadi_real v32 = v28 - v31;
    const casadi_real v33 = v16 - v32;
    const casadi_real v34 = v11 * v6;
    const casadi_real v35 = v33 - v34;
    const casadi_real v36 = ((casadi_real)2.3821339950372207) * v35;
    const casadi_real v37 = v11 * v36;
    const casadi_real v38 = v7 + v37;
    const casadi_real v39 = v17 * v21;
    const casadi_real v40 = ((casadi_real)5.0) * v39;
    const casadi_real v41 = v25 * v40;
    const casadi_real v42 = ((casadi_real)0.25) * v41;
    const casadi_real v43 = v23 * v40;
    const casadi_real v44 = ((casadi_real)0.5) * v43;
    const casadi_real v45 = v42 + v44;
    const casadi_real v46 = v38 - v45;
    const casadi_real v48 = in1[1 * ARM2R_LANES + l];
    const casadi_real v49 = ((casadi_real)0.25) * v48;
    const casadi_real v50 = v23 * v49;
    const casadi_real v51 = v6 + v36;
    const casadi_real v52 = ((casadi_real)0.25) * v51;
    const casadi_real v53 = ((casadi_real)0.5) * v6;
    const casadi_real v54 = v52 * v53;
    const casadi_real v55 = v50 + v54;
    const casadi_real v56 = ((casadi_real)0.5) * v48;
    const casadi_real v58 = in0[5 * ARM2R_LANES + l];
    const casadi_real v59 = v58 - v21;
    const casadi_real v60 = ((casadi_real)1000.0) * v59;
    const casadi_real v61 = v30 * v6;
    const casadi_real v63 = v21 * v3;
    const casadi_real v64 = v21 * v63;
    const casadi_real v65 = v36 * v17;
    const casadi_real v66 = v64 + v65;
    const casadi_real v67 = ((casadi_real)0.3125) * v66;
    const casadi_real v68 = v67 * v20;
    const casadi_real v69 = v61 + v68;
    const casadi_real v70 = -v69;
    const casadi_real v71 = 2. * v70;
    const casadi_real v72 = v23 * v53;
    const casadi_real v73 = v52 * v25;
    const casadi_real v74 = v72 + v73;
    const casadi_real v75 = ((casadi_real)5.0) * v74;
    const casadi_real v76 = v17 * v75;
    const casadi_real v77 = v63 * v27;
    const casadi_real v78 = v76 + v77;
    const casadi_real v79 = v71 + v78;
    const casadi_real v80 = v60 - v79;
    const casadi_real v81 = v11 * v48;
    const casadi_real v82 = v80 - v81;
    const casadi_real v83 = ((casadi_real)1.1910669975186103) * v82;
    const casadi_real v84 = v56 + v83;
    const casadi_real v85 = ((casadi_real)0.25) * v84;
    const casadi_real v86 = v85 * v25;
    const casadi_real v87 = v55 + v86;
    const casadi_real v88 = ((casadi_real)5.0) * v87;
    const casadi_real v89 = v17 * v88;
    const casadi_real v90 = v63 * v75;
    const casadi_real v91 = v89 + v90;
    const casadi_real v92 = v36 * v3;
    const casadi_real v93 = v21 * v29;
    const casadi_real v94 = v92 - v93;
    const casadi_real v95 = ((casadi_real)0.5) * v94;
    const casadi_real v96 = v95 * v27;
    const casadi_real v97 = v91 + v96;
    const casadi_real v99 = v30 * v56;
    const casadi_real v100 = v67 * v6;
    const casadi_real v101 = v99 + v100;
    const casadi_real v103 = v21 * v95;
    const casadi_real v104 = v36 * v63;
    const casadi_real v105 = v103 + v104;
    const casadi_real v106 = v83 * v17;
    const casadi_real v107 = v105 + v106;
    const casadi_real v108 = ((casadi_real)0.20833333333333331) * v107;
    const casadi_real v109 = v108 * v20;
    const casadi_real v110 = v101 + v109;
    const casadi_real v111 = ((casadi_real)3.0) * v110;
    const casadi_real v112 = v97 - v111;
    const casadi_real v113 = 2. * v112;
    const casadi_real v114 = in2[9];
    const casadi_real v115 = in3[1];
    const casadi_real v116 = in2[1];
    const casadi_real v117 = v116 - v2;
    const casadi_real v118 = v115 * v117;
    const casadi_real v119 = in3[3];
    const casadi_real v120 = in2[3];
    const casadi_real v121 = v120 - v21;
    const casadi_real v122 = v119 * v121;
    const casadi_real v123 = v118 + v122;
    const casadi_real v124 = in3[5];
    const casadi_real v125 = in2[5];
    const casadi_real v126 = v125 - v36;
    const casadi_real v127 = v124 * v126;
    const casadi_real v128 = v123 + v127;
    const casadi_real v129 = in3[7];
    const casadi_real v130 = in2[7];
    const casadi_real v131 = ((casadi_real)2.3821339950372207) * v82;
    const casadi_real v132 = v130 - v131;
    const casadi_real v133 = v129 * v132;
    const casadi_real v134 = v128 + v133;
    const casadi_real v135 = v114 + v134;
    const casadi_real v136 = ((casadi_real)0.4197916666666667) * v135;
    const casadi_real v137 = v113 + v136;
    const casadi_real v138 = in2[8];
    const casadi_real v139 = in3[0];
    const casadi_real v140 = in2[0];
    const casadi_real v141 = in0[0 * ARM2R_LANES + l];
    const casadi_real v142 = v140 - v141;
    const casadi_real v143 = v139 * v142;
    const casadi_real v144 = in3[2];
    const casadi_real v145 = in2[2];
    const casadi_real v146 = v145 - v20;
    const casadi_real v147 = v144 * v146;
    const casadi_real v148 = v143 + v147;
    const casadi_real v149 = in3[4];
    const casadi_real v150 = in2[4];
    const casadi_real v151 = v150 - v6;
    const casadi_real v152 = v149 * v151;
    const casadi_real v153 = v148 + v152;
    const casadi_real v154 = in3[6];
    const casadi_real v155 = in2[6];
    const casadi_real v156 = v155 - v48;
    const casadi_real v157 = v154 * v156;
    const casadi_real v158 = v153 + v157;
    const casadi_real v159 = v138 + v158;
    const casadi_real v160 = v11 * v159;
    const casadi_real v161 = v137 + v160;
    const casadi_real v162 = ((casadi_real)0.001) * v161;
    const casadi_real v163 = v36 + v162;
    const casadi_real v164 = ((casadi_real)0.5) * v163;
    const casadi_real v165 = v164 + v16;
    out0[0 * ARM2R_LANES + l] = v46;
    out0[1 * ARM2R_LANES + l] = v165;
    out1[0 * ARM2R_LANES + l] = v48;
    out1[1 * ARM2R_LANES + l] = v159;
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
    const casadi_real v23 = v0 + v1;
    const casadi_real v24 = ((casadi_real)0.25) * v23;
    const casadi_real v26 = ((casadi_real)0.5) * v0;
    const casadi_real v27 = v24 * v26;
    const casadi_real v28 = ((casadi_real)5.0) * v27;
    const casadi_real v29 = v20 * v28;
    const casadi_real v30 = v1 * v20;
    const casadi_real v31 = ((casadi_real)0.625) * v30;
    const casadi_real v32 = v31 * v0;
    const casadi_real v33 = v29 - v32;
    const casadi_real v34 = v19 - v33;
    const casadi_real v35 = v14 * v9;
    const casadi_real v36 = v34 - v35;
    const casadi_real v37 = ((casadi_real)2.3821339950372207) * v36;
    const casadi_real v38 = v14 * v37;
    const casadi_real v39 = v10 + v38;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v40 = v39 / v8;
#else
    const casadi_real v40 = v39 * r8;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v41 = v14 / v8;
#else
    const casadi_real v41 = v14 * r8;
#endif
    const casadi_real v42 = v20 * v1;
    const casadi_real v43 = ((casadi_real)5.0) * v42;
    const casadi_real v44 = v26 * v43;
    const casadi_real v45 = ((casadi_real)0.25) * v44;
    const casadi_real v46 = v29 - v45;
    const casadi_real v47 = v5 - v17;
    const casadi_real v48 = ((casadi_real)1000.0) * v47;
    const casadi_real v49 = v46 + v48;
    const casadi_real v50 = v41 * v39;
    const casadi_real v51 = v49 + v50;
    const casadi_real v52 = v41 * v41;
    const casadi_real v53 = v52 * v8;
    const casadi_real v54 = ((casadi_real)0.4197916666666667) - v53;
    const casadi_real v55 = v51 / v54;
    const casadi_real v56 = v41 * v55;
    const casadi_real v57 = v40 + v56;
    const casadi_real v58 = -v55;
    const casadi_real v60 = in0[7 * ARM2R_LANES + l];
    const casadi_real v61 = ((casadi_real)0.25) * v60;
    const casadi_real v62 = v24 * v61;
    const casadi_real v63 = v9 + v37;
    const casadi_real v64 = ((casadi_real)0.25) * v63;
    const casadi_real v65 = ((casadi_real)0.5) * v9;
    const casadi_real v66 = v64 * v65;
    const casadi_real v67 = v62 + v66;
    const casadi_real v68 = ((casadi_real)0.5) * v60;
    const casadi_real v70 = v2 - v1;
    const casadi_real v71 = ((casadi_real)1000.0) * v70;
    const casadi_real v72 = v31 * v9;
    const casadi_real v74 = v1 * v6;
    const casadi_real v75 = v1 * v74;
    const casadi_real v76 = v37 * v20;
    const casadi_real v77 = v75 + v76;
    const casadi_real v78 = ((casadi_real)0.3125) * v77;
    const casadi_real v79 = v78 * v0;
    const casadi_real v80 = v72 + v79;
    const casadi_real v81 = -v80;
    const casadi_real v82 = 2. * v81;
    const casadi_real v83 = v24 * v65;
    const casadi_real v84 = v64 * v26;
    const casadi_real v85 = v83 + v84;
    const casadi_real v86 = ((casadi_real)5.0) * v85;
    const casadi_real v87 = v20 * v86;
    const casadi_real v88 = v74 * v28;
    const casadi_real v89 = v87 + v88;
    const casadi_real v90 = v82 + v89;
    const casadi_real v91 = v71 - v90;
    const casadi_real v92 = v14 * v60;
    const casadi_real v93 = v91 - v92;
    const casadi_real v94 = ((casadi_real)1.1910669975186103) * v93;
    const casadi_real v95 = v68 + v94;
    const casadi_real v96 = ((casadi_real)0.25) * v95;
    const casadi_real v97 = v96 * v26;
    const casadi_real v98 = v67 + v97;
    const casadi_real v99 = ((casadi_real)5.0) * v98;
    const casadi_real v100 = v20 * v99;
    const casadi_real v101 = v74 * v86;
    const casadi_real v102 = v100 + v101;
    const casadi_real v103 = v37 * v6;
    const casadi_real v104 = v1 * v30;
    const casadi_real v105 = v103 - v104;
    const casadi_real v106 = ((casadi_real)0.5) * v105;
    const casadi_real v107 = v106 * v28;
    const casadi_real v108 = v102 + v107;
    const casadi_real v110 = v31 * v68;
    const casadi_real v111 = v78 * v9;
    const casadi_real v112 = v110 + v111;
    const casadi_real v114 = v1 * v106;
    const casadi_real v115 = v37 * v74;
    const casadi_real v116 = v114 + v115;
    const casadi_real v117 = v94 * v20;
    const casadi_real v118 = v116 + v117;
    const casadi_real v119 = ((casadi_real)0.20833333333333331) * v118;
    const casadi_real v120 = v119 * v0;
    const casadi_real v121 = v112 + v120;
    const casadi_real v122 = ((casadi_real)3.0) * v121;
    const casadi_real v123 = v108 - v122;
    const casadi_real v124 = 2. * v123;
    const casadi_real v125 = in1[9];
    const casadi_real v126 = in2[1];
    const casadi_real v127 = in1[1];
    const casadi_real v128 = v127 - v5;
    const casadi_real v129 = v126 * v128;
    const casadi_real v130 = in2[3];
    const casadi_real v131 = in1[3];
    const casadi_real v132 = v131 - v1;
    const casadi_real v133 = v130 * v132;
    const casadi_real v134 = v129 + v133;
    const casadi_real v135 = in2[5];
    const casadi_real v136 = in1[5];
    const casadi_real v137 = v136 - v37;
    const casadi_real v138 = v135 * v137;
    const casadi_real v139 = v134 + v138;
    const casadi_real v140 = in2[7];
    const casadi_real v141 = in1[7];
    const casadi_real v142 = ((casadi_real)2.3821339950372207) * v93;
    const casadi_real v143 = v141 - v142;
    const casadi_real v144 = v140 * v143;
    const casadi_real v145 = v139 + v144;
    const casadi_real v146 = v125 + v145;
    const casadi_real v147 = ((casadi_real)0.4197916666666667) * v146;
    const casadi_real v148 = v124 + v147;
    const casadi_real v149 = in1[8];
    const casadi_real v150 = in2[0];
    const casadi_real v151 = in1[0];
    const casadi_real v152 = in0[0 * ARM2R_LANES + l];
    const casadi_real v153 = v151 - v152;
    const casadi_real v154 = v150 * v153;
    const casadi_real v155 = in2[2];
    const casadi_real v156 = in1[2];
    const casadi_real v157 = v156 - v0;
    const casadi_real v158 = v155 * v157;
    const casadi_real v159 = v154 + v158;
    const casadi_real v160 = in2[4];
    const casadi_real v161 = in1[4];
    const casadi_real v162 = v161 - v9;
    const casadi_real v163 = v160 * v162;
    const casadi_real v164 = v159 + v163;
    const casadi_real v165 = in2[6];
    const casadi_real v166 = in1[6];
    const casadi_real v167 = v166 - v60;
    const casadi_real v168 = v165 * v167;
    const casadi_real v169 = v164 + v168;
    const casadi_real v170 = v149 + v169;
    const casadi_real v171 = v14 * v170;
    const casadi_real v172 = v148 + v171;
    const casadi_real v173 = ((casadi_real)0.001) * v172;
    const casadi_real v174 = v37 + v173;
    const casadi_real v175 = v24 * v43;
    const casadi_real v176 = ((casadi_real)0.5) * v175;
    const casadi_real v177 = v45 + v176;
    const casadi_real v178 = v39 - v177;
    const casadi_real v179 = ((casadi_real)0.5) * v174;
    const casadi_real v180 = v179 + v19;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v57;
    out0[4 * ARM2R_LANES + l] = v58;
    out0[5 * ARM2R_LANES + l] = v174;
    out0[6 * ARM2R_LANES + l] = v60;
    out0[7 * ARM2R_LANES + l] = v170;
    out1[0 * ARM2R_LANES + l] = v178;
    out1[1 * ARM2R_LANES + l] = v180;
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
    const casadi_real v20 = in2[2];
    const casadi_real v21 = in2[3];
    const casadi_real v22 = v20 + v21;
    const casadi_real v23 = ((casadi_real)0.25) * v22;
    const casadi_real v24 = in2[6];
    const casadi_real v25 = ((casadi_real)0.25) * v24;
    const casadi_real v26 = v23 * v25;
    const casadi_real v27 = v6 + v12;
    const casadi_real v28 = ((casadi_real)0.25) * v27;
    const casadi_real v29 = ((casadi_real)0.5) * v6;
    const casadi_real v30 = v28 * v29;
    const casadi_real v31 = v26 + v30;
    const casadi_real v32 = ((casadi_real)0.5) * v24;
    const casadi_real v33 = in2[7];
    const casadi_real v34 = ((casadi_real)0.5) * v33;
    const casadi_real v35 = v32 + v34;
    const casadi_real v36 = ((casadi_real)0.25) * v35;
    const casadi_real v37 = ((casadi_real)0.5) * v20;
    const casadi_real v38 = v36 * v37;
    const casadi_real v39 = v31 + v38;
    const casadi_real v40 = ((casadi_real)5.0) * v39;
    const casadi_real v41 = v17 * v40;
    const casadi_real v42 = v21 * v3;
    const casadi_real v43 = v23 * v29;
    const casadi_real v44 = v28 * v37;
    const casadi_real v45 = v43 + v44;
    const casadi_real v46 = ((casadi_real)5.0) * v45;
    const casadi_real v47 = v42 * v46;
    const casadi_real v48 = v41 + v47;
    const casadi_real v49 = v12 * v3;
    const casadi_real v50 = v21 * v17;
    const casadi_real v51 = v21 * v50;
    const casadi_real v52 = v49 - v51;
    const casadi_real v53 = ((casadi_real)0.5) * v52;
    const casadi_real v54 = v23 * v37;
    const casadi_real v55 = ((casadi_real)5.0) * v54;
    const casadi_real v56 = v53 * v55;
    const casadi_real v57 = v48 + v56;
    const casadi_real v59 = ((casadi_real)0.625) * v50;
    const casadi_real v60 = v59 * v32;
    const casadi_real v62 = v21 * v42;
    const casadi_real v63 = v12 * v17;
    const casadi_real v64 = v62 + v63;
    const casadi_real v65 = ((casadi_real)0.3125) * v64;
    const casadi_real v66 = v65 * v6;
    const casadi_real v67 = v60 + v66;
    const casadi_real v69 = v21 * v53;
    const casadi_real v70 = v12 * v42;
    const casadi_real v71 = v69 + v70;
    const casadi_real v72 = v34 * v17;
    const casadi_real v73 = v71 + v72;
    const casadi_real v74 = ((casadi_real)0.20833333333333331) * v73;
    const casadi_real v75 = v74 * v20;
    const casadi_real v76 = v67 + v75;
    const casadi_real v77 = ((casadi_real)3.0) * v76;
    const casadi_real v78 = v57 - v77;
    const casadi_real v79 = 2. * v78;
    const casadi_real v80 = in2[9];
    const casadi_real v81 = ((casadi_real)0.4197916666666667) * v80;
    const casadi_real v82 = v79 + v81;
    const casadi_real v83 = in2[8];
    const casadi_real v84 = v11 * v83;
    const casadi_real v85 = v82 + v84;
    const casadi_real v86 = ((casadi_real)0.001) * v85;
    const casadi_real v87 = v12 + v86;
    const casadi_real v88 = ((casadi_real)0.5) * v87;
    const casadi_real v89 = v14 + v88;
    const casadi_real v90 = v17 * v21;
    const casadi_real v91 = ((casadi_real)5.0) * v90;
    const casadi_real v92 = v37 * v91;
    const casadi_real v93 = ((casadi_real)0.25) * v92;
    const casadi_real v94 = v23 * v91;
    const casadi_real v95 = ((casadi_real)0.5) * v94;
    const casadi_real v96 = v93 + v95;
    const casadi_real v97 = v89 - v96;
    const casadi_real v98 = in3[0];
    const casadi_real v99 = in2[0];
    const casadi_real v100 = in0[0 * ARM2R_LANES + l];
    const casadi_real v101 = v99 - v100;
    const casadi_real v102 = v98 * v101;
    const casadi_real v103 = v97 + v102;
    const casadi_real v104 = in3[4];
    const casadi_real v105 = in0[3 * ARM2R_LANES + l];
    const casadi_real v106 = v20 - v105;
    const casadi_real v107 = v104 * v106;
    const casadi_real v108 = v103 + v107;
    const casadi_real v109 = in3[8];
    const casadi_real v110 = in1[0 * ARM2R_LANES + l];
    const casadi_real v111 = v109 * v110;
    const casadi_real v112 = v108 + v111;
    const casadi_real v113 = v29 + v88;
    const casadi_real v114 = v17 * v55;
    const casadi_real v115 = v59 * v20;
    const casadi_real v116 = v114 - v115;
    const casadi_real v117 = v11 * v6;
    const casadi_real v118 = ((casadi_real)0.4197916666666667) * v12;
    const casadi_real v119 = v117 + v118;
    const casadi_real v120 = v116 + v119;
    const casadi_real v121 = v113 + v120;
    const casadi_real v122 = in3[1];
    const casadi_real v123 = in0[1 * ARM2R_LANES + l];
    const casadi_real v124 = v2 - v123;
    const casadi_real v125 = v122 * v124;
    const casadi_real v126 = v121 + v125;
    const casadi_real v127 = in3[5];
    const casadi_real v128 = in0[4 * ARM2R_LANES + l];
    const casadi_real v129 = v21 - v128;
    const casadi_real v130 = v127 * v129;
    const casadi_real v131 = v126 + v130;
    const casadi_real v132 = in3[9];
    const casadi_real v133 = in1[1 * ARM2R_LANES + l];
    const casadi_real v134 = v132 * v133;
    const casadi_real v135 = v131 + v134;
    const casadi_real v136 = in3[3];
    const casadi_real v138 = v120 / ((casadi_real)1000.0);
    const casadi_real v139 = v2 + v138;
    const casadi_real v140 = in0[2 * ARM2R_LANES + l];
    const casadi_real v141 = v139 - v140;
    const casadi_real v142 = v136 * v141;
    const casadi_real v143 = in3[7];
    const casadi_real v144 = v59 * v6;
    const casadi_real v145 = v65 * v20;
    const casadi_real v146 = v144 + v145;
    const casadi_real v147 = -v146;
    const casadi_real v148 = 2. * v147;
    const casadi_real v149 = v17 * v46;
    const casadi_real v150 = v42 * v55;
    const casadi_real v151 = v149 + v150;
    const casadi_real v152 = v148 + v151;
    const casadi_real v153 = v11 * v24;
    const casadi_real v154 = ((casadi_real)0.4197916666666667) * v33;
    const casadi_real v155 = v153 + v154;
    const casadi_real v156 = v152 + v155;
    const casadi_real v157 = v156 / ((casadi_real)1000.0);
    const casadi_real v158 = v21 + v157;
    const casadi_real v159 = in0[5 * ARM2R_LANES + l];
    const casadi_real v160 = v158 - v159;
    const casadi_real v161 = v143 * v160;
    const casadi_real v162 = v142 + v161;
    const casadi_real v163 = v135 + v162;
    out0[0 * ARM2R_LANES + l] = v112;
    out0[1 * ARM2R_LANES + l] = v163;
    out1[0 * ARM2R_LANES + l] = v101;
    out1[1 * ARM2R_LANES + l] = v124;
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
    const casadi_real v23 = in1[2];
    const casadi_real v24 = in1[3];
    const casadi_real v25 = v23 + v24;
    const casadi_real v26 = ((casadi_real)0.25) * v25;
    const casadi_real v27 = in1[6];
    const casadi_real v28 = ((casadi_real)0.25) * v27;
    const casadi_real v29 = v26 * v28;
    const casadi_real v30 = v9 + v15;
    const casadi_real v31 = ((casadi_real)0.25) * v30;
    const casadi_real v32 = ((casadi_real)0.5) * v9;
    const casadi_real v33 = v31 * v32;
    const casadi_real v34 = v29 + v33;
    const casadi_real v35 = ((casadi_real)0.5) * v27;
    const casadi_real v36 = in1[7];
    const casadi_real v37 = ((casadi_real)0.5) * v36;
    const casadi_real v38 = v35 + v37;
    const casadi_real v39 = ((casadi_real)0.25) * v38;
    const casadi_real v40 = ((casadi_real)0.5) * v23;
    const casadi_real v41 = v39 * v40;
    const casadi_real v42 = v34 + v41;
    const casadi_real v43 = ((casadi_real)5.0) * v42;
    const casadi_real v44 = v20 * v43;
    const casadi_real v45 = v24 * v6;
    const casadi_real v46 = v26 * v32;
    const casadi_real v47 = v31 * v40;
    const casadi_real v48 = v46 + v47;
    const casadi_real v49 = ((casadi_real)5.0) * v48;
    const casadi_real v50 = v45 * v49;
    const casadi_real v51 = v44 + v50;
    const casadi_real v52 = v15 * v6;
    const casadi_real v53 = v24 * v20;
    const casadi_real v54 = v24 * v53;
    const casadi_real v55 = v52 - v54;
    const casadi_real v56 = ((casadi_real)0.5) * v55;
    const casadi_real v57 = v26 * v40;
    const casadi_real v58 = ((casadi_real)5.0) * v57;
    const casadi_real v59 = v56 * v58;
    const casadi_real v60 = v51 + v59;
    const casadi_real v62 = ((casadi_real)0.625) * v53;
    const casadi_real v63 = v62 * v35;
    const casadi_real v65 = v24 * v45;
    const casadi_real v66 = v15 * v20;
    const casadi_real v67 = v65 + v66;
    const casadi_real v68 = ((casadi_real)0.3125) * v67;
    const casadi_real v69 = v68 * v9;
    const casadi_real v70 = v63 + v69;
    const casadi_real v72 = v24 * v56;
    const casadi_real v73 = v15 * v45;
    const casadi_real v74 = v72 + v73;
    const casadi_real v75 = v37 * v20;
    const casadi_real v76 = v74 + v75;
    const casadi_real v77 = ((casadi_real)0.20833333333333331) * v76;
    const casadi_real v78 = v77 * v23;
    const casadi_real v79 = v70 + v78;
    const casadi_real v80 = ((casadi_real)3.0) * v79;
    const casadi_real v81 = v60 - v80;
    const casadi_real v82 = 2. * v81;
    const casadi_real v83 = in1[9];
    const casadi_real v84 = ((casadi_real)0.4197916666666667) * v83;
    const casadi_real v85 = v82 + v84;
    const casadi_real v86 = in1[8];
    const casadi_real v87 = v14 * v86;
    const casadi_real v88 = v85 + v87;
    const casadi_real v89 = ((casadi_real)0.001) * v88;
    const casadi_real v90 = v15 + v89;
    const casadi_real v91 = ((casadi_real)0.5) * v90;
    const casadi_real v92 = v17 + v91;
    const casadi_real v93 = v20 * v24;
    const casadi_real v94 = ((casadi_real)5.0) * v93;
    const casadi_real v95 = v40 * v94;
    const casadi_real v96 = ((casadi_real)0.25) * v95;
    const casadi_real v97 = v26 * v94;
    const casadi_real v98 = ((casadi_real)0.5) * v97;
    const casadi_real v99 = v96 + v98;
    const casadi_real v100 = v92 - v99;
    const casadi_real v101 = in2[0];
    const casadi_real v102 = in1[0];
    const casadi_real v103 = in0[0 * ARM2R_LANES + l];
    const casadi_real v104 = v102 - v103;
    const casadi_real v105 = v101 * v104;
    const casadi_real v106 = v100 + v105;
    const casadi_real v107 = in2[4];
    const casadi_real v108 = v23 - v0;
    const casadi_real v109 = v107 * v108;
    const casadi_real v110 = v106 + v109;
    const casadi_real v111 = in2[8];
    const casadi_real v112 = in0[6 * ARM2R_LANES + l];
    const casadi_real v113 = v111 * v112;
    const casadi_real v114 = v110 + v113;
    const casadi_real v115 = ((casadi_real)0.5) * v0;
    const casadi_real v116 = in0[1 * ARM2R_LANES + l];
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v117 = sin(v116);
#else
    union { double d; uint64_t i; } v117u, v117t;
    uint64_t v117n;
    double v117k;
    v117u.d = v116 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v117n = v117u.i;
    v117k = v117u.d - 6755399441055744.0;
    {
    const double v117a = v116 - v117k * 1.57079632673412561417e+00;
    const double v117b = v117k * 6.07710050630396597660e-11;
    const double v117x = v117a - v117b;
    const double v117y = ((v117a - v117x) - v117b) - v117k * 2.02226624879595063154e-21;
    const double v117z = v117x * v117x, v117v = v117z * v117x, v117h = 0.5 * v117z, v117w = 1.0 - v117h;
    const double v117s = v117x - ((v117z * (0.5 * v117y - v117v * (8.33333333332248946124e-03
        + v117z * (-1.98412698298579493134e-04 + v117z * (2.75573137070700676789e-06
        + v117z * (-2.50507602534068634195e-08 + v117z * 1.58969099521155010221e-10)))))
        - v117y) - v117v * -1.66666666666666324348e-01);
    const double v117c = v117w + (((1.0 - v117w) - v117h) + (v117z * v117z
        * (4.16666666666666019037e-02 + v117z * (-1.38888888888741095749e-03
        + v117z * (2.48015872894767294178e-05 + v117z * (-2.75573143513906633035e-07
        + v117z * (2.08757232129817482790e-09 + v117z * -1.13596475577881948265e-11)))))
        - v117x * v117y));
    const uint64_t v117o = (uint64_t)0 - (v117n & 1u);
    v117u.d = v117c;
    v117t.d = v117s;
    v117u.i = ((v117u.i & v117o) | (v117t.i & ~v117o)) ^ (((v117n >> 1) & 1u) << 63);
    }
    const casadi_real v117 = v117u.d;
#endif
    const casadi_real v118 = v117 * v1;
    const casadi_real v119 = ((casadi_real)5.0) * v118;
    const casadi_real v120 = v115 * v119;
    const casadi_real v121 = ((casadi_real)0.25) * v120;
    const casadi_real v122 = v0 + v1;
    const casadi_real v123 = ((casadi_real)0.25) * v122;
    const casadi_real v124 = v123 * v119;
    const casadi_real v125 = ((casadi_real)0.5) * v124;
    const casadi_real v126 = v121 + v125;
    const casadi_real v127 = v114 + v126;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v128 = cos(v116);
#else
    union { double d; uint64_t i; } v128u, v128t;
    uint64_t v128n;
    double v128k;
    v128u.d = v116 * 6.36619772367581382433e-01 + 6755399441055744.0;
    v128n = v128u.i;
    v128k = v128u.d - 6755399441055744.0;
    {
    const double v128a = v116 - v128k * 1.57079632673412561417e+00;
    const double v128b = v128k * 6.07710050630396597660e-11;
    const double v128x = v128a - v128b;
    const double v128y = ((v128a - v128x) - v128b) - v128k * 2.02226624879595063154e-21;
    const double v128z = v128x * v128x, v128v = v128z * v128x, v128h = 0.5 * v128z, v128w = 1.0 - v128h;
    const double v128s = v128x - ((v128z * (0.5 * v128y - v128v * (8.33333333332248946124e-03
        + v128z * (-1.98412698298579493134e-04 + v128z * (2.75573137070700676789e-06
        + v128z * (-2.50507602534068634195e-08 + v128z * 1.58969099521155010221e-10)))))
        - v128y) - v128v * -1.66666666666666324348e-01);
    const double v128c = v128w + (((1.0 - v128w) - v128h) + (v128z * v128z
        * (4.16666666666666019037e-02 + v128z * (-1.38888888888741095749e-03
        + v128z * (2.48015872894767294178e-05 + v128z * (-2.75573143513906633035e-07
        + v128z * (2.08757232129817482790e-09 + v128z * -1.13596475577881948265e-11)))))
        - v128x * v128y));
    const uint64_t v128o = (uint64_t)0 - (v128n & 1u);
    v128u.d = v128s;
    v128t.d = v128c;
    v128u.i = ((v128u.i & v128o) | (v128t.i & ~v128o)) ^ ((((v128n >> 1) ^ v128n) & 1u) << 63);
    }
    const casadi_real v128 = v128u.d;
#endif
    const casadi_real v129 = ((casadi_real)1.25) * v128;
    const casadi_real v130 = ((casadi_real)3.6343750000000004) + v129;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r130 = 1. / v130;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v131 = v127 / v130;
#else
    const casadi_real v131 = v127 * r130;
#endif
    const casadi_real v132 = ((casadi_real)0.625) * v128;
    const casadi_real v133 = ((casadi_real)0.4197916666666667) + v132;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v134 = v133 / v130;
#else
    const casadi_real v134 = v133 * r130;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v135 = ((casadi_real)0.5) / v130;
#else
    const casadi_real v135 = ((casadi_real)0.5) * r130;
#endif
    const casadi_real v136 = v135 * v134;
    const casadi_real v137 = v136 * v130;
    const casadi_real v138 = v134 * v134;
    const casadi_real v139 = v138 * v130;
    const casadi_real v140 = ((casadi_real)0.4197916666666667) - v139;
#ifndef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real r140 = 1. / v140;
#endif
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v141 = v137 / v140;
#else
    const casadi_real v141 = v137 * r140;
#endif
    const casadi_real v142 = v32 + v91;
    const casadi_real v143 = v20 * v58;
    const casadi_real v144 = v62 * v23;
    const casadi_real v145 = v143 - v144;
    const casadi_real v146 = v14 * v9;
    const casadi_real v147 = ((casadi_real)0.4197916666666667) * v15;
    const casadi_real v148 = v146 + v147;
    const casadi_real v149 = v145 + v148;
    const casadi_real v150 = v142 + v149;
    const casadi_real v151 = in2[1];
    const casadi_real v152 = v5 - v116;
    const casadi_real v153 = v151 * v152;
    const casadi_real v154 = v150 + v153;
    const casadi_real v155 = in2[5];
    const casadi_real v156 = v24 - v1;
    const casadi_real v157 = v155 * v156;
    const casadi_real v158 = v154 + v157;
    const casadi_real v159 = in2[9];
    const casadi_real v160 = in0[7 * ARM2R_LANES + l];
    const casadi_real v161 = v159 * v160;
    const casadi_real v162 = v158 + v161;
    const casadi_real v163 = in2[3];
    const casadi_real v165 = v149 / ((casadi_real)1000.0);
    const casadi_real v166 = v5 + v165;
    const casadi_real v167 = in0[2 * ARM2R_LANES + l];
    const casadi_real v168 = v166 - v167;
    const casadi_real v169 = v163 * v168;
    const casadi_real v170 = in2[7];
    const casadi_real v171 = v62 * v9;
    const casadi_real v172 = v68 * v23;
    const casadi_real v173 = v171 + v172;
    const casadi_real v174 = -v173;
    const casadi_real v175 = 2. * v174;
    const casadi_real v176 = v20 * v49;
    const casadi_real v177 = v45 * v58;
    const casadi_real v178 = v176 + v177;
    const casadi_real v179 = v175 + v178;
    const casadi_real v180 = v14 * v27;
    const casadi_real v181 = ((casadi_real)0.4197916666666667) * v36;
    const casadi_real v182 = v180 + v181;
    const casadi_real v183 = v179 + v182;
    const casadi_real v184 = v183 / ((casadi_real)1000.0);
    const casadi_real v185 = v24 + v184;
    const casadi_real v186 = v185 - v2;
    const casadi_real v187 = v170 * v186;
    const casadi_real v188 = v169 + v187;
    const casadi_real v189 = v162 + v188;
    const casadi_real v190 = v167 - v116;
    const casadi_real v191 = ((casadi_real)1000.0) * v190;
    const casadi_real v192 = v189 - v191;
    const casadi_real v193 = v135 * v127;
    const casadi_real v194 = v192 - v193;
    const casadi_real v195 = v123 * v115;
    const casadi_real v196 = ((casadi_real)5.0) * v195;
    const casadi_real v197 = v117 * v196;
    const casadi_real v198 = v197 - v121;
    const casadi_real v199 = v116 - v167;
    const casadi_real v200 = ((casadi_real)1000.0) * v199;
    const casadi_real v201 = v198 + v200;
    const casadi_real v202 = v134 * v127;
    const casadi_real v203 = v201 + v202;
    const casadi_real v204 = v141 * v203;
    const casadi_real v205 = v194 - v204;
    const casadi_real v206 = v135 * v135;
    const casadi_real v207 = v206 * v130;
    const casadi_real v208 = ((casadi_real)0.5) - v207;
    const casadi_real v209 = v141 * v141;
    const casadi_real v210 = v209 * v140;
    const casadi_real v211 = v208 - v210;
    const casadi_real v212 = v205 / v211;
    const casadi_real v213 = v141 * v212;
#ifdef MIXEDCTL_LANES_SCALAR_ROUNDING
    const casadi_real v214 = v203 / v140;
#else
    const casadi_real v214 = v203 * r140;
#endif
    const casadi_real v215 = v213 - v214;
    const casadi_real v216 = v134 * v215;
    const casadi_real v217 = v131 - v216;
    const casadi_real v218 = v135 * v212;
    const casadi_real v219 = v217 - v218;
    out0[0 * ARM2R_LANES + l] = v0;
    out0[1 * ARM2R_LANES + l] = v1;
    out0[2 * ARM2R_LANES + l] = v2;
    out0[3 * ARM2R_LANES + l] = v219;
    out0[4 * ARM2R_LANES + l] = v215;
    out0[5 * ARM2R_LANES + l] = v212;
    out0[6 * ARM2R_LANES + l] = v104;
    out0[7 * ARM2R_LANES + l] = v152;
    out1[0 * ARM2R_LANES + l] = v114;
    out1[1 * ARM2R_LANES + l] = v189;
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

/* SplitMix64 (sampled_c.noise_source), the state of lane l in s[l] */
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

static void arm2r_b_rk4(casadi_real* x, const casadi_real* tau, const casadi_real* pre,
    casadi_real h, casadi_real* xs, casadi_real* k1, casadi_real* k2, casadi_real* k3,
    casadi_real* k4) {
  int j;
  arm2r_bxdp(x, tau, pre, k1);
  for (j = 0; j < 6 * ARM2R_LANES; ++j) xs[j] = x[j] + h / 2 * k1[j];
  arm2r_bxdp(xs, tau, pre, k2);
  for (j = 0; j < 6 * ARM2R_LANES; ++j) xs[j] = x[j] + h / 2 * k2[j];
  arm2r_bxdp(xs, tau, pre, k3);
  for (j = 0; j < 6 * ARM2R_LANES; ++j) xs[j] = x[j] + h * k3[j];
  arm2r_bxdp(xs, tau, pre, k4);
  for (j = 0; j < 6 * ARM2R_LANES; ++j)
    x[j] = x[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
}

/* the compensator over one period, lane by lane (sampled_c.py's xi_step, same operations) */
static void arm2r_b_xi_step(int kind, casadi_real* xi, const casadi_real* xi_dot,
    casadi_real T, int exact) {
  int c, j, m, l;
  casadi_real tmp[2];
  for (c = arm2r_b_kind_chains[kind]; c < arm2r_b_kind_chains[kind + 1]; ++c) {
    const int s = arm2r_b_chain_first[c], len = arm2r_b_chain_len[c];
    for (l = 0; l < ARM2R_LANES; ++l) {
      const casadi_real top = xi_dot[(s + len - 1) * ARM2R_LANES + l];
      for (j = 0; j < len; ++j) {
        casadi_real acc = 0, power = 1;
        if (!exact) {
          tmp[j] = xi[(s + j) * ARM2R_LANES + l] + T * xi_dot[(s + j) * ARM2R_LANES + l];
          continue;
        }
        for (m = 0; m < len - j; ++m) {
          acc += xi[(s + j + m) * ARM2R_LANES + l] * power;
          power *= T / (m + 1);
        }
        tmp[j] = acc + top * power;
      }
      for (j = 0; j < len; ++j) xi[(s + j) * ARM2R_LANES + l] = tmp[j];
    }
  }
}

CASADI_SYMBOL_EXPORT int arm2r_batch_lanes(void) { return ARM2R_LANES; }
CASADI_SYMBOL_EXPORT long arm2r_batch_sz_w(void) { return (long)(119 * ARM2R_LANES + 20); }

/* statistics of sample k of lane l: the error against ref_k (q_d at t_k) and the deflection */
static void arm2r_b_sample(const casadi_real* x, const casadi_real* ref_k, int l, long k,
    int n_periods, int n_bins, casadi_real* st, casadi_real* env) {
  static const int el[1] = {1};
  const long bin = k * n_bins / ((long)n_periods + 1);
  int i;
  for (i = 0; i < 2; ++i) {
    const casadi_real e = ref_k[i] - x[i * ARM2R_LANES + l], a = fabs(e);
    if (a > st[i]) st[i] = a;
    st[2 + i] += e * e;
    if (n_bins > 0 && a > env[bin * 2 + i]) env[bin * 2 + i] = a;
  }
  for (i = 0; i < 1; ++i) {
    const casadi_real d = fabs(x[el[i] * ARM2R_LANES + l] - x[(2 + i) * ARM2R_LANES + l]);
    if (d > st[6]) st[6] = d;
  }
  (void)el;
}

CASADI_SYMBOL_EXPORT int arm2r_sampled_batch(int kind, const casadi_real* x0,
    const casadi_real* xi0, const casadi_real* prm_in, const casadi_real* sc,
    const unsigned long long* seeds, int n_pieces, int degree, const casadi_real* knots,
    const casadi_real* table, const casadi_real* gains, casadi_real t0, int n_periods,
    int n_bins, casadi_real* stats, casadi_real* env, casadi_real* x_out,
    casadi_real* tau_out, int* done, int* fault, casadi_real* w) {
  const int W = ARM2R_LANES;
  casadi_real* x = w + 0 * ARM2R_LANES;
  casadi_real* x_start = w + 6 * ARM2R_LANES;
  casadi_real* xs = w + 12 * ARM2R_LANES;
  casadi_real* k1 = w + 18 * ARM2R_LANES;
  casadi_real* k2 = w + 24 * ARM2R_LANES;
  casadi_real* k3 = w + 30 * ARM2R_LANES;
  casadi_real* k4 = w + 36 * ARM2R_LANES;
  casadi_real* y = w + 42 * ARM2R_LANES;
  casadi_real* xi = w + 48 * ARM2R_LANES;
  casadi_real* xi_dot = w + 50 * ARM2R_LANES;
  casadi_real* tau_c = w + 52 * ARM2R_LANES;
  casadi_real* tau_prev = w + 54 * ARM2R_LANES;
  casadi_real* tau_a = w + 56 * ARM2R_LANES;
  casadi_real* vel = w + 58 * ARM2R_LANES;
  casadi_real* prev = w + 61 * ARM2R_LANES;
  casadi_real* big_x = w + 64 * ARM2R_LANES;
  casadi_real* big_x_dot = w + 72 * ARM2R_LANES;
  casadi_real* prm = w + 80 * ARM2R_LANES;
  casadi_real* pre = w + 99 * ARM2R_LANES;
  casadi_real* tau_j = w + 117 * ARM2R_LANES;
  casadi_real* raw = w + 118 * ARM2R_LANES;
  casadi_real* ref = w + 119 * ARM2R_LANES;
  casadi_real* ref_k = ref + 10;
  const casadi_real* res_q = sc + 15;
  const casadi_real* res_th = res_q + 2;
  const casadi_real* lim = res_th + 1;
  const casadi_real* tau_off = lim + 2;
  const casadi_real T = sc[0], alpha = sc[4], tau_alpha = sc[13];
  const int n_sub = (int)sc[1], exact = sc[2] != 0, delay = sc[3] != 0, link_src = (int)sc[10];
  arm2r_b_noise g;
  int dead[ARM2R_LANES];
  int j, l, sub;
  long k;
  if (kind < 0 || kind >= 6 || n_sub < 1 || !(T > 0) || n_periods < 0 || n_bins < 0
      || link_src < 0 || link_src > 2 || sc[14] != 0) /* no estimator in the lanes */
    return 5;
  if (n_pieces < 1 || degree < 4) return 3;
  g.has = 0;
  for (l = 0; l < W; ++l) {
    g.s[l] = (uint64_t)seeds[l];
    g.spare[l] = 0;
    dead[l] = 0;
    done[l] = n_periods;
    fault[l] = 0;
    for (j = 0; j < ARM2R_NSTAT; ++j) stats[l * ARM2R_NSTAT + j] = 0;
    for (j = 0; j < 6; ++j) x_start[j * W + l] = x[j * W + l] = x0[l * 6 + j];
    for (j = 0; j < 19; ++j) prm[j * W + l] = prm_in[l * 19 + j];
    for (j = 0; j < 2; ++j) xi[j * W + l] = 0;
  }
  for (j = 0; j < n_bins * 2 * W; ++j) env[j] = 0;
  for (j = arm2r_b_kind_chains[kind]; j < arm2r_b_kind_chains[kind + 1]; ++j) {
    int e;
    for (e = 0; e < arm2r_b_chain_len[j]; ++e)
      for (l = 0; l < W; ++l)
        xi[(arm2r_b_chain_first[j] + e) * W + l] = xi0[arm2r_b_chain_first[j] + e];
  }
  arm2r_bxdp_pre(prm, pre);
  for (k = 0; k <= n_periods; ++k) {
    const casadi_real t = t0 + (casadi_real)k * T;
    arm2r_b_desired_jet(n_pieces, degree, knots, table, t, ref_k);
    for (l = 0; l < W; ++l) {
      if (dead[l]) continue;
      arm2r_b_sample(x, ref_k, l, k, n_periods, n_bins, stats + l * ARM2R_NSTAT,
                      n_bins > 0 ? env + (long)l * n_bins * 2 : env);
      if (x_out)
        for (j = 0; j < 6; ++j)
          x_out[((long)l * (n_periods + 1) + k) * 6 + j] = x[j * W + l];
    }
    if (k == n_periods) break;
    for (j = 0; j < 10; ++j) ref[j] = ref_k[j];
    /* channel by channel over the lanes: every lane draws its values in the order of the
     * one-sample loop (q, theta, the torque sensors, then the velocities), all lanes in step */
    for (j = 0; j < 2; ++j)
      if (!link_src || !arm2r_b_is_elastic[j])
        arm2r_b_sense(x + j * W, res_q[j], sc[5], &g, y + j * W);
    for (j = 0; j < 1; ++j)
      arm2r_b_sense(x + (2 + j) * W, res_th[j], sc[6], &g, y + (2 + j) * W);
    for (j = 0; j < 1 && link_src; ++j) { /* the elastic joints' link positions */
      const int i = arm2r_b_link_of[j];
      for (l = 0; l < W && link_src == 1; ++l) {
        const casadi_real k_p = arm2r_b_stiffness[j] * prm[(7 * i + 3) * W + l];
        raw[l] = k_p * (x[(2 + j) * W + l] - x[i * W + l]) + tau_off[j];
      }
      if (link_src == 1) arm2r_b_sense(raw, sc[11], sc[12], &g, raw);
      for (l = 0; l < W; ++l) {
        casadi_real* tj = tau_j + j * W + l;
        if (link_src == 1) {
          *tj = (k == 0 || !(tau_alpha > 0)) ? raw[l] : *tj + tau_alpha * (raw[l] - *tj);
          y[i * W + l] = y[(2 + j) * W + l] - *tj / arm2r_b_stiffness[j];
        } else {
          y[i * W + l] = y[(2 + j) * W + l];
        }
      }
    }
    for (j = 0; j < 3; ++j) {
      const casadi_real sd = j < 2 ? sc[7] : sc[8];
      const int v = (3 + j) * W;
      if (!(alpha > 0)) {
        arm2r_b_sense(x + v, 0, sd, &g, y + v);
        continue;
      }
      for (l = 0; l < W; ++l) {
        const int a = j * W + l;
        if (k == 0) vel[a] = x[v + l];
        else vel[a] += alpha * ((y[a] - prev[a]) / T - vel[a]);
        prev[a] = y[a];
        y[v + l] = vel[a];
      }
    }
    if (sc[9] != 0) {
      /* the torque of the middle of its hold (see <name>_sampled_ws) */
      const casadi_real ahead = ((casadi_real)delay + (casadi_real)0.5) * T;
      for (j = 0; j < 6 * W; ++j) big_x[j] = y[j];
      for (j = 0; j < 2 * W; ++j) big_x[6 * W + j] = xi[j];
      for (j = 0; j < 8 * W; ++j) big_x_dot[j] = 0;
      if (arm2r_b_predict(kind, big_x, ref, gains, big_x_dot, tau_c)) {
        for (j = 0; j < 8 * W; ++j) big_x[j] += ahead * big_x_dot[j];
        arm2r_b_desired_jet(n_pieces, degree, knots, table, t + ahead, ref);
        arm2r_b_control(kind, big_x, big_x + 6 * W, ref, gains, tau_c, xi_dot);
      } else {
        arm2r_b_control(kind, y, xi, ref, gains, tau_c, xi_dot);
      }
    } else {
      arm2r_b_control(kind, y, xi, ref, gains, tau_c, xi_dot);
    }
    if (arm2r_b_kind_windup[kind]) /* conditional integration, as sampled_ws */
      for (j = 0; j < 2; ++j)
        for (l = 0; l < W; ++l)
          if (tau_c[j * W + l] > lim[j] || tau_c[j * W + l] < -lim[j]) xi_dot[j * W + l] = 0;
    arm2r_b_xi_step(kind, xi, xi_dot, T, exact);
    for (j = 0; j < 2; ++j) {
      for (l = 0; l < W; ++l) {
        const int a = j * W + l;
        const casadi_real u = (delay && k > 0) ? tau_prev[a] : tau_c[a];
        tau_prev[a] = tau_c[a];
        tau_a[a] = u > lim[j] ? lim[j] : (u < -lim[j] ? -lim[j] : u);
      }
    }
    for (sub = 0; sub < n_sub; ++sub) arm2r_b_rk4(x, tau_a, pre, T / n_sub, xs, k1, k2, k3, k4);
    for (l = 0; l < W; ++l) {
      int bad = 0;
      if (dead[l]) continue;
      for (j = 0; j < 6; ++j) {
        const casadi_real v = x[j * W + l];
        if (v * 0 != 0 || v != v) { bad = 1; break; }
        if (j < 3 && !(fabs(v) <= 100000.0)) bad = 6;
      }
      if (bad) {
        dead[l] = 1;
        done[l] = (int)k;
        fault[l] = bad;
        for (j = 0; j < 6; ++j) x[j * W + l] = x_start[j * W + l];
        for (j = 0; j < 2; ++j) xi[j * W + l] = 0;
        for (j = 0; j < 3; ++j) vel[j * W + l] = 0;
        continue;
      }
      for (j = 0; j < 2; ++j) {
        const casadi_real a = fabs(tau_a[j * W + l]);
        if (a > stats[l * ARM2R_NSTAT + 4 + j]) stats[l * ARM2R_NSTAT + 4 + j] = a;
        if (tau_out) tau_out[((long)l * n_periods + k) * 2 + j] = tau_a[j * W + l];
      }
    }
  }
  return 0;
}
#endif /* !MIXEDCTL_SINGLE */

#endif /* part 6 */

#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == 0

/* ===================== mixedctl: arm2r identity ===================== */
#ifndef MIXEDCTL_BUILD_KEY
#define MIXEDCTL_BUILD_KEY "unspecified"
#endif
CASADI_SYMBOL_EXPORT const char* arm2r_identity(void) {
  return "mixedctl-library 1;robot=arm2r;description=2677fa9f50adc94b88e6cee13efa71d929cb72cdac8c4e02d0b9e8aa2c47a116;content=531959ea6d872a597dbf7389cb519d1de8eb718db6481e3ff014046ba9f20735;dims=L:4,N:2,NE:1,NGAINS:8,NP:19,NREF:10,NS:8,NSC:58,NX:6,NXI:2,SAMPLED_NXI:2;work=rollout_sz_w:114,sz_arg:4,sz_iw:0,sz_res:2,sz_w:37;build=" MIXEDCTL_BUILD_KEY;
}

CASADI_SYMBOL_EXPORT int arm2r_real_bytes(void) { return (int)sizeof(casadi_real); }
#endif /* part 0 */
