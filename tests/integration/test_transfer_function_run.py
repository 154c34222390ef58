"""A transfer-function pantograph (6.2.4) built from a lumped chain by ``ocl pantograph convert``
runs in ``ocl run`` and ``ocl pantograph check`` wherever the chain runs, with the chain's
results (ocl_sim/model/pantograph_tf.py; docs/pantograph.md).

Why the results agree to round-off: Newmark's average acceleration is the trapezoidal rule on
the chain's first-order form and on the realisation's states alike, and the trapezoidal rule
maps every realisation of one transfer function to the same discrete system (Tustin). What is
left is round-off: per step ~cond(effective matrix) · ε ≈ 1e5 · 2e-16, over ~1e3 steps of
the section — a relative 1e-7 bounds it with margin; a wrong realisation differs by percent.
"""

import json

import numpy as np
import pytest
import yaml
from builders import COMPONENTS, chain_apparent_mass, short_scenario_text
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.results.timeseries import read_timeseries

runner = CliRunner()
AC = COMPONENTS / "pantographs" / "annexA_ac.yaml"
RTOL = 1e-7


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("tf")
    tf_file = tmp / "ac_tf.yaml"
    result = runner.invoke(app, ["pantograph", "convert", str(AC), "-o", str(tf_file)])
    assert result.exit_code == 0, result.output
    lumped = tmp / "lumped.yaml"
    lumped.write_text(short_scenario_text("lumped", static=False), encoding="utf-8")
    tf = tmp / "tf.yaml"
    tf.write_text(
        short_scenario_text("tf", static=False).replace(str(AC), str(tf_file)), encoding="utf-8"
    )
    out = tmp / "out"
    result = runner.invoke(app, ["run", str(lumped), str(tf), "-o", str(out), "--quiet"])
    # the short line misses one Table A.6 range (exit 1: a check failed) — both forms alike
    assert result.exit_code in (0, 1), result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), result.output
    return tmp, tf_file, out


def _summary(out, name):
    return json.loads((out / name / "summary.json").read_text(encoding="utf-8"))


def test_the_converted_file_is_a_transfer_function(runs):
    _, tf_file, _ = runs
    data = yaml.safe_load(tf_file.read_text(encoding="utf-8"))
    assert "stages" not in data
    tf = data["transfer_function"]
    assert tf["head_mass_kg"] == 7.5  # m3 of Table A.5, the head
    assert len(tf["poles"]) == 3 and len(tf["zeros"]) == 2  # three and two pairs


def test_ocl_run_gives_the_lumped_chains_results(runs):
    _, _, out = runs
    a, b = _summary(out, "lumped"), _summary(out, "tf")
    pa, pb = a["pantographs"][0], b["pantographs"][0]
    compared = 0
    for key, va in pa.items():
        if key == "mean_lowest_stage_mm":
            continue
        if isinstance(va, float):
            assert pb[key] == pytest.approx(va, rel=RTOL, abs=1e-9), key
            compared += 1
    assert compared >= 15
    assert pb["mean_lowest_stage_mm"] is None  # a transfer function has no lowest mass
    assert [c["passed"] for c in a["checks"]] == [c["passed"] for c in b["checks"]]
    assert a["run"]["passes"] == b["run"]["passes"]
    ta, tb = (
        read_timeseries(out / "lumped" / "timeseries.h5"),
        read_timeseries(out / "tf" / "timeseries.h5"),
    )
    Fa, Fb = ta.contact_force_N, tb.contact_force_N
    assert np.abs(Fb - Fa).max() <= RTOL * np.abs(Fa).max()
    head_a, head_b = ta.pantograph_displacement_m[0][0], tb.pantograph_displacement_m[0][0]
    assert np.abs(head_b - head_a).max() <= RTOL * np.abs(head_a).max()


def test_the_report_names_the_model_a_transfer_function(runs):
    _, _, out = runs
    html = (out / "tf" / "report.html").read_text(encoding="utf-8")
    assert "transfer function (6.2.4)" in html


def test_ocl_pantograph_check_of_the_transfer_function_against_the_chains_curve(runs):
    tmp, tf_file, _ = runs
    f = 0.5 * np.arange(1, 41)
    stages = yaml.safe_load(AC.read_text(encoding="utf-8"))["stages"]
    m = chain_apparent_mass(stages, f)
    csv = tmp / "rig.csv"
    csv.write_text(
        "frequency_Hz,apparent_mass_kg\n"
        + "".join(f"{float(fi)!r},{float(abs(mi))!r}\n" for fi, mi in zip(f, m, strict=True)),
        encoding="utf-8",
    )
    result = runner.invoke(
        app, ["pantograph", "check", str(tf_file), "--measured", str(csv), "-o", str(tmp / "chk")]
    )
    assert result.exit_code == 0, result.output
    data = json.loads((tmp / "chk" / "pantograph.json").read_text(encoding="utf-8"))
    assert [b["q_pct"] for b in data["bands"]] == pytest.approx([100.0, 100.0], abs=1e-6)
    assert data["pantograph"]["stages"] is None
    assert data["pantograph"]["transfer_function"]["head_mass_kg"] == 7.5
    html = (tmp / "chk" / "pantograph.html").read_text(encoding="utf-8")
    assert "transfer function (6.2.4)" in html and "zero 2 (pair)" in html


def test_convert_refuses_a_chain_with_friction(tmp_path):
    p2 = COMPONENTS / "pantographs" / "ocr_p2.yaml"
    out = tmp_path / "x.yaml"
    result = runner.invoke(app, ["pantograph", "convert", str(p2), "-o", str(out)])
    assert result.exit_code == 2
    assert "friction or bump stops" in result.output
    assert not out.exists()
