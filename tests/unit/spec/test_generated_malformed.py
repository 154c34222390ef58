"""Generated malformed input through `ocl validate`: exit 2 with located lines, never a traceback.

Every field of every shipped scenario and component file is mutated (wrong types, NaN/inf,
negative, zero, huge, tags, unknown and missing keys), and every file gets the structural
mutations (duplicate keys, tabs, binary, truncation, non-UTF-8, control characters, deep
nesting, alias bombs, several documents); the include mechanism gets its own cases (cycles,
fan-out, missing files, folders, FIFOs, devices, absolute and ``../`` paths, symbolic-link
loops, the include path setting). Each case is validated in-process with the CLI and must

- exit with the status its mutation decides: 2 where the schema (read independently from the
  models' annotations, not by pydantic) or the YAML rejects the file, 0 for mutations that keep
  the file valid, 0 or 2 where only a cross-field rule can tell (a schema-valid value);
- print, on exit 2, only lines ``file:line:col: field.path: message``, each naming a file that
  exists and a line within it, no line twice, no traceback;
- write nothing and finish within :data:`CASE_SECONDS`.
"""

import functools
import itertools
import math
import os
import re
import shutil
import time
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import annotated_types
import pytest
import yaml
from builders import COMPONENTS, SCENARIOS
from pydantic import BaseModel
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.spec import budget, includes, loader, locations
from ocl_sim.spec.kinds import KINDS, kind_of_file

SOURCES = sorted(SCENARIOS.glob("*.yaml")) + sorted(COMPONENTS.rglob("*.yaml"))
CASE_SECONDS = 2.0
"""Time bound of one case (in-process `ocl validate`; the slowest shipped file takes ~0.05 s)."""
LINE = re.compile(
    r"^(?P<file>[^\n]+?):(?P<line>\d+):(?P<col>\d+): "
    r"(?P<path>\(document\)|[A-Za-z_\[\"][^ ]*|\S*\[\".*?\"\]\S*): (?P<msg>\S.*)$"
)
EITHER = "0 or 2"
runner = CliRunner()


# -- the schema, read from the models' annotations ------------------------------------------


@dataclass
class FieldKind:
    """What a field accepts, as its annotation says (an oracle independent of pydantic)."""

    base: str  # float, int, bool, str, lit, model, list, dict, any
    nullable: bool = False
    required: bool = False
    lower: float | None = None
    lower_strict: bool = False
    upper: float | None = None
    choices: tuple = ()
    min_len: int | None = None
    model: type[BaseModel] | None = None
    item: Any = None


def _kind(tp: Any, value: Any, required: bool = False, metadata: list | None = None) -> FieldKind:
    metadata = list(metadata or [])
    nullable = False
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp, *extra = typing.get_args(tp)
            for item in extra:
                metadata.extend(getattr(item, "metadata", [item]))
            continue
        if origin in (typing.Union, types.UnionType):
            members = [a for a in typing.get_args(tp) if a is not type(None)]
            nullable |= len(members) < len(typing.get_args(tp))
            if len(members) == 1:
                tp = members[0]
                continue
            tp = _pick_member(members, value)
            continue
        break
    kind = FieldKind(base="any", nullable=nullable, required=required)
    for item in metadata:
        if isinstance(item, annotated_types.Gt):
            kind.lower, kind.lower_strict = item.gt, True
        elif isinstance(item, annotated_types.Ge):
            kind.lower = item.ge
        elif isinstance(item, annotated_types.Le):
            kind.upper = item.le
        elif isinstance(item, annotated_types.MinLen):
            kind.min_len = item.min_length
    origin = typing.get_origin(tp)
    if origin is typing.Literal:
        kind.base, kind.choices = "lit", typing.get_args(tp)
    elif origin is list:
        kind.base, kind.item = "list", typing.get_args(tp)[0]
    elif origin is dict:
        kind.base, kind.item = "dict", typing.get_args(tp)[1]
    elif isinstance(tp, type) and issubclass(tp, BaseModel):
        kind.base, kind.model = "model", tp
    elif tp in (float, int, bool, str):
        kind.base = tp.__name__
    return kind


