"""The clause-9 results of the contract: per pantograph (:class:`PantographResult`, 9.2–9.4,
11.4) and of the contact wire (:class:`ContactWireMovement`, 9.3), as ``summary.json`` holds
them (docs/results.md)."""

from typing import Any

from pydantic import model_serializer

from ocl_sim.results.contract_types import (
    ContractModel,
    Count,
    Finite,
    Index,
    Number,
    optional_field,
)


class UpliftAtSupport(ContractModel):
    """Maximum uplift at one support of the analysis section (9.3)."""

    support: str
    """``<tension length>/<support number>``, ``/cw2`` for a second contact wire."""
    x_m: Finite
    uplift_mm: Number
    """Maximum filtered contact-wire displacement in the pantograph's passage [mm]."""
    label: str = optional_field(min_length=1)
    """The support's source label (``SupportSpec.label``, e.g. ``"M13"``); absent (None) without."""

    @model_serializer(mode="wrap")
    def _omit_absent_label(self, handler: Any) -> dict[str, Any]:
        out = handler(self)
        if out.get("label") is None:
            out.pop("label", None)
        return out


class Band(ContractModel):
    """σ of the contact force in one band of ``analysis.bands`` (11.4)."""

    low_Hz: Finite
    high_Hz: Finite
    std_N: Number
    """σ of the unfiltered force in ``(low_Hz, high_Hz]``, by FFT over the section [N]."""


class Histogram(ContractModel):
    """Histogram of the filtered contact force over the section (9.2)."""

    edges_N: list[Finite]
    """Bin edges [N], one more than ``counts``."""
    counts: list[Count]


class SpanStatistics(ContractModel):
    """Statistics of the filtered contact force while the contact point is in one span of the
    analysis section (9.2, per span)."""

    x_start_m: Finite
    x_end_m: Finite
    mean_N: Number
    std_N: Number
    """Divisor n − 1 [N]."""
    max_N: Number
    min_N: Number


class SectionStatistics(ContractModel):
    """Statistics of the filtered contact force while the contact point is on one section of
    the line (a tension length, or a rail section) within the analysis section: the zones of
    interest of ``003_…`` section 5 ("for each individual section"). A point in an overlap
    belongs to both sections."""

    name: str
    """The section's name (``catenary.tension_lengths[].name``, or generated)."""
    x_start_m: Finite
    """Start of the stretch counted: the section's first support or the analysis section's
    start, whichever is later [m]."""
    x_end_m: Finite
    """Its end: the section's last support or the analysis section's end [m]."""
    n_samples: Count
    mean_N: Number
    std_N: Number
    """Divisor n − 1 [N]."""
    max_N: Number
    min_N: Number
    stat_max_N: Number
    """F_m + 3σ [N]."""
    stat_min_N: Number
    """F_m − 3σ [N]."""
    contact_loss_pct: Number
    """Share of the stretch's samples with the filtered force ≤ 0 N (3.11, 9.1) [%]."""


class PantographResult(ContractModel):
    """The clause-9 results of one pantograph over the analysis section: time-domain values of
    the force filtered by ``filter`` (9.1), band σ by FFT of the unfiltered force (11.4)."""

    index: Index
    """1 = leading pantograph (A.4 NOTE 2)."""
    name: str
    mean_N: Number
    """Mean contact force F_m (9.2; Tables A.6–A.8; Table 2: ±2.5 N) [N]."""
    median_N: Number = optional_field()
    """Median of the filtered force over the same samples (not a quantity of EN 50318; the box
    plots of seed 004, Figure 8) [N]. Absent in older files."""
    std_N: Number
    """Standard deviation σ, divisor n − 1 (9.2; Tables A.6–A.8; Table 2: ±20 %) [N]."""
    std_0_5_N: Number
    """σ in 0–5 Hz, FFT of the unfiltered force (11.4; Tables A.6–A.8; Table 2) [N]."""
    std_5_20_N: Number
    """σ in 5–20 Hz (11.4; Tables A.6–A.8; Table 2) [N]."""
    std_0_20_N: Number
    """σ in 0–20 Hz (11.4; Table 2) [N]."""
    max_N: Number
    """Maximum of the filtered force (9.2; Tables A.6–A.8) [N]."""
    min_N: Number
    """Minimum of the filtered force (9.2; Tables A.6–A.8) [N]."""
    stat_max_N: Number
    """Statistical maximum F_m + 3σ (9.2) [N]."""
    stat_min_N: Number
    """Statistical minimum F_m − 3σ (9.2) [N]."""
    skewness: Number
    """Skewness of the filtered force (9.2, eq. 1) [-]."""
    excess_kurtosis: Number
    """Excess kurtosis of the filtered force (9.2, eq. 2) [-]."""
    contact_loss_pct: Number
    """Share of time with F ≤ 0 of the 0–20 Hz force (3.11, 9.1; Tables A.6–A.8) [%]."""
    contact_loss_unfiltered_pct: Number
    """The same share of the unfiltered penalty force, informative only [%]."""
    contact_point_range_mm: Number
    """Contact-point height range in the longest span, overlaps excluded (10.2; A.6–A.8) [mm]."""
    max_uplift_support_mm: Number
    """Largest uplift at the section's supports (9.3; A.6–A.8; Table 2: −10/+20 mm) [mm]."""
    contact_point_range_per_span_mm: list[Number]
    """Contact-point range in every span of the section [mm]."""
    uplift_at_supports: list[UpliftAtSupport]
    bands: list[Band]
    histogram: Histogram
    n_samples: Count
    """Samples in the section (one per time step)."""
    mean_lowest_stage_mm: Number
    """Mean displacement of the lowest pantograph mass from its working position [mm]."""
    max_contact_point_upward_mm: Number = optional_field()
    """Maximum upward movement of the contact point over the section: filtered contact-point
    height minus the wire's height at rest there (9.4) [mm]. Absent in older files."""
    max_contact_point_upward_x_m: Number = optional_field()
    """Chainage where it occurs [m]."""
    spans: list[SpanStatistics] = []
    """Statistics per span of the section (spans by support chainage; empty in older files)."""
    sections: list[SectionStatistics] = []
    """Statistics per section of the line (tension length, rail section) within the analysis
    section, in the line's order (empty in older files)."""


class ContactWireMovement(ContractModel):
    """Maximum downward movement of the contact wire over the analysis section (9.3): the
    lowest displacement from rest of any contact-wire node of the section during the run,
    unfiltered (an envelope kept during the simulation run)."""

    max_downward_mm: Number
    """Largest downward displacement from rest, positive downwards [mm]."""
    x_m: Number
    """Chainage of the node where it occurs [m]."""
    time_s: Number
    """Time at which it occurs [s]."""
    wire: str
    """The contact wire (model wire name)."""
