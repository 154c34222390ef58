"""The histories of supports and droppers kept over a window of the record
(``analysis.history_window_m``, :func:`ocl_sim.solve.history.history_windows`): memory linear
in the line's length instead of its square, and the same values where they are kept."""

import numpy as np
import pytest

from ocl_sim.solve.history import WindowedRows, history_windows

DT_S = 1e-3
SPEED_M_S = 62.5


def _train(n_steps, x0_m, distances_m):
    t = DT_S * np.arange(n_steps + 1)
    return x0_m - np.asarray(distances_m)[None, :] + SPEED_M_S * t[:, None]


def test_each_point_is_kept_while_a_pantograph_is_within_the_window_plus_the_margin():
    xs = _train(100_000, 0.0, [0.0, 100.0])
    x = np.array([1000.0, 2000.0, 3000.0])
    D, margin = 200.0, 50
    first, n_cols = history_windows(x, xs, D, margin)
    # the leading pantograph reaches x − D at (x − D)/v, the trailing one leaves x + D at
    # (x + D + 100)/v: 2D + 100 m at 62.5 m/s is 8 s = 8000 steps, plus the margin each side
    np.testing.assert_array_equal(first, np.round((x - D) / SPEED_M_S / DT_S) - margin)
    assert abs(n_cols - (8000 + 1 + 2 * margin)) <= 1  # the step at x + D exactly, to rounding
    assert n_cols < xs.shape[0]


def test_whole_record_when_unlimited_longer_than_the_record_or_running_back():
    xs = _train(1000, 0.0, [0.0])
    x = np.array([10.0, 40.0])
    for args in ((None, 0), (500.0, 0), (20.0, 600)):
        first, n_cols = history_windows(x, xs, *args)
        assert n_cols == xs.shape[0] and not first.any()
    first, n_cols = history_windows(x, xs[::-1], 1.0)
    assert n_cols == xs.shape[0] and not first.any()


def test_windows_at_the_ends_of_the_record_are_shifted_inside_it():
    xs = _train(10_000, 0.0, [0.0])  # 0 … 625 m
    first, n_cols = history_windows(np.array([-500.0, 300.0, 5000.0]), xs, 50.0, 10)
    assert abs(n_cols - (1600 + 1 + 20)) <= 1  # the step reaching x + D exactly, to rounding
    assert first[0] == 0 and first[2] == xs.shape[0] - n_cols
    assert first[1] == pytest.approx(250.0 / SPEED_M_S / DT_S - 10, abs=1)


def test_windowed_rows_hold_the_steps_of_their_window_only():
    first = np.array([5, 0, 3])
    rows = WindowedRows(first, 4, 20)
    full = np.arange(21.0)[None, :] * np.array([1.0, 10.0, 100.0])[:, None]
    for i in range(21):
        r = rows.rows_at(i)
        assert set(r) == {j for j in range(3) if first[j] <= i < first[j] + 4}
        rows.put(i, r, full[r, i])
    for j in range(3):
        np.testing.assert_array_equal(rows.data[j], full[j, first[j] : first[j] + 4])
    whole = WindowedRows(np.zeros(3, dtype=np.intp), 21, 20)
    assert whole.whole and list(whole.rows_at(7)) == [0, 1, 2]
