"""mixedctl: models, feedback linearization and standalone C for mixed rigid/elastic arms."""

from .control.structure import Structure, analyze_structure
from .errors import DescriptionError, MixedctlError, StructureError
from .model.description import RobotDescription
from .model.dynamics import DynamicsModel, build_dynamics
from .model.loader import load_description, parse_description

__all__ = [
    "DescriptionError",
    "DynamicsModel",
    "MixedctlError",
    "RobotDescription",
    "Structure",
    "StructureError",
    "analyze_structure",
    "build_dynamics",
    "load_description",
    "parse_description",
]

__version__ = "0.1.0"
