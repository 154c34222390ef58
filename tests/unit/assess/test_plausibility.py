"""Physical plausibility (issue 13, item 2): located errors before anything runs, advisories in
the plan, the result sanity check behind the ``untrustworthy`` verdict; the shipped scenarios
get none of them (compile and plan only, no simulation)."""

import json
import math
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from builders import pantograph_dict

from ocl_sim.assess import advisories as adv
from ocl_sim.assess import memory as mem
from ocl_sim.assess import plausibility as pz
from ocl_sim.assess import quantities as qty
from ocl_sim.assess import result_sanity as rs
from ocl_sim.assess.checks import UNTRUSTWORTHY, verdict
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError
from ocl_sim.model.compile import compile_model
from ocl_sim.paths import scenarios_dir
from ocl_sim.report.text import report_text
from ocl_sim.run.plan import plan_run
from ocl_sim.run.prepare import prepare
from ocl_sim.run.run import RunResult
from ocl_sim.run.summary import build_summary
from ocl_sim.spec.rules import scenario_problems

SHIPPED = sorted(p.stem for p in scenarios_dir().glob("*.yaml"))
REFERENCE = Path(__file__).resolve().parents[2] / "reference" / "validation.json"
LOCATED = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<path>[^:]+): (?P<msg>.+)$")
GIB = 2**30


@pytest.fixture
def write(tmp_path, short_scenario_factory):
    """Write the short scenario with text replacements; return its path."""

    def _write(*pairs: tuple[str, str], name: str = "case") -> Path:
        text = short_scenario_factory()
        for old, new in pairs:
            assert old in text, old
            text = text.replace(old, new)
        path = tmp_path / f"{name}.yaml"
        path.write_text(text, encoding="utf-8")
        return path

    return _write


def _errors(path: Path) -> list[tuple[str, str]]:
    """``(field path, message)`` of each located error of ``load_scenario``."""
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    out = []
    for line in info.value.messages:
        m = LOCATED.match(line)
        assert m, f"not located: {line}"
        out.append((m["path"], m["msg"]))
    return out


SOLVER = "solver: {include:"


def _solver(**fields) -> tuple[str, str]:
    inner = ", ".join(f"{k}: {v}" for k, v in fields.items())
    return SOLVER, f"solver: {{{inner}, include:"


@pytest.fixture(autouse=True)
def big_machine(monkeypatch):
    """A machine of 16 GiB unless a test says otherwise (the check reads the host)."""
    monkeypatch.setattr(mem, "machine_memory_bytes", lambda: 16 * GIB)


# -- located errors -------------------------------------------------------------------------------
def test_the_short_scenario_is_plausible(write):
    load_scenario(write())


@pytest.mark.parametrize("speed", [460, 500])
def test_speed_at_or_above_the_wave_speed_is_a_located_error(write, speed):
    """c = √(22000/1.35) = 127.66 m/s = 459.6 km/h on the Annex A AC simple line."""
    ((path, msg),) = _errors(write(("speed_kmh: 275", f"speed_kmh: {speed}")))
    assert path == "operation.speed_kmh"
    assert "459.6 km/h" in msg and "wave speed" in msg


def test_speed_just_below_the_wave_speed_is_not_an_error(write):
    load_scenario(write(("speed_kmh: 275", "speed_kmh: 459")))


@pytest.mark.parametrize("dt", ["0.05", "0.1", "1", "100"])
def test_time_steps_of_the_issue_are_located_errors(write, dt):
    errors = _errors(write(_solver(time_step_s=dt)))
    paths = {p for p, _ in errors}
    assert "solver.time_step_s" in paths and "analysis.filter.cutoff_Hz" in paths
    (nyquist,) = [m for p, m in errors if p == "solver.time_step_s" and "Nyquist" in m]
    assert f"{0.5 / float(dt):.3g} Hz" in nyquist and "0-20 Hz" in nyquist


def test_largest_time_step_for_20_hz(write):
    """Nyquist 1/(2Δt) must exceed 20 Hz: 24 ms passes (20.8 Hz), 25 ms does not."""
    load_scenario(write(_solver(time_step_s="0.024")))
    assert "solver.time_step_s" in {p for p, _ in _errors(write(_solver(time_step_s="0.025")))}


