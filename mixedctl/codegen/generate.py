"""Standalone C from the CasADi graphs: one source and one header, returned as data.

The CasADi ``CodeGenerator`` emits the functions (``<name>_M_mixed``, ``<name>_n``,
``<name>_x_dot``, ``<name>_controller``, ``<name>_jet``, ``<name>_matched``,
``<name>_rk4_step``), in groups that the library build compiles separately (``parts``); a
small hand-written part in plain C99 adds the reference evaluated in C
(``<name>_reference_jet``) and the closed-loop ``<name>_rollout_ws`` (caller-provided
workspace, thread-safe) with its fixed-array wrapper ``<name>_rollout``. No malloc, no printf,
no CasADi headers. CasADi's ``casadi_real`` and ``casadi_int`` stay overridable at compile
time (``-Dcasadi_int=int`` on small targets).
"""

from __future__ import annotations

import hashlib
import re
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import casadi as ca

from ..control.controller import Controller, count_operations
from ..control.deviation import feedforward_split
from ..control.loop_controllers import LoopController
from ..control.rk4 import rk4_increment_function, rk4_step_function
from ..model.description import RobotDescription
from ..model.parametric import PARAMETER_GROUPS, ParametricPlant, build_parametric_plant
from ..sampled.kinds import NAMES as KIND_NAMES
from ..sampled.kinds import build_kind
from ..sampled.layout import Layout
from ..sampled.plant import library_digest, loop_plant
from .batch_part import batch_part
from .c_chunks import emit_chunked
from .c_emit import emit_straight_line
from .c_math import header_precision, math_layer
from .c_templates import rollout_header, rollout_source
from .identity import identity_declarations, identity_fields, identity_source
from .parts import HOT_PART, Part, assemble, casadi_part
from .sampled_c import (
    SampledKind,
    Sensing,
    sampled_declarations,
    sampled_header,
    sampled_source,
)

__all__ = ["GeneratedCode", "generate_code", "silence_unused"]

# closed loops of at most this many operations get the whole RK4 step as one straight-line
# function (no stage loops, no stores between stages; 2R rollout about 2x faster than CasADi's
# functions); larger ones, bound by throughput rather than latency, evaluate the closed loop
# four times with CasADi's own operations in a chain of small functions (``c_chunks``: the same
# rounding as the Python loop, bitwise; fast to compile)
FUSE_LIMIT = 2000

_DEF = re.compile(r"^((?:CASADI_SYMBOL_EXPORT |static )[^(=;]*?\w+)\(([^)]*)\) \{$", re.M)


@dataclass(frozen=True)
class GeneratedCode:
    """Generated C, not yet written anywhere.

    Attributes:
        name: the robot name (symbol prefix).
        files: file name -> text (``<name>.c``, ``<name>.h``).
        interface: dimensions, orderings and the exported functions, for the manifest.
    """

    name: str
    files: dict[str, str]
    interface: dict[str, Any]


def silence_unused(source: str) -> str:
    """Add ``(void)p;`` for every parameter of every generated function definition.

    CasADi's functions take the full ``(arg, res, iw, w, mem)`` signature whether they use it
    or not; the casts keep ``-Wall -Wextra -Werror`` builds clean.
    """

    def repl(match: re.Match[str]) -> str:
        params = [p.strip() for p in match.group(2).split(",")]
        names = [re.findall(r"\w+", p)[-1] for p in params if p and p != "void"]
        if not names:
            return match.group(0)
        return match.group(0) + "\n  " + " ".join(f"(void){n};" for n in names)

    return _DEF.sub(repl, source)


def _functions(controller: Controller) -> tuple[dict[str, ca.Function], list[ca.Function]]:
    """The exported Functions (named ``<robot>_...`` by the model and controller).

    By role: ``M_mixed``, ``n``, ``x_dot``, ``controller``, ``closed_loop``, ``jet``,
    ``matched`` and ``rk4_step``; then the optional ones (the decoupling guard, the
    deviation realization's split). The header lists them in this order.

    The exported closed loop calls the controller and the plant instead of holding its own
    copy of the controller (the same operations: the rollout's closed loop is in the hot
    part, ``c_chunks``); CasADi emits the controller once for both and the RK4 step.
    """
    model = controller.model
    closed = _exported_closed_loop(controller)
    roles = {
        "M_mixed": model.f_M_mixed,
        "n": model.f_n,
        "x_dot": model.f_x_dot,
        "controller": controller.f_controller,
        "closed_loop": closed,
        "jet": controller.f_jet,
        "matched": controller.f_matched,
        "rk4_step": rk4_step_function(controller, closed),
    }
    optional = []
    if controller.f_decoupling is not None:  # the rollout's singular-configuration guard
        optional.append(controller.f_decoupling)
    if controller.realization == "deviation":  # feedforward in double, feedback on the drive
        optional += feedforward_split(controller)
    return roles, optional


