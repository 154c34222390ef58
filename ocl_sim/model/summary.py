"""The summary that ``ocl compile`` prints: model size and the wires' wave characteristics."""

from dataclasses import dataclass

from ocl_sim.model.characteristics import (
    RECOMMENDED_SPEED_FRACTION,
    WaveCharacteristics,
    scenario_wave_characteristics,
)
from ocl_sim.model.model import Model
from ocl_sim.spec.scenario import Scenario


@dataclass(frozen=True)
class ModelSummary:
    """Counts of the compiled model and the wave characteristics at the scenario speed."""

    nodes: int
    dofs: int
    elements: int
    droppers: int
    supports: int
    tension_lengths: int
    wires: dict[str, int]
    """Number of wires per role."""
    waves: WaveCharacteristics | None
    """None for a rigid rail (no tension, no string wave speed)."""

    def lines(self) -> list[str]:
        """Human-readable lines for the terminal."""
        w = self.waves
        roles = ", ".join(f"{n} {role}" for role, n in self.wires.items())
        first = (
            f"nodes {self.nodes}, DOFs {self.dofs}, elements {self.elements}, "
            f"droppers {self.droppers}, supports {self.supports}, "
            f"tension lengths {self.tension_lengths} ({roles} wires)"
        )
        if w is None:
            return [
                f"nodes {self.nodes}, DOFs {self.dofs}, elements {self.elements}, "
                f"supports {self.supports}, rigid-rail sections {self.tension_lengths}"
            ]
        out = [
            first,
            f"wave speed: contact wire {w.contact_wave_speed_m_s:.1f} m/s, messenger wire "
            f"{w.messenger_wave_speed_m_s:.1f} m/s"
            + (
                f", stitch wire {w.stitch_wave_speed_m_s:.1f} m/s"
                if w.stitch_wave_speed_m_s
                else ""
            ),
            f"at {w.speed_kmh:g} km/h: v/c = {w.speed_ratio:.3f}, Doppler factor α = "
            f"{w.doppler:.3f}, reflection coefficient r = {w.reflection:.3f}, amplification "
            f"γ = r/α = {w.amplification:.3f}",
        ]
        if w.above_recommended:
            out.append(
                f"WARNING: speed above {RECOMMENDED_SPEED_FRACTION:g}·c of the contact wire "
                f"(v/c = {w.speed_ratio:.3f}): contact quality deteriorates"
            )
        return out


def model_summary(model: Model, scenario: Scenario) -> ModelSummary:
    """Summarise a compiled model (``ocl compile``)."""
    roles: dict[str, int] = {}
    for wire in model.wires:
        roles[wire.role] = roles.get(wire.role, 0) + 1
    return ModelSummary(
        nodes=sum(w.n_nodes for w in model.wires),
        dofs=model.n_dof,
        elements=sum(w.n_nodes - 1 for w in model.wires),
        droppers=model.droppers.count,
        supports=int(model.supports.x_m.size),
        tension_lengths=len(model.tension_lengths),
        wires=roles,
        waves=scenario_wave_characteristics(scenario) if scenario.catenary is not None else None,
    )
