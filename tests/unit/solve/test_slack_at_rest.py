"""Droppers slack in the initial equilibrium (``dropper_lengths`` form finding, Table A.1).

A given dropper length longer than the distance of the wires at its place (as-built lengths,
B.1 read between the wire surfaces) leaves that dropper slack: no force at rest, and a force
only once the wires are pulled apart by more than its gap. Checked here: the equilibrium is
the exact solution of the complementarity conditions, the static uplift and the dynamic solver
see the dropper as absent while it stays slack, and the rest state stays at rest.
"""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from builders import SIMPLE_SPAN_M, simple_catenary, simple_layout

from ocl_sim.model.assemble import build_model
from ocl_sim.model.geometry import (
    DropperRow,
    TensionLengthLayout,
    expand_span,
)
from ocl_sim.solve.dynamic import simulate
from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.line_system import LineSystem
from ocl_sim.solve.settings import DynamicSettings, PantographInput

N_SPANS = 5
LONGER_M = 0.050  # the dropper made 50 mm longer than the design needs


@pytest.fixture
def lines():
    """Design line, and the same line from its own dropper lengths with one dropper longer."""
    layout = simple_layout(N_SPANS)
    cat = simple_catenary(k_dropper=2e5)
    design = solve_equilibrium(build_model([layout], cat, max_element_length_m=0.5))
    d = design.model.droppers
    target = int(np.flatnonzero((d.span == 2) & np.isclose(d.x_m, 2 * SIMPLE_SPAN_M + 27.5))[0])

    def from_lengths(extra):
        spans = []
        for s in range(N_SPANS):
            idx = np.flatnonzero(d.span == s)
            x0 = SIMPLE_SPAN_M * s
            rows = [
                DropperRow(x_m=float(d.x_m[i] - x0), length_m=float(design.dropper_length_m[i]))
                for i in idx
            ]
            rows = [
                DropperRow(x_m=r.x_m, length_m=r.length_m + extra.get(int(i), 0.0))
                for r, i in zip(rows, idx, strict=True)
            ]
            spans.append(expand_span(layout.supports[s], layout.supports[s + 1], rows))
        tl = TensionLengthLayout(name="TL", supports=layout.supports, spans=tuple(spans))
        model = build_model([tl], cat, form_finding="dropper_lengths", max_element_length_m=0.5)
        return solve_equilibrium(model)

    return design, from_lengths({}), from_lengths({target: LONGER_M}), target


def test_a_longer_dropper_is_slack_and_the_rest_hangs_in_equilibrium(lines):
    _, taut, eq, i = lines
    assert taut.dropper_gap_m is None
    assert eq.dropper_gap_m is not None
    m = eq.model
    d = m.droppers
    B = m.dropper_matrix.tocsr()
    distance = B.T @ eq.w_m
    # complementarity: slack ⇔ no force and ends closer than the length; taut ⇔ length kept
    slack = eq.dropper_gap_m > 0.0
    assert np.flatnonzero(slack).tolist() == [i]
    assert eq.dropper_tension_N[i] == 0.0  # compression stiffness 0 (Table A.1)
    assert eq.dropper_gap_m[i] == pytest.approx(d.length_m[i] - distance[i], rel=1e-12)
    assert 0.0 < eq.dropper_gap_m[i] < LONGER_M
    np.testing.assert_allclose(distance[~slack], d.length_m[~slack], atol=1e-12)
    assert np.all(eq.dropper_tension_N[~slack] > 0.0)
    # force balance of every free DOF with the slack dropper carrying nothing
    r = m.K_wires @ eq.w_m - m.f_gravity_N + B @ eq.dropper_tension_N
    held = np.concatenate([m.anchors.dof, m.steady_arms.dof, m.messenger_supports.dof])
    free = np.setdiff1d(np.arange(m.n_dof), held)
    assert np.max(np.abs(r[free])) < 1e-8 * np.abs(m.f_gravity_N).sum()
    # its reference tension is −k_t·gap, the others' their tension
    R = eq.dropper_reference_tension_N
    assert R[i] == pytest.approx(-d.stiffness_tension_N_m[i] * eq.dropper_gap_m[i])
    np.testing.assert_array_equal(R[~slack], eq.dropper_tension_N[~slack])


def test_a_shorter_dropper_stays_taut_and_carries_more(lines):
    _, taut, eq, i = lines
    # the neighbours of the slack dropper take its load
    d = eq.model.droppers
    near = np.flatnonzero((d.span == d.span[i]) & (np.abs(d.x_m - d.x_m[i]) < 6.0))
    near = near[near != i]
    assert np.all(eq.dropper_tension_N[near] > taut.dropper_tension_N[near])


