"""The true plant as a description of its own (a scenario's ``plant:`` key).

A scenario runs the robot's controllers on a plant. By default the plant is the robot's own
description with the scenario's ``mismatch`` and ``friction``; with ``plant: FILE.yaml`` it is
another description of the same arm: the same joints, kinematics, gears and motor placement,
its own masses, inertias, rotors, stiffnesses and drive friction (an identified description
run against the true one, or the other way round). ``mismatch`` and ``friction`` then apply to
that plant.

The compiled loop keeps one parametric plant per library (``model/parametric.py``): it is
generated from :func:`loop_plant`, the plant's description with the robot's name and the
robot's stiffnesses, and the plant's own stiffness enters as the run-time factor
``K_plant / K_robot`` (:func:`stiffness_ratio`). So the loop's torque sensors, which read
``K_robot`` times that factor, read the plant's spring, and the robot's ``K`` derives the link
position as before.
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import DescriptionError
from ..model.description import RobotDescription
from ..model.loader import load_description
from .scenario import Scenario

__all__ = ["library_digest", "load_plant", "loop_plant", "scenario_plant", "stiffness_ratio"]

# what a plant may change: the inertial values, stiffness, friction; and what only names or
# draws it (everything else is the arm's structure, which must be the robot's)
_FREE_JOINT = {"link", "stiffness", "friction", "limits", "visuals"}
_FREE_MOTOR = {"rotor_mass", "rotor_inertia", "rotor_transverse_inertia"}
_FREE_TOP = {"name", "joints", "controller", "simulation", "trajectory", "source", "notes",
             "base_visuals", "unused"}  # fmt: skip


def _first_difference(robot: dict[str, Any], plant: dict[str, Any]) -> str | None:
    for key in sorted(set(robot) - _FREE_TOP):
        if robot[key] != plant.get(key):
            return key
    if len(robot["joints"]) != len(plant["joints"]):
        return "joints (their number)"
    for k, (a, b) in enumerate(zip(robot["joints"], plant["joints"], strict=True)):
        for key in sorted(set(a) - _FREE_JOINT - {"motor"}):
            if a[key] != b.get(key):
                return f"joints[{k}].{key}"
        for key in sorted(set(a["motor"]) - _FREE_MOTOR):
            if a["motor"][key] != b["motor"].get(key):
                return f"joints[{k}].motor.{key}"
    return None


def load_plant(path: Path, robot: RobotDescription, *, source: str) -> RobotDescription:
    """The plant description at ``path``, checked to be ``robot``'s arm.

    Raises:
        DescriptionError: the plant file is bad (its file and key named), or its structure
            is not the robot's (the scenario's ``plant`` key and the first difference).
    """
    plant = load_description(path)
    where = _first_difference(asdict(robot), asdict(plant))
    if where is not None:
        raise DescriptionError(
            source,
            "plant",
            f"{path} is not the same arm as {robot.source}: {where} differs (a plant may "
            "change masses, inertias, rotors, stiffness and friction only)",
        )
    return plant  # its stiffnesses are positive: the loader's range


def scenario_plant(scenario: Scenario, robot: RobotDescription) -> RobotDescription | None:
    """The scenario's ``plant:`` loaded and checked against ``robot``, or ``None``.

    Raises:
        DescriptionError: as :func:`load_plant`.
    """
    if scenario.plant is None:
        return None
    return load_plant(Path(scenario.plant), robot, source=scenario.source)


def loop_plant(robot: RobotDescription, plant: RobotDescription) -> RobotDescription:
    """``plant`` under the robot's name and with the robot's stiffnesses (module docstring)."""
    joints = tuple(
        replace(p, stiffness=r.stiffness) for r, p in zip(robot.joints, plant.joints, strict=True)
    )
    return replace(plant, name=robot.name, joints=joints)


def stiffness_ratio(robot: RobotDescription, plant: RobotDescription) -> NDArray[np.float64]:
    """``K_plant / K_robot`` per joint (1 for a rigid joint)."""
    return np.array(
        [
            float(p.stiffness or 0.0) / float(r.stiffness or 1.0) if r.elastic else 1.0
            for r, p in zip(robot.joints, plant.joints, strict=True)
        ]
    )


def library_digest(robot: RobotDescription, plant: RobotDescription | None) -> str:
    """The description digest a library is held to: the robot's, with its plant if any."""
    if plant is None:
        return robot.digest()
    return hashlib.sha256(f"{robot.digest()}\0plant\0{plant.digest()}".encode()).hexdigest()
