"""The single-precision controller on a double-precision plant (``sim/float_loop.py``).

The controller compiled in float (float literals, ``sinf``), the plant and RK4 in double, the
compensator stored in float, from the matched start: the tracking error is the float
controller's rounding. The deviation realization in deflection coordinates is what makes it
usable; the direct realization in motor coordinates is shown losing on the same loop.
Measured (AMD EPYC, gcc 12, step 1e-3, the project's sinf, Newton-Euler jets): 2R 1.6e-9
(direct 1.1e-6), 3R elbow 3.0e-5 (direct 2.7e-3), 5R 9.2e-4, and 2.2e-5 with the feedforward
in double (``feedforward_split``);
BENCHMARKS.md has every shipped arm.
"""

from __future__ import annotations

import platform

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.control.deviation import with_realization
from mixedctl.control.prepare import prepare
from mixedctl.sim.float_loop import build_float_loop, run_float_loop
from mixedctl.sim.simulate import matched_state


def _peak(name: str, realization: str, feedforward: str = "controller") -> float:
    prep = prepare(ROBOTS_DIR / f"{name}.yaml")
    controller = with_realization(prep.controller, realization)
    loop = build_float_loop(controller, feedforward=feedforward)
    x0, xi0 = matched_state(controller, prep.reference)
    run = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                         step=1e-3, t_final=float(prep.reference.knots[-1]))  # fmt: skip
    return float(np.abs(run.error).max())


@pytest.mark.parametrize(("name", "target"), [("2r_mixed", 1e-5), ("3r_elbow", 1e-4)])
def test_float_controller_tracks_on_a_double_plant(name: str, target: float) -> None:
    deviation = _peak(name, "deviation")
    assert deviation < target / 2
    assert deviation > 1e-12  # it is float: a double controller here gives 1e-13 or less
    direct = _peak(name, "direct")
    assert direct > 30 * deviation  # the realization and coordinates are what carry it


def test_the_feedforward_in_double_carries_the_5r() -> None:
    """The 5R's float controller whole tracks to 9.2e-4 only: its torques come out of sums far
    larger than themselves, and float keeps 7 digits of those (its rigid joints feel the
    error as a torque disturbance). With the feedforward of the reference in double and only
    the feedback in float (``feedforward_split``), measured 2.2e-5: the target is 1e-4."""
    split = _peak("5r_mixed", "deviation", feedforward="double")
    assert 1e-12 < split < 1e-4 / 2
    assert _peak("5r_mixed", "deviation") > 10 * split


@pytest.mark.parametrize("feedforward", ["controller", "double"])
@pytest.mark.parametrize("name", ["2r_mixed", "3r_elbow"])
def test_the_loop_in_double_is_the_plain_graphs_rk4(name: str, feedforward: str) -> None:
    """The loop's own C (stage jets, RK4, coordinates, hand-over; the controller whole or split
    into feedforward and feedback) against the plain graphs' RK4 (``simulate_reference``),
    controller in double, from an initial error of 0.01 rad, at two steps: relative 1e-11
    (measured 7.8e-16 .. 6.6e-14)."""
    from mixedctl.sim.simulate import at_rest_state, simulate_reference

    prep = prepare(ROBOTS_DIR / f"{name}.yaml")
    controller = with_realization(prep.controller, "deviation")
    loop = build_float_loop(controller, precision="double", feedforward=feedforward)
    x0, xi0 = at_rest_state(controller, prep.reference.jet(0.0, 0)[:, 0] + 0.01)
    for step in (1e-3, 5e-4):
        ours = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                              step=step, t_final=1.0)  # fmt: skip
        plain = simulate_reference(controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                                   step=step, t_final=1.0)  # fmt: skip
        assert np.abs(plain.error).max() > 1e-3  # a real transient, not a matched start
        for a, b in ((ours.x, plain.x), (ours.xi, plain.xi), (ours.tau, plain.tau)):
            assert np.abs(a - b).max() <= 1e-11 * np.abs(b).max()
    with pytest.raises(ValueError, match="shorter than one step"):
        run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                       step=1e-3, t_final=1e-4)  # fmt: skip


