"""YAML text to a node tree with bounded work: nesting, aliases and nodes are counted.

PyYAML's own composer follows aliases and nesting without limit ("billion laughs", a
``RecursionError`` on ``[[[[...``); this one stops at the limits of :mod:`ocl_sim.spec.budget`
and reports a located :class:`~ocl_sim.errors.ScenarioError`, as it does for YAML syntax errors
and control characters. It uses libyaml's event parser where PyYAML was built with it (~25x
faster than the pure-Python one) and PyYAML's own parser otherwise.
"""

import re
from typing import Any

import yaml
from yaml.events import (
    AliasEvent,
    MappingEndEvent,
    MappingStartEvent,
    ScalarEvent,
    SequenceEndEvent,
    SequenceStartEvent,
    StreamEndEvent,
)
from yaml.nodes import MappingNode, ScalarNode, SequenceNode

from ocl_sim.errors import ScenarioError
from ocl_sim.spec.budget import MAX_ALIASES, MAX_DEPTH, MAX_NODES, Budget
from ocl_sim.spec.locations import Loc, format_loc, line_col
from ocl_sim.spec.text import one_line

#: libyaml's event parser, or None where PyYAML was built without libyaml (PyYAML imports
#: ``yaml.cyaml`` only then); None makes :func:`compose_document` use PyYAML's pure-Python
#: parser. The composer is ours either way.
LIBYAML_PARSER = getattr(getattr(yaml, "cyaml", None), "CParser", None)

# The characters YAML 1.1 allows (PyYAML's Reader.NON_PRINTABLE) less a stray byte-order mark
# (libyaml rejects it).
_NON_PRINTABLE = re.compile(
    "[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufefe\uff00-\ufffd\U00010000-\U0010ffff]"
)


def compose_document(text: str, budget: Budget, shown: str, loc: Loc) -> yaml.Node:
    """The node tree of the one YAML document in ``text``, within ``budget``.

    Parameters
    ----------
    text
        The file's text.
    budget
        What the document has cost so far (the nodes composed are added).
    shown
        The file's name as messages show it.
    loc
        Field path of the file's root in the document (where it is included).

    Raises
    ------
    ScenarioError
        Control characters, YAML syntax errors, a second document, an empty file, nesting,
        aliases or nodes beyond the limits; located at the file, line and column.
    """
    bad = _NON_PRINTABLE.search(text)
    if bad and not (bad.start() == 0 and bad.group() == "\ufeff"):
        line, col = line_col(text, bad.start())
        where_in = format_loc((*loc, *path_at(text, bad.start())))
        raise ScenarioError(
            f"{shown}:{line}:{col}: {where_in}: control character "
            f"U+{ord(bad.group()):04X} in the text, expected printable characters, tabs "
            "and line breaks only"
        )
    composer = _Composer(text, budget)
    try:
        node = composer.compose()
    except _LimitError as exc:
        line, col = exc.mark.line + 1, exc.mark.column + 1
        raise ScenarioError(
            f"{shown}:{line}:{col}: {format_loc((*loc, *composer.path))}: {exc.message}"
        ) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        problem = exc.problem or exc.context or "invalid YAML"
        if exc.context and exc.problem:
            problem = f"{exc.context}: {exc.problem}"
        raise ScenarioError(
            f"{shown}:{line}:{col}: {format_loc((*loc, *composer.path))}: YAML syntax error: "
            f"{one_line(problem)}, expected well-formed YAML"
        ) from None
    except yaml.YAMLError as exc:  # pragma: no cover - the checks above pre-empt these
        raise ScenarioError(
            f"{shown}:1:1: {format_loc(loc)}: YAML error: {one_line(exc)}, expected "
            "well-formed YAML"
        ) from None
    if node is None:
        raise ScenarioError(
            f"{shown}:1:1: {format_loc(loc)}: the file is empty, expected a mapping"
        )
    return node


def path_at(text: str, offset: int) -> Loc:
    """The field path being read at character ``offset`` (for errors the parser cannot place)."""
    try:
        # PyYAML's own reader rejects control characters as soon as it is made
        composer = _Composer(text[:offset], Budget())
    except yaml.YAMLError:
        return ()
    composer.track = True
    try:
        composer.compose()
    except Exception:  # noqa: BLE001 - the prefix is cut mid-value: any error is expected
        pass
    return composer.last


class _LimitError(Exception):
    """Raised inside the composer; turned into a located ScenarioError by the caller."""

    def __init__(self, mark: Any, message: str) -> None:
        super().__init__(message)
        self.mark = mark
        self.message = message


def _parser(text: str) -> Any:
    if LIBYAML_PARSER is not None:
        return LIBYAML_PARSER(text)
    return _PyParser(text)  # pragma: no cover


class _PyParser(yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser):
    """The pure-Python event parser (used where PyYAML lacks libyaml)."""

    def __init__(self, text: str) -> None:
        yaml.reader.Reader.__init__(self, text)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)


