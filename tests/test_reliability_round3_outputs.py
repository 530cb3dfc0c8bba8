"""Reliability, third round: outputs, run sizes, the runtime, Ctrl-C, the cluster.

Each test names its fault class and failed on the code before the fix: a write through a
symlink outside the output folder, a truncated file under its final name, a ``MemoryError``
traceback, a NaN time run with finite (wrong) numbers, or a traceback on Ctrl-C.
"""

from __future__ import annotations

import itertools
import json
import os
import resource
import signal
import socket
import subprocess
import sys
import tempfile
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.cli import montecarlo as montecarlo_cmd
from mixedctl.control.prepare import initial_q, prepare
from mixedctl.sim.rollout import compiled_robot
from mixedctl.sim.simulate import at_rest_state

ARM = ROBOTS_DIR / "2r_mixed.yaml"
SCENARIOS = ROBOTS_DIR.parent / "scenarios"
STUDY = SCENARIOS / "montecarlo_2r.yaml"
ENCODERS = SCENARIOS / "1khz_encoders.yaml"


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder holding the 2R's compiled library (built once for the module)."""
    out = tmp_path_factory.mktemp("generated")
    assert main(["codegen", str(ARM), "--out", str(out)]) == 0
    return out


def _cli(*args: str, limits: dict[int, int] | None = None, timeout: float = 600) -> Any:
    """The command in a child process, under resource ``limits`` (``RLIMIT_*: bytes``)."""

    def apply() -> None:
        for which, value in (limits or {}).items():
            resource.setrlimit(which, (value, value))

    return subprocess.run([sys.executable, "-m", "mixedctl", *args], capture_output=True,
                          text=True, timeout=timeout, preexec_fn=apply)  # fmt: skip


def _one_line(proc: Any, *needles: str, code: int = 2) -> str:
    assert proc.returncode == code, (proc.returncode, proc.stderr[-2000:])
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    for needle in needles:
        assert needle in lines[0], lines[0]
    return str(lines[0])


# --- every output file written one way -----------------------------------------------------


@pytest.fixture
def planted_temporaries(monkeypatch: pytest.MonkeyPatch) -> str:
    """Every temporary name (``mkstemp``, ``mkdtemp``) is first tried as ``...planted...``."""
    real = tempfile._get_candidate_names  # type: ignore[attr-defined]

    def names() -> Iterator[str]:
        return itertools.chain(["planted"], real())

    monkeypatch.setattr(tempfile, "_get_candidate_names", names)
    return "planted"


def _plant(folder: Path, names: list[str], victims: Path) -> dict[Path, bytes]:
    """Symlinks at every final name, at its old fixed temporary and at the planted one."""
    victims.mkdir(exist_ok=True)
    planted: dict[Path, bytes] = {}
    for name in names:
        for link in (name, f".{name}.tmp", f".{name}.planted.tmp"):
            victim = victims / f"{link}.victim"
            victim.write_bytes(f"victim of {link}\n".encode())
            (folder / link).symlink_to(victim)
            planted[victim] = victim.read_bytes()
    (folder / ".build-planted").symlink_to(victims)
    return planted


def _untouched(planted: dict[Path, bytes], victims: Path) -> None:
    assert {p: p.read_bytes() for p in planted} == planted
    assert sorted(victims.iterdir()) == sorted(planted)  # nothing new out there either


def test_write_file_never_follows_a_symlink(tmp_path: Path, planted_temporaries: str) -> None:
    from mixedctl.files import write_file

    victims = tmp_path / "elsewhere"
    planted = _plant(tmp_path, ["out.bin"], victims)
    write_file(tmp_path / "out.bin", b"data")
    assert not (tmp_path / "out.bin").is_symlink()
    assert (tmp_path / "out.bin").read_bytes() == b"data"
    _untouched(planted, victims)


