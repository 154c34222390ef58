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
    }
    if not args.json:
        for k, v in out.items():
            print(f"{k:>18}: {v}", file=sys.stderr)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
