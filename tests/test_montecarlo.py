"""Monte Carlo studies: the batched loop, draws, determinism, memory, interruption.

The batched loop is held to the one-sample loop: bit for bit when built with the C library's
sine (``MIXEDCTL_LANES_SCALAR_ROUNDING``), and to rounding, without bias, in its SIMD form.
Studies give the same numbers on 1, 2 and 4 threads and on a 2-worker Dask ``LocalCluster``;
an interrupted study says what finished and exits non-zero.
"""

from __future__ import annotations

import ctypes
import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
import tracemalloc
from dataclasses import replace
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, ROOT, Build

from mixedctl.cli import main
from mixedctl.codegen.build import compile_shared, compiler_config
from mixedctl.codegen.lanes_c import emit_lanes
from mixedctl.control.prepare import Prepared, initial_q
from mixedctl.sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
from mixedctl.sampled.kinds import kind_gains
from mixedctl.sampled.scenario import Scenario, load_scenario, parse_scenario
from mixedctl.sim.batch import run_lanes
from mixedctl.sim.montecarlo import BLOCK, StudyInterrupted, build_plan, draw, run_local
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.sampled import run_compiled
from mixedctl.sim.scenario_run import SampledRun, metrics
from mixedctl.sim.simulate import at_rest_state

STUDY = ROOT / "scenarios" / "montecarlo_2r.yaml"
EVERYTHING = {
    "rate": 1000, "plant_substeps": 3, "delay": 1, "encoders": {"link": 2**16, "motor": 2**12},
    "noise": {"q": 1e-5, "theta": 2e-5, "qd": 1e-3, "thetad": 2e-3}, "torque_limit": 25,
    "friction": {"viscous": 0.1, "coulomb": 0.2, "coulomb_speed": 0.01, "spring_damping": 0.5},
    "mismatch": {"link_mass": 0.1, "link_inertia": -0.05, "stiffness": 0.1,
                 "rotor_inertia": 0.05, "payload": {"mass": 1.5, "com": [0.5, 0.0, 0.0]}},
    "velocity": {"filter_hz": 200}, "seed": 7,
}  # fmt: skip


@pytest.fixture(scope="module")
def prep(shipped: Build) -> Prepared:
    return shipped("2r_mixed")[0]


@pytest.fixture(scope="module")
def fast(shipped: Build) -> CompiledRobot:
    return shipped("2r_mixed")[1]


