"""Layer 5 on every path: the compiled rollout is as exact as the Python loop over the graphs.

The fused straight-line RK4 step (closed loops of at most ``FUSE_LIMIT`` operations) is tested
three ways against the plain CasADi ``rk4_step``: the mean of its per-step difference over many
states is zero within its statistical error (no rounding bias); the closed loop's deviation
from the linear error dynamics stays within ``COMPILED_RATIO`` times the Python loop's at every
step from 4e-4 to 2.5e-5 (a per-step bias grows like 1/h); and one step agrees to round-off.
Larger closed loops call CasADi's own function, which rounds as the CasADi VM does: their
rollout equals the Python loop's to a few units in the last place.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from helpers import Build, planar_data
from long_double import long_double_available, long_double_function

from mixedctl.codegen.generate import FUSE_LIMIT
from mixedctl.control.controller import count_operations
from mixedctl.control.prepare import Prepared, initial_q, prepare
from mixedctl.control.rk4 import rk4_step_function
from mixedctl.sim.rollout import compiled_robot, compiled_simulator, simulate_compiled
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.simulate import at_rest_state, matched_state, simulate_reference
from mixedctl.sim.verify import check_paths, path_problems

EPS = float(np.finfo(float).eps)


def _planar(pattern: str, seed: int, gravity: list[float]) -> dict[str, Any]:
    """A random planar arm (rotors on every link, so S_EE is full) with a reference motion."""
    n = len(pattern)
    return {
        **planar_data(pattern, seed=seed, gravity=tuple(gravity)),
        "name": f"arm_{pattern.lower()}",
        "controller": {"poles": -10},
        "trajectory": {"start": [0.3] * n, "goal": [0.3 + 0.2 * (k + 1) for k in range(n)],
                       "duration": 1},
    }  # fmt: skip


def _cylindrical() -> dict[str, Any]:
    """DH arm: yaw (elastic), lift (prismatic, rigid), radial (prismatic, elastic), gravity."""

    def link() -> dict[str, Any]:  # a fresh dict each time: yaml would write an alias
        return {"mass": 3, "com": [0, 0, -0.1], "inertia": [0.02, 0.02, 0.01, 0, 0, 0]}

    return {
        "name": "cyl",
        "kinematics": "dh",
        "gravity": [0, 0, -9.81],
        "joints": [
            {"name": "yaw", "type": "revolute", "elastic": True, "stiffness": 3000, "d": 0.3,
             "link": link(), "motor": {"rotor_inertia": 2e-4, "gear_ratio": 50}},
            {"name": "lift", "type": "prismatic", "elastic": False, "alpha": "-pi/2", "d": 0.2,
             "link": link(),
             "motor": {"rotor_inertia": 1e-4, "gear_ratio": 200, "rotor_mass": 0.5}},
            {"name": "radial", "type": "prismatic", "elastic": True, "stiffness": 20000,
             "d": 0.3, "link": link(),
             "motor": {"rotor_inertia": 1e-4, "gear_ratio": 300, "rotor_mass": 0.4}},
        ],
        "controller": {"poles": -10},
        "trajectory": {"start": [0.1, 0.1, 0.2], "goal": [0.6, 0.2, 0.3], "duration": 1},
    }  # fmt: skip


RANDOM = {
    "planar_er": _planar("ER", 1, [0, 0, 0]),
    "planar_er_gravity": _planar("ER", 3, [0, -9.81, 0]),
    "planar_rre_gravity": _planar("RRE", 2, [0, -9.81, 0]),
    "cylindrical_prismatic_elastic": _cylindrical(),
}
FUSED = ["2r_mixed", "scara_prismatic", *RANDOM]
UNFUSED = ["3r_elbow", "5r_mixed"]


@pytest.fixture(scope="module")
def built(
    tmp_path_factory: pytest.TempPathFactory, shipped: Build, shipped_out: Path
) -> dict[str, tuple[Prepared, CompiledRobot]]:
    # the random arms' descriptions per worker, their builds in the run's shared folder (a
    # worker that finds one built under its lock does not generate it again)
    root = tmp_path_factory.mktemp("exactness")
    shared = shipped_out.parent / "exactness"
    out: dict[str, tuple[Prepared, CompiledRobot]] = {}
    for name in [*FUSED, *UNFUSED]:
        if name not in RANDOM:
            out[name] = shipped(name)
            continue
        path = root / f"{name}.yaml"
        path.write_text(yaml.safe_dump(RANDOM[name]))
        prep = prepare(path)
        robot, _ = compiled_robot(prep, out_root=shared, stem=name)
        out[name] = (prep, robot)
    return out


def test_fusion_split_is_as_assumed(built: dict[str, tuple[Prepared, CompiledRobot]]) -> None:
    for name, (prep, _) in built.items():
        fused = count_operations(prep.controller.f_closed_loop) <= FUSE_LIMIT
        assert fused == (name in FUSED), name


def _step_differences(prep: Prepared, robot: CompiledRobot, h: float) -> np.ndarray:
    """(fused step - CasADi step) / (eps |X_next|) along a tracking run, NaN near zero."""
    x0, xi0 = matched_state(prep.controller, prep.reference)
    n_steps = 3000
    table = prep.reference.table(robot.dims["L"])
    run = robot.rollout(
        np.concatenate([x0 + 1e-3, xi0]), table=table, gains=prep.gains,
        t0=0.0, h=h, n_steps=n_steps,
    )  # fmt: skip
    assert run.fault is None
    t = np.arange(n_steps) * h

    def jets(times: np.ndarray) -> np.ndarray:
        return np.hstack([robot.reference_jet(table=table, t=float(s)) for s in times])

    step = rk4_step_function(prep.controller).map(n_steps)
    gains = ca.repmat(ca.DM(prep.gains), 1, n_steps)
    x_next, _ = step(run.X[:-1].T, jets(t), jets(t + h / 2), jets(t + h), gains, h)
    reference = np.asarray(x_next).T
    assert reference.shape == run.X[1:].shape
    scale = np.abs(reference)
    significant = scale > 1e-3 * scale.max(axis=0)
    return np.where(significant, (run.X[1:] - reference) / (EPS * np.where(scale > 0, scale, 1)),
                    np.nan)  # fmt: skip


def _assert_unbiased(d: np.ndarray, robot: CompiledRobot, what: str) -> None:
    """Per state entry (columns of ``d``, NaN where not significant), the mean of its per-step
    rounding error is zero within 5 standard errors."""
    names = robot.manifest["orderings"]["x"] + robot.manifest["orderings"]["xi"]
    for i, label in enumerate(names):
        col = d[:, i][~np.isnan(d[:, i])]
        if col.size < 100:
            continue
        mean, sem = col.mean(), col.std() / np.sqrt(col.size)
        assert abs(mean) <= 5 * sem + 1e-3, f"{what} {label}: mean {mean:+.3f} +- {sem:.3f}"


@pytest.mark.parametrize("name", FUSED)
def test_fused_step_rounding_is_unbiased(
    built: dict[str, tuple[Prepared, CompiledRobot]], name: str
) -> None:
    """Mean per-step difference zero within 5 standard errors, entry by entry.

    Before the fix the 2R's positions were biased by -0.06 units (4 standard errors at 1000
    samples): the recurrence was computed as ``(15 X + h S) * 0.0666...``.
    """
    prep, robot = built[name]
    d = _step_differences(prep, robot, 1e-4)
    _assert_unbiased(d, robot, name)
    # one step agrees with the graphs to round-off (in units of eps |X_next|)
    assert np.nanmedian(np.abs(d)) <= 1.0


@pytest.mark.parametrize("name", FUSED)
def test_compiled_deviation_flat_in_step(
    built: dict[str, tuple[Prepared, CompiledRobot]], name: str
) -> None:
    """verify's check on the compiled rollout at 4e-4 .. 2.5e-5 (0.5 s, from rest)."""
    prep, robot = built[name]
    q_ref = np.array(prep.reference.start, dtype=float)
    checks = check_paths(
        prep.controller, prep.gains, q0=q_ref + 0.05, q_ref=q_ref,
        steps=[4e-4, 1e-4, 2.5e-5], t_final=0.5,
        simulators={"python": None, "compiled": compiled_simulator(prep, robot)},
    )  # fmt: skip
    assert path_problems(checks, tol=1e-8) == []


