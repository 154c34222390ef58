"""A train that starts from standstill and a head force that varies per step (the solver's
``travel_m`` and ``extra_head_force_N``, docs/dynamic.md "Speed profile").

The check is the pantograph's momentum balance. Summed over its stages, the chain's internal
springs and dampers cancel and only the roof spring ``k_r`` and damper ``c_r`` (at the lowest
stage ``L``) remain: with ``G = F0 + e − F_c − k_r z_L − c_r ż_L`` (``e`` the extra head force,
``F_c`` the contact force) HHT-α enforces ``Σ m z̈_{n+1} = (1 + α) G_{n+1} − α G_n`` and Newmark's
update gives ``Π_{n+1} − Π_n = Δt ((1 − γ) Σ m z̈_n + γ Σ m z̈_{n+1})`` for the momentum
``Π = Σ m ż``. Both hold to round-off at every step only if ``e`` enters every step with its own
instants' values and weights: a force one step late misses by ``Δt γ (1 + α) Δe`` per step.
"""

import numpy as np
import pytest
from builders import simple_line

from ocl_sim.model.kinematics import SpeedProfile
from ocl_sim.solve.dynamic import simulate, step_times_s
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.settings import DynamicSettings, HHTCoefficients, PantographInput

DT, DURATION_S, V, RAMP_M = 1e-3, 1.2, 50.0, 20.0
MP = np.diag([7.5, 15.0])
KP = np.array([[7000.0, -7000.0], [-7000.0, 7160.0]])  # roof spring 160 N/m
CP = np.array([[45.0, -45.0], [-45.0, 145.0]])  # roof damper 100 N·s/m
K_ROOF, C_ROOF, F0 = 160.0, 100.0, 120.0
PROFILE = SpeedProfile(V, RAMP_M)


@pytest.fixture(scope="module")
def line():
    return solve_equilibrium(simple_line(n_spans=5, h=0.5))


def _settings(alpha):
    return DynamicSettings(DT, 1e6, 0.0125, 1e-4, hht_alpha=alpha)


def _run(eq, alpha, extra, static_force=F0, monitor=None):
    pant = PantographInput("p", MP, CP, KP, static_force, 60.0)
    return simulate(
        eq.model,
        eq.dropper_reference_tension_N,
        eq.w_m,
        [pant],
        V,
        DURATION_S,
        _settings(alpha),
        monitor=monitor,
        travel_m=PROFILE.distance_m,
        extra_head_force_N=extra,
    )


def _extra(t):
    """A force that changes by up to 0.6 N a step: 30 N·(v/V)² plus a 4 Hz wobble of 25 N
    (25 N at the start: the static start must take it)."""
    ratio = PROFILE.velocity_m_s(t) / V
    return (30.0 * ratio**2 + 25.0 * np.cos(2 * np.pi * 4.0 * t))[:, None]


@pytest.mark.parametrize("alpha", [0.0, -0.1])
def test_momentum_balance_with_the_extra_force(line, alpha):
    t = step_times_s(DURATION_S, DT)
    e = _extra(t)[:, 0]
    rows = [(np.zeros(2), np.zeros(2), None)]

    def monitor(i, u, v, z, zv, F, dofs, force):
        rows.append((z.copy(), zv.copy(), F.sum()))

    sim = _run(line, alpha, _extra(t), F0, monitor)
    Fc = sim.series.contact_force_N[0]
    assert Fc[0] == pytest.approx(F0 + 25.0, rel=1e-12)  # the static start carries F0 + e(0)
    rows[0] = (rows[0][0], rows[0][1], Fc[0])
    z = np.array([r[0] for r in rows])
    zv = np.array([r[1] for r in rows])
    assert np.array_equal(np.array([r[2] for r in rows[1:]]), Fc[1:])
    G = F0 + e - Fc - K_ROOF * z[:, 1] - C_ROOF * zv[:, 1]
    assert abs(G[0]) < 1e-9 * F0  # the start is an equilibrium
    A = np.zeros_like(G)  # Σ m z̈: 0 at the start (at rest)
    A[1:] = (1.0 + alpha) * G[1:] - alpha * G[:-1]
    gam = HHTCoefficients.hht(DT, alpha).gamma
    momentum = zv @ np.diag(MP)
    balance = np.diff(momentum) - DT * ((1.0 - gam) * A[:-1] + gam * A[1:])
    lag = DT * gam * (1.0 + alpha) * np.abs(np.diff(e)).max()  # a force one step late
    assert lag > 1e-4  # the test can see it
    assert np.abs(balance).max() < 1e-9 * DT * np.abs(A).max() + 1e-12


@pytest.mark.parametrize("alpha", [0.0, -0.1])
def test_zero_extra_force_is_the_constant_force_path(line, alpha):
    """``e = 0`` adds exact zeros: the series is that of no extra force, to the bit."""
    t = step_times_s(DURATION_S, DT)
    a = _run(line, alpha, None).series.contact_force_N
    b = _run(line, alpha, np.zeros((t.size, 1))).series.contact_force_N
    assert np.array_equal(a, b)


def test_constant_extra_force_is_the_same_force_in_the_static_force(line):
    """HHT weights a constant ``E`` as ``(1 + α) E − α E = E``: moving 40 N from the static
    force into ``extra_head_force_N`` changes the contact force by round-off only (a weighting
    that forgot the ``−α`` part would miss by ``α E`` = 4 N)."""
    t = step_times_s(DURATION_S, DT)
    a = _run(line, -0.1, None).series.contact_force_N[0]
    b = _run(line, -0.1, np.full((t.size, 1), 40.0), F0 - 40.0).series.contact_force_N[0]
    assert np.abs(a - b).max() < 1e-9 * F0


def test_positions_follow_the_profile_and_the_inputs_are_checked(line):
    t = step_times_s(DURATION_S, DT)
    sim = _run(line, 0.0, None)
    x = sim.series.contact_x_m[0]
    assert np.array_equal(x, 60.0 + PROFILE.distance_m(t))
    with pytest.raises(ValueError, match="extra_head_force_N"):
        _run(line, 0.0, np.zeros((t.size - 1, 1)))
