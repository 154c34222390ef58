"""Support uplift per pantograph and range of the contact point (EN 50318:2018, 9.3, 10.2)."""

import numpy as np
import pytest

from ocl_sim.post.uplift import (
    attribution_windows_s,
    contact_point_ranges_m,
    longest_plain_span,
    max_uplift_at_supports,
    passage_times_s,
)

SPEED_M_S = 275.0 / 3.6
SPACING_M = 200.0
SUPPORT_X_M = 1000.0 + 55.0 * np.arange(11)
DT_S = 1e-3
TAU_S = 0.25  # width of the synthetic uplift bumps


def _bump(t, centre_s, amplitude_m):
    return amplitude_m * np.exp(-(((t - centre_s) / TAU_S) ** 2))


def test_passage_times():
    t = passage_times_s(SUPPORT_X_M, [0.0, SPACING_M], SPEED_M_S, leading_x0_m=900.0)
    assert t.shape == (2, 11)
    assert t[0, 0] == pytest.approx(100.0 / SPEED_M_S)
    np.testing.assert_allclose(t[1] - t[0], SPACING_M / SPEED_M_S)


def test_windows_midpoints_and_symmetric_ends():
    t = np.array([[10.0, 11.0], [12.0, 13.0], [15.0, 16.0]])
    start, end = attribution_windows_s(t)
    np.testing.assert_allclose(start, [[9.0, 10.0], [11.0, 12.0], [13.5, 14.5]])
    np.testing.assert_allclose(end, [[11.0, 12.0], [13.5, 14.5], [16.5, 17.5]])
    start, end = attribution_windows_s(t[:1])
    assert np.all(np.isneginf(start)) and np.all(np.isposinf(end))
    start, end = attribution_windows_s(t, half_window_s=0.5)
    np.testing.assert_allclose(end - start, 1.0)
    with pytest.raises(ValueError, match="increase"):
        attribution_windows_s(t[::-1])


def test_uplift_attributed_to_the_pantograph_that_causes_it():
    passage = passage_times_s(SUPPORT_X_M, [0.0, SPACING_M], SPEED_M_S, leading_x0_m=800.0)
    t = np.arange(0.0, passage.max() + 3.0, DT_S)
    lead_m = 0.040 + 0.001 * np.arange(11)
    trail_m = 0.050 + 0.0005 * np.arange(11)
    # the trailing pantograph's precursor wave lifts the support 0.8 s before it arrives —
    # higher than the leading pantograph's own uplift, but after the midpoint (1.31 s before)
    precursor_m = 0.045 + 0.001 * np.arange(11)
    w = np.stack(
        [
            _bump(t, passage[0, j], lead_m[j])
            + _bump(t, passage[1, j], trail_m[j])
            + _bump(t, passage[1, j] - 0.8, precursor_m[j])
            for j in range(11)
        ]
    )
    result = max_uplift_at_supports(t, w, passage)
    # Sampling a bump of width τ at Δt misses its peak by at most a(Δt/2τ)²; at each peak the
    # nearest other bump is 0.8 s away and adds at most a·exp(−(0.8 s/τ)²).
    tol_m = 0.06 * ((DT_S / (2 * TAU_S)) ** 2 + np.exp(-((0.8 / TAU_S) ** 2)))
    np.testing.assert_allclose(result.max_uplift_m[0], lead_m, atol=tol_m)
    np.testing.assert_allclose(result.max_uplift_m[1], np.maximum(trail_m, precursor_m), atol=tol_m)
    np.testing.assert_allclose(result.time_of_max_s[0], passage[0], atol=0.05)
    assert np.all(result.window_end_s[0] == result.window_start_s[1])
    # without attribution the maximum would be the trailing one at every support
    assert np.all(w.max(axis=1) > lead_m + 0.005)


def test_lone_pantograph_takes_the_whole_record_and_empty_window_is_nan():
    t = np.arange(0.0, 10.0, DT_S)
    w = np.stack([_bump(t, 3.0, 0.04), _bump(t, 7.0, 0.05)])
    result = max_uplift_at_supports(t, w, [[3.0, 7.0]])
    np.testing.assert_allclose(result.max_uplift_m, [[0.04, 0.05]], rtol=1e-12)
    result = max_uplift_at_supports(t, w, [[30.0, 7.0]], half_window_s=1.0)
    assert np.isnan(result.max_uplift_m[0, 0]) and result.max_uplift_m[0, 1] == pytest.approx(0.05)


