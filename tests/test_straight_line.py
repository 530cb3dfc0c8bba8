"""Layer 4: the latency-aware straight-line C of the rollout against the CasADi graphs."""

from __future__ import annotations

import ctypes
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from helpers import ROBOTS_DIR, SHIPPED, Build

from mixedctl.codegen.build import compile_shared, compiler_config
from mixedctl.codegen.c_emit import emit_schedule, emit_straight_line
from mixedctl.codegen.c_schedule import schedule
from mixedctl.codegen.generate import FUSE_LIMIT
from mixedctl.control.controller import count_operations
from mixedctl.control.prepare import initial_q, prepare
from mixedctl.control.rk4 import rk4_step_function
from mixedctl.control.trajectory import through_waypoints
from mixedctl.sim.rollout import simulate_compiled
from mixedctl.sim.simulate import at_rest_state, simulate_reference


def _compile(
    f: ca.Function,
    tmp: Path,
    *,
    small_inputs: list[tuple[int, int]] | None = None,
    apply_shared_factors: bool | None = None,
) -> ctypes.CDLL:
    """``void call(in pointers, out pointers)`` around the straight-line C of ``f``.

    ``apply_shared_factors`` ``None`` takes the emitter's choice, otherwise that variant.
    """
    args = [f"in[{i}]" for i in range(f.n_in())] + [f"out[{i}]" for i in range(f.n_out())]
    small = small_inputs or []
    if apply_shared_factors is None:
        body = emit_straight_line(f, "fast", small_inputs=small)
    else:
        plan = schedule(f, small_inputs=small, apply_shared_factors=apply_shared_factors)
        sizes = [f.numel_out(i) for i in range(f.n_out())]
        body = emit_schedule(plan, "fast", n_in=f.n_in(), out_sizes=sizes)
    source = "\n".join(
        [
            "typedef double casadi_real;",
            "#include <math.h>",
            body,
            "void call(const casadi_real** in, casadi_real** out);",
            "void call(const casadi_real** in, casadi_real** out) {",
            f"  fast({', '.join(args)});",
            "}",
        ]
    )
    (tmp / "fast.c").write_text(source)
    lib = tmp / "libfast.so"
    compile_shared(tmp / "fast.c", lib, compiler_config())  # the project's -Werror flags
    return ctypes.CDLL(str(lib))


def _call(lib: ctypes.CDLL, f: ca.Function, args: list[np.ndarray]) -> list[np.ndarray]:
    p = ctypes.POINTER(ctypes.c_double)
    ins = [np.asfortranarray(a, dtype=float).ravel(order="F") for a in args]
    outs = [np.zeros(f.numel_out(i)) for i in range(f.n_out())]
    in_ptrs = (p * len(ins))(*[a.ctypes.data_as(p) for a in ins])
    out_ptrs = (p * len(outs))(*[a.ctypes.data_as(p) for a in outs])
    lib.call(in_ptrs, out_ptrs)
    return outs


def _random_args(f: ca.Function, rng: np.random.Generator) -> list[np.ndarray]:
    args = []
    for i in range(f.n_in()):
        scale = {"h": 1e-3, "gains": 10.0}.get(f.name_in(i), 0.5)
        v = rng.uniform(-1, 1, (f.size1_in(i), f.size2_in(i))) * scale
        args.append(np.abs(v) + 1e-4 if f.name_in(i) == "h" else v)
    return args


def test_schedule_folds_constants_and_adds_the_latest_term_last() -> None:
    x, y, z = ca.SX.sym("x"), ca.SX.sym("y"), ca.SX.sym("z")
    # CasADi keeps every constant factor: 5 * (0.25 * (x + y)) * y + (z + z)
    f = ca.Function("f", [x, y, z], [5 * (0.25 * (x + y)) * y + (z + z), z / (x + y)])
    plan = schedule(f, input_ready=[[0.0], [0.0], [100.0]])
    nodes = plan.nodes
    ops = [n for n in nodes if n.op not in ("input", "const")]
    assert len(ops) <= count_operations(f)  # z + z and 5 * 0.25 cost nothing
    # constant factors are folded: never a constant times a constant times something
    for n in ops:
        if n.op == "mul" and nodes[n.args[0]].op == "const":
            inner = nodes[n.args[1]]
            assert not (inner.op == "mul" and nodes[inner.args[0]].op == "const")
    # the late z (ready at 100) goes into the last addition, not through a product
    (z_node,) = [k for k, n in enumerate(nodes) if n.op == "input" and n.source == (2, 0)]
    assert any(n.op == "add" and z_node in n.args for n in ops)
    # z / (x + y): the divisor is early, so the quotient is z times a precomputed reciprocal
    last = nodes[plan.outputs[1][2]]
    assert last.op == "mul" and z_node in last.args
    assert plan.critical_path() <= 100.0 + 2 * 4.0


def test_stage_angles_by_angle_addition(tmp_path: Path) -> None:
    """sin/cos of ``x + h v`` reuse sin/cos of ``x``: two small-angle polynomials, no libm."""
    x, v, h = ca.SX.sym("x"), ca.SX.sym("v"), ca.SX.sym("h")
    shifted = x + h * v
    f = ca.Function("f", [x, v, h], [ca.vertcat(ca.sin(x), ca.sin(shifted), ca.cos(shifted))])
    ops = [n.op for n in schedule(f, small_inputs=[(2, 0)]).nodes]
    assert ops.count("sin") == 1 and ops.count("cos") == 1, ops
    assert ops.count("sin_small") == 1 and ops.count("cosm1_small") == 1, ops
    # without a small step size, or for an increment that is not a multiple of it: libm
    assert [n.op for n in schedule(f).nodes].count("sin") == 2
    g = ca.Function("g", [x, v, h], [ca.vertcat(ca.sin(x), ca.sin(x + v + h * v))])
    assert [n.op for n in schedule(g, small_inputs=[(2, 0)]).nodes].count("sin") == 2
    lib = _compile(f, tmp_path, small_inputs=[(2, 0)])
    for args in [(0.3, 2.0, 1e-4), (-2.9, 50.0, 1e-3), (1.0, 1.0, 0.0624), (1.0, 1.0, 0.0626),
                 (0.5, -3.0, 1.0), (3.0, 1e3, 1.0), (1e-9, 1e-9, 1e-9)]:  # fmt: skip
        expected = np.asarray(f(*args)).ravel()
        got = _call(lib, f, [np.array([[a]]) for a in args])[0]
        assert np.abs(got - expected).max() <= 4e-16 * max(1.0, np.abs(expected).max()), args


