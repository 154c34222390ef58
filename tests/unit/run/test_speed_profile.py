"""``operation.speed_profile`` through the run layer (docs/dynamic.md, "Speed profile"): a start
from standstill on the short 10-span copy of annexA_id1 (coarse mesh and step, a few seconds),
its plan, its forces and its post-processing; a ``constant`` profile is no profile at all."""

import numpy as np
import pytest
from builders import short_scenario_text

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ModelError
from ocl_sim.model.compile import compile_model
from ocl_sim.model.pantograph import pantograph_matrices
from ocl_sim.post.uplift import passage_times_s
from ocl_sim.run.plan import TAIL_S, aerodynamic_ramp_forces_N, pantograph_inputs, plan_run
from ocl_sim.run.postprocess import postprocess
from ocl_sim.run.prepare import prepare, simulate_scenario
from ocl_sim.solve.dynamic import step_times_s

F_S, C_AERO, SPEED_KMH = 100.0, 0.000845, 275.0  # the law of 004_… section 4
AERO_N = C_AERO * SPEED_KMH**2  # 63.9 N at full speed
RAMP_M = 110.0  # two spans; the leading pantograph runs 192.5 m before the section (220 m)
COARSE_SOLVER = (
    "solver: {element_length_m: 1.0, time_step_s: 0.002, contact_stiffness_N_m: 1000000, "
    "damping: {alpha_per_s: 0.0125, beta_s: 0.0001}}"
)


def _scenario(tmp_path, profile: str | None, force: str | None = None, name: str = "s"):
    text = short_scenario_text("short_ramp", static=False)
    solver = next(line for line in text.splitlines() if line.startswith("solver:"))
    text = text.replace(solver, COARSE_SOLVER)
    if force is None:
        force = f"{{kind: aerodynamic, static_force_N: {F_S}, coefficient_N_h2_km2: {C_AERO}}}"
    text = text.replace("{kind: mean, mean_contact_force_N: 143}", force)
    if profile is not None:
        text = text.replace("  train:\n", f"  speed_profile: {profile}\n  train:\n")
    path = tmp_path / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    return load_scenario(path).scenario


@pytest.fixture(scope="module")
def ramp(tmp_path_factory):
    sc = _scenario(tmp_path_factory.mktemp("ramp"), f"{{kind: ramp, distance_m: {RAMP_M}}}")
    prep = prepare(sc)
    return prep, simulate_scenario(prep).series


def test_the_plan_includes_the_ramp(ramp, tmp_path):
    prep, _ = ramp
    plan, v = prep.plan, SPEED_KMH / 3.6
    constant = plan_run(prep.equilibrium.model, _scenario(tmp_path, None, name="plain"))
    assert plan.ramp_distance_m == RAMP_M and constant.ramp_distance_m == 0.0
    assert plan.x0_m == constant.x0_m and plan.run_in_m == constant.run_in_m
    # the ramp lags the constant speed by D: the run lasts D/V longer, and ends as before
    assert plan.duration_s == pytest.approx(constant.duration_s + RAMP_M / v, rel=1e-12)
    lead = plan.profile.distance_m(plan.duration_s - TAIL_S) + plan.x0_m[0]
    assert lead == pytest.approx(plan.section_m[1], rel=1e-12)
    assert plan.end_clearance_m == pytest.approx(constant.end_clearance_m, rel=1e-9)
    # the run-in advisory counts the run-in at full speed: 192.5 − 110 = 82.5 m
    assert plan.full_speed_run_in_m[0] == pytest.approx(82.5)
    note = next(a for a in plan.advisories if a.startswith("short run-in"))
    assert "runs 82 m (1.5 spans of 55 m) at full speed, after the ramp of 110 m, before" in note


def test_a_ramp_into_the_section_is_refused(tmp_path):
    sc = _scenario(tmp_path, "{kind: ramp, distance_m: 200}")
    with pytest.raises(ModelError, match="ramp shorter than 192 m") as err:
        plan_run(compile_model(sc), sc)
    assert "later section" in str(err.value)


def test_the_start_is_at_standstill_under_the_static_force(ramp):
    prep, s = ramp
    x = s.contact_x_m[0]
    assert x[0] == prep.plan.x0_m[0] and np.all(np.diff(x) > 0.0)
    assert x[1] - x[0] < 1e-6  # v(Δt) = V·10(Δt/T)³: standstill
    # the static start: the head carries static_force_N, the contact force is exactly it
    assert s.contact_force_N[0, 0] == pytest.approx(F_S, rel=1e-9)


