"""Limits of validation, clause 10.3 (ocl_sim.assess.validity, ocl_sim.batch.envelope,
``ocl envelope``)."""

import json
import math
import types
from pathlib import Path

import pytest
from builders import check_dict, summary_model
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.validity import (
    assess_envelope,
    coverage,
    domain_from_facts,
    scenario_facts,
    within_domain,
)
from ocl_sim.batch import envelope
from ocl_sim.batch.envelope import validated_domains
from ocl_sim.cli import app
from ocl_sim.errors import ScenarioError
from ocl_sim.paths import scenarios_dir
from ocl_sim.spec.files import input_sha256, resolved_yaml


def _facts(**kw):
    f = {
        "name": "x",
        "contact_wires": 1,
        "messenger_wires": 1,
        "stitch_wires": 0,
        "speed_kmh": 300.0,
        "contact_wave_speed_m_s": 120.0,
        "n_pantographs": 1,
        "pantograph_stages": [3],
        "contact_strips": 1,
        "active_pantographs": False,
        "frequency_range_Hz": [0.0, 20.0],
    }
    f.update(kw)
    return f


def test_speed_limit_is_validation_speed_plus_5pct_of_wave_speed():
    d = domain_from_facts(_facts(), "v")
    # 300 km/h + 0.05 × 120 m/s × 3.6 = 321.6 km/h (10.3.4)
    assert d["max_speed_kmh"] == pytest.approx(321.6, abs=1e-12)
    assert within_domain(_facts(speed_kmh=321.6), d) == []
    why = within_domain(_facts(speed_kmh=322.0), d)
    assert len(why) == 1 and "10.3.4" in why[0] and "321.6" in why[0]
    assert within_domain(_facts(speed_kmh=160.0), d) == []  # lower speeds are accepted


@pytest.mark.parametrize(
    ("change", "clause"),
    [
        ({"contact_wires": 2}, "10.3.3"),
        ({"stitch_wires": 1}, "10.3.3"),
        ({"messenger_wires": 2}, "10.3.3"),
        ({"pantograph_stages": [2]}, "10.3.2"),
        ({"contact_strips": 2}, "10.3.2"),
        ({"active_pantographs": True}, "10.3.2"),
        ({"n_pantographs": 2}, "10.3.4"),
        ({"frequency_range_Hz": [0.0, 30.0]}, "10.3.4"),
    ],
)
def test_each_change_not_accepted_is_reported(change, clause):
    why = within_domain(_facts(**change), domain_from_facts(_facts(), "v"))
    assert len(why) == 1 and clause in why[0]


def test_accepted_changes_and_the_number_of_pantographs():
    d = domain_from_facts(_facts(n_pantographs=2), "v")
    assert within_domain(_facts(n_pantographs=3), d) == []  # several vs several: accepted
    assert within_domain(_facts(n_pantographs=1), d) != []


def test_assess_needs_one_covering_case():
    a = domain_from_facts(_facts(stitch_wires=1), "a")
    b = domain_from_facts(_facts(), "b")
    res = assess_envelope(_facts(), [a, b])
    assert res["within"] and res["covered_by"] == ["b"]
    assert not assess_envelope(_facts(), [])["within"]


def test_facts_of_the_shipped_scenarios():
    b1 = scenario_facts(load_scenario(scenarios_dir() / "annexB1.yaml").scenario)
    assert b1["contact_wires"] == 1 and b1["stitch_wires"] == 0 and b1["n_pantographs"] == 1
    assert b1["contact_wave_speed_m_s"] == pytest.approx(math.sqrt(20000 / 1.334))
    id5 = scenario_facts(load_scenario(scenarios_dir() / "annexA_id5.yaml").scenario)
    assert id5["contact_wires"] == 2 and id5["n_pantographs"] == 2


