"""The scenario: one line, its pantographs, the operation, the solver settings and the targets."""

from typing import Annotated

from pydantic import Field, model_validator

from ocl_sim.spec.analysis import AnalysisSpec
from ocl_sim.spec.base import StrictModel
from ocl_sim.spec.catenary import CatenarySpec
from ocl_sim.spec.operation import OperationSpec
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.spec.rail import RigidRailSpec
from ocl_sim.spec.solver import SolverSpec
from ocl_sim.spec.track import TrackSpec
from ocl_sim.spec.validation import ValidationSpec

#: Scenario names become folder names: letters, digits, ``_``, ``-``, ``.``.
ScenarioName = Annotated[str, Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$", max_length=100)]


class Scenario(StrictModel):
    """A complete simulation case (the root of a scenario YAML file)."""

    name: ScenarioName
    description: str | None = None
    catenary: CatenarySpec | None = None
    """An overhead contact line of wires (give this or ``rigid_rail``)."""
    rigid_rail: RigidRailSpec | None = None
    """A rigid overhead conductor rail (give this or ``catenary``; docs/ocr.md)."""
    pantographs: Annotated[dict[str, PantographSpec], Field(min_length=1)]
    """Pantograph models by name; ``operation.train`` refers to them."""
    operation: OperationSpec
    solver: SolverSpec
    analysis: AnalysisSpec
    validation: ValidationSpec = ValidationSpec()
    track: TrackSpec | None = None
    """Track alignment and cant under the line, and the pantograph head's working width, for the
    lateral contact-point check (``ocl_sim.spec.track``); none: a straight track, not checked."""

    @model_validator(mode="after")
    def _one_line(self) -> "Scenario":
        if (self.catenary is None) == (self.rigid_rail is None):
            raise ValueError("give exactly one of catenary (a line of wires) and rigid_rail")
        return self

    @property
    def is_rigid_rail(self) -> bool:
        """Whether the line is a rigid overhead conductor rail."""
        return self.rigid_rail is not None

    @property
    def line_name(self) -> str:
        """Name of the line (catenary or rigid rail)."""
        return self.rigid_rail.name if self.rigid_rail is not None else self.catenary.name
