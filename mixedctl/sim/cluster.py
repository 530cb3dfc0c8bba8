"""A Monte Carlo study on a ``dask.distributed`` cluster (``montecarlo --scheduler ADDRESS``).

The generated sources and the manifest travel once to every worker in a ``WorkerPlugin``; on
setup the worker builds them with its own compiler into its machine's cache
(``MIXEDCTL_CACHE``, default ``~/.cache/mixedctl/libraries``), unless an identical build is
there (``codegen.artifacts.publish_shipped``: keyed by the sources, compiler, flags and CPU;
the folder lock makes the workers of one machine compile once), and loads the library once.
Tasks of ``chunk`` samples draw their own samples (``sim/montecarlo.draw``) and send back
only their statistics, which stream into the same ``Tally`` as the local threads' (the
numbers are identical, tested). The study's plan travels in a second plugin, not as scattered
data: the scheduler's Active Memory Manager trims a broadcast key to one replica, and a killed
worker holding that one took the plan with it ("cancelled for reason: already forgotten"); a
plugin is set up on every worker that joins, the nanny's replacement included. A worker
that dies has its tasks run again elsewhere by the scheduler, with the same inputs; a study
that cannot finish (Ctrl-C, the cluster gone, a task failing again and again) raises
``StudyInterrupted`` with what finished.
"""

from __future__ import annotations

import itertools
import os
import threading
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

from distributed import Client, WorkerPlugin, as_completed, get_worker

from ..codegen.artifacts import publish_shipped
from .batch import BatchResult
from .montecarlo import WINDOW, StudyInterrupted, StudyPlan, Tally, run_task, tasks
from .runtime import CompiledRobot

__all__ = ["LibraryPlugin", "PlanPlugin", "cache_root", "run_cluster"]

# samples per cluster task: a task of the 2R's 10 s study runs for seconds (about 100 samples
# per second per core), long against the scheduler's round trip
CLUSTER_CHUNK = 256


def cache_root() -> Path:
    """Where workers keep their builds: ``$MIXEDCTL_CACHE`` or ``~/.cache/mixedctl``."""
    env = os.environ.get("MIXEDCTL_CACHE")
    root = Path(env) if env else Path.home() / ".cache" / "mixedctl"
    return root / "libraries"


class LibraryPlugin(WorkerPlugin):
    """A worker plugin that builds (where missing) and loads one generated library.

    Attributes:
        name: ``mixedctl-<source hash>``: one plugin per library.
        robot: the loaded library (after ``setup``).
    """

    def __init__(self, files: dict[str, str], manifest: dict[str, Any]) -> None:
        self.files = files
        self.manifest = manifest
        self.name = f"mixedctl-{manifest['source_sha256'][:16]}"
        self.robot: CompiledRobot | None = None

    def setup(self, worker: Any = None) -> None:
        """Build where missing and load (once per worker)."""
        del worker
        root = cache_root()
        root.mkdir(parents=True, exist_ok=True)
        folder = root / f"{self.manifest['robot']}-{self.manifest['source_sha256'][:16]}"
        report = publish_shipped(self.files, self.manifest, folder)
        self.robot = CompiledRobot(
            report.directory, digest=self.manifest["description_sha256"], manifest=report.manifest
        )

    def teardown(self, worker: Any = None) -> None:
        """Nothing to release (the library stays loaded with the process)."""
        del worker


class PlanPlugin(WorkerPlugin):
    """A worker plugin holding one study's plan (on every worker, joiners included).

    Attributes:
        name: ``mixedctl-plan-<uuid>``: one per study, unregistered when it ends.
        plan: the study's plan.
    """

    def __init__(self, plan: StudyPlan) -> None:
        self.plan = plan
        self.name = f"mixedctl-plan-{uuid.uuid4().hex}"


def _plugin(name: str, attribute: str) -> Any:
    """The ``attribute`` of this worker's plugin ``name`` (set up before any task runs)."""
    value = getattr(get_worker().plugins.get(name), attribute, None)
    if value is None:
        raise RuntimeError(f"worker has no plugin {name} (joined during setup?)")
    return value


