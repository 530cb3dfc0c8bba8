"""``mixedctl mujoco ROBOT``: the generated controller on MuJoCo's plant, side by side.

The robot is exported as MJCF (``mujoco/mjcf.py``); each controller of the scenario (the
file's, or ideal sensors at 1 kHz without ``--scenario``) runs through the compiled library
against MuJoCo's physics with the scenario's sensors, hold and delay (``mujoco/loop.py``);
the report is ``simulate --scenario``'s table plus when joint limits or the tip contact
acted. ``--video`` renders the first controller's run with the reference as a ghost.
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..control.prepare import build, load_model
from ..errors import DescriptionError, MixedctlError
from ..model.loader import load_description
from ..progress import phases
from ..sampled.inputs import check_sensing
from ..sampled.scenario import Scenario, load_scenario, parse_scenario
from ..sim.budget import check_bytes
from ..sim.rollout import compiled_robot
from ..sim.scenario_run import metrics, periods, scenario_estimator, scenario_table
from .args import CONTROLLER_HELP, EXIT_OK, UsageError, announce, controllers_arg, positive, stem
from .outputs import check_output_file, write_output
from .scenario import check_run_memory, write_log

__all__ = ["check_video_size", "register", "run"]

VIDEO_FPS = 30.0  # mujoco/video.py's defaults
VIDEO_SIZE = (640, 480)


def _scenario(args: argparse.Namespace, n_joints: int) -> Scenario:
    if args.scenario is not None:
        scenario = load_scenario(args.scenario, n_joints=n_joints)
    else:  # ideal sensors at 1 kHz, the description's start and reference
        scenario = parse_scenario({}, "<ideal sensors at 1 kHz>", n_joints=n_joints)
    chosen = controllers_arg(args.controller)
    if chosen is not None:
        scenario = replace(scenario, controllers=chosen, controllers_given=True)
    if args.t_final:
        scenario = replace(scenario, t_final=args.t_final)
    return scenario


def run(args: argparse.Namespace) -> int:
    """``mixedctl mujoco``: export, run on MuJoCo, report (and write the video).

    ``--mjcf`` without ``--video`` or ``--still`` only writes the model (no build, no run).
    """
    positive("--t-final", args.t_final)
    if args.plane is not None and not math.isfinite(args.plane):
        raise UsageError(f"--plane: must be a finite height [m], got {args.plane}")
    for option, value, suffixes in (
        ("--video", args.video, (".mp4", ".gif")),
        ("--still", args.still, (".png",)),
        ("--mjcf", args.mjcf, (".xml",)),
        ("--log", args.log, (".csv",)),
    ):
        if value is not None:
            if Path(value).suffix.lower() not in suffixes:
                raise UsageError(f"{option} {value}: expected a {' or '.join(suffixes)} file")
            check_output_file(Path(value), option=option)
    try:
        from ..mujoco.loop import mujoco_scenario, scenario_mjcf
        from ..mujoco.plant import gl_problem
    except ImportError as exc:  # pragma: no cover - make install has it
        raise MixedctlError(f"mujoco: {exc}; run make install") from None
    desc = load_description(args.robot)
    scenario = _scenario(args, desc.n_joints)
    check_sensing(scenario, desc)
    if scenario.plant is not None:
        why = "MuJoCo's plant is built from the robot's description (mujoco --robot's)"
        raise DescriptionError(scenario.source, "plant", why)
    # what MuJoCo cannot hold or read, before any build
    model = scenario_mjcf(
        desc, scenario, rigid_rotors=args.rigid_rotors, limits=not args.no_limits, plane=args.plane
    )
    if args.mjcf and not (args.video or args.still or args.log):
        return _export(args, desc.name, model.mjcf.xml)
    for k, joint in enumerate(desc.joints):
        if joint.friction is not None and joint.friction.coulomb != 0.0:
            why = (
                "MuJoCo's plant has no smoothed Coulomb friction (its frictionloss is another "
                "model; --mjcf alone exports it)"
            )
            raise DescriptionError(desc.source, f"joints[{k}].friction.coulomb", why)
    if args.video or args.still:
        problem = gl_problem()
        if problem is not None:
            raise UsageError(
                f"{'--video' if args.video else '--still'}: MuJoCo cannot render: {problem}"
            )
    phase = phases(enabled=not args.json)
    loaded = load_model(desc, phase=phase)
    check_run_memory(loaded, scenario)
    if args.video:
        check_video_size(periods(loaded, scenario) * scenario.period, source=scenario.source)
    scenario_estimator(loaded, scenario)
    prep = build(loaded, phase=phase)  # every input checked: the controller, then the library
    announce(prep)
    robot, _ = compiled_robot(prep, out_root=Path(args.out), stem=stem(args.robot), phase=phase)
    with phase(
        f"running {len(scenario.controllers)} controller(s) on MuJoCo at {scenario.rate:g} Hz"
    ):
        runs = mujoco_scenario(
            prep,
            robot,
            scenario,
            rigid_rotors=args.rigid_rotors,
            limits=not args.no_limits,
            plane=args.plane,
            model=model,
        )
    first = next(iter(runs.values()))
    results = [metrics(r.run) for r in runs.values()]
    data: dict[str, Any] = {
        "name": desc.name,
        "plant": "mujoco",
        "scenario": scenario.source,
        "rate_hz": scenario.rate,
        "rigid_rotors": dict(zip([j.name for j in desc.joints], first.mjcf.held, strict=True)),
        "joints": [j.name for j in desc.joints],
        "results": [
            m.as_dict() | {"constraints": runs[m.controller].constraints.as_dict()} for m in results
        ],
    }
    if args.mjcf:
        write_output(Path(args.mjcf), first.mjcf.xml.encode(), option="--mjcf")
        data["mjcf"] = args.mjcf
    if args.log:
        data["log"] = write_log(Path(args.log), desc, scenario, first.run)
    if args.video or args.still:
        from ..mujoco.video import render_frames, still_png, write_video

        with phase("rendering"):
            frames = render_frames(
                desc,
                first,
                option="--video" if args.video else "--still",
                last_only=not args.video,  # a still alone: its last frame only
            )
            if args.video:
                video = write_video(frames, Path(args.video))
                data["video"] = {
                    "path": str(video.path),
                    "frames": video.frames,
                    "fps": video.fps,
                    "controller": first.run.controller,
                }
            if args.still:
                write_output(Path(args.still), still_png(frames[-1]), option="--still")
                data["still"] = args.still
    if args.json:
        print(json.dumps(data))
        return EXIT_OK
    held = ", ".join(f"{k} {v}" for k, v in data["rigid_rotors"].items() if v != "body")
    print(
        f"{desc.name}: on MuJoCo, scenario {scenario.source} at {scenario.rate:g} Hz, "
        f"{max(r.run.t[-1] for r in runs.values()):g} s"
        + (f"; rigid rotors: {held}" if held else "")
    )
    print(scenario_table(results))
    for name, r in runs.items():
        print(f"{name:<10} {r.constraints.summary()}")
    if args.video:
        print(
            f"wrote {data['video']['path']} ({data['video']['frames']} frames, "
            f"{first.run.controller})"
        )
    if args.still:
        print(f"wrote {args.still} (the last frame)")
    if args.mjcf:
        print(f"wrote {args.mjcf}")
    if args.log:
        print(f"wrote {args.log} ({data['log']['rows']} periods, {data['log']['controller']})")
    return EXIT_OK


def _export(args: argparse.Namespace, name: str, xml: str) -> int:
    """Write the MJCF alone (the model MuJoCo's tools run as it is, through its motors)."""
    write_output(Path(args.mjcf), xml.encode(), option="--mjcf")
    if args.json:
        print(json.dumps({"name": name, "mjcf": args.mjcf}))
    else:
        print(f"wrote {args.mjcf} ({name}: MuJoCo's model, driven by its <motor> actuators)")
    return EXIT_OK


def check_video_size(duration: float, *, source: str, fps: float = VIDEO_FPS) -> None:
    """Refuse, before the build, a video of ``duration`` [s] whose frames would not fit.

    The frames are kept until they are encoded (RGB, ``VIDEO_SIZE``), and stacked once more
    for the encoder.

    Raises:
        RunSizeError: one line naming the scenario, the frames and the advice.
    """
    frames = math.floor(duration * fps + 1e-9) + 1
    width, height = VIDEO_SIZE
    check_bytes(
        need=2 * frames * width * height * 3,
        source=source,
        what=f"--video: {frames} frames of {width}x{height}",
        advice="use a shorter run (--t-final)",
    )


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    mj = sub.add_parser(
        "mujoco",
        help="the generated controller on MuJoCo's plant (second, "
        "independent physics engine), with limits, contact and video",
    )
    mj.add_argument("robot", help="robot description (YAML)")
    mj.add_argument(
        "--scenario",
        metavar="FILE",
        help="scenario file (sensors, rate, hold, model errors; default: ideal sensors at 1 kHz)",
    )
    mj.add_argument("--controller", metavar="LIST", help=CONTROLLER_HELP)
    mj.add_argument("--t-final", type=float, help="run length [s] (default: scenario's)")
    mj.add_argument(
        "--video",
        metavar="FILE.mp4",
        help="render the first controller's run (MP4, or GIF by name)",
    )
    mj.add_argument("--still", metavar="FILE.png", help="write the run's last frame as PNG")
    mj.add_argument(
        "--log",
        metavar="FILE.csv",
        help="write what the sensors read and the torques applied, per period, of the first "
        "controller's run (the format: docs/logs.md)",
    )
    mj.add_argument(
        "--mjcf",
        metavar="FILE.xml",
        help="write the MJCF model (with <motor> actuators); alone, without "
        "--video or --still, it only writes the model: no build, no run",
    )
    mj.add_argument(
        "--rigid-rotors",
        choices=("auto", "armature", "equality"),
        default="auto",
        help="how rigid joints' rotors are held: armature (exact where the "
        "rotor's cross term vanishes), a joint equality (soft), or auto: armature "
        "where exact (default)",
    )
    mj.add_argument("--no-limits", action="store_true", help="leave out the joint limits")
    mj.add_argument(
        "--plane",
        type=float,
        metavar="Z",
        help="a plane at height Z [m] (base frame) that the tip touches",
    )
    mj.add_argument("--json", action="store_true", help="print one JSON object")
    mj.add_argument("--out", default="generated", help="where the compiled code lives")
    mj.set_defaults(func=run)
