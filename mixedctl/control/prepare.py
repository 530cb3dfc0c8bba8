"""The description-to-controller pipeline shared by the commands, in two steps.

:func:`load` reads the description and builds what the checks of a command's other inputs
need (the dynamics model, the structure, the reference): about a second on the 5R.
:func:`build` then constructs the controller, the expensive step; commands check every
input on the :class:`Loaded` robot first, so a bad scenario is refused before it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..model.checks import check_conditioning
from ..model.description import RobotDescription
from ..model.dynamics import DynamicsModel, build_dynamics
from ..model.loader import load_description
from ..progress import Phase, quiet
from .controller import Controller, build_controller
from .deviation import with_realization
from .poles import gains_from_poles, resolve_poles
from .roundoff import DOUBLE_LIMIT, RoundoffEstimate, roundoff_estimate
from .structure import Structure, analyze_structure
from .timing import time_waypoints
from .trajectory import Reference, reference_for

__all__ = [
    "Loaded",
    "Prepared",
    "build",
    "choose_realization",
    "initial_q",
    "load",
    "load_model",
    "prepare",
    "prepare_description",
]


@dataclass(frozen=True)
class Loaded:
    """A robot before its controller: what the checks of a command's inputs need.

    Attributes:
        desc: the validated description.
        model: its dynamics (``M_mixed``, ``n``, the plant).
        structure: the compensator structure (its chain length ``L``).
        reference: the desired trajectory.
    """

    desc: RobotDescription
    model: DynamicsModel
    structure: Structure
    reference: Reference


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
        plant: the sampled loop's plant as a description of its own (a scenario's
            ``plant:``, ``sampled/plant.py``), or ``None``: the robot's.
    """

    desc: RobotDescription
    controller: Controller
    poles: NDArray[np.float64]
    gains: NDArray[np.float64]
    reference: Reference
    choice: str | None = None
    roundoff: RoundoffEstimate | None = None
    plant: RobotDescription | None = None

    @property
    def loaded(self) -> Loaded:
        """The robot before its controller (what the input checks read)."""
        c = self.controller
        return Loaded(
            desc=self.desc, model=c.model, structure=c.structure, reference=self.reference
        )


def load(path: str | Path, *, phase: Phase = quiet) -> Loaded:
    """Read and validate a description, and build its model and reference (no controller).

    Raises:
        MixedctlError: bad description or unsupported structure.
    """
    return load_model(load_description(path), phase=phase)


def load_model(desc: RobotDescription, *, phase: Phase = quiet) -> Loaded:
    """:func:`load` of a description already read (and checked by a command)."""
    with phase("building the model"):
        model = build_dynamics(desc)
        structure = analyze_structure(model)
        reference = reference_for(
            desc, structure.chain_length, _limit_times(desc, structure.chain_length)
        )
        check_conditioning(model, initial_q(desc, reference))  # before any solve with M
    return Loaded(desc=desc, model=model, structure=structure, reference=reference)


def build(
    loaded: Loaded, poles: float | list[list[float]] | None = None, *, phase: Phase = quiet
) -> Prepared:
    """The controller of ``loaded``, its gains and its realization (chosen by prediction)."""
    desc, reference = loaded.desc, loaded.reference
    with phase("building the controller"):
        controller = build_controller(loaded.model, loaded.structure)
        if desc.controller.realization is not None:
            controller = with_realization(controller, desc.controller.realization)
    pole_array = resolve_poles(desc, controller.chain_length, poles)
    gains = gains_from_poles(pole_array)
    choice, estimate = None, None
    if desc.controller.realization is None:
        with phase("predicting the round-off of each realization"):
            estimate = roundoff_estimate(controller, gains, reference)
            controller, choice = choose_realization(controller, estimate)
    return Prepared(
        desc=desc,
        controller=controller,
        poles=pole_array,
        gains=gains,
        reference=reference,
        choice=choice,
        roundoff=estimate,
    )


def prepare(
    path: str | Path, poles: float | list[list[float]] | None = None, *, phase: Phase = quiet
) -> Prepared:
    """:func:`load` and :func:`build` in one call (for the API and commands with no other input).

    Raises:
        MixedctlError: bad description or unsupported structure.
    """
    return build(load(path, phase=phase), poles, phase=phase)


def prepare_description(
    desc: RobotDescription, poles: float | list[list[float]] | None = None, *, phase: Phase = quiet
) -> Prepared:
    """:func:`prepare` of a description already loaded (and checked by a command)."""
    return build(load_model(desc, phase=phase), poles, phase=phase)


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
        return controller, (
            f"controller.realization: direct ({floors}; the deviation one cannot be built: {exc})"
        )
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
