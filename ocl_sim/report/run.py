"""The HTML validation report of a run: ``report.html`` in every run folder (issue 6).

One self-contained file rendered with Jinja2 from ``templates/report.html``: inline CSS, plots
as inline SVG (matplotlib, :mod:`ocl_sim.report.plots`), no external resources and no JavaScript,
printable on A4. What it contains and why is described in ``docs/report.md``.

:func:`render_run_report` is called by :func:`ocl_sim.run.pipeline.run_scenario` inside the atomic
write of the run folder; everything it needs is what the run already computed (the summary,
the time histories, the compiled model); the static check of clause 7.3 (elasticity curve) is
computed here.
"""

from __future__ import annotations

import datetime as dt
import functools
import importlib.metadata
import platform
import subprocess
import sys
from typing import Any

import numpy as np

from ocl_sim import __version__
from ocl_sim.paths import checkout_root
from ocl_sim.report.templating import environment

__all__ = [
    "LIBRARIES",
    "TOOL_NAME",
    "environment",
    "force_spectrum",
    "machine_identity",
    "render_run_report",
    "report_context",
    "static_for_report",
    "tool_identity",
]

TOOL_NAME = "ocl-sim"
#: Libraries whose versions identify the tool (certificate and report header).
LIBRARIES = ("numpy", "scipy", "matplotlib", "h5py", "pydantic", "PyYAML", "Jinja2", "typer")
#: Largest number of points of one curve in a plot (longer series are min/max decimated).
MAX_PLOT_POINTS = 3000
#: Force of the elasticity curve where the scenario names no static reference table [N]
#: (the force of Tables A.2–A.4).
DEFAULT_ELASTICITY_FORCE_N = 200.0

#: Rows of the statistics table: summary key, label, format.
STATISTICS_ROWS = (
    ("mean_N", "mean contact force F<sub>m</sub> [N]", "%.1f"),
    ("std_N", "standard deviation σ [N]", "%.2f"),
    ("std_0_5_N", "σ 0–5 Hz (FFT) [N]", "%.2f"),
    ("std_5_20_N", "σ 5–20 Hz (FFT) [N]", "%.2f"),
    ("std_0_20_N", "σ 0–20 Hz (FFT) [N]", "%.2f"),
    ("max_N", "actual maximum F<sub>max</sub> [N]", "%.1f"),
    ("min_N", "actual minimum F<sub>min</sub> [N]", "%.1f"),
    ("stat_max_N", "statistical maximum F<sub>m</sub> + 3σ [N]", "%.1f"),
    ("stat_min_N", "statistical minimum F<sub>m</sub> − 3σ [N]", "%.1f"),
    ("skewness", "skewness [–]", "%.3f"),
    ("excess_kurtosis", "excess kurtosis [–]", "%.3f"),
    ("contact_loss_pct", "contact loss, 0–20 Hz force [%]", "%.2f"),
    ("contact_loss_unfiltered_pct", "contact loss, unfiltered force (informative) [%]", "%.2f"),
    ("contact_point_range_mm", "range of the contact point, longest span [mm]", "%.1f"),
    ("max_uplift_support_mm", "maximum uplift at a support [mm]", "%.1f"),
)

#: Readable names of the quantities of the checks.
QUANTITY_LABELS = {
    "mean_force_N": "mean contact force F<sub>m</sub> [N]",
    "sigma_N": "standard deviation σ [N]",
    "sigma_0_5Hz_N": "σ 0–5 Hz [N]",
    "sigma_5_20Hz_N": "σ 5–20 Hz [N]",
    "sigma_0_20Hz_N": "σ 0–20 Hz [N]",
    "max_force_N": "actual maximum F<sub>max</sub> [N]",
    "min_force_N": "actual minimum F<sub>min</sub> [N]",
    "contact_point_range_mm": "range of the contact point [mm]",
    "max_uplift_support_mm": "maximum uplift at a support [mm]",
    "max_uplift_mm": "maximum uplift at a support [mm]",
    "contact_loss_pct": "contact loss [%]",
    "contact_wire_position": "contact wire position (pre-sag) [mm]",
    "elasticity": "elasticity [mm/N]",
    "dropper_length": "dropper length [m]",
}