def _task(plugin: str, plan: str, start: int, stop: int) -> tuple[int, BatchResult]:
    """One task on a worker: its plugins' library and plan, samples ``start .. stop - 1``."""
    return start, run_task(_plugin(plugin, "robot"), _plugin(plan, "plan"), start, stop)


def run_cluster(
    address: str,
    files: dict[str, str],
    manifest: dict[str, Any],
    plan: StudyPlan,
    *,
    n_joints: int,
    chunk: int = CLUSTER_CHUNK,
    on_progress: Callable[[int], None] | None = None,
    stop: threading.Event | None = None,
) -> Tally:
    """The study on the cluster whose scheduler is at ``address``.

    Raises:
        StudyInterrupted: Ctrl-C (or ``stop`` set), the cluster lost, or a task failed.
    """
    tally = Tally(samples=plan.samples, n_joints=n_joints, bins=plan.loop.n_bins)
    plugin = LibraryPlugin(files, manifest)
    try:
        client: Any = Client(address)  # type: ignore[no-untyped-call]
    except (OSError, TimeoutError) as exc:
        raise StudyInterrupted(
            f"cluster at {address} failed ({type(exc).__name__}: {exc}): "
            f"0 of {plan.samples} samples finished",
            tally,
        ) from None
    except Exception as exc:  # a port that answers junk ("Maximum allowed dimension exceeded")
        raise StudyInterrupted(
            f"cluster at {address} failed (it did not answer as a Dask scheduler: "
            f"{type(exc).__name__}: {str(exc)[:80]}): 0 of {plan.samples} samples finished",
            tally,
        ) from None
    with client:
        futures: list[Any] = []
        study = PlanPlugin(plan)
        try:
            _register(client, plugin)
            client.register_plugin(study, name=study.name)
            todo = iter(tasks(plan.samples, chunk))
            window = WINDOW * max(1, sum(client.nthreads().values()))
            futures = [
                client.submit(_task, plugin.name, study.name, a, b, pure=False)
                for a, b in itertools.islice(todo, window)
            ]
            running: Any = as_completed(futures)  # type: ignore[no-untyped-call]
            for future in running:  # at most `window` tasks in flight: memory flat in N
                start, result = future.result()
                for a, b in itertools.islice(todo, 1):
                    futures.append(client.submit(_task, plugin.name, study.name, a, b, pure=False))
                    running.add(futures[-1])
                tally.add(start, result)
                if on_progress is not None:
                    on_progress(tally.count)
                if stop is not None and stop.is_set():
                    raise KeyboardInterrupt
        except KeyboardInterrupt:
            client.cancel(futures)
            raise StudyInterrupted(
                f"interrupted: {tally.count} of {plan.samples} samples finished", tally
            ) from None
        except StudyInterrupted:
            raise
        except Exception as exc:  # the cluster's failures: lost workers, scheduler, tasks
            client.cancel(futures)
            raise StudyInterrupted(
                f"cluster at {address} failed ({type(exc).__name__}: {exc}): "
                f"{tally.count} of {plan.samples} samples finished",
                tally,
            ) from None
        finally:
            _unregister(client, study.name)
    return tally


def _unregister(client: Any, name: str) -> None:
    """Drop a study's plan from the cluster; a cluster already gone has nothing to drop."""
    try:
        client.unregister_worker_plugin(name)
    except Exception:  # never registered, or the scheduler lost: the study's error stands
        return


def _register(client: Any, plugin: LibraryPlugin) -> None:
    """Register the plugin on every worker (builds there); a build failure names the worker."""
    replies = client.register_plugin(plugin, name=plugin.name)
    bad = {
        w: r
        for w, r in (replies or {}).items()
        if isinstance(r, dict) and r.get("status") == "error"
    }
    if bad:
        worker, reply = next(iter(bad.items()))
        raise RuntimeError(f"worker {worker} could not build the library: {reply.get('exception')}")
