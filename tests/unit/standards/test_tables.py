"""Transcription checks for ocl_sim/standards (EN 50318:2018 / IEC 63453 and EN 50367 data).

The tests check what the tables imply about themselves and about each other (symmetry, span
lengths, counts, band sums, table heads) so that a single mistyped digit fails at least one test.
Expected literals are taken from the source text shared/seeds/001_45b01cd35d9b4328.txt (and
003_3637278f5abeeea4.txt for EN 50367) and cite where they are printed.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import re
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from ocl_sim.standards import (
    analysis,
    dynamic_tables,
    en50367,
    line_tests,
    pantograph_validation,
    reference_model,
    source,
    static_tables,
)

ANNEX_A_TABLES = ("A.2", "A.3", "A.4")
STATIC_TABLES = (*ANNEX_A_TABLES, "B.46")
# Table A.1 "span length" (55, 65, 56 m) and B.2.4 "Each span ... is 62,98 m long".
SPAN_LENGTH_M = {"A.2": 55.0, "A.3": 65.0, "A.4": 56.0, "B.46": 62.98}
# Dropper counts printed in the table heads: A.2 1..9, A.3 1..7, A.4 1..14, B.46 1..7.
N_DROPPERS = {"A.2": 9, "A.3": 7, "A.4": 14, "B.46": 7}
RANGE_QUANTITIES = {
    "mean_force_N",
    "sigma_N",
    "sigma_0_5Hz_N",
    "sigma_5_20Hz_N",
    "max_force_N",
    "min_force_N",
    "contact_point_range_mm",
    "max_uplift_support_mm",
    "contact_loss_pct",
}
COMBINATION_IDS = (1, 2, 3, 4, 5)
# Half of the last printed digit: lengths 1 mm, x 1 cm (B.46) / 1 mm (A.3), forces 0.1 N.
X_TOL_M = 0.0051


def _spans(table: str) -> tuple[static_tables.StaticSpan, ...]:
    return static_tables.static_reference(table).spans


def _all_spans():
    return [(table, i) for table in STATIC_TABLES for i in range(len(_spans(table)))]


def _band_sum_tolerance(a: float, b: float, step: float) -> float:
    """Largest |sqrt(a^2+b^2) - c| explainable by rounding a, b, c to ``step``."""
    half = step / 2.0
    return half * (a + b) / math.hypot(a, b) + half + 1e-9


# ----------------------------------------------------------------------------------------------
# Package data and loading
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", [source.EN50318_FILE, source.EN50367_FILE])
def test_yaml_shipped_next_to_module(name):
    assert resources.files("ocl_sim.standards").joinpath(name).is_file()


def test_yaml_load_is_cached():
    source.load.cache_clear()
    static_tables.static_reference("A.2")
    line_tests.line_test("B.40")
    info = source.load.cache_info()
    assert info.misses == 1
    assert info.hits >= 1


def test_results_are_frozen():
    tol = static_tables.static_tolerances()
    with pytest.raises(dataclasses.FrozenInstanceError):
        tol.dropper_length_mm = 0.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        line_tests.line_test("B.40").quantities["sigma_N"] = None  # type: ignore[index]


def test_reference_ranges_returns_fresh_copy():
    r = dynamic_tables.reference_ranges(1)
    r[1]["sigma_N"] = (0.0, 0.0)
    assert dynamic_tables.reference_ranges(1)[1]["sigma_N"] == (31.9, 34.8)


@pytest.mark.parametrize(
    ("func", "arg"),
    [
        (static_tables.static_reference, "A.5"),
        (static_tables.static_reference, "a.2"),
        (line_tests.line_test, "B.41"),
        (reference_model.reference_combination, 6),
        (dynamic_tables.reference_ranges, 0),
        (dynamic_tables.reference_ranges_header, 6),
    ],
)
def test_unknown_names_raise_keyerror_with_message(func, arg):
    with pytest.raises(KeyError, match=r"unknown .*known:"):
        func(arg)


def test_line_test_value_unknown_pantograph_raises():
    with pytest.raises(KeyError):
        line_tests.line_test("B.40").value("sigma_N", pantograph=2)
    with pytest.raises(KeyError, match="quantity"):
        line_tests.line_test("B.47").value("max_uplift_mm")


def test_table_listings():
    assert set(static_tables.static_reference_tables()) == set(STATIC_TABLES)
    assert set(line_tests.line_test_tables()) == {"B.40", "B.47"}


# ----------------------------------------------------------------------------------------------
# Table 1 (7.3) and the elasticity rule
# ----------------------------------------------------------------------------------------------


def test_table1_values():
    tol = static_tables.static_tolerances()
    assert (tol.clause, tol.table) == ("7.3", "1")
    assert tol.contact_wire_position_mm == 5.0  # "±5 mm"
    assert tol.elasticity_absolute_mm_N == 0.1  # "±0,1 mm/N"
    assert tol.elasticity_relative == 0.10  # "± 10 %"
    assert tol.dropper_length_mm == 10.0  # "±10 mm"


@pytest.mark.parametrize(
    ("reference", "expected"),
    [(0.0, 0.1), (0.4, 0.1), (0.999, 0.1), (1.0, 0.1), (1.5, 0.15), (2.0, 0.2), (-2.0, 0.2)],
)
def test_elasticity_tolerance_whichever_is_greater(reference, expected):
    assert static_tables.elasticity_tolerance_mm_N(reference) == pytest.approx(expected, abs=1e-12)


def test_absolute_elasticity_tolerance_governs_for_all_reference_points():
    """Every tabulated elasticity is below 1 mm/N, so ±0,1 mm/N applies (YAML note)."""
    tol = static_tables.static_tolerances()
    for table in STATIC_TABLES:
        for span in _spans(table):
            for p in span.points:
                assert (
                    static_tables.elasticity_tolerance_mm_N(p.elasticity_mm_N)
                    == tol.elasticity_absolute_mm_N
                )


# ----------------------------------------------------------------------------------------------
# Table 2 (10.2) and analysis settings (9.2, 11.3, A.4, A.2.1)
# ----------------------------------------------------------------------------------------------


def test_table2_values():
    acc = dynamic_tables.dynamic_accuracy()
    assert (acc.clause, acc.table) == ("10.2", "2")
    assert acc.sigma_relative == 0.20  # "±20 %"
    assert acc.max_uplift_at_support_mm == (-10.0, 20.0)  # "-10 mm; +20 mm"
    assert acc.contact_point_range_mm == 20.0  # "± 20 mm"
    assert acc.mean_force_N == 2.5  # "±2,5 N"


def test_frequency_bands_partition_range_of_interest():
    s = analysis.analysis_settings()
    assert s.frequency_range_Hz == (0.0, 20.0)
    bands = s.frequency_bands_Hz
    assert bands == ((0.0, 5.0), (5.0, 20.0))
    assert bands[0][0] == s.frequency_range_Hz[0]
    assert bands[-1][1] == s.frequency_range_Hz[1]
    for (_, hi), (lo, _) in zip(bands[:-1], bands[1:], strict=True):
        assert hi == lo


def test_analysis_section_filter_and_typical_damping():
    s = analysis.analysis_settings()
    assert s.reference_analysis_section_spans == 10  # 11.3, A.2.1
    assert s.filter_min_order == 6  # A.4
    assert s.typical_ocl_damping_ratio == (0.0005, 0.002)  # 7.2 NOTE: 0,05 % to 0,2 %


def test_rayleigh_damping_reaches_target_ratio():
    rd = reference_model.rayleigh_damping()
    assert rd.clause == "A.2.1"
    lo, hi = rd.target_damping_ratio
    assert (lo, hi) == (0.001, 0.0015)  # "0,1 % to 0,15 %"
    # The minimum of alpha/(2w) + beta w/2 is sqrt(alpha beta) = 0.112 %, inside the target.
    assert lo <= rd.min_damping_ratio <= hi
    assert rd.damping_ratio(rd.omega_min_rad_s) == pytest.approx(rd.min_damping_ratio)
    # With alpha = 1,25e-2 and beta = 1,0e-4 the ratio equals the 0,15 % bound exactly at
    # 5 and 25 rad/s; a wrong digit in either coefficient moves these points.
    assert rd.damping_ratio(5.0) == pytest.approx(hi, rel=1e-12)
    assert rd.damping_ratio(25.0) == pytest.approx(hi, rel=1e-12)
    omega = np.linspace(5.0, 25.0, 201)
    assert np.all(rd.damping_ratio(omega) <= hi + 1e-15)
    # The 0-20 Hz range is wider: at 20 Hz the ratio is far above the target.
    assert rd.damping_ratio(2 * math.pi * 20.0) > hi


# ----------------------------------------------------------------------------------------------
# Static reference tables A.2, A.3, A.4, B.46
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("table", "span"), _all_spans())
def test_span_ends_at_supports_and_span_length(table, span):
    ref = static_tables.static_reference(table)
    assert ref.span_length_m == SPAN_LENGTH_M[table]
    pts = ref.spans[span].points
    assert pts[0].is_support and pts[-1].is_support
    assert pts[0].x_m == 0.0
    assert pts[-1].x_m == pytest.approx(SPAN_LENGTH_M[table], abs=1e-12)
    assert all(not p.is_support for p in pts[1:-1])


@pytest.mark.parametrize(("table", "span"), _all_spans())
def test_dropper_count_and_numbering(table, span):
    droppers = _spans(table)[span].droppers
    assert len(droppers) == N_DROPPERS[table]
    assert [p.label for p in droppers] == [str(i) for i in range(1, N_DROPPERS[table] + 1)]


@pytest.mark.parametrize(("table", "span"), _all_spans())
def test_positions_increase_and_are_symmetric(table, span):
    x = np.array([p.x_m for p in _spans(table)[span].points])
    assert np.all(np.diff(x) > 0)
    np.testing.assert_allclose(x + x[::-1], SPAN_LENGTH_M[table], atol=X_TOL_M / 5)


@pytest.mark.parametrize(("table", "span"), _all_spans())
def test_supports_have_no_dropper_droppers_have_length(table, span):
    for p in _spans(table)[span].points:
        if p.is_support:
            assert p.dropper_length_m is None
            assert p.dropper_stiffness_kN_m is None
        else:
            assert p.dropper_length_m is not None and 0.3 < p.dropper_length_m < 2.5


@pytest.mark.parametrize("table", ANNEX_A_TABLES)
def test_annex_a_profiles_symmetric(table):
    pts = static_tables.static_reference(table).points
    for attr in ("presag_mm", "elasticity_mm_N", "dropper_length_m", "dropper_stiffness_kN_m"):
        values = [getattr(p, attr) for p in pts]
        assert values == values[::-1], f"Table {table}: {attr} not symmetric"


@pytest.mark.parametrize("table", ANNEX_A_TABLES)
def test_annex_a_force_200N(table):
    ref = static_tables.static_reference(table)
    assert ref.force_N == 200.0  # "applying a constant vertical force of 200 N"
    assert ref.uplift_mm is None


def test_a2_dropper_spacing_uniform():
    x = [p.x_m for p in static_tables.static_reference("A.2").droppers]
    np.testing.assert_allclose(np.diff(x), (x[-1] - x[0]) / (len(x) - 1), atol=1e-9)


def test_a3_dropper_spacing_uniform():
    x = [p.x_m for p in static_tables.static_reference("A.3").droppers]
    np.testing.assert_allclose(np.diff(x), (x[-1] - x[0]) / (len(x) - 1), atol=0.0011)


def test_a4_positions_on_1_75_m_grid():
    # Observation: A.4 spacings are 3,50 m and 5,25 m (2 and 3 times 1,75 m).
    for p in static_tables.static_reference("A.4").points:
        assert p.x_m / 1.75 == pytest.approx(round(p.x_m / 1.75), abs=1e-9)


def test_b46_dropper_spacing_and_span_length():
    """B.2.4: spans 62,98 m long; B.46 positions: 5,00 m end offsets, equal inner spacing."""
    ref = static_tables.static_reference("B.46")
    assert len(ref.spans) == 2
    x = np.array([p.x_m for p in ref.spans[0].points])
    intervals = np.diff(x)
    assert intervals[0] == pytest.approx(intervals[-1], abs=1e-9)
    np.testing.assert_allclose(intervals[1:-1], intervals[1], atol=1e-9)
    assert intervals.sum() == pytest.approx(62.98, abs=1e-9)
    # Both spans use the same "Position inside of span" row.
    assert [p.x_m for p in ref.spans[1].points] == list(x)


def test_b46_spans_supports_and_uplift():
    ref = static_tables.static_reference("B.46")
    s14, s15 = ref.spans
    assert (s14.name, s14.left_support, s14.right_support) == ("S14", "M15", "M16")
    assert (s15.name, s15.left_support, s15.right_support) == ("S15", "M16", "M17")
    assert ref.uplift_mm == 100.0 and ref.force_N is None
    # Support M16 is printed at the end of S14 and the start of S15: same value.
    assert s14.points[-1].elasticity_mm_N == s15.points[0].elasticity_mm_N
    assert all(p.presag_mm is None for s in ref.spans for p in s.points)
    with pytest.raises(ValueError):
        _ = ref.points


def test_presag_values_against_table_a1_and_notes():
    a2 = static_tables.static_reference("A.2").points
    # Table A.1 maximum pre-sag at midspan 55 mm, at dropper 5 (x = 27,5 m = L/2).
    mid = max(a2, key=lambda p: p.presag_mm)
    assert (mid.presag_mm, mid.x_m) == (55.0, 55.0 / 2)
    # A.2 NOTE: support and first dropper adjusted to pre-sag 0.
    assert [p.presag_mm for p in a2[:2]] == [0.0, 0.0]
    # Table A.1: AC stitched pre-sag 0 everywhere.
    assert all(p.presag_mm == 0.0 for p in static_tables.static_reference("A.3").points)
    a4 = static_tables.static_reference("A.4").points
    # A.4 "sag": above the support near the supports (negative), at most the 32 mm of Table A.1.
    assert [p.presag_mm for p in a4[1:3]] == [-8.0, -6.0]
    assert max(p.presag_mm for p in a4) <= 32.0


def test_presag_rises_monotonically_to_midspan():
    for table in ("A.2", "A.4"):
        droppers = static_tables.static_reference(table).droppers
        half = droppers[: (len(droppers) + 1) // 2]
        values = [p.presag_mm for p in half]
        assert all(b >= a for a, b in zip(values, values[1:], strict=False)), table


@pytest.mark.parametrize(("table", "span"), _all_spans())
def test_midspan_dropper_most_elastic_and_shortest(table, span):
    droppers = _spans(table)[span].droppers
    n = len(droppers)
    middle = {droppers[(n - 1) // 2].label, droppers[n // 2].label}
    e_max = max(p.elasticity_mm_N for p in droppers)
    l_min = min(p.dropper_length_m for p in droppers)
    assert {p.label for p in droppers if p.elasticity_mm_N == e_max} <= middle
    assert {p.label for p in droppers if p.dropper_length_m == l_min} <= middle


@pytest.mark.parametrize("table", ("A.2", "A.4"))
def test_elasticity_increases_from_first_dropper_to_midspan(table):
    droppers = static_tables.static_reference(table).droppers
    half = [p.elasticity_mm_N for p in droppers[: (len(droppers) + 1) // 2]]
    assert all(b > a for a, b in zip(half, half[1:], strict=False))


def test_a4_contact_wire_alternates():
    ref = static_tables.static_reference("A.4")
    assert ref.n_contact_wires == 2
    pts = ref.points
    assert pts[0].contact_wire is None and pts[-1].contact_wire is None
    cw = [p.contact_wire for p in ref.droppers]
    assert cw == [1, 2] * 7
    for table in ("A.2", "A.3", "B.46"):
        assert all(p.contact_wire is None for s in _spans(table) for p in s.points)


def test_a2_dropper_stiffness_times_length_constant():
    """k = EA / L: k * L is the same for all A.2 droppers within the printed rounding."""
    droppers = static_tables.static_reference("A.2").droppers
    kl = [(p.dropper_stiffness_kN_m * p.dropper_length_m, p) for p in droppers]
    for v1, p1 in kl:
        for v2, p2 in kl:
            slack = sum(
                0.5 * p.dropper_length_m + 0.0005 * p.dropper_stiffness_kN_m for p in (p1, p2)
            )
            assert abs(v1 - v2) <= slack, (p1.label, p2.label)
    assert all(
        p.dropper_stiffness_kN_m is None for p in static_tables.static_reference("A.3").points
    )


def _messenger_heights(points, presag_default=None):
    """Messenger height above the nominal CW height at each dropper: length - presag [m]."""
    out = []
    for p in points:
        presag = p.presag_mm if p.presag_mm is not None else presag_default
        out.append((p.x_m, p.dropper_length_m - presag / 1000.0))
    return out


@pytest.mark.parametrize(
    ("table", "span", "first", "last"),
    [
        ("A.2", 0, 1, 9),
        ("A.3", 0, 2, 6),  # droppers 1 and 7 hang from the stitch wire
        ("A.4", 0, 1, 14),
        ("B.46", 0, 2, 6),  # droppers 1 and 7 hang from the stitch wire (B.2.4)
        ("B.46", 1, 2, 6),
    ],
)
def test_messenger_profile_convex(table, span, first, last):
    """Droppers pull the messenger down, so its height (CW height + dropper length) is convex.

    B.46 has no pre-sag; Table B.43 gives CWH 5,3 m at these droppers, so 0 is used.
    """
    droppers = [p for p in _spans(table)[span].droppers if first <= int(p.label) <= last]
    xy = _messenger_heights(droppers, presag_default=0.0)
    slopes = [(y2 - y1) / (x2 - x1) for (x1, y1), (x2, y2) in zip(xy, xy[1:], strict=False)]
    assert all(s2 > s1 for s1, s2 in zip(slopes, slopes[1:], strict=False)), slopes


# ----------------------------------------------------------------------------------------------
# Table 3 (11.3) and Tables A.6-A.8 (A.4)
# ----------------------------------------------------------------------------------------------


def test_table3_rows():
    rows = reference_model.reference_combinations()
    assert [r.id for r in rows] == list(COMBINATION_IDS)
    expected = {  # id: (ocl, pantograph, speed, force, results table, static table)
        1: ("AC simple", "AC", 275, 143, "A.6", "A.2"),
        2: ("AC simple", "AC", 320, 169, "A.6", "A.2"),
        3: ("AC stitched", "AC", 275, 143, "A.7", "A.3"),
        4: ("AC stitched", "AC", 320, 169, "A.7", "A.3"),
        5: ("DC simple", "DC", 200, 149, "A.8", "A.4"),
    }
    for r in rows:
        assert (
            r.ocl_type,
            r.pantograph,
            r.speed_kmh,
            r.mean_force_N,
            r.results_table,
            r.static_table,
        ) == expected[r.id]
        assert (r.n_pantographs, r.pantograph_distance_m) == (2, 200.0)
        assert reference_model.reference_combination(r.id) == r


def test_table3_consistent_across_rows():
    """Same OCL -> same tables; same AC speed -> same force; pantograph type matches OCL."""
    rows = reference_model.reference_combinations()
    for a in rows:
        for b in rows:
            if a.ocl_type == b.ocl_type:
                assert (a.results_table, a.static_table) == (b.results_table, b.static_table)
            if a.pantograph == b.pantograph == "AC" and a.speed_kmh == b.speed_kmh:
                assert a.mean_force_N == b.mean_force_N
        assert a.ocl_type.split()[0] == a.pantograph
        assert static_tables.static_reference(a.static_table).n_contact_wires == (
            2 if a.id == 5 else 1
        )


@pytest.mark.parametrize("cid", COMBINATION_IDS)
def test_table3_matches_heads_of_ranges_tables(cid):
    row = reference_model.reference_combination(cid)
    head = dynamic_tables.reference_ranges_header(cid)
    assert head.table == row.results_table
    assert head.clause == "A.4"
    assert head.speed_kmh == row.speed_kmh
    assert head.pantograph_distance_m == row.pantograph_distance_m
    assert head.pantographs == tuple(range(1, row.n_pantographs + 1))
    assert set(dynamic_tables.reference_ranges(cid)) == set(head.pantographs)


@pytest.mark.parametrize("cid", COMBINATION_IDS)
def test_ranges_complete_and_ordered(cid):
    for pant, ranges in dynamic_tables.reference_ranges(cid).items():
        assert set(ranges) == RANGE_QUANTITIES, pant
        for q, (lo, hi) in ranges.items():
            assert lo <= hi, (cid, pant, q)
            assert lo >= 0.0, (cid, pant, q)
        assert ranges["contact_loss_pct"] == (0.0, 0.0)


@pytest.mark.parametrize("cid", COMBINATION_IDS)
def test_ranges_contain_table3_mean_force(cid):
    fm = reference_model.reference_combination(cid).mean_force_N
    for ranges in dynamic_tables.reference_ranges(cid).values():
        lo, hi = ranges["mean_force_N"]
        assert lo <= fm <= hi


def test_a6_mean_force_width_is_twice_table2_accuracy():
    # Observation: A.6 F_m ranges are 5 N wide (141,5 to 146,5; 166,5 to 171,5) = 2 x 2,5 N.
    acc = dynamic_tables.dynamic_accuracy().mean_force_N
    for cid in (1, 2):
        for lo, hi in (r["mean_force_N"] for r in dynamic_tables.reference_ranges(cid).values()):
            assert hi - lo == pytest.approx(2 * acc)


def test_a7_id4_single_value():
    for r in dynamic_tables.reference_ranges(4).values():
        assert r["mean_force_N"] == (169.0, 169.0)


@pytest.mark.parametrize("cid", COMBINATION_IDS)
def test_ranges_force_order(cid):
    """min force < F_m < max force; min > 0 matches 0 % contact loss."""
    for pant, r in dynamic_tables.reference_ranges(cid).items():
        assert 0 < r["min_force_N"][0], (cid, pant)
        assert r["min_force_N"][1] < r["mean_force_N"][0], (cid, pant)
        assert r["mean_force_N"][1] < r["max_force_N"][0], (cid, pant)
        # The band sigmas cannot exceed the total one.
        for band in ("sigma_0_5Hz_N", "sigma_5_20Hz_N"):
            assert r[band][0] <= r["sigma_N"][1], (cid, pant, band)


@pytest.mark.parametrize("cid", COMBINATION_IDS)
def test_ranges_band_sigmas_compatible_with_total(cid):
    """Parseval: sigma^2 ~ sigma_0-5^2 + sigma_5-20^2, so the intervals must overlap."""
    for pant, r in dynamic_tables.reference_ranges(cid).items():
        lo = math.hypot(r["sigma_0_5Hz_N"][0], r["sigma_5_20Hz_N"][0])
        hi = math.hypot(r["sigma_0_5Hz_N"][1], r["sigma_5_20Hz_N"][1])
        s_lo, s_hi = r["sigma_N"]
        assert lo <= s_hi and s_lo <= hi, (cid, pant, (lo, hi), (s_lo, s_hi))


@pytest.mark.parametrize("cid", COMBINATION_IDS)
def test_ranges_domains_from_footnotes(cid):
    d = dynamic_tables.reference_ranges_header(cid).quantity_domains
    assert dict(d) == {
        "sigma_N": "time",
        "sigma_0_5Hz_N": "fft",
        "sigma_5_20Hz_N": "fft",
        "max_force_N": "time",
        "min_force_N": "time",
    }


# ----------------------------------------------------------------------------------------------
# Tables B.40 and B.47 (line tests)
# ----------------------------------------------------------------------------------------------


def test_b40_header_and_values():
    lt = line_tests.line_test("B.40")
    assert (lt.table, lt.clause) == ("B.40", "B.1.3")
    assert (lt.speed_kmh, lt.n_pantographs, lt.pantograph_distance_m) == (300.0, 1, None)
    assert all(len(q.values) == 1 for q in lt.quantities.values())
    assert lt.value("mean_force_N") == 182.0
    assert lt.value("max_uplift_mm") == 88.0


def test_b47_header():
    lt = line_tests.line_test("B.47")
    assert (lt.table, lt.clause) == ("B.47", "B.2.5")
    assert (lt.speed_kmh, lt.n_pantographs, lt.pantograph_distance_m) == (302.0, 2, 192.0)
    assert all(len(q.values) == 2 for q in lt.quantities.values())


@pytest.mark.parametrize("table", ("B.40", "B.47"))
def test_line_test_filter_matches_analysis_settings(table):
    lt = line_tests.line_test(table)
    s = analysis.analysis_settings()
    assert lt.filter_order >= s.filter_min_order
    assert lt.filter_order == 6
    assert lt.filter_cutoff_Hz == s.frequency_range_Hz[1]


@pytest.mark.parametrize(("table", "pant"), [("B.40", 1), ("B.47", 1), ("B.47", 2)])
def test_line_test_band_sigmas_parseval(table, pant):
    """FFT sigma 0-20 Hz = sqrt(sigma_0-5^2 + sigma_5-20^2) within rounding to 0,1 N."""
    lt = line_tests.line_test(table)
    a = lt.value("sigma_0_5Hz_N", pant)
    b = lt.value("sigma_5_20Hz_N", pant)
    c = lt.value("sigma_0_20Hz_N", pant)
    assert abs(math.hypot(a, b) - c) <= _band_sum_tolerance(a, b, 0.1)


@pytest.mark.parametrize(("table", "pant"), [("B.40", 1), ("B.47", 1), ("B.47", 2)])
def test_line_test_time_and_fft_sigma_agree(table, pant):
    """Time-domain sigma and FFT sigma 0-20 Hz describe the same signal (printed within 4 %)."""
    lt = line_tests.line_test(table)
    assert lt.value("sigma_N", pant) == pytest.approx(lt.value("sigma_0_20Hz_N", pant), rel=0.04)


@pytest.mark.parametrize(("table", "pant"), [("B.40", 1), ("B.47", 1), ("B.47", 2)])
def test_line_test_force_order_and_contact_loss(table, pant):
    lt = line_tests.line_test(table)
    fmin, fm, fmax = (lt.value(q, pant) for q in ("min_force_N", "mean_force_N", "max_force_N"))
    assert 0 < fmin < fm < fmax
    assert lt.value("contact_loss_pct", pant) == 0.0
    for band in ("sigma_0_5Hz_N", "sigma_5_20Hz_N"):
        assert lt.value(band, pant) < lt.value("sigma_0_20Hz_N", pant)


def test_b47_trailing_pantograph_rougher():
    lt = line_tests.line_test("B.47")
    for q in ("mean_force_N", "sigma_N", "sigma_0_20Hz_N", "uplift_M13_mm", "uplift_M14_mm"):
        assert lt.value(q, 2) > lt.value(q, 1), q


@pytest.mark.parametrize("table", ("B.40", "B.47"))
def test_line_test_footnote_flags(table):
    qs = line_tests.line_test(table).quantities
    time_domain = {"sigma_N", "max_force_N", "min_force_N"}
    fft = {"sigma_0_5Hz_N", "sigma_5_20Hz_N", "sigma_0_20Hz_N"}
    not_used = {"max_force_N", "min_force_N", "contact_loss_pct"}
    for key, q in qs.items():
        expected_domain = "time" if key in time_domain else "fft" if key in fft else None
        assert q.domain == expected_domain, key
        assert q.used_for_validation is (key not in not_used), key
        assert q.unit == ("%" if key.endswith("_pct") else "mm" if key.endswith("_mm") else "N")
    uplift = {"max_uplift_mm"} if table == "B.40" else {"uplift_M13_mm", "uplift_M14_mm"}
    assert set(qs) == time_domain | fft | not_used | {"mean_force_N"} | uplift


# ----------------------------------------------------------------------------------------------
# EN 50367 (informative, per source 003)
# ----------------------------------------------------------------------------------------------


def test_en50367_flagged_informative():
    c = en50367.en50367_criteria()
    assert c.informative is True
    assert c.mean_force_system == "AC"


def test_en50367_mean_force_law_reproduces_source_table():
    """Eq. (3.1) of source 003 reproduces its own Table 5.2 (printed to 4 decimals)."""
    pts = en50367.en50367_check_values()
    assert len(pts) == 5
    assert any(v < 200 for v, _ in pts) and any(v > 200 for v, _ in pts)
    for v, f in pts:
        assert abs(en50367.max_mean_force_N(v) - f) <= 5e-5 + 1e-9, v


def test_en50367_mean_force_branches_continuous_at_200():
    lo_branch, hi_branch = en50367.en50367_criteria().mean_force_branches
    assert lo_branch.v_max_kmh == hi_branch.v_min_kmh == 200.0
    assert lo_branch.force_N(200.0) == pytest.approx(hi_branch.force_N(200.0), abs=1e-9)
    with pytest.raises(ValueError):
        en50367.max_mean_force_N(-1.0)


def test_table3_ac_forces_follow_en50367_law():
    """IEC 63453 Table 3 AC mean forces = eq. (3.1) of source 003 rounded to 1 N (observation)."""
    for r in reference_model.reference_combinations():
        if r.pantograph == "AC":
            assert r.mean_force_N == round(en50367.max_mean_force_N(r.speed_kmh)), r.id


def test_en50367_other_limits():
    c = en50367.en50367_criteria()
    assert c.sigma_max_factor == 0.3
    assert c.max_force_N == 350.0
    assert en50367.contact_loss_limit_pct(100.0) == 0.1
    assert en50367.contact_loss_limit_pct(250.0) == 0.1  # "up to 250 km/h"
    assert en50367.contact_loss_limit_pct(250.1) == 0.2  # "above 250 km/h"
    assert en50367.contact_loss_limit_pct(320.0) == 0.2


# ----------------------------------------------------------------------------------------------
# Cell-by-cell comparison with the source text (skipped where the seed text is not present)
# ----------------------------------------------------------------------------------------------
# The source texts are not part of the repository. They are looked for in $OCL_SIM_SEEDS_DIR,
# then in shared/seeds inside and next to the checkout.

_REPO = next(
    (d for d in Path(__file__).resolve().parents if (d / "pyproject.toml").is_file()), None
)
_EN50318_TEXT = "001_45b01cd35d9b4328.txt"
_EN50367_TEXT = "003_3637278f5abeeea4.txt"


def _seed(name: str) -> list[str]:
    dirs = [os.environ.get("OCL_SIM_SEEDS_DIR", "")]
    if _REPO is not None:
        dirs += [_REPO / "shared" / "seeds", _REPO.parent / "shared" / "seeds"]
    for d in dirs:
        if d and (Path(d) / name).is_file():
            return (Path(d) / name).read_text(encoding="utf-8").splitlines()
    pytest.skip(f"source text {name} not available")


def _num(cell: str) -> float:
    return float(cell.strip().replace(",", ".").replace(" ", ""))


def _block(lines: list[str], table: str) -> list[str]:
    """Data lines of ``Table <table> – ...`` up to its notes, footnotes or the next clause."""
    start = next(i for i, s in enumerate(lines) if s.startswith(f"Table {table} \u2013"))
    out = []
    for s in lines[start + 1 :]:
        if re.match(r"^(\^a |NOTE|<p>NOTE|Table |[A-Z]?\.?\d+(\.\d+)+ )", s):
            break
        out.append(s)
    return out


def _rows(block: list[str], label: str) -> list[list[str]]:
    """Cells (after the label) of every row whose label starts with ``label``."""
    return [s.split("\t")[1:] for s in block if s.split("\t")[0].strip().startswith(label)]


def _opt_num(cell: str) -> float | None:
    return None if cell.strip() in ("", "-") else _num(cell)


def test_source_tables_1_and_2():
    lines = _seed(_EN50318_TEXT)
    t1 = {r.split("\t")[0]: r.split("\t")[1] for r in _block(lines, "1") if "\t" in r}
    tol = static_tables.static_tolerances()
    assert t1["Contact wire position"] == f"±{tol.contact_wire_position_mm:g} mm"
    assert t1["Dropper length"] == f"±{tol.dropper_length_mm:g} mm"
    m = re.fullmatch(r"±(\S+) mm/N or ± (\S+) % whichever is greater", t1["Elasticity"])
    assert m and _num(m[1]) == tol.elasticity_absolute_mm_N
    assert _num(m[2]) / 100 == pytest.approx(tol.elasticity_relative)
    t2 = {r.split("\t")[0]: r.split("\t")[1] for r in _block(lines, "2") if "\t" in r}
    acc = dynamic_tables.dynamic_accuracy()
    sigma = re.search(r"([\d,]+)\\%", t2["Standard deviation of the contact force σ"])
    assert _num(sigma[1]) / 100 == pytest.approx(acc.sigma_relative)
    up = re.fullmatch(r"(-[\d,]+) mm; \+([\d,]+) mm", t2["Maximum uplift at the support"])
    assert (_num(up[1]), _num(up[2])) == acc.max_uplift_at_support_mm
    rng = t2["Range of vertical position of the point of contact"]
    assert _num(re.fullmatch(r"± ([\d,]+) mm", rng)[1]) == acc.contact_point_range_mm
    fm = re.search(r"\\pm ([\d,]+)\$ N", t2["Mean contact force F_m"])
    assert _num(fm[1]) == acc.mean_force_N


def test_source_text_settings():
    text = "\n".join(_seed(_EN50318_TEXT))
    s, rd = analysis.analysis_settings(), reference_model.rayleigh_damping()
    assert (
        "the frequency range of interest shall be 0 Hz to 20 Hz and the bands shall be "
        "0 Hz to 5 Hz and 5 Hz to 20 Hz" in text
    )
    assert s.frequency_range_Hz == (0.0, 20.0) and s.frequency_bands_Hz == ((0, 5), (5, 20))
    n = s.reference_analysis_section_spans
    assert f"the analysis section is defined as a length of {n} spans" in text
    assert f"the filter order should be at least {s.filter_min_order}." in text
    a = re.search(r"\\alpha = ([\d,]+) \\times 10\^\{(-?\d+)\} \\text\{ s\}\^\{-1\}", text)
    b = re.search(r"\\beta = ([\d,]+) \\times 10\^\{(-?\d+)\} \\text\{ s\}", text)
    assert _num(a[1]) * 10 ** int(a[2]) == pytest.approx(rd.alpha_per_s, rel=1e-12)
    assert _num(b[1]) * 10 ** int(b[2]) == pytest.approx(rd.beta_s, rel=1e-12)
    z = re.search(
        r"damping rate \(ratio of damping vs\. critical damping\) of ([\d,]+) % to "
        r"([\d,]+) %",
        text,
    )
    assert (_num(z[1]) / 100, _num(z[2]) / 100) == pytest.approx(rd.target_damping_ratio)
    z = re.search(r"overhead contact lines are between ([\d,]+) % and ([\d,]+) %", text)
    assert (_num(z[1]) / 100, _num(z[2]) / 100) == pytest.approx(s.typical_ocl_damping_ratio)


def test_source_table3():
    rows = [r.split("\t") for r in _block(_seed(_EN50318_TEXT), "3") if re.match(r"^\d\t", r)]
    assert len(rows) == len(reference_model.reference_combinations())
    for cells in rows:
        r = reference_model.reference_combination(int(cells[0]))
        assert cells[1:3] == [r.ocl_type, r.pantograph]
        assert [_num(c) for c in cells[3:7]] == [
            r.speed_kmh,
            r.mean_force_N,
            r.n_pantographs,
            r.pantograph_distance_m,
        ]
        assert cells[7] == f"Table {r.results_table}"


def test_source_table_a1_span_lengths():
    block = _block(_seed(_EN50318_TEXT), "A.1")
    (cells,) = _rows(block, "span length")
    assert cells[0] == "[m]"
    lengths = [_num(c) for c in cells[1:4]]
    assert lengths == [static_tables.static_reference(x).span_length_m for x in ANNEX_A_TABLES]
    (cells,) = _rows(block, "details for droppers")
    assert [c.strip() for c in cells[1:4]] == [f"Table {x}" for x in ANNEX_A_TABLES]
    (cells,) = _rows(block, "number of contact wires")
    assert [_num(c) for c in cells[1:4]] == [
        static_tables.static_reference(x).n_contact_wires for x in ANNEX_A_TABLES
    ]


def test_source_b2_single_contact_wire():
    text = "\n".join(_seed(_EN50318_TEXT))
    assert static_tables.static_reference("B.46").n_contact_wires == 1
    assert "simple catenary equipment with single contact wire and stitched catenary" in text


_STATIC_ROWS = {  # StaticPoint attribute: row label in Tables A.2-A.4
    "x_m": "X [m]",
    "presag_mm": ("pre-sag [mm]", "sag [mm]"),
    "dropper_stiffness_kN_m": "dropper stiffness for tension [kN/m]",
    "elasticity_mm_N": "e [mm/N]",
    "dropper_length_m": ("dropper length [m]", "Dropper length [m]"),
    "contact_wire": "CW",
}


@pytest.mark.parametrize("table", ANNEX_A_TABLES)
def test_source_annex_a_static_tables(table):
    block = _block(_seed(_EN50318_TEXT), table)
    pts = static_tables.static_reference(table).points
    for attr, labels in _STATIC_ROWS.items():
        labels = (labels,) if isinstance(labels, str) else labels
        rows = [r for s in block if s.split("\t")[0].strip() in labels for r in [s.split("\t")]]
        cells = [c for r in rows for c in r[1 : 1 + (len(pts) if len(rows) == 1 else 8)]]
        got = [getattr(p, attr) for p in pts]
        if not rows:  # row absent from this table
            assert all(v is None for v in got), (table, attr)
            continue
        assert [_opt_num(c) for c in cells] == got, (table, attr)
    ref = static_tables.static_reference(table)
    text = "\n".join(_seed(_EN50318_TEXT))
    assert f"Table {table}" in text and f"constant vertical force of {ref.force_N:g} N" in text


def test_source_table_b46():
    lines = _seed(_EN50318_TEXT)
    block = _block(lines, "B.46")
    ref = static_tables.static_reference("B.46")
    (pos,) = _rows(block, "Position inside of span [m]")
    for span in ref.spans:
        assert [_num(c) for c in pos] == [p.x_m for p in span.points]
    supports = _rows(block, "Span/Support")
    lengths = _rows(block, "Dropper length [m]")
    elast = _rows(block, "System elasticity [mm/N]")
    assert len(supports) == len(lengths) == len(elast) == len(ref.spans)
    for span, sup, ln, el in zip(ref.spans, supports, lengths, elast, strict=True):
        assert (sup[0], sup[1], sup[-1]) == (span.left_support, span.name, span.right_support)
        assert [_opt_num(c) for c in ln] == [p.dropper_length_m for p in span.points]
        assert [_num(c) for c in el] == [p.elasticity_mm_N for p in span.points]
    text = "\n".join(lines)
    assert f"applying an uplift of {ref.uplift_mm:g} mm" in text
    assert f"is {ref.span_length_m:g} m long".replace(".", ",") in text


_RANGE_ROWS = {  # quantity key: row label prefix in Tables A.6-A.8 and B.40/B.47
    "mean_force_N": "F_m [N]",
    "sigma_0_5Hz_N": "σ (0 Hz to 5 Hz)",
    "sigma_5_20Hz_N": "σ (5 Hz to 20 Hz)",
    "sigma_0_20Hz_N": "σ (0 Hz to 20 Hz)",
    "sigma_N": "σ [N]",
    "max_force_N": "Actual maximum of contact force",
    "min_force_N": "Actual minimum of contact force",
    "contact_point_range_mm": "Range of vertical position of the point of contact",
    "max_uplift_support_mm": "Maximum uplift at support",
    "contact_loss_pct": "Percentage of contact loss",
    "max_uplift_mm": "Max. uplift [mm]",
    "uplift_M13_mm": "Uplift at support M13",
    "uplift_M14_mm": "Uplift at support M14",
}


def _merged(cells: list[str], n: int) -> list[str]:
    """Pad to ``n`` cells; an empty cell continues the cell to its left (merged cell)."""
    cells = (cells + [""] * n)[:n]
    for i in range(1, n):
        if not cells[i].strip():
            cells[i] = cells[i - 1]
    return cells


def _range(cell: str) -> tuple[float, float]:
    parts = cell.split(" to ")
    return (_num(parts[0]), _num(parts[-1]))


@pytest.mark.parametrize("table", ("A.6", "A.7", "A.8"))
def test_source_reference_ranges(table):
    block = _block(_seed(_EN50318_TEXT), table)
    ids = [r.id for r in reference_model.reference_combinations() if r.results_table == table]
    cols = [
        (cid, p) for cid in ids for p in dynamic_tables.reference_ranges_header(cid).pantographs
    ]
    (speed,) = _rows(block, "Speed [km/h]")
    (dist,) = _rows(block, "Pantograph distance [m]")
    (pants,) = _rows(block, "Nr of")
    assert [int(c) for c in _merged(pants, len(cols))] == [p for _, p in cols]
    for (cid, _), s, d in zip(
        cols, _merged(speed, len(cols)), _merged(dist, len(cols)), strict=True
    ):
        head = dynamic_tables.reference_ranges_header(cid)
        assert (_num(s), _num(d)) == (head.speed_kmh, head.pantograph_distance_m)
    seen = set()
    for key, label in _RANGE_ROWS.items():
        rows = _rows(block, label)
        if key not in RANGE_QUANTITIES:
            assert not rows, (table, key)
            continue
        (cells,) = rows
        for (cid, pant), cell in zip(cols, _merged(cells, len(cols)), strict=True):
            assert _range(cell) == dynamic_tables.reference_ranges(cid)[pant][key], (
                table,
                cid,
                pant,
                key,
            )
        seen.add(key)
    assert seen == RANGE_QUANTITIES


@pytest.mark.parametrize("table", ("B.40", "B.47"))
def test_source_line_tests(table):
    block = _block(_seed(_EN50318_TEXT), table)
    lt = line_tests.line_test(table)
    (speed,) = _rows(block, "Speed [km/h]")
    assert _num(speed[0]) == lt.speed_kmh
    dist = _rows(block, "Pantograph distance [m]")
    assert (_num(dist[0][0]) if dist else None) == lt.pantograph_distance_m
    for key, q in lt.quantities.items():
        (row,) = [s for s in block if s.startswith(_RANGE_ROWS[key])]
        label, *cells = row.split("\t")
        cells = [c for c in cells if c.strip()]
        assert [_num(c) for c in cells] == list(q.values), (table, key)
        m = re.search(r"\^\{?([a-c](?:,[a-c])*)\}?\s*$", label)
        assert (tuple(m[1].split(",")) if m else ()) == q.footnotes, (table, key)
        assert label.replace(m[0] if m else "", "").strip() == q.label, (table, key)
    # Every printed row is transcribed (Speed/Pantograph/distance rows are header data).
    data_rows = [s for s in block if "\t" in s and s.split("\t")[0].strip()]
    header = ("Speed", "Pantograph", "Pantograph distance")
    assert len([s for s in data_rows if not s.startswith(header)]) == len(lt.quantities)
    text = "\n".join(_seed(_EN50318_TEXT))
    assert (
        f"filtered with a {lt.filter_order}th order filter and a cut off frequency of "
        f"{lt.filter_cutoff_Hz:g} Hz" in text
    )


def test_source_en50367():
    text = "\n".join(_seed(_EN50367_TEXT))
    eq = re.search(
        r"f\}_\{c,max\} = \\begin\{cases\} ([\d.]+)\\mathbf\{v\}\^2 \+ (\d+) & , & "
        r"\\mathbf\{v\} \\le (\d+) \\ km/h \\\\ ([\d.]+)\\mathbf\{v\}\^2 \+ (\d+) & , & "
        r"\\mathbf\{v\} \\ge (\d+) \\ km/h",
        text,
    )
    assert eq, "eq. (3.1) not found"
    lo, hi = en50367.en50367_criteria().mean_force_branches
    assert (float(eq[1]), float(eq[2]), float(eq[3])) == (lo.a_N_per_kmh2, lo.b_N, lo.v_max_kmh)
    assert (float(eq[4]), float(eq[5]), float(eq[6])) == (hi.a_N_per_kmh2, hi.b_N, hi.v_min_kmh)
    table52 = {
        float(m[1]): float(m[2])
        for m in re.finditer(r"^\d+%\t([\d.]+)\t([\d.]+)\t", text, flags=re.MULTILINE)
    }
    assert table52 == dict(en50367.en50367_check_values())
    c = en50367.en50367_criteria()
    assert f"Maximum contact force must not exceed {c.max_force_N:g} N." in text
    assert f"must not exceed {c.sigma_max_factor * 100:g}% of the mean contact force" in text
    (l1, l2) = c.contact_loss_limits
    assert (
        f"must not exceed {l1.value:g}% for speeds up to {l1.v_max_kmh:g} km/h, and "
        f"{l2.value:g}% for speeds above {l2.v_min_kmh:g} km/h" in text
    )


# ----------------------------------------------------------------------------------------------
# Pin of the transcribed numbers (works without the source text)
# ----------------------------------------------------------------------------------------------


def _numbers(node, path=()):
    if isinstance(node, bool) or node is None or isinstance(node, str):
        return
    if isinstance(node, int | float):
        yield ".".join(map(str, path)), float(node)
    elif isinstance(node, dict):
        for k, v in node.items():
            yield from _numbers(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _numbers(v, (*path, i))


def _digest(name: str) -> str:
    items = sorted(_numbers(source.load(name)))
    return hashlib.sha256(json.dumps(items).encode()).hexdigest()[:16]


# Digest of every number in the YAML files, taken after the cell-by-cell comparison with the
# source text above passed. It changes with any digit; after an intended edit, run the source
# comparison (seed texts present) and then update the digest.
PINNED_DIGESTS = {
    source.EN50318_FILE: "9f61b7cb8382fd1f",  # + pantograph_validation (6.3)
    # en50367.yaml: statistical_minimum (min_N 0) and steady_arm_uplift (factor 2) added for
    # the acceptance target; neither is a transcribed table value (docs/acceptance.md)
    source.EN50367_FILE: "cdc0e392949d2097",
}


@pytest.mark.parametrize("name", sorted(PINNED_DIGESTS))
def test_transcribed_numbers_pinned(name):
    assert _digest(name) == PINNED_DIGESTS[name], (
        f"numbers in {name} changed: re-check against the source text, then update the digest"
    )


def test_speed_allowance_of_10_3_4_is_the_source_text():
    assert analysis.speed_allowance_wave_fraction() == 0.05
    text = "\n".join(_seed(_EN50318_TEXT))
    assert "validation speed increased by 5 % of the wave propagation velocity" in text


def test_pantograph_validation_of_6_3_is_the_source_text():
    v = pantograph_validation.pantograph_validation()
    text = "\n".join(_seed(_EN50318_TEXT))
    assert "the excitation shall be from 0,5 Hz up to 20 Hz in 0,5 Hz steps" in text
    assert (v.frequency_range_Hz, v.frequency_step_Hz) == ((0.5, 20.0), 0.5)
    assert "for the whole frequency range 0,5 Hz to 20 Hz and for the band 0,5 Hz to 5 Hz" in text
    assert v.low_band_Hz == (0.5, 5.0)
    assert "The accuracy Q of the simulation model shall be greater than 90 %" in text
    assert v.min_accuracy_pct == 90.0
    assert "frequencies with measured apparent mass below 2 kg shall be excluded" in text
    assert v.min_measured_apparent_mass_kg == 2.0
    assert "the greater between $\\pm 15\\%$ of the mean contact force and ± 20 N" in text
    assert (v.amplitude_fraction_of_mean, v.amplitude_min_N) == (0.15, 20.0)
    assert "inside of 20 % to 80 % of the working range" in text
    assert v.working_range_fraction == (0.2, 0.8)
