"""Butterworth low-pass filtering (EN 50318:2018, 9.1, A.4) against its analytic response."""

import numpy as np
import pytest

from ocl_sim.post.filters import (
    butterworth_gain,
    butterworth_lowpass,
    butterworth_sos,
    design_cutoff_Hz,
    filter_info,
)

ORDER = 6
CUTOFF_HZ = 20.0


def _two_tones(dt_s: float, duration_s: float = 6.0):
    t = np.arange(int(round(duration_s / dt_s))) * dt_s
    return t, 143.0 + np.sin(2 * np.pi * 2.0 * t) + np.sin(2 * np.pi * 50.0 * t)


def _tone_amplitudes(y, dt_s, frequencies_Hz, start_s=1.0, stop_s=5.0):
    """DFT amplitude of the middle window, which holds whole periods of every tone."""
    window = y[int(round(start_s / dt_s)) : int(round(stop_s / dt_s))]
    spectrum = np.fft.rfft(window - window.mean())
    bins = np.round(np.asarray(frequencies_Hz) * (stop_s - start_s)).astype(int)
    return 2.0 * np.abs(spectrum[bins]) / window.size


# The slowest pole of a 6th-order Butterworth decays at ωc·sin(π/12) ≈ 32.5 s⁻¹, so 1 s from the
# ends the edge transients are below e^-32 ≈ 1e-14 of the input: only rounding remains.
EXACT_RTOL = 1e-6


@pytest.mark.parametrize("zero_phase", [True, False])
def test_digital_response_matches_bilinear_formula(zero_phase):
    dt_s = 1e-3
    _, x = _two_tones(dt_s)
    y = butterworth_lowpass(x, dt_s, ORDER, CUTOFF_HZ, zero_phase=zero_phase)
    measured = _tone_amplitudes(y, dt_s, [2.0, 50.0])
    expected = butterworth_gain([2.0, 50.0], ORDER, CUTOFF_HZ, zero_phase=zero_phase, dt_s=dt_s)
    np.testing.assert_allclose(measured, expected, rtol=EXACT_RTOL)


def test_stopband_matches_analog_butterworth_when_finely_sampled():
    # f/fc of the digital filter is tan(πfΔt)/tan(πfcΔt) = (f/fc)(1 + (πΔt)²(f² − fc²)/3 + …),
    # so the zero-phase gain ~ (f/fc)^(-2n) differs from the analog one by a relative
    # 2n(πΔt)²(f² − fc²)/3; twice that bounds the higher-order terms too.
    dt_s = 1e-4
    _, x = _two_tones(dt_s)
    y = butterworth_lowpass(x, dt_s, ORDER, CUTOFF_HZ, zero_phase=True)
    attenuation = _tone_amplitudes(y, dt_s, [50.0])[0]
    fd = CUTOFF_HZ * (np.sqrt(2) - 1) ** (-1 / (2 * ORDER))  # prototype of the two passes
    analog = 1.0 / (1.0 + (50.0 / fd) ** (2 * ORDER))  # |H|² for the two passes
    warping = 2 * ORDER * (np.pi * dt_s) ** 2 * (50.0**2 - fd**2) / 3
    assert attenuation == pytest.approx(analog, rel=2 * warping)
    assert attenuation < 5e-5  # the 50 Hz tone is effectively removed (analog: 4.06e-5)


def test_passband_tone_kept_within_one_percent():
    dt_s = 1e-3
    _, x = _two_tones(dt_s)
    for zero_phase in (True, False):
        y = butterworth_lowpass(x, dt_s, ORDER, CUTOFF_HZ, zero_phase=zero_phase)
        assert _tone_amplitudes(y, dt_s, [2.0])[0] == pytest.approx(1.0, rel=0.01)


@pytest.mark.parametrize("dt_s", [None, 1e-3])
@pytest.mark.parametrize("zero_phase", [True, False])
def test_applied_gain_at_the_cutoff_is_minus_3_dB(zero_phase, dt_s):
    """The cut-off is that of the response as applied (B.1.3: "a cut off frequency of 20 Hz"),
    one causal pass or the forward–backward product."""
    gain = butterworth_gain(CUTOFF_HZ, ORDER, CUTOFF_HZ, zero_phase=zero_phase, dt_s=dt_s)
    assert gain == pytest.approx(1 / np.sqrt(2), rel=1e-12)


@pytest.mark.parametrize("zero_phase", [True, False])
def test_a_tone_at_the_cutoff_keeps_1_over_sqrt2(zero_phase):
    dt_s = 1e-3
    t = np.arange(6000) * dt_s
    y = butterworth_lowpass(
        np.sin(2 * np.pi * CUTOFF_HZ * t), dt_s, ORDER, CUTOFF_HZ, zero_phase=zero_phase
    )
    assert _tone_amplitudes(y, dt_s, [CUTOFF_HZ])[0] == pytest.approx(1 / np.sqrt(2), rel=1e-6)


