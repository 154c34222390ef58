"""Integrity of a run folder without running anything: manifest.json and the structure of
summary.json (issue 13, item 3; the whole path through ``ocl report`` is in
tests/integration/test_report_rerender.py)."""

import copy
import hashlib
import json

import pytest

from ocl_sim.errors import ScenarioError
from ocl_sim.results.manifest import BOUND_FILES, MANIFEST_NAME, file_sha256, write_manifest
from ocl_sim.results.summary import PANTOGRAPH_KEYS, SUMMARY_KEYS, summary_problems
from ocl_sim.run.folder import read_run_folder


def _pantograph(index):
    p = {k: 1.5 for k in PANTOGRAPH_KEYS}
    p.update(
        index=index,
        name="AC",
        contact_loss_pct=None,  # NaN is written as null
        uplift_at_supports=[{"support": "uniform/5", "x_m": 220.0, "uplift_mm": 51.0}],
    )
    return p


def _check(passed, pantograph=1):
    return {
        "quantity": "mean_force_N",
        "pantograph": pantograph,
        "value": 143.1,
        "shown": 143,
        "lower": 141,
        "upper": 145,
        "passed": passed,
        "passed_strict": passed,
        "clause": "A.4, Table A.6",
    }


@pytest.fixture
def summary():
    return {
        "scenario": "s",
        "ocl_sim_version": "0.1.0",
        "input_sha256": "ab" * 32,
        "input_files": {"/x/s.yaml": "cd" * 32},
        "speed_kmh": 275.0,
        "filter": {
            "kind": "butterworth",
            "order": 6,
            "cutoff_Hz": 20.0,
            "design_cutoff_Hz": 21.5,
            "zero_phase": True,
            "effective_order": 12,
            "note": "low-pass",
        },
        "analysis_section_m": [110.0, 220.0],
        "solver": {
            "element_length_m": 0.5,
            "time_step_s": 0.001,
            "integrator": "newmark",
            "contact_stiffness_N_m": 1e6,
            "hht_alpha": 0.0,
            "rayleigh_on": "wires",
        },
        "run": {"leading_x0_m": -80.0, "run_in_m": [190.0], "duration_s": 2.0, "passes": 1},
        "equilibrium": {"droppers": 90, "slack_at_rest": []},
        "pantographs": [_pantograph(1), _pantograph(2)],
        "checks": [_check(True), _check(False, 2)],
        "checks_total": 2,
        "checks_passed": 1,
        "checks_passed_strict": 1,
        "verdict": "fail",
        "verdict_strict": "fail",
    }


def test_a_sound_summary_has_no_problems(summary):
    assert set(SUMMARY_KEYS) <= set(summary)
    assert summary_problems(summary) == []
    # keys the report does not need may be absent (older summaries), new ones may be added
    for key in ("run", "equilibrium", "checks_total", "verdict_strict"):
        lean = {k: v for k, v in summary.items() if k != key}
        assert summary_problems(lean) == []
    assert summary_problems({**summary, "new_key": [1, "x"]}) == []