def _sensing(controller: Controller) -> Sensing:
    """The elastic joints' stiffnesses and where ``p`` scales them (the torque sensors)."""
    desc = controller.model.desc
    elastic = tuple(desc.elastic_indices)
    return Sensing(elastic=elastic,
                   stiffness=tuple(float(desc.joints[i].stiffness or 0.0) for i in elastic),
                   p_stride=len(PARAMETER_GROUPS),
                   p_stiffness=PARAMETER_GROUPS.index("stiffness"))  # fmt: skip


def _sampled_functions(
    controller: Controller, plant_desc: RobotDescription | None
) -> tuple[ParametricPlant, list[LoopController]]:
    """The sampled-data loop's plant with run-time parameters and its controllers.

    The plant is the robot's, or ``plant_desc`` (``sampled/plant.py``). The exact controller
    comes first; the others are exported with the plant.
    """
    desc = controller.model.desc
    plant = build_parametric_plant(desc if plant_desc is None else loop_plant(desc, plant_desc))
    return plant, [build_kind(name, controller) for name in KIND_NAMES]


def _exported_closed_loop(controller: Controller) -> ca.Function:
    """``(X_dot, tau) = closed_loop(X, ref, gains)`` as calls of the controller and the plant."""
    model = controller.model
    n, length, nx = model.n_joints, controller.chain_length, model.n_state
    big_x = ca.MX.sym("X", controller.n_state)
    ref = ca.MX.sym("ref", n, length + 1)
    gains = ca.MX.sym("gains", n, length)
    tau, xi_dot = controller.f_controller(big_x[:nx], big_x[nx:], ref, gains)
    x_dot = model.f_x_dot(big_x[:nx], tau)
    return ca.Function(
        controller.f_closed_loop.name(),
        [big_x, ref, gains],
        [ca.vertcat(x_dot, xi_dot), tau],
        ["X", "ref", "gains"],
        ["X_dot", "tau"],
    )


def _signature(f: ca.Function) -> dict[str, Any]:
    return {
        "name": f.name(),
        "inputs": [
            {"name": f.name_in(i), "shape": [f.size1_in(i), f.size2_in(i)]} for i in range(f.n_in())
        ],
        "outputs": [
            {"name": f.name_out(i), "shape": [f.size1_out(i), f.size2_out(i)]}
            for i in range(f.n_out())
        ],
        "work": {
            "sz_arg": f.sz_arg(),
            "sz_res": f.sz_res(),
            "sz_iw": f.sz_iw(),
            "sz_w": f.sz_w(),
        },
    }


