"""``ocl pantograph fit`` (ocl_sim/run/pantograph_fit.py, docs/pantograph.md "Fitting a model to
a rig curve"): a known chain recovered from its own noise-free apparent-mass curve, the fitted
file valid, a too-small chain judged below 100 %, and bad input refused."""

import math
import os

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from ocl_sim.assess.inputs import validate_file
from ocl_sim.cli import app
from ocl_sim.errors import ScenarioError
from ocl_sim.paths import scenarios_dir
from ocl_sim.run import pantograph_fit
from ocl_sim.run.pantograph_fit import FitResult, fit_chain, fit_command, fitted_yaml
from ocl_sim.spec.pantograph import PantographSpec

AC = scenarios_dir() / "components" / "pantographs" / "annexA_ac.yaml"
F_HZ = 0.5 * np.arange(1, 41)  # 6.3: 0.5 Hz to 20 Hz in 0.5 Hz steps
FIELDS = ("mass_kg", "stiffness_N_m", "damping_Ns_m")


def _ac_stages() -> list[dict]:
    """Table A.5 AC as shipped (head first)."""
    spec = PantographSpec.model_validate(yaml.safe_load(AC.read_text(encoding="utf-8")))
    return [{k: getattr(s, k) for k in FIELDS} for s in spec.stages]


def _apparent_mass(stages: list[dict], f_Hz) -> np.ndarray:
    """F/a at the free head, written out independently of the module as the chain's continued
    fraction: from the roof up, the dynamic stiffness seen below stage i is
    D_i = −ω² m_i + z_i D_{i+1} / (z_i + D_{i+1}), z_i = k_i + iω c_i (the last stage sees
    z_{n−1} alone, the roof being fixed), and F/a = D_0 / (−ω²)."""
    w = 2 * np.pi * np.asarray(f_Hz)
    last = stages[-1]
    D = -(w**2) * last["mass_kg"] + last["stiffness_N_m"] + 1j * w * last["damping_Ns_m"]
    for s in reversed(stages[:-1]):
        z = s["stiffness_N_m"] + 1j * w * s["damping_Ns_m"]
        D = -(w**2) * s["mass_kg"] + z * D / (z + D)
    return D / -(w**2)


def _q_eq5(f, m_model, m_meas) -> float:
    """Eq. (5) of 6.3 as printed, over the whole curve, measured points below 2 kg left out."""
    pts = [(fi, abs(a), abs(b)) for fi, a, b in zip(f, m_model, m_meas, strict=True) if abs(b) >= 2]
    total = sum(
        (pts[i + 1][0] - pts[i][0]) * abs(1 - math.log(pts[i][1]) / math.log(pts[i][2]))
        for i in range(len(pts) - 1)
    )
    return (1 - total / (pts[-1][0] - pts[0][0])) * 100


def _assert_within_1pct(got: list[dict], want: list[dict]) -> None:
    """The issue's "Done when": every parameter within 1 %."""
    assert len(got) == len(want)
    for i, (g, w) in enumerate(zip(got, want, strict=True)):
        for k in FIELDS:
            assert g[k] == pytest.approx(w[k], rel=0.01), f"stage {i} {k}"


def _write_csv(path, f, m, *, phase: bool) -> None:
    head = "frequency_Hz, apparent_mass_kg" + (", phase_deg" if phase else "")
    rows = [
        f"{float(fi)!r}, {float(abs(mi))!r}"
        + (f", {math.degrees(float(np.angle(mi)))!r}" if phase else "")
        for fi, mi in zip(f, m, strict=True)
    ]
    path.write_text("# synthetic rig curve of Table A.5 AC\n" + "\n".join([head, *rows]) + "\n")


def test_the_independent_curve_matches_the_module():
    stages = _ac_stages()
    spec = PantographSpec(name="ac", stages=stages)
    result = fit_chain(F_HZ, _apparent_mass(stages, F_HZ), 3, start=spec)
    # the model curve of the fit is the module's (matrix) formula; the start is the truth
    np.testing.assert_allclose(result.model_kg, _apparent_mass(stages, F_HZ), rtol=1e-9)


@pytest.mark.parametrize("with_phase", [False, True], ids=["magnitude", "complex"])
def test_recovers_annexA_ac_from_its_noise_free_curve(with_phase):
    stages = _ac_stages()
    curve = _apparent_mass(stages, F_HZ)
    result = fit_chain(F_HZ, curve if with_phase else np.abs(curve), 3)
    _assert_within_1pct(result.stages, stages)
    assert result.used_phase is with_phase
    assert result.at_bound == ()
    assert result.q_pct == pytest.approx(_q_eq5(F_HZ, result.model_kg, curve), abs=1e-9)
    assert result.q_pct > 99.99


def test_a_two_stage_fit_of_the_three_stage_curve_is_judged_below_100_pct():
    curve = np.abs(_apparent_mass(_ac_stages(), F_HZ))
    result = fit_chain(F_HZ, curve, 2)
    assert len(result.stages) == 2
    # two masses have one interstage resonance; the curve has two dips (6 Hz and 12 Hz)
    assert result.rms_log_error > 1e-3
    q = _q_eq5(F_HZ, result.model_kg, curve)
    assert result.q_pct == pytest.approx(q, abs=1e-9)
    assert result.q_pct < 100.0


