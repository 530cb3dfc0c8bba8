"""Command line: ``mixedctl analyze | codegen | simulate | verify | montecarlo | ...``.

The commands: analyze, codegen, simulate, verify, montecarlo, mujoco, identify, excite.

One module per command (``register`` adds its parser, ``run`` runs it); this one assembles
them and turns errors into exit codes. Exit codes: 0 success, 1 a requested check failed, 2
bad input or usage, 3 a Monte Carlo study left incomplete by its cluster, 130 interrupted
(Ctrl-C).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from ..errors import CheckFailedError, MixedctlError
from . import analyze, codegen, excite, identify, montecarlo, mujoco, simulate, verify
from .args import EXIT_BAD_INPUT, EXIT_CHECK_FAILED, EXIT_OK

__all__ = ["main"]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mixedctl",
        description="Models, feedback-linearizing controllers and C code for robots with "
        "mixed rigid/elastic joints. Exit codes: 0 ok, 1 check failed, 2 bad input, 3 a Monte "
        "Carlo study left incomplete by its cluster, 130 interrupted (Ctrl-C).",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for command in (analyze, codegen, simulate, montecarlo, verify, mujoco, identify, excite):
        command.register(sub)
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