@pytest.fixture(scope="module")
def scalar_rounding(prep: Prepared, tmp_path_factory: pytest.TempPathFactory) -> CompiledRobot:
    """The batched loop with the C library's sine and plain divisions."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CFLAGS", "-DMIXEDCTL_LANES_SCALAR_ROUNDING")
        robot, _ = compiled_robot(prep, out_root=tmp_path_factory.mktemp("mcs"), stem="arm")
    return robot


def _inputs(prep: Prepared, robot: CompiledRobot, sc: Scenario, kind: str, periods: int) -> Any:
    desc, c = prep.desc, prep.controller
    q0 = initial_q(desc, prep.reference)
    x0, _ = at_rest_state(c, q0)
    kinds = robot.manifest["sampled"]["kinds"]
    k = next(i for i, v in enumerate(kinds) if v["name"] == kind)
    gains = kind_gains(kind, kinds[k]["L"], c, prep.poles, q0=q0, pd_gains=sc.pd_gains)
    loop = LoopInputs(kind=k, xi0=np.zeros(kinds[k]["xi_dim"]), sc=scenario_numbers(sc, desc),
                      table=prep.reference.table(c.chain_length), gains=gains,
                      n_periods=periods, n_bins=7)  # fmt: skip
    return loop, x0, plant_parameters(sc, desc)


def _perturbed(p: np.ndarray, count: int) -> np.ndarray:
    rng = np.random.default_rng(3)
    return p[None, :] * (1.0 + 0.05 * rng.standard_normal((count, p.size)))


# --- the batched loop against the one-sample loop -------------------------------------------


# the joint torque sensors in place of the link encoders (each lane's own stiffness factor)
TORQUE_SENSED = {"link_position": "torque", "encoders": {"motor": 4096},
                 "torque_sensors": {"resolution": 0.02, "noise": 0.01, "bandwidth": 300,
                                    "offset": [0, 0.05]}}  # fmt: skip


@pytest.mark.parametrize("sensing", ["encoders", "torque"])
@pytest.mark.parametrize("coulomb", [0.2, 0.0])  # with and without Coulomb friction
@pytest.mark.parametrize("kind", ["exact", "reduced", "rigid", "pd", "inverse", "passivity"])
def test_batched_loop_is_the_one_sample_loop_bit_for_bit(
    prep: Prepared, scalar_rounding: CompiledRobot, kind: str, coulomb: float, sensing: str
) -> None:
    """19 samples (two groups, the second padded), every scenario option: the same bits."""
    robot = scalar_rounding
    friction = EVERYTHING["friction"] | {"coulomb": coulomb}
    extra = TORQUE_SENSED if sensing == "torque" else {}
    sc = parse_scenario(EVERYTHING | {"friction": friction} | extra, "t.yaml", n_joints=2)
    loop, x0, p = _inputs(prep, robot, sc, kind, 1500)
    params = _perturbed(p, 19)
    seeds = [11 * s + 1 for s in range(19)]
    batch = run_lanes(robot, loop, x0=np.repeat(x0[None], 19, 0), params=params, seeds=seeds,
                      trajectories=True)  # fmt: skip
    assert batch.x is not None and batch.tau is not None
    t = np.arange(1501) * sc.period
    q_des = loop.table.jet(t, 0)[:, :, 0]
    for s in range(19):
        x, tau, done = run_compiled(robot, loop, x0=x0, p=params[s], seed=seeds[s], source="t")
        assert done == batch.done[s] == 1500 and batch.fault[s] == 0
        assert np.array_equal(x, batch.x[s]) and np.array_equal(tau, batch.tau[s])
        run = SampledRun(controller=kind, t=t, x=x, tau=tau, q_des=q_des,
                         deflection=x[:, [1]] - x[:, [2]])  # fmt: skip
        m = metrics(run)
        assert tuple(batch.peak_error[s]) == m.peak_error
        assert tuple(batch.peak_torque[s]) == m.peak_torque
        assert batch.peak_deflection[s] == m.peak_deflection
        np.testing.assert_allclose(batch.rms_error[s], m.rms_error, rtol=1e-13)
        e = np.abs(q_des - x[:, :2])
        bins = np.arange(1501) * 7 // 1501
        expected = np.array([e[bins == b].max(axis=0) for b in range(7)])
        assert np.array_equal(batch.envelope[s], expected)


@pytest.mark.parametrize("substeps", [1, 4, 16])
def test_simd_lanes_round_like_the_one_sample_loop(
    prep: Prepared, fast: CompiledRobot, substeps: int
) -> None:
    """The SIMD build differs from the one-sample loop by rounding only, at every step size.

    Its lane sine and reciprocals round differently (1 ulp); over 3 s the states stay within
    1e-11 of the one-sample loop's (the roundings' bias: ``test_simd_plant_rounding_...``).
    """
    assert fast.manifest["batch"]["simd"]["plant"]
    sc = parse_scenario(EVERYTHING | {"plant_substeps": substeps}, "t.yaml", n_joints=2)
    loop, x0, p = _inputs(prep, fast, sc, "exact", 3000)
    params = _perturbed(p, 16)
    seeds = list(range(16))
    batch = run_lanes(fast, loop, x0=np.repeat(x0[None], 16, 0), params=params, seeds=seeds,
                      trajectories=True)  # fmt: skip
    assert batch.x is not None
    diffs = []
    for s in range(16):
        x, _, _ = run_compiled(fast, loop, x0=x0, p=params[s], seed=seeds[s], source="t")
        d = batch.x[s] - x
        assert np.abs(d).max() < 1e-11
        diffs.append(np.abs(d).max())
    assert max(diffs) > 0  # the two builds do differ (else this test is moot)


def test_simd_plant_rounding_is_unbiased(prep: Prepared, tmp_path: Path) -> None:
    """The lane plant (lane sine, reciprocals, SIMD) against CasADi's at 6400 random states.

    Per output, the signed differences in units of the output's last place: at most a few,
    and their mean is zero within three standard errors.
    """
    from mixedctl.codegen.build import BATCH_FLAGS
    from mixedctl.model.parametric import build_parametric_plant

    plant = build_parametric_plant(prep.desc)
    lanes = emit_lanes(plant.f_x_dot, "plant", lanes="LANES", hoisted=2)
    assert lanes.vectorized and lanes.n_pre > 0
    src = tmp_path / "plant.c"
    src.write_text(
        "#include <math.h>\n#include <stdint.h>\n#define casadi_real double\n#define LANES 64\n"
        + lanes.source
        + f"void plant_many(const double* x, const double* tau, const double* p, double* out)"
        f" {{\n  double pre[{lanes.n_pre} * LANES];\n  plant_pre(p, pre);\n"
        "  plant(x, tau, pre, out);\n}\n"
    )  # fmt: skip
    lib = tmp_path / "libplant.so"
    config = compiler_config(optimization="-O2")
    compile_shared(src, lib, replace(config, flags=(*config.flags, *BATCH_FLAGS[1:])))
    fn = ctypes.CDLL(str(lib)).plant_many
    rng = np.random.default_rng(8)
    real = ctypes.POINTER(ctypes.c_double)
    ulps = []
    for _ in range(100):
        x = np.concatenate([rng.uniform(-3, 3, (3, 64)), rng.uniform(-2, 2, (3, 64))])
        tau = rng.uniform(-20, 20, (2, 64))
        p = plant.nominal[:, None] * (1 + 0.05 * rng.standard_normal((plant.nominal.size, 64)))
        out = np.zeros((6, 64))
        fn(*(np.ascontiguousarray(a).ctypes.data_as(real) for a in (x, tau, p)),
           out.ctypes.data_as(real))  # fmt: skip
        for lane in range(64):
            ref = np.asarray(plant.f_x_dot(x[:, lane], tau[:, lane], p[:, lane])).ravel()
            ulps.append((out[3:, lane] - ref[3:]) / np.spacing(np.abs(ref[3:])))
    err = np.concatenate(ulps)
    assert np.abs(err).max() > 0 and np.abs(err).max() < 1e4
    assert abs(err.mean()) <= 3 * err.std(ddof=1) / math.sqrt(err.size)


def test_lane_sine_and_cosine_within_an_ulp_without_bias(tmp_path: Path) -> None:
    """The branch-free sine/cosine against the C library, 1.6e5 angles per range.

    Against correctly rounded values (mpmath, 51,200 angles per range, measured once): 1.2 %
    (sine on [0, 0.3]) to 5.5 % (cosine on [0.3, pi/4]) of the results are one ulp off, and
    the mean signed error is at most 0.006 ulp (sine on [0, 0.3], where the C library is
    0.3 % off): a relative 7e-19, far below the rounding of the model's own constants.
    """
    x = ca.SX.sym("x")
    f = ca.Function("trig", [x], [ca.vertcat(ca.sin(x), ca.cos(x))])
    lanes = emit_lanes(f, "lane_trig", lanes="LANES")
    assert lanes.vectorized
    src = tmp_path / "trig.c"
    src.write_text(
        "#include <math.h>\n#include <stdint.h>\n#define casadi_real double\n#define LANES 64\n"
        + lanes.source
        + "void trig_many(const double* x, double* out, int n) {\n  int k;\n"
        "  for (k = 0; k + LANES <= n; k += LANES) lane_trig(x + k, out + 2 * k);\n}\n"
    )  # fmt: skip
    lib = tmp_path / "libtrig.so"
    compile_shared(src, lib, compiler_config(optimization="-O2"))
    trig = ctypes.CDLL(str(lib)).trig_many
    rng = np.random.default_rng(5)
    real = ctypes.POINTER(ctypes.c_double)
    n = 64 * 2500
    for low, high, symmetric in ((-60.0, 60.0, True), (-1.0, 1.0, True), (0.05, 0.75, False)):
        angles = rng.uniform(low, high, n)
        if symmetric:
            angles[:6] = [0.0, math.pi / 2, -math.pi, 3 * math.pi / 4, 1e4, -1e5]
        out = np.zeros(2 * n)
        trig(angles.ctypes.data_as(real), out.ctypes.data_as(real), n)
        groups = out.reshape(-1, 2, 64)  # per group of 64 lanes: [sin..., cos...]
        for mine, fn in ((groups[:, 0].ravel(), math.sin), (groups[:, 1].ravel(), math.cos)):
            ref = np.array([fn(v) for v in angles])
            ulps = (mine - ref) / np.spacing(np.abs(ref))
            assert np.abs(ulps).max() <= 2.0, (low, fn)  # each at most 1 ulp off
            assert np.mean(ulps != 0) < 0.08
            bound = 3 * ulps.std() / math.sqrt(n) if symmetric else 0.02
            assert abs(ulps.mean()) <= bound, (low, fn, ulps.mean())


def test_lane_logarithm_within_an_ulp_without_bias(tmp_path: Path) -> None:
    """The branch-free logarithm of the batched noise against the C library, on the uniforms
    the noise draws ((n + 1/2) 2^-53) and on the edges of its range and of its reduction.

    Against correctly rounded values (mpmath, 40,000 draws, measured once): 7.1 % one ulp off,
    mean signed error +0.003 ulp (2 standard errors; the C library: 0.08 %, +0.0003 ulp).
    """
    from mixedctl.codegen.lanes_c import lane_log

    src = tmp_path / "log.c"
    src.write_text(
        "#include <math.h>\n#include <stdint.h>\n"
        "void log_many(const double* u, double* out, int n) {\n  int k;\n"
        "  for (k = 0; k < n; ++k) {\n    const double x = u[k];\n"
        + lane_log("y", "x") + "\n    out[k] = y;\n  }\n}\n"
    )  # fmt: skip
    lib = tmp_path / "liblog.so"
    compile_shared(src, lib, compiler_config(optimization="-O2"))
    log_many = ctypes.CDLL(str(lib)).log_many
    rng = np.random.default_rng(8)
    draws = (rng.integers(0, 2**53, 200_000, dtype=np.uint64).astype(float) + 0.5) * 2.0**-53
    near = [2.0**-54, 1 - 2.0**-54, 0.5, 0.25, 1 - 2.0**-53, math.sqrt(0.5), 2.0**-0.5 * 0.5]
    near += [np.nextafter(v, 0) for v in near] + [np.nextafter(v, 1) for v in near]
    u = np.concatenate([draws, rng.uniform(0.69, 0.72, 20_000), np.array(near)])
    out = np.zeros_like(u)
    real = ctypes.POINTER(ctypes.c_double)
    log_many(u.ctypes.data_as(real), out.ctypes.data_as(real), u.size)
    ref = np.array([math.log(v) for v in u])  # the C library's (numpy's has its own)
    ulps = (out - ref) / np.spacing(np.abs(ref))
    assert np.abs(ulps).max() <= 1.0
    assert np.mean(ulps != 0) < 0.08  # measured 7.1 %; 7.1 % against mpmath too
    assert abs(ulps.mean()) <= 3 * ulps.std() / math.sqrt(u.size), ulps.mean()


def test_a_diverging_sample_leaves_its_neighbours_alone(
    prep: Prepared, fast: CompiledRobot
) -> None:
    """A sample whose plant blows up stops (fault 1); the other lanes are as if alone."""
    sc = parse_scenario({"rate": 200, "plant_substeps": 2}, "t.yaml", n_joints=2)
    loop, x0, p = _inputs(prep, fast, sc, "exact", 400)
    params = np.repeat(p[None], 5, 0)
    params[2, fast.manifest["sampled"]["parameters"].index("stiffness[elbow]")] = 1e-3
    together = run_lanes(fast, loop, x0=np.repeat(x0[None], 5, 0), params=params,
                         seeds=[1, 2, 3, 4, 5])  # fmt: skip
    assert together.fault[2] == 1 and together.done[2] < 400
    assert (np.delete(together.fault, 2) == 0).all()
    for s in (0, 1, 3, 4):
        alone = run_lanes(fast, loop, x0=x0[None], params=params[s : s + 1], seeds=[s + 1])
        assert np.array_equal(alone.peak_error[0], together.peak_error[s])
        assert np.array_equal(alone.rms_error[0], together.rms_error[s])


# --- studies ----------------------------------------------------------------------------------


def _plan(prep: Prepared, robot: CompiledRobot, samples: int, t_final: float = 0.3) -> Any:
    sc = replace(load_scenario(STUDY, n_joints=2), t_final=t_final)
    return build_plan(prep, robot, sc, samples=samples, seed=99)


def test_draws_depend_on_the_sample_alone(prep: Prepared, fast: CompiledRobot) -> None:
    plan = _plan(prep, fast, 3 * BLOCK)
    all_p, all_s = draw(plan, 0, 3 * BLOCK)
    part_p, part_s = draw(plan, BLOCK - 5, BLOCK + 7)  # across a block boundary
    assert (
        np.array_equal(part_p, all_p[BLOCK - 5 : BLOCK + 7])
        and part_s == all_s[BLOCK - 5 : BLOCK + 7]
    )
    names = plan.names
    mass = all_p[:, names.index("mass[elbow]")] - plan.base[names.index("mass[elbow]")]
    assert abs(mass.mean()) < 4 * 0.03 / math.sqrt(mass.size)
    assert 0.8 * 0.03 < mass.std() < 1.1 * 0.03 and np.abs(mass).max() <= 3 * 0.03 + 1e-15
    payload = all_p[:, names.index("payload_mass")]
    assert 0 <= payload.min() and payload.max() <= 1 and payload.std() > 0.25
    # a rigid joint has no spring to perturb
    assert (
        all_p[:, names.index("stiffness[shoulder]")]
        == plan.base[names.index("stiffness[shoulder]")]
    ).all()
    assert len(set(all_s)) == len(all_s)


def test_same_results_on_1_2_4_threads_and_any_chunking(
    prep: Prepared, fast: CompiledRobot
) -> None:
    plan = _plan(prep, fast, 70)
    reference = run_local(fast, plan, threads=1)
    for threads, chunk in ((2, None), (4, 16), (4, 5), (2, 70)):
        other = run_local(fast, plan, threads=threads, chunk=chunk)
        for key, values in reference.per_sample.items():
            assert np.array_equal(values, other.per_sample[key]), (threads, chunk, key)
        assert np.array_equal(reference.envelope_counts, other.envelope_counts)
        assert np.array_equal(reference.envelope_max, other.envelope_max)
    # and a sample's numbers do not depend on the study's size
    small = run_local(fast, replace(plan, samples=9), threads=2)
    assert np.array_equal(small.per_sample["rms_error"], reference.per_sample["rms_error"][:9])


def test_memory_stays_flat_in_the_sample_count(prep: Prepared, fast: CompiledRobot) -> None:
    """Traced memory of a study: the per-sample summaries only (8 floats a sample here)."""

    def peak(samples: int) -> int:
        plan = _plan(prep, fast, samples, t_final=0.05)
        tracemalloc.start()
        run_local(fast, plan, threads=2)
        _, top = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        return top

    small, large = peak(256), peak(4096)
    assert large - small < (4096 - 256) * 200  # bytes per extra sample; trajectories: 180 kB


def test_a_local_cluster_gives_the_same_numbers(
    prep: Prepared, fast: CompiledRobot, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A 2-worker LocalCluster builds from the shipped sources and matches the threads."""
    distributed = pytest.importorskip("distributed")
    from mixedctl.sim.cluster import run_cluster

    monkeypatch.setenv("MIXEDCTL_CACHE", str(tmp_path / "cache"))
    plan = _plan(prep, fast, 40)
    local = run_local(fast, plan, threads=2)
    files = {f: (fast.directory / f).read_text() for f in fast.manifest["files"]}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster:  # fmt: skip
        remote = run_cluster(cluster.scheduler_address, files, fast.manifest, plan,
                             n_joints=2, chunk=8)  # fmt: skip
        seen: list[int] = []
        stop = threading.Event()

        def progress(done: int) -> None:
            seen.append(done)
            stop.set()

        with pytest.raises(StudyInterrupted, match=r"interrupted: \d+ of 40 samples finished"):
            run_cluster(cluster.scheduler_address, files, fast.manifest, plan, n_joints=2,
                        chunk=8, on_progress=progress, stop=stop)  # fmt: skip
    for key, values in local.per_sample.items():
        assert np.array_equal(values, remote.per_sample[key]), key
    assert np.array_equal(local.envelope_counts, remote.envelope_counts)
    assert list((tmp_path / "cache" / "libraries").iterdir())  # the workers' own build


