"""Closed-loop simulation on the compiled rollout (the C library), as ``SimulationResult``."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .artifacts import BuildReport, generate_and_build
from .errors import MixedctlError
from .pipeline import Prepared
from .runtime import CompiledRobot
from .simulate import SimulationResult, result_from_states
from .trajectory import polynomial_in_time

__all__ = ["NumericalFaultError", "compiled_robot", "simulate_compiled"]


class NumericalFaultError(MixedctlError):
    """The rollout stopped on a non-finite value or a state beyond its bound."""


def compiled_robot(
    prep: Prepared, *, out_root: Path, stem: str, precision: str = "double"
) -> tuple[CompiledRobot, BuildReport]:
    """Generate and build when needed (never reusing a stale library), then load."""
    report = generate_and_build(prep, out_root=out_root, stem=stem, precision=precision)
    return CompiledRobot(report.directory, digest=prep.desc.digest()), report


def simulate_compiled(
    prep: Prepared,
    robot: CompiledRobot,
    *,
    x0: NDArray[np.float64],
    xi0: NDArray[np.float64],
    step: float,
    t_final: float,
    bounds: NDArray[np.float64] | None = None,
) -> SimulationResult:
    """Run the whole simulation in one call of the compiled rollout.

    Raises:
        NumericalFaultError: the rollout stopped early (time, step index and quantity named).
    """
    steps = round(t_final / step)
    coeffs, window = polynomial_in_time(prep.reference, robot.dims["NCOEF"])
    dtype = robot.dtype
    start = time.perf_counter()
    out = robot.rollout(
        np.concatenate([x0, xi0]).astype(dtype),
        coeffs=coeffs.astype(dtype),
        window=window.astype(dtype),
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
        what = "non-finite value" if kind == "nonfinite" else "bound exceeded"
        raise NumericalFaultError(
            f"{prep.desc.source}: simulation stopped at step {out.steps + 1} "
            f"(t = {(out.steps + 1) * step:.6g} s): {what} in {names[index]}"
        )
    t = np.arange(steps + 1, dtype=float) * step
    q_des = prep.reference.jet(t, 0)[:, :, 0]
    return result_from_states(
        prep.controller,
        t,
        np.asarray(out.X, dtype=np.float64),
        np.asarray(out.tau, dtype=np.float64),
        q_des,
        wall,
    )
