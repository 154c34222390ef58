"""Load scenario YAML files safely, resolve ``include:``, and report errors with file:line:col.

A mapping with an ``include: PATH`` key is replaced by the mapping in PATH (relative to the
including file), deep-merged with the mapping's other keys, which override. Every value keeps
the location where it was written, so a validation error names the file, line and column of the
offending value even when it comes from an included component.

The loader does bounded work whatever the input (files travel between companies and are read
as a hostile user could write them): the limits below are each far above what the shipped
library needs and each is reported as a located error (exit status 2), never a hang, a
``MemoryError`` or a ``RecursionError``.

- only regular files are read (no folders, FIFOs, devices or sockets), each at most
  :data:`MAX_FILE_BYTES`, all together at most :data:`MAX_TOTAL_BYTES`;
- at most :data:`MAX_INCLUDES` includes are resolved (include fan-out), at most
  :data:`MAX_ALIASES` YAML aliases are read per file and at most :data:`MAX_NODES` values are
  built (alias and include expansion: "billion laughs"); nesting is at most :data:`MAX_DEPTH`;
- an included file must lie inside the including scenario's own folder tree (the folder of the
  file named on the command line), inside the shipped scenario and component library
  (:func:`ocl_sim.paths.scenarios_dir`), or inside a folder listed in the environment variable
  :data:`INCLUDE_PATH_ENV` (``OCL_SIM_INCLUDE_PATH``, folders separated by ``os.pathsep``).
  Paths are compared after symbolic links are resolved.
"""

import json
import os
import re
import stat
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import yaml
from pydantic import ValidationError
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
from ocl_sim.paths import scenarios_dir

try:  # libyaml's parser: ~25x faster than the pure-Python one; the composer below is ours
    from yaml.cyaml import CParser as _FastParser
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    _FastParser = None

INCLUDE_KEY = "include"
SCHEMA_COMMENT = "# yaml-language-server: $schema="

INCLUDE_PATH_ENV = "OCL_SIM_INCLUDE_PATH"
"""Environment variable: extra folders (``os.pathsep``-separated) that ``include:`` may read
from, besides the scenario's own folder tree and the shipped library."""

MAX_FILE_BYTES = 4 * 1024 * 1024
"""Largest file read [bytes]: 4 MiB. The largest shipped file (the B.2 line) is 39 KB, so this
leaves a factor of 100; it stops ``/dev/zero``-like inputs and runaway generated files."""

MAX_TOTAL_BYTES = 16 * 1024 * 1024
"""Most bytes read for one document, its includes counted each time they are read: 16 MiB.
The largest shipped scenario (``annexB2.yaml``) reads 43 KB in all."""

MAX_INCLUDES = 256
"""Most ``include:`` resolutions for one document: 256. Shipped scenarios use 3; this stops an
exponential fan-out (files that include the next one twice) long before it costs anything."""

MAX_ALIASES = 1000
"""Most YAML alias references (``*name``) in one file: 1,000. The shipped files use none."""

MAX_NODES = 250_000
"""Most values (mappings, lists, scalars, keys included) composed or built for one document,
after alias and include expansion: 250,000. The largest shipped document has ~2,700; this
stops alias "billion laughs" bombs in well under a second."""

MAX_DEPTH = 64
"""Deepest nesting of mappings and lists, includes counted: 64 levels; also the longest chain of
files including one another. Shipped files reach 6 levels and a chain of 2 files."""

Loc = tuple[str | int, ...]

# The characters YAML 1.1 allows (PyYAML's Reader.NON_PRINTABLE) less a stray byte-order mark
# (libyaml rejects it).
_NON_PRINTABLE = re.compile(
    "[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufefe\uff00-\ufffd\U00010000-\U0010ffff]"
)
_LINE_BREAK = re.compile("\r\n|[\n\r\x85\u2028\u2029]")
_STANDARD_COLLECTION_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


