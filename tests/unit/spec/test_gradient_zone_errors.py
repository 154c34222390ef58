"""Gradient zones of a generated tension length (``layout.gradient_zones``): what the spec
refuses, located, and the advisory of a gradient above the sourced limit for the speed."""

from pathlib import Path

import pytest
from builders import line_of, located_errors

from ocl_sim.assess.advisories import plan_advisories
from ocl_sim.assess.gradients import gradient_advisories, running_spans
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model


def text(zones: str, speed_kmh: float = 225) -> str:
    return f"""name: gradient_zone_errors
catenary:
  include: ocl:catenaries/annexA_ac_simple
  uniform: null
  dropper: {{stiffness_tension_N_m: 200000}}
  dropper_tables:
    d: {{positions_m: [4.5, 20.0, 35.5], presag_mm: [0, 20, 0]}}
  tension_lengths:
    - name: T
      layout:
        spans: {{length_m: 40.0, count: 8}}
        contact_wire_height_m: 5.3
        encumbrance_m: 1.4
        droppers: d
{zones}pantographs:
  AC: {{include: ocl:pantographs/annexA_ac}}
operation:
  speed_kmh: {speed_kmh}
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 110}}}}
solver: {{include: ocl:solver/default}}
analysis:
  section:
    kind: supports
    start: {{tension_length: T, support: 2}}
    end: {{tension_length: T, support: 8}}
"""


def zones(*items: str) -> str:
    return "        gradient_zones:\n" + "".join(f"          - {z}\n" for z in items)


def load(tmp_path: Path, body: str):
    path = tmp_path / "s.yaml"
    path.write_text(body)
    return path


def errors(tmp_path: Path, body: str):
    path = load(tmp_path, body)
    return path, located_errors(load_scenario, path)


def test_a_zone_within_the_limits_has_no_advisory(tmp_path):
    body = text(zones("{first_span: 3, span_gradients_permille: [-0.5, -1, -0.5]}"))
    sc = load_scenario(load(tmp_path, body)).scenario
    by_span = {s.span: s.gradient_permille for s in running_spans(sc)}
    assert min(by_span) == 2  # the section starts at support 2: span 1 is not assessed
    got = [by_span[j] for j in (2, 3, 4, 5, 6)]
    assert got == pytest.approx([0.0, -0.5, -1.0, -0.5, 0.0], abs=1e-9)
    assert gradient_advisories(sc) == ()


def test_a_gradient_change_above_the_limit_is_an_advisory(tmp_path):
    body = text(zones("{first_span: 3, span_gradients_permille: [-1, -1]}"))
    sc = load_scenario(load(tmp_path, body)).scenario
    (line,) = gradient_advisories(sc)
    assert "gradient change -1 permille into tension length T span 3 exceeds 0.5" in line
    assert "gradient -1 permille" not in line  # 1 permille is at the limit, not above it
    assert "Furrer+Frey" in line


def test_a_gradient_above_the_limit_is_an_advisory(tmp_path):
    body = text(zones("{first_span: 3, span_gradients_permille: [0.5, 1, 1.5, 1, 0.5]}"))
    (line,) = gradient_advisories(load_scenario(load(tmp_path, body)).scenario)
    assert "gradient +1.5 permille in tension length T span 5 exceeds 1 permille" in line
    assert "exceeds 0.5" not in line  # its changes are 0.5 permille, at the limit


def test_outside_the_sourced_speeds_the_gradients_are_not_checked(tmp_path):
    body = text(zones("{first_span: 3, span_gradients_permille: [-5]}"), speed_kmh=160)
    (line,) = gradient_advisories(load_scenario(load(tmp_path, body)).scenario)
    assert line.startswith("contact-wire gradients not checked at 160 km/h")
    assert "cover only 225 km/h" in line


def test_a_gradient_steeper_than_1_in_100_is_a_located_error(tmp_path):
    body = text(zones("{first_span: 3, span_gradients_permille: [-0.5, -55, -0.5]}"))
    path, (err,) = errors(tmp_path, body)
    assert err["path"] == "catenary.tension_lengths[0].layout.gradient_zones[0]" + (
        ".span_gradients_permille[1]"
    )
    assert "greater than or equal to -10" in err["msg"]
    assert int(err["line"]) == line_of(path, "span_gradients_permille")


def test_a_zone_beyond_the_spans_is_an_error(tmp_path):
    _, (err,) = errors(tmp_path, text(zones("{first_span: 7, span_gradients_permille: [1, 1, 1]}")))
    assert err["path"] == "catenary.tension_lengths[0].layout"
    assert "gradient_zones[0] ends at span 9" in err["msg"] and "at most 8" in err["msg"]


def test_overlapping_zones_are_an_error(tmp_path):
    body = text(
        zones(
            "{first_span: 2, span_gradients_permille: [1, 1]}",
            "{first_span: 3, span_gradients_permille: [-1]}",
        )
    )
    _, (err,) = errors(tmp_path, body)
    assert "gradient_zones[1] starts at span 3, expected after span 3" in err["msg"]


def test_both_gradient_forms_are_an_error(tmp_path):
    body = text(
        zones("{first_span: 2, span_gradients_permille: [1]}")
        + "        gradient: {permille: 1, first_span: 5, last_span: 6}\n"
    )
    _, (err,) = errors(tmp_path, body)
    assert "at most one of gradient and gradient_zones" in err["msg"]


def test_the_advisory_is_one_of_the_run_plan(tmp_path):
    body = text(zones("{first_span: 3, span_gradients_permille: [-1, -1]}"))
    sc = load_scenario(load(tmp_path, body)).scenario
    notes = plan_advisories(compile_model(sc), sc)
    assert sum("gradient change -1 permille" in n for n in notes) == 1
