"""``defects.csv``: the geometric defects drawn for a run, one row per drawn value.

Written by the run into its temporary folder with the other results (one rename makes them
appear together, :func:`ocl_sim.results.atomic.atomic_folder`), and only where the scenario
has ``catenary.defects`` (docs/results.md, docs/realistic_lines.md "Geometric defects").
Floats are written in Python's shortest round-trip form, so the file holds the values the
model used bit for bit.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable, Sequence
from pathlib import Path

__all__ = ["DEFECTS_COLUMNS", "DEFECTS_NAME", "read_defects_csv", "write_defects_csv"]

#: File name in the run folder.
DEFECTS_NAME = "defects.csv"
#: The columns, in order: the tension length; ``support`` or ``dropper``; the span number of a
#: dropper (0 for a support); the support number in its tension length, or the dropper number
#: in its span (from 1); the chainage [m]; ``cw_height``, ``cw_stagger`` or ``dropper_length``;
#: the tolerance there [mm]; the drawn deviation [mm]; whether the model applied it (a stagger
#: deviation at a support without a nominal stagger is drawn but not applied).
DEFECTS_COLUMNS = (
    "tension_length",
    "element",
    "span",
    "index",
    "chainage_m",
    "quantity",
    "tolerance_mm",
    "deviation_mm",
    "applied",
)


def _cell(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def write_defects_csv(path: Path, rows: Iterable[Sequence[object]]) -> None:
    """Write ``defects.csv``: a header of :data:`DEFECTS_COLUMNS`, then one line per row.

    Parameters
    ----------
    path
        Target file (inside the run's temporary folder).
    rows
        Sequences of the values of :data:`DEFECTS_COLUMNS`, in order
        (:class:`ocl_sim.model.defects.DefectRow`).
    """
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(DEFECTS_COLUMNS)
    for row in rows:
        if len(row) != len(DEFECTS_COLUMNS):
            raise ValueError(
                f"a defects row has {len(row)} values, expected {len(DEFECTS_COLUMNS)}"
            )
        writer.writerow([_cell(v) for v in row])
    Path(path).write_text(buffer.getvalue(), encoding="utf-8")


def read_defects_csv(path: Path) -> list[dict[str, object]]:
    """Read a ``defects.csv`` back: one dict per row, numbers as int or float."""
    out: list[dict[str, object]] = []
    with Path(path).open(encoding="utf-8", newline="") as f:
        for row in csv.DictReader(f):
            out.append(
                {
                    **row,
                    "span": int(row["span"]),
                    "index": int(row["index"]),
                    "chainage_m": float(row["chainage_m"]),
                    "tolerance_mm": float(row["tolerance_mm"]),
                    "deviation_mm": float(row["deviation_mm"]),
                    "applied": row["applied"] == "true",
                }
            )
    return out
