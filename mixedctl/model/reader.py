"""The key-path reader of descriptions: every problem is one ``DescriptionError``."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..errors import DescriptionError
from ..files import read_regular
from .expr import ExpressionError, parse_number
from .ranges import Range

__all__ = ["Reader", "kind", "read_text"]


def read_text(path: str | Path, *, limit: int, encoding: str = "utf-8") -> str:
    """A description file's text: a regular file of at most ``limit`` bytes in ``encoding``.

    Raises:
        OSError: the file cannot be read (callers name the key that pointed to it).
        DescriptionError: larger than ``limit``, or not ``encoding``.
    """
    raw = read_regular(path, limit=limit)
    if len(raw) > limit:
        raise DescriptionError(str(path), "", f"file larger than {limit} bytes")
    try:
        return raw.decode(encoding)
    except UnicodeDecodeError as exc:
        raise DescriptionError(str(path), "", f"not UTF-8 (byte {exc.start})") from None


class Reader:
    """Walks the parsed YAML, raising ``DescriptionError`` with the key path."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, message: str) -> DescriptionError:
        """The error for ``key`` (a dotted key path) with ``message``."""
        return DescriptionError(self.source, key, message)

    def mapping(self, value: object, key: str, allowed: Sequence[str]) -> Mapping[str, Any]:
        """``value`` as a mapping whose keys are all in ``allowed``."""
        if not isinstance(value, Mapping):
            raise self.fail(key or "<top>", f"must be a mapping, got {kind(value)}")
        for name in value:
            if not isinstance(name, str):
                raise self.fail(key or "<top>", f"key {name!r} is not a string")
            if name not in allowed:
                where = f"{key}.{name}" if key else name
                raise self.fail(where, f"unknown key (allowed: {', '.join(allowed)})")
        return value

    def require(self, data: Mapping[str, Any], name: str, key: str) -> Any:
        """``data[name]``, which must be present."""
        if name not in data:
            raise self.fail(f"{key}.{name}" if key else name, "missing required key")
        return data[name]

    def number(
        self,
        value: object,
        key: str,
        *,
        positive: bool = False,
        nonnegative: bool = False,
        limit: float = 1e12,
        smallest: float = 0.0,
    ) -> float:
        """A finite number; ``smallest``: nonzero values must have at least this magnitude."""
        try:
            result = parse_number(value)
        except ExpressionError as exc:
            raise self.fail(key, str(exc)) from None
        if positive and not result > 0.0:
            raise self.fail(key, "must be > 0")
        if nonnegative and result < 0.0:
            raise self.fail(key, "must be >= 0")
        if abs(result) > limit:
            raise self.fail(key, f"magnitude must be <= {limit:g}")
        if result != 0.0 and abs(result) < smallest:
            raise self.fail(key, f"magnitude must be 0 or >= {smallest:g} (physical range)")
        return result

    def within(self, value: object, key: str, rng: Range) -> float:
        """A finite number in ``rng`` (the shared table of :mod:`mixedctl.model.ranges`)."""
        return self.number(
            value,
            key,
            positive=rng.positive,
            nonnegative=rng.nonnegative,
            limit=rng.limit,
            smallest=rng.smallest,
        )

    def vector_within(self, value: object, key: str, length: int, rng: Range) -> list[float]:
        """``value`` as a list of ``length`` numbers in ``rng``."""
        if not isinstance(value, list):
            raise self.fail(key, f"must be a list of {length} numbers, got {kind(value)}")
        if len(value) != length:
            raise self.fail(key, f"must have {length} entries, got {len(value)}")
        return [self.within(v, f"{key}[{k}]", rng) for k, v in enumerate(value)]

    def vector(
        self, value: object, key: str, length: int, *, limit: float = 1e12, smallest: float = 0.0
    ) -> list[float]:
        """``value`` as a list of ``length`` numbers (see :meth:`number`)."""
        if not isinstance(value, list):
            raise self.fail(key, f"must be a list of {length} numbers, got {kind(value)}")
        if len(value) != length:
            raise self.fail(key, f"must have {length} entries, got {len(value)}")
        return [
            self.number(v, f"{key}[{k}]", limit=limit, smallest=smallest)
            for k, v in enumerate(value)
        ]

    def boolean(self, value: object, key: str) -> bool:
        """``value`` as a YAML boolean."""
        if not isinstance(value, bool):
            raise self.fail(key, f"must be true or false, got {kind(value)}")
        return value

    def integer(self, value: object, key: str, *, low: int, high: int) -> int:
        """An integer in ``[low, high]`` (not a bool)."""
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            raise self.fail(key, f"must be an integer from {low} to {high}, got {value!r}")
        return value

    def per_joint(
        self, value: object, key: str, n: int, *, nonnegative: bool = True, limit: float = 1e6
    ) -> tuple[float, ...]:
        """A number for every joint, or a list of ``n`` (``key[k]`` names a bad entry)."""
        if isinstance(value, list):
            values = self.vector(value, key, n, limit=limit)
            if nonnegative:
                for k, v in enumerate(values):
                    if v < 0:
                        raise self.fail(f"{key}[{k}]", "must be >= 0")
            return tuple(values)
        return (self.number(value, key, nonnegative=nonnegative, limit=limit),) * n

    def choice(self, value: object, key: str, options: Sequence[str]) -> str:
        """``value`` as one of ``options``."""
        if not isinstance(value, str) or value not in options:
            raise self.fail(key, f"must be one of {', '.join(options)}, got {value!r}")
        return value


def kind(value: object) -> str:
    """The YAML type name of ``value`` for messages."""
    return "null" if value is None else type(value).__name__
