"""The command layer: one module per command, with its arguments, reports and figures.

No stage imports it (``tests/test_layout.py``).
"""

from __future__ import annotations

from .main import main

__all__ = ["main"]
