"""``mixedctl mujoco``: the report, the MJCF, the video (frames counted and compared), bad input."""

from __future__ import annotations

import gc
import itertools
import json
import re
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers import ROBOTS_DIR

pytest.importorskip("mujoco", reason="MuJoCo is installed by make install")
pytest.importorskip("imageio_ffmpeg", reason="imageio[ffmpeg] is installed by make install")

from mixedctl.cli import main


def _decoded(path: Path) -> list[np.ndarray]:
    """Every frame of the MP4, decoded by ffmpeg (imageio-ffmpeg's reader)."""
    import imageio_ffmpeg

    with warnings.catch_warnings():  # its reader leaves ffmpeg's pipes to the collector
        warnings.simplefilter("ignore", ResourceWarning)
        reader = imageio_ffmpeg.read_frames(str(path))
        meta = next(reader)
        width, height = meta["size"]
        frames = [np.frombuffer(b, np.uint8).reshape(height, width, 3).astype(float)
                  for b in reader]  # fmt: skip
        reader.close()
        gc.collect()
    return frames


def test_mujoco_command_reports_and_writes_a_video(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    video, mjcf = tmp_path / "arm.mp4", tmp_path / "arm.xml"
    args = ["mujoco", str(ROBOTS_DIR / "2r_mixed.yaml"), "--t-final", "1", "--json",
            "--video", str(video), "--mjcf", str(mjcf), "--out", str(tmp_path / "gen")]  # fmt: skip
    assert main(args) == 0
    data: dict[str, Any] = json.loads(capsys.readouterr().out)
    assert data["plant"] == "mujoco" and data["rigid_rotors"] == {"shoulder": "armature",
                                                                  "elbow": "body"}  # fmt: skip
    (result,) = data["results"]
    assert result["controller"] == "exact" and result["diverged_at"] is None
    assert result["constraints"]["contact_periods"] == 0
    assert data["video"]["frames"] == 31 and data["video"]["path"] == str(video)
    assert "<mujoco" in mjcf.read_text() and 'name="rotor_elbow"' in mjcf.read_text()
    frames = _decoded(video)
    assert len(frames) == 31 and frames[0].shape == (480, 640, 3)
    moved = [np.abs(b - a).mean() for a, b in itertools.pairwise(frames)]
    assert min(moved) > 0.0  # the arm moves and the overlay's clock runs in every frame
    assert np.abs(frames[-1] - frames[0]).mean() > 1.0


def test_mujoco_text_report(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args = ["mujoco", str(ROBOTS_DIR / "2r_mixed.yaml"), "--t-final", "0.2", "--controller",
            "exact,rigid", "--out", str(tmp_path / "gen")]  # fmt: skip
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "on MuJoCo" in out and "rigid rotors: shoulder armature" in out
    assert out.count("no joint limit or contact was active") == 2


@pytest.mark.parametrize(
    ("robot", "extra", "message"),
    [
        ("5r_no_transverse.yaml", [], "joints[0].motor.rotor_transverse_inertia"),
        ("2r_mixed.yaml", ["--video", "clip.txt"], "--video"),
        ("2r_mixed.yaml", ["--mjcf", "model.json"], "--mjcf"),
    ],
)
def test_mujoco_bad_input_is_one_line(
    robot: str, extra: list[str], message: str, tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:  # fmt: skip
    out = tmp_path / "gen"
    extra = [str(tmp_path / e) if e.endswith((".txt", ".json")) else e for e in extra]
    path = ROBOTS_DIR / robot
    if robot == "5r_no_transverse.yaml":  # the 5R as it was before the key
        text = (ROBOTS_DIR / "5r_mixed.yaml").read_text()
        path = tmp_path / robot
        path.write_text(re.sub(r", rotor_transverse_inertia: [0-9.e+-]+", "", text))
    assert main(["mujoco", str(path), "--t-final", "0.1", "--out", str(out), *extra]) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert captured.out == "" and len(lines) == 1 and message in lines[0], lines
    assert not list(tmp_path.glob("clip*")) and not list(tmp_path.glob("model*"))
