"""Reliability, fourth round: the newest surfaces give the right number or a clear error.

The public loops check every array at the boundary (the argument named, both shapes), a study
interrupted in any phase reports what finished, and the defaults are the ones the project's
own predictions choose.
"""

from __future__ import annotations

import json
import os
import signal
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, assert_one_line_error

import mixedctl.cli.montecarlo as montecarlo_cmd
from mixedctl.__main__ import main
from mixedctl.control.estimator import kalman_gain
from mixedctl.control.prepare import Prepared, initial_q, prepare
from mixedctl.sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
from mixedctl.sampled.kinds import kind_gains
from mixedctl.sampled.scenario import parse_scenario
from mixedctl.sim.batch import run_lanes
from mixedctl.sim.float_loop import build_float_loop, run_float_loop
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.sampled import run_compiled
from mixedctl.sim.sensing import channel_variance
from mixedctl.sim.simulate import at_rest_state, matched_state

ARM = ROBOTS_DIR / "2r_mixed.yaml"
STUDY = ROBOTS_DIR.parent / "scenarios" / "montecarlo_2r.yaml"
MAIN_THREAD = pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                                 reason="signal handlers need the main thread")  # fmt: skip


@pytest.fixture(scope="module")
def arm(tmp_path_factory: pytest.TempPathFactory) -> tuple[Prepared, CompiledRobot, Path]:
    prep = prepare(ARM)
    out = tmp_path_factory.mktemp("round4")
    robot, _ = compiled_robot(prep, out_root=out, stem="2r_mixed")
    return prep, robot, out


def _sampled_inputs(prep: Prepared, robot: CompiledRobot, name: str) -> dict[str, Any]:
    kinds = robot.manifest["sampled"]["kinds"]
    kind = [k["name"] for k in kinds].index(name)
    sc = parse_scenario({"rate": 1000}, "t.yaml", n_joints=2)
    q0 = initial_q(prep.desc, prep.reference)
    x0, _ = at_rest_state(prep.controller, q0)
    gains = kind_gains(name, kinds[kind]["L"], prep.controller, prep.poles, q0=q0)
    return dict(kind=kind, x0=x0, xi0=np.zeros(kinds[kind]["xi_dim"]),
                p=plant_parameters(sc, prep.desc), sc=scenario_numbers(sc, prep.desc), seed=1,
                table=prep.reference.table(prep.controller.chain_length), gains=gains,
                n_periods=20)  # fmt: skip


_LOOP_FIELDS = {"kind", "xi0", "sc", "table", "gains", "n_periods", "n_bins"}


def _run(robot: CompiledRobot, args: dict[str, Any]) -> Any:
    """``run_compiled`` of the flat ``args``: the loop's fields in a ``LoopInputs``."""
    loop = LoopInputs(**{k: v for k, v in args.items() if k in _LOOP_FIELDS})
    rest = {k: v for k, v in args.items() if k not in _LOOP_FIELDS}
    return run_compiled(robot, loop, source="t", **rest)


def _bad_arrays(good: dict[str, np.ndarray]) -> list[tuple[str, dict[str, Any], str]]:
    """(argument, replacement, the expected shape in the message) for each bad array."""
    gains, xi0, x0 = good["gains"], good["xi0"], good["x0"]
    cases = [
        ("gains", {"gains": np.ascontiguousarray(gains[:, :1])}, str(gains.shape)),
        ("gains", {"gains": np.ascontiguousarray(gains[:1])}, str(gains.shape)),
        ("gains", {"gains": np.zeros((0,))}, str(gains.shape)),
        ("gains", {"gains": np.asfortranarray(gains) if gains.shape[0] > 1 else gains.T}, ""),
        ("gains", {"gains": gains.astype(np.float32)}, "float64"),
        ("x0", {"x0": x0[:-1].copy()}, str(x0.shape)),
        ("xi0", {"xi0": np.zeros(xi0.size + 1)}, str(xi0.shape)),
    ]
    nan_gains = gains.copy()
    nan_gains[0, 0] = np.nan
    cases.append(("gains", {"gains": nan_gains}, "finite"))
    return cases


@pytest.mark.parametrize("name", ["exact", "inverse", "pd"])
def test_sampled_loop_refuses_every_bad_array(
    arm: tuple[Prepared, CompiledRobot, Path], name: str
) -> None:
    """Without the checks these ran on whatever memory followed (exit 0, states off)."""
    prep, robot, _ = arm
    good = _sampled_inputs(prep, robot, name)
    _run(robot, good)  # the good inputs run
    for argument, change, shape in _bad_arrays(good):
        with pytest.raises(ValueError, match=argument) as info:
            _run(robot, good | change)
        assert shape in str(info.value), str(info.value)
        got = change[argument]
        if got.dtype == np.float64 and got.flags.c_contiguous and np.isfinite(got).all():
            assert str(got.shape) in str(info.value)  # both shapes named


