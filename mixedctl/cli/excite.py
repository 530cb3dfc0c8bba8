"""``mixedctl excite ROBOT --out FILE.csv``: an excitation reference for identification."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from ..control.prepare import load, prepare
from ..control.trajectory import dithered
from ..errors import MixedctlError
from ..identify.excite import LIMIT_USE, RATE, design_excitation, measure_reference
from ..identify.spring import spring_dither
from ..model.base_parameters import base_parameters
from ..model.regressor import build_regressor
from .args import EXIT_OK, UsageError, positive
from .outputs import check_output_file, write_output

__all__ = ["register", "run"]


class ExcitationError(MixedctlError):
    """No excitation within the description's limits was found."""


def _csv(names: list[str], times: np.ndarray, points: np.ndarray) -> str:
    """The waypoints as a trajectory CSV (``trajectory: {csv: FILE}``, docs/description.md)."""
    rows = [",".join(["t", *names])]
    rows += [",".join(repr(float(v)) for v in (t, *p)) for t, p in zip(times, points, strict=True)]
    return "\n".join(rows) + "\n"


def run(args: argparse.Namespace) -> int:
    """``mixedctl excite``: design, check, write, report."""
    positive("--duration", args.duration)
    positive("--amplitude", args.amplitude)
    if not 1 <= args.waypoints <= 100:
        raise UsageError("--waypoints: must be from 1 to 100")
    if not 1 <= args.iterations <= 10_000:
        raise UsageError("--iterations: must be from 1 to 10000")
    if args.dither is not None:
        positive("--dither", args.dither)
    out = Path(args.out)
    if out.suffix.lower() != ".csv":
        raise UsageError(f"--out {out}: expected a .csv file (a trajectory's waypoints)")
    check_output_file(out, option="--out")
    loaded = load(args.robot)
    desc = loaded.desc
    if args.dither is not None and not desc.elastic_indices:
        raise UsageError(f"--dither: {args.robot} has no elastic joint (no spring to dither)")
    start = np.asarray(loaded.reference.jet(0.0, 0)[:, 0], dtype=float)
    prep = prepare(args.robot)
    regressor = build_regressor(desc)
    base = base_parameters(desc, regressor)
    design = design_excitation(
        prep.controller, regressor, base, start=start, duration=args.duration,
        waypoints=args.waypoints, amplitude=np.full(desc.n_joints, args.amplitude),
        iterations=args.iterations, seed=args.seed,
    )  # fmt: skip
    if design.worst_limit > 1.0:
        raise ExcitationError(
            f"{args.robot}: no excitation within the limits found: the best demands "
            f"{design.worst_limit:.3g} of a limit (lower --amplitude or raise --duration)"
        )
    names = [j.name for j in desc.joints]
    dither, shaken = None, None
    if args.dither is not None:  # sines on the springs, measured with the path
        dither = spring_dither(prep.controller.model, design.reference, torque=args.dither)
        reference = dithered(design.reference, dither)
        rate = max(RATE, 20.0 * max(dither.frequency))
        shaken = measure_reference(prep.controller, regressor, base, reference, rate=rate)
        if shaken[1] > 1.0:
            raise ExcitationError(
                f"{args.robot}: --dither {args.dither:g}: the dithered excitation demands "
                f"{shaken[1]:.3g} of a limit (lower --dither or --amplitude)"
            )
    write_output(out, _csv(names, design.times, design.points).encode(), option="--out")
    sines = sorted(design.condition_sines)
    data: dict[str, Any] = {
        "name": desc.name,
        "file": str(out),
        "duration": args.duration,
        "waypoints": args.waypoints,
        "condition": design.condition,
        "condition_start": design.condition_start,
        "condition_sines": list(design.condition_sines),
        "sines_limit": list(design.sines_limit),
        "ratio_to_sines": sines[len(sines) // 2] / design.condition,
        "worst_limit": design.worst_limit,
        "ipopt": design.status,
    }
    block = ""
    if dither is not None and shaken is not None:
        shakes = {names[i]: {"frequency": f, "amplitude": a}
                 for i, (f, a) in enumerate(zip(dither.frequency, dither.amplitude, strict=True))
                 if f > 0}  # fmt: skip
        data.update(dither=shakes, condition_dithered=shaken[0], worst_limit_dithered=shaken[1])
        joints = ", ".join(
            f"{k}: {{frequency: {v['frequency']:.6g}, amplitude: {v['amplitude']:.6g}}}"
            for k, v in shakes.items()
        )
        block = f", dither: {{fade: {dither.fade:g}, joints: {{{joints}}}}}"
    if args.json:
        print(json.dumps(data))
        return EXIT_OK
    print(f"{desc.name}: {args.waypoints} waypoints over {args.duration:g} s, written to {out}")
    print(f"  condition number {design.condition:.3g} (random start "
          f"{design.condition_start:.3g}, sums of sines of the same duration and amplitude "
          f"{sines[0]:.3g} .. {sines[-1]:.3g})")  # fmt: skip
    if design.worst_limit > 0:
        print(f"  the limits: at most {design.worst_limit:.0%} of one used (the design may use "
              f"{LIMIT_USE:.0%})")  # fmt: skip
    if shaken is not None:
        print(f"  with the springs' dither: condition number {shaken[0]:.3g}, at most "
              f"{shaken[1]:.0%} of a limit")  # fmt: skip
    print(f"  run it: trajectory: {{csv: {out.name}{block}}} in a copy of {args.robot}")
    return EXIT_OK


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    cmd = sub.add_parser("excite", help="an excitation reference for identification")
    cmd.add_argument("robot", help="robot description (YAML)")
    cmd.add_argument("--out", required=True, metavar="FILE.csv", help="the waypoints' CSV")
    cmd.add_argument("--duration", type=float, default=15.0, help="[s] (default 15)")
    cmd.add_argument("--waypoints", type=int, default=6, help="interior waypoints (default 6)")
    cmd.add_argument("--amplitude", type=float, default=1.0,
                     help="how far a joint may go from the start [rad or m]")  # fmt: skip
    cmd.add_argument("--iterations", type=int, default=30, help="IPOPT's limit (default 30)")
    cmd.add_argument("--seed", type=int, default=1, help="the random start's seed")
    cmd.add_argument("--dither", type=float, metavar="TORQUE",
                     help="add a sine per spring swinging its torque by TORQUE [N m]: a "
                     "torque-sensed arm's stiffness needs it (docs/identification.md)")  # fmt: skip
    cmd.add_argument("--json", action="store_true", help="print one JSON object")
    cmd.set_defaults(func=run)
