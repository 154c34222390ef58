"""Bump stops and friction inside the pantograph chain (ocl_sim.solve.chain), solved per step."""

import numpy as np
import pytest
from builders import bare_span

from ocl_sim.model.pantograph import BumpStop
from ocl_sim.solve.dynamic import simulate
from ocl_sim.solve.settings import DynamicSettings, PantographInput


def _rigid_line_with_step(step_m, step_x=10.0, length=150.0):
    """A practically rigid contact wire (10 GN) with a step of ``step_m`` at ``step_x``."""
    model = bare_span(length, 0.25, T_cw=1e10, m_cw=1.35, clamps=False)
    cw = next(w for w in model.wires if w.role == "contact")
    w0 = np.zeros(model.n_dof)
    w0[cw.dof_w[cw.x_m >= step_x]] = step_m
    return model, w0


def _chain(**kw):
    """Head 8 kg on 7000 N/m to a 15 kg frame on a 100 N/m roof spring."""
    m = np.diag([8.0, 15.0])
    k = np.array([[7000.0, -7000.0], [-7000.0, 7100.0]])
    c = np.array([[10.0, -10.0], [-10.0, 60.0]])
    return PantographInput("chain", m, c, k, 150.0, 5.0, **kw)


SETTINGS = DynamicSettings(5e-4, 5e4, 0.0, 0.0)


def _relative(step, **kw):
    model, w0 = _rigid_line_with_step(step)
    sim = simulate(model, np.zeros(0), w0, [_chain(**kw)], 50.0, 0.6, SETTINGS)
    z = sim.series.pantograph_displacement_m[0]
    return z[0] - z[1], sim


def test_bump_stop_limits_the_head_stroke():
    free, _ = _relative(0.03)
    assert free.max() > 0.015  # the head rides up the 30 mm step well past the frame
    stop = BumpStop(connection=0, gap_m=0.005, stiffness_N_m=1e6, direction="up")
    limited, _ = _relative(0.03, bump_stops=(stop,))
    # it hits the stop and goes past the gap only by the stop's elastic compression
    # (the stop jerks the 15 kg frame along: well under 2 kN on 1 MN/m)
    assert 0.005 < limited.max() < 0.005 + 2e-3
    # a stop on the other side never engages here: same motion as without
    other = BumpStop(connection=0, gap_m=0.05, stiffness_N_m=1e6, direction="down")
    same, _ = _relative(0.03, bump_stops=(other,))
    assert np.allclose(same, free, atol=1e-12)


def test_friction_sticks_below_saturation_and_slides_above():
    free, _ = _relative(0.01)
    assert np.ptp(free) > 1e-3
    stuck, _ = _relative(0.01, friction_N=np.array([1e5, 0.0]))
    assert np.abs(stuck).max() < 1e-10  # never exceeds 100 kN: head and frame move as one
    some, _ = _relative(0.01, friction_N=np.array([30.0, 0.0]))
    assert 1e-6 < np.ptp(some) < np.ptp(free)
    # while stuck the relative displacement does not change from step to step
    steps = np.diff(some)
    assert np.mean(np.abs(steps) < 1e-12) > 0.2


def test_friction_on_the_roof_connection():
    _, free = _relative(0.01)
    _, held = _relative(0.01, friction_N=np.array([0.0, 1e5]))
    frame = held.series.pantograph_displacement_m[0][1]
    assert np.abs(frame).max() < 1e-10  # the frame is held to the roof
    assert not np.allclose(free.series.contact_force_N, held.series.contact_force_N)


@pytest.mark.parametrize("alpha", [0.0, -0.1])
def test_chain_elements_run_with_both_integrators(alpha):
    model, w0 = _rigid_line_with_step(0.02)
    stop = BumpStop(connection=0, gap_m=0.004, stiffness_N_m=1e6, direction="up")
    sim = simulate(
        model,
        np.zeros(0),
        w0,
        [_chain(bump_stops=(stop,), friction_N=np.array([20.0, 0.0]))],
        50.0,
        0.4,
        DynamicSettings(5e-4, 5e4, 0.0, 0.0, hht_alpha=alpha),
    )
    assert np.isfinite(sim.series.contact_force_N).all()
