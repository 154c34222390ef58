"""The line tests of EN 50318:2018, Annex B: the measured results a simulation of the B.1 and
B.2 lines is validated against (Tables B.40 and B.47), with their footnotes.

The numbers are read from ``en50318_2018.yaml`` (:mod:`ocl_sim.standards.source`); the static
data of the B.2 line (Table B.46) are in :mod:`ocl_sim.standards.static_tables`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from ocl_sim.standards.source import en50318_data, lookup, record

__all__ = ["LineTest", "LineTestQuantity", "line_test", "line_test_tables"]


@dataclass(frozen=True)
class LineTestQuantity:
    """One row of a line-test results table (B.40, B.47).

    Attributes
    ----------
    label
        Row text as printed.
    unit
        "N", "mm" or "%".
    values
        One value per pantograph, leading first.
    footnotes
        Footnote letters as printed (a: time domain, b: FFT, c: not used for validation).
    domain
        "time", "fft" or None (no footnote says).
    used_for_validation
        False where footnote c ("Values not used for validation") applies.
    """

    label: str
    unit: str
    values: tuple[float, ...]
    footnotes: tuple[str, ...]
    domain: str | None
    used_for_validation: bool


@dataclass(frozen=True)
class LineTest:
    """Measurement results from a line test (EN 50318:2018, Table B.40 or B.47).

    Attributes
    ----------
    table, clause, title
        Source reference.
    speed_kmh
        Test speed [km/h].
    n_pantographs
        Number of pantographs.
    pantograph_distance_m
        Distance between pantographs [m]; None for one pantograph.
    filter_order
        Order of the low-pass filter applied to the measurements.
    filter_cutoff_Hz
        Cut-off frequency of that filter [Hz].
    quantities
        Rows by key (``mean_force_N``, ``sigma_N``, ``sigma_0_5Hz_N``, ``sigma_5_20Hz_N``,
        ``sigma_0_20Hz_N``, ``max_force_N``, ``min_force_N``, ``contact_loss_pct``, and
        ``max_uplift_mm`` (B.40) or ``uplift_M13_mm``/``uplift_M14_mm`` (B.47)).
    """

    table: str
    clause: str
    title: str
    speed_kmh: float
    n_pantographs: int
    pantograph_distance_m: float | None
    filter_order: int
    filter_cutoff_Hz: float
    quantities: Mapping[str, LineTestQuantity]

    def value(self, quantity: str, pantograph: int = 1) -> float:
        """Return one measured value.

        Parameters
        ----------
        quantity
            Quantity key (see ``quantities``).
        pantograph
            1-based pantograph index (1 = leading).

        Returns
        -------
        float
            The value in the row's unit.

        Raises
        ------
        KeyError
            Unknown quantity or pantograph index.
        """
        q = lookup(self.quantities, quantity, f"Table {self.table} quantity")
        if not 1 <= pantograph <= len(q.values):
            raise KeyError(f"Table {self.table} has no pantograph {pantograph!r}")
        return q.values[pantograph - 1]


def line_test_tables() -> tuple[str, ...]:
    """Names of the line-test tables available ("B.40", "B.47")."""
    return tuple(en50318_data()["line_tests"]["tables"])


def line_test(table: str) -> LineTest:
    """Return a line-test results table for validation (EN 50318:2018, Annex B).

    Parameters
    ----------
    table
        "B.40" (B.1.3, simple AC line, 300 km/h, one pantograph) or "B.47" (B.2.5, stitched
        AC line, 302 km/h, two pantographs 192 m apart).

    Returns
    -------
    LineTest
        Forces [N], uplifts [mm], contact loss [%], with footnote flags.

    Raises
    ------
    KeyError
        If the table is not a line-test table.
    """
    lt = en50318_data()["line_tests"]
    d = lookup(lt["tables"], table, "line-test table")
    quantities = {
        key: _quantity(q, lt["footnotes"], f"Table {table}", key)
        for key, q in d["quantities"].items()
    }
    filt = d["filter"]
    return record(
        LineTest,
        d,
        optional=("pantograph_distance_m",),
        filter_order=int(filt["order"]),
        filter_cutoff_Hz=float(filt["cutoff_Hz"]),
        quantities=MappingProxyType(quantities),
    )


def _quantity(
    q: Mapping[str, Any], notes: Mapping[str, Any], where: str, key: str
) -> LineTestQuantity:
    """One row, its footnote letters turned into the analysis domain and the validation flag."""
    letters = tuple(str(f) for f in q["footnotes"])
    flags = [lookup(notes, f, f"{where} footnote") for f in letters]
    domains = {str(f["domain"]) for f in flags if "domain" in f}
    if len(domains) > 1:
        raise ValueError(f"{where} {key}: conflicting domains {sorted(domains)}")
    return record(
        LineTestQuantity,
        q,
        footnotes=letters,
        domain=domains.pop() if domains else None,
        used_for_validation=all(f.get("used_for_validation", True) for f in flags),
    )
