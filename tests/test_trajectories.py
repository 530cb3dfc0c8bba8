"""References: exact at every order (against ``fractions``), waypoints, timing, bad input."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.cli import main
from mixedctl.control.bernstein import SUBDIVISIONS
from mixedctl.control.timing import derivative_peaks, time_waypoints
from mixedctl.control.trajectory import Reference, rest_to_rest, through_waypoints
from mixedctl.errors import DescriptionError
from mixedctl.model.loader import load_description


def exact_jet(ref: Reference, t: float, d: int) -> list[Fraction]:
    """``q_d^(d)(t)`` per joint in rational arithmetic, from the exact coefficients."""
    knots = [Fraction(float(k)) for k in ref.knots]
    tt = min(max(Fraction(t), knots[0]), knots[-1])
    p = max(k for k in range(len(knots) - 1) if knots[k] <= tt) if tt < knots[-1] else len(
        knots) - 2  # fmt: skip
    width = knots[p + 1] - knots[p]
    u = (tt - knots[p]) / width
    n = ref.degree
    out = []
    for i in range(len(ref.coefficients[0][0])):
        c = [row[i] for row in ref.coefficients[p]]
        for _ in range(d):
            c = [c[k + 1] - c[k] for k in range(len(c) - 1)]
        m = n - d
        value = sum(c[k] * math.comb(m, k) * u**k * (1 - u) ** (m - k) for k in range(m + 1))
        held = d > 0 and not (knots[0] < Fraction(t) < knots[-1])
        out.append(Fraction(0) if held else value * math.perm(n, d) / width**d)
    return out


def _times(ref: Reference, rng: np.random.Generator) -> list[float]:
    """Knots, sub-piece boundaries and middles, random points, and outside."""
    times = [float(ref.knots[0]) - 0.5, float(ref.knots[-1]) + 0.5]
    for a, b in zip(ref.knots[:-1], ref.knots[1:], strict=True):
        for k in range(2 * SUBDIVISIONS + 1):
            times.append(float(a + (b - a) * k / (2 * SUBDIVISIONS)))
        times += list(rng.uniform(a, b, 12))
    return times


def _check_exact(ref: Reference, length: int, rng: np.random.Generator, tol: float) -> float:
    table = ref.table(length)
    times = _times(ref, rng)
    got = table.jet(np.array(times))
    worst = 0.0
    for d in range(length + 1):
        exact = np.array([[float(v) for v in exact_jet(ref, t, d)] for t in times])
        scale = np.abs(exact).max(axis=0)
        scale = np.where(scale > 0, scale, 1.0)
        rel = float((np.abs(got[:, :, d] - exact) / scale).max())
        worst = max(worst, rel)
        assert rel <= tol, (d, rel)
    return worst


@pytest.mark.parametrize("duration", [4.0, 1.0, 0.37])
def test_rest_to_rest_degree_33_exact_at_every_order(
    duration: float, rng: np.random.Generator
) -> None:
    """L = 16 (the 7-joint all-elastic arm): each derivative to 1e-13 of its own scale."""
    ref = rest_to_rest(start=[0.0, -0.4, 1.2], goal=[0.3, 0.9, 1.2 - 1e-3], duration=duration,
                       order=16)  # fmt: skip
    assert _check_exact(ref, 16, rng, 1e-13) < 1e-14  # measured: about 2e-15


def test_waypoint_reference_exact_at_every_order(rng: np.random.Generator) -> None:
    ref = through_waypoints(points=[[0, 0.2], [0.5, 0.1], [0.3, 0.6], [1.0, 0.6], [0.2, -0.1]],
                            times=[0.0, 0.8, 1.3, 2.9, 3.5], order=12)  # fmt: skip
    _check_exact(ref, 12, rng, 1e-13)


def test_waypoints_continuous_at_knots_and_at_rest_at_ends() -> None:
    order = 9
    ref = through_waypoints(points=[[0, 1], [0.5, 0.8], [0.7, 1.5], [0.2, 1.5]],
                            times=[0.5, 1.0, 2.2, 3.0], order=order)  # fmt: skip
    n = ref.degree
    for p in range(len(ref.coefficients) - 1):
        wl = Fraction(float(ref.knots[p + 1])) - Fraction(float(ref.knots[p]))
        wr = Fraction(float(ref.knots[p + 2])) - Fraction(float(ref.knots[p + 1]))
        for d in range(order + 1):  # derivative d at the end of piece p = at the start of p+1
            left, right = list(ref.coefficients[p]), list(ref.coefficients[p + 1])
            for _ in range(d):
                left = [tuple(b - a for a, b in zip(x, y, strict=True))
                        for x, y in itertools.pairwise(left)]  # fmt: skip
                right = [tuple(b - a for a, b in zip(x, y, strict=True))
                         for x, y in itertools.pairwise(right)]  # fmt: skip
            scale_l, scale_r = math.perm(n, d) / wl**d, math.perm(n, d) / wr**d
            assert [v * scale_l for v in left[-1]] == [v * scale_r for v in right[0]], (p, d)
    for t in (float(ref.knots[0]), float(ref.knots[-1])):
        for d in range(1, order + 1):
            assert exact_jet(ref, t, d) == [0, 0]
    jet = ref.jet(np.array([0.0, 0.5, 3.0, 4.0]), order)
    assert np.all(jet[:, :, 1:] == 0.0)
    np.testing.assert_array_equal(jet[-1, :, 0], [0.2, 1.5])  # the goal to the last bit


def test_waypoint_shape() -> None:
    """A straight line between equal slopes; no overshoot past a turning waypoint."""
    line = through_waypoints(points=[[0.0], [1.0], [2.0], [3.0]], times=[0, 1, 2, 3], order=6)
    t = np.linspace(1.0, 2.0, 101)
    np.testing.assert_allclose(line.jet(t, 1)[:, 0, 0], t, rtol=0, atol=1e-14)
    np.testing.assert_allclose(line.jet(t, 1)[:, 0, 1], 1.0, rtol=0, atol=1e-13)
    turn = through_waypoints(points=[[0.0], [1.0], [-0.5], [0.2]], times=[0, 1, 1.5, 3], order=8)
    q = turn.jet(np.linspace(0, 3, 3001), 0)[:, 0, 0]
    assert q.max() <= 1.0 + 1e-12 and q.min() >= -0.5 - 1e-12


def test_time_scaling_is_exact(rng: np.random.Generator) -> None:
    ref = through_waypoints(points=[[0, 0.2], [0.5, 0.1], [0.3, 0.6]], times=[0, 1, 2], order=6)
    slow = ref.time_scaled(2.5)
    for t in rng.uniform(0, 2, 5):
        a, b = ref.jet(t, 6), slow.jet(2.5 * t, 6)
        np.testing.assert_allclose(b, a / 2.5 ** np.arange(7), rtol=1e-12, atol=1e-14)


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def _robot(tmp_path: Path, trajectory: str, limits: str = "", extra: str = "") -> Path:
    text = (ROBOTS_DIR / "2r_mixed.yaml").read_text()
    text = text[: text.index("trajectory:")] + trajectory
    if limits:
        text = text.replace("    elastic: false\n", f"    elastic: false\n    limits: {limits}\n")
        text = text.replace("    stiffness: 1000\n", f"    stiffness: 1000\n    limits: {limits}\n")
    for name, body in [("moves.csv", extra)] if extra else []:
        _write(tmp_path / name, body)
    return _write(tmp_path / "arm.yaml", text)


def test_waypoints_timed_by_limits(tmp_path: Path) -> None:
    path = _robot(tmp_path, "trajectory:\n  waypoints: [[0, 0], [0.5, -0.2], [1.0, 0.4]]\n",
                  limits="{velocity: 0.8, acceleration: 2.0}")  # fmt: skip
    desc = load_description(path)
    times = time_waypoints(desc, 4)
    ref = through_waypoints(points=desc.trajectory.waypoints, times=times, order=4)  # type: ignore[union-attr]
    table = ref.table(2)
    ratio = max(np.max(derivative_peaks(table, 1) / 0.8),
                np.sqrt(np.max(derivative_peaks(table, 2) / 2.0)))  # fmt: skip
    assert ratio == pytest.approx(1.0, rel=1e-9)


def test_csv_waypoints(tmp_path: Path) -> None:
    path = _robot(
        tmp_path,
        "trajectory:\n  csv: moves.csv\n",
        extra="t, elbow, shoulder\n0, 0, 0\n1.5, 0.2, pi/4\n3, -0.1, 0.5\n",
    )
    desc = load_description(path)
    traj = desc.trajectory
    assert traj is not None and traj.times == (0.0, 1.5, 3.0)
    assert traj.waypoints[1] == (math.pi / 4, 0.2)  # columns in joint order
    assert traj.source == str(tmp_path / "moves.csv")


BAD = [
    ("trajectory:\n  waypoints: [[0, 0], [1, 1]]\n  times: [0, 2, 1]\n", "",
     "arm.yaml: trajectory.times: must have 2 entries"),
    ("trajectory:\n  waypoints: [[0, 0], [1, 1], [2, 2]]\n  times: [0, 2, 1]\n", "",
     "arm.yaml: trajectory.times[2]: must exceed the previous time"),
    ("trajectory:\n  waypoints: [[0, 0], [1, 1, 1]]\n  times: [0, 1]\n", "",
     "arm.yaml: trajectory.waypoints[1]: must have 2 entries"),
    ("trajectory:\n  waypoints: [[0, 0]]\n  times: [0]\n", "",
     "arm.yaml: trajectory.waypoints: must be a list of 2 to 1000"),
    ("trajectory:\n  waypoints: [[0, 0], [2, 1]]\n  times: [0, 1]\n", "{lower: -1, upper: 1.5}",
     "arm.yaml: trajectory.waypoints[1]: shoulder = 2 is above its upper limit 1.5"),
    ("trajectory:\n  start: [0, 0]\n  goal: [-2, 0]\n  duration: 1\n", "{lower: -1, upper: 1}",
     "arm.yaml: trajectory.goal: shoulder = -2 is below its lower limit -1"),
    ("trajectory:\n  start: [0, 0]\n  waypoints: [[0, 0], [1, 1]]\n", "",
     "arm.yaml: trajectory: give exactly one of"),
    ("trajectory:\n  waypoints: [[0, 0], [1, 1]]\n", "",
     "arm.yaml: joints[0].limits: shoulder moves between the waypoints"),
    ("trajectory:\n  waypoints: [[0, 0], [0, 0], [1, 1]]\n", "{velocity: 1}",
     "arm.yaml: waypoints 0 and 1: are equal"),
    ("trajectory:\n  csv: moves.csv\n", "t, shoulder\n0, 0\n1, 1\n",
     "moves.csv: row 1: header must be t (optional) and every joint name once"),
    ("trajectory:\n  csv: moves.csv\n", "t, shoulder, elbow\n0, 0, 0\n1, 1\n",
     "moves.csv: row 3: expected 3 values, got 2"),
    ("trajectory:\n  csv: moves.csv\n", "t, shoulder, elbow\n0, 0, 0\n1, x, 1\n",
     "moves.csv: row 3, column shoulder:"),
    ("trajectory:\n  csv: moves.csv\n", "t, shoulder, elbow\n0, 0, 0\n0, 1, 1\n",
     "moves.csv: column t[1]: must exceed the previous time"),
    ("trajectory:\n  csv: moves.csv\n", "t, shoulder, elbow\n0, 0, 0\n",
     "moves.csv: needs 2 to 1000 waypoint rows, got 1"),
    ("trajectory:\n  csv: missing.csv\n", "",
     "arm.yaml: trajectory.csv: cannot read"),
    ("trajectory:\n  csv: moves.csv\n", 'shoulder, elbow\n"0, 0\n1, 1\n',
     "moves.csv: row 3: malformed CSV: unexpected end of data"),
    ("trajectory:\n  waypoints: [[0, 0], [1, 1]]\n  times: [0, 1]\n", "{velocity: -1}",
     "arm.yaml: joints[0].limits.velocity: must be > 0"),
    ("trajectory:\n  waypoints: [[0, 0], [1, 1]]\n  times: [0, 1]\n", "{deflection: 0.1}",
     "arm.yaml: joints[0].limits.deflection: only an elastic joint has a deflection"),
]  # fmt: skip


@pytest.mark.parametrize(("trajectory", "second", "message"), BAD)
def test_bad_trajectory_input(
    trajectory: str, second: str, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    csv_text = second if "csv" in trajectory else ""
    limits = "" if "csv" in trajectory else second
    path = _robot(tmp_path, trajectory, limits=limits, extra=csv_text)
    assert main(["simulate", str(path), "--out", str(tmp_path / "gen")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
    assert "Traceback" not in err[0]
    assert not (tmp_path / "gen").exists()  # nothing half-written


def test_bad_csv_bytes(tmp_path: Path) -> None:
    path = _robot(tmp_path, "trajectory:\n  csv: moves.csv\n")
    (tmp_path / "moves.csv").write_bytes(b"t, shoulder, elbow\n0, 0, \xff\n")
    with pytest.raises(DescriptionError, match=r"moves\.csv: not UTF-8"):
        load_description(path)


def test_urdf_limits_and_sidecar_overrides(tmp_path: Path) -> None:
    desc = load_description(ROBOTS_DIR / "ur5_mixed.yaml")
    lim = desc.joints[0].limits
    assert lim is not None and lim.torque == 150.0 and lim.velocity == 3.15
    assert lim.lower == pytest.approx(-2 * math.pi) and lim.deflection is None
    text = (ROBOTS_DIR / "ur5_mixed.yaml").read_text()
    assert "shoulder_lift_joint:" in text
    text = text.replace("  shoulder_lift_joint: {", "  shoulder_lift_joint: {limits: {torque: 90, "
                        "deflection: 0.02}, ", 1)  # fmt: skip
    (tmp_path / "urdf").symlink_to(ROBOTS_DIR / "urdf")
    path = tmp_path / "ur5.yaml"
    path.write_text(text)
    joint = load_description(path).joints[1]
    assert joint.limits is not None
    assert (joint.limits.torque, joint.limits.deflection, joint.limits.velocity) == (90, 0.02, 3.15)
