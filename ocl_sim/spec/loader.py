"""Load scenario YAML files safely, resolve ``include:``, and keep where each value was written.

:func:`load_document` reads a file and the files it includes into plain data (mappings, lists,
numbers, text, true/false, null) and the :class:`~ocl_sim.spec.locations.Mark` of every value,
so that a validation error names the file, line and column of the offending value even when it
comes from an included component. The work is bounded whatever the input; each step has its
module:

- :mod:`~ocl_sim.spec.reading`: regular files only, of bounded size, as UTF-8 text;
- :mod:`~ocl_sim.spec.safe_yaml`: text to a YAML node tree with nesting, aliases and nodes
  counted;
- :mod:`~ocl_sim.spec.includes`: ``include:`` paths, their confinement to the scenario's folder
  tree, the shipped library and ``OCL_SIM_INCLUDE_PATH``, and the deep merge;
- :mod:`~ocl_sim.spec.budget`: the limits, each far above what the shipped library needs and
  each reported as a located error (exit status 2), never a hang, a ``MemoryError`` or a
  ``RecursionError``.

This module builds the values from the nodes: plain scalars only (no tags, no merge keys),
string keys, each key once, includes resolved without cycles.
"""

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, ScalarNode, SequenceNode

from ocl_sim.errors import ScenarioError
from ocl_sim.spec.budget import MAX_DEPTH, MAX_NODES, Budget
from ocl_sim.spec.includes import (
    INCLUDE_KEY,
    include_path,
    include_prefix,
    include_roots,
    include_target,
    merge,
)
from ocl_sim.spec.locations import LoadedDocument, Loc, Mark, display_path, format_loc
from ocl_sim.spec.reading import os_reason, read_text
from ocl_sim.spec.safe_yaml import compose_document
from ocl_sim.spec.text import one_line, short_repr

SCHEMA_COMMENT = "# yaml-language-server: $schema="
"""How a component file's first line names its JSON Schema (see :mod:`ocl_sim.spec.kinds`)."""

_STANDARD_COLLECTION_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


def load_document(path: str | Path, include_path: Iterable[str | Path] = ()) -> LoadedDocument:
    """Load a YAML file with its includes resolved, with bounded work (see :mod:`.budget`).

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
            f"({os_reason(exc)}), expected a YAML file"
        ) from None
    loader = _Loader(doc, include_roots(root, include_path))
    doc.data = loader.load_file(root, (), (), None)
    doc.marks.setdefault((), Mark(loader.name(root), 1, 1))
    return doc


def _mark(file: str, node: yaml.Node) -> Mark:
    return Mark(file, node.start_mark.line + 1, node.start_mark.column + 1)


class _Loader:
    """Everything one document load shares: the budget, the allowed folders, the results."""

    def __init__(self, doc: LoadedDocument, roots: tuple[Path, ...]) -> None:
        self.doc = doc
        self.roots = roots
        self.budget = Budget()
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

    def load_file(self, path: Path, loc: Loc, stack: tuple[Path, ...], where: Mark | None) -> Any:
        """The values of one file, read at ``loc`` (included at ``where``, or the root file)."""
        shown = self.name(path)
        prefix = include_prefix(where, loc) if where else f"{shown}:1:1: {format_loc(loc)}: "
        if path in stack:
            chain = " -> ".join(one_line(p.name) for p in (*stack, path))
            raise ScenarioError(
                f"{prefix}include cycle ({chain}), expected includes without a cycle"
            )
        if len(stack) > MAX_DEPTH:
            raise ScenarioError(
                f"{prefix}includes nested more than {MAX_DEPTH} files deep, expected at most "
                f"{MAX_DEPTH} (ocl_sim.spec.budget.MAX_DEPTH)"
            )
        text = read_text(path, shown, prefix, loc, self.budget)
        if path not in self.doc.files:
            self.doc.files.append(path)
        node = compose_document(text, self.budget, shown, loc)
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
                "(ocl_sim.spec.budget.MAX_NODES)"
            )
        if len(loc) > MAX_DEPTH:
            raise ScenarioError(
                f"{_mark(name, node)}: {format_loc(loc[:MAX_DEPTH])}: nesting deeper than "
                f"{MAX_DEPTH} levels (includes counted), expected at most {MAX_DEPTH} "
                "(ocl_sim.spec.budget.MAX_DEPTH)"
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
            value = (
                self.scalar(value_node, name, (*loc, INCLUDE_KEY))
                if isinstance(value_node, ScalarNode)
                else None
            )
            target = include_target(value, where, loc, self.budget)
            path = include_path(file, target, self.roots, where, loc)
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
            result[key] = merge(result.get(key), value)
        return result
