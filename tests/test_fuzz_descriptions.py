"""Description fuzzing: generated malformed descriptions through the CLI, in-process.

Every case must end with exit code 2 and ONE line naming the file and the key path; nothing
may raise and nothing may be written (``codegen --out`` must not create its folder).
"""

from __future__ import annotations

import copy
import math
import re
import tempfile
from pathlib import Path
from typing import Any

import pytest
import yaml
from helpers import ROBOTS_DIR
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mixedctl.cli import main

PLANAR: dict[str, Any] = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
DH: dict[str, Any] = yaml.safe_load((ROBOTS_DIR / "3r_elbow.yaml").read_text())
NAN, INF = math.nan, math.inf
EVIL = ["__import__('os').system('true')", "pi.real", "abs(-1)", "(lambda: 1)()", "os",
        "1 if 1 else 2", "[1]", "1e", "2 ** 5000", "1/0", "pi pi", "eval('1')"]  # fmt: skip
NUMBER_BAD = [NAN, INF, -INF, "heavy", None, [1.0], {"a": 1}, True, *EVIL]


def _positive_bad() -> list[Any]:
    return [0, -1, -1e-9, 1e300, *NUMBER_BAD]


# (path in the data, key path in the message, invalid values) for both base robots
FIELDS: list[tuple[str, tuple[Any, ...], str, list[Any]]] = [
    ("planar", ("name",), "name", [None, 5, "2arm", "a-b", "double", "", "x" * 80]),
    ("planar", ("kinematics",), "kinematics", ["scara", 1, None, "DH"]),
    (
        "planar",
        ("gravity",),
        "gravity",
        [[0, 0], "down", [0, 0, "x"], [0, 0, NAN], [0, 0, 1e300], [0, 0, 0, 0], None],
    ),
    ("planar", ("model",), "model", ["full", 3, None]),
    ("planar", ("joints",), "joints", [[], {}, "x", None, 3]),
    ("planar", ("joints", 0), "joints[0]", ["j", 1, None, []]),
    ("planar", ("joints", 1, "type"), "joints[1].type", ["ball", 1, None]),
    ("planar", ("joints", 0, "elastic"), "joints[0].elastic", ["yes", 1, None, "true"]),
    ("planar", ("joints", 1, "stiffness"), "joints[1].stiffness", _positive_bad()),
    ("planar", ("joints", 0, "link", "mass"), "joints[0].link.mass", _positive_bad()),
    (
        "planar",
        ("joints", 1, "link", "inertia"),
        "joints[1].link.inertia",
        [-1, NAN, INF, "x", None, [1, 2], *EVIL],
    ),
    ("planar", ("joints", 0, "length"), "joints[0].length", [-1, 1e300, *NUMBER_BAD]),
    ("planar", ("joints", 0, "theta"), "joints[0].theta", [1e300, *NUMBER_BAD]),
    ("planar", ("joints", 1, "motor", "gear_ratio"), "joints[1].motor.gear_ratio", _positive_bad()),
    (
        "planar",
        ("joints", 1, "motor", "rotor_inertia"),
        "joints[1].motor.rotor_inertia",
        [0, -1, *NUMBER_BAD],
    ),
    (
        "planar",
        ("joints", 1, "motor", "rotor_mass"),
        "joints[1].motor.rotor_mass",
        [-1, *NUMBER_BAD],
    ),
    ("planar", ("joints", 1, "motor", "link"), "joints[1].motor.link", [2, -1, "0", 0.5, True]),
    (
        "planar",
        ("joints", 0, "link", "com"),
        "joints[0].link.com",
        [[1, 2, 3, 4], "x", [NAN, 0], [0], None],
    ),
    ("planar", ("simulation", "step"), "simulation.step", [2.0, *_positive_bad()]),
    ("planar", ("simulation", "t_final"), "simulation.t_final", _positive_bad()),
    (
        "planar",
        ("simulation", "initial_q"),
        "simulation.initial_q",
        [[0.1], "x", [NAN, 0], [0, 0, 0], [0, "pi.real"]],
    ),
    ("planar", ("trajectory", "duration"), "trajectory.duration", _positive_bad()),
    ("planar", ("trajectory", "start"), "trajectory.start", [[0], "x", [0, INF]]),
    ("planar", ("trajectory", "order"), "trajectory.order", [0, 21, 2.5, "4", True]),
    ("planar", ("controller", "poles"), "controller.poles", [[], "x", [[1, "a"]], NAN, [[]]]),
    ("planar", ("controller",), "controller", ["x", 1, [1]]),
    (
        "dh",
        ("joints", 0, "link", "inertia"),
        "joints[0].link.inertia",
        [
            [1, 1, 1, 5, 0, 0],
            [0.1, 0.1, 1, 0, 0, 0],
            [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]],
            [1, 2, 3],
            [-1, 1, 1, 0, 0, 0],
            [1, 1, 1, 0, 0, NAN],
        ],
    ),
    ("dh", ("joints", 1, "alpha"), "joints[1].alpha", [1e300, *NUMBER_BAD]),
    ("dh", ("joints", 2, "a"), "joints[2].a", [1e300, *NUMBER_BAD]),
    ("dh", ("joints", 0, "d"), "joints[0].d", [1e300, *NUMBER_BAD]),
]
REQUIRED: list[tuple[str, tuple[Any, ...], str]] = [
    ("planar", ("name",), "name"),
    ("planar", ("kinematics",), "kinematics"),
    ("planar", ("joints",), "joints"),
    ("planar", ("joints", 1, "name"), "joints[1].name"),
    ("planar", ("joints", 0, "type"), "joints[0].type"),
    ("planar", ("joints", 1, "elastic"), "joints[1].elastic"),
    ("planar", ("joints", 1, "stiffness"), "joints[1].stiffness"),
    ("planar", ("joints", 0, "link"), "joints[0].link"),
    ("planar", ("joints", 1, "link", "mass"), "joints[1].link.mass"),
    ("planar", ("joints", 0, "link", "inertia"), "joints[0].link.inertia"),
    ("planar", ("joints", 0, "length"), "joints[0].length"),
    ("planar", ("joints", 1, "motor"), "joints[1].motor"),
    ("planar", ("trajectory", "goal"), "trajectory.goal"),
    ("planar", ("trajectory", "duration"), "trajectory.duration"),
    ("dh", ("joints", 2, "link"), "joints[2].link"),
]
CONTAINERS: list[tuple[str, tuple[Any, ...], str]] = [
    ("planar", (), ""),
    ("planar", ("joints", 0), "joints[0]"),
    ("planar", ("joints", 1, "link"), "joints[1].link"),
    ("planar", ("joints", 1, "motor"), "joints[1].motor"),
    ("planar", ("simulation",), "simulation"),
    ("planar", ("trajectory",), "trajectory"),
    ("dh", ("joints", 0), "joints[0]"),
]


