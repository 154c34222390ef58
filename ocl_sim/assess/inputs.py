"""Read a scenario file and judge its input: what every command loads a scenario with.

Four stages, stopping at the first that fails, each with one located line per problem
(``file:line:col: field.path: message``): YAML syntax and includes (:mod:`ocl_sim.spec.loader`),
the schema, the cross-field consistency rules (:mod:`ocl_sim.spec.rules`) — these three are the
spec's, :func:`ocl_sim.spec.files.check_document` — and the physical plausibility of
:func:`ocl_sim.assess.plausibility.plausibility_problems` (speed against the wave speed, time
step against the frequency range, filter and speed, contact forces, memory), which needs
computed quantities and therefore sits here, a stage above the spec.
"""

from pathlib import Path

from ocl_sim.assess.plausibility import plausibility_problems
from ocl_sim.errors import ScenarioError
from ocl_sim.model.layout import expand_layouts
from ocl_sim.spec.files import LoadedScenario, check_component_file, check_document, rule_lines
from ocl_sim.spec.kinds import kind_of_file
from ocl_sim.spec.loader import load_document
from ocl_sim.spec.locations import LoadedDocument
from ocl_sim.spec.scenario import Scenario

__all__ = ["load_scenario", "validate_document", "validate_file"]


def validate_document(doc: LoadedDocument, checked: Scenario | None = None) -> Scenario:
    """Validate loaded YAML data as a scenario: schema, consistency, then plausibility.

    ``checked``: the document already through :func:`~ocl_sim.spec.files.check_document` (its
    layouts not yet expanded), which is then not checked again.

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem.
    """
    if checked is None:
        checked = check_document(doc)
    scenario = expand_layouts(checked)  # generated tension lengths written out
    problems = plausibility_problems(scenario)
    if problems:
        raise ScenarioError(rule_lines(doc, problems))
    return scenario


def load_scenario(path: str | Path) -> LoadedScenario:
    """Load, resolve and validate a scenario file.

    Parameters
    ----------
    path
        The scenario YAML file.

    Returns
    -------
    LoadedScenario
        The frozen scenario with the list of files it was assembled from.
    """
    doc = load_document(path)
    scenario = validate_document(doc)
    return LoadedScenario(scenario=scenario, path=Path(path).resolve(), files=tuple(doc.files))


def validate_file(path: str | Path) -> str:
    """Validate a scenario or component file as the kind it declares; return that kind.

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem.
    """
    kind = kind_of_file(Path(path))
    if kind == "scenario":
        load_scenario(path)
    else:
        check_component_file(path, kind)
    return kind
