"""The rigid-rail study of source 004 (scenarios/sweeps/ocr_144.yaml): its 144 case ids, and a
part of it run through ``ocl sweep`` — the three pantographs at 160 km/h, 90 N, 12 m spans —
whose summary.csv has the study's columns and whose mean forces are the applied force.

Mean force. The force is applied (``mean_force_correction: false``): preload ``F₀`` at
standstill plus ``0.000845 V²``, at the head. The chain's vertical balance averaged over the
statistics window of duration ``T`` gives the mean contact force
``F̄ = F₀ + 0.000845 V² − k_r z̄ − c_r Δz/T − Σ m_i Δv_i / T − f̄_r``: ``k_r``, ``c_r`` the
roof spring and damper, ``z̄`` the lowest stage's mean displacement from where the preload was
set, ``Δz``, ``Δv_i`` their changes across the window, ``f̄_r`` the mean friction between frame
and roof (P2: at most its saturation, 3 N). The test computes the inertial and damper terms
from the recorded stage displacements (velocities by central differences at the window's ends)
and checks the balance within what the zero-phase low-pass filter's ends may move the window's
mean: its impulse response lasts about 1/20 Hz = 0.05 s at each end, so at most
2·0.05 s·(F_max − F_min)/T of the mean — 0.2 N for a 300 N range over the 6.2 s window at
160 km/h.
"""

import csv
import json
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from ocl_sim.batch.plan import plan_sweep
from ocl_sim.cli import app

ROOT = Path(__file__).resolve().parents[2]
SWEEP = ROOT / "scenarios" / "sweeps" / "ocr_144.yaml"
COLUMNS = ("p1.max_N", "p1.min_N", "p1.mean_N", "p1.median_N", "p1.std_N")
#: Roof spring and damper of each pantograph (004 Table 2: k_3, C_3; P2: C_2, no spring).
ROOF = {"P1": (160.0, 100.0), "P2": (0.0, 63.5), "P3": (80.0, 70.0)}
ROOF_FRICTION_N = {"P1": 0.0, "P2": 3.0, "P3": 0.0}
#: Stage masses, head first (004 Table 2) [kg].
MASSES_KG = {"P1": (7.5, 9.0, 6.0), "P2": (6.0, 19.7), "P3": (7.12, 6.0, 5.8)}
#: Settling time of the 20 Hz low-pass filter at each end of the window [s] (see above).
FILTER_SETTLING_S = 1.0 / 20.0


def _window_terms_N(case: Path, pantograph: str, section_m) -> tuple[float, float]:
    """The inertial and roof-damper terms ``Σ m_i |Δv_i|/T + c_r |Δz|/T`` of the window, and
    the filter's bound ``2 t_s (F_max − F_min)/T`` [N]."""
    with h5py.File(case / "timeseries.h5") as f:
        t = f["time_s"][:]
        x = f["pantographs/1/contact_x_m"][:]
        z = f["pantographs/1/displacement_m"][:]
        force = f["pantographs/1/contact_force_N"][:]
    inside = np.flatnonzero((x >= section_m[0]) & (x <= section_m[1]))
    i0, i1 = int(inside[0]), int(inside[-1])
    T = t[i1] - t[i0]
    v = np.gradient(z, t, axis=1)
    inertia = sum(m * abs(v[k, i1] - v[k, i0]) for k, m in enumerate(MASSES_KG[pantograph]))
    damper = ROOF[pantograph][1] * abs(z[-1, i1] - z[-1, i0])
    span = float(force[inside].max() - force[inside].min())
    return (inertia + damper) / T, 2.0 * FILTER_SETTLING_S * span / T


def test_the_study_has_144_cases_named_as_the_source():
    plan = plan_sweep(SWEEP)
    assert plan.n_cases == 144
    assert len(set(plan.ids)) == 144
    assert "P2_130_90_10" in plan.ids and "P1_70_70_8" in plan.ids and "P3_160_130_12" in plan.ids


@pytest.mark.slow
def test_three_pantographs_at_160_kmh_apply_their_force(tmp_path):
    sweep = yaml.safe_load(SWEEP.read_text())
    grid = sweep["sweep"]["grid"]
    grid["operation.speed_kmh"] = [160]
    grid["operation.train[0].force.static_force_N"] = [90]
    grid["rigid_rail.span_length_m"] = [12]
    sweep["sweep"]["base"] = str(ROOT / "scenarios" / "ocr" / "ocr_study.yaml")
    for key in ("plot_x", "plot_panels"):  # speed and span no longer vary
        sweep["sweep"].pop(key)
    path = tmp_path / "part.yaml"
    path.write_text(yaml.safe_dump(sweep, sort_keys=False))
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["sweep", str(path), "-o", str(out), "--jobs", "2"])
    assert result.exit_code in (0, 1), result.output  # a verdict either way
    root = out / "ocr-144"
    rows = list(csv.DictReader((root / "summary.csv").open()))
    assert [r["case"] for r in rows] == ["P1_160_90_12", "P2_160_90_12", "P3_160_90_12"]
    assert (root / "index.html").is_file()
    for r in rows:
        assert all(r[c] != "" for c in COLUMNS), r
        p = r["operation.train[0].pantograph"]
        summary = json.loads((root / r["case"] / "summary.json").read_text())
        res = summary["pantographs"][0]
        assert res["min_N"] <= res["median_N"] <= res["max_N"]
        applied = 90.0 + 0.000845 * 160.0**2
        balance = applied - ROOF[p][0] * res["mean_lowest_stage_mm"] * 1e-3
        transient, filter_edge = _window_terms_N(root / r["case"], p, summary["analysis_section_m"])
        assert abs(res["mean_N"] - balance) <= ROOF_FRICTION_N[p] + transient + filter_edge
        assert summary["run"]["passes"] == 1  # the force is applied, not corrected
        report = (root / r["case"] / "report.html").read_text()
        assert "Rigid overhead conductor rail" in report
        assert "overlap / joint" in report  # the joint hatched on the force along the line
