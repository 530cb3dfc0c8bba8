"""A generated library's own identity: what it was built from, asked of the library itself.

The manifest beside a library can be edited, copied or replaced by another process; the
library cannot. Every generated source carries ``<name>_identity()``, a string naming the
robot, the description digest, the digest of the generated code, its dimensions and work
sizes, and the build key (passed by the compiler as ``-DMIXEDCTL_BUILD_KEY``), and
``<name>_real_bytes()`` (``sizeof(casadi_real)``). The runtime compares both with what it
expects before any other call, so a foreign, stale or mislabelled library is refused instead
of run.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "BUILD_KEY_MACRO",
    "identity_declarations",
    "identity_fields",
    "identity_source",
    "identity_text",
    "parse_identity",
]

BUILD_KEY_MACRO = "MIXEDCTL_BUILD_KEY"
_MAGIC = "mixedctl-library 1"


def _pairs(values: dict[str, int]) -> str:
    return ",".join(f"{k}:{v}" for k, v in sorted(values.items()))


def identity_fields(
    *, robot: str, description: str, content: str, dims: dict[str, int], work: dict[str, int]
) -> dict[str, str]:
    """The fields of the identity string except ``build`` (all strings)."""
    return {
        "robot": robot,
        "description": description,
        "content": content,
        "dims": _pairs(dims),
        "work": _pairs(work),
    }


def identity_text(fields: dict[str, str], build_key: str = "") -> str:
    """The identity string (without the build key when ``build_key`` is empty)."""
    return ";".join([_MAGIC, *(f"{k}={v}" for k, v in fields.items())]) + ";build=" + build_key


def identity_source(name: str, fields: dict[str, str]) -> str:
    """C99 definitions of ``<name>_identity`` and ``<name>_real_bytes``."""
    text = identity_text(fields)
    return f"""
/* ===================== mixedctl: {name} identity ===================== */
#ifndef {BUILD_KEY_MACRO}
#define {BUILD_KEY_MACRO} "unspecified"
#endif
CASADI_SYMBOL_EXPORT const char* {name}_identity(void) {{
  return "{text}" {BUILD_KEY_MACRO};
}}

CASADI_SYMBOL_EXPORT int {name}_real_bytes(void) {{ return (int)sizeof(casadi_real); }}
"""


def identity_declarations(name: str) -> str:
    """Header declarations of the identity functions."""
    return (
        "/* What this library was built from: robot, description digest, code digest,\n"
        " * dimensions, work sizes and build key; and sizeof(casadi_real). */\n"
        f"const char* {name}_identity(void);\n"
        f"int {name}_real_bytes(void);\n"
    )


def parse_identity(text: str) -> dict[str, Any] | None:
    """The fields of an identity string, or ``None`` if it is not one."""
    parts = text.split(";")
    if not parts or parts[0] != _MAGIC:
        return None
    fields: dict[str, Any] = {}
    for part in parts[1:]:
        key, sep, value = part.partition("=")
        if not sep:
            return None
        fields[key] = value
    return fields
