"""Reliability, second round: never a wrong number, never outside the output folder, no hang.

Each test names the class of fault it guards against; each failed on the code
before the fix (wrong numbers with exit 0, a write into the parent folder, a segfault, a hang,
or a traceback).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR, Build

from mixedctl.cli import main
from mixedctl.codegen.artifacts import generate_and_build, sha256_file
from mixedctl.control.prepare import initial_q, prepare
from mixedctl.sim.rollout import simulate_compiled
from mixedctl.sim.runtime import CompiledRobot, StaleLibraryError
from mixedctl.sim.simulate import at_rest_state

ARM = ROBOTS_DIR / "2r_mixed.yaml"


def _run(*args: str, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    """The CLI in a child process (a hang or a crash cannot take the test runner down)."""
    return subprocess.run([sys.executable, "-m", "mixedctl.cli", *args], capture_output=True,
                          text=True, timeout=timeout)  # fmt: skip


def _one_line_error(proc: subprocess.CompletedProcess[str], *needles: str) -> None:
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


def _variant(tmp: Path, folder: str, *, stiffness: float, t_final: float = 0.2) -> Path:
    """The paper's 2R with another elbow stiffness, in ``tmp/folder/2r_mixed.yaml``."""
    data = yaml.safe_load(ARM.read_text())
    data["joints"][1]["stiffness"] = stiffness
    data["simulation"]["t_final"] = t_final
    path = tmp / folder / "2r_mixed.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(data))
    return path


# --- wrong numbers, exit 0 ----------------------------------------------------------------


