"""``ocl static`` on any line: the design outputs without a reference table (exit 0, verdict
"none"), and with one the Table 1 checks as before plus the design outputs."""

import json
from pathlib import Path

import numpy as np
import pytest
from builders import SCENARIOS, short_scenario_text
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.static_check import run_static_check
from ocl_sim.cli import app

runner = CliRunner()
DROPPER_KEYS = {"tension_length", "span", "index", "x_m", "cw", "length_m", "force_N", "slack"}
SPAN_KEYS = {
    "tension_length",
    "span",
    "x_start_m",
    "x_end_m",
    "elasticity_max_mm_N",
    "elasticity_min_mm_N",
    "uniformity_pct",
}


def _static(tmp_path: Path, scenario: Path) -> tuple[int, str, dict, str]:
    out = tmp_path / "out"
    res = runner.invoke(app, ["static", str(scenario), "-o", str(out)])
    folder = next(out.iterdir())
    data = json.loads((folder / "static.json").read_text(encoding="utf-8"))
    html = (folder / "static.html").read_text(encoding="utf-8")
    return res.exit_code, res.output, data, html


def test_a_line_without_a_reference_table(tmp_path):
    path = tmp_path / "my_line.yaml"
    path.write_text(short_scenario_text("my_line", static=False), encoding="utf-8")
    code, output, data, html = _static(tmp_path, path)
    assert code == 0, output
    assert data["verdict"] == "none" and data["checks"] == [] and data["table"] is None
    assert "NOT ASSESSED" in output and "NOT ASSESSED" in html
    # 10 spans of the annexA_id1 line, 9 droppers each
    assert len(data["droppers"]) == 90
    assert all(set(d) == DROPPER_KEYS for d in data["droppers"])
    assert [d["span"] for d in data["droppers"][:10]] == [1] * 9 + [2]
    # analysis section: the 2 middle spans of 55 m
    e = data["elasticity"]
    assert e["section_m"] == [220.0, 330.0] and e["force_N"] == 200.0
    assert np.max(np.diff(e["x_m"])) <= 0.5 + 1e-12
    assert [(s["x_start_m"], s["x_end_m"]) for s in data["spans"]] == [
        (220.0, 275.0),
        (275.0, 330.0),
    ]
    assert all(set(s) == SPAN_KEYS for s in data["spans"])
    rest = data["rest_height"]
    assert len(rest["x_m"]) == len(rest["height_m"]) > 0
    assert "Dropper schedule" in html


@pytest.mark.parametrize("name", ["annexA_id1"])
def test_a_reference_scenario_keeps_its_table_1_checks(tmp_path, name):
    path = SCENARIOS / f"{name}.yaml"
    code, output, data, html = _static(tmp_path, path)
    assert code == 0, output
    alone = run_static_check(load_scenario(path).scenario)
    assert data["checks"] == alone["checks"] and data["verdict"] == alone["verdict"] == "pass"
    assert data["table"] == "A.2"
    assert data["droppers"] and data["spans"] and "Checks (7.3, Table 1)" in html
