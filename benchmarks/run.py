"""``make bench``: speed, scaling and memory, side by side, written to results/ and BENCHMARKS.md.

Each comparison is measured in the same run on the same machine; ratios are of medians.
Nothing here is asserted: the numbers are reports.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "tests"))

from brute_force import brute_force_jet  # noqa: E402
from harness import build_harness, run_harness  # noqa: E402
from helpers import planar  # noqa: E402
from previous_build import compare_rollouts  # noqa: E402
from roundoff import cpu_fields, vector_width  # noqa: E402

from mixedctl.codegen.generate import FUSE_LIMIT  # noqa: E402
from mixedctl.control.controller import build_controller, count_operations  # noqa: E402
from mixedctl.control.prepare import initial_q, prepare  # noqa: E402
from mixedctl.control.trajectory import smoothstep_coefficients  # noqa: E402
from mixedctl.model.dynamics import build_dynamics  # noqa: E402
from mixedctl.sim.rollout import compiled_robot, simulate_compiled  # noqa: E402
from mixedctl.sim.simulate import at_rest_state  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
PREVIOUS_BUILD = os.environ.get("MIXEDCTL_PREVIOUS_BUILD", "1e8be57")
WORK = Path(os.environ.get("MIXEDCTL_BENCH_DIR", "/tmp/mixedctl-bench"))


def stats(samples: list[float]) -> dict[str, float]:
    return {
        "median": statistics.median(samples),
        "min": min(samples),
        "max": max(samples),
        "n": len(samples),
    }


def timed(fn: Callable[[], Any], repeats: int) -> tuple[list[float], Any]:
    samples, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        samples.append(time.perf_counter() - t0)
    return samples, out


def machine() -> dict[str, Any]:
    fields = cpu_fields()
    cc = subprocess.run(["cc", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    return {
        "cpu": fields.get("model name", ""),
        # tells same-named cloud CPUs apart (AMD EPYC: 25 Zen 3, 26 Zen 5)
        "family": fields.get("cpu family", ""),
        # the vector width -march=native builds for (never compare such rows across machines)
        "vector": vector_width(fields),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "casadi": ca.CasadiMeta.version(),
        "numpy": np.__version__,
        "cc": cc,
        "platform": platform.platform(),
    }


# 1. closed-loop simulation of the paper's 2R ---------------------------------------------
def bench_simulation() -> dict[str, Any]:
    prep = prepare(ROOT / "robots" / "2r_mixed.yaml")
    c, m = prep.controller, prep.controller.model
    robot, _ = compiled_robot(prep, out_root=WORK, stem="2r_mixed")
    x0, xi0 = at_rest_state(c, initial_q(prep.desc, prep.reference))
    h, t_final = 1e-4, 10.0
    steps = round(t_final / h)
    runs = []
    simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=h, t_final=t_final)  # warm-up
    # 31 repeats (0.6 s): on a shared VM single runs vary by +-30 %, the median does not
    samples, _ = timed(
        lambda: runs.append(
            simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=h, t_final=t_final)
        ),
        31,
    )
    ref_run = runs[-1]
    rollout = stats([r.wall_s for r in runs])  # the one C call (with its output arrays)
    big_x_ref = np.concatenate([ref_run.x, ref_run.xi], axis=1)
    length = c.chain_length
    out: dict[str, Any] = {
        "steps": steps,
        "step": h,
        "t_final": t_final,
        "methods": {
            "compiled rollout (one C call)": {
                "wall_s": rollout,
                "horizon_s": t_final,
                "deviation": 0.0,
            },
            "simulate_compiled (C call + result arrays in Python)": {
                "wall_s": stats(samples),
                "horizon_s": t_final,
                "deviation": 0.0,
            },
        },
    }

    def per_step_loop(step_fn: Callable[[np.ndarray, int], np.ndarray], n_steps: int) -> Any:
        big_x = np.concatenate([x0, xi0])
        traj = [big_x]
        for k in range(n_steps):
            big_x = step_fn(big_x, k)
            traj.append(big_x)
        return np.array(traj)

    # 1b. Python loop calling the compiled RK4 step through ctypes
    t = np.arange(steps + 1) * h
    jets = prep.reference.jet(t, length)
    half = prep.reference.jet(t[:-1] + h / 2, length)
    hh = np.array([h])

    def ctypes_step(big_x: np.ndarray, k: int) -> np.ndarray:
        return robot("rk4_step", big_x, jets[k], half[k], jets[k + 1], prep.gains, hh)[0]

    samples, traj = timed(lambda: per_step_loop(ctypes_step, steps), 3)
    out["methods"]["Python loop, compiled step via ctypes"] = {
        "wall_s": stats(samples),
        "horizon_s": t_final,
        "deviation": float(np.abs(traj - big_x_ref).max()),
    }

    # 1c. Python loop calling the CasADi graphs (VM) per RK4 stage, numpy arithmetic; the
    # reference jets are precomputed on the grid (vectorized), as a careful user would do
    n_vm = 3000
    nx = m.n_state

    def rhs(big_x: np.ndarray, ref: np.ndarray) -> np.ndarray:
        tau, xi_dot = c.f_controller(big_x[:nx], big_x[nx:], ref, prep.gains)
        x_dot = m.f_x_dot(big_x[:nx], tau)
        return np.concatenate([np.asarray(x_dot).ravel(), np.asarray(xi_dot).ravel()])

    def vm_step(big_x: np.ndarray, k: int) -> np.ndarray:
        k1 = rhs(big_x, jets[k])
        k2 = rhs(big_x + h / 2 * k1, half[k])
        k3 = rhs(big_x + h / 2 * k2, half[k])
        k4 = rhs(big_x + h * k3, jets[k + 1])
        return big_x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    samples, traj = timed(lambda: per_step_loop(vm_step, n_vm), 3)
    scaled = [s * steps / n_vm for s in samples]
    out["methods"]["Python loop, CasADi graphs per stage"] = {
        "wall_s": stats(scaled),
        "measured_steps": n_vm,
        "horizon_s": n_vm * h,
        "deviation": float(np.abs(traj - big_x_ref[: n_vm + 1]).max()),
        "note": f"{n_vm} steps measured, scaled to {steps}",
    }

    # 1d. scipy solve_ivp (DOP853, tight tolerances), NumPy right-hand side from the graphs
    from scipy.integrate import solve_ivp

    f_cl = c.f_closed_loop
    horizon = 2.0

    def f_ivp(tt: float, big_x: np.ndarray) -> np.ndarray:
        return np.asarray(f_cl(big_x, prep.reference.jet(tt, length), prep.gains)[0]).ravel()

    t_eval = np.arange(0, round(horizon / h) + 1, 100) * h
    samples, sol = timed(
        lambda: solve_ivp(
            f_ivp,
            (0, horizon),
            np.concatenate([x0, xi0]),
            method="DOP853",
            rtol=1e-10,
            atol=1e-12,
            t_eval=t_eval,
        ),
        1,
    )
    idx = np.round(t_eval / h).astype(int)
    out["methods"]["scipy solve_ivp DOP853 (rtol 1e-10)"] = {
        "wall_s": stats([s * t_final / horizon for s in samples]),
        "horizon_s": horizon,
        "deviation": float(np.abs(sol.y.T - big_x_ref[idx]).max()),
        "nfev": int(sol.nfev),
        "note": f"{horizon} s measured, scaled to {t_final} s",
    }

    # 1e. CasADi integrator (cvodes) with the reference as a function of time
    tt = ca.SX.sym("t")
    big_x_sym = ca.SX.sym("X", c.n_state)
    coeffs = np.array(smoothstep_coefficients(prep.reference.order), dtype=float)
    s_t = tt / prep.reference.duration
    p_derivs = []
    poly = np.polynomial.Polynomial(coeffs)
    for d in range(length + 1):
        pd = poly.deriv(d).coef if d else poly.coef
        val = sum(float(cf) * s_t**k for k, cf in enumerate(pd)) / prep.reference.duration**d
        p_derivs.append(val)
    delta = prep.reference.goal - prep.reference.start
    ref_sym = ca.horzcat(
        *[
            (prep.reference.start if d == 0 else 0) + ca.DM(delta) * p_derivs[d]
            for d in range(length + 1)
        ]
    )
    ode = f_cl(big_x_sym, ref_sym, ca.DM(prep.gains))[0]
    dae = {"x": big_x_sym, "t": tt, "ode": ode}
    grid = list(t_eval)
    integ = ca.integrator("I", "cvodes", dae, 0.0, grid[1:], {"abstol": 1e-12, "reltol": 1e-10})
    samples, res = timed(lambda: integ(x0=np.concatenate([x0, xi0])), 1)
    xf = np.hstack([np.concatenate([x0, xi0])[:, None], np.asarray(res["xf"])]).T
    out["methods"]["CasADi integrator cvodes (rtol 1e-10)"] = {
        "wall_s": stats([s * t_final / horizon for s in samples]),
        "horizon_s": horizon,
        "deviation": float(np.abs(xf - big_x_ref[idx]).max()),
        "note": f"{horizon} s measured, scaled to {t_final} s",
    }
    base = rollout["median"]
    for entry in out["methods"].values():
        entry["ratio_to_compiled"] = entry["wall_s"]["median"] / base
        entry["real_time_factor"] = t_final / entry["wall_s"]["median"]
    return out


# 1b. compiled rollout of every shipped robot ------------------------------------------------
def bench_rollouts() -> dict[str, Any]:
    """1 s simulated at 1e-4 (10,000 steps) per shipped robot, with the rollout variant used."""
    out: dict[str, Any] = {}
    for yaml in sorted((ROOT / "robots").glob("*.yaml")):
        prep = prepare(yaml)
        robot, _ = compiled_robot(prep, out_root=WORK, stem=yaml.stem)
        x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
        simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=1e-4, t_final=1.0)  # warm-up
        walls = [
            simulate_compiled(prep, robot, x0=x0, xi0=xi0, step=1e-4, t_final=1.0).wall_s
            for _ in range(11)
        ]
        ops = count_operations(prep.controller.f_closed_loop)
        out[yaml.stem] = {
            "wall_s": stats(walls),
            "closed_loop_ops": ops,
            "fused_step": ops <= FUSE_LIMIT,
            "steps": 10000,
            "horizon_s": 1.0,
        }
    return out


# 2. per-call latency ------------------------------------------------------------------
def bench_latency() -> dict[str, Any]:
    out: dict[str, Any] = {}
    for robot in ("2r_mixed", "3r_elbow", "5r_mixed"):
        prep = prepare(ROOT / "robots" / f"{robot}.yaml")
        compiled, report = compiled_robot(prep, out_root=WORK, stem=robot)
        sigs = {sig["name"][len(prep.desc.name) + 1 :]: sig for sig in report.manifest["functions"]}
        chosen = {k: sigs[k] for k in ("M_mixed", "n", "controller")}
        exe = build_harness(report.directory, prep.desc.name, chosen, reps=20000)
        c_ns = run_harness(exe)
        graphs = {
            "M_mixed": prep.controller.model.f_M_mixed,
            "n": prep.controller.model.f_n,
            "controller": prep.controller.f_controller,
        }
        rng = np.random.default_rng(0)
        entry = {}
        for fn, f in graphs.items():
            args = [rng.uniform(-0.5, 0.5, (f.size1_in(i), f.size2_in(i))) for i in range(f.n_in())]
            args = [a[:, 0].copy() if a.shape[1] == 1 else a for a in args]
            reps = 2000
            t0 = time.perf_counter()
            for _ in range(reps):
                compiled(fn, *args)
            ct = (time.perf_counter() - t0) / reps * 1e9
            t0 = time.perf_counter()
            for _ in range(reps):
                f.call(args)
            vm = (time.perf_counter() - t0) / reps * 1e9
            ops = count_operations(f)
            entry[fn] = {
                "ops": ops,
                "c_loop_ns": c_ns[fn],
                "ctypes_ns": ct,
                "casadi_ns": vm,
                "c_ns_per_op": c_ns[fn] / ops,
            }
        out[robot] = entry
    return out


# 3. scaling against the brute-force baseline -------------------------------------------
SCALING = [
    "RE",
    "EE",
    "RRE",
    "REE",
    "EEE",
    "RRRE",
    "RREE",
    "REEE",
    "EEEE",
    "RREEE",
    "RRREEE",
    "RREEEE",
]


def _compile(source: Path, library: Path, opt: str, *, timeout: float | None = None) -> None:
    """``cc -std=c99 OPT -fPIC -shared`` of a benchmark's C file (raises on failure)."""
    subprocess.run(["cc", "-std=c99", opt, "-fPIC", "-shared", str(source), "-o", str(library),
                    "-lm"], check=True, timeout=timeout)  # fmt: skip