def test_write_file_leaves_nothing_on_failure(tmp_path: Path) -> None:
    from mixedctl.files import write_file

    (tmp_path / "keep.bin").write_bytes(b"old")

    def half(handle: Any) -> None:
        handle.write(b"half")
        raise OSError(28, "No space left on device")

    with pytest.raises(OSError, match="No space"):
        write_file(tmp_path / "keep.bin", half)
    with pytest.raises(OSError, match="No space"):
        write_file(tmp_path / "new.bin", half)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.bin"]
    assert (tmp_path / "keep.bin").read_bytes() == b"old"


COMMANDS: dict[str, tuple[list[str], list[str]]] = {
    # command line (OUT: the output folder), the final names it writes there
    "codegen": (["codegen", str(ARM), "--out", "OUT"],
                ["2r_mixed/arm2r.c", "2r_mixed/arm2r.h", "2r_mixed/manifest.json"]),
    "verify": (["verify", str(ARM), "--paths", "compiled", "--t-final", "0.2", "--out", "OUT"],
               ["2r_mixed/arm2r.c", "2r_mixed/arm2r.h", "2r_mixed/manifest.json"]),
    "simulate": (["simulate", str(ARM), "--t-final", "0.3", "--plot", "OUT", "--save",
                  "OUT/run.npz", "--out", "GEN"],
                 ["trajectories.png", "torques.png", "deflections.png", "reference.png",
                  "run.npz"]),
    "scenario": (["simulate", str(ARM), "--scenario", str(ENCODERS), "--t-final", "0.3",
                  "--controller", "exact,pd", "--plot", "OUT", "--out", "GEN"],
                 ["scenario.json", "scenario_error.png", "scenario_torque.png"]),
    "montecarlo": (["montecarlo", str(ARM), "--scenario", str(STUDY), "--samples", "8",
                    "--plot", "OUT", "--out", "GEN"],
                   ["montecarlo.json", "montecarlo_trajectories.npz", "montecarlo_envelope.png",
                    "montecarlo_histograms.png"]),
}  # fmt: skip


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_no_command_writes_through_a_planted_symlink(
    tmp_path: Path, built: Path, planted_temporaries: str, command: str,
    capsys: pytest.CaptureFixture[str],
) -> None:  # fmt: skip
    """Symlinks at every final name, the old fixed temporaries and the next temporary name
    of every command: nothing outside the folder changes, every output is a regular file."""
    out, victims = tmp_path / "out", tmp_path / "elsewhere"
    args, names = COMMANDS[command]
    folders = {str(Path(n).parent) for n in names} - {"."}
    for sub in [out, *(out / f for f in folders)]:
        sub.mkdir(parents=True, exist_ok=True)
    planted: dict[Path, bytes] = {}
    for sub in {(out / n).parent for n in names}:
        own = [Path(n).name for n in names if (out / n).parent == sub]
        planted |= _plant(sub, own, victims)
    argv = [a.replace("OUT", str(out)).replace("GEN", str(built)) for a in args]
    assert main(argv) == 0, capsys.readouterr().err
    for name in names:
        final = out / name
        assert final.is_file() and not final.is_symlink(), name
        assert final.stat().st_size > 100, name
    _untouched(planted, victims)


def test_codegen_refuses_a_symlinked_robot_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``OUT/2r_mixed`` planted as a symlink carried the generated files elsewhere."""
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "2r_mixed").symlink_to(tmp_path / "elsewhere")
    assert main(["codegen", str(ARM), "--out", str(tmp_path / "out")]) == 2
    assert "is a symlink" in capsys.readouterr().err
    assert list((tmp_path / "elsewhere").iterdir()) == []


def test_a_fifo_or_device_at_an_output_name_is_never_replaced(
    tmp_path: Path, built: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A rename over a FIFO (or ``/dev/full`` when run as root) replaced the node with a
    regular file; refused up front for --save, at the write for a figure."""
    fifo = tmp_path / "run.npz"
    os.mkfifo(fifo)
    args = ["simulate", str(ARM), "--t-final", "0.1", "--out", str(built)]
    assert main([*args, "--save", str(fifo)]) == 2
    assert "not a regular file" in capsys.readouterr().err
    plot = tmp_path / "plot"
    plot.mkdir()
    os.mkfifo(plot / "torques.png")
    assert main([*args, "--plot", str(plot)]) == 2
    assert "is a FIFO" in capsys.readouterr().err
    for node in (fifo, plot / "torques.png"):
        assert node.is_fifo()
    assert not [p for p in plot.iterdir() if p.name.endswith(".tmp")]