@pytest.mark.long  # rounds of concurrent processes: make test-long
def test_concurrent_same_stem_descriptions_never_swap_numbers(tmp_path: Path) -> None:
    """6 rounds of two concurrent simulates (same stem, stiffness 1000 vs 1001) into one
    folder, each order three times: every run's numbers equal its solo run's, and the folder
    is not poisoned (every round rebuilds both, so the rounds are few)."""
    paths = [_variant(tmp_path, "A", stiffness=1000), _variant(tmp_path, "B", stiffness=1001)]
    solo = []
    for k, path in enumerate(paths):
        proc = _run("simulate", str(path), "--json", "--out", str(tmp_path / f"solo{k}"))
        assert proc.returncode == 0, proc.stderr
        solo.append(json.loads(proc.stdout))
    assert solo[0]["peak_abs_torque"] != solo[1]["peak_abs_torque"]
    shared = tmp_path / "shared"
    cmd = [sys.executable, "-m", "mixedctl.cli", "simulate"]
    wrong = []
    for round_ in range(6):
        procs = [subprocess.Popen([*cmd, str(p), "--json", "--out", str(shared)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                 for p in (paths if round_ % 2 else paths[::-1])]  # fmt: skip
        outs = [p.communicate(timeout=300) for p in procs]
        for proc, (out, err), k in zip(procs, outs, (1, 0) if round_ % 2 == 0 else (0, 1),
                                       strict=True):  # fmt: skip
            assert proc.returncode == 0, err
            got = json.loads(out)
            for key in ("peak_abs_torque", "max_abs_deflection", "abs_error_at"):
                if got[key] != solo[k][key]:
                    wrong.append((round_, k, key))
    assert wrong == []
    for k, path in enumerate(paths):  # afterwards, each description alone is still right
        proc = _run("simulate", str(path), "--json", "--out", str(shared))
        assert json.loads(proc.stdout)["peak_abs_torque"] == solo[k]["peak_abs_torque"]


def test_library_answers_its_own_identity(tmp_path: Path) -> None:
    """Another build copied over the library, manifest hash updated: refused, and codegen
    rebuilds instead of calling it up to date."""
    a, b = _variant(tmp_path, "A", stiffness=1000), _variant(tmp_path, "B", stiffness=1001)
    prep_a, prep_b = prepare(a), prepare(b)
    rep_a = generate_and_build(prep_a, out_root=tmp_path / "ga", stem="2r_mixed")
    rep_b = generate_and_build(prep_b, out_root=tmp_path / "gb", stem="2r_mixed")
    shutil.copyfile(rep_b.library, rep_a.library)
    manifest_path = rep_a.directory / "manifest.json"
    manifest = json.loads(manifest_path.read_text())
    manifest["library_sha256"] = sha256_file(rep_a.library)
    manifest_path.write_text(json.dumps(manifest))
    with pytest.raises(StaleLibraryError, match="identity"):
        CompiledRobot(rep_a.directory, digest=prep_a.desc.digest())
    again = generate_and_build(prep_a, out_root=tmp_path / "ga", stem="2r_mixed")
    assert again.compiled
    robot = CompiledRobot(again.directory, digest=prep_a.desc.digest())
    assert robot.manifest["description_sha256"] == prep_a.desc.digest()


def test_threads_sharing_one_compiled_robot(shipped: Build) -> None:
    prep, robot = shipped("2r_mixed")
    rng = np.random.default_rng(3)
    qs = rng.uniform(-2, 2, (4, 2000, 2))
    serial = [[robot("M_mixed", q)[0] for q in block] for block in qs]
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    starts = [np.concatenate([x0 + 0.01 * k, xi0]) for k in range(4)]

    def rollout(k: int) -> np.ndarray:
        run = simulate_compiled(prep, robot, x0=starts[k][: x0.size], xi0=xi0, step=1e-4,
                                t_final=0.3)  # fmt: skip
        return np.hstack([run.x, run.xi])

    serial_runs = [rollout(k) for k in range(4)]
    results: dict[str, Any] = {}

    def work(k: int) -> None:
        results[f"m{k}"] = [robot("M_mixed", q)[0] for q in qs[k]]
        results[f"r{k}"] = rollout(k)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(4):
        assert all(np.array_equal(a, b) for a, b in zip(results[f"m{k}"], serial[k], strict=True))
        assert np.array_equal(results[f"r{k}"], serial_runs[k])


def test_duplicate_yaml_keys_are_refused(tmp_path: Path) -> None:
    text = ARM.read_text()
    twice = text.replace("    stiffness: 1000", "    stiffness: 1000\n    stiffness: 5")
    assert twice != text
    (tmp_path / "a.yaml").write_text(twice)
    _one_line_error(_run("analyze", str(tmp_path / "a.yaml")), "joints[1].stiffness",
                    "duplicate key")  # fmt: skip
    (tmp_path / "b.yaml").write_text(text + "joints: []\n")
    _one_line_error(_run("analyze", str(tmp_path / "b.yaml")), "joints: duplicate key")


# --- outside the output folder ------------------------------------------------------------


@pytest.mark.parametrize("file_name", ["...yaml", "..yaml", "a\nb.yaml", " x.yaml"])
def test_output_folder_name_from_the_file_is_validated(tmp_path: Path, file_name: str) -> None:
    robot = tmp_path / "in" / file_name
    robot.parent.mkdir()
    shutil.copyfile(ARM, robot)
    (tmp_path / "work").mkdir()
    decoy = tmp_path / "work" / "libarm2r.0123456789ab.so"
    decoy.write_bytes(b"user data")
    before = sorted(os.listdir(tmp_path / "work"))
    gen = tmp_path / "work" / "gen"
    gen.mkdir()
    _one_line_error(_run("codegen", str(robot), "--out", str(gen)), "rename the file")
    assert sorted(os.listdir(tmp_path / "work")) == sorted([*before, "gen"]) and decoy.exists()
    assert os.listdir(gen) == []


# --- crashes and hangs --------------------------------------------------------------------


@pytest.fixture
def built(tmp_path: Path, shipped: Build) -> Path:
    """A fresh copy of the 2R's build in its own folder: each test here tampers with it."""
    target = tmp_path / "2r_mixed"
    # not the hidden files (the lock, another worker's temporaries that may vanish mid-copy)
    shutil.copytree(shipped("2r_mixed")[1].directory, target,
                    ignore=shutil.ignore_patterns(".*"))  # fmt: skip
    return target


@pytest.mark.parametrize(
    ("edit", "outcome"),
    [
        # a function's work sizes: the library's own are used, the call runs
        (lambda m: m["functions"][0]["work"].update(sz_w=1, sz_iw=1), "ran"),
        (lambda m: m["dimensions"].update(NS=1), "refused"),
        (lambda m: m["functions"][0]["outputs"][0].update(shape=[1, 1]), "refused"),
        (lambda m: m["rollout_work"].update(rollout_sz_w=1), "refused"),
    ],
)
def test_edited_manifest_cannot_crash_the_runtime(built: Path, edit: Any, outcome: str) -> None:
    code = (
        "import sys\nfrom pathlib import Path\n"
        "from mixedctl.sim.runtime import CompiledRobot, StaleLibraryError\n"
        "import numpy as np\n"
        "try:\n"
        f"    r = CompiledRobot(Path({str(built)!r}))\n"
        "except StaleLibraryError as e:\n"
        "    print('refused'); sys.exit(0)\n"
        "r('M_mixed', np.zeros(2)); print('ran')\n"
    )
    manifest = json.loads((built / "manifest.json").read_text())
    edit(manifest)
    (built / "manifest.json").write_text(json.dumps(manifest))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stderr  # a segfault would be -11
    assert proc.stdout.strip() == outcome


@pytest.mark.parametrize("target", ["library", "manifest", "library_link_to_dev_zero"])
def test_special_files_never_hang(built: Path, target: str) -> None:
    manifest = json.loads((built / "manifest.json").read_text())
    path = built / ("manifest.json" if target == "manifest" else manifest["library"])
    path.unlink()
    if target == "library_link_to_dev_zero":
        path.symlink_to("/dev/zero")
    else:
        os.mkfifo(path)
    code = (
        "from pathlib import Path\nfrom mixedctl.sim.runtime import CompiledRobot, "
        "StaleLibraryError\n"
        f"try:\n    CompiledRobot(Path({str(built)!r}))\nexcept StaleLibraryError as e:\n"
        "    print(e)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)  # fmt: skip
    assert proc.returncode == 0 and proc.stdout.strip(), proc.stderr


def test_fifo_description_never_hangs(tmp_path: Path) -> None:
    fifo = tmp_path / "robot.yaml"
    os.mkfifo(fifo)
    _one_line_error(_run("analyze", str(fifo), timeout=60), "FIFO")


@pytest.mark.parametrize("digits", [400, 5000])
def test_huge_integers(tmp_path: Path, digits: int) -> None:
    text = ARM.read_text().replace("    stiffness: 1000", "    stiffness: " + "9" * digits)
    (tmp_path / "r.yaml").write_text(text)
    _one_line_error(_run("analyze", str(tmp_path / "r.yaml")), "r.yaml")


@pytest.mark.parametrize("name", ['"arm\\n"', "_arm", "arm_", "arm__2r", "jac", "hess"])
def test_robot_names_casadi_refuses(tmp_path: Path, name: str) -> None:
    text = ARM.read_text().replace("name: arm2r", f"name: {name}")
    (tmp_path / "r.yaml").write_text(text)
    _one_line_error(_run("analyze", str(tmp_path / "r.yaml")), "name")


def test_joint_name_with_trailing_newline(tmp_path: Path) -> None:
    text = ARM.read_text().replace("name: elbow", 'name: "elbow\\n"')
    (tmp_path / "r.yaml").write_text(text)
    _one_line_error(_run("analyze", str(tmp_path / "r.yaml")), "joints[1].name")


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ("      gear_ratio: 1\n", "      gear_ratio: 1e-200\n", "gear_ratio"),
        ("rotor_inertia: 0.5      # J_m2", "rotor_inertia: 1e-320", "rotor_inertia"),
        ("  duration: 10", "  duration: 1e-300", "trajectory.duration"),
    ],
)
def test_values_outside_physical_ranges(tmp_path: Path, old: str, new: str, key: str) -> None:
    text = ARM.read_text()
    assert old in text
    (tmp_path / "r.yaml").write_text(text.replace(old, new))
    _one_line_error(_run("simulate", str(tmp_path / "r.yaml"), "--out", str(tmp_path)), key)


def test_degenerate_inertia_is_refused_up_front(tmp_path: Path) -> None:
    data = yaml.safe_load(ARM.read_text())
    for joint in data["joints"]:
        joint["link"] = {"mass": 1e-6, "com": [0, 0], "inertia": 0}
        joint["motor"]["rotor_mass"] = 0
    (tmp_path / "r.yaml").write_text(yaml.safe_dump(data))
    _one_line_error(_run("simulate", str(tmp_path / "r.yaml"), "--out", str(tmp_path)),
                    "mixed inertia")  # fmt: skip


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--t-final", "1e9"], "steps"),
        (["--t-final", "1e5"], "GiB"),
        (["--step", "1e-300"], "steps"),
        (["--t-final", "1e-9"], "makes no step"),
    ],
)
def test_oversized_or_empty_runs_are_refused(tmp_path: Path, args: list[str], needle: str) -> None:
    _one_line_error(_run("simulate", str(ARM), "--out", str(tmp_path), *args, timeout=120),
                    needle)  # fmt: skip


