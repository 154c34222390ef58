"""Force laws of the nonlinear connections of a pantograph chain (EN 50318:2018, A.3, Table 2).

A connection ``i`` joins stage ``i`` to stage ``i + 1`` (the last to the roof), conventions of
:mod:`ocl_sim.model.pantograph`; each law gives the force on the upper stage of the connection
(the lower stage gets its opposite): regularised and set-valued Coulomb friction
(``StageSpec.friction_N``) and the one-sided spring of a bump stop
(:class:`~ocl_sim.model.pantograph.BumpStop`). The dynamic solver resolves them exactly in each
step (:mod:`ocl_sim.solve.chain`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["bump_stop_force_N", "friction_force_N", "friction_force_stick_N"]


def friction_force_N(
    relative_velocity_m_s: ArrayLike,
    friction_N: ArrayLike,
    *,
    regularisation_velocity_m_s: float,
) -> NDArray[np.float64]:
    """Regularised Coulomb friction of a connection, acting on its upper stage [N].

    ``f = −F_f tanh(v/v_ε)``: a smooth, single-valued approximation of the set-valued law
    ``f = −F_f sign(v)`` for ``v ≠ 0``, ``f ∈ [−F_f, F_f]`` for ``v = 0`` (stick); it tends to it
    as ``v_ε → 0``. ``v_ε`` is a solver setting (not from the standard): it must be small
    against the relative velocities of the motion, and its tangent stiffness ``F_f/v_ε`` acts as
    a damper, so the time step must resolve it. The lower stage gets ``−f``.

    Parameters
    ----------
    relative_velocity_m_s
        ``v = u̇_i − u̇_{i+1}`` (``u̇_{n−1}`` for the roof connection) [m/s].
    friction_N
        Saturation force ``F_f`` [N] (``StageSpec.friction_N``).
    regularisation_velocity_m_s
        ``v_ε > 0`` [m/s].

    Returns
    -------
    ndarray
        Force on the upper stage [N].
    """
    if not regularisation_velocity_m_s > 0.0:
        raise ValueError("the regularisation velocity must be positive")
    v = np.asarray(relative_velocity_m_s, dtype=float)
    return -np.asarray(friction_N, dtype=float) * np.tanh(v / regularisation_velocity_m_s)


def friction_force_stick_N(
    relative_velocity_m_s: ArrayLike,
    friction_N: ArrayLike,
    stick_force_N: ArrayLike,
) -> NDArray[np.float64]:
    """Set-valued Coulomb friction resolved for an implicit (active-set) solver [N].

    Sliding (``v ≠ 0``): ``−F_f sign(v)``. Sticking (``v = 0``): the force that keeps the
    connection stuck, ``stick_force_N``, as long as ``|·| ≤ F_f``, else saturated at ``±F_f``
    (then the connection starts to slide). The solver computes ``stick_force_N`` from the
    equations with the connection locked.

    Parameters
    ----------
    relative_velocity_m_s
        ``v`` [m/s]; exactly 0 means stuck.
    friction_N
        Saturation force ``F_f`` [N].
    stick_force_N
        Force on the upper stage needed to keep ``v = 0`` [N].

    Returns
    -------
    ndarray
        Force on the upper stage [N].
    """
    v = np.asarray(relative_velocity_m_s, dtype=float)
    limit = np.asarray(friction_N, dtype=float)
    stuck = np.clip(np.asarray(stick_force_N, dtype=float), -limit, limit)
    return np.where(v == 0.0, stuck, -limit * np.sign(v))


def bump_stop_force_N(
    relative_displacement_m: ArrayLike,
    gap_m: float,
    stiffness_N_m: float,
    direction: str = "down",
) -> NDArray[np.float64]:
    """One-sided spring of a bump stop, acting on the upper stage of its connection [N].

    Parameters
    ----------
    relative_displacement_m
        ``d = u_i − u_{i+1}`` measured from the static working position [m].
    gap_m
        Free travel ``g`` before contact [m].
    stiffness_N_m
        Stiffness ``k_b`` in contact [N/m].
    direction
        ``"down"``: the stop limits the upper stage moving down, ``f = k_b max(0, −d − g)``
        (pushes up); ``"up"``: it limits moving up, ``f = −k_b max(0, d − g)``.

    Returns
    -------
    ndarray
        Force on the upper stage [N]; the lower stage gets ``−f``.
    """
    d = np.asarray(relative_displacement_m, dtype=float)
    if direction == "down":
        return stiffness_N_m * np.maximum(0.0, -d - gap_m)
    if direction == "up":
        return -stiffness_N_m * np.maximum(0.0, d - gap_m)
    raise ValueError(f"direction must be 'up' or 'down', got {direction!r}")
