"""The single-precision controller against a double-precision plant.

A controller compiled in ``float`` runs on a microcontroller's FPU and drives a physical arm.
The ``--precision float`` library's rollout integrates its plant in float too, which measures
the simulator's rounding (the 2R tracks only to 5.5e-4 there, ``docs/roundoff.md``), not the
controller's. This loop keeps the two apart, as a drive has them:

* the controller graphs in C with ``casadi_real`` = ``float`` through the generated code's
  math layer (``codegen/c_math.py``: its own ``sinf``/``cosf``, float literals, no fused
  multiply-add): no double operation on the control path, and the operations a Cortex-M
  build of the library executes (``mixedctl.embedded`` checks the two bit for bit);
* the plant's rate and RK4 in double, the compensator state stored in float after every step
  (the firmware's integrator state), the torques handed over in float;
* or the plant in ``long double`` (``plant="long double"``) with the controller in double:
  the simulator's own rounding then stays below the controller's, which is what the 7E
  arm's round-off floor needed to be measured (``docs/roundoff.md``).

For the deviation realization the controller reads the plant state in deflection coordinates
(``controller.f_controller_y``), as a drive with joint torque sensors, or with two encoders
differenced in counts, has it; the direct realization reads ``x``. The controller is
evaluated at every RK4 stage (no sample and hold), so the run isolates its rounding.
"""

from __future__ import annotations

import ctypes
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..codegen.build import compile_shared, compiler_config
from ..codegen.c_math import route_math
from ..codegen.generate import silence_unused
from ..control.controller import Controller, count_operations
from ..control.coordinates import loop_state, plant_rate
from ..control.deviation import feedforward_split
from ..control.trajectory import Reference
from ..errors import NumericalFaultError
from .runtime import check_array, check_finite, check_time
from .simulate import SimulationResult, result_from_states

__all__ = ["FloatLoop", "build_float_loop", "run_float_loop"]