def test_batched_loop_refuses_bad_gains_and_compensator(
    arm: tuple[Prepared, CompiledRobot, Path],
) -> None:
    prep, robot, _ = arm
    good = _sampled_inputs(prep, robot, "inverse")
    loop = LoopInputs(kind=good["kind"], xi0=good["xi0"], sc=good["sc"], table=good["table"],
                      gains=good["gains"], n_periods=20, n_bins=4)  # fmt: skip
    x0, params = good["x0"][None].copy(), good["p"][None].copy()
    run_lanes(robot, loop, x0=x0, params=params, seeds=[1])
    for argument, change, shape in _bad_arrays(good):
        if argument == "x0":
            continue
        bad = LoopInputs(**(loop.__dict__ | change))
        with pytest.raises(ValueError, match=f"loop.{argument}") as info:
            run_lanes(robot, bad, x0=x0, params=params, seeds=[1])
        assert shape in str(info.value), str(info.value)


def test_float_loop_refuses_bad_arrays() -> None:
    """``xi0`` of the wrong length ran; a short ``x0`` ended in an ``IndexError``."""
    prep = prepare(ARM)
    controller = prep.controller
    loop = build_float_loop(controller, precision="double")
    x0, xi0 = matched_state(controller, prep.reference)
    good = {"x0": x0, "xi0": xi0, "gains": prep.gains}
    run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0, step=1e-3,
                   t_final=0.01)  # fmt: skip
    for argument, change, shape in _bad_arrays(good):
        args = good | change
        with pytest.raises(ValueError, match=argument) as info:
            run_float_loop(loop, controller, prep.reference, args["gains"], x0=args["x0"],
                           xi0=args["xi0"], step=1e-3, t_final=0.01)  # fmt: skip
        assert shape in str(info.value), str(info.value)


@MAIN_THREAD
def test_ctrl_c_while_the_compared_controllers_run(
    arm: tuple[Prepared, CompiledRobot, Path],
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The study finished, Ctrl-C during its first compared controller: exit 130, the
    study's report, the compared row marked incomplete (it was exit 2 and no report)."""
    real_local = montecarlo_cmd.run_local
    calls = []

    def local(*args: Any, on_progress: Callable[[int], None], **kwargs: Any) -> Any:
        calls.append(1)
        if len(calls) == 1:
            return real_local(*args, on_progress=on_progress, **kwargs)

        def progress(done: int) -> None:
            os.kill(os.getpid(), signal.SIGINT)

        return real_local(*args, on_progress=progress, **kwargs)

    monkeypatch.setattr(montecarlo_cmd, "run_local", local)
    data, err = _interrupted_study(arm[2], capsys, samples=600)
    assert data["complete"] is True and data["finished"] == 600
    [row] = data["compare"]
    assert row["controller"] == "rigid" and row["complete"] is False
    assert 0 < row["finished"] < 600
    assert "compare rigid: interrupted" in err


# --- numbers refused before the build, one line ---------------------------------------------


@pytest.mark.parametrize("poles", ["-1e308", "-1e150", "1e308"])
def test_poles_whose_gains_overflow_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], poles: str
) -> None:
    """``--poles=-1e308`` ended in a traceback (``gains: every entry must be finite``)."""
    out = tmp_path / "out"
    assert_one_line_error(capsys, ["simulate", str(ARM), f"--poles={poles}", "--out", str(out)],
                          path=ARM, message="--poles", out_dir=out)  # fmt: skip


