"""Modal analysis of the line (``ocl modes``): eigenpairs of the dynamic solver's linear line."""

import json

import numpy as np
import pytest
from builders import short_scenario_text
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.cli import app
from ocl_sim.run.prepare import prepare
from ocl_sim.solve.modes import line_modes, modes_below

N_SPANS = 10  # the short copy of annexA_id1 (tests/builders.py)


@pytest.fixture(scope="module")
def scenario_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("modes") / "short.yaml"
    path.write_text(short_scenario_text("short_modes", static=False), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def model_and_modes(scenario_path):
    model = prepare(load_scenario(scenario_path).scenario).equilibrium.model
    return model, line_modes(model, N_SPANS + 4)


def test_modes_are_mass_normalised_eigenpairs(model_and_modes):
    model, m = model_and_modes
    phi, w2 = m.shapes, (2 * np.pi * m.frequency_Hz) ** 2
    K, M = model.K, model.M
    np.testing.assert_allclose(phi.T @ (M @ phi), np.eye(phi.shape[1]), atol=1e-8)
    np.testing.assert_allclose(phi.T @ (K @ phi), np.diag(w2), rtol=1e-8, atol=1e-6 * w2.max())
    free = model.free_dofs
    residual = (K @ phi - (M @ phi) * w2)[free]
    assert np.abs(residual).max() <= 1e-8 * np.abs(K @ phi).max()
    assert np.all(np.diff(m.frequency_Hz) >= 0) and m.frequency_Hz[0] > 0
    for i in range(phi.shape[1]):
        assert sum(v[i] for v in m.energy_share.values()) == pytest.approx(1.0, abs=1e-9)


def test_first_pass_band_of_a_periodic_line_holds_one_mode_per_span(model_and_modes):
    # Bloch: a line of N identical spans between fixed ends has N modes in each pass band;
    # the next mode lies above the band gap, which is wider than the band itself here
    _, m = model_and_modes
    f = m.frequency_Hz
    band = f[N_SPANS - 1] - f[0]
    assert f[N_SPANS] - f[N_SPANS - 1] > band
    assert np.all(np.diff(f[:N_SPANS]) < band)


def test_sturm_count_agrees_with_the_eigenpairs(model_and_modes):
    # between two computed frequencies the count is the number of modes below, exactly
    model, m = model_and_modes
    f = m.frequency_Hz
    for k in range(1, f.size):
        if f[k] - f[k - 1] > 1e-6 * f[k]:
            assert modes_below(model, 0.5 * (f[k - 1] + f[k])) == k
    assert modes_below(model, 0.5 * f[0]) == 0
    with pytest.raises(ValueError, match="positive"):
        modes_below(model, 0.0)


def test_cli_prints_the_table_and_json(scenario_path):
    runner = CliRunner()
    text = runner.invoke(app, ["modes", str(scenario_path), "-n", "3"])
    assert text.exit_code == 0, text.output
    assert "f [Hz]" in text.output and len(text.output.splitlines()) == 2 + 3
    out = runner.invoke(app, ["modes", str(scenario_path), "-n", "3", "--json"])
    data = json.loads(out.output)
    assert [r["mode"] for r in data["modes"]] == [1, 2, 3]
    bad = runner.invoke(app, ["modes", str(scenario_path), "-n", "0"])
    assert bad.exit_code == 2 and "expected 1 to 500" in bad.output
