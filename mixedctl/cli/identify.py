"""``mixedctl identify ROBOT --log FILE.csv``: the robot's parameters from a real loop's log."""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from ..identify.consistent import consistent_parameters
from ..identify.jets import IdentificationError, Motion, motion_from_log
from ..identify.kernel import SparseColumns, regressor_columns
from ..identify.least_squares import Estimate, estimate_base, filtered_system
from ..identify.sensed import compliance, estimate_sensed
from ..identify.spring import (
    DITHER_FRACTION,
    MAX_DITHER_HZ,
    SAMPLES,
    SHARE_NEEDED,
    natural_frequencies,
    spring_share,
)
from ..identify.writeback_urdf import identified_files, identified_paths
from ..model.base_parameters import BaseParameters, base_parameters
from ..model.description import RobotDescription
from ..model.dynamics import build_dynamics
from ..model.loader import load_description
from ..model.regressor import Regressor, build_regressor
from ..sampled.log import LoopLog, read_log
from ..sampled.rosbag_log import is_bag, read_bag
from .args import EXIT_OK, UsageError, positive
from .outputs import check_output_file, write_output

__all__ = ["register", "run"]

WEAK = 0.1  # a base parameter whose deviation is over this fraction of it is named weak
TOLD = 0.01  # a torque-sensed stiffness told less well than this gets the dither's hint


def _cut(motion: Motion, holdout: float) -> int:
    """The first sample of the last ``holdout`` of the motion (kept out to validate on)."""
    return round(motion.t.size * (1.0 - holdout))


def _split(motion: Motion, cut: int) -> tuple[Motion, Motion]:
    """The motion's samples before ``cut`` and from it."""
    return motion.rows(slice(0, cut)), motion.rows(slice(cut, None))


def _validation(
    regressor: Regressor,
    base: BaseParameters,
    motion: Motion,
    value: np.ndarray,
    columns: SparseColumns,
) -> dict[str, Any]:
    """Predicted against measured torques on ``motion``, per equation.

    The error's RMS and its ratio to the terms' (an elastic joint's link equation balances
    inertia against the spring with no torque applied).
    """
    y, measured, _ = filtered_system(regressor, base, motion, columns=columns)
    terms = y * value[None, None, :]
    error = terms.sum(axis=2) - measured
    rms = np.sqrt(np.mean(error**2, axis=0))
    size = np.sqrt(np.mean(np.sum(terms**2, axis=2), axis=0))
    return {"rms": rms.tolist(), "relative": (rms / np.maximum(size, 1e-300)).tolist()}


def _equations(desc: RobotDescription) -> list[str]:
    return [f"link {j.name}" for j in desc.joints] + [
        f"motor {desc.joints[i].name}" for i in desc.elastic_indices
    ]


def _report(estimate: Estimate, extra: dict[str, Any]) -> dict[str, Any]:
    return {
        "base": [
            {"name": n, "value": float(v), "std": float(s)}
            for n, v, s in zip(estimate.names, estimate.value, estimate.std, strict=True)
        ],
        "condition": estimate.condition,
        "samples": estimate.samples,
        **extra,
    }


def _log(args: argparse.Namespace, desc: RobotDescription) -> LoopLog:
    """``--log``: a CSV file, or a rosbag2 read through ``--topics``."""
    path = Path(args.log)
    if not is_bag(path):
        if args.topics is not None:
            raise UsageError(f"--topics: only for a rosbag2 log; {path} is a CSV file")
        return read_log(path, desc, rate=args.rate)
    if args.topics is None:
        raise UsageError(f"--log {path}: a rosbag2 log needs --topics (docs/logs.md)")
    return read_bag(path, desc, topics=Path(args.topics), rate=args.rate)


def _write(
    args: argparse.Namespace, desc: RobotDescription, pi: np.ndarray, names: tuple[str, ...]
) -> None:
    """The identified description (and URDF), loaded from a private folder before written."""
    files = identified_files(Path(args.robot), desc, pi, names, out=Path(args.out))
    with tempfile.TemporaryDirectory(prefix="mixedctl-identified-") as tmp:
        for path, data in files.items():
            (Path(tmp) / path.name).write_bytes(data)
        load_description(Path(tmp) / Path(args.out).name)  # builds before it is written
    for path, data in files.items():  # the URDF first: the description names it
        write_output(path, data, option="--out")


