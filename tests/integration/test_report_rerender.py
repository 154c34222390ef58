"""`ocl report RUN_DIR`: re-render report.html from a run folder's own files, and refuse a
folder whose files were edited or do not belong together (issue 13, item 3)."""

import hashlib
import json
import shutil

import pytest
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.results.manifest import BOUND_FILES, MANIFEST_NAME, write_manifest

runner = CliRunner()


def _run(base, short_scenario_factory, name, speed_kmh=None):
    text = short_scenario_factory(name, static=False)
    if speed_kmh is not None:
        text = text.replace("speed_kmh: 275", f"speed_kmh: {speed_kmh}")
    scenario = base / f"{name}.yaml"
    scenario.write_text(text, encoding="utf-8")
    result = runner.invoke(app, ["run", str(scenario), "-o", str(base / "out"), "--quiet"])
    assert result.exit_code in (0, 1), result.output
    return base / "out" / name


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory, short_scenario_factory):
    return _run(tmp_path_factory.mktemp("rerender"), short_scenario_factory, "short_report")


@pytest.fixture(scope="module")
def other_run_folder(tmp_path_factory, short_scenario_factory):
    """A second run of the same scenario name at another speed: other numbers, other files."""
    base = tmp_path_factory.mktemp("rerender_other")
    return _run(base, short_scenario_factory, "short_report", speed_kmh=250)


@pytest.fixture
def copy(run_folder, tmp_path):
    target = tmp_path / "short_report"
    shutil.copytree(run_folder, target)
    return target


def _state(folder):
    """Every entry of the folder with its bytes and modification time."""
    return {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in sorted(folder.iterdir())}


def _refused(folder, *expected):
    """``ocl report folder`` exits 2 with one located line per file and writes nothing."""
    before = _state(folder)
    result = runner.invoke(app, ["report", str(folder)])
    assert result.exit_code == 2, result.output
    # a clean exit (typer.Exit), not an exception escaping the command
    assert isinstance(result.exception, SystemExit), result.exception
    assert "Traceback" not in result.output
    for text in expected:
        assert text in result.output, result.output
    assert _state(folder) == before  # nothing written, no .tmp-* left
    return result.output.strip().splitlines()


def _edit_summary(folder, edit):
    path = folder / "summary.json"
    s = json.loads(path.read_text(encoding="utf-8"))
    edit(s)
    path.write_text(json.dumps(s, indent=2) + "\n", encoding="utf-8")
    return s


# -- an untouched folder ----------------------------------------------------------------------
def test_rerender_reproduces_the_report_of_the_run(run_folder):
    original = (run_folder / "report.html").read_text(encoding="utf-8")
    (run_folder / "report.html").unlink()
    result = runner.invoke(app, ["report", str(run_folder)])
    assert result.exit_code == 0, result.output
    again = (run_folder / "report.html").read_text(encoding="utf-8")
    # the same figures, checks and hashes; only the header's date may differ
    summary = json.loads((run_folder / "summary.json").read_text(encoding="utf-8"))
    assert summary["input_sha256"] in again
    assert len(again) == pytest.approx(len(original), rel=0.01)
    assert again.count("<svg") == original.count("<svg") > 0
    assert not [p for p in run_folder.iterdir() if p.name.startswith(".tmp-")]
    mode = (run_folder / "report.html").stat().st_mode & 0o777
    assert mode == (run_folder / "summary.json").stat().st_mode & 0o777  # not mkstemp's 0600


def test_rerendered_report_says_so(run_folder):
    result = runner.invoke(app, ["report", str(run_folder)])
    assert result.exit_code == 0, result.output
    html = (run_folder / "report.html").read_text(encoding="utf-8")
    assert "rendered again from the run folder" in html


def test_the_run_writes_a_manifest_of_its_files(run_folder):
    manifest = json.loads((run_folder / MANIFEST_NAME).read_text(encoding="utf-8"))
    assert manifest["format"] == "ocl-sim run manifest" and manifest["format_version"] == 1
    assert manifest["algorithm"] == "sha256"
    assert set(manifest["files"]) == {*BOUND_FILES, "report.txt"}  # report.html: ocl report's
    for name, digest in manifest["files"].items():
        assert hashlib.sha256((run_folder / name).read_bytes()).hexdigest() == digest
    # re-rendering replaces report.html only: the manifest still holds
    assert runner.invoke(app, ["report", str(run_folder)]).exit_code == 0
    for name, digest in manifest["files"].items():
        assert hashlib.sha256((run_folder / name).read_bytes()).hexdigest() == digest


