"""Running a program on QEMU's boards, and the instructions it executed.

``run`` starts ``qemu-system-arm`` with semihosting and returns what the program printed. With
``trace=True`` QEMU translates one instruction per block and logs every block it executes
(``-d exec,nochain``): the log is the program's exact instruction trace, one program counter
per line, from which ``instruction_trace`` reads the addresses.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..codegen.build import BuildError
from .boards import Board

__all__ = ["QemuRun", "qemu_available", "run"]

QEMU = "qemu-system-arm"
_PC = re.compile(rb"^Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/", re.M)


@dataclass(frozen=True)
class QemuRun:
    """One run on a board.

    Attributes:
        output: what the program printed through semihosting.
        trace: the executed program counters in order (``None`` without ``trace``).
    """

    output: str
    trace: NDArray[np.uint32] | None


def qemu_available() -> str | None:
    """Why QEMU cannot run here, or ``None`` when it can."""
    if shutil.which(QEMU) is None:
        return f"{QEMU} is not installed (make cross installs Debian's qemu-system-arm)"
    return None


def _one_instruction_per_block() -> list[str]:
    """QEMU's flag for one instruction per translation block (renamed in QEMU 8.1)."""
    text = subprocess.run([QEMU, "--version"], capture_output=True, text=True, check=True).stdout
    major, minor = (int(v) for v in re.findall(r"version (\d+)\.(\d+)", text)[0])
    return ["-singlestep"] if (major, minor) < (8, 1) else ["-accel", "tcg,one-insn-per-tb=on"]


def run(elf: Path, board: Board, *, trace: bool = False, timeout_s: float = 300.0) -> QemuRun:
    """Run ``elf`` on ``board`` until it exits through semihosting.

    Raises:
        BuildError: QEMU is missing, the program failed (non-zero status) or did not finish.
    """
    why = qemu_available()
    if why is not None:
        raise BuildError(why)
    log, out = elf.with_suffix(".trace"), elf.with_suffix(".out")
    out.unlink(missing_ok=True)
    # the program's semihosting output to a file (QEMU's console mixes it into stderr)
    cmd = [
        QEMU,
        "-M",
        board.machine,
        "-nographic",
        "-monitor",
        "none",
        "-serial",
        "none",
        "-chardev",
        f"file,id=bench,path={out}",
        "-semihosting-config",
        "enable=on,target=native,chardev=bench",
        "-kernel",
        str(elf),
    ]
    if trace:
        cmd += [*_one_instruction_per_block(), "-d", "exec,nochain", "-D", str(log)]
    try:
        done = subprocess.run(
            cmd, capture_output=True, text=True, timeout=timeout_s, stdin=subprocess.DEVNULL
        )
    except subprocess.TimeoutExpired as exc:
        raise BuildError(f"{elf.name} did not finish on {board.machine} in {timeout_s} s") from exc
    if done.returncode != 0:
        raise BuildError(
            f"{elf.name} failed on {board.machine} (status {done.returncode}): "
            f"{(done.stdout + done.stderr).strip()[-300:]}"
        )
    pcs = None
    if trace:
        pcs = np.array([int(m, 16) for m in _PC.findall(log.read_bytes())], dtype=np.uint32)
        log.unlink()
    return QemuRun(output=out.read_text() if out.exists() else "", trace=pcs)
