"""Initial static equilibrium of the overhead contact line (linear limit of form finding).

Two ways to find it (EN 50318:2018, 7.3 and Annex B.1):

* ``design_heights``: the contact-wire heights at the droppers and steady arms are the design
  heights (support height minus pre-sag). The contact wire under its tension and the weights
  is solved with those heights prescribed; the reactions there are the dropper tensions and the
  steady arms' static forces. The messenger (and stitch) wires are then loaded by their weights
  and those dropper tensions, with the messenger held at its support heights (the design height
  of a sprung support is its loaded height). Dropper length = upper-wire height − contact-wire
  height at the dropper. Dropper masses depend on their lengths, so this is repeated until the
  lengths no longer change.
* ``dropper_lengths``: the lengths are given; the coupled system of all wires with the
  constraints ``w_upper − w_lower = L_i`` (dropper tensions are the Lagrange multipliers) and
  the contact wire held at its support heights by the steady arms is solved as one sparse KKT
  system. A dropper whose multiplier would be a compression (a given length longer than the
  wires' distance, e.g. next to an anchor or in an overlap) is slack (Table A.1: compression
  stiffness 0): it is dropped from the constraints, carries ``k_c·(w_upper − w_lower − L)``
  (zero in Annex A), and the set of slack droppers is found by an active-set iteration (a
  slack dropper that the wires would stretch beyond its length is taut again).

Heights are absolute [m]; the wires' tensions are constant (A.2.1) and the equilibrium is the
solution of the linear string–beam equations ``K w = f``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from ocl_sim.model.components import rest_inclination_rad
from ocl_sim.model.model import Model
from ocl_sim.solve.prescribed import solve_prescribed

__all__ = ["Equilibrium", "slack_at_rest_force_N", "solve_equilibrium"]

#: Dropper-length change [m] below which the dropper-mass iteration stops.
LENGTH_TOLERANCE_M = 1e-9
MAX_MASS_ITERATIONS = 20
#: Bound of the slack-dropper active-set iteration of ``dropper_lengths`` form finding.
MAX_SLACK_ITERATIONS = 50


@dataclass(frozen=True, eq=False)
class Equilibrium:
    """Static equilibrium.

    Attributes
    ----------
    w_m
        Global vector: heights [m] on ``w`` DOFs, slopes [rad] on ``θ`` DOFs.
    dropper_tension_N
        Tension of each dropper [N] (its spring force; the dropper's own weight is lumped at
        its ends). A slack dropper carries ``k_c·e`` (``e < 0`` its elongation, 0 in Annex A).
    dropper_length_m
        ``w_upper − w_lower`` at each dropper [m].
    steady_arm_force_N
        Vertical force of each steady arm on its contact wire [N], upwards positive.
    messenger_support_force_N
        Vertical force of each messenger support on the messenger [N], upwards positive.
    model
        The model with the dropper masses of ``dropper_length_m`` (see
        :meth:`Model.with_dropper_lengths`).
    dropper_gap_m
        How much shorter than its length the distance of a slack dropper's ends is [m]
        (0 for a taut dropper); ``None`` means no dropper is slack.
    """

    w_m: NDArray[np.float64]
    dropper_tension_N: NDArray[np.float64]
    dropper_length_m: NDArray[np.float64]
    steady_arm_force_N: NDArray[np.float64]
    messenger_support_force_N: NDArray[np.float64]
    model: Model
    dropper_gap_m: NDArray[np.float64] | None = None

    @property
    def dropper_reference_tension_N(self) -> NDArray[np.float64]:
        """``k_t·e`` of each dropper at rest [N]: its tension, or ``−k_t·gap`` if slack.

        The dynamic and uplift solvers count a dropper's force from this value: a dropper is
        slack while ``k_t·e`` stays negative (:mod:`ocl_sim.solve.dynamic`).
        """
        if self.dropper_gap_m is None:
            return self.dropper_tension_N
        slack = self.dropper_gap_m > 0.0
        kt = self.model.droppers.stiffness_tension_N_m
        return np.where(slack, -kt * self.dropper_gap_m, self.dropper_tension_N)


def _wire_dofs(model: Model, roles: tuple[str, ...]) -> NDArray[np.intp]:
    parts = [np.concatenate([w.dof_w, w.dof_theta]) for w in model.wires if w.role in roles]
    return np.unique(np.concatenate(parts)) if parts else np.zeros(0, dtype=np.intp)


def _anchor_subset(model: Model, roles: tuple[str, ...]):
    a = model.anchors
    keep = np.array([model.wires[i].role in roles for i in a.wire], dtype=bool)
    return a.dof[keep], a.height_m[keep]


def _design_heights_once(model: Model):
    d, sa, ms = model.droppers, model.steady_arms, model.messenger_supports
    if np.any(~np.isfinite(d.design_cw_height_m)):
        bad = d.x_m[~np.isfinite(d.design_cw_height_m)]
        raise ValueError(f"design_heights form finding: no contact-wire height at x = {bad} m")
    K, f = model.K_wires, model.f_gravity_N
    # 1. contact wires with heights prescribed at droppers and steady arms.
    a_dof, a_h = _anchor_subset(model, ("contact",))
    p = np.concatenate([a_dof, sa.dof, d.lower_dof])
    v = np.concatenate([a_h, model.supports.cw_height_m[sa.support], d.design_cw_height_m])
    u_cw, r_cw = solve_prescribed(K, f, _wire_dofs(model, ("contact",)), p, v)
    n_a, n_s = a_dof.size, sa.dof.size
    sa_force = r_cw[n_a : n_a + n_s]
    tension = r_cw[n_a + n_s :]
    # 2. messenger and stitch wires loaded by gravity and the dropper tensions.
    f_up = f.copy()
    np.add.at(f_up, d.upper_dof, -tension)
    a_dof, a_h = _anchor_subset(model, ("messenger",))
    p = np.concatenate([a_dof, ms.dof])
    v = np.concatenate([a_h, ms.height_m])
    u_up, r_up = solve_prescribed(K, f_up, _wire_dofs(model, ("messenger", "stitch")), p, v)
    w = u_cw + u_up
    return w, tension, sa_force, r_up[a_dof.size :]


def _solve_design_heights(model: Model) -> Equilibrium:
    for _ in range(MAX_MASS_ITERATIONS):
        w, tension, sa_force, ms_force = _design_heights_once(model)
        length = w[model.droppers.upper_dof] - w[model.droppers.lower_dof]
        change = np.max(np.abs(length - model.dropper_mass_length_m), initial=0.0)
        model = model.with_dropper_lengths(length)
        if change < LENGTH_TOLERANCE_M:
            break
    else:
        raise RuntimeError("dropper-mass iteration of the initial equilibrium did not converge")
    return Equilibrium(w, tension, length, sa_force, ms_force, model)


def _solve_dropper_lengths(model: Model) -> Equilibrium:
    d, sa, ms, a = model.droppers, model.steady_arms, model.messenger_supports, model.anchors
    L = d.length_m
    if np.any(~np.isfinite(L)):
        bad = d.x_m[~np.isfinite(L)]
        raise ValueError(f"dropper_lengths form finding: no length at x = {bad} m")
    model = model.with_dropper_lengths(L)
    K, f = model.K_wires.tocsr(), model.f_gravity_N
    B = model.dropper_matrix.tocsr()
    p = np.concatenate([a.dof, sa.dof, ms.dof])
    v = np.concatenate([a.height_m, model.supports.cw_height_m[sa.support], ms.height_m])
    if np.unique(p).size != p.size:
        raise ValueError("a DOF is held twice (anchor, steady arm or messenger support)")
    is_p = np.zeros(model.n_dof, dtype=bool)
    is_p[p] = True
    free = np.flatnonzero(~is_p)
    kc = d.stiffness_compression_N_m
    can_slack = kc < d.stiffness_tension_N_m
    taut = np.ones(d.count, dtype=bool)
    for _ in range(MAX_SLACK_ITERATIONS):
        w, tension = _dropper_lengths_once(K, f, B, L, p, v, free, taut, kc)
        elong = B.T @ w - L
        new_taut = taut.copy()
        new_taut[taut & can_slack & (tension < 0.0)] = False
        new_taut[~taut & (elong > 0.0)] = True
        if np.array_equal(new_taut, taut):
            break
        taut = new_taut
    else:
        raise RuntimeError("slack-dropper iteration of the initial equilibrium did not converge")
    reaction = K @ w + B @ tension - f
    gap = None if taut.all() else np.where(taut, 0.0, np.maximum(-elong, 0.0))
    return Equilibrium(
        w, tension, L.copy(), reaction[sa.dof], reaction[ms.dof], model, dropper_gap_m=gap
    )


def _dropper_lengths_once(K, f, B, L, p, v, free, taut, kc):
    """Heights and dropper forces with the taut droppers as length constraints.

    The slack droppers are springs of stiffness ``k_c`` about their length ``L`` (force
    ``k_c·(w_upper − w_lower − L)``, zero in Annex A).
    """
    Bt, Bs = B[:, taut], B[:, ~taut]
    Ks = K + (Bs @ sp.diags(kc[~taut]) @ Bs.T) if Bs.shape[1] else K
    fs = f + Bs @ (kc[~taut] * L[~taut]) if Bs.shape[1] else f
    Ks = Ks.tocsr()
    Bf, Bp = Bt[free], Bt[p]
    kkt = sp.bmat([[Ks[free][:, free], Bf], [Bf.T, None]], format="csc")
    rhs = np.concatenate([fs[free] - Ks[free][:, p] @ v, L[taut] - Bp.T @ v])
    sol = spla.splu(kkt).solve(rhs)
    w = np.zeros(K.shape[0])
    w[p] = v
    w[free] = sol[: free.size]
    tension = np.empty(L.size)
    tension[taut] = sol[free.size :]
    tension[~taut] = kc[~taut] * (Bs.T @ w - L[~taut])
    return w, tension


def slack_at_rest_force_N(
    reference_tension_N: NDArray[np.float64],
    stiffness_tension_N_m: NDArray[np.float64],
    stiffness_compression_N_m: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Pair force ``c`` on the ends of each dropper slack at rest that keeps the rest state.

    The uplift and dynamic solvers count a slack dropper's force as a correction
    ``λ = (1 − ρ)·T`` of the all-taut stiffness (``ρ = k_c/k_t``, ``T = R + k_t·δ``). A dropper
    slack at rest (``R = −k_t·gap < 0``, :attr:`Equilibrium.dropper_reference_tension_N`) would
    then carry ``λ = (1 − ρ)·R`` at rest; the constant load ``c·(e_upper − e_lower)`` with
    ``c = −(1 − ρ)·R`` cancels it. Zero for every other dropper (and for droppers as stiff in
    compression as in tension, which never slacken).

    Returns
    -------
    ndarray
        ``c`` per dropper [N], ``≥ 0``.
    """
    R = np.asarray(reference_tension_N, dtype=float)
    rho = stiffness_compression_N_m / stiffness_tension_N_m
    return np.where((rho < 1.0) & (R < 0.0), -(1.0 - rho) * R, 0.0)


