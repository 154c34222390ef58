"""The pictures of report.html (docs/report.md): limits from the checks, passing frequencies,
droppers and the wire at rest, the histogram inside its axes, uplift per support, statistics
per span, the title by target and the informative checks."""

import json

import numpy as np
import pytest
from builders import (
    SIMPLE_DROPPERS_X_M,
    SIMPLE_SPAN_M,
    check_dict,
    simple_line,
    summary_dict,
    summary_model,
)

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model
from ocl_sim.report.limits import force_limits, uplift_clearance
from ocl_sim.report.passing import (
    mean_dropper_spacing_m,
    passing_frequencies,
    section_span_lengths_m,
)
from ocl_sim.report.plots import histogram_figure, plt
from ocl_sim.report.run import report_context
from ocl_sim.report.templating import environment
from ocl_sim.report.text import report_text, report_title
from ocl_sim.results.contract import Check, Summary
from ocl_sim.solve.design import rest_height
from ocl_sim.solve.equilibrium import solve_equilibrium

#: Acceptance-like checks of pantograph 1: F_m band, F_max limit, uplift clearance (informative).
ACCEPTANCE_CHECKS = [
    check_dict(quantity="mean_force_N", lower=100.0, upper=168.0, clause="EN 50367 (informative)"),
    check_dict(quantity="max_force_N", value=230.0, shown=230.0, lower=None, upper=350.0),
    check_dict(
        quantity="max_uplift_support_mm",
        value=47.0,
        shown=47.0,
        lower=None,
        upper=120.0,
        clause="steady arm clearance: 2 × uplift ≤ clearance",
    ),
]
for c in ACCEPTANCE_CHECKS:
    c["informative"] = True


def _checks(dicts) -> list[Check]:
    return [Check.model_validate(c) for c in dicts]


# -- limits from the checks -------------------------------------------------------------------
def test_force_limits_come_from_the_pantographs_checks():
    lim = force_limits(_checks(ACCEPTANCE_CHECKS), 1)
    assert (lim.mean_lower_N, lim.mean_upper_N) == (100.0, 168.0)
    assert (lim.max_lower_N, lim.max_upper_N) == (None, 350.0)
    other = force_limits(_checks(ACCEPTANCE_CHECKS), 2)  # no check of pantograph 2: none drawn
    assert other.mean_upper_N is None and other.max_upper_N is None


def test_a_reference_range_of_the_uplift_is_no_clearance():
    assert uplift_clearance(_checks(ACCEPTANCE_CHECKS), 1) == (
        120.0,
        ACCEPTANCE_CHECKS[2]["clause"],
    )
    table = check_dict(quantity="max_uplift_support_mm", lower=48.0, upper=55.0)
    assert uplift_clearance(_checks([table]), 1) is None


# -- passing frequencies ----------------------------------------------------------------------
def test_passing_frequencies_of_a_uniform_line():
    model = simple_line(7)
    section = (2 * SIMPLE_SPAN_M, 4 * SIMPLE_SPAN_M)  # spans 3 and 4
    assert section_span_lengths_m(model, section) == [SIMPLE_SPAN_M, SIMPLE_SPAN_M]
    spacing = mean_dropper_spacing_m(model.droppers, section)
    # by hand: every span has the same table, droppers 5.75 m apart
    assert spacing == pytest.approx(np.mean(np.diff(SIMPLE_DROPPERS_X_M)), abs=1e-9)
    marks = passing_frequencies(198.0, [SIMPLE_SPAN_M] * 2, spacing)  # 198 km/h = 55 m/s
    assert [m["gid"] for m in marks] == ["span-passing-1", "dropper-passing"]
    assert marks[0]["f_Hz"] == pytest.approx(1.0, rel=1e-12)
    assert marks[1]["f_Hz"] == pytest.approx(55.0 / 5.75, rel=1e-12)


def test_rest_height_is_the_wire_at_rest_under_the_droppers():
    model = simple_line(3)
    x, h = rest_height(solve_equilibrium(model))
    assert x.size == h.size > 0 and np.all(np.diff(x) >= 0)


# -- the histogram inside its axes ------------------------------------------------------------
def test_the_tallest_bar_is_inside_the_axes_and_the_legend_below_them():
    h = {
        "label": "pantograph 1",
        "edges_N": [0.0, 50.0, 100.0, 150.0],
        "counts": [1, 97, 2],
        "mean_N": 75.0,
        "std_N": 10.0,
        "skewness": 0.0,
        "excess_kurtosis": 0.0,
    }
    fig = histogram_figure([h])
    try:
        ax = fig.axes[0]
        assert ax.get_ylim()[1] >= 97.0
        fig.canvas.draw()
        legend = ax.get_legend().get_window_extent()
        assert legend.y1 <= ax.get_window_extent().y0  # under the axes, not over the bars
    finally:
        plt.close(fig)


# -- title and informative checks -------------------------------------------------------------
@pytest.mark.parametrize(
    ("target", "title"),
    [
        ("acceptance", "Assessment report"),
        ("reference_model", "Validation report"),
        ("line_test", "Validation report"),
        ("none", "Validation report"),
        (None, "Validation report"),
    ],
)
def test_title_by_target(target, title):
    assert report_title(target) == title
    values = {} if target is None else {"target": target}
    assert report_text(summary_model(**values)).startswith(f"{title} — s\n")


