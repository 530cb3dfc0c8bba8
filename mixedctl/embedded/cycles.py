"""Instructions of a program, and the Cortex-M4's cycles for a trace of them.

``disassemble`` reads the linked program (``objdump``): address -> (mnemonic, operands,
size). ``m4_cycles`` prices an executed trace with the cycle table of the Cortex-M4 technical
reference manual (ARM DDI 0439, tables 3-1 and 7-1), stated as a model, not an emulation:

* data processing, MUL, compare, IT, most FPU arithmetic (VADD, VSUB, VMUL, VNEG, VABS,
  VCMP, VCVT, VMOV between FPU registers, VMRS): 1 cycle;
* MLA/MLS 2; SDIV/UDIV 12 (the table's 2..12: its upper end); VMLA/VFMA and their negated
  forms 3; VDIV and VSQRT 14; VMOV between a core and an FPU register 2;
* loads and stores (LDR*, STR*, VLDR, VSTR): 2, or 1 when the previous instruction was a
  load or store (the manual's pipelining of neighbouring accesses), a store with an immediate
  offset 1; LDM/STM/PUSH/POP/VLDM/VSTM/VPUSH/VPOP 1 + N (N registers of 32 bits);
* a taken branch (B, BL, BX, BLX, CBZ/CBNZ, POP into PC, TBB/TBH +1) adds a pipeline refill P,
  taken at the manual's upper bound 3; a branch not taken costs 1.

Memory has no wait states (the boards' SSRAM; a flash part's wait states come on top, hidden
by its prefetch for straight-line code). An instruction the table does not hold raises.
"""

from __future__ import annotations

import itertools
import re
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

__all__ = ["Instruction", "disassemble", "m4_cycles", "symbols"]

REFILL = 3  # P: the pipeline refill of a taken branch, at the manual's upper bound
_LINE = re.compile(r"^\s*([0-9a-f]+):\s+([0-9a-f]{4}(?: [0-9a-f]{4})?)\s+(\S+)\s*(.*)$")
_ONE = {
    "add",
    "adds",
    "adc",
    "adcs",
    "sub",
    "subs",
    "sbc",
    "sbcs",
    "rsb",
    "rsbs",
    "mov",
    "movs",
    "movw",
    "movt",
    "mvn",
    "mvns",
    "and",
    "ands",
    "orr",
    "orrs",
    "orn",
    "eor",
    "eors",
    "bic",
    "bics",
    "lsl",
    "lsls",
    "lsr",
    "lsrs",
    "asr",
    "asrs",
    "ror",
    "rors",
    "cmp",
    "cmn",
    "tst",
    "teq",
    "ubfx",
    "sbfx",
    "bfi",
    "bfc",
    "uxtb",
    "uxth",
    "sxtb",
    "sxth",
    "clz",
    "rev",
    "nop",
    "mul",
    "muls",
    "smull",
    "umull",
    "smlal",
    "umlal",
    "adr",
    "addw",
    "subw",
    "neg",
    "negs",
    "vadd",
    "vsub",
    "vmul",
    "vnmul",
    "vneg",
    "vabs",
    "vcmp",
    "vcmpe",
    "vcvt",
    "vcvtr",
    "vmrs",
    "vmsr",
    "dsb",
    "isb",
    "dmb",
    "bkpt",
    "sel",
    "usat",
    "ssat",
    "rrx",
    "mrs",
}
_FIXED = {
    "mla": 2,
    "mls": 2,
    "sdiv": 12,
    "udiv": 12,
    "vmla": 3,
    "vmls": 3,
    "vnmla": 3,
    "vnmls": 3,
    "vfma": 3,
    "vfms": 3,
    "vfnma": 3,
    "vfnms": 3,
    "vdiv": 14,
    "vsqrt": 14,
}
_MULTIPLE = {
    "push",
    "pop",
    "ldm",
    "ldmia",
    "stm",
    "stmia",
    "stmdb",
    "ldmdb",
    "vpush",
    "vpop",
    "vldmia",
    "vstmia",
    "vldmdb",
    "vstmdb",
    "vldm",
    "vstm",
}
_OTHER = {"b", "bx", "bl", "blx", "vmov", "tbb", "tbh", *_MULTIPLE}
_CONDITIONS = (
    "eq",
    "ne",
    "cs",
    "cc",
    "hs",
    "lo",
    "mi",
    "pl",
    "vs",
    "vc",
    "hi",
    "ls",
    "ge",
    "lt",
    "gt",
    "le",
    "al",
)