def test_a_tiny_torque_noise_gives_a_stabilizing_kalman_gain() -> None:
    """The QZ-based DARE solve gave up at 1e-6 N m (a traceback after the build); the doubling
    algorithm solves it, and its gain is scipy's where scipy solves it."""
    from scipy.linalg import solve_discrete_are

    from mixedctl.control.estimator import filter_riccati

    prep = prepare(ROBOTS_DIR / "5r_mixed.yaml")
    q0 = initial_q(prep.desc, prep.reference)
    for noise in (1.0, 1e-6, 1e-9, 1e-12):
        sc = parse_scenario({"rate": 1000, "estimator": {"torque_noise": noise}}, "t.yaml",
                            n_joints=5)  # fmt: skip
        model = prep.controller.model
        design = kalman_gain(model, q0=q0, period=sc.period, torque_noise=noise,
                             channel_variance=channel_variance(sc, model))  # fmt: skip
        radius = np.abs(np.linalg.eigvals(design.error_dynamics)).max()
        assert radius < 1.0, (noise, radius)
        if noise == 1.0:
            c = np.eye(design.r.size, design.phi.shape[0])
            theirs = solve_discrete_are(design.phi.T, c.T, design.q, np.diag(design.r))
            ours = filter_riccati(design.phi, c, design.q, design.r)
            assert np.abs(ours - theirs).max() <= 1e-9 * np.abs(theirs).max()