def test_a_killed_worker_is_rerun_or_reported(
    prep: Prepared, fast: CompiledRobot, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every worker killed mid-task (SIGKILL, the nannies start new ones, which get the library
    and the plan from their plugins: nothing the study needs lived only on a dead worker): Dask
    reruns the tasks and the study equals the threads' bit for bit; where the scheduler allows
    no rerun, the study stops with what finished, never a partial result as complete."""
    distributed = pytest.importorskip("distributed")
    from mixedctl.sim.cluster import run_cluster

    monkeypatch.setenv("MIXEDCTL_CACHE", str(tmp_path / "cache"))
    plan = _plan(prep, fast, 64, t_final=10.0)  # tasks of 16 samples, ~0.1 s each
    local = run_local(fast, plan, threads=2)
    files = {f: (fast.directory / f).read_text() for f in fast.manifest["files"]}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster:  # fmt: skip
        with distributed.Client(cluster) as client:
            killed: list[int] = []

            def kill_the_workers(done: int) -> None:
                if killed:
                    return
                for pid in client.run(os.getpid).values():  # every worker, a busy one included
                    os.kill(pid, signal.SIGKILL)
                    killed.append(pid)

            def study() -> Any:
                address = cluster.scheduler_address
                return run_cluster(address, files, fast.manifest, plan, n_joints=2, chunk=16,
                                   on_progress=kill_the_workers)  # fmt: skip

            rerun = study()
            assert killed, "no worker was killed"
            for key, values in local.per_sample.items():
                assert np.array_equal(values, rerun.per_sample[key]), key
            assert np.array_equal(local.envelope_max, rerun.envelope_max)
            client.wait_for_workers(2, timeout=60)
            killed.clear()
            cluster.scheduler.allowed_failures = 0
            with pytest.raises(StudyInterrupted, match=r"KilledWorker.*: \d+ of 64 samples") as e:
                study()
            assert killed and e.value.tally.count < 64
            plans = [n for n in cluster.scheduler.worker_plugins if n.startswith("mixedctl-plan")]
            assert not plans, plans  # each study drops its plan, finished or not


def test_a_lost_cluster_is_reported_not_hidden(prep: Prepared, fast: CompiledRobot) -> None:
    """No scheduler at the address: StudyInterrupted naming it, nothing finished."""
    pytest.importorskip("distributed")
    from mixedctl.sim.cluster import run_cluster

    files = {f: (fast.directory / f).read_text() for f in fast.manifest["files"]}
    import dask

    with (
        dask.config.set({"distributed.comm.timeouts.connect": "2s"}),
        pytest.raises(
            StudyInterrupted, match=r"cluster at tcp://127.0.0.1:9 failed .*0 of 5 samples"
        ),
    ):
        run_cluster("tcp://127.0.0.1:9", files, fast.manifest, _plan(prep, fast, 5), n_joints=2)


# --- the command --------------------------------------------------------------------------


def test_study_figures_take_the_jsons_null_and_inf_levels(tmp_path: Path) -> None:
    """An envelope bin no sample reached is null in the JSON, one above the histogram "inf":
    the figures draw from those values (a study with a diverging sample has both)."""
    from types import SimpleNamespace

    from mixedctl.cli.plots import write_study_figures

    envelope = {
        "t_start": [0.0, 0.5],
        "t_end": [0.4, 0.9],
        "max": [[1e-3, 2e-3], [5e3, 0.0]],
        "p95": [[1e-3, "inf"], [None, None]],
        "p50": [[1e-4, 1e-4], [None, None]],
    }
    data = {"envelope": envelope, "joints": ["a", "b"], "finished": 2, "stopped": 1}
    kept = SimpleNamespace(samples=[], result=SimpleNamespace(x=None))
    per_sample = {
        "peak_error": [1e-3, np.inf],
        "peak_torque": [1.0, 2.0],
        "peak_deflection": [0.0, 1e-2],
    }
    written = write_study_figures("arm", data, per_sample=per_sample, kept=kept, q_des=None,
                                  period=0.1, out_dir=tmp_path)  # fmt: skip
    assert [p.name for p in written] == ["montecarlo_envelope.png", "montecarlo_histograms.png"]
    assert all(p.stat().st_size > 1000 for p in written)


def _no_constant(name: str) -> None:
    raise AssertionError(f"{name} in the JSON")


def test_montecarlo_command_with_a_lost_cluster_exits_3_incomplete(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """--scheduler at an address with no scheduler: one line naming it, exit 3, and the JSON
    says incomplete with nothing finished (never a partial result presented as complete)."""
    pytest.importorskip("distributed")
    import dask

    scenario = yaml.safe_load(STUDY.read_text()) | {"t_final": 0.1}
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(scenario))
    with dask.config.set({"distributed.comm.timeouts.connect": "2s"}):
        code = main(["montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
                     "--samples", "10", "--out", str(tmp_path), "--scheduler",
                     "tcp://127.0.0.1:9", "--json"])  # fmt: skip
    out, err = capsys.readouterr()
    assert code == 3
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "tcp://127.0.0.1:9" in lines[0] and "0 of 10" in lines[0], lines
    data = json.loads(out, parse_constant=_no_constant)  # strict JSON: no NaN, no Infinity
    assert data["complete"] is False and data["finished"] == 0
    assert data["statistics"]["peak_error"]["median"] == [None, None]


def test_montecarlo_command_reports_percentiles_and_worst_samples(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scenario = yaml.safe_load(STUDY.read_text()) | {"t_final": 0.5}
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(scenario))
    code = main(["montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
                 "--samples", "40", "--out", str(tmp_path), "--plot", str(tmp_path / "fig"),
                 "--keep", "5", "--json"])  # fmt: skip
    assert code == 0
    data = json.loads(capsys.readouterr().out, parse_constant=_no_constant)
    assert data["complete"] and data["finished"] == 40 and data["worst_rerun_matches"]
    worst = data["statistics"]["peak_error"]["worst"]
    assert [w["sample"] for w in data["worst"]][:1] and len(data["worst"]) == 3
    assert max(data["worst"][0]["peak_error"]) == max(worst)
    assert (
        data["statistics"]["peak_error"]["median"][1] <= data["statistics"]["peak_error"]["p95"][1]
    )
    for name in ("montecarlo_envelope.png", "montecarlo_histograms.png", "montecarlo.json",
                 "montecarlo_trajectories.npz"):  # fmt: skip
        assert (tmp_path / "fig" / name).stat().st_size > 0
    kept = np.load(tmp_path / "fig" / "montecarlo_trajectories.npz")
    assert 5 in kept["samples"] and kept["x"].shape == (4, 501, 6)


@pytest.mark.parametrize(
    ("patch", "key"),
    [({"montecarlo": {"perturb": {"link_mass": {"normal": 0.5}}}},
      "montecarlo.perturb.link_mass.normal"),
     ({"montecarlo": {"perturb": {"payload_mass": {"uniform": [2, 1]}}}},
      "montecarlo.perturb.payload_mass.uniform"),
     ({"montecarlo": {"perturb": {"mass": {"normal": 0.1}}}}, "montecarlo.perturb"),
     ({"montecarlo": {"controller": "lqr"}}, "montecarlo.controller"),
     ({"montecarlo": {"bins": 0}}, "montecarlo.bins"),
     ({"mismatch": {"stiffness": -0.9}, "montecarlo": {"perturb": {"stiffness": {"uniform": 0.2}}}},
      "montecarlo.perturb.stiffness")],
)  # fmt: skip
def test_bad_study_is_one_line_naming_the_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], patch: dict[str, Any], key: str
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(patch))
    code = main(["montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(path),
                 "--samples", "4", "--out", str(tmp_path)])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and str(path) in err and key in err
    assert not list(tmp_path.glob("2r_mixed*"))  # nothing built


@pytest.mark.parametrize(
    ("extra", "message"),
    [(["--samples", "0"], "--samples: must be from 1"),
     (["--samples", "4", "--threads", "0"], "--threads: must be from 1"),
     (["--samples", "4", "--seed", "-1"], "--seed: must be from 0"),
     (["--samples", "4", "--keep", "9"], "--keep: sample 9 is not in 0 .. 3")],
)  # fmt: skip
def test_bad_command_numbers_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], message: str
) -> None:
    code = main(["montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"), "--scenario", str(STUDY),
                 "--out", str(tmp_path), *extra])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and message in err, err
    assert not list(tmp_path.glob("2r_mixed*"))  # nothing built


def test_ctrl_c_reports_what_finished_and_exits_130(tmp_path: Path) -> None:
    """SIGINT during a long study: exit 130, the finished count, JSON marked incomplete."""
    args = [sys.executable, "-m", "mixedctl.cli", "montecarlo", str(ROBOTS_DIR / "2r_mixed.yaml"),
            "--scenario", str(STUDY), "--out", str(tmp_path), "--json"]  # fmt: skip
    subprocess.run([*args, "--samples", "1"], check=True, capture_output=True)  # build first
    proc = subprocess.Popen([*args, "--samples", "100000"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip
    time.sleep(6.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    data = json.loads(out)
    assert not data["complete"] and 0 < data["finished"] < 100000
    assert f"interrupted: {data['finished']} of 100000 samples finished" in err
    assert "Traceback" not in err
