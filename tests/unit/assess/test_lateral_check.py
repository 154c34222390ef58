"""The lateral contact-point check of a scenario (``track``) and its section of the report."""

from pathlib import Path

import numpy as np
import pytest

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.lateral import lateral_advisories, lateral_profile
from ocl_sim.report.lateral import lateral_section
from ocl_sim.spec.track import TrackSpec

EXAMPLE = Path(__file__).parents[3] / "scenarios" / "examples" / "simple_60m_250kmh_curve.yaml"


@pytest.fixture(scope="module")
def curved():
    return load_scenario(EXAMPLE).scenario


def straight(sc, **head):
    t = TrackSpec.model_validate(
        {"elements": [{"kind": "straight", "length_m": 1500.0}], "head": head or None}
    )
    return sc.model_copy(update={"track": t})


def test_no_track_no_check(curved):
    sc = curved.model_copy(update={"track": None})
    assert lateral_profile(sc) is None and lateral_advisories(sc) == ()
    assert lateral_section(sc) is None


def test_straight_line_zigzag_passes(curved):
    # ±0.20 m on 60 m spans, 22 kN: |F| = 22000·0.8/60 = 293 N, sweep 6.7 mm/m everywhere
    sc = straight(curved, working_half_width_m=0.6)
    p = lateral_profile(sc)
    assert p.range_m == pytest.approx((-0.2, 0.2), abs=1e-12)
    f = p.tension_lengths[0].lateral_force_N[1:-1]
    assert np.allclose(np.abs(f), 22000.0 * 0.4 * 2 / 60.0, rtol=1e-12)
    assert lateral_advisories(sc) == ()


def test_working_width_exceeded_is_an_advisory(curved):
    (note,) = lateral_advisories(straight(curved, working_half_width_m=0.15))
    assert "beyond the head's working half-width" in note and "±0.15 m" in note


def test_curve_with_cant(curved):
    p = lateral_profile(curved)
    t = p.tension_lengths[0]
    # on the circular curve the head is shifted left by h·D/g; a support there at -0.2 m
    shift = 5.30 * 0.050 / 1.435
    on_curve = (t.x_m > 420.0) & (t.x_m < 1080.0)
    assert np.allclose(t.head_shift_m[on_curve], shift, rtol=1e-12)
    assert p.range_m[0] == pytest.approx(-0.2 - shift, abs=1e-12)
    # the plain ±0.20 m stagger on R = 5000 m: F = T(L/R ± 0.8/L), the smaller one below 80 N
    (note,) = lateral_advisories(curved)
    assert "radial force" in note and "80 N" in note and "-29 N" in note
    sec = lateral_section(curved)
    assert sec["plot"].lstrip().startswith("<svg") or "<svg" in sec["plot"]
    assert sec["min_force_N"] == pytest.approx(22000 * (0.8 / 60 - 60 / 5000), rel=1e-9)


def test_stagger_from_the_head_centre_has_no_cant_shift(curved):
    t = curved.track.model_copy(update={"stagger_reference": "track_plane"})
    p = lateral_profile(curved.model_copy(update={"track": t}))
    assert p.range_m[0] > -0.2 - 1e-12