def test_the_jacobian_is_the_derivative_of_the_log_apparent_mass():
    q = np.array([7.5, 9.0, 6.0, 7000.0, 15500.0, 160.0, 45.0, 0.1, 100.0])
    w = 2 * np.pi * F_HZ
    _, jac = pantograph_fit._log_apparent_mass(q, 3, w)
    h = 1e-5  # central differences in ln q: truncation ~h² |∂³|, rounding ~1e-16/h
    for j in range(q.size):
        step = np.exp(h * np.eye(q.size)[j])
        up = pantograph_fit._log_apparent_mass(q * step, 3, w)[0]
        down = pantograph_fit._log_apparent_mass(q / step, 3, w)[0]
        np.testing.assert_allclose(jac[:, j], (up - down) / (2 * h), atol=1e-7, rtol=0)


def test_a_start_is_honoured_and_checked():
    stages = _ac_stages()
    curve = _apparent_mass(stages, F_HZ)
    result = fit_chain(F_HZ, curve, 3, start=stages)
    assert result.starts == 1  # exact from the first start: no restart needed
    _assert_within_1pct(result.stages, stages)
    with pytest.raises(ValueError, match="2 stages, expected 3"):
        fit_chain(F_HZ, curve, 3, start=stages[:2])


def test_too_few_frequencies_or_bad_values_are_refused():
    curve = np.abs(_apparent_mass(_ac_stages(), F_HZ))
    with pytest.raises(ValueError, match="cannot determine the 9 parameters"):
        fit_chain(F_HZ[:8], curve[:8], 3)
    with pytest.raises(ValueError, match="expected 1 to 20"):
        fit_chain(F_HZ, curve, 0)
    bad = curve.copy()
    bad[3] = np.nan
    with pytest.raises(ValueError, match="finite"):
        fit_chain(F_HZ, bad, 3)


@pytest.mark.parametrize("with_phase", [False, True], ids=["magnitude", "phase"])
def test_fit_command_writes_a_valid_pantograph_file(tmp_path, capsys, with_phase):
    stages = _ac_stages()
    rig = tmp_path / "RIG.csv"
    _write_csv(rig, F_HZ, _apparent_mass(stages, F_HZ), phase=with_phase)
    out = tmp_path / "out" / "PANTO.yaml"
    assert fit_command(rig, 3, out) == 0
    assert sorted(os.listdir(out.parent)) == ["PANTO.yaml"]  # atomic: no temporary file left
    assert validate_file(out) == "pantograph"
    cli = CliRunner().invoke(app, ["validate", str(out)])
    assert cli.exit_code == 0, cli.output
    spec = PantographSpec.model_validate(yaml.safe_load(out.read_text(encoding="utf-8")))
    _assert_within_1pct([{k: getattr(s, k) for k in FIELDS} for s in spec.stages], stages)
    assert "fitted to RIG.csv" in spec.source and "Q = 100.00 %" in spec.source
    printed = capsys.readouterr().out
    assert "Q = 100.00 %" in printed and "wrote" in printed
    assert ("phase" in spec.source) is with_phase


def test_fit_command_refuses_bad_input(tmp_path):
    rig = tmp_path / "RIG.csv"
    rig.write_text("frequency_Hz, apparent_mass_kg\n0.5, 30\n1.0, x\n")
    with pytest.raises(ScenarioError, match=r"RIG.csv:3: apparent_mass_kg: "):
        fit_command(rig, 3, tmp_path / "P.yaml")
    rig.write_text("frequency_Hz, apparent_mass_kg\n0.5, 30\n1.0, 25\n")
    with pytest.raises(ScenarioError, match="cannot determine"):
        fit_command(rig, 3, tmp_path / "P.yaml")
    assert not (tmp_path / "P.yaml").exists()


def test_the_file_reads_back_tiny_and_large_values_as_numbers(tmp_path):
    stages = [
        {"label": "m2", "mass_kg": 7.5, "stiffness_N_m": 123456789.0, "damping_Ns_m": 1e-3},
        {"label": "m1", "mass_kg": 12.0, "stiffness_N_m": 1.0e-3, "damping_Ns_m": 50.0},
    ]
    result = FitResult(
        stages=stages,
        q_pct=97.5,
        used_phase=False,
        rms_log_error=0.01,
        starts=13,
        at_bound=("c[0]", "k[1]"),
        frequency_Hz=F_HZ,
        model_kg=np.ones(F_HZ.size, dtype=complex),
    )
    text = fitted_yaml(result, 'rig "7" – fit', "fitted: Q = 97.50 %", tmp_path / "P.yaml")
    data = yaml.safe_load(text)
    assert data["name"] == 'rig "7" – fit' and data["source"] == "fitted: Q = 97.50 %"
    assert [dict(s) for s in data["stages"]] == stages
    assert text.startswith("# yaml-language-server: $schema=")