def test_full_disk_leaves_no_temporary_and_no_truncated_file(tmp_path: Path, built: Path) -> None:
    """A 150 kB file-size limit: the arrays do not fit. One line, exit 2; no ``*.tmp``, and
    no truncated ``.npz`` under its final name (was: both)."""
    limit = {resource.RLIMIT_FSIZE: 150_000}
    plot = tmp_path / "sim"
    plot.mkdir()
    proc = _cli("simulate", str(ARM), "--t-final", "1", "--plot", str(plot), "--save",
                str(plot / "run.npz"), "--out", str(built), limits=limit)  # fmt: skip
    _one_line(proc, "cannot write", "run.npz")
    study = tmp_path / "study"
    proc = _cli("montecarlo", str(ARM), "--scenario", str(STUDY), "--samples", "8", "--plot",
                str(study), "--out", str(built), limits=limit)  # fmt: skip
    _one_line(proc, "cannot write", str(study))
    for folder in (plot, study):
        names = sorted(p.name for p in folder.iterdir())
        assert not [n for n in names if n.endswith(".tmp")], names
        assert not [n for n in names if n.endswith(".npz")], names


@pytest.mark.long  # rounds of concurrent processes: make test-long
def test_concurrent_runs_into_one_plot_folder(tmp_path: Path, built: Path) -> None:
    """Two runs writing the same figures at once (they shared ``.<figure>.tmp``)."""
    plot = tmp_path / "shared"
    cmd = [sys.executable, "-m", "mixedctl", "simulate", str(ARM), "--t-final", "0.2",
           "--plot", str(plot), "--out", str(built)]  # fmt: skip
    for _ in range(3):
        procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True) for _ in range(2)]  # fmt: skip
        for proc in procs:
            _, err = proc.communicate(timeout=300)
            assert proc.returncode == 0, err
    names = sorted(p.name for p in plot.iterdir())
    assert names == ["deflections.png", "reference.png", "torques.png", "trajectories.png"]
    assert all((plot / n).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for n in names)


# --- unbounded runs -------------------------------------------------------------------------


def _scenario(tmp: Path, **over: Any) -> Path:
    data = yaml.safe_load(ENCODERS.read_text())
    data.update(over)
    path = tmp / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


AS_LIMIT = {resource.RLIMIT_AS: 4 << 30}  # an address-space limit (prlimit --as)


@pytest.mark.parametrize(
    ("what", "args"),
    [
        ("t_final 1e9", ["simulate", str(ARM), "--scenario", str(ENCODERS), "--t-final", "1e9"]),
        ("rate 1e7", ["simulate", str(ARM), "--scenario", "S:rate=1e7:t_final=10"]),
        ("substeps 1e4", ["simulate", str(ARM), "--scenario",
                          "S:plant_substeps=10000:t_final=1e5"]),
        ("simulate", ["simulate", str(ARM), "--t-final", "2500"]),
        ("verify", ["verify", str(ARM), "--t-final", "800", "--steps", "1e-4"]),
        ("montecarlo", ["montecarlo", str(ARM), "--scenario", str(STUDY), "--samples",
                        "100000000"]),
    ],
)  # fmt: skip
def test_run_size_budget_covers_every_loop(
    tmp_path: Path, built: Path, what: str, args: list[str]
) -> None:
    """Refused up front with one line (was: MemoryError tracebacks, or a run the budget
    passed dying under an address-space limit it ignored)."""
    argv = []
    for arg in args:
        if arg.startswith("S:"):
            over = dict(kv.split("=") for kv in arg.split(":")[1:])
            arg = str(_scenario(tmp_path, **{k: float(v) if "." in v or "e" in v else int(v)
                                            for k, v in over.items()}))  # fmt: skip
        argv.append(arg)
    proc = _cli(*argv, "--out", str(built), limits=AS_LIMIT, timeout=300)
    _one_line(proc, "GiB" if "1e9" not in what else "more than 2147483646")


