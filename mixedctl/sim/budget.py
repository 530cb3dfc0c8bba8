"""Run sizes checked before a run: whole steps, C int range, and memory for the results.

A trajectory is kept in memory (every state, torque and desired position); ``--t-final 1e9``
would ask for hundreds of TiB. The estimate is made before anything is allocated, from what
each command keeps (``simulate``, ``simulate --scenario``, ``verify``, ``montecarlo``: see
the ``*_bytes`` functions), and compared with what this process may still allocate: the
memory the kernel reports as available, the cgroup's limit, and the address-space and data
limits (``ulimit -v``, ``prlimit --as``) less what the process already maps. An oversized run
is refused with one line instead of ending in ``MemoryError`` (or the OOM killer) after
minutes.
"""

from __future__ import annotations

import resource
from pathlib import Path

from ..errors import MixedctlError

__all__ = [
    "MAX_STEPS",
    "RunSizeError",
    "available_memory",
    "check_bytes",
    "check_run_size",
    "scenario_bytes_per_period",
    "step_count",
    "study_bytes",
]

MAX_STEPS = 2**31 - 2  # the rollout's step counter is a C int
_FALLBACK_AVAILABLE = 4 << 30


class RunSizeError(MixedctlError):
    """A run that does no step, or that would not fit in memory."""


def _meminfo() -> int | None:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def _status_bytes(field: str) -> int | None:
    """``VmSize`` or ``VmData`` of this process [bytes], from ``/proc/self/status``."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(f"{field}:"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def _cgroup_headroom() -> int | None:
    """``memory.max - memory.current`` of this process's cgroup (v2), if limited."""
    try:
        rel = Path("/proc/self/cgroup").read_text().strip().split("::", 1)[1]
        folder = Path("/sys/fs/cgroup") / rel.lstrip("/")
        limit = (folder / "memory.max").read_text().strip()
        if limit == "max":
            return None
        return int(limit) - int((folder / "memory.current").read_text())
    except (OSError, ValueError, IndexError):
        return None


def available_memory() -> int:
    """Bytes this process may still allocate: the least of what the kernel reports.

    ``MemAvailable`` (else 4 GiB), the cgroup's ``memory.max`` less its use, and the soft
    ``RLIMIT_AS`` / ``RLIMIT_DATA`` less the process's ``VmSize`` / ``VmData``.
    """
    candidates = [_meminfo() or _FALLBACK_AVAILABLE]
    cgroup = _cgroup_headroom()
    if cgroup is not None:
        candidates.append(cgroup)
    for limit, field in ((resource.RLIMIT_AS, "VmSize"), (resource.RLIMIT_DATA, "VmData")):
        soft = resource.getrlimit(limit)[0]
        used = _status_bytes(field)
        if soft != resource.RLIM_INFINITY and used is not None:
            candidates.append(soft - used)
    return max(0, min(candidates))


def step_count(
    *, t_final: float, step: float, source: str, minimum: int = 1, unit: str = "step"
) -> int:
    """``round(t_final / step)``, refusing fewer than ``minimum`` and more than ``MAX_STEPS``."""
    ratio = t_final / step
    if not ratio < MAX_STEPS:
        raise RunSizeError(
            f"{source}: t_final / {unit} = {ratio:.3g} {unit}s, more than {MAX_STEPS}: use a "
            f"{'lower rate' if unit == 'period' else 'larger step'} or a shorter run"
        )
    steps = round(ratio)
    if steps < minimum:
        raise RunSizeError(f"{source}: t_final {t_final:g} s with step {step:g} s makes no step")
    return steps


def check_run_size(*, steps: int, bytes_per_step: int, source: str, fraction: float = 0.5) -> None:
    """Refuse a run whose results would need more than ``fraction`` of the available memory."""
    check_bytes(
        need=(steps + 1) * bytes_per_step, source=source, what=f"{steps} steps", fraction=fraction
    )


def check_bytes(
    *,
    need: int,
    source: str,
    what: str,
    fraction: float = 0.5,
    advice: str = "use a larger step or a shorter run",
) -> None:
    """Refuse a run that would keep ``need`` bytes, more than ``fraction`` of what is free."""
    budget = int(available_memory() * fraction)
    if need > budget:
        raise RunSizeError(
            f"{source}: {what} would keep about {need / 2**30:.3g} GiB of results in "
            f"memory, more than the {budget / 2**30:.3g} GiB allowed ({fraction:.0%} of what "
            f"this process may still allocate): {advice}"
        )


def scenario_bytes_per_period(*, n: int, nx: int, n_elastic: int, controllers: int) -> int:
    """What ``simulate --scenario`` keeps per controller period [bytes].

    Shared: the times and the desired positions (with the jet's temporaries); per controller:
    the states, torques, deflections and sensor readings, and the metrics' error temporaries.
    """
    shared = 1 + 3 * n
    per_run = nx + n + n_elastic + (n + 2 * n_elastic) + 3 * n
    return 8 * (shared + controllers * per_run)


def study_bytes(
    *,
    samples: int,
    n: int,
    nx: int,
    n_periods: int,
    bins: int,
    kept: int,
    in_flight: int,
    edges: int,
) -> int:
    """What a Monte Carlo study keeps [bytes].

    The per-sample statistics (``3 N + 3`` numbers each), the envelope histogram (``bins x N
    x edges``), the results of the tasks in flight (``in_flight`` samples, each its envelope
    and statistics), the kept samples' trajectories (``kept x periods x (NX + N)``, rerun
    here) and the desired positions of the figures.
    """
    per_sample = samples * (3 * n + 3)
    histogram = bins * n * (edges + 2)
    flight = in_flight * (bins * n + 3 * n + 1)
    trajectories = (kept + 1) * (n_periods + 1) * (nx + n)
    figures = 3 * (n_periods + 1) * (n + 1)
    return 8 * (per_sample + histogram + flight + trajectories + figures)