def test_oversized_verify_is_refused(tmp_path: Path) -> None:
    _one_line_error(_run("verify", str(ARM), "--out", str(tmp_path), "--t-final", "1e5",
                         timeout=120), "GiB")  # fmt: skip


@pytest.mark.parametrize(
    "where", ["missing/out.npz", "folder", "/proc/out.npz", "/proc/self/status"]
)
def test_save_targets(tmp_path: Path, where: str) -> None:
    (tmp_path / "folder").mkdir()
    target = where if where.startswith("/") else str(tmp_path / where)
    proc = _run("simulate", str(ARM), "--out", str(tmp_path), "--t-final", "0.01", "--save",
                target)  # fmt: skip
    _one_line_error(proc, "--save")
    assert not [p for p in tmp_path.rglob("*") if ".tmp" in p.name]


@pytest.mark.parametrize("where", ["file", "/proc/figures"])
def test_plot_targets(tmp_path: Path, where: str) -> None:
    (tmp_path / "file").write_text("x")
    target = where if where.startswith("/") else str(tmp_path / where)
    proc = _run("simulate", str(ARM), "--out", str(tmp_path), "--t-final", "0.01", "--plot",
                target)  # fmt: skip
    _one_line_error(proc, "--plot")


def test_save_onto_a_full_disk_leaves_nothing(tmp_path: Path, monkeypatch: Any) -> None:
    import errno

    def full(*_: Any, **__: Any) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(np, "savez", full)
    code = main(["simulate", str(ARM), "--out", str(tmp_path), "--t-final", "0.01", "--save",
                 str(tmp_path / "run.npz")])  # fmt: skip
    assert code == 2
    assert not list(tmp_path.glob("*.npz")) and not list(tmp_path.glob(".*.tmp*"))