def _pick_member(members: list, value: Any) -> Any:
    """The member of a discriminated union that the data's ``kind`` names."""
    for member in members:
        inner = member
        while typing.get_origin(inner) is typing.Annotated:
            inner = typing.get_args(inner)[0]
        if (
            isinstance(inner, type)
            and issubclass(inner, BaseModel)
            and "kind" in inner.model_fields
        ):
            tag = typing.get_args(inner.model_fields["kind"].annotation)
            if isinstance(value, dict) and value.get("kind") in tag:
                return member
    return members[0]


def field_kind(root: type[BaseModel], data: Any, path: tuple) -> FieldKind | None:
    """The kind of the field at ``path`` of ``data`` (a file of model ``root``); None: unknown."""
    kind = FieldKind(base="model", model=root, required=True)
    current = data
    for part in path:
        if kind.base == "model" and isinstance(part, str):
            info = kind.model.model_fields.get(part)
            if info is None:
                return None
            current = current.get(part) if isinstance(current, dict) else None
            kind = _kind(info.annotation, current, info.is_required(), info.metadata)
        elif kind.base == "list" and isinstance(part, int):
            current = current[part] if isinstance(current, list) else None
            kind = _kind(kind.item, current, True)
        elif kind.base == "dict" and isinstance(part, str):
            current = current.get(part) if isinstance(current, dict) else None
            kind = _kind(kind.item, current, True)
        else:
            return None
    return kind


def schema_accepts(kind: FieldKind, value: Any) -> bool | None:
    """Whether the field accepts ``value`` by its annotation; None where a rule may decide."""
    if value is None:
        return None if kind.nullable else False
    if kind.base in ("float", "int"):
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if not number or (kind.base == "int" and not isinstance(value, int)):
            return False
        if isinstance(value, float) and not math.isfinite(value):
            return False
        if kind.lower is not None and (
            value < kind.lower or (kind.lower_strict and value == kind.lower)
        ):
            return False
        if kind.upper is not None and value > kind.upper:
            return False
        return None
    if kind.base == "bool":
        return None if isinstance(value, bool) else False
    if kind.base == "str":
        if not isinstance(value, str) or (kind.min_len and len(value) < kind.min_len):
            return False
        return None
    if kind.base == "lit":
        same_type = [c for c in kind.choices if type(c) is type(value)]
        return None if value in same_type else False
    if kind.base in ("model", "dict"):
        return None if isinstance(value, dict) else False
    if kind.base == "list":
        return None if isinstance(value, list) else False
    return None


# -- cases ------------------------------------------------------------------------------------


@dataclass
class Case:
    """One generated input: how to write it, what to validate, what exit status to expect."""

    id: str
    write: Callable[[Path], Path]
    """Given the case folder (a copy of the library's layout), write the case, return the file
    to validate."""
    expect: int | str
    env: dict[str, str] = field(default_factory=dict)
    one_line: bool = False
    """A single problem: exactly one error line."""
    at_line: int | None = None
    """The line of the case file that the error must name (a value the schema rejects)."""


def _relative(source: Path) -> Path:
    return source.relative_to(SCENARIOS)


def _header(text: str) -> str:
    first = text.splitlines()[0] if text else ""
    return first + "\n" if first.startswith(loader.SCHEMA_COMMENT) else ""


def _write_text(
    source: Path, text: str | bytes | Callable[[], str | bytes], tag: str
) -> Callable[[Path], Path]:
    rel = _relative(source)

    def write(folder: Path) -> Path:
        target = folder / rel.parent / f"{rel.stem}__{tag}.yaml"
        nonlocal text
        if callable(text):
            text = text()
        if isinstance(text, bytes):
            target.write_bytes(text)
        else:
            target.write_text(text, encoding="utf-8", newline="")
        return target

    return write


_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
_READER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

#: Value mutations: (name, YAML text, the value YAML reads from it; None: not a plain value).
VALUES: list[tuple[str, str, Any]] = [
    ("text", "'abc'", "abc"),
    ("numeric_text", "'12.5'", "12.5"),
    ("true", "true", True),
    ("null", "null", None),
    ("list", "[1, 2]", [1, 2]),
    ("mapping", "{a: 1}", {"a": 1}),
    ("nan", ".nan", math.nan),
    ("inf", ".inf", math.inf),
    ("minus_inf", "-.inf", -math.inf),
    ("negative", "-1.5", -1.5),
    ("zero", "0", 0),
    ("huge", "1.0e+300", 1.0e300),
    ("float_overflow", "1.0e+999", math.inf),
    ("huge_integer", "1" * 5000, "never"),
    ("python_tag", '!!python/object/apply:os.system ["true"]', "never"),
    ("python_name", "!!python/name:os.system", "never"),
    ("binary_tag", "!!binary aGVsbG8=", b"hello"),
    ("timestamp", "2020-01-01", "never"),
    ("bad_timestamp", "2020-13-45", "never"),
    ("local_tag", "!custom 1", "never"),
]


