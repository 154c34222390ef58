"""The summary table of a sweep: ``summary.csv``, one row per case (docs/sweeps.md).

Columns: the case id, each grid and zip field, status, verdict, the checks passed and in all,
the per-pantograph metrics (``p1.mean_N``, ``p1.std_N``, …) and the error of a failed case. A
case run now brings its summary with its outcome; only a cached case's is read from its folder.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any

from ocl_sim.batch.executors import Outcome
from ocl_sim.batch.plan import Sweep
from ocl_sim.errors import OclError
from ocl_sim.results.contract import Summary
from ocl_sim.spec.sweep import METRICS

__all__ = ["csv_text", "summary_of", "summary_rows"]


def summary_of(folder: Path) -> Summary | None:
    """The ``summary.json`` of a results folder (``None`` where there is none readable, or it is
    no :class:`~ocl_sim.results.contract.Summary`)."""
    try:
        return Summary.from_json_file(folder / "summary.json")
    except OclError:
        return None


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    if isinstance(value, (dict, list)):
        return json.dumps(value, separators=(",", ":"))
    return value


def summary_rows(
    sweep: Sweep, root: Path, outcomes: list[Outcome]
) -> tuple[list[dict[str, Any]], list[str]]:
    """The rows of ``summary.csv`` (plain values) and its columns.

    Each row's metrics come from its outcome's ``summary`` (see :class:`Outcome`); the row's
    ``_report`` is the case's report page, relative to ``root``.
    """
    rows = []
    n_pant = 0
    for case, o in zip(sweep.cases, outcomes, strict=True):
        row: dict[str, Any] = {"case": case.id}
        row.update({p: case.values[p] for p in sweep.fields})
        row["status"] = "error" if o.status == "error" else "ok"
        s = o.summary if o.status != "error" else None
        row["verdict"] = s.verdict if s else ""
        if s:
            row["checks_passed"] = s.checks_passed
            row["checks_total"] = s.checks_total
            for p in s.pantographs:
                for m in METRICS:  # fields of PantographResult
                    row[f"p{p.index}.{m}"] = getattr(p, m)
            n_pant = max(n_pant, len(s.pantographs))
        row["error"] = o.error or ""
        html = root / case.id / "report.html"
        row["_report"] = f"{case.id}/{'report.html' if html.is_file() else 'report.txt'}"
        rows.append(row)
    columns = ["case", *sweep.fields, "status", "verdict", "checks_passed", "checks_total"]
    columns += [f"p{i}.{m}" for i in range(1, n_pant + 1) for m in METRICS]
    columns.append("error")
    return rows, columns


def csv_text(rows: list[dict[str, Any]], columns: list[str]) -> str:
    """``summary.csv``: the header and one line per row (missing and non-finite values empty,
    lists and mappings as compact JSON)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for row in rows:
        w.writerow([_cell(row.get(c)) for c in columns])
    return buf.getvalue()
