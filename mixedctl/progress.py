"""Progress of the long phases on the terminal (``rich``).

A spinner while a phase runs, one line with its duration when it took a second or more.
Quiet when stderr is not a terminal or the command prints JSON.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager, contextmanager, nullcontext

__all__ = ["Phase", "phases", "quiet"]

# what the stages accept: ``with phase("compiling"): ...``
Phase = Callable[[str], AbstractContextManager[None]]


def quiet(label: str) -> AbstractContextManager[None]:
    """A phase that reports nothing."""
    del label
    return nullcontext()


def phases(*, enabled: bool) -> Phase:
    """A phase reporter on stderr.

    :func:`quiet` when ``enabled`` is false or stderr is not a terminal.
    """
    if not (enabled and sys.stderr.isatty()):
        return quiet
    from rich.console import Console

    console = Console(stderr=True)

    @contextmanager
    def phase(label: str) -> Iterator[None]:
        start = time.perf_counter()
        with console.status(f"{label} ..."):
            yield
        elapsed = time.perf_counter() - start
        if elapsed >= 1.0:
            console.print(f"[dim]mixedctl: {label}: {elapsed:.1f} s[/dim]", highlight=False)

    return phase
