"""``mixedctl verify ROBOT``: the closed loop against the linear error dynamics, path by path."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..control.prepare import initial_q, prepare
from ..errors import CheckFailedError
from ..progress import phases
from ..sim.budget import check_run_size, step_count
from ..sim.rollout import compiled_robot, compiled_simulator
from ..sim.stability import step_warnings
from ..sim.verify import Simulator, check_paths, path_problems
from .args import EXIT_OK, POLES_HELP, UsageError, announce, poles_arg, positive, stem, steps_arg

__all__ = ["register", "run"]


def run(args: argparse.Namespace) -> int:
    """``mixedctl verify``: exactness of the closed loop on every path."""
    positive("--step", args.step)
    positive("--t-final", args.t_final)
    positive("--tol", args.tol)
    paths = args.paths.split(",")
    if not paths or any(p not in ("python", "compiled") for p in paths):
        raise UsageError("--paths: expected python, compiled or python,compiled")
    phase = phases(enabled=not args.json)
    prep = prepare(args.robot, poles_arg(args.poles), phase=phase)
    announce(prep)
    desc, controller = prep.desc, prep.controller
    q_ref = np.array(prep.reference.start, dtype=float)
    q0 = initial_q(desc, prep.reference)
    if np.allclose(q0, q_ref):
        q0 = q_ref + 0.05
    steps = steps_arg(args.steps, args.step or desc.simulation.step)
    t_final = args.t_final or min(1.0, desc.simulation.t_final)
    n, length = desc.n_joints, controller.chain_length
    for h in steps:
        count = step_count(t_final=t_final, step=h, source=f"{desc.source}: verify")
        # the Python loop's jets at t and t + h/2, states, torques, errors and prediction;
        # the compiled path's states and torques
        check_run_size(
            steps=count,
            bytes_per_step=8
            * (
                2 * n * (length + 1)
                + 2 * controller.n_state
                + 7 * n
                + len(desc.elastic_indices)
                + 1
            ),
            source=f"{desc.source}: verify",
        )
    for line in step_warnings(controller.model, prep.poles, q0, max(steps)):
        print(f"mixedctl: warning: {desc.source}: {line}", file=sys.stderr)
    simulators: dict[str, Simulator | None] = {}
    if "python" in paths:
        simulators["python"] = None
    if "compiled" in paths:
        robot, _ = compiled_robot(prep, out_root=Path(args.out), stem=stem(args.robot), phase=phase)
        simulators["compiled"] = compiled_simulator(prep, robot)
    with phase("checking the paths"):
        checks = check_paths(
            controller,
            prep.gains,
            q0=q0,
            q_ref=q_ref,
            steps=steps,
            t_final=t_final,
            simulators=simulators,
        )
    problems = path_problems(checks, tol=args.tol)
    worst = max(checks, key=lambda c: c.max_linearity_error)
    s = controller.structure
    data = {
        "name": desc.name,
        "max_linearity_error": worst.max_linearity_error,
        "worst_time": worst.worst_time,
        "tolerance": args.tol,
        "passed": not problems,
        "problems": problems,
        "checks": [
            {
                "path": c.path,
                "step": c.step,
                "max_linearity_error": c.max_linearity_error,
                "worst_time": c.worst_time,
            }
            for c in checks
        ],
        "compensator_dim": s.compensator_dim,
        "chain_lengths": list(s.chain_lengths),
        "step": steps[0],
        "t_final": t_final,
    }
    if args.json:
        print(json.dumps(data))
    else:
        print(
            f"{desc.name}: deviation from the linear error dynamics (relative to the initial "
            f"error), tolerance {args.tol:.1e}; P = {s.compensator_dim}, chains "
            f"{list(s.chain_lengths)}"
        )
        for c in checks:
            print(
                f"  {c.path:8s} step {c.step:<8g} {c.max_linearity_error:.3e} at "
                f"t = {c.worst_time:.4g} s"
            )
    if problems:
        raise CheckFailedError(f"{desc.source}: " + "; ".join(problems))
    return EXIT_OK


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    ver = sub.add_parser("verify", help="check exact linearity of the closed loop")
    ver.add_argument("robot", help="robot description (YAML)")
    ver.add_argument(
        "--step", type=float, help="RK4 step h [s] (default: description); runs h and h/4"
    )
    ver.add_argument("--steps", help="comma-separated RK4 steps [s] instead of h and h/4")
    ver.add_argument(
        "--paths",
        default="python,compiled",
        help="paths to check: python (CasADi graphs), compiled (C rollout), or both (default)",
    )
    ver.add_argument("--out", default="generated", help="where the compiled code lives")
    ver.add_argument("--t-final", type=float, help="horizon [s] (default: min(1, t_final))")
    ver.add_argument("--poles", help=POLES_HELP)
    ver.add_argument("--tol", type=float, default=1e-8, help="tolerance (default 1e-8)")
    ver.add_argument("--json", action="store_true", help="print one JSON object")
    ver.set_defaults(func=run)