def test_report_txt_marks_informative_checks():
    text = report_text(summary_model(checks=ACCEPTANCE_CHECKS, target="acceptance"))
    rows = [line for line in text.splitlines() if line.startswith("max_force_N")]
    assert rows and rows[0].endswith("(informative)")
    assert "quoted second-hand" in text and "en50367.yaml" in text


# -- the report of a run with acceptance checks -----------------------------------------------
@pytest.fixture(scope="module")
def acceptance_html(short_run):
    """The short run's report with acceptance checks, per-span statistics and 9.3/9.4 values."""
    base = json.loads((short_run.folder / "summary.json").read_text(encoding="utf-8"))
    p = base["pantographs"][0]
    a, b = base["analysis_section_m"]
    p["spans"] = [
        {"x_start_m": a, "x_end_m": (a + b) / 2, "mean_N": 140.0, "std_N": 30.0,
         "max_N": 220.0, "min_N": 80.0},
        {"x_start_m": (a + b) / 2, "x_end_m": b, "mean_N": 146.0, "std_N": 33.0,
         "max_N": 231.0, "min_N": 85.0},
    ]  # fmt: skip
    p["max_contact_point_upward_mm"] = 61.5
    p["max_contact_point_upward_x_m"] = 274.0
    d = summary_dict(pantographs=[p], checks=ACCEPTANCE_CHECKS, target="acceptance")
    d.update({k: base[k] for k in ("analysis_section_m", "speed_kmh", "filter", "run")})
    d["contact_wire"] = {"max_downward_mm": 12.5, "x_m": 250.0, "time_s": 1.25, "wire": "cw"}
    summary = Summary.model_validate(d)
    scenario = load_scenario(short_run.folder / "scenario.resolved.yaml").scenario
    model = compile_model(scenario)
    ctx = report_context(summary, short_run.series, scenario, model)
    return environment().get_template("report.html").render(**ctx)


def test_acceptance_report_is_titled_and_marks_informative_checks(acceptance_html):
    html = acceptance_html
    assert "<title>Assessment report — s</title>" in html
    assert "<h1>Assessment report — s</h1>" in html
    block = html.split('id="checks"', 1)[1].split("</section>", 1)[0]
    assert block.count('<span class="informative">informative</span>') == len(ACCEPTANCE_CHECKS) + 1
    assert "quoted second-hand by our sources" in block and "en50367.yaml" in block
    assert "compared unrounded with its limit" in block and "Tables A.6–A.8 at" not in block
    verdict = html.split('id="verdict"', 1)[1].split("</section>", 1)[0]
    assert "acceptance values of EN 50367 as quoted by our sources, informative" in verdict


def test_limit_lines_are_drawn_from_the_checks(acceptance_html):
    force = acceptance_html.split('id="plot-contact-force"', 1)[1].split("</figure>", 1)[0]
    for gid in ("fmax-limit-p1", "fm-band-p1", "fm-3sigma-upper-p1", "fm-3sigma-lower-p1"):
        assert f'id="{gid}"' in force, gid
    uplift = acceptance_html.split('id="plot-uplift"', 1)[1].split("</figure>", 1)[0]
    assert 'id="uplift-clearance"' in uplift and "allowed uplift, 120 mm" in uplift


def test_statistics_per_span_as_table_and_plot(acceptance_html):
    assert 'id="plot-spans"' in acceptance_html
    plot = acceptance_html.split('id="plot-spans"', 1)[1].split("</figure>", 1)[0]
    assert "<svg" in plot
    table = acceptance_html.split('id="spans"', 1)[1].split("</table>", 1)[0]
    assert table.count("<tr>") == 3  # header and two spans
    assert "<td>146.0</td>" in table and "<td>47.0</td>" in table  # F_m − 3σ = 146 − 99
    stats = acceptance_html.split('id="statistics"', 1)[1].split("</section>", 1)[0]
    row = next(r for r in stats.split("<tr") if "upward movement of the contact point" in r)
    assert "<td>61.5</td>" in row
    assert "downward movement of the contact wire" in stats and "<b>12.5 mm</b>" in stats


def test_the_short_runs_report_has_every_new_mark(short_run):
    html = (short_run.folder / "report.html").read_text(encoding="utf-8")
    height = html.split('id="plot-contact-point-height"', 1)[1].split("</figure>", 1)[0]
    assert 'id="rest-height"' in height and 'id="droppers"' in height
    spectrum = html.split('id="plot-spectrum"', 1)[1].split("</figure>", 1)[0]
    assert 'id="span-passing-1"' in spectrum and 'id="dropper-passing"' in spectrum
    assert "v/L = 1.39 Hz (L = 55 m)" in spectrum  # 275 km/h over 55 m spans
    force = html.split('id="plot-contact-force"', 1)[1].split("</figure>", 1)[0]
    assert 'id="fm-3sigma-upper-p1"' in force  # F_m ± 3σ always; limits: Table A.6 ranges
    assert "<title>Validation report — short_id1</title>" in html
