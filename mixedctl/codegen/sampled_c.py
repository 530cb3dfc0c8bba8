"""Hand-written C99 of the sampled-data loop.

Plant, sampling, measurement model, controller, compensator update and saturation in one call.

Per controller period ``T`` (``k = 0 .. n_periods - 1``, ``t = t0 + k T``):

1. measure the true plant state ``x``: positions quantized to the encoder resolution
   (``floor(x / res + 1/2) res``, ``res = 0``: exact) plus Gaussian noise; an elastic joint's
   link position from its link encoder, or (``link_src`` 1) ``theta - tau_J / K`` from its
   joint torque sensor (``tau_J = K_p (theta - q) + offset`` of the plant's stiffness ``K_p``,
   quantized, noisy, through a first-order low-pass ``tau_alpha``; ``K`` the model's), or
   (``link_src`` 2) ``theta`` itself; velocities measured
   (true plus noise) or estimated (``alpha > 0``): ``v += alpha ((y - y_prev) / T - v)``,
   started from the true velocity; or (``estimator``) the whole state from the Kalman filter
   ``<name>_estimator_step`` (the model's RK4 prediction with the torque applied over the last
   period, corrected by ``L`` with the measured positions), started from the first
   measured positions at rest;
2. the reference jet at ``t`` and the chosen controller (exact, reduced, rigid, PD, inverse
   or passivity); with ``midpoint`` (exact, reduced and inverse) the controller is evaluated
   at the state and reference predicted ``(delay + 1/2) T`` ahead by one Euler step of its
   own closed loop, so that the held torque is the one of the middle of its hold (the plain
   hold's ``O(T)`` error, large because the linearizing torque is amplified by the
   high-order decoupling gain, becomes ``O(T^2)``);
3. the compensator over the period: the exact polynomial update of its chains with the top
   inputs held, or Euler (``control/discrete.py``, same operations in the same order);
4. the torque applied over the period: this sample's (or, with one sample of delay, the
   previous sample's; the first period applies its own), saturated;
5. the plant: ``n_sub`` RK4 steps of ``T / n_sub`` of ``x_dot_p(x, tau, p)``.

Noise comes from a SplitMix64 stream seeded by ``seed`` (Box-Muller pairs, cosine then sine),
so runs are deterministic; ``sim/sampled_loop.py`` mirrors it in Python.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..sampled.kinds import NAMES, c_kind_list
from ..sampled.layout import Fault, Layout, LinkSource, link_defines
from .c_instances import instantiate, template

__all__ = [
    "SampledKind",
    "Sensing",
    "c_ints",
    "chain_tables",
    "loop_prelude",
    "sampled_declarations",
    "sampled_header",
    "sampled_source",
    "sensing_tables",
]


@dataclass(frozen=True)
class SampledKind:
    """One selectable controller of the sampled loop.

    Attributes:
        function: the C symbol of its CasADi function ``(x, xi, ref, gains) -> (tau, xi_dot)``.
        xi_dim: compensator dimension.
        chains: ``(first index, length)`` of its integrator chains.
        predictor: the C symbol of its closed loop ``(X, ref, gains) -> (X_dot, tau)``
            (midpoint hold), or ``None``.
        windup: its ``xi[j]`` integrates joint ``j``'s error: held while torque ``j``
            saturates.
    """

    function: str
    xi_dim: int
    chains: tuple[tuple[int, int], ...]
    predictor: str | None = None
    windup: bool = False


def c_ints(values: Sequence[int]) -> str:
    """A C initializer of ints (``{0}`` for none: C99 has no empty initializer)."""
    return "{" + ", ".join(str(v) for v in values) + "}" if values else "{0}"


def chain_tables(prefix: str, chains: Sequence[tuple[tuple[int, int], ...]]) -> str:
    """The integrator chains of each kind, in kind order, as C tables.

    ``<prefix>_kind_chains`` (offsets of each kind's chains), ``<prefix>_chain_first`` and
    ``<prefix>_chain_len``.
    """
    first = [c[0] for k in chains for c in k]
    length = [c[1] for k in chains for c in k]
    offsets = [0]
    for k in chains:
        offsets.append(offsets[-1] + len(k))
    return (
        f"static const int {prefix}_kind_chains[{len(chains) + 1}] = {c_ints(offsets)};\n"
        f"static const int {prefix}_chain_first[] = {c_ints(first)};\n"
        f"static const int {prefix}_chain_len[] = {c_ints(length)};\n"
    )


def sampled_declarations(kinds: Sequence[SampledKind], name: str) -> str:
    """Declarations the hot part needs: the plant with parameters and every controller."""
    functions = [f"{name}_x_dot_p", *(k.function for k in kinds)]
    functions += [k.predictor for k in kinds if k.predictor is not None]
    return "".join(
        f"int {f}(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w,\n"
        "    int mem);\n"
        for f in dict.fromkeys(functions)
    )


def sampled_header(name: str, dims: dict[str, int], layout: Layout) -> str:
    """Header block: macros and the declarations of the sampled loop and the xi update."""
    p = name.upper()
    kinds = "".join(f"#define {p}_KIND_{k.upper()} {i}\n" for i, k in enumerate(NAMES))
    links = link_defines(name)
    return f"""
/* ----- sampled-data loop (mixedctl simulate --scenario; see manifest.json "sampled") -----
 * p [{p}_NP]: plant parameters (manifest "parameters"); sc [{p}_NSC]: the loop's settings
 * at the offsets {p}_SC_* (mixedctl/sampled/layout.py: one entry each for T .. estimator,
 * then res_q[N], res_theta[NE], tau_limit[N], tau_offset[NE], gain[NX][N + NE] row-major,
 * p_est[NP]); link_src one of {p}_LINK_*.
 * kind: one of {p}_KIND_* (manifest "kinds": jet order L, xi size, gains).
 * x_out [(n_periods+1) * {p}_NX] true plant states at the samples, tau_out
 * [n_periods * {p}_N] applied torques, read_out [n_periods * {p}_NREAD] (or NULL) what the
 * sensors read each period at the offsets {p}_READ_* (an entry no sensor reads is left as
 * the caller set it). fault[0]: {p}_FAULT_NONFINITE (fault[1]: the state
 * entry), _REFERENCE or _SETTINGS. Returns the completed periods. Scratch: iw, w of the
 * manifest's sampled work. */
#define {p}_NP {dims["NP"]}
{layout.c_defines(name)}{kinds}{links}#define {p}_SAMPLED_NXI {dims["SAMPLED_NXI"]}
int {name}_sampled_ws(int kind, const casadi_real* x0, const casadi_real* xi0,
    const casadi_real* p, const casadi_real* sc, unsigned long long seed, int n_pieces,
    int degree, const casadi_real* knots, const casadi_real* table,
    const casadi_real* gains, casadi_real t0, int n_periods, casadi_real* x_out,
    casadi_real* tau_out, casadi_real* read_out, int* fault, casadi_int* iw, casadi_real* w);

/* The exact controller's compensator over one controller period T, in place: the exact
 * polynomial update of its integrator chains with the top inputs held (exact != 0), or
 * Euler (exact = 0). xi_dot is the controller's output at the start of the period. */
void {name}_xi_update(casadi_real* xi, const casadi_real* xi_dot, casadi_real T, int exact);

/* The state estimator's step (control/estimator.py), in place: x_hat [{p}_NX] is predicted
 * over T with the torque tau [{p}_N] applied over it (n_sub RK4 steps of x_dot_p with the
 * model's parameters p_est [{p}_NP]), then corrected with the measured positions
 * y [{p}_N + {p}_NE] through the gain L [{p}_NX][{p}_N + {p}_NE] (row-major).
 * Scratch: iw, w of the manifest's sampled work. */
void {name}_estimator_step(casadi_real* x_hat, const casadi_real* y, const casadi_real* tau,
    const casadi_real* L, const casadi_real* p_est, casadi_real T, int n_sub, casadi_int* iw,
    casadi_real* w);
"""


@dataclass(frozen=True)
class Sensing:
    """What the loop's torque sensors need of the robot.

    Attributes:
        elastic: the joint index of every elastic joint (joint order).
        stiffness: the model's ``K`` of each [N m/rad or N/m].
        p_stride: entries of ``p`` per joint; p_stiffness: the stiffness factor's offset.
    """

    elastic: tuple[int, ...]
    stiffness: tuple[float, ...]
    p_stride: int
    p_stiffness: int


def sensing_tables(name: str, n: int, sensing: Sensing) -> str:
    """C tables of the elastic joints for the torque sensors."""
    stiff = ", ".join(repr(float(v)) for v in sensing.stiffness) or "1.0"
    is_el = [1 if i in sensing.elastic else 0 for i in range(n)]
    return (
        f"static const int {name}_link_of[] = {c_ints(sensing.elastic)};\n"
        f"static const int {name}_is_elastic[] = {c_ints(is_el)};\n"
        f"static const casadi_real {name}_stiffness[] = {{{stiff}}};\n"
    )


def loop_prelude(name: str, dims: dict[str, int], layout: Layout) -> dict[str, str]:
    """The macros every sampled-loop template reads: prefix, dimensions, settings, faults."""
    n, ne = dims["N"], dims["NE"]
    out = {
        "MX(s)": f"{name}_##s",
        "MX_N": str(n),
        "MX_NE": str(ne),
        "MX_NX": str(dims["NX"]),
        "MX_NPOS": str(n + ne),
        "MX_NE1": str(max(1, ne)),
        "MX_L": str(dims["L"]),
        "MX_NREF": str(dims["NREF"]),
    }
    out |= {f"MX_SC_{k.upper()}": str(v) for k, v in layout.offsets().items()}
    out |= {f"MX_READ_{k.upper()}": str(v) for k, v in layout.readings().items()}
    out["MX_NREAD"] = str(layout.n_read)
    out |= {f"MX_FAULT_{f.name}": str(int(f)) for f in Fault}
    out |= {f"MX_LINK_{s.name}": str(int(s)) for s in LinkSource}
    return out


def sampled_source(
    name: str,
    dims: dict[str, int],
    kinds: Sequence[SampledKind],
    work: dict[str, int],
    sensing: Sensing,
    layout: Layout,
) -> str:
    """``<name>_sampled_ws`` and its helpers (after ``<name>_desired_jet`` in the same part).

    The tables of this robot's kinds and elastic joints, then ``templates/sampled_loop.c``.
    """
    p = name.upper()
    nxi_max = max(1, *(k.xi_dim for k in kinds))
    table = ", ".join(k.function for k in kinds)
    predictors = ", ".join(k.predictor or "0" for k in kinds)
    windup = c_ints([int(k.windup) for k in kinds])
    prelude = loop_prelude(name, dims, layout) | {
        "MX_NXI": str(nxi_max),
        "MX_NS": str(dims["NX"] + nxi_max),
        "MX_NKINDS": str(len(kinds)),
        "MX_SZ_ARG": str(max(4, work["sz_arg"])),
        "MX_SZ_RES": str(max(2, work["sz_res"])),
        "MX_P_STRIDE": str(sensing.p_stride),
        "MX_P_STIFFNESS": str(sensing.p_stiffness),
    }
    tables = (
        f"typedef int (*{name}_fn)(const casadi_real** arg, casadi_real** res, casadi_int* iw,\n"
        "    casadi_real* w, int mem);\n"
        f"static const {name}_fn {name}_kind_fn[{len(kinds)}] = {{{table}}};\n"
        f"static const {name}_fn {name}_kind_pred[{len(kinds)}] = {{{predictors}}};\n"
        f"static const int {name}_kind_windup[{len(kinds)}] = {windup};\n"
        + chain_tables(name, [k.chains for k in kinds])
        + sensing_tables(name, dims["N"], sensing)
    )
    return (
        f"\n/* ===================== mixedctl: {name} sampled-data loop "
        f"===================== */\n#include <stdint.h>\n/* {p}: kinds "
        f"{c_kind_list()} */\n" + tables + instantiate(prelude, template("sampled_loop.c"))
    )
