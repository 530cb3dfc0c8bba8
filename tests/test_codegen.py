"""Layer 4: generated C against the CasADi graphs; build, cache, staleness, embedded checks."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from helpers import ROBOTS_DIR, ROOT, SHIPPED, Build

from mixedctl.cli import main
from mixedctl.codegen.artifacts import generate_and_build
from mixedctl.codegen.generate import generate_code
from mixedctl.control.prepare import Prepared, initial_q, prepare
from mixedctl.control.rk4 import rk4_step_function
from mixedctl.model.parametric import build_parametric_plant
from mixedctl.sampled.kinds import build_kind
from mixedctl.sim.rollout import compiled_robot, simulate_compiled
from mixedctl.sim.runtime import CompiledRobot, StaleLibraryError
from mixedctl.sim.simulate import at_rest_state, simulate_reference

ARM_CC = shutil.which("arm-none-eabi-gcc")
CORTEX_M4F = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"]
STRICT = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"]


@pytest.fixture(scope="session")
def built(shipped: Build) -> dict[str, tuple[Prepared, CompiledRobot]]:
    return {robot: shipped(Path(robot).stem) for robot in SHIPPED}


def _random_inputs(f: ca.Function, rng: np.random.Generator, robot: str) -> list[np.ndarray]:
    """Inputs in realistic ranges: states near the joints' ranges, bounded compensator."""
    values = []
    for i in range(f.n_in()):
        shape = (f.size1_in(i), f.size2_in(i))
        scale = {"h": 1e-3, "gains": 10.0}.get(f.name_in(i), 0.5)
        v = rng.uniform(-1, 1, shape) * scale
        if f.name_in(i) == "h":
            v = np.abs(v) + 1e-4
        if f.name_in(i) == "p":  # plant parameters: factors near 1, coefficients >= 0
            v = 1.0 + 0.4 * np.abs(v)
        values.append(v[:, 0].copy() if shape[1] == 1 else v)
    return values


@pytest.mark.parametrize("robot", SHIPPED)
def test_compiled_equals_graphs(robot: str, built: dict, rng: np.random.Generator) -> None:
    prep, compiled = built[robot]
    c = prep.controller
    graphs = {
        "M_mixed": c.model.f_M_mixed,
        "n": c.model.f_n,
        "x_dot": c.model.f_x_dot,
        "controller": c.f_controller,
        "closed_loop": c.f_closed_loop,
        "jet": c.f_jet,
        "matched": c.f_matched,
        "rk4_step": rk4_step_function(c),
    }
    if c.f_decoupling is not None:  # the singular-configuration guard (couplings in S_EE)
        graphs["decoupling"] = c.f_decoupling
    # the sampled-data loop's plant with run-time parameters and the baseline controllers
    graphs["x_dot_p"] = build_parametric_plant(c.model.desc).f_x_dot
    for kind in ("reduced", "rigid", "pd", "inverse", "passivity"):
        graphs[f"{kind}_controller"] = build_kind(kind, c).f
    for kind in ("reduced", "inverse"):  # their midpoint holds' closed loops
        predictor = build_kind(kind, c).predictor
        assert predictor is not None
        graphs[f"{kind}_closed_loop"] = predictor
    assert set(graphs) == set(compiled.functions)
    for name, f in graphs.items():
        worst = 0.0
        for _ in range(100):
            args = _random_inputs(f, rng, robot)
            expected = [np.asarray(o) for o in f.call(args)]
            got = compiled(name, *args)
            for e, g in zip(expected, got, strict=True):
                e = e[:, 0] if e.ndim == 2 and e.shape[1] == 1 else e
                if e.size == 0:  # the baselines' empty xi_dot
                    assert g.size == 0
                    continue
                scale = max(1.0, float(np.abs(e).max()))
                worst = max(worst, float(np.abs(g - e).max()) / scale)
        assert worst < 1e-12, (name, worst)


def test_single_precision(tmp_path: Path, rng: np.random.Generator) -> None:
    """float build: the model within 2e-6 relative, the controller within 1e-3 relative."""
    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    compiled, report = compiled_robot(prep, out_root=tmp_path, stem="f32", precision="float")
    assert report.manifest["precision"] == "float"
    assert compiled.dtype is np.float32
    for name, f, tol in [
        ("M_mixed", prep.controller.model.f_M_mixed, 2e-6),
        ("n", prep.controller.model.f_n, 2e-6),
        ("controller", prep.controller.f_controller, 1e-3),
    ]:
        for _ in range(50):
            args = _random_inputs(f, rng, "2r")
            expected = [np.asarray(o) for o in f.call(args)]
            got = compiled(name, *[a.astype(np.float32) for a in args])
            for e, g in zip(expected, got, strict=True):
                e = e[:, 0] if e.ndim == 2 and e.shape[1] == 1 else e
                assert np.abs(g - e).max() <= tol * max(1.0, np.abs(e).max()), name


