"""Speed of the dynamic solver (issue 4, item 7): one passage of a scenario's train.

    python benchmarks/bench_solver.py scenarios/annexA_id2.yaml --json
    python benchmarks/bench_solver.py scenarios/annexA_id1.yaml --length-factor 2

Prints one JSON line ``{"wall_s", "simulated_s", "n_dof", "n_steps", "solve_bound_s",
"overhead_ratio", "realtime_factor", "peak_rss_MB", ...}``:

* ``wall_s``: the whole :func:`ocl_sim.solve.dynamic.simulate` call (assembly, static start,
  factorisation, time loop, outputs) — one pass, without the mean-force correction of the
  pipeline;
* ``solve_bound_s``: ``n_steps`` × the median time of one back-substitution with the factorised
  effective matrix, measured in the same process right after the run;
* ``overhead_ratio``: time of the time-stepping loop / ``solve_bound_s``;
* ``realtime_factor``: simulated time / ``wall_s``;
* ``peak_rss_MB``: peak resident memory of the process.

``--length-factor k`` multiplies the number of spans of a uniform line by ``k`` (the analysis
section stays the middle spans); ``per_step_ms`` then shows the cost per step growing linearly
with the line length.

``--sections n`` keeps the first ``n`` tension lengths of a line of several (the 8-km GWML line,
``scenarios/realistic/gwml_8km.yaml``: 1, 2, 4, 7 sections for 1.3, 2.4, 4.6, 8.0 km) and ends
the analysis section at support 20 of the last one kept; with ``--postprocess`` the clause-9
post-processing runs after the passage (``post_s``), so that ``peak_rss_MB`` is that of a whole
run's computation (``ocl run`` writes its files on top).

    python benchmarks/bench_solver.py scenarios/realistic/gwml_8km.yaml --sections 2 --postprocess
"""

from __future__ import annotations

import argparse
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", type=Path)
    parser.add_argument("--json", action="store_true", help="print only the JSON line")
    parser.add_argument("--length-factor", type=int, default=1)
    parser.add_argument("--duration-s", type=float, default=None, help="shorter run")
    parser.add_argument("--sections", type=int, default=None, help="first n tension lengths")
    parser.add_argument("--postprocess", action="store_true", help="clause-9 outputs too")
    parser.add_argument(
        "--method",
        choices=("direct", "window"),
        default=None,
        help="solver.method (default: the scenario's)",
    )
    args = parser.parse_args(argv)

    from dataclasses import replace

    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.prepare import prepare, simulate_scenario

    sc = load_scenario(args.scenario).scenario
    if args.length_factor != 1:
        u = sc.catenary.uniform
        if u is None:
            parser.error("--length-factor needs a uniform line")
        cat = sc.catenary.model_copy(
            update={"uniform": u.model_copy(update={"n_spans": u.n_spans * args.length_factor})}
        )
        sc = sc.model_copy(update={"catenary": cat})
    if args.sections is not None:
        sc = _first_sections(sc, args.sections, parser)
    if args.method is not None:
        sc = sc.model_copy(update={"solver": sc.solver.model_copy(update={"method": args.method})})
    prep = prepare(sc)
    if args.duration_s is not None:
        prep.plan = replace(prep.plan, duration_s=args.duration_s)
    t0 = time.perf_counter()
    sim = simulate_scenario(prep, keep_system=True)
    wall = time.perf_counter() - t0
    factor = sim.factor
    rng = np.random.default_rng(0)
    b = rng.standard_normal(factor.n)
    times = []
    for _ in range(300):
        x = b.copy()
        t = time.perf_counter()
        factor.solve_inplace(x)
        times.append(time.perf_counter() - t)
    solve_s = float(np.median(times))
    post_s = None
    if args.postprocess:
        from ocl_sim.run.postprocess import postprocess

        t = time.perf_counter()
        postprocess(sim.series, sc, prep.equilibrium.model, prep.plan)
        post_s = round(time.perf_counter() - t, 3)
    bound = sim.n_steps * solve_s
    simulated = sim.n_steps * prep.settings.time_step_s
    out = {
        "scenario": sc.name,
        "wall_s": round(wall, 3),
        "simulated_s": round(simulated, 4),
        "n_dof": sim.n_dof,
        "n_steps": sim.n_steps,
        "solve_bound_s": round(bound, 3),
        "overhead_ratio": round(sim.loop_s / bound, 3),
        "realtime_factor": round(simulated / wall, 3),
        "peak_rss_MB": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, 1),
        "loop_s": round(sim.loop_s, 3),
        "per_step_ms": round(1e3 * sim.loop_s / sim.n_steps, 4),
        "solve_ms": round(1e3 * solve_s, 4),
        "bandwidth": factor.kd,
        "columns_computed": sim.columns_computed,
        "length_factor": args.length_factor,
        "sections": args.sections,
        "line_km": round(_line_length_m(sc) / 1e3, 3),
        "post_s": post_s,
        "method": prep.settings.method,
    }
    if not args.json:
        for k, v in out.items():
            print(f"{k:>18}: {v}", file=sys.stderr)
    print(json.dumps(out))
    return 0


def _line_length_m(sc) -> float:
    cat = sc.catenary
    if cat.uniform is not None:
        return cat.uniform.n_spans * cat.uniform.span_length_m
    ends = [(tl.supports[0].x_m, tl.supports[-1].x_m) for tl in cat.tension_lengths if tl.supports]
    return max(e for _, e in ends) - min(s for s, _ in ends)


def _first_sections(sc, n: int, parser: argparse.ArgumentParser):
    """The scenario with its first ``n`` tension lengths, the analysis ending at support 20 of
    the last one kept (from the expanded scenario: the layouts are written out)."""
    tls = sc.catenary.tension_lengths
    if not 1 <= n <= len(tls):
        parser.error(f"--sections must be 1 to {len(tls)} for this line")
    section = sc.analysis.section
    if getattr(section, "kind", None) != "supports":
        parser.error("--sections needs an analysis section given by supports")
    end = section.end.model_copy(update={"tension_length": tls[n - 1].name, "support": 20})
    analysis = sc.analysis.model_copy(update={"section": section.model_copy(update={"end": end})})
    cat = sc.catenary.model_copy(update={"tension_lengths": tls[:n]})
    return sc.model_copy(update={"catenary": cat, "analysis": analysis})


if __name__ == "__main__":
    raise SystemExit(main())
