"""Per-span force statistics (9.2 along the line) and the movements of 9.3 / 9.4."""

import numpy as np
import pytest

from ocl_sim.post.movement import lowest_point, max_upward_movement
from ocl_sim.post.spans import span_force_statistics


def test_span_statistics_are_those_of_the_samples_in_each_span():
    rng = np.random.default_rng(3)
    x = np.linspace(0.0, 120.0, 1201)
    F = 120.0 + 20.0 * rng.standard_normal(x.size)
    a, b = np.array([0.0, 60.0]), np.array([60.0, 120.0])
    first, second = span_force_statistics(x, F, a, b)
    in1, in2 = x < 60.0, x >= 60.0  # half-open; the last span takes its end point
    assert first.n_samples + second.n_samples == x.size
    for st, sel in ((first, in1), (second, in2)):
        assert st.mean_N == pytest.approx(F[sel].mean(), rel=1e-14)
        assert st.std_N == pytest.approx(F[sel].std(ddof=1), rel=1e-14)
        assert (st.max_N, st.min_N) == (F[sel].max(), F[sel].min())


def test_a_span_without_samples_gives_nan():
    x = np.array([1.0, 2.0, 3.0])
    st = span_force_statistics(x, np.ones(3), np.array([0.0, 10.0]), np.array([10.0, 20.0]))
    assert st[0].n_samples == 3 and np.isnan(st[1].mean_N) and st[1].n_samples == 0


def test_upward_movement_is_measured_from_the_rest_height_under_the_contact_point():
    x = np.linspace(0.0, 50.0, 501)
    rest = -0.05 * np.sin(np.pi * x / 50.0)  # sag at rest
    lift = 0.06 * np.exp(-(((x - 31.0) / 3.0) ** 2))
    ext = max_upward_movement(x, rest + lift, rest)
    assert ext.movement_m == pytest.approx(0.06, rel=1e-3)
    assert ext.x_m == pytest.approx(31.0, abs=0.1)


def test_lowest_point_of_an_envelope_is_positive_downwards():
    x = np.array([0.0, 1.0, 2.0, 3.0])
    ext = lowest_point(x, np.array([0.01, -0.02, -0.035, 0.0]))
    assert (ext.movement_m, ext.x_m, ext.index) == (pytest.approx(0.035), 2.0, 2)
    assert np.isnan(lowest_point(np.zeros(0), np.zeros(0)).movement_m)
