"""Initial equilibrium: both form-finding modes, and the round trip between them."""

from dataclasses import replace

import numpy as np
import pytest
from builders import catenary, simple_line, single_span

from ocl_sim.model.assemble import build_model
from ocl_sim.model.components import MessengerSupportProperties, WireProperties
from ocl_sim.model.geometry import (
    DropperRow,
    TensionLengthLayout,
    expand_span,
    uniform_tension_length,
)
from ocl_sim.model.model import GRAVITY_M_S2
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.static import wire_height_m

XS = [5.0, 14.0, 23.0, 32.5, 42.0, 51.0, 60.0]
PRESAG = [0.0, 0.01, 0.02, 0.025, 0.02, 0.01, 0.0]
UPPER = ["stitch", "messenger", "messenger", "messenger", "messenger", "messenger", "stitch"]


def _layout(rows):
    return uniform_tension_length(
        name="TL",
        span_length_m=65.0,
        n_spans=5,
        contact_wire_height_m=5.3,
        encumbrance_m=1.6,
        droppers=rows,
        stitch_length_m=18.0,
    )


@pytest.fixture
def stitched():
    cat = catenary(EI_cw=140.0, EI_mw=60.0)
    return replace(cat, stitch=WireProperties(3500.0, 0.31, 10.0), stitch_clamp_mass_kg=0.38)


def _design(cat, h=0.5):
    rows = [
        DropperRow(x_m=x, presag_m=p, upper=u) for x, p, u in zip(XS, PRESAG, UPPER, strict=True)
    ]
    return build_model([_layout(rows)], cat, max_element_length_m=h)


def test_design_heights_are_reproduced(stitched):
    model = _design(stitched)
    eq = solve_equilibrium(model)
    d = eq.model.droppers
    np.testing.assert_allclose(eq.w_m[d.lower_dof], d.design_cw_height_m, atol=1e-12)
    sa = eq.model.steady_arms
    np.testing.assert_allclose(eq.w_m[sa.dof], 5.3, atol=1e-12)
    assert np.all(eq.dropper_tension_N > 0)
    np.testing.assert_allclose(
        eq.dropper_length_m, eq.w_m[d.upper_dof] - eq.w_m[d.lower_dof], atol=1e-15
    )


def test_vertical_force_balance(stitched):
    """Anchors, messenger supports and steady arms carry the whole weight."""
    eq = solve_equilibrium(_design(stitched))
    m = eq.model
    w_dofs = np.unique(np.concatenate([w.dof_w for w in m.wires]))
    weight = -m.f_gravity_N[w_dofs].sum()
    r = m.K_wires @ eq.w_m - m.f_gravity_N + m.dropper_matrix @ eq.dropper_tension_N
    held = np.concatenate([m.anchors.dof, m.steady_arms.dof, m.messenger_supports.dof])
    assert r[held].sum() == pytest.approx(weight, rel=1e-10)
    free = np.setdiff1d(np.arange(m.n_dof), held)
    assert np.max(np.abs(r[free])) < 1e-8 * weight


def test_total_weight_is_all_the_masses(stitched):
    model = _design(stitched)
    eq = solve_equilibrium(model)
    m = eq.model
    wires = sum(w.mass_per_length_kg_m * (w.x_m[-1] - w.x_m[0]) for w in m.wires)
    d = m.droppers
    drop = (
        d.clamp_upper_kg + d.clamp_lower_kg + d.mass_per_length_kg_m * eq.dropper_length_m
    ).sum()
    arms = m.steady_arms.static_mass_kg.sum()
    clamps = m.stitch_clamps.mass_kg.sum()
    w_dofs = np.unique(np.concatenate([w.dof_w for w in m.wires]))
    assert -m.f_gravity_N[w_dofs].sum() == pytest.approx(
        GRAVITY_M_S2 * (wires + drop + arms + clamps), rel=1e-12
    )


def test_dropper_lengths_mode_reproduces_the_design(stitched):
    """Lengths from design_heights, fed back as inputs, give back the design heights."""
    design = solve_equilibrium(_design(stitched))
    n = len(XS)
    lengths = design.dropper_length_m
    # the lengths differ a little from span to span near the anchors: one table per span
    base = _layout([DropperRow(x_m=x, upper=u) for x, u in zip(XS, UPPER, strict=True)])
    spans = []
    for i in range(len(base.spans)):
        rows = [
            DropperRow(x_m=x, upper=u, length_m=float(lengths[i * n + j]))
            for j, (x, u) in enumerate(zip(XS, UPPER, strict=True))
        ]
        spans.append(expand_span(base.supports[i], base.supports[i + 1], rows))
    layout = TensionLengthLayout(name="TL", supports=base.supports, spans=tuple(spans))
    model = build_model(
        [layout], stitched, form_finding="dropper_lengths", max_element_length_m=0.5
    )
    eq = solve_equilibrium(model)
    d = eq.model.droppers
    np.testing.assert_allclose(eq.dropper_length_m, lengths)
    np.testing.assert_allclose(
        eq.w_m[d.lower_dof], design.model.droppers.design_cw_height_m, atol=1e-9
    )
    # multipliers of stiff constraints: a height round-off of 1e-12 m becomes ~T/ℓ·1e-12 N
    np.testing.assert_allclose(eq.dropper_tension_N, design.dropper_tension_N, rtol=1e-6)
    np.testing.assert_allclose(eq.steady_arm_force_N, design.steady_arm_force_N, rtol=1e-6)
    for x in np.linspace(1.0, 320.0, 9):
        assert wire_height_m(eq.model, eq.w_m, 0, x) == pytest.approx(
            wire_height_m(design.model, design.w_m, 0, x), abs=1e-9
        )


def test_sprung_messenger_support_sits_at_its_design_height():
    support = MessengerSupportProperties("spring_damper", 5.0e5, 1.0e3)
    model = simple_line(support=support)
    eq = solve_equilibrium(model)
    ms = eq.model.messenger_supports
    np.testing.assert_allclose(eq.w_m[ms.dof], ms.height_m, atol=1e-12)
    assert np.all(eq.messenger_support_force_N > 0)
    assert np.all(ms.is_spring) and np.all(ms.stiffness_N_m == 5.0e5)


def test_dropper_mass_follows_the_computed_lengths():
    eq = solve_equilibrium(simple_line())
    np.testing.assert_allclose(eq.model.dropper_mass_length_m, eq.dropper_length_m, atol=1e-9)


def test_missing_design_heights_are_reported():
    layout = single_span(30.0, [DropperRow(x_m=10.0, length_m=1.0)])
    model = build_model([layout], catenary(), max_element_length_m=0.5)
    with pytest.raises(ValueError, match="contact-wire height"):
        solve_equilibrium(model)
