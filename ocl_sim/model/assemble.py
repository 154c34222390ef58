"""Build a :class:`~ocl_sim.model.model.Model` from tension-length layouts and component data.

Meshing, DOF numbering, the component arrays and the global sparse matrices (COO assembly of
vectorised element matrices; no dense global matrix is ever formed): the wires in
:mod:`ocl_sim.model.assemble_wires`, the supports, clamps and droppers on them in
:mod:`ocl_sim.model.assemble_parts`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp

from ocl_sim.model.assemble_parts import ComponentCollector
from ocl_sim.model.assemble_wires import (
    MASS_MATRICES,
    assemble_wires,
    number_dofs,
    plan_all_wires,
)
from ocl_sim.model.components import CatenaryProperties
from ocl_sim.model.geometry import TensionLengthLayout
from ocl_sim.model.model import GRAVITY_M_S2, Model, dropper_stiffness

__all__ = ["DEFAULT_MAX_ELEMENT_LENGTH_M", "build_model"]

#: Default longest element [m]; static results converge from 0.5 m down (docs/static.md §6).
DEFAULT_MAX_ELEMENT_LENGTH_M = 0.25


def _check_inputs(layouts: Sequence[TensionLengthLayout], mass_lumping: str) -> None:
    if mass_lumping not in MASS_MATRICES:
        raise ValueError(f"mass_lumping must be one of {tuple(MASS_MATRICES)}")
    names = [t.name for t in layouts]
    if len(set(names)) != len(names):
        raise ValueError("tension-length names must be unique")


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
    _check_inputs(layouts, mass_lumping)
    plans, messenger_of, per_tl = plan_all_wires(
        layouts, catenary, max_element_length_m, stitch_tension_from_messenger
    )
    wires, n = number_dofs(plans, messenger_of)
    K_wires, M_wires, f = assemble_wires(wires, n, mass_lumping)
    parts = ComponentCollector(n, wires, catenary, steady_arm_registration)
    for itl, (tl, tw) in enumerate(zip(layouts, per_tl, strict=True)):
        parts.add_tension_length(itl, tl, tw)
    droppers, mass_len = parts.droppers()
    msup = parts.messenger_supports()
    k_sup = np.zeros(n)
    c_sup = np.zeros(n)
    np.add.at(k_sup, msup.dof, msup.stiffness_N_m)
    np.add.at(c_sup, msup.dof, msup.damping_Ns_m)
    return Model(
        wires=tuple(wires),
        tension_lengths=tuple(parts.tension_lengths),
        supports=parts.supports(),
        droppers=droppers,
        steady_arms=parts.steady_arms(),
        messenger_supports=msup,
        stitch_clamps=parts.stitch_clamps(),
        anchors=parts.anchors(),
        n_dof=n,
        M=(M_wires + sp.diags(parts.point_mass)).tocsr(),
        K_wires=K_wires,
        K_droppers=dropper_stiffness(n, droppers),
        K_supports=sp.diags(k_sup + parts.k_arm).tocsr(),
        C_supports=sp.diags(c_sup).tocsr(),
        f_gravity_N=f - GRAVITY_M_S2 * parts.weight_mass,
        dropper_mass_length_m=mass_len,
        form_finding=form_finding,
        max_element_length_m=max_element_length_m,
        mass_lumping=mass_lumping,
    )
