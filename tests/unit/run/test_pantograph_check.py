"""``ocl pantograph check`` and ``ocl pantograph show`` (ocl_sim/run/pantograph.py,
docs/pantograph.md): the Q of eq. (5) of 6.3 against an independent computation, the exit
status, the files written, and bad input refused before anything is written."""

import json

import numpy as np
import pytest
import yaml
from builders import chain_apparent_mass, q_eq5
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.paths import scenarios_dir

runner = CliRunner()
CHECK = ["pantograph", "check"]

AC = scenarios_dir() / "components" / "pantographs" / "annexA_ac.yaml"
FRICTION = scenarios_dir() / "components" / "pantographs" / "ocr_p2.yaml"
F_HZ = 0.5 * np.arange(1, 41)  # 6.3: 0.5 Hz to 20 Hz in 0.5 Hz steps


def _stages(path) -> list[dict]:
    return yaml.safe_load(path.read_text(encoding="utf-8"))["stages"]


def _write_csv(path, f_Hz, m, phase=True):
    rows = ["frequency_Hz,apparent_mass_kg" + (",phase_deg" if phase else "")]
    for fi, mi in zip(f_Hz, m, strict=True):
        extra = f",{float(np.degrees(np.angle(mi)))!r}" if phase else ""
        rows.append(f"{float(fi)!r},{float(abs(mi))!r}{extra}")
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def test_own_curve_gives_q_100_and_passes(tmp_path):
    csv = _write_csv(tmp_path / "rig.csv", F_HZ, chain_apparent_mass(_stages(AC), F_HZ))
    out = tmp_path / "out"
    result = runner.invoke(
        app, ["pantograph", "check", str(AC), "--measured", str(csv), "-o", str(out)]
    )
    assert result.exit_code == 0, result.output
    data = json.loads((out / "pantograph.json").read_text(encoding="utf-8"))
    # the model and the rig curve agree to rounding (1e-12 relative); each log ratio term is
    # then ~1e-12 / |log m| and Q = 100 % to 1e-9 %
    for band in data["bands"]:
        assert band["q_pct"] == pytest.approx(100.0, abs=1e-9)
        assert band["passed"]
    assert [(b["low_Hz"], b["high_Hz"]) for b in data["bands"]] == [(0.5, 20.0), (0.5, 5.0)]
    assert data["verdict"] == "pass"
    assert data["tool"].startswith("ocl-sim ")
    assert len(data["points"]) == 40
    for p, m in zip(data["points"], chain_apparent_mass(_stages(AC), F_HZ), strict=True):
        assert p["model_kg"] == pytest.approx(abs(m), rel=1e-12)
        assert p["measured_kg"] == pytest.approx(abs(m), rel=1e-15)
        assert p["model_phase_deg"] == pytest.approx(p["measured_phase_deg"], abs=1e-9)
        assert p["excluded"] == (abs(m) < 2.0)
    assert data["operating_point"]["mean_force_N"] is None  # linear: not needed
    assert data["notes"] == []
    html = (out / "pantograph.html").read_text(encoding="utf-8")
    assert "<svg" in html and "PASS" in html and "100.0 %" in html
    assert "Q 0.5-20 Hz = 100.00 %" in result.output


def test_curve_of_a_20_percent_heavier_head_gives_the_q_of_eq_5(tmp_path):
    stages = _stages(AC)
    assert stages[0]["label"] == "m3"  # the head of Figure A.4
    heavier = [dict(stages[0], mass_kg=1.2 * stages[0]["mass_kg"]), *stages[1:]]
    measured = chain_apparent_mass(heavier, F_HZ)
    model = chain_apparent_mass(stages, F_HZ)
    q_full = q_eq5(F_HZ, model, measured, (0.5, 20.0))
    q_low = q_eq5(F_HZ, model, measured, (0.5, 5.0))
    assert q_full < 100.0 - 1e-3 and q_low < 100.0 - 1e-3  # the change is seen
    expected_exit = 0 if (q_full > 90.0 and q_low > 90.0) else 1
    csv = _write_csv(tmp_path / "rig.csv", F_HZ, measured, phase=False)
    out = tmp_path / "out"
    result = runner.invoke(
        app,
        [
            "pantograph",
            "check",
            "ocl:pantographs/annexA_ac",
            "--measured",
            str(csv),
            "-o",
            str(out),
        ],
    )
    assert result.exit_code == expected_exit, result.output
    data = json.loads((out / "pantograph.json").read_text(encoding="utf-8"))
    # the model's curve is the same closed form, solved another way: agreement to rounding
    assert data["bands"][0]["q_pct"] == pytest.approx(q_full, abs=1e-9)
    assert data["bands"][1]["q_pct"] == pytest.approx(q_low, abs=1e-9)
    assert data["verdict"] == ("pass" if expected_exit == 0 else "fail")
    assert all(p["measured_phase_deg"] is None for p in data["points"])


