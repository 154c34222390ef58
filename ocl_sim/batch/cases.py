"""Cases: one run each of a sweep or a batch, with the id that names its results folder.

A sweep's cases come from :mod:`ocl_sim.batch.plan`; a batch's (``ocl run DIR/ --jobs N``) from
the scenario files :func:`yaml_files` finds, one case per scenario (:func:`batch_cases`).
"""

from __future__ import annotations

import collections
import hashlib
import json
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from pydantic import TypeAdapter, ValidationError

from ocl_sim import __version__
from ocl_sim.errors import ScenarioError
from ocl_sim.spec.files import LoadedScenario, resolved_yaml
from ocl_sim.spec.kinds import kind_of_file
from ocl_sim.spec.loader import load_document
from ocl_sim.spec.locations import display_path
from ocl_sim.spec.scenario import Scenario, ScenarioName
from ocl_sim.spec.sweep import parse_field_path, template_fields

__all__ = [
    "Case",
    "batch_cases",
    "cache_key",
    "case_ids",
    "check_distinct_names",
    "id_problem",
    "template_ids",
    "describe_case",
    "yaml_files",
]


def cache_key(resolved: str, version: str = __version__) -> str:
    """SHA-256 of a case's resolved scenario YAML and the tool version that runs it."""
    return hashlib.sha256(f"{resolved}\n--- ocl-sim {version}\n".encode()).hexdigest()


@dataclass(frozen=True)
class Case:
    """One run of a sweep or a batch."""

    id: str
    """Folder and scenario name."""
    scenario: Scenario
    values: dict[str, Any] = field(default_factory=dict)
    """Field path → value of every grid and zip field."""
    input_files: dict[str, str] = field(default_factory=dict)
    """SHA-256 of the files the case was made from (summary.json ``input_files``)."""

    @property
    def resolved(self) -> str:
        """The resolved scenario YAML (``scenario.resolved.yaml``)."""
        return resolved_yaml(self.scenario)

    @cached_property
    def key(self) -> str:
        """The cache key: :func:`cache_key` of the resolved scenario (computed once: dumping
        the YAML takes milliseconds)."""
        return cache_key(self.resolved)


def describe_case(case: Case, varied: Iterable[str]) -> str:
    """One line: id, the values of the varied fields, cache key (``--dry-run``)."""
    return (
        f"{case.id}  "
        + "  ".join(f"{p}={json.dumps(case.values[p])}" for p in varied)
        + f"  key {case.key[:12]}"
    )


# -- case ids of a sweep ----------------------------------------------------------------------
def _safe(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.\-]+", "_", text).strip("_.") or "x"


def _value_label(value: Any, index: int) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:g}".replace("+", "")
    if isinstance(value, str):
        return _safe(value)
    return f"v{index + 1}"


def case_ids(
    combos: Sequence[Sequence[tuple[str, Any, int]]], varied: tuple[str, ...]
) -> list[str]:
    """Readable, unique case ids from the varied fields (``speed_kmh-250_n_spans-9``).

    A field is named by its last name (the whole path where two varied fields share it); a
    value that is not a number or a name by its position in its list (``train-v2``).
    """
    short = {}
    for path in varied:
        names = [p for p in parse_field_path(path) if isinstance(p, str)]
        short[path] = _safe(names[-1])
    if len(set(short.values())) < len(short):
        short = {p: _safe(p) for p in varied}
    ids = []
    for n, combo in enumerate(combos):
        parts = [f"{short[p]}-{_value_label(v, i)}" for p, v, i in combo if p in short]
        text = "_".join(parts) if parts else "base"
        if len(text) > 100:
            text = f"case-{n + 1:04d}"
        ids.append(text)
    # an id given to several cases: each but the last gets a number (``current`` counts the
    # ids as they now are, renamed ones included; a linear pass, not ids.count per case)
    current = collections.Counter(ids)
    seen: dict[str, int] = {}
    for n, text in enumerate(ids):
        if current[text] > 1:
            seen[text] = seen.get(text, 0) + 1
            ids[n] = f"{text[:90]}-{seen[text]}"
            current[text] -= 1
            current[ids[n]] += 1
    return ids


# -- case ids from a template (``sweep.case_id``) ---------------------------------------------
#: A case id is a scenario name and a folder name: the rule of ``Scenario.name``.
_NAME = TypeAdapter(ScenarioName)


