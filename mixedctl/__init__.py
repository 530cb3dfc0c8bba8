"""mixedctl: models, feedback linearization and standalone C for mixed rigid/elastic arms."""

from .description import RobotDescription
from .dynamics import DynamicsModel, build_dynamics
from .errors import DescriptionError, MixedctlError, StructureError
from .loader import load_description, parse_description
from .structure import Structure, analyze_structure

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
