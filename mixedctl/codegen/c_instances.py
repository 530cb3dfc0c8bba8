"""Hand-written C kept as real C files (``codegen/templates/*.c``) and instantiated per robot.

A template names every robot-specific thing through macros (``MX(symbol)`` for the robot's
prefix, ``MX_N`` for a dimension, ...), so one file serves every robot, and a compiler, a
formatter and a reader open it as C. An instance is the template after the robot's macro
definitions, which are undefined after it, so the next part of the same file can define its
own.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["instantiate", "template"]

_TEMPLATES = Path(__file__).resolve().parent / "templates"


def template(name: str) -> str:
    """The text of the hand-written C template ``templates/<name>``."""
    return (_TEMPLATES / name).read_text()


def instantiate(prelude: dict[str, str], body: str) -> str:
    """``body`` after the macros of ``prelude`` (name -> value), which are undefined after it.

    The templates name everything through macros (``MX(symbol)``, ``MX_N``, ...), so a
    template is one text for every robot and reads as C; each instance undefines them so the
    next part of the same file can define its own.
    """
    defines = "".join(f"#define {k} {v}\n" for k, v in prelude.items())
    undefs = "".join(f"#undef {k.split('(')[0]}\n" for k in prelude)
    return defines + body + undefs
