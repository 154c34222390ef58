"""Lumped pantograph chains -> small matrices and force laws (EN 50318:2018, 6.2, A.3, Fig. A.4).

Degrees of freedom
------------------
``u_i`` is the vertical displacement of stage ``i`` [m], upwards positive, DOF 0 the head,
in the order of :class:`ocl_sim.spec.pantograph.PantographSpec.stages` (head first). Stage ``i``
is joined to stage ``i + 1`` by its spring ``k_i`` and damper ``c_i`` (and optional friction
element and bump stop); the last stage is joined to the roof, which does not move. The
relative displacement of connection ``i`` is ``d_i = u_i − u_{i+1}`` (``d_{n−1} = u_{n−1}``),
``d = B u`` with the connection matrix ``B`` of :func:`connection_matrix`; the matrices are
``K = Bᵀ diag(k) B`` and ``C = Bᵀ diag(c) B``, and an element force ``f_i`` acting on the
upper stage of connection ``i`` enters the equations as ``Bᵀ f``.

Equation of motion (linear part)
--------------------------------
``M ü + C u̇ + K u = F_u e_{n−1} − F_c e_0 (− g m)``: the contact force ``F_c`` pushes the head
down, the uplift force ``F_u`` (static + aerodynamic, 8 and Table 3) pushes the lowest stage up
(the conventional point of the raising device), gravity ``g m`` only if the solver applies it
to the pantograph masses. The roof spring ``k_{n−1}`` (e.g. 160 N/m in Table A.5 AC) makes the
*mean* contact force depend on where its neutral position is: summing the rows, the time
average of a bounded motion satisfies ``⟨F_c⟩ = F_u − g Σm − k_{n−1} (⟨u_{n−1}⟩ − u_r)``, with
``u_r`` the neutral position of the roof spring. Convention of this module (see
:func:`uplift_force_for_mean`): ``u = 0`` is the lowest stage's position at the static working
height and the roof spring is neutral there (``u_r = 0``), so ``F_u = F_m + g Σm`` and
the static equilibrium under ``F_c = F_m`` leaves the roof spring unloaded. The mean contact
force of a run then differs from ``F_m`` by ``−k_{n−1} ⟨u_{n−1}⟩`` only, the roof stiffness
times the mean dynamic offset of the lowest stage from its static working position (small
for a linear line; :func:`mean_contact_force_N` evaluates it).

The force laws of the chain's nonlinear connections (friction, bump stops) are in
:mod:`ocl_sim.model.pantograph_laws`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import linalg

from ocl_sim.model.pantograph_tf import (
    natural_frequencies_tf_Hz,
    transfer_function_dof_count,
    transfer_function_matrices,
)
from ocl_sim.spec.pantograph import PantographSpec

__all__ = [
    "BumpStop",
    "PantographChain",
    "connection_matrix",
    "mean_contact_force_N",
    "natural_frequencies_Hz",
    "pantograph_chain",
    "pantograph_dof_count",
    "pantograph_matrices",
    "static_displacements_m",
    "uplift_force_for_mean",
]


@dataclass(frozen=True)
class BumpStop:
    """One-sided stop of connection ``connection``.

    Its force law: :func:`~ocl_sim.model.pantograph_laws.bump_stop_force_N`.
    """

    connection: int
    """Index of the connection (= of its upper stage) [-]."""
    gap_m: float
    """Free travel from the static working position before contact [m]."""
    stiffness_N_m: float
    """Stiffness in contact [N/m]."""
    direction: str
    """``"down"``: limits ``d_i < −gap``; ``"up"``: limits ``d_i > gap``."""


@dataclass(frozen=True)
class PantographChain:
    """A pantograph chain as arrays, for the dynamic solver (one entry per stage/connection)."""

    name: str
    mass_kg: NDArray[np.float64]
    """Lumped masses, head first [kg]."""
    stiffness_N_m: NDArray[np.float64]
    """Spring of each connection (stage ``i`` to ``i + 1``, the last to the roof) [N/m]."""
    damping_Ns_m: NDArray[np.float64]
    """Viscous damper of each connection [N·s/m]."""
    friction_N: NDArray[np.float64]
    """Friction saturation force of each connection [N]; 0 where none."""
    bump_stops: tuple[BumpStop, ...]
    """The nonlinear stops, by connection."""

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom (stages) [-]."""
        return int(self.mass_kg.size)

    @property
    def has_friction(self) -> bool:
        """Whether any connection carries a friction element."""
        return bool(np.any(self.friction_N > 0.0))