# --- the runtime: every numeric argument checked like h ------------------------------------


@pytest.fixture(scope="module")
def robot_and_prep(built: Path) -> tuple[Any, Any]:
    prep = prepare(ARM)
    robot, _ = compiled_robot(prep, out_root=built, stem="2r_mixed")
    return robot, prep


@pytest.mark.parametrize(
    ("change", "message"),
    [({"t0": float("nan")}, "t0"), ({"t0": float("inf")}, "t0"), ({"h": float("nan")}, "h"),
     ({"h": -1e-4}, "h"), ({"n_steps": 2**31}, "n_steps"), ({"n_steps": True}, "n_steps"),
     ({"n_steps": 10.0}, "n_steps"), ({"t0": "0"}, "t0"), ({"bounds": "nan"}, "bounds"),
     ({"X0": "nan"}, "X0"), ({"gains": "inf"}, "gains"), ({"t0": 1e308, "h": 1e308}, r"t0 \+ n")],
)  # fmt: skip
def test_rollout_checks_every_number(
    robot_and_prep: tuple[Any, Any], change: dict[str, Any], message: str
) -> None:
    robot, prep = robot_and_prep
    x0, xi0 = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    X0 = np.concatenate([x0, xi0])
    args: dict[str, Any] = {"table": prep.reference.table(prep.controller.chain_length),
                            "gains": np.ascontiguousarray(prep.gains), "t0": 0.0, "h": 1e-4,
                            "n_steps": 10}  # fmt: skip
    assert robot.rollout(X0, **args).steps == 10
    for key, value in change.items():
        if value in ("nan", "inf"):
            base = X0 if key == "X0" else args["gains"] if key == "gains" else np.ones_like(X0)
            bad = base.copy()
            bad.flat[1] = float(value)
            if key == "X0":
                X0 = bad
            else:
                args[key] = bad
        else:
            args[key] = value
    with pytest.raises(ValueError, match=message):
        robot.rollout(X0, **args)


def test_reference_jet_and_sampled_loop_check_their_numbers(
    robot_and_prep: tuple[Any, Any],
) -> None:
    robot, prep = robot_and_prep
    table = prep.reference.table(prep.controller.chain_length)
    with pytest.raises(ValueError, match="t"):
        robot.reference_jet(table=table, t=float("nan"))
    from mixedctl.sampled.inputs import LoopInputs, plant_parameters, scenario_numbers
    from mixedctl.sampled.scenario import load_scenario
    from mixedctl.sim.sampled import run_compiled

    scenario = load_scenario(ENCODERS, n_joints=2)
    x0, _ = at_rest_state(prep.controller, initial_q(prep.desc, prep.reference))
    xi0 = np.zeros(robot.manifest["sampled"]["kinds"][0]["xi_dim"])
    loop = LoopInputs(kind=0, xi0=xi0, sc=scenario_numbers(scenario, prep.desc), table=table,
                      gains=np.asarray(prep.gains), n_periods=5)  # fmt: skip
    common: dict[str, Any] = {"x0": x0, "seed": 1, "p": plant_parameters(scenario, prep.desc),
                              "source": "t"}  # fmt: skip
    for loop_change, change, message in (
        ({"n_periods": 2**31}, {}, "n_periods"), ({"kind": 99}, {}, "kind"),
        ({}, {"seed": -1}, "seed"), ({}, {"x0": x0 * np.nan}, "x0"),
    ):  # fmt: skip
        with pytest.raises(ValueError, match=message):
            run_compiled(robot, LoopInputs(**(loop.__dict__ | loop_change)), **(common | change))


# --- Ctrl-C ---------------------------------------------------------------------------------