class _Composer:
    """Compose a YAML event stream into nodes, with depth, alias and node limits.

    Unlike PyYAML's composer it is bounded: at most :data:`MAX_DEPTH` levels, at most
    :data:`MAX_ALIASES` alias references and at most :data:`MAX_NODES` nodes. ``path`` is the
    field being read, left as it was when an error is raised (for the error's field path).
    """

    def __init__(self, text: str, budget: Budget) -> None:
        self.parser = _parser(text)
        self.resolver = yaml.resolver.Resolver()
        self.budget = budget
        self.anchors: dict[str, yaml.Node] = {}
        self.sizes: dict[int, int] = {}
        """Expanded size of each anchored node, once it is complete."""
        self.aliases = 0
        self.path: list[str | int] = []
        self.last: Loc = ()
        """With ``track``: the path of the last value started (see :func:`path_at`)."""
        self.track = False

    def compose(self) -> yaml.Node | None:
        p = self.parser
        p.get_event()  # stream start
        if p.check_event(StreamEndEvent):
            return None
        p.get_event()  # document start
        node, _ = self._node(1)
        p.get_event()  # document end
        if not p.check_event(StreamEndEvent):
            event = p.get_event()
            raise yaml.composer.ComposerError(
                None, None, "a second document (---) in the file", event.start_mark
            )
        return node

    def _node(self, depth: int) -> tuple[yaml.Node, int]:
        """Compose the next value; return it and its size once aliases are expanded."""
        p = self.parser
        event = p.peek_event()
        if self.track:
            self.last = tuple(self.path)
        if depth > MAX_DEPTH:
            raise _LimitError(
                event.start_mark,
                f"nesting deeper than {MAX_DEPTH} levels, expected at most {MAX_DEPTH} "
                "(ocl_sim.spec.budget.MAX_DEPTH)",
            )
        self.budget.composed += 1
        if self.budget.composed > MAX_NODES:
            raise _LimitError(
                event.start_mark,
                f"more than {MAX_NODES:,} values, expected at most {MAX_NODES:,} "
                "(ocl_sim.spec.budget.MAX_NODES)",
            )
        if p.check_event(AliasEvent):
            p.get_event()
            self.aliases += 1
            name = one_line(event.anchor)[:40]
            if self.aliases > MAX_ALIASES:
                raise _LimitError(
                    event.start_mark,
                    f"more than {MAX_ALIASES:,} aliases (*name) in one file, expected at most "
                    f"{MAX_ALIASES:,} (ocl_sim.spec.budget.MAX_ALIASES)",
                )
            if event.anchor not in self.anchors:
                raise _LimitError(
                    event.start_mark,
                    f"alias *{name} names no anchor, expected an anchor (&{name}) defined "
                    "before it",
                )
            target = self.anchors[event.anchor]
            size = self.sizes.get(id(target))
            if size is None:  # the anchored value is still open: it would contain itself
                raise _LimitError(
                    event.start_mark,
                    f"recursive alias *{name} (the value contains itself), expected a finite value",
                )
            return target, size
        anchor = event.anchor
        if anchor is not None and anchor in self.anchors:
            raise _LimitError(
                event.start_mark,
                f"anchor &{one_line(anchor)[:40]} defined twice, expected each anchor once",
            )
        if p.check_event(ScalarEvent):
            p.get_event()
            tag = event.tag
            if tag is None or tag == "!":
                tag = self.resolver.resolve(ScalarNode, event.value, event.implicit)
            node: yaml.Node = ScalarNode(
                tag, event.value, event.start_mark, event.end_mark, style=event.style
            )
            if anchor is not None:
                self.anchors[anchor] = node
                self.sizes[id(node)] = 1
            return node, 1
        p.get_event()
        tag = event.tag
        if is_sequence := isinstance(event, SequenceStartEvent):
            if tag is None or tag == "!":
                tag = self.resolver.resolve(SequenceNode, None, event.implicit)
            node = SequenceNode(tag, [], event.start_mark, None, flow_style=event.flow_style)
        elif isinstance(event, MappingStartEvent):
            if tag is None or tag == "!":
                tag = self.resolver.resolve(MappingNode, None, event.implicit)
            node = MappingNode(tag, [], event.start_mark, None, flow_style=event.flow_style)
        else:  # pragma: no cover - the parser yields nothing else here
            raise _LimitError(event.start_mark, "unexpected YAML event, expected a value")
        if anchor is not None:
            self.anchors[anchor] = node
        total = 1
        if is_sequence:
            index = 0
            while not p.check_event(SequenceEndEvent):
                self.path.append(index)
                mark = p.peek_event().start_mark
                child, size = self._node(depth + 1)
                total = self._grow(total, size, mark)
                node.value.append(child)
                self.path.pop()
                index += 1
        else:
            while not p.check_event(MappingEndEvent):
                mark = p.peek_event().start_mark
                key, size = self._node(depth + 1)
                total = self._grow(total, size, mark)
                self.path.append(key.value if isinstance(key, ScalarNode) else "?")
                mark = p.peek_event().start_mark
                value, size = self._node(depth + 1)
                total = self._grow(total, size, mark)
                node.value.append((key, value))
                self.path.pop()
        node.end_mark = p.get_event().end_mark
        if anchor is not None:
            self.sizes[id(node)] = total
        return node, total

    def _grow(self, total: int, size: int, mark: Any) -> int:
        total += size
        if total > MAX_NODES:
            raise _LimitError(
                mark,
                f"more than {MAX_NODES:,} values once aliases are expanded (an alias bomb?), "
                f"expected at most {MAX_NODES:,} (ocl_sim.spec.budget.MAX_NODES)",
            )
        return total