def test_cutoff_at_or_above_nyquist_is_a_located_error(write):
    ((path, msg),) = _errors(write(("cutoff_Hz: 20", "cutoff_Hz: 500")))
    assert path == "analysis.filter.cutoff_Hz" and "500 Hz" in msg
    load_scenario(write(("cutoff_Hz: 20", "cutoff_Hz: 499")))


def test_band_above_nyquist_is_a_located_error(write):
    analysis = "  filter: {kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}\n"
    band = analysis + "  bands: [{low_Hz: 0, high_Hz: 5}, {low_Hz: 100, high_Hz: 600}]\n"
    ((path, msg),) = _errors(write((analysis, band)))
    assert path == "analysis.bands[1].high_Hz" and "100-600 Hz" in msg


def test_travel_per_step_beyond_the_shortest_dropper_bay_is_a_located_error(write):
    """Droppers 1 m from the supports: 1.53 m per 20 ms step at 275 km/h passes a bay."""
    table = (
        "uniform: {n_spans: 10}",
        "uniform: {n_spans: 10, droppers: {positions_m: [1.0, 27.5, 54.0], "
        "presag_mm: [0, 55, 0], stiffness_tension_N_m: [197000, 269000, 197000]}}",
    )
    errors = _errors(write(table, _solver(time_step_s="0.02")))
    ((path, msg),) = errors
    assert path == "solver.time_step_s"
    assert "1.53 m per time step" in msg and "shortest dropper bay" in msg and "(1 m" in msg
    load_scenario(write(table, _solver(time_step_s="0.01")))  # 0.76 m per step


def test_holding_points_spacing_of_the_annex_a_line():
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario
    assert qty.holding_points_spacing_m(sc) == pytest.approx(4.5)  # support to dropper 1


def test_a_million_newtons_is_a_located_error_not_a_column_cache_crash(write):
    force = ("mean_contact_force_N: 143", "mean_contact_force_N: 1000000")
    ((path, msg),) = _errors(write(force))
    assert path == "operation.train[0].force.mean_contact_force_N"
    assert "small-slope" in msg and "29186 N" in msg


def test_force_limit_is_the_twenty_percent_linearisation_error():
    """At the limit, the small-slope force 2Ts exceeds the true 2Ts/√(1+s²) by exactly 20 %."""
    s = pz.MAX_WIRE_SLOPE
    assert math.sqrt(1 + s**2) - 1 == pytest.approx(pz.FORCE_LINEARISATION_TOLERANCE)
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario
    limit = 2 * 22000 * s
    train = sc.operation.train
    for f, n in ((limit * 0.999, 0), (limit * 1.001, 2)):
        op = sc.operation.model_copy(
            update={
                "train": [
                    p.model_copy(
                        update={"force": p.force.model_copy(update={"mean_contact_force_N": f})}
                    )
                    for p in train
                ]
            }
        )
        assert len(pz.contact_force_problems(sc.model_copy(update={"operation": op}))) == n


def test_non_positive_aerodynamic_force_is_a_located_error(write):
    aero = (
        "force: {kind: mean, mean_contact_force_N: 143}",
        "force: {kind: aerodynamic, static_force_N: 70, coefficient_N_h2_km2: -0.01}",
    )
    ((path, msg),) = _errors(write(aero))
    assert path == "operation.train[0].force" and "-686.2 N" in msg and "positive" in msg


def test_fine_mesh_beyond_the_machine_memory_is_a_located_error(write):
    ((path, msg),) = _errors(write(_solver(element_length_m="0.001")))
    assert path == "solver.element_length_m"
    assert "GiB" in msg and "DOFs" in msg and "this machine has 16.0 GiB" in msg
    assert "whole columns" in msg  # the column cache widened to the whole line