def test_concurrent_runs_of_one_library_agree() -> None:
    """The loop keeps no state in the library (every buffer is the caller's, and ctypes
    releases the GIL): runs of one loaded library on two threads give the sequential run's
    numbers bit for bit."""
    from concurrent.futures import ThreadPoolExecutor

    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    controller = with_realization(prep.controller, "deviation")
    loop = build_float_loop(controller)
    x0, xi0 = matched_state(controller, prep.reference)

    def run(t_final: float) -> np.ndarray:
        out = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                             step=1e-4, t_final=t_final)  # fmt: skip
        return out.x

    alone = run(2.0)
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(run, [2.0, 1.5, 2.0, 1.5]))
    assert np.array_equal(runs[0], alone) and np.array_equal(runs[2], alone)
    assert np.array_equal(runs[1], alone[: runs[1].shape[0]])


def test_the_long_double_plant_is_the_same_loop_with_less_rounding() -> None:
    """The plant in ``long double`` (controller in double): the same loop as the double plant's
    to 1e-10 of the state from a 0.01 rad error, and not bit for bit the same (the option is
    not ignored)."""
    from mixedctl.sim.simulate import at_rest_state

    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    controller = with_realization(prep.controller, "deviation")
    x0, xi0 = at_rest_state(controller, prep.reference.jet(0.0, 0)[:, 0] + 0.01)
    runs = {}
    for plant in ("double", "long double"):
        loop = build_float_loop(controller, precision="double", plant=plant)
        assert loop.plant == plant
        runs[plant] = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0,
                                     xi0=xi0, step=1e-3, t_final=1.0)  # fmt: skip
    a, b = runs["double"].x, runs["long double"].x
    assert np.abs(a - b).max() <= 1e-10 * np.abs(a).max()
    assert not np.array_equal(a, b)


@pytest.mark.skipif(platform.machine() != "x86_64", reason="-mlong-double-64 is an x86 option")
def test_a_long_double_no_wider_than_double_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    """Where ``long double`` is ``double`` (as with ``-mlong-double-64``, or MSVC), a "precise"
    plant would silently be a double one: the build refuses it, naming why."""
    from dataclasses import replace

    import mixedctl.sim.float_loop as float_loop
    from mixedctl.codegen.build import BuildError, compiler_config

    def narrow(**kwargs: str) -> object:
        config = compiler_config(**kwargs)
        return replace(config, flags=(*config.flags, "-mlong-double-64"))

    monkeypatch.setattr(float_loop, "compiler_config", narrow)
    controller = with_realization(prepare(ROBOTS_DIR / "2r_mixed.yaml").controller, "deviation")
    with pytest.raises(BuildError, match="no wider than double"):
        build_float_loop(controller, precision="double", plant="long double")


def test_a_loop_refuses_another_controller() -> None:
    """A loop's buffers and numbers are its controller's: run with another one (here the same
    arm's other realization), it refuses instead of answering."""
    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    deviation = with_realization(prep.controller, "deviation")
    loop = build_float_loop(deviation)
    x0, xi0 = matched_state(prep.controller, prep.reference)
    with pytest.raises(ValueError, match="built for another controller"):
        run_float_loop(loop, prep.controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                       step=1e-3, t_final=0.1)  # fmt: skip


def test_the_2r_from_the_papers_initial_error_in_float() -> None:
    """The paper's 2R from its initial error (``simulation.initial_q``, at rest), the
    library's controller as it ships, in float and in double on the double plant: the error
    at 1 s is the double run's 6.0e-4 rad within 1 % (measured: 7.6e-6 relative)."""
    from mixedctl.control.prepare import initial_q
    from mixedctl.sim.simulate import at_rest_state

    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    controller = prep.controller
    x0, xi0 = at_rest_state(controller, initial_q(prep.desc, prep.reference))
    final = {}
    for precision in ("double", "float"):
        loop = build_float_loop(controller, precision=precision)
        run = run_float_loop(loop, controller, prep.reference, prep.gains, x0=x0, xi0=xi0,
                             step=1e-3, t_final=1.0)  # fmt: skip
        final[precision] = float(np.abs(run.error[-1]).max())
    assert final["double"] == pytest.approx(6.0e-4, rel=0.05)
    assert final["float"] != final["double"]  # float it is
    assert abs(final["float"] - final["double"]) <= 0.01 * final["double"]