def test_a_deleted_report_txt_is_no_reason_to_refuse(copy):
    (copy / "report.txt").unlink()
    result = runner.invoke(app, ["report", str(copy)])
    assert result.exit_code == 0, result.output


# -- incomplete or older folders --------------------------------------------------------------
def test_incomplete_folder_exits_2_and_writes_nothing(tmp_path):
    folder = tmp_path / "not_a_run"
    folder.mkdir()
    (folder / "summary.json").write_text("{}", encoding="utf-8")
    result = runner.invoke(app, ["report", str(folder)])
    assert result.exit_code == 2
    assert "scenario.resolved.yaml, timeseries.h5 missing" in result.output
    assert "Traceback" not in result.output
    assert sorted(p.name for p in folder.iterdir()) == ["summary.json"]


def test_a_folder_without_manifest_is_refused_with_advice_to_rerun(copy):
    (copy / MANIFEST_NAME).unlink()
    (lines,) = [_refused(copy, f"{copy / MANIFEST_NAME}: missing, expected the manifest")]
    assert len(lines) == 1 and "run the scenario again" in lines[0]
    assert f"ocl run {copy / 'scenario.resolved.yaml'}" in lines[0]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("{not json", "not valid JSON"),
        ("[]", "is a list, expected an object"),
        ('{"format": "ocl-sim run manifest", "format_version": 2}', "format_version is 2"),
        (None, 'files lists "../../etc/passwd", expected only'),
        (None, "files lacks timeseries.h5"),
    ],
)
def test_a_malformed_manifest_is_refused(copy, text, expected):
    path = copy / MANIFEST_NAME
    if text is None:
        m = json.loads(path.read_text(encoding="utf-8"))
        if "passwd" in expected:
            m["files"]["../../etc/passwd"] = "0" * 64
        else:
            del m["files"]["timeseries.h5"]
        text = json.dumps(m)
    path.write_text(text, encoding="utf-8")
    (line,) = _refused(copy, f"{path}: ", expected)


# -- edited files -----------------------------------------------------------------------------
def test_an_edited_number_in_summary_is_refused(copy):
    _edit_summary(
        copy, lambda s: s["pantographs"][0].update(std_N=s["pantographs"][0]["std_N"] - 3)
    )
    (line,) = _refused(copy, f"{copy / 'summary.json'}: SHA-256 ", "does not match manifest.json")
    assert ", expected " in line and "run the scenario again" in line


def test_a_forged_pass_is_refused(copy):
    def forge(s):
        for c in s["checks"]:
            c.update(passed=True, passed_strict=True)
        s.update(verdict="pass", verdict_strict="pass")
        s.update(checks_passed=len(s["checks"]), checks_passed_strict=len(s["checks"]))

    _edit_summary(copy, forge)
    _refused(copy, f"{copy / 'summary.json'}: SHA-256 ", "does not match manifest.json, expected")


def test_a_forged_verdict_is_refused_even_with_a_recomputed_manifest(copy):
    """A naive forger who also rewrites the manifest: the verdict must follow from the checks."""
    s = json.loads((copy / "summary.json").read_text(encoding="utf-8"))
    assert s["verdict"] == "fail"  # 8 of 9 checks pass in the short run (see test_run_cli)
    _edit_summary(copy, lambda s: s.update(verdict="pass"))
    write_manifest(copy)
    (line,) = _refused(copy, f'{copy / "summary.json"}: verdict: is "pass", expected')


def test_an_edited_scenario_is_refused_and_the_report_kept(copy):
    before = (copy / "report.html").read_bytes()
    resolved = copy / "scenario.resolved.yaml"
    resolved.write_text(
        resolved.read_text(encoding="utf-8").replace("speed_kmh: 275.0", "speed_kmh: 250.0"),
        encoding="utf-8",
    )
    _refused(copy, f"{resolved}: SHA-256 ", "does not match manifest.json")
    # with the manifest recomputed, the scenario still is not the one summary.json was made of
    write_manifest(copy)
    _refused(copy, f"{resolved}: does not match summary.json")
    assert (copy / "report.html").read_bytes() == before


def test_an_edited_report_txt_is_refused(copy):
    path = copy / "report.txt"
    path.write_text(path.read_text(encoding="utf-8").replace("fail", "pass"), encoding="utf-8")
    _refused(copy, f"{path}: SHA-256 ", "does not match manifest.json")