def test_without_results_nothing_is_validated(tmp_path, monkeypatch):
    """Issue 12, 3d: the shipped line tests do not validate by their scenarios."""
    monkeypatch.chdir(tmp_path)  # no ./certificate here
    domains, notes = validated_domains(None)
    assert domains == []
    assert "nothing is validated without the results of passed line tests" in notes[0]


def _certificate(**extra):
    return {
        "tool": {"name": "ocl-sim", "version": "0"},
        "date": "2024-01-01 00:00:00 UTC",
        "cases": [
            {"id": "B1", "kind": "line_test", "verdict": "pass", "passed": True, "facts": _facts()},
            {
                "id": "B2",
                "kind": "line_test",
                "verdict": "fail",
                "passed": False,
                "checks_total": 14,
                "checks_passed": 10,
                "facts": _facts(stitch_wires=1, n_pantographs=2),
            },
            {"id": "A1", "kind": "reference_model", "passed": True, "facts": _facts()},
        ],
        **extra,
    }


def test_validated_folder_of_runs_and_certificate(tmp_path, monkeypatch):
    # a certificate: only passed line tests are validated cases
    (tmp_path / "certificate.json").write_text(json.dumps(_certificate()))
    domains, notes = validated_domains(tmp_path)
    assert [d["validated_by"] for d in domains] == ["B1"]
    assert "B2: not validated: 4 of 14 checks fail" in notes
    assert any("made by version 0" in n for n in notes)
    # run folders: verdict and target read from summary.json / scenario.resolved.yaml
    runs = tmp_path / "runs"
    (runs / "annexB1").mkdir(parents=True)
    checks = [{"passed": True}] * 5 + [{"passed": False}]
    (runs / "annexB1" / "summary.json").write_text(
        json.dumps({"verdict": "fail", "checks": checks})
    )
    b1 = load_scenario(scenarios_dir() / "annexB1.yaml").scenario
    (runs / "annexB1" / "scenario.resolved.yaml").write_text(resolved_yaml(b1))
    # hand-made files are no run folder: only one whose files match its manifest.json counts
    domains, notes = validated_domains(runs)
    assert domains == [] and any(
        n.startswith("annexB1: not validated: ") and "not a run folder" in n for n in notes
    )

    # what follows the verification (tested in tests/unit/run/test_results_integrity.py): the
    # verdict, the target and the scenario of a verified folder; summary.json holds here only
    # the keys that differ from builders.summary_dict's (the contract's Summary of scenario s)
    def verified(folder, series=True):
        edits = json.loads((Path(folder) / "summary.json").read_text(encoding="utf-8"))
        edits.setdefault("input_sha256", input_sha256(b1))
        checks = [check_dict(c["passed"]) for c in edits.pop("checks", [check_dict()])]
        return types.SimpleNamespace(summary=summary_model(checks=checks, **edits))

    monkeypatch.setattr(envelope, "read_run_folder", verified)
    domains, notes = validated_domains(runs)
    assert domains == [] and "annexB1: not validated: 1 of 6 checks fail" in notes
    (runs / "annexB1" / "summary.json").write_text(json.dumps({"verdict": "pass"}))
    for folder in (runs, runs / "annexB1"):  # a folder of run folders, or one run folder
        domains, _ = validated_domains(folder)
        assert [d["validated_by"] for d in domains] == ["annexB1"]
        assert domains[0]["max_speed_kmh"] == pytest.approx(300 + 0.18 * math.sqrt(20000 / 1.334))
    # a summary.json of another scenario than the folder's resolved one
    (runs / "annexB1" / "summary.json").write_text(
        json.dumps({"verdict": "pass", "input_sha256": "0" * 64})
    )
    domains, notes = validated_domains(runs)
    assert domains == [] and any("not the one summary.json" in n for n in notes)


