"""The pantograph alone on the test rig (ocl_sim.solve.rig, EN 50318:2018 6.3, eqs. (3)-(4)).

Closed form against hand formulas; the time-domain rig test against the closed form for linear
chains (exactly, at the frequency warped by Newmark's rule, and within the warp at the 6.3
frequencies), against the exact steady state of a free mass with Coulomb friction, against the
quasi-static limit of a bump stop, and the friction's vanishing share as the amplitude grows.
"""

import math

import numpy as np
import pytest
import yaml
from builders import COMPONENTS

from ocl_sim.model.pantograph import pantograph_matrices
from ocl_sim.solve.rig import (
    apparent_mass_linear,
    apparent_mass_simulated,
    fundamental_harmonic,
    settle_periods,
)
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.standards.pantograph_validation import pantograph_validation

RULES = pantograph_validation()


def _load(name: str) -> PantographSpec:
    text = (COMPONENTS / "pantographs" / f"{name}.yaml").read_text()
    return PantographSpec.model_validate(yaml.safe_load(text))


def _one(mass_kg, stiffness_N_m, damping_Ns_m, **extra) -> PantographSpec:
    stage = dict(mass_kg=mass_kg, stiffness_N_m=stiffness_N_m, damping_Ns_m=damping_Ns_m)
    return PantographSpec(name="one", stages=[{**stage, **extra}])


def _warped_Hz(f_Hz, steps_per_period):
    """Newmark's average acceleration = bilinear map: its periodic response at ω is the
    continuous one at ω_eff = (2/Δt) tan(ωΔt/2), Δt = 1/(N f)."""
    f = np.asarray(f_Hz, dtype=float)
    return steps_per_period * f * np.tan(np.pi / steps_per_period) / np.pi


def test_single_mass_closed_form_by_hand():
    # m ẍ + c ẋ + k x = F e^{iωt}: X = F/(k − ω²m + iωc), m_app = F/(−ω²X) = m − k/ω² − ic/ω
    m, k, c = 7.5, 7000.0, 45.0
    spec = _one(m, k, c)
    f = np.array([0.5, 3.0, 4.86, 20.0])
    w = 2 * np.pi * f
    got = apparent_mass_linear(*pantograph_matrices(spec), f)
    np.testing.assert_allclose(got, m - k / w**2 - 1j * c / w, rtol=1e-12)


def test_chain_closed_form_by_series_impedances():
    """Independent: the dynamic stiffness seen at the head, built from the roof upwards."""
    spec = _load("annexA_ac")
    f = RULES.frequencies_Hz()
    got = apparent_mass_linear(*pantograph_matrices(spec), f)
    for fi, g in zip(f, got, strict=True):
        w = 2 * np.pi * fi
        below = None  # dynamic stiffness of the stages below the current connection
        for st in reversed(spec.stages):
            link = st.stiffness_N_m + 1j * w * st.damping_Ns_m
            seen = link if below is None else 1.0 / (1.0 / link + 1.0 / below)
            below = -(w**2) * st.mass_kg + seen
        assert g == pytest.approx(below / (-(w**2)), rel=1e-10)


def test_fundamental_harmonic_of_a_sampled_cosine_and_sine():
    t = np.arange(400) / 400 * 2.0  # 4 whole periods of 2 Hz
    x = 0.3 + 2.0 * np.cos(4 * np.pi * t) - 5.0 * np.sin(4 * np.pi * t)
    assert fundamental_harmonic(t, x, 2.0) == pytest.approx(2.0 + 5.0j, abs=1e-12)


