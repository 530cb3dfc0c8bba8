"""The deviation realization: exact differences, the same controller, less round-off.

``split_evaluate`` against the graphs it transforms; the deviation controller against the
direct one at random points (arms with constant and with configuration-dependent ``S``); the
closed loop of a planar all-elastic arm from the matched start (pure round-off) in both; the
description key; and the compiled path through ``verify``.
"""

from __future__ import annotations

import json
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, planar_data, wrist_data

from mixedctl.cli import main
from mixedctl.control.controller import build_controller
from mixedctl.control.coordinates import to_deflection
from mixedctl.control.deviation import feedforward_split, split_evaluate, with_realization
from mixedctl.control.prepare import prepare
from mixedctl.errors import DescriptionError
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.loader import load_description, parse_description
from mixedctl.sim.simulate import matched_state, simulate_reference


def _graph() -> ca.Function:
    """Every operation the transform handles, with cancellations and a division."""
    a, b = ca.SX.sym("a", 3), ca.SX.sym("b")
    out = ca.vertcat(
        a[0] * a[1] - a[2] / (b + 3.0), ca.sin(a[0]) * ca.cos(b) + ca.sqrt(a[1] ** 2 + 1.0),
        -(2 * a[2]) + 1.0 / (a[0] + 5.0), (a[0] + b) ** 2 - a[0] ** 2 - 2 * a[0] * b,
    )  # fmt: skip
    return ca.Function("g", [a, b], [ca.cse(out)])


def test_split_evaluate_is_exact_and_accurate(rng: np.random.Generator) -> None:
    f = _graph()
    ra, rb, da, db = (ca.SX.sym(n, k) for n, k in (("ra", 3), ("rb", 1), ("da", 3), ("db", 1)))
    (ref,), (delta,) = split_evaluate(f, [ra, rb], [da, db])
    g = ca.Function("split", [ra, rb, da, db], [ref, delta])
    z = ca.vertcat(ra, rb)
    out = f(ra, rb)
    jac = ca.Function("jacobian", [ra, rb], [ca.jacobian(out, z)])
    hess = ca.Function("hessians", [ra, rb], [ca.hessian(out[k], z)[0] for k in range(4)])
    for _ in range(20):
        a0, b0 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1)
        for size in (1e-1, 1e-9):
            d = size * rng.uniform(-1, 1, 4)
            r, dl = (np.asarray(v).ravel() for v in g(a0, b0, d[:3], d[3]))
            assert np.allclose(r, np.asarray(f(a0, b0)).ravel(), rtol=0, atol=1e-15)
            if size > 1e-3:  # f(ref + d) - f(ref), exactly in exact arithmetic
                whole = np.asarray(f(a0 + d[:3], b0 + d[3])).ravel() - r
                assert np.allclose(dl, whole, rtol=1e-12, atol=1e-14)
            else:  # first order in d: the differences keep their digits (a difference of
                # values would keep about 7 of them at d = 1e-9: it fails this)
                # to second order (the third is 1e-27); row 3 is b^2 through a cancellation
                second = np.asarray(jac(a0, b0)) @ d + 0.5 * np.array(
                    [d @ np.asarray(h) @ d for h in hess(a0, b0)])  # fmt: skip
                assert np.allclose(dl, second, rtol=1e-9, atol=0)


def _descriptions() -> dict[str, object]:
    return {
        "2r_mixed": load_description(ROBOTS_DIR / "2r_mixed.yaml"),
        "5r_mixed": load_description(ROBOTS_DIR / "5r_mixed.yaml"),
        "wrist S(q)": parse_description(wrist_data(), "wrist.yaml"),
        "planar EEE": parse_description(planar_data("EEE", seed=3), "eee.yaml"),
    }


