"""Lumped pantograph chains: matrices, statics and force laws (EN 50318:2018, A.3, Fig. A.4)."""

import numpy as np
import pytest
import yaml
from builders import COMPONENTS

from ocl_sim.model.pantograph import (
    connection_matrix,
    mean_contact_force_N,
    natural_frequencies_Hz,
    pantograph_chain,
    pantograph_matrices,
    static_displacements_m,
    uplift_force_for_mean,
)
from ocl_sim.model.pantograph_laws import (
    bump_stop_force_N,
    friction_force_N,
    friction_force_stick_N,
)
from ocl_sim.spec.pantograph import PantographSpec

PANTOGRAPHS = COMPONENTS / "pantographs"
G_M_S2 = 9.81


def _load(name: str) -> PantographSpec:
    return PantographSpec.model_validate(yaml.safe_load((PANTOGRAPHS / name).read_text()))


def _spec(*stages: dict) -> PantographSpec:
    return PantographSpec(name="test", stages=list(stages))


SDOF = _spec({"mass_kg": 8.0, "stiffness_N_m": 5000.0, "damping_Ns_m": 30.0})
REFERENCE = ["annexA_ac.yaml", "annexA_dc.yaml", "annexB1.yaml"]


def test_one_stage_chain_is_an_sdof():
    M, C, K = pantograph_matrices(SDOF)
    assert (M.item(), C.item(), K.item()) == (8.0, 30.0, 5000.0)
    (f,) = natural_frequencies_Hz(SDOF)
    assert f == pytest.approx(np.sqrt(5000.0 / 8.0) / (2 * np.pi), rel=1e-14)
    (f,) = natural_frequencies_Hz(SDOF, contact_stiffness_N_m=50_000.0)
    assert f == pytest.approx(np.sqrt(55_000.0 / 8.0) / (2 * np.pi), rel=1e-14)


def test_ac_matrices_follow_figure_a4():
    M, C, K = pantograph_matrices(_load("annexA_ac.yaml"))
    # head m3 = 7.5 kg on k3 = 7000 N/m to m2 = 9 kg on k2 = 15500 N/m to m1 = 6 kg on k1 = 160
    np.testing.assert_array_equal(np.diag(M), [7.5, 9.0, 6.0])
    np.testing.assert_array_equal(
        K, [[7000.0, -7000.0, 0.0], [-7000.0, 22500.0, -15500.0], [0.0, -15500.0, 15660.0]]
    )
    np.testing.assert_array_equal(C, [[45.0, -45.0, 0.0], [-45.0, 45.1, -0.1], [0.0, -0.1, 100.1]])


@pytest.mark.parametrize("name", REFERENCE)
def test_matrices_symmetric_and_definite(name):
    M, C, K = pantograph_matrices(_load(name))
    for A in (M, C, K):
        np.testing.assert_array_equal(A, A.T)
    assert np.all(np.linalg.eigvalsh(M) > 0.0)
    # eigenvalues of K ≥ 0 up to rounding of the largest, ~ n·ε·‖K‖
    tol = 10 * np.finfo(float).eps * np.abs(K).max()
    assert np.all(np.linalg.eigvalsh(K) >= -tol)
    assert np.all(np.linalg.eigvalsh(C) >= -10 * np.finfo(float).eps * np.abs(C).max())


def test_two_stage_frequencies_match_characteristic_polynomial():
    spec = _spec(
        {"mass_kg": 7.0, "stiffness_N_m": 6000.0, "damping_Ns_m": 0.0},
        {"mass_kg": 12.0, "stiffness_N_m": 800.0, "damping_Ns_m": 0.0},
    )
    m0, m1, k0, k1 = 7.0, 12.0, 6000.0, 800.0
    # det(K − λM) = m0 m1 λ² − (m0 (k0 + k1) + m1 k0) λ + k0 k1
    lam = np.sort(np.roots([m0 * m1, -(m0 * (k0 + k1) + m1 * k0), k0 * k1]))
    np.testing.assert_allclose(natural_frequencies_Hz(spec), np.sqrt(lam) / (2 * np.pi), rtol=1e-12)


@pytest.mark.parametrize("name", REFERENCE)
def test_frequencies_are_eigenvalues(name):
    spec = _load(name)
    M, _, K = pantograph_matrices(spec)
    for kc in (None, 50_000.0):
        Kc = K.copy()
        if kc is not None:
            Kc[0, 0] += kc
        f = natural_frequencies_Hz(spec, contact_stiffness_N_m=kc)
        assert np.all(np.diff(f) >= 0.0)
        lam = (2 * np.pi * f) ** 2
        # Σλ = trace(M⁻¹K)
        assert lam.sum() == pytest.approx(np.trace(np.linalg.solve(M, Kc)), rel=1e-12)


def test_chain_without_roof_spring_has_a_rigid_mode():
    spec = _spec(
        {"mass_kg": 7.0, "stiffness_N_m": 6000.0, "damping_Ns_m": 10.0},
        {"mass_kg": 12.0, "stiffness_N_m": 0.0, "damping_Ns_m": 50.0},
    )
    f = natural_frequencies_Hz(spec)
    assert f[0] == pytest.approx(0.0, abs=1e-6)
    u = static_displacements_m(spec, 143.0, 143.0)
    assert u[-1] == 0.0 and u[0] == pytest.approx(-143.0 / 6000.0, rel=1e-14)
    with pytest.raises(ValueError, match="no roof spring"):
        static_displacements_m(spec, 150.0, 143.0)