def _base(which: str) -> dict[str, Any]:
    return copy.deepcopy(PLANAR if which == "planar" else DH)


def _node(data: Any, path: tuple[Any, ...]) -> Any:
    for key in path:
        data = data[key]
    return data


@st.composite
def malformed(draw: st.DrawFn) -> tuple[str, str]:
    """(YAML text, expected key path) of a description with exactly one problem."""
    kind = draw(st.sampled_from(["value", "value", "value", "drop", "unknown", "duplicate"]))
    if kind == "value":
        which, path, key, values = draw(st.sampled_from(FIELDS))
        data = _base(which)
        _node(data, path[:-1])[path[-1]] = draw(st.sampled_from(values))
    elif kind == "drop":
        which, path, key = draw(st.sampled_from(REQUIRED))
        data = _base(which)
        del _node(data, path[:-1])[path[-1]]
    elif kind == "unknown":
        which, path, key = draw(st.sampled_from(CONTAINERS))
        data = _base(which)
        name = draw(st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=3, max_size=12))
        allowed = set(_node(data, path))
        if name in allowed or name in {
            "description",
            "stiffness",
            "com",
            "position",
            "axis",
            "link",
            "motor",
            "theta",
            "a",
            "alpha",
            "d",
            "length",
            "order",
            "initial_q",
            "t_final",
            "step",
            "poles",
            "gear_ratio",
            "rotor_mass",
            "rotor_inertia",
            "model",
            "gravity",
            "controller",
            "simulation",
            "trajectory",
        }:
            name = f"zz_{name}"
        _node(data, path)[name] = draw(st.sampled_from([1, "x", None, [1]]))
        key = f"{key}.{name}" if key else name
    else:
        data = _base(draw(st.sampled_from(["planar", "dh"])))
        data["joints"][1]["name"] = data["joints"][0]["name"]
        key = "joints[1].name"
    return yaml.safe_dump(data, allow_unicode=True), key


def _run(text: bytes, key: str | None, capsys: pytest.CaptureFixture[str]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "robot.yaml"
        path.write_bytes(text)
        out = Path(tmp) / "out"
        code = main(["codegen", str(path), "--out", str(out)])
        captured = capsys.readouterr()
        assert code == 2, captured
        assert captured.out == ""
        lines = captured.err.strip().splitlines()
        assert len(lines) == 1, captured.err
        assert lines[0].startswith(f"mixedctl: error: {path}: ")
        if key is not None:  # the key path, or a more precise one below it
            pattern = re.escape(f"{path}: {key}") + r"(\[\d+\]|\.\w+)*: "
            assert re.search(pattern, lines[0]), (key, lines[0])
        assert sorted(p.name for p in Path(tmp).iterdir()) == ["robot.yaml"]  # nothing written


@settings(
    max_examples=320, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(case=malformed())
def test_malformed_descriptions(case: tuple[str, str], capsys: pytest.CaptureFixture[str]) -> None:
    text, key = case
    _run(text.encode(), key, capsys)


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(junk=st.binary(min_size=1, max_size=40), where=st.integers(0, 2000))
def test_non_utf8_bytes(junk: bytes, where: int, capsys: pytest.CaptureFixture[str]) -> None:
    text = (ROBOTS_DIR / "2r_mixed.yaml").read_bytes()
    bad = b"\xff\xfe" + junk
    where = min(where, len(text))
    _run(text[:where] + bad + text[where:], None, capsys)


@pytest.mark.parametrize(
    "text",
    [
        "a: &a [1, 1]\nb: &b [*a, *a]\nc: &c [*b, *b]\nd: &d [*c, *c]\nname: *d\n",  # alias bomb
        "name: &n arm\nkinematics: planar\njoints: []\nother: *n\n",
        "#" * (1 << 20) + "\nname: arm\n",  # over the size limit
        "name: [unclosed\n",
        "- just\n- a list\n",
        "name: !!python/object/apply:os.system ['true']\n",
        "",
    ],
)
def test_hostile_files(text: str, capsys: pytest.CaptureFixture[str]) -> None:
    _run(text.encode(), None, capsys)