def test_folded_factors_stay_finite(tmp_path: Path) -> None:
    """Constant factors multiplied symbolically must not overflow (found on planar RREE)."""
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    big = (1e80 * x) * (1e80 * y)  # a folded factor of 1e160, beyond the allowed range
    f = ca.Function("f", [x, y], [big * 1e-150, big / (1e-300 * x)])
    lib = _compile(f, tmp_path)
    for args in [(2.0, 3.0), (-0.5, 1e-3)]:
        expected = np.asarray(f(*args)).ravel()
        got = _call(lib, f, [np.array([[a]]) for a in args])[0]
        assert np.all(np.isfinite(got))
        assert np.abs(got - expected).max() <= 1e-15 * np.abs(expected).max(), args


def test_schedule_rejects_unknown_operations() -> None:
    x = ca.SX.sym("x")
    f = ca.Function("f", [x], [ca.fmin(x, 1.0)])
    with pytest.raises(NotImplementedError):
        schedule(f)


@pytest.mark.parametrize("robot", SHIPPED)
def test_straight_line_equals_graphs(robot: str, tmp_path: Path, rng: np.random.Generator) -> None:
    """Closed loop (every robot) and fused RK4 step (small ones), both ways of treating
    shared factors: 1e-12 of the output scale."""
    c = prepare(ROBOTS_DIR / robot).controller
    functions = [c.f_closed_loop]
    if count_operations(c.f_closed_loop) <= FUSE_LIMIT:
        functions.append(rk4_step_function(c).expand())
    for k, (f, applied) in enumerate((f, a) for f in functions for a in (False, True)):
        (tmp_path / str(k)).mkdir()
        small = [(f.index_in("h"), 0)] if "h" in f.name_in() else []
        lib = _compile(f, tmp_path / str(k), small_inputs=small, apply_shared_factors=applied)
        worst = 0.0
        for _ in range(100):
            args = _random_args(f, rng)
            expected = [np.asarray(o).ravel(order="F") for o in f.call(args)]
            for e, g in zip(expected, _call(lib, f, args), strict=True):
                worst = max(worst, float(np.abs(g - e).max()) / max(1.0, float(np.abs(e).max())))
        assert worst < 1e-12, (f.name(), worst)


@pytest.mark.parametrize("robot", SHIPPED)
def test_compiled_rollout_equals_python_loop_every_robot(robot: str, shipped: Build) -> None:
    """Both rollout variants (fused step, four stage calls) against the reference loop."""
    prep, compiled = shipped(robot[:-5])
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    kw = {"x0": x0, "xi0": xi0, "step": 1e-3, "t_final": 0.2}
    fast = simulate_compiled(prep, compiled, **kw)
    slow = simulate_reference(prep.controller, prep.reference, prep.gains, **kw)
    assert np.abs(fast.x - slow.x).max() < 1e-10 * max(1.0, np.abs(slow.x).max())
    assert np.abs(fast.tau - slow.tau).max() < 1e-10 * np.abs(slow.tau).max()


@pytest.mark.parametrize("robot", ["2r_mixed.yaml", "5r_mixed.yaml"])
def test_reference_jet_in_c(robot: str, shipped: Build) -> None:
    """The C jet performs the Python table evaluation's operations: equal to the last bits,
    at the ends, inside every sub-piece on both sides of its middle, and held outside."""
    prep, compiled = shipped(robot[:-5])
    length = compiled.dims["L"]
    # the unrolled path (degree 2L + 1), and the loops: degree 33 (order 16) through waypoints
    n = prep.desc.n_joints
    rng = np.random.default_rng(3)
    waypoints = through_waypoints(points=rng.uniform(-1, 1, (4, n)), times=[0.0, 0.4, 1.1, 1.5],
                                  order=16)  # fmt: skip
    for reference in (prep.reference, prep.reference.time_scaled(0.37), waypoints):
        table = reference.table(length)
        duration = reference.duration
        times = [-1.0, 0.0, 1e-3, duration / 8, 0.3 * duration, 0.5 * duration, 0.77 * duration,
                 duration - 1e-9, duration, 2 * duration, *reference.knots]  # fmt: skip
        expected = table.jet(np.array(times))
        scale = np.abs(table.jet(np.linspace(0, duration, 801))).max(axis=0)
        for t, want in zip(times, expected, strict=True):
            got = compiled.reference_jet(table=table, t=t)
            assert np.all(np.abs(got - want) <= 1e-15 * scale), (t, np.abs(got - want) / scale)
            if not 0.0 < t < duration:
                assert np.all(got[:, 1:] == 0.0), t


def test_exact_float_helpers() -> None:
    from mixedctl.codegen.exact_float import exact_quotient

    assert exact_quotient(3.0, 4.0) == 0.75 and exact_quotient(1.0, 6.0) is None
    assert exact_quotient(1.0, 1 / 15) is None  # the fold behind the 1/h bias
    assert exact_quotient(1e308, 1e-10) is None  # overflow