# -- files of two runs ------------------------------------------------------------------------
def test_a_foreign_timeseries_is_refused(copy, other_run_folder):
    shutil.copyfile(other_run_folder / "timeseries.h5", copy / "timeseries.h5")
    (line,) = _refused(copy, f"{copy / 'timeseries.h5'}: SHA-256 ", "does not match manifest.json")


def test_a_summary_and_manifest_of_another_run_are_refused(copy, other_run_folder):
    for name in ("summary.json", "timeseries.h5", MANIFEST_NAME):
        shutil.copyfile(other_run_folder / name, copy / name)
    lines = _refused(copy, f"{copy / 'scenario.resolved.yaml'}: SHA-256 ")
    assert len(lines) == 2  # scenario.resolved.yaml and report.txt are the first run's


def test_several_folders_are_all_checked_before_any_is_written(copy, other_run_folder, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(other_run_folder, bad)
    shutil.copyfile(copy / "summary.json", bad / "summary.json")
    good_before = _state(copy)
    result = runner.invoke(app, ["report", str(copy), str(bad)])
    assert result.exit_code == 2, result.output
    assert f"{bad / 'summary.json'}: SHA-256 " in result.output
    assert _state(copy) == good_before  # the good folder is not written either


# -- malformed summary.json -------------------------------------------------------------------
def _drop_pantographs(s):
    del s["pantographs"]


MALFORMED = {
    "not JSON": (lambda p: p.write_text('{"scenario": "short_report",', "utf-8"), "not valid JSON"),
    "not UTF-8": (lambda p: p.write_bytes(b'{"scenario": "\xff"}'), "not UTF-8"),
    "deeply nested": (lambda p: p.write_text("[" * 100_000 + "]" * 100_000), "not valid JSON"),
    # the lines of the results contract (ocl_sim.results.contract.Summary): field path, message
    "a list": (lambda p: p.write_text("[]", "utf-8"), "Input should be a valid dictionary"),
    "missing pantographs": (_drop_pantographs, "pantographs: Field required"),
    "mean_N a string": (
        lambda s: s["pantographs"][0].update(mean_N="143"),
        "pantographs[0].mean_N: Input should be a valid number",
    ),
    "checks an object": (lambda s: s.update(checks={}), "checks: Input should be a valid list"),
    "section of one number": (
        lambda s: s.update(analysis_section_m=[1.0]),
        "analysis_section_m: List should have at least 2 items",
    ),
    "passed a string": (
        lambda s: s["checks"][0].update(passed="yes"),
        "checks[0].passed: Input should be a valid boolean",
    ),
    "verdict a number": (
        lambda s: s.update(verdict=1),
        "verdict: Input should be 'pass', 'fail', 'none' or 'untrustworthy'",
    ),
    "filter missing a key": (
        lambda s: s["filter"].pop("cutoff_Hz"),
        "filter.cutoff_Hz: Field required",
    ),
}


@pytest.mark.parametrize("case", list(MALFORMED))
def test_a_malformed_summary_is_one_located_line(copy, case):
    edit, expected = MALFORMED[case]
    path = copy / "summary.json"
    if case in ("not JSON", "not UTF-8", "deeply nested", "a list"):
        edit(path)
    else:
        _edit_summary(copy, edit)
    # unsealed: the hash says the file was edited
    (line,) = _refused(copy, f"{path}: SHA-256 ")
    # sealed again (as a forger could): the structure is checked, one line, no traceback
    write_manifest(copy)
    (line,) = _refused(copy, f"{path}: ", expected)


def test_a_renamed_key_is_refused_not_ignored(copy):
    # the contract forbids unknown keys (extra="forbid"): a renamed or forged key is an error
    # of its own, beside the key it replaced, which is missing
    path = copy / "summary.json"
    p0 = "pantographs[0]"
    _edit_summary(
        copy, lambda s: s["pantographs"][0].update(std_0_5Hz_N=s["pantographs"][0].pop("std_0_5_N"))
    )
    write_manifest(copy)
    lines = _refused(copy)
    assert lines == [
        f"{path}: {p0}.std_0_5_N: Field required",
        f"{path}: {p0}.std_0_5Hz_N: Extra inputs are not permitted",
    ]


def test_a_malformed_timeseries_is_one_located_line(copy):
    (copy / "timeseries.h5").write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 100)
    write_manifest(copy)
    (line,) = _refused(copy, f"{copy / 'timeseries.h5'}: cannot be read")
