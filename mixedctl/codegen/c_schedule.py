"""Latency-aware rewriting of one SX Function into SSA instructions for straight-line C.

The rollout runs four closed-loop evaluations per RK4 step, one after the other: its speed is
set by the longest dependency chain of the closed-loop graph (from the stage's velocities to
its accelerations), not by the number of operations. CasADi's SX algorithm keeps the order in
which the expressions were built, so that chain is full of multiplications by constants
(``0.25 * (a + b)``, ``5 * x``, ``x + x``), of sums whose latest term is added first, and of
divisions by values that were known long before the dividend. This pass rebuilds the graph:

- Sums are kept as linear combinations of "atoms" (products, quotients, function values,
  inputs) with constant coefficients, and constant factors are carried along symbolically, so
  ``5 * (0.25 * x) * y`` costs one multiplication and ``x + x`` none.
- A sum is materialized as a tree that adds its terms in the order they become ready (the two
  earliest first, repeatedly), under a simple latency model of the operations and of when each
  input is known.
- A quotient whose divisor is ready well before its dividend becomes a multiplication by a
  reciprocal computed off the critical path (shared by every quotient with that divisor).
- Identical operations are shared (hash-consing); operations no output needs are dropped.

Values computed this way differ from CasADi's by rounding only, and no rewrite biases the RK4
recurrence. The rule, and why it is the right line:

- A factor pulled out of a sum must divide every coefficient exactly (``unit * factor == c``),
  otherwise it is not pulled out (factor 1). Pulling ``1/15`` out of ``X + h S / 15`` once gave
  ``(15 X + h S) * 0.0666...``: the state's own coefficient became ``1 + 1e-16``, a bias of
  ``1e-16 X`` per step that grew like ``1/h`` in the closed loop.
- A division by a constant is folded only when exact (``x / 4``); otherwise it stays a
  division (the controller's graphs multiply by reciprocals of model constants themselves).
- Products and sums of constant coefficients (``5 * (0.25 * x)``, ``0.1 x + 0.2 x``) are
  rounded once. That is a relative error below ``eps`` on one term of a derivative, the same
  at every step, like the rounding of the model's own constants: it changes the trajectory by
  ``O(eps)`` over any horizon, independently of ``h``, and never touches the coefficient of
  the state in its update (those coefficients are sums of +-1 and +-2, exact).
- Reassociated sums and ``a * (1 / b)`` for a variable ``b`` round differently from CasADi,
  data-dependent and unbiased.

The tests measure it: the mean per-step difference to CasADi's ``rk4_step`` is zero within its
standard error, and the closed loop's deviation stays within 3x the Python loop's at every step
from 4e-4 to 2.5e-5. Terms that cancel exactly (``x - x``) are dropped, which assumes finite
values; the rollout tests the state for non-finite values after every step.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass

import casadi as ca

from .exact_float import exact_quotient

__all__ = ["LATENCY", "Node", "Schedule", "best_schedule", "schedule"]

# modelled latency in cycles of each operation (a recent x86-64 core; only ratios matter)
LATENCY: dict[str, float] = {
    "add": 4, "sub": 4, "mul": 4, "div": 14, "neg": 1, "sqrt": 18,
    "sin": 40, "cos": 40, "sin_small": 24, "cosm1_small": 24, "tan": 50, "exp": 30,
    "log": 30, "pow": 80, "fabs": 1,
}  # fmt: skip

_EARLIEST = -1e9  # ready time of constants
_COMMUTATIVE = frozenset({"add", "mul"})
_FUNCTIONS = {
    ca.OP_SIN: "sin", ca.OP_COS: "cos", ca.OP_TAN: "tan", ca.OP_SQRT: "sqrt",
    ca.OP_EXP: "exp", ca.OP_LOG: "log", ca.OP_FABS: "fabs",
}  # fmt: skip


@dataclass(frozen=True)
class Node:
    """One SSA value.

    Attributes:
        op: ``input``, ``const``, ``add``, ``sub``, ``mul``, ``div``, ``neg``, ``pow`` or a C
            math function (``sin``, ``cos``, ...).
        args: operand node indices.
        value: the constant of a ``const`` node.
        source: ``(input index, dense element)`` of an ``input`` node.
    """

    op: str
    args: tuple[int, ...] = ()
    value: float = 0.0
    source: tuple[int, int] = (0, 0)


@dataclass(frozen=True)
class Schedule:
    """A Function as SSA nodes in dependency order (live nodes only).

    Attributes:
        nodes: the nodes; operands always precede their users.
        outputs: ``(output index, dense element, node index)`` of every structural nonzero.
        ready: modelled cycle at which each node's value is known.
        n_operations: arithmetic operations and function calls (constants and inputs excluded).
    """

    nodes: tuple[Node, ...]
    outputs: tuple[tuple[int, int, int], ...]
    ready: tuple[float, ...]
    n_operations: int

    def critical_path(self) -> float:
        """Modelled cycles from the inputs to the last output."""
        return max((self.ready[k] for _, _, k in self.outputs), default=0.0)


@dataclass(frozen=True)
class _Lin:
    """``const + sum(coef * node)``: terms sorted by node index, no zero coefficient."""

    terms: tuple[tuple[int, float], ...] = ()
    const: float = 0.0


def _combine(a: _Lin, b: _Lin, *, scale_b: float = 1.0) -> _Lin:
    """``a + scale_b * b`` (``scale_b`` is +-1); a merged coefficient is rounded once."""
    acc = dict(a.terms)
    for k, c in b.terms:
        acc[k] = acc.get(k, 0.0) + scale_b * c
    terms = tuple(sorted((k, c) for k, c in acc.items() if c != 0.0))
    return _Lin(terms, a.const + scale_b * b.const)


def _scale(a: _Lin, c: float, *, divide: bool = False) -> _Lin | None:
    """``c * a`` (new coefficients rounded once), or ``a / c`` when exact (else ``None``)."""
    if not divide:
        if c == 0.0:
            return _Lin()
        return _Lin(tuple((k, c * v) for k, v in a.terms), c * a.const)
    terms = tuple((k, exact_quotient(v, c)) for k, v in a.terms)
    const = exact_quotient(a.const, c)
    if const is None or any(v is None for _, v in terms):
        return None
    return _Lin(tuple((k, v) for k, v in terms if v is not None), const)


class _Builder:
    """Hash-consed SSA graph under construction, with modelled ready times."""

    def __init__(self, small: frozenset[tuple[int, int]] = frozenset()) -> None:
        self.small = small
        self.scaled: set[int] = set()  # nodes that are multiples of a small input
        self.nodes: list[Node] = []
        self.ready: list[float] = []
        self.index: dict[Node, int] = {}
        self.sums: dict[_Lin, tuple[float, int]] = {}
        self.reciprocal: dict[int, int] = {}
        self.angles: set[int] = set()  # arguments of the sin/cos computed so far
        self.origin: dict[int, tuple[float, _Lin]] = {}  # sum node -> (coef, lin == coef node)

    def add(self, node: Node, *, ready: float | None = None) -> int:
        if node.op in _COMMUTATIVE:
            node = Node(node.op, tuple(sorted(node.args)))
        found = self.index.get(node)
        if found is not None:
            return found
        if ready is None:
            before = max((self.ready[k] for k in node.args), default=_EARLIEST)
            ready = before + LATENCY.get(node.op, LATENCY["pow"])
        self.nodes.append(node)
        self.ready.append(ready)
        k = len(self.nodes) - 1
        self.index[node] = k
        if (node.op == "input" and node.source in self.small) or (
            node.op == "mul" and any(a in self.scaled for a in node.args)
        ):
            self.scaled.add(k)
        return k

    def const(self, value: float) -> int:
        return self.add(Node("const", value=value), ready=_EARLIEST)

    def scaled_sum(self, lin: _Lin) -> tuple[float, int]:
        """``(coef, node)`` with ``coef * node == lin`` (non-constant), terms added earliest first.

        The factor ``coef`` is the most common coefficient magnitude of the terms (the latest
        term's on a tie), so those terms need no multiplication; users of the result carry
        ``coef`` on (see ``_Lin``) and only :meth:`value` ever multiplies by it.
        """
        if lin.const == 0.0 and len(lin.terms) == 1:
            return (lin.terms[0][1], lin.terms[0][0])
        cached = self.sums.get(lin)
        if cached is not None:
            return cached
        count: dict[float, tuple[int, float]] = {}
        for k, c in lin.terms:
            n, latest = count.get(abs(c), (0, _EARLIEST))
            count[abs(c)] = (n + 1, max(latest, self.ready[k]))
        # the most common magnitude (the latest term's on a tie) that divides every
        # coefficient exactly; 1 always does
        candidates = sorted(count, key=lambda m: count[m], reverse=True)
        factor = next(
            m for m in [*candidates, 1.0] if all(
                exact_quotient(c, m) is not None for c in [*(c for _, c in lin.terms), lin.const]
            )
        )  # fmt: skip
        heap: list[tuple[float, int, float, int]] = []
        for k, c in lin.terms:
            unit = c / factor  # exact; +-1 when |c| == factor
            node = k if abs(unit) == 1.0 else self.add(Node("mul", (self.const(abs(unit)), k)))
            heap.append((self.ready[node], node, 1.0 if unit > 0 else -1.0, node))
        if lin.const != 0.0:
            unit = lin.const / factor
            node = self.const(abs(unit))
            heap.append((_EARLIEST, node, 1.0 if unit > 0 else -1.0, node))
        heapq.heapify(heap)
        while len(heap) > 1:
            _, _, sa, a = heapq.heappop(heap)
            _, _, sb, b = heapq.heappop(heap)
            if sa == sb:
                node, sign = self.add(Node("add", (a, b))), sa
            elif sa > 0:
                node, sign = self.add(Node("sub", (a, b))), 1.0
            else:
                node, sign = self.add(Node("sub", (b, a))), 1.0
            heapq.heappush(heap, (self.ready[node], node, sign, node))
        _, _, sign, node = heap[0]
        self.sums[lin] = (sign * factor, node)
        self.origin.setdefault(node, (sign * factor, lin))
        return (sign * factor, node)

    def value(self, lin: _Lin) -> int:
        """A node equal to ``lin``: the sum times its factor."""
        if not lin.terms:
            return self.const(lin.const)
        coef, node = self.scaled_sum(lin)
        if coef == 1.0:
            return node
        if coef == -1.0:
            return self.add(Node("neg", (node,)))
        return self.add(Node("mul", (self.const(coef), node)))

    def quotient(self, a: int, b: int) -> int:
        """``a / b``, as ``a * (1 / b)`` when the reciprocal is ready in time."""
        if self.nodes[b].op == "const" and (
            self.nodes[b].value == 0.0 or exact_quotient(1.0, self.nodes[b].value) is None
        ):
            # a / 6 is not a * 0.1666...: a fixed relative error, the same at every step
            return self.add(Node("div", (a, b)))
        t_a, t_b = self.ready[a], self.ready[b]
        t_div = max(t_a, t_b) + LATENCY["div"]
        t_inv = self.ready[self.reciprocal[b]] if b in self.reciprocal else t_b + LATENCY["div"]
        if max(t_inv, t_a) + LATENCY["mul"] < t_div:
            return self.add(Node("mul", (a, self.inverse(b))))
        return self.add(Node("div", (a, b)))

    def trig(self, name: str, arg: _Lin) -> _Lin:
        """``sin`` or ``cos`` of ``arg``, by angle addition where that is cheaper.

        When ``arg = base + delta`` and the functions of ``base`` are already computed.
        Inside one RK4 step the stages' angles are the first stage's plus an increment of
        order ``h`` velocity: ``sin(b + d) = sin b + (sin b (cos d - 1) + cos b sin d)`` needs
        only the short polynomials ``sin_small``/``cosm1_small`` of ``d`` (exact functions
        for any ``d``, polynomials for ``|d| < 1/16``), not another full ``sin``/``cos``.
        Only increments whose every term is a product with a small input (the step size)
        qualify, so ``sin(q1 + q2)`` next to ``sin(q1)`` keeps its own ``sin``.
        """
        if len(arg.terms) == 1 and arg.const == 0.0 and arg.terms[0][0] in self.origin:
            (k, c), (coef, lin) = arg.terms[0], self.origin[arg.terms[0][0]]
            ratio = exact_quotient(c, coef)
            unfolded = None if ratio is None else _scale(lin, ratio)
            if unfolded is not None:
                arg = unfolded  # a materialized sum: look at its terms
        for k, c in arg.terms:
            rest = _combine(arg, _Lin(((k, 1.0),)), scale_b=-1.0)
            small = (
                rest.terms and rest.const == 0.0 and all(j in self.scaled for j, _ in rest.terms)
            )
            if c == 1.0 and k in self.angles and small:
                delta = self.value(rest)
                sin_b, cos_b = self.add(Node("sin", (k,))), self.add(Node("cos", (k,)))
                s_d = self.add(Node("sin_small", (delta,)))
                c_d = self.add(Node("cosm1_small", (delta,)))
                if name == "sin":
                    terms = {sin_b: 1.0, self.add(Node("mul", (sin_b, c_d))): 1.0}
                    terms[self.add(Node("mul", (cos_b, s_d)))] = 1.0
                else:
                    terms = {cos_b: 1.0, self.add(Node("mul", (cos_b, c_d))): 1.0}
                    terms[self.add(Node("mul", (sin_b, s_d)))] = -1.0
                return _Lin(tuple(sorted(terms.items())))
        node = self.value(arg)
        if self.nodes[node].op != "const":
            self.angles.add(node)
        return _Lin(((self.add(Node(name, (node,))), 1.0),))

    def plain(self, name: str, operands: list[_Lin]) -> int:
        """The operation on materialized operands (their coefficients applied)."""
        a = self.value(operands[0])
        if name == "assign":
            return a
        if name in ("neg", "twice"):
            other = self.const(-1.0 if name == "neg" else 2.0)
            return self.add(Node("mul", (other, a)))
        if name in ("sq", "inv"):
            return self.add(Node("mul", (a, a))) if name == "sq" else self.inverse(a)
        b = self.value(operands[1])
        return self.quotient(a, b) if name == "div" else self.add(Node(name, (a, b)))

    def inverse(self, b: int) -> int:
        if b not in self.reciprocal:
            self.reciprocal[b] = self.add(Node("div", (self.const(1.0), b)))
        return self.reciprocal[b]


# operations whose folded coefficients can grow, and their plain form
_PLAIN = {
    ca.OP_ASSIGN: "assign", ca.OP_NEG: "neg", ca.OP_TWICE: "twice", ca.OP_ADD: "add",
    ca.OP_SUB: "sub", ca.OP_MUL: "mul", ca.OP_SQ: "sq", ca.OP_DIV: "div", ca.OP_INV: "inv",
}  # fmt: skip
_ARITY = {op: 2 if name in ("add", "sub", "mul", "div") else 1 for op, name in _PLAIN.items()}
_COEF_RANGE = (1e-20, 1e20)  # keeps the nodes' values near the original ones' magnitudes


def _tame(lin: _Lin) -> bool:
    """Whether every coefficient stays well inside the floating-point range."""
    lo, hi = _COEF_RANGE
    values = [c for _, c in lin.terms] + ([lin.const] if lin.const != 0.0 else [])
    return all(lo < abs(c) < hi for c in values)


def _is_const(lin: _Lin) -> bool:
    return not lin.terms


def schedule(
    f: ca.Function,
    *,
    input_ready: Sequence[Sequence[float]] | None = None,
    small_inputs: Sequence[tuple[int, int]] = (),
    apply_shared_factors: bool = False,
) -> Schedule:
    """Rewrite the SX Function ``f`` into latency-ordered SSA nodes.

    Args:
        f: an SX Function of dense or sparse inputs and outputs.
        input_ready: per input, per dense element, the modelled cycle at which it is known
            (default 0 for all); e.g. positions earlier than velocities inside an integrator.
        small_inputs: ``(input, element)`` of small quantities (an integrator's step size):
            ``sin``/``cos`` of an angle plus multiples of them use angle addition.
        apply_shared_factors: a value read more than once is computed with its constant
            factor applied (one multiplication, as CasADi does) instead of carrying the
            factor to every use (no multiplication on its path, but one at each use that
            cannot absorb it): fewer operations, longer chains.

    Raises:
        NotImplementedError: an operation outside arithmetic and the C math functions.
    """
    build = _Builder(frozenset(small_inputs))
    in_index = [f.sparsity_in(i).find() for i in range(f.n_in())]
    out_index = [f.sparsity_out(i).find() for i in range(f.n_out())]
    # how often each definition (slot, version) is read: shared sums are materialized once
    uses: dict[tuple[int, int], int] = {}
    version: dict[int, int] = {}
    for k in range(f.n_instructions()):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op not in (ca.OP_INPUT, ca.OP_CONST):
            for slot in ins[: 1 if op == ca.OP_OUTPUT else 2]:
                key = (slot, version.get(slot, 0))
                uses[key] = uses.get(key, 0) + 1
        if op != ca.OP_OUTPUT:
            version[outs[0]] = version.get(outs[0], 0) + 1
    version.clear()
    slots: dict[int, _Lin] = {}
    outputs: list[tuple[int, int, int]] = []

    def read(slot: int) -> _Lin:
        lin = slots[slot]
        shared = uses.get((slot, version.get(slot, 0)), 0) > 1
        if not shared or not lin.terms:
            return lin
        if apply_shared_factors and (len(lin.terms) > 1 or abs(lin.terms[0][1]) != 1.0):
            lin = slots[slot] = _Lin(((build.value(lin), 1.0),))
        elif len(lin.terms) > 1 or lin.const != 0.0:
            coef, node = build.scaled_sum(lin)
            lin = slots[slot] = _Lin(((node, coef),))
        return lin

    def atom(node: int, coef: float = 1.0) -> _Lin:
        return _Lin(((node, coef),))

    for k in range(f.n_instructions()):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        result: _Lin | None
        if op == ca.OP_OUTPUT:
            lin = read(ins[0])
            outputs.append((outs[0], int(out_index[outs[0]][outs[1]]), build.value(lin)))
            continue
        if op == ca.OP_CONST:
            result = _Lin(const=float(f.instruction_constant(k)))
        elif op == ca.OP_INPUT:
            element = int(in_index[ins[0]][ins[1]])
            ready = 0.0 if input_ready is None else float(input_ready[ins[0]][element])
            result = atom(build.add(Node("input", source=(ins[0], element)), ready=ready))
        elif op in (ca.OP_ASSIGN, ca.OP_NEG, ca.OP_TWICE):
            factor = {ca.OP_ASSIGN: 1.0, ca.OP_NEG: -1.0, ca.OP_TWICE: 2.0}[op]
            result = _scale(read(ins[0]), factor)
        elif op in (ca.OP_ADD, ca.OP_SUB):
            a, b = read(ins[0]), read(ins[1])
            result = _combine(a, b, scale_b=1.0 if op == ca.OP_ADD else -1.0)
        elif op in (ca.OP_MUL, ca.OP_SQ):
            a = read(ins[0])
            b = a if op == ca.OP_SQ else read(ins[1])
            if _is_const(a) or _is_const(b):
                result = _scale(b, a.const) if _is_const(a) else _scale(a, b.const)
            else:
                (ca_, xa), (cb, xb) = build.scaled_sum(a), build.scaled_sum(b)
                result = atom(build.add(Node("mul", (xa, xb))), ca_ * cb)
        elif op in (ca.OP_DIV, ca.OP_INV):
            a = _Lin(const=1.0) if op == ca.OP_INV else read(ins[0])
            b = read(ins[0] if op == ca.OP_INV else ins[1])
            if _is_const(b) and b.const != 0.0:
                result = _scale(a, b.const, divide=True)
            elif _is_const(b) or _is_const(a):
                result = atom(build.quotient(build.value(a), build.value(b)))
            else:
                (ca_, xa), (cb, xb) = build.scaled_sum(a), build.scaled_sum(b)
                coef = exact_quotient(ca_, cb)
                result = None if coef is None else atom(build.quotient(xa, xb), coef)
        elif op in (ca.OP_SIN, ca.OP_COS):
            result = build.trig(_FUNCTIONS[op], read(ins[0]))
        elif op in _FUNCTIONS:
            result = atom(build.add(Node(_FUNCTIONS[op], (build.value(read(ins[0])),))))
        elif op in (ca.OP_POW, ca.OP_CONSTPOW):
            base, exponent = build.value(read(ins[0])), build.value(read(ins[1]))
            result = atom(build.add(Node("pow", (base, exponent))))
        else:
            raise NotImplementedError(f"straight-line C: CasADi operation {op}")
        if result is None or (op in _PLAIN and not _tame(result)):
            # a fold that is inexact, or whose factors would leave the floating-point range:
            # apply the operation as written
            result = atom(build.plain(_PLAIN[op], [read(j) for j in ins[: _ARITY[op]]]))
        version[outs[0]] = version.get(outs[0], 0) + 1
        slots[outs[0]] = result
    return _live(build, outputs)


def best_schedule(
    f: ca.Function,
    *,
    input_ready: Sequence[Sequence[float]] | None = None,
    small_inputs: Sequence[tuple[int, int]] = (),
    width: float = 3.0,
) -> Schedule:
    """The faster of the two ways of treating shared factors, by a simple cost model.

    A straight-line function runs in about ``max(critical path, operations / width)``
    cycles: small graphs are bound by their dependency chains, large ones by how many
    operations the core retires per cycle. Measured on the shipped robots' rollouts, the
    model picks the faster variant for each (carried factors for the 2R, SCARA and 3R,
    applied factors for the 5R, whose rollout is about 10 % faster that way).
    """
    plans = [
        schedule(f, input_ready=input_ready, small_inputs=small_inputs, apply_shared_factors=a)
        for a in (False, True)
    ]
    return min(plans, key=lambda p: max(p.critical_path(), p.n_operations / width))


def _live(build: _Builder, outputs: list[tuple[int, int, int]]) -> Schedule:
    needed = [False] * len(build.nodes)
    stack = [k for _, _, k in outputs]
    while stack:
        k = stack.pop()
        if not needed[k]:
            needed[k] = True
            stack.extend(build.nodes[k].args)
    renumber: dict[int, int] = {}
    nodes: list[Node] = []
    ready: list[float] = []
    for k, node in enumerate(build.nodes):
        if needed[k]:
            renumber[k] = len(nodes)
            nodes.append(Node(node.op, tuple(renumber[a] for a in node.args), node.value,
                              node.source))  # fmt: skip
            ready.append(build.ready[k])
    n_operations = sum(node.op not in ("input", "const") for node in nodes)
    return Schedule(
        nodes=tuple(nodes),
        outputs=tuple((i, e, renumber[k]) for i, e, k in outputs),
        ready=tuple(ready),
        n_operations=n_operations,
    )
