"""Strict YAML: the safe loader without anchors, aliases or duplicate keys.

YAML lets an alias expand a small file into a huge document and lets a repeated key silently
replace the first (a second ``stiffness: 5`` wins); both are refused here with one
``DescriptionError`` naming the file and, for a duplicate, the key path.
"""

from __future__ import annotations

from typing import Any

import yaml

from ..errors import DescriptionError

__all__ = ["load_yaml"]


class _NoAliasLoader(yaml.SafeLoader):
    """Safe YAML loader that refuses anchors and aliases (no size blow-up)."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()  # type: ignore[no-untyped-call]
            raise yaml.MarkedYAMLError(
                problem="aliases are not allowed", problem_mark=event.start_mark
            )
        return super().compose_node(parent, index)


def load_yaml(text: str, source: str) -> object:
    """Parse YAML text strictly: no aliases, no duplicate keys, numbers within range.

    Raises:
        DescriptionError: naming ``source`` (and the key path of a duplicate key or of an
            integer too long to be a number).
    """
    if "\0" in text:  # (the YAML reader's own message is a traceback-worthy ReaderError)
        hint = " (a UTF-16 file? save it as UTF-8)" if text.count("\0") * 4 > len(text) else ""
        raise DescriptionError(
            source, "", f"holds a NUL character at offset {text.index(chr(0))}{hint}"
        )
    loader: _NoAliasLoader | None = None
    try:
        loader = _NoAliasLoader(text)
        node = loader.get_single_node()
        if node is None:
            return None
        _refuse_duplicates(node, "", source)
        return loader.construct_document(node)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise DescriptionError(source, "", f"{problem}{where}") from None
    except RecursionError:
        raise DescriptionError(source, "", "YAML nested too deeply") from None
    except (ValueError, OverflowError) as exc:
        raise DescriptionError(source, "", f"unreadable value: {str(exc)[:80]}") from None
    finally:
        if loader is not None:
            loader.dispose()


MAX_INTEGER_DIGITS = 400  # beyond any float (1e308 has 309 digits): then "number out of range"
_INT_TAG = "tag:yaml.org,2002:int"


def _refuse_duplicates(node: yaml.Node, path: str, source: str) -> None:
    """YAML lets a repeated key silently replace the first; refuse it, naming the key path.

    Also refuses integers too long to read, naming their key path.
    """
    if isinstance(node, yaml.MappingNode):
        seen: set[object] = set()
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else id(key_node)
            where = f"{path}.{key}" if path else str(key)
            if key in seen:
                line = key_node.start_mark.line + 1
                raise DescriptionError(source, where, f"duplicate key (again at line {line})")
            seen.add(key)
            _refuse_duplicates(value_node, where, source)
    elif isinstance(node, yaml.SequenceNode):
        for k, item in enumerate(node.value):
            _refuse_duplicates(item, f"{path}[{k}]", source)
    elif isinstance(node, yaml.ScalarNode) and node.tag == _INT_TAG:
        digits = sum(c.isdigit() for c in node.value)
        if digits > MAX_INTEGER_DIGITS:  # (Python refuses to read 4,300+ digits, unnamed)
            raise DescriptionError(
                source,
                path or "<top>",
                f"an integer of {digits} digits (at most {MAX_INTEGER_DIGITS})",
            )
