"""Operation: speed and speed profile, the pantographs of the train, their spacing and forces
(clause 8)."""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, NonNegativeFloat, PositiveFloat, StrictModel


class MeanForceSpec(StrictModel):
    """Uplift chosen so that the mean contact force is the target (Table 3, B.39, B.45)."""

    kind: Literal["mean"]
    mean_contact_force_N: PositiveFloat


class AerodynamicForceSpec(StrictModel):
    """Static force plus an aerodynamic law: F = static_force_N + coefficient·v² (v in km/h)."""

    kind: Literal["aerodynamic"]
    static_force_N: PositiveFloat
    coefficient_N_h2_km2: FiniteFloat
    """Aerodynamic coefficient [N/(km/h)²]."""
    mean_force_correction: bool = True
    """True: the law gives the *mean contact force* and the uplift is corrected until the run's
    mean meets it (EN 50318 practice, :mod:`ocl_sim.run.mean_force`). False: the law gives the
    force on the pantograph — the preload at standstill plus the aerodynamic force, as source
    004 applies it — and the mean contact force is a result of the run."""


ForceSpec = Annotated[MeanForceSpec | AerodynamicForceSpec, Field(discriminator="kind")]


class ConstantSpeedSpec(StrictModel):
    """The train runs at ``speed_kmh`` from the first instant (EN 50318 clause 8)."""

    kind: Literal["constant"]


class RampSpeedSpec(StrictModel):
    """The train starts at standstill and reaches ``speed_kmh`` after ``distance_m``.

    The run-in of ``004_…`` section 4: the preload (static force) is set at standstill, then
    the train is accelerated to the test speed within an initial section. The law of the
    acceleration is :mod:`ocl_sim.model.kinematics` (docs/dynamic.md, "Speed profile").
    """

    kind: Literal["ramp"]
    distance_m: PositiveFloat
    """Distance over which the leading pantograph accelerates from standstill [m]."""


SpeedProfileSpec = Annotated[ConstantSpeedSpec | RampSpeedSpec, Field(discriminator="kind")]


class TrainPantographSpec(StrictModel):
    """One raised pantograph of the train."""

    pantograph: Annotated[str, Field(min_length=1)]
    """Name of the model in ``pantographs``."""
    distance_m: NonNegativeFloat = 0.0
    """Distance behind the leading pantograph [m]."""
    force: ForceSpec


class OperationSpec(StrictModel):
    """How the train runs."""

    speed_kmh: PositiveFloat
    speed_profile: SpeedProfileSpec | None = None
    """How the train reaches ``speed_kmh``; absent: ``{kind: constant}`` (left out of the
    resolved scenario, so that the input hashes of constant-speed scenarios stay as they were)."""
    train: Annotated[list[TrainPantographSpec], Field(min_length=1, max_length=8)]
    """The raised pantographs, leading first."""
    start_chainage_m: FiniteFloat | None = None
    """Chainage of the leading pantograph at the start; default: chosen by the solver so that
    the analysis section sees no start-up transient."""

    @model_validator(mode="after")
    def _leading_first(self) -> "OperationSpec":
        distances = [p.distance_m for p in self.train]
        if distances[0] != 0.0:
            raise ValueError("the first pantograph is the leading one: its distance_m must be 0")
        if any(b <= a for a, b in zip(distances, distances[1:], strict=False)):
            raise ValueError("distance_m must increase strictly along the train (leading first)")
        return self
