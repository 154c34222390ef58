"""Band standard deviations by FFT (EN 50318:2018, 9.2, 11.4) against analytic sinusoids."""

import numpy as np
import pytest

from ocl_sim.post.bands import amplitude_spectrum, band_std, band_variance, power_spectrum_bins

BANDS_HZ = [[0.0, 5.0], [5.0, 20.0]]
A_LOW, A_HIGH = 30.0, 20.0  # [N] at 3 Hz and 12 Hz


def _signal(n, dt_s, phases=(0.3, 1.1)):
    t = np.arange(n) * dt_s
    return (
        143.0
        + A_LOW * np.sin(2 * np.pi * 3.0 * t + phases[0])
        + A_HIGH * np.sin(2 * np.pi * 12.0 * t + phases[1])
    )


# With whole periods in the record each tone lies on one DFT bin and the result is exact up to
# rounding (~1e-13 for these sums); 1e-9 leaves room without hiding a normalisation error.
EXACT_RTOL = 1e-9


@pytest.mark.parametrize(
    ("n", "dt_s"),
    [(20_000, 1e-3), (20_001, 20.0 / 20_001)],  # even and odd lengths, both T = 20 s
)
def test_band_std_of_whole_period_tones(n, dt_s):
    x = _signal(n, dt_s)
    got = band_std(x, dt_s, BANDS_HZ, ddof=0)
    np.testing.assert_allclose(got, [A_LOW / np.sqrt(2), A_HIGH / np.sqrt(2)], rtol=EXACT_RTOL)
    # with the default n − 1 normalisation of clause 3.6
    got1 = band_std(x, dt_s, BANDS_HZ)
    np.testing.assert_allclose(got1, got * np.sqrt(n / (n - 1)), rtol=EXACT_RTOL)


@pytest.mark.parametrize("n", [4096, 4097])
def test_parseval_bands_sum_to_time_domain_variance(n):
    dt_s = 1e-3
    x = 150.0 + 25.0 * np.random.default_rng(n).standard_normal(n)
    nyquist_Hz = 0.5 / dt_s
    edges = [0.0, 5.0, 20.0, 100.0, nyquist_Hz]
    bands = np.column_stack([edges[:-1], edges[1:]])
    for ddof in (0, 1):
        total = band_variance(x, dt_s, bands, ddof=ddof).sum()
        assert total == pytest.approx(np.var(x, ddof=ddof), rel=1e-12)
        assert power_spectrum_bins(x, dt_s, ddof=ddof)[1].sum() == pytest.approx(
            np.var(x, ddof=ddof), rel=1e-12
        )


def test_nyquist_bin_of_even_length_counts_once():
    n, dt_s = 1000, 1e-3
    x = np.cos(np.pi * np.arange(n))  # ±1: all its power sits in the Nyquist bin
    got = band_variance(x, dt_s, [[0.0, 0.5 / dt_s]], ddof=0)[0]
    assert got == pytest.approx(1.0, rel=1e-12)


def test_band_limits_are_lower_exclusive_upper_inclusive():
    n, dt_s = 10_000, 1e-3
    x = 10.0 * np.sin(2 * np.pi * 5.0 * np.arange(n) * dt_s)  # exactly on the 5 Hz limit
    low, high = band_std(x, dt_s, BANDS_HZ, ddof=0)
    assert low == pytest.approx(10.0 / np.sqrt(2), rel=EXACT_RTOL)
    assert high < 1e-9 * low


@pytest.mark.parametrize("duration_s", [20.07, 20.15, 20.3])
@pytest.mark.parametrize(("f0_Hz", "band"), [(3.0, (0.0, 5.0)), (12.0, (5.0, 20.0))])
def test_band_std_of_a_non_whole_period_tone(duration_s, f0_Hz, band):
    # Tolerance from the finite record T:
    # - the record's own variance of A·sin deviates from A²/2 by at most (A²/2)/(2π f0 T);
    # - the rectangular window leaks the share ∫_{|f|>B} T sinc²(πTf) df ≤ 2/(π² T B) of the
    #   power beyond the distance B from f0 to the nearer band limit.
    # σ is the square root: half the relative variance error.
    dt_s = 1e-3
    n = int(round(duration_s / dt_s))
    T = n * dt_s
    B = min(f0_Hz - band[0], band[1] - f0_Hz)
    tol = 0.5 * (1.0 / (2 * np.pi * f0_Hz * T) + 2.0 / (np.pi**2 * T * B))
    for phase in np.linspace(0.0, np.pi, 7):
        x = 143.0 + A_LOW * np.sin(2 * np.pi * f0_Hz * np.arange(n) * dt_s + phase)
        got = band_std(x, dt_s, [band], ddof=0)[0]
        assert got == pytest.approx(A_LOW / np.sqrt(2), rel=tol)


def test_amplitude_spectrum_reads_tone_amplitudes():
    n, dt_s = 20_000, 1e-3
    f, amplitude = amplitude_spectrum(_signal(n, dt_s), dt_s)
    assert f[1] == pytest.approx(1.0 / (n * dt_s))
    assert amplitude[0] == pytest.approx(0.0, abs=1e-9)
    assert amplitude[np.argmin(abs(f - 3.0))] == pytest.approx(A_LOW, rel=EXACT_RTOL)
    assert amplitude[np.argmin(abs(f - 12.0))] == pytest.approx(A_HIGH, rel=EXACT_RTOL)


@pytest.mark.parametrize("n", [1000, 1001])
def test_amplitude_spectrum_at_and_below_nyquist(n):
    # A cos(2π f_k t) with a whole number of periods gives A at its bin, the last bin included:
    # for even n that is the Nyquist bin f = 1/(2Δt), where A cos(π n) = A (−1)^n and
    # X_{n/2} = n A (no mirror image, so |X|/n and not 2|X|/n); for odd n the last bin k = (n−1)/2
    # lies below Nyquist and has its mirror like any other.
    dt_s, A = 1e-3, 7.0
    k_last = n // 2
    t = np.arange(n) * dt_s
    for k in (3, n // 4, k_last):
        f_k = k / (n * dt_s)
        f, amplitude = amplitude_spectrum(A * np.cos(2 * np.pi * f_k * t), dt_s)
        assert f[k] == pytest.approx(f_k, rel=1e-12)
        assert amplitude[k] == pytest.approx(A, rel=1e-9), (n, k)
        others = np.delete(amplitude, k)
        assert np.all(others < 1e-9 * A)
    if n % 2 == 0:
        assert f[-1] == pytest.approx(0.5 / dt_s)


def test_invalid_inputs():
    with pytest.raises(ValueError, match="shape"):
        band_std(np.zeros(100), 1e-3, [0.0, 5.0, 20.0])
    with pytest.raises(ValueError, match="f_lo < f_hi"):
        band_std(np.zeros(100), 1e-3, [[5.0, 5.0]])
    with pytest.raises(ValueError, match="non-finite"):
        band_std(np.array([1.0, np.nan, 2.0]), 1e-3, BANDS_HZ)
