"""Videos and stills of a MuJoCo run: the arm, the reference's tip, the error printed on it.

Frames are rendered offscreen (``MUJOCO_GL=egl`` where there is no display) at the video's
rate from the run's sampled ``qpos``. The reference is the same model posed at ``q_d(t)`` by
``mj_kinematics``: its tip is a translucent green target with its path as green dots, the
arm's tip path red dots; the overlay gives the time, the largest joint error and the
controller. MP4 through imageio's ffmpeg
plugin; an animated GIF where no encoder is available (or asked for by the file name).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..errors import MixedctlError
from ..files import write_file
from ..model.description import RobotDescription
from .loop import MujocoRun
from .plant import gl_problem, load_mujoco

__all__ = ["VideoReport", "encode_video", "render_frames", "still_png", "write_video"]

UInt8Array = NDArray[np.uint8]
FloatArray = NDArray[np.float64]
TRAIL = 90  # dots of the tips' paths kept (3 s at 30 frames per second)


@dataclass(frozen=True)
class VideoReport:
    """What was written.

    Attributes:
        path: the file (``.gif`` in place of ``.mp4`` where no encoder was available).
        frames: number of frames.
        fps: frames per second.
        size: ``(width, height)`` in pixels.
    """

    path: Path
    frames: int
    fps: float
    size: tuple[int, int]


def _camera(mj: Any, model: Any, data: Any) -> Any:
    """A free camera on the base, from the front and above, framing the arm's reach."""
    mj.mj_forward(model, data)
    points = np.concatenate([np.asarray(data.xpos[1:]), np.asarray(data.site_xpos)])
    reach = max(0.3, float(np.linalg.norm(points, axis=1).max(initial=0.0)))
    cam = mj.MjvCamera()
    cam.type = mj.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = [0.0, 0.0, 0.25 * reach if points[:, 2].max() > 0.1 * reach else 0.0]
    cam.distance = 2.6 * reach
    cam.azimuth, cam.elevation = 135.0, -35.0
    return cam