def generate_code(
    controller: Controller,
    *,
    precision: str = "double",
    plant_desc: RobotDescription | None = None,
) -> GeneratedCode:
    """Generate the C source and header of a robot's model and controller.

    Args:
        controller: the controller (its model and description inside).
        precision: ``double`` or ``float`` (the default ``casadi_real``).
        plant_desc: the sampled loop's plant as a description of its own, or ``None``: the
            robot's (``sampled/plant.py``).

    Returns:
        The files as text and the interface description.
    """
    if precision not in ("double", "float"):
        raise ValueError("precision must be 'double' or 'float'")
    name = controller.model.desc.name
    main, extras = _functions(controller)
    plant, kinds = _sampled_functions(controller, plant_desc)
    # the loop's plant and the other kinds' controllers and predictors (the exact one's
    # closed loop is already exported)
    sampled = [plant.f_x_dot, *(k.f for k in kinds[1:])]
    sampled += [k.predictor for k in kinds[1:] if k.predictor is not None]
    functions = [*main.values(), *extras, *sampled]
    options: dict[str, Any] = {"with_header": True, "casadi_real": precision, "verbose": False}
    gen = ca.CodeGenerator(f"{name}.c", options)  # the header: every exported function
    for f in functions:
        gen.add(f)
    with tempfile.TemporaryDirectory() as tmp:
        gen.generate(tmp + "/")
        header = header_precision((Path(tmp) / f"{name}.h").read_text(),
                                  single=precision == "float")  # fmt: skip
    # x_dot, controller, matched state, closed loop and RK4 step together: the last two call
    # the first two, and so do a large robot's inverse controller and its predictor (MX calls
    # of the matched state, the controller and x_dot, which CasADi would copy into any other
    # part: inversion.py)
    calling = [f for f in sampled if f.is_a("MXFunction")]
    groups = {"model": [main["M_mixed"], main["n"]],
              "controller": [main["x_dot"], main["controller"], main["closed_loop"],
                             main["matched"], main["rk4_step"], *extras, *calling],
              "jet": [main["jet"]],
              "sampled": [f for f in sampled if not f.is_a("MXFunction")]}  # fmt: skip
    parts = []
    for k, (label, fs) in enumerate(groups.items()):
        part = casadi_part(k + 1, label, name, fs, precision, sum(map(count_operations, fs)))
        parts.append(replace(part, source=silence_unused(part.source)))
    layout = Layout(n=controller.model.n_joints, ne=controller.model.n_elastic,
                    n_par=plant.nominal.size)  # fmt: skip
    dims = _dimensions(controller) | {
        "NP": plant.nominal.size,
        "NSC": layout.size,
        "NREAD": layout.n_read,
        "SAMPLED_NXI": max(1, *(k.xi_dim for k in kinds)),
    }
    used = (controller.f_closed_loop, controller.f_controller, *extras)
    work = {
        key: max(getattr(f, key)() for f in used) for key in ("sz_arg", "sz_res", "sz_iw", "sz_w")
    }
    d = dims
    closed_ops = count_operations(controller.f_closed_loop)
    fused = closed_ops <= FUSE_LIMIT
    if fused:  # the step's increment: the rollout adds it with compensated summation
        step = rk4_increment_function(controller).expand()
        h_input = step.index_in("h")
        fast = emit_straight_line(
            step,
            f"{name}_rk4_fast",
            input_ready=_step_readiness(step),
            small_inputs=[(h_input, 0)],
        )
    else:
        chunked = emit_chunked(controller.f_closed_loop, f"{name}_clx")
        work["sz_w"] = max(work["sz_w"], chunked.scratch)  # the chain's scratch is the step's w
        fast = chunked.source + _closed_loop_call(name)
    # the step's work, reference jets (3), last torque, xi_dot, h, the compensation and the
    # increment, RK4 stages (5), torque
    scratch = 3 * d["NREF"] + d["N"] + d["NXI"] + 1
    work["rollout_sz_w"] = work["sz_w"] + scratch + 7 * d["NS"] + d["N"]
    sampled_kinds = [SampledKind(function=k.f.name(), xi_dim=k.xi_dim, chains=k.chains,
                                 predictor=None if k.predictor is None else k.predictor.name(),
                                 windup=k.windup)
                     for k in kinds]  # fmt: skip
    # what the loop calls, as exported (the exact closed loop is the MX wrapper)
    called = [plant.f_x_dot, main["closed_loop"], *(k.f for k in kinds),
              *(k.predictor for k in kinds[1:] if k.predictor is not None)]  # fmt: skip
    sampled_work = _sampled_work(called)
    sensing = _sensing(controller)  # the torque sensors' tables, for both loops
    hot = (
        _hot_preamble(name, precision, guard="NRHO" in dims)
        + sampled_declarations(sampled_kinds, name)
        + rollout_source(name, dims, work, fast, fused=fused, guard=dims.get("NRHO", 0))
        + sampled_source(name, dims, sampled_kinds, sampled_work["work"], sensing, layout)
    )
    hot_part = Part(index=HOT_PART, label="rollout", ops=0 if fused else closed_ops, source=hot)
    parts.insert(0, hot_part)
    batch = None
    if precision == "double":  # the Monte Carlo loop (its lane sine is double precision)
        # the exact kind's predictor as the loop calls it (the exported MX closed loop,
        # expanded: its two functions' operations, as sampled_ws rounds them)
        lane_kinds = [replace(kinds[0], predictor=main["closed_loop"].expand()), *kinds[1:]]
        batch = batch_part(
            len(parts), name, dims, plant=plant, kinds=lane_kinds,
            sensing=sensing,
            preamble=_hot_preamble(name, precision),
            declarations=sampled_declarations(sampled_kinds, name), layout=layout,
        )  # fmt: skip
        parts.append(batch.part)
    source = assemble(parts)
    closing = header.rfind("#ifdef __cplusplus")
    extra = (
        rollout_header(name, dims, work, controller)
        + sampled_header(name, dims, layout)
        + (batch.header if batch is not None else "")
        + identity_declarations(name)
    )
    header = _header_guard(name, header[:closing] + extra + "\n" + header[closing:])
    # the library answers what it was built from (checked on load, see identity.py)
    content = hashlib.sha256(f"{source}\0{header}".encode()).hexdigest()
    fields = identity_fields(
        robot=name, description=library_digest(controller.model.desc, plant_desc),
        content=content, dims=dims,
        work=work,
    )  # fmt: skip
    source += f"\n#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == {HOT_PART}\n"
    source += identity_source(name, fields) + f"#endif /* part {HOT_PART} */\n"
    interface = {
        "content_sha256": content,
        "identity": fields,
        "dimensions": dims,
        "functions": [_signature(f) for f in functions],
        "rollout_work": work,
        "orderings": _orderings(controller),
        "parts": [
            {
                "index": p.index,
                "label": p.label,
                "ops": p.ops,
                "chained": p.chained,
                # what the library's build compiles (the size its compile order reads)
                "bytes": len(p.source) - p.unbuilt,
            }
            for p in parts
        ],
        "sampled": sampled_work | _sampled_interface(plant, kinds, layout),
    }
    if batch is not None:
        interface["batch"] = batch.interface
    return GeneratedCode(
        name=name, files={f"{name}.c": source, f"{name}.h": header}, interface=interface
    )


