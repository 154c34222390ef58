"""The steady arm's registration stiffness against a finite-rotation model of the hinged arm.

The arm is a rigid bar of length L hinged at a fixed point (A.2.2, A.2.3), its tip at
(y, z) = (L·cos α, −L·sin α) (α: downward inclination). The contact wire pulls the tip
sideways with P(y) = H − k_y·(y − y₀) (its lateral string stiffness) and the bar, a
two-force member, holds it up with R = P·tan α. Exact kinematics, no linearisation: the
vertical stiffness is −dR/dz, taken here by central differences in α.
"""

import numpy as np
import pytest

from ocl_sim.model.components import registration_stiffness_N_m, rest_inclination_rad


def _finite_rotation_stiffness(H: float, L: float, alpha0: float, k_y: float) -> float:
    y0 = L * np.cos(alpha0)

    def lift_force(a: float) -> float:
        y = L * np.cos(a)
        return (H - k_y * (y - y0)) * np.tan(a)

    def height(a: float) -> float:
        return -L * np.sin(a)

    h = 1e-5
    dR = lift_force(alpha0 + h) - lift_force(alpha0 - h)
    dz = height(alpha0 + h) - height(alpha0 - h)
    return -dR / dz


@pytest.mark.parametrize(
    "H, L, alpha_deg, k_y",
    [
        (320.0, 1.2, 10.9, 800.0),  # Table A.1 AC simple: 22 kN, ±0.2 m over 55 m spans
        (500.0, 1.15, 7.0, 830.0),
        (200.0, 1.22, 25.0, 500.0),
        (300.0, 1.2, -8.0, 700.0),  # tip above the hinge: the arm pulls the wire down
        (300.0, 1.2, 0.0, 700.0),
    ],
)
def test_formula_is_the_finite_rotation_tangent(H, L, alpha_deg, k_y):
    alpha = np.radians(alpha_deg)
    exact = _finite_rotation_stiffness(H, L, alpha, k_y)
    # central differences: relative error O(h²) ≈ 1e-10, far below 1e-7
    assert registration_stiffness_N_m(H, L, alpha, k_y) == pytest.approx(exact, rel=1e-7)


def test_horizontal_arm_is_a_pendulum():
    assert registration_stiffness_N_m(320.0, 1.2, 0.0, 800.0) == pytest.approx(320.0 / 1.2)
    # the lateral stiffness enters only through the tip's sideways motion (tan²α)
    assert registration_stiffness_N_m(320.0, 1.2, 0.0, 1e9) == pytest.approx(320.0 / 1.2)


def test_the_old_rule_understates_an_inclined_arm():
    """H·cos α/L (the model's earlier rule) is below the tangent for every α ≠ 0."""
    H, L, k_y = 320.0, 1.2, 800.0
    for a in np.radians([2.0, 5.0, 10.0, 20.0]):
        assert H * np.cos(a) / L < registration_stiffness_N_m(H, L, a, k_y)


def test_rest_inclination_is_moment_equilibrium():
    H, V = 320.0, 61.7
    a = rest_inclination_rad(V, H)
    assert np.tan(a) == pytest.approx(V / H)
    assert rest_inclination_rad(V, -H) == pytest.approx(a)  # the sign of H is the side
    assert rest_inclination_rad(V, 0.0) == 0.0  # no registration force: no stiffness anyway
    # moment about the hinge of the exact geometry: P·L·sin α = R·L·cos α
    assert H * np.sin(a) == pytest.approx(V * np.cos(a))


def _annexA_id1():
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.paths import scenarios_dir

    return load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario


def test_compiled_arms_take_the_equilibrium_inclination_or_the_given_one():
    from ocl_sim.model.compile import compile_model
    from ocl_sim.solve.equilibrium import solve_equilibrium

    sc = _annexA_id1()
    eq = solve_equilibrium(compile_model(sc))
    arm = eq.model.steady_arms
    assert np.all(np.isnan(arm.inclination_given_rad))  # Table A.1 gives no inclination
    H = arm.registration_force_N
    np.testing.assert_allclose(np.tan(arm.inclination_rad), eq.steady_arm_force_N / H)
    k = registration_stiffness_N_m(H, 1.2, arm.inclination_rad, arm.lateral_stiffness_N_m)
    np.testing.assert_allclose(arm.stiffness_N_m, k)
    # K_supports carries exactly the arms' stiffness on their DOFs (AC simple: the sprung
    # messenger supports sit on messenger DOFs)
    np.testing.assert_allclose(eq.model.K_supports.diagonal()[arm.dof], k)

    cat = sc.catenary
    tilted = cat.model_copy(
        update={"steady_arm": cat.steady_arm.model_copy(update={"inclination_deg": 10.0})}
    )
    eq10 = solve_equilibrium(compile_model(sc.model_copy(update={"catenary": tilted})))
    arm10 = eq10.model.steady_arms
    np.testing.assert_allclose(arm10.inclination_rad, np.radians(10.0))
    np.testing.assert_allclose(eq10.w_m, eq.w_m)  # a stiffness only: the rest state is the same
