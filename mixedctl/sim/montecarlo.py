"""Monte Carlo studies: draws, runs on every core, statistics that stay flat in N.

A study runs ``N`` samples of one robot, controller and scenario; sample ``s`` has its own
plant parameters and noise seed, drawn from the scenario's ``montecarlo`` section
(``sampled/study.py``) by the generator of its block (``BLOCK`` samples, seeded by
``(seed, block)``). Samples run ``W`` per call in the batched loop (``sim/batch.py``), tasks
of ``chunk`` samples on a thread pool here, or on a Dask cluster (``sim/cluster.py``); the
results are placed by sample index, so the numbers do not depend on threads, workers or the
order in which tasks finish.

Kept in memory: per-sample summaries (peak and RMS error, peak torque and deflection, about
``(3 N + 3) 8`` bytes a sample) and, per time bin and joint, the largest error and a
histogram of the errors (``ENVELOPE_EDGES``), whatever ``N``. Trajectories are kept for the
worst samples only, run again at the end; their statistics must equal the study's (checked).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Mapping
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.prepare import Prepared
from ..errors import MixedctlError
from ..sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
from ..sampled.kinds import kind_gains
from ..sampled.scenario import Scenario
from ..sampled.study import ABSOLUTE, RELATIVE, Distribution, Study
from .batch import BatchResult, lanes, run_lanes
from .runtime import CompiledRobot
from .scenario_run import start_state

__all__ = [
    "BLOCK",
    "ENVELOPE_EDGES",
    "NO_STUDY",
    "StudyInterrupted",
    "StudyPlan",
    "Tally",
    "build_plan",
    "draw",
    "run_local",
    "run_task",
    "tasks",
    "worst_samples",
]

FloatArray = NDArray[np.float64]
BLOCK = 256
WINDOW = 4  # tasks in flight per thread or worker
# |e| histogram edges of the envelopes [rad or m]: 20 per decade from 1e-12 to 1e2, plus an
# underflow and an overflow (non-finite) bin
ENVELOPE_EDGES = np.logspace(-12, 2, 281)
_COLUMN = {
    "link_mass": "mass",
    "link_inertia": "inertia",
    "stiffness": "stiffness",
    "rotor_inertia": "rotor",
    "viscous": "viscous",
    "coulomb": "coulomb",
    "spring_damping": "damping",
}


NO_STUDY = Study(controller=None, perturb={})  # a scenario without a montecarlo section


class StudyInterrupted(MixedctlError):
    """A study stopped before every sample finished (Ctrl-C, a lost worker or cluster)."""

    def __init__(self, message: str, tally: Tally) -> None:
        super().__init__(message)
        self.tally = tally


@dataclass(frozen=True)
class StudyPlan:
    """Everything that defines a study's numbers (picklable: it travels to Dask workers).

    Attributes:
        loop: what the samples share.
        x0: initial plant state.
        base: the scenario's plant parameters (its mismatch and friction).
        names: the parameters' names (manifest ``sampled.parameters``).
        perturb: group -> distribution.
        seed: study seed.
        samples: N.
        elastic: the elastic joints' names.
    """

    loop: LoopInputs
    x0: FloatArray
    base: FloatArray
    names: tuple[str, ...]
    perturb: Mapping[str, Distribution]
    seed: int
    samples: int
    elastic: tuple[str, ...] = ()

    def columns(self, group: str) -> list[tuple[int, int]]:
        """``(index in p, joint)`` of each column of a perturbed group (payload: joint 0)."""
        if group == "payload_mass":
            return [(self.names.index("payload_mass"), 0)]
        prefix = _COLUMN[group] + "["
        cols = [i for i, name in enumerate(self.names) if name.startswith(prefix)]
        pairs = list(zip(cols, range(len(cols)), strict=True))
        if group in ("stiffness", "spring_damping"):  # a rigid joint has no spring
            pairs = [(i, j) for i, j in pairs if self.names[i][len(prefix) : -1] in self.elastic]
        return pairs


def build_plan(
    prep: Prepared,
    robot: CompiledRobot,
    scenario: Scenario,
    *,
    samples: int,
    seed: int,
    controller: str | None = None,
) -> StudyPlan:
    """The study of ``scenario`` for ``samples`` samples (its controller, draws, loop).

    ``controller`` runs the same samples with another controller (``montecarlo.compare``).
    """
    study = scenario.study or NO_STUDY
    name = controller or study.controller or scenario.controllers[0]
    kinds = robot.manifest["sampled"]["kinds"]
    kind = next(i for i, k in enumerate(kinds) if k["name"] == name)
    q0, x0, n_periods = start_state(prep.loaded, scenario)
    gains = kind_gains(
        name, kinds[kind]["L"], prep.controller, prep.poles, q0=q0, pd_gains=scenario.pd_gains
    )
    loop = LoopInputs(
        kind=kind,
        xi0=np.zeros(kinds[kind]["xi_dim"]),
        sc=scenario_numbers(scenario, prep.desc),
        table=prep.reference.table(prep.controller.chain_length),
        gains=gains,
        n_periods=n_periods,
        n_bins=min(study.bins, n_periods + 1),
    )
    return StudyPlan(
        loop=loop,
        x0=x0,
        base=plant_parameters(scenario, prep.desc, prep.plant),
        names=tuple(robot.manifest["sampled"]["parameters"]),
        perturb=dict(study.perturb),
        seed=seed,
        samples=samples,
        elastic=tuple(prep.desc.joints[i].name for i in prep.desc.elastic_indices),
    )


def _block(plan: StudyPlan, block: int) -> tuple[FloatArray, NDArray[np.uint64]]:
    """Parameters and noise seeds of every sample of one block (fixed draw order)."""
    rng = np.random.default_rng([plan.seed, block])
    seeds = rng.integers(0, 2**63, size=BLOCK, dtype=np.uint64)
    params = np.repeat(plan.base[None, :], BLOCK, axis=0)
    for group in RELATIVE + ABSOLUTE:
        dist = plan.perturb.get(group)
        if dist is None:
            continue
        pairs = plan.columns(group)
        cols = [c for c, _ in pairs]
        at = [j for _, j in pairs]  # the distribution's entry of each column
        scale = np.asarray(dist.scale)[at]
        if group in ABSOLUTE:
            high = np.asarray(dist.high)[at]
            params[:, cols] = rng.uniform(scale, high, size=(BLOCK, len(cols)))
        elif dist.kind == "uniform":
            params[:, cols] += scale * rng.uniform(-1, 1, (BLOCK, len(cols)))
        else:  # normal truncated at 3 sd: redraw beyond, in a fixed order
            z = rng.standard_normal((BLOCK, len(cols)))
            while (far := np.abs(z) > 3.0).any():
                z[far] = rng.standard_normal(int(far.sum()))
            params[:, cols] += scale * z
    return params, seeds


def draw(plan: StudyPlan, start: int, stop: int) -> tuple[FloatArray, list[int]]:
    """Parameters (S, NP) and noise seeds of samples ``start .. stop - 1``."""
    rows, seeds = [], []
    for block in range(start // BLOCK, (stop - 1) // BLOCK + 1):
        params, block_seeds = _block(plan, block)
        lo, hi = max(start, block * BLOCK), min(stop, (block + 1) * BLOCK)
        rows.append(params[lo - block * BLOCK : hi - block * BLOCK])
        seeds += [int(v) for v in block_seeds[lo - block * BLOCK : hi - block * BLOCK]]
    return np.concatenate(rows), seeds


def run_task(robot: CompiledRobot, plan: StudyPlan, start: int, stop: int) -> BatchResult:
    """Samples ``start .. stop - 1`` of the study (one task)."""
    params, seeds = draw(plan, start, stop)
    x0 = np.repeat(plan.x0[None, :], stop - start, axis=0)
    return run_lanes(robot, plan.loop, x0=x0, params=params, seeds=seeds)


@dataclass
class Tally:
    """The study's statistics as tasks finish (placed by sample index).

    Attributes:
        samples: N.
        n_joints: joints.
        bins: envelope bins.
        finished: which samples finished.
    """

    samples: int
    n_joints: int
    bins: int
    finished: NDArray[np.bool_] = field(init=False)
    per_sample: dict[str, NDArray[Any]] = field(init=False)
    envelope_max: FloatArray = field(init=False)
    envelope_counts: NDArray[np.int64] = field(init=False)

    def __post_init__(self) -> None:
        s, n = self.samples, self.n_joints
        self.finished = np.zeros(s, dtype=bool)
        self.per_sample = {
            "peak_error": np.zeros((s, n)),
            "rms_error": np.zeros((s, n)),
            "peak_torque": np.zeros((s, n)),
            "peak_deflection": np.zeros(s),
            "done": np.zeros(s, dtype=np.int64),
            "fault": np.zeros(s, dtype=np.int64),
        }
        self.envelope_max = np.zeros((self.bins, n))
        self.envelope_counts = np.zeros((self.bins, n, ENVELOPE_EDGES.size + 1), dtype=np.int64)

    @property
    def count(self) -> int:
        """Samples finished so far."""
        return int(self.finished.sum())

    def add(self, start: int, result: BatchResult) -> None:
        """Place the results of samples ``start ..``."""
        sl = slice(start, start + len(result.done))
        if self.finished[sl].any():
            raise RuntimeError(f"samples from {start} were reported twice")
        for key, values in self.per_sample.items():
            values[sl] = getattr(result, key)
        self.finished[sl] = True
        env = result.envelope  # (S, bins, N)
        if env.size:
            np.maximum(self.envelope_max, env.max(axis=0), out=self.envelope_max)
            width = ENVELOPE_EDGES.size + 1
            index = np.searchsorted(ENVELOPE_EDGES, np.nan_to_num(env, nan=np.inf), side="right")
            cell = np.arange(self.bins * self.n_joints).reshape(self.bins, self.n_joints)
            flat = (cell[None, :, :] * width + index).ravel()
            self.envelope_counts += np.bincount(flat, minlength=cell.size * width).reshape(
                self.envelope_counts.shape
            )

    def envelope_quantile(self, q: float) -> FloatArray:
        """Per bin and joint: the histogram edge at or above the ``q`` quantile of ``|e|``."""
        cum = np.cumsum(self.envelope_counts, axis=2)
        total = cum[:, :, -1:]
        k = np.argmax(cum >= np.maximum(1, np.ceil(q * total)), axis=2)
        upper = np.append(ENVELOPE_EDGES, np.inf)
        out: FloatArray = np.where(total[:, :, 0] > 0, upper[k], np.nan)
        return out


def worst_samples(tally: Tally, count: int) -> list[int]:
    """The ``count`` finished samples of largest peak error (stopped ones first)."""
    done = np.flatnonzero(tally.finished)
    if not done.size or count <= 0:
        return []
    stopped = tally.per_sample["fault"][done] != 0
    peak = tally.per_sample["peak_error"][done].max(axis=1)
    order = np.lexsort((done, -peak, ~stopped))  # stopped first, then by peak, then index
    return [int(done[i]) for i in order[:count]]


def tasks(samples: int, chunk: int) -> list[tuple[int, int]]:
    """``(start, stop)`` of each task."""
    return [(a, min(a + chunk, samples)) for a in range(0, samples, chunk)]


def run_local(
    robot: CompiledRobot,
    plan: StudyPlan,
    *,
    threads: int | None = None,
    chunk: int | None = None,
    on_progress: Callable[[int], None] | None = None,
) -> Tally:
    """The study on a thread pool in this process.

    Raises:
        StudyInterrupted: Ctrl-C; the running tasks finish, the others are not started.
    """
    tally = Tally(samples=plan.samples, n_joints=robot.dims["N"], bins=plan.loop.n_bins)
    size = chunk or lanes(robot)  # the library's own (its <NAME>_LANES may be overridden)
    workers = threads or os.cpu_count() or 1
    pool = ThreadPoolExecutor(max_workers=workers)
    pending: dict[Future[BatchResult], int] = {}
    todo = iter(tasks(plan.samples, size))
    try:  # (a task's error propagates; the finally lets no task run on behind it)
        while True:  # at most WINDOW tasks per thread in flight: memory flat in N
            for start, stop in todo:
                pending[pool.submit(run_task, robot, plan, start, stop)] = start
                if len(pending) >= WINDOW * workers:
                    break
            if not pending:
                break
            _collect(pending, tally, on_progress)
    except KeyboardInterrupt:
        pool.shutdown(wait=True, cancel_futures=True)
        for future, start in pending.items():  # what finished meanwhile still counts
            if future.done() and not future.cancelled() and future.exception() is None:
                tally.add(start, future.result())
        raise StudyInterrupted(
            f"interrupted: {tally.count} of {plan.samples} samples finished", tally
        ) from None
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    return tally


def _collect(
    pending: dict[Future[BatchResult], int],
    tally: Tally,
    on_progress: Callable[[int], None] | None,
) -> None:
    """Place the results of the tasks that finish next (removing them from ``pending``)."""
    finished: set[Future[BatchResult]] = set()
    while not finished:
        finished, _ = wait(list(pending), timeout=0.2, return_when=FIRST_COMPLETED)
    for future in finished:
        start = pending.pop(future)
        tally.add(start, future.result())
        if on_progress is not None:
            on_progress(tally.count)


def quantiles(values: Iterable[float] | FloatArray, qs: tuple[float, ...]) -> list[float]:
    """Quantiles that are sample values (``inverted_cdf``: no interpolation through inf).

    NaN for no values (a study stopped before any sample finished).
    """
    arr = np.asarray(values, dtype=float)
    if arr.size == 0:
        return [float("nan") for _ in qs]
    return [float(np.quantile(arr, q, method="inverted_cdf")) for q in qs]
