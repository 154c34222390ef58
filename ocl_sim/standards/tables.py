"""Typed access to the standards' numbers shipped as YAML package data.

Every number taken from a standard lives in a YAML file next to this module, with its clause or
table reference:

- ``en50318_2018.yaml``: EN 50318:2018 / IEC 63453 (static and dynamic accuracy, reference
  models, reference results, line-test results).
- ``en50367.yaml``: EN 50367 acceptance values as quoted by our (secondary) sources;
  informative only.

The loaders below read those files once (cached) and return frozen dataclasses. Nothing here
hard-codes a value from a standard; the only computations are rules the standard states in words
(e.g. Table 1's "whichever is greater").

Clause and table numbers are those of the IEC 63453 FDIS text the transcription was made from.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from types import MappingProxyType
from typing import Any

import yaml

__all__ = [
    "AnalysisSettings",
    "DynamicAccuracy",
    "En50367Criteria",
    "LineTest",
    "LineTestQuantity",
    "MeanForceBranch",
    "RayleighDamping",
    "ReferenceCombination",
    "ReferenceRangesHeader",
    "SpeedLimit",
    "StaticPoint",
    "StaticReference",
    "StaticSpan",
    "StaticTolerances",
    "analysis_settings",
    "contact_loss_limit_pct",
    "dynamic_accuracy",
    "elasticity_tolerance_mm_N",
    "en50367_check_values",
    "en50367_criteria",
    "line_test",
    "line_test_tables",
    "max_mean_force_N",
    "rayleigh_damping",
    "reference_combination",
    "reference_combinations",
    "reference_ranges",
    "reference_ranges_header",
    "speed_allowance_wave_fraction",
    "static_reference",
    "static_reference_tables",
    "static_tolerances",
]

EN50318_FILE = "en50318_2018.yaml"
EN50367_FILE = "en50367.yaml"


# ----------------------------------------------------------------------------------------------
# YAML loading
# ----------------------------------------------------------------------------------------------


@functools.cache
def _load(name: str) -> Mapping[str, Any]:
    """Parse one shipped YAML file (cached; treat the result as read-only)."""
    text = resources.files(__package__).joinpath(name).read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    if not isinstance(data, dict):
        raise ValueError(f"{name}: expected a mapping at the top level")
    return data


def _en50318() -> Mapping[str, Any]:
    return _load(EN50318_FILE)


def _en50367() -> Mapping[str, Any]:
    return _load(EN50367_FILE)


def _lookup(mapping: Mapping[Any, Any], key: Any, what: str) -> Any:
    """``mapping[key]`` with a KeyError that names the known keys."""
    try:
        return mapping[key]
    except KeyError:
        known = ", ".join(repr(k) for k in mapping)
        raise KeyError(f"unknown {what} {key!r}; known: {known}") from None


def _opt_float(value: Any) -> float | None:
    return None if value is None else float(value)


def _pair(value: Any) -> tuple[float, float]:
    lower, upper = value
    return float(lower), float(upper)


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
    d = _en50318()["static_tolerances"]
    if d["elasticity"]["rule"] != "whichever_is_greater":
        raise ValueError(f"unsupported elasticity rule {d['elasticity']['rule']!r}")
    return StaticTolerances(
        contact_wire_position_mm=float(d["contact_wire_position_mm"]),
        elasticity_absolute_mm_N=float(d["elasticity"]["absolute_mm_N"]),
        elasticity_relative=float(d["elasticity"]["relative"]),
        dropper_length_mm=float(d["dropper_length_mm"]),
        clause=str(d["clause"]),
        table=str(d["table"]),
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
    d = _en50318()["dynamic_accuracy"]
    return DynamicAccuracy(
        sigma_relative=float(d["sigma_relative"]),
        max_uplift_at_support_mm=_pair(d["max_uplift_at_support_mm"]),
        contact_point_range_mm=float(d["contact_point_range_mm"]),
        mean_force_N=float(d["mean_force_N"]),
        clause=str(d["clause"]),
        table=str(d["table"]),
    )


# ----------------------------------------------------------------------------------------------
# 7.2, 9.2, 11.3, A.4: analysis settings; A.2.1: Rayleigh damping
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AnalysisSettings:
    """Frequency range, bands, analysis section and filter order for validation.

    Attributes
    ----------
    frequency_range_Hz
        Frequency range of interest (lower, upper) [Hz] (9.2, 11.3).
    frequency_bands_Hz
        The two additional bands ((0, 5), (5, 20)) [Hz] (9.2).
    reference_analysis_section_spans
        Analysis section for the reference models, in spans (11.3, A.2.1).
    filter_min_order
        Minimum filter order (A.4, after IEC 62846; "should").
    typical_ocl_damping_ratio
        Typical OCL damping ratio range (lower, upper) [-] (7.2 NOTE, informative).
    """

    frequency_range_Hz: tuple[float, float]
    frequency_bands_Hz: tuple[tuple[float, float], ...]
    reference_analysis_section_spans: int
    filter_min_order: int
    typical_ocl_damping_ratio: tuple[float, float]


def analysis_settings() -> AnalysisSettings:
    """Return the analysis settings of EN 50318:2018 (clauses 7.2, 9.2, 11.3, A.4).

    Returns
    -------
    AnalysisSettings
        Frequencies in Hz, section length in spans, filter order, damping ratios as fractions.
    """
    d = _en50318()["analysis"]
    return AnalysisSettings(
        frequency_range_Hz=_pair(d["frequency_range_Hz"]["value"]),
        frequency_bands_Hz=tuple(_pair(b) for b in d["frequency_bands_Hz"]["value"]),
        reference_analysis_section_spans=int(d["reference_analysis_section_spans"]["value"]),
        filter_min_order=int(d["filter_min_order"]["value"]),
        typical_ocl_damping_ratio=_pair(d["typical_ocl_damping_ratio"]["value"]),
    )


def speed_allowance_wave_fraction() -> float:
    """Share of the contact wire's wave speed by which the speed may exceed the validation
    speed (10.3.4: "the validation speed increased by 5 % of the wave propagation velocity").

    Returns
    -------
    float
        0.05 [-].
    """
    return float(_en50318()["limits_of_validation"]["speed_allowance_wave_fraction"]["value"])


@dataclass(frozen=True)
class RayleighDamping:
    """Proportional damping C_s = alpha M + beta K for the reference OCLs (A.2.1, eq. A.1).

    Attributes
    ----------
    alpha_per_s
        Mass-proportional coefficient alpha [1/s].
    beta_s
        Stiffness-proportional coefficient beta [s].
    target_damping_ratio
        Damping ratio the OCL shall be adjusted to, (lower, upper) [-].
    clause
        Source reference.
    """

    alpha_per_s: float
    beta_s: float
    target_damping_ratio: tuple[float, float]
    clause: str

    def damping_ratio(self, omega_rad_s: Any) -> Any:
        """Modal damping ratio zeta = alpha / (2 omega) + beta omega / 2.

        Parameters
        ----------
        omega_rad_s
            Angular frequency [rad/s], scalar or numpy array (> 0).

        Returns
        -------
        float or numpy.ndarray
            Damping ratio [-].
        """
        return self.alpha_per_s / (2.0 * omega_rad_s) + self.beta_s * omega_rad_s / 2.0

    @property
    def omega_min_rad_s(self) -> float:
        """Angular frequency of the smallest damping ratio, sqrt(alpha / beta) [rad/s]."""
        return math.sqrt(self.alpha_per_s / self.beta_s)

    @property
    def min_damping_ratio(self) -> float:
        """Smallest damping ratio over frequency, sqrt(alpha beta) [-]."""
        return math.sqrt(self.alpha_per_s * self.beta_s)


def rayleigh_damping() -> RayleighDamping:
    """Return the Rayleigh damping coefficients of EN 50318:2018, A.2.1 (eq. A.1).

    Returns
    -------
    RayleighDamping
        alpha [1/s], beta [s], target damping ratio range [-].
    """
    d = _en50318()["rayleigh_damping"]
    return RayleighDamping(
        alpha_per_s=float(d["alpha_per_s"]),
        beta_s=float(d["beta_s"]),
        target_damping_ratio=_pair(d["target_damping_ratio"]),
        clause=str(d["clause"]),
    )


# ----------------------------------------------------------------------------------------------
# Table 3 (11.3): reference combinations
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReferenceCombination:
    """One row of EN 50318:2018 Table 3 (11.3).

    Attributes
    ----------
    id
        Reference model combination ID (1-5).
    ocl_type
        "AC simple", "AC stitched" or "DC simple" (Clause A.2).
    pantograph
        "AC" or "DC" (Clause A.3, Table A.5).
    speed_kmh
        Train speed [km/h].
    mean_force_N
        Applied mean contact force of each pantograph [N].
    n_pantographs
        Number of pantographs.
    pantograph_distance_m
        Distance between pantographs [m].
    results_table
        Table with the acceptable ranges ("A.6", "A.7" or "A.8").
    static_table
        Geometry/elasticity table of the OCL type ("A.2", "A.3" or "A.4", per Table A.1).
    """

    id: int
    ocl_type: str
    pantograph: str
    speed_kmh: float
    mean_force_N: float
    n_pantographs: int
    pantograph_distance_m: float
    results_table: str
    static_table: str


def reference_combinations() -> tuple[ReferenceCombination, ...]:
    """Return all rows of EN 50318:2018 Table 3 (11.3), in table order."""
    return tuple(
        ReferenceCombination(
            id=int(r["id"]),
            ocl_type=str(r["ocl_type"]),
            pantograph=str(r["pantograph"]),
            speed_kmh=float(r["speed_kmh"]),
            mean_force_N=float(r["mean_force_N"]),
            n_pantographs=int(r["n_pantographs"]),
            pantograph_distance_m=float(r["pantograph_distance_m"]),
            results_table=str(r["results_table"]),
            static_table=str(r["static_table"]),
        )
        for r in _en50318()["reference_combinations"]["rows"]
    )


def reference_combination(combination_id: int) -> ReferenceCombination:
    """Return one row of EN 50318:2018 Table 3 (11.3).

    Parameters
    ----------
    combination_id
        Reference model combination ID (1-5).

    Returns
    -------
    ReferenceCombination

    Raises
    ------
    KeyError
        If the ID is not in Table 3.
    """
    rows = {r.id: r for r in reference_combinations()}
    return _lookup(rows, combination_id, "Table 3 reference combination id")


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
        if len(self.spans) != 1:
            raise ValueError(f"Table {self.table} has {len(self.spans)} spans; use .spans")
        return self.spans[0].points

    @property
    def droppers(self) -> tuple[StaticPoint, ...]:
        """Dropper points of the only span; ValueError for multi-span tables."""
        if len(self.spans) != 1:
            raise ValueError(f"Table {self.table} has {len(self.spans)} spans; use .spans")
        return self.spans[0].droppers


def static_reference_tables() -> tuple[str, ...]:
    """Names of the static reference tables available ("A.2", "A.3", "A.4", "B.46")."""
    return tuple(_en50318()["static_reference"])


def _static_point(p: Mapping[str, Any]) -> StaticPoint:
    cw = p.get("cw")
    return StaticPoint(
        label=str(p["point"]),
        x_m=float(p["x_m"]),
        presag_mm=_opt_float(p.get("presag_mm")),
        contact_wire=None if cw is None else int(cw),
        elasticity_mm_N=float(p["e_mm_N"]),
        dropper_length_m=_opt_float(p.get("dropper_length_m")),
        dropper_stiffness_kN_m=_opt_float(p.get("k_dropper_kN_m")),
    )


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
    d = _lookup(_en50318()["static_reference"], table, "static reference table")
    return StaticReference(
        table=str(d["table"]),
        clause=str(d["clause"]),
        title=str(d["title"]),
        span_length_m=float(d["span_length_m"]),
        force_N=_opt_float(d.get("force_N")),
        uplift_mm=_opt_float(d.get("uplift_mm")),
        n_contact_wires=int(d["n_contact_wires"]),
        spans=tuple(
            StaticSpan(
                name=s.get("name"),
                left_support=s.get("left_support"),
                right_support=s.get("right_support"),
                points=tuple(_static_point(p) for p in s["points"]),
            )
            for s in d["spans"]
        ),
    )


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
    tables = _en50318()["reference_ranges"]["tables"]
    index = {cid: t for t in tables.values() for cid in t["combinations"]}
    t = _lookup(index, combination_id, "reference combination id (Tables A.6-A.8)")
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
    rr = _en50318()["reference_ranges"]
    domains = {q: str(rr["footnotes"][f]["domain"]) for q, f in rr["quantity_footnotes"].items()}
    return ReferenceRangesHeader(
        combination_id=combination_id,
        table=str(t["table"]),
        clause=str(t["clause"]),
        speed_kmh=float(c["speed_kmh"]),
        pantograph_distance_m=float(c["pantograph_distance_m"]),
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
        int(k): {q: _pair(v) for q, v in ranges.items()} for k, ranges in c["pantographs"].items()
    }


# ----------------------------------------------------------------------------------------------
# Tables B.40, B.47: line-test measurement results
# ----------------------------------------------------------------------------------------------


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
        q = _lookup(self.quantities, quantity, f"Table {self.table} quantity")
        if not 1 <= pantograph <= len(q.values):
            raise KeyError(f"Table {self.table} has no pantograph {pantograph!r}")
        return q.values[pantograph - 1]


def line_test_tables() -> tuple[str, ...]:
    """Names of the line-test tables available ("B.40", "B.47")."""
    return tuple(_en50318()["line_tests"]["tables"])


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
    lt = _en50318()["line_tests"]
    d = _lookup(lt["tables"], table, "line-test table")
    notes = lt["footnotes"]
    quantities: dict[str, LineTestQuantity] = {}
    for key, q in d["quantities"].items():
        letters = tuple(str(f) for f in q["footnotes"])
        flags = [_lookup(notes, f, f"Table {table} footnote") for f in letters]
        domains = {str(f["domain"]) for f in flags if "domain" in f}
        if len(domains) > 1:
            raise ValueError(f"Table {table} {key}: conflicting domains {sorted(domains)}")
        quantities[key] = LineTestQuantity(
            label=str(q["label"]),
            unit=str(q["unit"]),
            values=tuple(float(v) for v in q["values"]),
            footnotes=letters,
            domain=domains.pop() if domains else None,
            used_for_validation=all(f.get("used_for_validation", True) for f in flags),
        )
    filt = d["filter"]
    return LineTest(
        table=str(d["table"]),
        clause=str(d["clause"]),
        title=str(d["title"]),
        speed_kmh=float(d["speed_kmh"]),
        n_pantographs=int(d["n_pantographs"]),
        pantograph_distance_m=_opt_float(d.get("pantograph_distance_m")),
        filter_order=int(filt["order"]),
        filter_cutoff_Hz=float(filt["cutoff_Hz"]),
        quantities=MappingProxyType(quantities),
    )


# ----------------------------------------------------------------------------------------------
# EN 50367 (informative, as quoted by our sources)
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MeanForceBranch:
    """One branch F = a v^2 + b of the maximum mean contact force law (source 003, eq. 3.1).

    Attributes
    ----------
    v_min_kmh, v_max_kmh
        Closed speed interval of the branch [km/h]; None = unbounded.
    a_N_per_kmh2
        Coefficient a [N/(km/h)^2].
    b_N
        Constant b [N].
    """

    v_min_kmh: float | None
    v_max_kmh: float | None
    a_N_per_kmh2: float
    b_N: float

    def contains(self, speed_kmh: float) -> bool:
        """True if ``speed_kmh`` lies in the closed interval of this branch."""
        lo_ok = self.v_min_kmh is None or speed_kmh >= self.v_min_kmh
        hi_ok = self.v_max_kmh is None or speed_kmh <= self.v_max_kmh
        return lo_ok and hi_ok

    def force_N(self, speed_kmh: float) -> float:
        """a v^2 + b [N] for ``speed_kmh`` [km/h] (no range check)."""
        return self.a_N_per_kmh2 * speed_kmh**2 + self.b_N


@dataclass(frozen=True)
class SpeedLimit:
    """A limit valid over a closed speed interval [km/h] (None = unbounded)."""

    v_min_kmh: float | None
    v_max_kmh: float | None
    value: float

    def contains(self, speed_kmh: float) -> bool:
        """True if ``speed_kmh`` lies in the closed interval."""
        lo_ok = self.v_min_kmh is None or speed_kmh >= self.v_min_kmh
        hi_ok = self.v_max_kmh is None or speed_kmh <= self.v_max_kmh
        return lo_ok and hi_ok


@dataclass(frozen=True)
class En50367Criteria:
    """EN 50367 acceptance values as quoted by source 003 (informative).

    Attributes
    ----------
    informative
        Always True: values are second-hand (see ``en50367.yaml``).
    mean_force_branches
        Maximum mean contact force law, eq. (3.1) of source 003.
    mean_force_system
        Electrification system the law is recorded for ("AC", inferred; not stated by source).
    sigma_max_factor
        Maximum standard deviation as a fraction of the mean contact force [-].
    max_force_N
        Maximum contact force [N].
    contact_loss_limits
        Maximum percentage of contact loss [%] per speed interval, in order; at a shared
        boundary speed the first listed interval applies ("up to 250 km/h").
    """

    informative: bool
    mean_force_branches: tuple[MeanForceBranch, ...]
    mean_force_system: str
    sigma_max_factor: float
    max_force_N: float
    contact_loss_limits: tuple[SpeedLimit, ...]


def en50367_criteria() -> En50367Criteria:
    """Return the EN 50367 acceptance values recorded in ``en50367.yaml`` (informative).

    Source: shared/seeds/003_3637278f5abeeea4.txt, eq. (3.1) and Section 5 (citing
    EN 50367:2012 and Bruni et al. 2014).

    Returns
    -------
    En50367Criteria
    """
    d = _en50367()
    return En50367Criteria(
        informative=bool(d["meta"]["informative"]),
        mean_force_branches=tuple(
            MeanForceBranch(
                v_min_kmh=_opt_float(b["v_min_kmh"]),
                v_max_kmh=_opt_float(b["v_max_kmh"]),
                a_N_per_kmh2=float(b["a_N_per_kmh2"]),
                b_N=float(b["b_N"]),
            )
            for b in d["mean_force_max"]["branches"]
        ),
        mean_force_system=str(d["mean_force_max"]["system"]),
        sigma_max_factor=float(d["sigma_max"]["factor_of_mean_force"]),
        max_force_N=float(d["max_force"]["max_N"]),
        contact_loss_limits=tuple(
            SpeedLimit(
                v_min_kmh=_opt_float(lim["v_min_kmh"]),
                v_max_kmh=_opt_float(lim["v_max_kmh"]),
                value=float(lim["max_pct"]),
            )
            for lim in d["contact_loss"]["limits"]
        ),
    )


def max_mean_force_N(speed_kmh: float) -> float:
    """Maximum mean contact force at a speed (EN 50367 per source 003, eq. 3.1; informative).

    Parameters
    ----------
    speed_kmh
        Train speed [km/h], >= 0.

    Returns
    -------
    float
        f_c,max [N] from the first branch whose closed speed interval contains the speed (the
        branches meet continuously at 200 km/h).

    Raises
    ------
    ValueError
        If the speed is negative or outside every branch.
    """
    if speed_kmh < 0:
        raise ValueError(f"speed must be >= 0 km/h, got {speed_kmh}")
    for branch in en50367_criteria().mean_force_branches:
        if branch.contains(speed_kmh):
            return branch.force_N(speed_kmh)
    raise ValueError(f"no mean-force branch covers {speed_kmh} km/h")


def contact_loss_limit_pct(speed_kmh: float) -> float:
    """Maximum percentage of contact loss at a speed (EN 50367 per source 003; informative).

    Parameters
    ----------
    speed_kmh
        Train speed [km/h].

    Returns
    -------
    float
        Limit [%]: 0.1 up to and including 250 km/h, 0.2 above (values from ``en50367.yaml``).

    Raises
    ------
    ValueError
        If no interval covers the speed.
    """
    for lim in en50367_criteria().contact_loss_limits:
        if lim.contains(speed_kmh):
            return lim.value
    raise ValueError(f"no contact-loss limit covers {speed_kmh} km/h")


def en50367_check_values() -> tuple[tuple[float, float], ...]:
    """Worked (speed [km/h], force [N]) pairs printed by source 003 (Table 5.2) for eq. (3.1).

    Returns
    -------
    tuple of (float, float)
        Pairs used to check the transcription of the mean-force law.
    """
    pts = _en50367()["mean_force_max"]["source_check_values"]["points"]
    return tuple((float(p["speed_kmh"]), float(p["force_N"])) for p in pts)
