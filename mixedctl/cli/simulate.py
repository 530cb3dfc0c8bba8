"""``mixedctl simulate ROBOT``: the closed loop on the compiled rollout (or ``--scenario``)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..control.prepare import build, initial_q, load, prepare
from ..control.roundoff import roundoff_estimate
from ..progress import phases
from ..sim.budget import check_run_size, step_count
from ..sim.rollout import compiled_robot, simulate_compiled
from ..sim.simulate import at_rest_state, matched_state
from ..sim.stability import step_warnings
from .args import (
    CONTROLLER_HELP,
    EXIT_OK,
    POLES_HELP,
    UsageError,
    announce,
    poles_arg,
    positive,
    stem,
)
from .outputs import OutputPathError, check_output_dir, check_output_file, write_output
from .planning import plan_reference, plan_summary
from .report import roundoff_problem, simulation_summary, simulation_text
from .scenario import check_scenario, scenario_command

__all__ = ["register", "run"]


def run(args: argparse.Namespace) -> int:
    """``mixedctl simulate``: the continuous closed loop, or a scenario's sampled loop."""
    positive("--step", args.step)
    positive("--t-final", args.t_final)
    phase = phases(enabled=not args.json)
    poles = poles_arg(args.poles)
    if args.scenario is not None:
        given = [
            o
            for o, v in (
                ("--step", args.step),
                ("--start", args.start != "rest"),
                ("--fit-duration", args.fit_duration),
                ("--save", args.save),
                ("--max-state", args.max_state),
            )
            if v
        ]
        if given:
            raise UsageError(f"{given[0]}: not with --scenario (the scenario sets the loop)")
        loaded = load(args.robot, phase=phase)
        scenario = check_scenario(args, loaded)  # every input checked before the build
        prep = build(loaded, poles, phase=phase)
        announce(prep)
        return scenario_command(args, prep, scenario, stem=stem(args.robot), phase=phase)
    if args.controller is not None:
        raise UsageError("--controller: needs --scenario")
    if args.log is not None:
        raise UsageError("--log: needs --scenario (the log is what a real loop's sensors read)")
    prep = prepare(args.robot, poles, phase=phase)
    announce(prep)
    desc, controller = prep.desc, prep.controller
    step = args.step or desc.simulation.step
    plan = None
    if args.fit_duration or args.plot or any(j.limits is not None for j in desc.joints):
        with phase("working out what the reference demands"):
            plan = plan_reference(prep, fit=args.fit_duration, policy=args.limits)
        for check in plan.exceeded:
            print(f"mixedctl: warning: {desc.source}: {check.message(desc)}", file=sys.stderr)
    reference = plan.reference if plan is not None else prep.reference
    t_final = args.t_final or max(desc.simulation.t_final, float(reference.knots[-1]))
    if args.start == "matched":
        x0, xi0 = matched_state(controller, reference)
    else:
        x0, xi0 = at_rest_state(controller, initial_q(desc, reference))
    for line in step_warnings(controller.model, prep.poles, x0[: desc.n_joints], step):
        print(f"mixedctl: warning: {desc.source}: {line}", file=sys.stderr)
    estimate = prep.roundoff if reference is prep.reference else None
    if estimate is None:  # a planned reference, or a realization the description set
        with phase("predicting the round-off floor"):
            estimate = roundoff_estimate(controller, prep.gains, reference)
    problem = roundoff_problem(estimate, controller.realization)
    if problem is not None:
        if problem[1]:
            raise UsageError(f"{desc.source}: {problem[0]} (refused: the run cannot track)")
        print(f"mixedctl: warning: {desc.source}: {problem[0]}", file=sys.stderr)
    bounds = None
    if args.max_state is not None:
        positive("--max-state", args.max_state)
        bounds = np.full(controller.n_state, args.max_state)
    steps = step_count(t_final=t_final, step=step, source=f"{desc.source}: simulation")
    n, n_s = desc.n_joints, controller.n_state
    # rollout outputs (X, tau), then t, q_des with its jet temporaries, deflection
    check_run_size(
        steps=steps,
        bytes_per_step=8 * (n_s + 4 * n + len(desc.elastic_indices) + 1),
        source=f"{desc.source}: simulation",
    )
    if args.save:
        check_output_file(Path(args.save), option="--save")
    if args.plot:
        check_output_dir(Path(args.plot), option="--plot")
    robot, _ = compiled_robot(prep, out_root=Path(args.out), stem=stem(args.robot), phase=phase)
    with phase(f"simulating {steps} steps"):
        result = simulate_compiled(
            prep,
            robot,
            x0=x0,
            xi0=xi0,
            step=step,
            t_final=t_final,
            bounds=bounds,
            reference=reference,
        )
    summary = simulation_summary(desc, result, step=step)
    if plan is not None:
        summary["reference"] = plan_summary(prep, plan)
    summary["library"] = str(robot.directory / robot.manifest["library"])
    if args.plot:
        from .plots import write_figures, write_reference_figure

        try:
            figures = write_figures(desc, result, Path(args.plot))
            if plan is not None:
                figures.append(write_reference_figure(desc, plan, Path(args.plot)))
            summary["figures"] = [str(p) for p in figures]
        except OSError as exc:
            raise OutputPathError(f"--plot {args.plot}: cannot write: {exc.strerror}") from None
    if args.save:
        save = Path(args.save)
        arrays: dict[str, Any] = {
            "t": result.t,
            "x": result.x,
            "xi": result.xi,
            "tau": result.tau,
            "q_des": result.q_des,
            "deflection": result.deflection,
        }
        # a file object: np.savez appends no ".npz"
        write_output(save, lambda handle: np.savez(handle, **arrays), option="--save")
        summary["saved"] = str(save)
    print(json.dumps(summary) if args.json else simulation_text(summary))
    return EXIT_OK


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    sim = sub.add_parser("simulate", help="closed-loop simulation of the full plant")
    sim.add_argument("robot", help="robot description (YAML)")
    sim.add_argument("--step", type=float, help="RK4 step [s] (default: description)")
    sim.add_argument("--t-final", type=float, help="final time [s] (default: description)")
    sim.add_argument("--poles", help=POLES_HELP)
    sim.add_argument(
        "--start",
        choices=("rest", "matched"),
        default="rest",
        help="at rest with an initial error (paper) or matched to the reference",
    )
    sim.add_argument(
        "--fit-duration",
        action="store_true",
        help="scale the reference in time to the shortest duration that keeps every joint "
        "limit (velocity, acceleration, torque, deflection), and run that",
    )
    sim.add_argument(
        "--limits",
        choices=("refuse", "warn"),
        default="refuse",
        help="when the reference demands more than a joint limit: refuse to run (default) or "
        "warn and run",
    )
    sim.add_argument(
        "--scenario",
        metavar="FILE",
        help="sampled-data run of a scenario file (rate, encoders, noise, friction, model "
        "errors, limits; see docs/real_loop.md) on the compiled loop",
    )
    sim.add_argument(
        "--controller",
        metavar="LIST",
        help="with --scenario: " + CONTROLLER_HELP,
    )
    sim.add_argument("--json", action="store_true", help="print one JSON object")
    sim.add_argument("--plot", metavar="DIR", help="write PNG figures into DIR")
    sim.add_argument("--save", metavar="FILE.npz", help="save the arrays")
    sim.add_argument(
        "--log",
        metavar="FILE.csv",
        help="with --scenario: write what the sensors read and the torques applied, per "
        "period, of the first controller's run (the format: docs/logs.md)",
    )
    sim.add_argument("--out", default="generated", help="where the compiled code lives")
    sim.add_argument(
        "--max-state",
        type=float,
        help="stop when any |state| (plant or compensator) exceeds this bound",
    )
    sim.set_defaults(func=run)
