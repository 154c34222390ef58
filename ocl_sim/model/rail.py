"""The finite-element model of a rigid overhead conductor rail (source 004; docs/ocr.md).

The profile with its contact wire is one Euler–Bernoulli beam per section (the wire elements of
:mod:`ocl_sim.model.elements` without tension: ``EI`` bending only). Why not Timoshenko beams
as the source: the shear flexibility of the profile adds ``12·EI/(κ·G·A·L²)`` to the bending
flexibility of a span of length ``L``; with Table 1's ``E·I = 2.93e5 N·m²``, ``G = E/2.6``,
``A = 2.365e-3 m²`` and ``κ ≈ 0.4`` (a thin-walled profile) that is ``2e-3`` for an 8 m span
and below ``1e-4`` over the 0.2 m elements — the pantograph cannot tell them apart.

Each section's supports are vertical springs (and dampers) to ground on the rail's nodes; in
the :class:`~ocl_sim.model.model.Model` they are steady-arm entries without registration,
whose vertical stiffness is the support's (:attr:`~ocl_sim.model.arrays.SteadyArms.
stiffness_N_m`), so that uplift at the supports, support forces and the acceptance checks treat
them as the supports of any line. Flanges are point masses on ``w`` and rotary inertias on
``θ`` of a node ``d_f`` after each support. The rail ends are free; a rail end inside an
expansion joint (within another section's extent) is bent upwards in its stress-free shape
(:attr:`~ocl_sim.model.model.Model.stress_free_w_m`, form finding ``elastic_supports``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from ocl_sim.model.arrays import (
    Anchors,
    Droppers,
    MessengerSupports,
    SteadyArms,
    StitchClamps,
    Supports,
    TensionLength,
    Wire,
)
from ocl_sim.model.assemble_wires import assemble_wires
from ocl_sim.model.mesh import node_chainages, node_index
from ocl_sim.model.model import GRAVITY_M_S2, Model, dropper_stiffness

__all__ = ["RailProperties", "RailSection", "build_rail_model", "generated_supports_m"]


@dataclass(frozen=True)
class RailProperties:
    """Beam, support and flange data of a rigid rail (004 Table 1)."""

    EI_Nm2: float
    mass_per_length_kg_m: float
    support_stiffness_N_m: float
    support_damping_Ns_m: float = 0.0
    flange_mass_kg: float = 0.0
    flange_inertia_kg_m2: float = 0.0
    flange_distance_m: float | None = None
    height_m: float = 0.0
    ramp_length_m: float = 0.0
    ramp_rise_m: float = 0.0


@dataclass(frozen=True)
class RailSection:
    """One rail: its extent, its supports, and whether each end lies inside a joint."""

    name: str
    start_m: float
    end_m: float
    supports_x_m: tuple[float, ...]
    raised_ends: tuple[bool, bool] = (False, False)
    labels: tuple[str, ...] = field(default=())


def generated_supports_m(
    start_m: float, end_m: float, span_m: float, end_distance_m: float, from_end: bool
) -> tuple[float, ...]:
    """Support chainages of a rail: one ``end_distance_m`` inside each end, and from one of
    those (the last if ``from_end``) every ``span_m`` towards the other end; the remainder is
    the span next to the far end support (a remainder below 1 mm adds no support)."""
    a, b = start_m + end_distance_m, end_m - end_distance_m
    if b - a < span_m * 1e-6:
        raise ValueError(f"the rail {start_m:g}–{end_m:g} m is too short for two supports")
    n = int(np.floor((b - a) / span_m + 1e-9))
    steps = np.arange(n + 1) * span_m
    x = b - steps if from_end else a + steps
    x = np.sort(np.concatenate([x, [b if not from_end else a]]))
    keep = np.concatenate([[True], np.diff(x) > 1e-3])
    return tuple(float(v) for v in x[keep])


def _ramp(x: np.ndarray, tip_m: float, length_m: float, rise_m: float, sign: float):
    """Height and slope of a parabolic end ramp rising ``rise_m`` at ``tip_m`` over
    ``length_m``; ``sign`` +1 for a ramp at the rail's last end, −1 at its first."""
    s = np.clip((x - (tip_m - sign * length_m)) * sign / length_m, 0.0, None)
    s = np.where(s > 1.0, 1.0, s)
    return rise_m * s**2, sign * 2.0 * rise_m * s / length_m


def _empty(cls, n_float: int = 0):
    """An instance of a component-array dataclass with no entries."""
    kw = {}
    for name, f in cls.__dataclass_fields__.items():
        t = str(f.type)
        dtype = bool if "bool" in t.lower() else np.intp if "Int" in t else float
        kw[name] = np.empty(n_float, dtype=dtype)
    return cls(**kw)