@pytest.mark.parametrize("name", sorted(_descriptions()))
def test_deviation_controller_is_the_direct_one(name: str, rng: np.random.Generator) -> None:
    """Same torques and compensator rates at random states, jets and gains (relative 1e-9:
    both round, the direct one worse), and the same chain shifts bit for bit; the feedforward
    / feedback split gives the deviation controller's numbers (relative 1e-13)."""
    desc = _descriptions()[name]
    direct = build_controller(build_dynamics(desc))  # type: ignore[arg-type]
    deviation = with_realization(direct, "deviation")
    assert deviation.realization == "deviation" and deviation.layout == direct.layout
    n, length = direct.model.n_joints, direct.chain_length
    shifts = [c[m] for c in (*direct.layout.phi, *direct.layout.psi, *direct.layout.zeta)
              for m in range(len(c) - 1)]  # fmt: skip
    f_ff, f_fb = feedforward_split(deviation)
    with pytest.raises(ValueError, match="deviation realization"):
        feedforward_split(direct)
    for _ in range(5):
        x, xi = rng.uniform(-1, 1, direct.model.n_state), rng.uniform(-1, 1, direct.layout.dim)
        ref, gains = rng.uniform(-1, 1, (n, length + 1)), rng.uniform(0, 10, (n, length))
        for a, b in zip(direct.f_controller(x, xi, ref, gains),
                        deviation.f_controller(x, xi, ref, gains), strict=True):  # fmt: skip
            a, b = np.asarray(a).ravel(), np.asarray(b).ravel()
            assert np.abs(a - b).max() <= 1e-9 * np.abs(a).max()
        xi_dot = np.asarray(deviation.f_controller(x, xi, ref, gains)[1]).ravel()
        assert np.array_equal(xi_dot[shifts], xi[[s + 1 for s in shifts]])
        # the feedforward / feedback split is the same controller, in two parts
        y = to_deflection(deviation.model, x)
        whole = deviation.f_controller_y(y, xi, ref, gains)
        split = f_fb(y, xi, ref, gains, *f_ff(ref))
        for a, b in zip(whole, split, strict=True):
            a, b = np.asarray(a).ravel(), np.asarray(b).ravel()
            assert np.abs(a - b).max() <= 1e-13 * np.abs(a).max()
        assert np.array_equal(np.asarray(split[1]).ravel()[shifts], xi[[s + 1 for s in shifts]])


@pytest.mark.long  # the 7-joint arm: make test-long
def test_deviation_removes_the_rounding_floor_of_a_long_chain(tmp_path: Path) -> None:
    """Planar 4E (chains of 10, P = 24), poles -10, a 4 s move from the matched start: the
    tracking error is round-off only. Measured (Python loop, step 1e-3): direct 4.3e-10,
    deviation 2.9e-12; 5E 1.0e-8 and 1.1e-11; the compiled 7E at 1e-4: 1.0e-5 and 3.0e-9
    (in deflection coordinates; 3.3e-8 before them; BENCHMARKS.md)."""
    data = planar_data("EEEE", seed=7)
    data["controller"] = {"poles": -10}
    data["trajectory"] = {"start": [0.0] * 4, "goal": [0.3] * 4, "duration": 4.0}
    peaks = {}
    for realization in ("direct", "deviation"):
        data["controller"]["realization"] = realization
        path = tmp_path / f"{realization}.yaml"
        path.write_text(yaml.safe_dump(data))
        prep = prepare(path)
        x0, xi0 = matched_state(prep.controller, prep.reference)
        run = simulate_reference(prep.controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                                 step=1e-3, t_final=4.0)  # fmt: skip
        peaks[realization] = float(np.abs(run.error).max())
    assert peaks["deviation"] < 3e-11
    assert peaks["direct"] > 10 * peaks["deviation"]  # the floor the realization removes


def test_realization_key(tmp_path: Path) -> None:
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    plain = parse_description(data, "a.yaml")
    data["controller"]["realization"] = "direct"
    assert parse_description(data, "a.yaml").controller.realization == "direct"
    data["controller"]["realization"] = "fast"
    with pytest.raises(DescriptionError, match=r"controller\.realization"):
        parse_description(data, "a.yaml")
    assert plain.controller.realization is None  # and its digest is the one before the key:
    # the committed generated/2r_mixed/arm2r.c, generated before the key existed, carries it
    committed = (ROBOTS_DIR.parent / "generated" / "2r_mixed" / "arm2r.c").read_text()
    assert f"description={plain.digest()};" in committed