def _brute_ops(pattern: str, cap_s: float, out_dir: Path) -> dict[str, Any]:
    """Nested-jtimes baseline in a subprocess with a time cap; its C, compile times, latency."""
    code = (
        f"import sys; sys.path[:0]=[{str(ROOT / 'benchmarks')!r},{str(ROOT / 'tests')!r}]\n"
        "from helpers import planar\nfrom mixedctl.model.dynamics import build_dynamics\n"
        "from mixedctl.control.controller import build_controller, count_operations\n"
        "from brute_force import brute_force_jet\nimport time, casadi as ca\n"
        f"c = build_controller(build_dynamics(planar({pattern!r}, seed=7)))\n"
        "t0 = time.perf_counter(); f = brute_force_jet(c); t1 = time.perf_counter()\n"
        "g = ca.CodeGenerator('brute.c', {'with_header': True})\ng.add(f)\n"
        f"g.generate({str(out_dir) + '/'!r})\n"
        "print(count_operations(f), t1 - t0, time.perf_counter() - t1)\n"
    )
    out_dir.mkdir(parents=True, exist_ok=True)
    try:
        res = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=cap_s
        )
        ops, secs, gen = res.stdout.split()
    except subprocess.TimeoutExpired:
        return {"ops": None, "timeout_s": cap_s}
    row: dict[str, Any] = {
        "ops": int(ops),
        "build_s": float(secs),
        "codegen_s": float(gen),
        "c_bytes": (out_dir / "brute.c").stat().st_size,
    }
    for opt in ("-O0", "-O2"):
        t0 = time.perf_counter()
        try:
            _compile(out_dir / "brute.c", out_dir / f"brute{opt}.so", opt, timeout=cap_s)
            row[f"compile{opt}_s"] = time.perf_counter() - t0
        except subprocess.TimeoutExpired:
            row[f"compile{opt}_s"] = None
    return row


