"""``mixedctl codegen ROBOT``: standalone C and the shared library."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..codegen.artifacts import generate_and_build
from ..control.prepare import prepare
from ..progress import phases
from .args import EXIT_OK, announce, stem

__all__ = ["register", "run"]


def run(args: argparse.Namespace) -> int:
    """``mixedctl codegen``: generate the C and build the library."""
    phase = phases(enabled=True)
    prep = prepare(args.robot, phase=phase)
    announce(prep)
    report = generate_and_build(
        prep,
        out_root=Path(args.out),
        stem=stem(args.robot),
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


def register(sub: Any) -> None:
    """Add the command to the subparsers ``sub``."""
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
    gen.set_defaults(func=run)
