"""Read a scenario file into a consistent :class:`~ocl_sim.spec.scenario.Scenario`; write it back.

Reading runs three stages and stops at the first that fails, with one line per problem:
YAML syntax and includes (:mod:`ocl_sim.spec.loader`), the schema (pydantic), then the
cross-field rules (:mod:`ocl_sim.spec.rules`). The fourth stage, physical plausibility, needs
computed quantities and lives in :mod:`ocl_sim.assess.inputs`, whose ``load_scenario`` is what
every command uses; the functions here are its spec-only part.
"""

import hashlib
from dataclasses import dataclass
from pathlib import Path

import yaml
from pydantic import ValidationError

from ocl_sim.errors import ScenarioError
from ocl_sim.spec.catenary import CatenarySpec
from ocl_sim.spec.kinds import KINDS
from ocl_sim.spec.loader import load_document
from ocl_sim.spec.locations import LoadedDocument, format_loc
from ocl_sim.spec.messages import validation_messages
from ocl_sim.spec.rules import catenary_problems, scenario_problems
from ocl_sim.spec.scenario import Scenario
from ocl_sim.spec.text import one_line


@dataclass(frozen=True)
class LoadedScenario:
    """A validated scenario and where it came from."""

    scenario: Scenario
    path: Path
    files: tuple[Path, ...]
    """Every file read (the scenario first, then its includes)."""

    def input_hashes(self) -> dict[str, str]:
        """SHA-256 of every input file, keyed by path."""
        return {str(p): hashlib.sha256(p.read_bytes()).hexdigest() for p in self.files}


def check_document(doc: LoadedDocument) -> Scenario:
    """Validate loaded YAML data as a scenario: schema and consistency (no plausibility).

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem.
    """
    if not isinstance(doc.data, dict):
        raise ScenarioError(f"{doc.mark(())}: (document): expected a mapping of scenario fields")
    try:
        scenario = Scenario.model_validate(doc.data)
    except ValidationError as exc:
        raise ScenarioError(validation_messages(exc, doc)) from None
    problems = scenario_problems(scenario)
    if problems:
        raise ScenarioError(rule_lines(doc, problems))
    return scenario


def rule_lines(doc: LoadedDocument, problems) -> list[str]:
    """One located line per cross-field problem (names quoted from the file kept on one line)."""
    return [f"{doc.mark(loc)}: {format_loc(loc)}: {one_line(msg)}" for loc, msg in problems]


def check_component_file(path: str | Path, kind: str) -> None:
    """Validate a component file (catenary, pantograph, …) as ``kind``.

    Raises
    ------
    ScenarioError
        With one ``file:line:col: field.path: message`` line per problem.
    """
    doc = load_document(path)
    if not isinstance(doc.data, dict):
        raise ScenarioError(f"{doc.mark(())}: (document): expected a mapping of {kind} fields")
    try:
        model = KINDS[kind].model_validate(doc.data)
    except ValidationError as exc:
        raise ScenarioError(validation_messages(exc, doc)) from None
    if isinstance(model, CatenarySpec):
        problems = list(catenary_problems(model, base=()))
        if problems:
            raise ScenarioError(rule_lines(doc, problems))


def resolved_dict(scenario: Scenario) -> dict:
    """The fully resolved scenario (includes merged, defaults filled) as plain data."""
    return scenario.model_dump(mode="json", exclude_none=True)


def resolved_yaml(scenario: Scenario) -> str:
    """The fully resolved scenario as YAML, which validates unchanged."""
    return yaml.safe_dump(
        resolved_dict(scenario),
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=None,
        width=100,
    )


def input_sha256(scenario: Scenario) -> str:
    """SHA-256 of the resolved scenario YAML: what defines the run, whatever the file layout."""
    return hashlib.sha256(resolved_yaml(scenario).encode("utf-8")).hexdigest()
