"""The target bench: one generated robot on an emulated board, checked against the host.

``run_bench`` builds the bench program (``program.py``) with the generated C twice, for the
board (``arm-none-eabi-gcc``, bare metal, ``firmware.py``) and for the host (``cc``), with the
same flags where they matter for rounding (``-ffp-contract=off``: no fused multiply-add on
either side, ``-fno-math-errno``: ``sqrtf`` is one instruction), runs both, and compares the
printed bit patterns. A traced run on QEMU counts the instructions of every call of the
reference jet, the controller and the compensator update, and prices them with the Cortex-M4
cycle model. ``float`` builds use the math layer (``-DMIXEDCTL_SINGLE=1``): a double software
routine linked into the program is an error there.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..codegen.build import BuildError
from .boards import Board
from .cycles import disassemble, m4_cycles, symbols
from .firmware import BENCH_IO_H, HOST_IO, LINKER_SCRIPT, STARTUP
from .program import parse_output
from .qemu import run

__all__ = ["CallCost", "TargetRun", "build_pair", "call_costs", "cross_compiler", "run_bench"]

CROSS = "arm-none-eabi-gcc"
STRICT = ("-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror")
ROUNDING = ("-O2", "-ffp-contract=off", "-fno-math-errno")
# the board side only (scheduling moves instructions, never changes a value): gcc's
# scheduling before register allocation lengthens the lifetimes of straight-line code and
# spills them; without it the UR5 mixed float controller on the M4F took 68,286 instructions
# instead of 78,583 and 6.6 KB of stack instead of 7.8 KB (-fsched-pressure: no change)
TARGET_TUNING = ("-fno-schedule-insns",)
# libgcc's double-precision software routines (what a double operation becomes on an FPU
# without double instructions)
_SOFT_DOUBLE = re.compile(r"^__(aeabi_d\w+|\w+df[23]|\w+df\w*|aeabi_[fi]2d|aeabi_[ul]?\w*2d)$")


@dataclass(frozen=True)
class CallCost:
    """What one kind of call cost on the board, over the bench's samples.

    Attributes:
        function: the generated function (``<name>_controller``, ...).
        instructions: executed instructions per call, the largest over the samples.
        cycles: Cortex-M4 cycles per call (the model of ``cycles.py``), the largest; ``None``
            on the M7 (dual issue: its cycles are not modelled).
    """

    function: str
    instructions: int
    cycles: int | None


@dataclass(frozen=True)
class TargetRun:
    """One bench run on one board.

    Attributes:
        board: the board.
        precision: the build's ``casadi_real``.
        outputs: torques [N m] and updated compensator per sample, ``(K, N + NXI)``, as the
            board computed them.
        host_outputs: the same from the host build.
        stack_bytes: the deepest stack of a sample's three calls [bytes].
        flash_bytes: code and constants of the generated C and the library routines it calls
            (the bench's inputs and the reference tables excluded) [bytes].
        costs: per counted function, in the order asked.
        soft_double: double-precision software routines linked into the program.
    """

    board: Board
    precision: str
    outputs: NDArray[np.float64]
    host_outputs: NDArray[np.float64]
    stack_bytes: int
    flash_bytes: int
    costs: tuple[CallCost, ...]
    soft_double: tuple[str, ...]

    @property
    def bit_identical(self) -> bool:
        """The board and the host printed the same bits for every value."""
        return bool(np.array_equal(self.outputs, self.host_outputs))

    @property
    def ulp_difference(self) -> float:
        """The largest difference board - host in units in the last place of the host value.

        In the build's precision (``2^-24`` or ``2^-52`` relative); 0 when bit-identical. In
        double the two C libraries' ``sin`` and ``cos`` (newlib's, glibc's) may round one
        argument differently, and the controller carries that difference on.
        """
        dtype = np.float32 if self.precision == "float" else np.float64
        host = self.host_outputs.astype(dtype)
        ulp = np.spacing(np.abs(host)).astype(np.float64)
        diff = np.abs(self.outputs - self.host_outputs)
        return float(np.max(diff / ulp)) if diff.size else 0.0


def cross_compiler() -> str | None:
    """Why the bench cannot build here, or ``None``."""
    if shutil.which(CROSS) is None:
        return f"{CROSS} is not installed (make cross installs Debian's gcc-arm-none-eabi)"
    return None


def _cc(cmd: list[str], what: str) -> None:
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise BuildError(f"{what}: {(done.stdout + done.stderr).strip()[-2000:]}")


def _flash(map_file: Path, exclude: tuple[str, ...]) -> int:
    """Bytes of code, constants and initialized data linked from all but ``exclude``.

    ``exclude``: the bench's own objects (its inputs, its startup).
    """
    text = map_file.read_text()
    text = text[text.index("Linker script and memory map") :]
    total = 0
    pattern = r"^ (\.(?:text|rodata|data)\S*)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$"
    for m in re.finditer(pattern, text, re.M):
        if not m.group(4).endswith(exclude):
            total += int(m.group(3), 16)
    return total


def call_costs(
    trace: NDArray[np.uint32], elf: Path, calls: tuple[str, ...], *, m4: bool
) -> tuple[CallCost, ...]:
    """Instructions (and M4 cycles) of every call of ``calls`` in the trace."""
    program = disassemble(elf)
    table = symbols(elf)
    out = []
    for call in calls:
        if call not in table:
            raise BuildError(f"{call} is not in the linked bench")
        entry = table[call][0]
        starts = np.flatnonzero(trace == entry)
        if starts.size == 0:
            raise BuildError(f"the trace never entered {call}")
        worst_n, worst_c = 0, 0
        for i in (int(v) for v in starts):
            caller = int(trace[i - 1])
            back = caller + program[caller].size  # the instruction after the call
            j = i + int(np.flatnonzero(trace[i:] == back)[0])
            worst_n = max(worst_n, j - i)
            if m4:
                worst_c = max(worst_c, m4_cycles(trace[i : j + 1], program))
        out.append(CallCost(function=call, instructions=worst_n, cycles=worst_c if m4 else None))
    return tuple(out)


def build_pair(
    units: list[tuple[Path, tuple[str, ...]]],
    board: Board,
    *,
    work: Path,
    flags: tuple[str, ...] = (),
) -> tuple[Path, Path]:
    """Compile a program for ``board`` (bare metal) and for the host, objects in parallel.

    Args:
        units: C files with their own macros (one object each); the startup (board) or the
            host's output (host) is added.
        board: the board.
        work: the build folder (the firmware files are written there).
        flags: flags of every object on both sides (precision, include folders).

    Returns:
        The board's ELF (``bench.elf``, with ``bench.map``) and the host executable.
    """
    files = {
        "startup.c": STARTUP,
        "link.ld": LINKER_SCRIPT,
        "bench_io.h": BENCH_IO_H,
        "host_io.c": HOST_IO,
    }
    for fname, text in files.items():
        (work / fname).write_text(text)
    common = [*STRICT, *ROUNDING, *flags, f"-I{work}", "-ffunction-sections", "-fdata-sections"]
    target = [
        CROSS,
        *common,
        *TARGET_TUNING,
        *board.cflags,
        "-DMIXEDCTL_BENCH_TARGET",
        "-Dcasadi_int=int",
    ]
    jobs: list[tuple[list[str], str]] = []
    objects: dict[str, list[str]] = {"": [], "host_": []}
    for tag, cc, extra in (
        ("", target, work / "startup.c"),
        ("host_", ["cc", *common], work / "host_io.c"),
    ):
        for k, (src, macros) in enumerate([*units, (extra, ())]):
            obj = str(work / f"{tag}{k}_{src.stem}.o")
            objects[tag].append(obj)
            jobs.append(([*cc, *macros, "-c", str(src), "-o", obj], f"compiling {src.name}"))
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        list(pool.map(lambda job: _cc(*job), jobs))
    elf, host = work / "bench.elf", work / "bench_host"
    _cc(
        [
            CROSS,
            *board.cflags,
            "-nostartfiles",
            "-specs=nosys.specs",
            "-T",
            str(work / "link.ld"),
            "-Wl,--gc-sections",
            f"-Wl,-Map={work / 'bench.map'}",
            *objects[""],
            "-lm",
            "-o",
            str(elf),
        ],
        "linking the bench",
    )
    _cc(
        ["cc", "-Wl,--gc-sections", *objects["host_"], "-lm", "-o", str(host)],
        "linking the host bench",
    )
    return elf, host


def run_bench(
    generated: Path,
    name: str,
    program: str,
    board: Board,
    *,
    work: Path,
    precision: str,
    calls: tuple[str, ...],
    n_values: int,
    sources: tuple[Path, ...] = (),
    includes: tuple[Path, ...] = (),
) -> TargetRun:
    """Build and run a bench program with the generated robot in ``generated`` on ``board``.

    Args:
        generated: the folder ``mixedctl codegen`` wrote (``<name>.c``, ``.h``,
            ``_reference.h``).
        name: the robot's symbol prefix.
        program: the C text of ``main`` (``program.controller_program``, or a firmware's own
            loop): it prints ``n_values`` bit patterns and the stack per line.
        board: the emulated board.
        work: an empty folder for the build.
        precision: ``float`` or ``double``.
        calls: the functions whose calls are counted.
        n_values: values per printed line.
        sources: further C files of the program (a firmware's loop).
        includes: further include folders.

    Raises:
        BuildError: a compiler or QEMU is missing or failed, or the two builds disagree in
            shape.
    """
    (work / "bench_main.c").write_text(program)
    # float: the math layer, and no expression promoted to double anywhere in the program
    single = ("-DMIXEDCTL_SINGLE=1", "-Wdouble-promotion") if precision == "float" else ()
    # only the parts the bench calls: the hand-written one (reference jet, compensator
    # update) and the controller's (a large robot's other parts take minutes to compile)
    units: list[tuple[Path, tuple[str, ...]]]
    units = [(generated / f"{name}.c", (f"-DMIXEDCTL_PART={k}",)) for k in (0, 2)]
    units += [(work / "bench_main.c", ()), *((src, ()) for src in sources)]
    elf, host = build_pair(
        units, board, work=work, flags=(*single, f"-I{generated}", *(f"-I{d}" for d in includes))
    )
    done = subprocess.run([str(host)], capture_output=True, text=True)
    if done.returncode != 0:
        raise BuildError(f"the host bench failed (status {done.returncode}): {done.stderr[-300:]}")
    # one run, traced: the trace only observes (the program prints the same values either way)
    traced = run(elf, board, trace=True)
    assert traced.trace is not None
    outputs, stack = parse_output(traced.output, n_values=n_values, precision=precision)
    host_outputs, _ = parse_output(done.stdout, n_values=n_values, precision=precision)
    soft = tuple(sorted(s for s in symbols(elf) if _SOFT_DOUBLE.match(s)))
    return TargetRun(
        board=board,
        precision=precision,
        outputs=outputs,
        host_outputs=host_outputs,
        stack_bytes=int(stack.max()),
        flash_bytes=_flash(work / "bench.map", ("_bench_main.o", "_startup.o")),
        costs=call_costs(traced.trace, elf, calls, m4=board.key == "m4"),
        soft_double=soft,
    )
