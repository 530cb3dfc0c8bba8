"""CasADi's exported functions of large robots with bodies that a compiler optimizes in seconds.

CasADi writes an SX function as one C function whose locals are its work registers: tens of
thousands of them on a large robot, and gcc's optimizer is superlinear in that (the UR5 mixed
controller's part: 1.7 s at ``-O0``, 16 s at ``-O1``, 19 s at ``-O2``). So those parts were
compiled at ``-O0``, and a caller of the exported function (``casadi.external``, ctypes, the
sampled loop's controllers) ran unoptimized code, 3-4x slower than it could.

Here the body of such a function becomes a call into the same function emitted as a chain of
small C functions (``c_chunks``: CasADi's operations one for one, in its order, so the values
are bit for bit those of CasADi's body; tested), which gcc compiles at ``-O1`` in linear time
(UR5 controller: 3.7 s). Everything else CasADi wrote stays: the entry point, its sparsity,
work and memory functions, and the MX functions that call it. The chain's scratch is a local
array: CasADi's generated SX functions report no work array (their registers are locals, one
stack slot each at -O0) and their callers pass none, so the stack is what CasADi's body used.
Its slots are reused, so it is at most CasADi's register count (else the body stays CasADi's).

Both bodies stay in the file, chosen by ``MIXEDCTL_CHAINS`` (``CHAINS_MACRO``): the host
library's build defines it; a build of the file as it is (an embedded controller) gets
CasADi's bodies, which are what a small core runs best once a cross compiler has had its
minutes with them. Measured on QEMU's boards (``benchmarks/target.py``), the UR5 mixed
controller's chain takes 24,274 instructions and 3,688 B of stack on the Cortex-M4F (float)
against 22,755 and 2,872 for CasADi's body, and 25,076 / 8,240 B against 24,078 / 5,776 B on
the M7 (double): the chain's calls pass their values through memory. Same bits either way.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from ..control.layout import count_operations
from .c_chunks import emit_chunked

__all__ = ["CHAINS_MACRO", "ChainedSource", "chunk_exports"]

# defined by the host library's build: the chained bodies instead of CasADi's
CHAINS_MACRO = "MIXEDCTL_CHAINS"


def _dense(f: ca.Function) -> bool:
    """Every input and output dense (the chain reads and writes dense arrays)."""
    return all(f.sparsity_in(i).is_dense() for i in range(f.n_in())) and all(
        f.sparsity_out(i).is_dense() for i in range(f.n_out())
    )


def _wrapper_body(f: ca.Function, chain: str, scratch: int) -> str:
    """The new body of CasADi's ``casadi_fK`` for ``f``: the chain on the API's arrays.

    A null input reads as zeros and a null output is written to a sink, as CasADi's own body
    treats them.
    """
    n_in, n_out = f.n_in(), f.n_out()
    zeros = max([f.nnz_in(i) for i in range(n_in)] + [1])
    sink = max([f.nnz_out(i) for i in range(n_out)] + [1])
    args = [f"arg[{i}] ? arg[{i}] : zero" for i in range(n_in)]
    args += [f"res[{i}] ? res[{i}] : sink" for i in range(n_out)]
    lines = [
        f"  static const casadi_real zero[{zeros}] = {{0}};",
        f"  casadi_real sink[{sink}], scratch[{scratch}];",
        "  (void)iw; (void)w; (void)mem;",
        f"  {chain}({', '.join(args)}, scratch);",
        "  return 0;",
    ]
    return "\n".join(lines)


@dataclass(frozen=True)
class ChainedSource:
    """CasADi's C with chained bodies.

    Attributes:
        source: the C text (both bodies of each function in ``done``, see ``CHAINS_MACRO``).
        done: the functions whose bodies are chains when ``CHAINS_MACRO`` is defined.
        complete: at least one SX function is above the threshold, and every one is chained
            (its part may then be compiled at -O1).
        casadi_bytes: the length of CasADi's bodies kept behind ``#else`` (which the
            library's build does not compile).
    """

    source: str
    done: tuple[str, ...]
    complete: bool
    casadi_bytes: int = 0


def chunk_exports(
    source: str, functions: list[ca.Function], *, prefix: str, min_ops: int
) -> ChainedSource:
    """CasADi's C of ``functions`` with the bodies of the large SX ones replaced by chains.

    Args:
        source: CasADi's generated C for ``functions`` (one code generator).
        functions: the functions it holds.
        prefix: C name prefix of the chains (``<name>_<label>``).
        min_ops: an SX function of more operations than this is chained.
    """
    done = []
    chains = []
    casadi_bytes = 0
    large = [
        (k, f)
        for k, f in enumerate(functions)
        if f.is_a("SXFunction") and count_operations(f) > min_ops
    ]
    for k, f in large:
        if not _dense(f):
            continue
        chain = emit_chunked(f, f"{prefix}_x{k}")
        if chain.scratch > f.sz_w():
            continue  # more stack than CasADi's own body
        marker = f"/* {f.name()}:("
        start = source.find(marker)
        if start < 0 or source.find(marker, start + 1) >= 0:
            raise ValueError(f"CasADi's C for {f.name()}: its function not found once")
        header_end = source.index("{\n", start) + 2
        if not source[source.index("\n", start) + 1 : header_end].startswith("static int "):
            raise ValueError(f"CasADi's C for {f.name()}: unexpected layout")
        body_end = source.index("\n}\n", header_end)
        casadi_bytes += body_end - header_end
        source = (
            f"{source[:header_end]}#ifdef {CHAINS_MACRO}\n"
            + _wrapper_body(f, f"{prefix}_x{k}", chain.scratch)
            + f"\n#else\n{source[header_end:body_end]}\n#endif"
            + source[body_end:]
        )
        chains.append(chain.source)
        done.append(f.name())
    complete = bool(large) and len(done) == len(large)
    if not chains:
        return ChainedSource(source=source, done=(), complete=complete)
    # the chains before the first of CasADi's functions (after its includes, types, helpers)
    insert_at = min(
        source.index(f"/* {f.name()}:(") for f in functions if f"/* {f.name()}:(" in source
    )
    chained = "\n".join(chains)
    text = f"{source[:insert_at]}#ifdef {CHAINS_MACRO}\n{chained}\n#endif\n{source[insert_at:]}"
    return ChainedSource(
        source=text, done=tuple(done), complete=complete, casadi_bytes=casadi_bytes
    )
