"""The window method's accuracy for a scenario, and the reference's own sensitivity to its line.

    python benchmarks/window_study.py scenarios/annexA_id5.yaml --window '{}' \\
        --window '{"sponge_m": 400, "sponge_damping_per_s": 5}'
    python benchmarks/window_study.py scenarios/annexA_id5.yaml --extra-spans 10

One passage at the scenario's target forces (no mean-force correction), post-processed to the
clause-9 values (``ocl_sim.run.postprocess``), compared with one passage of the direct method:

* ``--window JSON`` (repeatable): the window method with those ``solver.window`` fields (the
  others at their defaults);
* ``--extra-spans N``: the direct method on the uniform line with N more spans, N/2 at each end,
  the train started N/2 spans later (``operation.start_chainage_m``), so that its run-in and the
  analysis section are the same and only the line's anchors are further away;
* ``--time-step-s DT``: the direct method at the time step DT.

Prints, per variant and pantograph, the values departing by more than 0.3 of issue 19's
tolerances (:mod:`ocl_sim.batch.method_accuracy`) as ``key:departure/tolerance``, and the
largest.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path


def _flat(d: dict, pre: str = "") -> dict[str, float]:
    out: dict[str, float] = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_flat(v, pre + k + "."))
        elif isinstance(v, int | float) and not isinstance(v, bool):
            out[pre + k] = float(v)
    return out


def _passage(sc, **overrides) -> tuple[list[dict[str, float]], float]:
    from ocl_sim.run.postprocess import postprocess
    from ocl_sim.run.prepare import prepare, simulate_scenario

    prep = prepare(sc, **overrides)
    t0 = time.perf_counter()
    sim = simulate_scenario(prep)
    wall = time.perf_counter() - t0
    res = postprocess(sim.series, sc, prep.equilibrium.model, prep.plan)
    return [_flat(p) for p in res], wall


def _longer(sc, extra: int):
    from ocl_sim.run.prepare import prepare

    u = sc.catenary.uniform
    if u is None:
        raise SystemExit("--extra-spans needs a uniform line")
    x0 = prepare(sc).plan.leading_x0_m
    cat = sc.catenary.model_copy(
        update={"uniform": u.model_copy(update={"n_spans": u.n_spans + extra})}
    )
    op = sc.operation.model_copy(update={"start_chainage_m": x0 + (extra // 2) * u.span_length_m})
    return sc.model_copy(update={"catenary": cat, "operation": op})


def _report(label: str, ref, cur, wall: float) -> float:
    from ocl_sim.batch.method_accuracy import CLASSES

    worst, parts = 0.0, []
    for p, (a, b) in enumerate(zip(ref, cur, strict=True)):
        cells = []
        for k in a:
            for keys, relative, tol in CLASSES.values():
                if k in keys and k in b:
                    d = abs(b[k] - a[k]) / (abs(a[k]) if relative else 1.0) / tol
                    worst = max(worst, d)
                    if d > 0.3:
                        cells.append(f"{k}:{d:.2f}")
        parts.append(f"P{p + 1}[{' '.join(cells)}]")
    print(f"{label:60s} wall {wall:6.1f} s  {' '.join(parts)}  worst {worst:.2f}", flush=True)
    return worst


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", type=Path)
    parser.add_argument("--window", action="append", default=[], help="solver.window fields")
    parser.add_argument("--extra-spans", type=int, default=None)
    parser.add_argument("--time-step-s", type=float, default=None)
    args = parser.parse_args(argv)
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.solve.settings import WindowSettings

    sc = load_scenario(args.scenario).scenario
    ref, wall = _passage(sc, method="direct")
    print(f"{'direct':60s} wall {wall:6.1f} s", flush=True)
    for spec in args.window:
        cur, wall = _passage(sc, method="window", window=WindowSettings(**json.loads(spec)))
        _report(f"window {spec}", ref, cur, wall)
    if args.extra_spans:
        cur, wall = _passage(_longer(sc, args.extra_spans), method="direct")
        _report(f"direct, {args.extra_spans} more spans", ref, cur, wall)
    if args.time_step_s:
        cur, wall = _passage(sc, method="direct", time_step_s=args.time_step_s)
        _report(f"direct, time step {args.time_step_s:g} s", ref, cur, wall)
    return 0


if __name__ == "__main__":
    sys.exit(main())
