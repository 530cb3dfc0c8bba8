"""Closed-loop simulation on the compiled rollout (the C library), as ``SimulationResult``."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..codegen.artifacts import BuildReport, generate_and_build
from ..control.coordinates import loop_state
from ..control.prepare import Prepared
from ..control.trajectory import Reference
from ..errors import NumericalFaultError
from ..progress import Phase, quiet
from ..sampled.plant import library_digest
from .runtime import CompiledRobot
from .simulate import SimulationResult, result_from_states, singular_message
from .verify import Simulator

__all__ = ["NumericalFaultError", "compiled_robot", "compiled_simulator", "simulate_compiled"]


def compiled_robot(
    prep: Prepared, *, out_root: Path, stem: str, precision: str = "double", phase: Phase = quiet
) -> tuple[CompiledRobot, BuildReport]:
    """Generate and build when needed (never reusing a stale library), then load.

    The library is loaded while the output folder is still locked, and held to the manifest
    this process just wrote and to this description's digest: a concurrent build of another
    description into the same folder can neither replace it first nor be loaded instead.
    """
    loaded: list[CompiledRobot] = []

    def load(report: BuildReport) -> None:
        loaded.append(
            CompiledRobot(
                report.directory,
                digest=library_digest(prep.desc, prep.plant),
                manifest=report.manifest,
            )
        )

    report = generate_and_build(
        prep, out_root=out_root, stem=stem, precision=precision, phase=phase, while_locked=load
    )
    robot = loaded[0]
    return robot, report


def simulate_compiled(
    prep: Prepared,
    robot: CompiledRobot,
    *,
    x0: NDArray[np.float64],
    xi0: NDArray[np.float64],
    step: float,
    t_final: float,
    bounds: NDArray[np.float64] | None = None,
    reference: Reference | None = None,
) -> SimulationResult:
    """Run the whole simulation in one call of the compiled rollout.

    Args:
        prep: the prepared robot (controller, gains, reference).
        robot: its compiled library.
        x0: initial plant state.
        xi0: initial compensator state.
        step: RK4 step [s].
        t_final: final time [s] (rounded to a whole number of steps).
        bounds: optional limits on ``|X|`` (closed-loop state), else only non-finite checks.
        reference: the desired trajectory (default ``prep.reference``).

    Raises:
        NumericalFaultError: the rollout stopped early (time, step index and quantity named).
    """
    steps = round(t_final / step)
    reference = prep.reference if reference is None else reference
    table = reference.table(robot.dims["L"])
    dtype = robot.dtype
    start = time.perf_counter()
    out = robot.rollout(
        loop_state(prep.controller, x0, xi0).astype(dtype),
        table=table,
        gains=prep.gains.astype(dtype),
        t0=0.0,
        h=step,
        n_steps=steps,
        bounds=None if bounds is None else bounds.astype(dtype),
    )
    wall = time.perf_counter() - start
    if out.fault is not None:
        kind, index = out.fault
        names = robot.manifest["orderings"]["x"] + robot.manifest["orderings"]["xi"]
        if prep.controller.loop_coordinates == "deflection":  # the rollout integrates y
            names = [name.replace("theta", "delta", 1) for name in names]
        if kind == "singular":
            raise NumericalFaultError(
                singular_message(prep.controller, out.steps + 1, step, out.X_next, index)
            )
        what = {
            "nonfinite": "non-finite value",
            "bound": "bound exceeded",
            "reference": "unusable reference table",
        }[kind]
        raise NumericalFaultError(
            f"{prep.desc.source}: simulation stopped at step {out.steps + 1} "
            f"(t = {(out.steps + 1) * step:.6g} s): {what}"
            + (f" in {names[index]}" if index >= 0 else "")
        )
    t = np.arange(steps + 1, dtype=float) * step
    q_des = table.jet(t, 0)[:, :, 0]
    return result_from_states(
        prep.controller,
        t,
        np.asarray(out.X, dtype=np.float64),
        np.asarray(out.tau, dtype=np.float64),
        q_des,
        wall,
    )


def compiled_simulator(prep: Prepared, robot: CompiledRobot) -> Simulator:
    """The compiled rollout as a :data:`mixedctl.sim.verify.Simulator` (for ``verify``)."""

    def run(
        reference: Reference,
        x0: NDArray[np.float64],
        xi0: NDArray[np.float64],
        step: float,
        t_final: float,
    ) -> SimulationResult:
        return simulate_compiled(
            prep, robot, x0=x0, xi0=xi0, step=step, t_final=t_final, reference=reference
        )

    return run