def test_one_implementation_for_envelope_and_certificate():
    """The certificate's coverage and ocl envelope read one 10.3 (ocl_sim.assess.validity)."""
    sc = load_scenario(scenarios_dir() / "annexB2.yaml").scenario
    facts = scenario_facts(sc)
    # the wave speed of the model's characteristics, the 5 % of the standards data
    assert facts["contact_wave_speed_m_s"] == math.sqrt(27000 / 1.067)
    cov = coverage([{"id": "annexB2", "kind": "line_test", "passed": True, "facts": facts}])
    (d,) = cov["domains"]
    assert d == domain_from_facts(facts, "annexB2")
    assert d["max_speed_kmh"] == 302.0 + 3.6 * 0.05 * facts["contact_wave_speed_m_s"]
    assert d["catenary"] == sc.catenary.name and d["pantographs_per_train"] == "more than one"
    assert within_domain(facts, d) == []


def test_domain_of_an_older_certificates_facts():
    """Facts written before ``name``, ``catenary``, ``contact_strips`` … still give limits."""
    old = {
        "contact_wires": 1,
        "stitch_wires": 0,
        "speed_kmh": 300.0,
        "contact_wave_speed_m_s": 120.0,
        "n_pantographs": 1,
        "pantograph_stages": [3],
        "frequency_range_Hz": [0.0, 20.0],
    }
    d = domain_from_facts(old, "v")
    assert d["messenger_wires"] == 1 and d["contact_strips"] == 1 and d["pantographs"] == []
    assert d["max_speed_kmh"] == pytest.approx(321.6, abs=1e-12)


def test_validated_folder_must_exist(tmp_path):
    with pytest.raises(ScenarioError, match="not a folder"):
        validated_domains(tmp_path / "missing")
    domains, notes = validated_domains(tmp_path)  # empty folder
    assert domains == [] and "no certificate.json and no run folder" in notes[0]


def test_cli_envelope_without_results(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = CliRunner().invoke(app, ["envelope", str(scenarios_dir() / "annexA_id3.yaml")])
    assert r.exit_code == 1, r.output
    assert "nothing is validated" in r.output
    assert "ocl certify -o DIR" in r.output and "--validated DIR" in r.output
    assert "OUTSIDE" in r.output


def test_cli_envelope_a_failed_line_test_does_not_validate(tmp_path, monkeypatch):
    b1 = scenario_facts(load_scenario(scenarios_dir() / "annexB1.yaml").scenario)
    b2 = scenario_facts(load_scenario(scenarios_dir() / "annexB2.yaml").scenario)
    cert = _certificate()
    cert["cases"][0]["facts"], cert["cases"][1]["facts"] = b1, b2
    cert["cases"][0]["id"], cert["cases"][1]["id"] = "annexB1", "annexB2"
    folder = tmp_path / "cert"
    folder.mkdir()
    (folder / "certificate.json").write_text(json.dumps(cert))
    runner = CliRunner()
    id3 = str(scenarios_dir() / "annexA_id3.yaml")  # within annexB2's limits, not annexB1's
    r = runner.invoke(app, ["envelope", id3, "--validated", str(folder)])
    assert r.exit_code == 1, r.output
    assert "annexB2: not validated: 4 of 14 checks fail" in r.output
    assert "OUTSIDE" in r.output
    cert["cases"][1].update(verdict="pass", passed=True, checks_passed=14)
    (folder / "certificate.json").write_text(json.dumps(cert))
    r = runner.invoke(app, ["envelope", id3, "--validated", str(folder)])
    assert r.exit_code == 0, r.output
    assert "WITHIN" in r.output and "of annexB2" in r.output
    # the default: ./certificate, ocl certify's default output folder
    monkeypatch.chdir(tmp_path)
    folder.rename(tmp_path / "certificate")
    r = runner.invoke(app, ["envelope", id3])
    assert r.exit_code == 0, r.output
    assert "certificate.json" in r.output and "WITHIN" in r.output
    r = runner.invoke(app, ["envelope", str(scenarios_dir() / "annexA_id5.yaml")])
    assert r.exit_code == 1
    assert "2 contact wires, validated with 1 (10.3.3)" in r.output
