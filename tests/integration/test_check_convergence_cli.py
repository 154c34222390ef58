"""`ocl run --check-convergence` and the coarse-step advisory on a short scenario (issue 12,
item 4; docs/results.md)."""

import json
import math

import pytest
from builders import pantograph_dict
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.batch.convergence import CONVERGENCE_KEYS, changes, halved
from ocl_sim.cli import app
from ocl_sim.results.pantograph_results import PantographResult
from ocl_sim.results.summary import read_summary

runner = CliRunner()

#: The run's own files, which the convergence reruns must leave as they are.
RUN_FILES = (
    "scenario.resolved.yaml",
    "summary.json",
    "timeseries.h5",
    "report.txt",
    "report.html",
    "manifest.json",
)


@pytest.fixture
def short_path(tmp_path, short_scenario_factory):
    path = tmp_path / "short_id1.yaml"
    path.write_text(short_scenario_factory(), encoding="utf-8")
    return path


def _result(**values):
    return PantographResult.model_validate(pantograph_dict(1, **values))


def test_changes_are_absolute_and_relative():
    base = [_result(mean_N=100.0, std_N=20.0, contact_loss_pct=0.0, min_N=None)]
    other = [_result(mean_N=101.0, std_N=19.0, contact_loss_pct=0.5)]
    rows = {r["quantity"]: r for r in changes(base, other)}
    assert set(rows) == {k for k, _ in CONVERGENCE_KEYS}
    assert rows["mean_N"]["change"] == pytest.approx(1.0)
    assert rows["max_N"]["change"] == 0.0  # 1.5 both
    assert math.isnan(rows["min_N"]["base"])  # null (not finite) in the base: NaN
    assert rows["std_N"]["change"] == pytest.approx(-1.0)
    assert rows["std_N"]["relative_change"] == pytest.approx(-0.05)
    assert rows["contact_loss_pct"]["change"] == 0.5
    assert math.isnan(rows["contact_loss_pct"]["relative_change"])  # no relative change of 0


def test_halved_changes_one_setting(short_path):
    sc = load_scenario(short_path).scenario
    dt = halved(sc, "time_step_s")
    assert dt.solver.time_step_s == sc.solver.time_step_s / 2
    assert dt.solver.element_length_m == sc.solver.element_length_m
    assert dt.solver.model_copy(update={"time_step_s": sc.solver.time_step_s}) == sc.solver


def test_check_convergence_not_in_batch_mode(short_path, tmp_path):
    result = runner.invoke(
        app, ["run", str(short_path.parent), "-o", str(tmp_path / "o"), "--check-convergence"]
    )
    assert result.exit_code == 2
    assert "--check-convergence" in result.output
    assert not (tmp_path / "o").exists()


def test_check_convergence_reports_every_clause_9_value(short_path, tmp_path):
    out = tmp_path / "out"
    result = runner.invoke(
        app, ["run", str(short_path), "-o", str(out), "-q", "--check-convergence"]
    )
    folder = out / "short_id1"
    summary = read_summary(folder / "summary.json")
    # verdict and exit status: those of the run
    assert result.exit_code == (1 if summary.verdict == "fail" else 0), result.output
    # the run's folder: its own files (the run at the scenario's settings) plus convergence.json
    names = {p.name for p in folder.iterdir()}
    assert names == {*RUN_FILES, "convergence.json"}
    assert not [p for p in out.iterdir() if p.name.startswith(".")]
    assert summary.solver.time_step_s == 1e-3
    assert summary.solver.element_length_m == 0.5
    conv = json.loads((folder / "convergence.json").read_text(encoding="utf-8"))
    assert conv["scenario"] == "short_id1"
    assert conv["base"] == {"time_step_s": 1e-3, "element_length_m": 0.5}
    assert conv["uplift_force_N"] == summary.run.uplift_force_N
    by_name = {v["name"]: v for v in conv["variants"]}
    assert set(by_name) == {"time_step_half", "element_length_half"}
    assert (
        by_name["time_step_half"]["time_step_s"],
        by_name["time_step_half"]["element_length_m"],
    ) == (5e-4, 0.5)
    assert (
        by_name["element_length_half"]["time_step_s"],
        by_name["element_length_half"]["element_length_m"],
    ) == (1e-3, 0.25)
    keys = [k for k, _ in CONVERGENCE_KEYS]
    for v in conv["variants"]:
        assert "error" not in v, v.get("error")
        rows = {(c["pantograph"], c["quantity"]): c for c in v["changes"]}
        assert set(rows) == {(p.index, k) for p in summary.pantographs for k in keys}
        for p in summary.pantographs:
            for k in keys:
                c = rows[(p.index, k)]
                assert c["base"] == pytest.approx(getattr(p, k))  # against the run's own values
                assert c["change"] == pytest.approx(c["value"] - c["base"])
                if c["base"]:
                    assert c["relative_change"] == pytest.approx(c["change"] / abs(c["base"]))
                else:
                    assert c["relative_change"] is None  # NaN written as null
    # the terminal table: one row per quantity and pantograph, both reruns
    assert "convergence of short_id1" in result.output
    assert "dt/2 (0.0005 s)" in result.output and "dl/2 (0.25 m)" in result.output
    for _, label in CONVERGENCE_KEYS:
        assert label in result.output
    assert "convergence.json" in result.output


def test_coarse_time_step_advisory_reaches_terminal_summary_and_report(
    tmp_path, short_scenario_factory
):
    # 10 ms at 275 km/h: 0.76 m per step over 0.5 m elements, 5 steps per 20 Hz period
    base = short_scenario_factory()
    assert base.count("solver/default.yaml}") == 1
    text = base.replace("solver/default.yaml}", "solver/default.yaml, time_step_s: 0.01}")
    path = tmp_path / "short_id1.yaml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(path), "-o", str(out), "-q"])
    assert result.exit_code in (0, 1), result.output
    assert "note: coarse time step for the mesh: the contact point travels 0.764 m" in result.output
    assert "note: coarse time step for 20 Hz: 5.0 steps per period" in result.output
    summary = read_summary(out / "short_id1" / "summary.json")
    coarse = [a for a in summary.run.advisories if a.startswith("coarse time step")]
    assert len(coarse) == 2
    html = (out / "short_id1" / "report.html").read_text(encoding="utf-8")
    assert "coarse time step for the mesh" in html and "coarse time step for 20 Hz" in html