def test_static_uplift_sees_the_slack_dropper_as_absent(lines):
    """Pushing the contact wire up only slackens it more: the uplift is that of the line
    without the dropper's stiffness (and without a load from it), solved directly."""
    _, _, eq, i = lines
    m = eq.model
    solver = PerturbationSolver(m, eq.dropper_reference_tension_N)
    cw = m.tension_lengths[0].contact_wires[0]
    x = float(m.droppers.x_m[i]) - 5.75  # the neighbouring dropper
    up = solver.uplift([(cw, x)], force_N=200.0)
    assert i in up.slack
    assert up.dropper_force_N[i] == 0.0
    B = m.dropper_matrix.tocsc()
    S = up.slack
    Bs = B[:, S]
    K = (m.K - Bs @ sp.diags(m.droppers.stiffness_tension_N_m[S]) @ Bs.T).tocsr()
    f = np.zeros(m.n_dof)
    f[solver.free] = 200.0 * solver.contact_vector(cw, x)
    released = np.where(np.arange(m.droppers.count)[S] == i, 0.0, eq.dropper_tension_N[S])
    f += Bs @ released
    free = m.free_dofs
    u = np.zeros(m.n_dof)
    u[free] = spla.spsolve(K[free][:, free].tocsc(), f[free])
    np.testing.assert_allclose(up.u_m, u, rtol=0, atol=1e-10 * np.abs(u).max())
    # without any force the line does not move
    rest = solver.uplift([(cw, x)], force_N=1e-9)
    assert np.abs(rest.u_m).max() < 1e-12


def _run(eq, R, force_N, x0_m, duration_s=0.3, speed_m_s=80.0):
    settings = DynamicSettings(1e-3, 1e6, 0.0125, 1e-4)
    Mp = np.diag([7.5, 9.0, 6.0])
    Kp = np.array([[7000.0, -7000.0, 0.0], [-7000.0, 22500.0, -15500.0], [0.0, -15500.0, 15660.0]])
    Cp = np.array([[45.0, -45.0, 0.0], [-45.0, 45.1, -0.1], [0.0, -0.1, 100.1]])
    pant = PantographInput("AC", Mp, Cp, Kp, force_N, x0_m)
    states = []

    def monitor(i, u, v, z, zv, F, dofs, force):
        states.append(u[: u.size].copy())

    simulate(eq.model, R, eq.w_m, [pant], speed_m_s, duration_s, settings, monitor=monitor)
    return np.array(states)


def test_the_rest_state_stays_at_rest(lines):
    """A pantograph standing with a negligible force: nothing moves. Without the constant rest
    load the slack dropper's correction would pull its ends together by about its gap."""
    _, _, eq, i = lines
    u = _run(eq, eq.dropper_reference_tension_N, 1e-6, 5.0, duration_s=0.05, speed_m_s=0.0)
    assert np.abs(u).max() < 1e-9


def test_a_slack_dropper_that_stays_slack_acts_as_absent(lines):
    """The run with the 50 mm-long dropper equals the run in which that dropper's gap is four
    times larger (to round-off), while the pantograph passes under it: a slack dropper does
    nothing until it is stretched by its gap. (The constant rest loads, 4·k_t·gap, cancel to
    round-off of that size.)"""
    _, _, eq, i = lines
    R = eq.dropper_reference_tension_N
    x_i = float(eq.model.droppers.x_m[i])
    u_gap = _run(eq, R, 150.0, x_i - 12.0)
    R_never = R.copy()
    R_never[i] = 4.0 * R[i]
    u_never = _run(eq, R_never, 150.0, x_i - 12.0)
    line = LineSystem.build(eq.model, DynamicSettings(1e-3, 1e6, 0.0125, 1e-4))
    up, low = line.dropper_upper[i], line.dropper_lower[i]
    stretch = u_gap[:, up] - u_gap[:, low]
    assert stretch.max() < eq.dropper_gap_m[i], "the dropper engaged: the test lost its purpose"
    assert np.abs(u_gap).max() > 1e-3, "the pantograph did not move the line"
    np.testing.assert_allclose(u_gap, u_never, rtol=0, atol=1e-9 * np.abs(u_gap).max())


def test_summary_lists_the_droppers_slack_at_rest(lines):
    from ocl_sim.run.summary import equilibrium_summary

    _, taut, eq, i = lines
    at_rest = equilibrium_summary(taut)
    assert (at_rest.droppers, at_rest.slack_at_rest) == (taut.model.droppers.count, [])
    s = equilibrium_summary(eq)
    assert s.droppers == eq.model.droppers.count
    (entry,) = s.slack_at_rest
    assert entry.tension_length == "TL"
    assert entry.span == 3  # 1-based: the middle of five spans
    assert entry.x_m == pytest.approx(2 * SIMPLE_SPAN_M + 27.5)
    assert entry.gap_mm == pytest.approx(1e3 * eq.dropper_gap_m[i])
