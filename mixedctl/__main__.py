"""The ``mixedctl`` command's entry point (also ``python -m mixedctl``).

It imports the command line inside a ``try``: a Ctrl-C while Python loads CasADi, NumPy and
Matplotlib (the first second or two) ends with ``mixedctl: interrupted`` and exit code 130,
like one during a command, never with a traceback.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

__all__ = ["main"]

EXIT_INTERRUPTED = 130


def main(argv: Sequence[str] | None = None) -> int:
    """Load the command line and run it; Ctrl-C at any point is exit 130, one line."""
    try:
        from .cli import main as run

        return run(argv)
    except KeyboardInterrupt:
        print("mixedctl: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
