import math

import pytest

from mixedctl.model.expr import ExpressionError, parse_number


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("pi/12", math.pi / 12),
        ("1e-4", 1e-4),
        ("2*pi/3", 2 * math.pi / 3),
        ("-2**2", -4.0),
        ("2**-1", 0.5),
        ("2**3**2", 512.0),
        ("(1+2)*3", 9.0),
        ("10*0.5**2/12 + 10*0.05**2/4", 10 * 0.25 / 12 + 10 * 0.0025 / 4),
        (" - ( pi ) ", -math.pi),
        (".5", 0.5),
        (3, 3.0),
        (2.5, 2.5),
    ],
)
def test_accepts(text: object, value: float) -> None:
    assert parse_number(text) == pytest.approx(value, rel=1e-15)


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os')",
        "pi.real",
        "abs(1)",
        "1 +",
        "(1",
        "1)",
        "e",
        "1/0",
        "10**400",
        "nan",
        "inf",
        "",
        "1;2",
        "x" * 300,
        "[1]",
        "1 2",
    ],
)
def test_rejects(text: str) -> None:
    with pytest.raises(ExpressionError):
        parse_number(text)


@pytest.mark.parametrize("value", [True, None, [1], {"a": 1}, float("nan"), float("inf")])
def test_rejects_non_numbers(value: object) -> None:
    with pytest.raises(ExpressionError):
        parse_number(value)
