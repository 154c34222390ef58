"""Contact geometry: which wires each pantograph touches and where (ocl_sim.solve.contact)."""

import numpy as np
from builders import catenary

from ocl_sim.model.assemble import build_model
from ocl_sim.model.geometry import DropperRow, SupportLayout, TensionLengthLayout, expand_span
from ocl_sim.solve.contact import contact_track, contact_wires, penalty_force_N


def _tl(name, xs, n_cw=1):
    sup = tuple(SupportLayout(x, 0.0, 1.2) for x in xs)
    rows = [
        DropperRow(x_m=10.0, presag_m=0.0, cw=0),
        DropperRow(x_m=30.0, presag_m=0.0, cw=n_cw - 1),
    ]
    spans = tuple(expand_span(a, b, rows) for a, b in zip(sup, sup[1:], strict=False))
    return TensionLengthLayout(name=name, supports=sup, spans=spans)


def _cat(n_cw=1):
    return catenary(
        m_cw=1.0, EI_cw=100.0, EI_mw=50.0, clamps=False, arm_length_m=1.0, arm_kg_m=0.5, n_cw=n_cw
    )


def _index(model):
    free = model.free_dofs
    index = np.full(model.n_dof, free.size, dtype=np.intp)
    index[free] = np.arange(free.size)
    return index, free.size


def test_overlap_touches_both_tension_lengths():
    model = build_model(
        [_tl("A", [0.0, 50.0, 100.0]), _tl("B", [60.0, 110.0, 160.0])],
        _cat(),
        max_element_length_m=1.0,
    )
    index, ground = _index(model)
    x = np.array([[30.0], [80.0], [130.0]])
    tr = contact_track(model, np.zeros(model.n_dof), x, index, ground)
    assert [model.wires[i].tension_length for i in tr.wires] == ["A", "B"]
    assert tr.valid.tolist() == [[True, False], [True, True], [False, True]]
    assert np.all(tr.dofs[~tr.valid] == ground)
    # w-shape functions of every valid pair add up to 1 (a rigid lift)
    assert np.allclose(tr.shape[:, :, [0, 2]].sum(axis=2)[tr.valid], 1.0)


def test_twin_wires_and_hermite_heights():
    model = build_model([_tl("T", [0.0, 40.0, 80.0], n_cw=2)], _cat(2), max_element_length_m=0.5)
    index, ground = _index(model)
    cws = contact_wires(model)
    assert len(cws) == 2
    # a static shape w = a + b x + c x^2 on both contact wires is interpolated exactly
    w = np.zeros(model.n_dof)
    for i in cws:
        wire = model.wires[i]
        w[wire.dof_w] = 0.1 + 0.01 * wire.x_m - 1e-4 * wire.x_m**2
        w[wire.dof_theta] = 0.01 - 2e-4 * wire.x_m
    x = np.array([[3.3, 50.0], [17.77, 61.1]])
    tr = contact_track(model, w, x, index, ground)
    assert tr.valid.all()
    expect = 0.1 + 0.01 * x - 1e-4 * x**2
    assert np.allclose(tr.static_height_m[:, 0], expect[:, 0])
    assert np.allclose(tr.static_height_m[:, 1], expect[:, 0])
    assert np.allclose(tr.static_height_m[:, 2], expect[:, 1])
    assert tr.pair_pantograph.tolist() == [0, 0, 1, 1]
    assert np.allclose(tr.shape[:, :, [0, 2]].sum(axis=2), 1.0)


def test_penalty_law_is_unilateral():
    assert penalty_force_N(np.array([-1e-3, 0.0, 2e-3]), 5e4).tolist() == [0.0, 0.0, 100.0]