# -- identity of the tool and the machine ------------------------------------------------------
@functools.cache
def _git_commit() -> str | None:
    root = checkout_root()
    if not (root / ".git").exists():
        return None
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return f"{out} (with uncommitted changes)" if dirty else out


def tool_identity() -> dict[str, Any]:
    """Name, version, git commit (when run from a checkout), Python and library versions."""
    libs = {}
    for name in LIBRARIES:
        try:
            libs[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            libs[name] = "not installed"
    return {
        "name": TOOL_NAME,
        "version": __version__,
        "git_commit": _git_commit(),
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "libraries": libs,
    }


def machine_identity() -> dict[str, Any]:
    """The machine the tool ran on (host name, operating system, processor, CPU count)."""
    import os

    return {
        "hostname": platform.node(),
        "platform": platform.platform(),
        "machine": platform.machine(),
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "python_executable": sys.executable,
    }


def now_utc() -> str:
    """The current date and time, UTC, as printed in reports."""
    return dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


# -- templates ---------------------------------------------------------------------------------
# -- data for the plots ------------------------------------------------------------------------
def _decimate(x: np.ndarray, *ys: np.ndarray, n_max: int = MAX_PLOT_POINTS):
    """Min/max decimation of curves sharing ``x`` to about ``n_max`` points (peaks kept)."""
    n = x.size
    if n <= n_max:
        return (x, *ys)
    buckets = n_max // 2
    edges = np.linspace(0, n, buckets + 1).astype(int)
    idx = []
    ref = ys[0]
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        if b <= a:
            continue
        seg = ref[a:b]
        i, j = a + int(np.argmin(seg)), a + int(np.argmax(seg))
        idx.extend(sorted({i, j}))
    ii = np.asarray(idx, dtype=int)
    return (x[ii], *(y[ii] for y in ys))


def force_spectrum(force_N: np.ndarray, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum of a force record, mean removed.

    Returns
    -------
    f_Hz, amplitude_N
        ``amplitude_N[k] = 2 |X_k| / n`` (the amplitude of a sine at ``f_Hz[k]``).
    """
    x = np.asarray(force_N, dtype=float)
    x = x - x.mean()
    n = x.size
    spec = np.fft.rfft(x)
    amp = 2.0 * np.abs(spec) / n
    amp[0] = 0.0
    return np.fft.rfftfreq(n, dt_s), amp


def _section_mask(x: np.ndarray, section: tuple[float, float]) -> np.ndarray:
    return (x >= section[0] - 1e-9) & (x <= section[1] + 1e-9)


def _plots(summary: dict, series, scenario, static: dict | None) -> dict[str, str]:
    from ocl_sim.post.filters import butterworth_lowpass
    from ocl_sim.report import plots

    flt = scenario.analysis.filter
    dt_s = series.dt_s
    section = tuple(summary["analysis_section_m"])
    supports_x = np.unique(np.round(np.asarray(series.support_x_m, dtype=float), 3))

    def lowpass(x: np.ndarray) -> np.ndarray:
        return butterworth_lowpass(x, dt_s, flt.order, flt.cutoff_Hz, zero_phase=flt.zero_phase)

    labels = [
        f"pantograph {p['index']} ({p.get('name', '')})".replace(" ()", "")
        for p in summary["pantographs"]
    ]
    force_traces, height_traces, spectra = [], [], []
    for i in range(series.n_pantographs):
        x = np.asarray(series.contact_x_m[i], dtype=float)
        F = np.asarray(series.contact_force_N[i], dtype=float)
        Ff = lowpass(F)
        xs, raw = _decimate(x, F)
        xf, filt = _decimate(x, Ff)
        force_traces.append(
            {"label": labels[i], "x_m": xs, "raw_N": raw, "filtered_x_m": xf, "filtered_N": filt}
        )
        h = 1e3 * lowpass(np.asarray(series.contact_point_height_m[i], dtype=float))
        xh, hh = _decimate(x, h)
        height_traces.append({"label": labels[i], "x_m": xh, "height_mm": hh})
        sel = _section_mask(x, section)
        f_Hz, amp = force_spectrum(F[sel], dt_s) if sel.sum() > 16 else (np.zeros(0),) * 2
        keep = f_Hz <= 25.0
        p = summary["pantographs"][i]
        spectra.append(
            {
                "label": labels[i],
                "f_Hz": f_Hz[keep],
                "amplitude_N": amp[keep],
                "std_0_5_N": p["std_0_5_N"] if p["std_0_5_N"] is not None else float("nan"),
                "std_5_20_N": p["std_5_20_N"] if p["std_5_20_N"] is not None else float("nan"),
            }
        )
    histograms = []
    for label, p in zip(labels, summary["pantographs"], strict=True):
        hist = p.get("histogram") or {"edges_N": [], "counts": []}
        histograms.append(
            {
                "label": label,
                "edges_N": hist["edges_N"],
                "counts": hist["counts"],
                "mean_N": _nan(p["mean_N"]),
                "std_N": _nan(p["std_N"]),
                "skewness": _nan(p["skewness"]),
                "excess_kurtosis": _nan(p["excess_kurtosis"]),
            }
        )
    uplifts = [
        {
            "label": label,
            "points": [
                (u["x_m"], u["uplift_mm"])
                for u in p["uplift_at_supports"]
                if u["uplift_mm"] is not None and np.isfinite(u["uplift_mm"])
            ],
        }
        for label, p in zip(labels, summary["pantographs"], strict=True)
    ]
    out = {
        "contact_force": plots.contact_force_svg(
            force_traces, supports_x, section, float(flt.cutoff_Hz)
        ),
        "histogram": plots.force_histogram_svg(histograms),
        "spectrum": plots.force_spectrum_svg(spectra),
        "uplift": plots.support_uplift_svg(uplifts, section),
        "contact_point_height": plots.contact_point_height_svg(height_traces, supports_x, section),
    }
    if static is not None and static.get("elasticity_curve"):
        references = [
            (c["x_m"], c["reference"])
            for c in static.get("checks", [])
            if c["quantity"] == "elasticity"
        ]
        out["elasticity"] = plots.elasticity_svg(
            static["elasticity_curve"], static["points"], references or None
        )
    return out


def _nan(v: Any) -> float:
    return float("nan") if v is None else float(v)


# -- the static check shown in the report ------------------------------------------------------
def static_for_report(scenario, equilibrium=None) -> tuple[dict | None, str]:
    """The static check (7.3) shown in the report, and a sentence saying what it is.

    With ``validation.static`` set: :func:`ocl_sim.assess.static_check.run_static_check` (the checks
    against the reference table). Otherwise the elasticity of the middle span of the first
    tension length at :data:`DEFAULT_ELASTICITY_FORCE_N` (no checks). ``None`` where neither
    can be computed (the reason is in the sentence).
    """
    from ocl_sim.errors import OclError

    target = scenario.validation.static
    if target is not None:
        from ocl_sim.assess.static_check import run_static_check

        try:
            result = run_static_check(scenario)
        except OclError as exc:
            return None, f"The static check against Table {target.table} failed to run: {exc}"
        result["table"] = target.table
        return result, (
            f"Static check of clause 7.3 against Table {target.table} with the tolerances of "
            "Table 1."
        )
    try:
        from ocl_sim.model.compile import compile_model
        from ocl_sim.solve.equilibrium import solve_equilibrium
        from ocl_sim.solve.static import span_statics

        if equilibrium is None:
            equilibrium = solve_equilibrium(compile_model(scenario))
        model = equilibrium.model
        tl = model.tension_lengths[0]
        span = int(tl.span_length_m.size // 2)
        res = span_statics(
            model,
            tl.name,
            [span],
            force_N=DEFAULT_ELASTICITY_FORCE_N,
            equilibrium=equilibrium,
        )
    except (OclError, ValueError, RuntimeError, np.linalg.LinAlgError) as exc:
        return None, f"The elasticity could not be computed: {exc}"
    result = {
        "scenario": scenario.name,
        "force_N": DEFAULT_ELASTICITY_FORCE_N,
        "span": {
            "tension_length": tl.name,
            "index": span + 1,
            "start_m": res.start_m,
            "length_m": res.length_m,
        },
        "points": [
            {
                "kind": p.kind,
                "index": p.index,
                "cw": p.cw,
                "x_m": p.x_m,
                "presag_mm": p.presag_mm,
                "elasticity_mm_N": p.elasticity_mm_N,
                "dropper_length_m": p.dropper_length_m,
            }
            for p in res.points
        ],
        "elasticity_curve": [[float(x), float(e)] for x, e in res.curve],
        "checks": [],
        "verdict": "none",
        "table": None,
    }
    return result, (
        "The scenario names no static reference table: elasticity of span "
        f"{span + 1} of tension length {tl.name} at {DEFAULT_ELASTICITY_FORCE_N:g} N, "
        "without checks."
    )


# -- the report --------------------------------------------------------------------------------
def _model_section(scenario, model, summary: dict) -> dict[str, Any]:
    from ocl_sim.model.summary import model_summary

    ms = model_summary(model, scenario)
    wires = scenario.catenary.wires
    n_cw = wires.contact.count
    wire_rows = [
        {
            "role": "contact wire" + (f" (×{n_cw})" if n_cw > 1 else ""),
            "tension_N": wires.contact.tension_N,
            "mass_kg_m": wires.contact.mass_per_length_kg_m,
            "wave_m_s": ms.waves.contact_wave_speed_m_s,
        },
        {
            "role": "messenger wire",
            "tension_N": wires.messenger.tension_N,
            "mass_kg_m": wires.messenger.mass_per_length_kg_m,
            "wave_m_s": ms.waves.messenger_wave_speed_m_s,
        },
    ]
    if wires.stitch is not None:
        wire_rows.append(
            {
                "role": "stitch wire",
                "tension_N": wires.stitch.tension_N,
                "mass_kg_m": wires.stitch.mass_per_length_kg_m,
                "wave_m_s": ms.waves.stitch_wave_speed_m_s,
            }
        )
    tls = []
    for tl in model.tension_lengths:
        lengths = np.asarray(tl.span_length_m, dtype=float)
        distinct = sorted({round(float(v), 3) for v in lengths})
        tls.append(
            {
                "name": tl.name,
                "spans": int(lengths.size),
                "length_m": float(lengths.sum()),
                "start_m": float(tl.span_start_m[0]) if lengths.size else float("nan"),
                "span_lengths": ", ".join(f"{v:g}" for v in distinct),
            }
        )
    forces = summary.get("run", {}).get("uplift_force_N", [])
    train = []
    for i, tp in enumerate(scenario.operation.train):
        spec = scenario.pantographs[tp.pantograph]
        f = tp.force
        target = (
            f"mean {f.mean_contact_force_N:g} N"
            if f.kind == "mean"
            else f"{f.static_force_N:g} N + {f.coefficient_N_h2_km2:g}·v²"
        )
        train.append(
            {
                "index": i + 1,
                "key": tp.pantograph,
                "name": spec.name,
                "stages": len(spec.stages),
                "distance_m": tp.distance_m,
                "force": target,
                "uplift_N": forces[i] if i < len(forces) else None,
            }
        )
    return {
        "catenary_name": scenario.catenary.name,
        "counts": ms,
        "wires": wire_rows,
        "tension_lengths": tls,
        "train": train,
        "waves": ms.waves,
        "speed_kmh": scenario.operation.speed_kmh,
        "warning": ms.lines()[3] if len(ms.lines()) > 3 else None,
    }


def report_context(
    summary: dict,
    series,
    scenario,
    model,
    static: dict | None = None,
    static_note: str = "",
    date: str | None = None,
) -> dict[str, Any]:
    """Everything ``templates/report.html`` shows (plain data and inline SVG strings)."""
    from ocl_sim.run.pipeline import check_counts, shown_decimals, verdict, with_strict

    # with_strict: a summary.json written before "shown"/"passed_strict" existed still renders
    checks = [with_strict(c) for c in summary["checks"]]
    passed = sum(1 for c in checks if c["passed"])
    check_rows = []
    for c in checks:
        check_rows.append(
            {
                **c,
                "label": QUANTITY_LABELS.get(c["quantity"], c["quantity"]),
                "limits": _limits(c),
                "shown_format": f"%.{shown_decimals(c)}f",
                "rounded_only": bool(c["passed"] and not c["passed_strict"]),
            }
        )
    static_rows = []
    if static is not None:
        for c in static.get("checks", []):
            static_rows.append({**c, "label": QUANTITY_LABELS.get(c["quantity"], c["quantity"])})
    tables = sorted({c["clause"] for c in checks})
    target = scenario.validation.dynamic
    return {
        "summary": summary,
        "scenario": scenario,
        "description": scenario.description or "",
        "tool": tool_identity(),
        "date": date or now_utc(),
        "model": _model_section(scenario, model, summary),
        "solver": scenario.solver,
        "filter": summary["filter"],
        "bands": scenario.analysis.bands,
        "section_kind": scenario.analysis.section.kind,
        "plots": _plots(summary, series, scenario, static),
        "statistics_rows": STATISTICS_ROWS,
        "checks": check_rows,
        "checks_passed": passed,
        "checks_passed_strict": check_counts(checks)["checks_passed_strict"],
        "verdict_strict": summary.get("verdict_strict", verdict(checks, strict=True)),
        "rounded_only": [c for c in check_rows if c["rounded_only"]],
        "check_clauses": tables,
        "target": target,
        "static": static,
        "static_note": static_note,
        "static_rows": static_rows,
        "static_passed": sum(1 for c in static_rows if c["passed"]),
        "verdict": summary["verdict"],
        "failed": [c for c in check_rows if not c["passed"]],
    }


def _limits(c: dict) -> str:
    lo, hi = c.get("lower"), c.get("upper")
    if c.get("quantity") == "contact_loss_pct" and lo is not None and lo == hi:
        return f"≤ {hi:g}"
    if lo is None and hi is not None:
        return f"≤ {hi:g}"
    if hi is None and lo is not None:
        return f"≥ {lo:g}"
    if lo == hi:
        return f"{lo:g}"
    return f"{lo:g} to {hi:g}"


def render_run_report(
    loaded,
    prep,
    summary: dict,
    series,
    date: str | None = None,
    rerendered: bool = False,
) -> str:
    """Render ``report.html`` of a run.

    Parameters
    ----------
    loaded
        The :class:`~ocl_sim.spec.files.LoadedScenario` that was run.
    prep
        The run's :class:`~ocl_sim.run.pipeline.Prepared` (compiled model and equilibrium).
    summary
        The run's ``summary.json`` content.
    series
        The run's :class:`~ocl_sim.results.files.TimeSeries`.
    date
        Date printed in the header (default: now, UTC).
    rerendered
        The report is rendered again from a run folder (``ocl report``), not by the run: the
        header says so beside the version that computed the results.
    """
    scenario = loaded.scenario
    static, note = static_for_report(scenario, prep.equilibrium)
    ctx = report_context(
        summary,
        series,
        scenario,
        prep.equilibrium.model,
        static=static,
        static_note=note,
        date=date,
    )
    ctx["rerendered"] = rerendered
    return environment().get_template("report.html").render(**ctx)
