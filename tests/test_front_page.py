"""The README's pictures come from the commands it shows, and still match them.

Each committed picture in ``docs/images/`` is regenerated here by its command; the two must
have the same size and content (mean absolute difference under 1 of 255 per channel, and
under 0.5 % of the pixels off by more than 32: room for a font's anti-aliasing, not for
another figure). ``make pictures`` rewrites them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from helpers import ROBOTS_DIR

from mixedctl.cli import main

ROOT = ROBOTS_DIR.parent
IMAGES = ROOT / "docs" / "images"


def _pixels(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"), dtype=float)


def assert_same_picture(made: Path, committed: Path) -> None:
    a, b = _pixels(made), _pixels(committed)
    assert a.shape == b.shape, (committed.name, a.shape, b.shape)
    diff = np.abs(a - b)
    assert diff.mean() < 1.0, (committed.name, diff.mean())
    assert (diff.max(axis=2) > 32).mean() < 0.005, committed.name


def test_the_readme_shows_its_pictures_and_commands() -> None:
    readme = (ROOT / "README.md").read_text()
    for name in ("paper_figure1.png", "real_loop_2r.png", "ur5_mujoco.png"):
        assert f"(docs/images/{name})" in readme and (IMAGES / name).is_file()
    robot = "mixedctl simulate robots/2r_mixed.yaml"
    for command in (f"{robot} --plot figures/2r",
                    f"{robot} --scenario scenarios/1khz_encoders.yaml",
                    "mixedctl mujoco robots/ur5_mixed.yaml --video ur5.mp4"):  # fmt: skip
        assert command in readme, command


def test_paper_figure_and_real_loop_pictures(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = str(tmp_path / "gen")
    robot = str(ROBOTS_DIR / "2r_mixed.yaml")
    assert main(["simulate", robot, "--plot", str(tmp_path / "fig"), "--out", out]) == 0
    assert_same_picture(tmp_path / "fig" / "trajectories.png", IMAGES / "paper_figure1.png")
    scenario = str(ROOT / "scenarios" / "1khz_encoders.yaml")
    assert main(["simulate", robot, "--scenario", scenario, "--plot", str(tmp_path / "real"),
                 "--out", out]) == 0  # fmt: skip
    assert_same_picture(tmp_path / "real" / "scenario_error.png", IMAGES / "real_loop_2r.png")
    capsys.readouterr()


def test_ur5_mujoco_still(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The README's MuJoCo picture (``make pictures``); the video's frames are tested on the
    2R (``test_mujoco_command.py``: the same renderer, a third of the frames)."""
    pytest.importorskip("mujoco", reason="MuJoCo is installed by make install")
    still = tmp_path / "ur5.png"
    args = ["mujoco", str(ROBOTS_DIR / "ur5_mixed.yaml"), "--still", str(still), "--out",
            str(tmp_path / "gen")]  # fmt: skip
    assert main(args) == 0
    assert "no joint limit or contact was active" in capsys.readouterr().out
    assert_same_picture(still, IMAGES / "ur5_mujoco.png")