class Mark(NamedTuple):
    """A position in a source file (1-based line and column); one for every value loaded."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass
class LoadedDocument:
    """A YAML document with includes resolved, and where each value was written."""

    data: Any
    marks: dict[Loc, Mark] = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)
    """Every file read, the root file first (for input hashes)."""

    def mark(self, loc: Loc) -> Mark:
        """Return the mark of ``loc`` or of its nearest ancestor that has one."""
        for n in range(len(loc), -1, -1):
            found = self.marks.get(tuple(loc[:n]))
            if found is not None:
                return found
        return Mark(display_path(self.files[0]) if self.files else "<input>", 1, 1)


_PLAIN_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def format_loc(loc: Loc) -> str:
    """Render a field path as ``a.b[2].c`` (the form ``ocl show`` and sweeps use).

    Keys that are not plain names are quoted: ``dropper_tables["B.11"]``.
    """
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif _PLAIN_KEY.match(str(part)):
            out += ("." if out else "") + str(part)
        else:
            out += f"[{json.dumps(str(part)[:60], ensure_ascii=False)}]"
    return one_line(out) or "(document)"


def one_line(text: str) -> str:
    """``text`` with line breaks and other control characters escaped (one terminal line)."""
    return _CONTROL.sub(lambda m: m.group().encode("unicode_escape").decode("ascii"), str(text))


_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\ud800-\udfff]")


def short_repr(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters (a value quoted in a message)."""
    if isinstance(value, (dict, list)):  # never expand a shared (aliased) structure
        return "a mapping" if isinstance(value, dict) else "a list"
    text = repr(value) if not isinstance(value, int) or abs(value) < 10**60 else "a huge integer"
    return one_line(text if len(text) <= limit else text[: limit - 3] + "...")


def display_path(path: str | Path) -> str:
    """A path as the user would type it: relative to the working directory when inside it."""
    try:
        return one_line(str(Path(path).resolve().relative_to(Path.cwd().resolve())))
    except (ValueError, OSError, RuntimeError):
        return one_line(str(path))


def _line_col(text: str, offset: int) -> tuple[int, int]:
    """1-based line and column of character ``offset`` (YAML's line breaks)."""
    lines = _LINE_BREAK.split(text[:offset])
    return len(lines), len(lines[-1]) + 1


class _Budget:
    """What one document may still cost: includes, bytes, nodes (see the limits above)."""

    def __init__(self) -> None:
        self.includes = 0
        self.bytes = 0
        self.composed = 0
        self.built = 0


class _LimitError(Exception):
    """Raised inside the composer; turned into a located ScenarioError by the caller."""

    def __init__(self, mark: Any, message: str) -> None:
        super().__init__(message)
        self.mark = mark
        self.message = message


def _parser(text: str) -> Any:
    if _FastParser is not None:
        return _FastParser(text)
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

    def __init__(self, text: str, budget: _Budget) -> None:
        self.parser = _parser(text)
        self.resolver = yaml.resolver.Resolver()
        self.budget = budget
        self.anchors: dict[str, yaml.Node] = {}
        self.sizes: dict[int, int] = {}
        """Expanded size of each anchored node, once it is complete."""
        self.aliases = 0
        self.path: list[str | int] = []
        self.last: Loc = ()
        """With ``track``: the path of the last value started (see :func:`_path_at`)."""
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
                "(ocl_sim.spec.loader.MAX_DEPTH)",
            )
        self.budget.composed += 1
        if self.budget.composed > MAX_NODES:
            raise _LimitError(
                event.start_mark,
                f"more than {MAX_NODES:,} values, expected at most {MAX_NODES:,} "
                "(ocl_sim.spec.loader.MAX_NODES)",
            )
        if p.check_event(AliasEvent):
            p.get_event()
            self.aliases += 1
            name = one_line(event.anchor)[:40]
            if self.aliases > MAX_ALIASES:
                raise _LimitError(
                    event.start_mark,
                    f"more than {MAX_ALIASES:,} aliases (*name) in one file, expected at most "
                    f"{MAX_ALIASES:,} (ocl_sim.spec.loader.MAX_ALIASES)",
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
                f"expected at most {MAX_NODES:,} (ocl_sim.spec.loader.MAX_NODES)",
            )
        return total