def test_an_undesignable_estimator_is_refused_before_the_build(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Whatever makes the gain fail: one line naming the scenario and the key, nothing built."""
    import mixedctl.sim.sensing as sensing

    def failing(*args: Any, **kwargs: Any) -> Any:
        raise ValueError("no stabilizing solution")

    monkeypatch.setattr(sensing, "kalman_gain", failing)
    scenario = tmp_path / "kf.yaml"
    scenario.write_text("rate: 1000\nestimator: {torque_noise: 1e-6}\n")
    out = tmp_path / "out"
    assert_one_line_error(capsys, ["simulate", str(ARM), "--scenario", str(scenario), "--out",
                                   str(out)], path=scenario, message="estimator.torque_noise",
                          out_dir=out)  # fmt: skip


@pytest.mark.parametrize(
    "key", ["velocity: {filter_hz: HZ}", "{torque_sensors: {bandwidth: HZ}, link_position: torque}"]
)
def test_a_filter_constant_never_rounds_to_no_filter(key: str) -> None:
    """``1 - exp(-2 pi f T)`` was 0 below about 1e-14 Hz at 1 kHz: the unfiltered loop ran."""
    import math

    from mixedctl.errors import DescriptionError
    from mixedctl.sampled.inputs import layout_of
    from mixedctl.sampled.scenario import filter_constant

    assert filter_constant(1e-15, 1e-3) == pytest.approx(2 * math.pi * 1e-18, rel=1e-12)
    data = parse_scenario({"rate": 1000} | yaml.safe_load(key.replace("HZ", "1e-15")),
                          "t.yaml", n_joints=2)  # fmt: skip
    prep = prepare(ARM)
    sc = scenario_numbers(data, prep.desc)
    name = "alpha" if key.startswith("velocity") else "tau_alpha"
    assert getattr(layout_of(prep.desc).unpack(sc), name) > 0.0
    with pytest.raises(DescriptionError, match="filter constant of 0"):
        parse_scenario({"rate": 1000} | yaml.safe_load(key.replace("HZ", "5e-324")),
                       "t.yaml", n_joints=2)  # fmt: skip


# --- the realization the prediction chooses --------------------------------------------------


def test_the_realization_follows_the_prediction(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A planar 4E asked for 0.3 rad in 0.6 s: the direct realization's floor is predicted at
    6.8e-5 rad, the deviation one's at 1.8e-8, so the default is the deviation one (announced
    in one line); from the matched start, step 1e-4, it tracks 50x closer. ``realization:
    direct`` keeps the direct one, and an arm the direct one suffices for keeps it with nothing
    said."""
    from helpers import planar_data

    from mixedctl.sim.simulate import simulate_reference

    data = planar_data("EEEE", seed=7) | {"name": "e4"}
    data["controller"] = {"poles": -10}
    data["trajectory"] = {"start": [0.0] * 4, "goal": [0.3] * 4, "duration": 0.6}
    path = tmp_path / "e4.yaml"
    path.write_text(yaml.safe_dump(data))
    chosen = prepare(path)
    assert chosen.controller.realization == "deviation"
    assert chosen.choice is not None and "6.8e-05 rad direct" in chosen.choice
    data["controller"]["realization"] = "direct"
    kept = tmp_path / "e4_direct.yaml"
    kept.write_text(yaml.safe_dump(data))
    direct = prepare(kept)
    assert direct.controller.realization == "direct" and direct.choice is None
    peaks = []
    for prep in (chosen, direct):
        x0, xi0 = matched_state(prep.controller, prep.reference)
        run = simulate_reference(prep.controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                                 step=1e-4, t_final=0.6)  # fmt: skip
        peaks.append(float(np.abs(run.error).max()))
    assert peaks[0] < peaks[1] / 20, peaks  # measured 3.1e-10 against 1.6e-8
    assert main(["analyze", str(path)]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"mixedctl: note: {path}: controller.realization")
    two_r = prepare(ARM)
    assert two_r.controller.realization == "direct" and two_r.choice is None


# --- a pivot that depends on the parameters alone ---------------------------------------------

_SLIDE_ARM = """name: slide
kinematics: dh
gravity: [0, 0, -9.81]
joints:
  - {name: slide, type: prismatic, elastic: true, stiffness: 28775, a: 0.32, alpha: -pi/2, d: 0.07,
     link: {mass: 2.0, com: [-0.006, -0.10, 0.07], inertia: [0.0101, 0.0226, 0.0283, 0, 0, 0]},
     motor: {rotor_inertia: 1.35e-4, gear_ratio: 125, rotor_mass: 0.37}}
  - {name: turn, type: revolute, elastic: true, stiffness: 20000, a: 0.26, alpha: pi/2, d: 0.22,
     link: {mass: 1.5, com: [-0.15, 0.14, -0.06], inertia: [0.019, 0.045, 0.031, 0, 0, 0]},
     motor: {rotor_inertia: 1.0e-4, gear_ratio: 159, rotor_mass: 0.2}}
controller: {poles: -10}
trajectory: {start: [0.1, 0.1], goal: [0.15, 0.5], duration: 1}
"""


def test_a_divisor_of_the_parameters_alone_builds_and_runs_in_lanes(tmp_path: Path) -> None:
    """An elastic prismatic first joint: its link-side pivot of the plant's LDL^T solve is the
    moved mass, a function of ``p`` alone, computed by the lanes' pre pass; its reciprocal was
    never declared (``r313`` undeclared: ``codegen`` failed to compile). The lanes now track
    the one-sample loop (their shared reciprocals round differently, without bias)."""
    path = tmp_path / "slide.yaml"
    path.write_text(_SLIDE_ARM)
    prep = prepare(path)
    robot, _ = compiled_robot(prep, out_root=tmp_path / "gen", stem="slide")
    assert "= 1. / p" in (tmp_path / "gen" / "slide" / "slide.c").read_text()
    good = _sampled_inputs(prep, robot, "inverse")
    loop = LoopInputs(kind=good["kind"], xi0=good["xi0"], sc=good["sc"], table=good["table"],
                      gains=good["gains"], n_periods=300, n_bins=4)  # fmt: skip
    rng = np.random.default_rng(5)
    params = good["p"][None, :] * (1.0 + 0.03 * rng.standard_normal((5, good["p"].size)))
    params[:, -1] = good["p"][-1]  # (the Coulomb smoothing speed)
    batch = run_lanes(robot, loop, x0=np.repeat(good["x0"][None], 5, 0), params=params,
                      seeds=[1, 2, 3, 4, 5], trajectories=True)  # fmt: skip
    assert batch.x is not None
    for s in range(5):
        x, _, done = _run(robot, good | {"p": params[s], "seed": s + 1, "n_periods": 300})
        assert done == 300 and batch.fault[s] == 0
        assert np.abs(batch.x[s] - x).max() <= 1e-9 * np.abs(x).max()


@MAIN_THREAD
def test_ctrl_c_while_the_worst_samples_run_again(
    arm: tuple[Prepared, CompiledRobot, Path],
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The first Ctrl-C after the study finished: exit 130 and its report, without the worst
    samples' trajectories (it ended with ``mixedctl: interrupted`` and no report)."""
    real_rerun = montecarlo_cmd.rerun

    def rerun(*args: Any, **kwargs: Any) -> Any:
        os.kill(os.getpid(), signal.SIGINT)
        return real_rerun(*args, **kwargs)

    monkeypatch.setattr(montecarlo_cmd, "rerun", rerun)
    data, err = _interrupted_study(arm[2], capsys, samples=40)
    assert data["complete"] is True and data["finished"] == 40 and data["worst"] == []
    assert "interrupted while the worst samples ran again" in err


def _interrupted_study(
    out: Path, capsys: pytest.CaptureFixture[str], *, samples: int
) -> tuple[dict[str, Any], str]:
    """The 2R's study run through the command line: exit 130, its JSON report and stderr."""
    code = main(["montecarlo", str(ARM), "--scenario", str(STUDY), "--samples", str(samples),
                 "--threads", "1", "--json", "--out", str(out)])  # fmt: skip
    captured = capsys.readouterr()
    assert code == 130, captured.err
    return json.loads(captured.out), captured.err
