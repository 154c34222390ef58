"""Physics of the dynamic solver against closed forms (docs/dynamic.md, "Physics tests").

* a constant force moving along a tensioned string: the analytic series of ``002_…`` eq. (3.8);
* the front of its wave travels at ``c = √(T/ρA)``;
* an undamped single-mass pantograph on a rigid line: ``cos ωt`` with the period error
  ``(ωΔt)²/12`` of Newmark's average acceleration;
* the discrete energy balance of the undamped linear system (exact for average acceleration);
* the contact law and the slack droppers hold exactly at the end of every step (no lag).
"""

import warnings
from dataclasses import replace

import numpy as np
import pytest
from builders import bare_span, catenary, simple_layout, simple_line

from ocl_sim.errors import SolverError
from ocl_sim.model.assemble import build_model
from ocl_sim.solve.dynamic import simulate
from ocl_sim.solve.equilibrium import solve_equilibrium
from ocl_sim.solve.line_system import LineSystem
from ocl_sim.solve.settings import DynamicSettings, PantographInput

T_N, MASS_KG_M, SPAN_M = 20000.0, 1.35, 100.0
C_M_S = np.sqrt(T_N / MASS_KG_M)


def _undamped(dt, kc=50_000.0, **kw):
    return DynamicSettings(
        time_step_s=dt,
        contact_stiffness_N_m=kc,
        rayleigh_alpha_per_s=0.0,
        rayleigh_beta_s=0.0,
        **kw,
    )


def _string_model(*, T=T_N, length=SPAN_M, h=0.5):
    return bare_span(length, h, T_cw=T, m_cw=MASS_KG_M, clamps=False)


def _series_3_8(x, t, F, v, c=C_M_S, m=MASS_KG_M, length=SPAN_M, n_terms=400):
    """002_… eq. (3.8): uplift of a string of length l under a force F moving at v from x = 0."""
    n = np.arange(1, n_terms + 1)[:, None]
    k = n * np.pi / length
    terms = np.sin(k * x) * (np.sin(k * v * t[None, :]) - v / c * np.sin(k * c * t[None, :]))
    return 2 * F * length / (m * np.pi**2 * (c**2 - v**2)) * (terms / n**2).sum(axis=0)


def _moving_force(probes_x_m, **settings):
    """A 100 N force (a light, soft pantograph head) crossing a 100 m string at c/2, the
    string's uplift probed at ``probes_x_m``; ``settings`` go to :func:`_undamped`."""
    model = _string_model()
    F, v, dt = 100.0, 0.5 * C_M_S, 2.5e-4
    head = PantographInput("force", np.array([[0.01]]), np.zeros((1, 1)), np.zeros((1, 1)), F, 0.0)
    cw = next(i for i, w in enumerate(model.wires) if w.role == "contact")
    sim = simulate(
        model,
        np.zeros(0),
        np.zeros(model.n_dof),
        [head],
        v,
        0.97 * SPAN_M / v,
        _undamped(dt, **settings),
        probes=[(f"x{x:g}", cw, x) for x in probes_x_m],
    )
    return sim, F, v


@pytest.fixture(scope="module")
def moving_force():
    return _moving_force((25.0, 50.0, 75.0))


def test_moving_force_on_a_string_matches_eq_3_8(moving_force):
    sim, F, v = moving_force
    s = sim.series
    # on average the force is the constant of eq. 3.8 (head of 10 g, no spring; it rattles on
    # the penalty spring where it crosses the kinks of the string under it)
    assert abs(s.contact_force_N[0].mean() - F) < 0.005 * F
    for k, x in enumerate(s.probe_x_m):
        exact = _series_3_8(x, s.time_s, F, v)
        err = np.abs(s.probe_displacement_m[k] - exact).max()
        assert err < 0.01 * np.abs(exact).max(), (x, err, np.abs(exact).max())


def test_wave_front_travels_at_c(moving_force):
    """Ahead of the load the string is at rest until the front, emitted at x = 0, t = 0, arrives
    at t = x/c (the load itself arrives only at x/v = 2x/c)."""
    sim, _, _ = moving_force
    s = sim.series
    k = 2  # x = 75 m
    y = np.abs(s.probe_displacement_m[k])
    peak = y.max()
    arrival = s.probe_x_m[k] / C_M_S
    assert y[s.time_s < 0.9 * arrival].max() < 0.01 * peak
    first = s.time_s[np.argmax(y > 0.05 * peak)]
    assert arrival <= first < arrival + 0.1 * arrival