_HOOK = """
import builtins, os, signal, sys
signal.signal(signal.SIGINT, signal.default_int_handler)   # as from a terminal, whatever
signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT])  # the test process passed on
real = builtins.__import__
def hook(name, *args, **kwargs):
    if name == "casadi" and not hasattr(builtins, "_sent"):
        builtins._sent = True
        signal.raise_signal(signal.SIGINT)   # Ctrl-C while the command line loads CasADi
    return real(name, *args, **kwargs)
builtins.__import__ = hook
from mixedctl.__main__ import main
sys.exit(main(["analyze", sys.argv[1]]))
"""


def test_ctrl_c_during_start_up_is_one_line() -> None:
    """The child starts as a command from a terminal does (SIGINT handled, not blocked,
    whatever the test process passes on) and raises SIGINT in its main thread. In two loaded
    suites the child, as first written (``os.kill`` of itself, the disposition inherited),
    ran on and exited 0: a SIGINT ignored or blocked in the parent is inherited by the child
    (shown: a blocked one gives exit 0), and one that lands on a native thread may meet the
    main thread inside CasADi's ``try: ... except: pass``; which it was is not pinned down."""
    proc = subprocess.run([sys.executable, "-c", _HOOK, str(ARM)], capture_output=True,
                          text=True, timeout=120)  # fmt: skip
    _one_line(proc, "mixedctl: interrupted", code=130)


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                    reason="signal handlers need the main thread")  # fmt: skip
def test_second_ctrl_c_keeps_the_study_report(
    built: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A real SIGINT after the first results, a second while the worst samples run again:
    the report of what finished is still printed (exit 130)."""
    real_local, real_rerun = montecarlo_cmd.run_local, montecarlo_cmd.rerun

    def local(*args: Any, on_progress: Callable[[int], None], **kwargs: Any) -> Any:
        def progress(done: int) -> None:
            os.kill(os.getpid(), signal.SIGINT)  # the first Ctrl-C

        return real_local(*args, on_progress=progress, **kwargs)

    def rerun(*args: Any, **kwargs: Any) -> Any:
        os.kill(os.getpid(), signal.SIGINT)  # the second, while the report is made
        return real_rerun(*args, **kwargs)

    monkeypatch.setattr(montecarlo_cmd, "run_local", local)
    monkeypatch.setattr(montecarlo_cmd, "rerun", rerun)
    code = main(["montecarlo", str(ARM), "--scenario", str(STUDY), "--samples", "2000",
                 "--threads", "1", "--json", "--out", str(built)])  # fmt: skip
    captured = capsys.readouterr()
    assert code == 130, captured.err
    data = json.loads(captured.out)
    assert data["complete"] is False and 0 < data["finished"] < 2000
    assert "the report of what finished follows" in captured.err


# --- the cluster's address ------------------------------------------------------------------


@pytest.mark.parametrize(
    "address", ["inproc://1.2.3.4/5/6", "tcp://host", "host:8786", "tcp://h:0", "tcp://h:99999",
                "tcp://a b:8786", "udp://h:1", ""],
)  # fmt: skip
def test_malformed_scheduler_addresses(address: str, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["montecarlo", str(ARM), "--scenario", str(STUDY), "--samples", "4",
                 "--scheduler", address])  # fmt: skip
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and "--scheduler" in lines[0], lines


def test_a_port_that_answers_junk(built: Path) -> None:
    """It made distributed ask for a 3 EiB frame: a ValueError traceback."""
    server = socket.create_server(("127.0.0.1", 0))
    port = server.getsockname()[1]

    def serve() -> None:
        while True:
            try:
                conn, _ = server.accept()
            except OSError:
                return
            try:
                conn.sendall(b"\xff" * 64 + b"HTTP/1.0 200 OK\r\n\r\n" * 20)
            finally:
                conn.close()

    threading.Thread(target=serve, daemon=True).start()
    try:
        address = f"tcp://127.0.0.1:{port}"
        proc = _cli("montecarlo", str(ARM), "--scenario", str(STUDY), "--samples", "4",
                    "--json", "--out", str(built), "--scheduler", address)  # fmt: skip
    finally:
        server.close()
    _one_line(proc, f"tcp://127.0.0.1:{port}", "did not answer as a Dask scheduler", code=3)
    assert json.loads(proc.stdout)["finished"] == 0
