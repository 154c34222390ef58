"""The window method against the pinned reference (issue 19, item 2; docs/dynamic.md "The window
method"): ``ocl certify --method window`` reproduces the direct method's clause-9 values of all
seven dynamic cases of the suite within the tolerances of :mod:`ocl_sim.batch.method_accuracy`
(σ 0.5 %, F_m 0.1 N, extremes 1 N, uplift 0.5 mm), with the same pass counts."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from ocl_sim.batch import reference as rr
from ocl_sim.batch.method_accuracy import CLASSES, departures
from ocl_sim.cli import app


@pytest.mark.slow
def test_the_window_method_reproduces_the_pinned_reference(tmp_path):
    out = tmp_path / "cert"
    result = CliRunner().invoke(app, ["certify", "-o", str(out), "--method", "window"])
    assert result.exit_code in (0, 1), result.output
    cert = json.loads((out / "certificate.json").read_text(encoding="utf-8"))
    assert cert["solver_method"] == "window"
    reference = json.loads(rr.reference_path().read_text(encoding="utf-8"))
    current = rr.extract(out)
    rows = departures(reference, current)
    assert len({r["case"] for r in rows}) == 7 and not any(r.get("missing") for r in rows)
    over = [
        f"{r['case']} P{r['pantograph']} {name}: {r[name][1]} at {r[name][0]:.2f} x tolerance"
        for r in rows
        for name in CLASSES
        if r[name][0] > 1.0
    ]
    assert not over, "\n".join(over)
    assert current["counts"] == reference["counts"]
    for case in (c for c in current["cases"] if not c.startswith("static")):
        summary = json.loads((out / case / "summary.json").read_text(encoding="utf-8"))
        assert summary["solver"]["method"] == "window", case