def test_design_frequency_of_the_two_passes():
    # (√2 − 1)^(−1/12) = 1.07621…: a 6th-order prototype at 21.52 Hz for −3 dB at 20 Hz
    assert design_cutoff_Hz(6, 20.0, zero_phase=True) == pytest.approx(21.5242, abs=1e-4)
    assert design_cutoff_Hz(6, 20.0, zero_phase=False) == 20.0
    # the digital one is pre-warped: tan(π fd Δt) = tan(π fc Δt)·1.07621
    fd = design_cutoff_Hz(6, 20.0, zero_phase=True, dt_s=1e-3)
    ratio = np.tan(np.pi * fd * 1e-3) / np.tan(np.pi * 20.0 * 1e-3)
    assert ratio == pytest.approx((np.sqrt(2) - 1) ** (-1 / 12), rel=1e-12)


def _lag_of_peak(x, y):
    n = x.size
    xc = np.fft.irfft(np.fft.rfft(y, 2 * n) * np.conj(np.fft.rfft(x, 2 * n)), 2 * n)
    lags = np.concatenate([np.arange(n), np.arange(-n, 0)])
    return lags[np.argmax(xc)]


def test_zero_phase_has_no_lag_and_causal_lags():
    dt_s = 1e-3
    x = np.random.default_rng(7).standard_normal(20_000)
    y0 = butterworth_lowpass(x, dt_s, ORDER, CUTOFF_HZ, zero_phase=True)
    y1 = butterworth_lowpass(x, dt_s, ORDER, CUTOFF_HZ, zero_phase=False)
    assert _lag_of_peak(x, y0) == 0
    assert _lag_of_peak(x, y1) > 0


def test_causal_filter_starts_in_steady_state():
    y = butterworth_lowpass(np.full(500, 143.0), 1e-3, ORDER, CUTOFF_HZ, zero_phase=False)
    np.testing.assert_allclose(y, 143.0, rtol=1e-12)


@pytest.mark.parametrize("zero_phase", [True, False])
def test_axis_argument_filters_each_channel(zero_phase):
    dt_s = 1e-3
    data = np.random.default_rng(1).standard_normal((3, 2000))
    together = butterworth_lowpass(data.T, dt_s, ORDER, CUTOFF_HZ, zero_phase=zero_phase, axis=0)
    for i in range(3):
        alone = butterworth_lowpass(data[i], dt_s, ORDER, CUTOFF_HZ, zero_phase=zero_phase)
        np.testing.assert_allclose(together[:, i], alone, rtol=1e-12, atol=1e-14)


def test_sections_and_invalid_parameters():
    assert butterworth_sos(ORDER, CUTOFF_HZ, 1e-3).shape == (3, 6)
    with pytest.raises(ValueError, match="Nyquist"):
        butterworth_sos(ORDER, 600.0, 1e-3)
    with pytest.raises(ValueError, match="order"):
        butterworth_sos(0, CUTOFF_HZ, 1e-3)
    with pytest.raises(ValueError, match="time step"):
        butterworth_sos(ORDER, CUTOFF_HZ, 0.0)


def test_filter_info_states_design_and_effective_order():
    info = filter_info(ORDER, CUTOFF_HZ, zero_phase=True)
    assert info["kind"] == "butterworth"
    assert (info["order"], info["cutoff_Hz"], info["zero_phase"]) == (6, 20.0, True)
    assert info["effective_order"] == 12
    assert info["design_cutoff_Hz"] == pytest.approx(21.5242, abs=1e-4)
    assert "-3 dB at the cut-off 20 Hz" in info["note"]
    assert filter_info(ORDER, CUTOFF_HZ, zero_phase=False)["effective_order"] == 6


def test_settling_steps_bound_the_edge_transient_of_a_cut_record():
    """Filtering a part of a record gives, more than ``settling_steps`` samples from its ends,
    the values of the whole record filtered, to the tolerance (relative to the amplitude)."""
    from ocl_sim.post.filters import settling_steps

    dt = 1e-3
    rng = np.random.default_rng(0)
    x = np.cumsum(rng.normal(size=20_000))
    x /= np.abs(x).max()
    for order, zero_phase, tol in ((6, True, 1e-12), (6, False, 1e-12), (2, True, 1e-6)):
        m = settling_steps(order, 20.0, dt, zero_phase=zero_phase, tolerance=tol)
        full = butterworth_lowpass(x, dt, order, 20.0, zero_phase=zero_phase)
        part = butterworth_lowpass(x[5000:12000], dt, order, 20.0, zero_phase=zero_phase)
        inner = slice(m, -m) if zero_phase else slice(m, None)
        assert np.abs(part - full[5000:12000])[inner].max() < tol
        # and the bound is not loose by orders: a tenth of it leaves a larger transient
        few = slice(m // 10, -(m // 10)) if zero_phase else slice(m // 10, None)
        assert np.abs(part - full[5000:12000])[few].max() > 100 * tol
    with pytest.raises(ValueError, match="tolerance"):
        settling_steps(6, 20.0, dt, tolerance=1.0)
