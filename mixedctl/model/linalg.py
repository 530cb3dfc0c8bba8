"""Small symbolic linear algebra for SX graphs, and their operation count."""

from __future__ import annotations

import casadi as ca

__all__ = ["count_operations", "fewest_operations", "ldl_solve"]

_NON_OPS = (ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST)


def count_operations(function: ca.Function) -> int:
    """Scalar operations of an SX Function (instructions other than inputs/outputs/constants)."""
    ids = (function.instruction_id(k) for k in range(function.n_instructions()))
    return sum(1 for op in ids if op not in _NON_OPS)


def fewest_operations(functions: list[ca.Function]) -> ca.Function:
    """The function of fewest operations (the first of equals): exact forms of one map."""
    return min(functions, key=count_operations)


def ldl_solve(a: ca.SX, b: ca.SX) -> ca.SX:
    """Solve ``A x = b`` for symmetric positive definite ``A`` by ``L D L^T`` (no pivoting).

    About ``n^3 / 6`` multiplications for the factorization, against the several times more of
    CasADi's symbolic QR; inertia matrices are well inside the range where LDL^T without
    pivoting is stable.
    """
    n = a.size1()
    low: list[list[ca.SX]] = [[ca.SX(0.0)] * n for _ in range(n)]
    inv_d: list[ca.SX] = []
    diag: list[ca.SX] = []
    for j in range(n):
        d = a[j, j]
        for k in range(j):
            d = d - low[j][k] * low[j][k] * diag[k]
        diag.append(d)
        inv_d.append(1.0 / d)
        for i in range(j + 1, n):
            acc = a[i, j]
            for k in range(j):
                acc = acc - low[i][k] * low[j][k] * diag[k]
            low[i][j] = acc * inv_d[j]
    y: list[ca.SX] = []
    for i in range(n):
        acc = b[i]
        for k in range(i):
            acc = acc - low[i][k] * y[k]
        y.append(acc)
    x: list[ca.SX] = [ca.SX(0.0)] * n
    for i in reversed(range(n)):
        acc = y[i] * inv_d[i]
        for k in range(i + 1, n):
            acc = acc - low[k][i] * x[k]
        x[i] = acc
    return ca.vertcat(*x) if n else ca.SX(0, 1)
