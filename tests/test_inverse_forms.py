"""The inverse controller's two forms (``control/inversion.py``).

A small robot's inverse controller and predictor are one SX graph, as they always were; a
large robot's are MX Functions of calls of the matched state, the controller and ``x_dot``,
which the generated C places in the controller's part. Both forms are held here: their
numbers agree to the state's rounding, and the called form runs in the compiled sampled
loop, in its Python mirror and in the Monte Carlo lanes with the same bits (the 2R built with
the called form by lowering ``INLINE_OPS``).
"""

from __future__ import annotations

from dataclasses import replace

import casadi as ca
import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.control import inversion
from mixedctl.control.loop_controllers import LoopController
from mixedctl.control.prepare import Prepared, initial_q, prepare
from mixedctl.model.parametric import build_parametric_plant
from mixedctl.sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
from mixedctl.sampled.kinds import NAMES, build_kind, kind_gains
from mixedctl.sampled.scenario import parse_scenario
from mixedctl.sim.batch import run_lanes
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.sampled import run_compiled, sampled_python
from mixedctl.sim.simulate import at_rest_state

SCENARIO = {
    "rate": 1000, "plant_substeps": 3, "delay": 1, "encoders": {"link": 2**16, "motor": 2**12},
    "noise": {"q": 1e-5, "theta": 2e-5, "qd": 1e-3, "thetad": 2e-3}, "torque_limit": 25,
    "mismatch": {"link_mass": 0.1, "payload": {"mass": 1.5, "com": [0.5, 0.0, 0.0]}},
    "velocity": {"filter_hz": 200}, "seed": 7,
}  # fmt: skip


EPS = float(np.finfo(float).eps)


def _expanded(f: ca.Function) -> ca.Function:
    sx = f.expand()
    return ca.Function(f.name(), sx.sx_in(), ca.cse(sx.call(sx.sx_in())))


def test_small_robots_keep_one_graph_and_large_ones_call() -> None:
    small = prepare(ROBOTS_DIR / "5r_mixed.yaml").controller
    large = prepare(ROBOTS_DIR / "ur5_mixed.yaml").controller
    for c, kind in ((small, "SXFunction"), (large, "MXFunction")):
        f = inversion.inverse_function(c)
        assert f.is_a(kind) and inversion.inverse_predictor(c, f).is_a(kind)
    called = {g.name() for g in inversion.inverse_function(large).find_functions()}
    assert called == {large.f_matched.name(), large.f_controller.name()}


@pytest.mark.parametrize("robot", ["5r_mixed", "ur5_mixed"])
def test_the_called_form_agrees_with_the_graph(
    robot: str, rng: np.random.Generator, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Near the matched state along the reference: the torques agree to the spring torque of
    a few units in the last place of the motor position, ``8 K eps |x|`` (the graph simplifies
    ``(q + d) - q`` to ``d``; the calls read ``theta`` rounded, as a plant's state is;
    measured with one seed: 5R 8.8e-13 N m against a bound of 5.3e-12, UR5 5.8e-12 against
    1.1e-10)."""
    prep = prepare(ROBOTS_DIR / f"{robot}.yaml")
    c = prep.controller
    monkeypatch.setattr(inversion, "INLINE_OPS", 0)
    called = inversion.inverse_function(c)
    assert called.is_a("MXFunction")
    graph = _expanded(called)
    stiffness = max(j.stiffness or 0.0 for j in prep.desc.joints)
    for t in np.linspace(0.1, 0.9, 5) * prep.reference.duration:
        ref = np.asarray(prep.reference.jet(float(t), c.chain_length))
        x_d, _ = (np.asarray(v).ravel() for v in c.f_matched(ref[:, :-1]))
        x = x_d + 1e-3 * rng.standard_normal(x_d.size)
        xi = 1e-3 * rng.standard_normal(c.model.n_joints)
        gains = rng.standard_normal((c.model.n_joints, len(inversion.INVERSE_GAINS)))
        want, _ = (np.asarray(v).ravel() for v in graph(x, xi, ref, gains))
        got, e_q = (np.asarray(v).ravel() for v in called(x, xi, ref, gains))
        assert np.abs(got - want).max() <= 8 * stiffness * EPS * max(1.0, np.abs(x).max())
        assert np.array_equal(e_q, x_d[: c.model.n_joints] - x[: c.model.n_joints])


@pytest.fixture(scope="module")
def called_2r(
    tmp_path_factory: pytest.TempPathFactory,
) -> tuple[Prepared, CompiledRobot, LoopController]:
    """The 2R's library with the inverse controller in its called form (the lanes with the C
    library's sine, as the one-sample loop: ``test_montecarlo.py``)."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(inversion, "INLINE_OPS", 0)
        mp.setenv("CFLAGS", "-DMIXEDCTL_LANES_SCALAR_ROUNDING")
        prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
        robot, report = compiled_robot(prep, out_root=tmp_path_factory.mktemp("inv"), stem="arm")
        kind = build_kind("inverse", prep.controller)
    assert kind.f.is_a("MXFunction")
    assert kind.predictor is not None and kind.predictor.is_a("MXFunction")
    source = (report.directory / "arm2r.c").read_text()
    start = source.index("/* controller */")
    definition = source.index("CASADI_SYMBOL_EXPORT int arm2r_inverse_controller(")
    assert start < definition < source.index("#endif /* part", start)
    return prep, robot, kind


def test_called_form_compiled_loop_is_its_python_mirror(
    called_2r: tuple[Prepared, CompiledRobot, LoopController],
) -> None:
    prep, robot, kind = called_2r
    c = prep.controller
    sc = parse_scenario(SCENARIO, "t.yaml", n_joints=2)
    q0 = initial_q(prep.desc, prep.reference)
    x0, _ = at_rest_state(c, q0)
    one = LoopInputs(kind=NAMES.index("inverse"), xi0=np.zeros(kind.xi_dim),
                     sc=scenario_numbers(sc, prep.desc), table=prep.reference.table(c.chain_length),
                     gains=kind_gains("inverse", kind.chain_length, c, prep.poles, q0=q0),
                     n_periods=150)  # fmt: skip
    common = dict(x0=x0, p=plant_parameters(sc, prep.desc), seed=sc.seed)
    x_c, tau_c, done = run_compiled(robot, one, source="t", **common)
    x_p, tau_p = sampled_python(kind, build_parametric_plant(prep.desc).f_x_dot, one,
                                desc=prep.desc, **common)  # fmt: skip
    assert done == 150
    assert np.abs(x_c - x_p).max() <= 1e-12 * np.abs(x_p).max()
    assert np.abs(tau_c - tau_p).max() <= 1e-12 * max(1.0, np.abs(tau_p).max())
    # the lanes call the same C function: the same bits as the one-sample loop
    rng = np.random.default_rng(3)
    p = common["p"]
    params = p[None, :] * (1.0 + 0.05 * rng.standard_normal((5, p.size)))
    loop = replace(one, n_periods=300, n_bins=3)
    batch = run_lanes(robot, loop, x0=np.repeat(x0[None], 5, 0), params=params,
                      seeds=[1, 2, 3, 4, 5], trajectories=True)  # fmt: skip
    assert batch.x is not None
    for s in range(5):
        x, _, _ = run_compiled(robot, loop, x0=x0, p=params[s], seed=s + 1, source="t")
        assert np.array_equal(x, batch.x[s])
