"""``mixedctl montecarlo ROBOT --scenario FILE --samples N``: a Monte Carlo study.

Draws the samples of the scenario's ``montecarlo`` section, runs them in the batched loop on
every core (or on a Dask cluster with ``--scheduler``), prints percentiles and the worst
samples, and writes JSON, figures and the worst samples' trajectories. An interrupted study
(Ctrl-C: exit 130; a cluster that failed: exit 3) reports what finished, marked incomplete.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from ..codegen.batch_part import LANES
from ..control.prepare import Loaded, Prepared, build, load
from ..errors import CheckFailedError, DescriptionError, MixedctlError
from ..files import write_file
from ..progress import Phase, phases
from ..sampled.inputs import check_sensing
from ..sampled.scenario import Scenario, load_scenario
from ..sim.batch import lanes
from ..sim.budget import check_bytes, study_bytes
from ..sim.montecarlo import (
    ENVELOPE_EDGES,
    NO_STUDY,
    WINDOW,
    StudyInterrupted,
    StudyPlan,
    Tally,
    build_plan,
    run_local,
    worst_samples,
)
from ..sim.rollout import compiled_robot
from ..sim.runtime import CompiledRobot
from ..sim.scenario_run import periods
from ..sim.study_report import compared_row, rerun, study_data, study_table
from .args import announce, stem
from .outputs import OutputPathError, check_output_dir

__all__ = [
    "EXIT_INCOMPLETE",
    "EXIT_INTERRUPTED",
    "check_arguments",
    "check_study",
    "montecarlo_command",
    "register",
    "run",
]

EXIT_INTERRUPTED = 130  # Ctrl-C (128 + SIGINT)
EXIT_INCOMPLETE = 3  # the cluster failed before every sample finished
MAX_SAMPLES = 10**8
MAX_SEED = 2**63 - 1  # as the scenario's seed key


@contextmanager
def _progress(total: int, *, enabled: bool) -> Iterator[Callable[[int], None]]:
    """A progress bar on stderr (a terminal only): samples done, rate, time left."""
    if not (enabled and sys.stderr.isatty()):
        yield lambda done: None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    columns = ("[progress.description]{task.description}", BarColumn(), MofNCompleteColumn(),
               TimeRemainingColumn())  # fmt: skip
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("samples", total=total)
        yield lambda done: bar.update(task, completed=done)


def _check_study_size(
    loaded: Loaded, scenario: Scenario, args: argparse.Namespace, *, kept: int
) -> None:
    """Refuse a study that would not fit in memory (before anything is built)."""
    study = scenario.study or NO_STUDY
    n_periods = periods(loaded, scenario)
    threads = args.threads or os.cpu_count() or 1
    need = study_bytes(samples=args.samples, n=loaded.desc.n_joints,
                       nx=loaded.model.n_state, n_periods=n_periods,
                       bins=min(study.bins, n_periods + 1), kept=kept + study.worst,
                       in_flight=WINDOW * threads * LANES,
                       edges=ENVELOPE_EDGES.size)  # fmt: skip
    check_bytes(need=need, source=scenario.source,
                what=f"{args.samples} samples of {n_periods} periods",
                advice="use fewer samples, a lower rate or a shorter run")  # fmt: skip


@contextmanager
def _one_interrupt() -> Iterator[None]:
    """The first Ctrl-C stops the study; later ones are noted and ignored until it reports.

    Without this, a second Ctrl-C while the running tasks finish or the worst samples run
    again would drop the report of what finished.
    """
    if threading.current_thread() is not threading.main_thread():
        yield  # signal handlers belong to the main thread
        return
    previous = signal.getsignal(signal.SIGINT)
    pressed = False

    def handler(signum: int, frame: Any) -> None:
        nonlocal pressed
        del signum, frame
        if not pressed:
            pressed = True
            raise KeyboardInterrupt
        print("mixedctl: stopping; the report of what finished follows", file=sys.stderr)

    signal.signal(signal.SIGINT, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _keep(text: str | None, samples: int) -> list[int]:
    if not text:
        return []
    try:
        values = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise MixedctlError("--keep: expected comma-separated sample indices") from None
    bad = [v for v in values if not 0 <= v < samples]
    if bad:
        raise MixedctlError(f"--keep: sample {bad[0]} is not in 0 .. {samples - 1}")
    return values


# a scheduler's address as ``distributed`` takes it from another process: TCP or TLS, a host
# name, IPv4 address or bracketed IPv6 address, and a port
_ADDRESS = re.compile(
    r"(?:tcp|tls)://(?:[A-Za-z0-9](?:[A-Za-z0-9.-]{0,251}[A-Za-z0-9])?|\[[0-9A-Fa-f:.]{2,45}\])"
    r":(?P<port>[0-9]{1,5})\Z"
)


def check_arguments(args: argparse.Namespace) -> None:
    """The command's own numbers and the scheduler address, before anything is built.

    Raises:
        MixedctlError: one line naming the option.
    """
    if not 1 <= args.samples <= MAX_SAMPLES:
        raise MixedctlError(f"--samples: must be from 1 to {MAX_SAMPLES}, got {args.samples}")
    if args.threads is not None and not 1 <= args.threads <= 1024:
        raise MixedctlError(f"--threads: must be from 1 to 1024, got {args.threads}")
    if args.seed is not None and not 0 <= args.seed <= MAX_SEED:
        raise MixedctlError(f"--seed: must be from 0 to {MAX_SEED} (the scenario's range), "
                            f"got {args.seed}")  # fmt: skip
    if args.scheduler is not None:
        address = args.scheduler
        match = _ADDRESS.match(address)
        if address.startswith("inproc://"):
            raise MixedctlError("--scheduler: inproc:// names a scheduler inside one process; "
                                "give the tcp://HOST:PORT of a running scheduler")  # fmt: skip
        if match is None or not 1 <= int(match["port"]) <= 65535:
            raise MixedctlError("--scheduler: expected tcp://HOST:PORT or tls://HOST:PORT (port "
                                f"1 to 65535), got {address[:80]!r}")  # fmt: skip


def check_study(args: argparse.Namespace, loaded: Loaded) -> tuple[Scenario, list[int]]:
    """The study's scenario and the samples to keep, every check made before the build.

    ``args`` have passed :func:`check_arguments`.

    Raises:
        MixedctlError: one line naming the file (or option) and the key.
    """
    desc = loaded.desc
    scenario = load_scenario(args.scenario, n_joints=desc.n_joints)
    check_sensing(scenario, desc)
    if scenario.plant is not None:
        raise DescriptionError(scenario.source, "plant",
                               "the Monte Carlo study runs the robot's own plant "
                               "(simulate --scenario runs a plant: of its own)")  # fmt: skip
    if scenario.estimator is not None:
        raise DescriptionError(scenario.source, "estimator",
                               "the Monte Carlo loop has no estimator yet (simulate --scenario "
                               "runs it)")  # fmt: skip
    keep = _keep(args.keep, args.samples)
    _check_study_size(loaded, scenario, args, kept=len(set(keep)))
    if args.plot:
        check_output_dir(Path(args.plot), option="--plot")
    return scenario, keep


def montecarlo_command(
    args: argparse.Namespace, prep: Prepared, scenario: Scenario, keep: list[int], *,
    stem: str, phase: Phase,
) -> int:  # fmt: skip
    """Run the study of :func:`check_study`; print, write, and return the exit code."""
    desc = prep.desc
    robot, report = compiled_robot(prep, out_root=Path(args.out), stem=stem, phase=phase)
    seed = scenario.seed if args.seed is None else args.seed
    plan = build_plan(prep, robot, scenario, samples=args.samples, seed=seed)
    start = time.perf_counter()
    with _one_interrupt():
        code = 0
        with _progress(args.samples, enabled=not args.json) as progress:
            try:
                tally = _run(args, robot, report.directory, plan, progress)
            except StudyInterrupted as exc:
                tally = exc.tally
                code = EXIT_INTERRUPTED if str(exc).startswith("interrupted") else EXIT_INCOMPLETE
                print(f"mixedctl: {exc}", file=sys.stderr)
        elapsed = time.perf_counter() - start
        worst = worst_samples(tally, (scenario.study or NO_STUDY).worst)
        try:
            kept = rerun(robot, plan, tally, list(dict.fromkeys(worst + keep)))
        except KeyboardInterrupt:  # the first Ctrl-C, after the study: report without them
            print("mixedctl: interrupted while the worst samples ran again; the report follows "
                  "without their trajectories", file=sys.stderr)  # fmt: skip
            code, worst = EXIT_INTERRUPTED, []
            kept = rerun(robot, plan, tally, [])
        if not kept.matches:
            if args.scheduler is None:  # same machine, same library: must be the same bits
                raise CheckFailedError("the worst samples run again gave other numbers (a bug)")
            print("mixedctl: warning: the worst samples run again here differ from the cluster's "
                  "(another CPU or C library on the workers)", file=sys.stderr)  # fmt: skip
        data = study_data(plan, tally, joints=[j.name for j in desc.joints], worst=kept,
                          period=scenario.period)  # fmt: skip
        data["worst"] = [w for w in data["worst"] if w["sample"] in worst]
        if code == 0:  # the same samples with the compared controllers
            data["compare"], code = _compare(args, prep, robot, scenario, report.directory,
                                             seed=seed)  # fmt: skip
        data |= {"name": desc.name, "scenario": scenario.source,
                 "controller": robot.manifest["sampled"]["kinds"][plan.loop.kind]["name"],
                 "controller_chosen": "given" if scenario.controllers_given
                 or (scenario.study or NO_STUDY).controller else "recommended",
                 "rate_hz": scenario.rate, "t_final_s": plan.loop.n_periods * scenario.period,
                 "where": args.scheduler or f"{args.threads or 'all'} local threads",
                 "lanes": lanes(robot), "elapsed_s": elapsed,
                 "samples_per_s": tally.count / elapsed if elapsed > 0 else None}  # fmt: skip
        if args.plot:
            finished = tally.finished
            per_sample = {
                "peak_error": tally.per_sample["peak_error"][finished].max(axis=1, initial=0.0),
                "peak_torque": tally.per_sample["peak_torque"][finished].max(axis=1, initial=0.0),
                "peak_deflection": tally.per_sample["peak_deflection"][finished],
            }
            t: Any = np.arange(plan.loop.n_periods + 1) * scenario.period
            q_des = plan.loop.table.jet(t, 0)[:, :, 0]
            try:
                data["figures"] = _write_outputs(Path(args.plot), desc.name, data, kept,
                                                 per_sample=per_sample, q_des=q_des,
                                                 period=scenario.period)  # fmt: skip
            except KeyboardInterrupt:  # each file is whole or absent (files.write_file)
                print(f"mixedctl: interrupted while --plot {args.plot} was written; the report "
                      "follows", file=sys.stderr)  # fmt: skip
                code = EXIT_INTERRUPTED
        if args.json:
            print(json.dumps(data))
        else:
            chosen = "" if data["controller_chosen"] == "given" else " (the recommended one)"
            print(f"{desc.name}: {data['controller']} controller{chosen}, scenario "
                  f"{scenario.source}, "
                  f"{data['t_final_s']:g} s at {scenario.rate:g} Hz, seed {seed}; "
                  f"{data['samples_per_s'] or 0:.1f} samples/s ({data['where']})")  # fmt: skip
            print(study_table(data))
    return code


def _compare(
    args: argparse.Namespace,
    prep: Prepared,
    robot: CompiledRobot,
    scenario: Scenario,
    directory: Path,
    *,
    seed: int,
) -> tuple[list[dict[str, Any]], int]:
    """The rows of ``montecarlo.compare`` and the exit code (Ctrl-C or a failed cluster there).

    A row that did not finish carries ``complete: false``; the controllers after it do not run.
    """
    rows: list[dict[str, Any]] = []
    for name in (scenario.study or NO_STUDY).compare:
        try:
            other = build_plan(prep, robot, scenario, samples=args.samples, seed=seed,
                               controller=name)  # fmt: skip
            with _progress(args.samples, enabled=not args.json) as progress:
                tally = _run(args, robot, directory, other, progress)
        except KeyboardInterrupt:  # while its gains were designed: nothing of it finished
            print(f"mixedctl: compare {name}: interrupted before its first sample",
                  file=sys.stderr)  # fmt: skip
            return rows, EXIT_INTERRUPTED
        except StudyInterrupted as exc:
            print(f"mixedctl: compare {name}: {exc}", file=sys.stderr)
            rows.append(compared_row(name, exc.tally) | {"complete": False})
            interrupted = str(exc).startswith("interrupted")
            return rows, EXIT_INTERRUPTED if interrupted else EXIT_INCOMPLETE
        rows.append(compared_row(name, tally) | {"complete": True})
    return rows, 0


def _run(
    args: argparse.Namespace,
    robot: CompiledRobot,
    directory: Path,
    plan: StudyPlan,
    progress: Callable[[int], None],
) -> Tally:
    if args.scheduler is None:
        return run_local(robot, plan, threads=args.threads, on_progress=progress)
    try:
        from ..sim.cluster import run_cluster
    except ImportError:
        raise MixedctlError(
            "--scheduler: needs dask.distributed (pip install 'mixedctl[cluster]')"
        ) from None
    files = {f: (directory / f).read_text() for f in robot.manifest["files"]}
    return run_cluster(args.scheduler, files, robot.manifest, plan, n_joints=robot.dims["N"],
                       on_progress=progress)  # fmt: skip


def _write_outputs(
    folder: Path,
    name: str,
    data: dict[str, Any],
    kept: Any,
    *,
    per_sample: dict[str, Any],
    q_des: Any,
    period: float,
) -> list[str]:
    """``montecarlo.json``, the figures and ``montecarlo_trajectories.npz`` in ``folder``."""
    from .plots import write_study_figures

    try:
        folder.mkdir(parents=True, exist_ok=True)
        result = kept.result
        arrays: dict[str, Any] = {"samples": np.array(kept.samples, dtype=np.int64),
                                  "done": result.done}  # fmt: skip
        if result.x is not None:
            arrays |= {"t": np.arange(result.x.shape[1]) * period, "x": result.x,
                       "tau": result.tau}  # fmt: skip
        write_file(folder / "montecarlo_trajectories.npz",
                   lambda handle: np.savez_compressed(handle, **arrays))  # fmt: skip
        figures = write_study_figures(name, data, per_sample=per_sample, kept=kept, q_des=q_des,
                                      period=period, out_dir=folder)  # fmt: skip
        write_file(folder / "montecarlo.json", (json.dumps(data, indent=2) + "\n").encode())
    except OSError as exc:
        raise OutputPathError(f"--plot {folder}: cannot write: {exc.strerror}") from None
    return [str(p) for p in figures]


def run(args: argparse.Namespace) -> int:
    """``mixedctl montecarlo``: a study of perturbed sampled-data runs."""
    check_arguments(args)
    phase = phases(enabled=not args.json)
    loaded = load(args.robot, phase=phase)
    scenario, keep = check_study(args, loaded)  # every input checked before the build
    prep = build(loaded, phase=phase)
    announce(prep)
    return montecarlo_command(args, prep, scenario, keep, stem=stem(args.robot), phase=phase)


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    mc = sub.add_parser("montecarlo", help="Monte Carlo study of a scenario: many perturbed "
                        "sampled-data runs on every core or a Dask cluster")  # fmt: skip
    mc.add_argument("robot", help="robot description (YAML)")
    mc.add_argument("--scenario", metavar="FILE", required=True,
                    help="scenario file; its montecarlo section says what varies")  # fmt: skip
    mc.add_argument("--samples", type=int, required=True, help="number of samples N")
    mc.add_argument("--seed", type=int, help="study seed (default: the scenario's)")
    mc.add_argument("--threads", type=int, help="local threads (default: every core)")
    mc.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on the dask.distributed cluster at ADDRESS (tcp://host:8786)",
    )
    mc.add_argument(
        "--keep", metavar="LIST", help="comma-separated samples whose trajectories are kept too"
    )
    mc.add_argument("--json", action="store_true", help="print one JSON object")
    mc.add_argument("--plot", metavar="DIR", help="write figures, JSON and trajectories into DIR")
    mc.add_argument("--out", default="generated", help="where the compiled code lives")
    mc.set_defaults(func=run)
