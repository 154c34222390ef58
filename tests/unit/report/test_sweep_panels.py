"""The metric plots of a sweep's index.html in panels (``sweep.plot_x``, ``sweep.plot_panels``,
docs/sweeps.md): on a synthetic result of the rigid-rail study's shape (pantograph × speed ×
preload × span; no solver run), one panel per pantograph, lines per preload and span, labelled
axes and a legend that names the line values."""

import itertools

import pytest

import ocl_sim.report.sweep_index as sweep_index
from ocl_sim.report.plots import plt

PANT = "operation.train[0].pantograph"
SPEED = "operation.speed_kmh"
FORCE = "operation.train[0].force.static_force_N"
SPAN = "catenary.layout.span_length_m"
VARIED = [PANT, SPEED, FORCE, SPAN]


def _std_N(pantograph: str, speed: float, force: float, span: float) -> float:
    """A made-up σ that differs in every case (to find each point on its line)."""
    return 0.1 * speed + span + 0.03 * force + 3.0 * int(pantograph[1])


def _rows() -> list[dict]:
    rows = []
    for p, v, f, s in itertools.product(["P1", "P2", "P3"], [70, 100, 130], [70, 90], [8, 10]):
        case = f"{p}_{v}_{f}_{s}"
        rows.append(
            {
                "case": case,
                "status": "ok",
                "verdict": "none",
                **dict(zip(VARIED, (p, v, f, s), strict=True)),
                "p1.std_N": _std_N(p, v, f, s),
                "_report": f"{case}/report.html",
                "error": "",
            }
        )
    return rows


COLUMNS = ["case", *VARIED, "status", "verdict", "p1.std_N"]


@pytest.fixture
def figures(monkeypatch):
    """The figures metric_plots makes, kept open (their SVG is still made)."""
    kept = []

    def keep(fig):
        kept.append(fig)
        return "<svg></svg>"

    monkeypatch.setattr(sweep_index, "figure_svg", keep)
    yield kept
    for fig in kept:
        plt.close(fig)


def test_one_panel_per_pantograph_lines_per_preload_and_span(figures):
    plots = sweep_index.metric_plots(_rows(), COLUMNS, VARIED, ["std_N"], SPEED, [PANT])
    assert [p["panels"] for p in plots] == [["pantograph=P1", "pantograph=P2", "pantograph=P3"]]
    (fig,) = figures
    axes = [ax for ax in fig.axes if ax.get_visible()]
    assert [ax.get_title(loc="left") for ax in axes] == [f"pantograph=P{i}" for i in (1, 2, 3)]
    assert all(ax.get_xlabel() == "Speed [km/h]" for ax in axes)
    assert axes[0].get_ylabel() == "Standard deviation σ [N]"
    for i, ax in enumerate(axes, start=1):
        lines = {ln.get_label(): ln for ln in ax.get_lines()}
        assert len(lines) == 4  # 2 preloads × 2 spans, not 12 lines of every field
        ln = lines["static_force_N=90, span_length_m=10"]
        assert list(ln.get_xdata()) == [70, 100, 130]
        assert list(ln.get_ydata()) == [_std_N(f"P{i}", v, 90, 10) for v in (70, 100, 130)]
    # the first line field by colour, the second by marker: one legend entry per value
    (legend,) = fig.legends
    names = [t.get_text() for t in legend.get_texts()]
    assert names == [
        "static_force_N=70",
        "static_force_N=90",
        "span_length_m=8",
        "span_length_m=10",
    ]
    styles = {(ln.get_color(), ln.get_marker()) for ax in axes for ln in ax.get_lines()}
    assert len(styles) == 4


def test_without_options_one_panel_against_the_first_numeric_field(figures):
    (plot,) = sweep_index.metric_plots(_rows(), COLUMNS, VARIED, ["std_N"])
    assert plot["panels"] == [""] and plot["x"] == "Speed [km/h]"
    (fig,) = figures
    (ax,) = [ax for ax in fig.axes if ax.get_visible()]
    assert len(ax.get_lines()) == 12  # pantograph × preload × span
    names = [t.get_text() for t in fig.legends[0].get_texts()]
    assert names[:3] == ["pantograph=P1", "pantograph=P2", "pantograph=P3"]
    assert len(names) == 3 + 4  # the colours, then the 2 × 2 markers of preload and span


def test_plot_x_chooses_the_axis():
    plots = sweep_index.metric_plots(_rows(), COLUMNS, VARIED, ["std_N"], SPAN, [PANT])
    assert plots[0]["x"] == "Span length [m]"


def test_the_index_has_the_panels_axis_labels_and_legend():
    rows = _rows()
    html = sweep_index.render_index(
        "s", None, "b.yaml", rows, COLUMNS, VARIED, ["std_N"], {}, x_field=SPEED, panels=[PANT]
    )
    assert html.count("<svg") == 1  # no summaries: no combined plot
    svg = html.split("<svg", 1)[1].split("</svg>", 1)[0]
    # matplotlib writes each text of the figure as a comment beside its glyphs
    for text in ("pantograph=P1", "pantograph=P3", "Speed [km/h]", "Standard deviation σ [N]"):
        assert f"<!-- {text} -->" in svg, text
    for text in ("static_force_N=70", "static_force_N=90", "span_length_m=8", "span_length_m=10"):
        assert f"<!-- {text} -->" in svg, text
    assert "Standard deviation σ [N] against Speed [km/h]" in html
