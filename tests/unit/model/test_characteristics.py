"""Wave characteristics against hand-computed values."""

import math

import pytest

from ocl_sim.model.characteristics import (
    doppler_factor,
    reflection_coefficient,
    wave_characteristics,
    wave_speed_m_s,
)


def test_wave_speed_is_sqrt_tension_over_mass():
    assert wave_speed_m_s(22000.0, 1.35) == pytest.approx(127.657, abs=1e-3)


def test_doppler_factor_limits():
    assert doppler_factor(100.0, 0.0) == 1.0
    assert doppler_factor(100.0, 100.0) == 0.0


def test_reflection_of_equal_impedances_is_half():
    assert reflection_coefficient(5.0, 5.0) == 0.5


def test_annexA_ac_simple_at_275():
    w = wave_characteristics((22000.0, 1.35), (16000.0, 1.08), 275.0)
    c = math.sqrt(22000 / 1.35)
    v = 275 / 3.6
    assert w.speed_ratio == pytest.approx(v / c)
    alpha = (c - v) / (c + v)
    r = math.sqrt(16000 * 1.08) / (math.sqrt(16000 * 1.08) + math.sqrt(22000 * 1.35))
    assert w.amplification == pytest.approx(r / alpha)
    assert not w.above_recommended  # 76.4 m/s < 0.7 · 127.7 m/s


def test_twin_contact_wires_add_impedance():
    one = wave_characteristics((14850.0, 1.07), (13000.0, 0.88), 200.0, contact_count=1)
    two = wave_characteristics((14850.0, 1.07), (13000.0, 0.88), 200.0, contact_count=2)
    assert two.reflection < one.reflection
    assert two.contact_wave_speed_m_s == one.contact_wave_speed_m_s