@pytest.mark.parametrize("name", UNFUSED)
def test_unfused_rollout_rounds_as_the_python_loop(
    built: dict[str, tuple[Prepared, CompiledRobot]], name: str
) -> None:
    prep, robot = built[name]
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    kw: dict[str, Any] = {"x0": x0, "xi0": xi0, "step": 1e-4, "t_final": 0.1}
    compiled = simulate_compiled(prep, robot, **kw)
    python = simulate_reference(prep.controller, prep.reference, prep.gains, **kw)
    big = np.hstack([python.x, python.xi])
    diff = np.abs(np.hstack([compiled.x, compiled.xi]) - big)
    assert np.all(diff <= 4 * EPS * np.abs(big).max(axis=0)), diff.max()


def test_verify_cli_checks_the_compiled_path(tmp_path: Path) -> None:
    import json
    from contextlib import redirect_stdout
    from io import StringIO

    from mixedctl.cli import main

    path = tmp_path / "er.yaml"
    path.write_text(yaml.safe_dump(RANDOM["planar_er"]))
    buf = StringIO()
    with redirect_stdout(buf):
        code = main(["verify", str(path), "--json", "--t-final", "0.3", "--out",
                     str(tmp_path / "gen")])  # fmt: skip
    data = json.loads(buf.getvalue())
    assert code == 0 and data["passed"], data
    assert {(c["path"], c["step"]) for c in data["checks"]} == {
        (p, s) for p in ("python", "compiled") for s in (1e-4, 2.5e-5)
    }