def _springs(
    desc: RobotDescription, motion: Motion, estimate: Estimate
) -> dict[str, dict[str, float]]:
    """What tells each torque-sensed spring's stiffness (``identify/spring.py``).

    Its relative deviation, the share of the link equation that tells it, its natural
    frequency along the log and the dither's that would raise the share [Hz].
    """
    share = spring_share(motion, compliance(estimate))
    every = max(1, motion.t.size // SAMPLES)
    natural = natural_frequencies(build_dynamics(desc), motion.z[::every, : desc.n_joints])
    relative = {n: s / abs(v) for n, v, s in zip(estimate.names, estimate.value, estimate.std,
                                                 strict=True)}  # fmt: skip
    return {
        desc.joints[i].name: {
            "deviation": relative[f"{desc.joints[i].name}.stiffness"],
            "share": float(share[col]),
            "natural_hz": float(natural[col]),
            "dither_hz": min(DITHER_FRACTION * float(natural[col]), MAX_DITHER_HZ),
        }
        for col, i in enumerate(desc.elastic_indices)
    }


def run(args: argparse.Namespace) -> int:
    """``mixedctl identify``: base parameters, a consistent description, a report."""
    positive("--cutoff", args.cutoff)
    if not 0.0 < args.holdout < 0.5:
        raise UsageError("--holdout: must lie between 0 and 0.5 (the part left to validate)")
    desc = load_description(args.robot)
    outputs = [] if args.out is None else identified_paths(desc, Path(args.out))
    for path in outputs:
        check_output_file(path, option="--out")
    positive("--rate", args.rate)
    log = _log(args, desc)
    motion = motion_from_log(log, desc, source=args.log, cutoff_hz=args.cutoff)
    cut = _cut(motion, args.holdout)
    fit, held = _split(motion, cut)
    if held.t.size <= 2 * held.edge + 10 or fit.t.size <= 2 * fit.edge + 10:
        raise IdentificationError(f"{args.log}: too short to hold {args.holdout:g} of it out")
    regressor = build_regressor(desc)
    base = base_parameters(desc, regressor)
    springs: dict[str, dict[str, float]] = {}
    if motion.sensed is None:  # one compiled evaluation for both parts
        columns = regressor_columns(regressor, base.independent, motion.z, motion.zd, motion.zdd)
        estimate = estimate_base(regressor, base, fit, source=args.log,
                                 columns=columns.take(slice(0, cut)))  # fmt: skip
        held_columns = columns.take(slice(cut, None))
    else:  # the held-out part's link positions from the identified compliance
        estimate = estimate_sensed(regressor, base, fit, source=args.log)
        held = held.at(compliance(estimate))
        held_columns = regressor_columns(regressor, base.independent, held.z, held.zd, held.zdd)
        springs = _springs(desc, motion, estimate)
    consistent = consistent_parameters(
        desc, base, value=estimate.value, covariance=estimate.covariance, source=args.log
    )
    names = regressor.names
    at = {name: k for k, name in enumerate(names)}
    extra: dict[str, Any] = {
        "name": desc.name,
        "log": args.log,
        "equations": _equations(desc),
        "residual_rms": estimate.residual_rms.tolist(),
        "validation": _validation(regressor, base, held, estimate.value, held_columns),
        "unidentifiable": list(base.unused),
        # what the log identifies only roughly: a deviation over WEAK of the estimate
        "weak": [
            n
            for n, v, e in zip(estimate.names, estimate.value, estimate.std, strict=True)
            if e > WEAK * abs(v)
        ],
        # torque-sensed springs: what share of the link equation tells each stiffness
        "springs": springs,
        "consistent_distance": consistent.distance,
        "spring_damping": {
            desc.joints[i].name: float(consistent.pi[at[f"{desc.joints[i].name}.spring_damping"]])
            for i in desc.elastic_indices
        },
    }
    if outputs:
        _write(args, desc, consistent.pi, names)
        extra["description"] = args.out
    data = _report(estimate, extra)
    if args.json:
        print(json.dumps(data))
        return EXIT_OK
    print(f"{desc.name}: {estimate.samples} samples of {args.log}, condition number "
          f"{estimate.condition:.3g}")  # fmt: skip
    for row in data["base"]:
        print(f"  {row['value']:14.6g} +- {row['std']:9.2g}  {row['name']}")
    for eq, rms, rel in zip(data["equations"], data["validation"]["rms"],
                            data["validation"]["relative"], strict=True):  # fmt: skip
        print(f"  held-out {eq}: RMS error {rms:.3g} ({rel:.2%} of its terms')")
    if data["unidentifiable"]:
        print(f"  not identifiable from any motion: {', '.join(data['unidentifiable'])}")
    if data["weak"]:
        print(f"  weakly identified by this log (deviation over {WEAK:.0%}): "
              f"{', '.join(data['weak'])}")  # fmt: skip
    for joint, spring in data["springs"].items():
        if spring["share"] < SHARE_NEEDED or spring["deviation"] > TOLD:
            print(f"  {joint}: the log tells the stiffness to {spring['deviation']:.2%} from a "
                  f"deflection acceleration {spring['share']:.2%} of the motor's: dither the "
                  f"joint near {spring['dither_hz']:.3g} Hz (excite --dither; "
                  "docs/identification.md)")  # fmt: skip
    for joint, value in data["spring_damping"].items():
        print(f"  {joint}: spring damping {value:.4g} N m s/rad (no key in a description)")
    if args.out is not None:
        print(f"wrote {args.out} (physically consistent, {consistent.distance:.2f} sigma "
              "from the estimates)")  # fmt: skip
    return EXIT_OK


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    cmd = sub.add_parser("identify", help="the robot's parameters from a real loop's log")
    cmd.add_argument("robot", help="robot description (YAML)")
    cmd.add_argument(
        "--log", required=True, metavar="FILE", help="the log: CSV or rosbag2 (docs/logs.md)"
    )
    cmd.add_argument(
        "--topics", metavar="FILE.yaml", help="a rosbag2 log's topics and fields (docs/logs.md)"
    )
    cmd.add_argument("--out", metavar="FILE.yaml", help="write the identified description")
    cmd.add_argument(
        "--cutoff", type=float, default=25.0, help="the zero-phase filter's cutoff [Hz]"
    )
    cmd.add_argument(
        "--holdout", type=float, default=0.2, help="the log's last part, kept out to validate"
    )
    cmd.add_argument(
        "--rate", type=float, help="the loop's rate [Hz]: the log's period is checked against it"
    )
    cmd.add_argument("--json", action="store_true", help="print one JSON object")
    cmd.set_defaults(func=run)
