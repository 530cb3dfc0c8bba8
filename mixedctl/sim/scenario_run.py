"""A scenario's runs, one per controller, on the compiled sampled-data loop, and their metrics."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.bernstein import JetTable
from ..control.prepare import Loaded, Prepared, initial_q
from ..errors import DescriptionError
from ..model.description import RobotDescription
from ..sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
from ..sampled.kinds import kind_gains
from ..sampled.scenario import Scenario
from .budget import step_count
from .runtime import CompiledRobot
from .sampled import SampledRun, run_compiled
from .sensing import estimator_gain
from .simulate import rest_state

__all__ = [
    "Metrics",
    "ScenarioInputs",
    "metrics",
    "periods",
    "run_scenario",
    "sampled_run",
    "scenario_estimator",
    "scenario_inputs",
    "scenario_table",
    "start_state",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Metrics:
    """Summary of one run (joint order; errors are ``q_d - q`` at the samples).

    Attributes:
        controller: its name.
        peak_error: ``max_t |e_i|`` per joint [rad or m].
        rms_error: RMS of ``e_i`` over the run per joint [rad or m].
        error_at_1s: ``|e_i|`` at the sample nearest 1 s (``None`` for shorter runs).
        peak_torque: ``max_t |tau_i|`` applied, per joint [N m or N].
        peak_deflection: ``max_t |q_E - theta|`` over the elastic joints [rad or m].
        diverged_at: when the plant state became non-finite [s] (the figures before it
            cover the run up to then), or ``None``.
    """

    controller: str
    peak_error: tuple[float, ...]
    rms_error: tuple[float, ...]
    error_at_1s: tuple[float, ...] | None
    peak_torque: tuple[float, ...]
    peak_deflection: float
    diverged_at: float | None = None

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return {
            "controller": self.controller,
            "peak_error": list(self.peak_error),
            "rms_error": list(self.rms_error),
            "error_at_1s": None if self.error_at_1s is None else list(self.error_at_1s),
            "peak_torque": list(self.peak_torque),
            "peak_deflection": self.peak_deflection,
            "diverged_at": self.diverged_at,
        }


def metrics(run: SampledRun) -> Metrics:
    """The summary of a run (non-finite values stay visible as ``inf``/``nan``)."""
    err = np.abs(run.error)
    at = None
    if run.t[-1] >= 1.0 - 1e-12:
        k = int(np.argmin(np.abs(run.t - 1.0)))
        at = tuple(float(v) for v in err[k])
    return Metrics(
        controller=run.controller,
        peak_error=tuple(float(v) for v in err.max(axis=0)),
        rms_error=tuple(float(v) for v in np.sqrt(np.mean(run.error**2, axis=0))),
        error_at_1s=at,
        # a run that diverged in its first period applied no torque yet
        peak_torque=tuple(float(v) for v in np.abs(run.tau).max(axis=0, initial=0.0)),
        peak_deflection=float(np.abs(run.deflection).max()) if run.deflection.size else 0.0,
        diverged_at=run.diverged_at,
    )


def periods(loaded: Loaded, scenario: Scenario) -> int:
    """Controller periods of the scenario's run (a C int; at least one).

    The run lasts the scenario's ``t_final``, else the description's, or to the end of the
    reference if that is later.

    Raises:
        RunSizeError: more periods than the loop's counter holds.
    """
    t_final = scenario.t_final or max(loaded.desc.simulation.t_final, loaded.reference.knots[-1])
    return max(
        1,
        step_count(
            t_final=float(t_final),
            step=scenario.period,
            source=scenario.source,
            minimum=0,
            unit="period",
        ),
    )


def start_state(loaded: Loaded, scenario: Scenario) -> tuple[FloatArray, FloatArray, int]:
    """The start configuration ``q0``, plant state ``x0`` and the number of periods.

    At rest at the description's initial configuration, or the reference's start, with the
    springs at the nominal equilibrium (the paper's start).
    """
    desc, reference = loaded.desc, loaded.reference
    n_periods = periods(loaded, scenario)
    if scenario.start == "description":
        q0 = initial_q(desc, reference)
    else:
        q0 = np.asarray(reference.jet(float(reference.knots[0]), 0)[:, 0], dtype=float)
    return q0, rest_state(loaded.model, q0), n_periods


@dataclass(frozen=True)
class ScenarioInputs:
    """What every controller's run of a scenario shares, whichever plant it runs on.

    Attributes:
        q0: the start configuration (joint order).
        x0: the plant's start state (at rest, springs at the nominal equilibrium).
        n_periods: controller periods of the run.
        p: the true plant's parameters (the mismatch and friction).
        sc: the loop's scenario numbers (``sampled/inputs.scenario_numbers``).
        table: the reference's tables.
        kinds: the library's controllers (``manifest["sampled"]["kinds"]``).
    """

    q0: FloatArray
    x0: FloatArray
    n_periods: int
    p: FloatArray
    sc: FloatArray
    table: JetTable
    kinds: list[dict[str, Any]]

    def kind(self, name: str) -> tuple[int, dict[str, Any]]:
        """The index and manifest entry of controller ``name``."""
        index = [k["name"] for k in self.kinds].index(name)
        return index, self.kinds[index]

    def gains(self, prep: Prepared, scenario: Scenario, name: str) -> FloatArray:
        """Controller ``name``'s gains (pole placement, or the scenario's PD gains)."""
        return kind_gains(
            name,
            self.kind(name)[1]["L"],
            prep.controller,
            prep.poles,
            q0=self.q0,
            pd_gains=scenario.pd_gains,
        )

    def loop(self, prep: Prepared, scenario: Scenario, name: str) -> LoopInputs:
        """Controller ``name``'s loop inputs, its compensator at zero."""
        index, kind = self.kind(name)
        return LoopInputs(
            kind=index,
            xi0=np.zeros(kind["xi_dim"]),
            sc=self.sc,
            table=self.table,
            gains=self.gains(prep, scenario, name),
            n_periods=self.n_periods,
        )