def _at_rest_inclination(eq: Equilibrium) -> Equilibrium:
    """The equilibrium with its model's steady-arm stiffness at the arms' rest inclination.

    Where the data give no inclination, the hinged arm's moment equilibrium fixes it:
    ``tan α = V/H`` with ``V`` the arm's vertical force at rest (A.2.2, A.2.3: the hinge is a
    fixed point; :func:`~ocl_sim.model.components.rest_inclination_rad`). The arms' DOFs are
    held in the equilibrium, so their stiffness does not change it.
    """
    sa = eq.model.steady_arms
    if sa.dof.size == 0:
        return eq
    alpha = np.where(
        np.isfinite(sa.inclination_given_rad),
        sa.inclination_given_rad,
        rest_inclination_rad(eq.steady_arm_force_N, sa.registration_force_N),
    )
    return replace(eq, model=eq.model.with_steady_arm_inclination(alpha))


def _solve_elastic_supports(model: Model) -> Equilibrium:
    """A rigid rail: ``(K_w + K_s) w = f_g + K_w w₀ + K_s h`` — the beam of stress-free shape
    ``w₀`` under its weight on support springs whose fixing points are at the supports' heights
    ``h`` (source 004 section 4: "gravity … to reproduce the presag"). The supports' forces
    ``k (h − w)`` are returned as the steady-arm forces (:mod:`ocl_sim.model.rail`)."""
    if model.stress_free_w_m is None:
        raise ValueError("form finding elastic_supports needs the model's stress-free shape")
    sa = model.steady_arms
    h = np.zeros(model.n_dof)
    np.add.at(h, sa.dof, sa.stiffness_N_m * model.supports.cw_height_m[sa.support])
    K = (model.K_wires + model.K_supports).tocsc()
    rhs = model.f_gravity_N + model.K_wires @ model.stress_free_w_m + h
    w = spla.spsolve(K, rhs)
    force = sa.stiffness_N_m * (model.supports.cw_height_m[sa.support] - w[sa.dof])
    empty = np.empty(0)
    return Equilibrium(
        w_m=w,
        dropper_tension_N=empty,
        dropper_length_m=empty.copy(),
        steady_arm_force_N=force,
        messenger_support_force_N=empty.copy(),
        model=model,
    )


