"""Reading untrusted YAML: a locked-down loader (no tags, no aliases, no duplicate keys, no octal
or base-60 numbers, bounded depth) and one-line messages for every YAML error."""

from __future__ import annotations

import math
import re
from collections.abc import Hashable
from fractions import Fraction
from typing import Any

import yaml

from mechrecon.errors import InputError
from mechrecon.model.wording import one_line, show

MAX_YAML_DEPTH = 20  # a valid file nests 4 levels (top, joints, joint, angle)


def load_yaml(document_text: str, file: str) -> Any:
    """The data of one YAML document, read with the strict loader; errors name the line."""
    try:
        return yaml.load(document_text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as error:
        raise InputError(_yaml_message(file, error, document_text)) from None


class _Refused(yaml.MarkedYAMLError):
    """Valid YAML that mechanism files do not allow (aliases, tags, ...)."""


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader without the parts an untrusted file could abuse."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: yaml.Node | None, index: yaml.Node | int | None) -> yaml.Node:
        # Aliases are refused outright: they are never needed here, and
        # refusing them makes "billion laughs" expansion bombs impossible.
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise _Refused(
                problem=f"aliases (*{event.anchor}) are not allowed", problem_mark=event.start_mark
            )
        # Bound nesting so '[[[[...' cannot exhaust Python's recursion.
        self._depth += 1
        try:
            if self._depth > MAX_YAML_DEPTH:
                mark = self.peek_event().start_mark
                raise _Refused(
                    problem=f"nested more than {MAX_YAML_DEPTH} levels deep", problem_mark=mark
                )
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Hashable, Any]:
        # Plain PyYAML silently keeps the last of duplicate keys; a repeated
        # 'alpha:' is almost certainly a typo, so refuse it.
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            if isinstance(key_node, yaml.ScalarNode) and key_node.tag != "tag:yaml.org,2002:merge":
                key = self.construct_object(key_node)
                if key in seen:
                    raise _Refused(
                        problem=f"duplicate key {show(key)} (first given on line {seen[key] + 1})",
                        problem_mark=key_node.start_mark,
                    )
                seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep)


def _refuse_tag(loader: yaml.SafeLoader, node: yaml.Node) -> Any:
    tag = node.tag.replace("tag:yaml.org,2002:", "!!")
    raise _Refused(
        problem=f"tag {tag!r} is not allowed (mechanism files are plain data)",
        problem_mark=node.start_mark,
    )


def _construct_int(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> int | str:
    # YAML 1.1 reads 010 as octal 8 and 1:30 as 90; refuse rather than guess.
    text = loader.construct_scalar(node).replace("_", "")
    if not re.fullmatch(r"[-+]?(0|[1-9][0-9]*)", text):
        raise _Refused(
            problem=f"{show(node.value)} is not a plain decimal number"
            " (YAML reads it as octal, hex or base 60); write it in decimal or quote it",
            problem_mark=node.start_mark,
        )
    if len(text) > 100:
        return text  # parse_exact refuses it as too large, naming the field
    return int(text)


def _construct_float(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> float | str:
    text = loader.construct_scalar(node).replace("_", "")
    if ":" in text:
        raise _Refused(
            problem=f"{show(node.value)} is a base-60 number in YAML;"
            " write it in decimal or quote it",
            problem_mark=node.start_mark,
        )
    if text.lower().lstrip("+-") in (".inf", ".nan"):
        return float(text.lower().replace(".", "", 1))  # refused later, naming the field
    # A float keeps ~16 digits.  If it cannot hold the literal exactly, hand
    # the text itself on: parse_exact reads it exactly (or says why not).
    try:
        value = float(text)
        if len(text) <= 30 and math.isfinite(value) and Fraction(repr(value)) == Fraction(text):
            return value
    except ValueError:  # only reachable with an explicit '!!float' tag
        pass
    return text


_StrictLoader.add_constructor(None, _refuse_tag)
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)
_StrictLoader.add_constructor("tag:yaml.org,2002:float", _construct_float)


def _yaml_message(file: str, error: yaml.YAMLError, text: str) -> str:
    """One line for any PyYAML error, with the line and column it names."""
    if isinstance(error, yaml.MarkedYAMLError):
        mark = error.problem_mark or error.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = error.problem or error.context or "invalid YAML"
        if isinstance(error, _Refused):
            return f"{file}: {where}{one_line(problem)}"
        context = f" ({error.context})" if error.context and error.problem else ""
        return f"{file}: {where}invalid YAML: {one_line(problem + context)}"
    if isinstance(error, yaml.reader.ReaderError):
        line = text[: error.position].count("\n") + 1
        reason = one_line(error.reason)
        return f"{file}: line {line}: invalid YAML: {reason} (character #x{error.character:04x})"
    return f"{file}: invalid YAML: {one_line(str(error))}"
