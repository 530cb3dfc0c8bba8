"""Rest-to-rest references and pole placement."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.control.poles import gains_from_poles, resolve_poles
from mixedctl.control.trajectory import reference_for, rest_to_rest, smoothstep_coefficients
from mixedctl.errors import DescriptionError
from mixedctl.model.loader import load_description


def test_paper_polynomial_is_degree_9() -> None:
    # 126 s^5 - 420 s^6 + 540 s^7 - 315 s^8 + 70 s^9 (zero derivatives up to 4 at both ends)
    assert smoothstep_coefficients(4) == (0, 0, 0, 0, 0, 126, -420, 540, -315, 70)


@pytest.mark.parametrize("order", [1, 2, 4, 6, 8])
def test_boundary_conditions(order: int) -> None:
    ref = rest_to_rest(
        start=np.array([0.2, -1.0]), goal=np.array([1.0, 2.0]), duration=3.0, order=order
    )
    poly = np.polynomial.Polynomial(np.array(smoothstep_coefficients(order), dtype=float))
    assert poly(0.0) == 0.0 and poly(1.0) == 1.0
    for d in range(1, order + 1):
        assert poly.deriv(d)(0.0) == 0.0 and poly.deriv(d)(1.0) == 0.0
    assert poly.deriv(order + 1)(0.0) != 0.0
    assert np.allclose(ref.jet(0.0, 0)[:, 0], [0.2, -1.0])
    assert np.allclose(ref.jet(3.0, 0)[:, 0], [1.0, 2.0])
    assert np.allclose(ref.jet(5.0, order)[:, 0], [1.0, 2.0])  # held
    assert np.all(ref.jet(5.0, order)[:, 1:] == 0.0)
    assert np.allclose(ref.jet(-1.0, order)[:, 0], [0.2, -1.0])


def test_derivatives_are_exact(rng: np.random.Generator) -> None:
    """Each derivative is the derivative of the previous one (central differences)."""
    ref = rest_to_rest(start=np.zeros(2), goal=np.array([np.pi / 2, -1.0]), duration=10.0, order=4)
    h = 1e-4
    for t in rng.uniform(0.5, 9.5, 10):
        jet = ref.jet(t, 5)
        fd = (ref.jet(t + h, 5) - ref.jet(t - h, 5)) / (2 * h)
        np.testing.assert_allclose(fd[:, :-1], jet[:, 1:], rtol=1e-6, atol=1e-9)
    mid = ref.jet(5.0, 1)[:, 1]
    # p'(1/2) = 315/128 for m = 4, so q'(T/2) = delta * 315 / (128 T)
    np.testing.assert_allclose(mid, np.array([np.pi / 2, -1.0]) * 315 / 128 / 10.0, rtol=1e-14)


def test_vectorized_jet_matches_scalar() -> None:
    ref = rest_to_rest(start=np.zeros(3), goal=np.ones(3), duration=2.0, order=6)
    times = np.linspace(-0.5, 2.5, 7)
    many = ref.jet(times, 6)
    for k, t in enumerate(times):
        np.testing.assert_array_equal(many[k], ref.jet(float(t), 6))


def test_reference_must_be_smooth_enough(tmp_path: object) -> None:
    desc = load_description(ROBOTS_DIR / "2r_mixed.yaml")
    assert reference_for(desc, 4).order == 4
    from dataclasses import replace

    rough = replace(desc, trajectory=replace(desc.trajectory, order=3))  # type: ignore[arg-type]
    with pytest.raises(DescriptionError, match=r"trajectory\.order: 3 is not smooth enough"):
        reference_for(rough, 4)


def test_gains_of_repeated_pole() -> None:
    gains = gains_from_poles(np.full((2, 4), -12.0))
    # (s + 12)^4 = s^4 + 48 s^3 + 864 s^2 + 6912 s + 20736
    np.testing.assert_allclose(gains, [[20736, 6912, 864, 48]] * 2, rtol=1e-14)
    distinct = gains_from_poles(np.array([[-1.0, -2.0, -3.0]]))
    np.testing.assert_allclose(distinct, [[6.0, 11.0, 6.0]])
    assert math.prod([1, 2, 3]) == distinct[0, 0]


def test_pole_validation() -> None:
    desc = load_description(ROBOTS_DIR / "2r_mixed.yaml")
    assert resolve_poles(desc, 4).shape == (2, 4)
    assert np.all(resolve_poles(desc, 4) == -12.0)
    assert np.all(
        resolve_poles(desc, 4, [[-1, -2, -3, -4], [-5, -6, -7, -8]])[1] == [-5, -6, -7, -8]
    )
    with pytest.raises(DescriptionError, match="not in the open left half plane"):
        resolve_poles(desc, 4, 0.0)
    with pytest.raises(DescriptionError, match="not in the open left half plane"):
        resolve_poles(desc, 4, [[-1, -2, -3, 4], [-1, -1, -1, -1]])
    with pytest.raises(DescriptionError, match=r"--poles\[0\]: must have 4 poles"):
        resolve_poles(desc, 4, [[-1, -2], [-1, -1, -1, -1]])
    with pytest.raises(DescriptionError, match="one list per joint"):
        resolve_poles(desc, 4, [[-1, -2, -3, -4]])
