"""Build a :class:`~ocl_sim.model.model.Model` from tension-length layouts and component data.

Meshing, DOF numbering, the component arrays and the global sparse matrices (COO assembly of
vectorised element matrices; no dense global matrix is ever formed).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ocl_sim.model import elements
from ocl_sim.model.components import (
    CatenaryProperties,
    WireProperties,
    registration_stiffness_N_m,
)
from ocl_sim.model.geometry import TensionLengthLayout, registration_angles_rad
from ocl_sim.model.mesh import node_chainages, node_index
from ocl_sim.model.model import (
    GRAVITY_M_S2,
    Anchors,
    Droppers,
    MessengerSupports,
    Model,
    SteadyArms,
    StitchClamps,
    Supports,
    TensionLength,
    Wire,
    dropper_stiffness,
)

__all__ = ["DEFAULT_MAX_ELEMENT_LENGTH_M", "build_model"]

#: Default longest element [m]; design notes §4 recommend 0.25–0.5 m (see docs/static.md).
DEFAULT_MAX_ELEMENT_LENGTH_M = 0.25

MASS_MATRICES = {"consistent": elements.consistent_mass, "lumped": elements.lumped_mass}


@dataclass
class _WirePlan:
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


def _plan_wires(
    tl: TensionLengthLayout,
    cat: CatenaryProperties,
    h_max: float,
    stitch_tension_from_messenger: bool,
) -> tuple[list[_WirePlan], list[tuple[int, float, float]]]:
    sup_x = np.array([s.x_m for s in tl.supports])
    drop_x = np.array([d.x_m for d in tl.droppers])
    stitches = _stitch_extents(tl)
    stitch_ends = np.array([x for _, a, b in stitches for x in (a, b)])
    keys = np.concatenate([sup_x, drop_x, stitch_ends])
    x_cw = node_chainages(keys, h_max, _boundary_layer_m(cat.contact))
    x_mw = node_chainages(keys, h_max, _boundary_layer_m(cat.messenger))
    plans = [
        _WirePlan(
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
        _WirePlan(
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
            _WirePlan(
                name=f"{tl.name}/stitch{i}",
                role="stitch",
                tension_length=tl.name,
                x_m=xs,
                props=cat.stitch,  # type: ignore[arg-type]
                tied_ends=True,
            )
        )
    return plans, stitches


def _number_dofs(plans: list[_WirePlan], messenger_of: dict[int, int]) -> tuple[list[Wire], int]:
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


def _assemble_wires(wires: Sequence[Wire], n: int, mass_lumping: str):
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


def build_model(
    layouts: Sequence[TensionLengthLayout],
    catenary: CatenaryProperties,
    *,
    form_finding: str = "design_heights",
    max_element_length_m: float = DEFAULT_MAX_ELEMENT_LENGTH_M,
    mass_lumping: str = "consistent",
    stitch_tension_from_messenger: bool = True,
    steady_arm_registration: bool = True,
) -> Model:
    """Mesh the tension lengths and assemble the model.

    Parameters
    ----------
    layouts
        Tension lengths (see :mod:`ocl_sim.model.geometry`). Every wire runs from the first to
        the last support of its tension length and is anchored (``w`` fixed) at both.
    catenary
        Wire and component data (one catenary type for all tension lengths).
    form_finding
        ``"design_heights"`` (contact-wire heights at droppers given; lengths are outputs) or
        ``"dropper_lengths"`` (lengths given; heights are outputs, Annex B.1).
    max_element_length_m
        Longest element [m]; nodes are also placed at every support, dropper and clamp.
    mass_lumping
        ``"consistent"`` or ``"lumped"`` wire mass matrices.
    stitch_tension_from_messenger
        If True (default), the messenger between the two clamps of a stitch wire carries its
        regulated tension less the stitch-wire tension (see docs/static.md for the effect).
    steady_arm_registration
        If True (default), each steady arm gets the vertical geometric stiffness of the
        registration force it carries (``T·zigzag angle``, from the supports' staggers; none
        where staggers are not given), ``H/(L·cos³α) + k_y·tan²α``
        (:func:`~ocl_sim.model.components.registration_stiffness_N_m`), at the inclination
        the data give, else at 0 until the static equilibrium sets it
        (:meth:`Model.with_steady_arm_inclination`). See docs/validation.md.

    Returns
    -------
    Model
    """
    if mass_lumping not in MASS_MATRICES:
        raise ValueError(f"mass_lumping must be one of {tuple(MASS_MATRICES)}")
    names = [t.name for t in layouts]
    if len(set(names)) != len(names):
        raise ValueError("tension-length names must be unique")

    plans: list[_WirePlan] = []
    messenger_of: dict[int, int] = {}
    per_tl = []
    for tl in layouts:
        first = len(plans)
        tl_plans, stitches = _plan_wires(
            tl, catenary, max_element_length_m, stitch_tension_from_messenger
        )
        plans.extend(tl_plans)
        mw_index = first + catenary.n_contact_wires
        for k in range(len(stitches)):
            messenger_of[mw_index + 1 + k] = mw_index
        per_tl.append((first, mw_index, stitches))
    wires, n = _number_dofs(plans, messenger_of)
    K_wires, M_wires, f = _assemble_wires(wires, n, mass_lumping)

    sa, ms, sc, an, sup, dr = _Collect(), _Collect(), _Collect(), _Collect(), _Collect(), _Collect()
    tl_records = []
    point_mass = np.zeros(n)  # inertia lumped on w DOFs [kg]
    k_arm = np.zeros(n)  # steady arms' registration stiffness [N/m]
    weight_mass = np.zeros(n)  # mass whose weight acts on w DOFs [kg]
    sa_props = catenary.steady_arm
    msp_default = catenary.messenger_support
    dp = catenary.dropper
    for itl, (tl, (first, mw_i, stitches)) in enumerate(zip(layouts, per_tl, strict=True)):
        cw_idx = tuple(range(first, first + catenary.n_contact_wires))
        mw = wires[mw_i]
        st_idx = tuple(range(mw_i + 1, mw_i + 1 + len(stitches)))
        sup_ids = []
        angles = registration_angles_rad(tl)
        for isup, s in enumerate(tl.supports):
            is_anchor = isup in (0, len(tl.supports) - 1)
            sid = sup.add(
                tension_length=itl,
                index=isup,
                x_m=s.x_m,
                cw_height_m=s.cw_height_m,
                mw_height_m=s.mw_height_m,
                is_anchor=is_anchor,
            )
            sup_ids.append(sid)
            mnode = int(node_index(mw.x_m, s.x_m)[0])
            if is_anchor:
                for iw in cw_idx:
                    w = wires[iw]
                    node = node_index(w.x_m, s.x_m)[0]
                    an.add(dof=w.dof_w[node], height_m=s.cw_height_m, wire=iw)
                an.add(dof=mw.dof_w[mnode], height_m=s.mw_height_m, wire=mw_i)
                continue
            arm = s.steady_arm or sa_props
            h_reg = catenary.contact.tension_N * angles[isup]
            k_lat = catenary.contact.tension_N * (
                1.0 / (s.x_m - tl.supports[isup - 1].x_m)
                + 1.0 / (tl.supports[isup + 1].x_m - s.x_m)
            )
            given = math.nan if arm.inclination_deg is None else math.radians(arm.inclination_deg)
            alpha0 = 0.0 if math.isnan(given) else given
            k_reg = (
                float(registration_stiffness_N_m(h_reg, arm.length_m, alpha0, k_lat))
                if steady_arm_registration
                else 0.0
            )
            for iw in cw_idx:
                w = wires[iw]
                node = int(node_index(w.x_m, s.x_m)[0])
                sa.add(
                    support=sid,
                    wire=iw,
                    node=node,
                    dof=w.dof_w[node],
                    x_m=s.x_m,
                    effective_mass_kg=arm.effective_mass_kg,
                    static_mass_kg=arm.static_mass_kg,
                    registration_force_N=h_reg,
                    length_m=arm.length_m,
                    lateral_stiffness_N_m=k_lat,
                    inclination_given_rad=given,
                    inclination_rad=alpha0,
                    registration=steady_arm_registration,
                    stiffness_N_m=k_reg,
                )
                k_arm[w.dof_w[node]] += k_reg
                point_mass[w.dof_w[node]] += arm.effective_mass_kg
                weight_mass[w.dof_w[node]] += arm.static_mass_kg
            msp = s.messenger_support or msp_default
            spring = msp.kind == "spring_damper"
            ms.add(
                support=sid,
                wire=mw_i,
                node=mnode,
                dof=mw.dof_w[mnode],
                x_m=s.x_m,
                height_m=s.mw_height_m,
                is_spring=spring,
                stiffness_N_m=msp.stiffness_N_m if spring else 0.0,
                damping_Ns_m=msp.damping_Ns_m if spring else 0.0,
            )
        for ist, (_isup, a, b) in zip(st_idx, stitches, strict=True):
            st = wires[ist]
            for node, x in ((0, a), (st.n_nodes - 1, b)):
                sc.add(
                    stitch_wire=ist,
                    stitch_node=node,
                    messenger_wire=mw_i,
                    messenger_node=int(node_index(mw.x_m, x)[0]),
                    dof=st.dof_w[node],
                    x_m=x,
                    mass_kg=catenary.stitch_clamp_mass_kg,
                )
                point_mass[st.dof_w[node]] += catenary.stitch_clamp_mass_kg
                weight_mass[st.dof_w[node]] += catenary.stitch_clamp_mass_kg
        for ispan, span in enumerate(tl.spans):
            left, right = tl.supports[ispan], tl.supports[ispan + 1]
            for d in span.droppers:
                if not 0 <= d.cw < catenary.n_contact_wires:
                    raise ValueError(f"dropper at {d.x_m} m names contact wire {d.cw + 1}")
                lw = wires[cw_idx[d.cw]]
                lnode = int(node_index(lw.x_m, d.x_m)[0])
                if d.upper == "stitch":
                    hits = [
                        i for i, (_, a, b) in zip(st_idx, stitches, strict=True) if a < d.x_m < b
                    ]
                    if len(hits) != 1:
                        raise ValueError(f"dropper at {d.x_m} m hangs from no single stitch wire")
                    uw_i = hits[0]
                    clamp_u = dp.clamp_stitch_kg
                else:
                    uw_i = mw_i
                    clamp_u = dp.clamp_messenger_kg
                uw = wires[uw_i]
                unode = int(node_index(uw.x_m, d.x_m)[0])
                k_t = d.stiffness_tension_N_m or dp.stiffness_tension_N_m
                ea = float("nan")
                if k_t is None:
                    if dp.axial_stiffness_N is None:
                        raise ValueError(f"dropper at {d.x_m} m has no stiffness in tension")
                    ea = dp.axial_stiffness_N
                s_frac = (d.x_m - left.x_m) / (right.x_m - left.x_m)
                mw_chord = (1 - s_frac) * left.mw_height_m + s_frac * right.mw_height_m
                cw_chord = (1 - s_frac) * left.cw_height_m + s_frac * right.cw_height_m
                dr.add(
                    upper_dof=uw.dof_w[unode],
                    lower_dof=lw.dof_w[lnode],
                    upper_wire=uw_i,
                    lower_wire=cw_idx[d.cw],
                    upper_node=unode,
                    lower_node=lnode,
                    x_m=d.x_m,
                    stiffness_tension_N_m=k_t,
                    stiffness_compression_N_m=dp.stiffness_compression_N_m,
                    axial_stiffness_N=ea,
                    length_m=d.length_m,
                    design_cw_height_m=d.cw_height_m,
                    mass_per_length_kg_m=dp.mass_per_length_kg_m,
                    clamp_upper_kg=clamp_u,
                    clamp_lower_kg=dp.clamp_contact_kg,
                    tension_length=itl,
                    span=ispan,
                    index=d.index,
                    cw=d.cw,
                    estimate_m=mw_chord - cw_chord,
                )
        tl_records.append(
            TensionLength(
                name=tl.name,
                contact_wires=cw_idx,
                messenger=mw_i,
                stitch_wires=st_idx,
                supports=np.array(sup_ids, dtype=np.intp),
                span_start_m=np.array([s.start_m for s in tl.spans]),
                span_length_m=np.array([s.length_m for s in tl.spans]),
            )
        )

    cols = dr.arrays(exclude=("estimate_m",), n_fields=Droppers)
    est = dr.column("estimate_m")
    mass_len = np.where(np.isfinite(cols["length_m"]), cols["length_m"], est)
    by_ea = np.isfinite(cols["axial_stiffness_N"])
    cols["stiffness_tension_N_m"] = np.where(
        by_ea, cols["axial_stiffness_N"] / mass_len, cols["stiffness_tension_N_m"]
    )
    droppers = Droppers(**cols)
    if droppers.count and np.any(~(droppers.stiffness_tension_N_m > 0.0)):
        raise ValueError("dropper stiffness in tension must be positive")
    upper_kg = droppers.clamp_upper_kg + 0.5 * droppers.mass_per_length_kg_m * mass_len
    lower_kg = droppers.clamp_lower_kg + 0.5 * droppers.mass_per_length_kg_m * mass_len
    np.add.at(point_mass, droppers.upper_dof, upper_kg)
    np.add.at(point_mass, droppers.lower_dof, lower_kg)
    np.add.at(weight_mass, droppers.upper_dof, upper_kg)
    np.add.at(weight_mass, droppers.lower_dof, lower_kg)
    f = f - GRAVITY_M_S2 * weight_mass

    K_droppers = dropper_stiffness(n, droppers)
    msup = MessengerSupports(**ms.arrays(n_fields=MessengerSupports))
    k_sup = np.zeros(n)
    c_sup = np.zeros(n)
    np.add.at(k_sup, msup.dof, msup.stiffness_N_m)
    np.add.at(c_sup, msup.dof, msup.damping_Ns_m)
    return Model(
        wires=tuple(wires),
        tension_lengths=tuple(tl_records),
        supports=Supports(**sup.arrays(n_fields=Supports)),
        droppers=droppers,
        steady_arms=SteadyArms(**sa.arrays(n_fields=SteadyArms)),
        messenger_supports=msup,
        stitch_clamps=StitchClamps(**sc.arrays(n_fields=StitchClamps)),
        anchors=Anchors(**an.arrays(n_fields=Anchors)),
        n_dof=n,
        M=(M_wires + sp.diags(point_mass)).tocsr(),
        K_wires=K_wires,
        K_droppers=K_droppers,
        K_supports=sp.diags(k_sup + k_arm).tocsr(),
        C_supports=sp.diags(c_sup).tocsr(),
        f_gravity_N=f,
        dropper_mass_length_m=mass_len,
        form_finding=form_finding,
        max_element_length_m=max_element_length_m,
        mass_lumping=mass_lumping,
    )


_INT_FIELDS = {
    "tension_length",
    "index",
    "support",
    "wire",
    "node",
    "dof",
    "upper_dof",
    "lower_dof",
    "upper_wire",
    "lower_wire",
    "upper_node",
    "lower_node",
    "span",
    "cw",
    "stitch_wire",
    "stitch_node",
    "messenger_wire",
    "messenger_node",
}
_BOOL_FIELDS = {"is_anchor", "is_spring", "registration"}


class _Collect:
    """Row-wise collector turned into typed column arrays."""

    def __init__(self) -> None:
        self.rows: list[dict] = []

    def add(self, **row) -> int:
        self.rows.append(row)
        return len(self.rows) - 1

    def column(self, name: str) -> np.ndarray:
        return np.array([r[name] for r in self.rows], dtype=float)

    def arrays(self, *, n_fields: type, exclude: tuple[str, ...] = ()) -> dict[str, np.ndarray]:
        names = [f for f in n_fields.__dataclass_fields__ if f not in exclude]
        out = {}
        for name in names:
            if name in _INT_FIELDS:
                dtype = np.intp
            elif name in _BOOL_FIELDS:
                dtype = bool
            else:
                dtype = float
            out[name] = np.array([r[name] for r in self.rows], dtype=dtype).reshape(-1)
        return out
