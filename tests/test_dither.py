"""A dither on a reference (``control/trajectory.dithered``), as a description's setting.

The sines must be held by the Hermite pieces to the bound the knot spacing is chosen for, the
path must be left as it was, the result must stay at rest at both ends and be continuous at
every knot, and a description's ``trajectory.dither`` must build or be refused in one line.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.control.prepare import load
from mixedctl.control.trajectory import dithered, knots_per_period, through_waypoints
from mixedctl.model.description import Dither

POINTS = np.array([[0, 0], [1.2, -0.8], [-0.6, 1.1], [0.9, 0.4], [0, 0]], dtype=float)


@pytest.mark.parametrize("order", [4, 8])
def test_the_sine_is_held_and_the_path_kept(order: int) -> None:
    path = through_waypoints(points=POINTS, times=[0, 2.5, 5, 7.5, 10], order=order)
    f, a, fade = 2.0, 0.01, 1.0
    ref = dithered(path, Dither(frequency=(0.0, f), amplitude=(0.0, a), fade=fade))
    assert ref.kind == "dithered" and ref.order == order
    t = np.linspace(0.0, 10.0, 20_011)
    got, base = ref.jet(t, order), path.jet(t, order)
    inside = (t > fade) & (t < 10.0 - fade)  # the envelope is 1 there
    w = 2 * math.pi * f
    bound = (2 * math.pi / knots_per_period(order)) ** (2 * order + 2)
    bound /= math.factorial(2 * order + 2)
    assert bound <= 1e-6
    for k in range(3):  # position, velocity, acceleration of the sine
        sine = a * w**k * np.sin(w * t + k * math.pi / 2)
        error = np.abs(got[inside, 1, k] - base[inside, 1, k] - sine[inside]).max()
        assert error <= 10 * bound * a * w**k
    # the undithered joint is its path, to round-off
    assert np.abs(got[:, 0, :3] - base[:, 0, :3]).max() <= 1e-9
    # at rest at both ends, every derivative the order holds
    ends = ref.jet(np.array([0.0, 10.0]), order)
    assert np.all(ends[:, :, 1:] == 0.0)
    assert np.array_equal(ends[:, :, 0], POINTS[[0, -1]])


def test_every_knot_is_continuous_to_round_off() -> None:
    path = through_waypoints(points=POINTS, times=[0, 2.5, 5, 7.5, 10], order=4)
    ref = dithered(path, Dither(frequency=(1.3, 2.0), amplitude=(0.02, 0.01), fade=1.0))
    table = ref.table(4)
    inner = ref.knots[1:-1]
    assert inner.size > 100  # a grid of knots_per_period per period
    eps = 1e-9
    left, right = table.jet(inner - eps), table.jet(inner + eps)
    scale = np.abs(left).max(axis=0) + 1e-300
    # the jump over 2 eps of a smooth function, and no more
    assert np.all(np.abs(left - right) / scale <= 1e-6)


def test_no_dither_is_the_path_itself() -> None:
    path = through_waypoints(points=POINTS, times=[0, 2.5, 5, 7.5, 10], order=4)
    assert dithered(path, Dither(frequency=(0.0, 0.0), amplitude=(0.0, 0.0))) is path
    with pytest.raises(ValueError, match="fade"):
        dithered(path, Dither(frequency=(0.0, 1.0), amplitude=(0.0, 0.1), fade=6.0))


def _robot(tmp_path: Path, dither: object) -> Path:
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    data["trajectory"] = {"waypoints": POINTS.tolist(), "times": [0, 2.5, 5, 7.5, 10],
                          "dither": dither}  # fmt: skip
    path = tmp_path / "2r_dither.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_description_s_dither_builds(tmp_path: Path) -> None:
    dither = {"fade": 0.5, "joints": {"elbow": {"frequency": 3.0, "amplitude": 0.01}}}
    ref = load(_robot(tmp_path, dither)).reference
    assert ref.kind == "dithered"
    t = np.array([5.0 + 1.0 / 12.0])  # a quarter period after a zero of the sine at 5 s
    path = load(_plain(tmp_path)).reference
    assert abs(ref.jet(t, 0)[0, 1, 0] - path.jet(t, 0)[0, 1, 0] - 0.01) < 1e-8


def _plain(tmp_path: Path) -> Path:
    data = yaml.safe_load((ROBOTS_DIR / "2r_mixed.yaml").read_text())
    data["trajectory"] = {"waypoints": POINTS.tolist(), "times": [0, 2.5, 5, 7.5, 10]}
    path = tmp_path / "2r_plain.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(
    ("dither", "message"),
    [
        ({"joints": {"wrist": {"frequency": 1, "amplitude": 0.1}}},
         "trajectory.dither.joints.wrist: unknown key"),
        ({"joints": {"elbow": {"frequency": -1, "amplitude": 0.1}}},
         "trajectory.dither.joints.elbow.frequency"),
        ({"joints": {"elbow": {"frequency": 1}}}, "trajectory.dither.joints.elbow.amplitude"),
        ({"joints": {}}, "trajectory.dither.joints: must name at least one joint"),
        ({"fade": 6, "joints": {"elbow": {"frequency": 1, "amplitude": 0.1}}},
         "trajectory.dither.fade: 6 s: longer than half the move's 10 s"),
        ({"joints": {"elbow": {"frequency": 900, "amplitude": 0.1}}},
         "trajectory.dither.joints.elbow.frequency: 900 Hz over 10 s: more than 20000 pieces"),
        ({"speed": 2, "joints": {"elbow": {"frequency": 1, "amplitude": 0.1}}},
         "trajectory.dither.speed: unknown key"),
    ],
)  # fmt: skip
def test_a_bad_dither_is_one_line(
    tmp_path: Path, dither: object, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["analyze", str(_robot(tmp_path, dither))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
