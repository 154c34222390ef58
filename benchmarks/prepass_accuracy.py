"""How well a coarse pre-pass predicts the mean-force correction (issue 19, item 3).

For a shipped scenario, first the full passages without a pre-pass (``simulate_to_mean_force``
with ``prepass=False``: the forces of the passage that met the 0.2 N tolerance), then one
passage at each given time step from the target forces; the forces it predicts
(``F + (target − mean)``) are set against those.
The table of docs/dynamic.md "Mean contact force" comes from::

    python benchmarks/prepass_accuracy.py annexA_id2 0.002 0.004 0.008

One JSON line per time step: the predicted and the full passages' forces and their
difference [N].
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.assess.quantities import target_mean_forces_N
    from ocl_sim.run.mean_force import simulate_to_mean_force
    from ocl_sim.run.postprocess import postprocess
    from ocl_sim.run.prepare import prepare, simulate_scenario

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="name of a shipped scenario (scenarios/NAME.yaml)")
    parser.add_argument("time_step_s", type=float, nargs="+")
    args = parser.parse_args()
    sc = load_scenario(ROOT / "scenarios" / f"{args.scenario}.yaml").scenario
    targets = target_mean_forces_N(sc)
    full = simulate_to_mean_force(prepare(sc), prepass=False)
    final = full.forces_N
    for dt in args.time_step_s:
        t0 = time.perf_counter()
        prep = prepare(sc, time_step_s=dt)
        sim = simulate_scenario(prep, targets)
        res = postprocess(sim.series, sc, prep.equilibrium.model, prep.plan)
        pred = [t + (t - r["mean_N"]) for t, r in zip(targets, res, strict=True)]
        print(
            json.dumps(
                {
                    "scenario": args.scenario,
                    "time_step_s": dt,
                    "wall_s": round(time.perf_counter() - t0, 1),
                    "predicted_N": [round(p, 3) for p in pred],
                    "full_passages_N": [round(f, 3) for f in final],
                    "full_passes": full.passes,
                    "difference_N": [round(p - f, 3) for p, f in zip(pred, final, strict=True)],
                }
            ),
            flush=True,
        )


if __name__ == "__main__":
    main()
