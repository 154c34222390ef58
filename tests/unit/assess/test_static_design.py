"""The design outputs of ``ocl static`` on a hand-made line: sampling, spans, uniformity."""

import numpy as np
import pytest
from builders import SIMPLE_DROPPERS_X_M, SIMPLE_SPAN_M, catenary, simple_line

from ocl_sim.assess.design_outputs import design_force, design_outputs, section_spans_m
from ocl_sim.model.assemble import build_model
from ocl_sim.model.geometry import DropperRow, SupportLayout, TensionLengthLayout, expand_span
from ocl_sim.solve.design import elasticity_along, sample_points_m, uniformity_pct
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.static import span_statics
from ocl_sim.standards.static_tables import static_reference

#: Elasticities from the same factorisation and active set agree to round-off: the uplift is
#: one sparse solve (relative error ~1e-12 here), with a margin.
ELASTICITY_RTOL = 1e-9


@pytest.fixture(scope="module")
def line():
    eq = solve_equilibrium(simple_line(5))
    section = (2 * SIMPLE_SPAN_M, 4 * SIMPLE_SPAN_M)
    return eq, section, design_outputs(eq, section)


def test_uniformity_factor_by_hand():
    # (0.4 − 0.2) / (0.4 + 0.2) = 1/3
    assert uniformity_pct(0.4, 0.2) == pytest.approx(100.0 / 3.0)
    assert uniformity_pct(0.3, 0.3) == 0.0


def test_samples_are_at_most_half_a_metre_apart_and_hit_every_support_and_dropper():
    xs = sample_points_m(0.0, 10.3, 0.5, include_m=[3.14, 20.0])
    assert xs[0] == 0.0 and xs[-1] == 10.3
    assert np.max(np.diff(xs)) <= 0.5 + 1e-12
    assert 3.14 in xs and 20.0 not in xs


def test_elasticity_along_the_section(line):
    eq, (a, b), out = line
    e = out["elasticity"]
    x = np.asarray(e["x_m"])
    assert e["section_m"] == [a, b] and x[0] == a and x[-1] == b
    assert np.max(np.diff(x)) <= 0.5 + 1e-12 and e["step_m"] == 0.5
    # the force of Table A.2 where no reference table is named
    assert e["force_N"] == static_reference("A.2").force_N and e["uplift_m"] is None
    # the same values as the static check's points of span 3 (span_statics, reused solver)
    res = span_statics(eq.model, "TL", [2], force_N=e["force_N"], equilibrium=eq)
    for p in res.points:
        i = int(np.flatnonzero(np.isclose(x, p.chainage_m, atol=1e-9))[0])
        assert e["elasticity_mm_N"][i] == pytest.approx(p.elasticity_mm_N, rel=ELASTICITY_RTOL)


def test_spans_of_the_section_with_their_extremes(line):
    eq, (a, b), out = line
    spans = out["spans"]
    assert [(s["x_start_m"], s["x_end_m"]) for s in spans] == [
        (a, a + SIMPLE_SPAN_M),
        (a + SIMPLE_SPAN_M, b),
    ]
    x = np.asarray(out["elasticity"]["x_m"])
    e = np.asarray(out["elasticity"]["elasticity_mm_N"])
    for s in spans:
        on = (x >= s["x_start_m"] - 1e-9) & (x <= s["x_end_m"] + 1e-9)
        assert s["elasticity_max_mm_N"] == e[on].max()
        assert s["elasticity_min_mm_N"] == e[on].min()
        assert s["uniformity_pct"] == pytest.approx(
            100 * (e[on].max() - e[on].min()) / (e[on].max() + e[on].min())
        )


def test_dropper_schedule_and_rest_height_are_in_the_outputs(line):
    eq, _, out = line
    assert len(out["droppers"]) == 5 * len(SIMPLE_DROPPERS_X_M)
    rest = out["rest_height"]
    assert len(rest["x_m"]) == len(rest["height_m"]) == eq.model.wires[0].n_nodes
    assert [w["cw"] for w in rest["wires"]] == [1]


def test_a_chainage_section_cuts_its_end_spans():
    eq = solve_equilibrium(simple_line(3))
    spans = section_spans_m(eq, 30.0, 120.0)
    assert [(r["x_start_m"], r["x_end_m"]) for r in spans] == [
        (30.0, 55.0),
        (55.0, 110.0),
        (110.0, 120.0),
    ]
    assert [(r["tension_length"], r["span"]) for r in spans] == [("TL", 1), ("TL", 2), ("TL", 3)]


def test_the_force_or_uplift_of_the_reference_table():
    assert design_force("B.46") == (None, pytest.approx(1e-3 * static_reference("B.46").uplift_mm))
    assert design_force("A.3") == (static_reference("A.3").force_N, None)


def _overlap_line():
    def tl(name, xs):
        sup = tuple(SupportLayout(x, 0.0, 1.2) for x in xs)
        rows = [DropperRow(x_m=10.0, presag_m=0.0), DropperRow(x_m=30.0, presag_m=0.0)]
        spans = tuple(expand_span(a, b, rows) for a, b in zip(sup, sup[1:], strict=False))
        return TensionLengthLayout(name=name, supports=sup, spans=spans)

    cat = catenary(m_cw=1.0, EI_cw=100.0, EI_mw=50.0, arm_length_m=1.0, arm_kg_m=0.5)
    model = build_model([tl("A", [0.0, 50.0, 100.0]), tl("B", [60.0, 110.0, 160.0])], cat)
    return solve_equilibrium(model)


def test_an_overlap_lists_the_spans_of_both_tension_lengths():
    eq = _overlap_line()
    spans = section_spans_m(eq, 0.0, 160.0)
    assert [(r["tension_length"], r["span"], r["x_start_m"], r["x_end_m"]) for r in spans] == [
        ("A", 1, 0.0, 50.0),
        ("A", 2, 50.0, 100.0),
        ("B", 1, 60.0, 110.0),
        ("B", 2, 110.0, 160.0),
    ]
    # outside the overlap only one tension length is there: its own elasticity
    e = elasticity_along(eq, np.array([30.0, 140.0]), force_N=200.0)
    a = span_statics(eq.model, "A", [0], force_N=200.0, equilibrium=eq)
    b = span_statics(eq.model, "B", [1], force_N=200.0, equilibrium=eq)
    at_a = next(p for p in a.points if p.chainage_m == 30.0)
    at_b = next(p for p in b.points if p.chainage_m == 140.0)
    assert e[0] == pytest.approx(at_a.elasticity_mm_N, rel=ELASTICITY_RTOL)
    assert e[1] == pytest.approx(at_b.elasticity_mm_N, rel=ELASTICITY_RTOL)
