"""The contact wire across the track: stagger, versine, cant shift, clothoid, eqs. (4.1)–(4.2).

Analytic cases, and the rows of source 003 Table 4.2 (its sweep and lateral force from eqs.
(4.1)–(4.2), printed to two decimals: the tolerance is that rounding).
"""

import math

import numpy as np
import pytest

from ocl_sim.model.lateral import (
    head_shift_m,
    lateral_forces_N,
    low_sweep_pct,
    sweep_mm_m,
    track_alignment,
    wire_offset_m,
)
from ocl_sim.spec.track import TrackSpec

#: Rounding of values built from sums of float64 terms of order 1 [m].
EPS = 1e-12


def track(*elements: dict, **kw) -> TrackSpec:
    return TrackSpec.model_validate({"elements": list(elements), **kw})


def circle(radius_m: float, length_m: float = 5000.0, direction: str = "left", cant_mm=0.0):
    return track(
        {
            "kind": "circular",
            "length_m": length_m,
            "radius_m": radius_m,
            "direction": direction,
            "cant_mm": cant_mm,
        }
    )


def supports(span_m: float, n: int, b1: float, b2: float):
    x = np.arange(n + 1) * span_m
    b = np.where(np.arange(n + 1) % 2 == 0, b1, b2)
    return x, b


def test_straight_alternating_stagger_is_a_zigzag_of_range_0_6():
    al = track_alignment(track({"kind": "straight", "length_m": 1000.0}))
    x, b = supports(50.0, 10, 0.3, -0.3)
    s = np.linspace(0.0, 500.0, 10_001)
    e = wire_offset_m(al, x, b, s)
    assert e.max() - e.min() == pytest.approx(0.6, abs=EPS)
    # straight between the supports: linear, zero at every mid-span
    assert np.allclose(wire_offset_m(al, x, b, x[:-1] + 25.0), 0.0, atol=EPS)
    assert np.allclose(wire_offset_m(al, x, b, x), b, atol=EPS)
    assert np.allclose(sweep_mm_m(al, x, b, s[:-1]) ** 2, (1000 * 0.6 / 50.0) ** 2)


def test_no_track_is_straight():
    x, b = supports(50.0, 4, 0.3, -0.3)
    e = wire_offset_m(track_alignment(None), x, b, [12.5, 25.0])
    assert np.allclose(e, [0.15, 0.0], atol=EPS)


@pytest.mark.parametrize(("radius_m", "direction"), [(2400.0, "left"), (800.0, "right")])
def test_circular_curve_zero_stagger_gives_the_versine(radius_m, direction):
    al = track_alignment(circle(radius_m, direction=direction))
    span = 63.0
    x, b = supports(span, 20, 0.0, 0.0)
    sign = 1.0 if direction == "left" else -1.0
    mid = wire_offset_m(al, x, b, x[3:-3] + span / 2)
    # the chord lies on the inside of the curve by L²/(8R) (linearised plan geometry)
    assert np.allclose(mid, sign * span**2 / (8 * radius_m), rtol=1e-9)
    # the exact sagitta R(1 − cos(L/2R)) differs by about L⁴/(384 R³): the linearisation error
    exact = radius_m * (1 - math.cos(span / (2 * radius_m)))
    assert abs(abs(mid[0]) - exact) < 1.01 * span**4 / (384 * radius_m**3)


def test_cant_shifts_the_head_by_h_c_over_g_towards_the_inside():
    h, cant_mm, g = 5.3, 150.0, 1.435
    for direction, sign in (("left", 1.0), ("right", -1.0)):
        al = track_alignment(circle(2400.0, direction=direction, cant_mm=cant_mm))
        shift = head_shift_m(al, h, [100.0, 2000.0])
        assert np.allclose(shift, sign * h * (cant_mm / 1000.0) / g, rtol=1e-14)
    al = track_alignment(circle(2400.0, cant_mm=cant_mm).model_copy(update={"gauge_m": 1.5}))
    assert head_shift_m(al, h, 100.0) == pytest.approx(h * 0.15 / 1.5, rel=1e-14)


