"""A run with catenary.defects: defects.csv beside the other results, bound by the manifest,
shown in the report; one seed gives one result, another seed another (issue 18 item 2)."""

import json

import numpy as np
import pytest
from builders import short_scenario_text

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.results.defects import DEFECTS_COLUMNS, read_defects_csv, write_defects_csv
from ocl_sim.run.folder import read_run_folder
from ocl_sim.run.run import run_scenario

BLOCK = (
    "  defects: {{seed: {seed}, cw_height_supports_mm: 15, cw_height_droppers_mm: 2, "
    "cw_stagger_mm: 30}}\n"
)


def _run(tmp_path, name, seed):
    text = short_scenario_text(name=name, static=False).replace(
        "  uniform: {n_spans: 10}\n", "  uniform: {n_spans: 10}\n" + BLOCK.format(seed=seed)
    )
    path = tmp_path / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    return run_scenario(load_scenario(path), tmp_path / f"out_{name}", progress=False)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("defects_runs")
    return _run(tmp, "a", 7), _run(tmp, "b", 7), _run(tmp, "c", 8)


def _statistics(result) -> list:
    data = json.loads((result.folder / "summary.json").read_text(encoding="utf-8"))
    return data["pantographs"]


def test_defects_csv_written_and_bound(runs):
    a = runs[0]
    rows = read_defects_csv(a.folder / "defects.csv")
    assert len(rows) == 11 + 11 + 9 * 10  # supports: height and stagger; droppers: height
    assert list(rows[0]) == list(DEFECTS_COLUMNS)
    assert all(abs(r["deviation_mm"]) <= r["tolerance_mm"] for r in rows)
    manifest = json.loads((a.folder / "manifest.json").read_text(encoding="utf-8"))
    assert "defects.csv" in manifest["files"]
    read_run_folder(a.folder, series=False)  # the manifest's hashes hold
    html = (a.folder / "report.html").read_text(encoding="utf-8")
    assert "Geometric defects" in html and "seed 7" in html


def test_one_seed_one_result(runs):
    a, b, c = runs
    assert (a.folder / "defects.csv").read_bytes() == (b.folder / "defects.csv").read_bytes()
    assert _statistics(a) == _statistics(b)
    assert (a.folder / "defects.csv").read_bytes() != (c.folder / "defects.csv").read_bytes()
    assert _statistics(a)[0]["std_N"] != _statistics(c)[0]["std_N"]


def test_csv_round_trip_bit_for_bit(tmp_path):
    values = np.random.default_rng(0).uniform(-15.0, 15.0, 50)
    rows = [
        ("TL", "support", 0, i + 1, 55.0 * i, "cw_height", 15.0, float(v), True)
        for i, v in enumerate(values)
    ]
    write_defects_csv(tmp_path / "d.csv", rows)
    back = read_defects_csv(tmp_path / "d.csv")
    assert [r["deviation_mm"] for r in back] == list(values)
    with pytest.raises(ValueError, match="expected 9"):
        write_defects_csv(tmp_path / "e.csv", [("TL", "support")])
