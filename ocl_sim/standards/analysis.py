"""How EN 50318:2018 has results analysed, and where a validation holds: the frequency range and
bands, the analysis section and the filter order (7.2, 9.2, 11.3, A.4) and the limits of
validation (10.3).

The numbers are read from ``en50318_2018.yaml`` (:mod:`ocl_sim.standards.source`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ocl_sim.standards.source import en50318_data, record

__all__ = ["AnalysisSettings", "analysis_settings", "speed_allowance_wave_fraction"]


@dataclass(frozen=True)
class AnalysisSettings:
    """Frequency range, bands, analysis section and filter order for validation.

    Attributes
    ----------
    frequency_range_Hz
        Frequency range of interest (lower, upper) [Hz] (9.2, 11.3).
    frequency_bands_Hz
        The two additional bands ((0, 5), (5, 20)) [Hz] (9.2).
    reference_analysis_section_spans
        Analysis section for the reference models, in spans (11.3, A.2.1).
    filter_min_order
        Minimum filter order (A.4, after IEC 62846; "should").
    typical_ocl_damping_ratio
        Typical OCL damping ratio range (lower, upper) [-] (7.2 NOTE, informative).
    """

    frequency_range_Hz: tuple[float, float]
    frequency_bands_Hz: tuple[tuple[float, float], ...]
    reference_analysis_section_spans: int
    filter_min_order: int
    typical_ocl_damping_ratio: tuple[float, float]


def analysis_settings() -> AnalysisSettings:
    """Return the analysis settings of EN 50318:2018 (clauses 7.2, 9.2, 11.3, A.4).

    Returns
    -------
    AnalysisSettings
        Frequencies in Hz, section length in spans, filter order, damping ratios as fractions.
    """
    # each setting is an entry {clause, value, notes}: the dataclass takes the values
    values = {name: entry["value"] for name, entry in en50318_data()["analysis"].items()}
    return record(AnalysisSettings, values)


def speed_allowance_wave_fraction() -> float:
    """Share of the contact wire's wave speed by which the speed may exceed the validation
    speed (10.3.4: "the validation speed increased by 5 % of the wave propagation velocity").

    Returns
    -------
    float
        0.05 [-].
    """
    return float(en50318_data()["limits_of_validation"]["speed_allowance_wave_fraction"]["value"])