def test_undamped_sdof_on_a_rigid_line():
    """A 20 kg head on the contact spring meets a 5 mm step of a rigid wire: z = Δ(1 − cos ωt)."""
    model = _string_model(T=1e10, length=250.0, h=0.25)
    cw = next(w for w in model.wires if w.role == "contact")
    step_x, step = 10.0, 5e-3
    w0 = np.zeros(model.n_dof)
    w0[cw.dof_w[cw.x_m >= step_x]] = step
    i = int(np.argmax(cw.x_m >= step_x))
    ramp_mid = 0.5 * (cw.x_m[i - 1] + cw.x_m[i])
    m, kc, dt, v, F0, x0 = 20.0, 5e4, 1e-3, 200.0, 400.0, 5.0
    head = PantographInput("sdof", np.array([[m]]), np.zeros((1, 1)), np.zeros((1, 1)), F0, x0)
    sim = simulate(model, np.zeros(0), w0, [head], v, 1.0, _undamped(dt, kc))
    s = sim.series
    omega = np.sqrt(kc / m)
    t_step = (ramp_mid - x0) / v
    after = s.time_s > t_step + 0.01
    z = s.pantograph_displacement_m[0][0][after]
    tau = s.time_s[after] - t_step
    exact = step * (1.0 - np.cos(omega * tau))
    # Newmark average acceleration: no amplitude error, period longer by (ωΔt)²/12
    phase_error = omega * tau[-1] * (omega * dt) ** 2 / 12.0
    assert np.abs(z - exact).max() < step * (1.5 * phase_error + 0.01)
    with_period_error = step * (1.0 - np.cos(omega * tau / (1.0 + (omega * dt) ** 2 / 12.0)))
    assert np.abs(z - with_period_error).max() < 0.3 * np.abs(z - exact).max() + 0.005 * step


def test_energy_balance_of_the_undamped_linear_system():
    """Average acceleration conserves the discrete energy: ΔE = Δu·(f₀ + f₁)/2 in every step."""
    model = simple_line(n_spans=5, h=0.5)
    eq = solve_equilibrium(model)
    settings = _undamped(1e-3)
    line = LineSystem.build(eq.model, settings)
    M, K, n = line.M, line.K, line.n
    Mp = np.diag([7.5, 9.0])
    Kp = np.array([[7000.0, -7000.0], [-7000.0, 7160.0]])
    pant = PantographInput("AC", Mp, np.zeros((2, 2)), Kp, 150.0, 60.0)
    rows = []

    def monitor(i, u, v, z, zv, F, dofs, force):
        f = np.zeros(n + 1)
        np.add.at(f, dofs, force)
        fp = np.zeros(2)
        fp[0] = 150.0 - F.sum()
        rows.append((u.copy(), v.copy(), z.copy(), zv.copy(), f[:n], fp))

    simulate(eq.model, eq.dropper_tension_N, eq.w_m, [pant], 70.0, 0.6, settings, monitor=monitor)

    def energy(u, v, Mx, Kx):
        return 0.5 * v @ (Mx @ v) + 0.5 * u @ (Kx @ u)

    worst = 0.0
    scale = max(energy(r[0], r[1], M, K) for r in rows)
    for a, b in zip(rows, rows[1:], strict=False):
        d_line = energy(b[0], b[1], M, K) - energy(a[0], a[1], M, K)
        w_line = (b[0] - a[0]) @ (a[4] + b[4]) / 2
        d_pant = energy(b[2], b[3], Mp, Kp) - energy(a[2], a[3], Mp, Kp)
        w_pant = (b[2] - a[2]) @ (a[5] + b[5]) / 2
        worst = max(worst, abs(d_line - w_line), abs(d_pant - w_pant))
    assert worst < 1e-9 * scale


def _soft_line():
    """Six 55 m spans of a soft line (15 kN / 12 kN), in its equilibrium."""
    cat = catenary(T_cw=15000.0, T_mw=12000.0, m_cw=1.35, m_mw=1.08, EI_cw=180.0, arm_kg_m=0.73)
    return solve_equilibrium(build_model([simple_layout(6)], cat, max_element_length_m=0.5))


def _light_pantograph():
    """A light three-mass pantograph pressed up with 25 N, starting at x = 30 m."""
    Mp = np.diag([4.0, 9.0, 6.0])
    Kp = np.array([[7000.0, -7000.0, 0.0], [-7000.0, 22500.0, -15500.0], [0.0, -15500.0, 15660.0]])
    Cp = np.array([[45.0, -45.0, 0.0], [-45.0, 45.1, -0.1], [0.0, -0.1, 100.1]])
    return PantographInput("light", Mp, Cp, Kp, 25.0, 30.0)


@pytest.fixture(scope="module")
def losing_contact():
    """A light pantograph pressed with 25 N at 300 km/h on a soft line: it loses contact and
    lifts the line enough to slacken droppers."""
    eq = _soft_line()
    cw = next(i for i, w in enumerate(eq.model.wires) if w.role == "contact")
    settings = DynamicSettings(1e-3, 50_000.0, 0.0125, 1e-4)
    sim = simulate(
        eq.model,
        eq.dropper_tension_N,
        eq.w_m,
        [_light_pantograph()],
        300 / 3.6,
        3.2,
        settings,
        support_points=[("S", cw, 110.0)],
    )
    return sim, settings