def _paths(data: Any, prefix: tuple = ()):
    yield prefix, data
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _paths(value, (*prefix, i))


def _shape(root: type[BaseModel], data: Any, path: tuple) -> tuple:
    """``path`` with list indices and the names of dict entries collapsed (one case a field)."""
    out = []
    for n, part in enumerate(path):
        parent = field_kind(root, data, path[:n])
        if isinstance(part, int):
            out.append("[]")
        elif parent is not None and parent.base == "dict":
            out.append("<name>")
        else:
            out.append(part)
    return tuple(out)


def _delete(data: Any, path: tuple) -> Any:
    import copy

    data = copy.deepcopy(data)
    parent = data
    for part in path[:-1]:
        parent = parent[part]
    del parent[path[-1]]
    return data


def _dump(header: str, data: Any) -> str:
    return header + yaml.dump(data, Dumper=_DUMPER, sort_keys=False, allow_unicode=True, width=1000)


def _expect(accepted: bool | None) -> int | str:
    return 2 if accepted is False else EITHER


@functools.cache
def _source(source: Path) -> tuple[str, Any, type[BaseModel]]:
    text = source.read_text(encoding="utf-8")
    return _header(text), yaml.load(text, Loader=_READER), KINDS[kind_of_file(source)]


@functools.cache
def _spans(source: Path) -> dict[tuple, tuple[int, int, int]]:
    """Where each value is written in ``source``: start and end offset, 1-based line."""
    spans: dict[tuple, tuple[int, int, int]] = {}

    def walk(node: yaml.Node, path: tuple) -> None:
        spans[path] = (node.start_mark.index, node.end_mark.index, node.start_mark.line + 1)
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                walk(value, (*path, key.value))
        elif isinstance(node, yaml.SequenceNode):
            for i, value in enumerate(node.value):
                walk(value, (*path, i))

    walk(yaml.compose(source.read_text(encoding="utf-8"), Loader=yaml.SafeLoader), ())
    return spans


def _mutated(source: Path, path: tuple, how: str, snippet: str = "") -> Callable[[], str]:
    """The text of ``source`` with the value at ``path`` replaced (in place: comments, layout
    and every other line kept), or the field deleted or doubled by an unknown key."""

    def make() -> str:
        header, data, _ = _source(source)
        if how == "value":
            text = source.read_text(encoding="utf-8")
            start, end, _ = _spans(source)[path]
            old = text[start:end]
            tail = old[len(old.rstrip()) :]  # a block value ends with its line break
            return text[:start] + snippet + tail + text[end:]
        changed = _delete(data, path)
        if how == "unknown":
            parent = changed
            for part in path[:-1]:
                parent = parent[part]
            value = _get(data, path)
            parent[f"{path[-1]}_typo"] = value
            parent[path[-1]] = value
        return _dump(header, changed)

    return make


def _get(data: Any, path: tuple) -> Any:
    for part in path:
        data = data[part]
    return data


#: Fields already given every value mutation, by (root model, field shape): the same field in
#: another file (annexA_id1 ... annexA_id5, the four pantographs) gets a rotating few.
_FULL: set[tuple] = set()
_ROTATION = itertools.count()
#: Value mutations every field gets where first seen; the others rotate, ``_EXTRA_VALUES`` at
#: a time, and a field seen before gets one of all in turn.
CORE = {"text", "true", "null", "nan", "negative", "zero", "huge"}
_EXTRA_VALUES = 1


