"""Static values of EN 50318:2018: the required accuracy (7.3, Table 1) and the reference data
of the static tables (Tables A.2, A.3, A.4 of Annex A and B.46 of Annex B).

The numbers are read from ``en50318_2018.yaml`` (:mod:`ocl_sim.standards.source`); the only
computation is Table 1's rule "whichever is greater".
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ocl_sim.standards.source import en50318_data, lookup, record

__all__ = [
    "StaticPoint",
    "StaticReference",
    "StaticSpan",
    "StaticTolerances",
    "elasticity_tolerance_mm_N",
    "static_reference",
    "static_reference_tables",
    "static_tolerances",
]


# ----------------------------------------------------------------------------------------------
# Table 1 (7.3): static tolerances
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StaticTolerances:
    """Required accuracy of simulated static values (EN 50318:2018, 7.3, Table 1).

    All tolerances are symmetric (±).

    Attributes
    ----------
    contact_wire_position_mm
        Contact wire position at each dropper and at the steady arm [mm].
    elasticity_absolute_mm_N
        Absolute part of the elasticity tolerance [mm/N].
    elasticity_relative
        Relative part of the elasticity tolerance [-] (fraction of the reference value).
    dropper_length_mm
        Dropper length [mm].
    clause, table
        Source reference.
    """

    contact_wire_position_mm: float
    elasticity_absolute_mm_N: float
    elasticity_relative: float
    dropper_length_mm: float
    clause: str
    table: str


def static_tolerances() -> StaticTolerances:
    """Return Table 1 of EN 50318:2018 (clause 7.3).

    Returns
    -------
    StaticTolerances
        Position ±[mm], elasticity ±[mm/N] or ±[-] (whichever is greater), dropper length ±[mm].
    """
    d = en50318_data()["static_tolerances"]
    elasticity = d["elasticity"]
    if elasticity["rule"] != "whichever_is_greater":
        raise ValueError(f"unsupported elasticity rule {elasticity['rule']!r}")
    return record(
        StaticTolerances,
        d,
        elasticity_absolute_mm_N=float(elasticity["absolute_mm_N"]),
        elasticity_relative=float(elasticity["relative"]),
    )


def elasticity_tolerance_mm_N(reference_mm_N: float) -> float:
    """Half-width of the permitted elasticity deviation (EN 50318:2018, 7.3, Table 1).

    Table 1: "±0,1 mm/N or ±10 % whichever is greater". The 10 % is taken of the reference
    (measured or design) elasticity.

    Parameters
    ----------
    reference_mm_N
        Reference elasticity [mm/N].

    Returns
    -------
    float
        Tolerance [mm/N]: ``max(0.1, 0.10 * |reference|)`` with the numbers from Table 1.
    """
    tol = static_tolerances()
    return max(tol.elasticity_absolute_mm_N, tol.elasticity_relative * abs(float(reference_mm_N)))


# ----------------------------------------------------------------------------------------------
# Tables A.2, A.3, A.4, B.46: static reference data
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StaticPoint:
    """One support or dropper of a static reference table.

    Attributes
    ----------
    label
        "S" for a support, else the dropper number as printed.
    x_m
        Position from the left support of the span [m].
    presag_mm
        Contact wire height at the support minus height at the point [mm] (positive = below the
        support; negative = above). None where the table gives no value (B.46).
    contact_wire
        Contact wire index (1 or 2) for twin-wire OCLs (Table A.4 "CW"), else None.
    elasticity_mm_N
        System elasticity at the point [mm/N].
    dropper_length_m
        Dropper length [m]; None at supports.
    dropper_stiffness_kN_m
        Dropper stiffness for tension [kN/m] where tabulated per dropper (Table A.2), else None.
    """

    label: str
    x_m: float
    presag_mm: float | None
    contact_wire: int | None
    elasticity_mm_N: float
    dropper_length_m: float | None
    dropper_stiffness_kN_m: float | None

    @property
    def is_support(self) -> bool:
        """True for a support (steady arm) point."""
        return self.label == "S"


@dataclass(frozen=True)
class StaticSpan:
    """One span of a static reference table, support to support.

    Attributes
    ----------
    name
        Span name (B.46: "S14", "S15"); None for the single-span Annex A tables.
    left_support, right_support
        Support names (B.46: "M15" ...); None for Annex A.
    points
        Supports and droppers in order of x.
    """

    name: str | None
    left_support: str | None
    right_support: str | None
    points: tuple[StaticPoint, ...]

    @property
    def droppers(self) -> tuple[StaticPoint, ...]:
        """The dropper points (supports removed)."""
        return tuple(p for p in self.points if not p.is_support)


@dataclass(frozen=True)
class StaticReference:
    """Reference static data of one OCL (EN 50318:2018 Tables A.2, A.3, A.4 or B.46).

    Attributes
    ----------
    table, clause, title
        Source reference.
    span_length_m
        Span length [m] (Table A.1 for Annex A; B.2.4 for B.46).
    force_N
        Constant vertical force used for the elasticity [N] (200 N for Annex A), or None.
    uplift_mm
        Uplift used for the measured elasticity [mm] (100 mm for B.46), or None.
    n_contact_wires
        Number of contact wires.
    spans
        The tabulated span(s).
    """

    table: str
    clause: str
    title: str
    span_length_m: float
    force_N: float | None
    uplift_mm: float | None
    n_contact_wires: int
    spans: tuple[StaticSpan, ...]

    @property
    def points(self) -> tuple[StaticPoint, ...]:
        """Points of the only span; ValueError for multi-span tables (use ``spans``)."""
        return self._only_span().points

    @property
    def droppers(self) -> tuple[StaticPoint, ...]:
        """Dropper points of the only span; ValueError for multi-span tables."""
        return self._only_span().droppers

    def _only_span(self) -> StaticSpan:
        if len(self.spans) != 1:
            raise ValueError(f"Table {self.table} has {len(self.spans)} spans; use .spans")
        return self.spans[0]


def static_reference_tables() -> tuple[str, ...]:
    """Names of the static reference tables available ("A.2", "A.3", "A.4", "B.46")."""
    return tuple(en50318_data()["static_reference"])


#: YAML key of each :class:`StaticPoint` field named otherwise in the data.
_POINT_KEYS = {
    "label": "point",
    "contact_wire": "cw",
    "elasticity_mm_N": "e_mm_N",
    "dropper_stiffness_kN_m": "k_dropper_kN_m",
}
#: Fields a point of the data may leave out (supports have no dropper; B.46 prints no pre-sag).
_POINT_OPTIONAL = ("presag_mm", "contact_wire", "dropper_length_m", "dropper_stiffness_kN_m")


def _static_span(s: Mapping[str, Any]) -> StaticSpan:
    points = tuple(
        record(StaticPoint, p, keys=_POINT_KEYS, optional=_POINT_OPTIONAL) for p in s["points"]
    )
    return record(StaticSpan, s, optional=("name", "left_support", "right_support"), points=points)


def static_reference(table: str) -> StaticReference:
    """Return reference static data: positions, pre-sag, elasticity, dropper lengths.

    Parameters
    ----------
    table
        "A.2" (AC simple, A.2.2), "A.3" (AC stitched, A.2.3), "A.4" (DC simple, A.2.4) or
        "B.46" (B.2 stitched line, spans S14 and S15, B.2.4).

    Returns
    -------
    StaticReference
        Positions [m], pre-sag [mm], elasticity [mm/N], dropper lengths [m], dropper
        stiffness [kN/m] (A.2 only).

    Raises
    ------
    KeyError
        If the table is not one of the static reference tables.
    """
    d = lookup(en50318_data()["static_reference"], table, "static reference table")
    spans = tuple(_static_span(s) for s in d["spans"])
    return record(StaticReference, d, optional=("force_N", "uplift_mm"), spans=spans)
