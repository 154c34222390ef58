"""Seeded geometric defects of the overhead contact line (``catenary.defects``).

Real lines deviate from their nominal geometry within installation tolerances. The GWML study
(``003_3637278f5abeeea4.txt``, section 4.4) applies random deviations of the contact-wire
height and stagger within the tolerances of its Table 4.6 (contact-wire height ±15 mm on the
open route, ±10 mm in bridge areas; stagger ±30 mm), drawn uniformly with MATLAB's ``rand()``.
Here the deviations are drawn from a stated distribution with a ``seed``, so that a run is
reproducible bit for bit (:mod:`ocl_sim.model.defects` draws them; docs/realistic_lines.md
"Geometric defects").

The tolerances are not defaulted: a scenario states those it applies (the source's values are
in the shipped example, ``scenarios/examples/simple_60m_defects.yaml``). A tolerance left out
draws no deviation of that quantity.
"""

from typing import Annotated, Literal

from pydantic import Field, model_validator

from ocl_sim.spec.base import FiniteFloat, NonNegativeFloat, StrictModel
from ocl_sim.spec.locations import Loc

__all__ = ["NORMAL_TOLERANCE_SIGMAS", "DefectZoneSpec", "DefectsSpec", "defects_problems"]

#: ``distribution: normal``: the tolerance is this many standard deviations (σ = tol/3, so
#: 99.73 % of the values lie within it; the draws are not truncated). A convention of this
#: tool, not a number of the source (which draws uniformly).
NORMAL_TOLERANCE_SIGMAS = 3.0

Tolerance = NonNegativeFloat | None


class DefectZoneSpec(StrictModel):
    """Other tolerances over a stretch of chainage (e.g. a bridge area, Table 4.6: ±10 mm).

    Applies to every support and dropper with ``from_m ≤ x ≤ to_m``; a tolerance not given here
    keeps the line's value. Where zones overlap, the last one listed wins.
    """

    from_m: FiniteFloat
    """Start of the stretch (chainage) [m]."""
    to_m: FiniteFloat
    """End of the stretch (chainage) [m]."""
    cw_height_supports_mm: Tolerance = None
    cw_height_droppers_mm: Tolerance = None
    dropper_length_mm: Tolerance = None
    cw_stagger_mm: Tolerance = None
    label: str | None = None
    """Name of the stretch in the source (e.g. "bridge")."""

    @model_validator(mode="after")
    def _ordered(self) -> "DefectZoneSpec":
        if self.to_m <= self.from_m:
            raise ValueError(f"to_m {self.to_m:g} m is not after from_m {self.from_m:g} m")
        return self


class DefectsSpec(StrictModel):
    """Random deviations from the nominal geometry, one value per support and per dropper.

    Every deviation is drawn independently within ``±tolerance`` about the nominal value at
    its place (section 4.4 of the source): the contact-wire height at each support (steady
    arm) and, in ``form_finding: design_heights``, the design contact-wire height at each
    dropper (the dropper lengths then follow the defective heights); in ``form_finding:
    dropper_lengths`` the dropper lengths instead (the heights then follow). The stagger
    deviation is added to each support's ``cw_stagger_m`` where the nominal stagger is given
    (it changes the steady arm's registration force, the only use the 2-D model makes of the
    stagger); it is drawn and written (``defects.csv``) for every support in any case.
    """

    seed: Annotated[int, Field(ge=0, le=2**63 - 1)]
    """Seed of the random generator (``numpy.random.default_rng``); one seed, one line."""
    distribution: Literal["uniform", "normal"] = "uniform"
    """``uniform`` within ±tolerance (as the source, MATLAB ``rand()``), or ``normal`` with the
    tolerance as :data:`NORMAL_TOLERANCE_SIGMAS` standard deviations (not truncated)."""
    cw_height_supports_mm: Tolerance = None
    """Contact-wire height at the supports, ± [mm] (Table 4.6: 15 open route, 10 bridges)."""
    cw_height_droppers_mm: Tolerance = None
    """Design contact-wire height at the droppers, ± [mm] (``form_finding: design_heights``;
    Table 4.6: 15 open route, 10 bridges)."""
    dropper_length_mm: Tolerance = None
    """Dropper length, ± [mm] (``form_finding: dropper_lengths`` only; the source gives no
    value)."""
    cw_stagger_mm: Tolerance = None
    """Contact-wire stagger at the supports, ± [mm] (Table 4.6: 30)."""
    zones: list[DefectZoneSpec] = []
    """Stretches of other tolerances (bridge areas)."""

    @model_validator(mode="after")
    def _draws_something(self) -> "DefectsSpec":
        names = ("cw_height_supports_mm", "cw_height_droppers_mm", "dropper_length_mm")
        given = [getattr(self, n) for n in (*names, "cw_stagger_mm")]
        given += [getattr(z, n) for z in self.zones for n in (*names, "cw_stagger_mm")]
        if all(v is None for v in given):
            raise ValueError(
                "no tolerance given, expected at least one of cw_height_supports_mm, "
                "cw_height_droppers_mm, dropper_length_mm, cw_stagger_mm"
            )
        return self


def defects_problems(
    defects: DefectsSpec | None, form_finding: str, loc: Loc
) -> list[tuple[Loc, str]]:
    """Tolerances that the form finding cannot apply (a cross-field rule of ``spec/rules.py``).

    In ``design_heights`` the dropper lengths are outputs of the form finding, in
    ``dropper_lengths`` the contact-wire heights at the droppers are.
    """
    if defects is None:
        return []
    if form_finding == "design_heights":
        wrong, want, given = "dropper_length_mm", "cw_height_droppers_mm", "the design heights"
    else:
        wrong, want, given = "cw_height_droppers_mm", "dropper_length_mm", "the dropper lengths"
    places = [((*loc, wrong), defects)]
    places += [((*loc, "zones", i, wrong), z) for i, z in enumerate(defects.zones)]
    return [
        (
            where,
            f"form_finding {form_finding} takes {given} as given, so {wrong} cannot be "
            f"applied, expected {want}",
        )
        for where, spec in places
        if getattr(spec, wrong) is not None
    ]
