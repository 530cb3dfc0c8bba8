"""Files, concurrency, output folder errors, sanitizers."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR, SHIPPED

from mixedctl.cli import main
from mixedctl.codegen.artifacts import sha256_file
from mixedctl.codegen.generate import generate_code
from mixedctl.control.poles import gains_from_poles
from mixedctl.control.prepare import prepare
from mixedctl.sim.runtime import CompiledRobot
from mixedctl.sim.simulate import at_rest_state


def test_two_codegen_processes_on_the_same_robot(tmp_path: Path) -> None:
    robot = str(ROBOTS_DIR / "scara_prismatic.yaml")
    cmd = [sys.executable, "-m", "mixedctl.cli", "codegen", robot, "--out", str(tmp_path)]
    procs = [
        subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for _ in range(2)
    ]
    results = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], results
    folder = tmp_path / "scara_prismatic"
    manifest = json.loads((folder / "manifest.json").read_text())
    library = folder / manifest["library"]
    assert sha256_file(library) == manifest["library_sha256"]
    assert sorted(p.name for p in folder.iterdir()) == sorted(
        [".lock", "manifest.json", "scara4.c", "scara4.h", "scara4_reference.h", library.name]
    )  # no temporary files left, one library (and the folder's lock file)
    robot_lib = CompiledRobot(folder, digest=prepare(robot).desc.digest())
    assert robot_lib("M_mixed", np.zeros(4))[0].shape == (5, 5)


def test_out_into_missing_or_unwritable_parent(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    for out, words in [
        (tmp_path / "missing" / "deeper", "does not exist"),
        (Path("/proc/mixedctl-out"), "cannot create"),
    ]:
        assert main(["codegen", robot, "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0] and str(out) in err[0]
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["codegen", robot, "--out", str(blocker)]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_usage_errors_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    assert main(["simulate", robot, "--poles", "[[1, 2"]) == 2
    assert "--poles" in capsys.readouterr().err
    assert main(["simulate", robot, "--poles", "5"]) == 2
    assert "open left half plane" in capsys.readouterr().err
    assert main(["simulate", robot, "--step", "-1"]) == 2
    assert main(["frobnicate"]) == 2
    assert main(["verify", robot, "--tol", "1e-30", "--t-final", "0.2", "--step", "1e-3"]) == 1
    assert "check failed" in capsys.readouterr().err


def test_step_size_warning(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    code = main(["simulate", robot, "--step", "0.05", "--t-final", "0.5", "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert code in (0, 2)  # the run may blow up; the warning comes first either way
    assert "outside RK4's stability region" in err and "elastic mode" in err


def test_numerical_fault_reported(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    assert main(["simulate", robot, "--max-state", "0.5", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "simulation stopped at step" in err[0] and "bound exceeded" in err[0]


DRIVER = r"""
#include <math.h>
#include "{name}.h"
#define STEPS 200
static casadi_real X[(STEPS + 1) * {P}_NS], T[(STEPS + 1) * {P}_N];
static casadi_int iw[{P}_ROLLOUT_SZ_IW];
static casadi_real w[{P}_ROLLOUT_SZ_W];
/* two pieces of degree 2L + 3 (the generic loops); 2L + 1 (the unrolled path) reads less */
#define DEG (2 * {P}_L + 3)
static casadi_real table[2 * {P}_SUBDIVISIONS * {P}_TABLE_ROWS(DEG) * {P}_N];
int main(void) {{
  casadi_real X0[{P}_NS] = {{{x0}}}, knots[3] = {{0, 0.05, 1}};
  static const casadi_real k[{P}_L] = {{{gains}}};
  casadi_real gains[{P}_NGAINS], ref[{P}_NREF];
  int fault[2], i, j, done;
  for (i = 0; i < {P}_N; ++i)
    for (j = 0; j < {P}_L; ++j) gains[i + {P}_N * j] = k[j];
  for (i = 0; i < (int)(sizeof table / sizeof table[0]); ++i) table[i] = 1e-3 * (i % 7);
  {name}_reference_jet(2, DEG, knots, table, 0.5, ref);
  {name}_reference_jet(2, DEG - 2, knots, table, 0.99, ref);
  done = {name}_rollout_ws(X0, 2, DEG - 2, knots, table, gains, 0, 1e-3, STEPS, 0, X, T, fault,
                           iw, w);
  if (done != STEPS || fault[0] != 0) return 10 + fault[0];
  done = {name}_rollout_ws(X0, 2, DEG, knots, table, gains, 0, 1e-3, STEPS, 0, X, T, fault, iw, w);
  if (done != STEPS || fault[0] != 0) return 10 + fault[0];
  for (i = 0; i < (STEPS + 1) * {P}_NS; ++i) if (!(fabs(X[i]) < 1e12)) return 4;
  return 0;
}}
"""


# not the 5R: its hand-written C and chunked path are the 3R's, and it is the slowest to
# build under the sanitizers (the suite's time budget: docs/reliability.md)
SANITIZED = [name for name in SHIPPED if name != "5r_mixed.yaml"]


@pytest.mark.parametrize("robot", SANITIZED)
def test_sanitizers(robot: str, tmp_path: Path) -> None:
    """ASan + UBSan build of the generated C and a rollout through a small C driver."""
    cc = shutil.which("cc") or shutil.which("gcc")
    assert cc is not None
    prep = prepare(ROBOTS_DIR / robot)
    code = generate_code(prep.controller)
    for name, text in code.files.items():
        (tmp_path / name).write_text(text)
    name = prep.desc.name
    poles = np.full((1, prep.controller.chain_length), -5.0)
    gains = ", ".join(repr(float(g)) for g in gains_from_poles(poles)[0])  # (s + 5)^L
    x0, xi0 = at_rest_state(prep.controller, 0.05 * np.arange(1, prep.desc.n_joints + 1))
    init = ", ".join(repr(float(v)) for v in np.concatenate([x0, xi0]))
    source = DRIVER.format(name=name, P=name.upper(), gains=gains, x0=init)
    (tmp_path / "driver.c").write_text(source)
    exe = tmp_path / "driver"
    flags = [
        "-std=c99",
        "-O1",
        "-g",
        "-fsanitize=address,undefined",
        "-fno-omit-frame-pointer",
        "-fno-sanitize-recover=all",
    ]
    # the parts of <name>.c compiled separately, two at a time, as the library build does;
    # not the batched Monte Carlo loop's part: nothing in it is called by this driver (so the
    # sanitizers would only compile it: the 5R's test took 111-152 s with it, 62 s without), and
    # it links alone
    parts = [p for p in code.interface["parts"] if p["label"] != "batch"]
    objects = [tmp_path / f"part{p['index']}.o" for p in parts]
    commands = [
        [cc, *flags, f"-DMIXEDCTL_PART={p['index']}", "-DMIXEDCTL_CHAINS", "-c",
         str(tmp_path / f"{name}.c"), "-o",
         str(obj)]
        for p, obj in zip(parts, objects, strict=True)
    ]  # fmt: skip
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(lambda c: subprocess.run(c, capture_output=True, text=True), commands))
    for run in runs:
        assert run.returncode == 0, run.stderr[:2000]
    build = subprocess.run(
        [cc, *flags, f"-I{tmp_path}", str(tmp_path / "driver.c"), *map(str, objects), "-lm",
         "-o", str(exe)],
        capture_output=True,
        text=True,
        check=False,
    )  # fmt: skip
    assert build.returncode == 0, build.stderr[:2000]
    env = dict(
        os.environ,
        ASAN_OPTIONS="detect_leaks=1:abort_on_error=0",
        UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1",
    )
    run = subprocess.run([str(exe)], capture_output=True, text=True, env=env, check=False)
    assert run.returncode == 0, run.stderr[:2000]
    assert run.stderr == "", run.stderr[:2000]
