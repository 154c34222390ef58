"""Monte Carlo sweeps (docs/sweeps.md, "Monte Carlo"): ``sweep.monte_carlo`` expands into seeds,
``sweep.samples`` is checked, and ``index.html`` shows the distributions over the samples and
each check's worst sample (ocl_sim/report/sweep_distributions.py). Nothing here runs a
simulation."""

import math
import os
from pathlib import Path

import numpy as np
import pytest
from builders import SCENARIOS, check_dict, located_errors, summary_model

from ocl_sim.batch.plan import load_sweep
from ocl_sim.report.sweep_distributions import (
    check_margin,
    distributions,
    sample_statistics,
    worst_samples,
)
from ocl_sim.report.sweep_index import render_index

BASE = SCENARIOS / "annexA_id1.yaml"
HEADER = "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
FIELD = "operation.start_chainage_m"  # any number field stands in for a seed here


def _write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "mc.yaml"
    path.write_text(
        HEADER + body.replace("BASE", os.path.relpath(BASE, tmp_path)), encoding="utf-8"
    )
    return path


def test_monte_carlo_is_one_more_axis_of_seeds(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: mc\n  base: BASE\n  grid:\n    operation.speed_kmh: [250, 300]\n"
        f"  monte_carlo: {{field: {FIELD}, n: 3, first: 300}}\n",
    )
    sweep = load_sweep(path)
    assert sweep.varied == ("operation.speed_kmh", FIELD)
    values = [(c.values["operation.speed_kmh"], c.values[FIELD]) for c in sweep.cases]
    assert values == [(s, x) for s in (250, 300) for x in (300, 301, 302)]
    assert sweep.spec.sample_field == FIELD
    assert [c.scenario.operation.start_chainage_m for c in sweep.cases][:3] == [300, 301, 302]


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            f"  grid:\n    {FIELD}: [1, 2]\n  monte_carlo: {{field: {FIELD}, n: 3}}\n",
            "is also in grid or zip",
        ),
        ("  monte_carlo: {n: 1}\n", "greater than or equal to 2"),
        (
            "  grid:\n    operation.speed_kmh: [250, 300]\n  samples: solver.time_step_s\n",
            "is not a varied field",
        ),
        (
            f"  monte_carlo: {{field: {FIELD}, n: 3}}\n  samples: operation.speed_kmh\n",
            "expected one field of random samples",
        ),
        ("  monte_carlo: {field: operation.no_such_field, n: 3}\n", "sweep.monte_carlo"),
    ],
)
def test_bad_monte_carlo_input_is_located(tmp_path, body, message):
    path = _write(tmp_path, "sweep:\n  name: mc\n  base: BASE\n" + body)
    lines = located_errors(load_sweep, path)
    assert any(message in m["msg"] or message in m["path"] for m in lines), [
        m.group(0) for m in lines
    ]
    assert all(m["file"].endswith("mc.yaml") for m in lines)


def test_statistics_of_known_samples():
    s = sample_statistics(list(range(1, 22)))  # 1 … 21
    assert s["n"] == 21 and s["mean"] == 11.0
    # ranks q(n − 1)/100 = 1 and 19 of the sorted samples: the values 2 and 20 exactly
    assert s["p5"] == 2.0 and s["p95"] == 20.0
    assert s["std"] == pytest.approx(math.sqrt(sum((k - 11) ** 2 for k in range(1, 22)) / 20))
    assert (s["min"], s["max"]) == (1.0, 21.0)


def _rows(n: int = 20):
    rng = np.random.default_rng(7)
    rows = []
    for speed in (100, 110):
        for seed in range(1, n + 1):
            rows.append(
                {
                    "case": f"v{speed}_s{seed}",
                    "status": "ok",
                    "verdict": "pass",
                    "operation.speed_kmh": speed,
                    "catenary.defects.seed": seed,
                    "p1.std_N": float(20 + speed / 10 + rng.normal()),
                    "p1.max_N": float(200 + rng.normal()),
                }
            )
    return rows


def test_distributions_per_group_of_the_other_fields():
    rows = _rows()
    cols = ["case", "p1.std_N", "p1.max_N"]
    varied = ["operation.speed_kmh", "catenary.defects.seed"]
    out = distributions(rows, cols, varied, ["std_N", "max_N"], "catenary.defects.seed")
    assert [d["metric"] for d in out] == [
        "Standard deviation σ [N]",
        "Maximum contact force F_max [N]",
    ]
    table = out[0]["rows"]
    assert [r["group"] for r in table] == ["speed_kmh=100", "speed_kmh=110"]
    for r, speed in zip(table, (100, 110), strict=True):
        v = [x["p1.std_N"] for x in rows if x["operation.speed_kmh"] == speed]
        assert r["n"] == 20 and r["mean"] == pytest.approx(np.mean(v), rel=1e-15)
        assert r["min"] == min(v) and r["max"] == max(v)
    assert "<svg" in out[0]["svg"]


def test_the_worst_sample_of_each_check_is_the_one_with_least_margin():
    rows = _rows(3)[:3]
    values = {1: 150.0, 2: 170.0, 3: 120.0}  # against 0 … 180: margins 30, 10, 120
    summaries = {
        r["case"]: summary_model(
            checks=[
                check_dict(
                    v <= 180.0,
                    quantity="max_force_N",
                    value=v,
                    shown=v,
                    lower=0.0,
                    upper=180.0,
                    clause="EN 50367",
                )
            ]
        )
        for r, v in zip(rows, values.values(), strict=True)
    }
    [w] = worst_samples(rows, ["catenary.defects.seed"], "catenary.defects.seed", summaries)
    assert (w["case"], w["sample"], w["value"], w["margin"]) == ("v100_s2", 2, 170.0, 10.0)
    assert (w["failed"], w["n"]) == (0, 3)
    one = summaries["v100_s1"].checks[0]
    assert check_margin(one) == 30.0


def test_index_shows_distributions_instead_of_plots_against_the_seed():
    rows = _rows(5)
    for r in rows:
        r.update(_report=f"{r['case']}/report.html", error="")
    cols = ["case", "operation.speed_kmh", "catenary.defects.seed", "p1.std_N", "p1.max_N"]
    varied = ["operation.speed_kmh", "catenary.defects.seed"]
    html = render_index(
        "mc", None, "base.yaml", rows, cols, varied, ["std_N"], {}, samples="catenary.defects.seed"
    )
    assert "Distributions over the samples (catenary.defects.seed)" in html
    assert "Metrics against the varied fields" not in html
    plain = render_index("mc", None, "base.yaml", rows, cols, varied, ["std_N"], {})
    assert "Distributions over the samples" not in plain
    assert "Metrics against the varied fields" in plain
