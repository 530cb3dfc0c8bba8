"""The description-to-controller pipeline shared by the commands."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..model.checks import check_conditioning
from ..model.description import RobotDescription
from ..model.dynamics import build_dynamics
from ..model.loader import load_description
from ..progress import Phase, quiet
from .controller import Controller, build_controller
from .deviation import with_realization
from .poles import gains_from_poles, resolve_poles
from .roundoff import DOUBLE_LIMIT, RoundoffEstimate, roundoff_estimate
from .structure import analyze_structure
from .timing import time_waypoints
from .trajectory import Reference, reference_for

__all__ = ["Prepared", "choose_realization", "initial_q", "prepare", "prepare_description"]


@dataclass(frozen=True)
class Prepared:
    """Everything a command needs about one robot.

    Attributes:
        desc: the validated description.
        controller: its controller (model and structure inside).
        poles: ``(N, L)`` poles.
        gains: ``(N, L)`` pole-placement coefficients.
        reference: the desired trajectory.
        choice: why the realization was chosen where the description leaves it open and the
            prediction chose the deviation one (commands print it), else ``None``.
        roundoff: the round-off estimate along ``reference`` that the choice read (both
            realizations), ``None`` where the description sets the realization.
    """

    desc: RobotDescription
    controller: Controller
    poles: NDArray[np.float64]
    gains: NDArray[np.float64]
    reference: Reference
    choice: str | None = None
    roundoff: RoundoffEstimate | None = None


def prepare(
    path: str | Path, poles: float | list[list[float]] | None = None, *, phase: Phase = quiet
) -> Prepared:
    """Load, validate, model, analyse, build the controller and the reference.

    Args:
        path: robot description.
        poles: pole override (``None`` for the description's).
        phase: progress reporter of the long phases.

    Raises:
        MixedctlError: bad description or unsupported structure.
    """
    return prepare_description(load_description(path), poles, phase=phase)


def prepare_description(
    desc: RobotDescription, poles: float | list[list[float]] | None = None, *, phase: Phase = quiet
) -> Prepared:
    """:func:`prepare` of a description already loaded (and checked by a command)."""
    with phase("building the model and the controller"):
        model = build_dynamics(desc)
        structure = analyze_structure(model)
        reference = reference_for(
            desc, structure.chain_length, _limit_times(desc, structure.chain_length)
        )
        check_conditioning(model, initial_q(desc, reference))  # before any solve with M
        controller = build_controller(model, structure)
        if desc.controller.realization is not None:
            controller = with_realization(controller, desc.controller.realization)
    pole_array = resolve_poles(desc, controller.chain_length, poles)
    gains = gains_from_poles(pole_array)
    choice, estimate = None, None
    if desc.controller.realization is None:
        with phase("predicting the round-off of each realization"):
            estimate = roundoff_estimate(controller, gains, reference)
            controller, choice = choose_realization(controller, estimate)
    return Prepared(desc=desc, controller=controller, poles=pole_array, gains=gains,
                    reference=reference, choice=choice, roundoff=estimate)  # fmt: skip


def choose_realization(
    controller: Controller, estimate: RoundoffEstimate
) -> tuple[Controller, str | None]:
    """The direct controller, or the deviation one where only it keeps what double carries.

    From ``estimate`` (:func:`roundoff.roundoff_estimate` along the reference): where the direct
    realization's predicted floor exceeds ``DOUBLE_LIMIT`` and the deviation one's does not,
    the deviation one (it costs 2.5x to 4.8x the operations, so it is not taken where the
    direct one suffices). Returns the controller and the line that says why, or ``None``.
    """
    if not (estimate.direct > DOUBLE_LIMIT >= estimate.deviation):
        return controller, None
    floors = (
        f"predicted round-off floor {estimate.direct:.1e} rad direct, above the "
        f"{DOUBLE_LIMIT:g} double carries; {estimate.deviation:.1e} deviation"
    )
    try:
        deviation = with_realization(controller, "deviation")
    except NotImplementedError as exc:  # an operation the difference propagation lacks
        return controller, (f"controller.realization: direct ({floors}; the deviation one "
                            f"cannot be built: {exc})")  # fmt: skip
    why = f"controller.realization: deviation ({floors}); set controller: {{realization: direct}}"
    return deviation, why + " to keep the direct one"


def _limit_times(desc: RobotDescription, chain_length: int) -> tuple[float, ...] | None:
    """Knot times from the joints' limits when the waypoints come without times."""
    traj = desc.trajectory
    if traj is None or traj.times is not None:
        return None
    return time_waypoints(desc, traj.order if traj.order is not None else chain_length)


def initial_q(desc: RobotDescription, reference: Reference) -> NDArray[np.float64]:
    """The start configuration: ``simulation.initial_q``, else the reference start."""
    if desc.simulation.initial_q is not None:
        return np.array(desc.simulation.initial_q, dtype=float)
    return np.array(reference.start, dtype=float)