def test_contact_point_range_per_span():
    t = np.arange(0.0, 3.0, DT_S)
    x = 1000.0 + SPEED_M_S * t
    span_m = 55.0
    # one full sine period per span, amplitude 20 mm about a 5 mm offset → range 40 mm
    height = 0.005 + 0.020 * np.sin(2 * np.pi * (x - 1000.0) / span_m)
    starts = 1000.0 + span_m * np.arange(3)
    ranges = contact_point_ranges_m(x, height, starts, starts + span_m)
    # sampling the extremes at spacing vΔt misses each by at most 0.02·(π vΔt/55)²/2
    tol = 2 * 0.020 * 0.5 * (np.pi * SPEED_M_S * DT_S / span_m) ** 2
    np.testing.assert_allclose(ranges[:3], 0.040, atol=tol)
    assert np.isnan(contact_point_ranges_m(x, height, [5000.0], [5055.0])[0])


def test_longest_plain_span():
    starts = np.array([0.0, 55.0, 115.0, 180.0, 240.0])
    ends = np.array([55.0, 115.0, 180.0, 240.0, 295.0])  # lengths 55, 60, 65, 60, 55
    overlap = [False, False, True, False, False]
    assert longest_plain_span(starts, ends, overlap) == 1  # 65 m is an overlap; first 60 m
    assert longest_plain_span(starts, ends, [False] * 5) == 2
    with pytest.raises(ValueError, match="overlap"):
        longest_plain_span(starts, ends, [True] * 5)


def test_limit_cuts_every_window_to_the_passage_plus_minus_the_limit():
    t = np.array([[10.0, 11.0], [12.0, 13.0]])
    start, end = attribution_windows_s(t, limit_s=0.5)
    np.testing.assert_allclose(start, t - 0.5)
    np.testing.assert_allclose(end, t + 0.5)
    start, end = attribution_windows_s(t, limit_s=5.0)  # wider than the midpoint rule: no effect
    np.testing.assert_allclose(start, [[9.0, 10.0], [11.0, 12.0]])
    start, end = attribution_windows_s(t[:1], limit_s=2.0)  # a lone pantograph: ±limit
    np.testing.assert_allclose(end - start, 4.0)
    with pytest.raises(ValueError, match="positive"):
        attribution_windows_s(t, limit_s=0.0)


def test_rows_kept_over_a_window_give_the_maximum_of_the_whole_rows():
    """A history kept from ``first_step`` (``TimeSeries.support_first_step``) gives the same
    peak and time as the whole record, as long as the window holds the attribution window."""
    t = np.arange(0.0, 10.0, DT_S)
    w = np.stack([_bump(t, 3.0, 0.04) + _bump(t, 8.0, 0.07), _bump(t, 7.0, 0.05)])
    whole = max_uplift_at_supports(t, w, [[3.0, 7.0]], limit_s=1.0)
    first = np.array([1000, 5500])
    n_c = 3000
    rows = np.stack([w[j, f : f + n_c] for j, f in enumerate(first)])
    kept = max_uplift_at_supports(t, rows, [[3.0, 7.0]], limit_s=1.0, first_step=first)
    assert np.array_equal(kept.max_uplift_m, whole.max_uplift_m)
    assert np.array_equal(kept.time_of_max_s, whole.time_of_max_s)
    # the later, higher bump of support 1 lies outside ±1 s: not this passage's uplift
    assert kept.max_uplift_m[0, 0] == pytest.approx(0.04)
    # a window reaching past a row sees only the row's samples; outside it nothing
    late = max_uplift_at_supports(t, rows, [[9.5, 9.9]], limit_s=0.1, first_step=first)
    assert np.all(np.isnan(late.max_uplift_m))
    with pytest.raises(ValueError, match="in the record"):
        max_uplift_at_supports(t, rows, [[3.0, 7.0]], first_step=np.array([0, 9000]))
