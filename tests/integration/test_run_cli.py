"""`ocl run`: the results folder contract (docs/results.md) and the exit statuses."""

import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.paths import scenarios_dir
from ocl_sim.results.summary import read_summary
from ocl_sim.results.timeseries import read_timeseries
from ocl_sim.spec.sweep import METRICS

runner = CliRunner()


def test_bad_input_exits_2_and_writes_nothing(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ncatenary: 3\n", encoding="utf-8")
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(bad), "-o", str(out)])
    assert result.exit_code == 2
    assert "bad.yaml" in result.output
    assert not out.exists() or not any(out.iterdir())


def test_one_bad_file_stops_before_any_run(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [", encoding="utf-8")
    out = tmp_path / "out"
    good = scenarios_dir() / "annexA_id1.yaml"
    result = runner.invoke(app, ["run", str(good), str(bad), "-o", str(out), "--quiet"])
    assert result.exit_code == 2
    assert not out.exists() or not any(out.iterdir())


def test_model_error_exits_2(tmp_path):
    lib = tmp_path / "scenarios"
    shutil.copytree(scenarios_dir(), lib)
    path = lib / "annexA_id1.yaml"
    text = path.read_text(encoding="utf-8").replace(
        "section: {kind: middle_spans, n_spans: 10}", "section: {kind: middle_spans, n_spans: 46}"
    )
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(path), "-o", str(out), "-q"])
    assert result.exit_code == 2, result.output
    assert "too short" in result.output
    assert not (out / "annexA_id1").exists()


@pytest.mark.slow
def test_annex_a_id1_writes_the_contract(tmp_path):
    out = tmp_path / "out"
    result = runner.invoke(
        app, ["run", str(scenarios_dir() / "annexA_id1.yaml"), "-o", str(out), "--quiet"]
    )
    assert result.exit_code in (0, 1), result.output
    folder = out / "annexA_id1"
    names = {p.name for p in folder.iterdir()}
    assert {"scenario.resolved.yaml", "summary.json", "timeseries.h5", "report.txt"} <= names
    assert not any(n.startswith(".") for n in names)
    s = read_summary(folder / "summary.json")  # the contract: every key there, of its type
    assert s.analysis_section_m == [1100.0, 1650.0]  # middle 10 of 50 spans
    assert s.filter.order == 6 and s.filter.zero_phase is True
    assert [p.index for p in s.pantographs] == [1, 2]
    for p in s.pantographs:
        for k in METRICS:
            assert math.isfinite(getattr(p, k)), k
        assert len(p.uplift_at_supports) == 11  # 10 spans, boundary supports included
        assert abs(p.mean_N - 143.0) < 0.5
        assert p.contact_loss_pct == 0.0
    assert s.verdict in ("pass", "fail")
    assert (s.verdict == "fail") == (result.exit_code == 1)
    ts = read_timeseries(folder / "timeseries.h5")
    assert ts.contact_force_N.shape[0] == 2
    assert np.isfinite(ts.contact_force_N).all()
    n_s, n_c = ts.support_displacement_m.shape
    assert n_s == 49  # 51 supports, anchors out
    # each support over its window (analysis.history_window_m: 500 m of a 2.75-km line)
    first = ts.first_step("support")
    assert n_c < ts.time_s.size and first.shape == (49,) and (first + n_c <= ts.time_s.size).all()


def test_progress_bar_only_after_a_second():
    import io

    from ocl_sim.run.progress import Progress

    out = io.StringIO()
    bar = Progress("case", True, stream=out)
    bar(0.5)
    assert out.getvalue() == ""  # a short run shows nothing
    bar.t0 -= 2.0
    bar(0.5)
    bar.close()
    assert "case" in out.getvalue() and " 50%" in out.getvalue()
    assert out.getvalue().endswith("\n")
    quiet = io.StringIO()
    silent = Progress("case", False, stream=quiet)
    silent.t0 -= 2.0
    silent(0.5)
    silent.close()
    assert quiet.getvalue() == ""


def _die_inside_atomic_folder(final: str) -> None:
    import signal

    from ocl_sim.results.atomic import atomic_folder

    with atomic_folder(Path(final)) as work:
        (work / "summary.json").write_text("{}")
        os.kill(os.getpid(), signal.SIGKILL)


def test_the_next_run_removes_what_killed_runs_left_and_results_get_the_umasks_mode(
    tmp_path, short_scenario_factory
):
    import multiprocessing

    from ocl_sim.results.locks import host_tag

    out = tmp_path / "out"
    out.mkdir()
    killed = multiprocessing.get_context("fork").Process(
        target=_die_inside_atomic_folder, args=(str(out / "short_id1"),)
    )
    killed.start()
    killed.join(30)
    (left,) = out.iterdir()  # what a kill while writing leaves
    live = out / f".tmp-other-{host_tag()}.{os.getpid()}.0123abcd"  # a writer still at work
    live.mkdir()
    scenario = tmp_path / "short.yaml"
    scenario.write_text(short_scenario_factory("short_id1"), encoding="utf-8")
    old = os.umask(0o022)
    try:
        result = runner.invoke(app, ["run", str(scenario), "-o", str(out), "-q"])
    finally:
        os.umask(old)
    assert result.exit_code in (0, 1), result.output
    assert not left.exists()
    assert live.is_dir()
    assert sorted(p.name for p in out.iterdir()) == sorted(["short_id1", live.name])
    folder = out / "short_id1"
    assert (folder.stat().st_mode & 0o777) == 0o755  # not mkdtemp's 0700
    assert all((p.stat().st_mode & 0o777) == 0o644 for p in folder.iterdir())
