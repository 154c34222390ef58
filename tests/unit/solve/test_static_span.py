"""Span statics: points, curve, twin contact wires under a rigid contact strip."""

import math

import numpy as np
import pytest
from builders import catenary, simple_line

from ocl_sim.model.assemble import build_model
from ocl_sim.model.geometry import DropperRow, uniform_tension_length
from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.static import span_statics


def test_points_and_curve():
    model = simple_line()
    res = span_statics(model, "TL", [3], force_N=200.0)
    kinds = [p.kind for p in res.points]
    assert kinds == ["support"] + ["dropper"] * 9 + ["support"]
    assert [p.index for p in res.points[1:-1]] == list(range(1, 10))
    assert res.points[0].x_m == 0.0 and res.points[-1].x_m == pytest.approx(55.0)
    # design heights: the pre-sag at the droppers is the design pre-sag
    np.testing.assert_allclose(
        [p.presag_mm for p in res.points], [0, 0, 24, 41, 52, 55, 52, 41, 24, 0, 0], atol=1e-9
    )
    x = res.curve[:, 0]
    assert x[0] == 0.0 and x[-1] == pytest.approx(55.0)
    assert np.max(np.diff(x)) <= 0.5 + 1e-12
    # the curve passes through the point values
    for p in res.points:
        i = int(np.argmin(np.abs(x - p.x_m)))
        if abs(x[i] - p.x_m) < 1e-9:
            assert res.curve[i, 1] == pytest.approx(p.elasticity_mm_N)
    assert all(p.force_N == 200.0 for p in res.points)


def test_several_spans_are_one_stretch():
    res = span_statics(simple_line(), "TL", [2, 3], force_N=200.0)
    assert res.length_m == pytest.approx(110.0)
    assert len(res.points) == 22
    assert math.isclose(res.points[11].x_m, 55.0)
    with pytest.raises(ValueError):
        span_statics(simple_line(), "TL", [3, 2], force_N=200.0)


@pytest.fixture
def twin():
    xs = [
        3.5,
        7.0,
        12.25,
        15.75,
        19.25,
        22.75,
        26.25,
        29.75,
        33.25,
        36.75,
        40.25,
        43.75,
        49.0,
        52.5,
    ]
    rows = [DropperRow(x_m=x, presag_m=0.0, cw=i % 2) for i, x in enumerate(xs)]
    tl = uniform_tension_length(
        name="TL",
        span_length_m=56.0,
        n_spans=5,
        contact_wire_height_m=0.0,
        encumbrance_m=1.65,
        droppers=rows,
    )
    cat = catenary(
        T_cw=14850.0, T_mw=13000.0, m_cw=1.07, m_mw=0.88, EI_cw=130.0, EI_mw=70.0, n_cw=2
    )
    return build_model([tl], cat, max_element_length_m=0.5)


def test_twin_contact_wires_rise_together(twin):
    eq = solve_equilibrium(twin)
    solver = PerturbationSolver(eq.model, eq.dropper_tension_N)
    tl = eq.model.tension_lengths[0]
    x0 = tl.span_start_m[2]
    for x in (0.0, 3.5, 7.0, 20.0, 28.0):
        contacts = [(w, x0 + x) for w in tl.contact_wires]
        up = solver.uplift(contacts, force_N=200.0)
        u = [solver.contact_vector(w, xx) @ up.u_m[solver.free] for w, xx in contacts]
        np.testing.assert_allclose(u, up.uplift_m, rtol=1e-10)
        assert up.contact_force_N.sum() == pytest.approx(200.0)
        assert np.all(up.contact_force_N > 0)
    # at a dropper of wire 1 that wire is the stiffer one and takes the larger share
    up = solver.uplift([(w, x0 + 3.5) for w in tl.contact_wires], force_N=200.0)
    assert up.contact_force_N[0] > up.contact_force_N[1]


def test_twin_points_name_their_contact_wire(twin):
    res = span_statics(twin, "TL", [2], force_N=200.0)
    assert [p.cw for p in res.points[1:-1]] == [1, 2] * 7
    assert res.points[0].cw is None
