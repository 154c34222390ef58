"""Sensitivity study of the modelling choices (issue 5, item 3; docs/validation.md).

    python benchmarks/sensitivity.py run scenarios/annexA_id1.yaml --out /tmp/sens
    python benchmarks/sensitivity.py table /tmp/sens            # Markdown table of all runs

``run``: the scenario with the shipped defaults (uplift corrected for F_m as ``ocl run`` does,
:func:`ocl_sim.run.mean_force.simulate_to_mean_force`, at most 3 passes), then each variant of
:data:`VARIANTS` that applies to it — one solver setting changed, nothing else — started from
the baseline's corrected uplift; a variant gets one further corrected pass only if its mean
force then misses the target by more than :data:`REPASS_N`. Each run writes
``OUT/<scenario>__<variant>.json`` with every check of :func:`ocl_sim.assess.checks.assess`
(Tables A.6–A.8, or B.40/B.47 with Table 2).

``table``: for every quantity, the baseline value and each variant's change, and the number of
checks passed. ``cases``: per case the baseline (or ``--variant``) against its ranges.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

#: name → (solver settings changed — or ``dropper.<field>`` of the catenary —, applies to:
#: "all", "stitch" (lines with stitch wires) or "dropper_lengths" (that form finding) only)
VARIANTS: dict[str, tuple[dict, str]] = {
    "base": ({}, "all"),
    "arm_half": ({"steady_arm_inertia": "half"}, "all"),
    "arm_full": ({"steady_arm_inertia": "full"}, "all"),
    "dropper_consistent": ({"dropper_mass": "consistent"}, "all"),
    "no_clamp_inertia": ({"clamp_inertia": False}, "all"),
    "kc_50k": ({"contact_stiffness_N_m": 50_000.0}, "all"),
    "kc_100k": ({"contact_stiffness_N_m": 100_000.0}, "all"),
    "kc_200k": ({"contact_stiffness_N_m": 200_000.0}, "all"),
    "kc_500k": ({"contact_stiffness_N_m": 500_000.0}, "all"),
    "kc_2M": ({"contact_stiffness_N_m": 2_000_000.0}, "all"),
    "dt_half": ({"time_step_s": 0.0005}, "all"),
    "le_half": ({"element_length_m": 0.25}, "all"),
    "droppers_taut": ({"dropper_slack": False}, "all"),
    "beta_droppers": ({"rayleigh_on": "wires_and_droppers"}, "all"),
    "mw_full_tension": ({"stitch_tension_from_messenger": False}, "stitch"),
    "no_registration_k": ({"steady_arm_registration": False}, "all"),
    # catenary data, not a solver setting: what B.1's tabulated dropper lengths measure
    "lengths_axes": ({"dropper.length_reference": "axes"}, "dropper_lengths"),
}

#: A variant whose mean force misses the target by more than this gets a corrected pass [N].
REPASS_N = 0.5


def _run_one(scenario, forces, max_passes, repass_n):
    from ocl_sim.assess.checks import assess
    from ocl_sim.run.mean_force import simulate_to_mean_force
    from ocl_sim.run.prepare import prepare

    run = simulate_to_mean_force(
        prepare(scenario), forces, tolerance_N=repass_n, max_passes=max_passes
    )
    return assess(run.results, scenario), run.results, run.forces_N, run.passes


def _changed(sc, change: dict):
    """The scenario with solver settings (plain keys) or dropper data (``dropper.*``) changed."""
    solver = {k: v for k, v in change.items() if "." not in k}
    dropper = {k.split(".", 1)[1]: v for k, v in change.items() if k.startswith("dropper.")}
    update = {"solver": sc.solver.model_copy(update=solver)}
    if dropper:
        cat = sc.catenary
        update["catenary"] = cat.model_copy(
            update={"dropper": cat.dropper.model_copy(update=dropper)}
        )
    return sc.model_copy(update=update)


def cmd_run(args) -> int:
    from ocl_sim.assess.inputs import load_scenario

    sc = load_scenario(args.scenario).scenario
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    names = args.variants.split(",") if args.variants else list(VARIANTS)
    base_forces = None
    base_file = out / f"{sc.name}__base.json"
    if base_file.exists():
        base_forces = json.loads(base_file.read_text())["uplift_N"]
    for name in names:
        change, applies = VARIANTS[name]
        if applies == "dropper_lengths" and sc.catenary.form_finding != "dropper_lengths":
            continue
        if applies == "stitch" and sc.catenary.wires.stitch is None:
            continue
        target = out / f"{sc.name}__{name}.json"
        if target.exists() and not args.force:
            continue
        scen = _changed(sc, change)
        t0 = time.perf_counter()
        from ocl_sim.errors import ModelError, SolverError
        from ocl_sim.run.mean_force import MAX_MEAN_FORCE_PASSES, MEAN_FORCE_TOLERANCE_N

        try:
            if name == "base":
                checks, results, forces, npass = _run_one(
                    scen, None, MAX_MEAN_FORCE_PASSES, MEAN_FORCE_TOLERANCE_N
                )
                base_forces = forces
            else:
                checks, results, forces, npass = _run_one(scen, base_forces, 2, REPASS_N)
        except (ModelError, SolverError) as exc:
            target.write_text(json.dumps({"scenario": sc.name, "variant": name, "error": str(exc)}))
            print(f"{sc.name} {name}: cannot run: {exc}", flush=True)
            continue
        rec = {
            "scenario": sc.name,
            "variant": name,
            "change": change,
            "uplift_N": forces,
            "passes": npass,
            "wall_s": time.perf_counter() - t0,
            "checks": checks,
            "results": [
                {k: v for k, v in r.items() if isinstance(v, (int, float, str))} for r in results
            ],
        }
        target.write_text(json.dumps(rec, indent=1, default=float))
        n_ok = sum(c["passed"] for c in checks)
        print(f"{sc.name} {name}: {n_ok}/{len(checks)} checks, {rec['wall_s']:.0f} s", flush=True)
    return 0


def _fmt(v: float) -> str:
    return f"{v:.1f}"


def cmd_table(args) -> int:
    recs = [json.loads(p.read_text()) for p in sorted(Path(args.out).glob("*__*.json"))]
    by_case: dict[str, dict[str, dict]] = {}
    for r in recs:
        if "error" in r:
            print(f"{r['scenario']} {r['variant']}: cannot run: {r['error']}")
            continue
        by_case.setdefault(r["scenario"], {})[r["variant"]] = r
    variants = [v for v in VARIANTS if any(v in c for c in by_case.values())]
    if args.variants:
        keep = set(args.variants.split(","))
        variants = [v for v in variants if v in keep or v == "base"]
    lines = []
    for case, runs in by_case.items():
        if "base" not in runs:
            continue
        present = [v for v in variants if v in runs and v != "base"]
        lines.append(f"\n**{case}** (change from the baseline; ✗ outside the range)\n")
        lines.append("| quantity | P | range | base | " + " | ".join(present) + " |")
        lines.append("|---|---|---|---|" + "---|" * len(present))
        base = runs["base"]["checks"]
        for i, c in enumerate(base):
            row = [
                c["quantity"],
                str(c["pantograph"]),
                f"{c['lower']:.4g} – {c['upper']:.4g}",
                _fmt(c["value"]) + ("" if c["passed"] else " ✗"),
            ]
            for v in present:
                cv = runs[v]["checks"][i]
                d = cv["value"] - c["value"]
                nd = 2 if c["quantity"] == "contact_loss_pct" else 1
                row.append(f"{d:+.{nd}f}" + ("" if cv["passed"] else " ✗"))
            lines.append("| " + " | ".join(row) + " |")
        passed = [
            f"{sum(x['passed'] for x in runs[v]['checks'])}/{len(runs[v]['checks'])}"
            for v in ["base", *present]
        ]
        lines.append("| checks passed | | | " + " | ".join(passed) + " |")
    lines.append(
        "\nChecks passed over the cases each variant ran on (baseline on the same cases):\n"
    )
    lines.append("| variant | cases | passed | baseline |")
    lines.append("|---|---|---|---|")
    for v in variants:
        if v == "base":
            continue
        cases = [c for c, runs in by_case.items() if v in runs and "base" in runs]
        got = sum(sum(x["passed"] for x in by_case[c][v]["checks"]) for c in cases)
        ref = sum(sum(x["passed"] for x in by_case[c]["base"]["checks"]) for c in cases)
        n = sum(len(by_case[c]["base"]["checks"]) for c in cases)
        lines.append(f"| {v} | {', '.join(cases)} | {got}/{n} | {ref}/{n} |")
    print("\n".join(lines))
    return 0


def cmd_cases(args) -> int:
    """Per case: the baseline (shipped defaults) against its ranges / measured values."""
    for p in sorted(Path(args.out).glob(f"*__{args.variant}.json")):
        r = json.loads(p.read_text())
        if "error" in r:
            continue
        checks = r["checks"]
        pans = sorted({c["pantograph"] for c in checks})
        print(
            f"\n**{r['scenario']}** (uplift {', '.join(f'{f:.2f}' for f in r['uplift_N'])} N,"
            f" {r['passes']} pass(es))\n"
        )
        print("| quantity | " + " | ".join(f"P{k} simulated | P{k} accepted" for k in pans) + " |")
        print("|---|" + "---|---|" * len(pans))
        for q in dict.fromkeys(c["quantity"] for c in checks):
            row = [q]
            for k in pans:
                c = next((c for c in checks if c["quantity"] == q and c["pantograph"] == k), None)
                if c is None:
                    row += ["", ""]
                    continue
                row += [
                    f"{c['value']:.1f}" + ("" if c["passed"] else " ✗"),
                    f"{c['lower']:.4g} – {c['upper']:.4g}",
                ]
            print("| " + " | ".join(row) + " |")
        print(f"\n{sum(c['passed'] for c in checks)} of {len(checks)} checks pass.")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("scenario")
    r.add_argument("--out", required=True)
    r.add_argument("--variants", help="comma-separated subset of " + ",".join(VARIANTS))
    r.add_argument("--force", action="store_true", help="rerun runs already written")
    t = sub.add_parser("table")
    t.add_argument("out")
    t.add_argument("--variants", help="comma-separated columns to show (default: all)")
    c = sub.add_parser("cases")
    c.add_argument("out")
    c.add_argument("--variant", default="base")
    args = ap.parse_args(argv)
    return {"run": cmd_run, "table": cmd_table, "cases": cmd_cases}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
