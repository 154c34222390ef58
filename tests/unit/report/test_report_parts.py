"""Pieces of the report: spectrum, decimation, limits, identity, fallback elasticity."""

import numpy as np

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.report import run as report
from ocl_sim.report.templating import number


def test_amplitude_spectrum_of_a_sine():
    dt = 1e-3
    t = np.arange(4000) * dt
    f, a = report.force_spectrum(150.0 + 12.0 * np.sin(2 * np.pi * 5.0 * t), dt)
    k = int(np.argmax(a))
    assert abs(f[k] - 5.0) < 1e-9
    assert abs(a[k] - 12.0) < 1e-6
    assert a[0] == 0.0


def test_decimation_keeps_the_peaks():
    x = np.linspace(0.0, 1.0, 100_000)
    y = np.sin(40 * x)
    y[12345] = 9.0
    y[67890] = -9.0
    xs, ys = report._decimate(x, y, n_max=1000)
    assert xs.size <= 1002
    assert ys.max() == 9.0 and ys.min() == -9.0
    assert np.all(np.diff(xs) >= 0)


def test_limits_text():
    assert report._limits({"quantity": "sigma_N", "lower": 31.9, "upper": 34.8}) == "31.9 to 34.8"
    assert report._limits({"quantity": "contact_loss_pct", "lower": 0.0, "upper": 0.0}) == "≤ 0"
    assert report._limits({"quantity": "mean_force_N", "lower": 143, "upper": 143}) == "143"


def test_tool_identity():
    t = report.tool_identity()
    assert t["name"] == "ocl-sim"
    assert t["python"].count(".") == 2
    assert set(report.LIBRARIES) <= set(t["libraries"])
    assert "git_commit" in t
    m = report.machine_identity()
    assert m["cpu_count"] >= 1 and m["platform"]


def test_number_filter():
    assert number(float("nan")) == "–"
    assert number(None) == "–"
    assert number(1.234, "%.1f") == "1.2"


def test_elasticity_without_a_static_table(tmp_path, short_scenario_factory):
    path = tmp_path / "nostatic.yaml"
    path.write_text(short_scenario_factory("nostatic", static=False), encoding="utf-8")
    result, note = report.static_for_report(load_scenario(path).scenario)
    assert result is not None, note
    assert result["checks"] == [] and result["verdict"] == "none"
    assert len(result["elasticity_curve"]) > 50
    assert "no static reference table" in note