def test_compiled_rollout_equals_python_loop(built: dict) -> None:
    prep, compiled = built["2r_mixed.yaml"]
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    fast = simulate_compiled(prep, compiled, x0=x0, xi0=xi0, step=1e-4, t_final=10.0)
    slow = simulate_reference(
        prep.controller, prep.reference, prep.gains, x0=x0, xi0=xi0, step=1e-4, t_final=10.0
    )
    assert np.abs(fast.x - slow.x).max() < 1e-9
    assert np.abs(fast.tau - slow.tau).max() < 1e-9 * np.abs(slow.tau).max()
    assert np.abs(fast.tau).max(axis=0) == pytest.approx([30.6, 11.2], rel=0.01)


def test_rollout_detects_nonfinite_and_bounds(built: dict) -> None:
    prep, compiled = built["2r_mixed.yaml"]
    d = compiled.dims
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    table = prep.reference.table(d["L"])
    big_x = np.concatenate([x0, xi0])
    bounds = np.full(d["NS"], 1e9)
    bounds[0] = 0.27  # q1 starts at pi/12 = 0.2618 and overshoots towards 0 ... then grows
    out = compiled.rollout(
        big_x,
        table=table,
        gains=prep.gains,
        t0=0.0,
        h=1e-4,
        n_steps=100_000,
        bounds=bounds,
    )
    assert out.fault == ("bound", 0) and 0 < out.steps < 100_000
    assert np.abs(out.X[-1, 0]) <= 0.27
    bad = big_x.copy()
    bad[3] = 1e200  # finite, but the first step overflows (a NaN X0 is refused up front)
    out = compiled.rollout(bad, table=table, gains=prep.gains, t0=0.0, h=1e-4, n_steps=10)
    assert out.fault is not None and out.fault[0] == "nonfinite" and out.steps == 0
    bad[3] = np.nan
    with pytest.raises(ValueError, match="X0"):
        compiled.rollout(bad, table=table, gains=prep.gains, t0=0.0, h=1e-4, n_steps=10)


