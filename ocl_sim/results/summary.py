"""The clause-9 summary of a run: ``summary.json`` (keys :data:`SUMMARY_KEYS`).

Plain JSON, documented in ``docs/results.md``. :func:`write_summary` writes it (NaN as
``null``), :func:`read_summary` reads it back and :func:`summary_problems` says what keeps a
parsed file from being a run's summary (the structure ``ocl report`` renders).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "PANTOGRAPH_KEYS",
    "SUMMARY_KEYS",
    "is_sha256",
    "json_type_name",
    "read_summary",
    "summary_problems",
    "write_summary",
]

#: Top-level keys of ``summary.json`` (issue 4, item 5).
SUMMARY_KEYS = (
    "scenario",
    "ocl_sim_version",
    "input_sha256",
    "speed_kmh",
    "filter",
    "analysis_section_m",
    "solver",
    "pantographs",
    "checks",
    "verdict",
)
#: Keys of each entry of ``summary["pantographs"]``.
PANTOGRAPH_KEYS = (
    "index",
    "mean_N",
    "std_N",
    "std_0_5_N",
    "std_5_20_N",
    "std_0_20_N",
    "max_N",
    "min_N",
    "stat_max_N",
    "stat_min_N",
    "skewness",
    "excess_kurtosis",
    "contact_loss_pct",
    "contact_loss_unfiltered_pct",
    "contact_point_range_mm",
    "max_uplift_support_mm",
    "uplift_at_supports",
)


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


def write_summary(summary: dict[str, Any], path: Path) -> Path:
    """Write ``summary.json`` (keys :data:`SUMMARY_KEYS`; NaN written as ``null``).

    Raises
    ------
    ValueError
        If a required key is missing.
    """
    missing = [k for k in SUMMARY_KEYS if k not in summary]
    if missing:
        raise ValueError(f"summary lacks {missing}")
    for p in summary["pantographs"]:
        lacking = [k for k in PANTOGRAPH_KEYS if k not in p]
        if lacking:
            raise ValueError(f"summary pantograph {p.get('index')} lacks {lacking}")
    path = Path(path)
    path.write_text(json_text(summary) + "\n", encoding="utf-8")
    return path


def read_summary(path: Path) -> dict[str, Any]:
    """Read a ``summary.json``."""
    return json.loads(Path(path).read_text(encoding="utf-8"))


# The structure of summary.json that ``ocl report`` needs. A spec is a type name, a dict of
# {key: spec} (a key ending in "?" is optional), ("list", spec), ("list2", spec) (exactly two),
# ("map", spec) (str keys) or ("enum", values).
_NUM = "number"  # int or float, never bool
_NUM_OR_NULL = "number|null"  # non-finite numbers are written as null
_CHECK_SPEC = {
    "quantity": "str",
    "pantograph": "int",
    "value": _NUM_OR_NULL,
    "shown?": _NUM_OR_NULL,
    "lower": _NUM_OR_NULL,
    "upper": _NUM_OR_NULL,
    "passed": "bool",
    "passed_strict?": "bool",
    "clause": "str",
}
_PANTOGRAPH_SPEC: dict[str, Any] = {
    "index": "int",
    "name?": "str",
    **{k: _NUM_OR_NULL for k in PANTOGRAPH_KEYS if k not in ("index", "uplift_at_supports")},
    "uplift_at_supports": (
        "list",
        {"support": "str", "x_m": _NUM, "uplift_mm": _NUM_OR_NULL},
    ),
    "histogram?": {"edges_N": ("list", _NUM), "counts": ("list", _NUM)},
}
_SUMMARY_SPEC: dict[str, Any] = {
    "scenario": "str",
    "ocl_sim_version": "str",
    "input_sha256": "sha256",
    "input_files": ("map", "str"),
    "speed_kmh": _NUM,
    "filter": {
        "kind": "str",
        "order": "int",
        "cutoff_Hz": _NUM,
        "design_cutoff_Hz": _NUM,
        "zero_phase": "bool",
        "effective_order": "int",
        "note": "str",
    },
    "analysis_section_m": ("list2", _NUM),
    "solver": {
        "element_length_m": _NUM,
        "time_step_s": _NUM,
        "integrator": "str",
        "contact_stiffness_N_m": _NUM,
        "hht_alpha": _NUM,
        "rayleigh_on": "str",
    },
    "run?": {
        "leading_x0_m": _NUM_OR_NULL,
        "run_in_m": ("list", _NUM_OR_NULL),
        "duration_s": _NUM_OR_NULL,
        "passes": "int",
        "uplift_force_N?": ("list", _NUM_OR_NULL),
        "advisories?": ("list", "str"),
    },
    "equilibrium?": {
        "droppers": "int",
        "slack_at_rest": (
            "list",
            {"tension_length": "str", "span": "int", "x_m": _NUM, "gap_mm": _NUM},
        ),
    },
    "pantographs": ("list", _PANTOGRAPH_SPEC),
    "checks": ("list", _CHECK_SPEC),
    "checks_total?": "int",
    "checks_passed?": "int",
    "checks_passed_strict?": "int",
    "verdict": "str",
    "verdict_strict?": "str",
    "trustworthy?": "bool",
    "untrustworthy_reasons?": ("list", "str"),
}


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


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


_HEX = frozenset("0123456789abcdef")


def is_sha256(v: Any) -> bool:
    """Whether ``v`` is a SHA-256 as this package writes it: 64 lower-case hex digits."""
    return isinstance(v, str) and len(v) == 64 and set(v) <= _HEX


_SCALARS: dict[str, tuple[str, Any]] = {
    "str": ("a string", lambda v: isinstance(v, str)),
    "int": ("an integer", lambda v: isinstance(v, int) and not isinstance(v, bool)),
    "bool": ("true or false", lambda v: isinstance(v, bool)),
    _NUM: ("a number", _is_number),
    _NUM_OR_NULL: ("a number or null", lambda v: v is None or _is_number(v)),
    "sha256": ("64 lower-case hex digits (a SHA-256)", is_sha256),
}


def _check(value: Any, spec: Any, where: str, out: list[str]) -> None:
    if isinstance(spec, str):
        expected, ok = _SCALARS[spec]
        if not ok(value):
            out.append(f"{where}: is {json_type_name(value)}, expected {expected}")
        return
    if isinstance(spec, dict):
        if not isinstance(value, dict):
            out.append(f"{where}: is {json_type_name(value)}, expected an object")
            return
        for key, sub in spec.items():
            name, optional = (key[:-1], True) if key.endswith("?") else (key, False)
            path = f"{where}.{name}" if where else name
            if name not in value:
                if not optional:
                    out.append(f"{path}: missing, expected it as in docs/results.md")
                continue
            _check(value[name], sub, path, out)
        return
    kind, sub = spec
    if kind in ("list", "list2"):
        if not isinstance(value, list):
            out.append(f"{where}: is {json_type_name(value)}, expected a list")
            return
        if kind == "list2" and len(value) != 2:
            out.append(f"{where}: has {len(value)} entries, expected 2")
            return
        for i, v in enumerate(value):
            _check(v, sub, f"{where}[{i}]", out)
        return
    if kind == "map":
        if not isinstance(value, dict):
            out.append(f"{where}: is {json_type_name(value)}, expected an object")
            return
        for k, v in value.items():
            _check(v, sub, f"{where}[{json.dumps(k)}]", out)
        return
    raise AssertionError(spec)  # pragma: no cover


def summary_problems(summary: Any) -> list[str]:
    """What keeps a parsed ``summary.json`` from being a run's summary: one line per problem.

    Checks the structure the report is made of (keys and types, docs/results.md) and that the
    counts and verdicts follow from the checks: a ``pass`` only where every check passed.
    Each line is ``field.path: what it is, expected what``; empty when the summary is sound.
    """
    out: list[str] = []
    if not isinstance(summary, dict):
        return [f"the top level: is {json_type_name(summary)}, expected an object"]
    _check(summary, _SUMMARY_SPEC, "", out)
    if out:
        return out
    pantographs, checks = summary["pantographs"], summary["checks"]
    if not pantographs:
        out.append("pantographs: is empty, expected one entry per pantograph")
    for i, p in enumerate(pantographs):
        if p["index"] != i + 1:
            out.append(f"pantographs[{i}].index: is {p['index']}, expected {i + 1}")
        n, n0 = len(p["uplift_at_supports"]), len(pantographs[0]["uplift_at_supports"])
        if n != n0:
            out.append(
                f"pantographs[{i}].uplift_at_supports: has {n} entries, expected {n0} "
                "(those of pantograph 1)"
            )
        hist = p.get("histogram")
        if hist and hist["counts"] and len(hist["edges_N"]) != len(hist["counts"]) + 1:
            out.append(
                f"pantographs[{i}].histogram.edges_N: has {len(hist['edges_N'])} entries, "
                f"expected {len(hist['counts']) + 1} (one more than counts)"
            )
    for i, c in enumerate(checks):
        if not 1 <= c["pantograph"] <= len(pantographs):
            out.append(
                f"checks[{i}].pantograph: is {c['pantograph']}, expected 1 to {len(pantographs)}"
            )
    passed = sum(1 for c in checks if c["passed"])
    strict = sum(1 for c in checks if c.get("passed_strict", c["passed"]))
    for key, count in (
        ("checks_total", len(checks)),
        ("checks_passed", passed),
        ("checks_passed_strict", strict),
    ):
        if key in summary and summary[key] != count:
            out.append(f"{key}: is {summary[key]}, expected {count} (from checks)")
    for key, n in (("verdict", passed), ("verdict_strict", strict)):
        if summary.get(key) == "pass" and not (checks and n == len(checks)):
            out.append(
                f'{key}: is "pass", expected "pass" only where every check passed '
                f"({n} of {len(checks)} checks pass)"
            )
    return out
