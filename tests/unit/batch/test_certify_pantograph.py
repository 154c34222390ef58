"""The pantograph step of ``ocl certify`` (6.3, the first step of Figure 1;
ocl_sim/batch/certify_pantograph.py, docs/pantograph.md): Q of each case's pantograph model
against its rig curve, "not assessed" without one, the certificate's page and json, and bad
``--pantograph`` input refused (exit 2) before any case runs.

The rig curves are synthetic: the apparent mass of a chain written out here from its
equations of motion, independent of ocl_sim.solve.rig; Q is checked against eq. (5) computed
here as printed.
"""

import json

import numpy as np
import pytest
import yaml
from builders import chain_apparent_mass, q_eq5
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.validity import scenario_facts
from ocl_sim.batch import certify
from ocl_sim.batch import certify_pantograph as cp
from ocl_sim.cli import app
from ocl_sim.errors import ScenarioError
from ocl_sim.paths import scenarios_dir
from ocl_sim.report.certificate import (
    certificate_json_text,
    pantograph_process_step,
    render_certificate_html,
)

runner = CliRunner()
PANTOS = scenarios_dir() / "components" / "pantographs"
AC = PANTOS / "annexA_ac.yaml"
ID1 = scenarios_dir() / "annexA_id1.yaml"  # the AC pantograph (Table A.5)
B1 = scenarios_dir() / "annexB1.yaml"  # the pantograph of Table B.39
F_HZ = 0.5 * np.arange(1, 41)  # 6.3: 0.5 Hz to 20 Hz in 0.5 Hz steps


def _stages(path=AC):
    return yaml.safe_load(path.read_text(encoding="utf-8"))["stages"]


def _csv(path, m):
    rows = ["frequency_Hz,apparent_mass_kg"]
    rows += [f"{float(f)!r},{float(abs(x))!r}" for f, x in zip(F_HZ, m, strict=True)]
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def _head_scaled(factor):
    s = _stages()
    assert s[0]["label"] == "m3"  # the head of Figure A.4
    return [dict(s[0], mass_kg=factor * s[0]["mass_kg"]), *s[1:]]


def _step(tmp_path, measured, scenarios=(ID1, B1), panto="ocl:pantographs/annexA_ac"):
    csv = _csv(tmp_path / "rig.csv", measured)
    rigs = cp.load_rig_inputs([f"{panto}={csv}"])
    return cp.pantograph_step(rigs, cp.used_pantographs(list(scenarios)))


def test_own_curve_q_100_and_the_pantograph_without_rig_data_not_assessed(tmp_path):
    lines = []
    csv = _csv(tmp_path / "rig.csv", chain_apparent_mass(_stages(), F_HZ))
    rigs = cp.load_rig_inputs([f"ocl:pantographs/annexA_ac={csv}"])
    block = cp.pantograph_step(rigs, cp.used_pantographs([ID1, B1]), lines.append)
    ac, b1 = block["models"]
    assert ac["name"] == "AC reference pantograph (Table A.5)"
    assert ac["used_by"] == ["annexA_id1/AC"]
    # model and curve agree to rounding (~1e-12 relative): Q = 100 % to 1e-9 %
    assert ac["assessed"] and ac["verdict"] == "pass"
    assert ac["q_full_pct"] == pytest.approx(100.0, abs=1e-9)
    assert ac["q_low_pct"] == pytest.approx(100.0, abs=1e-9)
    assert b1["used_by"] == ["annexB1/B1"] and not b1["assessed"]
    assert b1["verdict"] == "not assessed" and b1["reason"] == "not assessed (no rig data given)"
    assert "check" not in b1
    assert block["verdict"] == "not assessed" and block["clause"] == "6.3"
    assert "PASS" in lines[0] and "Q 0.5-20 Hz 100.00 %, 0.5-5 Hz 100.00 %" in lines[0]
    assert "NOT ASSESSED (NO RIG DATA GIVEN)" in lines[1]
    # not assessed does not fail the certificate; the other cases decide
    ok = [{"passed": True}]
    assert certify.certificate_verdict(ok, block) == "pass"
    assert certify.certificate_verdict([{"passed": False}], block) == "fail"
    only_ac = _step(tmp_path, chain_apparent_mass(_stages(), F_HZ), scenarios=(ID1,))
    assert only_ac["verdict"] == "pass"


