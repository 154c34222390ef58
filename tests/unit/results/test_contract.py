"""The typed contract of ``summary.json`` (``ocl_sim.results.contract``) and its JSON Schema.

A real short run's ``summary.json`` validates against ``schemas/summary.schema.json`` and
round-trips through :class:`Summary` byte for byte; a renamed key, a string for a number and a
missing key fail both; a summary of this version written before the strict keys existed loads.
"""

import copy
import json
import typing
from pathlib import Path

import jsonschema
import pytest
from builders import DERIVED_SUMMARY_KEYS
from pydantic import ValidationError

from ocl_sim.assess.checks import check_counts, verdict, with_strict
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.errors import ScenarioError
from ocl_sim.results.contract import (
    Check,
    CheckCounts,
    FilterInfo,
    SolverSettings,
    Summary,
    printed_decimals,
)
from ocl_sim.results.pantograph_results import PantographResult
from ocl_sim.results.summary import PANTOGRAPH_KEYS, SUMMARY_KEYS
from ocl_sim.run.run import run_scenario
from ocl_sim.spec.analysis import FilterSpec
from ocl_sim.spec.kinds import KINDS, schema_filename
from ocl_sim.spec.schema_export import SCHEMAS, schema_text, write_schemas
from ocl_sim.spec.solver import SolverSpec
from ocl_sim.spec.sweep import METRICS

ROOT = Path(__file__).resolve().parents[3]
SCHEMA_FILE = ROOT / "schemas" / "summary.schema.json"


COARSE_SOLVER = (
    "solver: {element_length_m: 1.0, time_step_s: 0.002, contact_stiffness_N_m: 1000000, "
    "damping: {alpha_per_s: 0.0125, beta_s: 0.0001}}"
)


