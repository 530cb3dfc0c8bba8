"""``mixedctl analyze ROBOT``: structure of the model and of the compensator."""

from __future__ import annotations

import argparse
import json
from typing import Any

from ..control.decoupling import decoupling_report
from ..control.prepare import prepare
from ..control.roundoff import roundoff_estimate
from ..progress import phases
from .args import EXIT_OK, announce
from .report import analysis_data, analysis_text, decoupling_data, roundoff_data

__all__ = ["register", "run"]


def run(args: argparse.Namespace) -> int:
    """``mixedctl analyze``: the model's and the compensator's structure."""
    prep = prepare(args.robot, phase=phases(enabled=False))
    announce(prep)
    desc, controller = prep.desc, prep.controller
    structure = controller.structure
    estimate = prep.roundoff or roundoff_estimate(controller, prep.gains, prep.reference)
    extra: dict[str, Any] = {
        "controller_ops": controller.operations,
        "realization": controller.realization,
        "decoupling": decoupling_data(desc, decoupling_report(controller.model, structure)),
        "roundoff": roundoff_data(estimate, controller.realization),
    }
    data = analysis_data(desc, structure, extra)
    print(json.dumps(data) if args.json else analysis_text(data))
    return EXIT_OK


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
    analyze = sub.add_parser("analyze", help="structure of the model and of the compensator")
    analyze.add_argument("robot", help="robot description (YAML)")
    analyze.add_argument("--json", action="store_true", help="print one JSON object")
    analyze.set_defaults(func=run)
