"""The description's reference as C data, for embedded loops (``<name>_reference.h``).

The tables are those the rollout reads (``control.bernstein``), printed with 17 significant
digits so that a double build reads back every bit.
"""

from __future__ import annotations

from ..control.bernstein import JetTable
from ..control.trajectory import Reference

__all__ = ["reference_header"]


def _numbers(values: list[float], per_line: int = 4) -> str:
    cells = [f"{v:.17g}" for v in values]
    return ",\n".join(
        "  " + ", ".join(cells[k : k + per_line]) for k in range(0, len(cells), per_line)
    )


def reference_header(name: str, reference: Reference, table: JetTable, source: str) -> str:
    """C99 header with ``<name>_ref_knots`` and ``<name>_ref_table`` (``static const``).

    Include it in the one translation unit that calls ``<name>_reference_jet``.
    """
    p = name.upper()
    guard = f"MIXEDCTL_{p}_REFERENCE_H"
    span = f"t = {table.knots[0]:.17g} .. {table.knots[-1]:.17g} s"
    return f"""/* mixedctl: the reference of {name} from {source} ({reference.kind},
 * {table.n_pieces} piece(s) of degree {table.degree}, {span}).
 * Pass {p}_REF_PIECES, {p}_REF_DEGREE, {name}_ref_knots and {name}_ref_table to
 * {name}_reference_jet or {name}_rollout. */
#ifndef {guard}
#define {guard}
#include "{name}.h"
#define {p}_REF_PIECES {table.n_pieces}
#define {p}_REF_DEGREE {table.degree}
static const casadi_real {name}_ref_knots[{p}_REF_PIECES + 1] = {{
{_numbers([float(v) for v in table.knots])}
}};
static const casadi_real {name}_ref_table[{p}_REF_PIECES * {p}_SUBDIVISIONS *
    {p}_TABLE_ROWS({p}_REF_DEGREE) * {p}_N] = {{
{_numbers([float(v) for v in table.table.ravel()])}
}};
#endif /* {guard} */
"""
