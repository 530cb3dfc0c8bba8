/* mixedctl: the regressor at many samples, a template of identify/kernel.py.
 *
 * Valid C99 once the prelude has defined MX(symbol) (the robot's prefix), MX_NZ (N + N_e,
 * the length of z), MX_NNZ (the regressor's structural nonzeros, the generated
 * MX(regressor_nz)'s output), MX_SZ_ARG and MX_SZ_RES. */

/* The regressor's nonzeros at samples first .. first + count - 1: z, zd, zdd are row-major
 * (sample, MX_NZ), out row-major (sample, MX_NNZ). Scratch: iw, w of MX(regressor_nz)'s
 * work sizes. Returns the samples done (count unless the generated function failed). */
CASADI_SYMBOL_EXPORT int MX(regressor_batch)(int first, int count, const casadi_real* z,
                                             const casadi_real* zd, const casadi_real* zdd,
                                             casadi_real* out, casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[MX_SZ_ARG];
  casadi_real* res[MX_SZ_RES];
  int k;
  for (k = first; k < first + count; ++k) {
    arg[0] = z + (long)k * MX_NZ;
    arg[1] = zd + (long)k * MX_NZ;
    arg[2] = zdd + (long)k * MX_NZ;
    res[0] = out + (long)k * MX_NNZ;
    if (MX(regressor_nz)(arg, res, iw, w, 0)) return k - first;
  }
  return count;
}