def test_contact_loss_and_slack_droppers_occur(losing_contact):
    sim, _ = losing_contact
    F = sim.series.contact_force_N[0]
    assert np.any(F == 0.0), "no contact loss: the test case lost its purpose"
    assert sim.slack_droppers.max() > 0, "no slack dropper: the test case lost its purpose"
    assert np.all(F >= 0.0)


def test_contact_law_holds_exactly_at_every_step(losing_contact):
    """F = k·max(0, H − W) with head and wire heights of the same (end-of-step) state."""
    sim, settings = losing_contact
    s = sim.series
    gap = s.head_height_m[0] - s.contact_point_height_m[0]
    F = s.contact_force_N[0]
    in_contact = F > 0.0
    # while in contact the contact point height is the wire's: F = k (H − W)
    expected = settings.contact_stiffness_N_m * np.maximum(gap, 0.0)
    assert np.allclose(F[in_contact], expected[in_contact], rtol=1e-9, atol=1e-9)
    # while contact is lost the head is below (or at) the wire
    wire = s.contact_force_wire_N[0]
    assert np.all(wire[:, ~in_contact] == 0.0)


def test_start_off_the_line_is_a_solver_error():
    model = _string_model()
    head = PantographInput("h", np.eye(1), np.zeros((1, 1)), np.zeros((1, 1)), 100.0, -50.0)
    with pytest.raises(SolverError, match="no contact wire"):
        simulate(model, np.zeros(0), np.zeros(model.n_dof), [head], 10.0, 0.01, _undamped(1e-3))


def test_hht_follows_eq_3_8_and_damps_a_coarsely_resolved_oscillation():
    """HHT-α (α = −0.1): the string still follows eq. 3.8 (its low modes are barely damped),
    while an oscillation resolved with ωΔt = 0.5 decays (average acceleration keeps it)."""
    sim, F, v = _moving_force((50.0,), hht_alpha=-0.1)
    s = sim.series
    exact = _series_3_8(50.0, s.time_s, F, v)
    assert np.abs(s.probe_displacement_m[0] - exact).max() < 0.02 * np.abs(exact).max()

    rigid = _string_model(T=1e10, length=250.0, h=0.25)
    wire = next(w for w in rigid.wires if w.role == "contact")
    w0 = np.zeros(rigid.n_dof)
    w0[wire.dof_w[wire.x_m >= 10.0]] = 5e-3
    head = PantographInput(
        "sdof", np.array([[20.0]]), np.zeros((1, 1)), np.zeros((1, 1)), 400.0, 5.0
    )
    ratio = {}
    for alpha in (0.0, -0.1):
        z = simulate(
            rigid, np.zeros(0), w0, [head], 80.0, 2.7, _undamped(0.01, hht_alpha=alpha)
        ).series.pantograph_displacement_m[0][0]
        ratio[alpha] = np.ptp(z[220:260]) / np.ptp(z[20:60])
    assert ratio[0.0] == pytest.approx(1.0, abs=0.01)
    # HHT's spectral radius at ωΔt = 0.5 over the 200 steps between the windows
    assert ratio[-0.1] == pytest.approx(_hht_spectral_radius(-0.1, 0.5) ** 200, rel=0.02)


def _hht_spectral_radius(alpha, omega_dt):
    """Spectral radius of HHT-α for an undamped oscillator (state u, Δt·v, Δt²·a)."""
    beta, gamma, w2 = (1 - alpha) ** 2 / 4, 0.5 - alpha, omega_dt**2
    A = np.array([[(1 + alpha) * w2, 0, 1], [1, 0, -beta], [0, 1, -gamma]])
    B = np.array([[alpha * w2, 0, 0], [1, 1, 0.5 - beta], [0, 1, 1 - gamma]])
    return np.abs(np.linalg.eigvals(np.linalg.solve(A, B))).max()


def test_droppers_as_stiff_in_compression_never_go_slack():
    """``solver.dropper_slack: false`` (k_compression = k_tension): the same light pantograph
    that slackens droppers on tension-only droppers leaves every dropper linear."""
    eq = _soft_line()
    d = eq.model.droppers
    taut = replace(eq.model, droppers=replace(d, stiffness_compression_N_m=d.stiffness_tension_N_m))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no division by a zero compliance
        sim = simulate(
            taut,
            eq.dropper_tension_N,
            eq.w_m,
            [_light_pantograph()],
            300 / 3.6,
            3.2,
            DynamicSettings(1e-3, 50_000.0, 0.0125, 1e-4),
        )
    assert sim.slack_droppers.max() == 0
    assert np.all(np.isfinite(sim.series.contact_force_N))