def test_linear_chain_simulated_equals_closed_form_at_warped_frequency():
    """With Newmark's rule the periodic response is exact at ω_eff; what remains is the
    transient left after settling: 2n modes (n = 3 stages), each ≤ tol of the head
    acceleration at the start of the window (settle_periods), and the fundamental of a signal
    bounded by b is at most 2b (whole periods), so |m_sim/m(ω_eff) − 1| ≤ 4n·tol (+ round-off)."""
    spec = _load("annexA_ac")
    M, C, K = pantograph_matrices(spec)
    f = np.array([0.5, 5.5, 11.0, 20.0])  # low, near both upper resonances, high
    N, tol = 200, 1e-8
    got = apparent_mass_simulated(spec, f, 143.0, 21.45, steps_per_period=N, settle_tolerance=tol)
    exact = apparent_mass_linear(M, C, K, _warped_Hz(f, N))
    np.testing.assert_allclose(got, exact, rtol=4 * 3 * tol + 1e-9)


def test_linear_chain_simulated_within_the_warp_at_the_6_3_frequencies():
    """Against the closed form at ω itself the error is the frequency warp of the scheme,
    ω_eff/ω − 1 ≈ (π/N)²/3 = 8.2e-5 for N = 200, times the curve's log-slope; for the AC
    pantograph over 0.5-20 Hz that is below 1e-3 (the default's accuracy claim)."""
    spec = _load("annexA_ac")
    M, C, K = pantograph_matrices(spec)
    f = RULES.frequencies_Hz()
    F_m = 143.0
    got = apparent_mass_simulated(spec, f, F_m, RULES.amplitude_N(F_m))
    closed = apparent_mass_linear(M, C, K, f)
    warp = np.abs(apparent_mass_linear(M, C, K, _warped_Hz(f, 200)) - closed)
    assert np.all(np.abs(got - closed) <= warp + 4 * 3 * 1e-6 * np.abs(closed))
    assert np.max(np.abs(got / closed - 1.0)) < 1e-3
    assert (math.pi / 200) ** 2 / 3 == pytest.approx(8.2e-5, rel=0.01)


def test_free_mass_with_coulomb_friction_matches_the_exact_steady_state():
    """m ẍ = A cos ωt − F_f sign(ẋ), continuous sliding (ε = F_f/A < 2/π): sign(ẋ) is a
    square wave switching at ωt = φ (mod π) with sin φ = −(π/2)ε, whose fundamental is
    (4/π) sin(ωt − φ); hence m_app = m/(1 − 2ε² + i(4ε/π)·cos φ). Numerical error: each of the
    two switches per period falls within a step, so the friction's fundamental is off by at
    most (2/N)·2·2·2 F_f = 16 F_f/N, i.e. |Δm/m| ≲ 16ε/N (no ω-dependence: no warp)."""
    m, A, eps, N = 10.0, 20.0, 0.1, 200
    spec = _one(m, 0.0, 0.0, friction_N=eps * A)
    phi = -math.asin(math.pi * eps / 2)
    exact = m / (1 - 2 * eps**2 + 1j * (4 * eps / math.pi) * math.cos(phi))
    # The mean drift of the start decays like exp(−(2/π)ε ω t): e^{−4ε} = e^{−0.4} per period,
    # e^{−24} after 60 periods (the chain has no linear damping to settle by).
    got = apparent_mass_simulated(spec, 5.0, 100.0, A, periods_settle=60, steps_per_period=N)
    assert abs(got / exact - 1) <= 16 * eps / N
    assert abs(exact / m - 1) > 0.1  # the friction shows, far above the numerical error