def test_ctypes_checks(built: dict) -> None:
    prep, compiled = built["2r_mixed.yaml"]
    good = np.zeros(2)
    assert compiled("M_mixed", good)[0].shape == (3, 3)
    with pytest.raises(ValueError, match=r"expected shape \(2,\)"):
        compiled("M_mixed", np.zeros(3))
    with pytest.raises(ValueError, match="expected dtype float64"):
        compiled("M_mixed", np.zeros(2, dtype=np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        compiled("M_mixed", np.zeros(4)[::2])
    with pytest.raises(ValueError, match=r"numpy\.ndarray"):
        compiled("M_mixed", [0.0, 0.0])
    with pytest.raises(ValueError, match=r"gains: expected shape \(2, 4\)"):
        compiled.rollout(
            np.zeros(8),
            table=prep.reference.table(4),
            gains=np.zeros((4, 2)),
            t0=0.0,
            h=1e-3,
            n_steps=1,
        )


def test_casadi_external_loads_the_library(built: dict, rng: np.random.Generator) -> None:
    prep, compiled = built["3r_elbow.yaml"]
    lib = str((compiled.directory / compiled.manifest["library"]).resolve())
    ext = ca.external(f"{prep.desc.name}_controller", lib)
    args = _random_inputs(prep.controller.f_controller, rng, "3r")
    for a, b in zip(ext.call(args), prep.controller.f_controller.call(args), strict=True):
        np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=1e-12, atol=1e-12)


def test_cache_and_byte_identical(tmp_path: Path) -> None:
    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    first = generate_and_build(prep, out_root=tmp_path, stem="a")
    assert first.compiled
    texts = {p.name: p.read_bytes() for p in first.directory.iterdir()}
    again = generate_and_build(prepare(ROBOTS_DIR / "2r_mixed.yaml"), out_root=tmp_path, stem="a")
    assert not again.compiled and again.written == []
    assert {p.name: p.read_bytes() for p in again.directory.iterdir()} == texts
    # a tampered library is rebuilt, and never loaded as it is
    lib = first.library
    lib.write_bytes(lib.read_bytes() + b"\0")
    with pytest.raises(StaleLibraryError, match="does not match its manifest"):
        CompiledRobot(first.directory)
    assert generate_and_build(prep, out_root=tmp_path, stem="a").compiled


def test_edited_description_never_uses_stale_library(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    robot = tmp_path / "arm.yaml"
    text = (ROBOTS_DIR / "2r_mixed.yaml").read_text()
    robot.write_text(text)
    out = tmp_path / "gen"
    assert main(["simulate", str(robot), "--out", str(out), "--t-final", "1", "--json"]) == 0
    first = json.loads(capsys.readouterr().out)
    digest1 = json.loads((out / "arm" / "manifest.json").read_text())["description_sha256"]
    robot.write_text(text.replace("stiffness: 1000", "stiffness: 400"))
    old = CompiledRobot(out / "arm")
    with pytest.raises(StaleLibraryError, match="another version of the description"):
        CompiledRobot(out / "arm", digest=prepare(robot).desc.digest())
    del old
    assert main(["simulate", str(robot), "--out", str(out), "--t-final", "1", "--json"]) == 0
    second = json.loads(capsys.readouterr().out)
    digest2 = json.loads((out / "arm" / "manifest.json").read_text())["description_sha256"]
    assert digest1 != digest2
    assert second["max_abs_deflection"] > 1.5 * first["max_abs_deflection"]  # softer spring


def test_generated_c_is_embedded_clean(built: dict) -> None:
    for robot, (prep, compiled) in built.items():
        source = (compiled.directory / f"{prep.desc.name}.c").read_text()
        header = (compiled.directory / f"{prep.desc.name}.h").read_text()
        for text in (source, header):
            for word in (
                "malloc",
                "calloc",
                "realloc",
                "free(",
                "printf",
                "casadi.h",
                "#include <casadi",
                "fopen",
            ):
                assert word not in text, (robot, word)
        includes = {line.strip() for line in source.splitlines() if line.startswith("#include")}
        # stdint.h (uint64_t of the noise generator) is one of C99's freestanding headers
        assert includes == {"#include <math.h>", "#include <stdint.h>"}
        assert f"#define {prep.desc.name.upper()}_NXI {prep.controller.layout.dim}" in header


@pytest.mark.parametrize("robot", SHIPPED)
def test_cortex_m4f_build(robot: str, built: dict, tmp_path: Path) -> None:
    if ARM_CC is None:
        pytest.skip("arm-none-eabi-gcc not installed (make install-cross installs it)")
    prep, compiled = built[robot]
    source = compiled.directory / f"{prep.desc.name}.c"
    obj = tmp_path / "m4.o"
    cmd = [
        ARM_CC,
        *STRICT,
        "-Os",
        *CORTEX_M4F,
        "-DMIXEDCTL_SINGLE=1",  # float, and float math (no double routine on a single FPU)
        "-Wdouble-promotion",
        "-Dcasadi_int=int",
        "-c",
        str(source),
        "-o",
        str(obj),
    ]
    result = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stderr[:2000]
    assert result.stderr == ""
    assert obj.stat().st_size > 0


def test_committed_reference_output_is_up_to_date() -> None:
    prep = prepare(ROBOTS_DIR / "2r_mixed.yaml")
    code = generate_code(prep.controller)
    from mixedctl.codegen.reference_c import reference_header

    files = dict(code.files)
    files["arm2r_reference.h"] = reference_header(
        "arm2r", prep.reference, prep.reference.table(prep.controller.chain_length),
        "2r_mixed.yaml",
    )  # fmt: skip
    for name, text in files.items():
        committed = ROOT / "generated" / "2r_mixed" / name
        assert committed.read_text() == text, f"{committed} is stale: run make generated"


def test_codegen_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["codegen", str(ROBOTS_DIR / "2r_mixed.yaml"), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "wrote" in out and "compiled" in out
    manifest = json.loads((tmp_path / "2r_mixed" / "manifest.json").read_text())
    for key in (
        "robot",
        "description_sha256",
        "casadi_version",
        "compiler",
        "precision",
        "dimensions",
        "orderings",
        "compensator_dim",
        "chain_lengths",
        "functions",
    ):
        assert key in manifest
    assert manifest["compensator_dim"] == 2 and manifest["chain_lengths"] == [4, 4]
    assert main(["codegen", str(ROBOTS_DIR / "2r_mixed.yaml"), "--out", str(tmp_path)]) == 0
    assert "up to date" in capsys.readouterr().out
    missing = tmp_path / "no" / "such"
    assert main(["codegen", str(ROBOTS_DIR / "2r_mixed.yaml"), "--out", str(missing)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not exist" in err[0]
