"""A Monte Carlo sweep end to end (docs/sweeps.md "Monte Carlo"; issue 18 item 2): the shipped
base of ``scenarios/sweeps/defects_monte_carlo.yaml`` with two seeds on two processes — the
seeds draw different lines, each case writes its drawn values, and ``index.html`` shows the
distributions over the seeds instead of plots against them."""

import csv
import os
from pathlib import Path

from typer.testing import CliRunner

from ocl_sim.cli import app

ROOT = Path(__file__).resolve().parents[2]
BASE = ROOT / "scenarios" / "sweeps" / "defects_monte_carlo_base.yaml"
runner = CliRunner()


def test_two_seeds_in_parallel_give_two_lines_and_their_distribution(tmp_path):
    sweep = tmp_path / "mc.yaml"
    sweep.write_text(
        "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
        f"sweep:\n  name: mc\n  base: {os.path.relpath(BASE, tmp_path)}\n"
        "  monte_carlo: {n: 2, first: 7}\n  plots: [std_N, max_N]\n",
        encoding="utf-8",
    )
    out = tmp_path / "out"
    result = runner.invoke(app, ["sweep", str(sweep), "-o", str(out), "--jobs", "2"])
    assert result.exit_code in (0, 1), result.output
    root = out / "mc"
    rows = list(csv.DictReader((root / "summary.csv").open(encoding="utf-8")))
    assert [r["catenary.defects.seed"] for r in rows] == ["7", "8"]
    assert all(r["status"] == "ok" for r in rows)
    assert rows[0]["p1.std_N"] != rows[1]["p1.std_N"]  # two seeds, two lines
    drawn = [(root / r["case"] / "defects.csv").read_text(encoding="utf-8") for r in rows]
    assert drawn[0] != drawn[1]
    html = (root / "index.html").read_text(encoding="utf-8")
    assert "Distributions over the samples (catenary.defects.seed)" in html
    assert "The worst sample of each check" in html
    assert "Metrics against the varied fields" not in html