def field_cases(source: Path) -> list[Case]:
    """Value, deletion and unknown-key mutations of every field of one file."""
    _, data, root = _source(source)
    stem = f"{_relative(source).with_suffix('')}"
    cases, seen = [], set()
    for path, value in _paths(data):
        if not path or path[-1] == includes.INCLUDE_KEY:
            continue  # the includes have cases of their own
        shape = _shape(root, data, path)
        if shape in seen:
            continue
        seen.add(shape)
        kind = field_kind(root, data, path)
        assert kind is not None, (source, path)  # every shipped field is in the schema
        where = locations.format_loc(path)
        group = isinstance(value, (dict, list))
        first = (root, shape) not in _FULL
        _FULL.add((root, shape))
        offset = next(_ROTATION)
        if group:  # a group of fields (mapping, list) gets the type mutations only
            values = [v for v in VALUES if v[0] in ("text", "true", "null", "list")]
            values = [values[0], values[1 + offset % 3]] if first else [values[offset % 4]]
        elif first:
            values = [v for v in VALUES if v[0] in CORE]
            extra = [v for v in VALUES if v[0] not in CORE]
            values += [extra[(offset + i) % len(extra)] for i in range(_EXTRA_VALUES)]
        else:
            values = [VALUES[offset % len(VALUES)]]
        for name, snippet, read in values:
            accepted = False if read == "never" else schema_accepts(kind, read)
            if isinstance(read, bytes):
                accepted = False  # strict models take no bytes
            cases.append(
                Case(
                    f"{stem}:{where}:{name}",
                    _write_text(source, _mutated(source, path, "value", snippet), f"v{len(cases)}"),
                    _expect(accepted),
                    one_line=accepted is False and not group,
                    at_line=_spans(source)[path][2] if accepted is False and not group else None,
                )
            )
        if isinstance(path[-1], int) or (not first and offset % 4):
            continue
        cases.append(
            Case(
                f"{stem}:{where}:deleted",
                _write_text(source, _mutated(source, path, "delete"), f"d{len(cases)}"),
                2 if kind.required and len(path) == 1 else EITHER,
            )
        )
        parent = field_kind(root, data, path[:-1])
        if first and parent is not None and parent.base == "model":
            cases.append(
                Case(
                    f"{stem}:{where}:unknown_key",
                    _write_text(source, _mutated(source, path, "unknown"), f"u{len(cases)}"),
                    2,
                    one_line=True,
                )
            )
    return cases


def _lines(text: str) -> list[str]:
    return text.splitlines(keepends=True)


