"""Description loading and strict validation through the CLI entry point (in-process)."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml
from helpers import ROBOTS_DIR, SHIPPED_ALL

from mixedctl.cli import main
from mixedctl.model.loader import load_description

BASE: dict[str, Any] = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
BASE_DH: dict[str, Any] = yaml.safe_load((ROBOTS_DIR / "3r_elbow.yaml").read_text())


def _set(path: list[Any], value: Any, base: dict[str, Any] = BASE) -> dict[str, Any]:
    data = copy.deepcopy(base)
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return data


def _drop(path: list[Any], base: dict[str, Any] = BASE) -> dict[str, Any]:
    data = copy.deepcopy(base)
    node = data
    for key in path[:-1]:
        node = node[key]
    del node[path[-1]]
    return data


def _bad_joint_2(field: str, value: Any) -> dict[str, Any]:
    return _set(["joints", 1, field], value)


MALFORMED: list[tuple[str, Callable[[], dict[str, Any] | str], str]] = [
    ("unknown top key", lambda: _set(["colour"], "red"), "colour: unknown key"),
    ("missing name", lambda: _drop(["name"]), "name: missing required key"),
    ("name not C", lambda: _set(["name"], "2arm"), "name: must be a C identifier"),
    ("name keyword", lambda: _set(["name"], "double"), "name: must be a C identifier"),
    ("bad kinematics", lambda: _set(["kinematics"], "scara"), "kinematics: must be one of"),
    ("gravity length", lambda: _set(["gravity"], [0, 0]), "gravity: must have 3 entries"),
    ("gravity type", lambda: _set(["gravity"], "down"), "gravity: must be a list"),
    ("model", lambda: _set(["model"], "full"), "model: must be one of"),
    ("empty chain", lambda: _set(["joints"], []), "joints: must not be empty"),
    ("joints not list", lambda: _set(["joints"], {"a": 1}), "joints: must be a list"),
    ("zero stiffness", lambda: _bad_joint_2("stiffness", 0), "joints[1].stiffness: must be > 0"),
    ("neg stiffness", lambda: _bad_joint_2("stiffness", -5), "joints[1].stiffness: must be > 0"),
    (
        "missing stiffness",
        lambda: _drop(["joints", 1, "stiffness"]),
        "joints[1].stiffness: missing required key",
    ),
    (
        "stiffness on rigid",
        lambda: _set(["joints", 0, "stiffness"], 10),
        "joints[0].stiffness: only an elastic joint",
    ),
    ("elastic not bool", lambda: _bad_joint_2("elastic", "yes"), "joints[1].elastic: must be true"),
    ("type", lambda: _bad_joint_2("type", "spherical"), "joints[1].type: must be one of"),
    (
        "zero mass",
        lambda: _set(["joints", 0, "link", "mass"], 0),
        "joints[0].link.mass: must be > 0",
    ),
    (
        "mass string",
        lambda: _set(["joints", 0, "link", "mass"], "heavy"),
        "joints[0].link.mass: unknown name 'heavy'",
    ),
    (
        "mass nan",
        lambda: _set(["joints", 0, "link", "mass"], float("nan")),
        "joints[0].link.mass: must be finite",
    ),
    (
        "mass inf",
        lambda: _set(["joints", 0, "link", "mass"], float("inf")),
        "joints[0].link.mass: must be finite",
    ),
    (
        "mass huge",
        lambda: _set(["joints", 0, "link", "mass"], 1e30),
        "joints[0].link.mass: magnitude must be",
    ),
    (
        "negative inertia",
        lambda: _set(["joints", 0, "link", "inertia"], -1.0),
        "joints[0].link.inertia: must be >= 0",
    ),
    (
        "negative transverse rotor inertia",
        lambda: _set(["joints", 1, "motor", "rotor_transverse_inertia"], -0.1),
        "joints[1].motor.rotor_transverse_inertia: must be >= 0",
    ),
    (
        "zero gear",
        lambda: _set(["joints", 1, "motor", "gear_ratio"], 0),
        "joints[1].motor.gear_ratio: must be > 0",
    ),
    (
        "elastic without rotor",
        lambda: _set(["joints", 1, "motor", "rotor_inertia"], 0),
        "joints[1].motor.rotor_inertia: must be > 0 for an elastic joint",
    ),
    (
        "motor unknown key",
        lambda: _set(["joints", 1, "motor", "brake"], True),
        "joints[1].motor.brake: unknown key",
    ),
    (
        "motor link out of range",
        lambda: _set(["joints", 1, "motor", "link"], 2),
        "joints[1].motor.link: must be an integer",
    ),
    (
        "com length",
        lambda: _set(["joints", 0, "link", "com"], [1, 2, 3, 4]),
        "joints[0].link.com: must have 3 entries",
    ),
    (
        "duplicate names",
        lambda: _set(["joints", 1, "name"], "shoulder"),
        "joints[1].name: duplicate joint name",
    ),
    (
        "DH key in planar",
        lambda: _set(["joints", 0, "alpha"], 0.1),
        "joints[0].alpha: not a planar",
    ),
    (
        "missing length",
        lambda: _drop(["joints", 0, "length"]),
        "joints[0].length: missing required key",
    ),
    (
        "call in expression",
        lambda: _set(["joints", 0, "length"], "__import__('os').getcwd()"),
        "joints[0].length: unexpected character",
    ),
    (
        "name in expression",
        lambda: _set(["joints", 0, "length"], "os + 1"),
        "joints[0].length: unknown name 'os'",
    ),
    (
        "attribute access",
        lambda: _set(["joints", 0, "length"], "pi.real"),
        "joints[0].length: unexpected character",
    ),
    (
        "initial_q length",
        lambda: _set(["simulation", "initial_q"], [0.1]),
        "simulation.initial_q: must have 2 entries",
    ),
    ("step zero", lambda: _set(["simulation", "step"], 0), "simulation.step: must be > 0"),
    (
        "trajectory missing goal",
        lambda: _drop(["trajectory", "goal"]),
        "trajectory.goal: missing required key",
    ),
    (
        "poles empty",
        lambda: _set(["controller", "poles"], []),
        "controller.poles: must not be empty",
    ),
    (
        "inertia not PSD",
        lambda: _set(["joints", 0, "link", "inertia"], [1, 1, 1, 5, 0, 0], BASE_DH),
        "joints[0].link.inertia: inertia tensor must be",
    ),
    (
        "triangle inequality",
        lambda: _set(["joints", 0, "link", "inertia"], [0.1, 0.1, 1, 0, 0, 0], BASE_DH),
        "joints[0].link.inertia: principal moments",
    ),
    (
        "asymmetric",
        lambda: _set(
            ["joints", 0, "link", "inertia"], [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]], BASE_DH
        ),
        "joints[0].link.inertia: must be symmetric",
    ),
    (
        "planar key in DH",
        lambda: _set(["joints", 0, "length"], 1, BASE_DH),
        "joints[0].length: not a DH key",
    ),
    ("top not mapping", lambda: "- 1\n- 2\n", "<top>: must be a mapping"),
    ("yaml alias", lambda: "name: &a arm\nkinematics: *a\n", "aliases are not allowed"),
    ("invalid yaml", lambda: "name: [unclosed\n", "at line"),
]


@pytest.mark.parametrize(("label", "make", "expected"), MALFORMED, ids=[m[0] for m in MALFORMED])
def test_malformed_gives_one_line_and_exit_2(
    label: str,
    make: Callable[[], dict[str, Any] | str],
    expected: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    content = make()
    path = tmp_path / "robot.yaml"
    path.write_text(content if isinstance(content, str) else yaml.safe_dump(content))
    before = sorted(tmp_path.iterdir())
    code = main(["analyze", str(path)])
    captured = capsys.readouterr()
    assert code == 2, label
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert f"{path}: " in lines[0]
    assert expected in lines[0], lines[0]
    assert "Traceback" not in captured.err
    assert sorted(tmp_path.iterdir()) == before  # nothing written


def test_non_utf8_and_size_and_missing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "latin.yaml"
    bad.write_bytes(b"name: arm\xe9\n")
    big = tmp_path / "big.yaml"
    big.write_bytes(b"#" * (2 << 20))
    for path, expected in [
        (bad, "not UTF-8"),
        (big, "file larger than"),
        (tmp_path / "missing.yaml", "cannot read file"),
    ]:
        assert main(["analyze", str(path)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and expected in err[0] and str(path) in err[0]


@pytest.mark.parametrize("robot", SHIPPED_ALL)
def test_shipped_robots_load(robot: str) -> None:
    desc = load_description(ROBOTS_DIR / robot)
    assert desc.n_joints >= 2
    assert desc.digest() == load_description(ROBOTS_DIR / robot).digest()


def test_digest_ignores_formatting(tmp_path: Path) -> None:
    text = (ROBOTS_DIR / "2r_mixed.yaml").read_text()
    other = tmp_path / "same.yaml"
    other.write_text("# another comment\n" + text.replace("stiffness: 1000", "stiffness: 1e3"))
    assert (
        load_description(other).digest() == load_description(ROBOTS_DIR / "2r_mixed.yaml").digest()
    )
    changed = tmp_path / "changed.yaml"
    changed.write_text(text.replace("stiffness: 1000", "stiffness: 1001"))
    assert load_description(changed).digest() != load_description(other).digest()


def test_expressions_in_description() -> None:
    desc = load_description(ROBOTS_DIR / "2r_mixed.yaml")
    assert desc.simulation.initial_q is not None
    assert desc.simulation.initial_q[0] == pytest.approx(0.2617993877991494, rel=1e-15)
    assert desc.joints[0].link.inertia[2][2] == pytest.approx(10 * 0.25 / 12 + 10 * 0.0025 / 4)
