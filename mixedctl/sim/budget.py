"""Run sizes checked before a run: whole steps, C int range, and memory for the results.

A trajectory is kept in memory (every state, torque and desired position); ``--t-final 1e9``
would ask for hundreds of TiB. The estimate is made before anything is allocated and compared
with the memory the kernel reports as available, so an oversized run is refused with one line
instead of ending in ``MemoryError`` (or the OOM killer) after minutes.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import MixedctlError

__all__ = ["MAX_STEPS", "RunSizeError", "available_memory", "check_run_size", "step_count"]

MAX_STEPS = 2**31 - 2  # the rollout's step counter is a C int
_FALLBACK_AVAILABLE = 4 << 30


class RunSizeError(MixedctlError):
    """A run that does no step, or that would not fit in memory."""


def available_memory() -> int:
    """Bytes the kernel reports as available (``MemAvailable``), else 4 GiB."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return _FALLBACK_AVAILABLE


def step_count(*, t_final: float, step: float, source: str) -> int:
    """``round(t_final / step)``, refusing zero steps and counts beyond ``MAX_STEPS``."""
    ratio = t_final / step
    if not ratio < MAX_STEPS:
        raise RunSizeError(
            f"{source}: t_final / step = {ratio:.3g} steps, more than {MAX_STEPS}: use a larger "
            "step or a shorter run"
        )
    steps = round(ratio)
    if steps < 1:
        raise RunSizeError(f"{source}: t_final {t_final:g} s with step {step:g} s makes no step")
    return steps


def check_run_size(*, steps: int, bytes_per_step: int, source: str, fraction: float = 0.5) -> None:
    """Refuse a run whose results would need more than ``fraction`` of the available memory."""
    need = (steps + 1) * bytes_per_step
    budget = int(available_memory() * fraction)
    if need > budget:
        raise RunSizeError(
            f"{source}: {steps} steps would keep about {need / 2**30:.3g} GiB of results in "
            f"memory, more than the {budget / 2**30:.3g} GiB allowed ({fraction:.0%} of what "
            "is available): use a larger step or a shorter run"
        )
