"""Compile a validated scenario (``ocl_sim.spec``) into a finite-element :class:`Model`.

This is the only module of the model that reads the scenario language: it maps the pydantic
objects onto the plain dataclasses of :mod:`ocl_sim.model.components` and
:mod:`ocl_sim.model.geometry`, expands the layout into tension lengths, and calls
:func:`ocl_sim.model.assemble.build_model`.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ocl_sim.errors import ModelError
from ocl_sim.model.assemble import build_model
from ocl_sim.model.compile_rail import compile_rail
from ocl_sim.model.components import (
    CatenaryProperties,
    DropperProperties,
    MessengerSupportProperties,
    SteadyArmProperties,
    WireProperties,
    round_wire_EI_Nm2,
)
from ocl_sim.model.defects import apply_defects
from ocl_sim.model.geometry import (
    DropperRow,
    SupportLayout,
    TensionLengthLayout,
    expand_span,
    uniform_tension_length,
)
from ocl_sim.model.layout import expand_catenary
from ocl_sim.model.model import Model
from ocl_sim.spec.catenary import (
    CatenarySpec,
    DropperSpec,
    DropperTableSpec,
    SteadyArmSpec,
    TensionLengthSpec,
    WireSpec,
)
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "UNIFORM_TENSION_LENGTH",
    "catenary_layouts",
    "catenary_properties",
    "compile_catenary",
    "compile_model",
    "dropper_rows",
    "equivalent_radius_m",
]

#: Name given to the single tension length of a ``uniform`` layout.
UNIFORM_TENSION_LENGTH = "uniform"


def _wire(spec: WireSpec) -> WireProperties:
    return WireProperties(
        tension_N=spec.tension_N,
        mass_per_length_kg_m=spec.mass_per_length_kg_m,
        EI_Nm2=round_wire_EI_Nm2(spec.youngs_modulus_kN_mm2, spec.cross_section_mm2),
    )


def _dropper(spec: DropperSpec) -> DropperProperties:
    ea = None
    if spec.youngs_modulus_kN_mm2 is not None and spec.cross_section_mm2 is not None:
        ea = spec.youngs_modulus_kN_mm2 * 1e9 * spec.cross_section_mm2 * 1e-6
    return DropperProperties(
        stiffness_tension_N_m=spec.stiffness_tension_N_m,
        stiffness_compression_N_m=spec.stiffness_compression_N_m,
        mass_per_length_kg_m=spec.mass_per_length_kg_m,
        clamp_messenger_kg=spec.clamp_messenger_kg,
        clamp_contact_kg=spec.clamp_contact_kg,
        clamp_stitch_kg=(
            spec.clamp_messenger_kg if spec.clamp_stitch_kg is None else spec.clamp_stitch_kg
        ),
        axial_stiffness_N=ea,
    )


def _steady_arm(spec: SteadyArmSpec) -> SteadyArmProperties:
    return SteadyArmProperties(
        length_m=spec.length_m,
        mass_per_length_kg_m=spec.mass_per_length_kg_m,
        clamp_mass_kg=spec.clamp_mass_kg,
        inclination_deg=spec.inclination_deg,
    )


def _messenger_support(spec) -> MessengerSupportProperties:
    if spec.kind == "fixed":
        return MessengerSupportProperties(kind="fixed")
    return MessengerSupportProperties(
        kind="spring_damper", stiffness_N_m=spec.stiffness_N_m, damping_Ns_m=spec.damping_Ns_m
    )


def catenary_properties(cat: CatenarySpec) -> CatenaryProperties:
    """Component data of a catenary (Table A.1, B.1, B.41/B.42).

    Bending stiffness of every wire: ``E·π d⁴/64`` of a solid round wire of the given
    cross-section (:func:`~ocl_sim.model.components.round_wire_EI_Nm2`).

    Parameters
    ----------
    cat
        The scenario's catenary.

    Returns
    -------
    CatenaryProperties
    """
    n_cw = cat.wires.contact.count
    if cat.steady_arm.count != n_cw:
        raise ModelError(
            f"catenary.steady_arm.count is {cat.steady_arm.count} for {n_cw} contact wire(s); "
            "the model has one steady arm per contact wire"
        )
    return CatenaryProperties(
        contact=_wire(cat.wires.contact),
        messenger=_wire(cat.wires.messenger),
        dropper=_dropper(cat.dropper),
        steady_arm=_steady_arm(cat.steady_arm),
        messenger_support=_messenger_support(cat.messenger_support),
        n_contact_wires=n_cw,
        stitch=None if cat.wires.stitch is None else _wire(cat.wires.stitch),
        stitch_clamp_mass_kg=cat.stitch_clamp_kg,
    )


def dropper_rows(table: DropperTableSpec) -> list[DropperRow]:
    """The rows of a dropper table, positions from the span's left support.

    Parameters
    ----------
    table
        A dropper table (positions or inter-dropper spacings; Tables A.2–A.4, B.11–B.38).

    Returns
    -------
    list of DropperRow
        Pre-sag in [m], contact wire 0-based.
    """
    if table.positions_m is not None:
        xs = list(table.positions_m)
    else:
        xs, x = [], 0.0
        for s in table.spacings_m[:-1]:
            x += s
            xs.append(x)
    n = len(xs)

    def col(name: str) -> list:
        values = getattr(table, name)
        return [None] * n if values is None else list(values)

    return [
        DropperRow(
            x_m=x,
            presag_m=None if p is None else p / 1000.0,
            cw_height_m=h,
            length_m=length,
            cw=0 if cw is None else cw - 1,
            upper=upper or "messenger",
            stiffness_tension_N_m=k,
        )
        for x, p, h, length, cw, upper, k in zip(
            xs,
            col("presag_mm"),
            col("cw_heights_m"),
            col("lengths_m"),
            col("contact_wire"),
            col("upper_wire"),
            col("stiffness_tension_N_m"),
            strict=True,
        )
    ]


def _tension_length(tl: TensionLengthSpec, tables: dict[str, DropperTableSpec]):
    supports = tuple(
        SupportLayout(
            x_m=s.x_m,
            cw_height_m=s.cw_height_m,
            mw_height_m=s.mw_height_m,
            stitch_before_m=s.stitch_before_m or 0.0,
            stitch_after_m=s.stitch_after_m or 0.0,
            cw_stagger_m=s.cw_stagger_m,
            steady_arm=None if s.steady_arm is None else _steady_arm(s.steady_arm),
            messenger_support=(
                None if s.messenger_support is None else _messenger_support(s.messenger_support)
            ),
            label=s.label,
        )
        for s in tl.supports
    )
    spans = tuple(
        expand_span(
            supports[i],
            supports[i + 1],
            [] if span.droppers is None else dropper_rows(tables[span.droppers]),
        )
        for i, span in enumerate(tl.spans)
    )
    return TensionLengthLayout(name=tl.name, supports=supports, spans=spans)


def catenary_layouts(cat: CatenarySpec) -> list[TensionLengthLayout]:
    """Expand the catenary's layout into tension lengths (geometry by chainage).

    Parameters
    ----------
    cat
        The scenario's catenary: a ``uniform`` line becomes one tension length named
        :data:`UNIFORM_TENSION_LENGTH` starting at chainage 0.

    Returns
    -------
    list of TensionLengthLayout
    """
    if cat.uniform is not None:
        u = cat.uniform
        return [
            uniform_tension_length(
                name=UNIFORM_TENSION_LENGTH,
                span_length_m=u.span_length_m,
                n_spans=u.n_spans,
                contact_wire_height_m=u.contact_wire_height_m,
                encumbrance_m=u.encumbrance_m,
                droppers=dropper_rows(u.droppers),
                stitch_length_m=u.stitch_length_m or 0.0,
                # The uniform layout may state the alternating stagger (Table A.1); older
                # scenario languages without the field give no registration stiffness.
                stagger_m=getattr(u, "cw_stagger_m", None),
            )
        ]
    tls = expand_catenary(cat).tension_lengths  # generated tension lengths written out
    return [_tension_length(tl, cat.dropper_tables) for tl in tls]


def compile_catenary(
    cat: CatenarySpec,
    *,
    max_element_length_m: float,
    mass_lumping: str = "consistent",
    stitch_tension_from_messenger: bool = True,
    steady_arm_registration: bool = True,
) -> Model:
    """Compile a catenary alone.

    Parameters
    ----------
    cat
        The catenary.
    max_element_length_m
        Longest wire element [m].
    mass_lumping
        ``"consistent"`` or ``"lumped"``.
    stitch_tension_from_messenger, steady_arm_registration
        See :func:`~ocl_sim.model.assemble.build_model` (``solver`` settings of the same name).

    Returns
    -------
    Model

    Raises
    ------
    ModelError
        If the catenary cannot be meshed or assembled.
    """
    try:
        layouts, defects = catenary_layouts(cat), None
        if cat.defects is not None:  # before the form finding: lengths follow the heights
            layouts, defects = apply_defects(layouts, cat.defects, cat.form_finding)
        model = build_model(
            layouts,
            catenary_properties(cat),
            form_finding=cat.form_finding,
            max_element_length_m=max_element_length_m,
            mass_lumping=mass_lumping,
            stitch_tension_from_messenger=stitch_tension_from_messenger,
            steady_arm_registration=steady_arm_registration,
        )
    except ValueError as exc:
        raise ModelError(f"catenary {cat.name!r}: {exc}") from exc
    if defects is not None:
        model = replace(model, defects=defects)
    if cat.dropper.length_reference == "surfaces" and model.form_finding == "dropper_lengths":
        model = _lengths_between_axes(model, cat)
    return model


def equivalent_radius_m(cross_section_mm2: float) -> float:
    """Radius of a round wire of the given cross-section, ``√(A/π)`` [m]."""
    return math.sqrt(cross_section_mm2 * 1e-6 / math.pi)


def _lengths_between_axes(model: Model, cat: CatenarySpec) -> Model:
    """Tabulated lengths between the wire surfaces → distances between the wire axes.

    Each dropper's length gets the radii of its upper and lower wire added (round wires of the
    cross-sections of ``cat.wires``; ``dropper.length_reference: surfaces``).
    """
    w = cat.wires
    radius = {
        "contact": equivalent_radius_m(w.contact.cross_section_mm2),
        "messenger": equivalent_radius_m(w.messenger.cross_section_mm2),
        "stitch": equivalent_radius_m(w.stitch.cross_section_mm2) if w.stitch else 0.0,
    }
    d = model.droppers
    add = np.array(
        [
            radius[model.wires[u].role] + radius[model.wires[lo].role]
            for u, lo in zip(d.upper_wire, d.lower_wire, strict=True)
        ]
    )
    return replace(model, droppers=replace(d, length_m=d.length_m + add))


def compile_model(
    scenario: Scenario,
    *,
    max_element_length_m: float | None = None,
    mass_lumping: str = "consistent",
) -> Model:
    """Compile a scenario's overhead contact line into a :class:`Model`.

    Parameters
    ----------
    scenario
        A validated scenario.
    max_element_length_m
        Longest wire element [m]; default ``scenario.solver.element_length_m``.
    mass_lumping
        ``"consistent"`` (default) or ``"lumped"`` wire mass matrices.

    Returns
    -------
    Model

    Raises
    ------
    ModelError
        If the catenary cannot be meshed or assembled.
    """
    h = scenario.solver.element_length_m if max_element_length_m is None else max_element_length_m
    s = scenario.solver
    if scenario.rigid_rail is not None:
        return compile_rail(scenario.rigid_rail, max_element_length_m=h, mass_lumping=mass_lumping)
    return compile_catenary(
        scenario.catenary,
        max_element_length_m=h,
        mass_lumping=mass_lumping,
        stitch_tension_from_messenger=s.stitch_tension_from_messenger,
        steady_arm_registration=s.steady_arm_registration,
    )
