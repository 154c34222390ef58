"""EN 50367 acceptance values of current collection, as quoted by our (secondary) sources:
the maximum mean contact force law, the maximum standard deviation and contact force, and the
percentage of contact loss (informative only; see ``en50367.yaml``).

The numbers are read from ``en50367.yaml`` (:mod:`ocl_sim.standards.source`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ocl_sim.standards.source import en50367_data, record

__all__ = [
    "En50367Criteria",
    "MeanForceBranch",
    "SpeedInterval",
    "SpeedLimit",
    "contact_loss_limit_pct",
    "en50367_check_values",
    "en50367_criteria",
    "max_mean_force_N",
]


@dataclass(frozen=True)
class SpeedInterval:
    """A closed speed interval [km/h]; None = unbounded on that side.

    Attributes
    ----------
    v_min_kmh, v_max_kmh
        Lower and upper speed [km/h], or None.
    """

    v_min_kmh: float | None
    v_max_kmh: float | None

    def contains(self, speed_kmh: float) -> bool:
        """True if ``speed_kmh`` lies in the closed interval."""
        lo_ok = self.v_min_kmh is None or speed_kmh >= self.v_min_kmh
        hi_ok = self.v_max_kmh is None or speed_kmh <= self.v_max_kmh
        return lo_ok and hi_ok


@dataclass(frozen=True)
class MeanForceBranch(SpeedInterval):
    """One branch F = a v^2 + b of the maximum mean contact force law (source 003, eq. 3.1).

    Attributes
    ----------
    v_min_kmh, v_max_kmh
        Closed speed interval of the branch [km/h]; None = unbounded.
    a_N_per_kmh2
        Coefficient a [N/(km/h)^2].
    b_N
        Constant b [N].
    """

    a_N_per_kmh2: float
    b_N: float

    def force_N(self, speed_kmh: float) -> float:
        """a v^2 + b [N] for ``speed_kmh`` [km/h] (no range check)."""
        return self.a_N_per_kmh2 * speed_kmh**2 + self.b_N


@dataclass(frozen=True)
class SpeedLimit(SpeedInterval):
    """A limit valid over a closed speed interval [km/h] (None = unbounded)."""

    value: float


@dataclass(frozen=True)
class En50367Criteria:
    """EN 50367 acceptance values as quoted by source 003 (informative).

    Attributes
    ----------
    informative
        Always True: values are second-hand (see ``en50367.yaml``).
    mean_force_branches
        Maximum mean contact force law, eq. (3.1) of source 003.
    mean_force_system
        Electrification system the law is recorded for ("AC", inferred; not stated by source).
    sigma_max_factor
        Maximum standard deviation as a fraction of the mean contact force [-].
    max_force_N
        Maximum contact force [N].
    contact_loss_limits
        Maximum percentage of contact loss [%] per speed interval, in order; at a shared
        boundary speed the first listed interval applies ("up to 250 km/h").
    """

    informative: bool
    mean_force_branches: tuple[MeanForceBranch, ...]
    mean_force_system: str
    sigma_max_factor: float
    max_force_N: float
    contact_loss_limits: tuple[SpeedLimit, ...]
    statistical_min_N: float = 0.0
    """Lower limit of F_m − 3σ [N], strict (``statistical_minimum``; limit not in sources)."""
    steady_arm_uplift_factor: float = 2.0
    """Factor on the uplift at the supports against the steady arm's clearance
    (``steady_arm_uplift``; informative, EN 50119 not among our sources)."""
    locations: dict[str, str] | None = None
    """Source and location of each entry (``"003, Section 5 …"``), by entry name."""


def en50367_criteria() -> En50367Criteria:
    """Return the EN 50367 acceptance values recorded in ``en50367.yaml`` (informative).

    Source: shared/seeds/003_3637278f5abeeea4.txt, eq. (3.1) and Section 5 (citing
    EN 50367:2012 and Bruni et al. 2014).

    Returns
    -------
    En50367Criteria
    """
    d = en50367_data()
    return En50367Criteria(
        informative=bool(d["meta"]["informative"]),
        mean_force_branches=tuple(
            record(MeanForceBranch, b) for b in d["mean_force_max"]["branches"]
        ),
        mean_force_system=str(d["mean_force_max"]["system"]),
        sigma_max_factor=float(d["sigma_max"]["factor_of_mean_force"]),
        max_force_N=float(d["max_force"]["max_N"]),
        contact_loss_limits=tuple(
            record(SpeedLimit, lim, keys={"value": "max_pct"})
            for lim in d["contact_loss"]["limits"]
        ),
        statistical_min_N=float(d["statistical_minimum"]["min_N"]),
        steady_arm_uplift_factor=float(d["steady_arm_uplift"]["factor_of_uplift"]),
        locations={
            key: f"source {d[key]['source']}, {d[key]['location']}"
            for key in (
                "mean_force_max",
                "sigma_max",
                "max_force",
                "contact_loss",
                "statistical_minimum",
                "steady_arm_uplift",
            )
        },
    )


def max_mean_force_N(speed_kmh: float) -> float:
    """Maximum mean contact force at a speed (EN 50367 per source 003, eq. 3.1; informative).

    Parameters
    ----------
    speed_kmh
        Train speed [km/h], >= 0.

    Returns
    -------
    float
        f_c,max [N] from the first branch whose closed speed interval contains the speed (the
        branches meet continuously at 200 km/h).

    Raises
    ------
    ValueError
        If the speed is negative or outside every branch.
    """
    if speed_kmh < 0:
        raise ValueError(f"speed must be >= 0 km/h, got {speed_kmh}")
    for branch in en50367_criteria().mean_force_branches:
        if branch.contains(speed_kmh):
            return branch.force_N(speed_kmh)
    raise ValueError(f"no mean-force branch covers {speed_kmh} km/h")


def contact_loss_limit_pct(speed_kmh: float) -> float:
    """Maximum percentage of contact loss at a speed (EN 50367 per source 003; informative).

    Parameters
    ----------
    speed_kmh
        Train speed [km/h].

    Returns
    -------
    float
        Limit [%]: 0.1 up to and including 250 km/h, 0.2 above (values from ``en50367.yaml``).

    Raises
    ------
    ValueError
        If no interval covers the speed.
    """
    for lim in en50367_criteria().contact_loss_limits:
        if lim.contains(speed_kmh):
            return lim.value
    raise ValueError(f"no contact-loss limit covers {speed_kmh} km/h")


def en50367_check_values() -> tuple[tuple[float, float], ...]:
    """Worked (speed [km/h], force [N]) pairs printed by source 003 (Table 5.2) for eq. (3.1).

    Returns
    -------
    tuple of (float, float)
        Pairs used to check the transcription of the mean-force law.
    """
    pts = en50367_data()["mean_force_max"]["source_check_values"]["points"]
    return tuple((float(p["speed_kmh"]), float(p["force_N"])) for p in pts)