def test_verify_passes_in_the_deviation_realization_on_both_paths(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (ROBOTS_DIR / "2r_mixed.yaml").read_text()
    text = text.replace("controller:\n", "controller:\n  realization: deviation\n", 1)
    path = tmp_path / "2r_deviation.yaml"
    path.write_text(text)
    assert prepare(path).controller.realization == "deviation"
    assert main(["verify", str(path), "--out", str(tmp_path / "gen"), "--json"]) == 0
    assert '"passed": true' in capsys.readouterr().out


def test_the_library_exports_the_split(tmp_path: Path, rng: np.random.Generator) -> None:
    """A deviation library exports ``<name>_feedforward`` (for the planner, in double) and
    ``<name>_feedback`` (for the drive): both equal their graphs, and the feedback fed the
    feedforward gives the library's own controller (relative 1e-12)."""
    from mixedctl.sim.rollout import compiled_robot

    text = (ROBOTS_DIR / "2r_mixed.yaml").read_text()
    path = tmp_path / "2r_deviation.yaml"
    path.write_text(text.replace("controller:\n", "controller:\n  realization: deviation\n", 1))
    prep = prepare(path)
    c = prep.controller
    robot, _ = compiled_robot(prep, out_root=tmp_path / "gen", stem="split")
    f_ff, f_fb = feedforward_split(c)
    n, length = c.model.n_joints, c.chain_length
    for _ in range(20):
        x, xi = rng.uniform(-1, 1, c.model.n_state), rng.uniform(-1, 1, c.layout.dim)
        ref, gains = rng.uniform(-1, 1, (n, length + 1)), rng.uniform(0, 10, (n, length))
        ff = robot("feedforward", ref)
        for a, b in zip(f_ff(ref), ff, strict=True):
            assert np.abs(np.asarray(a).ravel() - b).max() <= 1e-12 * max(1, np.abs(b).max())
        y = to_deflection(c.model, x)
        fb = robot("feedback", y, xi, ref, gains, *ff)
        whole = robot("controller", x, xi, ref, gains)
        for a, b, w in zip(f_fb(y, xi, ref, gains, *ff), fb, whole, strict=True):
            scale = max(1.0, np.abs(w).max())
            assert np.abs(np.asarray(a).ravel() - b).max() <= 1e-12 * scale
            assert np.abs(b - w).max() <= 1e-12 * scale


def _planar(tmp: Path, n: int, *, duration: float, realization: str = "direct") -> Path:
    data = planar_data("E" * n, seed=7)
    data["controller"] = {"poles": -10, "realization": realization}
    data["trajectory"] = {"start": [0.0] * n, "goal": [0.3] * n, "duration": duration}
    path = tmp / f"e{n}_{realization}_{duration:g}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_predicted_floor_along_a_chain_length_sweep(tmp_path: Path) -> None:
    """The per-term analysis as a regression (docs/roundoff.md): the direct realization's
    predicted floor grows by 1e2-1e3 per elastic joint (3E..5E: 4.4e-13, 2.4e-10, 1.2e-8;
    runs 2.6e-12, 2.8e-10, 1.5e-8), the deviation one stays far below the 1e-9 target."""
    from mixedctl.control.roundoff import roundoff_estimate

    direct = []
    for n in (3, 4, 5):
        prep = prepare(_planar(tmp_path, n, duration=4.0))
        estimate = roundoff_estimate(prep.controller, prep.gains, prep.reference)
        # in the loop's deflection coordinates 3.4e-15, 6.2e-14, 1.9e-12 (in motor
        # coordinates the state's rounding alone gave 4.4e-13, 3.8e-12, 1.1e-10)
        assert estimate.deviation < 1e-11
        direct.append(estimate.direct)
    assert direct[0] < 1e-11 and direct[1] / direct[0] > 30 and direct[2] / direct[1] > 10
    assert 1e-9 < direct[2] < 1e-7


@pytest.mark.long  # the 7-joint arm: make test-long
def test_check_refuses_the_seven_joint_arm_in_one_second(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.3 rad in 1 s on the 7-joint all-elastic arm: the direct realization went non-finite
    at 1.28 s, the deviation one lost the reference (1.9 rad); both refused up front, naming
    the knobs. The same arm in 4 s: a warning for the direct realization only."""
    for realization in ("direct", "deviation"):
        path = _planar(tmp_path, 7, duration=1.0, realization=realization)
        out = tmp_path / f"gen_{realization}"
        assert main(["simulate", str(path), "--out", str(out)]) == 2
        lines = capsys.readouterr().err.strip().splitlines()
        assert len(lines) == 1 and "predicted tracking floor" in lines[0], lines
        assert "faster poles or a longer move" in lines[0] and "refused" in lines[0]
        assert not out.exists()
    assert main(["analyze", str(_planar(tmp_path, 7, duration=4.0)), "--json"]) == 0
    roundoff = json.loads(capsys.readouterr().out)["roundoff"]
    assert roundoff["exceeds_double"] and roundoff["deviation"] < 1e-6 < roundoff["direct"]


@pytest.mark.parametrize("name", ["5r_mixed", "planar EEE"])
def test_deflection_loop_is_the_direct_loop(name: str, rng: np.random.Generator) -> None:
    """The deviation realization integrates ``(q, theta - q_E, qd, thetad - qd_E)``
    (``coordinates.py``): its closed-loop rate is the direct one's, transformed, at random
    states; the state maps invert each other; the deflection itself carries no ``theta - q``
    subtraction (CasADi cancels it), so its rounding is relative to the deflection."""
    from mixedctl.control.coordinates import (
        from_deflection,
        loop_state,
        plant_state,
        to_deflection,
    )

    desc = _descriptions()[name]
    direct = build_controller(build_dynamics(desc))  # type: ignore[arg-type]
    deviation = with_realization(direct, "deviation")
    assert deviation.loop_coordinates == "deflection" and direct.loop_coordinates == "motor"
    model, n, length = direct.model, direct.model.n_joints, direct.chain_length
    nx = model.n_state
    for _ in range(5):
        x, xi = rng.uniform(-1, 1, nx), rng.uniform(-1, 1, direct.layout.dim)
        ref, gains = rng.uniform(-1, 1, (n, length + 1)), rng.uniform(0, 10, (n, length))
        rate_x, tau_x = (np.asarray(v).ravel() for v in
                         direct.f_closed_loop(np.concatenate([x, xi]), ref, gains))  # fmt: skip
        big_y = loop_state(deviation, x, xi)
        assert np.allclose(plant_state(deviation, big_y[None]), x, rtol=0, atol=1e-15)
        assert np.allclose(from_deflection(model, to_deflection(model, x)), x, atol=1e-15)
        rate_y, tau_y = (np.asarray(v).ravel() for v in
                         deviation.f_closed_loop(big_y, ref, gains))  # fmt: skip
        assert np.abs(tau_y - tau_x).max() <= 1e-9 * np.abs(tau_x).max()
        expected = np.concatenate([to_deflection(model, rate_x[:nx]), rate_x[nx:]])
        assert np.abs(rate_y - expected).max() <= 1e-9 * np.abs(expected).max()
    # a deflection of 1e-14 next to angles of 1e3 (1e3 + 1e-14 == 1e3 in double): the plant
    # rate in y still feels the spring, to first order; in motor coordinates it cannot
    from mixedctl.control.coordinates import in_deflection

    f_y = in_deflection(model.f_x_dot, model, state_in=0, state_out=0)
    sym = ca.SX.sym("y", nx)
    jac = ca.Function("j", [sym], [ca.jacobian(f_y(sym, np.zeros(n)), sym)])
    y0 = np.zeros(nx)
    y0[:n] = 1e3
    y1 = y0.copy()
    y1[n : n + model.n_elastic] = 1e-14
    felt = np.asarray(f_y(y1, np.zeros(n)) - f_y(y0, np.zeros(n))).ravel()
    linear = np.asarray(jac(y0)).dot(y1 - y0)
    assert np.abs(linear).max() > 0 and np.allclose(felt, linear, rtol=1e-3, atol=0)
    x0, x1 = from_deflection(model, y0), from_deflection(model, y1)
    assert np.array_equal(x0, x1)  # the motor angle cannot hold the deflection at all
