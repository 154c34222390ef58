"""Contact-force statistics (EN 50318:2018, 3.5–3.11, eqs. 1 and 2, 9.2)."""

import numpy as np
import pytest

from ocl_sim.post.statistics import (
    contact_force_statistics,
    contact_loss_percent,
    excess_kurtosis,
    histogram_edges,
    skewness,
)

N_LARGE = 200_000
Z = 4.0  # standard errors allowed: a seeded sample, and P(|N(0,1)| > 4) ≈ 6e-5 for any seed


def test_gaussian_sample_moments_within_standard_errors():
    mu, sigma = 143.0, 30.0
    x = np.random.default_rng(2024).normal(mu, sigma, N_LARGE)
    s = contact_force_statistics(x, 1e-3)
    assert abs(s.mean_N - mu) < Z * sigma / np.sqrt(N_LARGE)
    assert abs(s.std_N / sigma - 1.0) < Z / np.sqrt(2 * N_LARGE)
    # sampling standard errors of skewness and excess kurtosis for a Gaussian
    assert abs(s.skewness) < Z * np.sqrt(6.0 / N_LARGE)
    assert abs(s.excess_kurtosis) < Z * np.sqrt(24.0 / N_LARGE)
    assert s.statistical_max_N == pytest.approx(s.mean_N + 3 * s.std_N, rel=1e-15)
    assert s.statistical_min_N == pytest.approx(s.mean_N - 3 * s.std_N, rel=1e-15)
    assert (s.max_N, s.min_N) == (x.max(), x.min())
    assert s.histogram_counts.sum() == N_LARGE
    assert s.contact_loss_percent == 0.0
    assert s.duration_s == pytest.approx(N_LARGE * 1e-3)


def test_exponential_sample_skewness_is_two():
    # Delta method: sk − 2 ≈ mean of ψ(y) = y³ − 3y² − 3y + 1 (y = x − 1, exponential(1)); with
    # the central moments μ_k of the exponential (μ_k = !k, the subfactorials) E[ψ²] = 72.
    mu = {0: 1, 1: 0, 2: 1, 3: 2, 4: 9, 5: 44, 6: 265}
    psi = np.polynomial.Polynomial([1.0, -3.0, -3.0, 1.0])
    var_psi = sum(c * mu[k] for k, c in enumerate((psi**2).coef))
    assert var_psi == pytest.approx(72.0)
    x = np.random.default_rng(11).exponential(1.0, N_LARGE)
    assert abs(skewness(x) - 2.0) < Z * np.sqrt(var_psi / N_LARGE)


def test_small_samples_exact_definitions():
    x = np.array([1.0, 2.0, 3.0, 4.0])
    s = contact_force_statistics(x, 0.5)
    assert s.std_N == pytest.approx(np.sqrt(5.0 / 3.0), rel=1e-15)  # divisor n − 1 (3.6)
    assert skewness(x) == pytest.approx(0.0, abs=1e-15)
    two_point = np.array([-1.0, 1.0] * 5)
    assert excess_kurtosis(two_point) == pytest.approx(-2.0, rel=1e-15)  # m4/m2² = 1
    # eq. (1) uses the biased moments: for (0, 0, 3), m2 = 2, m3 = 2 → sk = 2/2^1.5
    assert skewness([0.0, 0.0, 3.0]) == pytest.approx(2.0 / 2.0**1.5, rel=1e-15)
    assert np.isnan(skewness([5.0, 5.0, 5.0]))


def test_contact_loss_of_a_known_stretch():
    force = np.full(10_000, 120.0)
    force[3000:3037] = 0.0  # penalty contact: exactly zero during the loss
    force[7000:7013] = -2.5
    assert contact_loss_percent(force) == pytest.approx(100.0 * 50 / 10_000, rel=1e-15)
    assert contact_loss_percent(force, threshold_N=-1.0) == pytest.approx(0.13, rel=1e-12)


def test_contact_loss_of_a_sinusoid_matches_time_fraction():
    # F = F0 + A sin(2πft) ≤ 0 for the time share 1/2 − arcsin(F0/A)/π; the rectangle rule
    # errs by at most one sample per crossing, two crossings per period.
    dt_s, f_Hz, periods = 1e-3, 2.0, 20
    n = int(round(periods / f_Hz / dt_s))
    t = np.arange(n) * dt_s
    F0, A = 50.0, 100.0
    force = F0 + A * np.sin(2 * np.pi * f_Hz * t)
    exact = 100.0 * (0.5 - np.arcsin(F0 / A) / np.pi)
    assert contact_loss_percent(force) == pytest.approx(exact, abs=100.0 * 2 * periods / n)


def test_contact_loss_counted_on_filtered_force_raw_reported():
    # 9.1: outputs are those of the frequency range of interest; the unfiltered share is
    # reported beside it.
    raw = np.full(1000, 100.0)
    raw[100:110] = 0.0
    smooth = np.full(1000, 99.0)  # stands for the filtered force with the plateau smoothed
    smooth[500:503] = -1.0
    s = contact_force_statistics(smooth, 1e-3, raw_force_N=raw)
    assert s.contact_loss_percent == pytest.approx(0.3)
    assert s.contact_loss_unfiltered_percent == pytest.approx(1.0)
    assert s.contact_loss_threshold_N == 0.0
    assert contact_force_statistics(raw, 1e-3).contact_loss_unfiltered_percent == 1.0
    with pytest.raises(ValueError, match="shape"):
        contact_force_statistics(smooth, 1e-3, raw_force_N=raw[:-1])


def test_histogram_bins():
    x = np.array([101.0, 104.9, 110.0, 119.99])
    edges = histogram_edges(x, bin_width_N=5.0)
    np.testing.assert_allclose(edges, [100.0, 105.0, 110.0, 115.0, 120.0])
    s = contact_force_statistics(x, 1e-3, bin_width_N=5.0)
    np.testing.assert_array_equal(s.histogram_counts, [2, 0, 1, 1])
    s = contact_force_statistics(x, 1e-3, bin_edges_N=[100.0, 110.0, 120.0])
    np.testing.assert_array_equal(s.histogram_counts, [2, 2])
    d = s.as_dict()
    assert d["histogram_counts"] == [2, 2] and isinstance(d["histogram_edges_N"], list)
    with pytest.raises(ValueError, match="increasing"):
        histogram_edges(x, bin_edges_N=[120.0, 100.0])


def test_invalid_inputs():
    with pytest.raises(ValueError, match="time step"):
        contact_force_statistics([1.0, 2.0], 0.0)
    with pytest.raises(ValueError, match="1-D"):
        contact_force_statistics(np.ones((2, 2)), 1e-3)
    with pytest.raises(ValueError, match="non-finite"):
        skewness([1.0, np.inf])