def _static_with_held_lowest_stage(spec, uplift_N, lowest_m, gravity_m_s2):
    """Independent solve: K u + F_c e0 = F_u e_last − g m with u_last prescribed; returns F_c."""
    M, _, K = pantograph_matrices(spec)
    n = K.shape[0]
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = K
    A[0, n] = 1.0  # the contact force pushes the head down
    A[n, n - 1] = 1.0
    rhs = np.concatenate([-gravity_m_s2 * np.diag(M), [lowest_m]])
    rhs[n - 1] += uplift_N
    return np.linalg.solve(A, rhs)


@pytest.mark.parametrize("name", REFERENCE)
@pytest.mark.parametrize("gravity_m_s2", [0.0, G_M_S2])
@pytest.mark.parametrize("extension_m", [0.0, 0.03])
def test_static_equilibrium_gives_mean_contact_force(name, gravity_m_s2, extension_m):
    spec = _load(name)
    F_m = 143.0
    F_u = uplift_force_for_mean(
        spec, F_m, gravity_m_s2=gravity_m_s2, roof_spring_extension_m=extension_m
    )
    solution = _static_with_held_lowest_stage(spec, F_u, extension_m, gravity_m_s2)
    assert solution[-1] == pytest.approx(F_m, rel=1e-12)
    assert mean_contact_force_N(spec, F_u, extension_m, gravity_m_s2=gravity_m_s2) == pytest.approx(
        F_m, rel=1e-14
    )


@pytest.mark.parametrize("name", REFERENCE)
def test_static_displacements_leave_roof_spring_unloaded(name):
    spec = _load(name)
    F_m = 169.0
    F_u = uplift_force_for_mean(spec, F_m, gravity_m_s2=G_M_S2)
    u = static_displacements_m(spec, F_u, F_m, gravity_m_s2=G_M_S2)
    M, _, K = pantograph_matrices(spec)
    load = -G_M_S2 * np.diag(M)
    load[0] -= F_m
    load[-1] += F_u
    np.testing.assert_allclose(K @ u, load, atol=1e-10 * F_u)
    assert u[-1] == pytest.approx(0.0, abs=1e-12)
    # each interstage spring carries the contact force plus the weight of the stages above
    chain = pantograph_chain(spec)
    carried = chain.stiffness_N_m[:-1] * (u[:-1] - u[1:])
    expected = -(F_m + G_M_S2 * np.cumsum(chain.mass_kg)[:-1])
    np.testing.assert_allclose(carried, expected, rtol=1e-12)


def test_roof_spring_offset_shifts_the_mean_by_k_times_offset():
    # with the 160 N/m roof spring a mean offset of the lowest stage of a few
    # centimetres from the spring's neutral position moves the mean contact force by newtons
    spec = _load("annexA_ac.yaml")
    F_u = uplift_force_for_mean(spec, 143.0)
    assert F_u == 143.0
    assert mean_contact_force_N(spec, F_u, 0.03) == pytest.approx(143.0 - 160.0 * 0.03)


def test_chain_data_exposes_friction_and_bump_stops():
    spec = _spec(
        {"mass_kg": 7.0, "stiffness_N_m": 6000.0, "damping_Ns_m": 10.0, "friction_N": 4.0},
        {
            "mass_kg": 12.0,
            "stiffness_N_m": 100.0,
            "damping_Ns_m": 50.0,
            "bump_stop": {"gap_m": 0.05, "stiffness_N_m": 1e5},
        },
    )
    chain = pantograph_chain(spec)
    np.testing.assert_array_equal(chain.friction_N, [4.0, 0.0])
    assert chain.has_friction and chain.n_dof == 2
    (stop,) = chain.bump_stops
    assert (stop.connection, stop.gap_m, stop.stiffness_N_m, stop.direction) == (
        1,
        0.05,
        1e5,
        "down",
    )
    np.testing.assert_array_equal(connection_matrix(2), [[1.0, -1.0], [0.0, 1.0]])
    assert not pantograph_chain(SDOF).has_friction and pantograph_chain(SDOF).bump_stops == ()


def test_regularised_friction_saturates_and_opposes_motion():
    v = np.array([-1.0, -1e-3, 0.0, 1e-3, 1.0])
    f = friction_force_N(v, 5.0, regularisation_velocity_m_s=1e-3)
    np.testing.assert_allclose(f, -f[::-1])  # odd
    assert f[2] == 0.0
    assert f[-1] == pytest.approx(-5.0, rel=1e-12)  # tanh(1000) = 1 to rounding
    assert f[3] == pytest.approx(-5.0 * np.tanh(1.0))
    assert np.all(np.abs(f) <= 5.0)
    with pytest.raises(ValueError, match="regularisation"):
        friction_force_N(v, 5.0, regularisation_velocity_m_s=0.0)


def test_set_valued_friction():
    f = friction_force_stick_N([0.0, 0.0, 0.0, 0.2, -0.2], 5.0, [3.0, 7.0, -9.0, 1.0, 1.0])
    np.testing.assert_array_equal(f, [3.0, 5.0, -5.0, -5.0, 5.0])


def test_bump_stop_is_a_one_sided_spring():
    d = np.array([-0.08, -0.05, -0.01, 0.0, 0.03, 0.07])
    down = bump_stop_force_N(d, 0.05, 1e5, "down")
    np.testing.assert_allclose(down, [3000.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    up = bump_stop_force_N(d, 0.05, 1e5, "up")
    np.testing.assert_allclose(up, [0.0, 0.0, 0.0, 0.0, 0.0, -2000.0])
    with pytest.raises(ValueError, match="direction"):
        bump_stop_force_N(d, 0.05, 1e5, "sideways")
