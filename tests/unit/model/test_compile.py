"""compile_model on the shipped scenarios: the scenario language maps onto the model."""

import numpy as np
import pytest
from builders import SCENARIOS

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ModelError
from ocl_sim.model.compile import UNIFORM_TENSION_LENGTH, compile_model, dropper_rows
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.spec.catenary import DropperTableSpec


def _load(name):
    return load_scenario(SCENARIOS / f"{name}.yaml").scenario


def test_ac_simple():
    sc = _load("annexA_id1")
    m = compile_model(sc)
    cat = sc.catenary
    assert m.tension_lengths[0].name == UNIFORM_TENSION_LENGTH
    assert m.droppers.count == 9 * cat.uniform.n_spans
    np.testing.assert_allclose(
        m.droppers.stiffness_tension_N_m[:9], cat.uniform.droppers.stiffness_tension_N_m
    )
    assert m.messenger_supports.is_spring.all()
    assert np.all(m.messenger_supports.stiffness_N_m == cat.messenger_support.stiffness_N_m)
    assert max(np.diff(w.x_m).max() for w in m.wires) <= sc.solver.element_length_m + 1e-12
    assert m.max_element_length_m == sc.solver.element_length_m
    assert compile_model(sc, max_element_length_m=0.25).n_dof > m.n_dof


def test_ac_stitched_and_dc_twin():
    m3 = compile_model(_load("annexA_id3"))
    assert sum(w.role == "stitch" for w in m3.wires) == m3.tension_lengths[0].span_length_m.size + 1
    m5 = compile_model(_load("annexA_id5"))
    assert len(m5.tension_lengths[0].contact_wires) == 2
    assert m5.steady_arms.dof.size == 2 * (m5.tension_lengths[0].span_length_m.size - 1)
    assert set(np.unique(m5.droppers.cw)) == {0, 1}


def test_annex_b1_dropper_lengths_line():
    """Three tension lengths, EA/L droppers, lengths as inputs (B.1.1.7), read between the
    wire surfaces: the model's axis lengths are the tabulated ones plus both radii."""
    sc = _load("annexB1")
    assert sc.catenary.dropper.length_reference == "surfaces"
    m = compile_model(sc)
    axes = compile_model(
        sc.model_copy(
            update={
                "catenary": sc.catenary.model_copy(
                    update={
                        "dropper": sc.catenary.dropper.model_copy(
                            update={"length_reference": "axes"}
                        )
                    }
                )
            }
        )
    )
    assert m.form_finding == "dropper_lengths"
    assert len(m.tension_lengths) == 3
    d = m.droppers
    assert np.all(np.isfinite(d.length_m))
    # Table B.1: contact wire 150 mm², messenger 65.5 mm² → radii 6.910 + 4.566 mm
    np.testing.assert_allclose(d.length_m - axes.droppers.length_m, 0.011476, atol=1e-6)
    np.testing.assert_allclose(
        axes.droppers.stiffness_tension_N_m * axes.droppers.length_m, 84.70e9 * 12e-6, rtol=1e-12
    )
    eq = solve_equilibrium(m)
    np.testing.assert_allclose(eq.dropper_length_m, d.length_m)
    # EA/L of the length in the model
    ed = eq.model.droppers
    np.testing.assert_allclose(ed.stiffness_tension_N_m * d.length_m, 84.70e9 * 12e-6, rtol=1e-12)
    # droppers slack at rest only in the lift-out spans (the second and last-but-one span of
    # each tension length; the first and last have no droppers), every other one taut
    slack = eq.dropper_gap_m > 0
    assert np.all(eq.dropper_tension_N[~slack] > 0)
    assert np.all(eq.dropper_tension_N[slack] == 0)
    n_spans = np.array([tl.span_length_m.size for tl in m.tension_lengths])
    end_span = (d.span == 1) | (d.span == n_spans[d.tension_length] - 2)
    assert slack.any() and np.all(end_span[slack])


def test_dropper_rows_from_spacings():
    table = DropperTableSpec(
        spacings_m=[5.0, 10.0, 5.0],
        lengths_m=[1.0, 1.1],
        contact_wire=[1, 2],
        upper_wire=["stitch", "messenger"],
    )
    rows = dropper_rows(table)
    assert [r.x_m for r in rows] == [5.0, 15.0]
    assert [r.cw for r in rows] == [0, 1]
    assert [r.upper for r in rows] == ["stitch", "messenger"]
    assert rows[0].presag_m is None and rows[1].length_m == 1.1


def test_steady_arm_count_must_match_the_contact_wires():
    sc = _load("annexA_id5")
    arm = sc.catenary.steady_arm.model_copy(update={"count": 1})
    cat = sc.catenary.model_copy(update={"steady_arm": arm})
    with pytest.raises(ModelError, match="steady_arm.count"):
        compile_model(sc.model_copy(update={"catenary": cat}))
