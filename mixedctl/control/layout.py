"""The compensator's layout and the operation count of a graph (``controller.py``)."""

from __future__ import annotations

from dataclasses import dataclass

from ..model.dynamics import DynamicsModel
from ..model.linalg import count_operations
from .structure import Structure

__all__ = ["CompensatorLayout", "compensator_layout", "count_operations"]


@dataclass(frozen=True)
class CompensatorLayout:
    """Indices into ``xi`` of each chain (see the module docstring).

    Attributes:
        zeta: per rigid joint (chain order), the indices of ``zeta_{r,1..R}``.
        phi: per elastic joint, the indices of ``phi~_{i,1..r_i-2}``.
        psi: per elastic joint, the indices of ``psi~_{i,1..R-r_i}``.
        names: a readable name of every entry of ``xi``.
    """

    zeta: tuple[tuple[int, ...], ...]
    phi: tuple[tuple[int, ...], ...]
    psi: tuple[tuple[int, ...], ...]
    names: tuple[str, ...]

    @property
    def dim(self) -> int:
        """Compensator dimension ``P``."""
        return len(self.names)


def compensator_layout(model: DynamicsModel, s: Structure) -> CompensatorLayout:
    """The chains of ``xi`` in order: ``zeta`` per rigid joint, ``phi~``, then ``psi~``."""
    names: list[str] = []
    joints = model.desc.joints

    def chain(prefix: str, joint: str, length: int) -> tuple[int, ...]:
        start = len(names)
        names.extend(f"{prefix}[{joint},{k + 1}]" for k in range(length))
        return tuple(range(start, start + length))

    zeta = tuple(chain("zeta", joints[i].name, s.zeta_length) for i in model.desc.rigid_indices)
    el = model.desc.elastic_indices
    phi = tuple(chain("phi", joints[i].name, s.phi_lengths[e]) for e, i in enumerate(el))
    psi = tuple(chain("psi", joints[i].name, s.psi_lengths[e]) for e, i in enumerate(el))
    return CompensatorLayout(zeta=zeta, phi=phi, psi=psi, names=tuple(names))
