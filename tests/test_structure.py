"""Structure analysis: compensator dimension and chain lengths from the zero patterns."""

from __future__ import annotations

import json
from dataclasses import replace
from typing import Any

import pytest
from helpers import ROBOTS_DIR, SHIPPED, planar, shipped_model, wrist_data

from mixedctl.cli import main
from mixedctl.control.structure import analyze_structure
from mixedctl.model.dynamics import build_dynamics
from mixedctl.model.loader import parse_description


def analyze_json(robot: str, capsys: pytest.CaptureFixture[str]) -> dict[str, Any]:
    assert main(["analyze", str(ROBOTS_DIR / robot), "--json"]) == 0
    data: dict[str, Any] = json.loads(capsys.readouterr().out)
    return data


def test_2r_json(capsys: pytest.CaptureFixture[str]) -> None:
    data = analyze_json("2r_mixed.yaml", capsys)
    assert data["name"] == "arm2r"
    assert data["pattern"] == "RE"
    assert data["compensator_dim"] == 2
    assert data["chain_lengths"] == [4, 4]
    assert data["static_feedback"] is False
    assert data["S_constant"] is True
    assert (data["n_joints"], data["n_rigid"], data["n_elastic"]) == (2, 1, 1)


def test_5r_json(capsys: pytest.CaptureFixture[str]) -> None:
    data = analyze_json("5r_mixed.yaml", capsys)
    assert data["pattern"] == "REERE"
    assert data["compensator_dim"] == 24 == 2 * 3 * (5 - 1)
    assert data["chain_lengths"] == [8] * 5
    assert data["f_E_orders"] == [2, 4, 6]


def test_text_report(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["analyze", str(ROBOTS_DIR / "3r_elbow.yaml")]) == 0
    out = capsys.readouterr().out
    assert "pattern            REE" in out and "compensator P      8" in out


@pytest.mark.parametrize(
    ("pattern", "model", "dim", "chain"),
    [
        ("RR", "complete", 0, 2),  # computed torque
        ("EE", "reduced", 0, 4),  # all elastic, S = 0: static feedback
        ("EE", "complete", 4, 6),  # the paper's bound 2 N_e (N-1)
        ("RE", "complete", 2, 4),
        ("ER", "complete", 2, 4),
        ("RE", "reduced", 2, 4),  # S_EE = 0: P = 2 N_r
        ("REE", "complete", 8, 6),
        ("ERE", "complete", 8, 6),
        ("EEE", "complete", 12, 8),
        ("EEE", "reduced", 0, 4),
        ("RRE", "reduced", 4, 4),
    ],
)
def test_structure_formulas(pattern: str, model: str, dim: int, chain: int) -> None:
    desc = replace(planar(pattern), model=model)  # type: ignore[arg-type]
    s = analyze_structure(build_dynamics(desc))
    n, n_e = len(pattern), pattern.count("E")
    assert s.compensator_dim == dim
    assert s.chain_length == chain
    assert s.static_feedback == (dim == 0)
    if model == "complete" and n_e:  # planar, all rotors on the previous link: the bound
        assert s.compensator_dim == 2 * n_e * (n - 1)
    # state dimension of plant plus compensator equals the total length of the chains
    assert 2 * (n + n_e) + s.compensator_dim == n * s.chain_length


def test_partial_coupling_reduces_the_compensator() -> None:
    """EEE where joint 3's rotor sits on the base: S_E1E3 = S_E2E3 = 0, only S_E1E2 != 0."""
    desc = planar("EEE")
    j3 = desc.joints[2]
    moved = replace(j3, motor=replace(j3.motor, link=0, position=(0.0, 0.0, 0.0)))
    desc = replace(desc, joints=(*desc.joints[:2], moved))
    s = analyze_structure(build_dynamics(desc))
    assert s.couplings == ((1,), (), ())
    assert s.r == (2, 4, 2)
    assert s.compensator_dim == 3 * 4 - 2 * 3 < 2 * 3 * 2


def test_non_constant_S_is_detected() -> None:
    """A wrist rotor whose spin axis is not parallel to the earlier axes makes S(q)."""
    data = wrist_data()
    desc = parse_description(data, "wrist.yaml")
    assert not analyze_structure(build_dynamics(desc)).S_constant
    assert analyze_structure(build_dynamics(replace(desc, model="reduced"))).S_constant


@pytest.mark.parametrize("robot", SHIPPED)
def test_shipped_robots_have_constant_S(robot: str) -> None:
    assert analyze_structure(shipped_model(robot)).S_constant
