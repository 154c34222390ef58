"""Pantograph models: lumped mass–spring–damper chains (Figure A.4, Tables A.5, B.39, B.45) or
transfer functions (6.2.4, :mod:`ocl_sim.spec.transfer_function`).

The chain is listed from the head (the mass that touches the contact wire) downwards. Each stage
has a mass and the spring and damper that connect it to the next stage below, the last stage
to the roof. With the numbering of Figure A.4 (m1 nearest the roof, k1/c1 to the roof, m3 the head),
the stages of Table A.5 are listed as m3, m2, m1.
"""

from typing import Annotated

from pydantic import Field, model_validator

from ocl_sim.spec.base import NonNegativeFloat, PositiveFloat, StrictModel
from ocl_sim.spec.transfer_function import TransferFunctionSpec


class BumpStopSpec(StrictModel):
    """A one-sided stop limiting the stroke of a stage relative to the stage below."""

    gap_m: PositiveFloat
    """Free travel before contact [m]."""
    stiffness_N_m: PositiveFloat
    """Stiffness once in contact [N/m]."""
    direction: Annotated[str, Field(pattern="^(up|down)$")] = "down"
    """Which relative motion the stop limits."""


class StageSpec(StrictModel):
    """One lumped mass of the chain and its connection to the stage below (or the roof)."""

    label: str | None = None
    """Symbol in the source table, e.g. "m3"."""
    mass_kg: PositiveFloat
    stiffness_N_m: NonNegativeFloat
    damping_Ns_m: NonNegativeFloat
    friction_N: NonNegativeFloat | None = None
    """Saturation force of a friction element beside the damper [N] (``004_…`` Table 2)."""
    bump_stop: BumpStopSpec | None = None


class PantographSpec(StrictModel):
    """A pantograph model: a lumped chain (``stages``) or a transfer function (6.2.4)."""

    name: str
    description: str | None = None
    stages: Annotated[list[StageSpec], Field(min_length=1, max_length=20)] | None = None
    """Head first, then downwards; the last stage connects to the roof."""
    transfer_function: TransferFunctionSpec | None = None
    """The receptance at the contact point by its poles and zeros (6.2.4), instead of stages."""
    source: str | None = None

    @property
    def is_transfer_function(self) -> bool:
        """Whether the model is a transfer function (6.2.4) rather than a lumped chain."""
        return self.transfer_function is not None

    @model_validator(mode="after")
    def _grounded(self) -> "PantographSpec":
        if (self.stages is None) == (self.transfer_function is None):
            raise ValueError(
                "give exactly one of stages (a lumped chain, 6.2.2) and transfer_function (6.2.4)"
            )
        if self.stages is None:
            return self
        last = self.stages[-1]
        if last.stiffness_N_m == 0 and last.damping_Ns_m == 0 and last.friction_N is None:
            raise ValueError(
                "the last stage must connect to the roof (a stiffness, damping or friction)"
            )
        return self
