"""The rigid-rail line (``rigid_rail``): what loads, what is refused, and where errors point."""

from pathlib import Path

import numpy as np
import pytest
from builders import line_of, located_errors

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model

SECTIONS = """    - {name: a, start_m: 0.0, end_m: 60.5}
    - {name: b, start_m: 57.0, end_m: 140.0}
"""


def text(
    sections: str = SECTIONS,
    section: str = "{kind: chainage, start_m: 80, end_m: 120}",
    extra: str = "",
    joint: str = "  joint: {ramp_length_m: 1.0, ramp_rise_mm: 10}\n",
) -> str:
    return f"""name: rail
rigid_rail:
  name: test rail
  profile: {{cross_section_mm2: 2365, second_moment_of_area_mm4: 4246780, density_kg_m3: 3012.7,
             youngs_modulus_kN_mm2: 69}}
  support: {{stiffness_N_m: 400000}}
  flanges: {{mass_kg: 2.98, rotary_inertia_kg_m2: 2.35e-3, distance_m: 1.0}}
  span_length_m: 10
{joint}  sections:
{sections}pantographs:
  P1: {{include: ocl:pantographs/ocr_p1}}
operation:
  speed_kmh: 70
  start_chainage_m: 5.0
  train:
    - pantograph: P1
      force: {{kind: aerodynamic, static_force_N: 90, coefficient_N_h2_km2: 0.000845}}
solver: {{element_length_m: 0.2, time_step_s: 0.0025, contact_stiffness_N_m: 50000,
         damping: {{alpha_per_s: 0, beta_s: 0}}}}
analysis:
  section: {section}
{extra}"""


def errors(tmp_path: Path, body: str):
    path = tmp_path / "s.yaml"
    path.write_text(body)
    return path, located_errors(load_scenario, path)


def test_a_rail_with_a_joint_loads_and_compiles(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(text())
    sc = load_scenario(path).scenario
    assert sc.is_rigid_rail and sc.catenary is None
    model = compile_model(sc)
    a, b = model.wires
    assert (a.x_m[0], a.x_m[-1], b.x_m[0], b.x_m[-1]) == (0.0, 60.5, 57.0, 140.0)
    xa = model.supports.x_m[model.tension_lengths[0].supports]
    xb = model.supports.x_m[model.tension_lengths[1].supports]
    # generated from the ends in the joint, every 10 m, end supports 0.5 m inside the ends
    assert xa[-1] == pytest.approx(60.0) and np.allclose(np.diff(xa)[1:], 10.0)
    assert xb[0] == pytest.approx(57.5) and np.allclose(np.diff(xb)[:-1], 10.0)
    assert model.form_finding == "elastic_supports" and model.anchors.dof.size == 0


def test_both_line_kinds_or_none_is_an_error(tmp_path):
    body = text().replace(
        "pantographs:", "catenary: {include: ocl:catenaries/annexA_ac_simple}\npantographs:", 1
    )
    _, errs = errors(tmp_path, body)
    assert any("exactly one of catenary" in e["msg"] for e in errs)


def test_a_gap_between_sections_is_an_error(tmp_path):
    gap = (
        "    - {name: a, start_m: 0.0, end_m: 50.0}\n    - {name: b, start_m: 57.0, end_m: 140.0}\n"
    )
    path, (err,) = errors(tmp_path, text(gap))
    assert err["path"] == "rigid_rail"
    assert "no rail in between" in err["msg"]


def test_overlapping_sections_need_a_joint(tmp_path):
    _, (err,) = errors(tmp_path, text(joint=""))
    assert "give joint" in err["msg"]


def test_a_joint_shorter_than_its_ramps_is_an_error(tmp_path):
    _, (err,) = errors(tmp_path, text(joint="  joint: {ramp_length_m: 5.0, ramp_rise_mm: 10}\n"))
    assert "shorter than joint.ramp_length_m" in err["msg"]


def test_supports_outside_the_rail_are_an_error(tmp_path):
    bad = (
        "    - {name: a, start_m: 0.0, end_m: 60.5, supports_x_m: [0.5, 70]}\n"
        "    - {name: b, start_m: 57.0, end_m: 140.0}\n"
    )
    path, (err,) = errors(tmp_path, text(bad))
    assert err["path"] == "rigid_rail.sections[0]"
    assert "expected within the rail" in err["msg"]
    assert int(err["line"]) == line_of(path, "supports_x_m")


def test_a_rail_takes_no_static_validation(tmp_path):
    extra = "validation:\n  static: {table: B.46}\n"
    _, errs = errors(tmp_path, text(extra=extra))
    assert any("does not apply to a rigid rail" in e["msg"] for e in errs)


def test_a_rail_section_by_spans_is_an_error(tmp_path):
    _, (err,) = errors(tmp_path, text(section="{kind: middle_spans, n_spans: 3}"))
    assert err["path"] == "analysis.section.kind"
    assert "kind: chainage" in err["msg"]


def test_a_section_too_short_for_its_end_supports_is_an_error(tmp_path):
    short = (
        "    - {name: a, start_m: 0.0, end_m: 60.5}\n    - {name: b, start_m: 57.0, end_m: 140.0}\n"
    )
    body = text(short).replace(
        "  span_length_m: 10\n", "  span_length_m: 10\n  end_support_distance_m: 42\n"
    )
    _, errs = errors(tmp_path, body)
    assert any("expected more than twice end_support_distance_m" in e["msg"] for e in errs)