def test_a_20_percent_heavier_head_gives_the_q_of_eq_5(tmp_path):
    measured = chain_apparent_mass(_head_scaled(1.2), F_HZ)
    model = chain_apparent_mass(_stages(), F_HZ)
    q_full = q_eq5(F_HZ, model, measured, (0.5, 20.0))
    q_low = q_eq5(F_HZ, model, measured, (0.5, 5.0))
    assert q_full < 100.0 - 1e-3 and q_low < 100.0 - 1e-3  # the change is seen
    ac = _step(tmp_path, measured)["models"][0]
    # both sides double precision from the same formula: rounding ~1e-12 % in Q
    assert ac["q_full_pct"] == pytest.approx(q_full, abs=1e-9)
    assert ac["q_low_pct"] == pytest.approx(q_low, abs=1e-9)
    assert ac["verdict"] == ("pass" if q_full > 90.0 and q_low > 90.0 else "fail")


def test_a_failed_pantograph_model_fails_the_certificate(tmp_path):
    measured = chain_apparent_mass(_head_scaled(3.0), F_HZ)
    q_full = q_eq5(F_HZ, chain_apparent_mass(_stages(), F_HZ), measured, (0.5, 20.0))
    assert q_full < 90.0  # the premise: a head three times as heavy fails 6.3
    block = _step(tmp_path, measured)
    assert block["models"][0]["verdict"] == "fail" and block["verdict"] == "fail"
    assert certify.certificate_verdict([{"passed": True}], block) == "fail"
    assert pantograph_process_step(block)["verdict"] == "fail"


def test_the_model_is_matched_by_its_parameters_not_its_name(tmp_path):
    # ocr_p1 has the parameters of Table A.5 AC under another name and other labels
    block = _step(tmp_path, chain_apparent_mass(_stages(), F_HZ), panto=str(PANTOS / "ocr_p1.yaml"))
    assert block["models"][0]["assessed"] and block["models"][0]["used_by"] == ["annexA_id1/AC"]
    with pytest.raises(ScenarioError, match="not the pantograph of any certified case"):
        _step(tmp_path, chain_apparent_mass(_stages(), F_HZ), panto="ocl:pantographs/annexA_dc")
    assert cp.model_key(cp.load_rig_inputs([f"{AC}={tmp_path / 'rig.csv'}"])[0].spec) != (
        cp.model_key(cp.used_pantographs([B1])[0].spec)
    )


def _write_stubbed(tmp_path, monkeypatch, head_factor):
    """write_certificate with the cases stubbed (a real case is too slow for a unit test):
    every case passes; the AC pantograph against the curve of a head ``head_factor`` heavier."""

    def fake_case(case, output_dir):
        return {
            "id": case.id,
            "kind": case.kind,
            "stage": certify.STAGES[case.kind][0],
            "clause": certify.STAGES[case.kind][1],
            "passed": True,
            "verdict": "pass",
            "checks_total": 1,
            "checks_passed": 1,
            "failed": [],
            "table": "x",
            "report": None,
            "key_figures": {"force_N": 1.0, "span": {"index": 1, "tension_length": "u"}}
            | {"max_abs_deviation": {}}
            if case.kind == "static"
            else [],
            "duration_s": 0.0,
            "facts": scenario_facts(load_scenario(case.path).scenario),
        }

    monkeypatch.setattr(certify, "run_case", fake_case)
    csv = _csv(tmp_path / "rig.csv", chain_apparent_mass(_head_scaled(head_factor), F_HZ))
    out = tmp_path / "cert"
    cert = certify.write_certificate(
        [ID1, B1], out, jobs=1, pantographs=[f"ocl:pantographs/annexA_ac={csv}"]
    )
    return cert, out