def test_friction_share_vanishes_as_the_amplitude_grows():
    """ocr_p2 (friction 4 N and 3 N, a bump stop). In steady state the fundamental of the
    response solves the linear equations with the friction forces' fundamentals f̂_j as extra
    loads, |f̂_j| ≤ 2 F_j (a force bounded by F_j, whole periods), so
    â − â_lin = −ω² Σ_j (Hb_j)_0 f̂_j and |m_sim/m_lin − 1| ≤ β/(1 − β) with
    β = Σ_j 2F_j |(Hb_j)_0| / (A |H_00|) ∝ 1/A (H at the warped ω). The bump stop must stay
    open: the head suspension's travel stays well inside its 53 mm gap at these amplitudes."""
    spec = _load("ocr_p2")
    M, C, K = pantograph_matrices(spec)
    f, N = 12.0, 100
    w = 2 * np.pi * _warped_Hz(f, N)
    H = np.linalg.inv(K - w**2 * M + 1j * w * C)
    b = [np.array([1.0, -1.0]), np.array([0.0, 1.0])]  # head suspension, frame to roof
    F_f = [st.friction_N for st in spec.stages]
    m_lin = apparent_mass_linear(M, C, K, w / (2 * np.pi))
    errors = []
    for A in (30.0, 100.0, 300.0):
        rel = H[0] - H[1]  # head suspension travel per load
        travel = abs(rel[0]) * A + sum(
            2 * Fj * abs(rel @ bj) for Fj, bj in zip(F_f, b, strict=True)
        )
        assert travel < 0.5 * spec.stages[0].bump_stop.gap_m
        beta = sum(2 * Fj * abs(H[0] @ bj) for Fj, bj in zip(F_f, b, strict=True))
        beta /= A * abs(H[0, 0])
        got = apparent_mass_simulated(spec, f, 143.0, A, steps_per_period=N, settle_tolerance=1e-4)
        err = abs(got / m_lin - 1)
        # slack: the transient tolerance and the steady-state window tolerance (1e-3)
        assert err <= beta / (1 - beta) + 4 * 2 * 1e-4 + 1e-3
        errors.append(err)
    assert errors[0] > 0.01  # friction F_f/A ≈ 0.2 shows far above the numerical error
    assert errors[0] > errors[1] > errors[2]
    assert beta / (1 - beta) < 0.05  # and the bound itself shrinks like 1/A


def test_bump_stop_gives_the_quasi_static_harmonic_mean_stiffness():
    """A mass on k with a stop of stiffness k_b touching at rest (gap → 0), far below
    resonance: x = F/k while pulled up, F/(k + k_b) while pressed down, so the fundamental
    compliance is the mean (1/k + 1/(k + k_b))/2 and m_app ≈ m − k_h/ω² − ic/ω with
    k_h = 2/(1/k + 1/(k + k_b)). Neglected: inertia and damping against the spring
    (mω²/k + cω/k, first order) and the gap (g k/A)."""
    m, k, c, kb, gap, A, f = 1.0, 1e4, 10.0, 1e4, 1e-7, 20.0, 0.5
    spec = _one(m, k, c, bump_stop=dict(gap_m=gap, stiffness_N_m=kb, direction="down"))
    w = 2 * np.pi * f
    k_h = 2 / (1 / k + 1 / (k + kb))
    expected = m - k_h / w**2 - 1j * c / w
    got = apparent_mass_simulated(spec, f, 100.0, A)
    assert abs(got / expected - 1) <= 3 * (m * w**2 / k + c * w / k) + 2 * gap * k / A
    linear = apparent_mass_linear(*pantograph_matrices(spec), f)
    assert abs(linear / expected - 1) > 0.2  # the stop acts


def test_settle_periods_grow_with_frequency_and_refuse_an_undamped_chain():
    M, C, K = pantograph_matrices(_load("annexA_ac"))
    # slowest decay of annexA_ac: 2.24 /s, so ln(1/tol)/σ ≈ 6 s: more periods at 20 Hz
    assert settle_periods(M, C, K, 20.0, 200) > 10 * settle_periods(M, C, K, 0.5, 200)
    with pytest.raises(ValueError, match="periods_settle"):
        settle_periods(*pantograph_matrices(_one(10.0, 0.0, 0.0, friction_N=1.0)), 5.0, 200)
    with pytest.raises(ValueError, match="periods_settle"):
        settle_periods(*pantograph_matrices(_one(10.0, 100.0, 0.0)), 5.0, 200)


def test_rejects_bad_inputs():
    spec = _load("annexA_ac")
    with pytest.raises(ValueError):
        apparent_mass_linear(*pantograph_matrices(spec), [0.0, 1.0])
    with pytest.raises(ValueError):
        apparent_mass_simulated(spec, 1.0, 143.0, 0.0)
    with pytest.raises(ValueError):
        apparent_mass_simulated(spec, 1.0, 143.0, 20.0, steps_per_period=4)
