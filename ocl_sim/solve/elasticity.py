"""Static uplift of the contact wire(s) about the equilibrium, with tension-only droppers.

The elasticity of the overhead contact line (EN 50318:2018, 7.3; Tables A.2–A.4: "a constant
vertical force of 200 N"; Table B.46: "applying an uplift of 100 mm") is the uplift of the
contact wire at a point divided by the vertical force applied there.

Perturbation model (docs/static.md §4): the wires' stiffness about the equilibrium, every dropper
a spring ``k_t`` in tension, the messenger supports fixed or sprung, the wire ends anchored, and
the steady arms without vertical stiffness (their static force stays what it was). A dropper of
static tension ``R`` whose elongation changes by ``δ`` carries ``R + k_t·δ`` while that is
positive; otherwise it is slack and carries ``k_c·(R/k_t + δ)`` (``k_c`` the compression
stiffness, 0 in Annex A). The set of slack droppers is found by an active-set iteration; each
trial set is solved exactly with the single factorisation of the all-taut stiffness and a
Sherman–Morrison–Woodbury correction of rank = number of slack droppers.

Several contact wires under one pantograph (twin contact wires, Table A.4) are pushed by a rigid
contact strip: they rise by the same amount and share the force (a wire whose share would be
negative loses contact).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from ocl_sim.model.elements import hermite_shape
from ocl_sim.model.mesh import locate
from ocl_sim.model.model import Model
from ocl_sim.solve.banded import BandedCholesky
from ocl_sim.solve.equilibrium import slack_at_rest_force_N
from ocl_sim.solve.line_system import chainage_of_dofs

__all__ = ["PerturbationSolver", "Uplift"]

MAX_ACTIVE_SET_ITERATIONS = 200
#: Right-hand sides per solve in :meth:`PerturbationSolver.contact_responses`.
RESPONSE_CHUNK = 8
#: Dropper force [N] below which a dropper counts as slack (guards against round-off flips).
SLACK_TOLERANCE_N = 1e-9
#: Half-bandwidth in the chainage numbering above which the taut stiffness is factorised by
#: SuperLU instead of the banded Cholesky factor (:class:`StaticFactor`).
MAX_BAND = 64


class StaticFactor:
    """``K⁻¹ b`` of the taut stiffness on the free DOFs: one factorisation, many solves.

    Numbered by chainage (all wires interleaved, :func:`~ocl_sim.solve.line_system.
    chainage_of_dofs`) the stiffness is banded with a half-bandwidth of a few DOFs, and LAPACK's
    banded Cholesky (:class:`~ocl_sim.solve.banded.BandedCholesky`) solves it in ``O(n·kd)``:
    ≈ 5 times faster per right-hand side than SuperLU on the model's numbering
    (docs/benchmarks.md, "The elasticity on the banded factor"). Where the numbered band is
    wider than :data:`MAX_BAND` or the matrix is not positive definite, SuperLU as before; the
    two agree to round-off.
    """

    def __init__(self, K: sp.spmatrix, x_m: NDArray[np.float64]) -> None:
        self.perm = np.argsort(x_m, kind="stable")
        self._banded: BandedCholesky | None = None
        self._lu = None
        Kp = sp.coo_matrix(sp.csr_matrix(K)[self.perm][:, self.perm])
        band = int(np.max(np.abs(Kp.row - Kp.col), initial=0))
        if band <= MAX_BAND:
            try:
                self._banded = BandedCholesky(Kp)
            except np.linalg.LinAlgError:
                self._banded = None
        if self._banded is None:
            self._lu = spla.splu(sp.csc_matrix(K))

    def solve(self, b: NDArray[np.float64]) -> NDArray[np.float64]:
        """``K⁻¹ b`` (``b`` of shape ``(n,)`` or ``(n, k)``)."""
        if self._banded is None:
            return self._lu.solve(b)
        x = np.empty_like(b, dtype=float)
        x[self.perm] = self._banded.solve(np.asarray(b, dtype=float)[self.perm])
        return x


@dataclass(frozen=True, eq=False)
class Uplift:
    """Result of one static uplift.

    Attributes
    ----------
    force_N
        Total vertical force applied [N].
    uplift_m
        Uplift of the contact point [m] (common to all contact wires in contact).
    contact_force_N
        Share of the force on each contact wire [N].
    slack
        Indices of the slack droppers.
    u_m
        Global displacement vector about the equilibrium [m, rad].
    dropper_force_N
        Total force in each dropper [N].
    iterations
        Active-set iterations used.
    """

    force_N: float
    uplift_m: float
    contact_force_N: NDArray[np.float64]
    slack: NDArray[np.intp]
    u_m: NDArray[np.float64]
    dropper_force_N: NDArray[np.float64]
    iterations: int

    @property
    def elasticity_mm_N(self) -> float:
        """Uplift per force [mm/N]."""
        return 1e3 * self.uplift_m / self.force_N


class PerturbationSolver:
    """Static perturbation solver about an equilibrium: one factorisation, many load points.

    Parameters
    ----------
    model
        Compiled model.
    dropper_tension_N
        Static dropper tensions ``R`` of the equilibrium [N]; ``−k_t·gap`` for a dropper slack
        at rest (:attr:`~ocl_sim.solve.equilibrium.Equilibrium.dropper_reference_tension_N`).
    """

    def __init__(self, model: Model, dropper_tension_N: NDArray[np.float64]) -> None:
        self.model = model
        self.free = model.free_dofs
        self._pos = np.full(model.n_dof, -1, dtype=np.intp)
        self._pos[self.free] = np.arange(self.free.size)
        K = model.K.tocsr()[self.free][:, self.free]
        self._lu = StaticFactor(K, chainage_of_dofs(model)[self.free])
        d = model.droppers
        # free-DOF position of each dropper end; a fixed end points at an appended zero
        n_free = self.free.size
        self._pu = np.where(self._pos[d.upper_dof] >= 0, self._pos[d.upper_dof], n_free)
        self._pl = np.where(self._pos[d.lower_dof] >= 0, self._pos[d.lower_dof], n_free)
        self.kt = d.stiffness_tension_N_m
        self.kc = d.stiffness_compression_N_m
        self.R = np.asarray(dropper_tension_N, dtype=float)
        if np.any(self.kc >= self.kt):
            raise ValueError("dropper compression stiffness must be below the tension stiffness")
        self._columns: dict[int, NDArray[np.float64]] = {}
        # droppers slack at rest (R = −k_t·gap < 0): slack from the start, and a constant load
        # cancels their correction at rest (as in ocl_sim.solve.dynamic)
        self._slack_hint = np.flatnonzero(self.R < 0.0)
        c = slack_at_rest_force_N(self.R, self.kt, self.kc)
        self._rest = None
        if np.any(c):
            load = np.zeros(n_free + 1)
            np.add.at(load, self._pu, c)
            np.add.at(load, self._pl, -c)
            self._rest = self.solve(load[:-1])

    # -- building blocks -------------------------------------------------------------------
    def solve(self, rhs_free: NDArray[np.float64]) -> NDArray[np.float64]:
        """``K⁻¹ rhs`` on the free DOFs with every dropper taut."""
        return self._lu.solve(rhs_free)

    def elongation(self, u_free: NDArray[np.float64], droppers=None) -> NDArray[np.float64]:
        """``Bᵀu``: change of length of the droppers (all, or those indexed) [m].

        ``u_free`` may have several columns.
        """
        pu = self._pu if droppers is None else self._pu[droppers]
        pl = self._pl if droppers is None else self._pl[droppers]
        padded = np.concatenate([u_free, np.zeros((1,) + u_free.shape[1:])])
        return padded[pu] - padded[pl]

    def _column(self, i: int) -> NDArray[np.float64]:
        col = self._columns.get(i)
        if col is None:
            b = np.zeros(self.free.size + 1)
            b[self._pu[i]] += 1.0
            b[self._pl[i]] -= 1.0
            col = self.solve(b[:-1])
            self._columns[i] = col
        return col

    def _contact(self, wire: int, x_m: float) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
        w = self.model.wires[wire]
        e, xi = locate(w.x_m, x_m)
        N = hermite_shape(xi, w.x_m[e + 1] - w.x_m[e])
        pos = self._pos[w.element_dofs[e]]
        keep = pos >= 0
        return pos[keep], N[keep]

    def contact_vector(self, wire: int, x_m: float) -> NDArray[np.float64]:
        """Free-DOF vector ``c`` with ``cᵀu`` = displacement of ``wire`` at ``x_m``.

        ``F·c`` is also the consistent nodal load of a vertical point force ``F`` there.
        """
        idx, vals = self._contact(wire, x_m)
        c = np.zeros(self.free.size)
        np.add.at(c, idx, vals)
        return c

    def full(self, u_free: NDArray[np.float64]) -> NDArray[np.float64]:
        """Scatter a free-DOF vector into a global one (zeros on fixed DOFs)."""
        u = np.zeros(self.model.n_dof)
        u[self.free] = u_free
        return u

    def contact_responses(
        self, contacts: Sequence[tuple[int, float]], chunk: int = RESPONSE_CHUNK
    ) -> NDArray[np.float64]:
        """``K⁻¹c`` of many contacts at once (columns), ``chunk`` right-hand sides a solve.

        One triangular solve with many right-hand sides is much faster than as many solves of
        one; the result is the same (:meth:`uplift`'s ``responses``).
        """
        out = np.empty((self.free.size, len(contacts)))
        for a in range(0, len(contacts), chunk):
            part = contacts[a : a + chunk]
            C = np.stack([self.contact_vector(wi, x) for wi, x in part], axis=1)
            out[:, a : a + len(part)] = self._lu.solve(C)
        return out

    # -- the uplift ------------------------------------------------------------------------
    def uplift(
        self,
        contacts: Sequence[tuple[int, float]],
        *,
        force_N: float | None = None,
        uplift_m: float | None = None,
        responses: NDArray[np.float64] | None = None,
    ) -> Uplift:
        """Static uplift by a vertical force at a contact point, with slack droppers.

        Give exactly one of ``force_N`` (Tables A.2–A.4: 200 N) or ``uplift_m`` (Table B.46:
        the force that lifts the point by 100 mm is sought).

        Parameters
        ----------
        contacts
            ``(wire index, x_m)`` of each contact wire under the pantograph at this point.
        force_N
            Total upward force [N].
        uplift_m
            Target uplift [m].
        responses
            ``K⁻¹c`` of each contact (columns, in the order of ``contacts``) where already
            solved (:meth:`contact_responses`); solved here if not given.

        Returns
        -------
        Uplift
        """
        if (force_N is None) == (uplift_m is None):
            raise ValueError("give exactly one of force_N and uplift_m")
        sparse_c = [self._contact(wi, x) for wi, x in contacts]
        if responses is None:
            Y = np.stack([self.solve(self.contact_vector(wi, x)) for wi, x in contacts], axis=1)
        else:
            Y = np.asarray(responses, dtype=float).reshape(self.free.size, len(contacts))
        n_c = Y.shape[1]

        def at_contacts(V: NDArray[np.float64]) -> NDArray[np.float64]:
            return np.stack([vals @ V[idx] for idx, vals in sparse_c])

        in_contact = np.ones(n_c, dtype=bool)
        slack = self._slack_hint.copy()
        for iteration in range(1, MAX_ACTIVE_SET_ITERATIONS + 1):
            iterations = iteration
            V, v0 = self._with_slack(slack, Y)
            f, U = _contact_forces(at_contacts(V), at_contacts(v0), in_contact, force_N, uplift_m)
            u = V @ f + v0
            tension = self.R + self.kt * self.elongation(u)
            new_slack = np.flatnonzero(tension < -SLACK_TOLERANCE_N)
            lost = in_contact & (f < 0.0)
            if np.array_equal(new_slack, slack) and not lost.any():
                break
            in_contact &= ~lost
            if not in_contact.any():
                raise RuntimeError("the force pulls every contact wire downwards")
            slack = new_slack
        else:
            raise RuntimeError("slack-dropper active set did not converge")
        self._slack_hint = slack
        dropper_force = np.where(
            tension >= -SLACK_TOLERANCE_N, tension, self.kc * tension / self.kt
        )
        return Uplift(
            force_N=float(f.sum()),
            uplift_m=float(U),
            contact_force_N=f,
            slack=slack,
            u_m=self.full(u),
            dropper_force_N=dropper_force,
            iterations=iterations,
        )

    def _with_slack(
        self, slack: NDArray[np.intp], Y: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Responses to the contact loads and to the slack droppers' released tension.

        With ``S`` slack, the stiffness is ``K + B_S D B_Sᵀ`` (``D = k_c − k_t``) and the slack
        droppers add the load ``−B_S ρ`` with ``ρ = (k_c/k_t − 1)·R``; droppers slack at rest
        add the constant load that cancels theirs at rest. Woodbury:
        ``A⁻¹ = K⁻¹ − W (D⁻¹ + B_Sᵀ W)⁻¹ Wᵀ`` with ``W = K⁻¹ B_S``.
        """
        rest = np.zeros(Y.shape[0]) if self._rest is None else self._rest
        if slack.size == 0:
            return Y, rest
        W = np.stack([self._column(int(i)) for i in slack], axis=1)
        Dinv = 1.0 / (self.kc[slack] - self.kt[slack])
        cap = np.diag(Dinv) + self.elongation(W, slack)
        rho = (self.kc[slack] / self.kt[slack] - 1.0) * self.R[slack]
        Kinv_load = rest - W @ rho
        rhs = np.column_stack([self.elongation(Y, slack), self.elongation(Kinv_load, slack)])
        corr = W @ np.linalg.solve(cap, rhs)
        V = Y - corr[:, :-1]
        v0 = Kinv_load - corr[:, -1]
        return V, v0


def _contact_forces(
    G: NDArray[np.float64],
    g0: NDArray[np.float64],
    in_contact: NDArray[np.bool_],
    force_N: float | None,
    uplift_m: float | None,
) -> tuple[NDArray[np.float64], float]:
    """Forces on the contact wires of a rigid strip: equal uplift ``U``, total ``F``.

    ``u_j = Σ_k G_jk f_k + g0_j = U`` for the wires in contact, ``f_j = 0`` for the others, and
    ``Σ f = F`` (given force) or ``U`` given.
    """
    n = G.shape[0]
    a = np.flatnonzero(in_contact)
    f = np.zeros(n)
    Ga = G[np.ix_(a, a)]
    if force_N is not None:
        m = a.size
        A = np.zeros((m + 1, m + 1))
        A[:m, :m] = Ga
        A[:m, m] = -1.0
        A[m, :m] = 1.0
        sol = np.linalg.solve(A, np.concatenate([-g0[a], [force_N]]))
        f[a] = sol[:m]
        return f, float(sol[m])
    f[a] = np.linalg.solve(Ga, uplift_m - g0[a])
    return f, float(uplift_m)