@pytest.mark.parametrize("content", ["[]", "null", "{", '{"robot": 3}'])
def test_malformed_manifest(built: Path, content: str) -> None:
    (built / "manifest.json").write_text(content)
    with pytest.raises(StaleLibraryError, match="manifest"):
        CompiledRobot(built)
    generate_and_build(prepare(ARM), out_root=built.parent, stem="2r_mixed")  # repairs it
    CompiledRobot(built)


def test_directories_where_files_are_expected(tmp_path: Path) -> None:
    prep = prepare(ARM)
    report = generate_and_build(prep, out_root=tmp_path, stem="2r_mixed")
    folder = report.directory
    report.library.unlink()
    report.library.mkdir()  # a directory at the library's path
    proc = _run("codegen", str(ARM), "--out", str(tmp_path))
    _one_line_error(proc, "library")
    report.library.rmdir()
    (folder / "arm2r.c").unlink()
    (folder / "arm2r.c").mkdir()  # a directory at the source's path
    _one_line_error(_run("codegen", str(ARM), "--out", str(tmp_path)), "arm2r.c")
    (folder / "arm2r.c").rmdir()
    (folder / "libarm2r.000000000000.so").mkdir()  # a directory named like an old library
    assert _run("codegen", str(ARM), "--out", str(tmp_path)).returncode == 0


def test_truncated_library(built: Path) -> None:
    manifest = json.loads((built / "manifest.json").read_text())
    library = built / manifest["library"]
    library.write_bytes(library.read_bytes()[:4096])
    manifest["library_sha256"] = sha256_file(library)
    (built / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(StaleLibraryError, match="cannot be loaded"):
        CompiledRobot(built)
    assert generate_and_build(prepare(ARM), out_root=built.parent, stem="2r_mixed").compiled
    CompiledRobot(built)
