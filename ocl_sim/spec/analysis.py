"""Analysis: the analysis section (clauses 8, 10.2, 11.3), filters and bands (9.2, 11.4)."""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, NonNegativeFloat, PositiveFloat, StrictModel


class ChainageSection(StrictModel):
    """An explicit stretch of chainage."""

    kind: Literal["chainage"]
    start_m: FiniteFloat
    end_m: FiniteFloat

    @model_validator(mode="after")
    def _ordered(self) -> "ChainageSection":
        if self.end_m <= self.start_m:
            raise ValueError("end_m must be greater than start_m")
        return self


class MiddleSpansSection(StrictModel):
    """The middle N spans of a uniform line, boundary supports included (clause 11.3)."""

    kind: Literal["middle_spans"]
    n_spans: Annotated[int, Field(ge=1)]


class SupportRef(StrictModel):
    """A support named by its tension length and its 1-based number there (Tables B.8–B.10)."""

    tension_length: str
    support: Annotated[int, Field(ge=1)]


class SupportsSection(StrictModel):
    """From one support to another (e.g. B.1.1.2: support 6 of TL2 to support 6 of TL3)."""

    kind: Literal["supports"]
    start: SupportRef
    end: SupportRef


SectionSpec = Annotated[
    ChainageSection | MiddleSpansSection | SupportsSection, Field(discriminator="kind")
]


class FilterSpec(StrictModel):
    """Low-pass filter applied to the time histories before time-domain statistics (9.1, A.4)."""

    kind: Literal["butterworth"] = "butterworth"
    order: Annotated[int, Field(ge=1, le=16)] = 6
    cutoff_Hz: PositiveFloat = 20.0
    """Cut-off: the −3 dB frequency of the response as applied [Hz] (for ``zero_phase`` the
    prototype is designed higher so that the forwards-backwards product is −3 dB here)."""
    zero_phase: bool = True
    """Apply forwards and backwards (no phase shift)."""


class BandSpec(StrictModel):
    """A frequency band for the band standard deviations (9.2, 11.4)."""

    low_Hz: NonNegativeFloat
    high_Hz: PositiveFloat

    @model_validator(mode="after")
    def _ordered(self) -> "BandSpec":
        if self.high_Hz <= self.low_Hz:
            raise ValueError("high_Hz must be greater than low_Hz")
        return self


class ProbeSpec(StrictModel):
    """A point of the contact wire whose displacement is recorded (9.3)."""

    name: str
    x_m: FiniteFloat
    tension_length: str | None = None


class AnalysisSpec(StrictModel):
    """What is analysed and how."""

    section: SectionSpec
    filter: FilterSpec = FilterSpec()
    bands: Annotated[list[BandSpec], Field(min_length=1)] = [
        BandSpec(low_Hz=0.0, high_Hz=5.0),
        BandSpec(low_Hz=5.0, high_Hz=20.0),
        BandSpec(low_Hz=0.0, high_Hz=20.0),
    ]
    """Bands of clause 9.2 by default (0–5, 5–20 and 0–20 Hz)."""
    dropper_histories: bool = True
    """Record the force of every dropper of the section at every step (``timeseries.h5``
    ``droppers/force_N``: the loads of a fatigue check). ``false``: none are kept — on a long
    section they are most of a run's memory, which then grows with the square of the line's
    length (docs/realistic_lines.md "Overlaps and long lines")."""
    history_window_m: PositiveFloat | None = 500.0
    """How long the histories of each support, steady arm and dropper are kept: while a
    pantograph is within this distance of it (from the leading pantograph's arrival at
    ``x − D`` to the last one's departure past ``x + D``), plus the settling of the low-pass
    filter on either side. The uplift of 9.3 caused by a pantograph is the maximum within
    ``±D`` of its passage. The default, 500 m, is more than the line moves ahead of a
    pantograph (375–492 m measured, docs/benchmarks.md "Speed"), and keeps a run's memory
    linear in the line's length; ``null``: the whole record (memory grows with the square of a
    whole-line section's length; docs/postprocessing.md "Uplift at the supports")."""
    probes: list[ProbeSpec] = []
