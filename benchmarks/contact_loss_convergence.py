"""Convergence of the unfiltered contact loss with the time step and the contact stiffness.

Issue 12, item 3b (docs/validation.md, 2.2a)::

    python benchmarks/contact_loss_convergence.py run scenarios/annexA_id1.yaml --out /tmp/closs
    python benchmarks/contact_loss_convergence.py run scenarios/annexA_id2.yaml --out /tmp/closs
    python benchmarks/contact_loss_convergence.py run scenarios/annexB1.yaml --out /tmp/closs \\
        --variants base,dt_half,kc_4M
    python benchmarks/contact_loss_convergence.py run scenarios/annexA_id2.yaml --out /tmp/closs \\
        --variants dt_eighth,kc_4M_dt_eighth,kc_2M_dt_quarter,kc_16M_dt_eighth
    python benchmarks/contact_loss_convergence.py table /tmp/closs     # Markdown table
    python benchmarks/contact_loss_convergence.py table /tmp/closs --compact

``run``: the scenario with the shipped defaults, the uplift corrected for the mean force as
``ocl run`` does (:func:`~ocl_sim.run.mean_force.simulate_to_mean_force`,
:data:`~ocl_sim.run.mean_force.MEAN_FORCE_TOLERANCE_N`, at most
:data:`~ocl_sim.run.mean_force.MAX_MEAN_FORCE_PASSES` passes), then each variant of
:data:`DEFAULT_VARIANTS` (or those of ``--variants``, any of :data:`VARIANTS`) with the *same*
corrected uplift forces — one pass, no correction, so that only the time step or the contact
stiffness changes. Each run writes ``OUT/<scenario>__<variant>.json``; an existing base file's
uplift is reused, an existing run is skipped unless ``--force``.

Per pantograph, over the analysis section: the contact loss of the unfiltered force
(``contact_loss_unfiltered_pct``), the separations of the unfiltered force (a separation is a
run of consecutive samples with raw contact force ``≤ 0``; its duration is the number of
samples times ``Δt``, the rectangle rule of
:func:`ocl_sim.post.statistics.contact_loss_percent`), the contact loss, minimum and σ of the
0–20 Hz force (``contact_loss_pct``, ``min_N``, ``std_N``) and the wall time of the pass.

``table``: one row per case, pantograph and variant (``--compact``: per case and variant, the
pantographs side by side), with the share of the unfiltered loss in separations of at least
:data:`SPLIT_SEPARATION_S`.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: name → solver settings changed (nothing else).
VARIANTS: dict[str, dict[str, float]] = {
    "base": {},
    "dt_half": {"time_step_s": 0.0005},
    "dt_quarter": {"time_step_s": 0.00025},
    "kc_2M": {"contact_stiffness_N_m": 2.0e6},
    "kc_4M": {"contact_stiffness_N_m": 4.0e6},
    "kc_4M_dt_quarter": {"contact_stiffness_N_m": 4.0e6, "time_step_s": 0.00025},
    # further refinements, run only when named in --variants
    "kc_2M_dt_quarter": {"contact_stiffness_N_m": 2.0e6, "time_step_s": 0.00025},
    "dt_eighth": {"time_step_s": 0.000125},
    "kc_4M_dt_eighth": {"contact_stiffness_N_m": 4.0e6, "time_step_s": 0.000125},
    "kc_16M_dt_eighth": {"contact_stiffness_N_m": 16.0e6, "time_step_s": 0.000125},
}

#: The variants ``run`` does without ``--variants`` (issue 12, item 3b).
DEFAULT_VARIANTS = ("base", "dt_half", "dt_quarter", "kc_2M", "kc_4M", "kc_4M_dt_quarter")

#: Separations at least this long are counted apart [s]: one period of the 20 Hz cut-off.
LONG_SEPARATION_S = 0.05
#: The table splits the unfiltered loss at this separation length [s]: it parts the two
#: populations seen on the Annex A lines and B.1 (lift-offs of 7–17 ms; impact bounces of ≤ 5 ms).
SPLIT_SEPARATION_S = 0.005


def separations(
    force_N: NDArray[np.float64], dt_s: float, threshold_N: float = 0.0
) -> list[tuple[int, int]]:
    """Runs of consecutive samples with ``F ≤ threshold``.

    Parameters
    ----------
    force_N
        Uniformly sampled, unfiltered contact force [N].
    dt_s
        Sampling interval [s] (only checked; the runs are in samples).
    threshold_N
        Force at or below which contact counts as lost [N].

    Returns
    -------
    list of (int, int)
        ``(first sample, number of samples)`` of each separation, in time order.
    """
    if not dt_s > 0.0:
        raise ValueError(f"time step must be positive, got {dt_s!r} s")
    lost = np.concatenate(([False], np.asarray(force_N) <= threshold_N, [False]))
    edges = np.flatnonzero(np.diff(lost.astype(np.int8)))
    starts, ends = edges[0::2], edges[1::2]
    return [(int(a), int(b - a)) for a, b in zip(starts, ends, strict=True)]


def _head_mass_kg(scenario: Any, index: int) -> float:
    spec = scenario.pantographs[scenario.operation.train[index].pantograph]
    return float(spec.stages[0].mass_kg)


def _changed(scenario: Any, change: dict[str, float]) -> Any:
    return scenario.model_copy(update={"solver": scenario.solver.model_copy(update=change)})


def _pantograph_record(
    scenario: Any, prep: Any, sim: Any, result: dict[str, Any], p: int
) -> dict[str, Any]:
    series = sim.series
    dt = series.dt_s
    a, b = prep.plan.section_m
    x = series.contact_x_m[p]
    sel = (x >= a - 1e-9) & (x <= b + 1e-9)
    raw = np.asarray(series.contact_force_N[p][sel], dtype=float)
    t = np.asarray(series.time_s)[sel]
    runs = separations(raw, dt)
    dur_ms = np.array([n * dt * 1e3 for _, n in runs])
    kc = prep.settings.contact_stiffness_N_m
    m_head = _head_mass_kg(scenario, p)
    return {
        "index": p + 1,
        "mean_N": result["mean_N"],
        "std_N": result["std_N"],
        "min_N": result["min_N"],
        "max_N": result["max_N"],
        "contact_loss_pct": result["contact_loss_pct"],
        "contact_loss_unfiltered_pct": result["contact_loss_unfiltered_pct"],
        "raw_max_N": float(raw.max()),
        "n_samples": int(raw.size),
        "n_separations": len(runs),
        "separation_mean_ms": float(dur_ms.mean()) if runs else 0.0,
        "separation_max_ms": float(dur_ms.max()) if runs else 0.0,
        "separation_total_ms": float(dur_ms.sum()),
        "n_single_step_separations": sum(1 for _, n in runs if n == 1),
        "n_long_separations": int(np.count_nonzero(dur_ms >= 1e3 * LONG_SEPARATION_S)),
        "head_mass_kg": m_head,
        "penalty_time_ms": 1e3 * math.sqrt(m_head / kc),
        "separations": [
            {"t_s": float(t[i]), "x_m": float(x[sel][i]), "ms": float(n * dt * 1e3)}
            for i, n in runs
        ],
    }


def cmd_run(args: argparse.Namespace) -> int:
    """Run the base case and the variants of one scenario (``run`` command)."""
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.errors import ModelError, SolverError
    from ocl_sim.run.mean_force import simulate_to_mean_force
    from ocl_sim.run.prepare import prepare

    sc = load_scenario(args.scenario).scenario
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    names = args.variants.split(",") if args.variants else list(DEFAULT_VARIANTS)
    unknown = [n for n in names if n not in VARIANTS]
    if unknown:
        raise SystemExit(f"unknown variant(s) {unknown}; choose from {list(VARIANTS)}")
    if "base" in names:
        names = ["base", *[n for n in names if n != "base"]]
    base_file = out / f"{sc.name}__base.json"
    base_forces = json.loads(base_file.read_text())["uplift_N"] if base_file.exists() else None
    for name in names:
        target = out / f"{sc.name}__{name}.json"
        if target.exists() and not args.force:
            continue
        if name != "base" and base_forces is None:
            raise SystemExit(f"{sc.name}: run the base case first (no {base_file})")
        change = VARIANTS[name]
        scen = _changed(sc, change)
        try:
            prep = prepare(scen)
            # the base case as ocl run; a variant: one pass with the base's corrected uplift
            run = (
                simulate_to_mean_force(prep)
                if name == "base"
                else simulate_to_mean_force(prep, base_forces, max_passes=1)
            )
        except (ModelError, SolverError) as exc:
            target.write_text(json.dumps({"scenario": sc.name, "variant": name, "error": str(exc)}))
            print(f"{sc.name} {name}: cannot run: {exc}", flush=True)
            continue
        results, sim, forces, walls = run.results, run.simulation, run.forces_N, run.wall_s
        if name == "base":
            base_forces = forces
        rec = {
            "scenario": sc.name,
            "variant": name,
            "change": change,
            "time_step_s": prep.settings.time_step_s,
            "contact_stiffness_N_m": prep.settings.contact_stiffness_N_m,
            "uplift_N": forces,
            "uplift_corrected": name == "base",
            "passes": len(walls),
            "wall_s": walls[-1],
            "wall_total_s": sum(walls),
            "n_steps": sim.n_steps,
            "active_set_iterations": sim.active_set_iterations,
            "pantographs": [
                _pantograph_record(scen, prep, sim, r, p) for p, r in enumerate(results)
            ],
        }
        target.write_text(json.dumps(rec, indent=1, default=float))
        loss = ", ".join(
            f"P{q['index']} {q['contact_loss_unfiltered_pct']:.2f} % ({q['n_separations']})"
            for q in rec["pantographs"]
        )
        print(f"{sc.name} {name}: raw loss {loss}; {rec['wall_s']:.0f} s/pass", flush=True)
    return 0


def _long_loss_pct(r: dict[str, Any], q: dict[str, Any]) -> float:
    """Share of the analysis section's time in separations ``≥ SPLIT_SEPARATION_S`` [%]."""
    long_ms = sum(s["ms"] for s in q["separations"] if s["ms"] >= 1e3 * SPLIT_SEPARATION_S - 1e-9)
    return 100.0 * long_ms / (1e3 * q["n_samples"] * r["time_step_s"])


