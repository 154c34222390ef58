"""Seeded geometric defects (catenary.defects, issue 18 item 2): drawing, applying, equilibrium.

Source: 003_3637278f5abeeea4.txt section 4.4, Table 4.6 (contact-wire height ±15 mm open
route, ±10 mm bridge areas; stagger ±30 mm; uniform draws).
"""

import math

import numpy as np
import pytest
from builders import SCENARIOS, short_scenario_text

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model
from ocl_sim.model.defects import QUANTITIES, standard_draws
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.spec.defects import NORMAL_TOLERANCE_SIGMAS, DefectsSpec, DefectZoneSpec

#: Two heights the form finding prescribes agree to float rounding of a few-metre height.
EXACT_M = 1e-9


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    """The 10-span Annex A AC simple line (stagger ±0.20 m, design heights)."""
    path = tmp_path_factory.mktemp("defects") / "short.yaml"
    path.write_text(short_scenario_text(static=False), encoding="utf-8")
    return load_scenario(path).scenario


def _with(sc, **defects):
    spec = DefectsSpec(**defects)
    return sc.model_copy(update={"catenary": sc.catenary.model_copy(update={"defects": spec})})


HEIGHTS = dict(cw_height_supports_mm=15.0, cw_height_droppers_mm=2.0, cw_stagger_mm=30.0)


def test_no_defects_by_default(short):
    assert short.catenary.defects is None
    assert compile_model(short).defects is None


def test_same_seed_same_line_bit_for_bit(short):
    a, b = (
        compile_model(_with(short, seed=7, **HEIGHTS)),
        compile_model(_with(short, seed=7, **HEIGHTS)),
    )
    assert a.defects.rows == b.defects.rows
    for get in (
        lambda m: m.supports.cw_height_m,
        lambda m: m.droppers.design_cw_height_m,
        lambda m: m.steady_arms.registration_force_N,
        lambda m: m.K_supports.diagonal(),
    ):
        np.testing.assert_array_equal(get(a), get(b))


def test_other_seed_other_line(short):
    a, b = (
        compile_model(_with(short, seed=7, **HEIGHTS)),
        compile_model(_with(short, seed=8, **HEIGHTS)),
    )
    assert not np.array_equal(a.supports.cw_height_m, b.supports.cw_height_m)
    assert not np.array_equal(a.droppers.design_cw_height_m, b.droppers.design_cw_height_m)


def test_deviations_applied_and_within_tolerance(short):
    nominal = compile_model(short)
    m = compile_model(_with(short, seed=3, **HEIGHTS))
    d = m.defects
    n_sup, n_drp = nominal.supports.cw_height_m.size, nominal.droppers.count
    dh = d.deviations_mm("cw_height", "support")
    ds = d.deviations_mm("cw_stagger", "support")
    dd = d.deviations_mm("cw_height", "dropper")
    assert (dh.size, ds.size, dd.size) == (n_sup, n_sup, n_drp)
    assert np.all(np.abs(dh) <= 15.0) and np.all(np.abs(ds) <= 30.0) and np.all(np.abs(dd) <= 2.0)
    np.testing.assert_allclose(
        m.supports.cw_height_m, nominal.supports.cw_height_m + dh / 1000.0, rtol=0, atol=1e-12
    )
    # each dropper: the chord's change from its span's supports plus its own deviation
    x = m.droppers.x_m
    expected = np.interp(x, m.supports.x_m, dh) + dd
    np.testing.assert_allclose(d.dropper_cw_height_change_mm, expected, rtol=0, atol=1e-9)
    np.testing.assert_allclose(
        m.droppers.design_cw_height_m,
        nominal.droppers.design_cw_height_m + expected / 1000.0,
        rtol=0,
        atol=1e-12,
    )
    # the stagger changes the zigzag angle, hence the steady arms' registration force
    assert not np.allclose(
        m.steady_arms.registration_force_N, nominal.steady_arms.registration_force_N
    )
    assert all(r.applied for r in d.rows)


def test_one_quantity_leaves_the_others_unchanged(short):
    a = compile_model(_with(short, seed=5, cw_height_supports_mm=15.0)).defects
    b = compile_model(_with(short, seed=5, cw_height_supports_mm=15.0, cw_stagger_mm=30.0)).defects
    np.testing.assert_array_equal(
        a.deviations_mm("cw_height", "support"), b.deviations_mm("cw_height", "support")
    )


