"""Natural frequencies and mode shapes of the line about its static equilibrium (modal analysis).

The linear line of the dynamic solver — wires, taut droppers, supports and the steady arms'
registration stiffness, the masses of the equilibrium's model — without pantographs:
``K φ = ω² M φ`` on the free DOFs, by shift-invert Lanczos (``scipy.sparse.linalg.eigsh``)
about 0, which gives the lowest modes. ``ocl modes SCENARIO`` prints them; each mode is
described by where its kinetic energy is (contact, messenger or stitch wires) and by the
chainage of its largest contact-wire displacement.

:func:`modes_below` counts the modes below a frequency without computing them (a Sturm count),
the size a modal basis of the line would have (docs/benchmarks.md, "The floor of a step").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import NDArray

from ocl_sim.model.model import Model
from ocl_sim.solve.line_system import chainage_of_dofs

__all__ = ["LineModes", "line_modes", "modes_below", "MAX_MODES"]

#: Most modes one call computes (a 1.5 km wire line has about a thousand below 20 Hz).
MAX_MODES = 500


@dataclass(frozen=True, eq=False)
class LineModes:
    """The lowest natural modes of a line.

    Attributes
    ----------
    frequency_Hz
        Natural frequencies ``ω/(2π)``, ascending [Hz], shape ``(n,)``.
    shapes
        Mode shapes on the model's global DOFs (0 on fixed DOFs), mass-normalised
        (``φᵀ M φ = 1``), shape ``(n_dof, n)``.
    energy_share
        Share of each mode's kinetic energy ``½ φᵀ M φ ω²`` on the DOFs of each wire role, by
        role (``"contact"``, ``"messenger"``, ``"stitch"``), each of shape ``(n,)``; a DOF shared
        by two wires counts for the first wire of the model that has it.
    peak_x_m
        Chainage of the largest contact-wire displacement of each mode [m].
    """

    frequency_Hz: NDArray[np.float64]
    shapes: NDArray[np.float64]
    energy_share: dict[str, NDArray[np.float64]]
    peak_x_m: NDArray[np.float64]


def line_modes(model: Model, n_modes: int = 20) -> LineModes:
    """The ``n_modes`` lowest natural modes of the line (every dropper taut).

    Parameters
    ----------
    model
        The line (``Equilibrium.model``: dropper masses and steady-arm stiffness at rest).
    n_modes
        Number of modes, 1 to :data:`MAX_MODES` (and fewer than the free DOFs).

    Returns
    -------
    LineModes

    Raises
    ------
    ValueError
        For a number of modes out of range.
    """
    free = model.free_dofs
    if not 1 <= n_modes <= min(MAX_MODES, free.size - 2):
        raise ValueError(f"n_modes must be 1 to {min(MAX_MODES, free.size - 2)}, got {n_modes}")
    K = sp.csc_matrix(model.K[free][:, free])
    M = sp.csc_matrix(model.M[free][:, free])
    vals, vecs = spla.eigsh(K, k=n_modes, M=M, sigma=0.0, which="LM")
    order = np.argsort(vals)
    vals, vecs = vals[order], vecs[:, order]
    vecs = vecs / np.sqrt(np.einsum("im,im->m", vecs, M @ vecs))
    shapes = np.zeros((model.n_dof, n_modes))
    shapes[free] = vecs
    Mphi = model.M @ shapes
    energy = shapes * Mphi  # per DOF, sums to 1 per mode (mass-normalised)
    role = np.full(model.n_dof, "", dtype=object)  # a DOF shared by two wires counts once
    contact_w = []
    for w in model.wires:
        dofs = np.concatenate([w.dof_w, w.dof_theta])
        role[dofs[role[dofs] == ""]] = w.role
        if w.role == "contact":
            contact_w.append((w.x_m, w.dof_w))
    share = {r: energy[role == r].sum(axis=0) for r in sorted(set(role) - {""})}
    x = np.concatenate([c[0] for c in contact_w])
    w_dofs = np.concatenate([c[1] for c in contact_w])
    peak = x[np.argmax(np.abs(shapes[w_dofs]), axis=0)]
    omega2 = np.clip(vals, 0.0, None)
    return LineModes(np.sqrt(omega2) / (2.0 * np.pi), shapes, share, peak)


def modes_below(model: Model, frequency_Hz: float) -> int:
    """Number of natural modes of the line (every dropper taut) below ``frequency_Hz``.

    Sylvester's law of inertia: the eigenvalues of ``K φ = ω² M φ`` below ``ω_c²`` are as
    many as the negative pivots ``D`` of ``K − ω_c² M = L D Lᵀ``. The factorisation is an
    unpivoted LU (SuperLU, natural ordering, no row exchanges: ``U = D Lᵀ``) in the solver's
    chainage numbering, where the matrix is banded.

    Parameters
    ----------
    model
        The line (``Equilibrium.model``).
    frequency_Hz
        Cut-off frequency [Hz], positive.

    Returns
    -------
    int

    Raises
    ------
    ValueError
        For a cut-off that is not positive.
    RuntimeError
        If the factorisation exchanged rows (a zero pivot: the cut-off is a natural
        frequency to round-off; move it slightly).
    """
    if not frequency_Hz > 0.0:
        raise ValueError(f"frequency_Hz must be positive, got {frequency_Hz}")
    free = model.free_dofs
    order = free[np.argsort(chainage_of_dofs(model)[free], kind="stable")]
    omega2 = (2.0 * np.pi * frequency_Hz) ** 2
    A = sp.csc_matrix((model.K - omega2 * model.M).tocsr()[order][:, order])
    lu = spla.splu(A, permc_spec="NATURAL", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    identity = np.arange(A.shape[0])
    if not (np.array_equal(lu.perm_r, identity) and np.array_equal(lu.perm_c, identity)):
        raise RuntimeError("the factorisation exchanged rows: the pivots are not an LDLᵀ")
    return int(np.count_nonzero(lu.U.diagonal() < 0.0))