def _codegen_child(pattern: str, out_dir: Path) -> dict[str, Any]:
    """Generate and compile in a child process; its peak RSS and times."""
    code = (
        f"import sys, time, json; sys.path[:0]=[{str(ROOT / 'tests')!r}]\n"
        "from helpers import planar\nfrom pathlib import Path\n"
        "from mixedctl.model.dynamics import build_dynamics\n"
        "from mixedctl.control.controller import build_controller\n"
        "from mixedctl.codegen.generate import generate_code\n"
        "t0 = time.perf_counter()\n"
        f"c = build_controller(build_dynamics(planar({pattern!r}, seed=7)))\n"
        "t1 = time.perf_counter()\n"
        "code = generate_code(c)\n"
        "t2 = time.perf_counter()\n"
        f"d = Path({str(out_dir)!r}); d.mkdir(parents=True, exist_ok=True)\n"
        "for k, v in code.files.items(): (d / k).write_text(v)\n"
        "print(json.dumps({'model_controller_s': t1 - t0, 'codegen_s': t2 - t1,\n"
        "  'c_bytes': len(code.files['arm.c']), 'ops': c.operations, 'order': c.chain_length - 1,\n"
        "  'sz_w': code.interface['rollout_work']['sz_w']}))\n"
        f"{_PRINT_HWM}\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    data = json.loads(out.stdout.splitlines()[0])
    data["peak_rss_mb"] = _hwm_mb(out.stdout)
    return data


# the child's own peak resident memory: VmHWM belongs to the address space after exec, whereas
# ru_maxrss (wait4, getrusage) keeps the high-water mark of the forked parent's image
_PRINT_HWM = "print([l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1])"


def _hwm_mb(stdout: str) -> float:
    return int(stdout.strip().splitlines()[-1]) / 1024


def bench_scaling(cap_s: float) -> dict[str, Any]:
    rows = []
    for pattern in SCALING:
        out_dir = WORK / "scaling" / pattern
        row: dict[str, Any] = {"pattern": pattern, "N": len(pattern), "N_e": pattern.count("E")}
        row.update(_codegen_child(pattern, out_dir))
        for opt in ("-O0", "-O2"):
            t0 = time.perf_counter()
            _compile(out_dir / "arm.c", out_dir / f"arm{opt}.so", opt)
            row[f"compile{opt}_s"] = time.perf_counter() - t0
        c = build_controller(build_dynamics(planar(pattern, seed=7)))
        row["jet_ops"] = count_operations(c.f_jet)
        sig = {
            "controller": {
                "inputs": [
                    {"shape": [c.f_controller.size1_in(i), c.f_controller.size2_in(i)]}
                    for i in range(4)
                ],
                "outputs": [{"shape": [c.f_controller.size1_out(i), 1]} for i in range(2)],
                "work": {
                    "sz_arg": c.f_controller.sz_arg(),
                    "sz_res": c.f_controller.sz_res(),
                    "sz_iw": c.f_controller.sz_iw(),
                    "sz_w": c.f_controller.sz_w(),
                },
            }
        }
        exe = build_harness(out_dir, "arm", sig, reps=2000)
        row["controller_c_ns"] = run_harness(exe)["controller"]
        row["brute_force_jet"] = _brute_ops(pattern, cap_s, out_dir / "brute")
        rows.append(row)
        print(
            f"  scaling {pattern}: ops {row['ops']}, brute jet {row['brute_force_jet']}", flush=True
        )
    return {"rows": rows, "cap_s": cap_s}


def validate_brute_force() -> float:
    """The baseline's jets equal mixedctl's at matched states (cross-check of both)."""
    worst = 0.0
    rng = np.random.default_rng(3)
    for pattern in ("REE", "ERE"):
        c = build_controller(build_dynamics(planar(pattern, seed=7)))
        brute = brute_force_jet(c)
        for _ in range(5):
            jet = rng.uniform(-0.3, 0.3, (c.model.n_joints, c.chain_length))
            x, xi = c.f_matched(jet)
            xi_paper = c.f_paper_xi(x, xi)
            worst = max(worst, float(np.abs(np.asarray(brute(x, xi_paper)) - jet).max()))
    return worst


# 4. memory ------------------------------------------------------------------------------
def bench_memory() -> dict[str, Any]:
    out: dict[str, Any] = {}
    import shutil

    for robot in ("2r_mixed", "3r_elbow", "5r_mixed"):
        shutil.rmtree(WORK / "memory" / robot, ignore_errors=True)
        t0 = time.perf_counter()
        code = (
            "import contextlib, io, sys\nfrom mixedctl.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            f"    code = main(['codegen', {str(ROOT / 'robots' / f'{robot}.yaml')!r}, "
            f"'--out', {str(WORK / 'memory')!r}])\n"
            f"{_PRINT_HWM}\nsys.exit(code)\n"
        )
        out_proc = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True
        )
        gen_compile_s = time.perf_counter() - t0
        manifest = json.loads((WORK / "memory" / robot / "manifest.json").read_text())
        work = {f["name"]: f["work"]["sz_w"] for f in manifest["functions"]}
        src = WORK / "memory" / robot / f"{manifest['robot']}.c"
        su_dir = WORK / "memory" / robot / "su"
        su_dir.mkdir(exist_ok=True)
        subprocess.run(
            ["cc", "-std=c99", "-O2", "-fstack-usage", "-c", str(src), "-o", str(su_dir / "x.o")],
            check=True,
            cwd=su_dir,
        )
        stack = {}
        for su in su_dir.glob("*.su"):
            for line in su.read_text().splitlines():
                where, nbytes, _kind = line.rsplit("\t", 2)
                stack[where.rsplit(":", 1)[-1]] = int(nbytes)
        out[robot] = {
            "codegen_peak_rss_mb": _hwm_mb(out_proc.stdout),
            "work_doubles": work,
            "generate_and_compile_s": gen_compile_s,
            "rollout_work_doubles": manifest["rollout_work"]["rollout_sz_w"],
            "max_stack_bytes": max(stack.values()),
            "stack_top": dict(sorted(stack.items(), key=lambda kv: -kv[1])[:3]),
        }
    return out


def plots(scaling: dict[str, Any]) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = scaling["rows"]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for n in sorted({r["N"] for r in rows}):
        sel = [r for r in rows if r["N"] == n]
        ax.semilogy(
            [r["order"] for r in sel],
            [r["jet_ops"] for r in sel],
            "o-",
            label=f"mixedctl jets, N={n}",
        )
        bsel = [r for r in sel if r["brute_force_jet"].get("ops")]
        if bsel:
            ax.semilogy(
                [r["order"] for r in bsel],
                [r["brute_force_jet"]["ops"] for r in bsel],
                "x--",
                label=f"nested jtimes, N={n}",
            )
    ax.set_xlabel("highest link derivative L-1")
    ax.set_ylabel("scalar operations of the jet function")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = RESULTS / "ops_vs_order.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.loglog([r["ops"] for r in rows], [r["controller_c_ns"] for r in rows], "o")
    for r in rows:
        ax.annotate(r["pattern"], (r["ops"], r["controller_c_ns"]), fontsize=7)
    ax.set_xlabel("controller scalar operations")
    ax.set_ylabel("controller call from C [ns]")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    path2 = RESULTS / "latency_vs_ops.png"
    fig.savefig(path2, dpi=110)
    plt.close(fig)
    return [str(path.relative_to(ROOT)), str(path2.relative_to(ROOT))]


def main() -> None:
    if "--large-only" in sys.argv:  # only section 5, into the last run's results
        from large import bench_large
        from summary import write_summary

        results = json.loads((RESULTS / "all.json").read_text())
        results["large"] = bench_large(WORK / "large")
        (RESULTS / "large.json").write_text(json.dumps(results["large"], indent=2) + "\n")
        (RESULTS / "all.json").write_text(json.dumps(results, indent=2) + "\n")
        write_summary(results, ROOT / "BENCHMARKS.md")
        return
    if "--summary-only" in sys.argv:  # rewrite BENCHMARKS.md from the last run's results
        from summary import write_summary

        write_summary(json.loads((RESULTS / "all.json").read_text()), ROOT / "BENCHMARKS.md")
        return
    WORK.mkdir(parents=True, exist_ok=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()
    results: dict[str, Any] = {"machine": machine()}
    print("simulation ...", flush=True)
    results["simulation_2r"] = bench_simulation()
    results["rollouts"] = bench_rollouts()
    print("against the previous build ...", flush=True)
    # the last commit whose fused RK4 step had a rounding bias (issue 11): the 2R's 10 s
    # (1e5 steps) and 1 s of every other shipped robot, interleaved in this run
    results["previous_build"] = compare_rollouts(
        ROOT,
        PREVIOUS_BUILD,
        WORK / "previous",
        horizons={"2r_mixed": 10.0, "scara_prismatic": 1.0, "3r_elbow": 1.0, "5r_mixed": 1.0},
    )
    print("latency ...", flush=True)
    results["latency"] = bench_latency()
    print("scaling ...", flush=True)
    results["scaling"] = bench_scaling(cap_s=float(os.environ.get("MIXEDCTL_BRUTE_CAP", "60")))
    results["brute_force_check_max_abs"] = validate_brute_force()
    print("memory ...", flush=True)
    results["memory"] = bench_memory()
    print("large robots ...", flush=True)
    from large import bench_large

    results["large"] = bench_large(WORK / "large")
    results["plots"] = plots(results["scaling"])
    results["total_s"] = time.perf_counter() - t_start
    for key in (
        "simulation_2r",
        "rollouts",
        "previous_build",
        "latency",
        "scaling",
        "memory",
        "large",
    ):
        (RESULTS / f"{key}.json").write_text(json.dumps(results[key], indent=2) + "\n")
    (RESULTS / "machine.json").write_text(json.dumps(results["machine"], indent=2) + "\n")
    (RESULTS / "all.json").write_text(json.dumps(results, indent=2) + "\n")
    from summary import write_summary

    write_summary(results, ROOT / "BENCHMARKS.md")
    print(f"wrote {RESULTS} and BENCHMARKS.md in {results['total_s']:.0f} s")


if __name__ == "__main__":
    main()
