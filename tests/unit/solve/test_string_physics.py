"""A single tensioned wire: wave speed, static sag, point elasticity, against closed forms."""

import numpy as np
import pytest
import scipy.linalg
from builders import bare_span

from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.static import wire_height_m

G = 9.80665
L_SPAN = 50.0


def _string(h, *, EI=0.0, T=20000.0, m=1.2):
    """One span, no droppers: contact and messenger wires are two separate strings."""
    return bare_span(L_SPAN, h, T_cw=T, m_cw=m, EI_cw=EI, EI_mw=EI)


def test_wave_speed_of_a_tensioned_string():
    """f_n = n·c/(2L) with c = √(T/ρA): the eigenfrequencies of a string fixed at both ends."""
    T, m = 20000.0, 1.2
    model = _string(1.0, T=T, m=m)
    cw = model.wires[0]
    dofs = np.concatenate([cw.dof_w[1:-1], cw.dof_theta])  # ends pinned
    K = model.K.toarray()[np.ix_(dofs, dofs)]
    M = model.M.toarray()[np.ix_(dofs, dofs)]
    omega = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True, subset_by_index=[0, 2]))
    c = np.sqrt(T / m)
    exact = np.arange(1, 4) * np.pi * c / L_SPAN
    # cubic elements: eigenvalue error O((k h)^6) ≈ 1e-8 here for the first modes
    np.testing.assert_allclose(omega, exact, rtol=1e-6)


@pytest.mark.parametrize("h", [0.5, 2.0])
def test_static_sag_of_a_string(h):
    """w(x) = −q·x(L−x)/(2T): a quadratic, inside the cubic trial space, so exact."""
    T, m = 20000.0, 1.2
    model = _string(h, T=T, m=m)
    eq = solve_equilibrium(model)
    x = np.linspace(0.0, L_SPAN, 37)
    q = m * G
    sag = np.array([wire_height_m(eq.model, eq.w_m, 0, xi) for xi in x])
    np.testing.assert_allclose(sag, -q * x * (L_SPAN - x) / (2 * T), atol=1e-12)


def test_static_sag_of_a_tensioned_beam():
    """EI·w'''' − T·w'' = −q, pinned: string sag + (qEI/T²)(1 − cosh k(x−L/2)/cosh(kL/2)).

    The bending correction is a boundary layer of width 1/k = √(EI/T); cubic elements converge
    at O(h⁴) at the nodes, so halving h must reduce the error at least eightfold (order ≥ 3),
    and on the finest mesh the error must be below 1 % of the correction itself.
    """
    T, m, EI = 20000.0, 1.2, 200.0
    q = m * G
    k = np.sqrt(T / EI)
    errors = []
    for h in (0.2, 0.1, 0.05):
        model = _string(h, EI=EI, T=T, m=m)
        eq = solve_equilibrium(model)
        cw = eq.model.wires[0]
        x = cw.x_m
        exact = -q * x * (L_SPAN - x) / (2 * T) + q * EI / T**2 * (
            1 - np.cosh(k * (x - L_SPAN / 2)) / np.cosh(k * L_SPAN / 2)
        )
        errors.append(np.max(np.abs(eq.w_m[cw.dof_w] - exact)))
    assert errors[1] < errors[0] / 8 and errors[2] < errors[1] / 8
    assert errors[-1] < 0.01 * q * EI / T**2


@pytest.mark.parametrize("x", [5.0, 12.5, 25.0, 41.0])
def test_point_elasticity_of_a_string(x):
    """e = x(L−x)/(T·L). The C¹ cubic space cannot make the kink under the load, so the
    Galerkin compliance is below the exact one by the energy of the best fit of the kink; the
    Hermite interpolant with the mean slope at the load bounds that by h/(15·T)."""
    T, h = 20000.0, 0.5
    model = _string(h, T=T)
    eq = solve_equilibrium(model)
    solver = PerturbationSolver(eq.model, eq.dropper_tension_N)
    up = solver.uplift([(0, x)], force_N=200.0)
    exact = x * (L_SPAN - x) / (T * L_SPAN)
    fe = up.uplift_m / up.force_N
    assert 0.0 <= exact - fe <= h / (15 * T) * (1 + 1e-9)
    # and the bound is not vacuous: the error is of that order
    assert exact - fe > 0.1 * h / (15 * T)