def structure_cases(source: Path, full: bool) -> list[Case]:
    """Mutations of the text of one file (syntax, encoding, aliases, nesting).

    Those that depend on where in the file they are made are made in every file; those that do
    not (appended bombs, deep nesting, whole-file replacements) only where ``full``.
    """
    text = source.read_text(encoding="utf-8")
    stem = f"{_relative(source).with_suffix('')}"
    lines = _lines(text)
    body = [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")]
    top = [i for i in body if not lines[i][0].isspace()]
    indented = [i for i in body if lines[i].startswith("  ")]
    cases: list[Case] = []

    def add(name: str, new: str | bytes, expect: int | str, one_line: bool = False) -> None:
        cases.append(
            Case(
                f"{stem}:{name}",
                _write_text(source, new, f"s{len(cases)}"),
                expect,
                one_line=one_line,
            )
        )

    add("unchanged", text, 0)
    add("crlf", text.replace("\n", "\r\n"), 0)
    add("bom", "\ufeff" + text, 0)
    add("trailing_comment", text + "# the end\n", 0)
    first = top[0]
    add(
        "duplicate_first_key",
        "".join(lines[: first + 1] + [lines[first]] + lines[first + 1 :]),
        2,
        one_line=True,
    )
    last = top[-1]
    add("duplicate_last_key", text + ("" if text.endswith("\n") else "\n") + lines[last], 2)
    if indented:
        i = indented[len(indented) // 2]
        add(
            "tab_indent",
            "".join(lines[:i] + ["\t" + lines[i].lstrip(" ")] + lines[i + 1 :]),
            2,
            one_line=True,
        )
    for fraction in (0.3, 0.5, 0.8):
        cut = int(len(text) * fraction)
        add(f"truncated_{int(fraction * 100)}", text[:cut], 2)
    add("truncated_to_header", "".join(lines[: body[0]]), 2, one_line=True)
    mid = len(text) // 2
    add(
        "binary_zeros", (text[:mid] + "\x00\x00\x00" + text[mid:]).encode("utf-8"), 2, one_line=True
    )
    add("non_utf8_byte", text[:mid].encode() + b"\xff\xfe" + text[mid:].encode(), 2, one_line=True)
    for char in ("\x01", "\x1b", "\x7f", "\ufffe"):
        add(f"control_U+{ord(char):04X}", text[:mid] + char + text[mid:], 2, one_line=True)
    if not full:
        return cases
    add("empty", "", 2, one_line=True)
    add("only_spaces", "   \n\n", 2, one_line=True)
    add("a_list", "- 1\n- 2\n", 2, one_line=True)
    add("a_scalar", "just text\n", 2, one_line=True)
    add("two_documents", text + "---\nname: again\n", 2, one_line=True)
    add("binary_noise", bytes(range(256)) * 4, 2, one_line=True)
    add(
        "latin1",
        (text + "description2: caf\u00e9\n").encode("latin-1", "replace"),
        2,
        one_line=True,
    )
    add("utf16", text.encode("utf-16"), 2, one_line=True)
    add("deep_list_100", text + "deep: " + "[" * 100 + "]" * 100 + "\n", 2, one_line=True)
    add("deep_list_5000", text + "deep: " + "[" * 5000 + "]" * 5000 + "\n", 2, one_line=True)
    add(
        "deep_map_1000", text + "deep: " + "{a: " * 1000 + "1" + "}" * 1000 + "\n", 2, one_line=True
    )
    add(
        "deep_block_300",
        text + "".join(" " * i + "a:\n" for i in range(300)) + " " * 300 + "1\n",
        2,
        one_line=True,
    )
    bomb = ["lol0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    bomb += [f"lol{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 10)]
    add("alias_bomb_9", text + "\n".join(bomb) + "\n", 2, one_line=True)
    add("alias_bomb_9_at_top", "\n".join(bomb) + "\n" + text, 2, one_line=True)
    add("alias_recursive", text + "loop: &r [*r]\n", 2, one_line=True)
    add("alias_recursive_map", text + "loop: &r {a: *r}\n", 2, one_line=True)
    add("alias_undefined", text + "ref: *nowhere\n", 2, one_line=True)
    add("alias_duplicate_anchor", text + "x1: &a 1\nx2: &a 2\n", 2, one_line=True)
    many = "many: [" + ", ".join(["*m"] * 1500) + "]\n"
    add("alias_many", text + "m0: &m 1\n" + many, 2, one_line=True)
    add("merge_key", text + "base: &b {x: 1}\nother: {<<: *b}\n", 2, one_line=True)
    add("complex_key", text + "? [a, b]\n: 1\n", 2, one_line=True)
    add("integer_key", text + "12: 1\n", 2, one_line=True)
    add("python_tag_document", '!!python/object/apply:os.system ["true"]\n', 2, one_line=True)
    add("set_tag", text + "tagged: !!set {a, b}\n", 2, one_line=True)
    add("huge_line", text + "long: " + "x" * 200_000 + "\n", 2, one_line=True)
    return cases


def _component(kind: str) -> Path:
    return next(p for p in SOURCES if "components" in p.parts and kind in p.parts)


SCENARIO = SCENARIOS / "annexA_id1.yaml"
CATENARY = COMPONENTS / "catenaries" / "annexA_ac_simple.yaml"


def _scenario_with(include: str, extra: Callable[[Path], None] | None = None, name: str = "x"):
    """Write annexA_id1 with its catenary include replaced (``extra`` prepares more files)."""
    text = SCENARIO.read_text(encoding="utf-8")
    old = "catenary: {include: components/catenaries/annexA_ac_simple.yaml}"
    assert old in text

    def write(folder: Path) -> Path:
        if extra is not None:
            extra(folder)
        target = folder / f"annexA_id1__inc_{name}.yaml"
        target.write_text(text.replace(old, f"catenary: {{include: {include}}}"), encoding="utf-8")
        return target

    return write


def include_cases() -> list[Case]:
    """The include mechanism: cycles, fan-out, odd files, paths outside the allowed folders."""
    cases: list[Case] = []

    def add(name: str, include: str, expect: int, extra=None, env=None) -> None:
        cases.append(
            Case(
                f"include:{name}",
                _scenario_with(include, extra, name),
                expect,
                env=env or {},
                one_line=expect == 2,
            )
        )

    def cyclic(folder: Path) -> None:
        (folder / "cyc_a.yaml").write_text("include: cyc_b.yaml\n")
        (folder / "cyc_b.yaml").write_text("include: cyc_a.yaml\n")

    def fan_out(folder: Path) -> None:
        for i in range(25):
            body = f"a: {{include: fan{i + 1}.yaml}}\nb: {{include: fan{i + 1}.yaml}}\n"
            (folder / f"fan{i}.yaml").write_text(body if i < 24 else "z: 1\n")

    def wide(folder: Path) -> None:
        body = "".join(f"k{i}: {{include: leaf.yaml}}\n" for i in range(300))
        (folder / "wide.yaml").write_text(body)
        (folder / "leaf.yaml").write_text("z: 1\n")

    def chain(folder: Path) -> None:
        for i in range(300):
            (folder / f"chain{i}.yaml").write_text(f"include: chain{i + 1}.yaml\n")
        (folder / "chain300.yaml").write_text("z: 1\n")

    def fifo(folder: Path) -> None:
        if not (folder / "pipe.yaml").exists():
            os.mkfifo(folder / "pipe.yaml")

    def loop(folder: Path) -> None:
        for a, b in (("loop_a.yaml", "loop_b.yaml"), ("loop_b.yaml", "loop_a.yaml")):
            if not (folder / a).is_symlink():
                (folder / a).symlink_to(b)

    def link_in(folder: Path) -> None:
        if not (folder / "link_in.yaml").is_symlink():
            (folder / "link_in.yaml").symlink_to(
                folder / "components/catenaries/annexA_ac_simple.yaml"
            )

    def link_out(folder: Path) -> None:
        outside = folder.parent / "outside"
        outside.mkdir(exist_ok=True)
        shutil.copy(CATENARY, outside / "cat.yaml")
        if not (folder / "link_out.yaml").is_symlink():
            (folder / "link_out.yaml").symlink_to(outside / "cat.yaml")

    def outside(folder: Path) -> None:
        (folder.parent / "outside").mkdir(exist_ok=True)
        shutil.copy(CATENARY, folder.parent / "outside" / "cat.yaml")

    def big(folder: Path) -> None:
        with open(folder / "big.yaml", "wb") as fh:  # sparse: costs no disk
            fh.truncate(budget.MAX_FILE_BYTES + 1)

    def binary(folder: Path) -> None:
        (folder / "noise.yaml").write_bytes(bytes(range(256)))

    def a_list(folder: Path) -> None:
        (folder / "list.yaml").write_text("- 1\n- 2\n")

    def empty(folder: Path) -> None:
        (folder / "empty.yaml").write_text("")

    def broken(folder: Path) -> None:
        (folder / "broken.yaml").write_text("name: [unclosed\n")

    def bad_value(folder: Path) -> None:
        text = CATENARY.read_text().replace("tension_N: 22000", "tension_N: true")
        (folder / "bad_value.yaml").write_text(text)

    shipped = COMPONENTS / "catenaries" / "annexA_ac_simple.yaml"
    add("relative_ok", "components/catenaries/annexA_ac_simple.yaml", 0)
    add("dot_segments_ok", "components/../components/catenaries/./annexA_ac_simple.yaml", 0)
    add("shipped_absolute_ok", str(shipped), 0)
    add("symlink_inside_ok", "link_in.yaml", 0, link_in)
    add("self", "annexA_id1__inc_self.yaml", 2)
    add("cycle", "cyc_a.yaml", 2, cyclic)
    add("fan_out_2^25", "fan0.yaml", 2, fan_out)
    add("wide_300", "wide.yaml", 2, wide)
    add("chain_300", "chain0.yaml", 2, chain)
    add("missing", "components/catenaries/no_such.yaml", 2)
    add("folder", "components", 2)
    add("folder_dot", ".", 2)
    add("fifo", "pipe.yaml", 2, fifo)
    add("dev_zero", "/dev/zero", 2)
    add("dev_urandom", "/dev/urandom", 2)
    add("dev_null", "/dev/null", 2)
    add("etc_passwd", "/etc/passwd", 2)
    add("proc_self", "/proc/self/environ", 2)
    add("dot_dot_escape", "../outside/cat.yaml", 2, outside)
    add("dot_dot_deep", "../../../../../../../../etc/hostname", 2)
    add("symlink_loop", "loop_a.yaml", 2, loop)
    add("symlink_outside", "link_out.yaml", 2, link_out)
    add("too_big", "big.yaml", 2, big)
    add("binary", "noise.yaml", 2, binary)
    add("holds_a_list", "list.yaml", 2, a_list)
    add("empty_file", "empty.yaml", 2, empty)
    add("syntax_error_inside", "broken.yaml", 2, broken)
    add("bad_value_inside", "bad_value.yaml", 2, bad_value)
    add("nul", '"a\\0b"', 2)
    add("newline", '"a\\nb.yaml"', 2)
    add("empty_string", "''", 2)
    add("number", "12", 2)
    add("null", "null", 2)
    add("list", "[a.yaml]", 2)
    add("mapping", "{a: b}", 2)
    add("alias_bomb", "*x", 2)
    add("tilde_home", "~/nothing_here.yaml", 2)
    add("long_name", "a" * 5000 + ".yaml", 2)
    # the include path setting widens the allowed folders, and only those
    add(
        "widened_by_env",
        "../outside/cat.yaml",
        0,
        outside,
        env={includes.INCLUDE_PATH_ENV: "{case}/../outside"},
    )
    add(
        "widened_elsewhere",
        "../outside/cat.yaml",
        2,
        outside,
        env={includes.INCLUDE_PATH_ENV: "/nonexistent" + os.pathsep + "{case}/components"},
    )
    return cases


#: The first file of each kind gets every structural mutation.
_FULL_STRUCTURE = {
    SCENARIOS / "annexA_id1.yaml",
    COMPONENTS / "catenaries" / "annexA_ac_simple.yaml",
    COMPONENTS / "pantographs" / "annexA_ac.yaml",
    COMPONENTS / "solver" / "default.yaml",
}
CASES = [
    case
    for source in SOURCES
    for case in field_cases(source) + structure_cases(source, source in _FULL_STRUCTURE)
]
CASES += include_cases()


def test_enough_cases_are_generated():
    assert len(CASES) >= 1000, len(CASES)
    assert len({c.id for c in CASES}) == len(CASES)


@pytest.fixture(scope="module")
def library(tmp_path_factory) -> Path:
    """A copy of the shipped library: each case writes its file(s) next to the originals."""
    root = tmp_path_factory.mktemp("malformed")
    folder = root / "scenarios"
    shutil.copytree(SCENARIOS, folder)
    return folder


def _listing(folder: Path) -> set[str]:
    return set(os.listdir(folder))


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_generated_case(case: Case, library: Path, monkeypatch):
    target = case.write(library)
    for key, value in case.env.items():
        monkeypatch.setenv(key, value.replace("{case}", str(library)))
    before = _listing(target.parent)
    start = time.perf_counter()
    result = runner.invoke(app, ["validate", str(target)])
    elapsed = time.perf_counter() - start
    assert elapsed < CASE_SECONDS, f"{elapsed:.2f} s"
    assert _listing(target.parent) == before, "validate wrote a file"
    output = result.stdout + result.stderr
    assert "Traceback" not in output
    assert result.exit_code in (0, 2), (result.exit_code, output, result.exception)
    if result.exit_code == 2:
        assert result.exception is None or isinstance(result.exception, SystemExit)
    expected = (0, 2) if case.expect == EITHER else (case.expect,)
    assert result.exit_code in expected, output
    lines = result.stderr.splitlines()
    if result.exit_code == 0:
        assert not lines and result.stdout.startswith("ok"), output
        return
    assert lines and not result.stdout, output
    assert len(set(lines)) == len(lines), lines
    for line in lines:
        m = LINE.match(line)
        assert m, line
        named = Path(m["file"])
        assert named.exists() or named.is_symlink(), line
        if named.is_file():
            n_lines = len(named.read_bytes().splitlines()) + 1
            assert 1 <= int(m["line"]) <= n_lines, line
    if case.one_line:
        assert len(lines) == 1, lines
    if case.at_line is not None:
        m = LINE.match(lines[0])
        assert Path(m["file"]).resolve() == target.resolve(), lines
        assert int(m["line"]) == case.at_line, lines


#: A sample of the rejected cases for `ocl run` (slow tests): bad input stops it before anything
#: is written (its output folder included), in a real process, without a traceback.
RUN_SAMPLE = [c for c in CASES if c.expect == 2 and not c.env][::80]


@pytest.mark.slow
@pytest.mark.parametrize("case", RUN_SAMPLE, ids=[c.id for c in RUN_SAMPLE])
def test_generated_case_through_run(case: Case, library: Path, tmp_path):
    import subprocess
    import sys

    target = case.write(library)
    output = tmp_path / "results"
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "ocl_sim.cli", "run", str(target), "-o", str(output), "-q"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert time.perf_counter() - start < 60
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.splitlines()
    assert lines and all(LINE.match(line) for line in lines), lines
    assert not output.exists(), "ocl run wrote its output folder for bad input"
