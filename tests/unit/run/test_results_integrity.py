"""Integrity of a run folder without running anything: manifest.json and summary.json against
its contract, ``ocl_sim.results.contract`` (the whole path through ``ocl report`` is in
tests/integration/test_report_rerender.py)."""

import copy
import hashlib
import json

import pytest
from builders import DERIVED_SUMMARY_KEYS, summary_dict

from ocl_sim.errors import ScenarioError
from ocl_sim.results.contract import Summary
from ocl_sim.results.manifest import BOUND_FILES, MANIFEST_NAME, file_sha256, write_manifest
from ocl_sim.results.summary import SUMMARY_KEYS
from ocl_sim.run.folder import read_run_folder


@pytest.fixture
def summary():
    return summary_dict()


def test_a_sound_summary_has_no_problems(summary):
    assert set(SUMMARY_KEYS) == set(summary)
    assert Summary.problems(summary) == []
    # the keys derived from the checks may be absent (older summaries of this version)
    for key in DERIVED_SUMMARY_KEYS:
        lean = {k: v for k, v in summary.items() if k != key}
        assert Summary.problems(lean) == []
    # the contract forbids unknown keys (extra="forbid"): a renamed or forged key is refused,
    # not ignored (the structure checker before it let new keys through)
    assert Summary.problems({**summary, "new_key": [1, "x"]}) == [
        "new_key: Extra inputs are not permitted"
    ]


@pytest.mark.parametrize(
    "edit, expected",
    [
        (lambda s: s.pop("pantographs"), "pantographs: Field required"),
        (lambda s: s.pop("run"), "run: Field required"),  # no block is optional any more
        (lambda s: s.update(speed_kmh=True), "speed_kmh: Input should be a valid number"),
        (lambda s: s.update(input_sha256="abc"), "input_sha256: String should match pattern"),
        (lambda s: s["input_files"].update(x=1), "input_files.x: Input should be a valid string"),
        (lambda s: s["pantographs"][1].update(index=3), "pantographs[1].index: is 3, expected 2"),
        (lambda s: s["pantographs"][0].pop("std_N"), "pantographs[0].std_N: Field required"),
        (
            lambda s: s["pantographs"][0].update(std_0_5Hz_N=1.0),  # a renamed key: refused
            "pantographs[0].std_0_5Hz_N: Extra inputs are not permitted",
        ),
        (
            lambda s: s.update(
                pantographs=[], checks=[], checks_total=0, checks_passed=0, checks_passed_strict=0
            ),
            "pantographs: List should have at least 1 item",
        ),
        (
            lambda s: s["pantographs"][1]["uplift_at_supports"].append(
                {"support": "a", "x_m": 1.0, "uplift_mm": 2.0}
            ),
            "pantographs[1].uplift_at_supports: has 2, expected 1 entries",
        ),
        (lambda s: s["checks"][0].update(pantograph=5), "checks[0].pantograph: is 5, expected"),
        (lambda s: s.update(checks_passed=2), "checks_passed: is 2, expected 1 (from checks"),
        (lambda s: s.update(verdict="pass"), 'verdict: is "pass", expected "fail" (from checks'),
        (
            lambda s: s.update(
                checks=[], verdict="pass", checks_total=0, checks_passed=0, checks_passed_strict=0
            ),
            'verdict: is "pass", expected "none" (from checks',
        ),
        (
            lambda s: s["equilibrium"]["slack_at_rest"].append(
                {"span": 1, "x_m": 1.0, "gap_mm": 2.0}
            ),
            "equilibrium.slack_at_rest[0].tension_length: Field required",
        ),
    ],
)
def test_each_problem_is_one_line_with_its_field_path(summary, edit, expected):
    s = copy.deepcopy(summary)
    edit(s)
    problems = Summary.problems(s)
    assert any(p.startswith(expected) for p in problems), problems


@pytest.mark.parametrize("value", [None, 1, [], True, "1", "[]"])
def test_a_top_level_that_is_no_object(value):
    # parsed JSON, or JSON text (a str) that Summary.problems parses first
    (problem,) = Summary.problems(value)
    assert problem.startswith(("Input should be a valid dictionary", "Input should be an object"))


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
        f'{folder / "summary.json"}: verdict: is "pass", expected "fail" (from checks and '
        "untrustworthy_reasons)"
    ]


def test_no_manifest_means_unverified_and_refused(tmp_path, summary):
    folder = _folder(tmp_path, summary)
    with pytest.raises(ScenarioError, match=r"manifest.json: missing, expected the manifest"):
        read_run_folder(folder)
    assert not (folder / MANIFEST_NAME).exists()
