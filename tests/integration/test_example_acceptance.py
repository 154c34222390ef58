"""The "Done when" of the acceptance of a user's line, on the shipped example: the two-speed
sweep of scenarios/sweeps/speeds_simple_60m.yaml runs scenarios/examples/simple_60m_250kmh.yaml
(60 m spans, layout generator, components included by name) to Assessment reports with every
acceptance check, and its index.html has the combined plot with labelled axes."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.standards.en50367 import max_mean_force_N

ROOT = Path(__file__).resolve().parents[2]
ACCEPTANCE = {
    "mean_force_N",
    "sigma_N",
    "max_force_N",
    "stat_min_force_N",
    "contact_loss_pct",
    "max_uplift_support_mm",
}

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("example")
    sweep = ROOT / "scenarios" / "sweeps" / "speeds_simple_60m.yaml"
    result = CliRunner().invoke(app, ["sweep", str(sweep), "-o", str(out), "--jobs", "2"])
    assert result.exit_code in (0, 1), result.output  # pass or fail, a verdict either way
    return out / "speeds-simple-60m"


def test_each_speed_gets_an_assessment_report_with_every_check(sweep_dir):
    cases = sorted(p for p in sweep_dir.iterdir() if (p / "summary.json").is_file())
    assert len(cases) == 2
    for case in cases:
        s = json.loads((case / "summary.json").read_text())
        assert s["target"] == "acceptance" and s["verdict"] in ("pass", "fail")
        assert {c["quantity"] for c in s["checks"]} == ACCEPTANCE
        assert all(c["informative"] for c in s["checks"])
        mean = next(c for c in s["checks"] if c["quantity"] == "mean_force_N")
        assert mean["upper"] == pytest.approx(max_mean_force_N(s["speed_kmh"]))
        html = (case / "report.html").read_text()
        assert "Assessment report" in html and "Validation report" not in html
        assert (case / "report.txt").read_text().startswith("Assessment report")


def test_index_has_the_combined_plot_with_labelled_axes(sweep_dir):
    html = (sweep_dir / "index.html").read_text()
    assert "Contact force against Speed [km/h]" in html
    assert "Mean contact force F_m [N]" in html
    assert "operation.speed_kmh</text>" not in html  # no raw key on an axis
