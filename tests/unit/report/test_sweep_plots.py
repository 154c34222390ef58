"""A sweep's index.html (docs/sweeps.md): axes labelled with names and units, the combined plot
of the contact force with the cases' limits, the cases' advisories."""

import pytest
from builders import check_dict, pantograph_dict, summary_model

from ocl_sim.report.limits import force_limits
from ocl_sim.report.plots import plt
from ocl_sim.report.sweep_index import case_advisories, render_index
from ocl_sim.report.sweep_plots import axis_label, combined_figure, combined_plots


@pytest.mark.parametrize(
    ("key", "label"),
    [
        ("mean_N", "Mean contact force F_m [N]"),
        ("p2.mean_N", "Mean contact force F_m [N]"),
        ("operation.speed_kmh", "Speed [km/h]"),
        ("contact_loss_pct", "Contact loss [%]"),
        ("max_uplift_support_mm", "Maximum uplift at a support [mm]"),
        # fallback: the unit suffix in words, the parent's name where it is one
        ("catenary.wires.contact.tension_N", "Contact tension [N]"),
        ("analysis.filter.cutoff_Hz", "Filter cutoff [Hz]"),
        ("operation.train[0].distance_m", "Distance [m]"),
        ("catenary.steady_arm.uplift_clearance_mm", "Steady arm uplift clearance [mm]"),
        ("solver.damping.alpha_per_s", "Damping alpha [1/s]"),
        ("something_pct", "Something [%]"),
        ("analysis.section.n_spans", "Section n spans"),
    ],
)
def test_axis_labels_name_the_quantity_and_its_unit(key, label):
    assert axis_label(key) == label


def _acceptance(speed_kmh: float, upper_N: float) -> list[dict]:
    """Checks of one case: F_m ≤ a speed-dependent limit, F_max ≤ 350 N."""
    return [
        check_dict(quantity="mean_force_N", lower=0.0, upper=upper_N, clause="EN 50367"),
        check_dict(quantity="max_force_N", value=240.0, shown=240.0, lower=None, upper=350.0),
    ]


def _cases() -> tuple[list[dict], dict]:
    speeds = {"v-250": (250.0, 130.6), "v-300": (300.0, 157.3)}
    rows, summaries = [], {}
    for case, (v, limit) in speeds.items():
        p = pantograph_dict(1, mean_N=120.0 + (v - 250) / 5, std_N=30.0, max_N=220.0, min_N=40.0)
        summaries[case] = summary_model(
            pantographs=[p], checks=_acceptance(v, limit), target="acceptance"
        )
        rows.append({"case": case, "status": "ok", "verdict": "pass", "operation.speed_kmh": v})
    return rows, summaries


def test_combined_plot_has_every_curve_and_the_cases_limits():
    rows, summaries = _cases()
    points = [
        {
            "x": r["operation.speed_kmh"],
            **{k: getattr(summaries[r["case"]].pantographs[0], k) for k in ("mean_N", "std_N")},
            "max_N": 220.0,
            "min_N": 40.0,
            "limits": force_limits(summaries[r["case"]].checks, 1),
        }
        for r in rows
    ]
    fig = combined_figure(points, axis_label("operation.speed_kmh"), "pantograph 1")
    try:
        ax = fig.axes[0]
        lines = {ln.get_label(): ln for ln in ax.get_lines()}
        for label in ("F_m", "F_m + 3σ", "F_m − 3σ", "F_max", "F_min", "F_max limit (checks)"):
            assert label in lines, label
        assert list(lines["F_m"].get_ydata()) == [120.0, 130.0]
        assert list(lines["F_m + 3σ"].get_ydata()) == [210.0, 220.0]  # 120 + 90, 130 + 90
        assert list(lines["F_m − 3σ"].get_ydata()) == [30.0, 40.0]
        assert list(lines["F_max limit (checks)"].get_ydata()) == [350.0, 350.0]
        assert list(lines["F_m limits (checks)"].get_ydata()) == [130.6, 157.3]  # per case
        assert ax.get_xlabel() == "Speed [km/h]" and ax.get_ylabel() == "Contact force [N]"
    finally:
        plt.close(fig)


def test_combined_plots_one_per_pantograph_with_svg_ids():
    rows, summaries = _cases()
    plots = combined_plots(rows, "operation.speed_kmh", summaries)
    assert [p["pantograph"] for p in plots] == [1]
    assert 'id="fmax-limit"' in plots[0]["svg"] and 'id="fm-limits"' in plots[0]["svg"]
    assert combined_plots(rows, None, summaries) == []  # no numeric varied field


def test_index_has_labelled_axes_the_combined_plot_and_the_advisories():
    rows, summaries = _cases()
    note = "short run-in: the leading pantograph runs 192 m before the analysis section"
    summaries["v-300"] = summaries["v-300"].model_copy(
        update={"run": summaries["v-300"].run.model_copy(update={"advisories": [note]})}
    )
    assert case_advisories(summaries) == [{"text": note, "cases": ["v-300"]}]
    for r in rows:
        r.update({"_report": f"{r['case']}/report.html", "error": "", "p1.mean_N": 1.0})
    columns = ["case", "operation.speed_kmh", "status", "verdict", "p1.mean_N"]
    html = render_index(
        "s", None, "base.yaml", rows, columns, ["operation.speed_kmh"], ["mean_N"], summaries
    )
    assert 'id="combined"' in html and "Contact force against Speed [km/h]" in html
    assert "Mean contact force F_m [N] against Speed [km/h]" in html
    block = html.split('id="advisories"', 1)[1].split("</ul>", 1)[0]
    assert note in block and "(cases: v-300)" in block
    assert html.count("<svg") == 2  # the combined plot and one metric


def test_a_field_zipped_with_x_makes_no_line_of_its_own():
    from ocl_sim.report.sweep_index import grouping_fields

    speed, force = "operation.speed_kmh", "operation.train[0].force.mean_contact_force_N"
    zipped = [{speed: 200, force: 105}, {speed: 250, force: 125}]
    assert grouping_fields(zipped, speed, [speed, force]) == []
    grid = [{speed: v, force: f} for v in (200, 250) for f in (105, 125)]
    assert grouping_fields(grid, speed, [speed, force]) == [force]


def test_a_field_zipped_with_a_line_field_makes_no_line_of_its_own():
    # the GWML study: the line and its track vary with the description, the speed by grid
    from ocl_sim.report.sweep_index import grouping_fields

    speed, name, line, track = "operation.speed_kmh", "description", "catenary", "track"
    rows = [
        {speed: v, name: n, line: {"tl": n}, track: {"t": t}}
        for v in (225, 247.5)
        for n, t in (("S2", 1), ("S4", 2), ("S5", 2))
    ]
    assert grouping_fields(rows, speed, [speed, name, line, track]) == [name]
    # a field that is not set by the earlier ones still makes lines of its own
    rows = [{**r, "k": k} for r in rows for k in (1, 2)]
    assert grouping_fields(rows, speed, [speed, name, line, track, "k"]) == [name, "k"]
