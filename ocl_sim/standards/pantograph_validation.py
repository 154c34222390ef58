"""How EN 50318:2018 / IEC 63453 has a pantograph model validated on a test rig (6.3): the
frequencies of the apparent-mass comparison, the bands and limit of the accuracy Q (eq. (5)),
the 2 kg exclusion (NOTE 2) and the excitation amplitude (NOTE 1).

The numbers are read from ``en50318_2018.yaml`` (:mod:`ocl_sim.standards.source`), entry
``pantograph_validation``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ocl_sim.standards.source import en50318_data, record

__all__ = ["PantographValidation", "pantograph_validation"]


@dataclass(frozen=True)
class PantographValidation:
    """The numbers of 6.3.

    Attributes
    ----------
    frequency_range_Hz
        First and last excitation frequency (0.5, 20) [Hz] (6.3).
    frequency_step_Hz
        Step of the excitation frequencies (0.5) [Hz] (6.3; "may be reduced at resonant
        frequencies").
    low_band_Hz
        The second band of the Q criterion (0.5, 5) [Hz] (6.3).
    min_accuracy_pct
        Q must be greater than this (90) [%] (6.3).
    min_measured_apparent_mass_kg
        Frequencies with a measured apparent mass below this (2 kg) are excluded from Q
        (6.3, NOTE 2).
    amplitude_fraction_of_mean
        Excitation amplitude as a share of the mean contact force (0.15) [-] (6.3, NOTE 1).
    amplitude_min_N
        Smallest excitation amplitude (20) [N] (6.3, NOTE 1).
    working_range_fraction
        Extension of the pantograph on the rig, as shares of its working range (0.2, 0.8) [-]
        (6.3).
    """

    frequency_range_Hz: tuple[float, float]
    frequency_step_Hz: float
    low_band_Hz: tuple[float, float]
    min_accuracy_pct: float
    min_measured_apparent_mass_kg: float
    amplitude_fraction_of_mean: float
    amplitude_min_N: float
    working_range_fraction: tuple[float, float]

    def frequencies_Hz(self) -> NDArray[np.float64]:
        """The excitation frequencies of 6.3: 0.5, 1.0, ..., 20 Hz (40 values) [Hz]."""
        lo, hi = self.frequency_range_Hz
        n = int(round((hi - lo) / self.frequency_step_Hz)) + 1
        return lo + self.frequency_step_Hz * np.arange(n)

    def amplitude_N(self, mean_force_N: float) -> float:
        """Excitation amplitude of NOTE 1: the greater of 15 % of the mean contact force and
        20 N [N]."""
        return max(self.amplitude_fraction_of_mean * abs(mean_force_N), self.amplitude_min_N)


def pantograph_validation() -> PantographValidation:
    """Return the numbers of 6.3 (validation of pantograph models).

    Returns
    -------
    PantographValidation
        Frequencies in Hz, Q in %, masses in kg, forces in N.
    """
    return record(PantographValidation, en50318_data()["pantograph_validation"])
