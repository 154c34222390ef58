"""`ocl report RUN_DIR`: re-render report.html from a run folder's own files."""

import json

import pytest
from typer.testing import CliRunner

from ocl_sim.cli import app

runner = CliRunner()


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory, short_scenario_factory):
    base = tmp_path_factory.mktemp("rerender")
    scenario = base / "short_report.yaml"
    scenario.write_text(short_scenario_factory("short_report", static=False), encoding="utf-8")
    result = runner.invoke(app, ["run", str(scenario), "-o", str(base / "out"), "--quiet"])
    assert result.exit_code in (0, 1), result.output
    return base / "out" / "short_report"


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


def test_incomplete_folder_exits_2_and_writes_nothing(tmp_path):
    folder = tmp_path / "not_a_run"
    folder.mkdir()
    (folder / "summary.json").write_text("{}", encoding="utf-8")
    result = runner.invoke(app, ["report", str(folder)])
    assert result.exit_code == 2
    assert "scenario.resolved.yaml, timeseries.h5 missing" in result.output
    assert "Traceback" not in result.output
    assert sorted(p.name for p in folder.iterdir()) == ["summary.json"]


def test_mismatched_scenario_exits_2_and_keeps_the_report(run_folder, tmp_path):
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(run_folder, copy)
    before = (copy / "report.html").read_bytes()
    resolved = copy / "scenario.resolved.yaml"
    resolved.write_text(
        resolved.read_text(encoding="utf-8").replace("speed_kmh: 275.0", "speed_kmh: 250.0"),
        encoding="utf-8",
    )
    result = runner.invoke(app, ["report", str(copy)])
    assert result.exit_code == 2, result.output
    assert "does not match summary.json" in result.output
    assert (copy / "report.html").read_bytes() == before


def test_rerendered_report_says_so(run_folder):
    result = runner.invoke(app, ["report", str(run_folder)])
    assert result.exit_code == 0, result.output
    html = (run_folder / "report.html").read_text(encoding="utf-8")
    assert "rendered again from the run folder" in html
