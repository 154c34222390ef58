"""Pieces of `ocl certify`: cases of the suite, verdict, clause 10.3 coverage, the HTML."""

import json
import re

import numpy as np
import pytest
from builders import pantograph_dict, summary_model

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.memory import memory_estimate
from ocl_sim.assess.validity import coverage
from ocl_sim.batch import certify
from ocl_sim.report.certificate import (
    certificate_json_text,
    inputs_section,
    process_section,
    render_certificate_html,
    run_entry_fields,
    static_entry_fields,
)
from ocl_sim.report.identity import machine_identity, tool_identity


def _case(cid, kind, passed, speed=300.0, n=1, verdict=None):
    return {
        "id": cid,
        "kind": kind,
        "stage": certify.STAGES[kind][0],
        "clause": certify.STAGES[kind][1],
        "passed": passed,
        "verdict": verdict or ("pass" if passed else "fail"),
        "checks_total": 3,
        "checks_passed": 3 if passed else 1,
        "failed": [] if passed else ["sigma_N pantograph 1: 40 not in [31.9, 34.8]"],
        "table": "A.4, Table A.6",
        "report": f"{cid}/report.html",
        "input_sha256": "ab" * 32,
        "input_files": {f"/x/{cid}.yaml": "cd" * 32},
        "key_figures": [
            {
                "pantograph": 1,
                "mean_N": 143.0,
                "std_N": 33.0,
                "std_0_5_N": 26.0,
                "std_5_20_N": 20.0,
                "max_N": 230.0,
                "min_N": 80.0,
                "contact_loss_pct": 0.0,
                "max_uplift_support_mm": 45.0,
                "contact_point_range_mm": 40.0,
            }
        ],
        "facts": {
            "catenary": "B.1 line",
            "contact_wires": 1,
            "messenger_wires": 1,
            "stitch_wires": 0,
            "speed_kmh": speed,
            "contact_wave_speed_m_s": 120.0,
            "n_pantographs": n,
            "pantographs": ["B1"],
            "pantograph_stages": [3],
            "frequency_range_Hz": [0.0, 20.0],
        },
    }


def test_default_suite_files_exist_and_plan_static_checks_once_per_line():
    files = certify.default_scenarios()
    assert [f.stem for f in files] == list(certify.SUITE)
    assert all(f.is_file() for f in files)
    cases = certify.plan_cases(files)
    kinds = {c.id: c.kind for c in cases}
    assert kinds["annexA_id1"] == "reference_model" and kinds["annexB1"] == "line_test"
    statics = [c.id for c in cases if c.kind == "static"]
    # one static check per line and table: A.2 (id1/id2 share it), A.3, A.4, B.46
    assert statics == [
        "static-annexA_id1",
        "static-annexA_id3",
        "static-annexA_id5",
        "static-annexB2",
    ]
    assert len(cases) == len(certify.SUITE) + 4
    # the pool's order: the work of each dynamic run estimated as DOFs x steps, statics none
    est = {c.id: memory_estimate(load_scenario(c.path).scenario) for c in cases}
    for c in cases:
        work = 0.0 if c.kind == "static" else float(est[c.id].n_dof) * est[c.id].n_steps
        assert c.cost == work and (c.kind == "static" or c.cost > 0.0), c.id


def test_verdict_needs_every_case():
    assert certify.certificate_verdict([_case("a", "static", True)]) == "pass"
    assert (
        certify.certificate_verdict([_case("a", "static", True), _case("b", "line_test", False)])
        == "fail"
    )
    assert certify.certificate_verdict([]) == "fail"


def test_coverage_from_passed_line_tests_only():
    cases = [
        _case("annexB1", "line_test", True, speed=300.0, n=1),
        _case("annexB2", "line_test", False, speed=302.0, n=2),
        _case("annexA_id1", "reference_model", True),
    ]
    cov = coverage(cases)
    assert cov["validated"] and cov["desktop_assessment_passed"]
    assert [d["validated_by"] for d in cov["domains"]] == ["annexB1"]
    d = cov["domains"][0]
    assert abs(d["max_speed_kmh"] - (300.0 + 3.6 * 0.05 * 120.0)) < 1e-9  # 10.3.4
    assert d["pantographs_per_train"] == "one"
    assert d["frequency_range_Hz"] == [0.0, 20.0]
    none = coverage([_case("annexB1", "line_test", False)])
    assert not none["validated"] and none["domains"] == []


def _cert(cases):
    return {
        "verdict": certify.certificate_verdict(cases),
        "standard": "IEC 63453 / EN 50318:2018",
        "tool": tool_identity(),
        "date": "2026-01-01 00:00:00 UTC",
        "machine": machine_identity(),
        "jobs": 2,
        "wall_time_s": 1.0,
        "process": process_section(cases, certify.STAGES),
        "coverage": coverage(cases),
        "cases": cases,
        "inputs": inputs_section(cases),
    }


