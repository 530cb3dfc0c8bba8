"""One generated source for both precisions: the math layer of every part.

CasADi's C calls ``sin``, ``cos``, ``sqrt`` and writes ``2.*x``: with ``casadi_real`` =
``float`` on a Cortex-M4F every one of those is a double operation, each ``sin`` a software
double-precision routine of about a thousand instructions. The generated parts call
``mixedctl_sin`` and friends instead, and the layer below maps them:

* ``MIXEDCTL_SINGLE`` 0 (the default of a ``--precision double`` source): ``sin`` itself, so
  a double build is the same program as before, bit for bit;
* ``MIXEDCTL_SINGLE`` 1 (``-DMIXEDCTL_SINGLE=1``, or the default of a ``--precision float``
  source): ``casadi_real`` is ``float``, ``sqrt`` is ``sqrtf`` (one VSQRT.F32), and ``sin`` /
  ``cos`` are the layer's own single-precision functions. Those are the project's, not
  libm's, so a host build and a Cortex-M build of one source round every torque alike (bit
  for bit, with ``-ffp-contract=off``: newlib's and glibc's ``sinf`` differ in last bits), and
  they are short enough to inline (the compiler shares the reduction of a ``sin`` and ``cos``
  of one angle).

A build whose ``casadi_real`` disagrees with ``MIXEDCTL_SINGLE`` does not compile.
"""

from __future__ import annotations

import re

__all__ = ["MATH_FUNCTIONS", "header_precision", "math_layer", "route_math"]

# libm functions CasADi's operations call, each with its float variant
MATH_FUNCTIONS = (
    "sin",
    "cos",
    "tan",
    "sqrt",
    "fabs",
    "floor",
    "ceil",
    "exp",
    "log",
    "pow",
    "atan2",
    "asin",
    "acos",
    "atan",
    "tanh",
    "sinh",
    "cosh",
    "fmin",
    "fmax",
    "erf",
)
_CALL = re.compile(r"(?<![\w.])(" + "|".join(MATH_FUNCTIONS) + r")\(")
# CasADi's literals in expressions (OP_TWICE ``(2.*a)``, OP_INV ``(1./a)``): an integer
# literal converts exactly, so the double build is unchanged and the float one stays float
_LITERAL = re.compile(r"\((2|1)\.([*/])")

# Cephes' minimax polynomials for sinf/cosf on [-pi/4, pi/4] (S. Moshier), after a
# Cody-Waite reduction by pi/2 in three parts whose two roundings are recovered (r + lo):
# 1.3 units of 2^-24 at most, unbiased (tests/test_embedded.py). Beyond 1024 rad libm's (a
# joint angle never is there). No branch before the quadrant's choice, so that the compiler
# shares one reduction between the sin and the cos of one angle (2R controller: 296
# instructions on the M4F against 332 with two).
_SINCOS = r"""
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
"""


def math_layer(*, single: bool) -> str:
    """The layer's C text (guarded: once per translation unit), ``single`` its default."""
    funcs = [f for f in MATH_FUNCTIONS if f not in ("sin", "cos")]
    singles = "\n".join(f"#define mixedctl_{f} {f}f" for f in funcs)
    doubles = "\n".join(f"#define mixedctl_{f} {f}" for f in MATH_FUNCTIONS)
    return f"""#ifndef MIXEDCTL_MATH_LAYER
#define MIXEDCTL_MATH_LAYER
#include <math.h>
#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE {int(single)}
#endif
#if MIXEDCTL_SINGLE
#ifndef casadi_real
#define casadi_real float
#endif
{_SINCOS.strip()}
#define mixedctl_sin(x) mixedctl_sincosf((x), 0)
#define mixedctl_cos(x) mixedctl_sincosf((x), 1)
{singles}
#else
#ifndef casadi_real
#define casadi_real double
#endif
{doubles}
#endif
/* casadi_real must be float exactly when MIXEDCTL_SINGLE is 1 (-DMIXEDCTL_SINGLE=1 for a
   single-precision build of a double source) */
typedef char mixedctl_real_matches_single[
    sizeof(casadi_real) == (MIXEDCTL_SINGLE ? sizeof(float) : sizeof(double)) ? 1 : -1];
#endif
"""


def route_math(source: str, *, single: bool) -> str:
    """CasADi's C with its math calls and literals through the layer.

    The layer replaces the part's first ``#include <math.h>`` (every CasADi part has one);
    calls become ``mixedctl_<f>(`` and ``(2.*`` / ``(1./`` integer literals.
    """
    anchor = "#include <math.h>\n"
    if anchor not in source:
        raise ValueError("CasADi part without #include <math.h>: the math layer has no place")
    body = _LITERAL.sub(r"(\1\2", _CALL.sub(r"mixedctl_\1(", source))
    return body.replace(anchor, math_layer(single=single), 1)


def header_precision(header: str, *, single: bool) -> str:
    """The header with ``casadi_real`` chosen by ``MIXEDCTL_SINGLE``, as in the source.

    A firmware file that includes the header then agrees with the library on the type
    whichever way the build selects the precision.
    """
    block = f"#ifndef casadi_real\n#define casadi_real {'float' if single else 'double'}\n#endif\n"
    if block not in header:
        raise ValueError("CasADi header without its casadi_real default")
    return header.replace(
        block,
        f"""#ifndef MIXEDCTL_SINGLE
#define MIXEDCTL_SINGLE {int(single)} /* 1: single precision (-DMIXEDCTL_SINGLE=1) */
#endif
#ifndef casadi_real
#if MIXEDCTL_SINGLE
#define casadi_real float
#else
#define casadi_real double
#endif
#endif
""",
        1,
    )