def _template_value(path: str, value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        text = format(value, "g")  # 90.0 -> 90, 0.0005 -> 0.0005, 1e+06 -> 1e06 below
        return (text if float(text) == value else repr(value)).replace("+", "")
    if isinstance(value, str):
        return value
    raise ValueError(
        f"{{{path}}} takes the value {json.dumps(value)}, expected numbers, names or booleans "
        "in a case id"
    )


def template_ids(
    template: str,
    combos: Sequence[Sequence[tuple[str, Any, int]]],
    slot_of: dict[str, str],
) -> list[str]:
    """The case ids of a ``sweep.case_id`` template: each braced field replaced by the case's
    value (an int as written, a float as ``format(v, 'g')`` where that is the value, else in
    full; an exponent without ``+``; a string as it is; ``true``/``false``).

    Parameters
    ----------
    template
        The template (:func:`ocl_sim.spec.sweep.template_fields` accepts it).
    combos
        Per case: (field path, value, index in its list) of every grid and zip field.
    slot_of
        Braced text → the grid or zip path it names (every braced text of the template).

    Raises
    ------
    ValueError
        If a braced field takes a list, a mapping or null.
    """
    pieces = re.split(r"\{([^{}]*)\}", template)  # text, field, text, field, …, text
    fields = template_fields(template)
    ids = []
    for combo in combos:
        values = {p: v for p, v, _ in combo}
        out = []
        for n, piece in enumerate(pieces):
            if n % 2 == 0:
                out.append(piece)
            else:
                path = slot_of[fields[n // 2]]
                out.append(_template_value(path, values[path]))
        ids.append("".join(out))
    return ids


def id_problem(ids: Sequence[str], combos: Sequence[Sequence[tuple[str, Any, int]]]) -> str | None:
    """Why ``ids`` cannot name the cases (None when they can): an id that is no valid folder
    and scenario name (``Scenario.name``'s rule), or one id of two cases."""
    first: dict[str, int] = {}
    for n, text in enumerate(ids):
        try:
            _NAME.validate_python(text)
        except ValidationError:
            return (
                f"case {n + 1} gets the id {text!r}, expected a folder name: letters, digits, "
                "_, - and ., a letter or digit first, at most 100 characters"
            )
        m = first.setdefault(text, n)
        if m != n:
            differ = [
                p for (p, a, _), (_, b, _) in zip(combos[m], combos[n], strict=True) if a != b
            ]
            return (
                f"cases {m + 1} and {n + 1} both get the id {text!r}, expected one id per case "
                f"(add {' or '.join('{' + p + '}' for p in differ)} to the template)"
            )
    return None


# -- the cases of a batch ---------------------------------------------------------------------
def yaml_files(paths: Iterable[Path], kind: str | None = None) -> list[Path]:
    """The files named, and the ``*.yaml``/``*.yml`` files under the folders named (sorted).

    With ``kind`` (``"scenario"``), a folder's files of another kind are left out: components
    and sweep files declare theirs in their schema comment
    (:func:`ocl_sim.spec.kinds.kind_of_file`). A file named is kept whatever its kind: the
    loader says what is wrong with it.
    """
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            found = sorted(p for p in path.rglob("*.y*ml") if p.suffix in {".yaml", ".yml"})
            files.extend(p for p in found if kind is None or kind_of_file(p) == kind)
        else:
            files.append(path)
    return files


def _name_mark(path: Path) -> str:
    """Where ``name`` is written in a scenario file (``file:line:col``)."""
    try:
        return str(load_document(path).mark(("name",)))
    except Exception:  # noqa: BLE001 - only for the message: the file loaded a moment ago
        return f"{display_path(path)}:1:1"


def check_distinct_names(loaded: Iterable[LoadedScenario]) -> None:
    """Every scenario of one ``ocl run`` needs a name of its own (its results folder).

    Raises
    ------
    ScenarioError
        One line per scenario whose name an earlier one has, at its ``name`` (exit 2).
    """
    first: dict[str, LoadedScenario] = {}
    problems = []
    for item in loaded:
        name = item.scenario.name
        other = first.setdefault(name, item)
        if other is item:
            continue
        if Path(other.path).resolve() == Path(item.path).resolve():
            why = f"{display_path(item.path)} is given twice"
        else:
            why = f"{name!r} is also the name of {display_path(other.path)}"
        problems.append(
            f"{_name_mark(item.path)}: name: {why}, expected distinct names (one results "
            "folder each)"
        )
    if problems:
        raise ScenarioError(problems)


def batch_cases(loaded: Iterable[LoadedScenario]) -> list[Case]:
    """One case per scenario, named by the scenario (``ocl run DIR/ --jobs N``).

    Raises
    ------
    ScenarioError
        If two scenarios share a name (they would share a results folder).
    """
    loaded = list(loaded)
    check_distinct_names(loaded)
    return [Case(i.scenario.name, i.scenario, {}, i.input_hashes()) for i in loaded]