def test_certificate_html_sections_and_verdict():
    cases = [
        _case("static-annexA_id1", "static", True),
        _case("annexA_id1", "reference_model", False),
        _case("annexB1", "line_test", False, verdict="none"),
    ]
    for c in cases:
        if c["kind"] == "static":
            c["key_figures"] = {
                "force_N": 200.0,
                "span": {"index": 15, "tension_length": "u"},
                "max_abs_deviation": {"elasticity": 0.01},
            }
    html = render_certificate_html(_cert(cases))
    for section in ("header", "verdict", "tool", "process", "coverage", "inputs"):
        assert f'id="{section}"' in html
    assert "OVERALL VERDICT: FAIL" in html
    assert "Desktop assessment" in html and "clause 11" in html
    assert "Line-test data validation" in html and "clause 10" in html
    assert "7.3" in html and "10.3" in html
    assert "NOT ASSESSED" in html
    assert 'href="annexA_id1/report.html"' in html
    assert "cd" * 32 in html and "ab" * 32 in html
    assert "<script" not in html and not re.search(r"\ssrc=", html)
    ok = render_certificate_html(_cert([_case("annexB1", "line_test", True)]))
    assert "OVERALL VERDICT: PASS" in ok


def test_certificate_shows_the_strict_count_beside_the_rounded_one():
    """Issue 12, 3c: a case whose checks pass only at printed precision is marked."""
    case = _case("annexA_id4", "reference_model", True)
    case.update(
        checks_passed_strict=2,
        passed_only_at_printed_precision=[
            "mean_force_N pantograph 2: 168.90 shows as 169, in [169, 169] only at the printed "
            "precision"
        ],
    )
    old = _case("annexB1", "line_test", True)  # an entry without the new keys still renders
    html = render_certificate_html(_cert([case, old]))
    assert "checks passed at printed precision</th><th>strict</th>" in html
    assert "<td>3/3</td>" in html and "2/3 †" in html
    assert "passes only at the printed precision:</b> mean_force_N pantograph 2: 168.90" in html
    assert 'class="rounded"' in html
    assert "6 of 6 passed at the precision the tables print, 5 of 6 strictly" in html


def test_certificate_keys():
    cert = _cert([_case("annexB1", "line_test", True)])
    assert set(certify.CERTIFICATE_KEYS) <= set(cert)


def test_entry_fields_of_a_static_check_and_of_a_run():
    checks = [
        {"quantity": "elasticity", "x_m": 4.5, "value": 0.2, "reference": 0.21, "passed": True},
        {
            "quantity": "elasticity",
            "x_m": 10.25,
            "value": 0.3,
            "reference": 0.25,
            "passed": False,
            "tolerance": "±10 %",
        },
    ]
    result = {"checks": checks, "verdict": "fail", "force_N": 200.0, "span": {"index": 15}}
    f = static_entry_fields(result, "A.2")
    assert f["table"] == "Table A.2, Table 1" and f["verdict"] == "fail"
    assert (f["checks_total"], f["checks_passed"], f["checks_passed_strict"]) == (2, 1, 1)
    assert f["failed"] == ["elasticity at 10.25 m: 0.3 vs 0.25 (±10 %)"]
    assert f["key_figures"]["max_abs_deviation"]["elasticity"] == pytest.approx(0.05)
    figures = dict(_case("x", "line_test", True)["key_figures"][0])
    del figures["pantograph"]
    summary = summary_model(
        pantographs=[pantograph_dict(1, **figures)],
        checks=[
            {
                "quantity": "mean_force_N",
                "pantograph": 1,
                "clause": "11.4, Table A.6",
                "value": 168.9,
                "lower": 169.0,
                "upper": 169.0,
                "passed": True,
                "shown": 169.0,
                "passed_strict": False,
            },
            {
                "quantity": "std_N",
                "pantograph": 1,
                "clause": "11.4, Table A.6",
                "value": 40.0,
                "lower": 31.9,
                "upper": 34.8,
                "passed": False,
                "shown": 40.0,
                "passed_strict": False,
            },
        ],
    )
    r = run_entry_fields(summary)
    assert r["table"] == "11.4, Table A.6" and r["verdict_strict"] == "fail"
    assert (r["checks_total"], r["checks_passed"], r["checks_passed_strict"]) == (2, 1, 0)
    assert r["failed"] == ["std_N pantograph 1: 40.00 not in [31.9, 34.8]"]
    assert r["passed_only_at_printed_precision"][0].startswith(
        "mean_force_N pantograph 1: 168.90 shows as 169,"
    )
    assert r["key_figures"][0] == {"pantograph": 1, **figures, "contact_loss_unfiltered_pct": 1.5}
    assert r["filter"] == summary.filter.model_dump() and r["filter"]["cutoff_Hz"] == 20.0


def test_certificate_json_writes_non_finite_numbers_as_null():
    text = certificate_json_text(
        {"a": float("nan"), "b": [np.float64(1.5), np.int64(2), float("inf")], "c": {"d": 1}}
    )
    assert json.loads(text) == {"a": None, "b": [1.5, 2, None], "c": {"d": 1}}
    assert text.endswith("}\n")


def test_the_certificate_names_the_solver_method():
    cases = [_case("annexB1", "line_test", True)]
    own = render_certificate_html(_cert(cases))  # older certificates have no solver_method
    assert "each scenario&#39;s own" in own or "each scenario's own" in own
    window = render_certificate_html({**_cert(cases), "solver_method": "window"})
    assert "window for every dynamic case" in window