def test_zone_tolerance(short):
    zone = DefectZoneSpec(from_m=100.0, to_m=300.0, cw_height_supports_mm=10.0, label="bridge")
    line = compile_model(_with(short, seed=11, cw_height_supports_mm=15.0)).defects
    m = compile_model(_with(short, seed=11, cw_height_supports_mm=15.0, zones=[zone])).defects
    for r, r0 in zip(m.rows, line.rows, strict=True):
        inside = 100.0 <= r.x_m <= 300.0
        assert r.tolerance_mm == (10.0 if inside else 15.0)
        assert abs(r.deviation_mm) <= r.tolerance_mm
        # the same standard value scaled by the zone's tolerance: elsewhere nothing moves
        assert r.deviation_mm == pytest.approx(r0.deviation_mm * r.tolerance_mm / 15.0, rel=1e-14)


@pytest.mark.parametrize("distribution", ["uniform", "normal"])
def test_distribution_statistics(distribution):
    """Mean and variance of the standard draws within 4 standard errors for the sample size."""
    n = 20_000
    z = standard_draws(12345, 0, n, distribution)
    if distribution == "uniform":  # U[-1, 1): σ² = 1/3, μ4 = 1/5
        var, mu4 = 1.0 / 3.0, 1.0 / 5.0
        assert z.min() >= -1.0 and z.max() < 1.0
    else:  # N(0, 1/k²): μ4 = 3σ⁴
        var = 1.0 / NORMAL_TOLERANCE_SIGMAS**2
        mu4 = 3.0 * var**2
    assert abs(z.mean()) <= 4.0 * math.sqrt(var / n)
    assert abs(z.var() - var) <= 4.0 * math.sqrt((mu4 - var**2) / n)


def test_draw_order_is_documented():
    """Stream q is default_rng([seed, q]): the documented order, reproducible independently."""
    assert [q[0] for q in QUANTITIES] == ["cw_height", "cw_stagger", "cw_height", "dropper_length"]
    expected = np.random.default_rng([42, 1]).uniform(-1.0, 1.0, 5)
    np.testing.assert_array_equal(standard_draws(42, 1, 5, "uniform"), expected)


def test_static_equilibrium_has_the_defective_design_heights(short):
    """design_heights: the form finding holds the contact wire at nominal + deviation at every
    dropper and steady arm, and cuts the droppers to it (their lengths change)."""
    nominal = solve_equilibrium(compile_model(short))
    eq = solve_equilibrium(compile_model(_with(short, seed=9, **HEIGHTS)))
    m, d = eq.model, eq.model.defects
    target = nominal.model.droppers.design_cw_height_m + d.dropper_cw_height_change_mm / 1000.0
    np.testing.assert_allclose(eq.w_m[m.droppers.lower_dof], target, rtol=0, atol=EXACT_M)
    sa = m.steady_arms
    dh = d.deviations_mm("cw_height", "support")
    expected = nominal.model.supports.cw_height_m + dh / 1000.0
    np.testing.assert_allclose(eq.w_m[sa.dof], expected[sa.support], rtol=0, atol=EXACT_M)
    assert np.max(np.abs(eq.dropper_length_m - nominal.dropper_length_m)) > 1e-3


def test_dropper_lengths_form_finding_gets_length_defects():
    sc = load_scenario(SCENARIOS / "annexB1.yaml").scenario
    nominal = compile_model(sc)
    m = compile_model(_with(sc, seed=2, dropper_length_mm=5.0))
    dl = m.defects.deviations_mm("dropper_length", "dropper")
    assert dl.size == nominal.droppers.count and np.all(np.abs(dl) <= 5.0)
    np.testing.assert_allclose(
        m.droppers.length_m, nominal.droppers.length_m + dl / 1000.0, rtol=0, atol=1e-12
    )
    assert np.all(np.isnan(m.defects.dropper_cw_height_change_mm))


def test_infeasible_dropper_tolerance_says_which_field(short):
    """Independent ±15 mm height errors from dropper to dropper (Table 4.6's value as white
    noise) put droppers of a 20 kN contact wire in compression: the error names the field."""
    model = compile_model(_with(short, seed=1, cw_height_droppers_mm=15.0))
    with pytest.raises(RuntimeError, match="catenary.defects.cw_height_droppers_mm"):
        solve_equilibrium(model)


def test_shipped_example():
    """scenarios/examples/simple_60m_defects.yaml: Table 4.6's tolerances at the supports, ±10
    mm on the bridge (supports 17 to 19), and a form finding with every dropper taut."""
    sc = load_scenario(SCENARIOS / "examples" / "simple_60m_defects.yaml").scenario
    m = compile_model(sc)
    d = m.defects
    sup = [r for r in d.rows if r.quantity == "cw_height" and r.element == "support"]
    assert len(sup) == 26 and len(d.rows) == 26 + 26 + m.droppers.count
    assert [r.index for r in sup if r.tolerance_mm == 10.0] == [17, 18, 19]
    assert all(abs(r.deviation_mm) <= r.tolerance_mm for r in d.rows)
    assert solve_equilibrium(m).dropper_tension_N.min() > 0.0