def test_ten_thousand_spans_beyond_the_machine_memory_is_a_located_error(write, monkeypatch):
    # an 8-GiB machine: with the supports' histories kept over windows (history_window_m) the
    # 550-km line needs the model's DOFs and the per-step records, about 13 GiB
    monkeypatch.setattr(mem, "machine_memory_bytes", lambda: 8 * GIB)
    ((path, msg),) = _errors(write(("uniform: {n_spans: 10}", "uniform: {n_spans: 10000}")))
    assert path == "catenary.uniform.n_spans"
    assert "550 km of line" in msg and "time steps" in msg


def test_memory_rule_uses_the_machine_memory(write, monkeypatch):
    path = write(("uniform: {n_spans: 10}", "uniform: {n_spans: 10000}"))
    monkeypatch.setattr(mem, "machine_memory_bytes", lambda: 4096 * GIB)
    load_scenario(path)
    monkeypatch.setattr(mem, "machine_memory_bytes", lambda: None)  # unknown: not checked
    load_scenario(path)


def test_real_machine_memory_function_returns_bytes(monkeypatch):
    monkeypatch.undo()
    n = mem.machine_memory_bytes()
    assert n is None or n > 2**28


def test_empty_tension_lengths_is_a_located_error_not_a_traceback(write):
    ((path, msg),) = _errors(
        write(("uniform: {n_spans: 10}", "uniform: null\n  tension_lengths: []"))
    )
    assert path == "catenary.tension_lengths" and "at least one" in msg


def test_intermediate_support_with_the_messenger_at_the_contact_wire_is_an_error():
    sc = load_scenario(scenarios_dir() / "annexB1.yaml").scenario
    tl = sc.catenary.tension_lengths[0]
    bad = tl.supports[2].model_copy(update={"mw_height_m": tl.supports[2].cw_height_m})
    tls = [tl.model_copy(update={"supports": [*tl.supports[:2], bad, *tl.supports[3:]]})]
    cat = sc.catenary.model_copy(update={"tension_lengths": tls + sc.catenary.tension_lengths[1:]})
    problems = scenario_problems(sc.model_copy(update={"catenary": cat}))
    assert [loc for loc, _ in problems] == [
        ("catenary", "tension_lengths", 0, "supports", 2, "mw_height_m")
    ]


# -- the estimate ---------------------------------------------------------------------------------
@pytest.mark.parametrize("name", SHIPPED)
def test_memory_estimate_matches_the_model_and_the_plan(name):
    """DOFs within 10 % of the compiled model, steps within 0.1 % of the plan; under 0.5 GiB."""
    sc = load_scenario(scenarios_dir() / f"{name}.yaml").scenario
    model = compile_model(sc)
    plan = plan_run(model, sc)
    est = mem.memory_estimate(sc)
    assert est.n_dof == pytest.approx(model.n_dof, rel=0.10)
    assert est.n_steps == pytest.approx(plan.duration_s / sc.solver.time_step_s, rel=1e-3)
    assert not est.full_width_columns
    assert est.total_bytes < 0.5 * GIB
    assert mem.memory_problems(sc, available_bytes=GIB) == []


def test_column_window_is_predicted_wide_only_for_fine_meshes_or_long_steps():
    """Windows the solver chose on the short line (0.05 m: 384–768 DOFs at 1 ms; 0.5 m at
    20 ms: 512–1024 DOFs) exceed its 192–256-entry slots; the defaults fit."""
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario

    def wide(**solver):
        s = sc.model_copy(update={"solver": sc.solver.model_copy(update=solver)})
        return mem.memory_estimate(s).full_width_columns

    assert not wide()
    assert wide(element_length_m=0.05)
    assert wide(time_step_s=0.02)


# -- advisories -----------------------------------------------------------------------------------
@pytest.mark.parametrize("name", SHIPPED)
def test_no_shipped_scenario_gets_a_plausibility_advisory_or_error(name):
    sc = load_scenario(scenarios_dir() / f"{name}.yaml").scenario  # no located error
    assert pz.plausibility_problems(sc) == []
    model = compile_model(sc)
    assert np.isfinite(model.droppers.stiffness_tension_N_m).all()  # the dropper rule looked
    assert adv.plan_advisories(model, sc) == ()
    plan = plan_run(model, sc)
    assert not [a for a in plan.advisories if not a.startswith(("short run-in", "coarse"))]


