"""What the dynamic solve is given: its numerical settings, the pantographs, the HHT-α scheme.

:class:`DynamicSettings` is the ``solver`` of the scenario as the time integration needs it,
:class:`PantographInput` one pantograph of the train, and :class:`HHTCoefficients` the constant
coefficients of the HHT-α / Newmark scheme that follow from the step and ``α``
(:mod:`ocl_sim.solve.dynamic` describes the formulation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "METHODS",
    "RAYLEIGH_ON",
    "DynamicSettings",
    "HHTCoefficients",
    "PantographInput",
    "WindowSettings",
]

#: Which stiffness the β-term of the Rayleigh damping multiplies.
RAYLEIGH_ON = ("wires", "wires_and_droppers", "line")

#: Integration methods: the whole line each step (the reference), or a window that follows
#: the train (:mod:`ocl_sim.solve.window`).
METHODS = ("direct", "window")


@dataclass(frozen=True)
class WindowSettings:
    """The part of the line a windowed run integrates (:mod:`ocl_sim.solve.window`).

    Attributes
    ----------
    ahead_m
        Line kept beyond the leading pantograph before the front absorbing zone [m], at the
        least; the window's ends are held at rest.
    behind_m
        Line kept behind the trailing pantograph before the absorbing zone [m].
    sponge_m
        Length of the absorbing zone at each end of the window [m].
    sponge_damping_per_s
        Mass-proportional damping at the window's ends [1/s]; it grows with the square of the
        depth into the absorbing zone, from 0 at its inner edge.
    chunk_m
        Distance the window moves at a time [m]: its front lies ``ahead_m`` to
        ``ahead_m + chunk_m`` beyond the leading pantograph.
    condense_every
        Deep in the absorbing zones, keep every ``condense_every``-th bare wire node and
        condense the others onto them (:mod:`ocl_sim.solve.window_condensed`); 1: none.
    condense_from
        Depth ``ξ_c`` into a zone from which it is condensed (where its damping exceeds
        ``σ_max ξ_c²``).
    """

    ahead_m: float = 400.0
    behind_m: float = 200.0
    sponge_m: float = 600.0
    sponge_damping_per_s: float = 3.3
    chunk_m: float = 100.0
    condense_every: int = 4
    condense_from: float = 0.3

    def __post_init__(self) -> None:
        if min(self.ahead_m, self.behind_m, self.chunk_m) <= 0.0:
            raise ValueError("window lengths ahead_m, behind_m and chunk_m must be positive")
        if self.sponge_m < 0.0 or self.sponge_damping_per_s < 0.0:
            raise ValueError("sponge_m and sponge_damping_per_s must not be negative")
        if self.condense_every < 1 or not 0.0 <= self.condense_from < 1.0:
            raise ValueError("condense_every must be at least 1 and condense_from in [0, 1)")


@dataclass(frozen=True)
class DynamicSettings:
    """Numerical settings of the dynamic solve (``solver`` of the scenario).

    Attributes
    ----------
    time_step_s
        Fixed time step [s].
    contact_stiffness_N_m
        Penalty stiffness of the contact [N/m].
    rayleigh_alpha_per_s, rayleigh_beta_s
        ``α`` [1/s] and ``β`` [s] of ``C = αM + βK`` (A.2.1).
    hht_alpha
        HHT-α parameter in ``[−1/3, 0]``; 0 is Newmark average acceleration.
    rayleigh_on
        ``"wires"`` (A.2.1, default) or ``"wires_and_droppers"``.
    method
        ``"direct"``: the whole line every step (the reference method); ``"window"``: the
        part of the line around the train (:class:`WindowSettings`).
    window
        The window of ``method="window"``.
    """

    time_step_s: float
    contact_stiffness_N_m: float
    rayleigh_alpha_per_s: float
    rayleigh_beta_s: float
    hht_alpha: float = 0.0
    rayleigh_on: str = "wires"
    method: str = "direct"
    window: WindowSettings = WindowSettings()

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}")
        if not -1.0 / 3.0 <= self.hht_alpha <= 0.0:
            raise ValueError("hht_alpha must lie in [-1/3, 0]")
        if self.rayleigh_on not in RAYLEIGH_ON:
            raise ValueError(f"rayleigh_on must be one of {RAYLEIGH_ON}")
        if not self.time_step_s > 0.0:
            raise ValueError("time_step_s must be positive")


@dataclass(frozen=True, eq=False)
class PantographInput:
    """One pantograph of the train, as the solver sees it.

    Attributes
    ----------
    name
        Label (e.g. the pantograph model's name).
    M, C, K
        Chain matrices, DOF 0 the head (:func:`ocl_sim.model.pantograph.pantograph_matrices`).
    static_force_N
        Contact force at standstill = uplift at the working height [N].
    x0_m
        Chainage of the contact point at ``t = 0`` [m].
    bump_stops
        One-sided stops of the chain's connections (:class:`ocl_sim.model.pantograph.BumpStop`).
    friction_N
        Friction saturation force of each connection [N] (0: none), or ``None``.
    """

    name: str
    M: NDArray[np.float64]
    C: NDArray[np.float64]
    K: NDArray[np.float64]
    static_force_N: float
    x0_m: float
    bump_stops: tuple = ()
    friction_N: NDArray[np.float64] | None = None

    @property
    def n_dof(self) -> int:
        """Number of stages."""
        return int(np.asarray(self.M).shape[0])


@dataclass(frozen=True)
class HHTCoefficients:
    """Constant coefficients of HHT-α with step ``dt`` (``β = (1 − α)²/4``, ``γ = 1/2 − α``).

    ``a₁ = c0 (u₁ − u₀) − c1 v₀ − c2 a₀`` and ``v₁ = d0 (u₁ − u₀) + d1 v₀ + d2 a₀``; the new
    step's forces weigh ``w = 1 + α``.
    """

    dt: float
    alpha: float
    beta: float
    gamma: float

    @classmethod
    def hht(cls, dt: float, alpha: float) -> HHTCoefficients:
        """The coefficients of HHT-α (``α = 0``: Newmark's average acceleration)."""
        return cls(dt=dt, alpha=alpha, beta=0.25 * (1.0 - alpha) ** 2, gamma=0.5 - alpha)

    @property
    def w(self) -> float:
        """Weight ``1 + α`` of the end-of-step forces."""
        return 1.0 + self.alpha

    @property
    def c0(self) -> float:
        return 1.0 / (self.beta * self.dt**2)

    @property
    def c1(self) -> float:
        return 1.0 / (self.beta * self.dt)

    @property
    def c2(self) -> float:
        return 0.5 / self.beta - 1.0

    @property
    def d0(self) -> float:
        return self.gamma / (self.beta * self.dt)

    @property
    def d1(self) -> float:
        return 1.0 - self.gamma / self.beta

    @property
    def d2(self) -> float:
        return self.dt * (1.0 - 0.5 * self.gamma / self.beta)

    def effective(self, M, C, K):
        """Effective matrix ``c0 M + w d0 C + w K``."""
        return self.c0 * M + self.w * self.d0 * C + self.w * K