@pytest.fixture(scope="module")
def schema() -> dict:
    data = json.loads(SCHEMA_FILE.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(data)
    return data


@pytest.fixture(scope="module")
def run_result(tmp_path_factory, short_scenario_factory):
    """``summary.json`` of the short annexA_id1 run of tests/conftest.py, on a coarser mesh and
    time step than the default (1 m, 2 ms; no advisory of its own): the file's shape is what
    matters here, not its numbers (a few seconds; the default solver takes about 25 s)."""
    folder = tmp_path_factory.mktemp("contract")
    path = folder / "short_id1.yaml"
    text = short_scenario_factory()
    default = next(line for line in text.splitlines() if line.startswith("solver:"))
    path.write_text(text.replace(default, COARSE_SOLVER), encoding="utf-8")
    return run_scenario(load_scenario(path), folder / "runs", progress=False)


@pytest.fixture(scope="module")
def run_text(run_result) -> str:
    return (run_result.folder / "summary.json").read_text(encoding="utf-8")


@pytest.fixture
def run_data(run_text) -> dict:
    return json.loads(run_text)


def _schema_errors(schema: dict, data) -> list[str]:
    validator = jsonschema.Draft202012Validator(schema)
    return [e.message for e in validator.iter_errors(data)]


# -- the schema file ---------------------------------------------------------------------------
@pytest.mark.parametrize("kind", sorted(set(SCHEMAS) - set(KINDS)))
def test_committed_results_schema_is_not_stale(kind):
    committed = (ROOT / "schemas" / schema_filename(kind)).read_text(encoding="utf-8")
    assert committed == schema_text(kind), "run `ocl schema` and commit schemas/"


def test_ocl_schema_writes_every_schema(tmp_path):
    written = {p.name for p in write_schemas(tmp_path)}
    assert written == {schema_filename(k) for k in SCHEMAS} and "summary.schema.json" in written
    assert (tmp_path / "summary.schema.json").read_text(encoding="utf-8") == schema_text("summary")


def test_the_schema_describes_the_keys(schema):
    assert schema["additionalProperties"] is False
    pantograph = schema["$defs"]["PantographResult"]["properties"]
    assert "9.2" in pantograph["mean_N"]["description"]
    assert "Tables A.6–A.8" in pantograph["std_0_5_N"]["description"]
    check = schema["$defs"]["Check"]
    assert "shown" not in check["required"] and "passed_strict" not in check["required"]
    assert "default" not in check["properties"]["passed_strict"]


# -- (a) a real run ----------------------------------------------------------------------------
def test_a_real_summary_validates_and_round_trips(schema, run_text, run_data, tmp_path):
    assert _schema_errors(schema, run_data) == []
    summary = Summary.model_validate_json(run_text)
    assert summary.to_json() == run_text
    assert Summary.model_validate(run_data).to_json() == run_text
    path = tmp_path / "summary.json"
    path.write_text(run_text, encoding="utf-8")
    assert Summary.from_json_file(path) == summary
    assert Summary.problems(run_data) == [] and Summary.problems(run_text) == []
    # typed access instead of string keys
    p = summary.pantographs[0]
    assert p.std_0_5_N == run_data["pantographs"][0]["std_0_5_N"]
    assert summary.run.passes == run_data["run"]["passes"]
    assert CheckCounts.of(summary.checks).model_dump() == check_counts(run_data["checks"])
    assert summary.verdict == verdict(run_data["checks"]) == run_data["verdict"]


def test_the_run_writes_the_model(run_result, run_text):
    # build_summary makes a Summary; write_summary writes its to_json(), byte for byte
    assert isinstance(run_result.summary, Summary)
    assert run_result.summary.to_json() == run_text
    assert Summary.model_validate_json(run_text) == run_result.summary


def test_the_sweep_metrics_are_result_fields():
    # summary.csv's p<i>.<metric> columns: the same values and order as before the contract,
    # each a number of PantographResult (read by attribute); 9.4's upward movement added last,
    # the median (seed 004) beside the mean
    pinned = "mean_N median_N std_N std_0_5_N std_5_20_N std_0_20_N max_N min_N "
    pinned += "stat_max_N stat_min_N "
    pinned += "skewness excess_kurtosis contact_loss_pct contact_loss_unfiltered_pct "
    pinned += "contact_point_range_mm max_uplift_support_mm max_contact_point_upward_mm"
    assert METRICS == tuple(pinned.split())
    fields = PantographResult.model_fields
    assert all(fields[m].annotation == fields["mean_N"].annotation for m in METRICS)
    assert SUMMARY_KEYS == tuple(Summary.model_fields)
    assert PANTOGRAPH_KEYS == tuple(fields)


def test_labels_and_nan(schema, run_data):
    d = copy.deepcopy(run_data)
    for p in d["pantographs"]:
        p["uplift_at_supports"][0]["label"] = "M13"
    assert _schema_errors(schema, d) == []
    s = Summary.model_validate(d)
    assert s.pantographs[0].uplift_at_supports[0].label == "M13"
    assert s.pantographs[0].uplift_at_supports[1].label is None
    assert json.loads(s.to_json()) == d  # label written where given, absent elsewhere
    # NaN given in Python is null in the file
    d["pantographs"][0]["skewness"] = float("nan")
    s = Summary.model_validate(d)
    assert s.pantographs[0].skewness is None
    assert json.loads(s.to_json())["pantographs"][0]["skewness"] is None


# -- (b) what fails ----------------------------------------------------------------------------
def _rename(d, old, new):
    d[new] = d.pop(old)


EDITS = {
    "renamed pantograph key": lambda s: _rename(s["pantographs"][0], "std_0_5_N", "std_0_5Hz_N"),
    "renamed check key": lambda s: _rename(s["checks"][0], "passed_strict", "passed_strct"),
    "renamed top key": lambda s: _rename(s, "verdict_strict", "strict_verdict"),
    "string for a number": lambda s: s["pantographs"][0].update(mean_N="143.0"),
    "boolean for a number": lambda s: s.update(speed_kmh=True),
    "missing pantograph value": lambda s: s["pantographs"][0].pop("std_N"),
    "missing block": lambda s: s.pop("equilibrium"),
    "missing check key": lambda s: s["checks"][0].pop("clause"),
    "unknown verdict": lambda s: s.update(verdict="ok"),
    "no pantograph": lambda s: s.update(pantographs=[]),
    "section of three": lambda s: s["analysis_section_m"].append(400.0),
    "not a sha256": lambda s: s.update(input_sha256="abc"),
}


@pytest.mark.parametrize("edit", EDITS.values(), ids=EDITS)
def test_each_malformed_summary_fails_both(schema, run_data, edit):
    d = copy.deepcopy(run_data)
    edit(d)
    assert _schema_errors(schema, d), "the JSON Schema accepted it"
    with pytest.raises(ValidationError):
        Summary.model_validate(d)
    with pytest.raises(ValidationError):
        Summary.model_validate_json(json.dumps(d))


def test_a_decimal_for_an_integer_fails_the_model(run_data):
    # JSON Schema counts 2.0 as an integer (draft 2020-12, 6.1.1), the model does not
    d = copy.deepcopy(run_data)
    d["run"]["passes"] = 2.0
    with pytest.raises(ValidationError, match="run.passes"):
        Summary.model_validate(d)


def _with_a_failed_check(s):
    """``s`` with its first check failed, counts and verdicts as the run would write them."""
    s["checks"][0].update(passed=False, passed_strict=False)
    s.update(check_counts(s["checks"]), verdict="fail", verdict_strict="fail")
    return s


FORGED = {
    "forged pass": (
        lambda s: _with_a_failed_check(s).update(verdict="pass"),
        'verdict: is "pass", expected "fail" (from checks and untrustworthy_reasons)',
    ),
    "count": (
        lambda s: s.update(checks_total=s["checks_total"] + 1),
        "checks_total: is {checks_total}, expected {n}",
    ),
    "check flipped": (
        lambda s: s["checks"][0].update(passed=not s["checks"][0]["passed"]),
        "checks_passed: is {checks_passed}, expected",
    ),
    "index": (lambda s: s["pantographs"][0].update(index=2), "pantographs[0].index: is 2"),
    "check of no pantograph": (
        lambda s: s["checks"][0].update(pantograph=3),
        "checks[0].pantograph: is 3, expected 1 to 1",
    ),
    "trustworthy with reasons": (
        lambda s: s.update(untrustworthy_reasons=["uplift above the system height"]),
        "trustworthy: is true, expected false",
    ),
}


@pytest.mark.parametrize("edit, expected", FORGED.values(), ids=FORGED)
def test_what_does_not_follow_from_the_checks_is_refused(run_data, edit, expected):
    d = copy.deepcopy(run_data)
    edit(d)
    expected = expected.format(n=len(d["checks"]), **d)
    problems = Summary.problems(d)
    assert any(line.startswith(expected) for line in problems), problems


def test_a_broken_file_is_a_located_error(tmp_path, run_data):
    path = tmp_path / "summary.json"
    d = copy.deepcopy(run_data)
    d["pantographs"][0]["mean_N"] = "143"
    path.write_text(json.dumps(d), encoding="utf-8")
    with pytest.raises(ScenarioError) as err:
        Summary.from_json_file(path)
    assert err.value.exit_code == 2
    assert err.value.messages == [f"{path}: pantographs[0].mean_N: Input should be a valid number"]
    path.write_text("{", encoding="utf-8")
    with pytest.raises(ScenarioError, match="Invalid JSON"):
        Summary.from_json_file(path)
    assert Summary.problems([]) and Summary.problems(None)


# -- (c) older summaries of this version ------------------------------------------------------
def test_a_summary_without_the_strict_keys_loads(schema, run_text, run_data):
    old = copy.deepcopy(run_data)
    for key in DERIVED_SUMMARY_KEYS:
        del old[key]
    for c in old["checks"]:
        del c["shown"], c["passed_strict"]
    assert _schema_errors(schema, old) == []
    s = Summary.model_validate(old)
    # every derived key is what the run wrote: the file comes back as it was
    assert s.to_json() == run_text
    del old["run"]["advisories"]
    s = Summary.model_validate(old)
    assert s.run.advisories == [] and s.untrustworthy_reasons == [] and s.trustworthy is True


OLD_CHECKS = [
    # value, lower, upper, quantity, clause (A.6: rounded; contact loss and line tests: not)
    (86.32, 71.0, 86.0, "min_force_N", "A.4, Table A.6"),
    (86.6, 71.0, 86.0, "min_force_N", "A.4, Table A.6"),
    (33.46, 31.9, 34.8, "sigma_N", "A.4, Table A.6"),
    (0.0, 0.0, 0.0, "contact_loss_pct", "A.4, Table A.6"),
    (50.0, 40.0, 60.0, "sigma_N", "10.2, Table 2 (measured: Table B.40)"),
    (None, 71.0, 86.0, "min_force_N", "A.4, Table A.6"),
]


@pytest.mark.parametrize("value, lower, upper, quantity, clause", OLD_CHECKS)
def test_older_checks_are_derived_as_with_strict(value, lower, upper, quantity, clause):
    passed = value is not None and lower <= round(value, printed_decimals(lower, upper)) <= upper
    old = dict(quantity=quantity, pantograph=1, value=value, lower=lower, upper=upper)
    old.update(passed=passed, clause=clause)
    expected = with_strict(old)
    got = Check.model_validate(old)
    assert (got.shown, got.passed_strict) == (expected["shown"], expected["passed_strict"])


def test_the_literals_are_those_of_the_scenario_language():
    for model, spec, key in [
        (SolverSettings, SolverSpec, "integrator"),
        (SolverSettings, SolverSpec, "rayleigh_on"),
        (FilterInfo, FilterSpec, "kind"),
    ]:
        ours = typing.get_args(model.model_fields[key].annotation)
        assert ours == typing.get_args(spec.model_fields[key].annotation), key
