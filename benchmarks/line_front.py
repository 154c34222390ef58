"""How far ahead of the leading pantograph the line moves, at several relative tolerances
(issue 19: what part of each back-substitution a solver could skip exactly).

One passage of a shipped scenario from the target forces; every 1000 steps, for each tolerance
``tol``, the chainage of the furthest solver DOF whose displacement exceeds ``tol`` times the
largest, minus the leading pantograph's chainage. The solver numbers its DOFs by chainage, so
beyond that front the right-hand side of the step is below ``tol``::

    python benchmarks/line_front.py annexA_id2

Prints one JSON line per sample: step, leading pantograph's chainage, the front's distance
ahead of it for each tolerance [m].
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TOLERANCES = (1e-6, 1e-12, 1e-17)


def main() -> None:
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.assess.quantities import target_mean_forces_N
    from ocl_sim.run.plan import pantograph_inputs
    from ocl_sim.run.prepare import prepare
    from ocl_sim.solve.dynamic import simulate
    from ocl_sim.solve.line_system import chainage_of_dofs

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="name of a shipped scenario (scenarios/NAME.yaml)")
    parser.add_argument("--every", type=int, default=1000, help="steps between samples")
    args = parser.parse_args()
    sc = load_scenario(ROOT / "scenarios" / f"{args.scenario}.yaml").scenario
    prep = prepare(sc)
    eq, plan, dt = prep.equilibrium, prep.plan, prep.settings.time_step_s
    x = chainage_of_dofs(eq.model)
    x_dof = np.sort(x[eq.model.free_dofs], kind="stable")  # the solver's numbering
    lead0 = max(plan.x0_m)

    def monitor(i, u, *_):
        if i % args.every:
            return
        a = np.abs(u[: x_dof.size])
        lead = lead0 + plan.speed_m_s * i * dt
        ahead = []
        for tol in TOLERANCES:
            big = np.flatnonzero(a > tol * a.max())
            ahead.append(round(float(x_dof[big[-1]]) - lead, 1) if big.size else None)
        print(json.dumps({"step": i, "lead_m": round(lead, 1), "ahead_m": ahead}), flush=True)

    forces = pantograph_inputs(sc, plan, target_mean_forces_N(sc))
    simulate(
        eq.model,
        eq.dropper_reference_tension_N,
        eq.w_m,
        forces,
        plan.speed_m_s,
        plan.duration_s,
        prep.settings,
        monitor=monitor,
    )
    print(json.dumps({"line_m": [float(x_dof[0]), float(x_dof[-1])], "tolerances": TOLERANCES}))


if __name__ == "__main__":
    main()