def _overlay(image: UInt8Array, lines: list[str]) -> UInt8Array:
    """The text in the top left corner, on a dark band (Pillow's bitmap font)."""
    from PIL import Image, ImageDraw, ImageFont

    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture, "RGBA")
    size = max(12, image.shape[0] // 28)
    try:
        font: Any = ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1: one size
        font = ImageFont.load_default()
    height = int(size * 1.35) * len(lines) + 10
    draw.rectangle([0, 0, image.shape[1], height], fill=(0, 0, 0, 150))
    for i, line in enumerate(lines):
        draw.text((10, 5 + i * int(size * 1.35)), line, fill=(255, 255, 255, 255), font=font)
    return np.asarray(picture, dtype=np.uint8)


def _markers(
    mj: Any,
    scene: Any,
    *,
    ref_tip: FloatArray,
    ref_path: list[FloatArray],
    tip_path: list[FloatArray],
    radius: float,
) -> None:
    """The reference's tip (a translucent green ball) and both tips' paths (dots)."""
    eye = np.eye(3).ravel()

    def ball(pos: FloatArray, size: float, rgba: tuple[float, ...]) -> None:
        if scene.ngeom >= scene.maxgeom:
            return
        colour = np.array(rgba, dtype=np.float32)
        mj.mjv_initGeom(
            scene.geoms[scene.ngeom],
            int(mj.mjtGeom.mjGEOM_SPHERE),
            np.array([size, 0.0, 0.0]),
            pos,
            eye,
            colour,
        )
        scene.ngeom += 1

    for pos in ref_path[-TRAIL:]:
        ball(pos, 0.9 * radius, (0.1, 0.8, 0.25, 0.9))
    for pos in tip_path[-TRAIL:]:
        ball(pos, 0.6 * radius, (0.9, 0.15, 0.1, 0.9))
    ball(ref_tip, 3.2 * radius, (0.1, 0.9, 0.3, 0.35))


def render_frames(
    desc: RobotDescription,
    run: MujocoRun,
    *,
    fps: float = 30.0,
    width: int = 640,
    height: int = 480,
    title: str | None = None,
    option: str = "--video",
    last_only: bool = False,
) -> list[UInt8Array]:
    """The run's frames at ``fps`` (the first sample, then every ``1/fps`` s).

    ``last_only``: only the last frame is rendered (a still: the tip's paths are traced
    through every frame's time all the same).

    Raises:
        MixedctlError: no GL to render with (``option`` named).
    """
    mj = load_mujoco()
    problem = gl_problem()
    if problem is not None:
        raise MixedctlError(f"{option}: MuJoCo cannot render: {problem}")
    model = mj.MjModel.from_xml_string(run.mjcf.xml)
    data, posed = mj.MjData(model), mj.MjData(model)  # the arm, and the arm posed at q_d
    try:
        with warnings.catch_warnings():  # GLFW warns before it fails: the error says it once
            warnings.simplefilter("ignore")
            renderer = mj.Renderer(model, height, width)
    except Exception as exc:  # GLFW or EGL: no usable GL context
        reason = " ".join(str(exc).split())[:160]
        raise MixedctlError(
            f"{option}: MuJoCo cannot render here ({reason}); without a display set "
            "MUJOCO_GL=egl before mujoco is first imported (make install provides EGL)"
        ) from None
    t, q_des, err = run.run.t, run.run.q_des, np.abs(run.run.error)
    data.qpos[:] = run.qpos[0]
    camera = _camera(mj, model, data)
    jnt = model.joint
    links = [int(jnt(name).qposadr[0]) for name in run.mjcf.link_joints]
    period = float(t[1] - t[0]) if t.size > 1 else 1.0
    count = max(1, math.floor(float(t[-1]) * fps + 1e-9) + 1)
    frames = []
    ref_path: list[FloatArray] = []
    tip_path: list[FloatArray] = []
    for f in range(count):
        k = min(round(f / fps / period), t.size - 1)
        data.qpos[:] = run.qpos[k]
        mj.mj_kinematics(model, data)
        posed.qpos[:] = run.qpos[k]
        posed.qpos[links] = q_des[k]  # the rotors' angles do not move the tip
        mj.mj_kinematics(model, posed)
        ref_tip, tip = posed.site_xpos[0].copy(), data.site_xpos[0].copy()
        ref_path.append(ref_tip)
        tip_path.append(tip)
        if last_only and f < count - 1:
            continue
        renderer.update_scene(data, camera=camera)
        _markers(
            mj,
            renderer.scene,
            ref_tip=ref_tip,
            ref_path=ref_path,
            tip_path=tip_path,
            radius=float(model.site_size[0, 0]),
        )
        image = np.asarray(renderer.render(), dtype=np.uint8)
        lines = [
            title or f"{desc.name}: {run.run.controller} controller on MuJoCo",
            f"t = {t[k]:5.2f} s   max |q_d - q| = {err[k].max():.2e}",
            "green: the reference's tip and path, red: the arm's",
        ]
        frames.append(_overlay(image, lines))
    renderer.close()
    return frames


def encode_video(frames: list[UInt8Array], *, fps: float, gif: bool = False) -> tuple[bytes, str]:
    """The frames as MP4 (H.264 through imageio's ffmpeg), or GIF.

    Returns the bytes and their suffix (``.gif`` where ``gif`` is asked for or no encoder is
    available).
    """
    import imageio.v3 as iio

    stack = np.stack(frames)
    if not gif:
        try:
            data = iio.imwrite(
                "<bytes>",
                stack,
                extension=".mp4",
                plugin="FFMPEG",
                fps=fps,
                codec="libx264",
                quality=7,
                pixelformat="yuv420p",
            )
            return bytes(data), ".mp4"
        except (ImportError, RuntimeError, ValueError, OSError):  # no ffmpeg: an animation
            pass
    data = iio.imwrite("<bytes>", stack, extension=".gif", duration=1000.0 / fps, loop=0)
    return bytes(data), ".gif"


def write_video(frames: list[UInt8Array], path: Path, *, fps: float = 30.0) -> VideoReport:
    """Write ``frames`` as MP4 (GIF for a ``.gif`` name, or where no encoder is available).

    Atomic (``files.write_file``): nothing half-written.

    Raises:
        MixedctlError: the file cannot be written.
    """
    data, suffix = encode_video(frames, fps=fps, gif=Path(path).suffix.lower() == ".gif")
    target = Path(path) if Path(path).suffix.lower() == suffix else Path(path).with_suffix(suffix)
    try:
        write_file(target, data)
    except OSError as exc:
        raise MixedctlError(f"--video {path}: cannot write: {exc.strerror or exc}") from None
    height, width = frames[0].shape[:2]
    return VideoReport(path=target, frames=len(frames), fps=fps, size=(width, height))


def still_png(frame: UInt8Array) -> bytes:
    """One frame as PNG bytes."""
    import io

    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(frame).save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()
