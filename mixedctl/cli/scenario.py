"""``mixedctl simulate ROBOT --scenario FILE``: the sampled-data loop, controllers side by side."""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..control.prepare import Loaded, Prepared
from ..files import write_file
from ..model.description import RobotDescription
from ..progress import Phase
from ..sampled.inputs import check_sensing, link_source
from ..sampled.log import log_csv, log_from_readings
from ..sampled.plant import library_digest, scenario_plant
from ..sampled.scenario import Scenario, load_scenario
from ..sim.budget import check_bytes, scenario_bytes_per_period
from ..sim.rollout import compiled_robot
from ..sim.sampled import SampledRun
from ..sim.scenario_run import (
    metrics,
    periods,
    run_scenario,
    scenario_estimator,
    scenario_table,
)
from .args import controllers_arg
from .outputs import check_output_dir, check_output_file, write_output

__all__ = ["check_run_memory", "check_scenario", "scenario_command", "write_log"]


def _why(recommended: str) -> str:
    if recommended == "exact":
        return "exact measurements and the model as plant: the exact law is exact"
    return "measured or perturbed loop: exact feedforward, joint feedback with integral action"


def check_run_memory(loaded: Loaded, scenario: Scenario) -> None:
    """Refuse, before anything is built, a run whose arrays would not fit in memory.

    Raises:
        RunSizeError: one line naming the scenario, the periods and the advice.
    """
    desc = loaded.desc
    n_periods = periods(loaded, scenario)
    per_period = scenario_bytes_per_period(
        n=desc.n_joints,
        nx=loaded.model.n_state,
        n_elastic=len(desc.elastic_indices),
        controllers=len(scenario.controllers),
    )
    check_bytes(
        need=(n_periods + 1) * per_period,
        source=scenario.source,
        what=f"{n_periods} periods",
        advice="use a lower rate or a shorter run",
    )


def check_scenario(args: argparse.Namespace, loaded: Loaded) -> Scenario:
    """The scenario of ``args.scenario``, with every check that needs no controller.

    Its keys, its sensors on this robot, the run's memory, the estimator's gain and the
    output folder: all before the controller is built.

    Raises:
        MixedctlError: one line naming the file (or option) and the key.
    """
    desc = loaded.desc
    scenario = load_scenario(args.scenario, n_joints=desc.n_joints)
    check_sensing(scenario, desc)
    chosen = controllers_arg(args.controller)
    if chosen is not None:
        scenario = replace(scenario, controllers=chosen, controllers_given=True)
    if args.t_final:
        scenario = replace(scenario, t_final=args.t_final)
    check_run_memory(loaded, scenario)
    scenario_plant(scenario, desc)
    scenario_estimator(loaded, scenario)
    if args.plot:
        check_output_dir(Path(args.plot), option="--plot")
    if getattr(args, "log", None):
        check_output_file(Path(args.log), option="--log")
    return scenario


def write_log(
    path: Path, desc: RobotDescription, scenario: Scenario, run: SampledRun
) -> dict[str, Any]:
    """Write ``run``'s log (``sampled/log.py``) to ``path``; what the report says of it."""
    if run.readings is None:
        raise ValueError("the run recorded no readings")
    log = log_from_readings(
        desc, link_source(scenario), period=scenario.period, readings=run.readings, tau=run.tau
    )
    write_output(path, log_csv(log), option="--log")
    return {"file": str(path), "controller": run.controller, "rows": len(log.values)}


def scenario_command(
    args: argparse.Namespace, prep: Prepared, scenario: Scenario, *, stem: str, phase: Phase
) -> int:
    """Run ``scenario`` (:func:`check_scenario`) for every chosen controller; print, write."""
    desc = prep.desc
    plant = scenario_plant(scenario, desc)
    if plant is not None:  # its own library: the plant is generated into it
        prep = replace(prep, plant=plant)
        stem = f"{stem}-plant-{library_digest(desc, plant)[:12]}"
    robot, _ = compiled_robot(prep, out_root=Path(args.out), stem=stem, phase=phase)
    with phase(f"running {len(scenario.controllers)} controller(s) at {scenario.rate:g} Hz"):
        runs = run_scenario(prep, robot, scenario)
    results = [metrics(run) for run in runs.values()]
    data: dict[str, Any] = {
        "name": desc.name,
        "scenario": scenario.source,
        "rate_hz": scenario.rate,
        "recommended": scenario.recommended,
        "controllers_chosen": "given" if scenario.controllers_given else "recommended",
        "joints": [j.name for j in desc.joints],
        "results": [m.as_dict() for m in results],
    }
    if args.plot:
        from .outputs import OutputPathError
        from .plots import write_scenario_figures

        try:
            figures = write_scenario_figures(desc, list(runs.values()), Path(args.plot))
            write_file(
                Path(args.plot) / "scenario.json", (json.dumps(data, indent=2) + "\n").encode()
            )
        except OSError as exc:
            raise OutputPathError(f"--plot {args.plot}: cannot write: {exc.strerror}") from None
        data["figures"] = [str(p) for p in figures]
    if args.log:
        data["log"] = write_log(Path(args.log), desc, scenario, runs[scenario.controllers[0]])
    if args.json:
        print(json.dumps(data))
    else:
        print(
            f"{desc.name}: scenario {scenario.source} at {scenario.rate:g} Hz, "
            f"{max(r.t[-1] for r in runs.values()):g} s"
        )
        if not scenario.controllers_given:
            print(
                f"controller: {scenario.recommended}, the recommended one for this scenario "
                f"({_why(scenario.recommended)}; choose with --controller)"
            )
        print(scenario_table(results))
        if args.log:
            print(f"wrote {args.log} ({data['log']['rows']} periods, {data['log']['controller']})")
    return 0
