"""The controller kinds of the sampled loop: one row each, the only list of them.

A row's position is the kind's number in the compiled loops (``kind`` of
``<name>_sampled_ws`` and ``<name>_sampled_batch``); the scenario's accepted names, the C
header's list, the manifest and the command help are all made from :data:`KINDS`. Adding a
kind is one row here plus its builder (``control/loop_controllers.py``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..control import loop_controllers as lc
from ..control.controller import Controller
from ..control.inversion import inverse_gains
from ..control.passivity import passivity_gains
from ..control.poles import gains_from_poles

__all__ = [
    "EXACT",
    "KINDS",
    "NAMES",
    "RECOMMENDED",
    "Kind",
    "build_kind",
    "c_kind_list",
    "help_text",
    "kind",
    "kind_gains",
]

FloatArray = NDArray[np.float64]
PdGains = tuple[tuple[float, ...], tuple[float, ...]]
# ``gains(controller, poles, q0, pd_gains, chain_length)`` -> (N, n_gains)
GainDesign = Callable[[Controller, FloatArray, FloatArray, PdGains | None, int], FloatArray]


@dataclass(frozen=True)
class Kind:
    """One controller kind.

    Attributes:
        name: as scenarios and ``--controller`` name it.
        summary: one line for the help and the C header.
        build: the CasADi construction from the exact controller.
        gains: its default gains (pole placement or a joint-level design).
        predictor: it has a closed loop to predict the midpoint hold.
        windup: its ``xi[j]`` integrates joint ``j``'s error (held while ``tau_j`` saturates).
        recommended: the project's controller for a real loop (sensors, rates, model errors).
    """

    name: str
    summary: str
    build: Callable[[Controller], lc.LoopController]
    gains: GainDesign
    predictor: bool
    windup: bool = False
    recommended: bool = False


def _poles(
    c: Controller, poles: FloatArray, q0: FloatArray, pd: PdGains | None, length: int
) -> FloatArray:
    return gains_from_poles(poles)


def _mean(
    c: Controller, poles: FloatArray, q0: FloatArray, pd: PdGains | None, length: int
) -> FloatArray:
    return lc.mean_pole_gains(poles, length)


def _pd(
    c: Controller, poles: FloatArray, q0: FloatArray, pd: PdGains | None, length: int
) -> FloatArray:
    return lc.pd_gains_or_default(c, poles, q0=q0, pd_gains=pd)


def _inverse(
    c: Controller, poles: FloatArray, q0: FloatArray, pd: PdGains | None, length: int
) -> FloatArray:
    return inverse_gains(c, poles, q0=q0)


def _passivity(
    c: Controller, poles: FloatArray, q0: FloatArray, pd: PdGains | None, length: int
) -> FloatArray:
    return passivity_gains(c, poles, q0=q0)


KINDS = (
    Kind(
        "exact",
        "the paper's dynamic feedback linearization (complete model)",
        lc.build_exact,
        _poles,
        predictor=True,
    ),
    Kind(
        "reduced",
        "the same construction on the reduced model (S = 0)",
        lc.build_reduced,
        _mean,
        predictor=True,
    ),
    Kind(
        "rigid",
        "computed torque on the rigid model, motor-side state",
        lc.build_rigid,
        _mean,
        predictor=False,
    ),
    Kind("pd", "motor PD with gravity compensation", lc.build_pd, _pd, predictor=False),
    Kind(
        "inverse",
        "inverse dynamics along the reference, joint PID feedback",
        lc.build_inverse,
        _inverse,
        predictor=True,
        windup=True,
        recommended=True,
    ),
    Kind(
        "passivity",
        "joint-torque feedback, motor PD, rigid feedforward",
        lc.build_passivity,
        _passivity,
        predictor=False,
    ),
)
NAMES = tuple(k.name for k in KINDS)
EXACT = KINDS[0].name  # the ideal loop's controller (and the rollout's)
RECOMMENDED = next(k.name for k in KINDS if k.recommended)


def kind(name: str) -> Kind:
    """The row of ``name``.

    Raises:
        ValueError: no kind of that name.
    """
    for row in KINDS:
        if row.name == name:
            return row
    raise ValueError(f"unknown controller {name!r} (one of {', '.join(NAMES)})")


def build_kind(name: str, controller: Controller) -> lc.LoopController:
    """Controller ``name`` for the robot of the exact ``controller``, checked against its row."""
    row = kind(name)
    built = row.build(controller)
    if built.name != name or (built.predictor is not None) != row.predictor:
        raise AssertionError(f"{name}: the builder disagrees with its row in KINDS")
    if built.windup != row.windup:
        raise AssertionError(f"{name}: windup differs from its row in KINDS")
    return built


def kind_gains(
    name: str,
    chain_length: int,
    controller: Controller,
    poles: FloatArray,
    *,
    q0: FloatArray,
    pd_gains: PdGains | None = None,
) -> FloatArray:
    """Default gains ``N x G`` of controller ``name`` (of jet order ``chain_length``).

    The exact controller: its poles ``(N, L)``; the other linearizing ones each joint's
    mean pole; PD the scenario's ``pd_gains`` or a critically damped default at ``q0``;
    ``inverse`` and ``passivity`` their joint-level designs at ``q0``.
    """
    return kind(name).gains(controller, poles, q0, pd_gains, chain_length)


def help_text() -> str:
    """The kinds for a command's help: ``name`` (summary), the recommended one marked."""
    marks = {EXACT: " (ideal loops)", RECOMMENDED: " (recommended: real loops)"}
    return "; ".join(f"{k.name}{marks.get(k.name, '')}: {k.summary}" for k in KINDS)


def c_kind_list() -> str:
    """The kinds as the C header documents them: ``0 exact, 1 reduced, ...``."""
    return ", ".join(f"{i} {k.name}" for i, k in enumerate(KINDS))