def _path_at(text: str, offset: int) -> Loc:
    """The field path being read at character ``offset`` (for errors the parser cannot place)."""
    composer = _Composer(text[:offset], _Budget())
    composer.track = True
    try:
        composer.compose()
    except Exception:  # noqa: BLE001 - the prefix is cut mid-value: any error is expected
        pass
    return composer.last


def _mark(file: str, node: yaml.Node) -> Mark:
    return Mark(file, node.start_mark.line + 1, node.start_mark.column + 1)


def include_roots(root_file: Path, extra: Iterable[str | Path] = ()) -> tuple[Path, ...]:
    """The folders ``include:`` may read from for the document ``root_file``.

    The root file's own folder (and everything below it), the shipped library, the folders in
    ``extra`` and those of the environment variable ``OCL_SIM_INCLUDE_PATH``.
    """
    roots = [root_file.parent, scenarios_dir()]
    env = os.environ.get(INCLUDE_PATH_ENV, "")
    roots += [Path(p) for p in (*extra, *env.split(os.pathsep)) if str(p).strip()]
    out = []
    for root in roots:
        try:
            out.append(Path(root).expanduser().resolve())
        except (OSError, RuntimeError, ValueError):
            continue
    return tuple(out)


class _Loader:
    """Everything one document load shares: the budget, the allowed folders, the results."""

    def __init__(self, doc: LoadedDocument, roots: tuple[Path, ...]) -> None:
        self.doc = doc
        self.roots = roots
        self.budget = _Budget()
        self.constructor = yaml.constructor.SafeConstructor()
        self._names: dict[Path, str] = {}
        self._last: tuple[Path | None, str] = (None, "")

    def name(self, path: Path) -> str:
        """The file's name as shown in messages (cached: called for every value)."""
        if path is self._last[0]:
            return self._last[1]
        if path not in self._names:
            self._names[path] = display_path(path)
        self._last = (path, self._names[path])
        return self._last[1]

    # -- files ------------------------------------------------------------------------------

    def read(self, path: Path, prefix: str, loc: Loc) -> str:
        """Read a regular file of bounded size as UTF-8 text (``prefix`` starts each error)."""
        shown = self.name(path)
        try:
            info = os.stat(path)
        except FileNotFoundError:
            raise ScenarioError(
                f"{prefix}file {shown} not found, expected an existing YAML file"
            ) from None
        except OSError as exc:
            raise ScenarioError(
                f"{prefix}cannot read {shown} ({_os_reason(exc)}), expected a readable YAML file"
            ) from None
        if not stat.S_ISREG(info.st_mode):
            raise ScenarioError(
                f"{prefix}{shown} is {_file_type(info.st_mode)}, expected a regular YAML file"
            )
        self._check_size(info.st_size, shown, prefix)
        try:
            # O_NONBLOCK: a file swapped for a FIFO after the stat above cannot block the open
            fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        except OSError as exc:
            raise ScenarioError(
                f"{prefix}cannot read {shown} ({_os_reason(exc)}), expected a readable YAML file"
            ) from None
        try:
            info = os.fstat(fd)
            if not stat.S_ISREG(info.st_mode):
                raise ScenarioError(
                    f"{prefix}{shown} is {_file_type(info.st_mode)}, expected a regular YAML file"
                )
            chunks = []
            size = 0
            while size <= MAX_FILE_BYTES:
                chunk = os.read(fd, min(1 << 20, MAX_FILE_BYTES + 1 - size))
                if not chunk:
                    break
                chunks.append(chunk)
                size += len(chunk)
        except OSError as exc:
            raise ScenarioError(
                f"{prefix}cannot read {shown} ({_os_reason(exc)}), expected a readable YAML file"
            ) from None
        finally:
            os.close(fd)
        self._check_size(size, shown, prefix)
        self.budget.bytes += size
        data = b"".join(chunks)
        try:
            return data.decode("utf-8")
        except UnicodeDecodeError as exc:
            good = data[: exc.start].decode("utf-8")
            line, col = _line_col(good, len(good))
            where = format_loc((*loc, *_path_at(good, len(good))))
            raise ScenarioError(
                f"{shown}:{line}:{col}: {where}: byte 0x{data[exc.start]:02x} is not "
                "UTF-8, expected a UTF-8 text file"
            ) from None

    def _check_size(self, size: int, shown: str, prefix: str) -> None:
        if size > MAX_FILE_BYTES:
            raise ScenarioError(
                f"{prefix}{shown} is larger than {MAX_FILE_BYTES:,} bytes, expected a smaller "
                "YAML file (ocl_sim.spec.loader.MAX_FILE_BYTES)"
            )
        if self.budget.bytes + size > MAX_TOTAL_BYTES:
            raise ScenarioError(
                f"{prefix}more than {MAX_TOTAL_BYTES:,} bytes read for one document, expected "
                "fewer or smaller includes (ocl_sim.spec.loader.MAX_TOTAL_BYTES)"
            )

    def load_file(self, path: Path, loc: Loc, stack: tuple[Path, ...], where: Mark | None) -> Any:
        shown = self.name(path)
        prefix = f"{where}: {format_loc((*loc, INCLUDE_KEY))}: " if where else f"{shown}:1:1: "
        if not where:
            prefix += f"{format_loc(loc)}: "
        if path in stack:
            chain = " -> ".join(one_line(p.name) for p in (*stack, path))
            raise ScenarioError(
                f"{prefix}include cycle ({chain}), expected includes without a cycle"
            )
        if len(stack) > MAX_DEPTH:
            raise ScenarioError(
                f"{prefix}includes nested more than {MAX_DEPTH} files deep, expected at most "
                f"{MAX_DEPTH} (ocl_sim.spec.loader.MAX_DEPTH)"
            )
        text = self.read(path, prefix, loc)
        if path not in self.doc.files:
            self.doc.files.append(path)
        bad = _NON_PRINTABLE.search(text)
        if bad and not (bad.start() == 0 and bad.group() == "\ufeff"):
            line, col = _line_col(text, bad.start())
            where_in = format_loc((*loc, *_path_at(text, bad.start())))
            raise ScenarioError(
                f"{shown}:{line}:{col}: {where_in}: control character "
                f"U+{ord(bad.group()):04X} in the text, expected printable characters, tabs "
                "and line breaks only"
            )
        composer = _Composer(text, self.budget)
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
        return self.build(node, path, loc, (*stack, path), set())

    # -- values -----------------------------------------------------------------------------

    def build(
        self, node: yaml.Node, file: Path, loc: Loc, stack: tuple[Path, ...], active: set[int]
    ) -> Any:
        name = self.name(file)
        self.budget.built += 1
        if self.budget.built > MAX_NODES:
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc)}: more than {MAX_NODES:,} values once "
                f"aliases and includes are expanded, expected at most {MAX_NODES:,} "
                "(ocl_sim.spec.loader.MAX_NODES)"
            )
        if len(loc) > MAX_DEPTH:
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc[:MAX_DEPTH])}: nesting deeper than "
                f"{MAX_DEPTH} levels (includes counted), expected at most {MAX_DEPTH} "
                "(ocl_sim.spec.loader.MAX_DEPTH)"
            )
        if isinstance(node, ScalarNode):
            return self.scalar(node, name, loc)
        if id(node) in active:
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc)}: recursive alias (the value contains "
                "itself), expected a finite value"
            )
        if node.tag not in _STANDARD_COLLECTION_TAGS:
            what = "mapping" if isinstance(node, MappingNode) else "list"
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc)}: tag {one_line(node.tag)[:60]} is not "
                f"supported, expected a plain {what} without a tag"
            )
        active.add(id(node))
        try:
            if isinstance(node, SequenceNode):
                items = []
                marks = self.doc.marks
                for i, child in enumerate(node.value):
                    child_loc = (*loc, i)
                    marks[child_loc] = _mark(name, child)
                    items.append(self.build(child, file, child_loc, stack, active))
                return items
            return self._mapping(node, file, loc, stack, active)
        finally:
            active.discard(id(node))

    def scalar(self, node: ScalarNode, name: str, loc: Loc) -> Any:
        """Construct a plain scalar; anything else is a located error."""
        if node.tag == "tag:yaml.org,2002:merge":
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc)}: merge keys (<<) are not supported, "
                "expected include: or the keys written out"
            )
        try:
            return self.constructor.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            problem = one_line(exc.problem or "cannot construct the value")
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc)}: {problem}, expected plain YAML values "
                "(numbers, text, true/false, null)"
            ) from None
        except (ValueError, TypeError, OverflowError, ArithmeticError) as exc:
            tag = one_line(node.tag.rsplit(":", 1)[-1])[:30]
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc)}: {short_repr(node.value)} cannot be "
                f"read as {tag} ({one_line(exc)[:80]}), expected plain YAML values "
                "(numbers, text, true/false, null)"
            ) from None

    def _mapping(
        self, node: MappingNode, file: Path, loc: Loc, stack: tuple[Path, ...], active: set[int]
    ) -> dict[str, Any]:
        name = self.name(file)
        entries: dict[str, tuple[yaml.Node, yaml.Node]] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode):
                what = "a mapping" if isinstance(key_node, MappingNode) else "a list"
                raise ScenarioError(
                    f"{_mark(name, key_node)}: {format_loc(loc)}: key is {what}, expected a "
                    "field name"
                )
            self.budget.built += 1
            key = self.scalar(key_node, name, loc)
            if not isinstance(key, str):
                raise ScenarioError(
                    f"{_mark(name, key_node)}: {format_loc(loc)}: key {short_repr(key)} is not "
                    "a string, expected a field name"
                )
            if key in entries:
                raise ScenarioError(
                    f"{_mark(name, key_node)}: {format_loc((*loc, key))}: duplicate key, "
                    "expected each key once"
                )
            entries[key] = (key_node, value_node)
        result: dict[str, Any] = {}
        if INCLUDE_KEY in entries:
            key_node, value_node = entries.pop(INCLUDE_KEY)
            where = _mark(name, value_node)
            target = self._include_target(value_node, name, loc, where)
            path = self._include_path(file, target, loc, where)
            included = self.load_file(path, loc, stack, where)
            if not isinstance(included, dict):
                raise ScenarioError(
                    f"{where}: {format_loc(loc)}: included file {short_repr(target)} holds no "
                    "mapping, expected a mapping of fields"
                )
            result.update(included)
        for key, (key_node, value_node) in entries.items():
            self.doc.marks[(*loc, key)] = _mark(name, key_node)
            value = self.build(value_node, file, (*loc, key), stack, active)
            result[key] = _merge(result.get(key), value)
        return result

    # -- includes ---------------------------------------------------------------------------

    def _include_target(self, node: yaml.Node, name: str, loc: Loc, where: Mark) -> str:
        here = f"{where}: {format_loc((*loc, INCLUDE_KEY))}: "
        target = (
            self.scalar(node, name, (*loc, INCLUDE_KEY)) if isinstance(node, ScalarNode) else None
        )
        if not isinstance(target, str) or not target.strip():
            raise ScenarioError(
                f"{here}include must be a file path, relative to the including file"
            )
        if "\0" in target or _CONTROL.search(target):
            raise ScenarioError(
                f"{here}include {short_repr(target)} holds a control character, expected a file "
                "path"
            )
        self.budget.includes += 1
        if self.budget.includes > MAX_INCLUDES:
            raise ScenarioError(
                f"{here}more than {MAX_INCLUDES} includes for one document, expected at most "
                f"{MAX_INCLUDES} (ocl_sim.spec.loader.MAX_INCLUDES)"
            )
        return target

    def _include_path(self, file: Path, target: str, loc: Loc, where: Mark) -> Path:
        here = f"{where}: {format_loc((*loc, INCLUDE_KEY))}: "
        try:
            path = (file.parent / Path(target).expanduser()).resolve()
        except RuntimeError:  # Python < 3.13: a symbolic link loop
            raise ScenarioError(
                f"{here}include {short_repr(target)} is a loop of symbolic links, expected a "
                "path to a file"
            ) from None
        except (OSError, ValueError) as exc:
            raise ScenarioError(
                f"{here}include {short_repr(target)} cannot be resolved ({_os_reason(exc)}), "
                "expected a path to a file"
            ) from None
        if not any(path.is_relative_to(root) for root in self.roots):
            raise ScenarioError(
                f"{here}include {short_repr(target)} is outside the scenario's folder "
                f"({display_path(self.roots[0])}) and the shipped library, expected a file "
                f"inside them or in a folder listed in {INCLUDE_PATH_ENV}"
            )
        return path


