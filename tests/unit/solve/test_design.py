"""Design outputs at rest: the dropper schedule and the contact-wire rest height."""

import numpy as np
import pytest
from builders import SIMPLE_DROPPERS_X_M, catenary, simple_catenary, simple_line

from ocl_sim.model.assemble import build_model
from ocl_sim.model.geometry import DropperRow, uniform_tension_length
from ocl_sim.model.model import GRAVITY_M_S2
from ocl_sim.solve.design import contact_wire_rest_heights, dropper_schedule, rest_height
from ocl_sim.solve.equilibrium import solve_equilibrium

#: Relative round-off of forces taken from one sparse direct solve of these lines: the
#: stiffness' condition number stays below ~1e7 (tension / element length against the
#: smallest eigenvalue of a 55 m string), times double precision ~2e-16, with a margin of 10.
FORCE_RTOL = 1e-8


def test_rest_height_is_the_design_height_at_the_droppers():
    eq = solve_equilibrium(simple_line(5))
    x, h = rest_height(eq)
    assert np.all(np.diff(x) >= 0.0)
    d = eq.model.droppers
    # the droppers' lower ends are nodes; design heights are prescribed there (7.3, B.1)
    at = np.searchsorted(x, d.x_m)
    np.testing.assert_array_equal(x[at], d.x_m)
    np.testing.assert_allclose(h[at], d.design_cw_height_m, rtol=0.0, atol=1e-12)
    # the supports hold the contact wire at its support height (0 m here)
    s = eq.model.supports
    np.testing.assert_allclose(h[np.searchsorted(x, s.x_m)], s.cw_height_m, atol=1e-12)


def test_schedule_lists_every_dropper_with_its_span_and_length():
    eq = solve_equilibrium(simple_line(3))
    rows = dropper_schedule(eq)
    assert len(rows) == 3 * len(SIMPLE_DROPPERS_X_M)
    assert [r["span"] for r in rows] == [s for s in (1, 2, 3) for _ in SIMPLE_DROPPERS_X_M]
    assert [r["index"] for r in rows[:9]] == list(range(1, 10))
    np.testing.assert_allclose([r["x_m"] for r in rows[9:18]], np.add(SIMPLE_DROPPERS_X_M, 55.0))
    d = eq.model.droppers
    lengths = eq.w_m[d.upper_dof] - eq.w_m[d.lower_dof]
    by_x = {r["x_m"]: r for r in rows}
    for i in range(d.count):
        assert by_x[float(d.x_m[i])]["length_m"] == pytest.approx(lengths[i], abs=1e-12)
    assert all(r["cw"] == 1 and r["tension_length"] == "TL" and not r["slack"] for r in rows)
    assert all(r["force_N"] > 0.0 for r in rows)


def test_given_lengths_are_the_schedule_lengths():
    built = dropper_schedule(solve_equilibrium(simple_line(3)))
    tl = uniform_tension_length(
        name="TL",
        span_length_m=55.0,
        n_spans=3,
        contact_wire_height_m=0.0,
        encumbrance_m=1.2,
        droppers=[DropperRow(x_m=r["x_m"], length_m=r["length_m"]) for r in built[:9]],
    )
    model = build_model(
        [tl], simple_catenary(), form_finding="dropper_lengths", max_element_length_m=0.25
    )
    rows = dropper_schedule(solve_equilibrium(model))
    # with dropper_lengths form finding the schedule gives the lengths as given
    np.testing.assert_array_equal(
        [r["length_m"] for r in rows[:9]], [r["length_m"] for r in built[:9]]
    )


def _level_string_line(h_m: float):
    xs = (5.0, 15.0, 27.5, 40.0, 50.0)
    tl = uniform_tension_length(
        name="TL",
        span_length_m=55.0,
        n_spans=4,
        contact_wire_height_m=0.0,
        encumbrance_m=1.2,
        droppers=[DropperRow(x_m=x, presag_m=0.0) for x in xs],
    )
    return solve_equilibrium(build_model([tl], catenary(m_cw=M_CW), max_element_length_m=h_m))


M_CW = 1.2
H_M = 0.5


def test_dropper_and_support_forces_carry_the_contact_wire():
    # vertical equilibrium of the contact wire as a whole: droppers, steady arms and anchors
    # carry its weight, its lower clamps and the lower halves of the droppers (A.2.1)
    eq = _level_string_line(H_M)
    m = eq.model
    cw = m.wires[0]
    residual = m.K_wires @ eq.w_m - m.f_gravity_N
    anchors = [dof for dof in m.anchors.dof if dof in set(cw.dof_w)]
    weight_N = -m.f_gravity_N[cw.dof_w].sum()
    carried_N = (
        sum(r["force_N"] for r in dropper_schedule(eq))
        + eq.steady_arm_force_N.sum()
        + residual[anchors].sum()
    )
    assert carried_N == pytest.approx(weight_N, rel=FORCE_RTOL)


def test_dropper_forces_per_span_carry_the_weight_between_midpoints():
    # a level string contact wire (EI 0, no pre-sag) hangs between points held at one height
    # symmetrically, each end carrying half the segment's weight: the droppers of a span carry
    # the contact wire from midway to the neighbouring held points, their lower clamps and half
    # their own wire. The C1 Hermite elements round each kink of the string over the elements
    # next to it, which moves at most their weight (m'·g·h each side) between neighbours; inside
    # a span those shifts cancel, so the span's sum is off by at most that at its two ends.
    eq = _level_string_line(H_M)
    rows = dropper_schedule(eq)
    held = np.sort(np.concatenate([eq.model.supports.x_m, eq.model.droppers.x_m]))
    tol_N = 2 * M_CW * GRAVITY_M_S2 * H_M
    for span in (1, 2, 3, 4):
        on_span = [r for r in rows if r["span"] == span]
        expected_N = 0.0
        for r in on_span:
            k = int(np.searchsorted(held, r["x_m"]))
            reach_m = 0.5 * (held[k + 1] - held[k - 1])
            expected_N += GRAVITY_M_S2 * (M_CW * reach_m + 0.16 + 0.5 * 0.12 * r["length_m"])
        assert sum(r["force_N"] for r in on_span) == pytest.approx(expected_N, abs=tol_N)


def test_twin_contact_wires_are_given_wire_by_wire():
    rows = [DropperRow(x_m=x, presag_m=0.0, cw=i % 2) for i, x in enumerate((7.0, 21.0, 35.0))]
    tl = uniform_tension_length(
        name="TL",
        span_length_m=42.0,
        n_spans=3,
        contact_wire_height_m=5.0,
        encumbrance_m=1.4,
        droppers=rows,
    )
    eq = solve_equilibrium(build_model([tl], catenary(n_cw=2), max_element_length_m=0.5))
    wires = contact_wire_rest_heights(eq)
    assert [w["cw"] for w in wires] == [1, 2]
    x2, h2 = rest_height(eq, contact_index=1)
    np.testing.assert_array_equal(x2, wires[1]["x_m"])
    np.testing.assert_array_equal(h2, wires[1]["height_m"])
    assert {r["cw"] for r in dropper_schedule(eq)} == {1, 2}