def test_clothoid_curvature_and_cant_are_linear_and_its_offset_a_cubic():
    ell, radius_m, cant_m = 200.0, 1200.0, 0.12
    t = track(
        {"kind": "straight", "length_m": 100.0},
        {"kind": "transition", "length_m": ell},
        {
            "kind": "circular",
            "length_m": 300.0,
            "radius_m": radius_m,
            "direction": "left",
            "cant_mm": 1000 * cant_m,
        },
        {"kind": "transition", "length_m": ell},
        start_x_m=-50.0,
    )
    al = track_alignment(t)
    u = np.linspace(0.0, ell, 9)
    s = 50.0 + u  # the first transition starts at -50 + 100
    assert np.allclose(al.curvature(s), u / (ell * radius_m), rtol=1e-12, atol=1e-18)
    assert np.allclose(al.cant(s), cant_m * u / ell, rtol=1e-12, atol=1e-18)
    # clothoid: heading u²/(2ℓR), offset from the straight's line u³/(6ℓR)
    assert np.allclose(al.heading_rad(s), u**2 / (2 * ell * radius_m), rtol=1e-12, atol=1e-18)
    assert np.allclose(al.lateral_m(s), u**3 / (6 * ell * radius_m), rtol=1e-12, atol=1e-15)
    # the second transition runs back down to straight track; beyond it no curvature, no cant
    end = 50.0 + ell + 300.0
    assert al.curvature(end + ell / 2) == pytest.approx(1 / (2 * radius_m), rel=1e-12)
    assert al.curvature(end + ell + 10.0) == 0.0 and al.cant(end + ell + 10.0) == 0.0
    assert al.curvature(-60.0) == 0.0


# Source 003 Table 4.2: (R for the "MAX RADIUS" columns, b1 [mm], b2 [mm], F_lat,i, F_lat,i+1,
# Δb min, Δb max, %bad_s), span 63 m, tension 16500 N. Its staggers are positive towards the
# outside of the curve: for a left-hand curve ours (positive left) are their negatives.
TABLE_4_2 = [
    (math.inf, 230, -230, 240.95, -240.95, 7.30, 7.30, 0.00),
    (15000.0, 240, -230, 315.49, -176.89, 5.36, 9.56, 0.00),
    (6000.0, 320, -230, 461.35, -114.85, 3.48, 13.98, 0.00),
    (5000.0, 320, 160, 291.71, 124.09, 0.00, 8.84, 23.81),
    (2500.0, 320, 280, 436.75, 394.85, 0.00, 13.23, 11.90),
    (2250.0, 320, 320, 462.00, 462.00, 0.00, 14.00, 10.71),
]


@pytest.mark.parametrize("row", TABLE_4_2)
def test_source_table_4_2_sweep_and_lateral_forces(row):
    radius_m, b1, b2, f1, f2, dmin, dmax, bad = row
    span, tension = 63.0, 16500.0
    al = track_alignment(
        track({"kind": "straight", "length_m": 5000.0})
        if math.isinf(radius_m)
        else circle(radius_m)
    )
    x, b = supports(span, 12, -b1 / 1000.0, -b2 / 1000.0)
    f = lateral_forces_N(al, x, b, tension)
    assert f[4] == pytest.approx(f1, abs=0.005 + 1e-9) and f[5] == pytest.approx(
        f2, abs=0.005 + 1e-9
    )
    s = np.linspace(x[4], x[5], 6301)[:-1]
    d = np.abs(sweep_mm_m(al, x, b, s))
    # |Δb| is 0 where the sweep changes sign inside the span; sampled every 0.01 m, it is missed
    # by at most one step times |dΔb/ds| = 1000/R mm/m per m
    assert d.min() == pytest.approx(dmin, abs=0.005 + 0.01 * 1000.0 / radius_m)
    assert d.max() == pytest.approx(dmax, abs=0.005)
    n = 252  # 0.25 m parts of the 63 m span: the share is exact to 1/n per crossing (two)
    pct = low_sweep_pct(al, x, b, 1.5, 63.0 / n)[4]
    assert pct == pytest.approx(bad, abs=0.005 + 2 * 100.0 / n)


def test_lateral_force_is_tension_times_the_change_of_direction():
    # uneven spans, straight track: α = |Δslope| (ocl_sim.model.geometry.registration_angles_rad)
    al = track_alignment(None)
    x = np.array([0.0, 40.0, 100.0, 155.0])
    b = np.array([0.2, -0.25, 0.3, -0.1])
    f = lateral_forces_N(al, x, b, 10_000.0)
    a1 = (0.3 + 0.25) / 60.0 - (-0.25 - 0.2) / 40.0
    a2 = (-0.1 - 0.3) / 55.0 - (0.3 + 0.25) / 60.0
    assert np.isnan(f[0]) and np.isnan(f[-1])
    assert np.allclose(f[1:3], 10_000.0 * np.array([a1, a2]), rtol=1e-12)


def test_missing_stagger_gives_nan_beside_it():
    al = track_alignment(None)
    x = np.array([0.0, 50.0, 100.0, 150.0])
    b = np.array([np.nan, 0.2, -0.2, 0.2])
    e = wire_offset_m(al, x, b, [25.0, 75.0, 200.0])
    assert np.isnan(e[0]) and e[1] == pytest.approx(0.0, abs=EPS) and np.isnan(e[2])
    assert np.isnan(low_sweep_pct(al, x, b, 1.5, 0.25)[0])