def pantograph_chain(spec: PantographSpec) -> PantographChain:
    """Arrays of a pantograph spec, head first (Figure A.4, Tables A.5, B.39, B.45).

    Parameters
    ----------
    spec
        The pantograph of the scenario.

    Returns
    -------
    PantographChain

    Raises
    ------
    ValueError
        For a transfer-function pantograph (6.2.4), which has no stages.
    """
    if spec.stages is None:
        raise ValueError(f"{spec.name!r} is a transfer function (6.2.4), not a lumped chain")
    stops = tuple(
        BumpStop(
            connection=i,
            gap_m=s.bump_stop.gap_m,
            stiffness_N_m=s.bump_stop.stiffness_N_m,
            direction=s.bump_stop.direction,
        )
        for i, s in enumerate(spec.stages)
        if s.bump_stop is not None
    )
    return PantographChain(
        name=spec.name,
        mass_kg=np.array([s.mass_kg for s in spec.stages], dtype=float),
        stiffness_N_m=np.array([s.stiffness_N_m for s in spec.stages], dtype=float),
        damping_Ns_m=np.array([s.damping_Ns_m for s in spec.stages], dtype=float),
        friction_N=np.array([s.friction_N or 0.0 for s in spec.stages], dtype=float),
        bump_stops=stops,
    )


def pantograph_dof_count(spec: PantographSpec) -> int:
    """Degrees of freedom the solver gives the pantograph: its stages, or the head and one state
    per zero of a transfer function (:mod:`ocl_sim.model.pantograph_tf`) [-]."""
    if spec.transfer_function is not None:
        return transfer_function_dof_count(spec.transfer_function)
    return len(spec.stages)


def connection_matrix(n_stages: int) -> NDArray[np.float64]:
    """Matrix ``B`` with ``d = B u``: relative displacement of each connection [-].

    Parameters
    ----------
    n_stages
        Number of stages ``n``.

    Returns
    -------
    ndarray, shape (n, n)
        Identity minus the first superdiagonal: ``d_i = u_i − u_{i+1}``, ``d_{n−1} = u_{n−1}``.
    """
    if n_stages < 1:
        raise ValueError("a chain needs at least one stage")
    return np.eye(n_stages) - np.eye(n_stages, k=1)


