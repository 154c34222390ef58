"""The wires of a model: meshing, DOF numbering, their matrices (:mod:`ocl_sim.model.assemble`).

Each tension length gets its contact wires, its messenger and a stitch wire at each support that
has one (:func:`plan_wires`, nodes at every support, dropper and clamp); :func:`number_dofs`
numbers the DOFs wire by wire (a stitch wire's ends share the messenger's ``w``) and
:func:`assemble_wires` assembles the wires' stiffness (bending + geometric), mass and weight by
COO assembly of vectorised element matrices.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ocl_sim.model import elements
from ocl_sim.model.arrays import Wire
from ocl_sim.model.components import CatenaryProperties, WireProperties
from ocl_sim.model.geometry import TensionLengthLayout
from ocl_sim.model.mesh import node_chainages, node_index
from ocl_sim.model.model import GRAVITY_M_S2

__all__ = [
    "MASS_MATRICES",
    "TensionLengthWires",
    "WirePlan",
    "assemble_wires",
    "number_dofs",
    "plan_all_wires",
    "plan_wires",
]

MASS_MATRICES = {"consistent": elements.consistent_mass, "lumped": elements.lumped_mass}


@dataclass
class WirePlan:
    """A wire before DOF numbering."""

    name: str
    role: str
    tension_length: str
    x_m: np.ndarray
    props: WireProperties
    contact_index: int | None = None
    tied_ends: bool = False  # stitch: both end w-DOFs are the messenger's
    element_tension_N: np.ndarray | None = None


def _stitch_extents(tl: TensionLengthLayout) -> list[tuple[int, float, float]]:
    """(support index, start, end) of each stitch wire, clipped to the tension length."""
    out = []
    for i, s in enumerate(tl.supports):
        if s.stitch_before_m <= 0.0 and s.stitch_after_m <= 0.0:
            continue
        a = max(s.x_m - s.stitch_before_m, tl.start_m)
        b = min(s.x_m + s.stitch_after_m, tl.end_m)
        if b > a:
            out.append((i, a, b))
    return out


def _boundary_layer_m(wire: WireProperties | None) -> float:
    """Width ``√(EI/T)`` of the bending boundary layer of a tensioned wire [m] (0 if EI = 0)."""
    if wire is None or wire.EI_Nm2 <= 0.0:
        return 0.0
    return float(np.sqrt(wire.EI_Nm2 / wire.tension_N))


def _messenger_element_tension(
    x_m: np.ndarray, tension_N: float, stitches: list[tuple[int, float, float]], stitch_N: float
) -> np.ndarray:
    """Messenger tension per element: less the stitch tension between each stitch's clamps.

    The regulated messenger tension acts outside the clamps; between them messenger and stitch
    wire share it (horizontal equilibrium of each clamp).
    """
    mid = 0.5 * (x_m[:-1] + x_m[1:])
    t = np.full(mid.size, tension_N)
    for _, a, b in stitches:
        t[(mid > a) & (mid < b)] -= stitch_N
    if np.any(t <= 0.0):
        raise ValueError("the stitch-wire tension is not below the messenger tension")
    return t


def plan_wires(
    tl: TensionLengthLayout,
    cat: CatenaryProperties,
    h_max: float,
    stitch_tension_from_messenger: bool,
) -> tuple[list[WirePlan], list[tuple[int, float, float]]]:
    """The wires of one tension length (contact wires, messenger, stitch wires) and the
    ``(support index, start, end)`` of its stitch wires."""
    sup_x = np.array([s.x_m for s in tl.supports])
    drop_x = np.array([d.x_m for d in tl.droppers])
    stitches = _stitch_extents(tl)
    stitch_ends = np.array([x for _, a, b in stitches for x in (a, b)])
    keys = np.concatenate([sup_x, drop_x, stitch_ends])
    x_cw = node_chainages(keys, h_max, _boundary_layer_m(cat.contact))
    x_mw = node_chainages(keys, h_max, _boundary_layer_m(cat.messenger))
    plans = [
        WirePlan(
            name=f"{tl.name}/contact{j + 1}",
            role="contact",
            tension_length=tl.name,
            x_m=x_cw,
            props=cat.contact,
            contact_index=j,
        )
        for j in range(cat.n_contact_wires)
    ]
    if stitches and cat.stitch is None:
        raise ValueError(f"tension length {tl.name!r} has stitch wires but no stitch wire data")
    mw_tension = None
    if stitches and stitch_tension_from_messenger:
        mw_tension = _messenger_element_tension(
            x_mw, cat.messenger.tension_N, stitches, cat.stitch.tension_N
        )
    plans.append(
        WirePlan(
            f"{tl.name}/messenger",
            "messenger",
            tl.name,
            x_mw,
            cat.messenger,
            element_tension_N=mw_tension,
        )
    )
    for i, a, b in stitches:
        inside = drop_x[(drop_x > a) & (drop_x < b)]
        sup_inside = sup_x[(sup_x > a) & (sup_x < b)]
        xs = node_chainages(
            np.concatenate([[a, b], inside, sup_inside]), h_max, _boundary_layer_m(cat.stitch)
        )
        plans.append(
            WirePlan(
                name=f"{tl.name}/stitch{i}",
                role="stitch",
                tension_length=tl.name,
                x_m=xs,
                props=cat.stitch,  # type: ignore[arg-type]
                tied_ends=True,
            )
        )
    return plans, stitches


def number_dofs(plans: list[WirePlan], messenger_of: dict[int, int]) -> tuple[list[Wire], int]:
    """Number the DOFs wire by wire; stitch ends share the messenger's w DOF."""
    wires: list[Wire] = []
    n = 0
    for iw, p in enumerate(plans):
        nn = p.x_m.size
        dof_w = np.empty(nn, dtype=np.intp)
        dof_t = np.empty(nn, dtype=np.intp)
        offset = n
        own_w = np.ones(nn, dtype=bool)
        if p.tied_ends:
            mw = wires[messenger_of[iw]]
            ends = node_index(mw.x_m, [p.x_m[0], p.x_m[-1]])
            own_w[[0, -1]] = False
            dof_w[0], dof_w[-1] = mw.dof_w[ends[0]], mw.dof_w[ends[1]]
        for k in range(nn):
            if own_w[k]:
                dof_w[k] = n
                n += 1
            dof_t[k] = n
            n += 1
        wires.append(
            Wire(
                name=p.name,
                role=p.role,
                tension_length=p.tension_length,
                x_m=p.x_m,
                dof_w=dof_w,
                dof_theta=dof_t,
                dof_offset=offset,
                tension_N=p.props.tension_N,
                element_tension_N=(
                    np.full(nn - 1, p.props.tension_N)
                    if p.element_tension_N is None
                    else p.element_tension_N
                ),
                mass_per_length_kg_m=p.props.mass_per_length_kg_m,
                EI_Nm2=p.props.EI_Nm2,
                contact_index=p.contact_index,
            )
        )
    return wires, n


