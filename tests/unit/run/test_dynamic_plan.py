"""Run plan: start positions, run-in and end clearance (docs/dynamic.md), and the checks."""

import numpy as np
import pytest
from builders import summary_model

from ocl_sim.assess.checks import (
    REFERENCE_KEYS,
    assess,
    check_counts,
    compare_reference,
    verdict,
    with_strict,
)
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ModelError
from ocl_sim.model.compile import compile_model
from ocl_sim.paths import scenarios_dir
from ocl_sim.report.text import report_text
from ocl_sim.run.geometry import support_points
from ocl_sim.run.plan import (
    ADVISORY_RUN_IN_SPANS,
    END_CLEARANCE_SPANS,
    MIN_RUN_IN_SPANS,
    TAIL_S,
    plan_run,
)
from ocl_sim.run.prepare import prepare, simulate_scenario

SCENARIOS = scenarios_dir()


@pytest.fixture(scope="module")
def id1():
    sc = load_scenario(SCENARIOS / "annexA_id1.yaml").scenario
    return sc, compile_model(sc)


def test_plan_of_annex_a_id1(id1):
    sc, model = id1
    plan = plan_run(model, sc)
    assert plan.section_m == (1100.0, 1650.0)  # middle 10 of 50 spans of 55 m (11.3)
    assert plan.x0_m == (227.5, 27.5)  # rearmost in the middle of the first span
    assert min(plan.run_in_m) >= MIN_RUN_IN_SPANS * 55.0
    assert plan.end_clearance_m >= END_CLEARANCE_SPANS * 55.0
    v = 275 / 3.6
    assert plan.x0_m[1] + v * plan.duration_s == pytest.approx(1650.0 + v * TAIL_S)


def test_short_line_is_refused(id1):
    sc, _ = id1
    short = sc.model_copy(
        update={
            "catenary": sc.catenary.model_copy(
                update={"uniform": sc.catenary.uniform.model_copy(update={"n_spans": 14})}
            )
        }
    )
    with pytest.raises(ModelError, match="too short"):
        plan_run(compile_model(short), short)


def _with_spans(sc, n_spans):
    uniform = sc.catenary.uniform.model_copy(update={"n_spans": n_spans})
    return sc.model_copy(update={"catenary": sc.catenary.model_copy(update={"uniform": uniform})})


def test_short_run_in_gets_an_advisory(id1):
    """Clause 8: below 10 spans of run-in the plan notes it (docs/validation.md 2.3), above not."""
    sc, model = id1
    assert plan_run(model, sc).advisories == ()  # 50 spans: 872.5 m = 15.9 spans
    short = _with_spans(sc, 26)  # section from 440 m, the leading pantograph from 227.5 m
    plan = plan_run(compile_model(short), short)
    assert min(plan.run_in_m) / 55.0 < ADVISORY_RUN_IN_SPANS
    (note,) = plan.advisories
    assert "short run-in" in note and "212 m (3.9 spans of 55 m)" in note


def test_support_points_name_every_steady_arm(id1):
    _, model = id1
    pts = support_points(model)
    assert len(pts) == 49  # the supports between the two anchors of 50 spans
    assert pts[0][0] == "uniform/2" and pts[0][2] == 55.0


def test_assess_reference_ranges_at_printed_precision(id1):
    sc, _ = id1
    res = _id1_mid_results()
    checks = assess(res, sc)
    assert checks and all(c["passed"] for c in checks)
    assert verdict(checks) == "pass"
    res[0]["std_N"] = 34.84  # printed range 31.9 to 34.8: 34.84 shows as 34.8
    assert all(c["passed"] for c in assess(res, sc))
    res[0]["std_N"] = 34.86
    failed = [c for c in assess(res, sc) if not c["passed"]]
    assert [(c["quantity"], c["pantograph"]) for c in failed] == [("sigma_N", 1)]
    assert verdict(assess(res, sc)) == "fail"
    res[0]["std_N"] = 33.0
    res[1]["contact_loss_pct"] = 0.01  # any loss fails the 0 % of Table A.6
    assert not all(c["passed"] for c in assess(res, sc))


