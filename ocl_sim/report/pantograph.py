"""The pantograph page (``pantograph.html``): a model's apparent mass against a rig measurement
(IEC 63453 / EN 50318:2018, 6.3: eqs. (3)–(5), the 2 kg limit of NOTE 2, Q of both bands) for
``ocl pantograph check``, or the model's apparent mass and natural frequencies alone for
``ocl pantograph show``. Plain data in (the content of ``pantograph.json``), HTML out.
"""

from __future__ import annotations

import datetime as dt

import numpy as np

from ocl_sim.report.plots import colour, figure_svg, plt
from ocl_sim.report.templating import environment

__all__ = ["apparent_mass_svg", "check_text", "render_pantograph_html"]


def apparent_mass_svg(
    curves: list[dict], limit_kg: float | None = None, bands_Hz: list[tuple[float, float]] = ()
) -> str:
    """Apparent-mass magnitudes on log–log axes (6.3, Q compares the shapes of these curves).

    Parameters
    ----------
    curves
        One dict per curve: ``label``, ``frequency_Hz``, ``mass_kg`` (magnitudes) and
        ``markers`` (True: points joined by a line; False: a line only).
    limit_kg
        The NOTE 2 limit: measured points below it are excluded from Q (a dashed line).
    bands_Hz
        Frequency bands of Q to mark by their edges (dotted lines).
    """
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    for i, c in enumerate(curves):
        f = np.asarray(c["frequency_Hz"], dtype=float)
        m = np.asarray(c["mass_kg"], dtype=float)
        ax.loglog(
            f,
            m,
            "o-" if c.get("markers", True) else "-",
            color=colour(i),
            lw=1.2,
            ms=3.5,
            label=c["label"],
        )
    if limit_kg is not None:
        ax.axhline(limit_kg, color="#c00000", lw=0.9, ls="--", label=f"{limit_kg:g} kg (NOTE 2)")
    edges = sorted({e for band in bands_Hz for e in band})
    for e in edges:
        ax.axvline(e, color="#606060", lw=0.7, ls=":")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("apparent mass |F/a| [kg]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return figure_svg(fig)


def render_pantograph_html(result: dict) -> str:
    """Render ``pantograph.html`` from the content of ``pantograph.json``.

    ``result["mode"]`` is ``"check"`` (measured curve, Q per band, verdict) or ``"show"`` (the
    model's curve and natural frequencies); the keys are those written by
    :mod:`ocl_sim.run.pantograph` (docs/pantograph.md).
    """
    check = result["mode"] == "check"
    curves = [
        {
            "label": "model" + ("" if check else f" ({result['pantograph']['name']})"),
            "frequency_Hz": [p["frequency_Hz"] for p in result["points"]],
            "mass_kg": [p["model_kg"] for p in result["points"]],
            "markers": check,
        }
    ]
    limit = None
    bands: list[tuple[float, float]] = []
    if check:
        curves.append(
            {
                "label": "measured (rig)",
                "frequency_Hz": [p["frequency_Hz"] for p in result["points"]],
                "mass_kg": [p["measured_kg"] for p in result["points"]],
                "markers": True,
            }
        )
        limit = result["excluded_below_kg"]
        bands = [(b["low_Hz"], b["high_Hz"]) for b in result["bands"]]
    plot = apparent_mass_svg(curves, limit, bands)
    return (
        environment()
        .get_template("pantograph.html")
        .render(
            result=result,
            check=check,
            plot=plot,
            date=dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        )
    )


def check_text(result: dict) -> str:
    """The result of ``ocl pantograph check`` for the terminal (``pantograph.json``'s content)."""
    op = result["operating_point"]
    force = (
        f"mean force {op['mean_force_N']:g} N, amplitude {op['amplitude_N']:g} N (6.3 NOTE 1)"
        if op["mean_force_N"] is not None
        else "no mean force given"
    )
    f = [p["frequency_Hz"] for p in result["points"]]
    lines = [
        f"{result['pantograph']['name']} against {result['measured']['file']} "
        f"({len(f)} frequencies, {f[0]:g}-{f[-1]:g} Hz)",
        f"operating point: {force}; {op['method']}",
    ]
    for b in result["bands"]:
        word = "pass" if b["passed"] else "FAIL"
        lines.append(
            f"Q {b['low_Hz']:g}-{b['high_Hz']:g} Hz = {b['q_pct']:.2f} %  "
            f"(> {result['criterion_pct']:g} %: {word})"
        )
    lines += [f"note: {n}" for n in result["notes"]]
    lines.append(f"verdict: {result['verdict'].upper()}")
    return "\n".join(lines)
