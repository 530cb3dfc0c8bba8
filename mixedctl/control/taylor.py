"""Truncated Taylor arithmetic on CasADi SX graphs ("jets"), computed order by order.

A jet of a signal ``x(t)`` at ``t`` is the list of normalized Taylor coefficients
``x_k = x^[k](t) / k!``. ``TaylorGraph`` turns the algorithm of an SX ``Function`` into
single-assignment form and propagates jets of its inputs to jets of its outputs with the
standard recurrences (Cauchy products, ``sin``/``cos`` pairs, quotients). Coefficient ``k``
of every node depends only on coefficients ``<= k`` of the inputs, so the propagation can
advance one order at a time while later input coefficients are still being solved for. The
cost grows like ``k`` per product and order, instead of the ~2.8x per order of nested
differentiation of an explicit expression.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

__all__ = ["TaylorGraph"]

_Coeff = ca.SX


class TaylorGraph:
    """Order-by-order jet propagation through an SX Function with vector inputs.

    Args:
        function: an SX ``Function`` (no calls); inputs and outputs dense.

    Raises:
        NotImplementedError: when the graph holds an operation without a Taylor rule.
    """

    def __init__(self, function: ca.Function) -> None:
        if not function.is_a("SXFunction"):
            raise TypeError("TaylorGraph needs an SX Function")
        self.function = function
        self._nodes: list[tuple[int, tuple[int, ...], float]] = []
        self._outputs: list[list[int]] = [
            [-1] * function.nnz_out(k) for k in range(function.n_out())
        ]
        self._inputs: list[tuple[int, int]] = []  # node -> (input index, nonzero index)
        self._build()
        self._coeffs: list[list[_Coeff]] = [[] for _ in self._nodes]
        self._trig: dict[int, tuple[list[_Coeff], list[_Coeff]]] = {}
        self._order = -1

    def _build(self) -> None:
        f = self.function
        work: dict[int, int] = {}
        for k in range(f.n_instructions()):
            op = f.instruction_id(k)
            ins = f.instruction_input(k)
            outs = f.instruction_output(k)
            if op == ca.OP_OUTPUT:
                self._outputs[outs[0]][outs[1]] = work[ins[0]]
                continue
            if op == ca.OP_INPUT:
                self._inputs.append((len(self._nodes), 0))
                self._nodes.append((op, (ins[0], ins[1]), 0.0))
            elif op == ca.OP_CONST:
                self._nodes.append((op, (), float(f.instruction_constant(k))))
            else:
                if op not in _RULES:
                    raise NotImplementedError(f"no Taylor rule for CasADi operation {op}")
                arity = _RULES[op]
                self._nodes.append((op, tuple(work[i] for i in ins[:arity]), 0.0))
            work[outs[0]] = len(self._nodes) - 1
        for out in self._outputs:
            for m, node in enumerate(out):
                if node < 0:  # structurally zero output entry
                    self._nodes.append((ca.OP_CONST, (), 0.0))
                    out[m] = len(self._nodes) - 1

    @property
    def order(self) -> int:
        """Highest coefficient order computed so far (-1 before the first ``advance``)."""
        return self._order

    def advance(self, input_coeffs: Sequence[ca.SX]) -> list[ca.SX]:
        """Compute the next order of every node.

        Args:
            input_coeffs: for each input of the Function, an SX column holding that input's
                Taylor coefficient of order ``self.order + 1``.

        Returns:
            For each output, its coefficient of the new order (SX, the output's shape).
        """
        k = self._order + 1
        if len(input_coeffs) != self.function.n_in():
            raise ValueError("one coefficient per Function input is needed")
        cols = [ca.vec(ca.SX(c)) for c in input_coeffs]
        for idx, (op, args, const) in enumerate(self._nodes):
            c = self._coeffs[idx]
            if op == ca.OP_INPUT:
                c.append(cols[args[0]][args[1]])
            elif op == ca.OP_CONST:
                c.append(ca.SX(const) if k == 0 else ca.SX(0.0))
            else:
                c.append(self._rule(idx, op, args, k))
        self._order = k
        return self._output_coeffs(k)

    def _output_coeffs(self, k: int) -> list[ca.SX]:
        f = self.function
        result = []
        for o, nodes in enumerate(self._outputs):
            values = ca.vertcat(*[self._coeffs[n][k] for n in nodes]) if nodes else ca.SX(0, 1)
            sp = f.sparsity_out(o)
            result.append(ca.SX(sp, values) if sp.nnz() else ca.SX(sp.size1(), sp.size2()))
        return [ca.densify(r) for r in result]

    def _rule(self, idx: int, op: int, args: tuple[int, ...], k: int) -> _Coeff:
        a = self._coeffs[args[0]]
        if op == ca.OP_ASSIGN:
            return a[k]
        if op == ca.OP_NEG:
            return -a[k]
        if op == ca.OP_TWICE:
            return 2 * a[k]
        if op in (ca.OP_ADD, ca.OP_SUB):
            b = self._coeffs[args[1]]
            return a[k] + b[k] if op == ca.OP_ADD else a[k] - b[k]
        if op == ca.OP_MUL:
            b = self._coeffs[args[1]]
            return _dot(a[: k + 1], b[k::-1])
        if op == ca.OP_SQ:
            h = (k + 1) // 2
            half = _dot(a[:h], a[k : k - h : -1])
            middle = a[k // 2] * a[k // 2] if k % 2 == 0 else ca.SX(0.0)
            return 2 * half + middle
        if op in (ca.OP_DIV, ca.OP_INV):
            # c = a / b  <=>  c b = a ;  c_k = (a_k - sum_{j>=1} b_j c_{k-j}) / b_0
            num, den = (a, self._coeffs[args[1]]) if op == ca.OP_DIV else (None, a)
            c = self._coeffs[idx]
            top = (num[k] if num is not None else ca.SX(1.0 if k == 0 else 0.0)) - _dot(
                den[1 : k + 1], c[k - 1 :: -1] if k else []
            )
            return top / den[0]
        if op == ca.OP_SQRT:
            c = self._coeffs[idx]
            if k == 0:
                return ca.sqrt(a[0])
            return (a[k] - _dot(c[1:k], c[k - 1 : 0 : -1])) / (2 * c[0])
        if op in (ca.OP_SIN, ca.OP_COS):
            s, co = self._trig_pair(args[0], k)
            return s if op == ca.OP_SIN else co
        raise NotImplementedError(f"no Taylor rule for CasADi operation {op}")  # pragma: no cover

    def _trig_pair(self, arg: int, k: int) -> tuple[_Coeff, _Coeff]:
        """Shared jets of ``sin(u)`` and ``cos(u)`` for node ``u``."""
        s, c = self._trig.setdefault(arg, ([], []))
        u = self._coeffs[arg]
        while len(s) <= k:
            m = len(s)
            if m == 0:
                s.append(ca.sin(u[0]))
                c.append(ca.cos(u[0]))
            else:
                ju = [j * u[j] for j in range(1, m + 1)]
                s.append(_dot(ju, c[m - 1 :: -1]) * (1.0 / m))
                c.append(-_dot(ju, s[m - 1 :: -1]) * (1.0 / m))
        return s[k], c[k]


def _dot(x: Sequence[_Coeff], y: Sequence[_Coeff]) -> _Coeff:
    """``sum_i x_i y_i``, added left to right from 0 (CasADi's ``dot``).

    The graph of a Python loop of products and sums, built in one call instead of
    ``2 len(x)``.
    """
    if not x:
        return ca.SX(0.0)
    return ca.dot(ca.vertcat(*x), ca.vertcat(*y))


_RULES: dict[int, int] = {
    ca.OP_ASSIGN: 1,
    ca.OP_NEG: 1,
    ca.OP_TWICE: 1,
    ca.OP_ADD: 2,
    ca.OP_SUB: 2,
    ca.OP_MUL: 2,
    ca.OP_SQ: 1,
    ca.OP_DIV: 2,
    ca.OP_INV: 1,
    ca.OP_SQRT: 1,
    ca.OP_SIN: 1,
    ca.OP_COS: 1,
}