def build_rail_model(
    sections: Sequence[RailSection],
    props: RailProperties,
    *,
    max_element_length_m: float,
    mass_lumping: str = "consistent",
) -> Model:
    """Mesh the rails and assemble the model (see the module docstring).

    Parameters
    ----------
    sections
        The rails in chainage order.
    props
        Beam, support, flange and joint data.
    max_element_length_m
        Longest beam element [m]; nodes also at every support, flange and ramp start.
    mass_lumping
        ``"consistent"`` or ``"lumped"`` mass matrices of the beam.

    Returns
    -------
    Model
        Form finding ``elastic_supports``: the heights follow from the weights on the support
        springs and the stress-free shape.
    """
    wires, n = [], 0
    flange_nodes: list[tuple[int, int]] = []
    for sec in sections:
        sx = np.asarray(sec.supports_x_m, dtype=float)
        keys = [sec.start_m, sec.end_m, *sx]
        flanges = []
        if props.flange_distance_m is not None and (
            props.flange_mass_kg or props.flange_inertia_kg_m2
        ):
            fx = sx[:-1] + props.flange_distance_m
            flanges = [x for x, nxt in zip(fx, sx[1:], strict=True) if x < nxt]
            keys += flanges
        if props.ramp_length_m > 0.0:
            if sec.raised_ends[0]:
                keys.append(sec.start_m + props.ramp_length_m)
            if sec.raised_ends[1]:
                keys.append(sec.end_m - props.ramp_length_m)
        x = node_chainages(np.array(keys), max_element_length_m)
        nn = x.size
        dof_w = n + 2 * np.arange(nn)
        wires.append(
            Wire(
                name=f"{sec.name}/rail",
                role="contact",
                tension_length=sec.name,
                x_m=x,
                dof_w=dof_w,
                dof_theta=dof_w + 1,
                dof_offset=n,
                tension_N=0.0,
                mass_per_length_kg_m=props.mass_per_length_kg_m,
                EI_Nm2=props.EI_Nm2,
                element_tension_N=np.zeros(nn - 1),
                contact_index=0,
            )
        )
        flange_nodes += [(len(wires) - 1, int(k)) for k in node_index(x, flanges)]
        n += 2 * nn
    K_w, M_w, f = assemble_wires(wires, n, mass_lumping)
    point = np.zeros(n)
    weight = np.zeros(n)
    for iw, k in flange_nodes:
        w = wires[iw]
        point[w.dof_w[k]] += props.flange_mass_kg
        point[w.dof_theta[k]] += props.flange_inertia_kg_m2
        weight[w.dof_w[k]] += props.flange_mass_kg
    # supports
    s_tl, s_idx, s_x, s_wire, s_node, tls = [], [], [], [], [], []
    for itl, (sec, w) in enumerate(zip(sections, wires, strict=True)):
        first = len(s_x)
        nodes = node_index(w.x_m, sec.supports_x_m)
        for j, (xs, k) in enumerate(zip(sec.supports_x_m, nodes, strict=True)):
            s_tl.append(itl)
            s_idx.append(j)
            s_x.append(xs)
            s_wire.append(itl)
            s_node.append(int(k))
        sx = np.asarray(sec.supports_x_m, dtype=float)
        tls.append(
            TensionLength(
                name=sec.name,
                contact_wires=(itl,),
                messenger=-1,
                stitch_wires=(),
                supports=np.arange(first, len(s_x), dtype=np.intp),
                span_start_m=sx[:-1].copy(),
                span_length_m=np.diff(sx),
            )
        )
    m = len(s_x)
    s_dof = np.array([wires[i].dof_w[k] for i, k in zip(s_wire, s_node, strict=True)], np.intp)
    h = np.full(m, props.height_m)
    supports = Supports(
        tension_length=np.array(s_tl, np.intp),
        index=np.array(s_idx, np.intp),
        x_m=np.array(s_x),
        cw_height_m=h,
        mw_height_m=h.copy(),
        is_anchor=np.zeros(m, dtype=bool),
    )
    zeros = np.zeros(m)
    arms = SteadyArms(
        support=np.arange(m, dtype=np.intp),
        wire=np.array(s_wire, np.intp),
        node=np.array(s_node, np.intp),
        dof=s_dof,
        x_m=np.array(s_x),
        effective_mass_kg=zeros,
        static_mass_kg=zeros.copy(),
        registration_force_N=zeros.copy(),
        length_m=np.ones(m),
        lateral_stiffness_N_m=zeros.copy(),
        inclination_given_rad=np.full(m, np.nan),
        inclination_rad=zeros.copy(),
        registration=np.zeros(m, dtype=bool),
        stiffness_N_m=np.full(m, props.support_stiffness_N_m),
    )
    k_sup, c_sup = np.zeros(n), np.zeros(n)
    np.add.at(k_sup, s_dof, props.support_stiffness_N_m)
    np.add.at(c_sup, s_dof, props.support_damping_Ns_m)
    droppers = _empty(Droppers)
    return Model(
        wires=tuple(wires),
        tension_lengths=tuple(tls),
        supports=supports,
        droppers=droppers,
        steady_arms=arms,
        messenger_supports=_empty(MessengerSupports),
        stitch_clamps=_empty(StitchClamps),
        anchors=_empty(Anchors),
        n_dof=n,
        M=(M_w + sp.diags(point)).tocsr(),
        K_wires=K_w,
        K_droppers=dropper_stiffness(n, droppers),
        K_supports=sp.diags(k_sup).tocsr(),
        C_supports=sp.diags(c_sup).tocsr(),
        f_gravity_N=f - GRAVITY_M_S2 * weight,
        dropper_mass_length_m=np.empty(0),
        form_finding="elastic_supports",
        max_element_length_m=max_element_length_m,
        mass_lumping=mass_lumping,
        stress_free_w_m=_stress_free(wires, sections, props, n),
    )


def _stress_free(wires, sections, props: RailProperties, n: int) -> np.ndarray:
    """Stress-free shape: heights on ``w`` DOFs, slopes on ``θ`` DOFs (ramped ends raised)."""
    w0 = np.zeros(n)
    for w, sec in zip(wires, sections, strict=True):
        hz = np.full(w.x_m.size, props.height_m)
        slope = np.zeros(w.x_m.size)
        if props.ramp_length_m > 0.0 and props.ramp_rise_m > 0.0:
            for end, tip, sign in ((0, sec.start_m, -1.0), (1, sec.end_m, 1.0)):
                if sec.raised_ends[end]:
                    dz, ds = _ramp(w.x_m, tip, props.ramp_length_m, props.ramp_rise_m, sign)
                    hz += dz
                    slope += ds
        w0[w.dof_w] = hz
        w0[w.dof_theta] = slope
    return w0
