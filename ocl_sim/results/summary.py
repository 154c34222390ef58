"""The clause-9 summary of a run: ``summary.json`` (keys :data:`SUMMARY_KEYS`).

The typed contract of docs/results.md, :class:`~ocl_sim.results.contract.Summary`:
:func:`write_summary` writes one (NaN as ``null``), :func:`read_summary` reads one back, checked;
:meth:`Summary.problems <ocl_sim.results.contract.Summary.problems>` says what keeps parsed JSON
from being a run's summary. :func:`json_text` is the JSON writer of the other results files.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from ocl_sim.results.contract import Summary
from ocl_sim.results.pantograph_results import PantographResult

__all__ = [
    "PANTOGRAPH_KEYS",
    "SUMMARY_KEYS",
    "is_sha256",
    "json_text",
    "json_type_name",
    "read_summary",
    "write_summary",
]

#: Top-level keys of ``summary.json``: the fields of :class:`~ocl_sim.results.contract.Summary`.
SUMMARY_KEYS = tuple(Summary.model_fields)
#: Keys of each entry of ``summary.json`` ``pantographs``: the fields of
#: :class:`~ocl_sim.results.pantograph_results.PantographResult`.
PANTOGRAPH_KEYS = tuple(PantographResult.model_fields)


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"{type(o).__name__} is not JSON serialisable")


def _finite(o: Any) -> Any:
    """Replace non-finite floats by ``None`` (JSON has no NaN)."""
    if isinstance(o, float | np.floating):
        return float(o) if np.isfinite(o) else None
    if isinstance(o, dict):
        return {k: _finite(v) for k, v in o.items()}
    if isinstance(o, list | tuple):
        return [_finite(v) for v in o]
    return o


def json_text(data: Any, indent: int | None = 2) -> str:
    """``data`` as JSON text the way every results file writes it: NaN and infinities as
    ``null`` (JSON has none), numpy scalars and arrays as plain numbers and lists.

    Parameters
    ----------
    data
        Plain data (dicts, lists, numbers, strings), numpy values allowed.
    indent
        Indentation of the text; ``None`` for one line.
    """
    return json.dumps(_finite(data), indent=indent, default=_json_default, allow_nan=False)


def write_summary(summary: Summary, path: Path) -> Path:
    """Write ``summary.json``: :meth:`Summary.to_json` (NaN written as ``null``)."""
    path = Path(path)
    path.write_text(summary.to_json(), encoding="utf-8")
    return path


def read_summary(path: Path) -> Summary:
    """Read and check a ``summary.json`` (:meth:`Summary.from_json_file`).

    Raises
    ------
    ScenarioError
        One located line per problem, ``<path>: field.path: what is wrong`` (exit 2).
    """
    return Summary.from_json_file(path)


def json_type_name(v: Any) -> str:
    """What a parsed JSON value is, as said in a problem line ("a string", "null", ...)."""
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, int | float):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, dict):
        return "an object"
    return type(v).__name__  # pragma: no cover - JSON has no other types


_HEX = frozenset("0123456789abcdef")


def is_sha256(v: Any) -> bool:
    """Whether ``v`` is a SHA-256 as this package writes it: 64 lower-case hex digits."""
    return isinstance(v, str) and len(v) == 64 and set(v) <= _HEX
