"""One C file in parts that the library build compiles separately, in parallel.

CasADi writes each group of functions with its own symbol prefix (``<name>_<group>_``), so
the groups never clash; in ``<name>.c`` each sits between ``#if !defined(MIXEDCTL_PART) ||
MIXEDCTL_PART == k``. Compiled as a whole (an embedded build, ``cc -c <name>.c``), the file is
what it always was; the library build compiles it once per part with ``-DMIXEDCTL_PART=k``
(and ``-DMIXEDCTL_CHAINS``: the chained bodies, ``c_export``), each part at its own
optimization level, two at a time, and links the objects.

What it buys, measured on the 7-joint all-elastic planar arm (48,632 controller operations):
the whole file at ``-O2`` took 114 s and 658 MB in one gcc process. In parts: the rollout
part, whose closed loop is a chain of small functions (``c_chunks``), 7.4 s and 192 MB at
``-O1`` (12 s at ``-O2``, and no faster to run: both evaluate the closed loop in 0.85-0.94
of the time of CasADi's single function at ``-O2``, same bits); CasADi's large functions,
not on the rollout's path, 2-3.5 s and at most 285 MB each at ``-O0``.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi as ca

from .c_export import chunk_exports
from .c_math import route_math

__all__ = ["CHAIN_OPS", "CHAIN_PART_OPS", "COLD_OPS", "HOT_PART", "Part", "assemble", "casadi_part"]

HOT_PART = 0
# a part of more operations than this is compiled without optimization when it is not on the
# rollout's path (CasADi's exported functions: M_mixed, n, x_dot, controller, closed_loop,
# jet, matched, rk4_step); gcc's -O1/-O2 cost grows faster than linearly in one function
COLD_OPS = 20_000
# in a part of more than COLD_OPS operations, an exported SX function of more operations than
# this gets a chained body (``c_export``): the part then compiles at -O1 in linear time
# instead of at -O0 (smaller parts keep CasADi's bodies at the library's level) ...
CHAIN_OPS = 4_000
# ... unless the part holds more operations than this: gcc takes about 0.1 ms per chained
# operation at -O1, twice CasADi's body at -O0 (the 7-joint arm's sampled part of 183,522
# operations, chained, made its codegen 57 s instead of 40 s). Since the inverse controller
# became calls (``control/inversion.py``) no shipped robot has such a part: the largest is
# the Panda elastic's controller part, 112,450 operations, chained (its codegen 44 s; 48.9 s
# before, with a sampled part of 236,909 operations at -O0)
CHAIN_PART_OPS = 150_000


@dataclass(frozen=True)
class Part:
    """One separately compiled part of ``<name>.c``.

    Attributes:
        index: ``MIXEDCTL_PART`` value (``HOT_PART`` is the rollout).
        label: what it holds.
        ops: scalar operations of its functions (0 for the hand-written rollout part).
        source: its C text.
        chained: every function of it above ``CHAIN_OPS`` operations has a chained body
            (``c_export``), so that the whole part compiles at -O1 in linear time.
        unbuilt: bytes of ``source`` the library's build skips (CasADi's bodies of the
            chained functions, about: before the math layer's rewrite).
    """

    index: int
    label: str
    ops: int
    source: str
    chained: bool = False
    unbuilt: int = 0


def casadi_part(
    index: int, label: str, name: str, functions: list[ca.Function], precision: str, ops: int
) -> Part:
    """CasADi's C for ``functions`` with the symbol prefix ``<name>_<label>_``."""
    options: dict[str, Any] = {"with_header": False, "casadi_real": precision, "verbose": False}
    gen = ca.CodeGenerator(f"{name}_{label}.c", options)
    for f in functions:
        gen.add(f)
    with tempfile.TemporaryDirectory() as tmp:
        gen.generate(tmp + "/")
        source = (Path(tmp) / f"{name}_{label}.c").read_text()
    chained, unbuilt = False, 0
    if COLD_OPS < ops <= CHAIN_PART_OPS:  # a smaller part compiles CasADi's body fast enough
        result = chunk_exports(source, functions, prefix=f"{name}_{label}", min_ops=CHAIN_OPS)
        source, chained, unbuilt = result.source, result.complete, result.casadi_bytes
    # sin, sqrt and literals through the math layer: one source for both precisions
    source = route_math(source, single=precision == "float")
    return Part(index=index, label=label, ops=ops, source=source, chained=chained, unbuilt=unbuilt)


def assemble(parts: list[Part]) -> str:
    """The parts in one file, each behind its ``MIXEDCTL_PART`` guard."""
    chunks = [
        "/* mixedctl: this file is in parts (see MIXEDCTL_PART below); compiled as a whole it\n"
        " * holds every function. A large function may have two bodies: CasADi's, and with\n"
        " * -DMIXEDCTL_CHAINS a chain of small functions that a compiler optimizes in linear\n"
        " * time (same results; CasADi's runs faster on a microcontroller). */\n"
    ]
    for part in parts:
        chunks.append(
            f"\n#if !defined(MIXEDCTL_PART) || MIXEDCTL_PART == {part.index} "
            f"/* {part.label} */\n#undef CASADI_PREFIX\n{part.source}\n#endif /* part "
            f"{part.index} */\n"
        )
    return "".join(chunks)
