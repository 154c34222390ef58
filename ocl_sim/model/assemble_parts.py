"""The components of a model on its numbered wires (:mod:`ocl_sim.model.assemble`).

:class:`ComponentCollector` goes through each tension length's supports (anchors, steady arms,
messenger supports), stitch clamps and droppers, collects their arrays row by row and adds
their point masses, weights and the steady arms' registration stiffness to per-DOF vectors.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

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
from ocl_sim.model.assemble_wires import TensionLengthWires
from ocl_sim.model.components import CatenaryProperties, registration_stiffness_N_m
from ocl_sim.model.geometry import SupportLayout, TensionLengthLayout, registration_angles_rad
from ocl_sim.model.mesh import node_index

__all__ = ["ComponentCollector"]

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


class ComponentCollector:
    """Supports, steady arms, messenger supports, stitch clamps, anchors and droppers.

    Call :meth:`add_tension_length` for each tension length in model order, then
    :meth:`droppers` once (it adds the droppers' masses); the per-DOF vectors are
    ``point_mass`` (inertia lumped on ``w`` DOFs [kg]), ``weight_mass`` (mass whose weight acts
    on them [kg]) and ``k_arm`` (steady arms' registration stiffness [N/m]).
    """

    def __init__(
        self,
        n_dof: int,
        wires: Sequence[Wire],
        catenary: CatenaryProperties,
        steady_arm_registration: bool,
    ) -> None:
        self.wires = wires
        self.catenary = catenary
        self.registration = steady_arm_registration
        self.sa, self.ms, self.sc = _Collect(), _Collect(), _Collect()
        self.an, self.sup, self.dr = _Collect(), _Collect(), _Collect()
        self.tension_lengths: list[TensionLength] = []
        self.point_mass = np.zeros(n_dof)
        self.k_arm = np.zeros(n_dof)
        self.weight_mass = np.zeros(n_dof)

    def add_tension_length(self, itl: int, tl: TensionLengthLayout, tw: TensionLengthWires):
        """Every component of tension length ``itl``, and its record."""
        angles = registration_angles_rad(tl)
        sup_ids = [self._add_support(itl, tl, i, angles, tw) for i in range(len(tl.supports))]
        self._add_stitch_clamps(tw)
        self._add_droppers(itl, tl, tw)
        self.tension_lengths.append(
            TensionLength(
                name=tl.name,
                contact_wires=tw.contact,
                messenger=tw.messenger,
                stitch_wires=tw.stitch_wires,
                supports=np.array(sup_ids, dtype=np.intp),
                span_start_m=np.array([s.start_m for s in tl.spans]),
                span_length_m=np.array([s.length_m for s in tl.spans]),
            )
        )

    def _add_support(self, itl: int, tl: TensionLengthLayout, isup: int, angles, tw) -> int:
        """Support ``isup``: an anchor of every wire, or steady arms and a messenger support."""
        s = tl.supports[isup]
        is_anchor = isup in (0, len(tl.supports) - 1)
        sid = self.sup.add(
            tension_length=itl,
            index=isup,
            x_m=s.x_m,
            cw_height_m=s.cw_height_m,
            mw_height_m=s.mw_height_m,
            is_anchor=is_anchor,
        )
        mw = self.wires[tw.messenger]
        mnode = int(node_index(mw.x_m, s.x_m)[0])
        if is_anchor:
            for iw in tw.contact:
                w = self.wires[iw]
                node = node_index(w.x_m, s.x_m)[0]
                self.an.add(dof=w.dof_w[node], height_m=s.cw_height_m, wire=iw)
            self.an.add(dof=mw.dof_w[mnode], height_m=s.mw_height_m, wire=tw.messenger)
            return sid
        self._add_steady_arms(tl, isup, sid, angles[isup], tw)
        msp = s.messenger_support or self.catenary.messenger_support
        spring = msp.kind == "spring_damper"
        self.ms.add(
            support=sid,
            wire=tw.messenger,
            node=mnode,
            dof=mw.dof_w[mnode],
            x_m=s.x_m,
            height_m=s.mw_height_m,
            is_spring=spring,
            stiffness_N_m=msp.stiffness_N_m if spring else 0.0,
            damping_Ns_m=msp.damping_Ns_m if spring else 0.0,
        )
        return sid

    def _add_steady_arms(self, tl: TensionLengthLayout, isup: int, sid: int, angle: float, tw):
        """The steady arm of each contact wire at intermediate support ``isup``; ``angle`` the
        zigzag angle of the contact wire there [rad]."""
        catenary = self.catenary
        s: SupportLayout = tl.supports[isup]
        arm = s.steady_arm or catenary.steady_arm
        h_reg = catenary.contact.tension_N * angle
        k_lat = catenary.contact.tension_N * (
            1.0 / (s.x_m - tl.supports[isup - 1].x_m) + 1.0 / (tl.supports[isup + 1].x_m - s.x_m)
        )
        given = math.nan if arm.inclination_deg is None else math.radians(arm.inclination_deg)
        alpha0 = 0.0 if math.isnan(given) else given
        k_reg = (
            float(registration_stiffness_N_m(h_reg, arm.length_m, alpha0, k_lat))
            if self.registration
            else 0.0
        )
        for iw in tw.contact:
            w = self.wires[iw]
            node = int(node_index(w.x_m, s.x_m)[0])
            self.sa.add(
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
                registration=self.registration,
                stiffness_N_m=k_reg,
            )
            self.k_arm[w.dof_w[node]] += k_reg
            self.point_mass[w.dof_w[node]] += arm.effective_mass_kg
            self.weight_mass[w.dof_w[node]] += arm.static_mass_kg

    def _add_stitch_clamps(self, tw: TensionLengthWires) -> None:
        mass = self.catenary.stitch_clamp_mass_kg
        mw = self.wires[tw.messenger]
        for ist, (_isup, a, b) in zip(tw.stitch_wires, tw.stitches, strict=True):
            st = self.wires[ist]
            for node, x in ((0, a), (st.n_nodes - 1, b)):
                self.sc.add(
                    stitch_wire=ist,
                    stitch_node=node,
                    messenger_wire=tw.messenger,
                    messenger_node=int(node_index(mw.x_m, x)[0]),
                    dof=st.dof_w[node],
                    x_m=x,
                    mass_kg=mass,
                )
                self.point_mass[st.dof_w[node]] += mass
                self.weight_mass[st.dof_w[node]] += mass

    def _add_droppers(self, itl: int, tl: TensionLengthLayout, tw: TensionLengthWires) -> None:
        n_cw = self.catenary.n_contact_wires
        dp = self.catenary.dropper
        for ispan, span in enumerate(tl.spans):
            left, right = tl.supports[ispan], tl.supports[ispan + 1]
            for d in span.droppers:
                if not 0 <= d.cw < n_cw:
                    raise ValueError(f"dropper at {d.x_m} m names contact wire {d.cw + 1}")
                lw = self.wires[tw.contact[d.cw]]
                lnode = int(node_index(lw.x_m, d.x_m)[0])
                if d.upper == "stitch":
                    hits = [
                        i
                        for i, (_, a, b) in zip(tw.stitch_wires, tw.stitches, strict=True)
                        if a < d.x_m < b
                    ]
                    if len(hits) != 1:
                        raise ValueError(f"dropper at {d.x_m} m hangs from no single stitch wire")
                    uw_i = hits[0]
                    clamp_u = dp.clamp_stitch_kg
                else:
                    uw_i = tw.messenger
                    clamp_u = dp.clamp_messenger_kg
                uw = self.wires[uw_i]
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
                self.dr.add(
                    upper_dof=uw.dof_w[unode],
                    lower_dof=lw.dof_w[lnode],
                    upper_wire=uw_i,
                    lower_wire=tw.contact[d.cw],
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

    def droppers(self) -> tuple[Droppers, np.ndarray]:
        """The droppers, and the lengths their masses are taken at [m], masses added.

        A dropper without a given length is taken as long as the chord distance of the wires'
        design heights at its place; an ``E·A`` dropper's stiffness is ``E·A/L`` at that length.
        """
        cols = self.dr.arrays(exclude=("estimate_m",), n_fields=Droppers)
        est = self.dr.column("estimate_m")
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
        np.add.at(self.point_mass, droppers.upper_dof, upper_kg)
        np.add.at(self.point_mass, droppers.lower_dof, lower_kg)
        np.add.at(self.weight_mass, droppers.upper_dof, upper_kg)
        np.add.at(self.weight_mass, droppers.lower_dof, lower_kg)
        return droppers, mass_len

    def supports(self) -> Supports:
        return Supports(**self.sup.arrays(n_fields=Supports))

    def steady_arms(self) -> SteadyArms:
        return SteadyArms(**self.sa.arrays(n_fields=SteadyArms))

    def messenger_supports(self) -> MessengerSupports:
        return MessengerSupports(**self.ms.arrays(n_fields=MessengerSupports))

    def stitch_clamps(self) -> StitchClamps:
        return StitchClamps(**self.sc.arrays(n_fields=StitchClamps))

    def anchors(self) -> Anchors:
        return Anchors(**self.an.arrays(n_fields=Anchors))