_DRIVER = """
#if MIXEDCTL_PART == 3
#include <float.h>
#include <math.h>
typedef long long int casadi_int;
typedef {real} ctl_real;
typedef {plant_real} plant_real;
#if {wide_plant} && LDBL_MANT_DIG <= DBL_MANT_DIG
#error "long double is no wider than double here: no precise plant on this compiler"
#endif
int {ctl}(const ctl_real** arg, ctl_real** res, casadi_int* iw, ctl_real* w, int mem);
int {plant}(const plant_real** arg, plant_real** res, casadi_int* iw, plant_real* w, int mem);
{ff_declaration}

/* Every buffer is the caller's (no static state: concurrent runs of one library are safe). */
static void rate(const plant_real* X, const double* ref, const ctl_real* g, plant_real* Xd,
                 double* tau, ctl_real* ctl_w, plant_real* plant_w, double* ff_w) {{
  ctl_real y[{nx}], xi[{nxi1}], rf[{nref}], tf[{n}], xid[{nxi1}];
  (void)ff_w; /* the feedforward's, where there is one */
  for (int i = 0; i < {nx}; ++i) y[i] = (ctl_real)(double)X[i]; /* as a sensor gives it */
  for (int i = 0; i < {nxi}; ++i) xi[i] = (ctl_real)X[{nx} + i];
  for (int i = 0; i < {nref}; ++i) rf[i] = (ctl_real)ref[i];
{feedforward}
  ctl_real* r[2] = {{tf, xid}};
  {ctl}(a, r, 0, ctl_w, 0);
  plant_real u[{n}];
  for (int i = 0; i < {n}; ++i) u[i] = (plant_real)(tau[i] = (double)tf[i]);
  const plant_real* pa[2] = {{X, u}};
  plant_real* pr[1] = {{Xd}};
  {plant}(pa, pr, 0, plant_w, 0);
  for (int i = 0; i < {nxi}; ++i) Xd[{nx} + i] = (plant_real)xid[i];
}}

/* RK4 of the closed loop in plant_real; refs holds the jets at t_k, t_k + h/2, t_k + h for
   every step (n_steps >= 1); X gets every step's state in double. Returns the number of
   steps done (less than n_steps: a non-finite state). */
int mixedctl_float_loop(int n_steps, double h_in, const double* X0, const double* refs,
                        const double* gains, double* X, double* tau, ctl_real* ctl_w,
                        plant_real* plant_w, double* ff_w) {{
  plant_real x[{ns}], next[{ns}], k1[{ns}], k2[{ns}], k3[{ns}], k4[{ns}], tmp[{ns}];
  const plant_real h = h_in;
  double t1[{n}];
  ctl_real g[{ng}];
  for (int i = 0; i < {ng}; ++i) g[i] = (ctl_real)gains[i];
  for (int i = 0; i < {ns}; ++i) X[i] = x[i] = X0[i];
  for (int k = 0; k < n_steps; ++k) {{
    const double* r0 = refs + 3 * k * {nref};
    rate(x, r0, g, k1, tau + k * {n}, ctl_w, plant_w, ff_w);
    for (int i = 0; i < {ns}; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    rate(tmp, r0 + {nref}, g, k2, t1, ctl_w, plant_w, ff_w);
    for (int i = 0; i < {ns}; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    rate(tmp, r0 + {nref}, g, k3, t1, ctl_w, plant_w, ff_w);
    for (int i = 0; i < {ns}; ++i) tmp[i] = x[i] + h * k3[i];
    rate(tmp, r0 + 2 * {nref}, g, k4, t1, ctl_w, plant_w, ff_w);
    int finite = 1;
    for (int i = 0; i < {ns}; ++i) {{
      next[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      if (i >= {nx}) next[i] = (ctl_real)next[i]; /* the compensator as stored */
      X[(k + 1) * {ns} + i] = (double)next[i];
      finite = finite && isfinite(X[(k + 1) * {ns} + i]);
    }}
    if (!finite) return k;
    for (int i = 0; i < {ns}; ++i) x[i] = next[i];
  }}
  rate(x, refs + (3 * n_steps - 1) * {nref}, g, k1, tau + n_steps * {n}, ctl_w, plant_w,
       ff_w);
  return n_steps;
}}
#endif
"""

_SINGLE = ("-O1", "-ffp-contract=off")  # as the target bench builds it: no fused multiply-add

_ALL_IN_CONTROLLER = "  const ctl_real* a[4] = {y, xi, rf, g};"

# The split controller: the feedforward of the reference in double, then the feedback in
# the controller's precision, fed the feedforward as it would arrive (rounded to ctl_real).
_FEEDFORWARD = """  double ffo[{nff}];
  const double* fa[1] = {{ref}};
  double* fr[4] = {{ffo, ffo + {nx}, ffo + {nx} + {nxi}, ffo + {nx} + {nxi} + {n}}};
  {ff}(fa, fr, 0, ff_w, 0);
  ctl_real ff[{nff}];
  for (int i = 0; i < {nff}; ++i) ff[i] = (ctl_real)ffo[i];
  const ctl_real* a[8] = {{y, xi, rf, g, ff, ff + {nx}, ff + {nx} + {nxi},
                          ff + {nx} + {nxi} + {n}}};"""


@dataclass(frozen=True)
class FloatLoop:
    """A loaded float-controller / double-plant library.

    Attributes:
        library: the loaded library (built in a private temporary folder, removed once
            loaded: the mapping stays valid).
        precision: the controller's ``float`` (or ``double``, to check the loop itself).
        n_state: closed-loop state dimension.
        n_ref: entries of one reference jet ``(N, L+1)``.
        work: sizes of the controller's, the plant's and the feedforward's work arrays
            (allocated per run).
        operations: scalar operations of the controller in ``precision`` (the feedback alone
            where the feedforward is split off).
        plant: the plant's C type (``double`` or ``long double``).
        built_for: the description's digest and the realization it was built for (a run of
            another controller is refused: its buffers and numbers would not fit).
    """

    library: ctypes.CDLL
    precision: str
    n_state: int
    n_ref: int
    work: tuple[int, int, int]
    operations: int
    plant: str = "double"
    built_for: str = ""


