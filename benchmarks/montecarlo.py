"""Monte Carlo studies: samples per second and memory, as ratios from one run.

1. Throughput on the paper's 2R with ``scenarios/montecarlo_2r.yaml`` (1e5 RK4 steps of
   1e-4 s per sample, sampled at 1 kHz, with noise and perturbed plants): one sample per call
   of ``<name>_sampled_ws`` on one core; the batched loop with the C library's sine (no SIMD
   for the plant, ``MIXEDCTL_LANES_SCALAR_ROUNDING``) on one core; the batched SIMD loop on
   one core and on every core; a 2-worker ``LocalCluster``; and 1,000 samples end to end on
   every core against the 5 s target.
2. Memory: traced peak of studies of 1e3, 1e4 and 1e5 samples (short runs).

Run: ``.venv/bin/python benchmarks/montecarlo.py``. It writes this machine's tables to
``benchmarks/results/montecarlo.<vector width>.md`` and BENCHMARKS.md's section 8 to
``benchmarks/results/montecarlo.md`` from every width's file: the batch part is built for the
CPU it runs on (``-march=native``), so the AVX2 and the AVX-512 rows come from different
machines, each table under the host line that names its CPU and width.
"""

from __future__ import annotations

import os
import time
import tracemalloc
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent

from roundoff import cpu_name, vector_width  # noqa: E402

from mixedctl.control.prepare import prepare  # noqa: E402
from mixedctl.sampled.scenario import load_scenario  # noqa: E402
from mixedctl.sim.montecarlo import build_plan, draw, run_local  # noqa: E402
from mixedctl.sim.rollout import compiled_robot  # noqa: E402
from mixedctl.sim.sampled import run_compiled  # noqa: E402

WORK = Path(os.environ.get("MIXEDCTL_BENCH_DIR", "/tmp/mixedctl-bench")) / "montecarlo"
STUDY = ROOT / "scenarios" / "montecarlo_2r.yaml"


def _build(prep, stem: str, cflags: str | None = None):  # type: ignore[no-untyped-def]
    old = os.environ.get("CFLAGS")
    if cflags is not None:
        os.environ["CFLAGS"] = cflags
    try:
        return compiled_robot(prep, out_root=WORK, stem=stem)
    finally:
        if cflags is not None:
            if old is None:
                del os.environ["CFLAGS"]
            else:
                os.environ["CFLAGS"] = old


def _best(fn, repeats: int = 3) -> float:  # type: ignore[no-untyped-def]
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def throughput() -> list[str]:
    prep = prepare(ROOT / "robots" / "2r_mixed.yaml")
    WORK.mkdir(parents=True, exist_ok=True)
    robot, report = _build(prep, "2r_mixed")
    scalar, _ = _build(prep, "2r_scalar", "-DMIXEDCTL_LANES_SCALAR_ROUNDING")
    scenario = load_scenario(STUDY, n_joints=2)
    plan = build_plan(prep, robot, scenario, samples=1000, seed=1)
    loop = plan.loop
    params, seeds = draw(plan, 0, 8)

    def one_per_call() -> None:
        for s in range(8):
            run_compiled(robot, loop, x0=plan.x0, p=params[s], seed=seeds[s], source="bench")

    rows = [("one sample per call, one core", 8, _best(one_per_call))]
    lanes8, _ = _build(prep, "2r_lanes8", "-DARM2R_LANES=8")
    lanes32, _ = _build(prep, "2r_lanes32", "-DARM2R_LANES=32")
    for label, lib, count, threads in (
        ("batched, C library sine (no SIMD plant), one core", scalar, 64, 1),
        ("batched SIMD, 8 lanes per call, one core", lanes8, 64, 1),
        ("batched SIMD, one core", robot, 64, 1),
        ("batched SIMD, 32 lanes per call, one core", lanes32, 64, 1),
        (f"batched SIMD, every core ({os.cpu_count()})", robot, 256, None),
    ):
        sub = replace(plan, samples=count)
        rows.append((label, count, _best(lambda: run_local(lib, sub, threads=threads))))
    if vector_width() == "AVX-512":  # the width's own gain, on one CPU (same bits: tested)
        avx2, _ = _build(prep, "2r_avx2", "-mno-avx512f")
        label = (
            f"batched SIMD, AVX2 build on this CPU (`-mno-avx512f`), every core ({os.cpu_count()})"
        )
        sub = replace(plan, samples=256)
        rows.append((label, 256, _best(lambda: run_local(avx2, sub))))
    rows.append(("2-worker LocalCluster (1 thread each)", 256, _cluster(robot, report, plan)))
    base = rows[0][2] / rows[0][1]
    lines = [
        f"2R, {scenario.source}: {loop.n_periods} periods at {scenario.rate:g} Hz, "
        f"{scenario.plant_substeps} RK4 steps each (1e5 steps of 1e-4 s), noise, perturbed "
        f"plants; {robot.manifest['batch']['lanes']} lanes per call. Best of 3.",
        "",
        "| how | samples | time [s] | samples/s | ratio to one per call |",
        "| --- | --- | --- | --- | --- |",
    ]
    for label, count, seconds in rows:
        lines.append(f"| {label} | {count} | {seconds:.3f} | {count / seconds:.1f} | "
                     f"{base / (seconds / count):.1f}x |")  # fmt: skip
    start = time.perf_counter()
    tally = run_local(robot, plan)
    total = time.perf_counter() - start
    assert tally.count == 1000
    lines += ["", f"1,000 samples end to end on every core: {total:.2f} s "
              f"({1000 / total:.0f} samples/s; target: at most 5 s)."]  # fmt: skip
    return lines


