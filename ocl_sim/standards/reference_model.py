"""The reference models of EN 50318:2018: the combinations of OCL and pantograph reference
models (11.3, Table 3) and the proportional damping of the reference OCLs (A.2.1, eq. A.1).

The numbers are read from ``en50318_2018.yaml`` (:mod:`ocl_sim.standards.source`); the
reference models' static data are in :mod:`ocl_sim.standards.static_tables` (Tables A.2-A.4),
their acceptable results in :mod:`ocl_sim.standards.dynamic_tables` (Tables A.6-A.8).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from ocl_sim.standards.source import en50318_data, lookup, record

__all__ = [
    "RayleighDamping",
    "ReferenceCombination",
    "rayleigh_damping",
    "reference_combination",
    "reference_combinations",
]

# ----------------------------------------------------------------------------------------------
# A.2.1: Rayleigh damping
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RayleighDamping:
    """Proportional damping C_s = alpha M + beta K for the reference OCLs (A.2.1, eq. A.1).

    Attributes
    ----------
    alpha_per_s
        Mass-proportional coefficient alpha [1/s].
    beta_s
        Stiffness-proportional coefficient beta [s].
    target_damping_ratio
        Damping ratio the OCL shall be adjusted to, (lower, upper) [-].
    clause
        Source reference.
    """

    alpha_per_s: float
    beta_s: float
    target_damping_ratio: tuple[float, float]
    clause: str

    def damping_ratio(self, omega_rad_s: Any) -> Any:
        """Modal damping ratio zeta = alpha / (2 omega) + beta omega / 2.

        Parameters
        ----------
        omega_rad_s
            Angular frequency [rad/s], scalar or numpy array (> 0).

        Returns
        -------
        float or numpy.ndarray
            Damping ratio [-].
        """
        return self.alpha_per_s / (2.0 * omega_rad_s) + self.beta_s * omega_rad_s / 2.0

    @property
    def omega_min_rad_s(self) -> float:
        """Angular frequency of the smallest damping ratio, sqrt(alpha / beta) [rad/s]."""
        return math.sqrt(self.alpha_per_s / self.beta_s)

    @property
    def min_damping_ratio(self) -> float:
        """Smallest damping ratio over frequency, sqrt(alpha beta) [-]."""
        return math.sqrt(self.alpha_per_s * self.beta_s)


def rayleigh_damping() -> RayleighDamping:
    """Return the Rayleigh damping coefficients of EN 50318:2018, A.2.1 (eq. A.1).

    Returns
    -------
    RayleighDamping
        alpha [1/s], beta [s], target damping ratio range [-].
    """
    return record(RayleighDamping, en50318_data()["rayleigh_damping"])


# ----------------------------------------------------------------------------------------------
# Table 3 (11.3): reference combinations
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReferenceCombination:
    """One row of EN 50318:2018 Table 3 (11.3).

    Attributes
    ----------
    id
        Reference model combination ID (1-5).
    ocl_type
        "AC simple", "AC stitched" or "DC simple" (Clause A.2).
    pantograph
        "AC" or "DC" (Clause A.3, Table A.5).
    speed_kmh
        Train speed [km/h].
    mean_force_N
        Applied mean contact force of each pantograph [N].
    n_pantographs
        Number of pantographs.
    pantograph_distance_m
        Distance between pantographs [m].
    results_table
        Table with the acceptable ranges ("A.6", "A.7" or "A.8").
    static_table
        Geometry/elasticity table of the OCL type ("A.2", "A.3" or "A.4", per Table A.1).
    """

    id: int
    ocl_type: str
    pantograph: str
    speed_kmh: float
    mean_force_N: float
    n_pantographs: int
    pantograph_distance_m: float
    results_table: str
    static_table: str


def reference_combinations() -> tuple[ReferenceCombination, ...]:
    """Return all rows of EN 50318:2018 Table 3 (11.3), in table order."""
    rows = en50318_data()["reference_combinations"]["rows"]
    return tuple(record(ReferenceCombination, r) for r in rows)


def reference_combination(combination_id: int) -> ReferenceCombination:
    """Return one row of EN 50318:2018 Table 3 (11.3).

    Parameters
    ----------
    combination_id
        Reference model combination ID (1-5).

    Returns
    -------
    ReferenceCombination

    Raises
    ------
    KeyError
        If the ID is not in Table 3.
    """
    rows = {r.id: r for r in reference_combinations()}
    return lookup(rows, combination_id, "Table 3 reference combination id")
