"""``ocl static`` on a rigid rail: the pre-sag and the elasticity along the line, no verdict
(IEC 63453 7.1: only the contact force of a rigid rail is validated)."""

import json
import sys
from pathlib import Path

from typer.testing import CliRunner

from ocl_sim.cli import app

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "spec"))
from test_rail_spec import text  # noqa: E402  (the small two-section rail of the spec tests)

# 004 Table 1: the beam and its supports
EI_NM2 = 6.9e10 * 4.24678e-6
K_SUPPORT_N_M = 4.0e5


def test_static_reports_presag_and_elasticity_without_a_verdict(tmp_path):
    path = tmp_path / "rail.yaml"
    path.write_text(text())
    result = CliRunner().invoke(app, ["static", str(path), "-o", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output
    data = json.loads((tmp_path / "out" / "rail" / "static.json").read_text())
    assert data["verdict"] == "none" and data["table"] is None
    assert data["droppers"] == []
    assert data["elasticity"]["elasticity_mm_N"]  # along the section
    spans = data["spans"]
    assert spans
    # at a support the rail is held by its spring and by the beam on both sides: at most the
    # spring's 1/k_s = 0.0025 mm/N; in mid-span of a 10 m span softer than the spring but
    # stiffer than a simply supported span on springs (L³/48EI + 1/(2k_s))
    simply_supported = 1e3 * (10.0**3 / (48 * EI_NM2) + 0.5 / K_SUPPORT_N_M)
    for sp in spans:
        assert 0.0 < sp["elasticity_min_mm_N"] <= 1e3 / K_SUPPORT_N_M
        assert 1e3 / K_SUPPORT_N_M < sp["elasticity_max_mm_N"] < simply_supported
    # the pre-sag: the rail hangs below its supports' fixing height (0 m) by more than a
    # clamped span's qL⁴/384EI and less than a simply supported span's 5qL⁴/384EI on springs
    q = 2365e-6 * 3012.7 * 9.81
    h = min(data["rest_height"]["height_m"])
    assert -(5 * q * 10.0**4 / (384 * EI_NM2) + 1.5 * q * 10.0 / K_SUPPORT_N_M) < h
    assert h < -q * 10.0**4 / (384 * EI_NM2)
