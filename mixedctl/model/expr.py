"""A tiny, safe grammar for the numeric expressions allowed in robot descriptions.

Grammar (no names other than ``pi``, no calls, no attribute access, never ``eval``)::

    expr   := term (('+' | '-') term)*
    term   := unary (('*' | '/') unary)*
    unary  := ('-' | '+') unary | power
    power  := atom ('**' unary)?
    atom   := NUMBER | 'pi' | '(' expr ')'

``**`` binds tighter than unary minus on its left and is right-associative, as in Python:
``-2**2 == -4`` and ``2**-1 == 0.5``.
"""

from __future__ import annotations

import math
import re

__all__ = ["ExpressionError", "parse_number"]

_MAX_LENGTH = 200
# ASCII only: `\d` and `\w` would take other scripts' digits ("١") and float() reads them
_TOKEN = re.compile(
    r"[ \t\r\n]*(?:(?P<num>(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)"
    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op>\*\*|[-+*/()]))"
)


class ExpressionError(ValueError):
    """A numeric expression that the grammar does not accept."""


class _Parser:
    def __init__(self, text: str) -> None:
        self.tokens = self._tokenize(text)
        self.pos = 0

    @staticmethod
    def _tokenize(text: str) -> list[tuple[str, str]]:
        tokens: list[tuple[str, str]] = []
        pos = 0
        stripped = text.rstrip()
        while pos < len(stripped):
            match = _TOKEN.match(stripped, pos)
            if match is None or match.end() == pos:
                raise ExpressionError(f"unexpected character {stripped[pos:].lstrip()[:1]!r}")
            kind = match.lastgroup
            assert kind is not None
            tokens.append((kind, match.group(kind)))
            pos = match.end()
        return tokens

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def take(self) -> tuple[str, str]:
        token = self.peek()
        if token is None:
            raise ExpressionError("unexpected end of expression")
        self.pos += 1
        return token

    def expr(self) -> float:
        value = self.term()
        while (token := self.peek()) is not None and token[1] in "+-" and token[0] == "op":
            self.take()
            rhs = self.term()
            value = value + rhs if token[1] == "+" else value - rhs
        return value

    def term(self) -> float:
        value = self.unary()
        while (token := self.peek()) is not None and token[0] == "op" and token[1] in ("*", "/"):
            self.take()
            rhs = self.unary()
            if token[1] == "*":
                value = value * rhs
            else:
                if rhs == 0.0:
                    raise ExpressionError("division by zero")
                value = value / rhs
        return value

    def unary(self) -> float:
        token = self.peek()
        if token is not None and token[0] == "op" and token[1] in ("-", "+"):
            self.take()
            value = self.unary()
            return -value if token[1] == "-" else value
        return self.power()

    def power(self) -> float:
        base = self.atom()
        token = self.peek()
        if token is not None and token == ("op", "**"):
            self.take()
            exponent = self.unary()
            try:
                result = math.pow(base, exponent)
            except (OverflowError, ValueError) as exc:
                raise ExpressionError(f"invalid power {base!r} ** {exponent!r}") from exc
            return result
        return base

    def atom(self) -> float:
        kind, text = self.take()
        if kind == "num":
            return float(text)
        if kind == "name":
            if text == "pi":
                return math.pi
            raise ExpressionError(f"unknown name {text!r} (only 'pi' is allowed)")
        if text == "(":
            value = self.expr()
            if self.take() != ("op", ")"):
                raise ExpressionError("expected ')'")
            return value
        raise ExpressionError(f"unexpected {text!r}")


def parse_number(value: object) -> float:
    """Turn a YAML scalar into a finite float.

    Args:
        value: an ``int``/``float`` from YAML, or a string in the grammar above
            (``"pi/12"``, ``"1e-4"``, ``"2*pi/3"``). Booleans are rejected.

    Returns:
        The value as a Python float.

    Raises:
        ExpressionError: when the value is not a number, does not parse, or is not finite.
    """
    if isinstance(value, bool):
        raise ExpressionError("expected a number, got a boolean")
    if isinstance(value, int | float):
        try:
            result = float(value)
        except OverflowError:  # an integer of 309+ digits
            raise ExpressionError("number out of range") from None
    elif isinstance(value, str):
        if len(value) > _MAX_LENGTH:
            raise ExpressionError(f"expression longer than {_MAX_LENGTH} characters")
        if not value.strip():
            raise ExpressionError("empty expression")
        parser = _Parser(value)
        result = parser.expr()
        if parser.peek() is not None:
            raise ExpressionError(f"unexpected {parser.peek()[1]!r}")  # type: ignore[index]
    else:
        raise ExpressionError(f"expected a number, got {type(value).__name__}")
    if not math.isfinite(result):
        raise ExpressionError("must be finite")
    return result