def _file_type(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _os_reason(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror:
        return one_line(exc.strerror)
    return one_line(exc.__class__.__name__)


def _merge(base: Any, override: Any) -> Any:
    """Deep-merge ``override`` into ``base`` (mappings merge, anything else replaces)."""
    if isinstance(base, dict) and isinstance(override, dict):
        merged = dict(base)
        for key, value in override.items():
            merged[key] = _merge(merged.get(key), value)
        return merged
    return override


def load_document(path: str | Path, include_path: Iterable[str | Path] = ()) -> LoadedDocument:
    """Load a YAML file with its includes resolved, with bounded work (see the module limits).

    Parameters
    ----------
    path
        The YAML file.
    include_path
        Folders ``include:`` may read from besides the file's own folder tree, the shipped
        library and the folders of ``OCL_SIM_INCLUDE_PATH``.

    Returns
    -------
    LoadedDocument
        The data, the mark of every value and the list of files read.

    Raises
    ------
    ScenarioError
        For unreadable files, YAML syntax errors, duplicate keys, missing includes, cycles,
        includes outside the allowed folders and inputs beyond the loader's limits.
    """
    doc = LoadedDocument(data=None)
    try:
        root = Path(path).resolve()
    except RuntimeError:
        raise ScenarioError(
            f"{display_path(path)}:1:1: (document): {one_line(str(path))} is a loop of symbolic "
            "links, expected a YAML file"
        ) from None
    except (OSError, ValueError) as exc:
        raise ScenarioError(
            f"{one_line(str(path))}:1:1: (document): cannot resolve the path "
            f"({_os_reason(exc)}), expected a YAML file"
        ) from None
    loader = _Loader(doc, include_roots(root, include_path))
    doc.data = loader.load_file(root, (), (), None)
    doc.marks.setdefault((), Mark(loader.name(root), 1, 1))
    return doc


def _data_loc(data: Any, loc: Loc) -> Loc:
    """Keep the parts of a pydantic error location that exist in the data (drop union tags)."""
    out: list[str | int] = []
    current = data
    for part in loc:
        if isinstance(current, dict) and isinstance(part, str) and part in current:
            current = current[part]
            out.append(part)
        elif isinstance(current, list) and isinstance(part, int) and 0 <= part < len(current):
            current = current[part]
            out.append(part)
        elif isinstance(current, dict) and isinstance(part, str) and not out[-1:] == [part]:
            # A missing field or a union/discriminator tag: keep a missing field name only when
            # it is the last part (the field that is required).
            if part is loc[-1]:
                out.append(part)
            continue
    return tuple(out)


def _describe(error: dict[str, Any]) -> str:
    kind = error.get("type", "")
    message = error.get("msg", "invalid value")
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    if kind == "extra_forbidden":
        return "unknown key, expected only the fields of the schema (see `ocl schema`)"
    if kind == "missing":
        return "required field is missing"
    value = error.get("input")
    if isinstance(value, (str, int, float, bool)) or value is None:
        return one_line(f"{message} (got {short_repr(value)})")
    return one_line(message)


def validation_messages(exc: ValidationError, doc: LoadedDocument) -> list[str]:
    """Turn a pydantic ValidationError into one ``file:line:col: path: message`` line per error."""
    lines = []
    seen = set()
    for error in exc.errors(include_url=False):
        loc = _data_loc(doc.data, tuple(error.get("loc", ())))
        line = f"{doc.mark(loc)}: {format_loc(loc)}: {_describe(error)}"
        if line not in seen:
            seen.add(line)
            lines.append(line)
    return lines
