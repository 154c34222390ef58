"""``ocl run --check-convergence``: the run again at half the time step and at half the element
length, and the change of every clause-9 value (docs/results.md).

The reruns start from the base run's uplift forces (after its mean-force correction, so the
pantographs are loaded as in the base run; Table 3 compares at the same mean force) and make
one pass each, without a correction of their own: the only thing that differs is the
discretisation, and a change of the mean force is one of its effects, reported like the others.
They run in memory; nothing of the base run's folder is touched except ``convergence.json``,
which is written atomically beside ``summary.json``. The verdict and the exit status stay those
of the base run.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ocl_sim.errors import OclError
from ocl_sim.report.text import TEXT_FIGURES
from ocl_sim.results.atomic import write_text_atomic
from ocl_sim.results.pantograph_results import PantographResult
from ocl_sim.results.summary import json_text
from ocl_sim.run.postprocess import postprocess
from ocl_sim.run.prepare import prepare, simulate_scenario
from ocl_sim.run.progress import Progress
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "CONVERGENCE_KEYS",
    "CONVERGENCE_VARIANTS",
    "changes",
    "check_convergence",
    "convergence_table_text",
    "halved",
    "write_convergence",
]

#: The clause-9 values compared (``PantographResult`` field, label): 9.2 (mean, σ, σ in the
#: bands, extremes), 9.3 (contact-point range, uplift at the support), 9.4 (contact loss).
CONVERGENCE_KEYS: tuple[tuple[str, str], ...] = tuple(
    (key, dict(TEXT_FIGURES)[key])
    for key in (
        "mean_N",
        "std_N",
        "std_0_5_N",
        "std_5_20_N",
        "std_0_20_N",
        "max_N",
        "min_N",
        "contact_point_range_mm",
        "max_uplift_support_mm",
        "contact_loss_pct",
    )
)

#: name → (short label, solver setting halved).
CONVERGENCE_VARIANTS: dict[str, tuple[str, str]] = {
    "time_step_half": ("dt/2", "time_step_s"),
    "element_length_half": ("dl/2", "element_length_m"),
}


def halved(scenario: Scenario, setting: str) -> Scenario:
    """The scenario with ``solver.<setting>`` halved, nothing else changed."""
    value = getattr(scenario.solver, setting) / 2.0
    return scenario.model_copy(
        update={"solver": scenario.solver.model_copy(update={setting: value})}
    )


def _number(x: float | None) -> float:
    return math.nan if x is None else float(x)


def changes(base: list[PantographResult], other: list[PantographResult]) -> list[dict[str, Any]]:
    """Change of every :data:`CONVERGENCE_KEYS` value of every pantograph, ``other − base``.

    Returns
    -------
    list of dict
        ``{"pantograph", "quantity", "base", "value", "change", "relative_change"}``;
        ``relative_change`` is ``change/|base|`` (NaN where ``base`` is 0, e.g. no contact
        loss, or not finite: ``None`` in the results).
    """
    out = []
    for b, o in zip(base, other, strict=True):
        for key, _ in CONVERGENCE_KEYS:
            vb, vo = _number(getattr(b, key)), _number(getattr(o, key))
            d = vo - vb
            rel = d / abs(vb) if math.isfinite(vb) and vb != 0.0 else math.nan
            out.append(
                {
                    "pantograph": b.index,
                    "quantity": key,
                    "base": vb,
                    "value": vo,
                    "change": d,
                    "relative_change": rel,
                }
            )
    return out


def check_convergence(
    scenario: Scenario,
    base_results: list[PantographResult],
    forces_N: list[float],
    progress: bool = False,
) -> dict[str, Any]:
    """Rerun ``scenario`` at Δt/2 and at Δl/2 with the uplift ``forces_N`` and compare.

    Parameters
    ----------
    scenario
        The scenario of the base run.
    base_results
        The base run's clause-9 results (``Summary.pantographs``).
    forces_N
        The base run's uplift forces (``Summary.run.uplift_force_N``).
    progress
        Show a progress bar on stderr.

    Returns
    -------
    dict
        The ``convergence.json`` contract (docs/results.md): ``{"scenario", "base": {
        "time_step_s", "element_length_m"}, "uplift_force_N", "passes": 1, "variants":
        [{"name", "label", "time_step_s", "element_length_m", "advisories", "changes"}]}``; a
        variant that cannot run has ``"error"`` instead of ``"changes"``.
    """
    variants = []
    for name, (label, setting) in CONVERGENCE_VARIANTS.items():
        sc = halved(scenario, setting)
        entry: dict[str, Any] = {
            "name": name,
            "label": label,
            "time_step_s": float(sc.solver.time_step_s),
            "element_length_m": float(sc.solver.element_length_m),
        }
        bar = Progress(f"{scenario.name} {label}", progress)
        try:
            prep = prepare(sc)
            sim = simulate_scenario(prep, list(forces_N), progress=bar)
            results = postprocess(sim.series, sc, prep.equilibrium.model, prep.plan)
        except OclError as exc:
            entry["error"] = str(exc)
        else:
            entry["advisories"] = list(prep.plan.advisories)
            reran = [PantographResult.model_validate(r) for r in results]
            entry["changes"] = changes(base_results, reran)
        finally:
            bar.close()
        variants.append(entry)
    return {
        "scenario": scenario.name,
        "base": {
            "time_step_s": float(scenario.solver.time_step_s),
            "element_length_m": float(scenario.solver.element_length_m),
        },
        "uplift_force_N": [float(f) for f in forces_N],
        "passes": 1,
        "variants": variants,
    }


def write_convergence(convergence: dict[str, Any], folder: Path) -> Path:
    """Write ``folder/convergence.json`` atomically (NaN as ``null``)."""
    path = Path(folder) / "convergence.json"
    text = json_text(convergence)
    write_text_atomic(path, text + "\n")
    return path


def _cell(x: float, fmt: str) -> str:
    return "-" if not math.isfinite(x) else format(x, fmt)


def convergence_table_text(convergence: dict[str, Any]) -> str:
    """The terminal table: per pantograph and quantity the base value and, for each rerun, its
    value, the change and the relative change."""
    base = convergence["base"]
    ok = [v for v in convergence["variants"] if "changes" in v]
    lines = [
        f"convergence of {convergence['scenario']} (dt {base['time_step_s']:g} s, "
        f"dl {base['element_length_m']:g} m; reruns at the base run's uplift, one pass each):"
    ]
    for v in convergence["variants"]:
        if "error" in v:
            lines.append(f"  {v['label']}: cannot run: {v['error']}")
    if ok:
        head = f"  {'quantity':<26}{'pant':>4}{'base':>10}"
        for v in ok:
            setting = (
                f"{v['time_step_s']:g} s"
                if v["name"] == "time_step_half"
                else f"{v['element_length_m']:g} m"
            )
            head += f"{v['label'] + ' (' + setting + ')':>19}{'change':>10}{'%':>8}"
        lines.append(head)
        labels = dict(CONVERGENCE_KEYS)
        rows = [(c["pantograph"], c["quantity"], c["base"]) for c in ok[0]["changes"]]
        by_variant = [{(c["pantograph"], c["quantity"]): c for c in v["changes"]} for v in ok]
        for p, q, b in rows:
            line = f"  {labels[q]:<26}{p:>4}{_cell(b, '.2f'):>10}"
            for table in by_variant:
                c = table[(p, q)]
                line += (
                    f"{_cell(c['value'], '.2f'):>19}{_cell(c['change'], '+.2f'):>10}"
                    f"{_cell(100 * c['relative_change'], '+.1f'):>8}"
                )
            lines.append(line)
    return "\n".join(lines) + "\n"
