"""Modelling options for the sensitivity study (ocl_sim.model.options; docs/validation.md)."""

import numpy as np
import pytest
from builders import SCENARIOS

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import equivalent_radius_m
from ocl_sim.run.prepare import prepare


@pytest.fixture(scope="module")
def stitched():
    sc = load_scenario(SCENARIOS / "annexA_id3.yaml").scenario
    return sc, prepare(sc).equilibrium


def _with(sc, **change):
    return sc.model_copy(update={"solver": sc.solver.model_copy(update=change)})


def test_defaults_are_the_shipped_model(stitched):
    sc, eq = stitched
    sa = eq.model.steady_arms
    m_arm = 6.0 * (sa.static_mass_kg - sa.effective_mass_kg)
    # Table A.1 stitched: arm 1.15 m × 0.78 kg/m, clamp 0.46 kg → m/3 + clamp
    assert np.allclose(sa.effective_mass_kg, 1.15 * 0.78 / 3.0 + 0.46)
    assert np.allclose(m_arm, 1.15 * 0.78)


def test_inertia_options_change_mass_only(stitched):
    sc, eq = stitched
    M0, f0 = eq.model.M, eq.model.f_gravity_N
    sa = eq.model.steady_arms
    m_arm = 1.15 * 0.78
    full = prepare(_with(sc, steady_arm_inertia="full")).equilibrium
    assert np.allclose(full.w_m, eq.w_m, atol=0.0)
    assert np.array_equal(full.model.f_gravity_N, f0)
    dM = (full.model.M - M0).diagonal()
    assert np.allclose(dM[sa.dof], 2.0 / 3.0 * m_arm)
    assert abs(dM.sum() - sa.dof.size * 2.0 / 3.0 * m_arm) < 1e-9

    cons = prepare(_with(sc, dropper_mass="consistent")).equilibrium.model
    d = cons.droppers
    m_d = d.mass_per_length_kg_m * cons.dropper_mass_length_m
    one = np.ones(cons.n_dof)
    # a rigid translation has the same kinetic energy (total mass kept)
    assert abs(one @ (cons.M - M0) @ one) < 1e-9
    assert np.allclose(np.asarray(cons.M[d.upper_dof[:5], d.lower_dof[:5]]).ravel(), m_d[:5] / 6)

    bare = prepare(_with(sc, clamp_inertia=False)).equilibrium.model
    removed = one @ (M0 - bare.M) @ one
    clamps = d.clamp_upper_kg.sum() + d.clamp_lower_kg.sum() + eq.model.stitch_clamps.mass_kg.sum()
    assert removed == pytest.approx(clamps + 0.46 * sa.dof.size, rel=1e-12)


def test_droppers_always_taut(stitched):
    sc, eq = stitched
    d = prepare(_with(sc, dropper_slack=False)).equilibrium.model.droppers
    assert np.array_equal(d.stiffness_compression_N_m, d.stiffness_tension_N_m)
    assert np.all(eq.model.droppers.stiffness_compression_N_m == 0.0)


def test_equivalent_radius():
    # 150 mm² → d = 13.82 mm
    assert 2e3 * equivalent_radius_m(150.0) == pytest.approx(13.820, abs=1e-3)


def test_static_model_options_reach_the_model(stitched):
    sc, eq = stitched
    from ocl_sim.model.compile import compile_model

    base = compile_model(sc)
    free = compile_model(_with(sc, steady_arm_registration=False))
    assert np.all(free.steady_arms.stiffness_N_m == 0.0)
    assert np.all(base.steady_arms.stiffness_N_m > 0.0)
    full = compile_model(_with(sc, stitch_tension_from_messenger=False))
    mw = next(w for w in full.wires if w.role == "messenger")
    mw0 = next(w for w in base.wires if w.role == "messenger")
    # Table A.1 stitched: 21 000 N messenger, 3 500 N stitch wire
    assert np.all(mw.element_tension_N == 21000.0)
    assert np.isclose(mw0.element_tension_N.min(), 21000.0 - 3500.0)
