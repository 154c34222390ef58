"""Static uplift with tension-only droppers: exactness of the active set, symmetry, mesh."""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from builders import simple_line

from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium

SPAN = 55.0
POINTS = [0.0, 4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5, 55.0]


def _solver(model):
    eq = solve_equilibrium(model)
    return eq, PerturbationSolver(eq.model, eq.dropper_tension_N)


def _middle(model):
    tl = model.tension_lengths[0]
    i = tl.span_length_m.size // 2
    return tl, i, tl.span_start_m[i]


def test_woodbury_equals_refactorised_solve():
    model = simple_line()
    eq, solver = _solver(model)
    tl, _, x0 = _middle(eq.model)
    up = solver.uplift([(tl.contact_wires[0], x0 + 27.5)], force_N=200.0)
    assert up.slack.size >= 1
    m = eq.model
    B = m.dropper_matrix.tocsc()
    S = up.slack
    Bs = B[:, S]
    K = (m.K - Bs @ sp.diags(m.droppers.stiffness_tension_N_m[S]) @ Bs.T).tocsr()
    f = np.zeros(m.n_dof)
    f[solver.free] = 200.0 * solver.contact_vector(tl.contact_wires[0], x0 + 27.5)
    f += Bs @ eq.dropper_tension_N[S]  # released tension of the slack droppers
    free = m.free_dofs
    u = np.zeros(m.n_dof)
    u[free] = spla.spsolve(K[free][:, free].tocsc(), f[free])
    np.testing.assert_allclose(up.u_m, u, rtol=0, atol=1e-10 * np.abs(u).max())
    # the active set is consistent: slack droppers would be in compression, the others not
    tension = eq.dropper_tension_N + m.droppers.stiffness_tension_N_m * (B.T @ up.u_m)
    assert np.all(tension[S] < 0)
    assert np.all(np.delete(tension, S) >= 0)


def test_dropper_near_a_large_uplift_goes_slack():
    eq, solver = _solver(simple_line())
    tl, ispan, x0 = _middle(eq.model)
    d = eq.model.droppers
    under = int(np.flatnonzero((d.span == ispan) & np.isclose(d.x_m, x0 + 27.5))[0])
    big = solver.uplift([(tl.contact_wires[0], x0 + 27.5)], force_N=200.0)
    small = solver.uplift([(tl.contact_wires[0], x0 + 27.5)], force_N=1.0)
    assert under in big.slack
    assert small.slack.size == 0
    assert big.dropper_force_N[under] == 0.0
    # tension-only droppers make the line softer than bilateral ones would
    assert big.elasticity_mm_N > small.elasticity_mm_N


def test_elasticity_is_symmetric_in_a_symmetric_span():
    eq, solver = _solver(simple_line(n_spans=7))
    tl, _, x0 = _middle(eq.model)
    cw = tl.contact_wires[0]
    xs = np.array([0.0, 3.0, 4.5, 9.7, 16.0, 20.1, 26.0])
    left = [solver.uplift([(cw, x0 + x)], force_N=200.0).elasticity_mm_N for x in xs]
    right = [solver.uplift([(cw, x0 + SPAN - x)], force_N=200.0).elasticity_mm_N for x in xs]
    np.testing.assert_allclose(left, right, rtol=1e-9)


def test_halving_the_elements_changes_the_elasticity_by_less_than_one_percent():
    values = []
    for h in (0.5, 0.25):
        eq, solver = _solver(simple_line(h=h))
        tl, _, x0 = _middle(eq.model)
        cw = tl.contact_wires[0]
        values.append(
            [solver.uplift([(cw, x0 + x)], force_N=200.0).elasticity_mm_N for x in POINTS]
        )
    coarse, fine = np.array(values)
    assert np.max(np.abs(coarse / fine - 1)) < 0.01


def test_force_for_a_given_uplift():
    """Table B.46: the force that lifts the point by 100 mm."""
    eq, solver = _solver(simple_line())
    tl, _, x0 = _middle(eq.model)
    cw = tl.contact_wires[0]
    for x in (0.0, 16.0, 27.5):
        by_uplift = solver.uplift([(cw, x0 + x)], uplift_m=0.1)
        assert by_uplift.uplift_m == pytest.approx(0.1)
        by_force = solver.uplift([(cw, x0 + x)], force_N=by_uplift.force_N)
        assert by_force.uplift_m == pytest.approx(0.1, rel=1e-9)
        np.testing.assert_array_equal(by_force.slack, by_uplift.slack)
    with pytest.raises(ValueError):
        solver.uplift([(cw, x0)], force_N=200.0, uplift_m=0.1)