@pytest.mark.parametrize(
    "edit, expected",
    [
        (lambda s: s.pop("pantographs"), "pantographs: missing, expected"),
        (lambda s: s.update(speed_kmh=True), "speed_kmh: is a boolean, expected a number"),
        (lambda s: s.update(input_sha256="abc"), "input_sha256: is a string, expected 64"),
        (lambda s: s["input_files"].update(x=1), 'input_files["x"]: is a number, expected'),
        (lambda s: s["pantographs"][1].update(index=3), "pantographs[1].index: is 3, expected 2"),
        (lambda s: s["pantographs"][0].pop("std_N"), "pantographs[0].std_N: missing"),
        (
            lambda s: s.update(
                pantographs=[], checks=[], checks_total=0, checks_passed=0, checks_passed_strict=0
            ),
            "pantographs: is empty",
        ),
        (
            lambda s: s["pantographs"][1]["uplift_at_supports"].append(
                {"support": "a", "x_m": 1.0, "uplift_mm": 2.0}
            ),
            "pantographs[1].uplift_at_supports: has 2 entries, expected 1",
        ),
        (lambda s: s["checks"][0].update(pantograph=5), "checks[0].pantograph: is 5, expected"),
        (lambda s: s.update(checks_passed=2), "checks_passed: is 2, expected 1 (from checks)"),
        (lambda s: s.update(verdict="pass"), 'verdict: is "pass", expected "pass" only where'),
        (
            lambda s: s.update(
                checks=[], verdict="pass", checks_total=0, checks_passed=0, checks_passed_strict=0
            ),
            'verdict: is "pass", expected "pass" only where every check passed (0 of 0',
        ),
        (
            lambda s: s["equilibrium"]["slack_at_rest"].append(
                {"span": 1, "x_m": 1.0, "gap_mm": 2.0}
            ),
            "equilibrium.slack_at_rest[0].tension_length: missing",
        ),
    ],
)
def test_each_problem_is_one_line_with_its_field_path(summary, edit, expected):
    s = copy.deepcopy(summary)
    edit(s)
    problems = summary_problems(s)
    assert len(problems) == 1 and problems[0].startswith(expected), problems


@pytest.mark.parametrize(
    "value, kind",
    [(None, "null"), (1, "a number"), ("x", "a string"), ([], "a list"), (True, "a boolean")],
)
def test_a_top_level_that_is_no_object(value, kind):
    assert summary_problems(value) == [f"the top level: is {kind}, expected an object"]


def _folder(tmp_path, summary):
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "scenario.resolved.yaml").write_text("name: s\n", encoding="utf-8")
    (folder / "summary.json").write_text(json.dumps(summary), encoding="utf-8")
    (folder / "timeseries.h5").write_bytes(b"not read in these tests")
    (folder / "report.txt").write_text("verdict: fail\n", encoding="utf-8")
    return folder


def test_manifest_lists_the_sha256_of_the_files(tmp_path, summary):
    folder = _folder(tmp_path, summary)
    path = write_manifest(folder)
    m = json.loads(path.read_text(encoding="utf-8"))
    assert list(m["files"]) == [*BOUND_FILES, "report.txt"]
    for name, digest in m["files"].items():
        assert digest == hashlib.sha256((folder / name).read_bytes()).hexdigest()
        assert digest == file_sha256(folder / name)
    (folder / "report.txt").unlink()
    assert "report.txt" not in json.loads(write_manifest(folder).read_text())["files"]
    (folder / "timeseries.h5").unlink()
    with pytest.raises(ValueError, match="timeseries.h5 missing"):
        write_manifest(folder)


def test_every_edited_file_is_named(tmp_path, summary):
    folder = _folder(tmp_path, summary)
    write_manifest(folder)
    (folder / "timeseries.h5").write_bytes(b"another run")
    (folder / "report.txt").write_text("verdict: pass\n", encoding="utf-8")
    with pytest.raises(ScenarioError) as err:
        read_run_folder(folder)
    lines = err.value.messages
    assert [line.split(":")[0] for line in lines] == [
        str(folder / "timeseries.h5"),
        str(folder / "report.txt"),
    ]
    assert all("does not match manifest.json, expected " in line for line in lines)


def test_summary_problems_are_located_in_the_file(tmp_path, summary):
    folder = _folder(tmp_path, {**summary, "verdict": "pass"})
    write_manifest(folder)
    with pytest.raises(ScenarioError) as err:
        read_run_folder(folder)
    assert err.value.exit_code == 2
    assert err.value.messages == [
        f'{folder / "summary.json"}: verdict: is "pass", expected "pass" only where every check '
        "passed (1 of 2 checks pass)"
    ]


def test_no_manifest_means_unverified_and_refused(tmp_path, summary):
    folder = _folder(tmp_path, summary)
    with pytest.raises(ScenarioError, match=r"manifest.json: missing, expected the manifest"):
        read_run_folder(folder)
    assert not (folder / MANIFEST_NAME).exists()