def test_mean_force_after_the_ramp_is_static_plus_aerodynamic(ramp):
    """In the section the speed is constant, so the head carries F_S + c·V² (+ round-off).
    The contact force differs from it only by what the chain keeps: summed over its stages
    (internal springs and dampers cancel) ``F_c = F_S + c·V² − k_r z_L − c_r ż_L − Σ m z̈``, and
    over the section ``[a, b]`` (trapezoidal mean, exact for Newmark's average acceleration,
    whose velocity update is the trapezoidal rule of the accelerations)

        ⟨F_c⟩ = F_S + c·V² − k_r ⟨z_L⟩ − (c_r Δz_L + ΔΠ) / (t_b − t_a),   Π = Σ m ż.

    So the mean may miss F_S + c·V² by the roof spring's force at the mean position of the
    lowest stage and by the change of the chain's momentum (and of the roof damper's
    displacement) over the section, no more. The velocities come from the recorded positions:
    Newmark gives ``ż_{n+1} = 2 (z_{n+1} − z_n)/Δt − ż_n`` exactly, from ``ż_0 = 0``."""
    prep, s = ramp
    spec = prep.scenario.pantographs["AC"]
    M, C, K = pantograph_matrices(spec)
    m, k_r, c_r = np.diag(M), K.sum(axis=0)[-1], C.sum(axis=0)[-1]
    assert k_r == 160.0 and c_r == 100.0
    lo, hi = prep.plan.section_m
    sel = np.flatnonzero((s.contact_x_m[0] >= lo) & (s.contact_x_m[0] <= hi))
    a, b = sel[0], sel[-1]
    t, dt = s.time_s, s.dt_s
    z = s.pantograph_displacement_m[0]  # stages head first: z[-1] is the lowest
    zv = np.zeros_like(z)
    for n in range(b):
        zv[:, n + 1] = 2.0 * (z[:, n + 1] - z[:, n]) / dt - zv[:, n]
    span_s = t[b] - t[a]
    mean = np.trapezoid(s.contact_force_N[0, a : b + 1], t[a : b + 1]) / span_s
    roof = k_r * np.trapezoid(z[-1, a : b + 1], t[a : b + 1]) / span_s
    inertia = (c_r * (z[-1, b] - z[-1, a]) + m @ (zv[:, b] - zv[:, a])) / span_s
    allowed = abs(roof) + abs(inertia)
    assert allowed < 0.25 * AERO_N  # the check can see a missing or halved aerodynamic force
    assert abs(mean - (F_S + AERO_N)) <= allowed + 1e-6
    assert mean == pytest.approx(F_S + AERO_N - roof - inertia, abs=1e-6)  # the balance itself


def test_postprocessing_sees_a_constant_speed_in_the_section(ramp):
    prep, s = ramp
    plan = prep.plan
    (res,) = postprocess(s, prep.scenario, prep.equilibrium.model, plan)
    assert res["uplift_at_supports"] and np.isfinite(res["max_uplift_support_mm"])
    x_sup = np.array([u["x_m"] for u in res["uplift_at_supports"]])
    passage = passage_times_s(
        x_sup,
        plan.distances_m,
        plan.speed_m_s,
        leading_x0_m=plan.leading_x0_m,
        ramp_distance_m=plan.ramp_distance_m,
    )[0]
    crossing = np.interp(x_sup, s.contact_x_m[0], s.time_s)  # when the head is there
    assert np.allclose(passage, crossing, rtol=0.0, atol=1e-9)
    with pytest.raises(ValueError, match="within the speed ramp"):
        passage_times_s(
            [plan.x0_m[0] + 10.0],
            plan.distances_m,
            plan.speed_m_s,
            leading_x0_m=plan.leading_x0_m,
            ramp_distance_m=plan.ramp_distance_m,
        )


def test_constant_profile_is_no_profile(tmp_path):
    """``{kind: constant}`` is the default: the same plan and the same force series, to the bit."""
    plain = prepare(_scenario(tmp_path, None, name="plain"))
    const = prepare(_scenario(tmp_path, "{kind: constant}", name="constant"))
    assert plain.scenario.operation.speed_profile is None
    assert const.scenario.operation.speed_profile.kind == "constant"
    assert const.plan == plain.plan
    a = simulate_scenario(plain).series
    b = simulate_scenario(const).series
    assert np.array_equal(a.contact_force_N, b.contact_force_N)
    assert np.array_equal(a.contact_x_m, b.contact_x_m)


def test_forces_of_a_ramp_by_kind(tmp_path):
    """At standstill the head carries the force at v = 0: ``static_force_N`` for
    ``aerodynamic`` (then + c·v(t)² per step), the target's uplift, constant, for ``mean``."""
    aero = _scenario(tmp_path, f"{{kind: ramp, distance_m: {RAMP_M}}}", name="aero")
    mean = _scenario(
        tmp_path,
        f"{{kind: ramp, distance_m: {RAMP_M}}}",
        "{kind: mean, mean_contact_force_N: 143}",
        name="mean",
    )
    for sc, static, aero_N in ((aero, F_S, AERO_N), (mean, 143.0, 0.0)):
        plan = plan_run(compile_model(sc), sc)
        (pant,) = pantograph_inputs(sc, plan)
        assert pant.static_force_N == pytest.approx(static, rel=1e-12)
        t = step_times_s(plan.duration_s, 0.002)
        extra = aerodynamic_ramp_forces_N(sc, plan, t)
        if not aero_N:
            assert extra is None
            continue
        v = plan.profile.velocity_m_s(t)
        assert extra.shape == (t.size, 1) and extra[0, 0] == 0.0
        assert np.allclose(extra[:, 0], C_AERO * (3.6 * v) ** 2, rtol=1e-12)
        after = t >= plan.profile.ramp_time_s
        assert np.all(extra[after, 0] == AERO_N)
