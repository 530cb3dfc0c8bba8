"""Layer 6: the paper's Section 4 (2R arm, joint 2 elastic), through the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.cli import main


@pytest.fixture(scope="module")
def section4(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    out = tmp_path_factory.mktemp("fig")
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main(
            [
                "simulate",
                str(ROBOTS_DIR / "2r_mixed.yaml"),
                "--json",
                "--out",
                str(out),
                "--plot",
                str(out),
                "--save",
                str(out / "run.npz"),
            ]
        )
    assert code == 0
    data: dict[str, object] = json.loads(buf.getvalue())
    data["out"] = out
    return data


def test_peak_torques_and_deflection(section4: dict[str, object]) -> None:
    peak = np.array(section4["peak_abs_torque"])
    assert peak[0] == pytest.approx(30.0, rel=0.05)  # "about 30 Nm"
    assert peak[1] == pytest.approx(11.0, rel=0.05)  # "about 11 Nm"
    assert section4["max_abs_deflection"] == pytest.approx(7e-3, rel=0.05)  # "about 7e-3 rad"
    on_traj = np.array(section4["peak_abs_torque_after_2s"])
    assert on_traj[0] == pytest.approx(1.0, rel=0.1)  # "about 1 Nm"
    assert on_traj[1] == pytest.approx(0.4, rel=0.1)  # "about 0.4 Nm"


def test_error_recovered_within_one_second(section4: dict[str, object]) -> None:
    at = section4["abs_error_at"]
    assert isinstance(at, dict)
    assert set(at) >= {"0.5", "1.0", "2.0", "10.0"}
    assert max(at["0.5"]) > 1e-2
    assert max(at["1.0"]) < 1e-3
    assert max(at["10.0"]) < 1e-10
    assert section4["t_final"] == 10.0 and section4["steps"] == 100_000
    assert section4["step"] == 1e-4


def test_figures_and_arrays(section4: dict[str, object]) -> None:
    out = section4["out"]
    assert isinstance(out, Path)
    for name in ("trajectories.png", "torques.png", "deflections.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    run = np.load(out / "run.npz")
    assert run["x"].shape == (100_001, 6) and run["xi"].shape == (100_001, 2)
    # the deflection is a scaled, specular copy of the elastic torque (paper's remark)
    corr = np.corrcoef(run["deflection"][1:, 0], run["tau"][1:, 1])[0, 1]
    assert corr < -0.9