def _pair(values: list[str]) -> str:
    return " / ".join(values)


def cmd_table(args: argparse.Namespace) -> int:
    """Print the Markdown table of every run in ``OUT`` (``table`` command)."""
    recs = [json.loads(p.read_text()) for p in sorted(Path(args.out).glob("*__*.json"))]
    order = {v: i for i, v in enumerate(VARIANTS)}
    recs.sort(key=lambda r: (r["scenario"], order.get(r["variant"], len(order))))
    split = f"{1e3 * SPLIT_SEPARATION_S:g} ms"
    print(
        "Variants run once with the base case's corrected uplift (no further correction);"
        " separations and losses over the analysis section; wall time of one pass.\n"
    )
    if args.compact:
        print(
            "| case | variant | Δt [ms] | k_c [MN/m] | loss raw [%] (separations; mean / longest"
            f" [ms]), P1 · P2 | of it in separations ≥ {split} [%] | loss 0–20 Hz [%] "
            "| F_min 0–20 Hz [N] | σ [N] | wall [s] |"
        )
        print("|---|---|---|---|---|---|---|---|---|---|")
    else:
        print(
            "| case | P | variant | Δt [ms] | k_c [MN/m] | √(m_h/k_c) [ms] | F_m [N] "
            "| loss raw [%] | separations | mean [ms] | longest [ms] "
            f"| of it in separations ≥ {split} [%] | loss 0–20 Hz [%] "
            "| F_min 0–20 Hz [N] | σ [N] | wall [s] |"
        )
        print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in recs:
        if "error" in r:
            print(f"| {r['scenario']} | {r['variant']} | cannot run: {r['error']} |")
            continue
        head = [f"{1e3 * r['time_step_s']:g}", f"{r['contact_stiffness_N_m'] / 1e6:g}"]
        pans = r["pantographs"]
        if args.compact:
            loss = [
                f"{q['contact_loss_unfiltered_pct']:.2f} ({q['n_separations']};"
                f" {q['separation_mean_ms']:.1f} / {q['separation_max_ms']:.2f})"
                for q in pans
            ]
            row = [
                r["scenario"],
                r["variant"],
                *head,
                " · ".join(loss),
                _pair([f"{_long_loss_pct(r, q):.2f}" for q in pans]),
                _pair([f"{q['contact_loss_pct']:.2f}" for q in pans]),
                _pair([f"{q['min_N']:.1f}" for q in pans]),
                _pair([f"{q['std_N']:.2f}" for q in pans]),
                f"{r['wall_s']:.0f}",
            ]
            print("| " + " | ".join(row) + " |")
            continue
        for q in pans:
            row = [
                r["scenario"],
                str(q["index"]),
                r["variant"],
                *head,
                f"{q['penalty_time_ms']:.2f}",
                f"{q['mean_N']:.1f}",
                f"{q['contact_loss_unfiltered_pct']:.2f}",
                str(q["n_separations"]),
                f"{q['separation_mean_ms']:.2f}",
                f"{q['separation_max_ms']:.2f}",
                f"{_long_loss_pct(r, q):.2f}",
                f"{q['contact_loss_pct']:.2f}",
                f"{q['min_N']:.1f}",
                f"{q['std_N']:.2f}",
                f"{r['wall_s']:.0f}",
            ]
            print("| " + " | ".join(row) + " |")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Command line: ``run`` or ``table``."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("scenario")
    r.add_argument("--out", required=True)
    r.add_argument("--variants", help="comma-separated subset of " + ",".join(VARIANTS))
    r.add_argument("--force", action="store_true", help="rerun runs already written")
    t = sub.add_parser("table")
    t.add_argument("out")
    t.add_argument("--compact", action="store_true", help="one row per case and variant")
    args = ap.parse_args(argv)
    return {"run": cmd_run, "table": cmd_table}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
