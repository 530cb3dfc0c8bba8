"""Large robots (issue 18): code generation time and memory, and the rollout against the
build of an earlier commit of the same arm, side by side in one run.

Every robot is generated and compiled by ``mixedctl codegen`` in a child process (a fresh
output folder, nothing cached); its peak memory is the largest resident set of that process
and of every compiler it ran (``getrusage(RUSAGE_CHILDREN)`` of a wrapper process, which
waits for all of them). The phase times come from a second child that times ``prepare``,
``generate_code`` and the compile on their own.
"""

from __future__ import annotations

import ctypes
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "tests")]
from helpers import planar_data  # noqa: E402
from previous_build import build_at_commit, legacy_copies  # noqa: E402

from mixedctl.control.prepare import prepare  # noqa: E402
from mixedctl.sim.rollout import compiled_robot  # noqa: E402
from mixedctl.sim.simulate import matched_state  # noqa: E402

# the last commit before the parts build and the chunked closed loop (same rollout ABI)
BEFORE_PARTS = "3d01416"
PLANAR = ["EEE", "EEEE", "EEEEE", "EEEEEE", "EEEEEEE"]
SPATIAL = ["ur5_mixed", "panda_mixed", "ur5_elastic", "panda_elastic"]  # last two: S(q)

_WRAPPER = """
import resource, subprocess, sys, time
t0 = time.perf_counter()
subprocess.run([sys.executable, "-m", "mixedctl.cli", "codegen", {yaml!r}, "--out", {out!r}],
               check=True, stdout=subprocess.DEVNULL)
wall = time.perf_counter() - t0
print(wall, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
"""

_PHASES = """
import json, time
from pathlib import Path
from mixedctl.control.prepare import prepare
from mixedctl.codegen.generate import generate_code
from mixedctl.codegen.artifacts import generate_and_build
t0 = time.perf_counter(); prep = prepare({yaml!r}); t1 = time.perf_counter()
code = generate_code(prep.controller); t2 = time.perf_counter()
report = generate_and_build(prep, out_root=Path({out!r}), stem="phases"); t3 = time.perf_counter()
print(json.dumps({{"prepare_s": t1 - t0, "generate_s": t2 - t1,
                  "compile_s": (t3 - t2) - (t2 - t1), "ops": prep.controller.operations,
                  "P": prep.controller.layout.dim, "L": prep.controller.chain_length,
                  "library_bytes": report.library.stat().st_size,
                  "c_bytes": len(code.files[prep.desc.name + ".c"])}}))
"""


