"""Truncated Taylor arithmetic on CasADi SX graphs ("jets"), computed order by order.

A jet of a signal ``x(t)`` at ``t`` is the list of normalized Taylor coefficients
``x_k = x^[k](t) / k!``. ``TaylorGraph`` turns the algorithm of an SX ``Function`` into
single-assignment form and propagates jets of its inputs to jets of its outputs with the
standard recurrences (Cauchy products, ``sin``/``cos`` pairs, quotients). Coefficient ``k``
of every node depends only on coefficients ``<= k`` of the inputs, so the propagation can
advance one order at a time while later input coefficients are still being solved for. The
cost grows like ``k`` per product and order, instead of the ~2.8x per order of nested
differentiation of an explicit expression.

An order can be advanced *open* in one input: that input's new coefficient is taken as zero
(the outputs are then the "rest" of an implicit equation), and :meth:`TaylorGraph.close`
supplies it once it has been solved for. The order-``k`` coefficient of every node is affine
in the order-``k`` coefficient of an input, with the slope of the order-0 derivative, so
closing adds ``slope * value`` along the nodes that depend on that input (forward-mode
tangents at the jet's base point) instead of propagating the order again.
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
        self._open: int | None = None  # the input left open at the current order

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

    @property
    def is_open(self) -> bool:
        """Whether the current order waits for :meth:`close`."""
        return self._open is not None

    def advance(
        self, input_coeffs: Sequence[ca.SX], *, open_input: int | None = None
    ) -> list[ca.SX]:
        """Compute the next order of every node.

        Args:
            input_coeffs: for each input of the Function, an SX column holding that input's
                Taylor coefficient of order ``self.order + 1`` (the open input's is not read:
                it is taken as zero until :meth:`close`).
            open_input: the index of an input whose new coefficient is not known yet.

        Returns:
            For each output, its coefficient of the new order (SX, the output's shape); with
            ``open_input``, the coefficient at a zero coefficient of that input.

        Raises:
            ValueError: when the previous order is still open, or when order 0 is opened in
                an input the graph is not affine in (the correction would not be exact).
        """
        if self._open is not None:
            raise ValueError("close the open order before advancing")
        k = self._order + 1
        if len(input_coeffs) != self.function.n_in():
            raise ValueError("one coefficient per Function input is needed")
        cols = [ca.vec(ca.SX(c)) for c in input_coeffs]
        if open_input is not None:
            if k == 0:
                self._check_affine(open_input)
            cols[open_input] = ca.SX.zeros(self.function.nnz_in(open_input))
        for idx, (op, args, const) in enumerate(self._nodes):
            c = self._coeffs[idx]
            if op == ca.OP_INPUT:
                c.append(cols[args[0]][args[1]])
            elif op == ca.OP_CONST:
                c.append(ca.SX(const) if k == 0 else ca.SX(0.0))
            else:
                c.append(self._rule(idx, op, args, k))
        self._order = k
        self._open = open_input
        return self._output_coeffs(k)

    def close(self, value: ca.SX) -> list[ca.SX]:
        """Supply the open input's coefficient of the current order.

        Every node that depends on the open input gets ``slope * value`` added to its
        current coefficient, the slope being its derivative at the base point (order 0).

        Args:
            value: the open input's coefficient of order ``self.order`` (its shape).

        Returns:
            For each output, its corrected coefficient of the current order.
        """
        if self._open is None:
            raise ValueError("no order is open")
        k, inp = self._order, self._open
        col = ca.vec(ca.SX(value))
        delta: list[_Coeff | None] = [None] * len(self._nodes)
        for idx, (op, args, _) in enumerate(self._nodes):
            if op == ca.OP_INPUT:
                d = col[args[1]] if args[0] == inp else None
            elif op == ca.OP_CONST:
                d = None
            else:
                d = self._slope(idx, op, args, delta)
            if d is not None:
                delta[idx] = d
                self._coeffs[idx][k] = self._coeffs[idx][k] + d
        for arg, (s, c) in self._trig.items():
            d = delta[arg]
            if d is not None and len(s) > k:  # d sin = cos du, d cos = -sin du (k >= 1)
                s[k], c[k] = s[k] + c[0] * d, c[k] - s[0] * d
        self._open = None
        return self._output_coeffs(k)

    def _slope(
        self, idx: int, op: int, args: tuple[int, ...], delta: list[_Coeff | None]
    ) -> _Coeff | None:
        """Node ``idx``'s change with the open input (``None``: it does not depend on it)."""
        ds = [delta[a] for a in args]
        if all(d is None for d in ds):
            return None
        zero = ca.SX(0.0)
        da = ds[0] if ds[0] is not None else zero
        db = ds[1] if len(ds) > 1 and ds[1] is not None else zero
        a0 = self._coeffs[args[0]][0]
        if op == ca.OP_ASSIGN:
            return da
        if op == ca.OP_NEG:
            return -da
        if op == ca.OP_TWICE:
            return 2 * da
        if op == ca.OP_ADD:
            return da + db
        if op == ca.OP_SUB:
            return da - db
        if op == ca.OP_MUL:
            return a0 * db + da * self._coeffs[args[1]][0]
        if op == ca.OP_SQ:
            return 2 * a0 * da
        c0 = self._coeffs[idx][0]
        if op == ca.OP_DIV:
            return (da - c0 * db) / self._coeffs[args[1]][0]
        if op == ca.OP_INV:
            return -c0 * da / a0
        if op == ca.OP_SQRT:
            return da / (2 * c0)
        s, c = self._trig[args[0]]
        return c[0] * da if op == ca.OP_SIN else -s[0] * da

    def _check_affine(self, inp: int) -> None:
        """Refuse to open order 0 in an input the outputs are not affine in."""
        dep = [False] * len(self._nodes)
        for idx, (op, args, _) in enumerate(self._nodes):
            if op == ca.OP_INPUT:
                dep[idx] = args[0] == inp
                continue
            if op == ca.OP_CONST:
                continue
            hits = [dep[a] for a in args]
            if not any(hits):
                continue
            dep[idx] = True
            linear = op in (ca.OP_ASSIGN, ca.OP_NEG, ca.OP_TWICE, ca.OP_ADD, ca.OP_SUB)
            if op == ca.OP_MUL:
                linear = hits.count(True) == 1
            elif op == ca.OP_DIV:
                linear = not hits[1]
            if not linear:
                raise ValueError(
                    f"{self.function.name()} is not affine in input {inp}: order 0 cannot be open"
                )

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
