"""A generated tension length (``layout``): what is checked, and where the errors point."""

from pathlib import Path

import pytest
from builders import line_of, located_errors

from ocl_sim.assess.inputs import load_scenario

LAYOUT = """      layout:
        spans: {length_m: 40.0, count: 6}
        encumbrance_m: 1.2
        droppers: d
"""


def text(tension_length: str = LAYOUT, section: str = "support: 2", table: str = "") -> str:
    return f"""name: layout_errors
catenary:
  include: ocl:catenaries/annexA_ac_simple
  uniform: null
  dropper: {{stiffness_tension_N_m: 200000}}
  dropper_tables:
    d: {{positions_m: [4.5, 20.0, 35.5], presag_mm: [0, 20, 0]}}
{table}  tension_lengths:
    - name: T
{tension_length}pantographs:
  AC: {{include: ocl:pantographs/annexA_ac}}
operation:
  speed_kmh: 200
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 120}}}}
solver: {{include: ocl:solver/default}}
analysis:
  section:
    kind: supports
    start: {{tension_length: T, {section}}}
    end: {{tension_length: T, support: 6}}
"""


def errors(tmp_path: Path, body: str):
    path = tmp_path / "s.yaml"
    path.write_text(body)
    return path, located_errors(load_scenario, path)


def test_a_valid_layout_loads(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(text())
    tl = load_scenario(path).scenario.catenary.tension_lengths[0]
    assert len(tl.supports) == 7 and tl.supports[-1].x_m == 240.0


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (
            "      supports: [{x_m: 0, cw_height_m: 0, mw_height_m: 1}, "
            "{x_m: 40, cw_height_m: 0, mw_height_m: 1}]\n",
            "not both",
        ),
        ("      spans: [{length_m: 40}]\n", "not both"),
    ],
)
def test_layout_and_supports_together_is_an_error(tmp_path, extra, needle):
    path, (err,) = errors(tmp_path, text(LAYOUT + extra))
    assert err["path"] == "catenary.tension_lengths[0]"
    assert "give either supports and spans or layout" in err["msg"] and needle in err["msg"]
    assert int(err["line"]) == line_of(path, "- name: T")


def test_neither_layout_nor_supports_is_an_error(tmp_path):
    _, (err,) = errors(tmp_path, text(""))
    assert err["path"] == "catenary.tension_lengths[0]"
    assert err["msg"] == "give either supports and spans or layout"


def test_both_span_forms_is_an_error(tmp_path):
    both = LAYOUT + "        span_lengths_m: [40.0]\n"
    path, (err,) = errors(tmp_path, text(both))
    assert err["path"] == "catenary.tension_lengths[0].layout"
    assert "exactly one of spans" in err["msg"]
    assert int(err["line"]) == line_of(path, "layout:")


def test_gradient_beyond_the_spans_is_an_error(tmp_path):
    graded = LAYOUT + "        gradient: {permille: 2, first_span: 5, last_span: 7}\n"
    _, (err,) = errors(tmp_path, text(graded))
    assert err["path"] == "catenary.tension_lengths[0].layout"
    assert "last_span is 7 for 6 spans, expected at most 6" in err["msg"]


def test_gradient_backwards_is_an_error(tmp_path):
    graded = LAYOUT + "        gradient: {permille: 2, first_span: 4, last_span: 3}\n"
    path, (err,) = errors(tmp_path, text(graded))
    assert err["path"] == "catenary.tension_lengths[0].layout.gradient"
    assert int(err["line"]) == line_of(path, "gradient:")


def test_unknown_dropper_table_is_located(tmp_path):
    path, (err,) = errors(tmp_path, text(LAYOUT.replace("droppers: d", "droppers: e")))
    assert err["path"] == "catenary.tension_lengths[0].layout.droppers"
    assert err["msg"] == "unknown dropper table 'e', expected one of: d"
    assert int(err["line"]) == line_of(path, "droppers: e")


def test_dropper_table_longer_than_a_span_is_located(tmp_path):
    short = LAYOUT.replace("spans: {length_m: 40.0, count: 6}", "span_lengths_m: [40, 40, 30]")
    path, errs = errors(
        tmp_path, text(short, section="support: 1").replace("support: 6", "support: 4")
    )
    (err,) = errs  # located as for a span written out: where the table is used
    assert err["path"] == "catenary.tension_lengths[0].layout.droppers.positions_m[2]"
    assert int(err["line"]) == line_of(path, "droppers: d")
    assert "dropper at 35.5 m lies outside the span, expected 0 < x < 30 m" in err["msg"]


def test_section_support_beyond_a_layout_is_an_error(tmp_path):
    _, (err,) = errors(tmp_path, text(section="support: 9"))
    assert err["path"] == "analysis.section.start.support"
    assert err["msg"] == "tension length T has 7 supports, got support 9"