def _at_speed(sc, kmh):
    return sc.model_copy(update={"operation": sc.operation.model_copy(update={"speed_kmh": kmh})})


def test_speed_above_seven_tenths_of_c_is_an_advisory_in_the_plan():
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario
    model = compile_model(sc)
    assert adv.speed_advisories(_at_speed(sc, 320)) == ()  # v/c 0.696 (combination 2)
    fast = _at_speed(sc, 330)
    (note,) = adv.speed_advisories(fast)
    assert "0.718 of c" in note and "459.6 km/h" in note and "0.7 c (322 km/h)" in note
    assert note in plan_run(model, fast).advisories


def test_estimated_uplift_is_below_the_annex_a_elasticity():
    """F L/(4 ΣT) at v = 0: 0.362 mm/N, Table A.2's mid-span elasticity is 0.400 mm/N."""
    sc = _at_speed(load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario, 1e-9)
    assert adv.estimated_uplift_m(sc, 1.0) * 1e3 == pytest.approx(55 / (4 * 38000) * 1e3)
    assert adv.estimated_uplift_m(sc, 1.0) * 1e3 < 0.400


def test_force_lifting_the_wire_above_the_system_height_is_an_advisory(write):
    path = write(("mean_contact_force_N: 143", "mean_contact_force_N: 5000"))
    sc = load_scenario(path).scenario  # valid: an advisory, not an error
    (note,) = adv.uplift_advisories(sc)
    assert "5000 N" in note and "2.82 m" in note and "1.20 m" in note
    assert note in plan_run(compile_model(sc), sc).advisories
    assert adv.uplift_advisories(load_scenario(write(name="ok")).scenario) == ()


def test_dropper_bound_is_the_ten_percent_elasticity_rise():
    """At k_min the dropper raises the local compliance by exactly 10 % (Table 1)."""
    tc, tu, s1, s2 = 22000.0, 16000.0, 5.75, 5.75
    k = adv.dropper_stiffness_min_N_m(tc, tu, s1, s2)
    a, b = tc * (1 / s1 + 1 / s2), tu * (1 / s1 + 1 / s2)
    assert (a + b) / (a + k * b / (k + b)) == pytest.approx(1.1)
    assert k == pytest.approx(20.2e3, rel=0.01)
    assert adv.dropper_stiffness_min_N_m(22000.0, 2000.0, 5.0, 5.0) == 0.0  # weak upper wire


def test_soft_droppers_get_an_advisory():
    sc = load_scenario(scenarios_dir() / "annexA_id1.yaml").scenario
    model = compile_model(sc)
    d = model.droppers
    soft = replace(model, droppers=replace(d, stiffness_tension_N_m=np.full(d.count, 1e-6)))
    (note,) = adv.dropper_stiffness_advisories(soft)
    assert note.startswith(f"{d.count} dropper(s) far softer") and "1e-06 N/m" in note
    assert note in plan_run(soft, sc).advisories
    # the shipped droppers are 8.6 times stiffer than needed at least (197 kN/m vs 23 kN/m)
    stiff = replace(model, droppers=replace(d, stiffness_tension_N_m=d.stiffness_tension_N_m / 8))
    assert adv.dropper_stiffness_advisories(stiff) == ()


# -- result sanity --------------------------------------------------------------------------------
def _reference_results(case: dict) -> list[dict]:
    """The pinned per-pantograph results of tests/reference/validation.json as postprocess's."""
    out = []
    for p in case["pantographs"]:
        r = dict(p)
        r["uplift_at_supports"] = [
            {"support": u["support"], "x_m": 0.0, "uplift_mm": u["uplift_mm"]}
            for u in p.get("uplift_at_supports_mm", [])
        ]
        out.append(r)
    return out


@pytest.mark.parametrize("name", SHIPPED)
def test_pinned_results_of_the_shipped_scenarios_are_trustworthy(name):
    case = json.loads(REFERENCE.read_text(encoding="utf-8"))["cases"][name]
    model = compile_model(load_scenario(scenarios_dir() / f"{name}.yaml").scenario)
    results = _reference_results(case)
    assert all(r["uplift_at_supports"] for r in results)
    assert rs.result_sanity_reasons(results, model) == []


