"""The train's motion along the line: constant speed, or a start from standstill (docs/dynamic.md).

``operation.speed_profile`` (:mod:`ocl_sim.spec.operation`) is either ``constant`` — the train
runs at ``V`` from ``t = 0`` (EN 50318 clause 8 as the standard's cases are run) — or ``ramp``
over ``D`` metres, the run-in of ``004_…`` section 4 ("the preload force was set at the desired
value. Next, the train was accelerated up to the required test speed ... in the initial
section"). The ramp's law is the quintic "smootherstep" of the speed,

    v(t) = V·P(τ),  P(τ) = 10τ³ − 15τ⁴ + 6τ⁵,  τ = t/T,  0 ≤ t < T,

and ``v = V`` from ``T`` on. ``P`` rises from 0 to 1 with ``P′ = 30τ²(1 − τ)²`` and
``P″ = 60τ(1 − τ)(1 − 2τ)``: the acceleration *and* the jerk are zero at both ends of the ramp,
so the motion has no step in acceleration or jerk where it starts or where it joins the constant
speed (the half-cosine ``(1 − cos πτ)/2`` has a jerk step ``V π²/(2T²)`` at both ends). The mean
of ``P`` over the ramp is 1/2, so ``T = 2D/V`` and the distance run is

    s(t) = V T (5τ⁴/2 − 3τ⁵ + τ⁶)  (t < T),   s(t) = D + V (t − T)  (t ≥ T),

with ``s(T) = D``. After the ramp the train lags a train that ran at ``V`` from ``t = 0`` by
exactly ``D``: it passes chainage ``s ≥ D`` (from its start) at ``t = (s + D)/V``.

This module is the one definition of that motion: the plan (:mod:`ocl_sim.run.plan`), the
solver's positions and aerodynamic forces (:mod:`ocl_sim.run.prepare`) and the support passage
times of the post-processing (:mod:`ocl_sim.post.uplift`) use it alike. It lives in ``model``
(rank 3): it is a model of the operation the scenario describes, computed from the spec's
numbers, and the stages above it (post, run) all need it; the solver takes the positions it
gives as plain arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["SpeedProfile"]


@dataclass(frozen=True)
class SpeedProfile:
    """Distance, speed and acceleration of the train against time (see the module notes).

    Attributes
    ----------
    speed_m_s
        Speed after the ramp ``V`` [m/s], positive.
    ramp_distance_m
        Distance ``D`` of the start from standstill [m]; 0: constant speed from ``t = 0``.
    """

    speed_m_s: float
    ramp_distance_m: float = 0.0

    def __post_init__(self) -> None:
        if not self.speed_m_s > 0.0:
            raise ValueError(f"speed_m_s must be positive, got {self.speed_m_s!r}")
        if not self.ramp_distance_m >= 0.0:
            raise ValueError(f"ramp_distance_m must be >= 0, got {self.ramp_distance_m!r}")

    @property
    def ramp_time_s(self) -> float:
        """Duration of the ramp ``T = 2D/V`` [s] (0 at constant speed)."""
        return 2.0 * self.ramp_distance_m / self.speed_m_s

    def _tau(self, t_s: ArrayLike) -> NDArray[np.float64]:
        """``t/T`` clipped to [0, 1] (the ramp's phase)."""
        return np.clip(np.asarray(t_s, dtype=float) / self.ramp_time_s, 0.0, 1.0)

    def distance_m(self, t_s: ArrayLike) -> NDArray[np.float64]:
        """Distance run since ``t = 0`` [m]: ``V t`` at constant speed; on the ramp
        ``V T (5τ⁴/2 − 3τ⁵ + τ⁶)``, then ``D + V (t − T)``."""
        t = np.asarray(t_s, dtype=float)
        v = self.speed_m_s
        if self.ramp_distance_m == 0.0:
            return v * t
        T, D = self.ramp_time_s, self.ramp_distance_m
        tau = self._tau(t)
        on_ramp = v * T * tau**4 * (2.5 - 3.0 * tau + tau**2)
        return np.where(t < T, on_ramp, D + v * (t - T))

    def velocity_m_s(self, t_s: ArrayLike) -> NDArray[np.float64]:
        """Speed [m/s]: ``V P(t/T)`` on the ramp, exactly ``V`` after it."""
        t = np.asarray(t_s, dtype=float)
        v = self.speed_m_s
        if self.ramp_distance_m == 0.0:
            return np.full(t.shape, v)
        tau = self._tau(t)
        return np.where(t < self.ramp_time_s, v * tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2), v)

    def acceleration_m_s2(self, t_s: ArrayLike) -> NDArray[np.float64]:
        """Acceleration [m/s²]: ``(V/T)·30τ²(1 − τ)²`` on the ramp, 0 elsewhere."""
        t = np.asarray(t_s, dtype=float)
        if self.ramp_distance_m == 0.0:
            return np.zeros(t.shape)
        tau = self._tau(t)
        return (self.speed_m_s / self.ramp_time_s) * 30.0 * tau**2 * (1.0 - tau) ** 2

    def jerk_m_s3(self, t_s: ArrayLike) -> NDArray[np.float64]:
        """Jerk [m/s³]: ``(V/T²)·60τ(1 − τ)(1 − 2τ)`` on the ramp, 0 elsewhere."""
        t = np.asarray(t_s, dtype=float)
        if self.ramp_distance_m == 0.0:
            return np.zeros(t.shape)
        tau = self._tau(t)
        T = self.ramp_time_s
        return (self.speed_m_s / T**2) * 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau)

    def time_at_distance_s(self, distance_m: ArrayLike) -> NDArray[np.float64]:
        """Time at which the train has run ``distance_m`` (≥ the ramp's ``D``) [s]:
        ``(s + D)/V`` (``s/V`` at constant speed).

        Raises
        ------
        ValueError
            For a distance inside the ramp (the speed is not constant there).
        """
        s = np.asarray(distance_m, dtype=float)
        D = self.ramp_distance_m
        if D == 0.0:
            return s / self.speed_m_s
        if np.any(s < D):
            raise ValueError(
                f"a distance of {float(np.min(s)):.1f} m lies within the speed ramp of {D:g} m; "
                "passage times are defined here only at constant speed, after the ramp"
            )
        return (s + D) / self.speed_m_s