def seven_description(pattern: str, work: Path) -> Path:
    """An all-elastic planar arm (the scaling arms' seed), a 1 s rest-to-rest move."""
    data = planar_data(pattern, seed=7)
    n = len(pattern)
    data["trajectory"] = {"start": [0.0] * n, "goal": [0.3] * n, "duration": 4.0}
    data["controller"] = {"poles": -20}
    path = work / f"planar_{pattern}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _codegen_row(path: Path, work: Path) -> dict[str, Any]:
    out = work / "codegen" / path.stem
    subprocess.run(["rm", "-rf", str(out)], check=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    res = subprocess.run([sys.executable, "-c", _WRAPPER.format(yaml=str(path), out=str(out))],
                         capture_output=True, text=True, check=False)  # fmt: skip
    if res.returncode != 0:
        raise RuntimeError(f"codegen of {path} failed: {res.stderr[-2000:]}")
    wall, rss_kb = res.stdout.split()
    phases_out = work / "phases" / path.stem
    subprocess.run(["rm", "-rf", str(phases_out)], check=True)
    phases_out.parent.mkdir(parents=True, exist_ok=True)
    res = subprocess.run([sys.executable, "-c", _PHASES.format(yaml=str(path), out=str(phases_out))],
                         capture_output=True, text=True, check=True)  # fmt: skip
    row = json.loads(res.stdout.splitlines()[-1])
    row.update({"codegen_wall_s": float(wall), "peak_rss_mb": int(rss_kb) / 1024})
    return row


class _Rollout:
    """``<name>_rollout_ws`` of a build (today's ABI: knots and derivative tables)."""

    def __init__(self, directory: Path) -> None:
        manifest = json.loads((directory / "manifest.json").read_text())
        self.dims, self.work = manifest["dimensions"], manifest["rollout_work"]
        self._lib = ctypes.CDLL(str((directory / manifest["library"]).resolve()))
        p = ctypes.POINTER(ctypes.c_double)
        fn = getattr(self._lib, f"{manifest['robot']}_rollout_ws")
        fn.argtypes = [p, ctypes.c_int, ctypes.c_int, p, p, p, ctypes.c_double, ctypes.c_double,
                       ctypes.c_int, p, p, p, ctypes.POINTER(ctypes.c_int),
                       ctypes.POINTER(ctypes.c_longlong), p]  # fmt: skip
        fn.restype = ctypes.c_int
        self._fn = fn

    def run(self, x0: np.ndarray, table: Any, gains: np.ndarray, h: float, n: int) -> float:
        p = ctypes.POINTER(ctypes.c_double)
        x_out = np.empty((n + 1, self.dims["NS"]))
        tau = np.empty((n + 1, self.dims["N"]))
        iw = np.zeros(self.work["sz_iw"] + 1, dtype=np.int64)
        w = np.zeros(self.work["rollout_sz_w"])
        knots = np.ascontiguousarray(table.knots)
        entries = np.ascontiguousarray(table.table)
        g = np.asfortranarray(gains)
        fault = (ctypes.c_int * 2)()
        start = time.perf_counter()
        done = self._fn(x0.ctypes.data_as(p), table.n_pieces, table.degree, knots.ctypes.data_as(p),
                        entries.ctypes.data_as(p), g.ctypes.data_as(p), 0.0, h, n, None,
                        x_out.ctypes.data_as(p), tau.ctypes.data_as(p), fault,
                        iw.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
                        w.ctypes.data_as(p))  # fmt: skip
        wall = time.perf_counter() - start
        assert done == n and fault[0] == 0, (done, fault[0])
        self.last = x_out
        return wall


def bench_large(work: Path, *, repeats: int = 11) -> dict[str, Any]:
    """The scaling table, and the 7-joint arm's rollout today and at ``BEFORE_PARTS``."""
    work.mkdir(parents=True, exist_ok=True)
    paths = [seven_description(p, work) for p in PLANAR]
    paths += [ROOT / "robots" / f"{s}.yaml" for s in SPATIAL]
    rows = []
    for path in paths:
        row = {"robot": path.stem, **_codegen_row(path, work)}
        prep = prepare(path)
        robot, _ = compiled_robot(prep, out_root=work / "today", stem=path.stem)
        x0, xi0 = matched_state(prep.controller, prep.reference)
        table = prep.reference.table(prep.controller.chain_length)
        today = _Rollout(robot.directory)
        h = 1e-4
        walls = [today.run(np.concatenate([x0, xi0]), table, prep.gains, h, 2000)
                 for _ in range(repeats)]  # fmt: skip
        row["rollout_s_per_simulated_s"] = statistics.median(walls) / (2000 * h)
        rows.append(row)
        print(f"  large {path.stem}: {row}", flush=True)
    seven, two = legacy_copies([paths[len(PLANAR) - 1], ROOT / "robots" / "2r_mixed.yaml"],
                               work)  # fmt: skip
    old_root = build_at_commit(ROOT, BEFORE_PARTS, [seven, two], work / "before")
    side = {}
    # the 2R's 1e5 steps take 25-40 ms on this machine: more rounds for a stable median
    for path, steps, rounds in ((seven, 2000, repeats), (two, 100_000, 3 * repeats)):
        prep = prepare(path)
        robot, _ = compiled_robot(prep, out_root=work / "today", stem=path.stem)
        new, old = _Rollout(robot.directory), _Rollout(old_root / path.stem)
        x0, xi0 = matched_state(prep.controller, prep.reference)
        big_x0 = np.concatenate([x0, xi0])
        table = prep.reference.table(prep.controller.chain_length)
        walls: dict[str, list[float]] = {"today": [], "before": []}
        for _ in range(rounds + 1):  # interleaved: machine noise hits both; first dropped
            walls["today"].append(new.run(big_x0, table, prep.gains, 1e-4, steps))
            walls["before"].append(old.run(big_x0, table, prep.gains, 1e-4, steps))
        medians = {k: statistics.median(v[1:]) for k, v in walls.items()}
        fastest = {k: min(v[1:]) for k, v in walls.items()}
        side[path.stem] = {
            "commit": BEFORE_PARTS,
            "median_s": medians,
            "min_s": fastest,
            "rounds": rounds,
            "ratio_of_fastest": fastest["today"] / fastest["before"],
            "steps": steps,
            "ratio_today_to_before": medians["today"] / medians["before"],
            "max_abs_state_difference": float(np.abs(new.last - old.last).max()),
        }
    return {"rows": rows, "side_by_side": side}  # fmt: skip