def test_page_and_json_show_the_step_first(tmp_path, monkeypatch):
    cert, out = _write_stubbed(tmp_path, monkeypatch, 1.2)
    data = json.loads((out / "certificate.json").read_text(encoding="utf-8"))
    assert data["process"][0] == {
        "kind": "pantograph",
        "title": "Pantograph models",
        "clause": "6.3",
        "cases": ["AC reference pantograph (Table A.5)", "Annex B.1 pantograph (Table B.39)"],
        "verdict": "not assessed",
    }
    models = data["pantographs"]["models"]
    assert [m["verdict"] for m in models] == ["pass", "not assessed"]
    assert models[0]["check"]["measured"]["file"].endswith("rig.csv")
    assert len(models[0]["check"]["points"]) == 40
    assert data["verdict"] == cert["verdict"] == "pass"  # every case passes, B.1 not assessed
    html = (out / "certificate.html").read_text(encoding="utf-8")
    first = html.index('id="stage-pantograph"')
    assert first < html.index('id="stage-static"')
    assert "Pantograph models (6.3)" in html and "not assessed (no rig data given)" in html
    assert f"{models[0]['q_full_pct']:.2f}" in html and f"{models[0]['q_low_pct']:.2f}" in html
    assert html.count("<svg") == 1  # the apparent-mass plot of the assessed model only
    # an older certificate without the block still renders
    del data["pantographs"]
    assert 'id="stage-pantograph"' not in render_certificate_html(data)
    assert json.loads(certificate_json_text(cert))["pantographs"]["verdict"] == "not assessed"


def test_page_of_a_failed_pantograph_model(tmp_path, monkeypatch):
    cert, out = _write_stubbed(tmp_path, monkeypatch, 3.0)
    assert cert["verdict"] == "fail" and cert["process"][0]["verdict"] == "fail"
    html = (out / "certificate.html").read_text(encoding="utf-8")
    assert "OVERALL VERDICT: FAIL" in html
    assert "pantograph model AC reference pantograph (Table A.5) (Pantograph models" in html


def test_option_parsing():
    assert cp.parse_pantograph_option("a.yaml=b.csv") == ("a.yaml", "b.csv", None)
    assert cp.parse_pantograph_option("ocl:pantographs/x=r.csv@150") == (
        "ocl:pantographs/x",
        "r.csv",
        150.0,
    )
    assert cp.parse_pantograph_option("a=runs@2026/r.csv") == ("a", "runs@2026/r.csv", None)
    for bad, msg in (("a.yaml", "no '='"), ("=r.csv", "empty"), ("a=r.csv@-5", "positive")):
        with pytest.raises(ScenarioError, match=msg):
            cp.parse_pantograph_option(bad)


def _certify(tmp_path, *options):
    out = tmp_path / "out"
    args = ["certify", str(ID1), "-o", str(out)]
    for o in options:
        args += ["--pantograph", o]
    return runner.invoke(app, args), out


@pytest.mark.parametrize(
    ("make", "expected"),
    [
        (lambda d: "ocl:pantographs/annexA_ac", "no '='"),
        (lambda d: f"ocl:pantographs/annexA_ac={d / 'missing.csv'}", "file not found"),
        (lambda d: f"{d / 'nope.yaml'}={d / 'rig.csv'}", "nope.yaml"),
        (lambda d: f"ocl:pantographs/annexA_ac={d / 'bad.csv'}", "bad.csv:3: apparent_mass_kg"),
        (lambda d: f"ocl:pantographs/ocr_p2={d / 'rig.csv'}", "friction or bump stops"),
        (lambda d: f"ocl:pantographs/annexA_dc={d / 'rig.csv'}", "not the pantograph of any"),
    ],
)
def test_bad_option_exits_2_before_any_case_runs(tmp_path, make, expected):
    _csv(tmp_path / "rig.csv", chain_apparent_mass(_stages(), F_HZ))
    (tmp_path / "bad.csv").write_text("frequency_Hz,apparent_mass_kg\n0.5,3\n1.0,abc\n")
    result, out = _certify(tmp_path, make(tmp_path))
    assert result.exit_code == 2, result.output
    assert expected in result.output
    assert not out.exists()  # nothing ran, nothing was written