def assemble_wires(wires: Sequence[Wire], n: int, mass_lumping: str):
    rows, cols, kv, mv = [], [], [], []
    f = np.zeros(n)
    mass_fn = MASS_MATRICES[mass_lumping]
    for w in wires:
        L = w.element_length_m
        dofs = w.element_dofs
        ke = elements.bending_stiffness(w.EI_Nm2, L) + elements.geometric_stiffness(
            w.element_tension_N, L
        )
        me = mass_fn(w.mass_per_length_kg_m, L)
        r = np.repeat(dofs, 4, axis=1).ravel()
        c = np.tile(dofs, (1, 4)).ravel()
        rows.append(r)
        cols.append(c)
        kv.append(ke.ravel())
        mv.append(me.ravel())
        fe = elements.uniform_load(-w.mass_per_length_kg_m * GRAVITY_M_S2, L)
        np.add.at(f, dofs.ravel(), fe.ravel())
    r, c = np.concatenate(rows), np.concatenate(cols)
    K = sp.csr_matrix((np.concatenate(kv), (r, c)), shape=(n, n))
    M = sp.csr_matrix((np.concatenate(mv), (r, c)), shape=(n, n))
    return K, M, f


@dataclass(frozen=True)
class TensionLengthWires:
    """Indices (in the model's wires) of one tension length's wires, and its stitch wires' extents.

    ``stitches`` holds ``(support index, start, end)`` of each stitch wire, in the order of
    ``stitch_wires``.
    """

    contact: tuple[int, ...]
    messenger: int
    stitch_wires: tuple[int, ...]
    stitches: list[tuple[int, float, float]]


def plan_all_wires(
    layouts: Sequence[TensionLengthLayout],
    catenary: CatenaryProperties,
    h_max: float,
    stitch_tension_from_messenger: bool,
) -> tuple[list[WirePlan], dict[int, int], list[TensionLengthWires]]:
    """The wires of all tension lengths in model order, the messenger of each stitch wire."""
    plans: list[WirePlan] = []
    messenger_of: dict[int, int] = {}
    per_tl = []
    for tl in layouts:
        first = len(plans)
        tl_plans, stitches = plan_wires(tl, catenary, h_max, stitch_tension_from_messenger)
        plans.extend(tl_plans)
        mw_index = first + catenary.n_contact_wires
        for k in range(len(stitches)):
            messenger_of[mw_index + 1 + k] = mw_index
        per_tl.append(
            TensionLengthWires(
                contact=tuple(range(first, first + catenary.n_contact_wires)),
                messenger=mw_index,
                stitch_wires=tuple(range(mw_index + 1, mw_index + 1 + len(stitches))),
                stitches=stitches,
            )
        )
    return plans, messenger_of, per_tl
