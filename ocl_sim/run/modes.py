"""``ocl modes SCENARIO``: the natural frequencies of the line the dynamic solver runs on.

The line of :func:`~ocl_sim.run.prepare.prepare` (the equilibrium's model: dropper masses, the
steady arms' stiffness at rest) without pantographs, every dropper taut
(:func:`ocl_sim.solve.modes.line_modes`), as a table or as JSON.
"""

from __future__ import annotations

import json

from ocl_sim.errors import SolverError
from ocl_sim.run.prepare import prepare
from ocl_sim.solve.modes import LineModes, line_modes
from ocl_sim.spec.scenario import Scenario

__all__ = ["modes_json", "modes_text", "scenario_modes"]


def scenario_modes(scenario: Scenario, n_modes: int) -> LineModes:
    """The ``n_modes`` lowest modes of the scenario's line.

    Raises
    ------
    SolverError
        If the eigenvalue solver fails (e.g. a line not held everywhere).
    """
    model = prepare(scenario).equilibrium.model
    try:
        return line_modes(model, n_modes)
    except (RuntimeError, ArithmeticError) as exc:
        raise SolverError(f"modal analysis of {scenario.name}: {exc}") from exc


def modes_text(name: str, modes: LineModes) -> str:
    """A table: mode, frequency, energy share per wire role, chainage of the CW peak."""
    roles = sorted(modes.energy_share)
    head = f"{'mode':>4}  {'f [Hz]':>8}  " + "  ".join(f"{r + ' [%]':>13}" for r in roles)
    head += "  largest contact-wire displacement"
    lines = [f"{name}: {modes.frequency_Hz.size} lowest modes (every dropper taut)", head]
    for i, f in enumerate(modes.frequency_Hz):
        shares = "  ".join(f"{100 * modes.energy_share[r][i]:13.1f}" for r in roles)
        lines.append(f"{i + 1:4d}  {f:8.3f}  {shares}  x = {modes.peak_x_m[i]:.1f} m")
    return "\n".join(lines) + "\n"


def modes_json(name: str, modes: LineModes) -> str:
    """The same as JSON: ``{"scenario", "modes": [{"mode", "frequency_Hz", "energy_share",
    "contact_wire_peak_x_m"}]}``."""
    rows = [
        {
            "mode": i + 1,
            "frequency_Hz": float(f),
            "energy_share": {r: float(v[i]) for r, v in modes.energy_share.items()},
            "contact_wire_peak_x_m": float(modes.peak_x_m[i]),
        }
        for i, f in enumerate(modes.frequency_Hz)
    ]
    return json.dumps({"scenario": name, "modes": rows}, indent=1) + "\n"