@dataclass(frozen=True)
class Instruction:
    """One instruction of the program image.

    Attributes:
        mnemonic: without width or type suffix (``vadd``, ``ldr``, ``bne``).
        operands: as objdump prints them.
        size: 2 or 4 [bytes].
    """

    mnemonic: str
    operands: str
    size: int


def disassemble(elf: Path, objdump: str = "arm-none-eabi-objdump") -> dict[int, Instruction]:
    """Address -> instruction, for every instruction of the program's code."""
    text = subprocess.run(
        [objdump, "-d", str(elf)], capture_output=True, text=True, check=True
    ).stdout
    out: dict[int, Instruction] = {}
    for line in text.splitlines():
        m = _LINE.match(line)
        if m is None:
            continue
        raw = m.group(2)
        out[int(m.group(1), 16)] = Instruction(
            mnemonic=m.group(3).split(".")[0],
            operands=m.group(4).split(";")[0].strip(),
            size=4 if " " in raw or int(raw[:2], 16) >> 3 in (0x1D, 0x1E, 0x1F) else 2,
        )
    return out


def symbols(elf: Path, nm: str = "arm-none-eabi-nm") -> dict[str, tuple[int, int]]:
    """Function name -> (address, size [bytes]) of the linked program (Thumb bit cleared)."""
    text = subprocess.run([nm, "-S", str(elf)], capture_output=True, text=True, check=True).stdout
    out: dict[str, tuple[int, int]] = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[2] in "tTwW":
            out[parts[3]] = (int(parts[0], 16) & ~1, int(parts[1], 16))
    return out


def _base(mnemonic: str) -> str:
    """The mnemonic without a condition code (``bne`` -> ``b``, ``addne`` -> ``add``)."""
    if mnemonic in _ONE or mnemonic in _FIXED:
        return mnemonic
    for c in _CONDITIONS:
        if mnemonic.endswith(c) and len(mnemonic) > len(c):
            stem = mnemonic[: -len(c)]
            if stem in _ONE or stem in _FIXED or stem in _OTHER or _memory(stem):
                return stem
    return mnemonic


def _memory(m: str) -> bool:
    return bool(re.fullmatch(r"(ldr|str)(b|h|sb|sh|d|ex|exb|exh)?|v(ldr|str)", m))


def _registers(operands: str) -> int:
    """32-bit registers in a register list ``{r4, r5, lr}``, ``{d8-d15}``, ``{s0-s3}``."""
    inside = operands[operands.index("{") + 1 : operands.index("}")]
    n = 0
    for item in (s.strip() for s in inside.split(",")):
        lo, _, hi = item.partition("-")
        width = 2 if lo.startswith("d") else 1
        n += width * ((int(hi[1:]) - int(lo[1:]) + 1) if hi else 1)
    return n


def _cost(ins: Instruction, nxt: int, addr: int, previous_memory: bool) -> tuple[int, bool]:
    """Cycles of one executed instruction, and whether it was a load or store.

    ``nxt``: the next address executed (a branch was taken when it is not the next one).
    """
    m = _base(ins.mnemonic)
    taken = nxt != addr + ins.size
    if m in ("b", "bl", "bx", "blx", "cbz", "cbnz"):
        return (1 + REFILL if taken else 1), False
    if m in ("tbb", "tbh"):
        return 2 + REFILL, False
    if m in _MULTIPLE:
        pc = m in ("pop", "ldm", "ldmia") and "pc" in ins.operands
        return 1 + _registers(ins.operands) + (REFILL if pc else 0), True
    if _memory(m):
        if m.startswith(("str", "vstr")) and "#" in ins.operands and "]!" not in ins.operands:
            return 1, True
        width = 2 if m in ("ldrd", "strd") or re.match(r"d\d", ins.operands) else 1
        return (1 if previous_memory else 2) + width - 1, True
    if m == "vmov":
        core = sum(1 for r in re.findall(r"\b(r\d+|lr|ip|sp|fp|sl)\b", ins.operands))
        return (2 if core else 1), False
    if m in _FIXED:
        return _FIXED[m], False
    if m in _ONE or re.fullmatch(r"it[te]{0,3}", m):
        return 1, False
    raise ValueError(f"no Cortex-M4 cycle count for {ins.mnemonic} {ins.operands}")


def m4_cycles(trace: NDArray[np.uint32], program: dict[int, Instruction]) -> int:
    """Cycles of an executed trace but its last entry.

    The last entry only says where the one before it went (taken or not).
    """
    total, memory = 0, False
    pcs = [int(v) for v in trace]
    for addr, nxt in itertools.pairwise(pcs):
        cycles, memory = _cost(program[addr], nxt, addr, memory)
        total += cycles
    return total
