"""Assembly: DOFs, components, matrices, gravity."""

from dataclasses import replace

import numpy as np
import pytest
import scipy.sparse as sp

from ocl_sim.model.assemble import build_model
from ocl_sim.model.components import (
    CatenaryProperties,
    DropperProperties,
    MessengerSupportProperties,
    SteadyArmProperties,
    WireProperties,
    round_wire_EI_Nm2,
)
from ocl_sim.model.geometry import DropperRow, uniform_tension_length
from ocl_sim.model.model import GRAVITY_M_S2

ROWS = [
    DropperRow(x_m=5.0, presag_m=0.0, upper="stitch"),
    DropperRow(x_m=20.0, presag_m=0.01),
    DropperRow(x_m=35.0, presag_m=0.0, upper="stitch"),
]


def _layout(n_spans=4, droppers=ROWS, stitch_length_m=18.0):
    """A tension length of 40 m spans, stitched (18 m) unless ``stitch_length_m`` is 0."""
    return uniform_tension_length(
        name="TL",
        span_length_m=40.0,
        n_spans=n_spans,
        contact_wire_height_m=0.0,
        encumbrance_m=1.6,
        droppers=droppers,
        stitch_length_m=stitch_length_m,
    )


@pytest.fixture
def cat():
    """Every component the assembly knows: stitch wires and their clamps, clamp masses at both
    dropper ends and on the stitch, a steady-arm clamp, sprung messenger supports."""
    return CatenaryProperties(
        contact=WireProperties(27000.0, 1.07, 140.0),
        messenger=WireProperties(21000.0, 1.06, 70.0),
        dropper=DropperProperties(1.0e5, 0.0, 0.089, 0.155, 0.14, 0.155),
        steady_arm=SteadyArmProperties(1.15, 0.78, 0.46),
        messenger_support=MessengerSupportProperties("spring_damper", 5e5, 1e3),
        stitch=WireProperties(3500.0, 0.31, 10.0),
        stitch_clamp_mass_kg=0.38,
    )


@pytest.fixture
def model(cat):
    return build_model([_layout()], cat, max_element_length_m=0.5)


def test_round_wire_bending_stiffness():
    d = np.sqrt(4 * 150e-6 / np.pi)
    assert round_wire_EI_Nm2(100.0, 150.0) == pytest.approx(100e9 * np.pi * d**4 / 64)


def test_wires_and_dofs(model):
    roles = [w.role for w in model.wires]
    assert roles == ["contact", "messenger"] + ["stitch"] * 5
    own = np.concatenate([np.concatenate([w.dof_w, w.dof_theta]) for w in model.wires])
    assert np.unique(own).size == model.n_dof  # every DOF used; the ties are shared
    mw = model.wires[1]
    for st in model.wires[2:]:
        ends = np.searchsorted(mw.x_m, st.x_m[[0, -1]])
        np.testing.assert_array_equal(st.dof_w[[0, -1]], mw.dof_w[ends])
    # first and last stitch wires are halves inside the tension length
    assert model.wires[2].x_m[[0, -1]].tolist() == [0.0, 9.0]
    assert model.wires[-1].x_m[[0, -1]].tolist() == [151.0, 160.0]


def test_components(model):
    d = model.droppers
    assert d.count == 12
    stitch = np.array([model.wires[i].role == "stitch" for i in d.upper_wire])
    np.testing.assert_array_equal(stitch, [True, False, True] * 4)
    np.testing.assert_allclose(d.clamp_upper_kg, 0.155)
    sa = model.steady_arms
    assert sa.x_m.tolist() == [40.0, 80.0, 120.0]
    np.testing.assert_allclose(sa.effective_mass_kg, 1.15 * 0.78 / 3 + 0.46)
    ms = model.messenger_supports
    assert ms.is_spring.all() and ms.x_m.tolist() == [40.0, 80.0, 120.0]
    assert model.anchors.dof.size == 4
    assert set(model.fixed_dofs) == set(model.anchors.dof)  # sprung supports are free
    assert model.stitch_clamps.dof.size == 10


def test_messenger_tension_between_stitch_clamps(model, cat):
    mw = model.wires[1]
    mid = 0.5 * (mw.x_m[:-1] + mw.x_m[1:])
    inside = np.zeros(mid.size, bool)
    for s in (0.0, 40.0, 80.0, 120.0, 160.0):
        inside |= np.abs(mid - s) < 9.0
    np.testing.assert_allclose(mw.element_tension_N[inside], 21000.0 - 3500.0)
    np.testing.assert_allclose(mw.element_tension_N[~inside], 21000.0)
    tl = _layout()
    off = build_model([tl], cat, max_element_length_m=0.5, stitch_tension_from_messenger=False)
    np.testing.assert_allclose(off.wires[1].element_tension_N, 21000.0)


def test_matrices(model):
    for A in (model.K, model.M, model.K_wires):
        assert abs(A - A.T).max() < 1e-9 * abs(A).max()
    w = np.zeros(model.n_dof)
    for wire in model.wires:
        w[wire.dof_w] = 1.0
    # rigid vertical translation: no wire strain, only the support springs react
    np.testing.assert_allclose(model.K_wires @ w, 0.0, atol=1e-6)
    np.testing.assert_allclose(model.K_droppers @ w, 0.0, atol=1e-6)
    assert w @ model.K_supports @ w == pytest.approx(3 * 5e5)
    wires = sum(x.mass_per_length_kg_m * (x.x_m[-1] - x.x_m[0]) for x in model.wires)
    d = model.droppers
    lumped = (
        (d.clamp_upper_kg + d.clamp_lower_kg).sum()
        + (d.mass_per_length_kg_m * model.dropper_mass_length_m).sum()
        + model.steady_arms.effective_mass_kg.sum()
        + model.stitch_clamps.mass_kg.sum()
    )
    assert w @ model.M @ w == pytest.approx(wires + lumped, rel=1e-12)
    static = (
        lumped - model.steady_arms.effective_mass_kg.sum() + model.steady_arms.static_mass_kg.sum()
    )
    assert -(w @ model.f_gravity_N) == pytest.approx(GRAVITY_M_S2 * (wires + static), rel=1e-12)


def test_lumped_mass_option(cat):
    tl = _layout(n_spans=3, droppers=ROWS[1:2], stitch_length_m=0.0)
    m = build_model(
        [tl], replace(cat, stitch=None), max_element_length_m=0.5, mass_lumping="lumped"
    )
    assert (m.M - sp.diags(m.M.diagonal())).count_nonzero() == 0
    with pytest.raises(ValueError):
        build_model([tl], cat, mass_lumping="diagonal")


def test_dropper_stiffness_from_EA_follows_the_length(cat):
    tl = _layout(n_spans=3, droppers=ROWS[1:2], stitch_length_m=0.0)
    ea_cat = replace(
        cat,
        stitch=None,
        dropper=replace(cat.dropper, stiffness_tension_N_m=None, axial_stiffness_N=1.0e6),
    )
    m = build_model([tl], ea_cat, max_element_length_m=0.5)
    np.testing.assert_allclose(m.droppers.stiffness_tension_N_m, 1.0e6 / m.dropper_mass_length_m)
    m2 = m.with_dropper_lengths(np.full(m.droppers.count, 0.8))
    np.testing.assert_allclose(m2.droppers.stiffness_tension_N_m, 1.25e6)
    np.testing.assert_allclose(m2.K_droppers.diagonal()[m2.droppers.lower_dof], 1.25e6)
