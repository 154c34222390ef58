"""Benchmark of the static solve: compile, equilibrium, factorisation, elasticity over a span.

Usage::

    PYTHONPATH=. python benchmarks/static_bench.py                 # Annex A ids 1, 3, 5 + scaling
    PYTHONPATH=. python benchmarks/static_bench.py scenarios/annexB2.yaml --no-scaling

For each scenario: the time to compile the model, to solve the initial equilibrium, to factorise
the perturbation stiffness, and to compute the elasticity every 0.5 m over the checked span (the
middle span of a uniform line), with the model size. The scaling study runs the AC simple line
(Annex A id 1) with 10, 20, 40 and 80 spans: every stage should grow about linearly with the
line length. Each figure is the best of ``--repeat`` runs (wall clock, ``time.perf_counter``).
"""

from __future__ import annotations

import argparse
import math
import platform
import time
from pathlib import Path

import numpy as np

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model
from ocl_sim.solve.elasticity import PerturbationSolver
from ocl_sim.solve.equilibrium import solve_equilibrium

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SCENARIOS = ["annexA_id1", "annexA_id3", "annexA_id5"]
SCALING_SPANS = [10, 20, 40, 80]
FORCE_N = 200.0
STEP_M = 0.5


def _best(fn, repeat):
    best, out = math.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def _checked_span(model, scenario):
    target = scenario.validation.static
    if target is not None and target.spans:
        ref = target.spans[0]
        itl = model.tension_length_index(ref.tension_length)
        return model.tension_lengths[itl], ref.span - 1
    tl = model.tension_lengths[0]
    return tl, tl.span_length_m.size // 2


def bench(scenario, repeat: int) -> dict:
    """Time the stages of the static solve of one scenario."""
    t_compile, model = _best(lambda: compile_model(scenario), repeat)
    t_eq, eq = _best(lambda: solve_equilibrium(model), repeat)
    t_lu, solver = _best(lambda: PerturbationSolver(eq.model, eq.dropper_tension_N), repeat)
    tl, span = _checked_span(eq.model, scenario)
    x0, length = tl.span_start_m[span], tl.span_length_m[span]
    xs = x0 + np.linspace(0.0, length, math.ceil(length / STEP_M) + 1)

    def curve():
        s = PerturbationSolver(eq.model, eq.dropper_tension_N)  # fresh: no cached columns
        return [s.uplift([(w, x) for w in tl.contact_wires], force_N=FORCE_N) for x in xs]

    t_curve, ups = _best(curve, repeat)
    t_curve -= t_lu  # the curve's own solver factorises once more
    return {
        "name": scenario.name,
        "n_dof": model.n_dof,
        "n_droppers": model.droppers.count,
        "line_km": sum(t.span_length_m.sum() for t in model.tension_lengths) / 1e3,
        "compile_s": t_compile,
        "equilibrium_s": t_eq,
        "factorise_s": t_lu,
        "curve_s": max(t_curve, 0.0),
        "points": xs.size,
        "max_slack": max(u.slack.size for u in ups),
        "iterations": sum(u.iterations for u in ups),
    }


def _row(r: dict) -> str:
    total = r["compile_s"] + r["equilibrium_s"] + r["factorise_s"] + r["curve_s"]
    return (
        f"| {r['name']:<22} | {r['line_km']:6.2f} | {r['n_dof']:7d} | {r['n_droppers']:5d} | "
        f"{r['compile_s']:7.3f} | {r['equilibrium_s']:7.3f} | {r['factorise_s']:7.3f} | "
        f"{r['curve_s']:7.3f} ({r['points']} pts, ≤{r['max_slack']} slack) | {total:7.3f} |"
    )


HEADER = (
    "| scenario               | km     | DOFs    | drop. | compile | equilib | factor. | "
    "curve every 0.5 m [s]          | total   |\n"
    "|------------------------|--------|---------|-------|---------|---------|---------|"
    "--------------------------------|---------|"
)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("scenarios", nargs="*", help="scenario files (default: Annex A ids 1, 3, 5)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per figure (best is kept)")
    ap.add_argument("--no-scaling", action="store_true", help="skip the 10–80 span study")
    args = ap.parse_args()
    paths = [Path(p) for p in args.scenarios] or [
        ROOT / "scenarios" / f"{n}.yaml" for n in DEFAULT_SCENARIOS
    ]
    print(
        f"machine: {platform.processor() or platform.machine()}, {platform.python_version()}, "
        f"numpy {np.__version__}"
    )
    print(HEADER)
    for p in paths:
        print(_row(bench(load_scenario(p).scenario, args.repeat)), flush=True)
    if args.no_scaling:
        return
    base = load_scenario(ROOT / "scenarios" / "annexA_id1.yaml").scenario
    print("\nscaling with line length (AC simple, Annex A id 1):")
    print(HEADER)
    for n in SCALING_SPANS:
        uniform = base.catenary.uniform.model_copy(update={"n_spans": n})
        cat = base.catenary.model_copy(update={"uniform": uniform})
        sc = base.model_copy(update={"catenary": cat, "name": f"annexA_id1_{n}spans"})
        print(_row(bench(sc, args.repeat)), flush=True)


if __name__ == "__main__":
    main()