@pytest.fixture(scope="module")
def short_model(tmp_path_factory, short_scenario_factory):
    path = tmp_path_factory.mktemp("s") / "short.yaml"
    path.write_text(short_scenario_factory(), encoding="utf-8")
    return compile_model(load_scenario(path).scenario)


def _result(uplift_mm=45.0, loss=0.0, **kw):
    return {
        "index": 1,
        "mean_N": 143.0,
        "std_N": 33.0,
        "contact_loss_pct": loss,
        "contact_loss_unfiltered_pct": 30.0,  # chatter above 20 Hz does not count
        "uplift_at_supports": [{"support": "uniform/5", "x_m": 220.0, "uplift_mm": uplift_mm}],
        **kw,
    }


def test_uplift_above_the_system_height_is_untrustworthy(short_model):
    assert rs.result_sanity_reasons([_result(1199.0)], short_model) == []
    (reason,) = rs.result_sanity_reasons([_result(7197.0)], short_model)
    assert "7197 mm at support uniform/5" in reason and "(1200 mm)" in reason


def test_contact_loss_beyond_the_bound_is_untrustworthy(short_model):
    assert rs.CONTACT_LOSS_BOUND_PCT == pytest.approx(15.866, abs=1e-3)  # 100·Φ(−1)
    assert rs.result_sanity_reasons([_result(loss=15.0)], short_model) == []
    (reason,) = rs.result_sanity_reasons([_result(loss=23.0)], short_model)
    assert "23.0 %" in reason


def test_non_finite_result_is_untrustworthy(short_model):
    (reason,) = rs.result_sanity_reasons([_result(std_N=float("nan"))], short_model)
    assert "std_N" in reason


# -- the verdict ----------------------------------------------------------------------------------
PASSED = [
    {
        "quantity": "sigma_N",
        "pantograph": 1,
        "value": 33.0,
        "shown": 33.0,
        "lower": 31.9,
        "upper": 34.8,
        "passed": True,
        "passed_strict": True,
        "clause": "A.4, Table A.6",
    }
]


def test_untrustworthy_overrides_pass_and_fail():
    assert verdict(PASSED) == "pass"
    assert verdict(PASSED, reasons=["x"]) == UNTRUSTWORTHY == "untrustworthy"
    assert verdict([], reasons=["x"], strict=True) == "untrustworthy"


@pytest.fixture(scope="module")
def short_prep(tmp_path_factory, short_scenario_factory):
    path = tmp_path_factory.mktemp("p") / "short.yaml"
    path.write_text(short_scenario_factory(), encoding="utf-8")
    loaded = load_scenario(path)
    return loaded, prepare(loaded.scenario)


def _fake_result(uplift_mm: float) -> dict:
    # a whole pantographs entry: build_summary checks it against the results contract
    ups = [{"support": "uniform/5", "x_m": 220.0, "uplift_mm": uplift_mm}]
    return pantograph_dict(1, contact_loss_pct=0.0, uplift_at_supports=ups)


@pytest.mark.parametrize(
    ("uplift_mm", "verdict", "code"), [(45.0, "pass", 0), (7197.0, "untrustworthy", 3)]
)
def test_summary_verdict_and_exit_status(short_prep, uplift_mm, verdict, code):
    loaded, prep = short_prep
    summary = build_summary(loaded, prep, [_fake_result(uplift_mm)], PASSED, [143.0], 1)
    assert summary.verdict == summary.verdict_strict == verdict
    assert summary.trustworthy is (verdict != "untrustworthy")
    assert len(summary.untrustworthy_reasons) == (verdict == "untrustworthy")
    result = RunResult(Path("."), summary, None, None, 1)
    assert result.exit_code == code
    text = report_text(summary)
    assert f"verdict: {verdict}" in text
    assert ("untrustworthy: pantograph 1: uplift 7197 mm" in text) is (code == 3)