@pytest.mark.skipif(not long_double_available(), reason="long double is no wider than double")
@pytest.mark.parametrize("name", FUSED)
def test_per_step_rounding_is_unbiased_on_both_paths(
    built: dict[str, tuple[Prepared, CompiledRobot]], name: str
) -> None:
    """Each path's step against the same step in long double (2,048x finer), from the states
    of one run: the mean rounding error, in units of eps |X_next|, is zero within 5 standard
    errors for every state entry, on the compiled path and on the Python loop's graphs alike.

    The deviation from the linear error dynamics grows with the step count as unbiased
    rounding does: about 3.5-4x from h = 4e-4 to 2.5e-5 (16x the steps, sqrt(16) = 4) on DH
    arms with a prismatic joint; a per-step bias would grow 16x. Measured means here: at most
    3.3 standard errors (0.02 units), the two paths' the same to 0.001 units.
    """
    prep, robot = built[name]
    h, n_steps = 1e-4, 3000
    x0, xi0 = matched_state(prep.controller, prep.reference)
    table = prep.reference.table(robot.dims["L"])
    run = robot.rollout(np.concatenate([x0 + 1e-3, xi0]), table=table, gains=prep.gains, t0=0.0,
                        h=h, n_steps=n_steps)  # fmt: skip
    assert run.fault is None
    f = rk4_step_function(prep.controller)
    exact_step = long_double_function(f)
    t = np.arange(n_steps) * h
    jets = [[robot.reference_jet(table=table, t=float(s)) for s in times]
            for times in (t, t + h / 2, t + h)]  # fmt: skip
    gains = ca.repmat(ca.DM(prep.gains), 1, n_steps)
    python = np.asarray(f.map(n_steps)(run.X[:-1].T, *(np.hstack(j) for j in jets), gains, h)[0]).T
    exact = np.array([exact_step(run.X[k], jets[0][k], jets[1][k], jets[2][k], prep.gains, h)[0]
                      for k in range(n_steps)])  # fmt: skip
    scale = np.abs(exact).astype(float)
    significant = scale > 1e-3 * scale.max(axis=0)
    for path, states in (("compiled", run.X[1:]), ("python", python)):
        units = (states.astype(np.longdouble) - exact) / (EPS * np.where(scale > 0, scale, 1))
        _assert_unbiased(np.where(significant, units.astype(float), np.nan), robot,
                         f"{name} {path}")  # fmt: skip


def test_compensated_sum_carries_what_each_sum_rounds_away() -> None:
    """20,000 increments of 1e-9 on a state of 1e3: the plain sum drifts by tens of units
    in the last place, the compensated one stays within one of the exact sum (math.fsum)."""
    import math

    from mixedctl.control.rk4 import compensated_add

    rng = np.random.default_rng(4)
    steps = rng.uniform(0.0, 2e-9, (20000, 3))
    x0 = np.array([1e3, -2e3, 0.5])
    plain, kahan, carry = x0.copy(), x0.copy(), np.zeros(3)
    for dx in steps:
        plain = plain + dx
        kahan, carry = compensated_add(kahan, carry, dx)
    exact = np.array([math.fsum([x0[j], *steps[:, j]]) for j in range(3)])
    ulp = np.spacing(np.abs(exact))
    assert np.all(np.abs(kahan - exact) <= ulp)
    assert np.all(np.abs(plain - exact)[:2] > 10 * ulp[:2])  # measured 25 and 18 units