def _sampled_work(called: list[ca.Function]) -> dict[str, dict[str, int]]:
    """Work sizes of everything the sampled loop calls (arg and res arrays, iw, w)."""
    keys = ("sz_arg", "sz_res", "sz_iw", "sz_w")
    return {"work": {key: max(getattr(f, key)() for f in called) for key in keys}}


def _sampled_interface(
    plant: ParametricPlant, kinds: list[LoopController], layout: Layout
) -> dict[str, Any]:
    """What the sampled loops need: the controllers, ``p`` and ``sc``."""
    return {
        "kinds": [
            {
                "name": k.name,
                "function": k.f.name(),
                "L": k.chain_length,
                "xi_dim": k.xi_dim,
                "n_gains": k.n_gains,
                "chains": [list(c) for c in k.chains],
                "predictor": None if k.predictor is None else k.predictor.name(),
                "windup": k.windup,
            }
            for k in kinds
        ],
        "parameters": list(plant.names),
        "nominal": plant.nominal.tolist(),
        "sc": layout.manifest(),
    }


def _closed_loop_call(name: str) -> str:
    """``<name>_cl_fast``: one closed-loop evaluation by the chained functions of ``c_chunks``.

    Large closed loops are bound by throughput, not latency, so the straight-line rewrite buys
    little there; ``c_chunks`` evaluates the SX algorithm with CasADi's operations in its
    order, so the rollout's stages round exactly as the Python loop's (the scratch is the
    step's work array ``w``).
    """
    return f"""static void {name}_cl_fast(const casadi_real* X, const casadi_real* ref,
    const casadi_real* gains, casadi_real* X_dot, casadi_real* tau, casadi_int* iw,
    casadi_real* w) {{
  (void)iw;
  {name}_clx(X, ref, gains, X_dot, tau, w);
}}
"""


def _hot_preamble(name: str, precision: str, *, guard: bool = False) -> str:
    """What the rollout part needs when compiled alone: types, export macro, declarations."""
    decoupling = (
        f"int {name}_decoupling(const casadi_real** arg, casadi_real** res, casadi_int* iw,\n"
        "    casadi_real* w, int mem);\n"
        if guard
        else ""
    )
    return f"""{math_layer(single=precision == "float")}#ifndef casadi_int
#define casadi_int long long int
#endif
#ifndef CASADI_SYMBOL_EXPORT
#if defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
#define CASADI_SYMBOL_EXPORT __attribute__((visibility("default")))
#else
#define CASADI_SYMBOL_EXPORT
#endif
#endif
int {name}_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw,
    casadi_real* w, int mem);
{decoupling}"""


def _step_readiness(step: ca.Function) -> list[list[float]]:
    """When each input of ``rk4_step`` is known: the state last (it is the recurrence)."""
    early = [[-100.0] * step.numel_in(i) for i in range(1, step.n_in())]
    return [[0.0] * step.numel_in(0), *early]


def _header_guard(name: str, header: str) -> str:
    guard = f"MIXEDCTL_{name.upper()}_H"
    return f"#ifndef {guard}\n#define {guard}\n\n{header}\n#endif /* {guard} */\n"


def _dimensions(controller: Controller) -> dict[str, int]:
    model = controller.model
    n, length = model.n_joints, controller.chain_length
    return {
        "N": n,
        "NE": model.n_elastic,
        "NX": model.n_state,
        "NXI": controller.layout.dim,
        "NS": controller.n_state,
        "L": length,
        "NREF": n * (length + 1),
        "NGAINS": n * length,
    } | ({"NRHO": guard.nnz_out(0)} if (guard := controller.f_decoupling) is not None else {})


def _orderings(controller: Controller) -> dict[str, list[str]]:
    desc = controller.model.desc
    names = [j.name for j in desc.joints]
    el = [desc.joints[i].name for i in desc.elastic_indices]
    x = (
        [f"q[{j}]" for j in names]
        + [f"theta[{j}]" for j in el]
        + [f"qd[{j}]" for j in names]
        + [f"thetad[{j}]" for j in el]
    )
    return {
        "x": x,
        "xi": list(controller.layout.names),
        "tau": [f"tau[{j}]" for j in names],
        "q_mixed": [names[i] for i in controller.model.perm] + [f"theta[{j}]" for j in el],
    }
