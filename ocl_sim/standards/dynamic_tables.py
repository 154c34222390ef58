"""Dynamic values of EN 50318:2018: the required accuracy of simulated dynamic values (10.2,
Table 2) and the acceptable ranges of results of the reference models (A.4, Tables A.6-A.8).

The numbers are read from ``en50318_2018.yaml`` (:mod:`ocl_sim.standards.source`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from ocl_sim.standards.source import en50318_data, lookup, record

__all__ = [
    "DynamicAccuracy",
    "ReferenceRangesHeader",
    "dynamic_accuracy",
    "reference_ranges",
    "reference_ranges_header",
]


# ----------------------------------------------------------------------------------------------
# Table 2 (10.2): dynamic accuracy
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DynamicAccuracy:
    """Required accuracy of simulated dynamic values (EN 50318:2018, 10.2, Table 2).

    Deviations are simulated minus measured.

    Attributes
    ----------
    sigma_relative
        Standard deviation of contact force, ± fraction of the measured value [-]; valid for the
        0-20 Hz, 0-5 Hz and 5-20 Hz bands.
    max_uplift_at_support_mm
        (lower, upper) permitted deviation of the maximum uplift at the support [mm].
    contact_point_range_mm
        Range of vertical position of the point of contact, ± [mm].
    mean_force_N
        Mean contact force, ± [N].
    clause, table
        Source reference.
    """

    sigma_relative: float
    max_uplift_at_support_mm: tuple[float, float]
    contact_point_range_mm: float
    mean_force_N: float
    clause: str
    table: str


def dynamic_accuracy() -> DynamicAccuracy:
    """Return Table 2 of EN 50318:2018 (clause 10.2).

    Returns
    -------
    DynamicAccuracy
        σ ±[-], uplift (lower, upper) [mm], contact-point range ±[mm], F_m ±[N].
    """
    return record(DynamicAccuracy, en50318_data()["dynamic_accuracy"])


# ----------------------------------------------------------------------------------------------
# Tables A.6, A.7, A.8 (A.4): ranges of reference results
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReferenceRangesHeader:
    """Header of one reference combination in Tables A.6-A.8 (EN 50318:2018, A.4).

    Attributes
    ----------
    combination_id
        Reference model combination ID (Table 3).
    table, clause
        Source reference ("A.6", "A.7" or "A.8"; "A.4").
    speed_kmh
        Speed printed in the table head [km/h].
    pantograph_distance_m
        Pantograph distance printed in the table head [m].
    pantographs
        Pantograph indices (1 = leading, 2 = trailing).
    quantity_domains
        Analysis domain per quantity key ("time" or "fft", from the footnotes a and b).
    """

    combination_id: int
    table: str
    clause: str
    speed_kmh: float
    pantograph_distance_m: float
    pantographs: tuple[int, ...]
    quantity_domains: Mapping[str, str]


def _ranges_entry(combination_id: int) -> tuple[Mapping[str, Any], Mapping[str, Any]]:
    tables = en50318_data()["reference_ranges"]["tables"]
    index = {cid: t for t in tables.values() for cid in t["combinations"]}
    t = lookup(index, combination_id, "reference combination id (Tables A.6-A.8)")
    return t, t["combinations"][combination_id]


def reference_ranges_header(combination_id: int) -> ReferenceRangesHeader:
    """Return the table head of one combination in Tables A.6-A.8 (EN 50318:2018, A.4).

    Parameters
    ----------
    combination_id
        Reference model combination ID (1-5, Table 3).

    Returns
    -------
    ReferenceRangesHeader

    Raises
    ------
    KeyError
        If the ID is in none of Tables A.6-A.8.
    """
    t, c = _ranges_entry(combination_id)
    rr = en50318_data()["reference_ranges"]
    domains = {q: str(rr["footnotes"][f]["domain"]) for q, f in rr["quantity_footnotes"].items()}
    return record(
        ReferenceRangesHeader,
        c,
        combination_id=combination_id,
        table=str(t["table"]),
        clause=str(t["clause"]),
        pantographs=tuple(int(k) for k in c["pantographs"]),
        quantity_domains=MappingProxyType(domains),
    )


def reference_ranges(combination_id: int) -> dict[int, dict[str, tuple[float, float]]]:
    """Return the acceptable ranges of results of one reference combination.

    EN 50318:2018, A.4, Tables A.6 (ids 1, 2), A.7 (ids 3, 4), A.8 (id 5).

    Parameters
    ----------
    combination_id
        Reference model combination ID (1-5, Table 3).

    Returns
    -------
    dict
        ``{pantograph: {quantity: (lower, upper)}}``; pantograph 1 leads, 2 trails. Quantities:
        ``mean_force_N``, ``sigma_N``, ``sigma_0_5Hz_N``, ``sigma_5_20Hz_N``, ``max_force_N``,
        ``min_force_N`` [N]; ``contact_point_range_mm``, ``max_uplift_support_mm`` [mm];
        ``contact_loss_pct`` [%]. A single printed value v gives (v, v). A fresh dict on every
        call.

    Raises
    ------
    KeyError
        If the ID is in none of Tables A.6-A.8.
    """
    _, c = _ranges_entry(combination_id)
    return {
        int(k): {q: (float(lo), float(hi)) for q, (lo, hi) in ranges.items()}
        for k, ranges in c["pantographs"].items()
    }