def _part(index: int, f: ca.Function, precision: str) -> str:
    """CasADi's C of ``f`` as the part ``index``.

    In float through the generated code's math layer (its own ``sinf``/``cosf``, float
    literals): the loop runs the controller a Cortex-M build of the library runs, operation
    for operation.
    """
    gen = ca.CodeGenerator(f"{f.name()}.c", {"casadi_real": precision, "with_header": False})
    gen.add(f)
    source = silence_unused(gen.dump())
    if precision == "float":
        source = route_math(source, single=True)
    return f"#if MIXEDCTL_PART == {index}\n{source}\n#endif\n"


def _identity(controller: Controller) -> str:
    return f"{controller.model.desc.digest()}:{controller.realization}"


def build_float_loop(
    controller: Controller,
    *,
    precision: str = "float",
    feedforward: str = "controller",
    plant: str = "double",
) -> FloatLoop:
    """Generate, compile and load the loop for ``controller`` (either realization).

    ``precision="double"`` builds the same loop with the controller in double: it must
    reproduce the plain graphs' RK4 (``simulate_reference``), which checks the loop itself.
    ``feedforward="double"`` (deviation realization) splits the controller
    (``control.deviation.feedforward_split``): the feedforward of the reference in double,
    as a planner or a host computes it with the reference jets, and only the feedback in
    ``precision``. ``plant="long double"`` integrates the plant (its rate, RK4 and state) in
    the C ``long double``, which separates the controller's rounding from the simulator's:
    the controller still reads the state rounded to double, as from a sensor. Refused
    (``BuildError``) where ``long double`` is no wider than ``double``.
    """
    if precision not in ("float", "double"):
        raise ValueError("precision must be 'float' or 'double'")
    if feedforward not in ("controller", "double"):
        raise ValueError("feedforward must be 'controller' or 'double'")
    if plant not in ("double", "long double"):
        raise ValueError("plant must be 'double' or 'long double'")
    if (
        plant == "long double"
        and ctypes.sizeof(ctypes.c_longdouble) != np.dtype(np.longdouble).itemsize
    ):  # the work array is allocated by NumPy
        raise ValueError("NumPy's longdouble is not this compiler's long double")
    model = controller.model
    n, nxi = model.n_joints, controller.layout.dim
    n_ref = n * (controller.chain_length + 1)
    # the controller that reads the loop's plant state
    ctl = (
        controller.f_controller if controller.f_controller_y is None else controller.f_controller_y
    )
    rate = plant_rate(controller)
    dims: dict[str, str | int] = {
        "real": precision,
        "plant": rate.name(),
        "plant_real": plant,
        "wide_plant": int(plant == "long double"),
        "nx": model.n_state,
        "nxi": nxi,
        "nxi1": max(1, nxi),
        "n": n,
        "nref": n_ref,
        "ng": n * controller.chain_length,
        "ns": controller.n_state,
        "feedforward": _ALL_IN_CONTROLLER,
        "ff_declaration": "",
    }
    source = _part(2, rate, plant)
    ff_work = 1
    if feedforward == "double":
        f_ff, ctl = feedforward_split(controller)
        dims["nff"] = model.n_state + 2 * nxi + n
        dims["ff"] = f_ff.name()
        dims["feedforward"] = _FEEDFORWARD.format(**dims)
        dims["ff_declaration"] = (
            f"int {f_ff.name()}(const double** arg, double** res, "
            "casadi_int* iw, double* w, int mem);"
        )
        source += _part(4, f_ff, "double")
        ff_work = f_ff.sz_w()
    dims["ctl"] = ctl.name()
    source = _part(1, ctl, precision) + source + _DRIVER.format(**dims)
    with tempfile.TemporaryDirectory(prefix="mixedctl-float-") as folder:
        c_file = Path(folder) / "float_loop.c"
        c_file.write_text(source)
        library = Path(folder) / "float_loop.so"
        parts = [(1, "-O1"), (2, "-O1"), (3, "-O2")] + [(4, "-O1")] * (feedforward == "double")
        flags: dict[int, tuple[str, ...]] = {1: _SINGLE} if precision == "float" else {}
        if plant == "long double":
            flags[2] = ("-include", "tgmath.h")  # sinl, cosl: the plant's trig in its type
        compile_shared(
            c_file, library, compiler_config(optimization="-O1"), parts=parts, part_flags=flags
        )
        lib = ctypes.CDLL(str(library))
    lib.mixedctl_float_loop.restype = ctypes.c_int
    return FloatLoop(
        library=lib,
        precision=precision,
        n_state=controller.n_state,
        n_ref=n_ref,
        work=(max(1, ctl.sz_w()), max(1, rate.sz_w()), ff_work),
        operations=count_operations(ctl),
        plant=plant,
        built_for=_identity(controller),
    )


