"""Validation targets: what the results are compared with (clauses 7.3, 10, 11)."""

from typing import Annotated, Literal

from pydantic import Field

from ocl_sim.spec.base import StrictModel


class ReferenceModelTarget(StrictModel):
    """A reference combination of Table 3; ranges of Tables A.6–A.8 (clause 11.4)."""

    kind: Literal["reference_model"]
    combination_id: Annotated[int, Field(ge=1, le=5)]


class LineTestTarget(StrictModel):
    """Measured line-test values (Tables B.40, B.47) with the tolerances of Table 2 (10.2)."""

    kind: Literal["line_test"]
    table: Literal["B.40", "B.47"]


class AcceptanceTarget(StrictModel):
    """Acceptance of a line: the EN 50367 values our sources quote (informative), per pantograph.

    The checks are those of ``ocl_sim/standards/en50367.yaml`` (docs/acceptance.md): mean force
    below the law of the speed (AC only: our sources give no DC law), σ ≤ 0.3·F_m, F_max, the
    statistical minimum F_m − 3σ > 0, contact loss, and the uplift at the supports against the
    steady arm's ``uplift_clearance_mm`` where given.
    """

    kind: Literal["acceptance"]
    system: Literal["AC", "DC"] = "AC"
    """Electrification system: selects the mean-force law (none in our sources for DC)."""


class NoTarget(StrictModel):
    """No comparison: results only."""

    kind: Literal["none"]


DynamicTarget = Annotated[
    ReferenceModelTarget | LineTestTarget | AcceptanceTarget | NoTarget,
    Field(discriminator="kind"),
]


class StaticSpanRef(StrictModel):
    """A span named for the static check: tension length and 1-based span number."""

    tension_length: str
    span: Annotated[int, Field(ge=1)]


class StaticTarget(StrictModel):
    """The static check of clause 7.3 against Table 1 and a table of reference values."""

    table: Literal["A.2", "A.3", "A.4", "B.46"]
    spans: list[StaticSpanRef] = []
    """Spans to check; default: the middle span of a uniform line."""


class ValidationSpec(StrictModel):
    """Targets of the static and the dynamic checks."""

    static: StaticTarget | None = None
    dynamic: DynamicTarget = AcceptanceTarget(kind="acceptance")
    """What the dynamic results are judged against; default: acceptance of the line."""