def _id1_mid_results():
    from ocl_sim.standards.dynamic_tables import reference_ranges

    ranges = reference_ranges(1)
    res = []
    for p in (1, 2):
        r = {key: float(np.mean(ranges[p][q])) for q, key in REFERENCE_KEYS.items()}
        r["index"] = p
        res.append(r)
    return res


def test_assess_keeps_the_strict_comparison_beside_the_rounded_one(id1):
    """Issue 12, 3c: 86.32 N against "71 to 86" passes at printed precision, not strictly."""
    sc, _ = id1
    res = _id1_mid_results()
    res[0]["min_N"] = 86.32
    res[0]["std_N"] = 33.0  # clearly inside 31.9 to 34.8
    checks = {(c["quantity"], c["pantograph"]): c for c in assess(res, sc)}
    fmin = checks[("min_force_N", 1)]
    assert fmin["value"] == 86.32 and fmin["shown"] == 86.0
    assert fmin["passed"] is True and fmin["passed_strict"] is False
    sigma = checks[("sigma_N", 1)]
    assert sigma["passed"] is True and sigma["passed_strict"] is True and sigma["shown"] == 33.0
    for c in checks.values():
        assert {"shown", "passed_strict"} <= set(c)
    assert verdict(list(checks.values())) == "pass"
    assert verdict(list(checks.values()), strict=True) == "fail"
    counts = check_counts(list(checks.values()))
    assert counts == {"checks_total": 18, "checks_passed": 18, "checks_passed_strict": 17}
    res[0]["min_N"] = 86.6  # shows as 87: fails both ways
    c = next(c for c in assess(res, sc) if c["quantity"] == "min_force_N")
    assert c["shown"] == 87.0 and not c["passed"] and not c["passed_strict"]
    # id4: F_m 168.9 N passes "169 to 169" only when rounded
    assert compare_reference("mean_force_N", 168.9, 169.0, 169.0) == {
        "shown": 169.0,
        "passed": True,
        "passed_strict": False,
    }


def test_assess_contact_loss_is_not_rounded(id1):
    sc, _ = id1
    res = _id1_mid_results()
    res[1]["contact_loss_pct"] = 0.004  # would show as 0 at the printed precision: still fails
    c = next(
        c for c in assess(res, sc) if c["quantity"] == "contact_loss_pct" and c["pantograph"] == 2
    )
    assert c["shown"] == 0.004
    assert c["passed"] is False and c["passed_strict"] is False
    res[1]["contact_loss_pct"] = 0.0
    c = next(c for c in assess(res, sc) if c["quantity"] == "contact_loss_pct")
    assert c["passed"] is True and c["passed_strict"] is True


def test_checks_of_an_older_summary_get_the_strict_comparison():
    """summary.json written before "shown"/"passed_strict": both derived from the values."""
    old = {
        "quantity": "min_force_N",
        "pantograph": 1,
        "value": 86.32,
        "lower": 71.0,
        "upper": 86.0,
        "passed": True,
        "clause": "A.4, Table A.6",
    }
    c = with_strict(old)
    assert c["shown"] == 86.0 and c["passed"] and not c["passed_strict"]
    assert "shown" not in old  # not changed in place
    line = {**old, "value": 50.0, "clause": "10.2, Table 2 (measured: Table B.40)"}
    assert with_strict(line)["passed_strict"] is True and with_strict(line)["shown"] == 50.0
    nan = {**old, "value": None, "passed": False}
    assert with_strict(nan)["passed_strict"] is False
    assert check_counts([old, line]) == {
        "checks_total": 2,
        "checks_passed": 2,
        "checks_passed_strict": 1,
    }
    assert verdict([], strict=True) == "none"


def test_report_text_shows_both_comparisons(id1):
    sc, _ = id1
    res = _id1_mid_results()
    res[0]["min_N"] = 86.32
    checks = assess(res, sc)
    summary = summary_model(checks=checks)
    assert summary.verdict == verdict(checks)
    text = report_text(summary)
    row = next(line for line in text.splitlines() if line.startswith("min_force_N"))
    assert "86.32" in row and "86 " in row and "pass     FAIL" in row
    assert "passes only at printed precision" in row
    assert "verdict: pass (18/18 checks at printed precision); strict: fail (17/18)" in text