def _cluster(robot, report, plan) -> float:  # type: ignore[no-untyped-def]
    from distributed import LocalCluster

    from mixedctl.sim.cluster import run_cluster

    os.environ.setdefault("MIXEDCTL_CACHE", str(WORK / "cache"))
    files = {f: (report.directory / f).read_text() for f in robot.manifest["files"]}
    sub = replace(plan, samples=256)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster:  # fmt: skip
        # warm-up: each worker builds (or finds) and loads the library
        run_cluster(cluster.scheduler_address, files, robot.manifest, replace(sub, samples=8),
                    n_joints=2, chunk=8)  # fmt: skip
        return _best(lambda: run_cluster(cluster.scheduler_address, files, robot.manifest, sub,
                                         n_joints=2, chunk=32))  # fmt: skip


def memory() -> list[str]:
    prep = prepare(ROOT / "robots" / "2r_mixed.yaml")
    robot, _ = _build(prep, "2r_mixed")
    scenario = replace(load_scenario(STUDY, n_joints=2), t_final=0.02)
    lines = ["", "Traced peak memory of a study (20 periods per sample, every core):", "",
             "| samples | peak [MB] | per sample [B] |", "| --- | --- | --- |"]  # fmt: skip
    for samples in (1_000, 10_000, 100_000):
        plan = build_plan(prep, robot, scenario, samples=samples, seed=1)
        tracemalloc.start()
        run_local(robot, plan)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        lines.append(f"| {samples:,} | {peak / 1e6:.2f} | {peak / samples:.0f} |")
    trajectory = (scenario.rate * 10 + 1) * (6 + 2) * 8  # one 10 s trajectory, x and tau
    lines.append(f"\n(A 10 s trajectory of the 2R, states and torques: {trajectory / 1e6:.2f} MB.)")
    return lines


# the widths whose tables section 8 shows, in this order (one file per width, each from a run
# on a machine of that width)
WIDTHS = ("AVX2", "AVX-512")


def main() -> None:
    results = ROOT / "benchmarks" / "results"
    body = [f"Host: {cpu_name()}, {os.cpu_count()} cores; the batch part built with "
            "`-O2 -march=native` (this CPU's vector width; never compare rows across "
            "machines).", "", *throughput(), *memory()]  # fmt: skip
    (results / f"montecarlo.{vector_width()}.md").write_text("\n".join(body) + "\n")
    lines = ["## 8. Monte Carlo studies (issues 17 and 27)", ""]
    for width in WIDTHS:
        part = results / f"montecarlo.{width}.md"
        if part.exists():
            lines += [f"### {width}", "", part.read_text().rstrip("\n"), ""]
    (results / "montecarlo.md").write_text("\n".join(lines))
    print("\n".join(body))


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
