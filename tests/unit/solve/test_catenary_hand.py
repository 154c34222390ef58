"""A two-wire catenary with one dropper, solved by hand (strings, massless dropper).

With ``EI = 0`` the exact solution has kinks at the dropper, which the C¹ cubic elements can
only approach: the error is first order in the element length (the energy of the best C¹ fit
of a kink is proportional to h). Each quantity is therefore computed on two meshes and
Richardson-extrapolated, ``2·q(h/2) − q(h)``; the remainder is O(h²).
"""

import numpy as np
import pytest
from builders import catenary, single_span

from ocl_sim.model.assemble import build_model
from ocl_sim.model.geometry import DropperRow
from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium

G = 9.80665
SPAN, A, P = 40.0, 15.0, 0.03  # span, dropper position, design pre-sag [m]
T_C, T_M, M_C, M_M, K_D = 20000.0, 15000.0, 1.2, 1.0, 1.0e5
H_C, ENC = 5.5, 1.2


H_COARSE = 0.1
REL = 1e-5  # O(h²) remainder of the extrapolation, measured ≈ 1e-6


@pytest.fixture
def one_dropper():
    """The line solved on two meshes, h and h/2."""
    cat = catenary(T_cw=T_C, T_mw=T_M, m_cw=M_C, m_mw=M_M, k_dropper=K_D, clamps=False)
    row = DropperRow(x_m=A, presag_m=P)
    layout = single_span(SPAN, [row], cw_height=H_C, encumbrance=ENC)
    out = []
    for h in (H_COARSE, H_COARSE / 2):
        model = build_model([layout], cat, max_element_length_m=h)
        out.append((model, solve_equilibrium(model)))
    return out


def _extrapolate(fn, solved):
    coarse, fine = (fn(model, eq) for model, eq in solved)
    return 2 * fine - coarse


def _hand():
    a, b = A, SPAN - A
    q_c, q_m = M_C * G, M_M * G
    R = q_c * SPAN / 2 - T_C * P * (1 / a + 1 / b)  # contact wire: kinks at the dropper
    w_m = H_C + ENC - q_m * a * b / (2 * T_M) - R * a * b / (T_M * SPAN)
    f_c, f_m = a * b / (T_C * SPAN), a * b / (T_M * SPAN)  # string flexibilities at x = a
    return R, w_m - (H_C - P), f_c, f_m


def test_dropper_tension_and_length(one_dropper):
    R, length, _, _ = _hand()
    tension = _extrapolate(lambda m, eq: eq.dropper_tension_N[0], one_dropper)
    assert tension == pytest.approx(R, rel=REL)
    got = _extrapolate(lambda m, eq: eq.dropper_length_m[0], one_dropper)
    assert got == pytest.approx(length, rel=REL)


def _uplift(model, eq, F):
    return PerturbationSolver(eq.model, eq.dropper_tension_N).uplift([(0, A)], force_N=F)


def test_elasticity_with_the_dropper_taut(one_dropper):
    R, _, f_c, f_m = _hand()
    F = 0.5 * R  # small enough that the dropper stays taut
    assert all(_uplift(m, eq, F).slack.size == 0 for m, eq in one_dropper)
    k = 1 / f_c + 1 / (1 / K_D + f_m)  # contact wire in parallel with dropper + messenger
    e = _extrapolate(lambda m, eq: _uplift(m, eq, F).uplift_m / F, one_dropper)
    assert e == pytest.approx(1 / k, rel=REL)


def test_elasticity_with_the_dropper_slack(one_dropper):
    """A large force: the dropper goes slack, the contact wire loses its support R."""
    R, _, f_c, f_m = _hand()
    F = 3 * R
    for m, eq in one_dropper:
        up = _uplift(m, eq, F)
        assert list(up.slack) == [0]
        assert up.dropper_force_N[0] == 0.0
    e = _extrapolate(lambda m, eq: _uplift(m, eq, F).uplift_m, one_dropper)
    assert e == pytest.approx(f_c * (F - R), rel=REL)

    def messenger_rise(model, eq):
        mw = model.wires[1]
        i = int(np.argmin(np.abs(mw.x_m - A)))
        return _uplift(model, eq, F).u_m[mw.dof_w[i]]

    # the messenger springs back up by R·f_m, less than the contact wire rises: slack indeed
    assert _extrapolate(messenger_rise, one_dropper) == pytest.approx(f_m * R, rel=REL)
    assert f_m * R < f_c * (F - R)