def test_registration_stiffness_of_the_steady_arm():
    """A spring k to ground at the load point alone would give 1/(1/c + k) exactly; the arms
    at the other supports stiffen the line a little more (they are far: well below 0.1 %)."""
    eq0, s0 = _solver(simple_line())
    tl, _, x0 = _middle(eq0.model)
    e0 = s0.uplift([(tl.contact_wires[0], x0)], force_N=200.0)
    assert e0.slack.size == 0
    assert np.all(eq0.model.steady_arms.stiffness_N_m == 0.0)
    eq1, s1 = _solver(simple_line(stagger_m=0.2))
    arm = eq1.model.steady_arms
    H = 22000.0 * 4 * 0.2 / SPAN  # zigzag ±0.2 m: the wire turns by 4·0.2/L at each support
    np.testing.assert_allclose(arm.registration_force_N, H)
    # the arm's rest inclination from its forces at rest, tan α = V/H (A.2.2: fixed hinge)
    alpha = np.arctan(eq1.steady_arm_force_N / H)
    np.testing.assert_allclose(arm.inclination_rad, alpha)
    assert np.all(np.abs(alpha) > 0.05)  # the wire's weight at the support: not horizontal
    k_y = 22000.0 * 2 / SPAN
    k = H / (1.2 * np.cos(alpha) ** 3) + k_y * np.tan(alpha) ** 2
    np.testing.assert_allclose(arm.stiffness_N_m, k)
    e1 = s1.uplift([(tl.contact_wires[0], x0)], force_N=200.0)
    c0 = e0.uplift_m / 200.0
    i = int(np.argmin(np.abs(arm.x_m - x0)))
    alone = 1 / (1 / c0 + arm.stiffness_N_m[i])
    assert alone * (1 - 1e-3) < e1.uplift_m / 200.0 < alone


def test_static_factor_banded_agrees_with_superlu_and_falls_back():
    """The taut stiffness solved on its banded Cholesky factor in the chainage numbering agrees
    with SuperLU to round-off (both backward stable on an SPD matrix of modest condition); a
    band wider than MAX_BAND or a matrix that is not positive definite goes to SuperLU."""
    from ocl_sim.solve import elasticity
    from ocl_sim.solve.line_system import chainage_of_dofs

    eq, solver = _solver(simple_line())
    m = eq.model
    K = m.K.tocsr()[solver.free][:, solver.free]
    x = chainage_of_dofs(m)[solver.free]
    banded = elasticity.StaticFactor(K, x)
    assert banded._banded is not None
    b = np.random.default_rng(1).standard_normal((solver.free.size, 3))
    lu = spla.splu(sp.csc_matrix(K))
    ref = lu.solve(b)
    # round-off of a backward-stable solve: a few ulps times the condition number (1-norm,
    # estimated: ‖K‖₁ ‖K⁻¹‖₁)
    n = K.shape[0]
    inv = spla.LinearOperator((n, n), matvec=lu.solve, rmatvec=lu.solve, dtype=float)
    cond = spla.onenormest(sp.csc_matrix(K)) * spla.onenormest(inv)
    tol = 100 * np.finfo(float).eps * cond
    for got in (banded.solve(b), np.stack([banded.solve(b[:, j]) for j in range(3)], axis=1)):
        assert np.abs(got - ref).max() <= tol * np.abs(ref).max()
    reversed_x = elasticity.StaticFactor(K, np.random.default_rng(2).permutation(x.size) * 1.0)
    assert reversed_x._banded is None and reversed_x._lu is not None  # numbering without a band
    shifted = (K - 2.0 * sp.diags(K.diagonal())).tocsr()  # symmetric, not positive definite
    indefinite = elasticity.StaticFactor(shifted, x)
    assert indefinite._banded is None
    np.testing.assert_array_equal(indefinite.solve(b), spla.splu(sp.csc_matrix(shifted)).solve(b))