def pantograph_matrices(
    spec: PantographSpec,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Mass, damping and stiffness matrices of the linear chain (A.3: one vertical DOF per mass).

    Parameters
    ----------
    spec
        The pantograph.

    Returns
    -------
    M, C, K : ndarray, shape (n, n)
        ``M = diag(m)`` [kg], ``C = Bᵀ diag(c) B`` [N·s/m], ``K = Bᵀ diag(k) B`` [N/m]; DOF 0
        is the head, upwards positive. Friction and bump stops are not in them
        (:mod:`ocl_sim.model.pantograph_laws`). A transfer function (6.2.4): the matrices of
        its realisation, :func:`~ocl_sim.model.pantograph_tf.transfer_function_matrices`.
    """
    if spec.transfer_function is not None:
        return transfer_function_matrices(spec.transfer_function)
    chain = pantograph_chain(spec)
    B = connection_matrix(chain.n_dof)
    M = np.diag(chain.mass_kg)
    C = B.T @ np.diag(chain.damping_Ns_m) @ B
    K = B.T @ np.diag(chain.stiffness_N_m) @ B
    return M, C, K


def uplift_force_for_mean(
    spec: PantographSpec,
    mean_contact_force_N: float,
    *,
    gravity_m_s2: float = 0.0,
    roof_spring_extension_m: float = 0.0,
) -> float:
    """Static uplift force on the lowest stage giving a mean contact force ``F_m`` (Table 3).

    Parameters
    ----------
    spec
        The pantograph.
    mean_contact_force_N
        Target mean contact force ``F_m`` [N] (Table 3, B.39, B.45 or the aerodynamic law).
    gravity_m_s2
        Gravity applied by the solver to the pantograph masses [m/s²]; 0 when the weights are
        taken as part of the static force (the usual lumped-model convention).
    roof_spring_extension_m
        Extension of the roof spring at the static working position [m]: position of the lowest
        stage above the roof spring's neutral position. 0 (the default, recommended) puts the
        neutral position at the working height; the solver must then measure ``u`` from the
        static working position (:func:`static_displacements_m`).

    Returns
    -------
    float
        ``F_u = F_m + g Σm + k_{n−1} · extension`` [N], such that the chain is in static
        equilibrium with the contact force ``F_m``. A transfer function (6.2.4) has neither
        masses nor a roof spring of its own: ``F_m`` (gravity and extension must be 0).
    """
    if spec.transfer_function is not None:
        if gravity_m_s2 != 0.0 or roof_spring_extension_m != 0.0:
            raise ValueError("a transfer-function pantograph takes its weight in the static force")
        return float(mean_contact_force_N)
    chain = pantograph_chain(spec)
    return float(
        mean_contact_force_N
        + gravity_m_s2 * chain.mass_kg.sum()
        + chain.stiffness_N_m[-1] * roof_spring_extension_m
    )


def mean_contact_force_N(
    spec: PantographSpec,
    uplift_force_N: float,
    mean_lowest_stage_displacement_m: float,
    *,
    gravity_m_s2: float = 0.0,
) -> float:
    """Mean contact force implied by the uplift and the mean position of the lowest stage.

    From the sum of the equations of motion averaged over a bounded motion:
    ``⟨F_c⟩ = F_u − g Σm − k_{n−1} ⟨u_{n−1}⟩``, ``u_{n−1}`` measured from the roof spring's
    neutral position.

    Parameters
    ----------
    spec
        The pantograph.
    uplift_force_N
        Uplift force on the lowest stage [N].
    mean_lowest_stage_displacement_m
        Time average of ``u_{n−1}`` [m].
    gravity_m_s2
        As in :func:`uplift_force_for_mean`.

    Returns
    -------
    float
        Mean contact force [N].
    """
    chain = pantograph_chain(spec)
    return float(
        uplift_force_N
        - gravity_m_s2 * chain.mass_kg.sum()
        - chain.stiffness_N_m[-1] * mean_lowest_stage_displacement_m
    )


def static_displacements_m(
    spec: PantographSpec,
    uplift_force_N: float,
    contact_force_N: float,
    *,
    gravity_m_s2: float = 0.0,
) -> NDArray[np.float64]:
    """Static position of each stage under the uplift and a given contact force.

    Solves ``K u = F_u e_{n−1} − F_c e_0 − g m``. Where the roof has no spring (``k_{n−1} = 0``)
    the position of the chain is indeterminate; the lowest stage is then put at ``u = 0`` and
    the force balance ``F_u = F_c + g Σm`` is required.

    Parameters
    ----------
    spec
        The pantograph.
    uplift_force_N
        Uplift force on the lowest stage [N].
    contact_force_N
        Contact force on the head [N], positive pressing the head down.
    gravity_m_s2
        As in :func:`uplift_force_for_mean`.

    Returns
    -------
    ndarray, shape (n,)
        ``u`` [m], head first, relative to the roof spring's neutral position; for the uplift of
        :func:`uplift_force_for_mean` with ``F_c = F_m`` the lowest stage is at 0 and the head
        at ``−Σ_{i<n−1} (F_m + g Σ_{j≤i} m_j)/k_i`` (interstage springs compressed).
    """
    chain = pantograph_chain(spec)
    n = chain.n_dof
    load = -gravity_m_s2 * chain.mass_kg
    load[0] -= contact_force_N
    load[-1] += uplift_force_N
    # The force carried by connection i is the load of the stages above it (i included).
    carried_N = np.cumsum(load)
    k = chain.stiffness_N_m
    if k[-1] == 0.0:
        if not np.isclose(carried_N[-1], 0.0, atol=1e-9 * max(1.0, abs(uplift_force_N))):
            raise ValueError(
                "no roof spring: static equilibrium needs F_u = F_c + g·Σm "
                f"(unbalanced by {carried_N[-1]:.6g} N)"
            )
        carried_N[-1] = 0.0
        k = k.copy()
        k[-1] = 1.0  # gauge: lowest stage at its reference position
    if np.any(k[:-1] == 0.0):
        raise ValueError("an interstage connection without a spring has no static position")
    # d_i = carried_i / k_i, and u_i = Σ_{j≥i} d_j.
    d = carried_N / k
    return np.cumsum(d[::-1])[::-1][:n]


def natural_frequencies_Hz(
    spec: PantographSpec, contact_stiffness_N_m: float | None = None
) -> NDArray[np.float64]:
    """Undamped natural frequencies of the chain (6.2, A.3) [Hz].

    Parameters
    ----------
    spec
        The pantograph.
    contact_stiffness_N_m
        ``None``: the free chain (head free, lowest stage on the roof spring). Given: the head on
        a spring of that stiffness to ground (e.g. a rigid wire through a penalty contact).

    Returns
    -------
    ndarray, shape (n,)
        ``ω/(2π)`` of ``K φ = ω² M φ``, ascending; a rigid-body mode (no roof spring) gives 0.
        A transfer function (6.2.4): ``|p|/(2π)`` of its oscillatory poles
        (:func:`~ocl_sim.model.pantograph_tf.natural_frequencies_tf_Hz`; damped).
    """
    if spec.transfer_function is not None:
        return natural_frequencies_tf_Hz(spec.transfer_function, contact_stiffness_N_m)
    M, _, K = pantograph_matrices(spec)
    if contact_stiffness_N_m is not None:
        if contact_stiffness_N_m < 0.0:
            raise ValueError("contact stiffness must be non-negative")
        K = K.copy()
        K[0, 0] += contact_stiffness_N_m
    omega2 = linalg.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(omega2, 0.0, None)) / (2.0 * np.pi)
