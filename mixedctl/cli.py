"""Command line: ``mixedctl analyze | codegen | simulate | verify``.

Exit codes: 0 success, 1 a requested check failed, 2 bad input or usage, 3 a Monte Carlo
study left incomplete by its cluster, 130 interrupted (Ctrl-C).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .codegen.artifacts import generate_and_build
from .control.decoupling import decoupling_report
from .control.prepare import initial_q, prepare
from .control.roundoff import roundoff_estimate
from .errors import CheckFailedError, MixedctlError
from .files import safe_component
from .montecarlo_cmd import check_arguments, montecarlo_command
from .outputs import OutputPathError, check_output_dir, check_output_file, write_output
from .planning import plan_reference, plan_summary
from .progress import phases
from .report import (
    analysis_data,
    analysis_text,
    decoupling_data,
    roundoff_data,
    roundoff_problem,
    simulation_summary,
    simulation_text,
)
from .scenario_cmd import scenario_command
from .sim.budget import check_run_size, step_count
from .sim.rollout import compiled_robot, compiled_simulator, simulate_compiled
from .sim.simulate import at_rest_state, matched_state
from .sim.stability import step_warnings
from .sim.verify import Simulator, check_paths, path_problems

__all__ = ["main"]

EXIT_OK, EXIT_CHECK_FAILED, EXIT_BAD_INPUT = 0, 1, 2


class UsageError(MixedctlError):
    """A command-line value that cannot be used."""


def _poles_arg(text: str | None) -> float | list[list[float]] | None:
    if text is None:
        return None
    try:
        value = json.loads(text)
    except json.JSONDecodeError:
        raise UsageError(f"--poles: expected a number or a list of lists, got {text!r}") from None
    if isinstance(value, int | float) and not isinstance(value, bool):
        return float(value)
    if isinstance(value, list) and all(
        isinstance(row, list) and all(isinstance(p, int | float) for p in row) for row in value
    ):
        return [[float(p) for p in row] for row in value]
    raise UsageError("--poles: expected a number or a list of lists of numbers")


def _stem(robot: str) -> str:
    """The output folder name of a description: its file name without the suffix."""
    stem = Path(robot).stem
    if not safe_component(stem):
        raise UsageError(
            f"{robot}: {stem!r} cannot name an output folder (letters, digits, _ . + -; no "
            "'..', separators or control characters): rename the file"
        )
    return stem


def _positive(name: str, value: float | None) -> None:
    if value is not None and not (np.isfinite(value) and value > 0.0):
        raise UsageError(f"{name}: must be a positive number")


def _cmd_analyze(args: argparse.Namespace) -> int:
    prep = prepare(args.robot, phase=phases(enabled=False))
    desc, controller = prep.desc, prep.controller
    structure = controller.structure
    estimate = roundoff_estimate(controller, prep.gains, prep.reference)
    extra: dict[str, Any] = {
        "controller_ops": controller.operations,
        "realization": controller.realization,
        "decoupling": decoupling_data(desc, decoupling_report(controller.model, structure)),
        "roundoff": roundoff_data(estimate, controller.realization),
    }
    data = analysis_data(desc, structure, extra)
    print(json.dumps(data) if args.json else analysis_text(data))
    return EXIT_OK


def _cmd_simulate(args: argparse.Namespace) -> int:
    _positive("--step", args.step)
    _positive("--t-final", args.t_final)
    phase = phases(enabled=not args.json)
    prep = prepare(args.robot, _poles_arg(args.poles), phase=phase)
    if args.scenario is not None:
        given = [o for o, v in (("--step", args.step), ("--start", args.start != "rest"),
                                ("--fit-duration", args.fit_duration), ("--save", args.save),
                                ("--max-state", args.max_state)) if v]  # fmt: skip
        if given:
            raise UsageError(f"{given[0]}: not with --scenario (the scenario sets the loop)")
        return scenario_command(args, prep, stem=_stem(args.robot), phase=phase)
    if args.controller is not None:
        raise UsageError("--controller: needs --scenario")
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
    with phase("predicting the round-off floor"):
        estimate = roundoff_estimate(controller, prep.gains, reference)
    problem = roundoff_problem(estimate, controller.realization)
    if problem is not None:
        if problem[1]:
            raise UsageError(f"{desc.source}: {problem[0]} (refused: the run cannot track)")
        print(f"mixedctl: warning: {desc.source}: {problem[0]}", file=sys.stderr)
    bounds = None
    if args.max_state is not None:
        _positive("--max-state", args.max_state)
        bounds = np.full(controller.n_state, args.max_state)
    steps = step_count(t_final=t_final, step=step, source=f"{desc.source}: simulation")
    n, n_s = desc.n_joints, controller.n_state
    # rollout outputs (X, tau), then t, q_des with its jet temporaries, deflection
    check_run_size(steps=steps, bytes_per_step=8 * (n_s + 4 * n + len(desc.elastic_indices) + 1),
                   source=f"{desc.source}: simulation")  # fmt: skip
    if args.save:
        check_output_file(Path(args.save), option="--save")
    if args.plot:
        check_output_dir(Path(args.plot), option="--plot")
    robot, _ = compiled_robot(prep, out_root=Path(args.out), stem=_stem(args.robot), phase=phase)
    with phase(f"simulating {steps} steps"):
        result = simulate_compiled(
            prep, robot, x0=x0, xi0=xi0, step=step, t_final=t_final, bounds=bounds,
            reference=reference,
        )  # fmt: skip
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
        arrays: dict[str, Any] = {"t": result.t, "x": result.x, "xi": result.xi, "tau": result.tau,
                  "q_des": result.q_des, "deflection": result.deflection}  # fmt: skip
        # a file object: np.savez appends no ".npz"
        write_output(save, lambda handle: np.savez(handle, **arrays), option="--save")
        summary["saved"] = str(save)
    print(json.dumps(summary) if args.json else simulation_text(summary))
    return EXIT_OK


def _cmd_montecarlo(args: argparse.Namespace) -> int:
    check_arguments(args)  # before the controller is built
    phase = phases(enabled=not args.json)
    prep = prepare(args.robot, None, phase=phase)
    return montecarlo_command(args, prep, stem=_stem(args.robot), phase=phase)


def _cmd_codegen(args: argparse.Namespace) -> int:
    phase = phases(enabled=True)
    prep = prepare(args.robot, phase=phase)
    report = generate_and_build(
        prep,
        out_root=Path(args.out),
        stem=_stem(args.robot),
        precision=args.precision,
        optimization=args.opt,
        phase=phase,
    )
    for path in report.written:
        print(f"wrote {path}")
    for path in report.unchanged:
        print(f"unchanged {path}")
    print(f"{'compiled' if report.compiled else 'up to date'} {report.library}")
    return EXIT_OK


def _steps_arg(text: str | None, default: float) -> list[float]:
    if text is None:
        return [default, default / 4]
    try:
        steps = [float(v) for v in text.split(",")]
    except ValueError:
        raise UsageError(f"--steps: expected comma-separated numbers, got {text!r}") from None
    for value in steps:
        _positive("--steps", value)
    return steps


def _cmd_verify(args: argparse.Namespace) -> int:
    _positive("--step", args.step)
    _positive("--t-final", args.t_final)
    _positive("--tol", args.tol)
    paths = args.paths.split(",")
    if not paths or any(p not in ("python", "compiled") for p in paths):
        raise UsageError("--paths: expected python, compiled or python,compiled")
    phase = phases(enabled=not args.json)
    prep = prepare(args.robot, _poles_arg(args.poles), phase=phase)
    desc, controller = prep.desc, prep.controller
    q_ref = np.array(prep.reference.start, dtype=float)
    q0 = initial_q(desc, prep.reference)
    if np.allclose(q0, q_ref):
        q0 = q_ref + 0.05
    steps = _steps_arg(args.steps, args.step or desc.simulation.step)
    t_final = args.t_final or min(1.0, desc.simulation.t_final)
    n, length = desc.n_joints, controller.chain_length
    for h in steps:
        count = step_count(t_final=t_final, step=h, source=f"{desc.source}: verify")
        # the Python loop's jets at t and t + h/2, states, torques, errors and prediction;
        # the compiled path's states and torques
        check_run_size(steps=count, bytes_per_step=8 * (2 * n * (length + 1)
                       + 2 * controller.n_state + 7 * n + len(desc.elastic_indices) + 1),
                       source=f"{desc.source}: verify")  # fmt: skip
    for line in step_warnings(controller.model, prep.poles, q0, max(steps)):
        print(f"mixedctl: warning: {desc.source}: {line}", file=sys.stderr)
    simulators: dict[str, Simulator | None] = {}
    if "python" in paths:
        simulators["python"] = None
    if "compiled" in paths:
        robot, _ = compiled_robot(prep, out_root=Path(args.out), stem=_stem(args.robot),
                                  phase=phase)  # fmt: skip
        simulators["compiled"] = compiled_simulator(prep, robot)
    with phase("checking the paths"):
        checks = check_paths(
            controller, prep.gains, q0=q0, q_ref=q_ref, steps=steps, t_final=t_final,
            simulators=simulators,
        )  # fmt: skip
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


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mixedctl",
        description="Models, feedback-linearizing controllers and C code for robots with "
        "mixed rigid/elastic joints. Exit codes: 0 ok, 1 check failed, 2 bad input, 3 a Monte "
        "Carlo study left incomplete by its cluster, 130 interrupted (Ctrl-C).",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    analyze = sub.add_parser("analyze", help="structure of the model and of the compensator")
    analyze.add_argument("robot", help="robot description (YAML)")
    analyze.add_argument("--json", action="store_true", help="print one JSON object")
    analyze.set_defaults(func=_cmd_analyze)

    gen = sub.add_parser("codegen", help="generate standalone C and build the shared library")
    gen.add_argument("robot", help="robot description (YAML)")
    gen.add_argument("--out", default="generated", help="output folder (default generated/)")
    gen.add_argument("--precision", choices=("double", "float"), default="double")
    gen.add_argument(
        "--opt",
        choices=("-O0", "-O1", "-O2", "-O3", "-Os"),
        default="-O2",
        help="optimization level of the shared library (default -O2)",
    )
    gen.set_defaults(func=_cmd_codegen)

    poles_help = "poles: one value (e.g. -12) or one JSON list per joint"
    sim = sub.add_parser("simulate", help="closed-loop simulation of the full plant")
    sim.add_argument("robot", help="robot description (YAML)")
    sim.add_argument("--step", type=float, help="RK4 step [s] (default: description)")
    sim.add_argument("--t-final", type=float, help="final time [s] (default: description)")
    sim.add_argument("--poles", help=poles_help)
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
        "errors, limits; see README) on the compiled loop",
    )
    sim.add_argument(
        "--controller",
        metavar="LIST",
        help="with --scenario: comma-separated controllers to compare "
        "(exact, reduced, rigid, pd; default: the scenario's)",
    )
    sim.add_argument("--json", action="store_true", help="print one JSON object")
    sim.add_argument("--plot", metavar="DIR", help="write PNG figures into DIR")
    sim.add_argument("--save", metavar="FILE.npz", help="save the arrays")
    sim.add_argument("--out", default="generated", help="where the compiled code lives")
    sim.add_argument(
        "--max-state",
        type=float,
        help="stop when any |state| (plant or compensator) exceeds this bound",
    )
    sim.set_defaults(func=_cmd_simulate)

    mc = sub.add_parser("montecarlo", help="Monte Carlo study of a scenario: many perturbed "
                        "sampled-data runs on every core or a Dask cluster")  # fmt: skip
    mc.add_argument("robot", help="robot description (YAML)")
    mc.add_argument("--scenario", metavar="FILE", required=True,
                    help="scenario file; its montecarlo section says what varies")  # fmt: skip
    mc.add_argument("--samples", type=int, required=True, help="number of samples N")
    mc.add_argument("--seed", type=int, help="study seed (default: the scenario's)")
    mc.add_argument("--threads", type=int, help="local threads (default: every core)")
    mc.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on the dask.distributed cluster at ADDRESS (tcp://host:8786)",
    )
    mc.add_argument(
        "--keep", metavar="LIST", help="comma-separated samples whose trajectories are kept too"
    )
    mc.add_argument("--json", action="store_true", help="print one JSON object")
    mc.add_argument("--plot", metavar="DIR", help="write figures, JSON and trajectories into DIR")
    mc.add_argument("--out", default="generated", help="where the compiled code lives")
    mc.set_defaults(func=_cmd_montecarlo)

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
    ver.add_argument("--poles", help=poles_help)
    ver.add_argument("--tol", type=float, default=1e-8, help="tolerance (default 1e-8)")
    ver.add_argument("--json", action="store_true", help="print one JSON object")
    ver.set_defaults(func=_cmd_verify)
    return parser


def _one_line(message: str) -> str:
    """The message with control characters escaped (a file name may hold a newline)."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line and return the exit code (no traceback on bad input)."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: usage errors exit 2, --help exits 0
        return int(exc.code) if isinstance(exc.code, int) else EXIT_BAD_INPUT
    try:
        return int(args.func(args))
    except MixedctlError as exc:
        print(f"mixedctl: error: {_one_line(str(exc))}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except CheckFailedError as exc:
        print(f"mixedctl: check failed: {_one_line(str(exc))}", file=sys.stderr)
        return EXIT_CHECK_FAILED
    except KeyboardInterrupt:
        print("mixedctl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `mixedctl simulate ... | head -1`: stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
