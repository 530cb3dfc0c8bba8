"""Command line: ``mixedctl analyze | simulate | verify | codegen``.

Exit codes: 0 success, 1 a requested check failed, 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from .dynamics import build_dynamics
from .errors import CheckFailedError, MixedctlError
from .loader import load_description
from .report import analysis_data, analysis_text
from .structure import analyze_structure

__all__ = ["main"]

EXIT_OK, EXIT_CHECK_FAILED, EXIT_BAD_INPUT = 0, 1, 2


def _cmd_analyze(args: argparse.Namespace) -> int:
    desc = load_description(args.robot)
    model = build_dynamics(desc)
    structure = analyze_structure(model)
    data = analysis_data(desc, structure)
    print(json.dumps(data) if args.json else analysis_text(data))
    return EXIT_OK


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mixedctl",
        description="Models, feedback-linearizing controllers and C code for robots with "
        "mixed rigid/elastic joints.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    analyze = sub.add_parser("analyze", help="structure of the model and of the compensator")
    analyze.add_argument("robot", help="robot description (YAML)")
    analyze.add_argument("--json", action="store_true", help="print one JSON object")
    analyze.set_defaults(func=_cmd_analyze)
    return parser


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
        print(f"mixedctl: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except CheckFailedError as exc:
        print(f"mixedctl: check failed: {exc}", file=sys.stderr)
        return EXIT_CHECK_FAILED


if __name__ == "__main__":
    sys.exit(main())