def scenario_estimator(loaded: Loaded, scenario: Scenario) -> FloatArray | None:
    """The Kalman gain of ``scenario``'s estimator at its start (``None`` without one).

    Needs no library: commands call it before they build, so a gain that cannot be designed
    is refused in a second, not after the build.

    Raises:
        DescriptionError: no stabilizing gain in double (the scenario and key named).
    """
    if scenario.estimator is None:
        return None
    q0 = start_state(loaded, scenario)[0]
    try:
        return estimator_gain(scenario, loaded.model, q0=q0)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise DescriptionError(
            scenario.source, "estimator.torque_noise", f"{scenario.estimator:g} N m: {exc}"
        ) from None


def scenario_inputs(prep: Prepared, robot: CompiledRobot, scenario: Scenario) -> ScenarioInputs:
    """The start, parameters, loop numbers and reference of ``scenario``'s runs."""
    q0, x0, n_periods = start_state(prep.loaded, scenario)
    gain = scenario_estimator(prep.loaded, scenario)
    return ScenarioInputs(
        q0=q0,
        x0=x0,
        n_periods=n_periods,
        p=plant_parameters(scenario, prep.desc, prep.plant),
        sc=scenario_numbers(scenario, prep.desc, gain=gain),
        table=prep.reference.table(prep.controller.chain_length),
        kinds=robot.manifest["sampled"]["kinds"],
    )


def sampled_run(
    name: str,
    *,
    x: FloatArray,
    tau: FloatArray,
    done: int,
    inputs: ScenarioInputs,
    desc: RobotDescription,
    period: float,
    readings: FloatArray | None = None,
) -> SampledRun:
    """One run's arrays after ``done`` periods (fewer than the run's: it diverged after them)."""
    t: FloatArray = np.arange(done + 1, dtype=np.float64) * period
    n, el = desc.n_joints, list(desc.elastic_indices)
    diverged = None if done == inputs.n_periods else float((done + 1) * period)
    return SampledRun(
        controller=name,
        t=t,
        x=x,
        tau=tau,
        q_des=inputs.table.jet(t, 0)[:, :, 0],
        deflection=x[:, el] - x[:, n : n + len(el)],
        diverged_at=diverged,
        readings=None if readings is None else readings[:done],
    )


def run_scenario(prep: Prepared, robot: CompiledRobot, scenario: Scenario) -> dict[str, SampledRun]:
    """Run every controller of the scenario from the description's start.

    The plant starts at rest (at the description's initial configuration, or the reference's
    start) with its springs at the nominal equilibrium (the paper's start), every compensator
    at zero.
    """
    inputs = scenario_inputs(prep, robot, scenario)
    runs = {}
    for name in scenario.controllers:
        readings = np.full((inputs.n_periods, robot.dims["NREAD"]), np.nan)
        x, tau, done = run_compiled(
            robot,
            inputs.loop(prep, scenario, name),
            x0=inputs.x0,
            p=inputs.p,
            seed=scenario.seed,
            source=f"{scenario.source}: {name}",
            allow_divergence=True,
            read_out=readings,
        )
        runs[name] = sampled_run(
            name,
            x=x,
            tau=tau,
            done=done,
            inputs=inputs,
            desc=prep.desc,
            period=scenario.period,
            readings=readings,
        )
    return runs


def _fmt(values: tuple[float, ...]) -> str:
    return " ".join(f"{v:.2e}" if math.isfinite(v) else str(v) for v in values)


def scenario_table(results: list[Metrics]) -> str:
    """A readable side-by-side table (one line per controller)."""
    lines = [
        f"{'controller':<10} {'peak |e| [rad]':<24} {'RMS e [rad]':<24} "
        f"{'peak |tau| [N m]':<24} peak defl. [rad]"
    ]
    for m in results:
        tail = f"  DIVERGED at t = {m.diverged_at:g} s" if m.diverged_at is not None else ""
        lines.append(
            f"{m.controller:<10} {_fmt(m.peak_error):<24} {_fmt(m.rms_error):<24} "
            f"{_fmt(m.peak_torque):<24} {m.peak_deflection:.2e}{tail}"
        )
    return "\n".join(lines)
