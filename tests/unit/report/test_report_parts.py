"""Pieces of the report: decimation, limits, identity, fallback elasticity (the spectrum is
:func:`ocl_sim.post.bands.amplitude_spectrum`, tested in tests/unit/post/test_bands.py)."""

import numpy as np
from builders import check_dict

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.report import identity
from ocl_sim.report import run as report
from ocl_sim.report.figures import decimate
from ocl_sim.report.static import static_for_report
from ocl_sim.report.templating import number
from ocl_sim.results.contract import Check


def test_decimation_keeps_the_peaks():
    x = np.linspace(0.0, 1.0, 100_000)
    y = np.sin(40 * x)
    y[12345] = 9.0
    y[67890] = -9.0
    xs, ys = decimate(x, y, n_max=1000)
    assert xs.size <= 1002
    assert ys.max() == 9.0 and ys.min() == -9.0
    assert np.all(np.diff(xs) >= 0)


def _limits(quantity: str, lower: float, upper: float) -> str:
    check = Check.model_validate(check_dict(quantity=quantity, lower=lower, upper=upper))
    return report.limits_text(check)


def test_limits_text():
    assert _limits("sigma_N", 31.9, 34.8) == "31.9 to 34.8"
    assert _limits("contact_loss_pct", 0.0, 0.0) == "≤ 0"
    assert _limits("mean_force_N", 143.0, 143.0) == "143"


def test_computed_acceptance_limits_print_to_four_digits():
    def acceptance(quantity, lower, upper):
        c = check_dict(quantity=quantity, lower=lower, upper=upper, informative=True)
        return report.limits_text(Check.model_validate(c))

    assert acceptance("sigma_N", None, 0.3 * 125.0004) == "≤ 37.5"
    assert acceptance("mean_force_N", None, 130.625) == "≤ 130.6"
    assert acceptance("stat_min_force_N", 0.0, None) == "> 0"


def test_tool_identity():
    t = identity.tool_identity()
    assert t["name"] == "ocl-sim"
    assert t["python"].count(".") == 2
    assert set(identity.LIBRARIES) <= set(t["libraries"])
    assert "git_commit" in t
    m = identity.machine_identity()
    assert m["cpu_count"] >= 1 and m["platform"]


def test_number_filter():
    assert number(float("nan")) == "–"
    assert number(None) == "–"
    assert number(1.234, "%.1f") == "1.2"


def test_elasticity_without_a_static_table(tmp_path, short_scenario_factory):
    path = tmp_path / "nostatic.yaml"
    path.write_text(short_scenario_factory("nostatic", static=False), encoding="utf-8")
    result, note = static_for_report(load_scenario(path).scenario)
    assert result is not None, note
    assert result["checks"] == [] and result["verdict"] == "none"
    assert len(result["elasticity_curve"]) > 50
    assert "no static reference table" in note