def run_float_loop(
    loop: FloatLoop,
    controller: Controller,
    reference: Reference,
    gains: NDArray[np.float64],
    *,
    x0: NDArray[np.float64],
    xi0: NDArray[np.float64],
    step: float,
    t_final: float,
) -> SimulationResult:
    """Closed-loop run of the loop's controller on its plant (RK4, ``step`` [s]).

    Raises:
        NumericalFaultError: the state became non-finite (the step and time named).
        ValueError: ``loop`` was built for another controller, or ``t_final`` < ``step``.
    """
    if loop.built_for != _identity(controller):
        raise ValueError("this float loop was built for another controller")
    model = controller.model
    check_array(x0, name="x0", shape=(model.n_state,), dtype=np.float64)
    check_array(xi0, name="xi0", shape=(controller.n_state - model.n_state,), dtype=np.float64)
    shape = (model.n_joints, controller.chain_length)
    check_array(gains, name="gains", shape=shape, dtype=np.float64)
    for array, name in ((x0, "x0"), (xi0, "xi0"), (gains, "gains")):
        check_finite(array, name=name)
    step = check_time(step, name="step", positive=True)
    t_final = check_time(t_final, name="t_final", positive=True)
    steps = round(t_final / step)
    if steps < 1:
        raise ValueError(f"t_final {t_final} s is shorter than one step of {step} s")
    table = reference.table(controller.chain_length)
    t: NDArray[np.float64] = np.arange(steps + 1, dtype=np.float64) * step
    stages = np.stack([t[:-1], t[:-1] + 0.5 * step, t[1:]], axis=1).ravel()
    refs = np.ascontiguousarray(np.transpose(table.jet(stages), (0, 2, 1))).ravel()
    gains_c = np.ascontiguousarray(np.asarray(gains, dtype=np.float64).T).ravel()
    big_x = np.zeros((steps + 1, loop.n_state))
    tau = np.zeros((steps + 1, controller.model.n_joints))
    start_state = np.ascontiguousarray(loop_state(controller, x0, xi0))
    ctl_w = np.zeros(loop.work[0], dtype=np.float32 if loop.precision == "float" else np.float64)
    plant_w = np.zeros(
        loop.work[1], dtype=np.longdouble if loop.plant == "long double" else np.float64
    )
    ff_w = np.zeros(loop.work[2])
    start = time.perf_counter()
    done = loop.library.mixedctl_float_loop(
        ctypes.c_int(steps),
        ctypes.c_double(step),
        *(
            ctypes.c_void_p(a.ctypes.data)
            for a in (start_state, refs, gains_c, big_x, tau, ctl_w, plant_w, ff_w)
        ),
    )
    wall = time.perf_counter() - start
    if done < steps:
        raise NumericalFaultError(
            f"{controller.model.desc.source}: float loop stopped at step {done + 1} "
            f"(t = {(done + 1) * step:.6g} s): non-finite state"
        )
    q_des = table.jet(t, 0)[:, :, 0]
    return result_from_states(controller, t, big_x, tau, q_des, wall)