def test_assess_line_test_uses_table_2_tolerances():
    sc = load_scenario(SCENARIOS / "annexB1.yaml").scenario
    res = [
        {
            "index": 1,
            "mean_N": 182.0,
            "std_N": 48.0 * 1.19,
            "std_0_5_N": 32.2,
            "std_5_20_N": 36.5 * 0.79,
            "std_0_20_N": 48.7,
            "max_uplift_support_mm": 88.0 - 9.0,
        }
    ]
    checks = {c["quantity"]: c for c in assess(res, sc)}
    assert set(checks) == {
        "mean_force_N",
        "sigma_N",
        "sigma_0_5Hz_N",
        "sigma_5_20Hz_N",
        "sigma_0_20Hz_N",
        "max_uplift_mm",
    }
    assert checks["sigma_N"]["passed"] and checks["max_uplift_mm"]["passed"]
    assert not checks["sigma_5_20Hz_N"]["passed"]  # −21 % of the measured 36.5 N
    assert checks["max_uplift_mm"]["lower"] == 78.0 and checks["max_uplift_mm"]["upper"] == 108.0
    assert checks["mean_force_N"]["lower"] == 179.5
    assert all(c["passed_strict"] == c["passed"] for c in checks.values())  # no rounding
    assert all(c["shown"] == c["value"] for c in checks.values())
    assert "Table 2" in checks["sigma_N"]["clause"]


def test_probes_and_hht_through_the_pipeline(id1):
    """A short run of annexA_id1 with two probes and ``integrator: hht``."""
    from dataclasses import replace

    from ocl_sim.spec.analysis import ProbeSpec

    sc, _ = id1
    sc = sc.model_copy(
        update={
            "analysis": sc.analysis.model_copy(
                update={
                    "probes": [
                        ProbeSpec(name="mid", x_m=577.5),
                        ProbeSpec(name="ahead", x_m=300.0, tension_length="uniform"),
                    ]
                }
            ),
            "solver": sc.solver.model_copy(update={"integrator": "hht", "hht_alpha": -0.05}),
        }
    )
    prep = prepare(sc)
    assert prep.settings.hht_alpha == -0.05
    assert [p[0] for p in prep.probes] == ["mid", "ahead"]
    prep.plan = replace(prep.plan, duration_s=0.2)
    s = simulate_scenario(prep).series
    assert s.probe_displacement_m.shape == (2, s.time_s.size)
    assert np.isfinite(s.probe_displacement_m).all()
    # the leading pantograph starts at 227.5 m and pushes the wire up there, not at 577.5 m
    assert abs(s.probe_displacement_m[0]).max() < 1e-3


def test_probe_off_the_line_is_refused(id1):
    from ocl_sim.spec.analysis import ProbeSpec

    sc, _ = id1
    sc = sc.model_copy(
        update={
            "analysis": sc.analysis.model_copy(
                update={"probes": [ProbeSpec(name="far", x_m=5000.0)]}
            )
        }
    )
    with pytest.raises(ModelError, match="far"):
        prepare(sc)


def test_ocl_run_prints_both_counts_when_they_differ(id1, monkeypatch, tmp_path):
    """The text output of ``ocl run`` (the simulation replaced by its result)."""
    from types import SimpleNamespace

    from typer.testing import CliRunner

    from ocl_sim.cli import app

    sc, _ = id1
    res = _id1_mid_results()
    res[0]["min_N"] = 86.32
    checks = assess(res, sc)
    summary = summary_model(checks=checks, scenario=sc.name)
    fake = SimpleNamespace(summary=summary, folder=tmp_path / sc.name, exit_code=0)
    monkeypatch.setattr("ocl_sim.batch.commands.run_scenario", lambda *a, **k: fake)
    r = CliRunner().invoke(app, ["run", "-q", str(SCENARIOS / "annexA_id1.yaml")])
    assert r.exit_code == 0, r.output
    assert (
        "annexA_id1: pass (18/18 checks passed at printed precision, 17/18 strictly; "
        "strict verdict: fail)" in r.output
    )
    assert "ROUNDED min_force_N pantograph 1: 86.32 shows as 86, within [71, 86]" in r.output
