"""``static.html`` and the terminal text of ``ocl static`` with the design outputs, with and
without a reference table; the two plots of the design outputs."""

import re

import matplotlib.pyplot as plt
import numpy as np
import pytest
from builders import SIMPLE_SPAN_M, simple_line

from ocl_sim.assess.design_outputs import design_outputs
from ocl_sim.report.static import render_static_html, static_table_text
from ocl_sim.report.static_plots import rest_height_figure, section_elasticity_figure
from ocl_sim.solve.equilibrium import solve_equilibrium


@pytest.fixture(scope="module")
def design():
    eq = solve_equilibrium(simple_line(4))
    return design_outputs(eq, (SIMPLE_SPAN_M, 3 * SIMPLE_SPAN_M))


def _untabled(design: dict) -> dict:
    return {
        "scenario": "my_line",
        "force_N": 200.0,
        "table": None,
        "checks": [],
        "verdict": "none",
    } | design


def test_page_without_a_reference_table(design):
    html = render_static_html(_untabled(design), None)
    assert "NOT ASSESSED" in html and "Static design outputs" in html
    assert "Checks (7.3, Table 1)" not in html
    assert html.count("<svg") == 2  # elasticity along the section, rest height
    assert "Dropper schedule" in html and "uniformity" in html
    # one row per dropper and one per span, each starting with its tension length
    rows = re.findall(r"<tr><td class=\"l\">TL</td>", html)
    assert len(rows) == len(design["droppers"]) + len(design["spans"])
    for s in design["spans"]:
        assert f"{s['uniformity_pct']:.1f}" in html


def test_page_with_checks_keeps_them_and_adds_the_design_outputs(design):
    check = {
        "quantity": "elasticity",
        "x_m": 0.0,
        "value": 0.2,
        "reference": 0.21,
        "tolerance": "±0.1 mm/N",
        "passed": True,
        "clause": "7.3, Table 1",
    }
    result = _untabled(design) | {
        "table": "A.2",
        "checks": [check],
        "verdict": "pass",
        "span": {"tension_length": "TL", "index": 2, "start_m": 55.0, "length_m": 55.0},
        "points": [],
        "elasticity_curve": [[0.0, 0.2], [55.0, 0.2]],
    }
    html = render_static_html(result, "A.2")
    assert "Checks (7.3, Table 1)" in html and "Table A.2" in html
    assert "Dropper schedule" in html and html.count("<svg") == 3
    assert static_table_text(result).splitlines()[-1] == "verdict: PASS (1/1 passed)"


def test_a_static_check_without_design_outputs_still_renders():
    # a result of run_static_check alone (as ocl certify writes it)
    result = {
        "scenario": "s",
        "force_N": 200.0,
        "span": {"tension_length": "TL", "index": 1, "start_m": 0.0, "length_m": 55.0},
        "points": [],
        "elasticity_curve": [[0.0, 0.2], [55.0, 0.2]],
        "checks": [],
        "verdict": "pass",
    }
    html = render_static_html(result, "A.2")
    assert "Dropper schedule" not in html


def test_terminal_text_without_a_table(design):
    text = static_table_text(_untabled(design))
    lines = text.splitlines()
    assert f"{len(design['droppers'])} droppers" in lines[0]
    assert len(lines) == 2 + len(design["spans"]) + 1
    assert lines[-1].startswith("verdict: NOT ASSESSED")


def test_rest_height_plot_draws_each_wire_and_marks_the_droppers(design):
    fig = rest_height_figure(design["rest_height"], design["droppers"], (55.0, 165.0))
    ax = fig.axes[0]
    wire, marks = ax.lines
    np.testing.assert_array_equal(wire.get_xdata(), design["rest_height"]["wires"][0]["x_m"])
    assert len(marks.get_xdata()) == len(design["droppers"])
    plt.close(fig)


def test_elasticity_plot_marks_the_span_boundaries(design):
    fig = section_elasticity_figure(design["elasticity"], design["spans"])
    ax = fig.axes[0]
    vertical = sorted(
        line.get_xdata()[0]
        for line in ax.lines
        if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1]
    )
    assert vertical == [55.0, 110.0, 165.0]
    assert ax.get_ylim()[0] == 0.0
    plt.close(fig)
