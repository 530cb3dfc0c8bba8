"""mixedctl: models, feedback linearization and standalone C for mixed rigid/elastic arms.

The public names are imported on first use (PEP 562), so that ``import mixedctl`` (and the
command line's start-up, which a Ctrl-C may interrupt) does not load CasADi and NumPy before
the command asks for them.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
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

_WHERE = {
    "Structure": ".control.structure",
    "analyze_structure": ".control.structure",
    "DescriptionError": ".errors",
    "MixedctlError": ".errors",
    "StructureError": ".errors",
    "RobotDescription": ".model.description",
    "DynamicsModel": ".model.dynamics",
    "build_dynamics": ".model.dynamics",
    "load_description": ".model.loader",
    "parse_description": ".model.loader",
}


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'mixedctl' has no attribute {name!r}")
    return getattr(import_module(_WHERE[name], __name__), name)