@pytest.mark.parametrize(
    ("csv_text", "expected"),
    [
        (
            "frequency_Hz,apparent_mass_kg\n0.5,40\n0.5,30\n",
            "rig.csv:3: frequency_Hz: 0.5 Hz is not above",
        ),
        ("frequency,apparent_mass_kg\n0.5,40\n1,30\n", "rig.csv:1: 'frequency': unknown column"),
    ],
)
def test_malformed_csv_exits_2_with_a_located_line_and_writes_nothing(
    tmp_path, monkeypatch, csv_text, expected
):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "rig.csv").write_text(csv_text, encoding="utf-8")
    result = runner.invoke(app, [*CHECK, str(AC), "--measured", "rig.csv", "-o", "out"])
    assert result.exit_code == 2
    assert result.output.startswith(expected), result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "out").exists()
    assert not (tmp_path / "results").exists()


def test_bad_pantograph_file_exits_2(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.yaml").write_text(
        "name: x\nstages:\n  - {mass_kg: -1, stiffness_N_m: 1, damping_Ns_m: 0}\n"
    )
    _write_csv(tmp_path / "rig.csv", F_HZ, chain_apparent_mass(_stages(AC), F_HZ))
    result = runner.invoke(app, [*CHECK, "p.yaml", "--measured", "rig.csv", "-o", "out"])
    assert result.exit_code == 2
    assert result.output.startswith("p.yaml:3:"), result.output
    assert "stages[0].mass_kg" in result.output
    assert not (tmp_path / "out").exists()


def test_a_nonlinear_model_needs_the_mean_force(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _write_csv(tmp_path / "rig.csv", F_HZ, chain_apparent_mass(_stages(AC), F_HZ))
    result = runner.invoke(app, [*CHECK, str(FRICTION), "--measured", "rig.csv", "-o", "out"])
    assert result.exit_code == 2
    assert result.output.startswith("--mean-force: required"), result.output
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(("mean_N", "amplitude_N"), [(200.0, 30.0), (100.0, 20.0)])
def test_a_nonlinear_model_is_run_at_the_mean_force_and_the_note_1_amplitude(
    tmp_path, monkeypatch, mean_N, amplitude_N
):
    # the wiring only: the rig simulation itself is tested with ocl_sim/solve/rig.py
    import ocl_sim.run.pantograph as pantograph

    calls = []

    def fake(spec, f, mean_force_N, amplitude, **kwargs):
        calls.append((spec.name, mean_force_N, amplitude))
        return chain_apparent_mass(_stages(AC), f)

    monkeypatch.setattr(pantograph.rig, "apparent_mass_simulated", fake)
    csv = _write_csv(tmp_path / "rig.csv", F_HZ, chain_apparent_mass(_stages(AC), F_HZ))
    out = tmp_path / "out"
    args = ["pantograph", "check", str(FRICTION), "--measured", str(csv), "-o", str(out)]
    result = runner.invoke(app, [*args, "--mean-force", str(mean_N)])
    assert result.exit_code == 0, result.output
    assert len(calls) == 1 and calls[0][1:] == (mean_N, amplitude_N)
    op = json.loads((out / "pantograph.json").read_text(encoding="utf-8"))["operating_point"]
    assert (op["mean_force_N"], op["amplitude_N"]) == (mean_N, amplitude_N)


def test_show_prints_the_natural_frequencies_and_writes_the_page(tmp_path):
    from ocl_sim.model.pantograph import natural_frequencies_Hz
    from ocl_sim.spec.pantograph import PantographSpec

    spec = PantographSpec.model_validate(yaml.safe_load(AC.read_text(encoding="utf-8")))
    out = tmp_path / "page"
    result = runner.invoke(app, ["pantograph", "show", str(AC), "-o", str(out)])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    free = [float(x) for x in lines[2].split(":")[1].split()]
    coupled = [float(x) for x in lines[3].split(":")[1].split()]
    np.testing.assert_allclose(free, natural_frequencies_Hz(spec), atol=5e-4)
    np.testing.assert_allclose(coupled, natural_frequencies_Hz(spec, 50_000.0), atol=5e-4)
    assert "head on 50 kN/m" in lines[3]
    html = (out / "pantograph.html").read_text(encoding="utf-8")
    assert "<svg" in html and spec.name in html
    assert runner.invoke(app, ["pantograph", "show", str(AC)]).exit_code == 0
    assert not (tmp_path / "results").exists()


def test_too_few_points_of_2_kg_in_a_band_exits_2(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    light = np.where(F_HZ <= 5.0, 1.5, 10.0)  # the 0.5-5 Hz band is all below 2 kg (NOTE 2)
    _write_csv(tmp_path / "rig.csv", F_HZ, light, phase=False)
    result = runner.invoke(app, [*CHECK, str(AC), "--measured", "rig.csv", "-o", "out"])
    assert result.exit_code == 2
    assert result.output.startswith("rig.csv: (curve): fewer than 2 frequencies in 0.5-5 Hz")
    assert not (tmp_path / "out").exists()
