"""Nonlinear elements inside the pantograph chains: bump stops and Coulomb friction (``004_…``
Table 2: "force saturations" and the stop of its pantograph 2), resolved exactly in each step.

Connection ``i`` of a chain joins stage ``i`` (upper) to stage ``i + 1`` (or the roof); its
relative displacement from the static working position is ``d = bᵀz`` with
``b = e_upper − e_lower``, and a force ``f`` of the element acts as ``+f`` on the upper and
``−f`` on the lower stage (the vector ``b f``).

* **Bump stop** (:class:`ocl_sim.model.pantograph.BumpStop`): a one-sided spring of stiffness
  ``k`` beyond a free travel ``g``: ``"down"`` pushes the upper stage up with ``k·max(0, −d − g)``,
  ``"up"`` pulls it down with ``k·max(0, d − g)``. With ``σ = +1`` (down) or ``−1`` (up) and the
  penetration ``p = −σ d − g``, the force is ``σ k max(0, p) b``: while active, a spring
  ``k b bᵀ`` plus the constant ``−σ k g b``.
* **Friction** of saturation ``F_f`` (set-valued Coulomb law, the implicit counterpart of
  :func:`ocl_sim.model.pantograph_laws.friction_force_stick_N`): *stuck*, the connection does
  not slide (``bᵀv = 0`` at the end of the step) and carries whatever force ``|f| ≤ F_f`` that
  takes; *sliding* with sign ``s``, it carries ``f = s F_f`` and must move against it
  (``s·bᵀv ≤ 0``).

For a given state of all elements (stops touching or not, frictions stuck or sliding) a chain is
linear, so its end-of-step displacement is affine in the contact forces,
``z = z₀ + G F``; :meth:`ChainElements.affine` gives ``z₀`` and ``G`` from one small KKT
system, the line's active set then finds the contact forces, and :meth:`ChainElements.update`
checks the elements' state against the result (the step is repeated until it is consistent).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

__all__ = ["ChainElements"]


class ChainElements:
    """All bump stops and friction elements of the stacked pantographs.

    Parameters
    ----------
    n_dof
        Number of stacked pantograph DOFs.
    bumps
        ``(upper, lower, gap_m, stiffness_N_m, direction)`` per stop; ``lower = -1`` for the
        roof.
    frictions
        ``(upper, lower, saturation_N)`` per friction element.
    """

    def __init__(
        self,
        n_dof: int,
        bumps: Sequence[tuple[int, int, float, float, str]],
        frictions: Sequence[tuple[int, int, float]],
    ) -> None:
        self.n = int(n_dof)

        def vec(upper: int, lower: int) -> NDArray[np.float64]:
            b = np.zeros(self.n)
            b[upper] = 1.0
            if lower >= 0:
                b[lower] = -1.0
            return b

        self.b_bump = np.array([vec(u, lo) for u, lo, *_ in bumps]).reshape(len(bumps), self.n)
        self.gap = np.array([g for *_, g, _, _ in bumps], dtype=float)
        self.k_bump = np.array([k for *_, k, _ in bumps], dtype=float)
        self.sigma = np.array([1.0 if d == "down" else -1.0 for *_, d in bumps])
        self.b_fric = np.array([vec(u, lo) for u, lo, _ in frictions]).reshape(
            len(frictions), self.n
        )
        self.f_sat = np.array([f for *_, f in frictions], dtype=float)
        self.touching = np.zeros(len(bumps), dtype=bool)
        #: 0 stuck, ±1 sliding with the force's sign.
        self.mode = np.zeros(len(frictions), dtype=np.int8)

    @property
    def empty(self) -> bool:
        """True without any element."""
        return self.gap.size == 0 and self.f_sat.size == 0

    def state(self) -> tuple[bytes, bytes]:
        """A hashable snapshot of the elements' state."""
        return self.touching.tobytes(), self.mode.tobytes()

    def affine(
        self,
        A: NDArray[np.float64],
        rhs: NDArray[np.float64],
        target: NDArray[np.float64],
        head_loads: NDArray[np.float64],
        w: float,
    ):
        """End-of-step displacement ``z = z₀ + G F`` for the current state of the elements.

        Parameters
        ----------
        A
            The chains' effective matrix (weight ``w = 1 + α`` on the stiffness).
        rhs
            Right-hand side with everything known (contact forces excluded).
        target
            ``(pC − α v)/(w d₀)``: a stuck connection keeps ``bᵀz = bᵀ·target`` (zero relative
            velocity at the end of the step).
        head_loads
            ``(n_dof, n_p)``: the load vector of a unit contact force on each head (``−w e_h``).
        w
            Weight of the new step's forces.

        Returns
        -------
        z0, G, f0, fG
            ``z = z0 + G F``; stuck frictions carry ``f0 + fG F``.
        """
        A = A.copy()
        rhs = rhs.copy()
        on = self.touching
        if on.any():
            b, k, s, g = self.b_bump[on], self.k_bump[on], self.sigma[on], self.gap[on]
            A += w * (b.T * k) @ b
            rhs += w * (-(s * k * g)) @ b
        slide = self.mode != 0
        if slide.any():
            rhs += w * (self.mode[slide] * self.f_sat[slide]) @ self.b_fric[slide]
        stuck = ~slide
        Bs = self.b_fric[stuck]
        m = Bs.shape[0]
        n_p = head_loads.shape[1]
        K = np.zeros((self.n + m, self.n + m))
        K[: self.n, : self.n] = A
        K[: self.n, self.n :] = -w * Bs.T
        K[self.n :, : self.n] = Bs
        R = np.zeros((self.n + m, 1 + n_p))
        R[: self.n, 0] = rhs
        R[self.n :, 0] = Bs @ target
        R[: self.n, 1:] = head_loads
        X = np.linalg.solve(K, R)
        return X[: self.n, 0], X[: self.n, 1:], X[self.n :, 0], X[self.n :, 1:]

    def forces(self, z: NDArray[np.float64], f_stuck: NDArray[np.float64]) -> NDArray:
        """Force vector of all elements on the stages for the current state [N]."""
        out = np.zeros(self.n)
        on = self.touching
        if on.any():
            p = -self.sigma[on] * (self.b_bump[on] @ z) - self.gap[on]
            out += (self.sigma[on] * self.k_bump[on] * p) @ self.b_bump[on]
        slide = self.mode != 0
        if slide.any():
            out += (self.mode[slide] * self.f_sat[slide]) @ self.b_fric[slide]
        if (~slide).any():
            out += f_stuck @ self.b_fric[~slide]
        return out

    def update(
        self, z: NDArray[np.float64], v: NDArray[np.float64], f_stuck: NDArray[np.float64]
    ) -> bool:
        """Switch the elements whose state the end-of-step motion contradicts.

        Returns
        -------
        bool
            True when the state was consistent (nothing switched).
        """
        consistent = True
        if self.gap.size:
            touching = -self.sigma * (self.b_bump @ z) - self.gap > 0.0
            if not np.array_equal(touching, self.touching):
                self.touching = touching
                consistent = False
        if self.f_sat.size:
            mode = self.mode.copy()
            stuck = np.flatnonzero(mode == 0)
            over = np.abs(f_stuck) > self.f_sat[stuck]
            mode[stuck[over]] = np.sign(f_stuck[over]).astype(np.int8)
            sliding = np.flatnonzero(self.mode != 0)
            v_rel = self.b_fric[sliding] @ v
            # a sliding element must move against its force; otherwise it sticks
            mode[sliding[self.mode[sliding] * v_rel > 0.0]] = 0
            if not np.array_equal(mode, self.mode):
                self.mode = mode
                consistent = False
        return consistent
