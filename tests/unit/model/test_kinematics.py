"""The train's motion (ocl_sim.model.kinematics): the ramp from standstill against its closed
form, and the constant speed exact."""

import numpy as np
import pytest

from ocl_sim.model.kinematics import SpeedProfile

V, D = 160 / 3.6, 60.0
RAMP = SpeedProfile(V, D)
T = 2.0 * D / V
EPS = np.finfo(float).eps


def test_ramp_time_and_distance_at_its_end():
    assert RAMP.ramp_time_s == T
    # s(T) = V T (5/2 − 3 + 1) = V T / 2 = D, to round-off of the polynomial
    assert RAMP.distance_m(T) == pytest.approx(D, rel=8 * EPS)
    assert RAMP.distance_m(T - 1e-12) == pytest.approx(D, rel=1e-12)
    assert RAMP.distance_m(0.0) == 0.0


def test_speed_is_continuous_and_reaches_v():
    assert RAMP.velocity_m_s(0.0) == 0.0
    assert RAMP.velocity_m_s(T) == V  # exactly V from the end of the ramp on
    # just before the end, V·P(1 − δ) = V (1 − 10 δ³ + O(δ⁴)): continuous with a flat join
    delta = 1e-4
    assert V - RAMP.velocity_m_s(T * (1 - delta)) == pytest.approx(10 * V * delta**3, rel=1e-3)
    v = RAMP.velocity_m_s(np.linspace(0.0, 2 * T, 4001))
    assert np.all(np.diff(v) >= 0.0) and v.min() == 0.0 and v.max() == V


def test_acceleration_and_jerk_are_zero_at_both_ends():
    for t in (0.0, T):
        assert RAMP.acceleration_m_s2(t) == 0.0
        assert RAMP.jerk_m_s3(t) == 0.0
    assert RAMP.acceleration_m_s2(-1.0) == 0.0 and RAMP.acceleration_m_s2(3 * T) == 0.0
    # the peak, at τ = 1/2: (V/T)·30/16
    assert RAMP.acceleration_m_s2(T / 2) == pytest.approx(1.875 * V / T, rel=1e-15)


def test_derivatives_are_consistent():
    """Central differences of s and v give v and a, within their truncation error h²/6·max|s‴|
    (resp. h²/6·max|v‴|) plus the round-off of the difference, eps·|s|/h."""
    t = np.linspace(0.01 * T, 0.99 * T, 97)
    h = 1e-4 * T
    jerk_max = 60.0 / (6.0 * np.sqrt(3.0)) * V / T**2  # max |τ(1−τ)(1−2τ)| = 1/(6√3)
    snap_max = 60.0 * V / T**3  # |v‴| = (V/T³)·60|1 − 6τ + 6τ²| ≤ 60 V/T³
    ds = (RAMP.distance_m(t + h) - RAMP.distance_m(t - h)) / (2 * h)
    assert np.abs(ds - RAMP.velocity_m_s(t)).max() <= h**2 / 6 * jerk_max + 4 * EPS * D / h
    dv = (RAMP.velocity_m_s(t + h) - RAMP.velocity_m_s(t - h)) / (2 * h)
    assert np.abs(dv - RAMP.acceleration_m_s2(t)).max() <= h**2 / 6 * snap_max + 4 * EPS * V / h
    da = (RAMP.acceleration_m_s2(t + h) - RAMP.acceleration_m_s2(t - h)) / (2 * h)
    a_scale = V / T
    assert np.abs(da - RAMP.jerk_m_s3(t)).max() <= h**2 / 6 * 360 * V / T**4 + 8 * EPS * a_scale / h


def test_constant_part_is_exact():
    t = np.array([T, 1.5 * T, 10.0])
    assert np.array_equal(RAMP.distance_m(t), D + V * (t - T))
    assert np.array_equal(RAMP.velocity_m_s(t), np.full(3, V))
    # it lags a train at constant speed by D, and passes s ≥ D at (s + D)/V
    s = np.array([D, 100.0, 500.0])
    assert np.allclose(RAMP.distance_m(RAMP.time_at_distance_s(s)), s, rtol=4 * EPS)
    with pytest.raises(ValueError, match="within the speed ramp"):
        RAMP.time_at_distance_s([0.5 * D])


def test_constant_speed_is_v_t():
    prof = SpeedProfile(V)
    t = np.linspace(0.0, 3.0, 7)
    assert prof.ramp_time_s == 0.0
    assert np.array_equal(prof.distance_m(t), V * t)
    assert np.array_equal(prof.velocity_m_s(t), np.full(7, V))
    assert not prof.acceleration_m_s2(t).any() and not prof.jerk_m_s3(t).any()
    assert np.array_equal(prof.time_at_distance_s([10.0, 20.0]), np.array([10.0, 20.0]) / V)


def test_invalid_profiles_are_refused():
    with pytest.raises(ValueError):
        SpeedProfile(0.0)
    with pytest.raises(ValueError):
        SpeedProfile(V, -1.0)
