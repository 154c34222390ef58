"""The track's geometry (curves, transitions, cant) places the contact wire across the head and
nothing else: the vertical 2-D model of a line on a curved track is the model of the same line
on a straight one (docs/realistic_lines.md, "Track geometry and the lateral contact point"; the
GWML study's S2 -> S4 step rests on this). Checked on the shipped pair of examples that differ
only in their `track` block."""

import numpy as np
from builders import SCENARIOS

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.run.prepare import prepare

STRAIGHT = SCENARIOS / "examples" / "simple_60m_250kmh.yaml"
CURVED = SCENARIOS / "examples" / "simple_60m_250kmh_curve.yaml"


def test_a_curved_track_leaves_the_vertical_model_and_its_equilibrium_as_on_a_straight_one():
    straight = load_scenario(STRAIGHT).scenario
    curved = load_scenario(CURVED).scenario
    assert straight.track is None and curved.track is not None
    # the files differ in their name, description and track only
    same = {"name", "description", "track"}
    for field in type(straight).model_fields:
        if field not in same:
            assert getattr(straight, field) == getattr(curved, field), field
    a, b = prepare(straight), prepare(curved)
    np.testing.assert_array_equal(a.equilibrium.w_m, b.equilibrium.w_m)
    np.testing.assert_array_equal(a.equilibrium.dropper_tension_N, b.equilibrium.dropper_tension_N)
    np.testing.assert_array_equal(
        a.equilibrium.steady_arm_force_N, b.equilibrium.steady_arm_force_N
    )
    ma, mb = a.equilibrium.model, b.equilibrium.model
    for name in ("M", "K_wires", "K_droppers", "K_supports", "C_supports"):
        assert (getattr(ma, name) != getattr(mb, name)).nnz == 0, name
    assert a.plan.duration_s == b.plan.duration_s
