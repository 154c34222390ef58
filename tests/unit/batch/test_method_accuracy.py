"""The departures of a run from the pinned reference, over issue 19's tolerances."""

from __future__ import annotations

import copy

import pytest

from ocl_sim.batch.method_accuracy import CLASSES, departures


def _pantograph(**over) -> dict:
    p = {
        "index": 1,
        "mean_N": 150.0,
        "std_N": 40.0,
        "std_0_5_N": 30.0,
        "std_5_20_N": 25.0,
        "std_0_20_N": 40.0,
        "max_N": 280.0,
        "min_N": 40.0,
        "stat_max_N": 270.0,
        "stat_min_N": 30.0,
        "max_uplift_support_mm": 60.0,
        "uplift_at_supports_mm": [{"support": "s/1", "uplift_mm": 60.0}],
    }
    p.update(over)
    return p


def _doc(p: dict) -> dict:
    return {
        "cases": {"static-x": {"kind": "static"}, "x": {"kind": "line_test", "pantographs": [p]}}
    }


def test_a_copy_departs_by_nothing_and_the_static_cases_are_left_out():
    ref = _doc(_pantograph())
    rows = departures(ref, copy.deepcopy(ref))
    assert [r["case"] for r in rows] == ["x"]
    assert all(rows[0][n][0] == 0.0 for n in CLASSES)


@pytest.mark.parametrize(
    ("key", "value", "klass", "ratio"),
    [
        ("std_5_20_N", 25.0 * 1.01, "sigma", 2.0),  # 1 % of σ over 0.5 %
        ("mean_N", 150.05, "mean", 0.5),
        ("stat_min_N", 28.0, "extremes", 2.0),
        ("max_uplift_support_mm", 60.25, "uplift", 0.5),
    ],
)
def test_each_class_is_its_largest_departure_over_its_tolerance(key, value, klass, ratio):
    rows = departures(_doc(_pantograph()), _doc(_pantograph(**{key: value})))
    assert rows[0][klass] == (pytest.approx(ratio), key)


def test_the_uplift_at_every_support_counts_and_a_missing_case_is_reported():
    cur = _doc(_pantograph(uplift_at_supports_mm=[{"support": "s/1", "uplift_mm": 61.0}]))
    rows = departures(_doc(_pantograph()), cur)
    assert rows[0]["uplift"] == (pytest.approx(2.0), "uplift at s/1")
    assert departures(_doc(_pantograph()), {"cases": {}}) == [
        {"case": "x", "pantograph": None, "missing": True}
    ]
