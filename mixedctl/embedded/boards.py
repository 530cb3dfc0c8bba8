"""The emulated boards: QEMU's MPS2 FPGA images with a Cortex-M4F and a Cortex-M7.

Both boards map 4 MiB of SSRAM at 0x0 (code, read-only data) and 4 MiB at 0x20000000 (data,
stack); QEMU executes the program instruction by instruction, so an instruction count is
exact and repeatable. Cycles are not emulated: the M4 figure comes from the technical
reference manual's cycle table (``cycles.py``), the M7's (dual issue) is stated per
instruction.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["BOARDS", "Board"]


@dataclass(frozen=True)
class Board:
    """One emulated board and how code is built for it.

    Attributes:
        key: short name (``m4``, ``m7``).
        machine: QEMU's ``-M`` value.
        core: the core, as a datasheet names it.
        cflags: the cross compiler's core and FPU flags.
        precision: ``float`` or ``double``: what its FPU executes.
        clock_hz: the clock a control period is budgeted at [Hz] (a typical part with this
            core: STM32F4 at 168 MHz, STM32H7 at 480 MHz).
        single_fpu: the FPU has no double-precision instructions (a double operation is a
            software routine there).
    """

    key: str
    machine: str
    core: str
    cflags: tuple[str, ...]
    precision: str
    clock_hz: float
    single_fpu: bool


BOARDS = {
    "m4": Board(
        key="m4",
        machine="mps2-an386",
        core="Cortex-M4F",
        cflags=("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"),
        precision="float",
        clock_hz=168e6,
        single_fpu=True,
    ),
    "m7": Board(
        key="m7",
        machine="mps2-an500",
        core="Cortex-M7",
        cflags=("-mcpu=cortex-m7", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv5-d16"),
        precision="double",
        clock_hz=480e6,
        single_fpu=False,
    ),
}