_SOLVERS = {
    "design_heights": _solve_design_heights,
    "dropper_lengths": _solve_dropper_lengths,
    "elastic_supports": _solve_elastic_supports,
}


def solve_equilibrium(model: Model) -> Equilibrium:
    """Initial static equilibrium by the model's form-finding mode.

    Parameters
    ----------
    model
        Compiled model; ``model.form_finding`` selects ``design_heights`` or
        ``dropper_lengths`` (see the module docstring).

    Returns
    -------
    Equilibrium
        Heights, dropper tensions and lengths, steady-arm and messenger-support forces.

    Raises
    ------
    ValueError
        If the data the mode needs are missing.
    RuntimeError
        If, with ``design_heights``, a dropper ends up in compression (the design geometry
        cannot hang from its droppers).
    """
    if model.form_finding == "elastic_supports":
        return _solve_elastic_supports(model)
    eq = _at_rest_inclination(_SOLVERS[model.form_finding](model))
    if eq.dropper_gap_m is not None:
        return eq
    slack = eq.dropper_tension_N <= 0.0
    if model.form_finding == "design_heights" and np.any(slack):
        hint = (
            ""
            if model.defects is None
            else " (or reduce catenary.defects.cw_height_droppers_mm: "
            "a wire in tension cannot follow independent height errors from dropper to dropper, "
            "docs/realistic_lines.md)"
        )
        raise RuntimeError(
            f"droppers at x = {model.droppers.x_m[slack]} m are in compression in the initial "
            f"equilibrium; check the design heights or dropper lengths{hint}"
        )
    return eq
