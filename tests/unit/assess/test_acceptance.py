"""The acceptance checks (docs/acceptance.md) against the values of standards/en50367.yaml."""

from pathlib import Path

import pytest
from builders import pantograph_dict

from ocl_sim.assess.acceptance import acceptance_advisories, assess_acceptance
from ocl_sim.assess.checks import assess, verdict
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.results.contract import Check
from ocl_sim.standards.en50367 import contact_loss_limit_pct, max_mean_force_N

ROOT = Path(__file__).resolve().parents[3]
COMPONENTS = ROOT / "scenarios" / "components"


def _scenario(tmp_path: Path, speed_kmh: float = 250.0, extra_cat: str = "", target: str = ""):
    text = f"""name: user_line
catenary:
  include: {COMPONENTS / "catenaries" / "annexA_ac_simple.yaml"}
  uniform: {{n_spans: 10}}
{extra_cat}pantographs:
  AC: {{include: {COMPONENTS / "pantographs" / "annexA_ac.yaml"}}}
operation:
  speed_kmh: {speed_kmh}
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 120}}}}
solver: {{include: {COMPONENTS / "solver" / "default.yaml"}}}
analysis:
  section: {{kind: middle_spans, n_spans: 2}}
{target}"""
    path = tmp_path / "user_line.yaml"
    path.write_text(text, encoding="utf-8")
    return load_scenario(path).scenario


def _result(**values):
    base = dict(mean_N=120.0, std_N=30.0, max_N=200.0, stat_min_N=30.0, contact_loss_pct=0.0)
    return pantograph_dict(1, **(base | values))


def _by_quantity(checks):
    return {c["quantity"]: c for c in checks}


def test_acceptance_is_the_default_target(tmp_path):
    sc = _scenario(tmp_path)
    assert sc.validation.dynamic.kind == "acceptance"
    assert _by_quantity(assess([_result()], sc)).keys() == {
        "mean_force_N",
        "sigma_N",
        "max_force_N",
        "stat_min_force_N",
        "contact_loss_pct",
    }


def test_each_limit_is_the_source_value_and_each_check_is_informative(tmp_path):
    sc = _scenario(tmp_path, speed_kmh=250.0)
    checks = _by_quantity(assess_acceptance([_result()], sc))
    assert checks["mean_force_N"]["upper"] == pytest.approx(max_mean_force_N(250.0))
    assert checks["mean_force_N"]["lower"] is None  # our sources give only the maximum
    assert checks["sigma_N"]["upper"] == pytest.approx(0.3 * 120.0)
    assert checks["max_force_N"]["upper"] == 350.0
    assert checks["contact_loss_pct"]["upper"] == contact_loss_limit_pct(250.0) == 0.1
    assert all(c["informative"] and "EN 50367" in c["clause"] for c in checks.values())
    assert all(Check.model_validate(c).passed for c in checks.values())


@pytest.mark.parametrize(
    ("values", "failing"),
    [
        ({"mean_N": 131.0, "std_N": 30.0}, "mean_force_N"),  # 130.6 N at 250 km/h
        ({"std_N": 36.1}, "sigma_N"),  # 0.3 x 120 = 36
        ({"max_N": 350.5}, "max_force_N"),
        ({"stat_min_N": 0.0}, "stat_min_force_N"),  # strict: > 0
        ({"contact_loss_pct": 0.11}, "contact_loss_pct"),
    ],
)
def test_a_value_beyond_its_limit_fails_that_check_only(tmp_path, values, failing):
    checks = assess_acceptance([_result(**values)], _scenario(tmp_path))
    assert [c["quantity"] for c in checks if not c["passed"]] == [failing]
    assert verdict(checks) == "fail"


def test_contact_loss_limit_changes_above_250_kmh(tmp_path):
    checks = _by_quantity(assess_acceptance([_result()], _scenario(tmp_path, speed_kmh=251.0)))
    assert checks["contact_loss_pct"]["upper"] == 0.2


def test_uplift_is_checked_against_half_the_steady_arm_clearance(tmp_path):
    extra = "  steady_arm: {uplift_clearance_mm: 100}\n"
    sc = _scenario(tmp_path, extra_cat=extra)
    ok = _by_quantity(assess_acceptance([_result()], sc))["max_uplift_support_mm"]
    assert (ok["value"], ok["upper"], ok["passed"]) == (51.0, 50.0, False)  # 2 x 51 > 100
    assert acceptance_advisories(sc) == []


def test_without_clearance_or_for_dc_the_check_is_left_out_with_an_advisory(tmp_path):
    target = "validation:\n  dynamic: {kind: acceptance, system: DC}\n"
    sc = _scenario(tmp_path, target=target)
    quantities = _by_quantity(assess_acceptance([_result()], sc))
    assert "mean_force_N" not in quantities and "max_uplift_support_mm" not in quantities
    notes = acceptance_advisories(sc)
    assert len(notes) == 2 and "DC" in notes[0] and "uplift_clearance_mm" in notes[1]


def test_a_non_finite_value_fails(tmp_path):
    checks = assess_acceptance([_result(max_N=float("nan"))], _scenario(tmp_path))
    assert not _by_quantity(checks)["max_force_N"]["passed"]
